//! Ground that varies (issue 30): heightfields (PNG and CSV) and soil patches in transient
//! runs. A heightfield that is a tilted plane gives the plane scene's run; a patch of the
//! base soil over the whole path changes nothing, bit for bit; a weaker soil under one
//! track turns the vehicle towards it, mirrored; crossing a patch edge keeps the forces
//! continuous and the power identity; a twisted ground is flagged; bad heightfield files
//! are refused with their file, line or pixel.

use std::path::{Path, PathBuf};

use tracksteer::model::transient::{self, TransientOptions};
use tracksteer::model::{Model, Solution};
use tracksteer::scene::heightfield::write_png;
use tracksteer::scene::{Compiled, ErrorKind, Scene, SceneDrive};

use super::{scratch, with_drive};

/// Both tracks at 4 m/s, the right stepping to 5 m/s at 2 s: a left turn.
const TURN: &str = "[drive]\nmode = \"steps\"\nleft = \"4 m/s\"\nright = \"4 m/s\"\nduration = \"12 s\"\n[[drive.steps]]\nat = \"2 s\"\nright = \"5 m/s\"\n";

/// The default scene with `turn` as its drive, `ground` in place of its `[ground]` keys and
/// `extra` at the end.
fn scene_text(turn: &str, ground: &str, extra: &str) -> String {
    let text = with_drive(turn);
    let start = text.find("[ground]").expect("[ground]");
    let end = start + text[start..].find("\n[").expect("a section after [ground]") + 1;
    format!(
        "{}[ground]\n{ground}\n{}\n{extra}",
        &text[..start],
        &text[end..]
    )
}

fn compile_at(dir: &Path, name: &str, text: &str) -> Compiled {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("writes");
    Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .unwrap_or_else(|e| panic!("{e}"))
}

fn run(c: &Compiled) -> Vec<Solution> {
    let SceneDrive::Transient(t) = &c.drive else {
        panic!("a transient scene")
    };
    let initial = t.initial_state(&c.model).expect("a steady start");
    let mut out = Vec::new();
    transient::simulate_with(
        &c.model,
        &t.drive,
        &initial,
        c.duration.expect("duration"),
        0.1,
        &TransientOptions::default(),
        |s| out.push(s.clone()),
    )
    .expect("runs");
    out
}

/// A plane rising `g` per metre (x, y) sampled on `nx` x `ny` points over 200 m x 150 m
/// centred on the origin: heights row by row from the smallest y.
fn plane_heights(g: [f64; 2], nx: usize, ny: usize) -> Vec<f64> {
    let (dx, dy) = (200.0 / (nx - 1) as f64, 150.0 / (ny - 1) as f64);
    (0..ny)
        .flat_map(|j| (0..nx).map(move |i| g[0] * (dx * i as f64) + g[1] * (dy * j as f64)))
        .collect()
}

