//! Progress bars on a terminal; nothing when stderr is piped.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};

use indicatif::{ProgressBar, ProgressStyle};

/// No bars at all (a front end other than the command line: [`super::api::quiet`]).
static QUIET: AtomicBool = AtomicBool::new(false);

/// Turns the bars off (`true`) or back on.
pub fn quiet(on: bool) {
    QUIET.store(on, Ordering::Relaxed);
}

/// A bar of `len` steps on stderr if it is a terminal (and bars are not off), hidden
/// otherwise.
pub fn bar(len: u64, what: &str) -> ProgressBar {
    if QUIET.load(Ordering::Relaxed) || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({eta})") {
        pb.set_style(style.progress_chars("=> "));
    }
    pb.set_message(what.to_owned());
    pb
}
