//! Results that carry their inputs, and inputs that forgive an engineer's habits: the
//! `inputs` of JSON and CSV, the header that names the overrides, a weight given as a
//! mass, the `outside-experience` warning, `--us` with machine output refused, and a file
//! of the wrong kind named as such.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/files.rs"]
mod files;

use serde_json::Value;
use tracksteer::model::params::STANDARD_GRAVITY;
use tracksteer::model::registry::{CHOICES, FLAGS, PARAMS};

use cli::{assert_exit, f, run, stderr, stdout_json as json};
use files::scene;

fn default_scene() -> String {
    scene("m113_redwood_7b.toml").display().to_string()
}

fn stdout(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Whether `a` and `b` agree to `rel` of their size.
fn near(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

/// `inputs` holds every registry key (SI, as used), the overrides as given, the scene, the
/// drive, the command line and the version.
fn check_inputs(v: &Value, overrides: &[&str], scene_path: &str) {
    let inputs = &v["inputs"];
    let params = inputs["parameters"].as_object().expect("inputs.parameters");
    for p in &PARAMS {
        let x = params
            .get(p.key)
            .and_then(Value::as_f64)
            .unwrap_or_else(|| panic!("inputs.parameters lacks {}", p.key));
        assert!(x.is_finite(), "{}", p.key);
        assert_eq!(
            inputs["units"][p.key].as_str(),
            Some(p.dimension.si_unit()),
            "{}",
            p.key
        );
    }
    for c in &CHOICES {
        assert!(params.get(c.key).is_some_and(Value::is_string), "{}", c.key);
    }
    for fl in &FLAGS {
        assert!(
            params.get(fl.key).is_some_and(Value::is_boolean),
            "{}",
            fl.key
        );
    }
    let given: Vec<&str> = inputs["overrides"]
        .as_array()
        .expect("inputs.overrides")
        .iter()
        .filter_map(|o| o["argument"].as_str())
        .collect();
    assert_eq!(given, overrides);
    assert_eq!(inputs["scene"]["path"].as_str(), Some(scene_path));
    assert!(inputs["scene"]["name"].is_string());
    assert!(inputs["drive"]["mode"].is_string(), "{}", inputs["drive"]);
    assert_eq!(inputs["version"].as_str(), Some(env!("CARGO_PKG_VERSION")));
    let argv: Vec<&str> = inputs["command_line"]
        .as_array()
        .expect("command_line")
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(argv.contains(&scene_path), "{argv:?}");
}

#[test]
fn steady_and_limit_json_carry_their_inputs() {
    let s = default_scene();
    let set = ["vehicle.weight=\"14 t\"", "vehicle.rolling_resistance=0.06"];
    let out = run(&["steady", &s, "--set", set[0], "--set", set[1], "--json"]);
    assert_exit(&out, 0);
    let v = json(&out);
    check_inputs(&v, &set, &s);
    let w = v["inputs"]["parameters"]["vehicle.weight"]
        .as_f64()
        .expect("weight");
    assert!(near(w, 14_000.0 * STANDARD_GRAVITY, 1e-12), "{w}");
    let fr = v["inputs"]["parameters"]["vehicle.rolling_resistance"]
        .as_f64()
        .expect("f_r");
    assert!(near(fr, 0.06, 1e-12), "{fr}");
    assert_eq!(v["inputs"]["weight_as_mass"].as_str(), Some("14 t"));
    let p = f(&v["inputs"], "mean_ground_pressure");
    let (l, d) = (
        v["inputs"]["parameters"]["vehicle.contact_length"]
            .as_f64()
            .expect("L"),
        v["inputs"]["parameters"]["vehicle.track_width"]
            .as_f64()
            .expect("D"),
    );
    assert!(near(p, w / (2.0 * d * l), 1e-12), "{p}");

    let set = ["vehicle.sprocket_power=\"120 kW\""];
    let out = run(&["limit", &s, "--radius", "64ft", "--set", set[0], "--json"]);
    assert_exit(&out, 0);
    let v = json(&out);
    check_inputs(&v, &set, &s);
    let power = v["inputs"]["parameters"]["vehicle.sprocket_power"]
        .as_f64()
        .expect("power");
    assert!(near(power, 120e3, 1e-12), "{power}");
    let r = v["inputs"]["drive"]["radii"][0].as_f64().expect("radius");
    assert!(near(r, 64.0 * 0.3048, 1e-12), "{r}");
}

/// `sensitivity` says what its indices were computed from too: the point model as used,
/// the overrides, the study, in JSON and in its readable header.
#[test]
fn sensitivity_carries_its_inputs() {
    let s = files::scene("report_doubts.toml").display().to_string();
    let set = ["vehicle.cg_height=\"1 m\""];
    let args = [
        "sensitivity",
        &s,
        "--radius",
        "64ft",
        "--samples",
        "8",
        "--set",
        set[0],
    ];
    let out = run(&[&args[..], &["--json"]].concat());
    assert_exit(&out, 0);
    let v = json(&out);
    check_inputs(&v, &set, &s);
    let h = v["inputs"]["parameters"]["vehicle.cg_height"]
        .as_f64()
        .expect("cg height");
    assert!(near(h, 1.0, 1e-12), "{h}");
    assert_eq!(v["inputs"]["drive"]["samples"].as_u64(), Some(8));
    assert_eq!(
        v["inputs"]["drive"]["study"]["mode"].as_str(),
        Some("limit")
    );
    let out = run(&args);
    assert_exit(&out, 0);
    let text = stdout(&out);
    assert!(
        text.lines()
            .next()
            .is_some_and(|l| l.contains("with vehicle.cg_height = 1 m from --set")),
        "{text}"
    );
}

/// The readable header names the overrides and the figures an engineer checks first.
#[test]
fn the_human_header_names_an_override() {
    let s = default_scene();
    let out = run(&["steady", &s, "--set", "vehicle.weight=14000"]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    let first = text.lines().next().unwrap_or("");
    assert!(
        first.ends_with(", with vehicle.weight = 14 kN from --set"),
        "{text}"
    );
    // W / (2 D L) of the scene's 15 in x 105 in tracks, in kPa to four digits.
    let pressure = 14_000.0 / (2.0 * (15.0 * 0.0254) * (105.0 * 0.0254)) / 1e3;
    let pressure = format!("mean ground pressure {pressure:.3} kPa");
    for word in [
        "weight 14.00 kN",
        pressure.as_str(),
        "contact 2.667 m x 0.3810 m (L x D)",
        "tread 2.159 m",
        "at the mean pressure",
        "slope 0 deg, aspect 0 deg",
        "WARNING outside-experience",
    ] {
        assert!(text.contains(word), "{word}: {text}");
    }
    // A mass is echoed as given, beside the force it stands for.
    let out = run(&["steady", &s, "--set", "vehicle.weight=\"14 t\"", "--us"]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    let lbf = (14_000.0 * STANDARD_GRAVITY / 4.448_221_615_260_5).trunc();
    assert!(
        text.contains(&format!("vehicle.weight = {lbf}"))
            && text.contains("(14 t at standard gravity)")
            && text.contains(" lbf"),
        "{text}"
    );
    // Without overrides the header is the scene's name alone, and no warning.
    let out = run(&["steady", &s]);
    let text = stdout(&out);
    assert!(
        !text.lines().next().unwrap_or("").contains("--set"),
        "{text}"
    );
    assert!(!text.contains("outside-experience"), "{text}");
}

/// "14 t" is the weight of 14 t at standard gravity: the same state as 137.2931 kN.
#[test]
fn a_weight_given_as_a_mass_gives_the_state_of_its_force() {
    let s = default_scene();
    let state = |w: &str| {
        let out = run(&[
            "steady",
            &s,
            "--set",
            &format!("vehicle.weight=\"{w}\""),
            "--json",
        ]);
        assert_exit(&out, 0);
        json(&out)
    };
    let mass = state("14 t");
    let kg = state("14000 kg");
    let force = state("137.2931 kN");
    for key in [
        "inputs.parameters.vehicle.weight",
        "v_x",
        "v_y",
        "yaw_rate",
        "power_total",
        "tracks.left.tension",
        "tracks.right.tension",
        "tracks.left.normal_load",
        "tracks.right.slip_long",
    ] {
        let get = |v: &Value| match key.strip_prefix("inputs.parameters.") {
            Some(k) => v["inputs"]["parameters"][k].as_f64().expect("weight"),
            None => f(v, key),
        };
        let (a, b, c) = (get(&mass), get(&kg), get(&force));
        assert!(near(a, c, 1e-9) && near(b, c, 1e-9), "{key}: {a} {b} {c}");
    }
    // The weight itself is exactly 14000 kg x 9.80665 m/s^2.
    let w = mass["inputs"]["parameters"]["vehicle.weight"]
        .as_f64()
        .expect("weight");
    assert!(near(w, 137_293.1, 1e-12), "{w}");
    // A force that is not a weight still refuses a mass, naming what it takes.
    let out = run(&["steady", &s, "--set", "vehicle.weight=\"14 furlongs\""]);
    assert_exit(&out, 2);
    let e = stderr(&out);
    assert!(
        e.contains("vehicle.weight") && e.contains("kg") && e.contains("lbf"),
        "{e}"
    );
}

/// A 14 kN M113 (a mass slip) presses 6.9 kPa: warned about, refused nowhere.
#[test]
fn a_light_m113_is_outside_the_models_experience() {
    let s = default_scene();
    let out = run(&["steady", &s, "--set", "vehicle.weight=14000", "--json"]);
    assert_exit(&out, 0);
    let v = json(&out);
    assert_eq!(v["converged"], Value::Bool(true));
    let w = v["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .find(|w| w["code"] == "outside-experience")
        .unwrap_or_else(|| panic!("no outside-experience: {}", v["warnings"]));
    let pressure = w["value"].as_f64().expect("value");
    let expected = 14_000.0 / (2.0 * (15.0 * 0.0254) * (105.0 * 0.0254));
    assert!(near(pressure, expected, 1e-12), "{pressure}");
    assert!(near(w["limit"].as_f64().expect("limit"), 10e3, 1e-12));
    assert!(w["message"].as_str().unwrap_or("").contains("kPa"), "{w}");
    // The report's vehicle lies inside.
    let out = run(&["steady", &s, "--json"]);
    let v = json(&out);
    let codes: Vec<&str> = v["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter_map(|w| w["code"].as_str())
        .collect();
    assert!(!codes.contains(&"outside-experience"), "{codes:?}");
    // The speed-limit search still finds a limit, each state carrying the warning.
    let out = run(&[
        "limit",
        &s,
        "--radius",
        "64ft",
        "--set",
        "vehicle.weight=14000",
        "--json",
    ]);
    assert_exit(&out, 0);
    let v = json(&out);
    let row = &v["limits"][0];
    assert!(
        row["speed_limit"].as_f64().is_some_and(f64::is_finite),
        "{row}"
    );
    assert!(
        row["state"]["warnings"]
            .as_array()
            .is_some_and(|a| a.iter().any(|w| w["code"] == "outside-experience")),
        "{row}"
    );
}

/// `--us` goes with the readable tables only.
#[test]
fn us_with_machine_output_is_refused() {
    let s = default_scene();
    for fmt in ["--csv", "--json"] {
        for cmd in ["steady", "limit"] {
            let out = run(&[cmd, &s, "--radius", "64ft", "--us", fmt]);
            assert_exit(&out, 2);
            let e = stderr(&out);
            assert!(
                e.contains("--us") && e.contains(fmt) && e.contains("SI"),
                "{cmd} {fmt}: {e}"
            );
            assert!(out.stdout.is_empty(), "{cmd} {fmt}");
        }
    }
}

/// CSV: the inputs as a `#` block above the unchanged header; `tripped` keeps the speeds.
#[test]
fn csv_carries_its_inputs_and_the_tripped_speeds() {
    let s = default_scene();
    let out = run(&[
        "limit",
        &s,
        "--radius",
        "64ft",
        "--set",
        "vehicle.cg_height=\"0.95 meters\"",
        "--csv",
    ]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    let (comments, body): (Vec<&str>, Vec<&str>) = text.lines().partition(|l| l.starts_with('#'));
    for p in &PARAMS {
        let key = format!("# inputs.parameters.{} = ", p.key);
        assert!(
            comments.iter().any(|c| c.starts_with(&key)),
            "{key}: {text}"
        );
    }
    assert!(
        comments
            .iter()
            .any(|c| c.starts_with("# inputs.overrides[0].argument = vehicle.cg_height=")),
        "{text}"
    );
    assert_eq!(body.len(), 2, "{text}");
    let header: Vec<&str> = body[0].split(',').collect();
    let row: Vec<&str> = body[1].split(',').collect();
    assert_eq!(
        header[..5],
        [
            "radius_requested",
            "ratio_requested",
            "converged",
            "speed_limit",
            "governing"
        ]
    );
    let at = |k: &str| row[header.iter().position(|h| *h == k).expect(k)];
    let limit: f64 = at("speed_limit").parse().expect("speed");
    let governing = at("governing");
    let tripped = at("tripped");
    let words: Vec<(&str, f64)> = tripped
        .split_whitespace()
        .map(|w| {
            let (name, speed) = w.split_once('=').expect("criterion=speed");
            (name, speed.parse().expect("a speed"))
        })
        .collect();
    assert!(!words.is_empty(), "{tripped}");
    // The governing criterion trips at the limit; the others at or above it.
    assert!(
        words
            .iter()
            .any(|(n, v)| n.split('/').next() == Some(governing) && near(*v, limit, 1e-9)),
        "{governing} at {limit}: {tripped}"
    );
    assert!(words.iter().all(|(_, v)| *v >= limit - 1e-9), "{tripped}");
    // "0.95 meters" is the scene's own 0.95 m.
    let base = run(&["limit", &s, "--radius", "64ft", "--csv"]);
    let base_text = stdout(&base);
    let base_body: Vec<&str> = base_text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(base_body, body);
}

/// A scene given to a calibration command, and a CSV given to a scene command, say what
/// kind of file was expected.
#[test]
fn a_file_of_the_wrong_kind_is_named_as_such() {
    let s = default_scene();
    let out = run(&["fit-soil", &s]);
    assert_exit(&out, 2);
    let e = stderr(&out);
    assert!(
        e.contains("this is a scene file") && e.contains("shear-test CSV"),
        "{e}"
    );
    assert!(!e.contains("has no column"), "{e}");
    let csv = files::scenes_dir()
        .join("calibration")
        .join("shear_139_144.csv")
        .display()
        .to_string();
    for cmd in ["steady", "limit"] {
        let out = run(&[cmd, &csv]);
        assert_exit(&out, 2);
        let e = stderr(&out);
        assert!(
            e.contains("this is a CSV file") && e.contains("expected a scene file"),
            "{cmd}: {e}"
        );
    }
}
