//! `tracksteer`: the command-line tool (see docs/guide/command-line.md); the commands live
//! in the library's `cli` module (feature `cli`), which the Python module shares.

fn main() -> std::process::ExitCode {
    tracksteer::cli::main()
}
