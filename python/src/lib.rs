//! `tracksteer._tracksteer`: the steering model of GL-82-4 from Python.
//!
//! Every result is what the command line's `--json` prints, made by the same code
//! (`tracksteer::cli::api`) and turned into plain dicts, lists and numpy arrays. Values
//! are SI numbers or texts with units, as in scene files; errors carry the CLI's message.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::{MutexExt as _, PyOnceLock};
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyString};
use rayon::prelude::*;
use serde_json::{Map, Value};
use tracksteer::cli::Outcome;
use tracksteer::cli::api::{self, Cell, Loaded};
use tracksteer::model::registry::{self, CHOICES, FLAGS, PARAMS};

create_exception!(
    tracksteer,
    InputError,
    PyValueError,
    "Bad input: a scene, a key, a value or its unit; the message is the command line's (file, line, key, valid range)."
);
create_exception!(
    tracksteer,
    NotConverged,
    PyRuntimeError,
    "A solve or a run that found no converged answer; `.state` holds the last iterate (a dict as `--json` prints it)."
);

/// Most points of one sweep (the CLI's list limit).
const MAX_SWEEP: usize = 1_000_000;

fn input_error(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}

fn api_error(py: Python<'_>, e: &api::Error) -> PyErr {
    if e.unsolved {
        not_converged(py, e.message.clone(), py.None().into_bound(py))
    } else {
        input_error(e.message.clone())
    }
}

fn not_converged(py: Python<'_>, message: String, state: Bound<'_, PyAny>) -> PyErr {
    let err = NotConverged::new_err(message);
    // A fresh exception object takes any attribute.
    let _ = err.value(py).setattr("state", state);
    err
}

/// A value as the command line would take it: a text as given, a number in its shortest
/// exact form (SI).
fn text_of(v: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(s.to_str()?.to_owned());
    }
    if is_bool(v) {
        return Err(input_error(format!(
            "{name}: expected a number (SI) or a text with a unit, got a bool"
        )));
    }
    match v.extract::<f64>() {
        Ok(x) => Ok(format!("{x}")),
        Err(_) => Err(input_error(format!(
            "{name}: expected a number (SI) or a text with a unit such as \"5 m/s\", got {}",
            v.get_type().name()?
        ))),
    }
}

/// `samples=` and `seed=` as the CLI's `--samples N` and `--seed S` (counts).
fn sampling(samples: Option<i64>, seed: i64) -> PyResult<(Option<usize>, u64)> {
    let samples = samples
        .map(|n| {
            usize::try_from(n)
                .map_err(|_| input_error(format!("--samples {n}: must be a count of at least 2")))
        })
        .transpose()?;
    let seed = u64::try_from(seed)
        .map_err(|_| input_error(format!("--seed {seed}: must be a count (0 or more)")))?;
    Ok((samples, seed))
}

fn opt_text(v: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<String>> {
    v.filter(|x| !x.is_none())
        .map(|x| text_of(x, name))
        .transpose()
}

/// Whether `v` is a bool, Python's or numpy's.
fn is_bool(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyBool>()
        || v.get_type()
            .name()
            .is_ok_and(|n| n.to_str().is_ok_and(|n| n == "bool_" || n == "bool"))
}

/// A text as a TOML basic string: quotes, backslashes and every control character but
/// the tab escaped.
fn toml_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\t' => out.push('\t'),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A value as TOML, for an override (`key=<TOML>`): texts quoted, bools, integers and
/// floats as they are (numpy's too), and lists or tuples of them.
fn toml_of(v: &Bound<'_, PyAny>, key: &str) -> PyResult<String> {
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml_string(s.to_str()?));
    }
    if is_bool(v) {
        return Ok(if v.is_truthy()? { "true" } else { "false" }.to_owned());
    }
    if !v.is_instance_of::<PyFloat>()
        && v.hasattr("__index__")?
        && let Ok(i) = v.call_method0("__index__").and_then(|i| i.extract::<i64>())
    {
        return Ok(i.to_string());
    }
    if let Ok(x) = v.extract::<f64>() {
        return Ok(format!("{x:?}"));
    }
    if v.cast::<PyList>().is_ok() || v.cast::<pyo3::types::PyTuple>().is_ok() {
        let parts: PyResult<Vec<String>> = v
            .try_iter()?
            .map(|i| i.and_then(|i| toml_of(&i, key)))
            .collect();
        return Ok(format!("[{}]", parts?.join(", ")));
    }
    Err(input_error(format!(
        "{key}: a value must be a text, a number, a bool or a list of them, got {}",
        v.get_type().name()?
    )))
}

