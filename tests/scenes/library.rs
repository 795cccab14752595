//! Library files (`use = "vehicles/..."`) and Mohr-Coulomb soils (`from = "mohr-coulomb"`):
//! a used file gives the same model as the values inline, overrides win, errors name both
//! files, a saved scene keeps the reference and writes only its overrides.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use tracksteer::model::soil::strength;
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::scene::library::BUILTIN;
use tracksteer::scene::{ErrorKind, Scene};
use tracksteer::units::DEG;

const KPA: f64 = 1000.0;

use super::files::{scenes_dir, scratch};

/// The default scene's text with its `[vehicle]` (or `[soil]`) section replaced by `section`.
fn with_section(name: &str, section: &str) -> String {
    let text = std::fs::read_to_string(scenes_dir().join("m113_redwood_7b.toml")).expect("reads");
    replace_section(&text, name, section)
}

/// `text` with its section `[name]` replaced by `section`.
fn replace_section(text: &str, name: &str, section: &str) -> String {
    let head = format!("[{name}]");
    let start = text.find(&head).expect("section");
    let end = start + text[start + 1..].find("\n[").expect("next section") + 1;
    format!("{}{section}\n{}", &text[..start], &text[end..])
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    if let Some(parent) = p.parent() {
        std::fs::create_dir_all(parent).expect("dir");
    }
    std::fs::write(&p, text).expect("writes");
    p
}

fn load(path: &Path, sets: &[&str]) -> Result<Scene, tracksteer::scene::SceneError> {
    let sets: Vec<String> = sets.iter().map(|s| (*s).to_owned()).collect();
    Scene::load(path, &sets)
}

fn solve(scene: &Scene) -> steady::Steady {
    let c = scene.compile().unwrap_or_else(|e| panic!("{e}"));
    let drive = SteadyDrive::Tracks {
        left: 5.0,
        right: 4.0,
    };
    steady::solve(&c.model, &drive, None).unwrap_or_else(|e| panic!("{e:?}"))
}

#[test]
fn a_used_vehicle_gives_the_same_model_as_the_values_inline() {
    let dir = scratch("library", "same");
    let inline = load(&scenes_dir().join("m113_redwood_7b.toml"), &[]).expect("loads");
    let path = write(
        &dir,
        "used.toml",
        &with_section(
            "vehicle",
            "[vehicle]\nuse = \"vehicles/m113_report.toml\"\n",
        ),
    );
    let used = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let (a, b) = (
        inline.compile().expect("inline"),
        used.compile().expect("used"),
    );
    assert_eq!(a.model.vehicle, b.model.vehicle);
    let (sa, sb) = (solve(&inline), solve(&used));
    assert_eq!(sa.residual.to_bits(), sb.residual.to_bits());
    assert_eq!(
        sa.solution.yaw_rate.to_bits(),
        sb.solution.yaw_rate.to_bits()
    );
    assert_eq!(
        sa.solution.velocity.map(f64::to_bits),
        sb.solution.velocity.map(f64::to_bits)
    );
    // The soil by reference too: bit-identical.
    let text = with_section(
        "vehicle",
        "[vehicle]\nuse = \"vehicles/m113_report.toml\"\n",
    );
    let text = replace_section(
        &text,
        "soil",
        "[soil]\nuse = \"soils/redwood_7b_139_144.toml\"\n",
    );
    let path = write(&dir, "both.toml", &text);
    let both = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let c = both.compile().expect("compiles");
    assert_eq!(c.model.soil, a.model.soil);
    let sc = solve(&both);
    assert_eq!(
        sc.solution.yaw_rate.to_bits(),
        sa.solution.yaw_rate.to_bits()
    );
    assert_eq!(
        sc.solution.velocity.map(f64::to_bits),
        sa.solution.velocity.map(f64::to_bits)
    );
}

