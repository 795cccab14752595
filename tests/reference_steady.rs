//! The five reference steady states of `docs/data/reference_steady.md`, computed by an
//! independent implementation of docs/model.md, as golden values (1e-4 relative; absolute
//! floors for quantities that are tiny or set by `w_eps`).

#![expect(
    clippy::unreadable_literal,
    reason = "golden values kept digit for digit as docs/data/reference_steady.md prints them"
)]

use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::{Ground, Model, Options, Soil, TensionRule, Turn};
use tracksteer::presets;
use tracksteer::units::{DEG, FT};

fn model(soil: Soil, tension: TensionRule, ground: Ground) -> Model {
    Model::new(
        presets::m113(),
        soil,
        ground,
        Options {
            tension,
            ..Options::default()
        },
    )
    .expect("valid")
}

struct Expect {
    vx: f64,
    vy: f64,
    r: f64,
    lat_g: f64,
    pt: f64,
    sprocket: f64,
    tension: [f64; 2],
    speeds: Option<[f64; 2]>, // outer, inner
    p: Option<f64>,
    xi: Option<[f64; 2]>, // outer, inner
}

fn close(what: &str, got: f64, want: f64, rel: f64, abs: f64) {
    let tol = rel * want.abs() + abs;
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (tol {tol:.2e})"
    );
}

fn check(m: &Model, drive: SteadyDrive, e: &Expect) {
    let st = steady::solve(m, &drive, None).expect("converges");
    let s = &st.solution;
    eprintln!(
        "iters {} res {:.1e}: vx {} vy {} r {} PT {} TV {} T {:?}",
        st.iterations,
        st.residual,
        s.velocity[0],
        s.velocity[1],
        s.yaw_rate,
        s.power_total(),
        s.sprocket_power_total(),
        [s.tracks[0].tension, s.tracks[1].tension]
    );
    let rel = 1e-4;
    close("v_x", s.velocity[0], e.vx, rel, 1e-6);
    close("v_y", s.velocity[1], e.vy, rel, 2e-6);
    close("yaw rate", s.yaw_rate, e.r, rel, 1e-6);
    close(
        "lateral accel",
        s.lateral_accel_g(9.80665),
        e.lat_g,
        rel,
        1e-6,
    );
    close("PT", s.power_total(), e.pt, rel, 0.0);
    close(
        "sprocket power",
        s.sprocket_power_total(),
        e.sprocket,
        rel,
        0.0,
    );
    close("tension left", s.tracks[0].tension, e.tension[0], rel, 0.0);
    close("tension right", s.tracks[1].tension, e.tension[1], rel, 0.0);
    let o = s.outer();
    if let Some([vo, vi]) = e.speeds {
        close("V outer", s.tracks[o].speed, vo, rel, 0.0);
        close("V inner", s.tracks[1 - o].speed, vi, rel, 0.0);
    }
    if let Some(p) = e.p {
        let c = s.centres.expect("turning");
        close("p", c.pivot_offset / m.vehicle.contact_length, p, rel, 1e-6);
    }
    if let Some([xo, xi]) = e.xi {
        let x = s.xi(m.vehicle.contact_length).expect("turning");
        close("xi outer", x[o], xo, rel, 0.0);
        close("xi inner", x[1 - o], xi, rel, 0.0);
    }
}

#[test]
fn case_a_tracks_belt() {
    let m = model(
        presets::soil_139_144(),
        TensionRule::Belt,
        Ground::default(),
    );
    check(
        &m,
        SteadyDrive::Tracks {
            left: 6.0,
            right: 4.0,
        },
        &Expect {
            vx: 4.947075,
            vy: 0.362701,
            r: -0.734377,
            lat_g: -0.370465,
            pt: 75870.05,
            sprocket: 75098.26,
            tension: [20388.79, -11808.62],
            speeds: Some([6.0, 4.0]),
            p: Some(0.185185),
            xi: Some([0.132833, -0.07879]),
        },
    );
}

#[test]
fn case_b_radius_paper() {
    let m = model(
        presets::soil_139_144(),
        TensionRule::Paper,
        Ground::default(),
    );
    check(
        &m,
        SteadyDrive::Radius {
            radius: 64.0 * FT,
            speed: 8.0,
            turn: Turn::Right,
        },
        &Expect {
            vx: 7.997387,
            vy: 0.204458,
            r: -0.410105,
            lat_g: -0.334443,
            pt: 76678.87,
            sprocket: 76257.93,
            tension: [20545.42, -13455.38],
            speeds: Some([8.595094, 7.456638]),
            p: Some(0.186933),
            xi: Some([0.141714, -0.089637]),
        },
    );
}

#[test]
fn case_c_straight_across_slope() {
    let ground = Ground {
        slope: 10.0 * DEG,
        aspect: 90.0 * DEG,
    };
    let m = model(presets::soil_139_144(), TensionRule::Off, ground);
    check(
        &m,
        SteadyDrive::Tracks {
            left: 5.0,
            right: 5.0,
        },
        &Expect {
            vx: 4.999986,
            vy: 3.1e-05,
            r: 1e-06,
            lat_g: 0.0,
            pt: 31541.15,
            sprocket: 31540.63,
            tension: [3550.16, 2757.96],
            speeds: None,
            p: None,
            xi: None,
        },
    );
}

#[test]
fn case_d_pivot_turn() {
    let m = model(
        presets::soil_157_159(),
        TensionRule::Belt,
        Ground::default(),
    );
    check(
        &m,
        SteadyDrive::Tracks {
            left: 2.0,
            right: -2.0,
        },
        &Expect {
            vx: -0.002566,
            vy: 0.001417,
            r: -1.444447,
            lat_g: 0.000378,
            pt: 122265.2,
            sprocket: 119442.2,
            tension: [29867.85, -29853.27],
            speeds: Some([2.0, -2.0]),
            p: Some(0.000368),
            xi: Some([0.115069, -0.113737]),
        },
    );
}

#[test]
fn case_e_ratio() {
    let m = model(presets::soil_131_134(), TensionRule::Off, Ground::default());
    check(
        &m,
        SteadyDrive::Ratio {
            ratio: 1.5,
            speed: 3.0,
            turn: Turn::Left,
        },
        &Expect {
            vx: 2.999336,
            vy: -0.063117,
            r: 0.418588,
            lat_g: 0.128024,
            pt: 48059.53,
            sprocket: 47701.16,
            tension: [-19393.60, 26014.75],
            speeds: Some([3.645293, 2.430195]),
            p: Some(0.056538),
            xi: Some([0.173859, -0.10505]),
        },
    );
}