/// `{key: value}` as `--set` arguments.
fn overrides_of(values: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let Some(d) = values else {
        return Ok(Vec::new());
    };
    d.iter()
        .map(|(k, v)| {
            let key: String = k
                .extract()
                .map_err(|_| input_error("set: keys must be texts such as \"soil.a\""))?;
            if key.contains('=') || key.trim().is_empty() {
                return Err(input_error(format!(
                    "set: {key:?} is not a key: keys are dotted names such as \"soil.a\""
                )));
            }
            Ok(format!("{key}={}", toml_of(&v, &key)?))
        })
        .collect()
}

/// A JSON value as Python objects (integers as `int`, other numbers as `float`).
fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for i in items {
                list.append(to_py(py, i)?)?;
            }
            list.into_any()
        }
        Value::Object(m) => map_to_py(py, m)?.into_any(),
    })
}

fn map_to_py<'py>(py: Python<'py>, m: &Map<String, Value>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, x) in m {
        d.set_item(k, to_py(py, x)?)?;
    }
    Ok(d)
}

/// A copy of `d` that shares nothing mutable with it (dicts and lists copied, all the
/// way down).
fn deep_copy<'py>(d: &Bound<'py, PyDict>) -> PyResult<Bound<'py, PyDict>> {
    let out = d.copy()?;
    for (k, v) in d.iter() {
        if let Ok(inner) = v.cast::<PyDict>() {
            out.set_item(k, deep_copy(inner)?)?;
        } else if let Ok(items) = v.cast::<PyList>() {
            out.set_item(k, copy_list(items)?)?;
        }
    }
    Ok(out)
}

fn copy_list<'py>(items: &Bound<'py, PyList>) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(items.py());
    for v in items.iter() {
        if let Ok(inner) = v.cast::<PyDict>() {
            out.append(deep_copy(inner)?)?;
        } else if let Ok(l) = v.cast::<PyList>() {
            out.append(copy_list(l)?)?;
        } else {
            out.append(v)?;
        }
    }
    Ok(out)
}

/// Replaces `inputs.command_line` (the process's argv, meaningless here) with the call.
fn mark_call(d: &Bound<'_, PyDict>, call: &[String]) -> PyResult<()> {
    if let Some(inputs) = d.get_item("inputs")?
        && let Ok(inputs) = inputs.cast::<PyDict>()
    {
        inputs.set_item("command_line", call.to_vec())?;
    }
    Ok(())
}

/// How the call reads, for `inputs.command_line`: `["tracksteer (Python)", "steady",
/// "left=5", ...]`.
fn call_words(what: &str, args: &[(&str, Option<String>)]) -> Vec<String> {
    let mut v = vec!["tracksteer (Python)".to_owned(), what.to_owned()];
    v.extend(
        args.iter()
            .filter_map(|(k, x)| x.as_ref().map(|x| format!("{k}={x}"))),
    );
    v
}

/// Rows of cells as columns: numbers (and `null`) as float64 arrays with NaN, flags as
/// bool arrays, texts as object arrays. A column's kind comes from every row's cell; a
/// row that is not `ok` (a sweep's point that did not converge) is NaN, `False` or `None`
/// in every column. Cells are matched by key, so rows may list them in any order.
fn columns<'py>(py: Python<'py>, rows: &[Point], out: &Bound<'py, PyDict>) -> PyResult<()> {
    let Some(first) = rows.first() else {
        return Ok(());
    };
    let np = py.import("numpy")?;
    for (j, (key, _)) in first.cells.iter().enumerate() {
        let lookup = |r: &Point| -> Option<Cell> {
            match r.cells.get(j) {
                Some((k, c)) if k == key => Some(c.clone()),
                _ => r
                    .cells
                    .iter()
                    .find(|(k, _)| k == key)
                    .map(|(_, c)| c.clone()),
            }
        };
        let all: Vec<Option<Cell>> = rows.iter().map(lookup).collect();
        let text = all.iter().any(|c| matches!(c, Some(Cell::Text(_))));
        let flag = !text && all.iter().all(|c| matches!(c, Some(Cell::Bool(_))));
        let cells: Vec<Option<&Cell>> = rows
            .iter()
            .zip(&all)
            .map(|(r, c)| c.as_ref().filter(|_| r.ok))
            .collect();
        if text {
            let list = PyList::empty(py);
            for c in &cells {
                match c {
                    Some(Cell::Text(s)) => list.append(s)?,
                    _ => list.append(py.None())?,
                }
            }
            let kw = PyDict::new(py);
            kw.set_item("dtype", "object")?;
            out.set_item(key, np.call_method("array", (list,), Some(&kw))?)?;
        } else if flag {
            let v: Vec<bool> = cells
                .iter()
                .map(|c| matches!(c, Some(Cell::Bool(true))))
                .collect();
            out.set_item(key, PyArray1::from_vec(py, v))?;
        } else {
            let v: Vec<f64> = cells
                .iter()
                .map(|c| match c {
                    Some(Cell::Number(x)) => *x,
                    Some(Cell::Bool(b)) => f64::from(u8::from(*b)),
                    _ => f64::NAN,
                })
                .collect();
            out.set_item(key, PyArray1::from_vec(py, v))?;
        }
    }
    Ok(())
}

