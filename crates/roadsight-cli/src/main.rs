//! The `roadsight` command-line tool. This crate is not a library: use the `roadsight` crate.
//!
//! Exit codes: 0 success, 1 failure (reading or writing a path that is valid as given: a full
//! disk, permissions, `/proc`), 2 bad input (a malformed or missing file, an invalid field or
//! argument, a limit, an impossible goal), 130 interrupted.

use std::io::Write;
use std::process::ExitCode;

mod args;
mod commands;
mod observe;

fn main() -> ExitCode {
    let args = args::Cli::parse_args();
    if let Some(n) = args.threads
        && let Err(e) = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
    {
        eprintln!("roadsight: cannot start {n} threads: {e}");
        return ExitCode::from(1);
    }
    match commands::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if is_broken_pipe(&e) {
                return ExitCode::SUCCESS;
            }
            let _ = writeln!(std::io::stderr(), "roadsight: error: {}", chain(&e));
            ExitCode::from(exit_code(&e))
        }
    }
}

/// 2 for bad input (the library's classification of its error, or the binary's own
/// [`commands::BadInput`]), 1 for anything else (a failure to write, a broken terminal).
fn exit_code(e: &anyhow::Error) -> u8 {
    if e.downcast_ref::<commands::BadInput>().is_some() {
        return 2;
    }
    e.chain()
        .find_map(|c| c.downcast_ref::<roadsight::Error>())
        .map_or(1, roadsight::Error::exit_code)
}

/// The error and its causes, joined by `: `, leaving out a cause the message before it already
/// ends with, and the I/O error under a library error (which words it already).
fn chain(e: &anyhow::Error) -> String {
    let mut msg = e.to_string();
    let causes: Vec<&(dyn std::error::Error + 'static)> = e.chain().collect();
    for pair in causes.windows(2) {
        let (parent, cause) = (pair[0], pair[1]);
        // The library words its I/O errors itself (`FILE: no such file`).
        let library = parent.downcast_ref::<roadsight::Error>().is_some()
            || parent.downcast_ref::<Box<roadsight::Error>>().is_some();
        if library && cause.downcast_ref::<std::io::Error>().is_some() {
            continue;
        }
        let text = cause.to_string();
        if !msg.ends_with(&text) {
            msg = format!("{msg}: {text}");
        }
    }
    msg
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
