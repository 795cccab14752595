//! The command-line tool's commands for other front ends (the Python module, `python/`):
//! a scene loaded once, then `steady`, `limit` and `simulate` as the objects their `--json`
//! prints, through the very code the commands run. Options are the commands' own, as
//! text (`"64 ft"`, `"5"`); errors carry the message the command prints after `error:`.

use std::path::{Path, PathBuf};

use serde_json::{Map, Value};

use super::args::Common;
pub use super::output::Fields;
use super::uncertain::Sampling;
use super::{Outcome, args, limit, simulate, steady};
use crate::scene::{Compiled, Scene};

/// A failure of a command, as the CLI reports it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// The message the command prints after `error: ` (file, line, key, valid range).
    pub message: String,
    /// Whether the input was valid but no solution was found (the CLI's exit 3); else the
    /// input was bad (exit 2).
    pub unsolved: bool,
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl From<anyhow::Error> for Error {
    fn from(e: anyhow::Error) -> Self {
        Self {
            message: args::shorten(&format!("{e:#}")),
            unsolved: e
                .chain()
                .any(<dyn std::error::Error>::is::<super::Unsolved>),
        }
    }
}

/// Progress bars off (a front end that is not a terminal program), or on again.
pub fn quiet(on: bool) {
    super::progress::quiet(on);
}

/// A scene read and compiled with its `--set` overrides, ready to run commands on.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The scene as read, overrides applied.
    pub scene: Scene,
    /// The scene compiled.
    pub compiled: Compiled,
    /// The overrides, as `--set` arguments (`soil.a="7 psi"`).
    pub overrides: Vec<String>,
    /// The scene's text, for [`Loaded::with_values`].
    text: String,
    /// [`Loaded::inputs`], made once.
    inputs: std::sync::OnceLock<Value>,
    /// Where the scene is said to be (relative data files start from its folder).
    path: PathBuf,
}

/// The options of `steady`, as text.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SteadyOptions {
    /// `--tracks VL,VR`.
    pub tracks: Option<String>,
    /// `--radius R`.
    pub radius: Option<String>,
    /// `--ratio E`.
    pub ratio: Option<String>,
    /// `--speed V`.
    pub speed: Option<String>,
    /// `--turn left|right`.
    pub turn: Option<String>,
    /// `--samples N`.
    pub samples: Option<usize>,
    /// `--seed S` (the CLI's default is 1).
    pub seed: u64,
}

/// The options of `limit`, as text.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LimitOptions {
    /// `--radius R1,R2,...`.
    pub radius: Option<String>,
    /// `--ratio E1,E2,...`.
    pub ratio: Option<String>,
    /// `--turn left|right`.
    pub turn: Option<String>,
    /// `--power P`.
    pub power: Option<String>,
    /// `--start-speed V`.
    pub start_speed: Option<String>,
    /// `--step V`.
    pub step: Option<String>,
    /// `--max-speed V`.
    pub max_speed: Option<String>,
    /// `--elasticity-limit E`.
    pub elasticity_limit: Option<f64>,
    /// `--samples N`.
    pub samples: Option<usize>,
    /// `--seed S`.
    pub seed: u64,
}

/// The options of `simulate`, as text.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SimulateOptions {
    /// `--duration T`.
    pub duration: Option<String>,
    /// `--rate HZ`.
    pub rate: Option<String>,
    /// `--rtol TOL`.
    pub rtol: Option<f64>,
    /// `--samples N`.
    pub samples: Option<usize>,
    /// `--seed S`.
    pub seed: u64,
}

/// A steady state found by [`Loaded::steady_run`], not yet written anywhere.
pub struct SteadyRun(steady::Report);

impl SteadyRun {
    /// Writes the fields of `steady --json`'s object but `inputs` ([`Loaded::inputs`] and
    /// [`SteadyRun::drive`]) to `out`, in its order. A non-finite number makes the result
    /// refused: the caller checks with [`not_finite`].
    pub fn fields(&self, loaded: &Loaded, out: &mut dyn Fields) {
        steady::fields(&self.0, &loaded.scene, &loaded.compiled, out);
    }

    /// The drive as `inputs.drive` writes it.
    #[must_use]
    pub fn drive(&self) -> Value {
        steady::drive_json(&self.0.drive)
    }

    /// [`Outcome::Done`] when the state converged.
    #[must_use]
    pub fn outcome(&self) -> Outcome {
        self.0.outcome
    }

