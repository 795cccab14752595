//! Validity of a state: the conditions under which a state that satisfies the equations is
//! not an ordinary turn a vehicle can be in (docs/model.md section 9: "a steady solver must not
//! present such a state as an ordinary turn").
//!
//! The physical flags are computed once, from the model and the [`Solution`], by
//! [`assess`], which [`super::forces::solution`] calls for every solution it builds (steady
//! and transient alike); the steady solver adds [`Warning::OffBranch`] when its state fails
//! the branch test of [`on_branch`] even after its retry.
//!
//! | flag | condition |
//! |---|---|
//! | `power-over-available` | the sprocket power `Σ T_j V_j` (`PT` of A61 plus the climb) above the power available |
//! | `pivot-beyond-contact` | the hull ICR outside the contact: `|X_I| > L/2` (from the contact centre), in a turn (a path of radius at most [`STRAIGHT_TREADS`] treads: in nearly straight running with a little side slip, e.g. across a slope, the ICR lies far to the side of the path and its `X_I` means nothing) |
//! | `lift-off` | a track's normal stress from load transfer and slope alone (A5 without the tension relief) below zero somewhere: the track lifts off by load transfer (roll-over onset) |
//! | `cg-faster-than-tracks` | CG speed above what the tracks can drive: `v > 2 max_j |V_j| + 1 m/s` |
//! | `off-branch` | (steady solver) the state is not on the branch continued from the kinematic guess |
//! | `outside-experience` | the mean ground pressure `W / (2 D L)` outside [[`EXPERIENCE_LOW`], [`EXPERIENCE_HIGH`]] (10-150 kPa): a plausibility warning about the inputs (a weight given in the wrong unit, say), never about the state; it refuses nothing |

use std::fmt;

use crate::units::System;

use super::{Model, Side, Solution};

/// Factor of the largest track speed in the bound on the CG speed (`cg-faster-than-tracks`
/// and the branch test).
pub const SPEED_FACTOR: f64 = 2.0;
/// Margin of the bound on the CG speed, m/s.
pub const SPEED_MARGIN: f64 = 1.0;
/// The branch test's bound on the hull ICR's distance from the contact centre, in contact
/// lengths.
pub const BRANCH_PIVOT_LENGTHS: f64 = 2.0;
/// Least mean ground pressure `W / (2 D L)` within the model's experience, Pa: the
/// lightest tracked carriers (snow and swamp vehicles) press about 10-15 kPa; the report's
/// M113 presses 39 kPa.
pub const EXPERIENCE_LOW: f64 = 10e3;
/// Greatest mean ground pressure `W / (2 D L)` within the model's experience, Pa: the
/// heaviest tanks press about 100 kPa.
pub const EXPERIENCE_HIGH: f64 = 150e3;

/// One reason why a state is not an ordinary turn. Values are SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Warning {
    /// The power the engine delivers at the sprockets (`Σ T_j V_j`,
    /// [`super::power::engine_power`]: `PT` of A61 on level ground, plus the climb on a
    /// slope) exceeds the power available. A real state (the vehicle cannot sustain it),
    /// never a reason to look for another solution.
    PowerOverAvailable {
        /// The sprocket power `Σ T_j V_j`, W.
        power: f64,
        /// Power available at the sprockets, W.
        available: f64,
    },
    /// The hull ICR lies outside the contact, `|X_I| > L/2` (`X_I` from the contact centre).
    PivotBeyondContact {
        /// `X_I`, m.
        icr_x: f64,
        /// `L/2`, m.
        half_length: f64,
    },
    /// A track's normal stress from load transfer and slope alone (A5 without the tension
    /// relief) is negative somewhere: load transfer lifts that track off the ground
    /// (roll-over onset). The tension relief lifting the tight end of a track at low speed
    /// (docs/model.md section 4) is an ordinary feature of the model and not flagged.
    LiftOff {
        /// The track, 0 left, 1 right.
        track: usize,
        /// Least normal stress from load transfer alone, Pa (negative).
        min_stress: f64,
    },
    /// The CG moves faster than the tracks can drive it: `v > 2 max_j |V_j| + 1 m/s`.
    CgFasterThanTracks {
        /// CG speed, m/s.
        speed: f64,
        /// The bound `2 max_j |V_j| + 1 m/s`, m/s.
        bound: f64,
    },
    /// The steady solver could not reach a state on the branch continued from the kinematic
    /// guess (the branch test of [`on_branch`] failed after a retry); the state shown
    /// belongs to another branch of solutions.
    OffBranch,
    /// The mean ground pressure `W / (2 D L)` lies outside [`EXPERIENCE_LOW`] to
    /// [`EXPERIENCE_HIGH`]: no tracked vehicle presses so little or so much, and the soil
    /// constants were measured for neither (often a weight in the wrong unit: 14000 N for
    /// a 14 t vehicle). About the inputs, not the state; it refuses nothing.
    OutsideExperience {
        /// Mean ground pressure `W / (2 D L)`, Pa.
        pressure: f64,
        /// The end of the range it lies beyond ([`EXPERIENCE_LOW`] or
        /// [`EXPERIENCE_HIGH`]), Pa.
        limit: f64,
    },
    /// On a height grid, the planes fitted under each track alone differ by more than
    /// [`TWIST_LIMIT`](super::terrain::TWIST_LIMIT): the ground twists under the hull,
    /// where the model (one plane under both tracks, A50–A58) is out of its depth.
    TerrainTwist {
        /// The angle between the two planes' normals, rad.
        angle: f64,
        /// The limit, rad.
        limit: f64,
    },
    /// On a height grid, some of the ground under the tracks lies beyond the grid's edge,
    /// where the heights of the edge samples hold (a level shelf nobody measured).
    OffHeightfield {
        /// The CG's map position, m.
        x: f64,
        /// The CG's map position, m.
        y: f64,
    },
}

