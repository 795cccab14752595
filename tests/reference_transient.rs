//! The reference step-steer transient of `docs/data/reference_steady.md` (Radau IIA,
//! rtol 1e-6, by an independent implementation of docs/model.md).

#![expect(
    clippy::unreadable_literal,
    reason = "golden values kept digit for digit as docs/data/reference_steady.md prints them"
)]

use tracksteer::model::State;
use tracksteer::model::drive::{Drive, History, Steps};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::transient::{self, TransientOptions};

#[test]
fn step_steer_matches_reference() {
    let m = tracksteer::presets::m113_on_139_144();
    let start = steady::solve(
        &m,
        &SteadyDrive::Tracks {
            left: 5.0,
            right: 5.0,
        },
        None,
    )
    .expect("straight");
    let s0 = &start.solution;
    let initial = State {
        v_x: s0.velocity[0],
        v_y: s0.velocity[1],
        r: s0.yaw_rate,
        tension: [s0.tracks[0].tension, s0.tracks[1].tension],
        ..State::default()
    };
    let drive = Drive {
        tracks: [
            History::Steps(Steps::single(5.0, 6.0, 0.0, 0.5)),
            History::Constant(5.0),
        ],
    };
    let run = transient::simulate(
        &m,
        &drive,
        &initial,
        10.0,
        0.25,
        &TransientOptions::default(),
    )
    .expect("runs");
    eprintln!("steps {} rejected {}", run.steps, run.rejected);
    // t, x, y, psi, v_x, v_y, r, lateral g, PT
    let table: [[f64; 9]; 6] = [
        [
            0.25, 1.26762, -0.00467, -0.013387, 5.181430, 0.004037, -0.137263, -0.06339, 43218.5,
        ],
        [
            0.5, 2.59473, -0.05002, -0.071995, 5.427231, 0.056693, -0.320207, -0.14725, 53731.3,
        ],
        [
            1.0, 5.29745, -0.43988, -0.250109, 5.473837, 0.100118, -0.363137, -0.20253, 54196.8,
        ],
        [
            2.0, 10.28355, -2.62716, -0.613304, 5.473877, 0.100241, -0.363200, -0.20273, 54200.5,
        ],
        [
            5.0, 16.81092, -16.82219, -1.702905, 5.473877, 0.100241, -0.363200, -0.20273, 54200.5,
        ],
        [
            10.0, -3.46138, -29.22329, -3.518907, 5.473877, 0.100241, -0.363200, -0.20273, 54200.5,
        ],
    ];
    for row in table {
        let s = run
            .samples
            .iter()
            .find(|s| (s.time - row[0]).abs() < 1e-9)
            .expect("sample at table time");
        let got = [
            s.pose[0],
            s.pose[1],
            s.pose[2],
            s.velocity[0],
            s.velocity[1],
            s.yaw_rate,
            s.lateral_accel_g(9.80665),
            s.power_total(),
        ];
        let names = ["x", "y", "psi", "v_x", "v_y", "r", "lat g", "PT"];
        eprintln!("t={}: {:?}", row[0], got);
        for k in 0..8 {
            let want = row[k + 1];
            // Trajectory: 1e-3 relative to the distance scale; the rest 2e-4 relative to
            // the printed digits (the table rounds to 5-6 figures).
            let tol = if k < 3 {
                1e-3 * want.abs().max(1.0)
            } else {
                2e-4 * want.abs() + 2e-5
            };
            assert!(
                (got[k] - want).abs() <= tol,
                "t={} {}: got {}, want {want}",
                row[0],
                names[k],
                got[k]
            );
        }
    }
}
