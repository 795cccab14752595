//! `tracksteer record` end to end: real `.rrd` files read back through the SDK's decoder,
//! bad input refused before any file exists, and a killed run that leaves a readable
//! prefix.
#![cfg(feature = "record")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;
use tracksteer::record::paths;
use tracksteer::record::readback::Readback;

fn scene(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
        .display()
        .to_string()
}

/// A fresh path in the test scratch folder (removed if left by an earlier run).
fn out(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_file(&p);
    p
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args(args)
        .output()
        .expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_transient_recording_reads_back_with_one_row_per_step_and_the_runs_final_speed() {
    let file = out("test140.rrd");
    let f = file.display().to_string();
    let s = scene("test140_fourier.toml");
    let o = run(&[
        "record",
        &s,
        "-o",
        &f,
        "--duration",
        "2 s",
        "--rate",
        "10 Hz",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let back = Readback::from_file(&file).expect("decodes");
    assert!(!back.truncated, "a finished file decodes to its end");
    assert!(back.footers >= 1, "a finished file has its footer");
    let entities = back.entities();
    for e in [
        "/world/vehicle/hull",
        "/world/vehicle/tracks/left/slip",
        "/world/vehicle/tracks/right/normal_stress",
        "/plots/power/total",
        "/info/scene",
    ] {
        assert!(entities.contains(&e), "{e} missing: {entities:?}");
    }
    assert_eq!(back.rows(paths::HULL, paths::SIM_TIME), 21);

    // The same run through `simulate --json` (another code path, printed in full
    // precision) ends at the same speed.
    let sim = run(&[
        "simulate",
        &s,
        "--duration",
        "2 s",
        "--rate",
        "10 Hz",
        "--json",
    ]);
    assert!(sim.status.success(), "{}", stderr(&sim));
    let v: Value = serde_json::from_slice(&sim.stdout).expect("json");
    let samples = v["samples"].as_array().expect("samples");
    let want = samples.last().expect("last")["speed"]
        .as_f64()
        .expect("speed");
    let speed = back.scalars("plots/speed", paths::SIM_TIME);
    assert_eq!(speed.len(), samples.len());
    assert_eq!(speed.last().expect("speed").1, want);
    let _ = std::fs::remove_file(&file);
}

#[test]
fn a_steady_sweep_records_the_limit() {
    let file = out("sweep.rrd");
    let f = file.display().to_string();
    let o = run(&[
        "record",
        &scene("report_steady_R034ft.toml"),
        "-o",
        &f,
        "--sweep",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let back = Readback::from_file(&file).expect("decodes");
    let note = back.texts(paths::INFO_LIMIT).join("");
    assert!(note.contains("Speed limit"), "{note}");
    assert!(back.rows(paths::HULL, paths::SWEEP_SPEED) > 10);
    assert_eq!(back.rows(paths::HULL, paths::SIM_TIME), 0);
    let _ = std::fs::remove_file(&file);
}

#[test]
fn an_unwritable_output_is_a_clear_error() {
    let s = scene("test140_fourier.toml");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let missing = dir.join("no_such_folder").join("run.rrd");
    for target in [missing.display().to_string(), dir.display().to_string()] {
        let o = run(&["record", &s, "-o", &target, "--duration", "1 s"]);
        assert_eq!(o.status.code(), Some(2), "{target}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains("cannot create the recording"), "{e}");
    }
    assert!(!missing.exists());
}

#[test]
fn bad_input_leaves_no_file() {
    let file = out("bad.rrd");
    let f = file.display().to_string();
    let cases: [&[&str]; 4] = [
        &[
            "record",
            &scene("test140_fourier.toml"),
            "-o",
            &f,
            "--set",
            "vehicle.weight=\"-5 N\"",
        ],
        &[
            "record",
            &scene("test140_fourier.toml"),
            "-o",
            &f,
            "--sweep",
        ],
        &[
            "record",
            &scene("m113_redwood_7b.toml"),
            "-o",
            &f,
            "--duration",
            "5 s",
        ],
        &[
            "record",
            &scene("test140_fourier.toml"),
            "-o",
            &f,
            "--rate",
            "0 Hz",
        ],
    ];
    for args in cases {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!file.exists(), "{args:?} left a file");
    }
}

/// Starts a long recording, waits until steps have been flushed to disk (the static part
/// alone is a few kB), and returns the running child.
fn long_run(file: &Path) -> std::process::Child {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args([
            "record",
            &scene("test140_fourier.toml"),
            "-o",
            &file.display().to_string(),
            "--duration",
            "3000 s",
            "--rate",
            "50 Hz",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawns");
    let start = Instant::now();
    loop {
        std::thread::sleep(Duration::from_millis(100));
        let len = std::fs::metadata(file).map_or(0, |m| m.len());
        if len > 200_000 && start.elapsed() > Duration::from_millis(1500) {
            return child;
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "the recording did not grow (size {len} B)"
        );
        assert!(child.try_wait().expect("status").is_none(), "exited early");
    }
}

fn assert_readable_prefix(back: &Readback) {
    let rows = back.rows(paths::HULL, paths::SIM_TIME);
    assert!(rows > 10, "only {rows} steps readable");
    assert!(!back.texts(paths::INFO_SCENE).is_empty());
    assert!(back.scalars("plots/speed", paths::SIM_TIME).len() > 10);
}

#[test]
fn a_killed_run_leaves_a_readable_prefix() {
    let file = out("killed.rrd");
    let mut child = long_run(&file);
    // SIGKILL: no chance to finish the file.
    child.kill().expect("kill");
    child.wait().expect("reaped");
    let back = Readback::from_file(&file).expect("the prefix decodes");
    assert_readable_prefix(&back);
    assert_eq!(back.footers, 0, "a killed writer leaves no footer");
    let _ = std::fs::remove_file(&file);
}

#[test]
fn ctrl_c_closes_the_file_properly() {
    let file = out("interrupted.rrd");
    let mut child = long_run(&file);
    let pid = child.id().to_string();
    let sent = Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .expect("kill runs");
    assert!(sent.success());
    let status = child.wait().expect("reaped");
    assert_eq!(status.code(), Some(130));
    let back = Readback::from_file(&file).expect("decodes");
    assert_readable_prefix(&back);
    assert!(!back.truncated);
    assert!(back.footers >= 1, "the footer was written");
    let _ = std::fs::remove_file(&file);
}
