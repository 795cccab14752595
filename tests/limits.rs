//! Speed limits on the report's steady-state radii (paragraph 14, Figures 107-112) for the
//! M113-like vehicle on soil 139-144 (the site-7B soil; series 107-111 is lost).

use tracksteer::model::limits::{self, Criterion, LimitOptions};
use tracksteer::model::{Ground, Model, Options, Turn};
use tracksteer::presets;
use tracksteer::units::FT;

const RADII_FT: [f64; 6] = [34.0, 64.0, 83.0, 104.0, 121.0, 156.0];

fn model() -> Model {
    Model::new(
        presets::m113(),
        presets::soil_139_144(),
        Ground::default(),
        Options::default(),
    )
    .expect("valid")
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
        // At the limit PT equals the available power.
        assert!((l.state.solution.power_total() - 120e3).abs() < 120e3 * 1e-3);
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
