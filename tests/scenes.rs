//! Every shipped scene loads, compiles and (if steady) solves; scenes round-trip through
//! `to_toml`; bad input gives errors that name file, line, column and field.

#[path = "common/files.rs"]
mod files;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use tracksteer::model::Dimension;
use tracksteer::model::registry::{End, Kind, Limit, PARAMS, Param};
use tracksteer::model::steady;
use tracksteer::scene::{ErrorKind, Scene, SceneDrive, SceneError};
use tracksteer::units::{DEG, FT, IN, LBF, PSI, unit_factor};

use files::{place, replace_line, scenes_dir};

#[path = "scenes/library.rs"]
mod library;
#[path = "scenes/split.rs"]
mod split;
#[path = "scenes/terrain.rs"]
mod terrain;

fn shipped() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(scenes_dir())
        .expect("scenes/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

#[test]
fn there_are_the_promised_scenes() {
    let names: Vec<String> = shipped()
        .iter()
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    for want in [
        "m113_redwood_7b",
        "m113_redwood_7a",
        "m113_wes_site8",
        "test099_fourier",
        "test100_fourier",
        "test118_fourier",
        "test133_fourier",
        "test140_fourier",
        "test141_fourier",
        "report_steady_R034ft",
        "report_steady_R064ft",
        "report_steady_R083ft",
        "report_steady_R104ft",
        "report_steady_R121ft",
        "report_steady_R156ft",
        "teach_rigid_plastic_clay",
        "teach_sand",
        "teach_hard_surface",
        "teach_slope_traverse",
        "split_soil_turn",
        "sand_to_clay_turn",
        "hill_drive",
    ] {
        assert!(
            names.iter().any(|n| n == want),
            "missing scenes/{want}.toml"
        );
    }
}

#[test]
fn every_scene_compiles_and_steady_ones_solve() {
    for path in shipped() {
        let scene = Scene::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        let c = scene.compile().unwrap_or_else(|e| panic!("{e}"));
        match &c.drive {
            SceneDrive::Steady(d) => {
                let st = steady::solve(&c.model, d, None)
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                assert!(st.converged, "{}", path.display());
            }
            SceneDrive::Transient(t) => {
                let d = c.duration.expect("transient scenes give a duration");
                assert!(d > 0.0);
                let v = t.drive.speeds(0.5 * d);
                assert!(v.iter().all(|x| x.is_finite()));
            }
        }
    }
}

#[test]
fn every_scene_round_trips() {
    for path in shipped() {
        let scene = Scene::load(&path, &[]).expect("loads");
        let text = scene.to_toml().expect("writes");
        let again = Scene::parse(&text, &path, &[]).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(scene.spec, again.spec, "{}", path.display());
        let (a, b) = (scene.compile().expect("a"), again.compile().expect("b"));
        assert_eq!(a.model.vehicle, b.model.vehicle);
        assert_eq!(a.model.soil, b.model.soil);
        assert_eq!(a.drive, b.drive);
    }
}

#[test]
fn default_scene_values_are_the_reports_in_si() {
    let c = Scene::load(scenes_dir().join("m113_redwood_7b.toml"), &[])
        .expect("loads")
        .compile()
        .expect("compiles");
    let v = &c.model.vehicle;
    // Independent conversions: 105 in = 2.667 m, 18000 lbf, 6.5 psi, 270 psi/in.
    assert!((v.contact_length - 2.667).abs() < 1e-12);
    assert!((v.weight - 18_000.0 * LBF).abs() < 1e-9);
    assert!((v.approach_angle - 30.0 * DEG).abs() < 1e-15);
    assert!((c.model.soil.a - 6.5 * PSI).abs() < 1e-9);
    assert!((c.model.soil.g - 270.0 * PSI / IN).abs() < 1e-3);
    assert_eq!(
        c.drive.steady(),
        Some(&steady::SteadyDrive::Tracks {
            left: 5.0,
            right: 4.0
        })
    );
}

#[test]
fn fourier_scene_follows_eq1_of_its_table() {
    let c = Scene::load(scenes_dir().join("test140_fourier.toml"), &[])
        .expect("loads")
        .compile()
        .expect("compiles");
    let t = c.drive.transient().expect("transient");
    // Eq. 1 averages to A_1 over a period: outer (left) 19.704 ft/s, inner 17.737 ft/s.
    let n = 6000;
    let mut mean = [0.0; 2];
    for k in 0..n {
        let v = t.drive.speeds(60.0 * (f64::from(k) + 0.5) / f64::from(n));
        mean[0] += v[0] / f64::from(n);
        mean[1] += v[1] / f64::from(n);
    }
    assert!((mean[0] - 19.704 * FT).abs() < 1e-6, "{mean:?}");
    assert!((mean[1] - 17.737 * FT).abs() < 1e-6, "{mean:?}");
    assert_eq!(c.duration, Some(60.0));
    assert_eq!(t.initial.v_x, 0.0);
}

#[test]
fn overrides_use_the_file_syntax() {
    let path = scenes_dir().join("m113_redwood_7b.toml");
    let sets = [
        "vehicle.sprocket_power=\"120 kW\"",
        "drive.left=6 m/s",
        "ground.slope=\"10 deg\"",
        "solver.tension=paper",
    ]
    .map(String::from);
    let c = Scene::load(&path, &sets)
        .expect("loads")
        .compile()
        .expect("compiles");
    assert_eq!(c.model.vehicle.sprocket_power, 120e3);
    assert!((c.model.ground.slope - 10.0 * DEG).abs() < 1e-15);
    assert_eq!(
        c.model.options.tension,
        tracksteer::model::TensionRule::Paper
    );
    assert_eq!(
        c.drive.steady(),
        Some(&steady::SteadyDrive::Tracks {
            left: 6.0,
            right: 4.0
        })
    );
    // A bad override names the argument.
    for (arg, kind) in [
        ("vehicle.contact_lenght=3", ErrorKind::UnknownKey),
        ("vehicle.contact_length=\"3 kW\"", ErrorKind::Unit),
        ("vehicle.contact_length=-3", ErrorKind::Value),
        ("nonsense", ErrorKind::Override),
    ] {
        let e = Scene::load(&path, &[arg.to_owned()])
            .and_then(|s| s.compile())
            .expect_err(arg);
        assert_eq!(e.kind, kind, "{e}");
        assert!(e.to_string().contains(&format!("--set {arg}")), "{e}");
    }
}

/// A scratch folder for bad scenes.
fn scratch(name: &str) -> PathBuf {
    files::scratch("scenes", name)
}

/// The default scene with line `key = ...` of the `[section]` replaced by `replacement`;
/// returns the error and the 1-based line of the replacement.
fn broken(
    name: &str,
    base: &str,
    key: &str,
    replacement: &str,
) -> (SceneError, PathBuf, usize, String) {
    let (path, line_no) = files::edited_scene("scenes", name, base, key, replacement);
    let e = Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .expect_err(name);
    (e, path, line_no, replacement.to_owned())
}

fn assert_place(e: &SceneError, path: &Path, line: usize, column: usize, field: &str) {
    let msg = e.to_string();
    let want = place(path, line, Some(column));
    assert!(msg.starts_with(&want), "{msg}\n  wanted {want}");
    assert!(msg.contains(field), "{msg}\n  wanted field {field}");
}

#[test]
fn syntax_error_names_the_place() {
    let (e, path, line, _) = broken("syntax", "m113_redwood_7b.toml", "tread", "tread = \"85 in");
    assert_eq!(e.kind, ErrorKind::Syntax, "{e}");
    let msg = e.to_string();
    assert!(msg.starts_with(&place(&path, line, None)), "{msg}");
}

#[test]
fn unknown_key_suggests_the_nearest() {
    let (e, path, line, _) = broken(
        "unknown",
        "m113_redwood_7b.toml",
        "contact_length",
        "contact_lenght = \"105 in\"",
    );
    assert_eq!(e.kind, ErrorKind::UnknownKey);
    assert_place(&e, &path, line, 1, "vehicle.contact_lenght");
    assert!(
        e.to_string().contains("did you mean `contact_length`?"),
        "{e}"
    );
}

#[test]
fn wrong_unit_lists_accepted_units() {
    let r = "sprocket_power = \"145 ft\"";
    let (e, path, line, _) = broken("unit", "m113_redwood_7b.toml", "sprocket_power", r);
    assert_eq!(e.kind, ErrorKind::Unit);
    let col = r.find('"').expect("quote") + 1;
    assert_place(&e, &path, line, col, "vehicle.sprocket_power");
    assert!(
        e.to_string().contains("kW") && e.to_string().contains("hp"),
        "{e}"
    );
    let r = "sprocket_power = \"145 ponies\"";
    let (e, _, _, _) = broken("unit2", "m113_redwood_7b.toml", "sprocket_power", r);
    assert!(e.to_string().contains("unknown unit `ponies`"), "{e}");
}

#[test]
fn negative_length_is_placed_at_its_key() {
    let r = "contact_length = \"-105 in\"";
    let (e, path, line, _) = broken("negative", "m113_redwood_7b.toml", "contact_length", r);
    assert_eq!(e.kind, ErrorKind::Value);
    let col = r.find('"').expect("quote") + 1;
    assert_place(&e, &path, line, col, "vehicle.contact_length");
    assert!(e.to_string().contains("must be in [0.2, 8] m"), "{e}");
}

#[test]
fn wrong_type_and_missing_keys_are_placed() {
    let (e, path, line, _) = broken(
        "type",
        "m113_redwood_7b.toml",
        "mode",
        "mode = \"sideways\"",
    );
    assert_eq!(e.kind, ErrorKind::Type);
    assert_place(&e, &path, line, 8, "drive.mode");
    // `radius` under mode = "tracks" is not used.
    let (e, path, line, _) = broken(
        "unused",
        "m113_redwood_7b.toml",
        "duration",
        "radius = \"64 ft\"",
    );
    assert_eq!(e.kind, ErrorKind::Drive);
    assert_place(&e, &path, line, 1, "drive.radius");
    // No `weight`.
    let (e, _, _, _) = broken("missing", "m113_redwood_7b.toml", "weight", "");
    assert_eq!(e.kind, ErrorKind::MissingKey);
    assert!(e.to_string().contains("vehicle.weight"), "{e}");
}

#[test]
fn missing_fourier_table_names_the_file() {
    let r = "table = \"fourier/nope.csv\"";
    let (e, path, line, _) = broken("nofile", "test140_fourier.toml", "table", r);
    assert_eq!(e.kind, ErrorKind::Table);
    assert_place(&e, &path, line, 9, "drive.table");
    assert!(e.to_string().contains("nope.csv"), "{e}");
}

#[test]
fn malformed_fourier_table_names_file_and_row() {
    let dir = scratch("badtable");
    std::fs::create_dir_all(dir.join("fourier")).expect("dir");
    std::fs::write(
        dir.join("fourier/bad.csv"),
        "i,outer_A,outer_B,inner_A,inner_B\n1,19.7,0,17.7,0\n2,74.1,-54.1,64.5,-48.6\n3,17.0,oops,15.3,-0.3\n",
    )
    .expect("writes");
    let r = "table = \"fourier/bad.csv\"";
    let text = std::fs::read_to_string(scenes_dir().join("test140_fourier.toml")).expect("reads");
    let (text, _) = replace_line(&text, "table", r);
    let path = dir.join("scene.toml");
    std::fs::write(&path, &text).expect("writes");
    let e = Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .expect_err("bad table");
    assert_eq!(e.kind, ErrorKind::Table);
    let msg = e.to_string();
    // Row 3 of the coefficients is line 4 of the file.
    assert!(msg.contains("bad.csv:4:") && msg.contains("oops"), "{msg}");
    assert!(msg.contains("drive.table"), "{msg}");
    // An unreadable table (not a CSV with the columns) names the file too.
    std::fs::write(dir.join("fourier/bad.csv"), "\u{0}\u{1}garbage\n").expect("writes");
    let e = Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .expect_err("garbage");
    assert!(e.to_string().contains("bad.csv:1:"), "{e}");
}

#[test]
fn an_unreadable_scene_file_is_an_io_error() {
    let e = Scene::load("/nonexistent/scene.toml", &[]).expect_err("missing");
    assert_eq!(e.kind, ErrorKind::Io);
    assert!(e.to_string().contains("/nonexistent/scene.toml"));
}

#[test]
fn teaching_presets_are_what_they_say() {
    let load = |n: &str| {
        Scene::load(scenes_dir().join(n), &[])
            .expect("loads")
            .compile()
            .expect("compiles")
    };
    // Rigid-plastic cohesive: N = 0, C_d = 0, Lambda = 0, very large G.
    let s = load("teach_rigid_plastic_clay.toml").model.soil;
    assert!(
        s.n == 0.0 && s.c_d == 0.0 && s.lambda == 0.0 && s.g >= 1e8,
        "{s:?}"
    );
    assert!(s.cohesion() > 0.0);
    // Cohesionless sand: M = A, C_d = 0.
    let s = load("teach_sand.toml").model.soil;
    assert!(s.cohesion() == 0.0 && s.c_d == 0.0, "{s:?}");
    // Slope traverse: 10 deg, aspect 90 deg.
    let g = load("teach_slope_traverse.toml").model.ground;
    assert!((g.slope - 10.0 * DEG).abs() < 1e-15 && (g.aspect - 90.0 * DEG).abs() < 1e-15);
}

fn docs_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs")
}