/// One row of a sweep or a run: its flattened cells, and whether it is a result (a
/// converged state) or only keeps the columns' kinds.
struct Point {
    cells: Vec<(String, Cell)>,
    ok: bool,
}

/// A sweep's argument: one value for every point, or one per point.
enum Arg {
    One(Option<String>),
    Each(Vec<String>),
}

impl Arg {
    fn of(v: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Self> {
        let Some(v) = v.filter(|x| !x.is_none()) else {
            return Ok(Self::One(None));
        };
        if v.is_instance_of::<PyString>() || v.extract::<f64>().is_ok() {
            return Ok(Self::One(Some(text_of(v, name)?)));
        }
        if let Ok(a) = v.extract::<numpy::PyReadonlyArray1<'_, f64>>() {
            return Ok(Self::Each(
                a.as_array().iter().map(|x| format!("{x}")).collect(),
            ));
        }
        let items: Vec<Bound<'_, PyAny>> = v
            .try_iter()
            .map_err(|_| {
                input_error(format!(
                    "{name}: expected a value or a sequence of values, got {}",
                    v.get_type()
                        .name()
                        .map_or_else(|_| "?".into(), |n| n.to_string())
                ))
            })?
            .collect::<PyResult<_>>()?;
        Ok(Self::Each(
            items
                .iter()
                .map(|x| text_of(x, name))
                .collect::<PyResult<_>>()?,
        ))
    }

    fn len(&self) -> Option<usize> {
        match self {
            Self::One(_) => None,
            Self::Each(v) => Some(v.len()),
        }
    }

    fn at(&self, i: usize) -> Option<String> {
        match self {
            Self::One(v) => v.clone(),
            Self::Each(v) => v.get(i).cloned(),
        }
    }
}

/// A scene loaded and compiled once (`Model.from_scene`, `Model.from_toml`); every
/// method is a command of the CLI on it.
#[pyclass(frozen, module = "tracksteer")]
struct Model {
    inner: Arc<Loaded>,
    /// `inputs` with `drive: null` as Python objects, made once; each result gets a copy.
    inputs: PyOnceLock<Py<PyDict>>,
    /// The result's keys as Python strings, made once ([`PyFields`]).
    keys: Mutex<Keys>,
}

/// What a model is made again from: its scene's text, path and overrides.
type Parts = (String, PathBuf, Vec<String>);

/// Python strings of the result's keys.
type Keys = HashMap<&'static str, Py<PyString>>;

/// [`api::Fields`] straight into Python dicts (no JSON in between): the keys from the
/// model's cache, numbers as floats, counts as ints; the path of the first non-finite
/// number is kept, for the error the CLI would give.
struct PyFields<'py, 'a> {
    py: Python<'py>,
    dict: Bound<'py, PyDict>,
    keys: &'a mut Keys,
    path: &'a str,
    bad: &'a mut Option<String>,
    failed: &'a mut Option<PyErr>,
}

impl<'py> PyFields<'py, '_> {
    fn put(&mut self, key: &'static str, value: PyResult<Bound<'py, PyAny>>) {
        let py = self.py;
        let k = self
            .keys
            .entry(key)
            .or_insert_with(|| PyString::intern(py, key).unbind())
            .bind(py);
        if let Err(e) = value.and_then(|v| self.dict.set_item(k, v))
            && self.failed.is_none()
        {
            *self.failed = Some(e);
        }
    }
}

