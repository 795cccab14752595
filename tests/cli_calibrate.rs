//! `fit-soil` and `fourier-fit` end to end: happy paths on the synthetic example data of
//! `scenes/calibration` (made from Table 2 and the test-140 table, see their headers), JSON
//! shape, the written `[soil]` / `[drive]` sections read back by the scene loader, plots,
//! and bad input (exit 2 naming <file:line> and column).

#[path = "common/cli.rs"]
mod cli;
#[path = "common/files.rs"]
mod files;

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::Output;

use cli::{f, run};
use files::root;
use serde_json::Value;
use tracksteer::model::drive::History;
use tracksteer::scene::Scene;
use tracksteer::units::{FT, IN, PSI};

/// Stdout as JSON of a run that succeeded.
fn json(out: &Output) -> Value {
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    cli::stdout_json(out)
}

fn temp(name: &str) -> PathBuf {
    files::scratch("cli-cal", name)
}

/// The default scene's text with one section replaced by `section` (a whole `[name]` block).
fn scene_with(name: &str, section: &str) -> String {
    let text = std::fs::read_to_string(root().join("scenes/m113_redwood_7b.toml")).expect("scene");
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        if line.starts_with('[') {
            skipping = line.trim() == format!("[{name}]");
        }
        if !skipping {
            out.push_str(line);
            out.push('\n');
        }
    }
    out.push('\n');
    out.push_str(section);
    out
}

fn shear_csv() -> String {
    root()
        .join("scenes/calibration/shear_139_144.csv")
        .display()
        .to_string()
}

#[test]
fn fit_soil_json_table_and_round_trip() {
    let dir = temp("soil");
    let soil_toml = dir.join("soil.toml");
    let prefix = dir.join("site7b");
    let out = run(&[
        "fit-soil",
        &shear_csv(),
        "--json",
        "-o",
        soil_toml.to_str().expect("utf8"),
        "--plot",
        prefix.to_str().expect("utf8"),
    ]);
    let v = json(&out);
    for k in ["a", "m", "n", "c_d", "lambda", "g"] {
        assert!(v["constants"][k]["value"].is_number(), "constants.{k}");
        assert!(v["table2"][k].is_number(), "table2.{k}");
    }
    assert!(v["constants"]["lambda"]["identified"].is_boolean());
    assert_eq!(v["tests"]["slow"], 8);
    assert_eq!(v["tests"]["fast"], 8);
    // The example was made from A = 6.5 psi, N = 0.09 1/psi, G = 270 psi/in (file header).
    for (k, truth) in [("a", 6.5 * PSI), ("n", 0.09 / PSI), ("g", 270.0 * PSI / IN)] {
        let got = f(&v, &format!("constants.{k}.value"));
        let sd = f(&v, &format!("constants.{k}.std"));
        assert!(
            (got - truth).abs() < 4.0 * sd,
            "{k}: {got} vs {truth} +- {sd}"
        );
    }
    assert!((f(&v, "table2.a") - f(&v, "constants.a.value") / PSI).abs() < 1e-9);
    // Two plots, PNG files.
    let plots = v["plots"].as_array().expect("plots");
    assert_eq!(plots.len(), 2);
    for p in plots {
        let bytes = std::fs::read(p.as_str().expect("path")).expect("png written");
        assert!(bytes.starts_with(b"\x89PNG"), "{p}");
    }
    // The [soil] section reads back through the scene loader to the fitted constants (to
    // the 5 significant digits written).
    let section = std::fs::read_to_string(&soil_toml).expect("soil.toml");
    let scene_path = dir.join("scene.toml");
    let text = scene_with("soil", &section);
    let scene = Scene::parse(&text, &scene_path, &[]).expect("parses");
    let soil = scene.compile().expect("compiles").model.soil;
    for (k, got) in [
        ("a", soil.a),
        ("m", soil.m),
        ("n", soil.n),
        ("c_d", soil.c_d),
        ("lambda", soil.lambda),
        ("g", soil.g),
    ] {
        let want = f(&v, &format!("constants.{k}.value"));
        assert!(((got - want) / want).abs() < 1e-4, "{k}: {got} vs {want}");
    }
}