/// The Fourier tests with recovered coefficients.
const FOURIER_TESTS: [u32; 6] = [99, 100, 118, 133, 140, 141];

/// The numeric cells of a row of a markdown table in `text` whose first cell is `first`.
fn doc_row(text: &str, first: &str) -> Vec<f64> {
    let line = text
        .lines()
        .find(|l| l.split('|').nth(1).is_some_and(|c| c.trim() == first))
        .unwrap_or_else(|| panic!("docs/data.md has no table row `{first}`"));
    line.split('|')
        .skip(2)
        .flat_map(|c| c.split('/'))
        .filter_map(|c| c.trim().parse().ok())
        .collect()
}

/// The first five columns (`i, outer_A, outer_B, inner_A, inner_B`) of a coefficient table
/// and its remaining text per row.
fn coefficients(path: &Path) -> Vec<([f64; 5], String)> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().expect("header");
    assert!(
        header.starts_with("i,outer_A,outer_B,inner_A,inner_B,"),
        "{}: {header}",
        path.display()
    );
    lines
        .map(|l| {
            let mut cells = l.splitn(6, ',');
            let mut v = [0.0; 5];
            for x in &mut v {
                *x = cells
                    .next()
                    .and_then(|c| c.trim().parse().ok())
                    .unwrap_or_else(|| panic!("{}: bad row {l}", path.display()));
            }
            (v, cells.next().unwrap_or("").to_owned())
        })
        .collect()
}

