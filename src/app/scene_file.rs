//! The current setup as a scene file: [`spec_of`] builds a [`SceneSpec`] from the
//! simulation (the model's vehicle, soil, ground and options as changed in the sandbox, the
//! drive controls as the steady drive, or a transient scene's own histories while they
//! still drive the run), [`save`] writes it through the scene module's writer
//! ([`Scene::to_toml`], which round-trips).
//!
//! Values keep the unit they were written in: a value the sandbox did not change keeps its
//! text (`"105 in"`), a changed one is written in the same unit (`"110 in"`), or in SI
//! when the original was a plain number. Relative data-file paths of a transient drive are
//! rewritten for the new file's folder.

use std::path::{Path, PathBuf};

use super::command::Control;
use super::sim::Sim;
use crate::model::registry::{self, Absent, Kind, Param};
use crate::model::{Model, Parameters};
use crate::scene::spec::{DriveMode, DriveSpec, SceneSpec, Value};
use crate::scene::{Quantity, Scene, SceneError};
use crate::units::{self, Dimension};

/// `si` as a quantity: `old` itself when it already says `si` (exactly), else `si` in the
/// unit `old` was written in (SI number when `old` is a plain number or has no unit).
fn quantity(old: Option<&Quantity>, si: f64, dim: Dimension) -> Quantity {
    if let Some(q) = old
        && q.si(dim).is_ok_and(|v| v == si)
    {
        return q.clone();
    }
    if let Some(Quantity::Text(t)) = old
        && let Some(unit) = unit_of(t)
        && let Ok(text) = units::format_quantity(si, dim, unit)
    {
        return Quantity::Text(text);
    }
    Quantity::Number(si)
}

/// The unit part of `"105 in"` (after the number), if any.
fn unit_of(text: &str) -> Option<&str> {
    let t = text.trim();
    let start = t
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || ((c == '-' || c == '+')
                    && (i == 0 || t[..i].ends_with('e') || t[..i].ends_with('E')))
                || ((c == 'e' || c == 'E')
                    && t[i + 1..]
                        .starts_with(|d: char| d.is_ascii_digit() || d == '-' || d == '+')))
        })
        .map(|(i, _)| i)?;
    let unit = t[start..].trim();
    (!unit.is_empty()).then_some(unit)
}

/// An optional quantity: absent stays absent when the model holds the default `absent`.
fn optional(old: Option<&Quantity>, si: f64, dim: Dimension, absent: f64) -> Option<Quantity> {
    if old.is_none() && si == absent {
        None
    } else {
        Some(quantity(old, si, dim))
    }
}

/// What to write for parameter `e` whose value in the model is `p`'s, given what the
/// scene wrote (`old`): unchanged text stays, a changed value keeps its unit, a default
/// that was not written stays unwritten.
fn param_value(e: &Param, old: Option<&Value>, p: &Parameters) -> Option<Value> {
    let old_q = old.and_then(Value::quantity);
    if e.is_auto(p) {
        return old.map(|_| Value::Quantity(Quantity::from("auto")));
    }
    let x = (e.get)(p);
    if e.kind == Kind::Integer {
        let default = matches!(e.absent, Absent::Default(d) if d == x);
        return (old.is_some() || !default).then_some(Value::Integer(x as i64));
    }
    let q = match e.absent {
        Absent::Required => Some(quantity(old_q, x, e.dimension)),
        Absent::Default(d) => optional(old_q, x, e.dimension, d),
        Absent::Auto(a) => Some(quantity(
            old_q.filter(|q| !q.is_word(a.word)),
            x,
            e.dimension,
        )),
    };
    q.map(Value::Quantity)
}

/// `base` with the model's parameters written over it (every registry entry).
fn with_model(base: &SceneSpec, m: &Model) -> SceneSpec {
    let mut s = base.clone();
    let p = m.parameters();
    for e in &registry::PARAMS {
        let v = param_value(e, base.value(e.key), &p);
        s.put(e.key, v);
    }
    for c in &registry::CHOICES {
        let w = (c.get)(&p);
        if base.value(c.key).is_some() || c.values.first() != Some(&w) {
            s.put(c.key, Some(Value::Word(w)));
        }
    }
    for f in &registry::FLAGS {
        let b = (f.get)(&p);
        if base.value(f.key).is_some() || b != f.default {
            s.put(f.key, Some(Value::Flag(b)));
        }
    }
    s
}