#[test]
fn fit_soil_prints_the_table_2_row() {
    let out = run(&["fit-soil", &shear_csv()]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    for k in [
        "A ", "M ", "N ", "C_d", "Lambda", "G ", "psi/in", "1/psi", "s/in",
    ] {
        assert!(text.contains(k), "{k}: {text}");
    }
}

fn bad(args: &[&str], needles: &[&str]) {
    let out = run(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(out.stdout.is_empty());
    for n in needles {
        assert!(err.contains(n), "{n}: {err}");
    }
}

#[test]
fn fit_soil_bad_input_exits_2_with_the_place() {
    let dir = temp("bad-soil");
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).expect("write");
        p.display().to_string()
    };
    let head = "test,rate,normal_stress (psi),shear_stress (psi)\n";
    let p = write("neg.csv", &format!("{head}1,slow,0.54,-1.8\n"));
    bad(
        &["fit-soil", &p],
        &["neg.csv:2", "column `shear_stress`", "negative"],
    );
    let p = write("nan.csv", &format!("{head}1,slow,NaN,1.8\n"));
    bad(
        &["fit-soil", &p],
        &["nan.csv:2", "column `normal_stress`", "not a finite number"],
    );
    let p = write("missing.csv", &format!("{head}1,slow,,1.8\n"));
    bad(
        &["fit-soil", &p],
        &["missing.csv:2", "column `normal_stress`", "missing value"],
    );
    let p = write("rate.csv", &format!("{head}1,medium,0.54,1.8\n"));
    bad(
        &["fit-soil", &p],
        &["rate.csv:2", "column `rate`", "medium"],
    );
    let p = write("nocol.csv", "test,rate,shear_stress (psi)\n1,slow,1.8\n");
    bad(&["fit-soil", &p], &["nocol.csv:1", "normal_stress"]);
    let mut one = String::from(head);
    for (k, rate) in ["slow", "slow", "fast", "fast"].iter().enumerate() {
        _ = writeln!(one, "{k},{rate},4.11,{}", 3.0 + k as f64 * 0.1);
    }
    let p = write("one.csv", &one);
    bad(
        &["fit-soil", &p],
        &["one.csv", "three or more different normal stresses"],
    );
    let mut slow = String::from(head);
    for (k, s) in [0.54, 2.29, 4.11, 7.67].iter().enumerate() {
        _ = writeln!(slow, "{k},slow,{s},{}", 1.7 + s * 0.3);
    }
    let p = write("slow.csv", &slow);
    bad(&["fit-soil", &p], &["slow.csv", "no fast tests"]);
    bad(&["fit-soil", &shear_csv(), "--area", "16 psi"], &["--area"]);
}

fn speeds_csv() -> String {
    root()
        .join("scenes/calibration/speeds_140.csv")
        .display()
        .to_string()
}

/// Eq. 1 from table columns (ft/s, ft), T in s, at t; ft/s.
fn eq1(a: &[f64], b: &[f64], period: f64, t: f64) -> f64 {
    let mut v = a[0];
    for i in 1..a.len() {
        let w = std::f64::consts::TAU * i as f64 / period;
        v += w * (b[i] * (w * t).cos() - a[i] * (w * t).sin());
    }
    v
}