/// Each shipped Fourier table against what docs/data.md quotes: 21 rows, the mean speeds
/// `A_1` of Tables 5, 10 and 12 (also in docs/data/tests.toml), the column sums, `B_1 = 0`,
/// and no difference from the table as printed (`docs/data/fourier/as_printed`) but those its
/// last column lists.
#[test]
fn fourier_tables_are_the_documented_readings() {
    const COLUMNS: [&str; 5] = ["i", "outer_A", "outer_B", "inner_A", "inner_B"];
    let doc = std::fs::read_to_string(docs_dir().join("data.md")).expect("docs/data.md");
    let tests: toml::Table = toml::from_str(
        &std::fs::read_to_string(docs_dir().join("data/tests.toml")).expect("tests.toml"),
    )
    .expect("tests.toml parses");
    for n in FOURIER_TESTS {
        let name = format!("test{n:03}");
        let ours = coefficients(&scenes_dir().join(format!("fourier/{name}.csv")));
        let printed = coefficients(&docs_dir().join(format!("data/fourier/as_printed/{name}.csv")));
        assert_eq!(ours.len(), 21, "{name}: Eq. 1 has 21 rows");
        assert_eq!(printed.len(), 21, "{name}: as printed");
        // Mean speeds: the field-test table of docs/data.md and tests.toml.
        let means = doc_row(&doc, &n.to_string());
        let a1 = [ours[0].0[1], ours[0].0[3]];
        assert!(
            means.windows(2).any(|w| w == a1),
            "{name}: A_1 {a1:?} not quoted in docs/data.md ({means:?})"
        );
        let quoted = &tests["test"][&n.to_string()]["mean_track_speed_ftps"];
        assert_eq!(quoted["outer"].as_float(), Some(a1[0]), "{name}");
        assert_eq!(quoted["inner"].as_float(), Some(a1[1]), "{name}");
        assert!(
            ours[0].0[2] == 0.0 && ours[0].0[4] == 0.0,
            "{name}: B_1 = 0"
        );
        // Column sums.
        let sums = doc_row(&doc, &format!("{name}.csv"));
        assert_eq!(sums.len(), 4, "{name}: four sums in docs/data.md");
        for (c, want) in sums.iter().enumerate() {
            let got: f64 = ours.iter().map(|(v, _)| v[c + 1]).sum();
            assert!(
                (got - want).abs() < 5e-5,
                "{name}: sum of {} is {got}, docs/data.md says {want}",
                COLUMNS[c + 1]
            );
        }
        // Changes from the printed table: exactly the ones listed, each `col:old->new`.
        for ((row, changes), (as_printed, _)) in ours.iter().zip(&printed) {
            assert_eq!(row[0], as_printed[0], "{name}: row order");
            let mut listed = [false; 5];
            for change in changes.split('|').map(str::trim).filter(|c| !c.is_empty()) {
                let (col, values) = change.split_once(':').expect("col:old->new");
                let (old, new) = values.split_once("->").expect("old->new");
                let c = COLUMNS
                    .iter()
                    .position(|k| *k == col)
                    .unwrap_or_else(|| panic!("{change}"));
                let (old, new): (f64, f64) = (old.parse().expect("old"), new.parse().expect("new"));
                assert_eq!(as_printed[c], old, "{name} row {}: {change}", row[0]);
                assert_eq!(row[c], new, "{name} row {}: {change}", row[0]);
                listed[c] = true;
            }
            for c in 1..5 {
                if !listed[c] {
                    assert_eq!(
                        row[c], as_printed[c],
                        "{name} row {}: {} differs from the printed table without a note",
                        row[0], COLUMNS[c]
                    );
                }
            }
        }
    }
}