fn csv_of(heights: &[f64], nx: usize) -> String {
    let mut s = String::from("# a tilted plane\nheight (m)\n");
    for row in heights.chunks(nx) {
        let cells: Vec<String> = row.iter().map(|h| format!("{h:.12}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// The slope and aspect of the plane of gradient `g` seen by a hull heading along map x:
/// the in-plane angle from up-slope to the body x axis (docs/model.md section 14).
fn plane_of(g: [f64; 2]) -> (f64, f64) {
    let rise = g[0];
    let en = (1.0 + rise * rise).sqrt();
    let nn = (1.0 + g[0] * g[0] + g[1] * g[1]).sqrt();
    let (gx, gy) = (-rise / en, -g[1] / (en * nn));
    ((1.0 / nn).acos(), gy.atan2(-gx))
}

/// The plane run's poses seen from above in the map of the heightfield run: the plane's
/// own frame tilted into the world ([`tracksteer::overlay`]'s rule) and turned so that the
/// hull's starting heading is map x. Returns `(distance from the start, height)`.
fn plane_run_from_above(eta: f64, chi0: f64, pose: [f64; 3]) -> (f64, f64) {
    // World from plane: rotation by eta about the level axis k = (u_y, -u_x, 0), u the
    // up-slope direction in the plane, (cos chi0, -sin chi0).
    let (ux, uy) = (chi0.cos(), -chi0.sin());
    let k = [uy, -ux, 0.0];
    let v = [pose[0], pose[1], 0.0];
    let (c, s) = (eta.cos(), eta.sin());
    let dot = k[0] * v[0] + k[1] * v[1];
    let cr = [
        k[1] * v[2] - k[2] * v[1],
        k[2] * v[0] - k[0] * v[2],
        k[0] * v[1] - k[1] * v[0],
    ];
    let w: Vec<f64> = (0..3)
        .map(|i| v[i] * c + cr[i] * s + k[i] * dot * (1.0 - c))
        .collect();
    (w[0].hypot(w[1]), w[2])
}

#[test]
fn a_heightfield_that_is_a_tilted_plane_runs_as_the_plane_scene_png_and_csv() {
    let dir = scratch("terrain_plane");
    // 10 deg rising toward map azimuth 30 deg, on a 41 x 31 grid (neither square nor
    // 2^n + 1). Each sample's height is a whole number of millimetres, so a 16-bit PNG
    // over 0-65.535 m holds it exactly.
    let (nx, ny) = (41, 31);
    let t = 10f64.to_radians().tan();
    let az = 30f64.to_radians();
    let step = [200.0 / 40.0, 150.0 / 30.0];
    let per_sample = [
        (t * az.cos() * step[0] * 1000.0).round() / 1000.0,
        (t * az.sin() * step[1] * 1000.0).round() / 1000.0,
    ];
    let g = [per_sample[0] / step[0], per_sample[1] / step[1]];
    let heights = plane_heights(g, nx, ny);
    std::fs::write(dir.join("tilt.csv"), csv_of(&heights, nx)).expect("writes");
    write_png(&dir.join("tilt.png"), nx, ny, &heights, [0.0, 65.535]).expect("writes");
    let (eta, chi0) = plane_of(g);
    let plane = compile_at(
        &dir,
        "plane.toml",
        &scene_text(
            TURN,
            &format!(
                "slope = \"{} deg\"\naspect = \"{} deg\"",
                eta.to_degrees(),
                chi0.to_degrees()
            ),
            "",
        ),
    );
    let reference = run(&plane);
    let h0 = g[0] * 100.0 + g[1] * 75.0;
    for (file, range) in [
        ("tilt.csv", ""),
        ("tilt.png", "height_range = [\"0 m\", \"65.535 m\"]\n"),
    ] {
        let hf = compile_at(
            &dir,
            "hf.toml",
            &scene_text(
                TURN,
                &format!("heightfield = \"{file}\"\nsize = [\"200 m\", \"150 m\"]\n{range}"),
                "",
            ),
        );
        assert!(hf.model.heights().is_some());
        let samples = run(&hf);
        assert_eq!(samples.len(), reference.len());
        let (mut worst_d, mut worst_z, mut worst_v) = (0f64, 0f64, 0f64);
        for (a, b) in samples.iter().zip(&reference) {
            let (d, z) = plane_run_from_above(eta, chi0, b.pose);
            let contact = a.contact.expect("a contact on the heightfield");
            worst_d = worst_d.max((a.pose[0].hypot(a.pose[1]) - d).abs());
            worst_z = worst_z.max((contact.height - h0 - z).abs());
            worst_v = worst_v.max((a.speed() - b.speed()).abs());
            assert!(a.warnings.iter().all(|w| w.code() != "terrain-twist"));
        }
        // About 50 m of path at rtol 1e-6: the two runs integrate different pose variables.
        assert!(
            worst_d < 1e-4,
            "{file}: distance from the start differs by {worst_d} m"
        );
        assert!(worst_z < 1e-4, "{file}: height differs by {worst_z} m");
        assert!(worst_v < 1e-6, "{file}: speed differs by {worst_v} m/s");
        assert!(
            samples.last().expect("samples").pose[2] > 1.0,
            "{file}: a left turn"
        );
    }
}

const SAND: &str = "[soils.weak]\na = \"3 psi\"\nm = \"2.5 psi\"\nn = \"0.09 1/psi\"\nc_d = \"0.8 psi\"\nlambda = \"10 s/in\"\ng = \"100 psi/in\"\n";
const CLAY: &str = "[soils.clay]\na = \"6.5 psi\"\nm = \"4.94 psi\"\nn = \"0.09 1/psi\"\nc_d = \"1.75 psi\"\nlambda = \"10 s/in\"\ng = \"270 psi/in\"\n";

fn bits(s: &[Solution]) -> Vec<[u64; 6]> {
    s.iter()
        .map(|x| {
            [
                x.pose[0].to_bits(),
                x.pose[1].to_bits(),
                x.pose[2].to_bits(),
                x.velocity[0].to_bits(),
                x.velocity[1].to_bits(),
                x.tracks[0].tension.to_bits(),
            ]
        })
        .collect()
}

#[test]
fn the_base_soil_as_a_patch_everywhere_or_under_both_tracks_is_the_uniform_run_bit_for_bit() {
    let dir = scratch("terrain_same");
    let uniform = run(&compile_at(
        &dir,
        "u.toml",
        &scene_text(TURN, "slope = \"0 deg\"", ""),
    ));
    let patched = compile_at(
        &dir,
        "p.toml",
        &scene_text(
            TURN,
            "[[ground.patch]]\nsoil = \"clay\"\nrect = [\"-500 m\", \"-500 m\", \"500 m\", \"500 m\"]\nblend = \"1 m\"",
            CLAY,
        ),
    );
    assert!(patched.model.terrain.is_some());
    let split = compile_at(
        &dir,
        "s.toml",
        &scene_text(TURN, "soil_left = \"clay\"\nsoil_right = \"clay\"", CLAY),
    );
    assert_eq!(bits(&run(&patched)), bits(&uniform));
    assert_eq!(bits(&run(&split)), bits(&uniform));
}

/// Equal track speeds with a strip of weaker soil under the left track (y > 0) or, the
/// mirror image, the right one.
#[test]
fn a_weaker_strip_under_one_track_turns_the_vehicle_toward_it_mirrored() {
    let dir = scratch("terrain_strip");
    let straight = "[drive]\nmode = \"steps\"\nleft = \"4 m/s\"\nright = \"4 m/s\"\nduration = \"8 s\"\ninitial_speed = \"4 m/s\"\n[[drive.steps]]\nat = \"1 s\"\nleft = \"4 m/s\"\n";
    let strip = |y0: &str, y1: &str| {
        format!(
            "[[ground.patch]]\nsoil = \"weak\"\nrect = [\"-50 m\", \"{y0}\", \"200 m\", \"{y1}\"]\nblend = \"0.3 m\""
        )
    };
    // A 0.1 mm initial shear displacement shows the slip building along the contact (with
    // the report's f_r L the pull is slight: docs/model.md section 13).
    let text = |y0: &str, y1: &str| {
        let t = scene_text(straight, &strip(y0, y1), SAND);
        assert!(t.contains("initial_displacement = \"auto\""));
        t.replacen(
            "initial_displacement = \"auto\"",
            "initial_displacement = \"0.1 mm\"",
            1,
        )
    };
    let left = run(&compile_at(&dir, "l.toml", &text("0 m", "50 m")));
    let right = run(&compile_at(&dir, "r.toml", &text("-50 m", "0 m")));
    let (l, r) = (
        left.last().expect("samples"),
        right.last().expect("samples"),
    );
    assert!(l.pose[2] > 1e-3, "turns left: heading {}", l.pose[2]);
    assert!(
        (l.pose[2] + r.pose[2]).abs() < 1e-6 * l.pose[2].abs().max(1.0),
        "{} vs {}",
        l.pose[2],
        r.pose[2]
    );
    assert!(
        (l.pose[1] + r.pose[1]).abs() < 1e-6,
        "{} vs {}",
        l.pose[1],
        r.pose[1]
    );
    let soils = l.contact.expect("contact").soils;
    assert_eq!(soils[0], 2, "the weak soil under the left track");
}

#[test]
fn crossing_onto_another_soil_keeps_forces_continuous_and_the_power_identity() {
    let dir = scratch("terrain_cross");
    // Straight at 4 m/s from the weak soil onto the clay at x = 10 m, then a turn.
    let drive = "[drive]\nmode = \"steps\"\nleft = \"4 m/s\"\nright = \"4 m/s\"\nduration = \"6 s\"\n[[drive.steps]]\nat = \"1 s\"\nright = \"5 m/s\"\n";
    for blend in [0.0, 1.0] {
        let c = compile_at(
            &dir,
            "x.toml",
            &scene_text(
                drive,
                &format!(
                    "[[ground.patch]]\nsoil = \"weak\"\nrect = [\"-100 m\", \"-100 m\", \"10 m\", \"100 m\"]\nblend = \"{blend} m\""
                ),
                SAND,
            ),
        );
        let m: &Model = &c.model;
        let SceneDrive::Transient(t) = &c.drive else {
            panic!()
        };
        let initial = t.initial_state(m).expect("start");
        let mut samples = Vec::new();
        let rate = 0.02;
        transient::simulate_with(
            m,
            &t.drive,
            &initial,
            6.0,
            rate,
            &TransientOptions::default(),
            |s| {
                samples.push(s.clone());
            },
        )
        .expect("runs");
        let weight = m.vehicle.weight;
        let (mut worst_jump, mut worst_res) = (0f64, 0f64);
        let mut crossed = false;
        for w in samples.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            if a.time < 1.2 {
                continue; // the step in track speed at 1 s
            }
            let jump = (a.tracks[0].tension - b.tracks[0].tension).abs() / weight;
            worst_jump = worst_jump.max(jump);
            crossed |= a.contact.expect("contact").soils[0] != b.contact.expect("contact").soils[0];
        }
        for s in &samples {
            let res = tracksteer::model::power::identity_residual(m, s);
            worst_res = worst_res.max(res.abs() / s.sprocket_power_total().abs().max(1e3));
        }
        assert!(
            crossed,
            "blend {blend}: the left track crosses onto the clay"
        );
        // The contact (2.67 m) crosses the edge in about 0.6 s; 0.02 s apart the tension
        // changes by at most a few percent of the weight.
        assert!(
            worst_jump < 0.02,
            "blend {blend}: tension jumps by {worst_jump} W"
        );
        assert!(
            worst_res < 1e-6,
            "blend {blend}: power identity residual {worst_res}"
        );
    }
}

#[test]
fn a_twisted_heightfield_raises_terrain_twist() {
    let dir = scratch("terrain_twist");
    // h = k x y: a saddle whose planes under the two tracks differ by about 2 atan(k B/2).
    let (nx, ny) = (81_usize, 61_usize);
    let k = 0.05;
    let mut csv = String::new();
    for j in 0..ny {
        let y = -15.0 + 30.0 * j as f64 / (ny - 1) as f64;
        let row: Vec<String> = (0..nx)
            .map(|i| format!("{:.9}", k * (-20.0 + 40.0 * i as f64 / (nx - 1) as f64) * y))
            .collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    std::fs::write(dir.join("saddle.csv"), csv).expect("writes");
    let c = compile_at(
        &dir,
        "t.toml",
        &scene_text(
            TURN,
            "heightfield = \"saddle.csv\"\nsize = [\"40 m\", \"30 m\"]",
            "",
        ),
    );
    let samples = run(&c);
    let twisted = samples
        .iter()
        .filter(|s| s.warnings.iter().any(|w| w.code() == "terrain-twist"))
        .count();
    assert!(twisted > 0, "no terrain-twist on a saddle");
    let first = &samples[0];
    let twist = first.contact.expect("contact").twist.to_degrees();
    assert!(twist > 5.0 && twist < 7.5, "twist at the start {twist} deg");
}

fn refused(dir: &Path, ground: &str) -> String {
    let path = dir.join("bad.toml");
    std::fs::write(&path, scene_text(TURN, ground, "")).expect("writes");
    let e = Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .err()
        .unwrap_or_else(|| panic!("accepted: {ground}"));
    format!("{e}")
}

#[test]
fn bad_heightfields_are_refused_with_their_file_line_or_pixel() {
    let dir: PathBuf = scratch("terrain_bad");
    let size = "size = [\"10 m\", \"10 m\"]";
    let e = refused(&dir, &format!("heightfield = \"missing.csv\"\n{size}"));
    assert!(
        e.contains("missing.csv") && e.contains("cannot read"),
        "{e}"
    );
    std::fs::write(dir.join("bad.csv"), "0,1,2\n3,x,5\n").expect("writes");
    let e = refused(&dir, &format!("heightfield = \"bad.csv\"\n{size}"));
    assert!(
        e.contains("bad.csv:2: column 2") && e.contains("not a number"),
        "{e}"
    );
    std::fs::write(dir.join("short.csv"), "0,1,2\n3,4\n").expect("writes");
    let e = refused(&dir, &format!("heightfield = \"short.csv\"\n{size}"));
    assert!(
        e.contains("short.csv:2: 2 heights where the first row has 3"),
        "{e}"
    );
    std::fs::write(dir.join("small.csv"), "0,1,2\n").expect("writes");
    let e = refused(&dir, &format!("heightfield = \"small.csv\"\n{size}"));
    assert!(
        e.contains("small.csv") && e.contains("at least 2 x 2"),
        "{e}"
    );
    std::fs::write(dir.join("nan.csv"), "0,1\nNaN,2\n").expect("writes");
    let e = refused(&dir, &format!("heightfield = \"nan.csv\"\n{size}"));
    assert!(
        e.contains("nan.csv:2: column 1") && e.contains("not finite"),
        "{e}"
    );
    std::fs::write(dir.join("junk.png"), b"not a png at all").expect("writes");
    let e = refused(
        &dir,
        &format!("heightfield = \"junk.png\"\n{size}\nheight_range = [\"0 m\", \"1 m\"]"),
    );
    assert!(e.contains("junk.png") && e.contains("not a PNG"), "{e}");
    write_png(&dir.join("ok.png"), 3, 3, &[0.0; 9], [0.0, 1.0]).expect("writes");
    let e = refused(&dir, &format!("heightfield = \"ok.png\"\n{size}"));
    assert!(e.contains("height_range"), "{e}");
    let e = refused(
        &dir,
        "heightfield = \"ok.png\"\nheight_range = [\"0 m\", \"1 m\"]",
    );
    assert!(e.contains("size"), "{e}");
    let e = refused(
        &dir,
        &format!(
            "heightfield = \"ok.png\"\n{size}\nheight_range = [\"0 m\", \"1 m\"]\nslope = \"5 deg\""
        ),
    );
    assert!(e.contains("ground.slope"), "{e}");
    let e = refused(
        &dir,
        "[[ground.patch]]\nsoil = \"nowhere\"\ncircle = [\"0 m\", \"0 m\", \"3 m\"]",
    );
    assert!(e.contains("unknown soil `nowhere`"), "{e}");
    let e = refused(
        &dir,
        &format!(
            "[[ground.patch]]\nsoil = \"weak\"\nrect = [\"5 m\", \"0 m\", \"1 m\", \"3 m\"]\n\n{SAND}"
        ),
    );
    assert!(
        e.contains("ground.patch.0.rect") && e.contains("x0 < x1"),
        "{e}"
    );
    assert!(matches!(
        Scene::parse(
            &scene_text(TURN, "size = [\"1 m\", \"1 m\"]", ""),
            Path::new("/x/s.toml"),
            &[]
        )
        .and_then(|s| s.compile())
        .map_err(|e| e.kind),
        Err(ErrorKind::Value)
    ));
}

#[test]
fn driving_off_the_heightfield_is_flagged() {
    let dir = scratch("terrain_off");
    // 20 m x 20 m about the origin, a gentle tilt: the vehicle leaves it at x = 10 m.
    let mut csv = String::new();
    for j in 0..11_u32 {
        let row: Vec<String> = (0..11_u32)
            .map(|i| format!("{:.3}", 0.02 * f64::from(i) + 0.01 * f64::from(j)))
            .collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    std::fs::write(dir.join("small.csv"), csv).expect("writes");
    let straight = "[drive]\nmode = \"steps\"\nleft = \"4 m/s\"\nright = \"4 m/s\"\nduration = \"5 s\"\n[[drive.steps]]\nat = \"1 s\"\nleft = \"4 m/s\"\n";
    let c = compile_at(
        &dir,
        "off.toml",
        &scene_text(
            straight,
            "heightfield = \"small.csv\"\nsize = [\"20 m\", \"20 m\"]",
            "",
        ),
    );
    let samples = run(&c);
    let off = |s: &Solution| s.warnings.iter().any(|w| w.code() == "off-heightfield");
    assert!(!off(&samples[0]), "on the grid at the start");
    let first = samples
        .iter()
        .find(|s| off(s))
        .expect("flagged once off the grid");
    // The front of the contact reaches x = 10 m with the CG L/2 (1.33 m) short of it.
    assert!(
        first.pose[0] > 8.0 && first.pose[0] < 10.0,
        "first flagged at x = {}",
        first.pose[0]
    );
    assert!(off(samples.last().expect("samples")));
}
