//! Property test over the registry's plausibility ranges: whatever in-range vehicle, soil,
//! ground and solver options, every solve ends within its work budget (budgets count work,
//! not time): a steady solve within `steady::WORK_BUDGET` Newton iterations, a speed-limit
//! search within its sweep (one observed state per speed step, each a bounded steady
//! solve), a short transient within its step budget (`TransientOptions::budget_steps`
//! plus `budget_steps_per_second` per simulated second, accepted and rejected steps). An
//! in-range input built to exhaust the transient budget is `tests/cli_input.rs`'s light
//! vehicle at equal speeds (exit 3, saying where it stopped).
//!
//! `TRACKSTEER_BUDGET_CASES` sets the number of cases (default 16).

use proptest::prelude::*;
use proptest::test_runner::Config;
use tracksteer::model::drive::{Drive, History};
use tracksteer::model::limits::{self, LimitOptions};
use tracksteer::model::registry::{End, Kind, Limit, PARAMS, Parameters};
use tracksteer::model::steady::{self, SteadyDrive, SteadyError};
use tracksteer::model::transient::{self, TransientError, TransientOptions};
use tracksteer::model::{Model, State, TensionRule, Turn};

/// A limit's value with the parameters chosen so far.
fn limit(l: Limit, p: &Parameters) -> f64 {
    match l {
        Limit::Value(v) => v,
        Limit::Of { key, factor, .. } => factor * p.get(key).expect("a registry key"),
    }
}

/// Parameters with each numeric parameter at fraction `u[k]` of its range (log-spaced
/// where the range spans more than a factor of 20 above zero), in registry order so that
/// a range that depends on another parameter (`tread > D`, `l <= L/2`, `M <= A`) reads the
/// value already chosen.
fn parameters(u: &[f64], tension: TensionRule) -> Parameters {
    let mut p = Parameters::blank();
    p.options.tension = tension;
    for (e, &u) in PARAMS.iter().zip(u) {
        let bound = |end: End| match end {
            End::Closed(l) => (limit(l, &p), false),
            End::Open(l) => (limit(l, &p), true),
            End::Free => panic!("{}: open-ended range", e.key),
        };
        let (lo, lo_open) = bound(e.range.low);
        let (hi, hi_open) = bound(e.range.high);
        // Open ends: stay a hair inside.
        let span = hi - lo;
        let lo = if lo_open { lo + 1e-6 * span } else { lo };
        let hi = if hi_open { hi - 1e-6 * span } else { hi };
        let mut x = if lo > 0.0 && hi / lo > 20.0 {
            lo * (hi / lo).powf(u)
        } else {
            lo + u * (hi - lo)
        };
        if e.kind == Kind::Integer {
            x = x.round().clamp(lo.ceil(), hi.floor());
        }
        (e.set)(&mut p, x.clamp(lo, hi));
        assert!(
            e.accepts((e.get)(&p), &p),
            "{} = {x} sampled out of range",
            e.key
        );
    }
    p
}

fn model(p: &Parameters) -> Model {
    Model::new(
        p.vehicle.clone(),
        p.soil.clone(),
        p.ground.clone(),
        p.options.clone(),
    )
    .unwrap_or_else(|e| panic!("in-range parameters refused: {e}\n{p:?}"))
}

fn rule() -> impl Strategy<Value = TensionRule> {
    prop_oneof![
        Just(TensionRule::Belt),
        Just(TensionRule::Paper),
        Just(TensionRule::Off)
    ]
}

fn cases() -> u32 {
    std::env::var("TRACKSTEER_BUDGET_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(16)
}

/// The iterations a steady solve spent, converged or not.
fn steady_work(r: &Result<steady::Steady, SteadyError>) -> Option<usize> {
    match r {
        Ok(s) => Some(s.iterations),
        Err(SteadyError::NotConverged(n)) => Some(n.iterations),
        Err(_) => None,
    }
}

proptest! {
    #![proptest_config(Config { cases: cases(), ..Config::default() })]

    #[test]
    fn every_solve_over_the_ranges_ends_within_its_budget(
        u in prop::collection::vec(0.0..=1.0f64, PARAMS.len()),
        tension in rule(),
        speed in 0.5..10.0f64,
        ratio in 1.0..2.0f64,
        radius in 5.0..100.0f64,
    ) {
        let p = parameters(&u, tension);
        let m = model(&p);

        // Steady: a turn at track speeds `speed` and `speed / ratio`.
        let drive = SteadyDrive::Tracks { left: speed, right: speed / ratio };
        let st = steady::solve(&m, &drive, None);
        if let Some(n) = steady_work(&st) {
            prop_assert!(n <= steady::WORK_BUDGET, "steady: {n} iterations");
        }

        // Limit search: at most one observed state per speed step, each a bounded solve.
        let opts = LimitOptions {
            start_speed: 1.0,
            speed_step: 1.0,
            max_speed: 6.0,
            ..LimitOptions::default()
        };
        let mut observed = 0;
        let mut worst = 0;
        let _ = limits::speed_limit_observed(
            &m,
            |v| SteadyDrive::Radius { radius, speed: v, turn: Turn::Right },
            false,
            &opts,
            |_, s| {
                observed += 1;
                worst = worst.max(s.iterations);
            },
        );
        prop_assert!(observed <= 6, "limit: {observed} speed steps of at most 6");
        prop_assert!(worst <= steady::WORK_BUDGET, "limit: a solve of {worst} iterations");

        // A short transient from straight running, within its step budget.
        let topts = TransientOptions {
            budget_steps: 2_000,
            budget_steps_per_second: 1_000.0,
            ..TransientOptions::default()
        };
        let duration = 0.3;
        let budget = topts.budget_steps as f64 + topts.budget_steps_per_second * duration;
        let drive = Drive {
            tracks: [History::Constant(speed), History::Constant(speed / ratio)],
        };
        match transient::simulate(&m, &drive, &State::straight(speed), duration, 0.1, &topts) {
            Ok(run) => prop_assert!(
                (run.steps + run.rejected) as f64 <= budget,
                "transient: {} steps and {} rejected", run.steps, run.rejected
            ),
            Err(TransientError::TooManySteps { steps, .. }) => prop_assert!(
                steps as f64 <= budget + 1.0,
                "transient stopped after {steps} steps, budget {budget}"
            ),
            Err(_) => {}
        }
    }
}