impl Warning {
    /// A stable short code (JSON `code`, recordings, the sandbox).
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::PowerOverAvailable { .. } => "power-over-available",
            Self::PivotBeyondContact { .. } => "pivot-beyond-contact",
            Self::LiftOff { .. } => "lift-off",
            Self::CgFasterThanTracks { .. } => "cg-faster-than-tracks",
            Self::OffBranch => "off-branch",
            Self::OutsideExperience { .. } => "outside-experience",
            Self::TerrainTwist { .. } => "terrain-twist",
            Self::OffHeightfield { .. } => "off-heightfield",
        }
    }

    /// The track concerned (`lift-off`), 0 left, 1 right.
    #[must_use]
    pub fn track(&self) -> Option<usize> {
        match self {
            Self::LiftOff { track, .. } => Some(*track),
            _ => None,
        }
    }

    /// The value that crossed its limit and the limit, SI (`None` for `off-branch`):
    /// power and available power (W); `X_I` and `L/2` (m); least stress and zero (Pa); CG
    /// speed and its bound (m/s); mean ground pressure and the end of the range it lies
    /// beyond (Pa); the terrain's twist and its limit (rad); `None` for `off-heightfield`.
    #[must_use]
    pub fn value_and_limit(&self) -> Option<(f64, f64)> {
        match *self {
            Self::PowerOverAvailable { power, available } => Some((power, available)),
            Self::PivotBeyondContact { icr_x, half_length } => Some((icr_x, half_length)),
            Self::LiftOff { min_stress, .. } => Some((min_stress, 0.0)),
            Self::CgFasterThanTracks { speed, bound } => Some((speed, bound)),
            Self::OffBranch | Self::OffHeightfield { .. } => None,
            Self::OutsideExperience { pressure, limit } => Some((pressure, limit)),
            Self::TerrainTwist { angle, limit } => Some((angle, limit)),
        }
    }
}

/// The mean ground pressure of the report's M113, Pa: 5.71 psi as printed (39 kPa).
pub const REPORT_PRESSURE: f64 = 5.71 * crate::units::PSI;