#[test]
fn an_override_wins_and_is_all_that_is_written_back() {
    let dir = scratch("library", "override");
    let path = write(
        &dir,
        "s.toml",
        &with_section(
            "vehicle",
            "[vehicle]\nuse = \"vehicles/m113_report.toml\"\ncg_height = \"1.2 m\"\n",
        ),
    );
    let s = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let c = s.compile().expect("compiles");
    assert_eq!(c.model.vehicle.cg_height, 1.2);
    assert!((c.model.vehicle.tread - 85.0 * 0.0254).abs() < 1e-12);
    // --set beats the file and the scene.
    let s2 = load(&path, &["vehicle.cg_height=1.3 m"]).expect("loads");
    assert_eq!(s2.compile().expect("compiles").model.vehicle.cg_height, 1.3);
    // Written back: the reference and the override, not the file's values.
    let text = s.to_toml().expect("writes");
    let vehicle = text
        .split("[vehicle]")
        .nth(1)
        .and_then(|t| t.split("\n[").next())
        .unwrap_or("");
    assert!(
        vehicle.contains("use = \"vehicles/m113_report.toml\""),
        "{vehicle}"
    );
    assert!(vehicle.contains("cg_height = \"1.2 m\""), "{vehicle}");
    assert!(!vehicle.contains("tread"), "{vehicle}");
    assert!(!vehicle.contains("name"), "{vehicle}");
    let again = Scene::parse(&text, &path, &[]).expect("reads back");
    assert_eq!(again.spec, s.spec);
    // A value set equal to the file's is not an override.
    let mut spec = s.spec.clone();
    assert!(spec.vehicle.is_inherited("tread"));
    assert!(!spec.vehicle.is_inherited("cg_height"));
    spec.put("vehicle.tread", None);
    assert!(!spec.vehicle.is_inherited("tread"));
}

#[test]
fn set_use_picks_another_file() {
    let dir = scratch("library", "set");
    write(
        &dir,
        "vehicles/light.toml",
        "[vehicle]\nuse = \"m113_report.toml\"\nweight = \"9000 lbf\"   # assumed\nname = \"light\"\n",
    );
    write(
        &dir,
        "vehicles/m113_report.toml",
        &BUILTIN[0].text.replace("18000 lbf", "17000 lbf"),
    );
    let path = write(
        &dir,
        "s.toml",
        &with_section("vehicle", "[vehicle]\ncg_height = \"1.1 m\"\n"),
    );
    // Without a `use` the section lacks its values.
    let e = load(&path, &[])
        .and_then(|s| s.compile())
        .expect_err("incomplete");
    assert_eq!(e.kind, ErrorKind::MissingKey, "{e}");
    let s = load(&path, &["vehicle.use=vehicles/light.toml"]).unwrap_or_else(|e| panic!("{e}"));
    let c = s.compile().expect("compiles");
    // The chain: light.toml (9000 lbf) over the local m113_report.toml (which is found
    // before the built-in one), the scene's cg_height over both.
    assert!((c.model.vehicle.weight - 9000.0 * 4.448_221_615_260_5).abs() < 1e-6);
    assert_eq!(c.model.vehicle.cg_height, 1.1);
    assert_eq!(s.spec.vehicle.text("name"), Some("light"));
    // Over a scene that writes every vehicle value, --set vehicle.use would change nothing:
    // refused, not silently ignored.
    let e = load(
        &scenes_dir().join("m113_redwood_7b.toml"),
        &["vehicle.use=vehicles/marder_chrono.toml"],
    )
    .expect_err("a use that changes nothing");
    assert_eq!(e.kind, ErrorKind::Override, "{e}");
    assert!(e.to_string().contains("would change nothing"), "{e}");
}

