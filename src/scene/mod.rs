//! Scene files: a vehicle, a soil, the ground, a drive and solver options in TOML, with
//! units (`"105 in"`, `"6.5 psi"`; plain numbers are SI).
//!
//! [`Scene::load`] reads a file (with `--set section.key=value` overrides), catching
//! syntax errors, unknown keys (with the nearest valid key), wrong types; [`Scene::compile`]
//! converts the quantities and validates them through [`crate::model::Model::new`],
//! placing every error at the file, line, column and key it concerns; [`Scene::to_toml`]
//! writes the scene back out. No physics here.

mod compile;
mod convert;
pub mod csv;
pub mod error;
mod fields;
pub mod ground;
pub mod heightfield;
pub mod library;
mod quantity;
pub mod read;
mod section;
pub mod shear;
mod source;
pub mod spec;
pub mod table;
pub mod uncertainty;
mod uses;

use std::path::{Path, PathBuf};

pub use compile::{Compiled, DEFAULT_RAMP, DEFAULT_RATE, Measured, SceneDrive, TransientDrive};
pub use error::{ErrorKind, Place, SceneError, UsedPlace};
pub use quantity::Quantity;
pub use source::Origin;
pub use spec::SceneSpec;

/// A scene as read: the spec the user wrote, where each value came from, and the folder
/// its data files are relative to.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The scene as written (after overrides).
    pub spec: SceneSpec,
    /// Spans of every key, for placing errors.
    pub origin: Origin,
    /// The folder that relative data-file paths (`drive.table`, `drive.file`) start from.
    pub base_dir: PathBuf,
}

impl Scene {
    /// Reads the scene file at `path` and applies `overrides` (`section.key=value`, the
    /// value in TOML syntax or a bare word).
    ///
    /// # Errors
    /// The file cannot be read, or as [`Scene::parse`].
    pub fn load(path: impl AsRef<Path>, overrides: &[String]) -> Result<Self, SceneError> {
        let path = path.as_ref();
        let text = read::read_text(path).map_err(|e| SceneError {
            file: path.display().to_string(),
            place: None,
            field: None,
            kind: ErrorKind::Io,
            message: format!("cannot read the scene: {e}"),
        })?;
        Self::parse(&text, path, overrides)
    }

    /// Parses scene text as if read from `path` (for messages and relative data files).
    ///
    /// # Errors
    /// A syntax error, an unknown key, a value of the wrong type, a missing key or a bad
    /// override, each placed by file, line and column (or `--set` argument) and key.
    pub fn parse(text: &str, path: &Path, overrides: &[String]) -> Result<Self, SceneError> {
        let (spec, origin) = source::parse(text, &path.display().to_string(), overrides)?;
        let base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(Self {
            spec,
            origin,
            base_dir,
        })
    }

    /// A scene from a spec built in memory; errors will name `file` but no line.
    #[must_use]
    pub fn from_spec(spec: SceneSpec, file: &str, base_dir: impl Into<PathBuf>) -> Self {
        Self {
            spec,
            origin: Origin::unnamed(file),
            base_dir: base_dir.into(),
        }
    }

    /// Converts and validates the scene into a model and a drive.
    ///
    /// # Errors
    /// A quantity with a wrong or unknown unit, a value out of range, a drive key that the
    /// mode does not use or needs, an unreadable data file; placed at the key concerned.
    pub fn compile(&self) -> Result<Compiled, SceneError> {
        compile::compile(&self.spec, &self.origin, &self.base_dir)
    }

    /// The scene as TOML text that [`Scene::parse`] reads back to the same spec (comments
    /// are not kept; values keep the units they were written in).
    ///
    /// # Errors
    /// Only if the spec cannot be represented in TOML (not expected).
    pub fn to_toml(&self) -> Result<String, SceneError> {
        let body = toml::to_string(&self.spec).map_err(|e| SceneError {
            file: self.origin.file.clone(),
            place: None,
            field: None,
            kind: ErrorKind::Io,
            message: format!("cannot write the scene: {e}"),
        })?;
        Ok(format!(
            "# Scene written by tracksteer {}.\n# Plain numbers are SI; strings carry a unit.\n\n{body}",
            env!("CARGO_PKG_VERSION")
        ))
    }

    /// [`Scene::to_toml`] with every value written out, those taken from library files and
    /// conversions too (each `use` and `from` kept, as provenance): the scene as computed,
    /// self-contained, for a recording or a report that must say what it was made from.
    ///
    /// # Errors
    /// As [`Scene::to_toml`].
    pub fn to_toml_resolved(&self) -> Result<String, SceneError> {
        let mut spec = self.spec.clone();
        spec.vehicle.forget_inherited();
        spec.soil.forget_inherited();
        spec.solver.forget_inherited();
        for s in spec.soils.values_mut() {
            s.forget_inherited();
        }
        Self {
            spec,
            origin: self.origin.clone(),
            base_dir: self.base_dir.clone(),
        }
        .to_toml()
    }

    /// An error about `field` placed where the scene gave it (for callers such as the
    /// command line that check values against the scene).
    #[must_use]
    pub fn error(&self, field: &str, kind: ErrorKind, message: impl Into<String>) -> SceneError {
        self.origin.error(field, kind, message)
    }
}
