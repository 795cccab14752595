//! Helpers of the tests that run the `tracksteer` binary (no `gui` feature needed):
//! include with `#[path = "common/cli.rs"] mod cli;` (paths and scratch folders are in
//! `common/files.rs`).
// Each test file uses a part of these.
#![allow(dead_code)]

use std::process::{Command, Output};

use serde_json::Value;

/// Runs `tracksteer args...` to completion.
pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args(args)
        .output()
        .expect("runs")
}

/// Asserts that the run exited with `code`, showing its stderr when it did not.
#[track_caller]
pub fn assert_exit(out: &Output, code: i32) {
    assert_eq!(out.status.code(), Some(code), "{}", stderr(out));
}

/// Stderr as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Stdout as JSON (whatever the exit code), or a panic showing stdout and stderr.
pub fn stdout_json(out: &Output) -> Value {
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not JSON ({e}):\n{}\nstderr:\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

/// The number at dotted `path` of `v` (`"tracks.left.power"`), or a panic naming it.
pub fn f(v: &Value, path: &str) -> f64 {
    let mut x = v;
    for k in path.split('.') {
        x = &x[k];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number: {x}"))
}
