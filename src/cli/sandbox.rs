//! `tracksteer sandbox [scene.toml]` (and `tracksteer` alone): the interactive window.

use std::path::PathBuf;

use anyhow::Result;

use super::Outcome;

/// Options of `sandbox`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    /// The scene to open (default: the built-in scenes/m113_redwood_7b.toml).
    pub scene: Option<PathBuf>,
}

/// Opens the window and returns when it closes.
pub fn run(a: &Args) -> Result<Outcome> {
    crate::app::run(a.scene.as_deref())?;
    Ok(Outcome::Done)
}