#[test]
fn bad_references_name_both_files() {
    let dir = scratch("library", "bad");
    // Missing.
    let path = write(
        &dir,
        "missing.toml",
        &with_section("vehicle", "[vehicle]\nuse = \"vehicles/nope.toml\"\n"),
    );
    let e = load(&path, &[]).expect_err("missing");
    let msg = e.to_string();
    let line = std::fs::read_to_string(&path)
        .expect("reads")
        .lines()
        .position(|l| l.starts_with("use = "))
        .expect("use line")
        + 1;
    assert!(
        msg.starts_with(&format!("{}:{line}:", path.display())),
        "{msg}"
    );
    assert!(
        msg.contains("vehicle.use") && msg.contains("cannot find `vehicles/nope.toml`"),
        "{msg}"
    );
    assert!(
        msg.contains("vehicles/m113_report.toml"),
        "lists the library: {msg}"
    );

    // A cycle: a -> b -> a.
    write(&dir, "vehicles/a.toml", "[vehicle]\nuse = \"b.toml\"\n");
    write(
        &dir,
        "vehicles/b.toml",
        "[vehicle]\nname = \"b\"\nuse = \"a.toml\"\n",
    );
    let path = write(
        &dir,
        "cycle.toml",
        &with_section("vehicle", "[vehicle]\nuse = \"vehicles/a.toml\"\n"),
    );
    let msg = load(&path, &[]).expect_err("cycle").to_string();
    assert!(msg.contains("a cycle of `use`"), "{msg}");
    assert!(
        msg.contains("b.toml:3:7 (used by"),
        "placed in b.toml: {msg}"
    );
    assert!(
        msg.contains(&format!("{}:{line}:", path.display())),
        "and the scene's line: {msg}"
    );
}

/// The line of `use = ` in the default scene with a replaced section.
fn use_line(path: &Path) -> usize {
    std::fs::read_to_string(path)
        .expect("reads")
        .lines()
        .position(|l| l.starts_with("use = "))
        .expect("use line")
        + 1
}

#[test]
fn mistakes_in_a_used_file_are_placed_in_it() {
    let dir = scratch("library", "bad-file");
    // An unknown key in the used file: placed in it, with the scene's line.
    write(
        &dir,
        "vehicles/typo.toml",
        "[vehicle]\nuse = \"m113_report.toml\"\ntred = \"2 m\"  # assumed\n",
    );
    write(&dir, "vehicles/m113_report.toml", BUILTIN[0].text);
    let path = write(
        &dir,
        "typo.toml",
        &with_section("vehicle", "[vehicle]\nuse = \"vehicles/typo.toml\"\n"),
    );
    let line = use_line(&path);
    let e = load(&path, &[]).expect_err("typo");
    assert_eq!(e.kind, ErrorKind::UnknownKey);
    let msg = e.to_string();
    assert!(msg.contains("typo.toml:3:1 (used by"), "{msg}");
    assert!(
        msg.contains(&format!("{}:{line}:", path.display())),
        "{msg}"
    );
    assert!(msg.contains("did you mean `tread`"), "{msg}");

    // A value out of range in the used file: placed at its line there.
    write(
        &dir,
        "vehicles/neg.toml",
        "[vehicle]\nuse = \"m113_report.toml\"\n\ntread = \"-2 m\"  # assumed\n",
    );
    let path = write(
        &dir,
        "neg.toml",
        &with_section("vehicle", "[vehicle]\nuse = \"vehicles/neg.toml\"\n"),
    );
    let e = load(&path, &[])
        .and_then(|s| s.compile())
        .expect_err("negative tread");
    assert_eq!(e.kind, ErrorKind::Value);
    assert!(e.to_string().contains("neg.toml:4:9 (used by"), "{e}");

    // A file without the section, a file of the other kind.
    write(&dir, "soils/empty.toml", "# nothing\n");
    let path = write(
        &dir,
        "empty.toml",
        &with_section("soil", "[soil]\nuse = \"soils/empty.toml\"\n"),
    );
    let msg = load(&path, &[]).expect_err("empty").to_string();
    assert!(msg.contains("has no [soil] table"), "{msg}");
    let path = write(
        &dir,
        "kind.toml",
        &with_section("soil", "[soil]\nuse = \"vehicles/m113_report.toml\"\n"),
    );
    let msg = load(&path, &[])
        .expect_err("a vehicle file as a soil")
        .to_string();
    assert!(
        msg.contains("unknown key `vehicle` at the top level of a soil file"),
        "{msg}"
    );
}

/// A Mohr-Coulomb soil file, `c` and `phi` as given.
fn mc_soil(c: &str, phi: &str) -> String {
    format!(
        "[soil]\nname = \"test sand\"\nfrom = \"mohr-coulomb\"\n\
         c = \"{c}\"    # assumed\nphi = \"{phi}\"    # assumed\nk = \"2.5 cm\"   # assumed\n\
         saturation = \"100 kPa\"  # assumed\n"
    )
}