/// The Fourier scenes: the period is the `T_t` estimate of docs/data/tests.toml with its
/// range and basis, and Eq. 1 of the compiled drive averages to the table's `A_1` over it.
#[test]
fn fourier_scenes_use_the_documented_period() {
    let tests: toml::Table = toml::from_str(
        &std::fs::read_to_string(docs_dir().join("data/tests.toml")).expect("tests.toml"),
    )
    .expect("tests.toml parses");
    for n in FOURIER_TESTS {
        let name = format!("test{n:03}");
        let t = &tests["test"][&n.to_string()];
        let scene =
            Scene::load(scenes_dir().join(format!("{name}_fourier.toml")), &[]).expect("loads");
        let c = scene.compile().expect("compiles");
        let drive = &c.drive.transient().expect("transient").drive;
        let period = match &drive.tracks[0] {
            tracksteer::model::drive::History::Fourier(f) => f.period,
            other => panic!("{other:?}"),
        };
        let want = t["T_t_estimate_s"].as_integer().expect("estimate") as f64;
        assert_eq!(period, want, "{name}");
        let range: Vec<String> = t["T_t_range_s"]
            .as_array()
            .expect("range")
            .iter()
            .map(|v| format!("{} s", v.as_integer().unwrap_or(-1)))
            .collect();
        let spec_range: Vec<String> = scene
            .spec
            .drive
            .period_range
            .as_ref()
            .expect("period_range")
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(spec_range, range, "{name}");
        assert_eq!(
            scene.spec.drive.period_basis.as_deref(),
            t["T_t_basis"].as_str(),
            "{name}"
        );
        // The outer columns drive the left track (outer = "left").
        let mean = t["mean_track_speed_ftps"].as_table().expect("means");
        let k = 4000;
        let mut avg = [0.0; 2];
        for i in 0..k {
            let v = drive.speeds(period * (f64::from(i) + 0.5) / f64::from(k));
            avg[0] += v[0] / f64::from(k);
            avg[1] += v[1] / f64::from(k);
        }
        for (j, side) in ["outer", "inner"].iter().enumerate() {
            let want = mean[*side].as_float().expect("float") * FT;
            assert!(
                (avg[j] - want).abs() < 1e-6,
                "{name} {side}: {} vs {want}",
                avg[j]
            );
        }
    }
}

