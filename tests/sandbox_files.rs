//! The sandbox's files (issue 12, item 7): asking before unsaved changes are discarded, the
//! "save as" path cleared on a new scene, relative data paths, the pick kept, and a save
//! over the user's scene that keeps its comments and layout.
#![cfg(feature = "gui")]

mod common;

use std::path::{Path, PathBuf};

use egui_kittest::kittest::Queryable;
use tracksteer::app::io::IoCommand;
use tracksteer::app::scene_file::{CHANGED, HEADER, MODIFIED};
use tracksteer::app::ui::file_ui::DISCARD_TITLE;
use tracksteer::app::{Command, Sim};

fn scene(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
}

/// A fresh, empty folder in the test scratch folder `CARGO_TARGET_TMPDIR` (the system's
/// temp dir stays clean).
fn temp_dir(what: &str) -> PathBuf {
    let d = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("files-{what}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

#[test]
fn loading_a_scene_over_unsaved_changes_asks_first_and_clears_the_save_path() {
    let mut h = common::harness();
    h.run();
    h.state_mut().push(Command::SetParam {
        key: "soil.a",
        value: 60e3,
    });
    h.run();
    assert!(!h.state().io.unsaved.is_empty());
    h.state_mut().io.save_text = "my_scene.toml".into();
    let before = h.state().sim.scene_path().to_path_buf();
    let target = scene("teach_sand.toml");
    h.state_mut().push(Command::LoadScene(target.clone()));
    h.run();
    // Asked, not loaded.
    let _ = h.get_by_label(DISCARD_TITLE);
    assert_eq!(h.state().sim.scene_path(), before);
    h.get_by_label("cancel").click();
    h.run();
    assert!(h.query_by_label(DISCARD_TITLE).is_none());
    assert_eq!(h.state().sim.scene_path(), before);
    assert!((h.state().sim.model().soil.a - 60e3).abs() < 1e-9);
    // Asked again; discarding loads it and clears the path typed for the old scene.
    h.state_mut().push(Command::LoadScene(target.clone()));
    h.run();
    h.get_by_label("discard and load").click();
    h.run();
    assert_eq!(h.state().sim.scene_path(), target);
    assert!(h.state().io.save_text.is_empty());
    // Nothing unsaved: no question.
    h.state_mut().push(Command::LoadDefaultScene);
    h.run();
    assert!(h.query_by_label(DISCARD_TITLE).is_none());
    assert_eq!(
        h.state().sim.scene_path(),
        Path::new(tracksteer::app::sim::DEFAULT_SCENE_PATH)
    );
}

#[test]
fn saving_over_the_users_scene_keeps_its_comments_and_marks_what_changed() {
    let dir = temp_dir("comments");
    let path = dir.join("mine.toml");
    let original = tracksteer::app::sim::DEFAULT_SCENE;
    std::fs::write(&path, original).expect("writes");
    let mut h = common::harness_with(Sim::load(&path).expect("loads"));
    h.run();
    h.state_mut().push(Command::SetParam {
        key: "vehicle.tread",
        value: 2.2,
    });
    h.run();
    h.state_mut().io.push(IoCommand::SaveScene(path.clone()));
    h.run();
    assert!(
        h.state().sim.warnings().is_empty(),
        "{:?}",
        h.state().sim.warnings()
    );
    let text = std::fs::read_to_string(&path).expect("written");
    // Every comment line of the user's file is still there.
    for line in original.lines().filter(|l| l.trim_start().starts_with('#')) {
        assert!(text.contains(line), "lost comment {line:?} in\n{text}");
    }
    // The changed value keeps its own comment and is marked.
    let tread = text
        .lines()
        .find(|l| l.starts_with("tread"))
        .expect("a tread line");
    let old = original
        .lines()
        .find(|l| l.starts_with("tread"))
        .expect("the scene gives the tread");
    let comment = old[old.find('#').expect("commented") + 1..].trim();
    // The provenance is now "edited", with what the file had.
    assert!(tread.contains(comment), "{tread}");
    assert!(tread.contains(CHANGED), "{tread}");
    assert!(tread.contains("(was \"85 in\""), "{tread}");
    assert!(!tread.starts_with("tread = \"85 in\""), "{tread}");
    // Unchanged lines as they were.
    let weight = original
        .lines()
        .find(|l| l.starts_with("weight"))
        .expect("weight");
    assert!(text.lines().any(|l| l == weight), "{text}");
    assert!(text.contains(MODIFIED));
    assert_eq!(text.matches(HEADER).count(), 1);
    // A second save: one header, one mark, "(modified)" once.
    h.state_mut().push(Command::SetParam {
        key: "vehicle.tread",
        value: 2.3,
    });
    h.run();
    h.state_mut().io.push(IoCommand::SaveScene(path.clone()));
    h.run();
    let text2 = std::fs::read_to_string(&path).expect("written");
    assert_eq!(text2.matches(HEADER).count(), 1, "{text2}");
    assert_eq!(text2.matches(MODIFIED).count(), 1, "{text2}");
    let tread = text2
        .lines()
        .find(|l| l.starts_with("tread"))
        .expect("tread");
    assert_eq!(tread.matches(CHANGED).count(), 1, "{tread}");
    let back = Sim::load(&path).expect("loads");
    assert!((back.model().vehicle.tread - 2.3).abs() < 1e-9);
}

#[test]
fn a_saved_transient_scene_keeps_a_relative_table_path_and_the_pick() {
    use tracksteer::app::ui::pick_ui::{Pinned, Place};
    let src = scene("test140_fourier.toml");
    let mut h = common::harness_with(Sim::load(&src).expect("loads"));
    h.run();
    h.state_mut().view.pick.pinned = Some(Pinned {
        scene_path: src.clone(),
        place: Place::Ground {
            point: [1.0, 2.0, 0.0],
        },
    });
    let dir = temp_dir("relative").join("sub");
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join("t140.toml");
    h.state_mut().io.push(IoCommand::SaveScene(path.clone()));
    h.run();
    assert!(
        h.state().sim.warnings().is_empty(),
        "{:?}",
        h.state().sim.warnings()
    );
    let text = std::fs::read_to_string(&path).expect("written");
    let table = text
        .lines()
        .find(|l| l.starts_with("table"))
        .expect("a table line");
    let value = table.split('"').nth(1).expect("quoted");
    assert!(!Path::new(value).is_absolute(), "{table}");
    assert!(value.ends_with("fourier/test140.csv"), "{table}");
    assert!(dir.join(value).exists(), "{value} from {}", dir.display());
    // The same file under another name is no change.
    let changed = text
        .lines()
        .find(|l| l.starts_with("# Changed in the sandbox:"))
        .expect("header");
    assert!(!changed.contains("drive.table"), "{changed}");
    assert!(Sim::load(&path).is_ok());
    // The pick stays pinned (on the scene under its new name).
    h.run();
    let pin = h.state().view.pick.pinned.as_ref().expect("still pinned");
    assert_eq!(pin.scene_path, path);
}

#[test]
fn save_as_after_us_edits_writes_the_values_in_us_units_marked_edited() {
    use tracksteer::app::Control;
    use tracksteer::model::Turn;
    use tracksteer::units::{FT, System};
    let dir = temp_dir("us-edits");
    let path = dir.join("mine.toml");
    std::fs::write(&path, tracksteer::app::sim::DEFAULT_SCENE).expect("writes");
    let mut h = common::harness_with(Sim::load(&path).expect("loads"));
    h.state_mut().view.units = System::Us;
    h.run();
    // As typed in US units: "64 ft" and "20 ft/s" in the radius controls, a 10 deg slope.
    h.state_mut().push(Command::SetControl(Control::Radius {
        radius: 64.0 * FT,
        speed: 20.0 * FT,
        turn: Turn::Right,
    }));
    h.state_mut().push(Command::SetGround {
        slope_rad: 10f64.to_radians(),
        heading_rad: 0.0,
    });
    h.run();
    let out = dir.join("saved.toml");
    h.state_mut().io.push(IoCommand::SaveScene(out.clone()));
    h.run();
    let text = std::fs::read_to_string(&out).expect("written");
    let line = |key: &str| {
        text.lines()
            .find(|l| l.starts_with(&format!("{key} ")))
            .unwrap_or_else(|| panic!("no {key} line in\n{text}"))
            .to_owned()
    };
    let radius = line("radius");
    assert!(radius.starts_with("radius = \"64 ft\""), "{radius}");
    assert!(radius.contains(CHANGED), "{radius}");
    let speed = line("speed");
    assert!(speed.starts_with("speed = \"20 ft/s\""), "{speed}");
    // The slope's provenance is "edited" now, not "assumed: level ground" alone.
    let slope = line("slope");
    assert!(slope.starts_with("slope = \"10 deg\""), "{slope}");
    assert!(
        slope.contains(&format!("{CHANGED} (was \"0 deg\": assumed: level ground")),
        "{slope}"
    );
    // An SI edit of the same file keeps SI.
    h.state_mut().view.units = System::Si;
    h.run();
    h.state_mut().push(Command::SetControl(Control::Radius {
        radius: 20.0,
        speed: 6.0,
        turn: Turn::Right,
    }));
    h.run();
    let out2 = dir.join("saved_si.toml");
    h.state_mut().io.push(IoCommand::SaveScene(out2.clone()));
    h.run();
    let text2 = std::fs::read_to_string(&out2).expect("written");
    assert!(text2.contains("speed = \"6 m/s\""), "{text2}");
    let back = Sim::load(&out).expect("the US file loads");
    match back.control() {
        Control::Radius { radius, speed, .. } => {
            assert!((radius - 64.0 * FT).abs() < 1e-9 && (speed - 20.0 * FT).abs() < 1e-9);
        }
        c => panic!("{c:?}"),
    }
}

/// Picking a vehicle and a soil from the library (issue 29): the model takes their values,
/// undo gives the scene's back, and "save as" writes `use = ...` without the values.
#[test]
fn library_picks_are_undoable_and_saved_as_references() {
    let dir = temp_dir("library-pick");
    let path = dir.join("mine.toml");
    std::fs::write(&path, tracksteer::app::sim::DEFAULT_SCENE).expect("writes");
    let mut h = common::harness_with(Sim::load(&path).expect("loads"));
    h.run();
    let before = h.state().sim.model().clone();
    h.state_mut()
        .push(Command::UseLibrary("vehicles/marder_chrono.toml".into()));
    h.run();
    let m = h.state().sim.model().clone();
    assert!((m.vehicle.tread - 2.72).abs() < 1e-12, "{:?}", m.vehicle);
    assert_eq!(m.soil, before.soil);
    assert_eq!(
        h.state().sim.library_use("vehicle"),
        Some("vehicles/marder_chrono.toml")
    );
    // A Mohr-Coulomb soil brings its solver flag.
    h.state_mut()
        .push(Command::UseLibrary("soils/wong_sandy_loam.toml".into()));
    h.run();
    assert!(!h.state().sim.model().options.shear_box_correction);
    assert!(!h.state().io.unsaved.is_empty());
    let out = dir.join("picked.toml");
    h.state_mut().io.push(IoCommand::SaveScene(out.clone()));
    h.run();
    let text = std::fs::read_to_string(&out).expect("written");
    let section = |name: &str| -> String {
        text.split(&format!("[{name}]"))
            .nth(1)
            .and_then(|t| t.split("\n[").next())
            .unwrap_or_default()
            .to_owned()
    };
    let vehicle = section("vehicle");
    assert!(
        vehicle.contains("use = \"vehicles/marder_chrono.toml\""),
        "{text}"
    );
    assert!(!vehicle.contains("tread"), "{text}");
    let soil = section("soil");
    assert!(
        soil.contains("use = \"soils/wong_sandy_loam.toml\""),
        "{text}"
    );
    assert!(!soil.contains("\na = "), "{text}");
    let back = Sim::load(&out).expect("the saved scene loads");
    assert_eq!(back.model().vehicle, m.vehicle);
    assert_eq!(back.model().soil, h.state().sim.model().soil);
    // Undo twice: the scene's own vehicle and soil.
    h.state_mut().push(Command::Undo);
    h.run();
    h.state_mut().push(Command::Undo);
    h.run();
    assert_eq!(h.state().sim.model().vehicle, before.vehicle);
    assert_eq!(h.state().sim.model().soil, before.soil);
    assert_eq!(h.state().sim.library_use("vehicle"), None);
}

/// A value edited over a scene that takes its vehicle from the library is saved as an
/// override beside the `use`, marked edited; the file's other values stay out (issue 29).
#[test]
fn an_edit_over_a_library_vehicle_is_saved_as_an_override() {
    let dir = temp_dir("library-edit");
    let path = dir.join("mine.toml");
    std::fs::copy(scene("library_turn.toml"), &path).expect("copies");
    let mut h = common::harness_with(Sim::load(&path).expect("loads"));
    h.run();
    assert!(
        h.state().io.unsaved.is_empty(),
        "{:?}",
        h.state().io.unsaved
    );
    h.state_mut().push(Command::SetParam {
        key: "vehicle.cg_height",
        value: 1.2,
    });
    h.run();
    let out = dir.join("saved.toml");
    h.state_mut().io.push(IoCommand::SaveScene(out.clone()));
    h.run();
    let text = std::fs::read_to_string(&out).expect("written");
    let vehicle = text
        .split("[vehicle]")
        .nth(1)
        .and_then(|t| t.split("\n[").next())
        .unwrap_or_default();
    assert!(
        vehicle.contains("use = \"vehicles/m113_report.toml\""),
        "{text}"
    );
    let cg = vehicle
        .lines()
        .find(|l| l.starts_with("cg_height"))
        .unwrap_or_else(|| panic!("no cg_height in\n{text}"));
    assert!(cg.starts_with("cg_height = \"1.2 m\""), "{cg}");
    assert!(cg.contains(CHANGED), "{cg}");
    assert!(!vehicle.contains("tread"), "{text}");
    let back = Sim::load(&out).expect("loads");
    assert_eq!(back.model().vehicle.cg_height, 1.2);
    assert_eq!(
        back.model().vehicle.tread,
        h.state().sim.model().vehicle.tread
    );
}

/// The soil of a patch and under a track, chosen in the Ground panel (issue 30): the
/// model's terrain follows, undo restores it, and a saved scene writes the choice and
/// loads back with it.
#[test]
fn terrain_soils_are_chosen_undone_and_saved() {
    use tracksteer::app::command::{GroundEdit, SoilPlace};
    use tracksteer::model::Side;
    let dir = temp_dir("terrain-soils");
    let src = scene("sand_to_clay_turn.toml");
    let mut text = std::fs::read_to_string(&src).expect("reads");
    text.push_str("\n[soils.clay]\nuse = \"soils/redwood_7b_139_144.toml\"\n");
    let path = dir.join("mine.toml");
    std::fs::write(&path, &text).expect("writes");
    let mut h = common::harness_with(Sim::load(&path).expect("loads"));
    h.run();
    let before = h.state().sim.model().clone();
    let terrain = before.terrain.clone().expect("a terrain");
    assert_eq!(terrain.soils[terrain.patches[0].soil].name, "sand");
    h.state_mut().push(Command::EditGround(GroundEdit::Soil {
        place: SoilPlace::Patch(0),
        soil: "clay".into(),
    }));
    h.run();
    h.state_mut().push(Command::EditGround(GroundEdit::Soil {
        place: SoilPlace::Track(Side::Right),
        soil: "sand".into(),
    }));
    h.run();
    let m = h.state().sim.model().clone();
    let t = m.terrain.clone().expect("a terrain");
    assert_eq!(t.soils[t.patches[0].soil].name, "clay");
    assert_eq!(t.base_names[1], "sand");
    assert!(m.split_soil());
    let out = dir.join("chosen.toml");
    h.state_mut().io.push(IoCommand::SaveScene(out.clone()));
    h.run();
    let saved = std::fs::read_to_string(&out).expect("written");
    assert!(saved.contains("soil_right = \"sand\""), "{saved}");
    let back = Sim::load(&out).expect("the saved scene loads");
    let bt = back.model().terrain.clone().expect("a terrain");
    assert_eq!(bt.soils[bt.patches[0].soil].name, "clay");
    assert_eq!(back.model().track_soils, m.track_soils);
    h.state_mut().push(Command::Undo);
    h.run();
    h.state_mut().push(Command::Undo);
    h.run();
    assert_eq!(h.state().sim.model().terrain, before.terrain);
    assert_eq!(h.state().sim.model().track_soils, None);
    // A patch added, its blend changed, the first removed: the terrain follows.
    h.state_mut()
        .push(Command::EditGround(GroundEdit::AddPatch {
            soil: "clay".into(),
            rect: [30.0, -5.0, 40.0, 5.0],
            blend: 0.5,
        }));
    h.run();
    h.state_mut().push(Command::EditGround(GroundEdit::Blend {
        patch: 1,
        blend: 2.0,
    }));
    h.run();
    h.state_mut()
        .push(Command::EditGround(GroundEdit::RemovePatch(0)));
    h.run();
    let t = h.state().sim.model().terrain.clone().expect("a terrain");
    assert_eq!(t.patches.len(), 1);
    assert_eq!(t.patches[0].blend, 2.0);
    assert_eq!(t.soils[t.patches[0].soil].name, "clay");
    // A patch that names no soil of the scene is refused and changes nothing.
    h.state_mut()
        .push(Command::EditGround(GroundEdit::AddPatch {
            soil: "nowhere".into(),
            rect: [0.0, 0.0, 1.0, 1.0],
            blend: 0.0,
        }));
    h.run();
    assert_eq!(h.state().sim.model().terrain.as_deref(), Some(&*t));
    // A heightfield from a CSV beside the scene, then back to the plane.
    std::fs::write(dir.join("tilt.csv"), "0,0.5,1\n0,0.5,1\n0,0.5,1\n").expect("writes");
    h.state_mut()
        .push(Command::EditGround(GroundEdit::Heightfield(Some(
            tracksteer::app::command::HeightfieldEdit {
                file: "tilt.csv".into(),
                size: [20.0, 20.0],
                height_range: None,
                origin: None,
            },
        ))));
    h.run();
    let g = h
        .state()
        .sim
        .model()
        .heights()
        .cloned()
        .expect("a heightfield");
    assert_eq!((g.nx, g.ny), (3, 3));
    assert!((g.height([5.0, 0.0]) - 0.75).abs() < 1e-12);
    h.state_mut()
        .push(Command::EditGround(GroundEdit::Heightfield(None)));
    h.run();
    assert!(h.state().sim.model().heights().is_none());
}
