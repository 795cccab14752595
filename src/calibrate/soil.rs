//! The six soil constants from a set of direct-shear tests, in the report's order of
//! steps (paragraph 7):
//!
//! 1. `A, M, N`: Eq. A1 fitted to the slow tests' strengths against normal stress;
//! 2. `C_d`: fast minus slow envelope at zero normal stress;
//! 3. `G`: the initial slopes of the curves (slow and fast) against normal stress, read at
//!    the vehicle's ground pressure;
//! 4. `Lambda`: A2 over the deformation velocities when the fast tests were run at several
//!    rates, else A4 fitted to the fast tests' curves with the constants above held.
//!
//! Each later step holds the earlier constants fixed, as the report does; the standard
//! uncertainties of `Lambda` and `G` are therefore conditional on them.

use super::curves::{CurveFit, FastCurve, fit_kondner, g_at_pressure, lambda_from_curves};
use super::envelope::{Envelope, fit_envelope};
use super::rate::{LambdaFit, cd_by_shift, cd_from_envelopes, fit_rate_law, unidentified};
use super::{CalibrateError, Estimate};
use crate::model::params::Soil;
use crate::units::{IN, PSI};

/// How fast a test was sheared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rate {
    /// A slow (static) test: on the static envelope A1.
    Slow,
    /// A fast (dynamic) test: on A2 at its deformation velocity.
    Fast,
}

/// One direct-shear test, SI.
#[derive(Clone, Debug, PartialEq)]
pub struct ShearTest {
    /// Where it came from, for messages (`shear.csv:4`).
    pub label: String,
    /// Normal stress `sigma`, Pa (normal load over the box area).
    pub sigma: f64,
    /// Shear strength, Pa: the peak shear stress, or the stress at 15 % strain where the
    /// curve has no peak (paragraph 6).
    pub tau: f64,
    /// Slow or fast.
    pub rate: Rate,
    /// Deformation velocity `Delta_dot`, m/s, if measured (Appendix B paragraph 13:
    /// deflection at peak over time to peak).
    pub velocity: Option<f64>,
    /// Initial slope of the stress-deformation curve, Pa/m, if read off by hand.
    pub initial_slope: Option<f64>,
    /// The stress-deformation curve `(deformation m, shear stress Pa)`, possibly empty.
    pub curve: Vec<(f64, f64)>,
}

/// Settings of the fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// Ground contact pressure of the vehicle, Pa, where `G` is read (report: 5.71 psi).
    pub ground_pressure: f64,
    /// Deformation velocity of a fast test without one, m/s (report paragraph 8: 0.75 in/s).
    pub fast_velocity: f64,
    /// `Lambda` when the data do not determine it, s/m (Table 2: 10 s/in in every row).
    pub default_lambda: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            ground_pressure: 5.71 * PSI,
            fast_velocity: 0.75 * IN,
            default_lambda: 10.0 / IN,
        }
    }
}

/// The six constants and how well they fit.
#[derive(Clone, Debug, PartialEq)]
pub struct SoilFit {
    /// The slow (static) envelope: `A, M, N`.
    pub slow: Envelope,
    /// The fast envelope, when the fast tests determine one.
    pub fast: Option<Envelope>,
    /// `C_d`, Pa.
    pub c_d: Estimate,
    /// `Lambda`, s/m.
    pub lambda: LambdaFit,
    /// `G`, Pa/m (as measured in the box).
    pub g: Estimate,
    /// Kondner fits of the tests' curves: test index and fit.
    pub curves: Vec<(usize, CurveFit)>,
    /// Initial slopes used for `G`: `(sigma Pa, slope Pa/m)`.
    pub slopes: Vec<(f64, f64)>,
    /// Whether the fast tests span several deformation velocities (A2 over rates).
    pub several_rates: bool,
    /// Things the user should know (fallbacks taken).
    pub notes: Vec<String>,
}

impl SoilFit {
    /// The constants as the model's [`Soil`].
    #[must_use]
    pub fn soil(&self) -> Soil {
        Soil {
            a: self.slow.a,
            m: self.slow.m,
            n: self.slow.n,
            c_d: self.c_d.value,
            lambda: self.lambda.value,
            g: self.g.value,
        }
    }
}

/// A velocity spread that counts as "several rates" (largest over smallest).
const SEVERAL_RATES_RATIO: f64 = 2.0;

fn check(tests: &[ShearTest]) -> Result<(), CalibrateError> {
    for t in tests {
        let ok = t.sigma.is_finite()
            && t.sigma >= 0.0
            && t.tau.is_finite()
            && t.tau >= 0.0
            && t.velocity.is_none_or(|v| v.is_finite() && v > 0.0)
            && t.initial_slope.is_none_or(|g| g.is_finite() && g > 0.0);
        if !ok {
            return Err(CalibrateError::Data(format!(
                "{}: normal and shear stress must be finite and >= 0, velocity and initial \
                 slope finite and > 0",
                t.label
            )));
        }
    }
    Ok(())
}

