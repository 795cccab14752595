//! Speed limits on the report's steady-state radii (paragraph 14, Figures 107-112) for the
//! M113-like vehicle on soil 139-144 (the site-7B soil; series 107-111 is lost).

use tracksteer::model::limits::{self, Criterion, LimitOptions};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::{Model, Turn};
use tracksteer::units::FT;

const RADII_FT: [f64; 6] = [34.0, 64.0, 83.0, 104.0, 121.0, 156.0];

fn model() -> Model {
    tracksteer::presets::m113_on_139_144()
}

fn limit(m: &Model, radius_ft: f64, power: f64) -> limits::SpeedLimit {
    let opts = LimitOptions {
        power: Some(power),
        ..LimitOptions::default()
    };
    limits::speed_limit(m, radius_ft * FT, Turn::Right, &opts).expect("limit found")
}

#[test]
fn power_limits_at_120_kw_match_model_md() {
    // docs/model.md section 9: at 120 kW power governs everywhere, about 27, 37, 41, 45, 47 and
    // 50 ft/s (independent implementation; "about": we allow 3 %).
    let m = model();
    let want = [27.0, 37.0, 41.0, 45.0, 47.0, 50.0];
    for (r, w) in RADII_FT.iter().zip(want) {
        let l = limit(&m, *r, 120e3);
        let v = l.speed / FT;
        eprintln!(
            "R {r} ft: {v:.2} ft/s by {:?} ({:?})",
            l.governing, l.tripped
        );
        assert_eq!(l.governing, Criterion::Power, "R = {r} ft");
        assert!((v - w).abs() <= 0.03 * w, "R = {r} ft: {v} ft/s, about {w}");
        // At the limit the sprocket power equals the available power, and PT (A61) is
        // within 1 % of it on level ground (docs/model.md section 8).
        let sol = &l.state.solution;
        assert!((sol.sprocket_power_total() - 120e3).abs() < 120e3 * 1e-3);
        assert!((sol.power_total() - 120e3).abs() < 120e3 * 1e-2);
    }
}

#[test]
fn more_power_moves_radii_from_power_to_stability_never_back() {
    let m = model();
    for r in RADII_FT {
        let mut was_stability = false;
        let mut last_speed = 0.0;
        for p in [100e3, 120e3, 145e3, 160e3, 200e3, 300e3] {
            let l = limit(&m, r, p);
            eprintln!(
                "R {r} ft, {} kW: {:.2} ft/s by {}",
                p / 1e3,
                l.speed / FT,
                l.governing.name()
            );
            assert!(
                l.speed >= last_speed - 1e-6,
                "more power never lowers the limit"
            );
            last_speed = l.speed;
            if was_stability {
                assert!(
                    l.governing.is_stability(),
                    "R = {r} ft went back to power at {p} W"
                );
            }
            was_stability |= l.governing.is_stability();
        }
        assert!(
            was_stability,
            "R = {r} ft: ample power ends in a stability limit"
        );
    }
}

/// Issue 16: `ratio-sweep --ratios 1.1:2.4:0.1 --speed "8 m/s"` used to "converge" at every
/// ratio from 1.4 on, the radius rising again from 8.6 m to 9.3 m with the pivot up to
/// 8.5 m ahead of the contact and MW of power: a jump to another branch. The sweep now
/// follows one branch: along it the pivot moves steadily forward and the power rises
/// (no jump back), every state stays within the branch test, and the sweep ends at the fold
/// where the steady turn ceases to exist (spin-out); every ratio beyond it has no steady
/// turn on this branch.
#[test]
fn ratio_sweep_stays_on_one_branch_and_ends_at_the_spin_out_fold() {
    use tracksteer::model::steady::SteadyError;
    let m = model();
    let ratios: Vec<f64> = (0..14).map(|k| 1.1 + 0.1 * f64::from(k)).collect();
    let sweep = limits::ratio_sweep_branch(&m, 8.0, Turn::Right, &ratios);
    let l = m.vehicle.contact_length;
    let (mut last_pivot, mut last_power) = (f64::NEG_INFINITY, 0.0);
    let mut last_ok = None;
    let mut beyond = 0;
    for (ratio, res) in &sweep.points {
        match res {
            Ok(st) => {
                assert_eq!(beyond, 0, "a converged point after the end of the branch");
                let sol = &st.solution;
                let x_i = sol.centres.expect("a turn").hull[0];
                let power = sol.power_total();
                eprintln!(
                    "ratio {ratio:.2}: R {:.3} m, X_I {x_i:.3} m, PT {:.1} kW",
                    sol.radius().unwrap_or(f64::NAN),
                    power / 1e3
                );
                assert!(x_i > last_pivot, "ratio {ratio}: the pivot moved back");
                assert!(power > last_power, "ratio {ratio}: the power fell");
                assert!(x_i.abs() <= 2.0 * l, "ratio {ratio}: pivot {x_i} m");
                let bound = 2.0 * sol.tracks[0].speed.abs().max(sol.tracks[1].speed.abs()) + 1.0;
                assert!(sol.speed() <= bound);
                assert!(sol.warnings.iter().all(|w| w.code() != "off-branch"));
                (last_pivot, last_power) = (x_i, power);
                last_ok = Some(*ratio);
            }
            Err(SteadyError::BeyondBranch(b)) => {
                beyond += 1;
                assert!(b.fold, "the branch ends at a fold");
            }
            Err(e) => panic!("ratio {ratio}: {e}"),
        }
    }
    let end = sweep.end.expect("the sweep ends at the spin-out fold");
    let last_ok = last_ok.expect("some ratios have a steady turn");
    eprintln!("branch ends at ratio {} ({beyond} beyond)", end.parameter);
    assert!(beyond > 0, "the sweep reaches beyond the fold");
    assert!(end.fold && end.parameter > last_ok && end.parameter < last_ok + 0.1 + 1e-9);
    assert!(end.state.converged, "residual {}", end.state.residual);
    let x_end = end.state.solution.centres.expect("a turn").hull[0];
    assert!(x_end > last_pivot && end.state.solution.power_total() > last_power);
    // Just below the fold a steady turn exists near the fold state; just above it Newton
    // from the fold state finds none nearby.
    let at = |ratio: f64| SteadyDrive::Ratio {
        ratio,
        speed: 8.0,
        turn: Turn::Right,
    };
    let z = steady::unknowns_from(&m, &at(end.parameter), &end.state.solution);
    let below = steady::solve_near(&m, &at(end.parameter - 1e-3), z, 30);
    assert!(below.is_some(), "a steady turn just below the fold");
    let above = steady::solve_near(&m, &at(end.parameter + 2e-3), z, 30);
    let near = above.is_some_and(|st| {
        let z2 = steady::unknowns_from(&m, &at(end.parameter + 2e-3), &st.solution);
        z.iter().zip(z2).all(|(a, b)| (a - b).abs() < 0.1)
    });
    assert!(!near, "no steady turn just beyond the fold, near it");
}