    /// Why it did not converge, in words: the residual and the iterations.
    #[must_use]
    pub fn failure(&self) -> String {
        format!(
            "no steady state converged: scaled residual {:.3e} after {} iterations",
            self.0.steady.residual, self.0.steady.iterations
        )
    }
}

/// The path of the first non-finite quantity in `v`, itself at `path`
/// (`tracks.left.power`), if any: a result the CLI refuses ([`not_finite`]).
#[must_use]
pub fn non_finite_at(v: &Value, path: &str) -> Option<String> {
    super::output::non_finite_path(v, path)
}

/// The error for a result whose quantity at `path` (`tracks.left.power`) is not finite, as
/// the CLI reports it (exit 3).
#[must_use]
pub fn not_finite(path: &str) -> Error {
    super::output::not_finite(path).into()
}

/// A transient run: the `--json` object without its samples, the samples' rows, and
/// whether the run reached its end.
pub struct Run {
    /// The `simulate --json` object without `samples`.
    pub head: Map<String, Value>,
    /// `samples[i]` of `simulate --json`.
    pub samples: Vec<Value>,
    /// [`Outcome::Done`] when the run reached its end.
    pub outcome: Outcome,
}

impl Loaded {
    /// Reads the scene file at `path` with `overrides` (`--set` arguments).
    ///
    /// # Errors
    /// The file cannot be read, or the scene is bad (placed by file, line and key).
    pub fn from_file(path: &Path, overrides: Vec<String>) -> Result<Self, Error> {
        let text = crate::scene::read::read_text(path).map_err(|e| Error {
            message: format!("{}: cannot read the scene: {e}", path.display()),
            unsolved: false,
        })?;
        Self::from_text(text, path, overrides)
    }

    /// A scene from `text`, read as if from `path` (for messages and relative data files).
    ///
    /// # Errors
    /// The scene is bad (placed by `path`, line and key).
    pub fn from_text(text: String, path: &Path, overrides: Vec<String>) -> Result<Self, Error> {
        let scene = Scene::parse(&text, path, &overrides).map_err(anyhow::Error::from)?;
        let compiled = scene.compile().map_err(anyhow::Error::from)?;
        Ok(Self {
            scene,
            compiled,
            overrides,
            text,
            inputs: std::sync::OnceLock::new(),
            path: path.to_path_buf(),
        })
    }

    /// The scene's text, where it is said to be, and its overrides: what
    /// [`Loaded::from_text`] makes this scene again from (for pickling).
    #[must_use]
    pub fn parts(&self) -> (&str, &Path, &[String]) {
        (&self.text, &self.path, &self.overrides)
    }

    /// The same scene with `more` overrides after its own (later ones win).
    ///
    /// # Errors
    /// As [`Loaded::from_text`].
    pub fn with_values(&self, more: &[String]) -> Result<Self, Error> {
        let mut all = self.overrides.clone();
        all.extend_from_slice(more);
        Self::from_text(self.text.clone(), &self.path, all)
    }

    fn common(&self) -> Common {
        Common {
            scene: self.path.clone(),
            set: self.overrides.clone(),
            json: true,
            csv: false,
            us: false,
        }
    }

    /// `steady`'s arguments for `o`.
    fn steady_args(&self, o: &SteadyOptions) -> steady::Args {
        steady::Args {
            common: self.common(),
            sampling: Sampling {
                samples: o.samples,
                seed: o.seed,
            },
            tracks: o.tracks.clone(),
            radius: o.radius.clone(),
            ratio: o.ratio.clone(),
            speed: o.speed.clone(),
            turn: o.turn.clone(),
        }
    }

    /// `steady --json`'s object, and whether the state converged.
    ///
    /// # Errors
    /// As the command: bad options or a drive out of range.
    pub fn steady(&self, o: &SteadyOptions) -> Result<(Value, Outcome), Error> {
        let a = self.steady_args(o);
        let r = steady::compute(&a, &self.scene, &self.compiled)?;
        let v = steady::json(&r, &self.scene, &self.compiled, &self.overrides);
        super::output::checked(&v)?;
        Ok((v, r.outcome))
    }

    /// `steady` without writing its result: [`SteadyRun::fields`] writes it where the
    /// caller wants it (the Python module's dicts), with the same keys as [`Loaded::steady`].
    ///
    /// # Errors
    /// As [`Loaded::steady`].
    pub fn steady_run(&self, o: &SteadyOptions) -> Result<SteadyRun, Error> {
        let a = self.steady_args(o);
        Ok(SteadyRun(steady::compute(&a, &self.scene, &self.compiled)?))
    }