/// A steady drive section for the controls, keeping `old`'s units and its `source`.
fn drive_of(old: &DriveSpec, control: Control) -> DriveSpec {
    use Dimension as D;
    let mut d = DriveSpec {
        mode: DriveMode::Tracks,
        left: None,
        right: None,
        radius: None,
        ratio: None,
        speed: None,
        turn: None,
        table: None,
        outer: None,
        period: None,
        period_range: None,
        period_basis: None,
        units: None,
        file: None,
        ramp: None,
        duration: None,
        initial_speed: None,
        source: old.source.clone(),
        measured: None,
        steps: None,
    };
    // A speed in the unit the scene used for its speeds (m/s when it gave none).
    let unit_q = old
        .left
        .clone()
        .or_else(|| old.speed.clone())
        .unwrap_or_else(|| Quantity::from("0 m/s"));
    let speed = |si: f64| Some(quantity(Some(&unit_q), si, D::Speed));
    match control {
        Control::Tracks { left, right } => {
            d.left = speed(left);
            d.right = speed(right);
            // A constant-speed scene keeps its run length and start (used by `simulate`).
            if old.mode == DriveMode::Tracks {
                d.duration.clone_from(&old.duration);
                d.initial_speed.clone_from(&old.initial_speed);
            }
        }
        Control::Ratio {
            ratio,
            speed: v,
            turn,
        } => {
            d.mode = DriveMode::Ratio;
            d.ratio = Some(quantity(old.ratio.as_ref(), ratio, D::Dimensionless));
            d.speed = speed(v);
            d.turn = Some(turn);
        }
        Control::Radius {
            radius,
            speed: v,
            turn,
        } => {
            d.mode = DriveMode::Radius;
            d.radius = Some(quantity(old.radius.as_ref(), radius, D::Length));
            d.speed = speed(v);
            d.turn = Some(turn);
        }
    }
    d
}

/// `rel` (relative to `from`) as a path usable from `to`: unchanged when the folders
/// agree, else absolute.
fn rebase(rel: &str, from: &Path, to: &Path) -> String {
    let p = Path::new(rel);
    if p.is_absolute() || same_dir(from, to) {
        return rel.to_owned();
    }
    let abs = from.join(p);
    std::fs::canonicalize(&abs)
        .unwrap_or(abs)
        .display()
        .to_string()
}

fn same_dir(a: &Path, b: &Path) -> bool {
    let norm = |p: &Path| {
        let p = if p.as_os_str().is_empty() {
            Path::new(".")
        } else {
            p
        };
        std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf())
    };
    norm(a) == norm(b)
}

/// Whether the scene's own transient drive (its histories) still drives the run.
#[must_use]
pub fn scene_drive_active(sim: &Sim) -> bool {
    sim.transient().scene_drive
        && matches!(
            &sim.scene().spec.drive.mode,
            DriveMode::Fourier | DriveMode::Csv | DriveMode::Steps
        )
}

/// The current setup as a scene spec, for a file in the folder `dir` (data-file paths are
/// rewritten for it).
#[must_use]
pub fn spec_of(sim: &Sim, dir: &Path) -> SceneSpec {
    let base = &sim.scene().spec;
    let mut s = with_model(base, sim.model());
    let model_unchanged = s.vehicle == base.vehicle
        && s.soil == base.soil
        && s.ground == base.ground
        && s.solver == base.solver;
    if scene_drive_active(sim) {
        let d = &mut s.drive;
        if let Some(t) = &d.table {
            d.table = Some(rebase(t, &sim.scene().base_dir, dir));
        }
        if let Some(f) = &d.file {
            d.file = Some(rebase(f, &sim.scene().base_dir, dir));
        }
    } else if !(model_unchanged
        && sim.control() == sim.scene_control()
        && matches!(
            base.drive.mode,
            DriveMode::Tracks | DriveMode::Radius | DriveMode::Ratio
        ))
    {
        // A scene's own steady drive is kept while neither the model nor the controls
        // changed (its text and units stay as written); otherwise the controls are written.
        s.drive = drive_of(&base.drive, sim.control());
    }
    s
}

