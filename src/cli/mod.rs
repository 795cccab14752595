//! The command-line tool (the `tracksteer` binary; feature `cli`): one file per command; exit codes 0 success, 2 bad input,
//! 3 no converged solution (the best state is still printed on stdout).
//!
//! Commands print through `outln!` and `out!`, which end the process quietly (exit 0)
//! when the reader closes stdout (`tracksteer limit scene.toml | head`), where `println!`
//! would panic.

/// `println!` that stops quietly when stdout is closed.
macro_rules! outln {
    () => { $crate::cli::emit(format_args!(""), true) };
    ($($t:tt)*) => { $crate::cli::emit(format_args!($($t)*), true) };
}

/// `print!` that stops quietly when stdout is closed.
macro_rules! out {
    ($($t:tt)*) => { $crate::cli::emit(format_args!($($t)*), false) };
}

pub mod api;
mod args;
mod figures;
mod fit_soil;
mod fourier_fit;
mod inputs;
mod limit;
mod output;
mod plot;
mod png_indexed;
mod presets;
mod progress;
mod ratio_sweep;
#[cfg(feature = "record")]
mod record;
#[cfg(feature = "gui")]
mod render;
#[cfg(feature = "gui")]
mod sandbox;
mod sensitivity;
mod simulate;
mod simulate_bands;
mod soil_from_mc;
mod steady;
mod tornado_plot;
mod uncertain;

use std::io::Write as _;
use std::process::ExitCode;

/// Writes `args` (and a newline) to stdout; a closed pipe ends the process with success,
/// any other write error with exit code 1 and a message.
pub fn emit(args: std::fmt::Arguments<'_>, newline: bool) {
    let mut o = std::io::stdout().lock();
    let r = o
        .write_fmt(args)
        .and_then(|()| if newline { o.write_all(b"\n") } else { Ok(()) });
    if let Err(e) = r {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

use clap::{Parser, Subcommand};

/// Steering of tracked vehicles on soft soil: the WES terrain-vehicle model (GL-82-4).
#[derive(Debug, Parser)]
#[command(
    name = "tracksteer",
    version,
    about,
    long_about = None,
    args_conflicts_with_subcommands = true
)]
struct Cli {
    /// A scene file (an existing path, or a name ending in .toml) to open the sandbox on,
    /// as `tracksteer sandbox <SCENE>` does; a command's name is always the command.
    #[arg(value_name = "SCENE")]
    scene: Option<std::path::PathBuf>,
    /// No command (and no scene) opens the sandbox on the built-in default scene.
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
enum Command {
    /// The interactive sandbox (a window): the live model, controls, 3D view and plots.
    #[cfg(feature = "gui")]
    Sandbox(sandbox::Args),
    /// One steady state: by track speeds, by radius and speed, or by steering ratio and speed.
    Steady(steady::Args),
    /// Speed limit on one or more radii (or steering ratios), with the governing criterion.
    Limit(limit::Args),
    /// Turning radius against steering ratio at one speed (the report's Figure 107).
    RatioSweep(ratio_sweep::Args),
    /// A transient run driven by the scene's track-speed histories.
    Simulate(simulate::Args),
    /// The report's figures drawn again (PNG and CSV each) with an index of all 112.
    Figures(figures::Args),
    /// Which uncertain parameters matter: Sobol indices and a tornado of one output.
    Sensitivity(sensitivity::Args),
    /// One frame of the 3D view to PNG, offscreen (no window or display needed).
    #[cfg(feature = "gui")]
    Render(render::Args),
    /// Soil constants A, M, N, C_d, Lambda, G from direct-shear tests (report paragraphs 5-8).
    FitSoil(fit_soil::Args),
    /// Fourier filtering of measured track speeds into Eq. 1 coefficients (paragraph 11).
    FourierFit(fourier_fit::Args),
    /// The library of vehicles and soils a scene can `use`: name, source, key figures.
    Presets(presets::Args),
    /// A soil file from Mohr-Coulomb data (c, phi, Janosi's K) for a scene to `use`.
    SoilFromMc(soil_from_mc::Args),
    /// A Rerun recording (.rrd) of the scene: a transient run, a steady state, or a
    /// speed-limit sweep (--sweep); view it with `rerun FILE.rrd` (rerun-sdk 0.36.3).
    #[cfg(feature = "record")]
    Record(record::Args),
}

/// How a command ended when it did not fail on its input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Everything converged.
    Done,
    /// Some solution did not converge; the best state was reported.
    NotConverged,
}

/// Exit code for bad input.
const EXIT_BAD_INPUT: u8 = 2;
/// Exit code when no converged solution was found.
const EXIT_NOT_CONVERGED: u8 = 3;

