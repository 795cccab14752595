//! Edits of a scene's `[ground]` that varies ([`GroundEdit`]), on its spec: what the
//! sandbox's Ground panel changes, written back as the scene's own keys.

use super::command::{GroundEdit, SoilPlace};
use crate::model::Side;
use crate::scene::spec::GroundSpec;

/// A length as the scene writes it, `"12.5 m"`.
fn metres(x: f64) -> toml::Value {
    toml::Value::String(format!("{} m", crate::units::tidy_number(x)))
}

/// Applies `edit` to `ground`.
///
/// # Errors
/// A patch index the scene does not have, or a negative or non-finite length.
pub fn apply(ground: &mut GroundSpec, edit: &GroundEdit) -> Result<(), String> {
    let mut patches = ground
        .raw("patch")
        .and_then(toml::Value::as_array)
        .cloned()
        .unwrap_or_default();
    let count = patches.len();
    let missing = |k: usize| format!("the scene has no patch {} ({count} patches)", k + 1);
    match edit {
        GroundEdit::Soil {
            place: SoilPlace::Track(side),
            soil,
        } => {
            let key = if *side == Side::Left {
                "soil_left"
            } else {
                "soil_right"
            };
            ground.put_text(key, (!soil.is_empty()).then(|| soil.clone()));
            return Ok(());
        }
        GroundEdit::Heightfield(h) => {
            for k in ["size", "height_range", "origin"] {
                ground.put_raw(k, None);
            }
            let Some(h) = h else {
                ground.put_text("heightfield", None);
                return Ok(());
            };
            let pair = |v: [f64; 2]| toml::Value::Array(v.iter().map(|x| metres(*x)).collect());
            let all = h
                .size
                .iter()
                .chain(h.height_range.iter().flatten())
                .chain(h.origin.iter().flatten());
            if !all.into_iter().all(|x| x.is_finite()) || h.size.iter().any(|x| *x <= 0.0) {
                return Err("a heightfield needs a size > 0 and finite lengths".into());
            }
            // A heightfield gives the slope: the plane's keys go.
            ground.put("slope", None);
            ground.put("aspect", None);
            ground.put_text("heightfield", Some(h.file.clone()));
            ground.put_raw("size", Some(pair(h.size)));
            ground.put_raw("height_range", h.height_range.map(pair));
            ground.put_raw("origin", h.origin.map(pair));
            return Ok(());
        }
        GroundEdit::Soil {
            place: SoilPlace::Patch(k),
            soil,
        } => {
            let t = patches
                .get_mut(*k)
                .and_then(toml::Value::as_table_mut)
                .ok_or_else(|| missing(*k))?;
            t.insert("soil".into(), toml::Value::String(soil.clone()));
        }
        GroundEdit::AddPatch { soil, rect, blend } => {
            if !(rect.iter().all(|x| x.is_finite()) && blend.is_finite() && *blend >= 0.0) {
                return Err("a patch needs finite corners and a blend >= 0 m".into());
            }
            let mut t = toml::Table::new();
            t.insert("soil".into(), toml::Value::String(soil.clone()));
            t.insert(
                "rect".into(),
                toml::Value::Array(rect.iter().map(|x| metres(*x)).collect()),
            );
            t.insert("blend".into(), metres(*blend));
            patches.push(toml::Value::Table(t));
        }
        GroundEdit::RemovePatch(k) => {
            if *k >= count {
                return Err(missing(*k));
            }
            patches.remove(*k);
        }
        GroundEdit::Blend { patch, blend } => {
            if !(blend.is_finite() && *blend >= 0.0) {
                return Err(format!("blend {blend} m: must be >= 0 m"));
            }
            let t = patches
                .get_mut(*patch)
                .and_then(toml::Value::as_table_mut)
                .ok_or_else(|| missing(*patch))?;
            t.insert("blend".into(), metres(*blend));
        }
    }
    ground.put_raw(
        "patch",
        (!patches.is_empty()).then_some(toml::Value::Array(patches)),
    );
    Ok(())
}