/// The 83 ft search at 145 kW met spin-out with failing solves (about 100 ms of fallback
/// homotopies); it follows the branch now and stays cheap.
#[test]
fn speed_limit_at_83_ft_is_cheap_and_unchanged() {
    let m = model();
    let l = limit(&m, 83.0, 145e3);
    eprintln!(
        "83 ft: {:.3} ft/s by {:?} ({:?}), {} solves",
        l.speed / FT,
        l.governing,
        l.tripped,
        l.solves
    );
    // README table: 14.15 m/s, power, while the power criterion compared PT; 14.17 m/s
    // with the sprocket power (issue 25: 0.15 % higher on level ground).
    assert_eq!(l.governing, Criterion::Power);
    assert!((l.speed - 14.173).abs() < 0.005, "{} m/s", l.speed);
    // Each step costs one short backward solve for the elasticities, and every criterion
    // that trips in the last step is located (five here).
    assert!(l.solves < 250, "{} solves", l.solves);
}

/// The search's tolerance on a located limit, m/s: the bisection's resolution (1e-4 m/s)
/// with the fold's and the solver's play.
const SEARCH_TOL: f64 = 5e-4;

fn limit_stepped(
    m: &Model,
    radius_ft: f64,
    power: f64,
    step: f64,
    start: f64,
) -> limits::SpeedLimit {
    let opts = LimitOptions {
        power: Some(power),
        speed_step: step,
        start_speed: start,
        ..LimitOptions::default()
    };
    limits::speed_limit(m, radius_ft * FT, Turn::Right, &opts).expect("limit found")
}

/// Whether `c` trips in `l` within the search tolerance of `speed`.
fn trips_near(l: &limits::SpeedLimit, c: Criterion, speed: f64) -> bool {
    l.tripped
        .iter()
        .any(|(k, v)| *k == c && (v - speed).abs() <= SEARCH_TOL)
}

/// Issue 25: the README table's radii at 120, 145 and 160 kW give the same limit and the
/// same governing criterion at steps 0.5, 0.25 and 0.1 m/s and from another start speed,
/// except where two criteria trip within the tolerance of each other (then the other one
/// is named among those that tripped). Before, a rapid-change rule that compared a step's
/// slope with the mean of the earlier ones moved 34, 64 and 104 ft between criteria.
#[test]
fn limits_do_not_depend_on_the_search_step_or_start() {
    let m = model();
    for p in [120e3, 145e3, 160e3] {
        for r in RADII_FT {
            let base = limit_stepped(&m, r, p, 0.5, 1.0);
            for (step, start) in [(0.25, 1.0), (0.1, 1.0), (0.5, 0.6), (0.3, 2.2)] {
                let l = limit_stepped(&m, r, p, step, start);
                eprintln!(
                    "R {r} ft, {} kW, step {step}, start {start}: {:.5} m/s by {} (step 0.5: {:.5} by {})",
                    p / 1e3,
                    l.speed,
                    l.governing.name(),
                    base.speed,
                    base.governing.name()
                );
                assert!(
                    (l.speed - base.speed).abs() <= SEARCH_TOL,
                    "R {r} ft, {p} W, step {step}, start {start}: {} against {} m/s",
                    l.speed,
                    base.speed
                );
                assert!(
                    l.governing == base.governing
                        || (trips_near(&l, base.governing, base.speed)
                            || trips_near(&base, l.governing, l.speed)),
                    "R {r} ft, {p} W, step {step}: {:?} against {:?}",
                    l.tripped,
                    base.tripped
                );
                // Never a step point unless a criterion is located there.
                assert_ne!(l.governing, Criterion::SearchBound);
            }
        }
    }
}