/// The dotted keys whose values differ between two specs (for the file's header and the
/// unsaved-changes marker).
#[must_use]
pub fn changed_keys(old: &SceneSpec, new: &SceneSpec) -> Vec<String> {
    let flat = |s: &SceneSpec| -> Vec<(String, String)> {
        let Ok(toml::Value::Table(t)) = toml::Value::try_from(s) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for (k, v) in &t {
            match v {
                toml::Value::Table(sub) => {
                    for (k2, v2) in sub {
                        out.push((format!("{k}.{k2}"), v2.to_string()));
                    }
                }
                _ => out.push((k.clone(), v.to_string())),
            }
        }
        out
    };
    let (a, b) = (flat(old), flat(new));
    let mut keys: Vec<String> = b
        .iter()
        .filter(|kv| !a.contains(kv))
        .map(|(k, _)| k.clone())
        .chain(
            a.iter()
                .filter(|(k, _)| !b.iter().any(|(k2, _)| k2 == k))
                .map(|(k, _)| k.clone()),
        )
        .collect();
    keys.sort();
    keys.dedup();
    keys
}

/// The keys changed in the sandbox since the scene was loaded or saved (empty: nothing to
/// save).
#[must_use]
pub fn unsaved(sim: &Sim) -> Vec<String> {
    changed_keys(&sim.scene().spec, &spec_of(sim, &sim.scene().base_dir))
}

/// Why the setup was not saved.
#[derive(Debug, thiserror::Error)]
pub enum SaveError {
    /// The scene writer failed (not expected).
    #[error("not saved: {0}")]
    Writer(SceneError),
    /// The written text would not read back as a scene (not expected).
    #[error("not saved: the written scene would not read back: {0}")]
    ReadBack(SceneError),
    /// The file cannot be written.
    #[error("not saved: cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// Why not.
        source: std::io::Error,
    },
}

/// The current setup as scene text for the file `path`, with a provenance header (where
/// it was saved from and what changed).
///
/// # Errors
/// The scene writer's error.
pub fn text_of(sim: &Sim, path: &Path) -> Result<String, SaveError> {
    let dir = path.parent().unwrap_or(Path::new(""));
    let spec = spec_of(sim, dir);
    let changed = changed_keys(&sim.scene().spec, &spec);
    let scene = Scene::from_spec(spec, &path.display().to_string(), dir);
    let body = scene.to_toml().map_err(SaveError::Writer)?;
    let changed = if changed.is_empty() {
        "nothing".to_owned()
    } else {
        changed.join(", ")
    };
    Ok(format!(
        "# Saved from the tracksteer sandbox; based on {} (comments there are not kept).\n# Changed in the sandbox: {changed}.\n{body}",
        sim.scene_path().display()
    ))
}

/// Writes the current setup to `path` and makes it the scene the sandbox compares with
/// (and watches). The file is checked by reading it back before the sandbox switches.
///
/// # Errors
/// The file cannot be written, or (not expected) does not read back; naming the file.
pub fn save(sim: &mut Sim, path: &Path) -> Result<PathBuf, SaveError> {
    let text = text_of(sim, path)?;
    let back = Scene::parse(&text, path, &[]).map_err(SaveError::ReadBack)?;
    std::fs::write(path, &text).map_err(|source| SaveError::Write {
        path: path.to_path_buf(),
        source,
    })?;
    let active = scene_drive_active(sim);
    sim.saved_as(back, path.to_path_buf(), active);
    Ok(path.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_changed_value_keeps_its_unit_and_an_unchanged_one_its_text() {
        let old = Quantity::from("105 in");
        let si = 105.0 * 0.0254;
        assert_eq!(quantity(Some(&old), si, Dimension::Length), old);
        let new = quantity(Some(&old), 110.0 * 0.0254, Dimension::Length);
        assert_eq!(new, Quantity::from("110 in"));
        assert_eq!(
            quantity(Some(&Quantity::Number(0.08)), 0.1, Dimension::Dimensionless),
            Quantity::Number(0.1)
        );
        assert_eq!(unit_of("1e-4 m/s"), Some("m/s"));
        assert_eq!(unit_of("64ft"), Some("ft"));
        assert_eq!(unit_of("0.09 1/psi"), Some("1/psi"));
        assert_eq!(unit_of("12"), None);
    }
}
