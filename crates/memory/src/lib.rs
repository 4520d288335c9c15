//! Memory accounting for odelab's budget: a global allocator that forwards to
//! mimalloc and keeps, per thread, the net number of bytes that thread has
//! allocated (allocations minus frees).
//!
//! mimalloc (Leijen, Zorn & de Moura, "Mimalloc: Free List Sharding in
//! Action", 2019) rather than the system allocator because the algebra
//! builds and drops many small nodes: with glibc's malloc, allocation and
//! free were a third of the time of a `dsolve` (perf), and mimalloc's
//! thread-local free lists take about half of that off. Under
//! `cfg(fuzzing)` (cargo fuzz builds with AddressSanitizer) it forwards to
//! the system allocator instead, so that the sanitizer sees every
//! allocation.
//!
//! It is a crate of its own because it is the one place odelab needs
//! `unsafe` (implementing [`GlobalAlloc`] requires it); `odelab` itself
//! keeps `#![forbid(unsafe_code)]` and installs the allocator with a safe
//! `#[global_allocator]` static.
//!
//! odelab's budget reads the counter at its checkpoints (every thousand
//! or so interpreter steps, and whenever the algebra asks whether the
//! budget is spent) and compares what was allocated since the
//! budget began with the allowance. The allocator
//! itself never refuses: a failed allocation aborts a Rust process, so
//! the limit is enforced where an error can be returned instead. Single
//! values are bounded beforehand by the size limits (elements, terms,
//! nodes), so between two checkpoints memory grows by at most a few of
//! them.
//!
//! The counter is a `const`-initialised thread-local `Cell` without a
//! destructor: reading it never allocates and is valid at any point of a
//! thread's life, which is what an allocator may rely on. This is the
//! counting allocator of the example in [`std::alloc::System`]'s
//! documentation (there with one global atomic counter), kept per
//! thread so that the grader's parallel workers are charged separately.
//! Memory freed on another thread than the one that allocated it lowers
//! that other thread's count, which can only make a budget more lenient.
//!
//! Owns: the allocator and the counter. It must not decide what a limit
//! is; odelab's `budget` module does.

#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]

use std::alloc::{GlobalAlloc, Layout};
use std::cell::Cell;

/// The allocator the counting one forwards to.
#[cfg(not(fuzzing))]
const INNER: mimalloc::MiMalloc = mimalloc::MiMalloc;
#[cfg(fuzzing)]
const INNER: std::alloc::System = std::alloc::System;

thread_local! {
    /// Net bytes allocated by this thread since it started.
    static ALLOCATED: Cell<isize> = const { Cell::new(0) };
    /// Allocations (not reallocations) made by this thread.
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

/// Net bytes allocated by the current thread so far (may be negative
/// when it freed memory another thread allocated).
pub fn allocated() -> isize {
    ALLOCATED.with(Cell::get)
}

/// How many allocations the current thread has made: a test shows with
/// it that a code path allocates nothing.
pub fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

fn count_allocation() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get().wrapping_add(1)));
}

fn charge(bytes: isize) {
    // `try_with` rather than `with`: even during thread teardown this
    // must never panic inside the allocator.
    let _ = ALLOCATED.try_with(|c| c.set(c.get().wrapping_add(bytes)));
}

/// mimalloc (the system allocator when fuzzing), counting.
pub struct Counting;

// SAFETY: every method forwards to `INNER` with the caller's arguments
// unchanged and only adds bookkeeping that neither allocates nor panics.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded with the caller's guarantees.
        let p = unsafe { INNER.alloc(layout) };
        if !p.is_null() {
            count_allocation();
            charge(layout.size() as isize);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded with the caller's guarantees.
        let p = unsafe { INNER.alloc_zeroed(layout) };
        if !p.is_null() {
            count_allocation();
            charge(layout.size() as isize);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded with the caller's guarantees.
        unsafe { INNER.dealloc(ptr, layout) };
        charge(-(layout.size() as isize));
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: forwarded with the caller's guarantees.
        let p = unsafe { INNER.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            charge(new_size as isize - layout.size() as isize);
        }
        p
    }
}