impl api::Fields for PyFields<'_, '_> {
    fn number(&mut self, key: &'static str, x: f64) {
        if !x.is_finite() && self.bad.is_none() {
            *self.bad = Some(if self.path.is_empty() {
                key.to_owned()
            } else {
                format!("{}.{key}", self.path)
            });
        }
        let v = PyFloat::new(self.py, x).into_any();
        self.put(key, Ok(v));
    }
    fn null(&mut self, key: &'static str) {
        let v = self.py.None().into_bound(self.py);
        self.put(key, Ok(v));
    }
    fn text(&mut self, key: &'static str, s: &str) {
        let v = PyString::new(self.py, s).into_any();
        self.put(key, Ok(v));
    }
    fn flag(&mut self, key: &'static str, b: bool) {
        let v = PyBool::new(self.py, b).to_owned().into_any();
        self.put(key, Ok(v));
    }
    fn count(&mut self, key: &'static str, n: u64) {
        let v = n
            .into_pyobject(self.py)
            .map(Bound::into_any)
            .map_err(PyErr::from);
        self.put(key, v);
    }
    fn json(&mut self, key: &'static str, v: Value) {
        if self.bad.is_none() {
            let at = if self.path.is_empty() {
                key.to_owned()
            } else {
                format!("{}.{key}", self.path)
            };
            *self.bad = api::non_finite_at(&v, &at);
        }
        let v = to_py(self.py, &v);
        self.put(key, v);
    }
    fn object(&mut self, key: &'static str, fill: &mut dyn FnMut(&mut dyn api::Fields)) {
        let path = if self.path.is_empty() {
            key.to_owned()
        } else {
            format!("{}.{key}", self.path)
        };
        let mut child = PyFields {
            py: self.py,
            dict: PyDict::new(self.py),
            keys: &mut *self.keys,
            path: &path,
            bad: &mut *self.bad,
            failed: &mut *self.failed,
        };
        fill(&mut child);
        let d = child.dict.into_any();
        self.put(key, Ok(d));
    }
}

impl Model {
    fn load(
        py: Python<'_>,
        f: impl FnOnce() -> Result<Loaded, api::Error> + Send,
    ) -> PyResult<Self> {
        let loaded = py.detach(f).map_err(|e| api_error(py, &e))?;
        Ok(Self {
            inner: Arc::new(loaded),
            inputs: PyOnceLock::new(),
            keys: Mutex::new(HashMap::new()),
        })
    }

    /// A result's `inputs`: the scene's (made once) with `drive` and the call.
    fn inputs_with<'py>(
        &self,
        py: Python<'py>,
        drive: &Value,
        call: Vec<String>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let base = self.inputs.get_or_try_init(py, || {
            let Value::Object(m) = self.inner.inputs() else {
                return Err(PyRuntimeError::new_err("inputs: not an object"));
            };
            map_to_py(py, m).map(Bound::unbind)
        })?;
        let d = deep_copy(base.bind(py))?;
        d.set_item("drive", to_py(py, drive)?)?;
        d.set_item("command_line", call)?;
        Ok(d)
    }

    /// The steady options of one call; `left` and `right` together make `--tracks`.
    #[expect(
        clippy::too_many_arguments,
        reason = "the keyword arguments of `steady`"
    )]
    fn steady_options(
        left: Option<String>,
        right: Option<String>,
        radius: Option<String>,
        speed: Option<String>,
        turn: Option<String>,
        ratio: Option<String>,
        samples: Option<i64>,
        seed: i64,
    ) -> PyResult<api::SteadyOptions> {
        let tracks = match (left, right) {
            (Some(l), Some(r)) => Some(format!("{l},{r}")),
            (None, None) => None,
            _ => {
                return Err(input_error(
                    "left= and right= go together (the two track speeds)",
                ));
            }
        };
        let (samples, seed) = sampling(samples, seed)?;
        Ok(api::SteadyOptions {
            tracks,
            radius,
            ratio,
            speed,
            turn,
            samples,
            seed,
        })
    }
}

#[pymethods]
impl Model {
    /// Reads the scene file at `path` (TOML) with `set` overrides, `{"section.key":
    /// value}` as in the file (texts with units, numbers SI). Raises `InputError` with the
    /// file, line and key of what is wrong.
    #[staticmethod]
    #[pyo3(signature = (path, set = None))]
    fn from_scene(
        py: Python<'_>,
        path: PathBuf,
        set: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let overrides = overrides_of(set)?;
        Self::load(py, move || Loaded::from_file(&path, overrides))
    }

