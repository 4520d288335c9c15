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

#[test]
fn interpreter_inputs() {
    replay("interp", checks::interp);
}

/// Generated scripts from a fixed sequence of pseudo-random bytes: the
/// interpreter target's check on inputs CI sees every run (the fuzzer
/// explores far more; this keeps its check honest between runs).
/// `ODELAB_FUZZ_SCRIPTS=N` runs N scripts instead of 300, for a longer
/// run without the fuzzer's toolchain.
#[test]
fn generated_scripts_from_a_fixed_seed() {
    let count = std::env::var("ODELAB_FUZZ_SCRIPTS")
        .ok()
        .and_then(|n| n.parse::<usize>().ok())
        .unwrap_or(300);
    let worker = std::thread::Builder::new()
        .stack_size(STACK)
        .spawn(move || {
            let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
            for _ in 0..count {
                let data: Vec<u8> = (0..64)
                    .map(|_| {
                        // xorshift64*
                        state ^= state >> 12;
                        state ^= state << 25;
                        state ^= state >> 27;
                        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 56) as u8
                    })
                    .collect();
                checks::interp(&data);
            }
        })
        .expect("a thread");
    assert!(worker.join().is_ok(), "a generated script fails its check");
}

#[test]
fn integrator_inputs() {
    replay("ode", checks::ode);
}

#[test]
fn algebra_inputs() {
    replay("cas", checks::cas);
}