    /// The `inputs` object of `steady` with `drive: null` (made once): what every result
    /// of this scene was computed from but the drive.
    pub fn inputs(&self) -> &Value {
        self.inputs.get_or_init(|| {
            super::inputs::Inputs {
                scene: &self.scene,
                model: &self.compiled.model,
                overrides: &self.overrides,
                drive: Value::Null,
            }
            .json()
        })
    }

    /// One row of `steady --csv` as a JSON object (the state without `scene`, `drive` and
    /// `inputs`), and whether it converged: a sweep's row.
    ///
    /// # Errors
    /// As [`Loaded::steady`].
    pub fn steady_row(&self, o: &SteadyOptions) -> Result<(Map<String, Value>, Outcome), Error> {
        let a = self.steady_args(o);
        let r = steady::compute(&a, &self.scene, &self.compiled)?;
        let m = super::output::steady_json(&self.compiled.model, &r.steady);
        // A state with a non-finite quantity is no result (the CLI's exit 3): a sweep's
        // point that did not converge.
        let finite = m
            .iter()
            .all(|(k, v)| super::output::non_finite_path(v, k).is_none());
        Ok((
            m,
            if finite {
                r.outcome
            } else {
                Outcome::NotConverged
            },
        ))
    }

    /// `limit --json`'s object, and whether every search converged.
    ///
    /// # Errors
    /// As the command: bad options, radii or ratios out of range.
    pub fn limit(&self, o: &LimitOptions) -> Result<(Value, Outcome), Error> {
        let a = limit::Args {
            common: self.common(),
            sampling: Sampling {
                samples: o.samples,
                seed: o.seed,
            },
            radius: o.radius.clone(),
            ratio: o.ratio.clone(),
            turn: o.turn.clone(),
            power: o.power.clone(),
            start_speed: o.start_speed.clone(),
            step: o.step.clone(),
            max_speed: o.max_speed.clone(),
            elasticity_limit: o.elasticity_limit,
        };
        let r = limit::compute(&a, &self.scene, &self.compiled)?;
        let v = r.json(&self.scene, &self.overrides);
        super::output::checked(&v)?;
        Ok((v, r.outcome()))
    }

    /// `simulate --json`'s object in two parts ([`Run`]).
    ///
    /// # Errors
    /// As the command: bad options or an initial state that cannot be used.
    pub fn simulate(&self, o: &SimulateOptions) -> Result<Run, Error> {
        let a = simulate::Args {
            common: self.common(),
            sampling: Sampling {
                samples: o.samples,
                seed: o.seed,
            },
            duration: o.duration.clone(),
            rate: o.rate.clone(),
            rtol: o.rtol,
        };
        let r = simulate::compute(&a, &self.scene, &self.compiled)?;
        let head = r.json_head(&self.scene, &self.compiled, &self.overrides);
        let samples = r.sample_rows(&self.compiled);
        for s in &samples {
            super::output::checked(s)?;
        }
        super::output::checked(&Value::Object(head.clone()))?;
        Ok(Run {
            head,
            samples,
            outcome: r.outcome(),
        })
    }
}

/// A row's cell for a column: what `--csv` flattens (objects by dotted key, lists as
/// their codes joined by spaces), kept typed.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// A number.
    Number(f64),
    /// `true` or `false`.
    Bool(bool),
    /// A text (or a list's codes).
    Text(String),
    /// JSON `null` (a quantity undefined in straight running).
    Null,
}

/// `row` flattened as `--csv` flattens it, with the keys in `first` leading in that order.
#[must_use]
pub fn flatten(row: &Map<String, Value>, first: &[&str]) -> Vec<(String, Cell)> {
    let mut out = Vec::new();
    for (k, v) in row {
        flatten_into(k, v, &mut out);
    }
    out.sort_by_key(|(k, _)| first.iter().position(|f| f == k).unwrap_or(first.len()));
    out
}

fn flatten_into(key: &str, v: &Value, out: &mut Vec<(String, Cell)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                flatten_into(&format!("{key}.{k}"), x, out);
            }
        }
        Value::Null => out.push((key.to_owned(), Cell::Null)),
        Value::Bool(b) => out.push((key.to_owned(), Cell::Bool(*b))),
        Value::Number(n) => {
            out.push((key.to_owned(), Cell::Number(n.as_f64().unwrap_or(f64::NAN))));
        }
        Value::String(s) => out.push((key.to_owned(), Cell::Text(s.clone()))),
        Value::Array(items) => {
            out.push((key.to_owned(), Cell::Text(super::output::list_words(items))));
        }
    }
}