    /// A scene from TOML `text`, read as if from `path` (default `<text>.toml` in the
    /// working folder: relative `use` and data files start from its folder).
    #[staticmethod]
    #[pyo3(signature = (text, set = None, path = None))]
    fn from_toml(
        py: Python<'_>,
        text: String,
        set: Option<&Bound<'_, PyDict>>,
        path: Option<PathBuf>,
    ) -> PyResult<Self> {
        let overrides = overrides_of(set)?;
        let path = path.unwrap_or_else(|| PathBuf::from("<text>.toml"));
        Self::load(py, move || Loaded::from_text(text, &path, overrides))
    }

    /// A new model with `values` overriding this one's (`{"soil.a": "7 psi"}`; later
    /// overrides win).
    fn with_values(&self, py: Python<'_>, values: &Bound<'_, PyDict>) -> PyResult<Self> {
        let more = overrides_of(Some(values))?;
        let inner = Arc::clone(&self.inner);
        Self::load(py, move || inner.with_values(&more))
    }

    /// The registry parameter `key` as the model uses it: a float (SI), a text (a choice)
    /// or a bool (a flag).
    fn get<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let p = self.inner.compiled.model.parameters();
        if let Some(e) = registry::param(key) {
            return Ok(PyFloat::new(py, (e.get)(&p)).into_any());
        }
        if let Some(c) = CHOICES.iter().find(|c| c.key == key) {
            return Ok(PyString::new(py, (c.get)(&p)).into_any());
        }
        if let Some(f) = FLAGS.iter().find(|f| f.key == key) {
            return Ok(PyBool::new(py, (f.get)(&p)).to_owned().into_any());
        }
        let keys: Vec<&str> = PARAMS
            .iter()
            .map(|e| e.key)
            .chain(CHOICES.iter().map(|c| c.key))
            .chain(FLAGS.iter().map(|f| f.key))
            .collect();
        Err(input_error(format!(
            "{key}: not a registry parameter; the keys are {}",
            keys.join(", ")
        )))
    }

    /// The scene's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.scene.spec.name.clone()
    }

    /// The overrides applied, as `--set` arguments.
    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.inner.overrides.clone()
    }

    /// A model made again from its scene's text, path and overrides (for pickling).
    #[staticmethod]
    fn _restore(
        py: Python<'_>,
        text: String,
        path: PathBuf,
        overrides: Vec<String>,
    ) -> PyResult<Self> {
        Self::load(py, move || Loaded::from_text(text, &path, overrides))
    }

    /// Pickles as the scene's text, path and overrides: a worker process compiles it again.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Parts)> {
        let restore = py.get_type::<Self>().getattr("_restore")?;
        let (text, path, overrides) = self.inner.parts();
        Ok((
            restore,
            (text.to_owned(), path.to_path_buf(), overrides.to_vec()),
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?} from {:?}{})",
            self.inner.scene.spec.name,
            self.inner.scene.origin.file,
            if self.inner.overrides.is_empty() {
                String::new()
            } else {
                format!(", set {:?}", self.inner.overrides)
            }
        )
    }

    /// For benchmarks (`python/benches/`): the median time of `n` bare Rust steady solves
    /// (`tracksteer::model::steady::solve`, no options parsed and no result made) at track
    /// speeds `left`, `right` (m/s), s. The overhead of `Model.steady` is its own time
    /// less this.
    fn _time_solve(&self, py: Python<'_>, left: f64, right: f64, n: usize) -> f64 {
        let model = &self.inner.compiled.model;
        let drive = tracksteer::model::steady::SteadyDrive::Tracks { left, right };
        py.detach(|| {
            let mut times: Vec<f64> = (0..n.max(1))
                .map(|_| {
                    let t = std::time::Instant::now();
                    let r = tracksteer::model::steady::solve(model, &drive, None);
                    let dt = t.elapsed().as_secs_f64();
                    std::hint::black_box(r.is_ok());
                    dt
                })
                .collect();
            times.sort_by(f64::total_cmp);
            times[times.len() / 2]
        })
    }

    /// One steady state, as `steady --json` prints it: by track speeds (`left`, `right`,
    /// m/s), by `radius` (m) and `speed` (m/s) with `turn`, or by steering `ratio` with
    /// `speed` and `turn`; neither: the scene's drive. `samples`/`seed`: the Monte Carlo
    /// band over the scene's `[uncertainty]`. Raises `NotConverged` (its `.state` the best
    /// state) when Newton fails.
    #[pyo3(signature = (*, left = None, right = None, radius = None, speed = None, turn = None, ratio = None, samples = None, seed = 1))]
    #[expect(
        clippy::too_many_arguments,
        reason = "the keyword arguments of `steady`"
    )]
    fn steady<'py>(
        &self,
        py: Python<'py>,
        left: Option<&Bound<'py, PyAny>>,
        right: Option<&Bound<'py, PyAny>>,
        radius: Option<&Bound<'py, PyAny>>,
        speed: Option<&Bound<'py, PyAny>>,
        turn: Option<String>,
        ratio: Option<&Bound<'py, PyAny>>,
        samples: Option<i64>,
        seed: i64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let texts = [
            opt_text(left, "left")?,
            opt_text(right, "right")?,
            opt_text(radius, "radius")?,
            opt_text(speed, "speed")?,
            turn,
            opt_text(ratio, "ratio")?,
        ];
        let names = ["left", "right", "radius", "speed", "turn", "ratio"];
        let mut words: Vec<(&str, Option<String>)> =
            names.iter().copied().zip(texts.iter().cloned()).collect();
        words.push(("samples", samples.map(|n| n.to_string())));
        let call = call_words("steady", &words);
        let [left, right, radius, speed, turn, ratio] = texts;
        let options = Self::steady_options(left, right, radius, speed, turn, ratio, samples, seed)?;
        let inner = &self.inner;
        let run = py
            .detach(|| inner.steady_run(&options))
            .map_err(|e| api_error(py, &e))?;
        let (mut bad, mut failed) = (None, None);
        let d = {
            // Locked with the thread detached while it waits, so that a thread holding the
            // lock can always take the interpreter back.
            let mut keys = self
                .keys
                .lock_py_attached(py)
                .map_err(|_| PyRuntimeError::new_err("steady: the key cache was poisoned"))?;
            let mut out = PyFields {
                py,
                dict: PyDict::new(py),
                keys: &mut keys,
                path: "",
                bad: &mut bad,
                failed: &mut failed,
            };
            run.fields(inner, &mut out);
            out.dict
        };
        if let Some(e) = failed {
            return Err(e);
        }
        if let Some(path) = bad {
            return Err(api_error(py, &api::not_finite(&path)));
        }
        d.set_item("inputs", self.inputs_with(py, &run.drive(), call)?)?;
        if run.outcome() == Outcome::NotConverged {
            return Err(not_converged(py, run.failure(), d.into_any()));
        }
        Ok(d)
    }

    /// Steady states over arrays: each argument of `steady` a value or a sequence (numpy
    /// arrays of SI numbers, or lists of values), all sequences of one length. A dict of
    /// numpy arrays keyed like `steady --csv`'s columns (plus the boolean `converged`):
    /// NaN (or `None` in text columns) where a point did not converge. Solved in parallel
    /// on all cores with the GIL released; bad input in any point raises `InputError`
    /// naming the point.
    #[pyo3(signature = (*, left = None, right = None, radius = None, speed = None, turn = None, ratio = None))]
    #[expect(
        clippy::too_many_arguments,
        reason = "the keyword arguments of `steady`"
    )]
    fn steady_sweep<'py>(
        &self,
        py: Python<'py>,
        left: Option<&Bound<'py, PyAny>>,
        right: Option<&Bound<'py, PyAny>>,
        radius: Option<&Bound<'py, PyAny>>,
        speed: Option<&Bound<'py, PyAny>>,
        turn: Option<&Bound<'py, PyAny>>,
        ratio: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let args = [
            ("left", Arg::of(left, "left")?),
            ("right", Arg::of(right, "right")?),
            ("radius", Arg::of(radius, "radius")?),
            ("speed", Arg::of(speed, "speed")?),
            ("turn", Arg::of(turn, "turn")?),
            ("ratio", Arg::of(ratio, "ratio")?),
        ];
        let mut n = None;
        for (name, a) in &args {
            if let Some(k) = a.len() {
                match n {
                    None => n = Some((k, *name)),
                    Some((m, first)) if m != k => {
                        return Err(input_error(format!(
                            "steady_sweep: {name} has {k} values and {first} {m}; sequences must have one length"
                        )));
                    }
                    _ => {}
                }
            }
        }
        let n = n.map_or(1, |(k, _)| k);
        if n == 0 {
            return Err(input_error(
                "steady_sweep: no points (every sequence is empty)",
            ));
        }
        if n > MAX_SWEEP {
            return Err(input_error(format!(
                "steady_sweep: {n} points; at most {MAX_SWEEP}"
            )));
        }
        let opts: Vec<api::SteadyOptions> = (0..n)
            .map(|i| {
                let at = |k: usize| args[k].1.at(i);
                Self::steady_options(at(0), at(1), at(2), at(3), at(4), at(5), None, 1)
            })
            .collect::<PyResult<_>>()?;
        let inner = &self.inner;
        let first = ["converged", "iterations", "residual"];
        let rows: Vec<Result<Point, api::Error>> = py.detach(|| {
            opts.par_iter()
                .map(|o| {
                    inner.steady_row(o).map(|(m, outcome)| Point {
                        cells: api::flatten(&m, &first),
                        ok: outcome == Outcome::Done,
                    })
                })
                .collect()
        });
        let mut points = Vec::with_capacity(n);
        for (i, r) in rows.into_iter().enumerate() {
            match r {
                Ok(p) => points.push(p),
                Err(e) => {
                    // Every point's options are checked the same way, so an error is the
                    // input's (a radius out of range), never a failed solve.
                    return Err(if e.unsolved {
                        not_converged(
                            py,
                            format!("point {i}: {}", e.message),
                            py.None().into_bound(py),
                        )
                    } else {
                        input_error(format!("point {i}: {}", e.message))
                    });
                }
            }
        }
        let out = PyDict::new(py);
        columns(py, &points, &out)?;
        out.set_item(
            "converged",
            PyArray1::from_vec(py, points.iter().map(|p| p.ok).collect::<Vec<bool>>()),
        )?;
        Ok(out)
    }

    /// The speed limit on `radius` (m; or a steering `ratio`) turning `turn`, as
    /// `limit --json`'s `limits[0]`; a list of radii (or ratios) gives the list `limits`,
    /// and so does neither (the scene's `run.radii`, else its drive's radius or ratio).
    /// `power` (W) replaces the vehicle's sprocket power; `start_speed`, `step`,
    /// `max_speed` (m/s) and `elasticity_limit` set the search; `samples`/`seed` add the
    /// uncertainty block. Raises `NotConverged` (`.state` the row) when a search fails.
    #[pyo3(signature = (*, radius = None, ratio = None, turn = None, power = None, start_speed = None, step = None, max_speed = None, elasticity_limit = None, samples = None, seed = 1))]
    #[expect(
        clippy::too_many_arguments,
        reason = "the keyword arguments of `limit`"
    )]
    fn limit<'py>(
        &self,
        py: Python<'py>,
        radius: Option<&Bound<'py, PyAny>>,
        ratio: Option<&Bound<'py, PyAny>>,
        turn: Option<String>,
        power: Option<&Bound<'py, PyAny>>,
        start_speed: Option<&Bound<'py, PyAny>>,
        step: Option<&Bound<'py, PyAny>>,
        max_speed: Option<&Bound<'py, PyAny>>,
        elasticity_limit: Option<f64>,
        samples: Option<i64>,
        seed: i64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let list_of =
            |v: Option<&Bound<'py, PyAny>>, name: &str| -> PyResult<(Option<String>, bool)> {
                match Arg::of(v, name)? {
                    Arg::One(t) => Ok((t, false)),
                    Arg::Each(items) => Ok((Some(items.join(",")), true)),
                }
            };
        let (samples, seed) = sampling(samples, seed)?;
        let (radius, many_r) = list_of(radius, "radius")?;
        let (ratio, many_e) = list_of(ratio, "ratio")?;
        let o = api::LimitOptions {
            radius,
            ratio,
            turn,
            power: opt_text(power, "power")?,
            start_speed: opt_text(start_speed, "start_speed")?,
            step: opt_text(step, "step")?,
            max_speed: opt_text(max_speed, "max_speed")?,
            elasticity_limit,
            samples,
            seed,
        };
        let inner = &self.inner;
        let (v, outcome) = py
            .detach(|| inner.limit(&o))
            .map_err(|e| api_error(py, &e))?;
        let rows = v
            .get("limits")
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default();
        let neither = o.radius.is_none() && o.ratio.is_none();
        let result = if many_r || many_e || neither || rows.len() != 1 {
            to_py(py, &Value::Array(rows.clone()))?
        } else {
            match rows.first() {
                Some(r) => to_py(py, r)?,
                None => return Err(PyRuntimeError::new_err("limit: no row")),
            }
        };
        if outcome == Outcome::NotConverged {
            let failed = rows
                .iter()
                .find(|r| r.get("converged") != Some(&Value::Bool(true)))
                .and_then(|r| r.get("error").and_then(Value::as_str))
                .map_or_else(
                    || {
                        "a speed-limit search (or every sample of its band) did not converge"
                            .to_owned()
                    },
                    str::to_owned,
                );
            return Err(not_converged(py, failed, result));
        }
        Ok(result)
    }

    /// A transient run of the scene's drive for `duration` (s) with output every
    /// 1/`rate` (Hz), as `simulate --json` prints it: the samples as numpy arrays keyed
    /// like `simulate --csv`'s columns (`time`, `x`, `tracks.left.power`, ...), beside
    /// `summary`, `inputs`, `steps` and the other keys. Raises `NotConverged` (`.state` the
    /// run so far) when the run stops early.
    #[pyo3(signature = (*, duration = None, rate = None, rtol = None, samples = None, seed = 1))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        duration: Option<&Bound<'py, PyAny>>,
        rate: Option<&Bound<'py, PyAny>>,
        rtol: Option<f64>,
        samples: Option<i64>,
        seed: i64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (samples, seed) = sampling(samples, seed)?;
        let o = api::SimulateOptions {
            duration: opt_text(duration, "duration")?,
            rate: opt_text(rate, "rate")?,
            rtol,
            samples,
            seed,
        };
        let call = call_words(
            "simulate",
            &[
                ("duration", o.duration.clone()),
                ("rate", o.rate.clone()),
                ("rtol", rtol.map(|r| format!("{r}"))),
                ("samples", samples.map(|n| n.to_string())),
            ],
        );
        let inner = &self.inner;
        let (run, rows) = py
            .detach(|| {
                inner.simulate(&o).map(|run| {
                    let rows: Vec<Point> = run
                        .samples
                        .iter()
                        .filter_map(Value::as_object)
                        .map(|m| Point {
                            cells: api::flatten(m, &["time", "x", "y", "psi"]),
                            ok: true,
                        })
                        .collect();
                    (run, rows)
                })
            })
            .map_err(|e| api_error(py, &e))?;
        let d = map_to_py(py, &run.head)?;
        mark_call(&d, &call)?;
        columns(py, &rows, &d)?;
        if run.outcome == Outcome::NotConverged {
            let msg = run
                .head
                .get("error")
                .and_then(Value::as_str)
                .unwrap_or("the run stopped early")
                .to_owned();
            return Err(not_converged(py, msg, d.into_any()));
        }
        Ok(d)
    }
}