impl Warning {
    /// The warning in words, its values in `u`'s display units ("sprocket power 200.4 hp
    /// exceeds the 194.4 hp available" in US units); the `Display` text is `text(Si)`, as
    /// the CLI, JSON and recordings print it.
    #[must_use]
    pub fn text(&self, u: System) -> String {
        use crate::units::Dimension as D;
        match *self {
            Self::PowerOverAvailable { power, available } => format!(
                "sprocket power {} exceeds the {} available",
                u.show(power, D::Power, 1),
                u.show(available, D::Power, 1)
            ),
            Self::PivotBeyondContact { icr_x, half_length } => format!(
                "pivot (hull ICR) {} from the contact centre, beyond the contact (L/2 = {})",
                u.show(icr_x, D::Length, 3),
                u.show(half_length, D::Length, 3)
            ),
            Self::LiftOff { track, min_stress } => format!(
                "{} track lifts off by load transfer (least normal stress without the tension relief {})",
                Side::of(track).name(),
                u.show(min_stress, D::Pressure, if u == System::Si { 1 } else { 2 })
            ),
            Self::CgFasterThanTracks { speed, bound } => format!(
                "CG speed {} beyond what the tracks can drive (2 x max |V_j| + {} = {})",
                u.show(speed, D::Speed, 3),
                u.show(SPEED_MARGIN, D::Speed, if u == System::Si { 0 } else { 2 }),
                u.show(bound, D::Speed, 3)
            ),
            Self::OffBranch => "not on the branch continued from the kinematic guess (a spun-out or spurious solution)".to_owned(),
            Self::OutsideExperience { pressure, limit } => {
                let (d, whole) = if u == System::Si { (1, 0) } else { (2, 1) };
                format!(
                    "mean ground pressure W / (2 D L) {} is {} the model's experience ({:.whole$}-{}; the report's M113 has {}): check the weight (a mass is \"14 t\", not 14000) and the contact",
                    u.show(pressure, D::Pressure, d),
                    if pressure < limit { "below" } else { "above" },
                    u.value(EXPERIENCE_LOW, D::Pressure),
                    u.show(EXPERIENCE_HIGH, D::Pressure, whole),
                    u.show(REPORT_PRESSURE, D::Pressure, if u == System::Si { 0 } else { 2 })
                )
            }
            Self::TerrainTwist { angle, limit } => format!(
                "the ground twists under the hull: the planes under the two tracks differ by {:.1} deg (over {:.0} deg the model's one plane under both tracks is a poor fit)",
                angle.to_degrees(),
                limit.to_degrees()
            ),
            Self::OffHeightfield { x, y } => format!(
                "the tracks run off the heightfield (CG at x {}, y {}): beyond its edge the edge samples' heights hold, ground nobody measured",
                u.show(x, D::Length, 1),
                u.show(y, D::Length, 1)
            ),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(System::Si))
    }
}

/// The bound on the CG speed the tracks can drive, m/s: `2 max_j |V_j| + 1 m/s`.
/// A CG path of radius above this many treads `B` counts as straight running: the pivot
/// flag and the branch test's pivot bound do not apply (the hull ICR is then as far away
/// as the radius, wherever a small side slip puts it), and the sandbox shows "straight".
pub const STRAIGHT_TREADS: f64 = 1000.0;

/// Whether a CG path of radius `radius` (m; `None` when the model says straight, see
/// [`Solution::radius`]) counts as straight running: `|R| > 1000 B`.
#[must_use]
pub fn is_straight(model: &Model, radius: Option<f64>) -> bool {
    radius.is_none_or(|r| !r.is_finite() || r.abs() > STRAIGHT_TREADS * model.vehicle.tread)
}

#[must_use]
pub fn speed_bound(sol: &Solution) -> f64 {
    let v = sol.tracks[0].speed.abs().max(sol.tracks[1].speed.abs());
    SPEED_FACTOR * v + SPEED_MARGIN
}

/// The physical flags of a solution (everything but [`Warning::OffBranch`]), in the order of
/// the table above.
#[must_use]
pub fn assess(model: &Model, sol: &Solution) -> Vec<Warning> {
    let mut out = Vec::new();
    let available = model.vehicle.sprocket_power;
    let power = super::power::engine_power(model, sol);
    if power > available {
        out.push(Warning::PowerOverAvailable { power, available });
    }
    let half_length = 0.5 * model.vehicle.contact_length;
    if let Some(c) = sol.centres
        && c.hull[0].abs() > half_length
        && !is_straight(model, sol.radius())
    {
        out.push(Warning::PivotBeyondContact {
            icr_x: c.hull[0],
            half_length,
        });
    }
    for (track, t) in sol.tracks.iter().enumerate() {
        if t.min_base_stress < 0.0 {
            out.push(Warning::LiftOff {
                track,
                min_stress: t.min_base_stress,
            });
        }
    }
    let bound = speed_bound(sol);
    if sol.speed() > bound {
        out.push(Warning::CgFasterThanTracks {
            speed: sol.speed(),
            bound,
        });
    }
    if let Some(w) = outside_experience(model) {
        out.push(w);
    }
    out
}

