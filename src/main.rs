//! The `wheelroad` command line: thin, it calls the library's layers. The
//! subcommands are in `src/cli/` (see its module doc).

use std::process::ExitCode;

use clap::Parser as _;

mod cli;

/// Restores the default SIGPIPE action (the Rust runtime ignores it, so
/// `wheelroad … | head` would panic on the first write after `head` exits):
/// like every Unix filter, the command then ends quietly when its reader does.
#[cfg(unix)]
fn default_sigpipe() {
    extern "C" {
        fn signal(signum: i32, handler: usize) -> usize;
    }
    const SIGPIPE: i32 = 13; // Linux, macOS and the BSDs
    const SIG_DFL: usize = 0;
    // SAFETY: signal(2) with the default action is async-signal-safe and
    // called once, before any other thread exists.
    unsafe {
        signal(SIGPIPE, SIG_DFL);
    }
}

fn main() -> ExitCode {
    #[cfg(unix)]
    default_sigpipe();
    let args = cli::Args::parse();
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