#[test]
fn fourier_fit_json_and_drive_round_trip() {
    let dir = temp("drive");
    let drive = dir.join("drive.toml");
    let prefix = dir.join("t140");
    let out = run(&[
        "fourier-fit",
        &speeds_csv(),
        "--period",
        "60 s",
        "--json",
        "-o",
        drive.to_str().expect("utf8"),
        "--plot",
        prefix.to_str().expect("utf8"),
    ]);
    let v = json(&out);
    assert_eq!(v["terms"], 21);
    assert_eq!(f(&v, "period"), 60.0);
    assert_eq!(v["outer"], "left");
    let table = v["table"].as_array().expect("table");
    assert_eq!(table.len(), 21);
    let col = |k: &str| -> Vec<f64> { table.iter().map(|r| r[k].as_f64().expect("num")).collect() };
    let (oa, ob, ia, ib) = (
        col("outer_A"),
        col("outer_B"),
        col("inner_A"),
        col("inner_B"),
    );
    // The example is test 140's series plus 0.8 ft/s of noise at 10 Hz: A_1 = 19.704 and
    // A_2 = 74.107 ft come back within 5 sd of the noise: sd of A_2 is
    // sqrt(2 sigma^2 dt / (T w^2)) = 0.44 ft, of A_1 sigma sqrt(dt / T) = 0.033 ft/s.
    assert!((oa[0] - 19.704).abs() < 0.17, "{}", oa[0]);
    assert!((oa[1] - 74.107).abs() < 2.2, "{}", oa[1]);
    assert!(v["tracks"]["left"]["rms_speed"].as_f64().expect("rms") / FT > 0.6);
    assert!(
        v["crossings"]["measured"].as_u64().expect("n")
            > v["crossings"]["filtered"].as_u64().expect("n")
    );
    assert!(
        std::fs::read(v["plots"][0].as_str().expect("plot"))
            .expect("png")
            .starts_with(b"\x89PNG")
    );
    // The [drive] section and its table read back through the scene loader to the series.
    let section = std::fs::read_to_string(&drive).expect("drive.toml");
    assert!(dir.join("drive_fourier.csv").exists());
    let scene_path = dir.join("scene.toml");
    let scene = Scene::parse(&scene_with("drive", &section), &scene_path, &[]).expect("parses");
    let c = scene.compile().expect("compiles");
    let td = c.drive.transient().expect("a transient drive");
    let [History::Fourier(left), History::Fourier(right)] = &td.drive.tracks else {
        panic!("fourier histories: {:?}", td.drive.tracks);
    };
    assert_eq!(left.period, 60.0);
    assert_eq!(c.duration, Some(60.0));
    for t in [0.0, 7.3, 30.0, 55.5] {
        assert!(
            (left.speed(t) / FT - eq1(&oa, &ob, 60.0, t)).abs() < 1e-4,
            "left {t}"
        );
        assert!(
            (right.speed(t) / FT - eq1(&ia, &ib, 60.0, t)).abs() < 1e-4,
            "right {t}"
        );
    }
}

