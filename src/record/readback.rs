//! Reading a recording back through the SDK's own decoder: which entities it holds, how
//! many rows on each timeline, the scalars and texts logged. For the tests (in-memory and
//! `.rrd` files alike) and for checking a file without the viewer.

use std::collections::BTreeMap;
use std::io::BufReader;
use std::path::Path;

use rerun::external::re_log_encoding::DecoderApp;
use rerun::log::{Chunk, LogMsg};
use rerun::{ComponentIdentifier, Scalars, StoreKind, TextDocument, TimelineName};

/// A recording could not be read back.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be opened.
    #[error("cannot open {path}: {source}")]
    Open {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// The data is not a valid recording (from its first byte).
    #[error("not a readable recording: {0}")]
    Decode(String),
}

/// The recording store's chunks by entity path (the blueprint store left out).
#[derive(Debug, Default)]
pub struct Readback {
    chunks: BTreeMap<String, Vec<Chunk>>,
    /// Messages that failed to decode at the end of the data (an interrupted write); the
    /// messages before them are kept.
    pub truncated: bool,
    /// Footers (RRD manifests, one per store) read from a file: a file closed normally has
    /// them, a file whose writer was killed has none (its messages still decode).
    pub footers: usize,
}

impl Readback {
    /// From log messages (e.g. `MemorySinkStorage::take`).
    #[must_use]
    pub fn from_messages(msgs: impl IntoIterator<Item = LogMsg>) -> Self {
        let mut out = Self::default();
        for msg in msgs {
            out.add(&msg);
        }
        out
    }

    /// From an `.rrd` file, through the SDK's decoder. A file that ends inside a message
    /// (a run killed while writing) gives the messages before it, with `truncated` set.
    ///
    /// # Errors
    /// The file cannot be opened or does not start as a recording.
    pub fn from_file(path: &Path) -> Result<Self, ReadError> {
        let file = std::fs::File::open(path).map_err(|source| ReadError::Open {
            path: path.display().to_string(),
            source,
        })?;
        let mut decoder = DecoderApp::decode_eager(BufReader::new(file))
            .map_err(|e| ReadError::Decode(e.to_string()))?;
        let mut out = Self::default();
        for msg in decoder.by_ref() {
            match msg {
                Ok(msg) => out.add(&msg),
                Err(_) => {
                    out.truncated = true;
                    break;
                }
            }
        }
        out.footers = decoder.rrd_manifests().map_or(0, |m| m.len());
        Ok(out)
    }

    fn add(&mut self, msg: &LogMsg) {
        if let LogMsg::ArrowMsg(store, arrow) = msg
            && store.kind() == StoreKind::Recording
            && let Ok(chunk) = Chunk::from_arrow_msg(arrow)
        {
            self.chunks
                .entry(chunk.entity_path().to_string())
                .or_default()
                .push(chunk);
        }
    }

    /// Every entity path that holds data, sorted (`/world/vehicle/hull`, ...).
    #[must_use]
    pub fn entities(&self) -> Vec<&str> {
        self.chunks.keys().map(String::as_str).collect()
    }

    fn chunks(&self, entity: &str) -> &[Chunk] {
        self.chunks
            .get(&normalise(entity))
            .map_or(&[], Vec::as_slice)
    }

    /// Rows of `entity` on `timeline`.
    #[must_use]
    pub fn rows(&self, entity: &str, timeline: &str) -> usize {
        let Ok(name) = TimelineName::try_new(timeline) else {
            return 0;
        };
        self.chunks(entity)
            .iter()
            .filter_map(|c| c.timelines().get(&name))
            .map(|t| t.times_raw().len())
            .sum()
    }

    /// Static rows of `entity`.
    #[must_use]
    pub fn static_rows(&self, entity: &str) -> usize {
        self.chunks(entity)
            .iter()
            .filter(|c| c.is_static())
            .map(Chunk::num_rows)
            .sum()
    }

    /// Component identifiers logged at `entity` (`Transform3D:translation`, ...).
    #[must_use]
    pub fn components(&self, entity: &str) -> Vec<String> {
        let mut v: Vec<String> = self
            .chunks(entity)
            .iter()
            .flat_map(|c| c.components_identifiers().map(|i| i.to_string()))
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// The scalars of `entity` on `timeline` as `(time, value)`, by time (the raw time:
    /// nanoseconds on a duration timeline, the number on a sequence).
    #[must_use]
    pub fn scalars(&self, entity: &str, timeline: &str) -> Vec<(i64, f64)> {
        let Ok(name) = TimelineName::try_new(timeline) else {
            return Vec::new();
        };
        let id: ComponentIdentifier = Scalars::descriptor_scalars().component;
        let mut out: Vec<(i64, f64)> = self
            .chunks(entity)
            .iter()
            .flat_map(|c| {
                let times = c.iter_component_indices(name, id).map(|(t, _)| t.as_i64());
                let values = c.iter_component::<rerun::components::Scalar>(id);
                times
                    .zip(values)
                    .filter_map(|(t, v)| v.first().map(|s| (t, s.0.0)))
                    .collect::<Vec<_>>()
            })
            .collect();
        out.sort_by_key(|&(t, _)| t);
        out
    }

    /// The text documents logged at `entity`.
    #[must_use]
    pub fn texts(&self, entity: &str) -> Vec<String> {
        let id = TextDocument::descriptor_text().component;
        self.chunks(entity)
            .iter()
            .flat_map(|c| {
                c.iter_component::<rerun::components::Text>(id)
                    .flat_map(|t| t.iter().map(|s| s.as_str().to_owned()).collect::<Vec<_>>())
                    .collect::<Vec<_>>()
            })
            .collect()
    }
}

/// Entity paths are stored with a leading slash.
fn normalise(entity: &str) -> String {
    if entity.starts_with('/') {
        entity.to_owned()
    } else {
        format!("/{entity}")
    }
}