/// Mean ground pressure of the vehicle, Pa: `W / (2 D L)`, the weight over both tracks'
/// contact area.
#[must_use]
pub fn mean_ground_pressure(model: &Model) -> f64 {
    let v = &model.vehicle;
    v.weight / (2.0 * v.track_width * v.contact_length)
}

/// [`Warning::OutsideExperience`] when the model's mean ground pressure lies outside
/// [`EXPERIENCE_LOW`] to [`EXPERIENCE_HIGH`] (a property of the inputs alone, so callers
/// without a solution, such as a refused run's header, can say it too).
#[must_use]
pub fn outside_experience(model: &Model) -> Option<Warning> {
    let pressure = mean_ground_pressure(model);
    if pressure < EXPERIENCE_LOW {
        Some(Warning::OutsideExperience {
            pressure,
            limit: EXPERIENCE_LOW,
        })
    } else if pressure > EXPERIENCE_HIGH {
        Some(Warning::OutsideExperience {
            pressure,
            limit: EXPERIENCE_HIGH,
        })
    } else {
        None
    }
}

/// The steady solver's cheap branch test: the CG speed within the bound of
/// [`speed_bound`] and the hull ICR within [`BRANCH_PIVOT_LENGTHS`] contact lengths of the
/// contact centre; on level ground also the direction of the motion (see
/// [`within_branch`]). Power never enters it.
#[must_use]
pub fn on_branch(model: &Model, sol: &Solution) -> bool {
    within_branch(
        model,
        [sol.tracks[0].speed, sol.tracks[1].speed],
        sol.velocity,
        sol.yaw_rate,
        sol.centres
            .map(|c| c.hull[0])
            .filter(|_| !is_straight(model, sol.radius())),
    )
}

/// The branch test of [`on_branch`] on the parts it needs: track speeds `V_j` (m/s), CG
/// velocity `(v_x, v_y)` (m/s), yaw rate `r` (rad/s) and the hull ICR's `X_I` from the
/// contact centre (m; `None` in straight running, including a path of radius above
/// [`STRAIGHT_TREADS`] treads).
///
/// On level ground two more conditions hold on the branch continued from the kinematic
/// guess, where nothing but the tracks drives the hull:
/// - when both tracks drive the same way, the CG moves that way (`v_x V_j >= 0`);
/// - the hull turns toward the slower track (`r (V_right - V_left) >= 0`).
///
/// A state that breaks either is an artefact of the model's rolling resistance, which
/// follows the sign of each track's speed (A46, docs/model.md section 7) and so pushes a hull that slides
/// backwards further backwards (found by the property tests: both tracks forward, the hull
/// moving backwards at 1.8 m/s and turning away from the faster track). On a slope gravity
/// can drive the hull against its tracks (a vehicle sliding back down), so these two
/// conditions are not applied there. On a split soil (docs/model.md section 13) the hull
/// may turn toward the faster track (equal track speeds turn toward the softer soil; a
/// large turn that way needs the track on it a little faster), so the second is not applied
/// there either.
#[must_use]
pub fn within_branch(
    model: &Model,
    track_speeds: [f64; 2],
    velocity: [f64; 2],
    yaw_rate: f64,
    icr_x: Option<f64>,
) -> bool {
    let [left, right] = track_speeds;
    let bound = SPEED_FACTOR * left.abs().max(right.abs()) + SPEED_MARGIN;
    let pivot_ok =
        icr_x.is_none_or(|x| x.abs() <= BRANCH_PIVOT_LENGTHS * model.vehicle.contact_length);
    let level = model.ground.slope == 0.0;
    let forward_ok = left * right <= 0.0 || velocity[0] * left >= 0.0;
    let turn_ok = model.split_soil() || yaw_rate * (right - left) >= 0.0;
    let direction_ok = !level || (forward_ok && turn_ok);
    pivot_ok && direction_ok && velocity[0].hypot(velocity[1]) <= bound
}

/// Whether the solution carries a warning with this code.
#[must_use]
pub fn has(sol: &Solution, code: &str) -> bool {
    sol.warnings.iter().any(|w| w.code() == code)
}