/// Issue 25: a climb that needs more power at the sprockets than is available is power
/// limited and flagged, although `PT` (slip and rolling resistance) is far below it.
#[test]
fn a_climb_is_limited_by_the_power_it_costs() {
    let mut p = model().parameters();
    p.ground.slope = 15f64.to_radians();
    p.ground.aspect = 0.0; // straight up the slope
    let m = Model::from_parameters(p).expect("model");
    let st = steady::solve(
        &m,
        &SteadyDrive::Tracks {
            left: 6.0,
            right: 6.0,
        },
        None,
    )
    .expect("steady");
    let s = &st.solution;
    let lift = m.vehicle.weight * 15f64.to_radians().sin() * s.velocity[0];
    eprintln!(
        "PT {:.1} kW, sprocket {:.1} kW, lift {:.1} kW",
        s.power_total() / 1e3,
        s.sprocket_power_total() / 1e3,
        lift / 1e3
    );
    assert!(s.power_total() < 0.5 * m.vehicle.sprocket_power);
    assert!(s.sprocket_power_total() > m.vehicle.sprocket_power);
    // The sprockets pay for the lift (power identity, section 8 of docs/model.md).
    assert!(s.sprocket_power_total() > s.power_total() + 0.95 * lift);
    assert!(
        s.warnings
            .iter()
            .any(|w| w.code() == "power-over-available"),
        "{:?}",
        s.warnings
    );
    // A turn of 50 m on that slope: its limit is power, at the available power.
    let l = limits::speed_limit(&m, 50.0, Turn::Right, &LimitOptions::default()).expect("limit");
    eprintln!("50 m up the slope: {:.3} m/s by {:?}", l.speed, l.tripped);
    assert_eq!(l.governing, Criterion::Power);
    let ps = l.state.solution.sprocket_power_total();
    assert!(
        (ps - m.vehicle.sprocket_power).abs() < 1e-3 * m.vehicle.sprocket_power,
        "{ps} W"
    );
}

/// Issue 25: a limit below the start speed is found below it, or refused; never reported
/// as the start speed.
#[test]
fn a_limit_below_the_start_speed_is_found_or_refused() {
    let m = model();
    let low = |power: f64, start: f64| {
        let opts = LimitOptions {
            power: Some(power),
            start_speed: start,
            ..LimitOptions::default()
        };
        limits::speed_limit(&m, 60.0, Turn::Right, &opts)
    };
    let from_1 = low(5e3, 1.0).expect("found below the start");
    let from_02 = low(5e3, 0.2).expect("found from below");
    eprintln!(
        "5 kW at 60 m: {:.5} m/s ({:?}); from 0.2 m/s {:.5} m/s",
        from_1.speed, from_1.governing, from_02.speed
    );
    assert_eq!(from_1.governing, Criterion::Power);
    assert!(from_1.speed < 1.0 - 1e-3, "{} m/s", from_1.speed);
    assert!((from_1.speed - from_02.speed).abs() <= SEARCH_TOL);
    let ps = from_1.state.solution.sprocket_power_total();
    assert!((ps - 5e3).abs() < 1e-2 * 5e3, "{ps} W at the limit");
    // Power that cannot move the vehicle at any speed searched.
    match low(1.0, 1.0) {
        Err(limits::LimitError::BelowLowest { speed, reason }) => {
            assert!(speed < 0.02 && reason.contains("power"), "{speed} {reason}");
        }
        other => panic!("expected a refusal, got {other:?}"),
    }
}

/// Issue 25: at a fixed steering ratio of 1.25 the default scene's radius changes by about
/// 1 % over the whole sweep; that is no "rapid change". The limit is located between steps
/// and governed by another criterion.
#[test]
fn a_gently_bending_radius_is_no_radius_jump() {
    let m = model();
    let l = limits::speed_limit_at_ratio(&m, 1.25, Turn::Right, &LimitOptions::default())
        .expect("limit");
    eprintln!("ratio 1.25: {:.5} m/s by {:?}", l.speed, l.tripped);
    assert_ne!(l.governing, Criterion::RadiusJump);
    let k = (l.speed - 1.0) / 0.5;
    assert!(
        (k - k.round()).abs() * 0.5 > 1e-3,
        "{} m/s is a step point",
        l.speed
    );
    // The same at another step.
    let opts = LimitOptions {
        speed_step: 0.1,
        ..LimitOptions::default()
    };
    let fine = limits::speed_limit_at_ratio(&m, 1.25, Turn::Right, &opts).expect("limit");
    assert!((fine.speed - l.speed).abs() <= SEARCH_TOL);
    assert_eq!(fine.governing, l.governing);
}