/// The `tracksteer` command line: parses `std::env::args`, runs the command, and returns
/// its exit code (0 success, 2 bad input, 3 no converged solution).
#[must_use]
pub fn main() -> ExitCode {
    // A first word that is neither a command, an option nor a scene is a usage error
    // naming the commands, whatever follows it (clap alone would report a conflict with
    // the SCENE argument).
    if let Some(first) = std::env::args().nth(1)
        && !first.starts_with('-')
        && !command_names().contains(&first)
        && !is_scene(std::path::Path::new(&first))
    {
        return not_a_command(&first);
    }
    let cli = Cli::parse();
    let Some(command) = cli.command else {
        return match cli.scene {
            Some(scene) => scene_command(scene),
            None => no_command(),
        };
    };
    let result = match command {
        #[cfg(feature = "gui")]
        Command::Sandbox(a) => sandbox::run(&a),
        Command::Steady(a) => steady::run(&a),
        Command::Limit(a) => limit::run(&a),
        Command::RatioSweep(a) => ratio_sweep::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Figures(a) => figures::run(&a),
        Command::Sensitivity(a) => sensitivity::run(&a),
        #[cfg(feature = "gui")]
        Command::Render(a) => render::run(&a),
        Command::FitSoil(a) => fit_soil::run(&a),
        Command::FourierFit(a) => fourier_fit::run(&a),
        Command::Presets(a) => presets::run(&a),
        Command::SoilFromMc(a) => soil_from_mc::run(&a),
        #[cfg(feature = "record")]
        Command::Record(a) => record::run(&a),
    };
    finish(result)
}

/// An error that is not the input's fault: the input is valid, but no solution was found
/// or the run stopped early (exit code 3, where any other error is bad input, 2).
#[derive(Debug)]
pub struct Unsolved(pub String);

impl std::fmt::Display for Unsolved {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Unsolved {}

/// An [`Unsolved`] error (exit 3) with `message`.
pub fn unsolved(message: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(Unsolved(message.into()))
}

fn finish(result: anyhow::Result<Outcome>) -> ExitCode {
    match result {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        Ok(Outcome::NotConverged) => ExitCode::from(EXIT_NOT_CONVERGED),
        Err(e) => {
            eprintln!("error: {}", args::shorten(&format!("{e:#}")));
            if e.chain().any(<dyn std::error::Error>::is::<Unsolved>) {
                ExitCode::from(EXIT_NOT_CONVERGED)
            } else {
                ExitCode::from(EXIT_BAD_INPUT)
            }
        }
    }
}

/// Whether `arg` (the first word, when it is not a command's name) names a scene: a path
/// that exists or a name ending in `.toml`.
fn is_scene(arg: &std::path::Path) -> bool {
    arg.exists()
        || arg
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
}

/// `tracksteer <scene.toml>`: the sandbox on that scene. A first word that is neither a
/// command nor a scene is a usage error (exit 2) naming the commands.
#[cfg_attr(
    not(feature = "gui"),
    expect(
        clippy::needless_pass_by_value,
        reason = "the sandbox (feature `gui`) takes it"
    )
)]
fn scene_command(scene: std::path::PathBuf) -> ExitCode {
    if !is_scene(&scene) {
        return not_a_command(&scene.to_string_lossy());
    }
    #[cfg(feature = "gui")]
    {
        finish(sandbox::run(&sandbox::Args { scene: Some(scene) }))
    }
    #[cfg(not(feature = "gui"))]
    {
        finish(Err(anyhow::anyhow!(
            "{} is a scene, but this build has no sandbox (feature \"gui\"); `tracksteer simulate {}` or `tracksteer steady {}` work without it",
            scene.display(),
            scene.display(),
            scene.display()
        )))
    }
}

/// The commands' names (and clap's `help`).
fn command_names() -> Vec<String> {
    use clap::CommandFactory;
    Cli::command()
        .get_subcommands()
        .map(|c| c.get_name().to_owned())
        .chain(std::iter::once("help".to_owned()))
        .collect()
}

/// The usage error for a first word that is neither a command nor a scene (exit 2): the
/// commands, and the nearest one.
fn not_a_command(word: &str) -> ExitCode {
    use clap::CommandFactory;
    let names = command_names();
    let tip = names
        .iter()
        .map(|n| (edit_distance(word, n), n))
        .filter(|(d, _)| *d <= 2)
        .min()
        .map_or_else(String::new, |(_, n)| format!("; did you mean '{n}'?"));
    let msg = format!(
        "'{}' is neither a command nor a scene file (a scene is an existing path or a name ending in .toml); commands: {}{tip}",
        args::shorten(word),
        names.join(", ")
    );
    let _ = Cli::command()
        .error(clap::error::ErrorKind::InvalidSubcommand, msg)
        .print();
    ExitCode::from(EXIT_BAD_INPUT)
}

/// Levenshtein distance of `a` and `b` (characters).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// No command: the sandbox on the default scene (or, without the GUI, the help).
fn no_command() -> ExitCode {
    #[cfg(feature = "gui")]
    {
        finish(sandbox::run(&sandbox::Args { scene: None }))
    }
    #[cfg(not(feature = "gui"))]
    {
        use clap::CommandFactory;
        let _ = Cli::command().print_help();
        ExitCode::from(EXIT_BAD_INPUT)
    }
}