#[test]
fn a_mohr_coulomb_soil_is_converted() {
    let dir = scratch("library", "mc");
    write(&dir, "soils/sand.toml", &mc_soil("1.04 kPa", "28 deg"));
    let path = write(
        &dir,
        "s.toml",
        &with_section("soil", "[soil]\nuse = \"soils/sand.toml\"\n"),
    );
    let s = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let c = s.compile().unwrap_or_else(|e| panic!("{e}"));
    let soil = &c.model.soil;
    let (coh, phi) = (1.04 * KPA, 28.0 * DEG);
    // Strength at 1 kPa: Mohr-Coulomb within 1 %; at high stress: c + S tan(phi).
    let at1 = strength(soil, 1.0 * KPA, 0.0);
    let mc = coh + 1.0 * KPA * phi.tan();
    assert!((at1 / mc - 1.0).abs() < 0.01, "{at1} vs {mc}");
    let top = coh + 100.0 * KPA * phi.tan();
    assert!((strength(soil, 5e3 * KPA, 0.0) / top - 1.0).abs() < 1e-9);
    assert_eq!((soil.c_d, soil.lambda), (0.0, 0.0));
    assert!(!c.model.options.shear_box_correction);
    // Written back in its own form, without the converted constants.
    let text = s.to_toml().expect("writes");
    assert!(!text.contains("shear_box_correction"), "{text}");
    assert!(!text.contains("\na = "), "{text}");
    assert_eq!(
        Scene::parse(&text, &path, &[]).expect("reads back").spec,
        s.spec
    );
    // An override of a converted constant wins.
    let s = load(&path, &["soil.g=500 psi/in"]).expect("loads");
    let g = s.compile().expect("compiles").model.soil.g;
    assert!((g / (500.0 * 6894.757 / 0.0254) - 1.0).abs() < 1e-6, "{g}");
    // The shear-box correction cannot be asked for.
    let e = load(&path, &["solver.shear_box_correction=true"]).expect_err("refused");
    assert_eq!(e.field.as_deref(), Some("solver.shear_box_correction"));
}

#[test]
fn mohr_coulomb_inputs_out_of_range_name_both_files() {
    let dir = scratch("library", "mc-bad");
    for (c, phi, field, line) in [
        ("1 kPa", "60 deg", "soil.phi", 5),
        ("1 kPa", "0 deg", "soil.phi", 5),
        ("-1 kPa", "30 deg", "soil.c", 4),
    ] {
        write(&dir, "soils/bad.toml", &mc_soil(c, phi));
        let path = write(
            &dir,
            "s.toml",
            &with_section("soil", "[soil]\nuse = \"soils/bad.toml\"\n"),
        );
        let e = load(&path, &[]).expect_err("refused");
        assert_eq!(e.field.as_deref(), Some(field), "{e}");
        assert_eq!(e.kind, ErrorKind::Value, "{e}");
        let msg = e.to_string();
        assert!(msg.contains(&format!("bad.toml:{line}:")), "{msg}");
        assert!(
            msg.contains(&format!("(used by {}:", path.display())),
            "{msg}"
        );
    }
    // Mohr-Coulomb keys without `from`.
    let path = write(
        &dir,
        "nofrom.toml",
        &with_section("soil", "[soil]\nphi = \"30 deg\"\n"),
    );
    let e = load(&path, &[]).expect_err("refused");
    assert_eq!(e.field.as_deref(), Some("soil.phi"), "{e}");
}

#[test]
fn every_library_file_compiles_into_a_scene() {
    for b in BUILTIN {
        let section = if b.path.starts_with("vehicles/") {
            "vehicle"
        } else {
            "soil"
        };
        let text = with_section(section, &format!("[{section}]\nuse = \"{}\"\n", b.path));
        let s = Scene::parse(&text, Path::new("/nowhere/x.toml"), &[])
            .unwrap_or_else(|e| panic!("{}: {e}", b.path));
        let c = s.compile().unwrap_or_else(|e| panic!("{}: {e}", b.path));
        assert!(c.model.vehicle.weight > 0.0, "{}", b.path);
        let (name, source) = if section == "vehicle" {
            (s.spec.vehicle.text("name"), s.spec.vehicle.text("source"))
        } else {
            (s.spec.soil.text("name"), s.spec.soil.text("source"))
        };
        assert!(
            name.is_some_and(|n| !n.is_empty()) && source.is_some_and(|n| !n.is_empty()),
            "{}: every library file has a name and a source",
            b.path
        );
    }
}

