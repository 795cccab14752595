//! The slip elasticity `|d ln w / d ln v|` of each track along the README's radii (M113-like
//! vehicle on soil 139-144, right turns, steps of 0.5 m/s): the curves criterion (a)'s
//! threshold of 10 was chosen on (docs/model.md section 9).
//!
//! `cargo run --release --example elasticity`

use tracksteer::model::Turn;
use tracksteer::model::limits::mean_slip_speed;
use tracksteer::model::rapid;
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::units::FT;

fn main() {
    let m = tracksteer::presets::m113_on_139_144();
    println!("secant elasticity of the mean slip speed, left / right, over each 0.5 m/s step");
    for r_ft in [34.0, 64.0, 83.0, 104.0, 121.0, 156.0] {
        let mut prev: Option<(f64, steady::Steady)> = None;
        let mut row = Vec::new();
        let mut v = 1.0;
        while v < 25.0 {
            let d = SteadyDrive::Radius {
                radius: r_ft * FT,
                speed: v,
                turn: Turn::Right,
            };
            let guess = prev.as_ref().map(|(_, s)| &s.solution);
            let Ok(s) = steady::solve(&m, &d, guess) else {
                break;
            };
            if let Some((v0, s0)) = &prev {
                let (w0, w) = (mean_slip_speed(&s0.solution), mean_slip_speed(&s.solution));
                let e = [0, 1].map(|i| {
                    rapid::secant(*v0, w0[i], v, w[i]).map_or("-".to_owned(), |e| format!("{e:.2}"))
                });
                row.push(format!("{v:.1}: {}/{}", e[0], e[1]));
            }
            prev = Some((v, s));
            v += 0.5;
        }
        println!("R = {r_ft} ft\n  {}", row.join(", "));
    }
}
