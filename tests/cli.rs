//! The command-line tool end to end: happy paths, JSON shape, `--set`, bad input (exit 2
//! with the place named) and no steady state (exit 3 with the best state).

#[path = "common/cli.rs"]
mod cli;
#[path = "common/files.rs"]
mod files;
#[cfg(feature = "gui")]
mod gpu;

use std::path::Path;
use std::process::Command;

use serde_json::Value;

use cli::{f, run, stdout_json as json};
use files::{edited_scene, place, scene};

fn default_scene() -> String {
    scene("m113_redwood_7b.toml").display().to_string()
}

#[test]
fn every_command_has_help_with_set() {
    for cmd in ["steady", "limit", "ratio-sweep", "simulate"] {
        let out = run(&[cmd, "--help"]);
        assert!(out.status.success(), "{cmd}");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("--set") && text.contains("--json") && text.contains("--csv"),
            "{cmd}: {text}"
        );
    }
}

#[test]
fn steady_json_has_every_documented_key() {
    let s = default_scene();
    let out = run(&["steady", &s, "--json"]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    for k in [
        "converged",
        "iterations",
        "residual",
        "v_x",
        "v_y",
        "yaw_rate",
        "speed",
        "radius",
        "side_slip",
        "pivot_offset",
        "icr_x",
        "icr_y",
        "xi_outer",
        "xi_inner",
        "steering_ratio",
        "turn",
        "lateral_accel_g",
        "power_total",
        "power_diff",
        "dissipation",
    ] {
        assert!(v.get(k).is_some(), "missing key {k}");
    }
    for side in ["left", "right"] {
        for k in [
            "speed",
            "slip_long",
            "tension",
            "normal_load",
            "min_pressure",
            "power",
            "sprocket_power",
        ] {
            assert!(v["tracks"][side][k].is_number(), "tracks.{side}.{k}");
        }
    }
    assert_eq!(v["converged"], Value::Bool(true));
    // The scene's drive: left 5 m/s, right 4 m/s; the faster left track turns it right.
    assert_eq!(f(&v, "tracks.left.speed"), 5.0);
    assert_eq!(f(&v, "tracks.right.speed"), 4.0);
    assert_eq!(v["turn"], "right");
    assert!(f(&v, "yaw_rate") < 0.0);
    assert!((f(&v, "steering_ratio") - 1.25).abs() < 1e-12);
    // Steady state: the path radius is v / |r|.
    let r = f(&v, "speed") / f(&v, "yaw_rate").abs();
    assert!((f(&v, "radius") - r).abs() < 1e-6 * r);
    // Power total is the sum of the tracks'.
    let pt = f(&v, "tracks.left.power") + f(&v, "tracks.right.power");
    assert!((f(&v, "power_total") - pt).abs() < 1e-6 * pt);
}

#[test]
fn straight_running_gives_nulls_not_nan() {
    let s = default_scene();
    let out = run(&["steady", &s, "--tracks", "4 m/s,4 m/s", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("NaN"));
    let v = json(&out);
    for k in [
        "radius",
        "pivot_offset",
        "icr_x",
        "icr_y",
        "xi_outer",
        "xi_inner",
    ] {
        assert!(
            v[k].is_null(),
            "{k} should be null in straight running: {}",
            v[k]
        );
    }
    assert_eq!(v["turn"], "straight");
}

#[test]
fn steady_by_radius_with_units() {
    let s = default_scene();
    let out = run(&[
        "steady", &s, "--radius", "64ft", "--speed", "8 m/s", "--turn", "left", "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    assert!((f(&v, "radius") - 64.0 * 0.3048).abs() < 1e-6);
    assert!((f(&v, "speed") - 8.0).abs() < 1e-9);
    assert_eq!(v["turn"], "left");
    // Left turn: the right track is outer and faster.
    assert!(f(&v, "tracks.right.speed") > f(&v, "tracks.left.speed"));
    // By ratio: the ratio is what was asked.
    let out = run(&[
        "steady", &s, "--ratio", "1.3", "--speed", "3", "--turn", "right", "--json",
    ]);
    let v = json(&out);
    assert!((f(&v, "steering_ratio") - 1.3).abs() < 1e-9);
}

#[test]
fn human_and_csv_output() {
    let s = default_scene();
    let out = run(&["steady", &s]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("m/s") && text.contains("kW") && text.contains("converged"),
        "{text}"
    );
    let out = run(&["steady", &s, "--us"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("ft/s") && text.contains("hp") && text.contains("lbf"),
        "{text}"
    );
    let out = run(&["steady", &s, "--csv"]);
    let text = String::from_utf8_lossy(&out.stdout);
    // The inputs come first, as a `#` comment block.
    assert!(text.starts_with("# "), "{text}");
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines.len(), 2, "{text}");
    let header: Vec<&str> = lines[0].split(',').collect();
    let row: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(header.len(), row.len());
    assert_eq!(header[0], "converged");
    let k = header
        .iter()
        .position(|h| *h == "tracks.left.speed")
        .expect("column");
    assert_eq!(row[k], "5.0");
}

#[test]
fn set_overrides_reach_the_model() {
    let s = default_scene();
    let out = run(&[
        "steady",
        &s,
        "--json",
        "--set",
        "drive.left=6 m/s",
        "--set",
        "vehicle.sprocket_power=\"120 kW\"",
        "--set",
        "solver.tension=paper",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    assert_eq!(f(&v, "tracks.left.speed"), 6.0);
    assert_eq!(f(&v, "power_available"), 120e3);
    // A bad override: exit 2, the argument named.
    let out = run(&["steady", &s, "--set", "vehicle.treed=2"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--set vehicle.treed=2") && err.contains("did you mean `tread`"),
        "{err}"
    );
}

fn bad(cmd: &str, path: &Path) -> String {
    let p = path.display().to_string();
    let out = run(&[cmd, &p]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{cmd} {p}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty(), "nothing on stdout");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn bad_input_exits_2_naming_the_place() {
    let (p, n) = edited_scene(
        "cli",
        "syntax",
        "m113_redwood_7b.toml",
        "tread",
        "tread = = 3",
    );
    let e = bad("steady", &p);
    assert!(e.contains(&place(&p, n, None)), "{e}");

    let (p, n) = edited_scene(
        "cli",
        "unknown",
        "m113_redwood_7b.toml",
        "contact_length",
        "contact_lenght = \"105 in\"",
    );
    let e = bad("steady", &p);
    assert!(
        e.contains(&place(&p, n, Some(1))) && e.contains("did you mean `contact_length`"),
        "{e}"
    );

    let (p, n) = edited_scene(
        "cli",
        "unit",
        "m113_redwood_7b.toml",
        "weight",
        "weight = \"18000 psi\"",
    );
    let e = bad("limit", &p);
    assert!(
        e.contains(&place(&p, n, Some(10))) && e.contains("vehicle.weight") && e.contains("lbf"),
        "{e}"
    );

    let (p, n) = edited_scene(
        "cli",
        "negative",
        "m113_redwood_7b.toml",
        "track_width",
        "track_width = \"-15 in\"",
    );
    let e = bad("simulate", &p);
    assert!(
        e.contains(&place(&p, n, Some(15))) && e.contains("vehicle.track_width"),
        "{e}"
    );

    let (p, n) = edited_scene(
        "cli",
        "nofile",
        "test140_fourier.toml",
        "table",
        "table = \"fourier/missing.csv\"",
    );
    let e = bad("simulate", &p);
    assert!(
        e.contains(&place(&p, n, Some(9))) && e.contains("missing.csv"),
        "{e}"
    );

    let (p, _) = edited_scene(
        "cli",
        "badcsv",
        "test140_fourier.toml",
        "table",
        "table = \"fourier/t.csv\"",
    );
    let dir = p.parent().expect("dir");
    std::fs::write(
        dir.join("fourier/t.csv"),
        "i,outer_A,outer_B,inner_A\n1,2,3,4\n",
    )
    .expect("write");
    let e = bad("simulate", &p);
    assert!(
        e.contains("t.csv:1:") && e.contains("inner_B") && e.contains("drive.table"),
        "{e}"
    );

    let e = bad("steady", Path::new("/nonexistent/scene.toml"));
    assert!(e.contains("/nonexistent/scene.toml"), "{e}");

    // Bad command-line values are bad input too.
    let s = default_scene();
    let out = run(&[
        "steady",
        &s,
        "--radius",
        "64 furlongs",
        "--speed",
        "3",
        "--turn",
        "left",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--radius"));
}

#[test]
fn no_steady_state_exits_3_with_the_best_state() {
    // 20 m/s on a 10 ft circle needs v^2/R = 13 g of lateral force: far beyond any soil
    // shear strength here (A + C_d = 8.25 psi over the contact is about 1.4 W), so no
    // steady state exists.
    let s = default_scene();
    let out = run(&[
        "steady", &s, "--radius", "10ft", "--speed", "20 m/s", "--turn", "right", "--json",
    ]);
    cli::assert_exit(&out, 3);
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(false));
    assert!(f(&v, "residual") > 1e-6);
}

#[test]
fn limit_reports_a_governing_criterion() {
    let s = scene("report_steady_R064ft.toml").display().to_string();
    let out = run(&["limit", &s, "--radius", "64ft", "--json"]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    let limits = v["limits"].as_array().expect("array");
    assert_eq!(limits.len(), 1);
    let l = &limits[0];
    let known = [
        "power",
        "slip-jump",
        "pivot-at-front",
        "radius-jump",
        "roll-over",
        "spin-out",
        "search-bound",
    ];
    assert!(
        known.contains(&l["governing"].as_str().unwrap_or("?")),
        "{l}"
    );
    assert!(f(l, "speed_limit") > 1.0);
    // The state at the limit is on the requested radius, at the limit speed.
    assert!((f(l, "state.radius") - 64.0 * 0.3048).abs() < 1e-6);
    assert!((f(l, "state.speed") - f(l, "speed_limit")).abs() < 1e-9);
    let out = run(&["limit", &s, "--radius", "64ft"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("governed by") && text.contains("m/s"),
        "{text}"
    );
}

/// The report's six radii through `limit` (the radii come from the scene's `[run] radii`):
/// at the scene's sprocket power every radius names a criterion and stays within the power
/// the sprockets deliver (`PT`, A61, is within 1 % of it on this level ground);
/// with `--set` of 120 kW, power governs everywhere at docs/model.md's independent figures.
#[test]
fn limit_on_the_report_radii() {
    let s = scene("report_steady_R034ft.toml").display().to_string();
    let out = run(&["limit", &s, "--json"]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    let limits = v["limits"].as_array().expect("array");
    assert_eq!(limits.len(), 6, "{v}");
    for l in limits {
        let available = f(l, "power_available");
        assert!(
            l["governing"].as_str().is_some_and(|g| !g.is_empty()),
            "{l}"
        );
        assert!(
            f(l, "state.sprocket_power_total") <= available * (1.0 + 1e-3),
            "{l}"
        );
        assert!(f(l, "state.power_total") <= available * 1.01, "{l}");
    }
    let out = run(&[
        "limit",
        &s,
        "--json",
        "--set",
        "vehicle.sprocket_power=\"120 kW\"",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    let want_ft_s = [27.0, 37.0, 41.0, 45.0, 47.0, 50.0];
    let limits = v["limits"].as_array().expect("array");
    assert_eq!(limits.len(), 6);
    for (l, w) in limits.iter().zip(want_ft_s) {
        assert_eq!(l["governing"].as_str(), Some("power"), "{l}");
        let v_ft_s = f(l, "speed_limit") / 0.3048;
        assert!(
            (v_ft_s - w).abs() <= 0.03 * w,
            "{v_ft_s} ft/s against about {w}"
        );
    }
}

#[test]
fn ratio_sweep_tightens_with_ratio() {
    let s = default_scene();
    let out = run(&[
        "ratio-sweep",
        &s,
        "--ratios",
        "1.2:1.4:0.1",
        "--speed",
        "3 m/s",
        "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    let pts = v["points"].as_array().expect("points");
    assert_eq!(pts.len(), 3);
    let radii: Vec<f64> = pts.iter().map(|p| f(p, "radius")).collect();
    // A larger speed ratio between the tracks turns tighter.
    assert!(radii[0] > radii[1] && radii[1] > radii[2], "{radii:?}");
    for (p, e) in pts.iter().zip([1.2, 1.3, 1.4]) {
        assert!((f(p, "steering_ratio") - e).abs() < 1e-9);
    }
    let out = run(&[
        "ratio-sweep",
        &s,
        "--ratios",
        "1.2,1.5",
        "--speed",
        "3",
        "--csv",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    let body: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(body.len(), 3, "{text}");
    assert!(body[0].starts_with("ratio,converged,radius"), "{text}");
}

#[test]
fn simulate_summary_and_histories() {
    let s = default_scene();
    let out = run(&[
        "simulate",
        &s,
        "--duration",
        "2 s",
        "--rate",
        "5 Hz",
        "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    let samples = v["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 11, "0 to 2 s every 0.2 s");
    assert_eq!(f(&samples[0], "time"), 0.0);
    assert!((f(&samples[10], "time") - 2.0).abs() < 1e-12);
    assert!((f(&v, "summary.duration") - 2.0).abs() < 1e-12);
    for k in [
        "mean_speed",
        "distance",
        "peak_lateral_accel_g",
        "mean_power",
    ] {
        assert!(v["summary"][k].is_number(), "{k}");
    }
    // The drive holds the tracks at 5 and 4 m/s.
    assert_eq!(f(&samples[5], "tracks.left.speed"), 5.0);
    let out = run(&["simulate", &s, "--duration", "1s", "--csv"]);
    let all = String::from_utf8_lossy(&out.stdout);
    assert!(all.starts_with("# "), "the inputs first: {all}");
    let body: Vec<&str> = all.lines().filter(|l| !l.starts_with('#')).collect();
    let text = body.join("\n");
    assert!(text.starts_with("time,x,y,psi,"), "{text}");
    assert_eq!(body.len(), 1 + 11, "header + 0..1 s at the scene's 10 Hz");
    let out = run(&["simulate", &s, "--duration", "1s"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("mean speed") && text.contains("fitted circle radius"),
        "{text}"
    );
}

#[test]
fn simulate_a_fourier_field_test() {
    let s = scene("test140_fourier.toml").display().to_string();
    let out = run(&[
        "simulate",
        &s,
        "--duration",
        "3 s",
        "--rate",
        "1 Hz",
        "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    let samples = v["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 4);
    // Starts from rest as the scene says.
    assert_eq!(f(&samples[0], "speed"), 0.0);
}

#[cfg(feature = "gui")]
#[test]
fn render_writes_a_png_of_the_requested_size() {
    let dir = files::scratch("cli", "render");
    let out = dir.join("frame.png");
    let s = default_scene();
    // Bad input: exit 2 with the argument named (before any adapter is looked for).
    for (args, what) in [
        (vec!["--size", "12x"], "--size"),
        (vec!["--camera", "side"], "--camera"),
        (vec!["--time", "3 s"], "--time"),
    ] {
        let mut a = vec!["render", s.as_str(), "-o", out.to_str().expect("utf-8")];
        a.extend(args);
        let o = run(&a);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(what),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    if !gpu::available("cli::render_writes_a_png_of_the_requested_size") {
        let _ = std::fs::remove_dir_all(&dir);
        return;
    }
    let o = run(&[
        "render",
        &s,
        "-o",
        out.to_str().expect("utf-8"),
        "--size",
        "320x180",
        "--camera",
        "top",
    ]);
    cli::assert_exit(&o, 0);
    let img = tracksteer::render::Image::read_png(&out).expect("a PNG");
    assert_eq!((img.width, img.height), (320, 180));
    // A transient scene at a chosen time.
    let t = scene("test140_fourier.toml").display().to_string();
    let o = run(&[
        "render",
        &t,
        "-o",
        out.to_str().expect("utf-8"),
        "--size",
        "160x90",
        "--time",
        "5 s",
    ]);
    cli::assert_exit(&o, 0);
    assert!(String::from_utf8_lossy(&o.stdout).contains("t = 5.00 s"));
    // Without a scene: the built-in default scene, from a folder with no scenes/ in it
    // (as an installed binary is run); the same frame as the file's.
    let builtin = dir.join("builtin.png");
    let o = Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args([
            "render",
            "-o",
            builtin.to_str().expect("utf-8"),
            "--size",
            "320x180",
        ])
        .current_dir(std::env::temp_dir())
        .output()
        .expect("runs");
    cli::assert_exit(&o, 0);
    let o = run(&[
        "render",
        &s,
        "-o",
        out.to_str().expect("utf-8"),
        "--size",
        "320x180",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let a = tracksteer::render::Image::read_png(&builtin).expect("a PNG");
    let b = tracksteer::render::Image::read_png(&out).expect("a PNG");
    assert!(a.rgba == b.rgba, "the built-in scene draws as its file");
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(feature = "gui")]
#[test]
fn the_sandbox_without_a_display_says_so_and_names_the_headless_commands() {
    for args in [
        &[][..],
        &["sandbox"][..],
        &["sandbox", "scenes/teach_sand.toml"][..],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_tracksteer"))
            .args(args)
            .current_dir(files::root())
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("no display"), "{err}");
        assert!(err.contains("tracksteer render"), "{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// `tracksteer <scene.toml>` is the sandbox on that scene (here without a display, so it
/// fails fast with the sandbox's own message); command names stay commands, and a word that
/// is neither is a usage error naming the commands.
#[cfg(feature = "gui")]
#[test]
fn a_scene_alone_opens_the_sandbox_and_commands_stay_unambiguous() {
    let bare = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_tracksteer"))
            .args(args)
            .current_dir(files::root())
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("runs")
    };
    for args in [
        &["scenes/teach_sand.toml"][..],
        &["scenes/m113_redwood_7b.toml"][..],
        // A name ending in .toml is a scene even before it is looked for.
        &["not/yet/written.toml"][..],
    ] {
        let out = bare(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("no display"), "{args:?}: {err}");
        assert!(err.contains("tracksteer render"), "{err}");
        assert!(err.contains("tracksteer simulate"), "{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // `steady` is the command (its own usage error: the scene argument is missing), not a
    // scene named "steady".
    let out = bare(&["steady"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("tracksteer steady"), "{err}");
    assert!(!err.contains("no display"), "{err}");
    // A typo is neither a command nor a scene.
    let out = bare(&["stedy"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("neither a command nor a scene"), "{err}");
    assert!(err.contains("steady") && err.contains("sandbox"), "{err}");
    assert!(err.contains("did you mean 'steady'"), "{err}");
    // A scene and a command together are refused.
    let out = bare(&["scenes/teach_sand.toml", "steady"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("no display"));
}

/// The M113's tread `B` (85 in), m: a path of radius above 1000 B is straight running.
const TREAD: f64 = 85.0 * 0.0254;

/// The warnings of a JSON state against the conditions computed here from the same JSON
/// (issue 16): power against the available, the pivot against `L/2` (in a turn: radius at
/// most 1000 treads), the least pressure without the tension relief, the CG speed against
/// `2 max |V_j| + 1 m/s`.
fn check_warnings(state: &Value, half_length: f64) {
    let codes: Vec<&str> = state["warnings"]
        .as_array()
        .expect("warnings is a list")
        .iter()
        .map(|w| w["code"].as_str().expect("a code"))
        .collect();
    let has = |c: &str| codes.contains(&c);
    assert_eq!(
        has("power-over-available"),
        f(state, "power_total") > f(state, "power_available"),
        "{codes:?}"
    );
    let turning = state["radius"]
        .as_f64()
        .is_some_and(|r| r.abs() <= 1000.0 * TREAD);
    let beyond = turning
        && state["icr_x"]
            .as_f64()
            .is_some_and(|x| x.abs() > half_length);
    assert_eq!(has("pivot-beyond-contact"), beyond, "{codes:?}");
    let least =
        f(state, "tracks.left.min_base_pressure").min(f(state, "tracks.right.min_base_pressure"));
    assert_eq!(has("lift-off"), least < 0.0, "{codes:?}");
    let vmax = f(state, "tracks.left.speed")
        .abs()
        .max(f(state, "tracks.right.speed").abs());
    assert_eq!(
        has("cg-faster-than-tracks"),
        f(state, "speed") > 2.0 * vmax + 1.0,
        "{codes:?}"
    );
    for w in state["warnings"].as_array().expect("list") {
        assert!(!w["message"].as_str().expect("a message").is_empty());
    }
}

/// Straight running across a slope side-slips a little and yaws a little, so its hull ICR
/// lies tens of metres away: that is no pivot beyond the contact and no other branch.
#[test]
fn a_slope_traverse_is_straight_running_without_flags() {
    let s = scene("teach_slope_traverse.toml").display().to_string();
    let v = json(&run(&["steady", &s, "--json"]));
    assert!(
        f(&v, "radius") > 1000.0 * TREAD && f(&v, "icr_x").abs() > 10.0,
        "the case this test is about: {v}"
    );
    assert_eq!(v["warnings"], serde_json::json!([]), "{v}");
    check_warnings(&v, 0.5 * 105.0 * 0.0254);
}

#[test]
fn steady_states_carry_their_warnings() {
    let s = default_scene();
    let half = 0.5 * 105.0 * 0.0254;
    // An ordinary turn: no warnings.
    let v = json(&run(&["steady", &s, "--json"]));
    assert_eq!(v["warnings"], serde_json::json!([]));
    check_warnings(&v, half);
    // Issue 16: ratio 2.4 at 5 m/s converges to a spun-out state; it is printed with its
    // flags (exit 0: it converged).
    let out = run(&[
        "steady", &s, "--ratio", "2.4", "--speed", "5", "--turn", "right", "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = json(&out);
    check_warnings(&v, half);
    let codes = v["warnings"].to_string();
    assert!(
        codes.contains("power-over-available") && codes.contains("pivot-beyond-contact"),
        "{codes}"
    );
    // Human output lists them.
    let out = run(&[
        "steady", &s, "--ratio", "2.4", "--speed", "5", "--turn", "right",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("WARNING power-over-available"), "{text}");
}

/// Issue 16: the ratio sweep at 8 m/s follows one branch and ends at the spin-out fold;
/// the ratios beyond it have no steady turn on this branch (exit 3 with the reason).
#[test]
fn ratio_sweep_ends_where_its_branch_ends() {
    let s = default_scene();
    let half = 0.5 * 105.0 * 0.0254;
    let out = run(&[
        "ratio-sweep",
        &s,
        "--ratios",
        "1.1:2.4:0.1",
        "--speed",
        "8 m/s",
        "--json",
    ]);
    cli::assert_exit(&out, 3);
    let v = json(&out);
    let pts = v["points"].as_array().expect("points");
    assert_eq!(pts.len(), 14);
    let end = f(&v, "end.ratio");
    assert_eq!(v["end"]["fold"], Value::Bool(true));
    check_warnings(&v["end"]["state"], half);
    for p in pts {
        let ratio = f(p, "ratio");
        if ratio < end {
            assert_eq!(p["converged"], Value::Bool(true), "ratio {ratio}");
            check_warnings(p, half);
        } else {
            assert_eq!(p["converged"], Value::Bool(false), "ratio {ratio}");
            let e = p["error"].as_str().expect("a reason");
            assert!(e.contains("no steady turn on this branch"), "{e}");
        }
    }
    let out = run(&[
        "ratio-sweep",
        &s,
        "--ratios",
        "1.1:2.4:0.1",
        "--speed",
        "8 m/s",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("the branch ends at ratio"), "{text}");
}

/// Rows `(series, x, y)` of a `figures` CSV.
fn figure_rows(path: &Path) -> Vec<(String, f64, f64)> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .skip(1)
        .map(|l| {
            let mut it = l.rsplitn(3, ',');
            let y: f64 = it.next().and_then(|v| v.parse().ok()).expect("y");
            let x: f64 = it.next().and_then(|v| v.parse().ok()).expect("x");
            (
                it.next().expect("series").trim_matches('"').to_owned(),
                x,
                y,
            )
        })
        .collect()
}

#[test]
fn figures_are_the_commands_own_numbers_and_the_index_says_what_is_lost() {
    let dir = files::fresh_dir("figures");
    let scenes = files::scenes_dir().display().to_string();
    let out_dir = dir.display().to_string();
    let only = "fig011,fig032,fig093,fig096,fig107,fig108";
    let out = run(&[
        "figures", "--out", &out_dir, "--scenes", &scenes, "--only", only,
    ]);
    cli::assert_exit(&out, 0);
    // The vehicle speed of test 140 (Figure 93) is `simulate`'s, in ft/s.
    let sim = run(&[
        "simulate",
        &scene("test140_fourier.toml").display().to_string(),
        "--json",
    ]);
    cli::assert_exit(&sim, 0);
    let samples = json(&sim)["samples"].as_array().expect("samples").clone();
    let rows = figure_rows(&dir.join("fig093.csv"));
    assert_eq!(rows.len(), samples.len());
    for ((_, t, v), s) in rows.iter().zip(&samples) {
        assert_eq!(*t, f(s, "time"));
        assert!((v * 0.3048 - f(s, "speed")).abs() <= 1e-12 * f(s, "speed").abs().max(1.0));
    }
    // Its path (Figure 96) in ft.
    let path = figure_rows(&dir.join("fig096.csv"));
    let last = samples.last().expect("a sample");
    let (_, x, y) = path.last().expect("a point");
    assert!((x * 0.3048 - f(last, "x")).abs() < 1e-9 && (y * 0.3048 - f(last, "y")).abs() < 1e-9);
    // The static envelope of series 131-134 (Figure 11) starts at the cohesion A - M.
    let env = figure_rows(&dir.join("fig011.csv"));
    assert_eq!(
        (env[0].1, (env[0].2 - (5.4 - 3.65)).abs() < 1e-9),
        (0.0, true),
        "{:?}",
        env[0]
    );
    assert!(
        env.windows(2).all(|w| w[1].2 >= w[0].2),
        "the envelope rises with the normal stress"
    );
    // Figure 107: radius falls with the steering ratio and lies above the kinematic radius.
    let f107 = figure_rows(&dir.join("fig107.csv"));
    let model: Vec<&(String, f64, f64)> = f107.iter().filter(|r| r.0 == "model").collect();
    let kinematic: Vec<&(String, f64, f64)> = f107
        .iter()
        .filter(|r| r.0.starts_with("kinematic"))
        .collect();
    assert!(model.len() > 10 && model.windows(2).all(|w| w[1].2 < w[0].2));
    for m in &model {
        let k = kinematic.iter().find(|k| k.1 == m.1).expect("same ratios");
        assert!(
            m.2 > k.2,
            "slip makes the turn wider than kinematic at ratio {}",
            m.1
        );
    }
    // A test without a Fourier table is lost, and no file is written for it.
    assert!(!dir.join("fig032.png").exists() && !dir.join("fig032.csv").exists());
    for n in ["011", "093", "096", "107", "108"] {
        assert!(dir.join(format!("fig{n}.png")).is_file(), "fig{n}.png");
    }
    let index = std::fs::read_to_string(dir.join("index.md")).expect("index.md");
    let row = |n: u32| {
        index
            .lines()
            .find(|l| l.starts_with(&format!("| {n} |")))
            .unwrap_or_else(|| panic!("no row for Figure {n}"))
            .to_owned()
    };
    assert_eq!(
        (1..=112)
            .filter(|n| index.contains(&format!("\n| {n} |")))
            .count(),
        112
    );
    assert!(
        row(32).contains("lost: no Fourier table survives for test 101"),
        "{}",
        row(32)
    );
    assert!(
        row(93).contains("partial") && row(93).contains("fig093.png"),
        "{}",
        row(93)
    );
    assert!(
        row(14).contains("lost: Table 2's row of series 98-102 is lost"),
        "{}",
        row(14)
    );
    assert!(row(21).contains("lost: a schematic"), "{}", row(21));
    assert!(row(94).contains("not drawn in this run"), "{}", row(94));
    // Figure 108 compares what governs at the report's radii.
    assert!(
        index.contains("| 108 | what governs at 63.69 ft | stability |"),
        "{index}"
    );
    // A figure the report does not have is bad input.
    let bad = run(&["figures", "--out", &out_dir, "--only", "fig113"]);
    cli::assert_exit(&bad, 2);
    assert!(
        cli::stderr(&bad).contains("Figures 1-112"),
        "{}",
        cli::stderr(&bad)
    );
}