/// Every preset runs `steady` and `limit` on the report's 64 ft radius without a failure:
/// each vehicle on the report's soil and on a Mohr-Coulomb one, each soil under the report's
/// vehicle; the vehicles' table of docs/scene.md is what they give.
#[test]
fn every_preset_runs_steady_and_limit() {
    use tracksteer::model::Turn;
    use tracksteer::model::limits::{self, LimitOptions};
    use tracksteer::scene::library::{self, Kind};
    use tracksteer::units::FT;
    const SOILS: [&str; 2] = [
        "soils/redwood_7b_139_144.toml",
        "soils/wong_sandy_loam.toml",
    ];
    let radius = 64.0 * FT;
    let run = |vehicle: &str, soil: &str| -> String {
        let text = library::scene_text("preset", vehicle, soil);
        let c = Scene::parse(&text, Path::new("/nowhere/preset.toml"), &[])
            .and_then(|s| s.compile())
            .unwrap_or_else(|e| panic!("{vehicle} on {soil}: {e}"));
        let drive = SteadyDrive::Radius {
            radius,
            speed: 3.0,
            turn: Turn::Right,
        };
        let st = steady::solve(&c.model, &drive, None)
            .unwrap_or_else(|e| panic!("{vehicle} on {soil}: steady: {e:?}"));
        assert!(st.converged, "{vehicle} on {soil}");
        let l = limits::speed_limit(&c.model, radius, Turn::Right, &LimitOptions::default())
            .unwrap_or_else(|e| panic!("{vehicle} on {soil}: limit: {e}"));
        assert!(l.speed.is_finite() && l.speed > 0.0, "{vehicle} on {soil}");
        format!(
            "{:.2} m/s, {:.1} ft/s ({})",
            l.speed,
            l.speed / FT,
            l.governing.name()
        )
    };
    let mut table = String::from("| vehicle | ");
    table.push_str(&SOILS.map(|s| format!("on `{s}`")).join(" | "));
    table.push_str(" |\n|---|---|---|\n");
    for b in BUILTIN {
        match Kind::of(b.path, b.text) {
            Some(Kind::Vehicle) => {
                let cells: Vec<String> = SOILS.iter().map(|s| run(b.path, s)).collect();
                let _ = writeln!(table, "| `{}` | {} |", b.path, cells.join(" | "));
            }
            Some(Kind::Soil) => {
                let _ = run(library::COMPANION_VEHICLE, b.path);
            }
            None => panic!("{}: neither a vehicle nor a soil", b.path),
        }
    }
    super::generated_section(
        "<!-- presets: generated from the library; `UPDATE_DOCS=1 cargo test --test scenes every_preset_runs` rewrites it -->\n",
        "<!-- end of the generated presets -->",
        &table,
        "presets",
        "docs/scene.md's table of the presets' speed limits differs from the model; rerun with UPDATE_DOCS=1",
    );
}

/// A recording or report writes the scene resolved: every value, the library's too, beside
/// the `use` that brought it (and it reads back to the same model).
#[test]
fn the_resolved_scene_is_self_contained() {
    let path = super::files::scenes_dir().join("library_turn.toml");
    let s = Scene::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let text = s.to_toml_resolved().expect("writes");
    assert!(
        text.contains("use = \"vehicles/m113_report.toml\""),
        "{text}"
    );
    assert!(text.contains("tread = \"85 in\""), "{text}");
    assert!(text.contains("g = \"270 psi/in\""), "{text}");
    let back = Scene::parse(&text, &path, &[]).expect("reads back");
    let (a, b) = (
        s.compile().expect("compiles").model,
        back.compile().expect("compiles").model,
    );
    assert_eq!(a.vehicle, b.vehicle);
    assert_eq!(a.soil, b.soil);
}
