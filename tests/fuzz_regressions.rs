//! Replays the committed fuzz inputs as ordinary tests, so CI checks them
//! on the stable toolchain: every file under `fuzz/regressions/<target>/`
//! (hostile inputs written by hand, and every crash or hang the fuzzers
//! found, named after what it broke) goes through the same check as the
//! libFuzzer target of that name (`fuzz/checks.rs`).
//!
//! The fuzzers themselves run with `cargo fuzz` (libFuzzer), built on the
//! stable toolchain with `RUSTC_BOOTSTRAP=1`; see `fuzz/README.md`.

use std::path::PathBuf;

#[path = "../fuzz/checks.rs"]
mod checks;

/// Stack for the checks: deep (but legal) nesting needs more than a test
/// thread's default, as it does in `odelab::session`.
const STACK: usize = odelab::session::STACK_BYTES;

fn replay(target: &str, check: fn(&[u8])) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/regressions")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no inputs in {}", dir.display());
    for file in files {
        let data = std::fs::read(&file).expect("readable");
        let name = file.display().to_string();
        let worker = std::thread::Builder::new()
            .stack_size(STACK)
            .spawn(move || check(&data))
            .expect("a thread");
        assert!(worker.join().is_ok(), "{name} fails its check");
    }
}

#[test]
fn parser_inputs() {
    replay("parse", checks::parse);
}

#[test]
fn grader_inputs() {
    replay("grade", checks::grade);
}

#[test]
fn dsolve_inputs() {
    replay("dsolve", checks::dsolve);
}
