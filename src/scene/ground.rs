//! The terrain of a scene's `[ground]`: `heightfield` with `size`, `height_range` and
//! `origin`, and `[[ground.patch]]` tables of soils by place (docs/scene.md, "Ground that
//! varies"). Conversion and validation only; the model's [`Terrain`] does the rest.

use std::collections::BTreeMap;
use std::path::Path;

use super::error::{ErrorKind, SceneError};
use super::quantity::Quantity;
use super::source::Origin;
use super::spec::SceneSpec;
use crate::model::Soil;
use crate::model::terrain::{HeightGrid, NamedSoil, Patch, Shape, Terrain};
use crate::units::{Dimension, tidy_number};

/// The keys of a `[[ground.patch]]` table.
pub const PATCH_KEYS: &[&str] = &["soil", "rect", "polygon", "circle", "blend"];

/// What [`terrain`] found: the terrain (`None` when the scene has neither a heightfield nor
/// a patch) and what the reader noted (an 8-bit PNG's height step).
pub struct Found {
    /// The terrain.
    pub terrain: Option<Terrain>,
    /// Notes for the user.
    pub notes: Vec<String>,
}

struct Reader<'a> {
    origin: &'a Origin,
}

impl Reader<'_> {
    fn err(&self, field: &str, message: impl Into<String>) -> SceneError {
        self.origin.error(field, ErrorKind::Value, message)
    }

    fn quantity(&self, field: &str, v: &toml::Value, dim: Dimension) -> Result<f64, SceneError> {
        let q: Quantity = v.clone().try_into().map_err(|e: toml::de::Error| {
            self.err(field, format!("expected a quantity: {}", e.message()))
        })?;
        let x = q
            .si(dim)
            .map_err(|e| self.origin.error(field, ErrorKind::Unit, e.to_string()))?;
        if !x.is_finite() {
            return Err(self.err(field, "must be finite"));
        }
        Ok(x)
    }

    /// An array of exactly `n` quantities.
    fn quantities<const N: usize>(
        &self,
        field: &str,
        v: &toml::Value,
        dim: Dimension,
        what: &str,
    ) -> Result<[f64; N], SceneError> {
        let items = v
            .as_array()
            .filter(|a| a.len() == N)
            .ok_or_else(|| self.err(field, format!("expected {what}")))?;
        let mut out = [0.0; N];
        for (i, item) in items.iter().enumerate() {
            out[i] = self.quantity(&format!("{field}.{i}"), item, dim)?;
        }
        Ok(out)
    }
}

/// The scene's terrain, with the named soils `named` (`[soils.NAME]`, already checked),
/// `base_names` the names of what lies under each track outside every patch, and data
/// files relative to `base_dir`.
///
/// # Errors
/// A key of the terrain that cannot be read or is out of range (placed at it), a patch
/// naming an unknown soil, or a heightfield file that cannot be used (its file, line or
/// pixel and the reason).
pub fn terrain(
    origin: &Origin,
    base_dir: &Path,
    spec: &SceneSpec,
    named: &BTreeMap<&str, Soil>,
    base_names: [String; 2],
) -> Result<Found, SceneError> {
    let r = Reader { origin };
    let g = &spec.ground;
    let mut notes = Vec::new();
    let heights = if let Some(file) = g.text("heightfield") {
        Some(height_grid(&r, base_dir, spec, file, &mut notes)?)
    } else {
        if let Some(key) = ["size", "height_range", "origin"]
            .into_iter()
            .find(|k| g.raw(k).is_some())
        {
            return Err(r.err(
                &format!("ground.{key}"),
                "describes a heightfield: give `heightfield` too, or remove it",
            ));
        }
        None
    };
    let mut patches = Vec::new();
    let mut soils: Vec<NamedSoil> = Vec::new();
    if let Some(v) = g.raw("patch") {
        let items = v
            .as_array()
            .ok_or_else(|| r.err("ground.patch", "expected [[ground.patch]] tables"))?;
        for (i, item) in items.iter().enumerate() {
            patches.push(patch(
                &r,
                &format!("ground.patch.{i}"),
                item,
                named,
                &mut soils,
            )?);
        }
    }
    if heights.is_none() && patches.is_empty() {
        return Ok(Found {
            terrain: None,
            notes,
        });
    }
    Ok(Found {
        terrain: Some(Terrain {
            base_names,
            soils,
            patches,
            heights,
        }),
        notes,
    })
}