/// The shipped library files, `scenes/vehicles/*.toml` and `scenes/soils/*.toml`.
fn library_files() -> Vec<PathBuf> {
    let mut v = Vec::new();
    for dir in ["vehicles", "soils"] {
        v.extend(
            std::fs::read_dir(scenes_dir().join(dir))
                .expect("library folder")
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "toml")),
        );
    }
    v.sort();
    v
}

/// Every physical value of a shipped scene or library file (`[vehicle]`, `[soil]`,
/// `[ground]`, `[drive]`) carries a provenance tag in its comment: printed, inferred, M113
/// data or assumed (docs/data.md).
#[test]
fn every_scene_value_has_a_provenance_tag() {
    const TAGS: [&str; 4] = ["printed", "inferred", "M113 data", "assumed"];
    const UNTAGGED: [&str; 11] = [
        "name",
        "description",
        "source",
        "period_basis",
        "mode",
        "use",
        "from",
        "soil_left",
        "soil_right",
        "heightfield",
        "soil",
    ];
    let mut missing = Vec::new();
    let mut seen = 0;
    let library = library_files();
    assert!(library.len() >= 14, "{library:?}");
    for path in shipped().into_iter().chain(library) {
        let text = std::fs::read_to_string(&path).expect("reads");
        let mut section = String::new();
        for (i, line) in text.lines().enumerate() {
            let l = line.trim_start();
            if l.starts_with('[') {
                section = l.trim_matches(|c| c == '[' || c == ']').to_owned();
                continue;
            }
            let Some((key, rest)) = l.split_once('=') else {
                continue;
            };
            let key = key.trim();
            let top = section.split('.').next().unwrap_or("");
            if l.starts_with('#')
                || !["vehicle", "soil", "soils", "ground", "drive"].contains(&top)
                || UNTAGGED.contains(&key)
            {
                continue;
            }
            seen += 1;
            let comment = rest.split_once('#').map_or("", |(_, c)| c);
            if !TAGS.iter().any(|t| comment.contains(t)) {
                missing.push(format!("{}:{}: {line}", path.display(), i + 1));
            }
        }
    }
    assert!(seen > 300, "only {seen} values looked at");
    assert!(
        missing.is_empty(),
        "values without a provenance tag:\n{}",
        missing.join("\n")
    );
}

