//! What a result was computed from: the scene, every registry parameter as used (SI, after
//! `--set`), the overrides as given, the drive, the command line and the program's version.
//! JSON carries it as the top-level `inputs` object, CSV as a `#` comment block above its
//! header (the crate's CSV reader skips `#` lines), the readable tables as their header.

use std::fmt::Write as _;

use crate::model::registry::{self, CHOICES, FLAGS, PARAMS};
use crate::model::{Model, soil, validity};
use crate::scene::Scene;
use crate::scene::spec::Value as SpecValue;
use crate::units::{self, Dimension, System};
use serde_json::{Map, Value, json};

use super::output::{self, show};

/// A result's inputs: the scene as read (with its overrides), the model as used (after
/// `--set` and options such as `limit --power`) and the drive as JSON (SI).
pub struct Inputs<'a> {
    /// The scene, with its overrides applied.
    pub scene: &'a Scene,
    /// The model the result was computed with.
    pub model: &'a Model,
    /// The `--set` arguments as given.
    pub overrides: &'a [String],
    /// The drive (or the sweep), SI.
    pub drive: Value,
}

/// Splits `section.key=value` into the dotted key and the value text (quotes removed).
fn split(arg: &str) -> (&str, &str) {
    let (k, v) = arg.split_once('=').unwrap_or((arg, ""));
    let v = v.trim();
    let v = v
        .strip_prefix('"')
        .and_then(|s| s.strip_suffix('"'))
        .or_else(|| v.strip_prefix('\'').and_then(|s| s.strip_suffix('\'')))
        .unwrap_or(v);
    (k.trim(), v)
}

/// The weight as the scene (or `--set`) wrote it, when that is a mass (`"14 t"`).
fn weight_as_mass(scene: &Scene) -> Option<String> {
    match scene.spec.value("vehicle.weight")? {
        SpecValue::Quantity(crate::scene::Quantity::Text(t)) if units::is_mass(t) => {
            Some(t.trim().to_owned())
        }
        _ => None,
    }
}

/// `si` in the display unit of `dim` to six significant digits, shortest form: `14 kN`,
/// `30864.7 lbf`.
fn six_digits(si: f64, dim: Dimension, sys: System) -> String {
    let v = sys.value(si, dim);
    let n = format!("{v:.5e}")
        .parse::<f64>()
        .map_or_else(|_| "-".to_owned(), units::tidy_number);
    let unit = sys.unit(dim);
    if unit.is_empty() {
        n
    } else {
        format!("{n} {unit}")
    }
}