/// How many samples of a run carry one warning, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct WarningCount {
    /// The warning's code ([`Warning::code`]).
    pub code: &'static str,
    /// Samples that carry it (each sample counted once, whatever its tracks).
    pub samples: usize,
    /// The tracks it concerned in any sample, `[left, right]` (both false for a warning of
    /// the whole vehicle).
    pub tracks: [bool; 2],
    /// Time of the first and of the last sample that carries it, s.
    pub times: (f64, f64),
}

impl WarningCount {
    /// The tracks in words: "", "left track", "right track", "both tracks".
    #[must_use]
    pub fn tracks_text(&self) -> &'static str {
        match self.tracks {
            [true, true] => "both tracks",
            [true, false] => "left track",
            [false, true] => "right track",
            [false, false] => "",
        }
    }
}

/// Counts the warnings of a run's samples per sample, in the order they first appear.
#[must_use]
pub fn count_warnings(samples: &[Solution]) -> Vec<WarningCount> {
    let mut out: Vec<WarningCount> = Vec::new();
    for s in samples {
        let mut seen: Vec<&'static str> = Vec::new();
        for w in &s.warnings {
            let code = w.code();
            let i = out.iter().position(|c| c.code == code).unwrap_or_else(|| {
                out.push(WarningCount {
                    code,
                    samples: 0,
                    tracks: [false; 2],
                    times: (s.time, s.time),
                });
                out.len() - 1
            });
            let c = &mut out[i];
            if let Some(t) = w.track() {
                c.tracks[t] = true;
            }
            if !seen.contains(&code) {
                seen.push(code);
                c.samples += 1;
                c.times.1 = s.time;
            }
        }
    }
    out
}

#[cfg(test)]
mod text_tests {
    use super::*;

    fn all() -> [Warning; 6] {
        [
            Warning::PowerOverAvailable {
                power: 149.4e3,
                available: 145e3,
            },
            Warning::PivotBeyondContact {
                icr_x: 1.9,
                half_length: 1.7,
            },
            Warning::LiftOff {
                track: 1,
                min_stress: -2.5e3,
            },
            Warning::CgFasterThanTracks {
                speed: 12.0,
                bound: 11.0,
            },
            Warning::OffBranch,
            Warning::OutsideExperience {
                pressure: 5e3,
                limit: EXPERIENCE_LOW,
            },
        ]
    }

    #[test]
    fn warnings_read_in_either_system_with_their_units() {
        // SI: the text the CLI, JSON and recordings have printed all along.
        let si: Vec<String> = all().iter().map(ToString::to_string).collect();
        assert_eq!(
            si[0],
            "sprocket power 149.4 kW exceeds the 145.0 kW available"
        );
        assert_eq!(
            si[1],
            "pivot (hull ICR) 1.900 m from the contact centre, beyond the contact (L/2 = 1.700 m)"
        );
        assert_eq!(
            si[2],
            "right track lifts off by load transfer (least normal stress without the tension relief -2.5 kPa)"
        );
        assert_eq!(
            si[3],
            "CG speed 12.000 m/s beyond what the tracks can drive (2 x max |V_j| + 1 m/s = 11.000 m/s)"
        );
        assert!(
            si[5].starts_with(
                "mean ground pressure W / (2 D L) 5.0 kPa is below the model's experience (10-150 kPa; the report's M113 has 39 kPa)"
            ),
            "{}",
            si[5]
        );
        // US: the same values in hp, ft, psi and ft/s, and no SI unit left.
        let us: Vec<String> = all().iter().map(|w| w.text(System::Us)).collect();
        assert!(
            us[0].contains("200.3 hp") && us[0].contains("194.4 hp"),
            "{}",
            us[0]
        );
        assert!(
            us[1].contains("6.234 ft") && us[1].contains("5.577 ft"),
            "{}",
            us[1]
        );
        assert!(us[2].contains("-0.36 psi"), "{}", us[2]);
        assert!(
            us[3].contains("39.370 ft/s") && us[3].contains("3.28 ft/s"),
            "{}",
            us[3]
        );
        assert!(
            us[5].contains("(1.5-21.8 psi; the report's M113 has 5.71 psi)"),
            "{}",
            us[5]
        );
        for t in &us {
            for si_unit in [" kW", " m ", " m)", " m/s", " kPa"] {
                assert!(!t.contains(si_unit), "{si_unit} in {t}");
            }
        }
    }
}
