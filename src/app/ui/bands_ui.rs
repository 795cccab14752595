//! The uncertainty switch and what it shows in the numbers panel: the 5-95 % range beside
//! each steady readout, and one status line (samples, seed, failures by kind, or what is
//! being computed). The bands themselves are computed in the logic
//! ([`crate::app::bands`]); this only reads them.

use super::Panel;
use crate::app::bands::{self, Bands, SEED};
use crate::app::command::{Command, Mode};
use crate::uncertainty::Stats;
use crate::uncertainty::steady::SteadyBands;
use crate::units::{Dimension, System};

/// The switch's label.
pub const SWITCH: &str = "uncertainty";

/// The scene that declares the report's doubts (offered when a scene declares none).
pub const REPORT_DOUBTS: &str = "report_doubts.toml";

/// The switch: on or off; disabled, saying why, when the scene declares nothing uncertain
/// (with a button that opens `scenes/report_doubts.toml` when the scene list has it).
pub fn switch_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let why = bands::unavailable(cx.sim);
    let mut open = None;
    ui.horizontal(|ui| {
        let mut on = cx.io.bands.on && why.is_none();
        let r = ui
            .add_enabled(why.is_none(), egui::Checkbox::new(&mut on, SWITCH))
            .on_hover_text(
                "5-95 % bands over the scene's [uncertainty]: beside the steady numbers, on the \
                 Limits chart, and a fan of sample paths in a transient run (computed in the \
                 background; seed 1, as the command line's --samples)",
            );
        if let Some(w) = why {
            r.on_disabled_hover_text(w);
            if let Some(p) = cx
                .scenes
                .iter()
                .find(|p| p.file_name().is_some_and(|f| f == REPORT_DOUBTS))
                && ui
                    .small_button("open report_doubts")
                    .on_hover_text("load scenes/report_doubts.toml: the report's vehicle and soil with every assumed value's plausible range")
                    .clicked()
            {
                open = Some(p.clone());
            }
        } else if on != cx.io.bands.on {
            cx.io.bands.on = on;
        }
    });
    if let Some(p) = open {
        cx.push(Command::LoadScene(p));
    }
}

/// How a steady readout's band is shown: the output's key, and its value in the unit of
/// the row (`None`: a dimension; `Some(f)`: a plain number times `f`), with the row's
/// digits.
fn row_output(name: &str) -> Option<(&'static str, Option<Dimension>, f64, usize)> {
    Some(match name {
        "speed" => ("speed", Some(Dimension::Speed), 1.0, 3),
        "side-slip angle" => ("side_slip", None, 1f64.to_degrees(), 2),
        "yaw rate" => ("yaw_rate", None, 1f64.to_degrees(), 2),
        "radius" => ("radius", Some(Dimension::Length), 1.0, 2),
        "pivot offset P" => ("pivot_offset", Some(Dimension::Length), 1.0, 3),
        "steering ratio" => ("steering_ratio", None, 1.0, 3),
        "lateral accel" => ("lateral_accel_g", None, 1.0, 3),
        "power total" => ("power_total", Some(Dimension::Power), 1.0, 1),
        _ => return None,
    })
}

/// The 5-95 % range of the readout `name` in `u` (`3.41 - 3.58`, in the row's unit), if
/// the row has a band.
#[must_use]
pub fn range_text(name: &str, b: &SteadyBands, u: System) -> Option<String> {
    let (key, dim, f, digits) = row_output(name)?;
    let s: &Stats = b.get(key)?;
    let v = |x: f64| match dim {
        Some(d) => u.value(x, d),
        None => x * f,
    };
    let (lo, hi) = (v(s.p05), v(s.p95));
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let (lo, hi) = (format!("{lo:.digits$}"), format!("{hi:.digits$}"));
    // A value the drive sets (a radius drive's speed, radius, yaw rate and lateral
    // acceleration) does not vary: say so rather than show "6.096 - 6.096".
    Some(if lo == hi {
        "set by the drive".to_owned()
    } else {
        format!("{lo} - {hi}")
    })
}

/// The third column of the numbers while the switch is on: the row's range, "..." while it
/// is computed, nothing for a row without a band.
#[must_use]
pub fn range_cell(name: &str, cx: &Panel<'_>) -> String {
    if row_output(name).is_none() {
        return String::new();
    }
    match cx.io.bands.steady_for(cx.sim) {
        Some(d) => match &d.value {
            Ok(b) => range_text(name, b, cx.view.units).unwrap_or_else(|| "-".to_owned()),
            Err(_) => String::new(),
        },
        None => "...".to_owned(),
    }
}

/// The status line of the bands (steady: samples and failures; transient: the fan).
#[must_use]
pub fn status_text(cx: &Panel<'_>) -> String {
    let sim = cx.sim;
    let b: &Bands = &cx.io.bands;
    if let Some(m) = Bands::misfit(sim) {
        return m;
    }
    match sim.mode() {
        Mode::Steady => {
            if sim.steady().is_none_or(|s| !s.converged) {
                return "uncertainty: no bands while the state shown is not a solution".to_owned();
            }
            match b.steady_for(sim) {
                None => format!(
                    "uncertainty: solving {} samples (seed {SEED})...",
                    b.steady_samples
                ),
                Some(d) => match &d.value {
                    Err(e) => format!("uncertainty: {e}"),
                    Ok(s) => format!(
                        "5-95 % over {} samples (seed {SEED}), {:.0} ms: {}",
                        s.samples,
                        1e3 * d.elapsed_s,
                        s.failures.summary(s.samples)
                    ),
                },
            }
        }
        Mode::Transient => {
            let Some(k) = b.fan_key(sim) else {
                return "uncertainty: the fan starts with the run".to_owned();
            };
            let t0 = k.anchor_time();
            match b.fan_for(sim) {
                None => format!(
                    "uncertainty: running {} sample paths from t = {t0:.1} s...",
                    k.samples
                ),
                Some(d) => format!(
                    "fan: {} sample paths from t = {t0:.1} s to {:.0} s ({:.1} s); {}",
                    d.value.paths.len(),
                    t0 + k.horizon,
                    d.elapsed_s,
                    d.value
                        .failures
                        .summary(k.samples)
                        .replace("left out of the statistics", "not drawn")
                ),
            }
        }
    }
}
