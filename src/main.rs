//! The `odelab` binary: parses options, runs the right front end, and maps
//! the outcome to an exit code in one place (0 ok, 1 a script failed,
//! 2 bad usage). No mathematics here.

mod cli;
mod repl;

use std::process::ExitCode;

fn main() -> ExitCode {
    let worker = std::thread::Builder::new()
        .name("odelab".into())
        .stack_size(odelab::session::STACK_BYTES)
        .spawn(cli::main);
    match worker.map(|h| h.join()) {
        Ok(Ok(code)) => ExitCode::from(code),
        _ => {
            eprintln!("odelab: internal error");
            ExitCode::from(2)
        }
    }
}