/// The default scene's text with its `[drive]` section replaced by `drive`.
fn with_drive(drive: &str) -> String {
    let text = std::fs::read_to_string(scenes_dir().join("m113_redwood_7b.toml")).expect("reads");
    let start = text.find("[drive]").expect("[drive]");
    let end = text.find("[solver]").expect("[solver]");
    format!("{}{drive}\n{}", &text[..start], &text[end..])
}

#[test]
fn steps_and_csv_drives_compile_and_round_trip() {
    let dir = scratch("steps");
    let text = with_drive(
        "[drive]\nmode = \"steps\"\nleft = \"5 m/s\"\nright = \"5 m/s\"\nramp = \"0.5 s\"\nduration = \"4 s\"\n\
         [[drive.steps]]\nat = \"1 s\"\nright = \"6 m/s\"\n[[drive.steps]]\nat = \"2 s\"\nleft = \"4 m/s\"\n",
    );
    let path = dir.join("steps.toml");
    std::fs::write(&path, &text).expect("writes");
    let scene = Scene::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let c = scene.compile().unwrap_or_else(|e| panic!("{e}"));
    let d = &c.drive.transient().expect("transient").drive;
    // Before the first step both at 5; after its 0.5 s ramp the right is at 6, the left
    // holds; after the second the left is at 4.
    assert_eq!(d.speeds(0.5), [5.0, 5.0]);
    assert_eq!(d.speeds(1.6), [5.0, 6.0]);
    assert_eq!(d.speeds(3.0), [4.0, 6.0]);
    assert_eq!(c.duration, Some(4.0));
    let again = Scene::parse(&scene.to_toml().expect("writes"), &path, &[]).expect("reads back");
    assert_eq!(again.spec, scene.spec);

    std::fs::write(
        dir.join("run.csv"),
        "time (s),left (ft/s),right\n0,10,3\n2,20,4\n",
    )
    .expect("writes");
    let text = with_drive("[drive]\nmode = \"csv\"\nfile = \"run.csv\"\n");
    let path = dir.join("csv.toml");
    std::fs::write(&path, &text).expect("writes");
    let c = Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .unwrap_or_else(|e| panic!("{e}"));
    let d = &c.drive.transient().expect("transient").drive;
    // Halfway: left (15 ft/s) interpolated, right in m/s (no unit in its header).
    let v = d.speeds(1.0);
    assert!(
        (v[0] - 15.0 * FT).abs() < 1e-12 && (v[1] - 3.5).abs() < 1e-12,
        "{v:?}"
    );
    assert_eq!(c.duration, Some(2.0));
    // A bad row names its line.
    std::fs::write(
        dir.join("run.csv"),
        "time (s),left (ft/s),right\n0,10,3\n1,x,4\n",
    )
    .expect("writes");
    let e = Scene::load(&path, &[])
        .and_then(|s| s.compile())
        .expect_err("bad row");
    assert!(e.to_string().contains("run.csv:3:"), "{e}");
}

#[test]
fn drive_values_out_of_range_are_placed_at_their_own_key() {
    let r = "radius = \"-3 ft\"";
    let (e, path, line, _) = broken("radius", "report_steady_R064ft.toml", "radius", r);
    assert_eq!(e.kind, ErrorKind::Value, "{e}");
    assert_place(
        &e,
        &path,
        line,
        r.find('"').expect("quote") + 1,
        "drive.radius",
    );
    assert_eq!(e.field.as_deref(), Some("drive.radius"));
    let path = scenes_dir().join("report_steady_R064ft.toml");
    for (arg, key) in [
        ("drive.speed=\"-1 ft/s\"", "drive.speed"),
        ("drive.speed=\"1000 ft/s\"", "drive.speed"),
    ] {
        let e = Scene::load(&path, &[arg.to_owned()])
            .and_then(|s| s.compile())
            .expect_err(arg);
        assert_eq!(e.field.as_deref(), Some(key), "{e}");
        assert!(e.to_string().contains(&format!("--set {arg}")), "{e}");
    }
    let path = scenes_dir().join("m113_redwood_7b.toml");
    let e = Scene::load(&path, &["drive.right=\"500 m/s\"".to_owned()])
        .and_then(|s| s.compile())
        .expect_err("too fast");
    assert_eq!(e.field.as_deref(), Some("drive.right"), "{e}");
}

