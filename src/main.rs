//! `tracksteer`: the command-line tool (see README, "Command-line tool").

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