/// The registry: every parameter a scene, `set` or `with_values` can set, with its
/// symbol, SI unit, valid range and meaning.
#[pyfunction]
fn parameters(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let blank = registry::Parameters::blank();
    let list = PyList::empty(py);
    for e in &PARAMS {
        let d = PyDict::new(py);
        d.set_item("key", e.key)?;
        d.set_item("symbol", e.symbol)?;
        d.set_item("label", e.label)?;
        d.set_item("unit", e.dimension.si_unit())?;
        d.set_item("range", e.requirement(&blank))?;
        d.set_item("basis", e.range.basis)?;
        d.set_item("equation", e.equation)?;
        d.set_item("description", e.description)?;
        d.set_item(
            "kind",
            match e.kind {
                registry::Kind::Real => "real",
                registry::Kind::Integer => "integer",
            },
        )?;
        list.append(d)?;
    }
    for c in &CHOICES {
        let d = PyDict::new(py);
        d.set_item("key", c.key)?;
        d.set_item("symbol", "")?;
        d.set_item("label", c.label)?;
        d.set_item("unit", "")?;
        d.set_item("range", format!("one of {}", c.values.join(", ")))?;
        d.set_item("basis", "")?;
        d.set_item("equation", c.equation)?;
        d.set_item("description", c.description)?;
        d.set_item("kind", "choice")?;
        list.append(d)?;
    }
    for f in &FLAGS {
        let d = PyDict::new(py);
        d.set_item("key", f.key)?;
        d.set_item("symbol", "")?;
        d.set_item("label", f.label)?;
        d.set_item("unit", "")?;
        d.set_item("range", "true or false")?;
        d.set_item("basis", "")?;
        d.set_item("equation", f.equation)?;
        d.set_item("description", f.description)?;
        d.set_item("kind", "flag")?;
        list.append(d)?;
    }
    Ok(list)
}

#[pymodule]
fn _tracksteer(m: &Bound<'_, PyModule>) -> PyResult<()> {
    api::quiet(true);
    m.add_class::<Model>()?;
    m.add_function(wrap_pyfunction!(parameters, m)?)?;
    m.add("InputError", m.py().get_type::<InputError>())?;
    m.add("NotConverged", m.py().get_type::<NotConverged>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