impl Inputs<'_> {
    /// Mean ground pressure `W / (2 D L)`, Pa.
    fn pressure(&self) -> f64 {
        validity::mean_ground_pressure(self.model)
    }

    /// The soil's static strength `tau_M` (A1) at the mean ground pressure, Pa.
    fn strength(&self) -> f64 {
        soil::strength(&self.model.soil, self.pressure(), 0.0)
    }

    /// The `inputs` object (SI; `parameters` by registry key, `units` their SI units).
    pub fn json(&self) -> Value {
        let p = self.model.parameters();
        let mut params = Map::new();
        let mut si_units = Map::new();
        for e in &PARAMS {
            params.insert(e.key.to_owned(), output::num((e.get)(&p)));
            si_units.insert(e.key.to_owned(), json!(e.dimension.si_unit()));
        }
        for c in &CHOICES {
            params.insert(c.key.to_owned(), json!((c.get)(&p)));
        }
        for f in &FLAGS {
            params.insert(f.key.to_owned(), json!((f.get)(&p)));
        }
        let overrides: Vec<Value> = self
            .overrides
            .iter()
            .map(|a| {
                let (k, v) = split(a);
                json!({"argument": a, "key": k, "value": v})
            })
            .collect();
        json!({
            "scene": {
                "path": self.scene.origin.file,
                "name": self.scene.spec.name,
                "vehicle": self.scene.spec.vehicle.text("name"),
                "soil": self.scene.spec.soil.text("name"),
            },
            "parameters": params,
            "units": si_units,
            "overrides": overrides,
            "weight_as_mass": weight_as_mass(self.scene),
            "mean_ground_pressure": output::num(self.pressure()),
            "soil_strength_at_mean_pressure": output::num(self.strength()),
            "track_soils": self.track_soils_json(),
            "terrain": self.terrain_json(),
            "drive": self.drive,
            "command_line": std::env::args().collect::<Vec<_>>(),
            "version": env!("CARGO_PKG_VERSION"),
        })
    }

    /// The inputs as a `#` comment block for the top of a CSV: one `# key = value` line per
    /// flattened entry of [`Inputs::json`] (SI), after a line saying what follows.
    ///
    /// # Errors
    /// An input is not finite ([`output::checked`]).
    pub fn csv_comment(&self) -> anyhow::Result<String> {
        let v = self.json();
        let mut cells = Vec::new();
        output::flatten_all("inputs", output::checked(&v)?, &mut cells);
        // Each parameter with its SI unit on its own line; the `units` map is then redundant.
        cells.retain(|(k, _)| !k.starts_with("inputs.units."));
        let mut s = format!(
            "# tracksteer {}: the inputs of this result (SI); the CSV header follows\n",
            env!("CARGO_PKG_VERSION")
        );
        for (k, v) in cells {
            let unit = k
                .strip_prefix("inputs.parameters.")
                .and_then(registry::param)
                .map(|p| p.dimension.si_unit())
                .filter(|u| !u.is_empty())
                .map(|u| format!(" {u}"))
                .unwrap_or_default();
            _ = writeln!(s, "# {k} = {}{unit}", v.replace('\n', " "));
        }
        Ok(s)
    }

    /// The overrides as the header names them: `vehicle.weight = 14 kN` (a registry
    /// parameter as used, in the display units), else the value as given.
    fn override_words(&self, sys: System) -> Vec<String> {
        let p = self.model.parameters();
        self.overrides
            .iter()
            .map(|a| {
                let (k, v) = split(a);
                match registry::param(k) {
                    Some(e) => {
                        let x = six_digits((e.get)(&p), e.dimension, sys);
                        if e.key == "vehicle.weight" && units::is_mass(v) {
                            format!("{k} = {x} ({v} at standard gravity)")
                        } else {
                            format!("{k} = {x}")
                        }
                    }
                    None => format!("{k} = {v}"),
                }
            })
            .collect()
    }

    /// The readable header: the scene's name with its overrides, then the figures an
    /// engineer checks first (weight, mean ground pressure, contact length and width,
    /// tread; the soil and its strength at the mean pressure; slope and aspect), and the
    /// `outside-experience` warning when it applies.
    pub fn header(&self, sys: System) -> String {
        use Dimension as D;
        let v = &self.model.vehicle;
        let g = &self.model.ground;
        let mut s = self.scene.spec.name.clone();
        let words = self.override_words(sys);
        if !words.is_empty() {
            _ = write!(s, ", with {} from --set", words.join(", "));
        }
        s.push('\n');
        let mass = weight_as_mass(self.scene)
            .map(|m| format!(" ({m} at standard gravity)"))
            .unwrap_or_default();
        _ = writeln!(
            s,
            "vehicle {}: weight {}{mass}, mean ground pressure {}, contact {} x {} (L x D), tread {}",
            self.scene.spec.vehicle.text("name").unwrap_or("(unnamed)"),
            show(v.weight, D::Force, sys),
            show(self.pressure(), D::Pressure, sys),
            show(v.contact_length, D::Length, sys),
            show(v.track_width, D::Length, sys),
            show(v.tread, D::Length, sys),
        );
        let ground = if self.model.heights().is_some() {
            "ground: the heightfield below".to_owned()
        } else {
            format!(
                "ground slope {}, aspect {}",
                show(g.slope, D::Angle, sys),
                show(g.aspect, D::Angle, sys)
            )
        };
        _ = writeln!(
            s,
            "soil {}: strength {} at the mean pressure; {ground}",
            self.scene.spec.soil.text("name").unwrap_or("(unnamed)"),
            show(self.strength(), D::Pressure, sys),
        );
        if let Some([l, r]) = &self.model.track_soils {
            _ = writeln!(
                s,
                "split soil: left track on {} ({} at the mean pressure), right on {} ({})",
                self.track_soil_name("soil_left"),
                show(soil::strength(l, self.pressure(), 0.0), D::Pressure, sys),
                self.track_soil_name("soil_right"),
                show(soil::strength(r, self.pressure(), 0.0), D::Pressure, sys),
            );
        }
        if let Some(t) = self.terrain_words(sys) {
            _ = writeln!(s, "{t}");
        }
        if let Some(w) = validity::outside_experience(self.model) {
            _ = writeln!(s, "  WARNING {}: {w}", w.code());
        }
        s
    }

    /// The terrain in words: the heightfield (file, samples, size, height range) and the
    /// patches (their soils), or for a steady scene on a terrain where its steady state
    /// stands; `None` without one.
    fn terrain_words(&self, sys: System) -> Option<String> {
        use Dimension as D;
        let g = &self.scene.spec.ground;
        let file = g.text("heightfield");
        let patches = g
            .raw("patch")
            .and_then(|p| p.as_array())
            .map_or(0, Vec::len);
        if file.is_none() && patches == 0 {
            return None;
        }
        let Some(t) = self.model.terrain.as_deref() else {
            return Some(format!(
                "terrain ({}{}): a steady state stands on the plane and soils under the vehicle at the origin (the slope and soils above)",
                file.map(|f| format!("heightfield {f}")).unwrap_or_default(),
                if patches > 0 {
                    format!(
                        "{}{patches} patches",
                        if file.is_some() { ", " } else { "" }
                    )
                } else {
                    String::new()
                }
            ));
        };
        let mut out = String::from("terrain:");
        if let (Some(h), Some(f)) = (&t.heights, file) {
            let [x0, y0, x1, y1] = h.bounds();
            let [lo, hi] = h.range();
            _ = write!(
                out,
                " heightfield {f} ({} x {} samples over {} x {}, heights {} to {}; the slope comes from the plane under the tracks at each step)",
                h.nx,
                h.ny,
                show(x1 - x0, D::Length, sys),
                show(y1 - y0, D::Length, sys),
                show(lo, D::Length, sys),
                show(hi, D::Length, sys),
            );
        }
        if !t.patches.is_empty() {
            let names: Vec<&str> = t
                .patches
                .iter()
                .map(|p| t.soils[p.soil].name.as_str())
                .collect();
            _ = write!(
                out,
                "{} {} soil patch{} ({}), outside them {}",
                if t.heights.is_some() { ";" } else { "" },
                t.patches.len(),
                if t.patches.len() == 1 { "" } else { "es" },
                names.join(", "),
                if t.base_names[0] == t.base_names[1] {
                    t.base_names[0].clone()
                } else {
                    format!(
                        "{} under the left track, {} under the right",
                        t.base_names[0], t.base_names[1]
                    )
                }
            );
        }
        Some(out)
    }

    /// The terrain (heightfield and patches), or null.
    fn terrain_json(&self) -> serde_json::Value {
        let g = &self.scene.spec.ground;
        let Some(t) = self.model.terrain.as_deref() else {
            return if g.text("heightfield").is_some() || g.raw("patch").is_some() {
                json!({ "steady_on_the_ground_at_the_origin": true })
            } else {
                serde_json::Value::Null
            };
        };
        let heights = t.heights.as_ref().map(|h| {
            json!({
                "file": g.text("heightfield"),
                "samples": [h.nx, h.ny],
                "origin": [output::num(h.origin[0]), output::num(h.origin[1])],
                "spacing": [output::num(h.spacing[0]), output::num(h.spacing[1])],
            })
        });
        let patches: Vec<serde_json::Value> = t
            .patches
            .iter()
            .map(|p| {
                json!({
                    "soil": t.soils[p.soil].name,
                    "blend": output::num(p.blend),
                    "bounds": p.shape.bounds().map(output::num),
                })
            })
            .collect();
        json!({ "heightfield": heights, "patches": patches, "base": t.base_names })
    }

    /// The name of the soil under a track (`soil_left`, `soil_right`): its `[soils.NAME]`
    /// `name`, else NAME; `[soil]`'s name when the key is absent.
    fn track_soil_name(&self, key: &str) -> String {
        let spec = &self.scene.spec;
        match spec.ground.text(key) {
            Some(n) => spec
                .soils
                .get(n)
                .and_then(|s| s.text("name"))
                .map_or_else(|| n.to_owned(), |t| format!("{t} [{n}]")),
            None => spec.soil.text("name").unwrap_or("[soil]").to_owned(),
        }
    }

    /// The soil under each track (names and strength at the mean pressure, SI), or null
    /// for one soil under both.
    fn track_soils_json(&self) -> serde_json::Value {
        match &self.model.track_soils {
            None => serde_json::Value::Null,
            Some([l, r]) => json!({
                "left": {
                    "name": self.track_soil_name("soil_left"),
                    "strength_at_mean_pressure": output::num(soil::strength(l, self.pressure(), 0.0)),
                },
                "right": {
                    "name": self.track_soil_name("soil_right"),
                    "strength_at_mean_pressure": output::num(soil::strength(r, self.pressure(), 0.0)),
                },
            }),
        }
    }
}
