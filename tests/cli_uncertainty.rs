//! `--samples`, `--seed` and the scene section `[uncertainty]` through the binary.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/files.rs"]
mod files;

use std::path::PathBuf;
use std::process::Command;

use cli::{f, run, stdout_json};
use files::{scene, scratch};

/// The 64 ft report scene without its own `[uncertainty]` (which comes last, after the
/// comment that opens it).
fn report_scene_without_doubts() -> String {
    let text = std::fs::read_to_string(scene("report_steady_R064ft.toml")).expect("scene");
    let end = text
        .find("\n# The doubts of this scene's values")
        .expect("the scene's doubts come last");
    text[..=end].to_owned()
}

/// The 64 ft report scene with `extra` in place of its own doubts, written to a scratch
/// folder.
fn with_section(name: &str, extra: &str) -> (PathBuf, usize) {
    let text = report_scene_without_doubts();
    let lines = text.lines().count();
    let path = scratch("uq", name).join("scene.toml");
    std::fs::write(&path, format!("{text}\n{extra}")).expect("write");
    // The first line of `extra` is line lines + 2.
    (path, lines + 2)
}

fn s(p: &std::path::Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn zero_widths_give_the_point_result_itself() {
    let (p, _) = with_section(
        "zero",
        "[uncertainty]\n\"vehicle.cg_height\" = { normal = \"0 m\" }\n\"soil.a\" = { uniform = [\"6.5 psi\", \"6.5 psi\"] }\n\"vehicle.weight\" = { relative = 0 }\n",
    );
    let out = run(&[
        "limit",
        s(&p),
        "--radius",
        "64ft",
        "--samples",
        "40",
        "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = stdout_json(&out);
    let row = &v["limits"][0];
    let point = f(row, "speed_limit");
    for k in ["mean", "p05", "p50", "p95"] {
        assert_eq!(
            f(row, &format!("uncertainty.speed_limit.{k}")),
            point,
            "{k}"
        );
    }
    assert_eq!(f(row, "uncertainty.speed_limit.std"), 0.0);
    let governing = row["governing"].as_str().expect("governing");
    assert_eq!(f(&row["uncertainty"]["governing"], governing), 1.0);
    assert_eq!(f(row, "uncertainty.failed"), 0.0);

    let out = run(&["steady", s(&p), "--samples", "40", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v = stdout_json(&out);
    for k in [
        "speed",
        "yaw_rate",
        "power_total",
        "pivot_offset",
        "side_slip",
    ] {
        assert_eq!(f(&v, &format!("uncertainty.{k}.mean")), f(&v, k), "{k}");
        assert_eq!(f(&v, &format!("uncertainty.{k}.p95")), f(&v, k), "{k}");
    }
}

fn limit_json(threads: &str, seed: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args([
            "limit",
            s(&scene("report_doubts.toml")),
            "--radius",
            "64ft",
            "--samples",
            "24",
            "--seed",
            seed,
            "--json",
        ])
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("runs");
    cli::assert_exit(&out, 0);
    String::from_utf8(out.stdout).expect("utf-8")
}

#[test]
fn the_same_seed_gives_identical_json_on_one_and_two_threads() {
    let one = limit_json("1", "7");
    let two = limit_json("2", "7");
    assert_eq!(one, two);
    let other = limit_json("2", "8");
    assert_ne!(one, other);
    let v: serde_json::Value = serde_json::from_str(&one).expect("json");
    let u = &v["limits"][0]["uncertainty"];
    assert_eq!(f(u, "samples"), 24.0);
    // The bands lie about the point limit, and are bands.
    let (p05, p95) = (f(u, "speed_limit.p05"), f(u, "speed_limit.p95"));
    let point = f(&v["limits"][0], "speed_limit");
    assert!(
        p05 < point && point < p95 * 1.01 && p95 > p05,
        "{p05} {point} {p95}"
    );
    // The criterion shares sum to 1 with the failed share.
    let total: f64 = u["governing"]
        .as_object()
        .expect("object")
        .values()
        .filter_map(serde_json::Value::as_f64)
        .sum();
    assert!((total - 1.0).abs() < 1e-12, "{total}");
}

#[test]
fn limit_power_fixes_the_power_and_removes_its_distribution() {
    let out = run(&[
        "limit",
        s(&scene("report_doubts.toml")),
        "--radius",
        "83ft",
        "--power",
        "120 kW",
        "--samples",
        "16",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v = stdout_json(&out);
    let u = &v["limits"][0]["uncertainty"];
    let keys: Vec<&str> = u["parameters"]
        .as_array()
        .expect("list")
        .iter()
        .filter_map(|k| k.as_str())
        .collect();
    assert!(
        !keys.contains(&"vehicle.sprocket_power") && keys.contains(&"soil.a"),
        "{keys:?}"
    );
    // At 120 kW the 83 ft limit is power-limited (README): most samples are too.
    assert!(f(u, "governing.power") > 0.5, "{u}");
}

#[test]
fn samples_without_an_uncertainty_section_is_bad_input() {
    let out = run(&[
        "steady",
        s(&scene("m113_redwood_7b.toml")),
        "--samples",
        "10",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("[uncertainty]") && err.contains("m113_redwood_7b"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn bad_entries_give_located_errors() {
    let cases: [(&str, &str, &str, &str); 9] = [
        (
            "unknown",
            "\"soil.aa\" = { normal = \"0.3 psi\" }",
            "uncertainty.soil.aa",
            "did you mean `soil.a`",
        ),
        (
            "choice",
            "\"solver.tension\" = { normal = 1 }",
            "uncertainty.solver.tension",
            "not numeric",
        ),
        (
            "dimension",
            "\"soil.a\" = { normal = \"0.3 m\" }",
            "uncertainty.soil.a.normal",
            "psi",
        ),
        (
            "negative",
            "\"soil.a\" = { normal = \"-0.3 psi\" }",
            "uncertainty.soil.a",
            ">= 0",
        ),
        (
            "reversed",
            "\"vehicle.cg_height\" = { uniform = [\"1.1 m\", \"0.8 m\"] }",
            "uncertainty.vehicle.cg_height",
            "wrong way round",
        ),
        (
            "excludes",
            "\"vehicle.cg_height\" = { uniform = [\"1 m\", \"1.1 m\"] }",
            "uncertainty.vehicle.cg_height",
            "excludes",
        ),
        (
            "two",
            "\"soil.a\" = { normal = \"0.3 psi\", relative = 0.1 }",
            "uncertainty.soil.a",
            "exactly one",
        ),
        (
            "kind",
            "\"soil.a\" = { gaussian = \"0.3 psi\" }",
            "uncertainty.soil.a.gaussian",
            "unknown distribution",
        ),
        (
            "table",
            "\"soil.a\" = 0.3",
            "uncertainty.soil.a",
            "expected a table",
        ),
    ];
    for (name, line, field, words) in cases {
        let (p, at) = with_section(name, &format!("[uncertainty]\n{line}\n"));
        let out = run(&["steady", s(&p)]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        let place = format!("{}:{}:", s(&p), at + 1);
        assert!(err.contains(&place), "{name}: {err} (expected {place})");
        assert!(err.contains(field) && err.contains(words), "{name}: {err}");
        assert!(out.stdout.is_empty());
    }
    let corr = "[uncertainty]\n\"soil.a\" = { relative = 0.1 }\n\"soil.m\" = { relative = 0.1 }\n[uncertainty.correlation]\n\"soil.a, soil.m\" = 1.5\n";
    let (p, at) = with_section("rho", corr);
    let err = String::from_utf8_lossy(&run(&["steady", s(&p)]).stderr).into_owned();
    assert!(err.contains(&format!("{}:{}:", s(&p), at + 4)), "{err}");
    assert!(
        err.contains("(-1, 1)") && err.contains("uncertainty.correlation.soil.a, soil.m"),
        "{err}"
    );
    let undeclared = corr
        .replace("1.5", "0.5")
        .replace("soil.a, soil.m", "soil.a, soil.g");
    let (p, _) = with_section("undeclared", &undeclared);
    let err = String::from_utf8_lossy(&run(&["steady", s(&p)]).stderr).into_owned();
    assert!(err.contains("`soil.g` has no distribution"), "{err}");
}

#[test]
fn fit_soil_output_round_trips_its_uncertainties() {
    use tracksteer::uncertainty::Distribution;
    let csv = files::root().join("scenes/calibration/shear_139_144.csv");
    let dir = scratch("uq", "fit");
    let soil = dir.join("soil.toml");
    let out = run(&["fit-soil", s(&csv), "-o", s(&soil), "--json"]);
    cli::assert_exit(&out, 0);
    let fit = stdout_json(&out);
    // A scene on the fitted soil: the report's 64 ft scene with its [soil] replaced.
    let text = report_scene_without_doubts();
    let (head, rest) = text.split_at(text.find("[soil]").expect("[soil]"));
    let tail = &rest[rest.find("[ground]").expect("[ground]")..];
    let written = std::fs::read_to_string(&soil).expect("soil.toml");
    let path = dir.join("scene.toml");
    let scene_text = format!("{head}{tail}\n{written}");
    let c = tracksteer::scene::Scene::parse(&scene_text, &path, &[])
        .and_then(|sc| sc.compile())
        .unwrap_or_else(|e| panic!("{e}\n{scene_text}"));
    let u = &c.uncertainty;
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-5;
    for k in ["a", "m", "n", "c_d", "g"] {
        let e = u
            .entries()
            .iter()
            .find(|e| e.key == format!("soil.{k}"))
            .unwrap_or_else(|| panic!("soil.{k} missing"));
        let Distribution::Normal { std } = e.distribution else {
            panic!("{k}: {:?}", e.distribution);
        };
        assert!(
            close(std, f(&fit, &format!("constants.{k}.std"))),
            "{k}: {std}"
        );
    }
    // Lambda is not identified by these data: uniform from the 95 % bound to 3 x it.
    let lambda = u
        .entries()
        .iter()
        .find(|e| e.key == "soil.lambda")
        .expect("lambda");
    let Distribution::Uniform { low, high } = lambda.distribution else {
        panic!("{:?}", lambda.distribution);
    };
    let bound = f(&fit, "constants.lambda.lower_95");
    assert!(
        close(low, bound) && close(high, 3.0 * bound),
        "{low} {high} {bound}"
    );
    // A, M, N correlated (A and M strongly, positively: their difference is the cohesion).
    let r = u.correlations();
    assert_eq!(r.len(), 3, "{r:?}");
    let am = r
        .iter()
        .find(|x| x.a == "soil.a" && x.b == "soil.m")
        .expect("a, m");
    assert!(am.rho > 0.9 && am.rho < 1.0, "{am:?}");
    // And the fitted soil is the scene's point.
    assert!(close(c.model.soil.a, f(&fit, "constants.a.value")));
}

#[test]
fn sensitivity_ranks_and_plots_the_tornado() {
    let dir = scratch("uq", "sens");
    let png = dir.join("tornado.png");
    let out = run(&[
        "sensitivity",
        s(&scene("report_doubts.toml")),
        "--tracks",
        "5 m/s,4 m/s",
        "--output",
        "yaw_rate",
        "--samples",
        "24",
        "--bootstrap",
        "50",
        "--plot",
        s(&png),
        "--json",
    ]);
    cli::assert_exit(&out, 0);
    let v = stdout_json(&out);
    assert_eq!(v["output"], "yaw_rate");
    let ix = v["indices"].as_array().expect("indices");
    assert_eq!(ix.len(), 14);
    // Sorted by total index; the power and the yaw inertia do not enter a steady state
    // at given track speeds: their total indices are 0.
    let totals: Vec<f64> = ix.iter().map(|i| f(i, "total")).collect();
    assert!(totals.windows(2).all(|w| w[0] >= w[1]), "{totals:?}");
    for i in ix {
        let p = i["parameter"].as_str().unwrap_or("");
        if p == "vehicle.sprocket_power" || p == "vehicle.yaw_inertia" {
            assert_eq!(f(i, "total"), 0.0, "{p}");
        }
        let ci = &i["total_ci"];
        assert!(ci[0].as_f64() <= ci[1].as_f64());
    }
    let t = v["tornado"].as_array().expect("tornado");
    assert!(f(&t[0], "swing") >= f(&t[t.len() - 1], "swing"));
    let bytes = std::fs::read(&png).expect("the PNG was written");
    assert_eq!(&bytes[1..4], b"PNG");
    // Bad choices are bad input.
    let bad = run(&[
        "sensitivity",
        s(&scene("report_doubts.toml")),
        "--output",
        "nonsense",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("speed_limit"));
    let none = run(&["sensitivity", s(&scene("m113_redwood_7b.toml"))]);
    assert_eq!(none.status.code(), Some(2));
}

#[test]
fn simulate_bands_are_the_point_run_at_zero_width_and_ordered_otherwise() {
    let (p, _) = with_section("simzero", "[uncertainty]\n\"soil.g\" = { relative = 0 }\n");
    let args = [
        "--duration",
        "2s",
        "--rate",
        "5Hz",
        "--samples",
        "6",
        "--json",
    ];
    let out = run(&[&["simulate", s(&p)][..], &args[..]].concat());
    cli::assert_exit(&out, 0);
    let v = stdout_json(&out);
    let samples = v["samples"].as_array().expect("samples");
    let band = &v["uncertainty"]["bands"]["yaw_rate"];
    assert_eq!(band["p50"].as_array().map(Vec::len), Some(samples.len()));
    for (i, smp) in samples.iter().enumerate() {
        for k in ["p05", "p50", "p95"] {
            assert_eq!(band[k][i].as_f64(), smp["yaw_rate"].as_f64(), "{k} at {i}");
        }
    }
    assert_eq!(
        f(&v, "uncertainty.fitted_radius.mean"),
        f(&v, "summary.fitted_radius")
    );

    let out = run(&[
        &["simulate", s(&scene("report_doubts.toml"))][..],
        &args[..],
    ]
    .concat());
    cli::assert_exit(&out, 0);
    let v = stdout_json(&out);
    let u = &v["uncertainty"];
    assert_eq!(u["final_positions"].as_array().map(Vec::len), Some(6));
    let b = &u["bands"]["power_total"];
    let col = |k: &str| -> Vec<f64> {
        b[k].as_array()
            .expect("column")
            .iter()
            .filter_map(serde_json::Value::as_f64)
            .collect()
    };
    let (lo, mid, hi) = (col("p05"), col("p50"), col("p95"));
    assert_eq!(lo.len(), 11);
    assert!((0..11).all(|i| lo[i] <= mid[i] && mid[i] <= hi[i]));
    // The power varies with the soil and the rolling resistance: a real band.
    assert!(hi[10] > 1.05 * lo[10], "{} {}", lo[10], hi[10]);
}