/// One `[[ground.patch]]` table at `at` (`ground.patch.0`), its soil added to `soils` if new.
fn patch(
    r: &Reader<'_>,
    at: &str,
    item: &toml::Value,
    named: &BTreeMap<&str, Soil>,
    soils: &mut Vec<NamedSoil>,
) -> Result<Patch, SceneError> {
    let t = item
        .as_table()
        .ok_or_else(|| r.err(at, "expected a table (soil, and rect, polygon or circle)"))?;
    for k in t.keys() {
        if !PATCH_KEYS.contains(&k.as_str()) {
            return Err(r.err(
                at,
                format!(
                    "unknown key `{k}` in [[ground.patch]]; expected one of {}",
                    PATCH_KEYS.join(", ")
                ),
            ));
        }
    }
    let name = t
        .get("soil")
        .and_then(toml::Value::as_str)
        .ok_or_else(|| r.err(at, "a patch needs `soil`, the name of a [soils.NAME] table"))?;
    let soil = named.get(name).ok_or_else(|| {
        let have: Vec<&str> = named.keys().copied().collect();
        r.err(
            &format!("{at}.soil"),
            if have.is_empty() {
                format!("unknown soil `{name}`: the scene has no [soils.NAME] table; add one, e.g. [soils.{name}]")
            } else {
                format!("unknown soil `{name}`; the scene's soils: {}", have.join(", "))
            },
        )
    })?;
    let index = soils
        .iter()
        .position(|s| s.name == name)
        .unwrap_or_else(|| {
            soils.push(NamedSoil {
                name: name.to_owned(),
                soil: soil.clone(),
            });
            soils.len() - 1
        });
    let shapes: Vec<&str> = ["rect", "polygon", "circle"]
        .into_iter()
        .filter(|k| t.contains_key(*k))
        .collect();
    if shapes.len() != 1 {
        return Err(r.err(
            at,
            format!(
                "a patch has exactly one of rect, polygon or circle (this one has {})",
                if shapes.is_empty() {
                    "none".to_owned()
                } else {
                    shapes.join(" and ")
                }
            ),
        ));
    }
    let key = format!("{at}.{}", shapes[0]);
    let v = &t[shapes[0]];
    let shape = shape(r, &key, shapes[0], v)?;
    let blend = match t.get("blend") {
        Some(b) => {
            let x = r.quantity(&format!("{at}.blend"), b, Dimension::Length)?;
            if x < 0.0 {
                return Err(r.err(&format!("{at}.blend"), "must be >= 0 m"));
            }
            x
        }
        None => 0.0,
    };
    Ok(Patch {
        shape,
        soil: index,
        blend,
    })
}

/// The outline of a patch: `kind` (`rect`, `circle` or `polygon`) with value `v` at `key`.
fn shape(r: &Reader<'_>, key: &str, kind: &str, v: &toml::Value) -> Result<Shape, SceneError> {
    Ok(match kind {
        "rect" => {
            let [x0, y0, x1, y1] =
                r.quantities::<4>(key, v, Dimension::Length, "rect = [x0, y0, x1, y1]")?;
            if !(x0 < x1 && y0 < y1) {
                return Err(r.err(
                    key,
                    format!(
                        "x0 < x1 and y0 < y1 are needed ({} m, {} m, {} m, {} m)",
                        tidy_number(x0),
                        tidy_number(y0),
                        tidy_number(x1),
                        tidy_number(y1)
                    ),
                ));
            }
            Shape::Rect([x0, y0, x1, y1])
        }
        "circle" => {
            let c = r.quantities::<3>(key, v, Dimension::Length, "circle = [x, y, radius]")?;
            if c[2] <= 0.0 {
                return Err(r.err(key, "the radius must be > 0"));
            }
            Shape::Circle(c)
        }
        _ => {
            let items = v
                .as_array()
                .filter(|a| a.len() >= 3)
                .ok_or_else(|| r.err(key, "polygon = [[x, y], ...] with at least 3 vertices"))?;
            let mut pts = Vec::with_capacity(items.len());
            for (k, p) in items.iter().enumerate() {
                pts.push(r.quantities::<2>(
                    &format!("{key}.{k}"),
                    p,
                    Dimension::Length,
                    "a vertex [x, y]",
                )?);
            }
            let shape = Shape::Polygon(pts);
            let b = shape.bounds();
            if !(b[2] > b[0] && b[3] > b[1]) {
                return Err(r.err(key, "the polygon encloses no area"));
            }
            shape
        }
    })
}

fn height_grid(
    r: &Reader<'_>,
    base_dir: &Path,
    spec: &SceneSpec,
    file: &str,
    notes: &mut Vec<String>,
) -> Result<HeightGrid, SceneError> {
    let g = &spec.ground;
    if let Some(v) = g.get("slope").and_then(|v| v.quantity())
        && v.si(Dimension::Angle).is_ok_and(|x| x != 0.0)
    {
        return Err(r.err(
            "ground.slope",
            "a heightfield gives the slope under the vehicle: remove `slope` (or the heightfield)",
        ));
    }
    let path = base_dir.join(file);
    let grid = super::heightfield::read(&path)
        .map_err(|e| r.origin.error("ground.heightfield", ErrorKind::Table, e))?;
    notes.extend(grid.notes.iter().cloned());
    let size = g
        .raw("size")
        .ok_or_else(|| r.err("ground.heightfield", "a heightfield needs `size = [\"x m\", \"y m\"]` (first sample's centre to the last's)"))
        .and_then(|v| r.quantities::<2>("ground.size", v, Dimension::Length, "size = [x, y]"))?;
    if !(size[0] > 0.0 && size[1] > 0.0) {
        return Err(r.err("ground.size", "both sizes must be > 0"));
    }
    let heights: Vec<f64> = if grid.normalised {
        let [lo, hi] = g
            .raw("height_range")
            .ok_or_else(|| r.err("ground.heightfield", "a PNG heightfield needs `height_range = [\"low m\", \"high m\"]` (black to white)"))
            .and_then(|v| r.quantities::<2>("ground.height_range", v, Dimension::Length, "height_range = [low, high]"))?;
        if hi < lo {
            return Err(r.err("ground.height_range", "the high end is below the low end"));
        }
        grid.values.iter().map(|t| lo + t * (hi - lo)).collect()
    } else {
        if g.raw("height_range").is_some() {
            return Err(r.err(
                "ground.height_range",
                "applies to a PNG: a CSV heightfield holds heights",
            ));
        }
        grid.values
    };
    let origin = match g.raw("origin") {
        Some(v) => r.quantities::<2>("ground.origin", v, Dimension::Length, "origin = [x, y]")?,
        None => [-0.5 * size[0], -0.5 * size[1]],
    };
    Ok(HeightGrid {
        nx: grid.nx,
        ny: grid.ny,
        origin,
        spacing: [
            size[0] / (grid.nx - 1) as f64,
            size[1] / (grid.ny - 1) as f64,
        ],
        heights,
    })
}
