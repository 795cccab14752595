//! A reader that closes stdout early (`tracksteer simulate scene.toml --csv | head -1`)
//! ends the command quietly with success, not with a panic.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};

#[test]
fn a_closed_stdout_ends_the_command_quietly() {
    // A 60 s run: its CSV is far larger than a pipe's buffer.
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/test140_fourier.toml");
    let mut child = Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args(["simulate", scene.to_str().expect("utf8"), "--csv"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let stdout = child.stdout.take().expect("piped");
    let mut reader = BufReader::new(stdout);
    // The inputs' `#` comment block, then the header.
    let mut first = String::new();
    loop {
        first.clear();
        reader.read_line(&mut first).expect("a header line");
        if !first.starts_with('#') {
            break;
        }
    }
    assert!(first.starts_with("time,"), "{first}");
    // The reader is dropped here: the rest of the output meets a closed pipe.
    drop(reader);
    let out = child.wait_with_output().expect("ends");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(0), "{err}");
}
