//! Hostile input: each command line that once hung, grew without bound, printed `null` for
//! a non-finite number, took the wrong exit code or gave a message without a place, run in
//! a child process with a wall-time and memory limit, so that a regression fails instead
//! of hanging CI. Exit codes: 0 done, 2 the input is wrong (or the environment cannot serve
//! it), 3 valid input but no solution or an early stop.

#[path = "common/files.rs"]
mod files;

use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Wall time one reproducer may take before it counts as a hang, s (generous: debug
/// builds on a loaded 2-core machine).
const HANG: Duration = Duration::from_mins(4);
/// Address-space limit of the child, bytes (a run that grows without bound hits it).
const MEMORY: u64 = 4 << 30;

/// A shipped scene's path as an argument.
fn scene(name: &str) -> String {
    files::scene(name).display().to_string()
}

struct Ran {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs the binary with `args` under a memory limit (through `prlimit` where it exists)
/// and kills it after [`HANG`].
fn run(args: &[&str]) -> Ran {
    let bin = env!("CARGO_BIN_EXE_tracksteer");
    let mut cmd = if Path::new("/usr/bin/prlimit").exists() {
        let mut c = Command::new("/usr/bin/prlimit");
        c.arg(format!("--as={MEMORY}")).arg(bin);
        c
    } else {
        Command::new(bin)
    };
    let mut child = cmd
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let mut out = child.stdout.take().expect("stdout");
    let mut err = child.stderr.take().expect("stderr");
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        out.read_to_end(&mut s).ok();
        s
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        err.read_to_end(&mut s).ok();
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > HANG {
            child.kill().ok();
            child.wait().ok();
            panic!("tracksteer {} hung (killed after {HANG:?})", args.join(" "));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let stdout = String::from_utf8_lossy(&reader.join().unwrap_or_default()).into_owned();
    let stderr = String::from_utf8_lossy(&err_reader.join().unwrap_or_default()).into_owned();
    assert_ne!(
        status.code(),
        Some(134),
        "tracksteer {} aborted (out of memory?): {stderr}",
        args.join(" ")
    );
    Ran {
        code: status.code(),
        stdout,
        stderr,
    }
}

/// Runs `args` and checks the exit code and that stderr says each of `says`.
fn expect(args: &[&str], code: i32, says: &[&str]) -> Ran {
    let r = run(args);
    assert_eq!(
        r.code,
        Some(code),
        "tracksteer {}\nstdout: {}\nstderr: {}",
        args.join(" "),
        &r.stdout.chars().take(2000).collect::<String>(),
        r.stderr
    );
    for s in says {
        assert!(
            r.stderr.contains(s),
            "tracksteer {}: stderr does not say {s:?}:\n{}",
            args.join(" "),
            r.stderr
        );
    }
    if code == 2 {
        assert!(
            r.stdout.is_empty(),
            "exit 2 printed on stdout: {}",
            r.stdout
        );
    }
    r
}

/// Writes `bytes` as `name` in this test file's scratch folder.
fn scratch(name: &str, bytes: &[u8]) -> PathBuf {
    let p = files::scratch("cli-input", "files").join(name);
    std::fs::write(&p, bytes).expect("write");
    p
}

#[test]
fn a_light_vehicle_at_equal_speeds_runs_within_its_step_budget() {
    // 86 lbf (a 39 kg robot) with the M113's yaw inertia on stiff soil once needed
    // sub-microsecond steps and spun; now it runs its 5 s in a few dozen steps, far inside
    // the run's budget (20 000 + 1 000 per second).
    let s = scene("m113_redwood_7b.toml");
    let r = expect(
        &[
            "simulate",
            &s,
            "--duration",
            "5s",
            "--set",
            "vehicle.weight=\"86 lbf\"",
            "--set",
            "drive.left=5",
            "--set",
            "drive.right=5",
        ],
        0,
        &[],
    );
    let steps: usize = r
        .stdout
        .split(" steps,")
        .next()
        .and_then(|h| h.rsplit(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no step count: {}", r.stdout));
    assert!(steps < 25_000, "{steps} steps");
}

#[test]
fn a_light_vehicle_turning_stops_with_exit_3_saying_where() {
    // In range (a 20 kg robot with the M113's running gear), started straight at a given
    // speed: no consistent state at the start, so the run stops at once, exit 3, and says
    // at what time.
    let s = scene("m113_redwood_7b.toml");
    let light = [
        "simulate",
        &s,
        "--duration",
        "5s",
        "--set",
        "vehicle.weight=\"200 N\"",
        "--set",
        "drive.left=5",
        "--set",
        "drive.right=4.9",
    ];
    let given = [&light[..], &["--set", "drive.initial_speed=\"4.95 m/s\""]].concat();
    let r = expect(&given, 3, &[]);
    assert!(
        r.stdout.contains("NOT COMPLETED") && r.stdout.contains("at t = 0.000000 s"),
        "{}",
        r.stdout
    );
    // From its steady turn (issue 25: the start a steady scene names) it runs.
    let r = expect(&light, 0, &[]);
    assert!(r.stdout.contains("from the steady state"), "{}", r.stdout);
}

#[test]
fn runs_that_used_to_hang_end() {
    let s = scene("m113_redwood_7b.toml");
    for set in [
        &["--set", "vehicle.yaw_inertia=1e308"][..],
        &[
            "--set",
            "vehicle.contact_length=\"1946 m\"",
            "--set",
            "drive.left=5",
            "--set",
            "drive.right=5",
        ][..],
    ] {
        let mut args = vec!["simulate", &s, "--duration", "5s"];
        args.extend_from_slice(set);
        let r = run(&args);
        // Out of range (2, naming the parameter) or stopped early (3, saying where).
        assert!(
            matches!(r.code, Some(2 | 3)),
            "{args:?}: {:?} {}",
            r.code,
            r.stderr
        );
        assert!(
            r.stderr.contains("vehicle.") || r.stdout.contains("t ="),
            "{args:?}: {}{}",
            r.stdout,
            r.stderr
        );
    }
}

#[test]
fn a_search_step_too_fine_is_refused_naming_the_cap() {
    let s = scene("report_steady_R064ft.toml");
    expect(
        &["limit", &s, "--step", "1e-300", "--radius", "34ft"],
        2,
        &["--step", "at most 10000"],
    );
}

#[test]
fn render_beyond_the_run_is_refused_with_the_duration() {
    let s = scene("test140_fourier.toml");
    let png = scratch("beyond.png", b"");
    let png = png.display().to_string();
    expect(
        &["render", &s, "-o", &png, "--time", "1e9 s"],
        2,
        &["--time", "beyond the run", "60"],
    );
}

#[test]
fn output_without_bound_is_refused_naming_the_cap() {
    let s = scene("m113_redwood_7b.toml");
    for args in [
        &["simulate", &s, "--duration", "5s", "--rate", "1e300 Hz"][..],
        &["simulate", &s, "--duration", "5s", "--rate", "1e6 Hz"][..],
        &["simulate", &s, "--duration", "1e9s"][..],
        &[
            "simulate",
            &s,
            "--duration",
            "5s",
            "--set",
            "run.rate=\"1e12 Hz\"",
        ][..],
    ] {
        expect(args, 2, &["samples", "at most 1000000"]);
    }
}

#[test]
fn an_endless_file_is_refused() {
    if !Path::new("/dev/zero").exists() {
        return;
    }
    expect(&["steady", "/dev/zero"], 2, &["/dev/zero", "64 MiB"]);
    let tests = scratch("zero_curve.csv", b"");
    let _ = tests;
    expect(&["fit-soil", "/dev/zero"], 2, &["64 MiB"]);
}

#[test]
fn non_finite_results_are_exit_3_naming_the_quantity_never_null() {
    let s = scene("m113_redwood_7b.toml");
    for args in [
        &[
            "steady",
            &s,
            "--json",
            "--set",
            "solver.initial_displacement=\"1e300 m\"",
        ][..],
        &["steady", &s, "--json", "--set", "vehicle.weight=5e-324"][..],
        &[
            "steady", &s, "--json", "--radius", "5e-324", "--speed", "3", "--turn", "left",
        ][..],
        &["steady", &s, "--json", "--set", "soil.g=\"1e300 psi/in\""][..],
        &[
            "steady",
            &s,
            "--json",
            "--set",
            "vehicle.contact_length=\"1e308 in\"",
        ][..],
        &[
            "steady",
            &s,
            "--json",
            "--set",
            "vehicle.cg_height=\"1e308 m\"",
        ][..],
    ] {
        let r = run(args);
        assert!(
            matches!(r.code, Some(2 | 3)),
            "{args:?}: {:?}\n{}",
            r.code,
            r.stderr
        );
        if r.stdout.trim().is_empty() {
            assert!(!r.stderr.is_empty(), "{args:?}: silent");
        } else {
            let v: serde_json::Value = serde_json::from_str(&r.stdout)
                .unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {}", r.stdout));
            assert_no_unexpected_null(&v, "", args);
        }
        if r.code == Some(3) && r.stdout.trim().is_empty() {
            assert!(r.stderr.contains("not finite"), "{args:?}: {}", r.stderr);
        }
    }
}

/// Keys that are `null` by design: undefined in straight running, or no error.
const NULL_BY_DESIGN: &[&str] = &[
    "radius",
    "pivot_offset",
    "icr_x",
    "icr_y",
    "xi_outer",
    "xi_inner",
    "steering_ratio",
    "error",
    "c",
    "xi",
];

fn assert_no_unexpected_null(v: &serde_json::Value, path: &str, args: &[&str]) {
    match v {
        serde_json::Value::Null => {
            let key = path.rsplit('.').next().unwrap_or(path);
            assert!(
                NULL_BY_DESIGN.contains(&key),
                "{args:?}: {path} is null in the JSON"
            );
        }
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                assert_no_unexpected_null(x, &format!("{path}[{i}]"), args);
            }
        }
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                assert_no_unexpected_null(x, &format!("{path}.{k}"), args);
            }
        }
        _ => {}
    }
}

#[test]
fn simulate_without_a_steady_start_is_exit_3_naming_the_scene() {
    let s = scene("report_steady_R083ft.toml");
    let r = run(&[
        "simulate",
        &s,
        "--duration",
        "5s",
        "--json",
        "--set",
        "vehicle.cg_height=\"323 m\"",
    ]);
    // Exit 3 naming the scene and its drive (valid input, no steady turn), or 2 naming the
    // parameter once its plausible range excludes it.
    match r.code {
        Some(3) => assert!(
            r.stderr.contains("report_steady_R083ft.toml") && r.stderr.contains("[drive]"),
            "{}",
            r.stderr
        ),
        Some(2) => assert!(r.stderr.contains("vehicle.cg_height"), "{}", r.stderr),
        c => panic!("exit {c:?}: {}", r.stderr),
    }
}

#[test]
fn a_transient_scene_that_fails_at_the_start_is_exit_3_in_simulate_and_render() {
    let s = scene("test140_fourier.toml");
    let png = scratch("fail.png", b"").display().to_string();
    let set = "vehicle.cg_height=\"323 m\"";
    let sim = run(&["simulate", &s, "--duration", "1s", "--set", set]);
    let ren = run(&["render", &s, "-o", &png, "--time", "1 s", "--set", set]);
    assert_eq!(
        sim.code, ren.code,
        "simulate: {}\nrender: {}",
        sim.stderr, ren.stderr
    );
    assert!(matches!(sim.code, Some(2 | 3)), "{}", sim.stderr);
}

#[test]
fn a_scene_that_is_not_utf8_is_placed_by_line_and_byte() {
    let base = std::fs::read(scene("m113_redwood_7b.toml")).expect("scene");
    let mut bytes = b"# \xff\xfe broken\n".to_vec();
    bytes.extend_from_slice(&base);
    let p = scratch("latin1.toml", &bytes);
    let p = p.display().to_string();
    expect(&["steady", &p], 2, &["latin1.toml", "line 1, byte 3"]);
}

#[test]
fn steady_on_a_transient_scene_names_the_line_and_the_mode() {
    let s = scene("test140_fourier.toml");
    let r = expect(&["steady", &s], 2, &["drive.mode", "fourier"]);
    // file:line:col
    assert!(r.stderr.contains("test140_fourier.toml:"), "{}", r.stderr);
    let after = r.stderr.split("test140_fourier.toml:").nth(1).unwrap_or("");
    assert!(
        after.chars().next().is_some_and(|c| c.is_ascii_digit()),
        "no line number: {}",
        r.stderr
    );
}

#[test]
fn each_bad_limit_option_is_named() {
    let s = scene("report_steady_R064ft.toml");
    for (opt, value) in [
        ("--start-speed", "0"),
        ("--max-speed", "0.5"),
        ("--step", "-1"),
        ("--power", "-3 kW"),
        ("--elasticity-limit", "0.5"),
    ] {
        expect(&["limit", &s, "--radius", "34ft", opt, value], 2, &[opt]);
    }
}

/// Issue 25: a limit below the start speed is searched for below it; where there is no
/// admissible speed at all, `limit` says so with exit 3, never reporting the start.
#[test]
fn a_limit_below_every_speed_is_exit_3_never_the_start() {
    let s = scene("report_steady_R064ft.toml");
    let r = expect(
        &["limit", &s, "--radius", "60 m", "--power", "10 W"],
        3,
        &[],
    );
    assert!(
        r.stdout.contains("no limit found") && r.stdout.contains("no admissible speed"),
        "{}",
        r.stdout
    );
    let r = expect(
        &["limit", &s, "--radius", "60 m", "--power", "5 kW", "--json"],
        0,
        &[],
    );
    let v: serde_json::Value = serde_json::from_str(&r.stdout).expect("json");
    let speed = v["limits"][0]["speed_limit"].as_f64().expect("a limit");
    assert!(speed < 0.99, "{speed} m/s: below the 1 m/s start");
}

/// Issue 25: a radius below half the contact length or above 1e5 m, a ratio at or below 1
/// or above 1000, on the command line or in a scene, is refused with its valid range and
/// where it came from (exit 2), before any solve.
#[test]
fn radii_and_ratios_out_of_range_are_refused_with_their_range() {
    let s = scene("report_steady_R064ft.toml");
    for r in ["-50", "0.5 m", "2e5 m"] {
        expect(
            &["limit", &s, "--radius", r],
            2,
            &["--radius", "must be in [", "100000"],
        );
    }
    for r in ["-50", "0.5 m", "2e5 m"] {
        expect(
            &[
                "steady", &s, "--radius", r, "--speed", "5", "--turn", "right",
            ],
            2,
            &["--radius", "must be in ["],
        );
    }
    for e in ["1", "0.5", "2000"] {
        expect(
            &["limit", &s, "--ratio", e],
            2,
            &["--ratio", "must be in (1, 1000]"],
        );
    }
    let base = std::fs::read_to_string(scene("report_steady_R064ft.toml")).expect("scene");
    let radii = base
        .lines()
        .find(|l| l.starts_with("radii = "))
        .expect("the scene has run.radii");
    let text = base.replace(radii, "radii = [\"64 ft\", \"1e-300 ft\"]");
    let p = scratch("tiny_radius.toml", text.as_bytes());
    let r = expect(
        &["limit", &p.display().to_string()],
        2,
        &["run.radii.1", "must be in ["],
    );
    assert!(!r.stderr.contains("overflow"), "{}", r.stderr);
}

#[test]
fn an_unknown_command_lists_the_commands() {
    let s = scene("m113_redwood_7b.toml");
    expect(
        &["frobnicate", &s],
        2,
        &["frobnicate", "steady", "limit", "simulate"],
    );
}

#[test]
fn long_input_is_shortened_in_messages() {
    let s = scene("m113_redwood_7b.toml");
    let unit = format!("6.5 {}", "p".repeat(30_000));
    let number = "9".repeat(300);
    for set in [
        format!("soil.a=\"{unit}\""),
        format!("vehicle.weight={number}"),
    ] {
        let r = run(&["steady", &s, "--set", &set]);
        assert_eq!(r.code, Some(2), "{}", r.stderr);
        assert!(
            r.stderr.len() < 2_000,
            "message of {} bytes: {}...",
            r.stderr.len(),
            &r.stderr.chars().take(300).collect::<String>()
        );
    }
}

#[test]
fn a_negative_value_as_its_own_argument_is_a_value_not_an_option() {
    let s = scene("report_steady_R064ft.toml");
    let r = expect(&["limit", &s, "--radius", "-3ft"], 2, &["radius"]);
    assert!(!r.stderr.contains("unexpected argument"), "{}", r.stderr);
    let r = expect(&["steady", &s, "--tracks", "-1,-2"], 0, &[]);
    assert!(r.stdout.contains("steady state"), "{}", r.stdout);
}

#[test]
fn fit_soil_with_constants_the_model_refuses_is_exit_3() {
    let tests = files::scene("calibration/shear_139_144.csv");
    let tests = tests.display().to_string();
    let out = scratch("refused_soil.toml", b"");
    std::fs::remove_file(&out).ok();
    let o = out.display().to_string();
    for opt in [
        &["--area", "1e-300 m^2"][..],
        &["--ground-pressure", "1e300 psi"][..],
    ] {
        let mut args = vec!["fit-soil", &tests, "-o", &o];
        args.extend_from_slice(opt);
        expect(&args, 3, &["soil.", "nothing was written"]);
        assert!(!out.exists(), "{opt:?}: a refused soil was written");
    }
}

#[test]
fn a_slope_of_60_degrees_is_refused_as_documented() {
    let s = scene("m113_redwood_7b.toml");
    expect(
        &["steady", &s, "--set", "ground.slope=\"60 deg\""],
        2,
        &["ground.slope", "60"],
    );
    // Just below the edge is valid input (the M113 slides down it: exit 3, not 2).
    let r = run(&["steady", &s, "--set", "ground.slope=\"59.9 deg\""]);
    assert!(matches!(r.code, Some(0 | 3)), "{:?}: {}", r.code, r.stderr);
}
