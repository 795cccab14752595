//! Paths, scratch folders and edited scenes, shared by the tests (no binary and no `gui`
//! feature needed): include with `#[path = "common/files.rs"] mod files;`.
// Each test file uses a part of these.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The shipped scenes, `scenes/`.
pub fn scenes_dir() -> PathBuf {
    root().join("scenes")
}

/// A shipped scene, `scenes/<name>`.
pub fn scene(name: &str) -> PathBuf {
    scenes_dir().join(name)
}

/// A fresh, empty folder `<prefix>-<name>` in the test scratch folder `CARGO_TARGET_TMPDIR`
/// (inside the target directory, so that test runs leave nothing in the system's temp
/// dir; emptied if an earlier run left it).
pub fn scratch(prefix: &str, name: &str) -> PathBuf {
    fresh_dir(&format!("{prefix}-{name}"))
}

/// A path `name` in the test scratch folder `CARGO_TARGET_TMPDIR`, removed if an earlier
/// run left it.
pub fn target_tmp(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_file(&p);
    p
}

/// A fresh, empty folder `name` in `CARGO_TARGET_TMPDIR` (emptied if an earlier run left
/// it).
pub fn fresh_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

/// `text` with each line that sets `key` (`key = ...` or `key=...` at the start of the
/// line) replaced by `replacement`, and the 1-based number of the (last) replaced line.
/// Panics when no line sets `key`.
pub fn replace_line(text: &str, key: &str, replacement: &str) -> (String, usize) {
    let mut at = 0;
    let lines: Vec<&str> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if l.starts_with(&format!("{key} ")) || l.starts_with(&format!("{key}=")) {
                at = i + 1;
                replacement
            } else {
                l
            }
        })
        .collect();
    assert!(at > 0, "no line sets {key}");
    (lines.join("\n"), at)
}

/// The shipped scene `base` with the line of `key` replaced by `replacement`, written as
/// `scene.toml` into [`scratch`]`(prefix, name)` (with an empty `fourier/` folder beside
/// it, for tables): its path and the replaced line's number.
pub fn edited_scene(
    prefix: &str,
    name: &str,
    base: &str,
    key: &str,
    replacement: &str,
) -> (PathBuf, usize) {
    let text = std::fs::read_to_string(scene(base)).expect("reads the scene");
    let (text, line) = replace_line(&text, key, replacement);
    let dir = scratch(prefix, name);
    std::fs::create_dir_all(dir.join("fourier")).expect("dir");
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).expect("writes the scene");
    (path, line)
}

/// How a message places something in `path`: `path:line:` or, with a column,
/// `path:line:column:`.
pub fn place(path: &Path, line: usize, column: Option<usize>) -> String {
    match column {
        Some(c) => format!("{}:{line}:{c}:", path.display()),
        None => format!("{}:{line}:", path.display()),
    }
}