#[test]
fn solver_options_are_read_as_the_registry_types_them() {
    let path = scenes_dir().join("m113_redwood_7b.toml");
    let load = |arg: &str| Scene::load(&path, &[arg.to_owned()]).and_then(|s| s.compile());
    for (arg, kind, says) in [
        ("solver.nodes_per_panel=-3", ErrorKind::Value, "[2, 32]"),
        ("solver.nodes_per_panel=40", ErrorKind::Value, "[2, 32]"),
        ("solver.nodes_per_panel=6.5", ErrorKind::Type, "integer"),
        ("solver.tension=tight", ErrorKind::Type, "belt"),
        ("solver.shear_box_correction=maybe", ErrorKind::Type, "bool"),
        (
            "solver.initial_displacement=\"-1 in\"",
            ErrorKind::Value,
            "auto",
        ),
    ] {
        let e = load(arg).expect_err(arg);
        assert_eq!(e.kind, kind, "{arg}: {e}");
        let key = arg.split('=').next().unwrap_or("");
        assert_eq!(e.field.as_deref(), Some(key), "{e}");
        assert!(e.to_string().contains(says), "{arg}: {e}");
    }
    let c = load("solver.initial_displacement=auto").expect("auto");
    assert_eq!(c.model.options.initial_displacement, None);
    let c = load("solver.nodes_per_panel=8").expect("8 nodes");
    assert_eq!(c.model.options.nodes_per_panel, 8);
    let c = load("solver.shear_box_correction=false").expect("off");
    assert!(!c.model.options.shear_box_correction);
}

/// One end of a registry range for the docs: the limit in `unit` (4 significant digits)
/// or the other parameter's symbol.
fn range_end(l: Limit, dim: Dimension, unit: &str) -> String {
    match l {
        Limit::Value(v) => {
            let x = v / unit_factor(unit, dim).expect("a registry unit");
            let x: f64 = format!("{x:.3e}").parse().expect("a number");
            format!("{x}")
        }
        Limit::Of { symbol, .. } => symbol.to_owned(),
    }
}

/// A registry range in `unit` for the docs: `[0.2, 8] m`, `(D, 5] m`.
fn range_text(p: &Param, unit: &str) -> String {
    let (open, low) = match p.range.low {
        End::Closed(l) => ('[', l),
        End::Open(l) => ('(', l),
        End::Free => panic!("{}: open-ended", p.key),
    };
    let (close, high) = match p.range.high {
        End::Closed(l) => (']', l),
        End::Open(l) => (')', l),
        End::Free => panic!("{}: open-ended", p.key),
    };
    let integer = if p.kind == Kind::Integer {
        "integer "
    } else {
        ""
    };
    let unit_text = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    format!(
        "{integer}{open}{}, {}{close}{unit_text}",
        range_end(low, p.dimension, unit),
        range_end(high, p.dimension, unit)
    )
}

/// The table of plausible ranges in docs/scene.md is the registry's, row for row
/// (`UPDATE_DOCS=1` rewrites it from the registry).
/// The generated section of docs/scene.md between `begin` and `end` equals `table`;
/// with `UPDATE_DOCS` set, it is rewritten instead.
fn generated_section(begin: &str, end: &str, table: &str, what: &str, message: &str) {
    let path = docs_dir().join("scene.md");
    let doc = std::fs::read_to_string(&path).expect("docs/scene.md");
    let start = doc
        .find(begin)
        .unwrap_or_else(|| panic!("docs/scene.md has the {what} marker"))
        + begin.len();
    let stop = start + doc[start..].find(end).expect("the end marker");
    if std::env::var_os("UPDATE_DOCS").is_some() {
        let new = format!("{}{table}{}", &doc[..start], &doc[stop..]);
        std::fs::write(&path, new).expect("writes docs/scene.md");
        return;
    }
    assert_eq!(doc[start..stop], *table, "{message}");
}

#[test]
fn the_documented_ranges_are_the_registrys() {
    const BEGIN: &str = "<!-- ranges: generated from src/model/registry.rs; `UPDATE_DOCS=1 cargo test --test scenes the_documented_ranges` rewrites it -->\n";
    const END: &str = "<!-- end of the generated ranges -->";
    let mut table = String::from("| key | range (SI) | range (US) | basis |\n|---|---|---|---|\n");
    for p in &PARAMS {
        let _ = writeln!(
            table,
            "| `{}` | {} | {} | {} |",
            p.key,
            range_text(p, p.units.si),
            range_text(p, p.units.us),
            p.range.basis
        );
    }
    generated_section(
        BEGIN,
        END,
        &table,
        "ranges",
        "docs/scene.md's ranges differ from the registry; rerun with UPDATE_DOCS=1",
    );
}

#[test]
fn the_documented_effects_are_the_registrys() {
    const BEGIN: &str = "<!-- effects: generated from src/model/affects.rs; `UPDATE_DOCS=1 cargo test --test scenes the_documented_effects` rewrites it -->\n";
    const END: &str = "<!-- end of the generated effects -->";
    let yes = |b: bool| if b { "yes" } else { "-" };
    let mut table = String::from(
        "| key | steady | transient | limits | drawing | how |\n|---|---|---|---|---|---|\n",
    );
    for e in &tracksteer::model::affects::VEHICLE {
        let _ = writeln!(
            table,
            "| `{}` | {} | {} | {} | {} | {} |",
            e.key,
            yes(e.steady),
            yes(e.transient),
            yes(e.limits),
            yes(e.drawing),
            e.how
        );
    }
    generated_section(
        BEGIN,
        END,
        &table,
        "effects",
        "docs/scene.md's effects differ from src/model/affects.rs; rerun with UPDATE_DOCS=1",
    );
}

