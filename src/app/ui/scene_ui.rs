//! Scene menu: the shipped scenes, the built-in default, any file by path.

use std::path::PathBuf;

use super::Panel;
use crate::app::command::Command;

/// The scene row at the top.
pub fn scene_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let mut out = Vec::new();
    ui.horizontal(|ui| {
        ui.strong("tracksteer");
        let current = cx.sim.scene_path().display().to_string();
        egui::ComboBox::from_label("scene")
            .selected_text(&current)
            .width(320.0)
            .show_ui(ui, |ui| {
                if ui.selectable_label(false, "built-in default").clicked() {
                    out.push(Command::LoadDefaultScene);
                }
                for p in cx.scenes {
                    let name = p.display().to_string();
                    if ui.selectable_label(name == current, &name).clicked() {
                        out.push(Command::LoadScene(p.clone()));
                    }
                }
            });
        ui.label("open");
        let r = ui.add(
            egui::TextEdit::singleline(&mut *cx.open_text)
                .hint_text("path/to/scene.toml")
                .desired_width(220.0),
        );
        let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if (ui.button("load").clicked() || enter) && !cx.open_text.trim().is_empty() {
            out.push(Command::LoadScene(PathBuf::from(cx.open_text.trim())));
        }
    });
    cx.extend(out);
}

/// The shipped scenes: `*.toml` in `scenes/` of the working folder and in the folder of
/// `extra` (a scene given on the command line), sorted, without duplicates.
#[must_use]
pub fn find_scenes(extra: Option<&std::path::Path>) -> Vec<PathBuf> {
    let mut dirs = vec![PathBuf::from("scenes")];
    if let Some(d) = extra.and_then(std::path::Path::parent) {
        dirs.push(d.to_path_buf());
    }
    let mut out: Vec<PathBuf> = dirs
        .iter()
        .filter_map(|d| std::fs::read_dir(d).ok())
        .flatten()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    out.sort();
    out.dedup();
    out
}
