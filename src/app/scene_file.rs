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
use crate::units::{self, Dimension, System};

/// `si` as a quantity: `old` itself when it already says `si` (exactly), else `si` in the
/// unit `old` was written in (SI number when `old` is a plain number or has no unit).
/// `edited`: the system of units shown when the value was edited in the sandbox (issue
/// 28): a unit of the other system gives way to that system's display unit ("64 ft"
/// typed over `radius = 19.5`, "20 ft/s" over `"6 m/s"`); a unit of that system, or of
/// neither ("deg", "s"), stays; a plain number stays plain in SI.
fn quantity(old: Option<&Quantity>, si: f64, dim: Dimension, edited: Option<System>) -> Quantity {
    if let Some(q) = old
        && q.si(dim).is_ok_and(|v| v == si)
    {
        return q.clone();
    }
    let old_unit = match old {
        Some(Quantity::Text(t)) => unit_of(t),
        _ => None,
    };
    let unit = match (edited, old_unit) {
        (Some(sys), Some(u)) if units::system_of_unit(u).is_some_and(|s| s != sys) => {
            Some(sys.unit(dim))
        }
        (Some(System::Us), None) => Some(System::Us.unit(dim)),
        (_, u) => u,
    };
    if let Some(unit) = unit.filter(|u| !u.is_empty())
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
fn optional(
    old: Option<&Quantity>,
    si: f64,
    dim: Dimension,
    absent: f64,
    edited: Option<System>,
) -> Option<Quantity> {
    if old.is_none() && si == absent {
        None
    } else {
        Some(quantity(old, si, dim, edited))
    }
}

/// What to write for parameter `e` whose value in the model is `p`'s, given what the
/// scene wrote (`old`): unchanged text stays, a changed value keeps its unit, a default
/// that was not written stays unwritten; `edited` as for [`quantity`].
fn param_value(
    e: &Param,
    old: Option<&Value>,
    p: &Parameters,
    edited: Option<System>,
) -> Option<Value> {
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
        Absent::Required => Some(quantity(old_q, x, e.dimension, edited)),
        Absent::Default(d) => optional(old_q, x, e.dimension, d, edited),
        Absent::Auto(a) => Some(quantity(
            old_q.filter(|q| !q.is_word(a.word)),
            x,
            e.dimension,
            edited,
        )),
    };
    q.map(Value::Quantity)
}