/// The default vehicle's 64 ft speed limit with one vehicle value at a time at the low
/// and the high end of what is plausible for an M113-class vehicle: the table of
/// docs/scene.md, computed as `tracksteer limit --radius 64ft --set KEY=VALUE` computes it
/// (the scene's parameters with the one value set, the default search).
#[test]
fn the_documented_sensitivity_is_the_models() {
    use tracksteer::model::limits::{self, LimitOptions};
    use tracksteer::model::{Model, Turn};
    use tracksteer::units::parse_quantity;
    const BEGIN: &str = "<!-- sensitivity: generated from the model; `UPDATE_DOCS=1 cargo test --test scenes the_documented_sensitivity` rewrites it -->\n";
    const END: &str = "<!-- end of the generated sensitivity -->";
    const ROWS: [(&str, &str, &str); 12] = [
        ("vehicle.weight", "16000 lbf", "20000 lbf"),
        ("vehicle.contact_length", "95 in", "115 in"),
        ("vehicle.track_width", "13 in", "17 in"),
        ("vehicle.tread", "80 in", "90 in"),
        ("vehicle.road_wheel_spacing", "21 in", "35 in"),
        ("vehicle.cg_height", "0.8 m", "1.1 m"),
        ("vehicle.cg_offset", "-0.2 m", "0.2 m"),
        ("vehicle.yaw_inertia", "20000 kg m^2", "30000 kg m^2"),
        ("vehicle.approach_angle", "20 deg", "40 deg"),
        ("vehicle.departure_angle", "15 deg", "35 deg"),
        ("vehicle.sprocket_power", "120 kW", "160 kW"),
        ("vehicle.rolling_resistance", "0.05", "0.12"),
    ];
    let c = Scene::load(scenes_dir().join("m113_redwood_7b.toml"), &[])
        .and_then(|s| s.compile())
        .unwrap_or_else(|e| panic!("{e}"));
    let base = c.model.parameters();
    let limit = |key: Option<(&str, &str)>| {
        let mut p = base.clone();
        if let Some((key, text)) = key {
            let dim = tracksteer::model::registry::param(key)
                .expect("a key")
                .dimension;
            let x = parse_quantity(text, dim).unwrap_or_else(|e| panic!("{text}: {e}"));
            assert!(p.set(key, x), "{key}");
        }
        let m = Model::from_parameters(p).unwrap_or_else(|e| panic!("{key:?}: {e}"));
        match limits::speed_limit(&m, 64.0 * FT, Turn::Right, &LimitOptions::default()) {
            Ok(l) => format!("{:.2} m/s ({})", l.speed, l.governing.name()),
            Err(e) => format!("no limit ({e})"),
        }
    };
    let middle = limit(None);
    let mut table = String::from(
        "| key | low | limit at low | limit at the scene's value | high | limit at high |\n|---|---|---|---|---|---|\n",
    );
    for (key, low, high) in ROWS {
        let _ = writeln!(
            table,
            "| `{key}` | {low} | {} | {middle} | {high} | {} |",
            limit(Some((key, low))),
            limit(Some((key, high)))
        );
    }
    // Every vehicle value has its row, in registry order.
    let keys: Vec<&str> = ROWS.iter().map(|r| r.0).collect();
    let vehicle: Vec<&str> = tracksteer::model::affects::VEHICLE
        .iter()
        .map(|e| e.key)
        .collect();
    assert_eq!(keys, vehicle);
    generated_section(
        BEGIN,
        END,
        &table,
        "sensitivity",
        "docs/scene.md's sensitivity table differs from the model; rerun with UPDATE_DOCS=1",
    );
}

/// Every shipped scene's parameters lie inside the registry's ranges (the loader refuses
/// them otherwise; this names the parameter that a widened scene would push out).
#[test]
fn shipped_scenes_lie_inside_the_plausible_ranges() {
    for path in shipped() {
        let c = Scene::load(&path, &[])
            .and_then(|s| s.compile())
            .unwrap_or_else(|e| panic!("{e}"));
        let p = c.model.parameters();
        for e in &PARAMS {
            let v = (e.get)(&p);
            assert!(e.accepts(v, &p), "{}: {} = {v}", path.display(), e.key);
        }
    }
}