/// Fits the six constants to `tests` (see the module doc for the steps).
///
/// # Errors
/// No slow or no fast tests; fewer than three normal stresses among the slow tests; no
/// initial slopes (neither a column nor curves); a bad value; see the step functions.
#[expect(
    clippy::too_many_lines,
    reason = "the fit's steps in the report's order (paragraphs 5-8), each a few lines"
)]
pub fn fit_soil(tests: &[ShearTest], opts: &FitOptions) -> Result<SoilFit, CalibrateError> {
    check(tests)?;
    let mut notes = Vec::new();
    let pts = |rate: Rate| -> Vec<(f64, f64)> {
        tests
            .iter()
            .filter(|t| t.rate == rate)
            .map(|t| (t.sigma, t.tau))
            .collect()
    };
    let (slow_pts, fast_pts) = (pts(Rate::Slow), pts(Rate::Fast));
    if slow_pts.is_empty() {
        return Err(CalibrateError::NotIdentified(
            "no slow tests: A, M and N come from the slow-test envelope (rate = slow)".into(),
        ));
    }
    if fast_pts.is_empty() {
        return Err(CalibrateError::NotIdentified(
            "no fast tests: C_d and Lambda need tests with rate = fast".into(),
        ));
    }
    let slow = fit_envelope(&slow_pts, "slow tests")?;
    let fast_tests: Vec<&ShearTest> = tests.iter().filter(|t| t.rate == Rate::Fast).collect();
    let velocity = |t: &ShearTest| t.velocity.unwrap_or(opts.fast_velocity);
    let given: Vec<f64> = fast_tests.iter().filter_map(|t| t.velocity).collect();
    let (vmin, vmax) = given
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
    let several_rates = given.len() == fast_tests.len() && vmax >= SEVERAL_RATES_RATIO * vmin;
    let fast = match fit_envelope(&fast_pts, "fast tests") {
        Ok(e) => Some(e),
        Err(e) => {
            notes.push(format!("no separate fast envelope: {e}"));
            None
        }
    };

    // G from the initial slopes of slow and fast tests.
    let mut curves = Vec::new();
    let mut slopes = Vec::new();
    for (i, t) in tests.iter().enumerate() {
        let fitted = if t.curve.is_empty() {
            None
        } else {
            let f = fit_kondner(&t.curve)
                .map_err(|e| CalibrateError::Data(format!("{}: {e}", t.label)))?;
            curves.push((i, f));
            Some(f.g)
        };
        if let Some(g) = t.initial_slope.or(fitted) {
            slopes.push((t.sigma, g));
        }
    }
    let g = g_at_pressure(&slopes, opts.ground_pressure)?;

    let (c_d, lambda): (Estimate, LambdaFit) = if several_rates {
        let rows: Vec<(f64, f64, f64)> = fast_tests
            .iter()
            .map(|t| (t.sigma, t.tau, velocity(t)))
            .collect();
        fit_rate_law(&slow, &rows, opts.default_lambda)?
    } else {
        let c_d = match &fast {
            Some(f) => cd_from_envelopes(&slow, f),
            None => cd_by_shift(&slow, &fast_pts)?,
        };
        let fast_curves: Vec<FastCurve<'_>> = fast_tests
            .iter()
            .filter(|t| !t.curve.is_empty())
            .map(|t| FastCurve {
                sigma: t.sigma,
                velocity: velocity(t),
                points: &t.curve,
            })
            .collect();
        let lambda = if fast_curves.is_empty() {
            notes.push(
                "no fast-test curves and a single rate: Lambda cannot be fitted; the report's \
                 value is used"
                    .into(),
            );
            unidentified(
                None,
                opts.default_lambda,
                0.0,
                0,
                "the data (no fast curves)",
            )
        } else {
            lambda_from_curves(
                &slow,
                (c_d.value, c_d.std),
                g.value,
                &fast_curves,
                opts.default_lambda,
            )?
        };
        (c_d, lambda)
    };
    if c_d.value < 0.0 {
        return Err(CalibrateError::Data(format!(
            "the fast tests are weaker than the slow envelope (C_d = {:.3} psi < 0); \
             check the rate column",
            c_d.value / PSI
        )));
    }
    Ok(SoilFit {
        slow,
        fast,
        c_d,
        lambda,
        g,
        curves,
        slopes,
        several_rates,
        notes,
    })
}