#[test]
fn fourier_fit_table_and_bad_csv() {
    let out = run(&["fourier-fit", &speeds_csv(), "--terms", "5"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("outer A") && text.contains("crossings"),
        "{text}"
    );
    assert_eq!(
        text.lines()
            .filter(|l| l.trim_start().starts_with(char::is_numeric))
            .count(),
        5
    );
    let dir = temp("bad-speeds");
    let p = dir.join("nocol.csv");
    std::fs::write(&p, "time (s),left (ft/s)\n0,1\n").expect("write");
    bad(
        &["fourier-fit", p.to_str().expect("utf8")],
        &["nocol.csv:1", "right"],
    );
    let p = dir.join("order.csv");
    std::fs::write(
        &p,
        "time (s),left (ft/s),right (ft/s)\n0,1,1\n1,1,1\n0.5,1,1\n",
    )
    .expect("write");
    bad(
        &["fourier-fit", p.to_str().expect("utf8")],
        &["order.csv:4", "time"],
    );
    let p = dir.join("nan.csv");
    std::fs::write(&p, "time (s),left (ft/s),right (ft/s)\n0,1,1\n1,1,nan\n").expect("write");
    bad(
        &["fourier-fit", p.to_str().expect("utf8")],
        &["nan.csv:3", "right"],
    );
    bad(
        &["fourier-fit", &speeds_csv(), "--terms", "400"],
        &["speeds_140.csv", "unknowns"],
    );
}

/// `fit-soil --rrd`: the envelope and curves drawn as static 2D figures, their pictures,
/// the fit's text; the A1 line starts at zero normal stress and rises.
#[cfg(feature = "record")]
#[test]
fn fit_soil_writes_its_figures_to_a_recording() {
    use tracksteer::record::readback::Readback;
    let dir = temp("soil-rrd");
    let rrd = dir.join("fit.rrd");
    let _ = std::fs::remove_file(&rrd);
    let out = run(&[
        "fit-soil",
        &shear_csv(),
        "--json",
        "--rrd",
        rrd.to_str().expect("utf8"),
    ]);
    let v = json(&out);
    assert_eq!(v["recording"], rrd.display().to_string());
    let r = Readback::from_file(&rrd).expect("the recording reads back");
    let slow = r.points2d("figures/envelope/series/slow_tests");
    assert_eq!(slow.len(), 8, "{:?}", r.entities());
    let a1 = r.strips2d("figures/envelope/series/a1_static");
    assert_eq!(a1.len(), 1);
    let a1 = &a1[0];
    assert_eq!(a1.len(), 101);
    // The envelope's x axis starts at zero normal stress, at the left of the box; strength
    // grows with normal stress along A1 (up the figure: the view's y decreases).
    assert!(a1[0][0].abs() < 1e-6, "{:?}", a1[0]);
    assert!(
        a1.windows(2)
            .all(|w| w[1][0] > w[0][0] && w[1][1] < w[0][1])
    );
    // The tests lie inside the figure's box.
    assert!(
        slow.iter()
            .all(|p| (0.0..=160.0).contains(&p[0]) && (0.0..=100.0).contains(&p[1]))
    );
    let curves = r
        .entities()
        .iter()
        .filter(|e| e.contains("figures/curves/series/") && e.contains("test"))
        .filter(|e| r.static_rows(e) > 0)
        .count();
    assert!(curves > 0, "{:?}", r.entities());
    for e in ["images/envelope", "images/curves"] {
        assert_eq!(r.static_rows(e), 1, "{e}");
    }
    let fit = r.texts("notes/fit").concat();
    assert!(fit.contains("Lambda") && fit.contains("psi"), "{fit}");
    assert!(r.texts("notes/soil_section").concat().contains("[soil]"));
}

/// `fourier-fit --rrd`: measured and filtered speeds drawn in one static 2D figure, and
/// the coefficient table.
#[cfg(feature = "record")]
#[test]
fn fourier_fit_writes_its_figure_to_a_recording() {
    use tracksteer::record::readback::Readback;
    let dir = temp("drive-rrd");
    let rrd = dir.join("t140.rrd");
    let _ = std::fs::remove_file(&rrd);
    let out = run(&[
        "fourier-fit",
        &speeds_csv(),
        "--json",
        "--rrd",
        rrd.to_str().expect("utf8"),
    ]);
    let v = json(&out);
    let samples = usize::try_from(v["samples"].as_u64().expect("samples")).expect("fits");
    let r = Readback::from_file(&rrd).expect("the recording reads back");
    for side in ["left", "right"] {
        let m = r.points2d(&format!("figures/speeds/series/{side}_measured"));
        assert_eq!(m.len(), samples, "{side}: {:?}", r.entities());
        let fl = r
            .strips2d(&format!("figures/speeds/series/{side}_filtered"))
            .concat();
        assert!(fl.len() >= 500, "{side}");
        // The filtered history stays near the measured one on average (within 3 % of the
        // figure's height).
        let mean = |s: &[[f32; 2]]| s.iter().map(|p| f64::from(p[1])).sum::<f64>() / s.len() as f64;
        assert!((mean(&m) - mean(&fl)).abs() < 3.0, "{side}");
    }
    let t = r.texts("notes/coefficients").concat();
    assert!(t.contains("| 21 |"), "{t}");
    assert_eq!(r.static_rows("images/speeds"), 1);
}

/// The plots are labelled with the bundled font whatever the machine has: with
/// `TRACKSTEER_FONT` pointing at nothing the title is still drawn (dark text above the
/// chart, where an unlabelled plot has only its white margin and light grid).
#[cfg(feature = "gui")]
#[test]
fn plots_carry_labels_in_the_bundled_font() {
    let dir = temp("font");
    let prefix = dir.join("p");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args([
            "fit-soil",
            &shear_csv(),
            "--json",
            "--plot",
            prefix.to_str().expect("utf8"),
        ])
        .env("TRACKSTEER_FONT", dir.join("no-such-font.ttf"))
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    let v = json(&out);
    assert!(err.contains("using the bundled font"), "{err}");
    let path = v["plots"][0].as_str().expect("a plot").to_owned();
    let mut decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&path).expect("written"),
    ));
    // Plots are palette PNGs: expand them to RGB.
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("pixels");
    let channels = info.color_type.samples();
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let width = info.width as usize;
    // The title band: the 15 px margin and the caption below it.
    let dark = (0..45 * width)
        .filter(|&i| buf[i * channels..i * channels + 3].iter().all(|&c| c < 90))
        .count();
    assert!(dark > 150, "{dark} dark pixels in the title band of {path}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `soil-from-mc` writes a soil file a scene uses, with the converted constants; bad inputs
/// name the option and its range.
#[test]
fn soil_from_mc_writes_a_soil_a_scene_uses() {
    let dir = files::scratch("mc", "cli");
    let out_path = dir.join("loam.toml");
    let out_s = out_path.display().to_string();
    let out = run(&[
        "soil-from-mc",
        "--c",
        "1.72 kPa",
        "--phi",
        "29 deg",
        "--k",
        "2 cm",
        "--saturation",
        "100 kPa",
        "-o",
        &out_s,
        "--json",
    ]);
    let v = json(&out);
    let tan = 29f64.to_radians().tan();
    assert!((f(&v, "soil.a") - (1720.0 + 100e3 * tan)).abs() < 1e-6);
    assert!((f(&v, "soil.n") - 1e-5).abs() < 1e-18);
    let text = std::fs::read_to_string(&out_path).expect("written");
    assert!(
        text.contains("from = \"mohr-coulomb\"") && text.contains("# Strength:"),
        "{text}"
    );
    let scene = "name = \"t\"\n[vehicle]\nuse = \"vehicles/m113_report.toml\"\n[soil]\nuse = \"loam.toml\"\n\
         [drive]\nmode = \"tracks\"\nleft = \"5 m/s\"\nright = \"4 m/s\"\n";
    let sp = dir.join("s.toml");
    std::fs::write(&sp, scene).expect("writes");
    let c = Scene::load(&sp, &[])
        .and_then(|s| s.compile())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!((c.model.soil.a - f(&v, "soil.a")).abs() < 1e-6 * c.model.soil.a);
    assert!((c.model.soil.g - f(&v, "soil.g")).abs() < 1e-9 * c.model.soil.g);
    assert!(!c.model.options.shear_box_correction);

    for (args, needle) in [
        (["--c", "1 kPa", "--phi", "65 deg", "--k", "2 cm"], "--phi"),
        (["--c", "-1 kPa", "--phi", "30 deg", "--k", "2 cm"], "--c"),
        (["--c", "1 kPa", "--phi", "30 deg", "--k", "2 kg"], "--k"),
    ] {
        let mut a = vec!["soil-from-mc"];
        a.extend(args);
        let out = run(&a);
        cli::assert_exit(&out, 2);
        let e = cli::stderr(&out);
        assert!(e.contains(needle), "{e}");
        assert!(!e.contains("NaN") && !e.contains("panicked"), "{e}");
    }
}

/// `presets` lists every library file, in JSON, CSV and the table.
#[test]
fn presets_lists_every_library_file() {
    use tracksteer::scene::library::BUILTIN;
    let v = json(&run(&["presets", "--json"]));
    let files: Vec<&str> = v["presets"]
        .as_array()
        .expect("presets")
        .iter()
        .filter_map(|p| p["file"].as_str())
        .collect();
    let want: Vec<&str> = BUILTIN.iter().map(|b| b.path).collect();
    assert_eq!(files, want);
    for p in v["presets"].as_array().expect("presets") {
        assert!(!p["name"].as_str().unwrap_or("").is_empty(), "{p}");
        assert!(!p["source"].as_str().unwrap_or("").is_empty(), "{p}");
        assert!(p["outside_experience"].is_array(), "{p}");
    }
    let out = run(&["presets", "--csv"]);
    cli::assert_exit(&out, 0);
    let csv = String::from_utf8_lossy(&out.stdout);
    assert_eq!(csv.lines().count(), BUILTIN.len() + 1, "{csv}");
    let out = run(&["presets", "--us"]);
    cli::assert_exit(&out, 0);
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(
        table.contains("psi") && table.contains("vehicles/marder_chrono.toml"),
        "{table}"
    );
    assert!(table.contains("outside the report's experience"), "{table}");
}
