//! Whether a GPU adapter exists, for the tests that truly need one (the offscreen renderer,
//! the snapshot and screenshot of the sandbox, `tracksteer render`, the view inside egui).
//!
//! Without an adapter such a test reports itself skipped, with the line that installs
//! Mesa's software Vulkan driver, and passes; with `TRACKSTEER_REQUIRE_GPU=1` (set by
//! `.ci/run`) it fails instead, so CI cannot pass without drawing anything.

use std::io::Write;
use std::sync::OnceLock;

/// The install line printed with a skip.
pub const INSTALL: &str = "apt-get install mesa-vulkan-drivers libvulkan1";

/// `Ok(adapter)` or `Err(why not)`, looked up once per test binary.
fn adapter() -> &'static Result<String, String> {
    static ADAPTER: OnceLock<Result<String, String>> = OnceLock::new();
    ADAPTER.get_or_init(|| {
        tracksteer::render::gpu::Gpu::headless(wgpu::Backends::all())
            .map(|g| g.describe())
            .map_err(|e| e.to_string())
    })
}

/// True when a GPU adapter exists. Otherwise prints that `test` is skipped (and why, and
/// what to install) and returns false, or panics when `TRACKSTEER_REQUIRE_GPU=1`.
#[must_use]
pub fn available(test: &str) -> bool {
    match adapter() {
        Ok(_) => true,
        Err(why) => {
            assert!(
                std::env::var("TRACKSTEER_REQUIRE_GPU").as_deref() != Ok("1"),
                "{test}: TRACKSTEER_REQUIRE_GPU=1 but {why}"
            );
            // Straight to stderr, past the test harness's capture, so the skip shows.
            let _ = writeln!(
                std::io::stderr(),
                "{test}: SKIPPED, no GPU adapter ({INSTALL} installs a software one; \
                 TRACKSTEER_REQUIRE_GPU=1 makes this a failure): {why}"
            );
            false
        }
    }
}