/// `base` with the model's parameters written over it (every registry entry); `edited`
/// gives the system of units a key was edited in, if it was ([`Sim::edit_system`]).
fn with_model(base: &SceneSpec, m: &Model, edited: &dyn Fn(&str) -> Option<System>) -> SceneSpec {
    let mut s = base.clone();
    let p = m.parameters();
    for e in &registry::PARAMS {
        let v = param_value(e, base.value(e.key), &p, edited(e.key));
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

/// A steady drive section for the controls, keeping `old`'s units and its `source`;
/// `edited` as for [`with_model`].
fn drive_of(
    old: &DriveSpec,
    control: Control,
    edited: &dyn Fn(&str) -> Option<System>,
) -> DriveSpec {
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
    let speed = |key: &str, si: f64| Some(quantity(Some(&unit_q), si, D::Speed, edited(key)));
    match control {
        Control::Tracks { left, right } => {
            d.left = speed("drive.left", left);
            d.right = speed("drive.right", right);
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
            d.ratio = Some(quantity(old.ratio.as_ref(), ratio, D::Dimensionless, None));
            d.speed = speed("drive.speed", v);
            d.turn = Some(turn);
        }
        Control::Radius {
            radius,
            speed: v,
            turn,
        } => {
            d.mode = DriveMode::Radius;
            d.radius = Some(quantity(
                old.radius.as_ref(),
                radius,
                D::Length,
                edited("drive.radius"),
            ));
            d.speed = speed("drive.speed", v);
            d.turn = Some(turn);
        }
    }
    d
}

/// `rel` (relative to the folder `from`) as a path usable from the folder `to`: unchanged
/// when the folders agree or `rel` is absolute, else relative to `to` ("../scenes/x.csv");
/// absolute only when no relative path exists (another drive).
fn rebase(rel: &str, from: &Path, to: &Path) -> String {
    let p = Path::new(rel);
    if p.is_absolute() || same_dir(from, to) {
        return rel.to_owned();
    }
    let abs = absolute(&from.join(p));
    let base = absolute(to);
    relative(&abs, &base).map_or_else(
        || abs.display().to_string(),
        |r| r.to_string_lossy().replace('\\', "/"),
    )
}

fn same_dir(a: &Path, b: &Path) -> bool {
    absolute(a) == absolute(b)
}

/// `p` absolute and without `.` or `..` (canonical where it exists).
fn absolute(p: &Path) -> PathBuf {
    let p = if p.as_os_str().is_empty() {
        Path::new(".")
    } else {
        p
    };
    std::fs::canonicalize(p)
        .unwrap_or_else(|_| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()))
}

/// The path of `target` relative to the folder `base` (both absolute), if they share a root.
fn relative(target: &Path, base: &Path) -> Option<PathBuf> {
    let t: Vec<_> = target.components().collect();
    let b: Vec<_> = base.components().collect();
    if t.first() != b.first() {
        return None;
    }
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut out = PathBuf::new();
    for _ in common..b.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    Some(out)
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
    let mut picked = sim.scene().spec.clone();
    if let Some(v) = &sim.picks().vehicle {
        picked.vehicle = v.clone();
    }
    if let Some(s) = &sim.picks().soil {
        picked.soil = s.clone();
        // The picked soil's solver flag (off for a Mohr-Coulomb soil) is the model's now.
        picked.solver.put("shear_box_correction", None);
    }
    if let Some(g) = &sim.picks().ground {
        picked.ground = g.clone();
    }
    let base = &picked;
    let edited = |k: &str| sim.edit_system(k);
    let mut s = with_model(base, sim.model(), &edited);
    let model_unchanged = s.vehicle == base.vehicle
        && s.soil == base.soil
        && s.ground == base.ground
        && s.solver == base.solver;
    if scene_drive_active(sim) {
        rebase_drive(&mut s.drive, &sim.scene().base_dir, dir);
    } else if !(model_unchanged
        && sim.control() == sim.scene_control()
        && matches!(
            base.drive.mode,
            DriveMode::Tracks | DriveMode::Radius | DriveMode::Ratio
        ))
    {
        // A scene's own steady drive is kept while neither the model nor the controls
        // changed (its text and units stay as written); otherwise the controls are written.
        s.drive = drive_of(&base.drive, sim.control(), &edited);
    }
    s
}

/// The drive's data-file paths (table, file), relative to `from`, rewritten for `to`.
fn rebase_drive(d: &mut DriveSpec, from: &Path, to: &Path) {
    if let Some(t) = &d.table {
        d.table = Some(rebase(t, from, to));
    }
    if let Some(f) = &d.file {
        d.file = Some(rebase(f, from, to));
    }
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

/// The first line of the provenance header a save writes (one header: a later save
/// replaces it).
pub const HEADER: &str = "# Saved from the tracksteer sandbox";
/// The comment a value changed in the sandbox gets, in place of its provenance ("assumed:
/// level ground" is no longer true of a slope typed in): [`edited_comment`].
pub const CHANGED: &str = "# edited in the sandbox";
/// What a saved scene's description ends with when something was changed.
pub const MODIFIED: &str = "(modified)";

/// The current setup as scene text for the file `path`, with one provenance header (where
/// it was saved from, what changed). Saved over a scene the user wrote, the text is that
/// file's own with the changed values written in (`toml_edit`): its comments, order and
/// layout stay, each changed value gets [`CHANGED`], an earlier provenance header is
/// replaced, and the description gets [`MODIFIED`].
///
/// # Errors
/// The scene writer's error.
pub fn text_of(sim: &Sim, path: &Path) -> Result<String, SaveError> {
    let dir = path.parent().unwrap_or(Path::new(""));
    let mut spec = spec_of(sim, dir);
    // The scene as loaded, its data paths seen from the new folder: a path that names the
    // same file is no change.
    let mut base = sim.scene().spec.clone();
    rebase_drive(&mut base.drive, &sim.scene().base_dir, dir);
    let mut changed = changed_keys(&base, &spec);
    if !changed.is_empty()
        && let Some(d) = &spec.description
        && !d.ends_with(MODIFIED)
    {
        spec.description = Some(format!("{d} {MODIFIED}"));
        changed.push("description".to_owned());
        changed.sort();
        changed.dedup();
    }
    let scene = Scene::from_spec(spec, &path.display().to_string(), dir);
    let body = scene.to_toml().map_err(SaveError::Writer)?;
    // Data paths rewritten for the new folder are written in, not marked as changes.
    // The description says "(modified)" itself; every other changed value is marked.
    let mut keys: Vec<(String, bool)> = changed
        .iter()
        .map(|k| (k.clone(), k != "description"))
        .collect();
    for k in ["drive.table", "drive.file"] {
        if !changed.iter().any(|c| c == k) {
            keys.push((k.to_owned(), false));
        }
    }
    let body = original_text(sim)
        .and_then(|o| merge(&o, &body, &keys))
        .unwrap_or(body);
    let listed: Vec<&String> = changed.iter().filter(|k| *k != "description").collect();
    let listed = if listed.is_empty() {
        "nothing".to_owned()
    } else {
        listed
            .iter()
            .map(|k| k.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    Ok(format!(
        "{HEADER}; based on {}.\n# Changed in the sandbox: {listed}.\n{body}",
        sim.scene_path().display()
    ))
}

/// The text of the scene file the setup came from (the built-in scene's own text), if
/// it can be read.
fn original_text(sim: &Sim) -> Option<String> {
    std::fs::read_to_string(sim.scene_path()).ok().or_else(|| {
        (sim.scene_path() == Path::new(super::sim::DEFAULT_SCENE_PATH))
            .then(|| super::sim::DEFAULT_SCENE.to_owned())
    })
}

/// `original` without a provenance header of an earlier save (its first lines).
fn without_header(original: &str) -> &str {
    let mut rest = original;
    while let Some(line) = rest.lines().next() {
        if line.starts_with(HEADER) || line.starts_with("# Changed in the sandbox:") {
            rest = rest[line.len()..].trim_start_matches(['\r', '\n']);
        } else {
            break;
        }
    }
    rest
}

/// The user's file `original` with the values of `keys` (dotted keys, and whether each is
/// a change to mark) taken from `new_body` (the writer's text of the new spec): each value
/// keeps its line's decoration and comment, a changed one gets [`CHANGED`]; a key the new
/// text lacks is removed, a new one added. `None` when either text does not parse (the
/// writer's text is used then).
fn merge(original: &str, new_body: &str, keys: &[(String, bool)]) -> Option<String> {
    use toml_edit::{DocumentMut, Item, TableLike};
    let mut doc: DocumentMut = without_header(original).parse().ok()?;
    let new: DocumentMut = new_body.parse().ok()?;
    for (k, mark) in keys {
        let (section, key) = match k.split_once('.') {
            Some((s, k)) => (Some(s), k),
            None => (None, k.as_str()),
        };
        let item = match section {
            Some(s) => new.get(s).and_then(|t| t.get(key)),
            None => new.get(key),
        };
        let table: &mut dyn TableLike = match section {
            Some(s) => {
                if doc.get(s).is_none() {
                    if item.is_none() {
                        continue;
                    }
                    doc[s] = toml_edit::table();
                }
                doc.get_mut(s)?.as_table_like_mut()?
            }
            None => doc.as_table_mut(),
        };
        let Some(item) = item else {
            table.remove(key);
            continue;
        };
        let mut item: Item = item.clone();
        if let (Some(old), Some(v)) = (table.get(key).and_then(Item::as_value), item.as_value_mut())
        {
            let suffix = old.decor().suffix().and_then(|s| s.as_str()).unwrap_or("");
            let prefix = old.decor().prefix().and_then(|s| s.as_str()).unwrap_or(" ");
            let suffix = if suffix.contains(CHANGED) || !mark {
                suffix.to_owned()
            } else {
                edited_comment(&old.clone().decorated("", "").to_string(), suffix)
            };
            v.decor_mut().set_prefix(prefix.to_owned());
            v.decor_mut().set_suffix(suffix);
        } else if let Some(v) = item.as_value_mut()
            && *mark
        {
            v.decor_mut().set_suffix(format!("  {CHANGED}"));
        }
        table.insert(key, item);
    }
    Some(doc.to_string())
}

/// The comment of a value edited in the sandbox whose line said `old_value` with the
/// comment `old_suffix` (its decoration after the value): the provenance becomes
/// [`CHANGED`], with what the file had ("# edited in the sandbox (was "0 deg": assumed:
/// level ground)").
#[must_use]
pub fn edited_comment(old_value: &str, old_suffix: &str) -> String {
    let comment = old_suffix.trim().trim_start_matches('#').trim();
    if comment.is_empty() {
        format!("  {CHANGED} (was {old_value})")
    } else {
        format!("  {CHANGED} (was {old_value}: {comment})")
    }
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
        assert_eq!(quantity(Some(&old), si, Dimension::Length, None), old);
        let new = quantity(Some(&old), 110.0 * 0.0254, Dimension::Length, None);
        assert_eq!(new, Quantity::from("110 in"));
        assert_eq!(
            quantity(
                Some(&Quantity::Number(0.08)),
                0.1,
                Dimension::Dimensionless,
                None
            ),
            Quantity::Number(0.1)
        );
        assert_eq!(unit_of("1e-4 m/s"), Some("m/s"));
        assert_eq!(unit_of("64ft"), Some("ft"));
        assert_eq!(unit_of("0.09 1/psi"), Some("1/psi"));
        assert_eq!(unit_of("12"), None);
    }

    #[test]
    fn an_edited_value_is_written_in_the_system_it_was_typed_in() {
        use Dimension as D;
        let ft = crate::units::FT;
        let us = Some(System::Us);
        let si = Some(System::Si);
        // US edits: over a plain number and over an SI unit, the US display unit.
        let plain = Quantity::Number(19.0);
        assert_eq!(
            quantity(Some(&plain), 64.0 * ft, D::Length, us),
            Quantity::from("64 ft")
        );
        let mps = Quantity::from("6 m/s");
        assert_eq!(
            quantity(Some(&mps), 20.0 * ft, D::Speed, us),
            Quantity::from("20 ft/s")
        );
        // A US unit of the file stays in a US edit ("in", not the display unit "ft"); an
        // SI edit of it is written in SI.
        let inch = Quantity::from("105 in");
        assert_eq!(
            quantity(Some(&inch), 110.0 * 0.0254, D::Length, us),
            Quantity::from("110 in")
        );
        assert_eq!(
            quantity(Some(&inch), 2.8, D::Length, si),
            Quantity::from("2.8 m")
        );
        // Units of neither system stay; an SI edit of a plain number stays plain.
        let deg = Quantity::from("0 deg");
        assert_eq!(
            quantity(Some(&deg), 10f64.to_radians(), D::Angle, us),
            Quantity::from("10 deg")
        );
        assert_eq!(
            quantity(Some(&plain), 20.0, D::Length, si),
            Quantity::Number(20.0)
        );
    }
}
