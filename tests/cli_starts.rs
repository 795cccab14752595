//! Issue 25: runs start in the equilibrium they name, and a run from rest says so.
//!
//! A steady scene run for a duration starts in the steady state of its own ground (the
//! slope traverse: the lower track carries more, nothing accelerates); a run from a given
//! state (test 140, from rest with the tracks moving) names its start-up instant's flags
//! apart, takes its peaks after it, and counts warnings per sample.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/files.rs"]
mod files;

use cli::{assert_exit, f, run, stdout_json};

fn scene(name: &str) -> String {
    files::scene(name).display().to_string()
}

#[test]
fn the_slope_traverse_run_starts_in_its_steady_state() {
    let s = scene("teach_slope_traverse.toml");
    let out = run(&["simulate", &s, "--duration", "2 s", "--json"]);
    assert_exit(&out, 0);
    let run_json = stdout_json(&out);
    let first = &run_json["samples"][0];
    let out = run(&["steady", &s, "--json"]);
    assert_exit(&out, 0);
    let st = stdout_json(&out);
    let g = f(first, "lateral_accel_g");
    assert!(g.abs() < 1e-6, "lateral acceleration {g} g at the start");
    for side in ["left", "right"] {
        let key = format!("tracks.{side}.normal_load");
        let (a, b) = (f(first, &key), f(&st, &key));
        assert!(
            (a - b).abs() <= 1e-6 * b.abs(),
            "{side}: {a} N against the steady {b} N"
        );
    }
    // The lower (left) track carries more: the loads are not the level-ground ones.
    assert!(f(first, "tracks.left.normal_load") > 1.2 * f(first, "tracks.right.normal_load"));
    assert_eq!(run_json["summary"]["start"], "steady");
    let peak = f(&run_json["summary"], "peak_lateral_accel_g");
    assert!(
        peak < 1e-6,
        "peak lateral acceleration {peak} g of a straight run"
    );
}

#[test]
fn a_run_from_rest_names_its_start_up_and_counts_per_sample() {
    let s = scene("test140_fourier.toml");
    let out = run(&["simulate", &s, "--json"]);
    assert_exit(&out, 0);
    let v = stdout_json(&out);
    let summary = &v["summary"];
    assert_eq!(summary["start"], "given");
    assert_eq!(summary["peaks_after_start_up"], true);
    let samples = v["samples"].as_array().expect("samples");
    // Counted per sample: each count is at most the samples that carry the code.
    for c in summary["warning_counts"].as_array().expect("counts") {
        let code = c["code"].as_str().expect("code");
        let carrying = samples
            .iter()
            .filter(|s| {
                s["warnings"]
                    .as_array()
                    .is_some_and(|w| w.iter().any(|x| x["code"] == code))
            })
            .count();
        assert_eq!(c["samples"].as_u64(), Some(carrying as u64), "{code}: {c}");
    }
    let first_flags: Vec<&str> = samples[0]["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter_map(|w| w["code"].as_str())
        .collect();
    assert!(first_flags.contains(&"lift-off"), "{first_flags:?}");
    let start = summary["start_warnings"]
        .as_array()
        .expect("start warnings");
    assert_eq!(start.len(), 1, "{start:?}");
    assert_eq!(start[0]["code"], "lift-off");
    assert_eq!(start[0]["tracks"], "both tracks");
    // The human summary says it in words, once per code.
    let out = run(&["simulate", &s]);
    assert_exit(&out, 0);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("at the start, from rest: lift-off (both tracks)"),
        "{text}"
    );
    let line = text
        .lines()
        .find(|l| l.contains("WARNING lift-off"))
        .expect("a lift-off line");
    assert!(line.contains("of 601 samples, both tracks"), "{line}");
    assert!(text.contains("(after the start-up)"), "{text}");
}
