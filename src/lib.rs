//! odelab: a symbolic + numeric teaching engine for differential equations
//! in mechanical vibrations, with a MATLAB-like language.
//!
//! The pipeline, left to right:
//!
//! ```text
//! text ──syntax──▶ AST (spans) ──lang::compile──▶ slots + resolved calls ──lang::interp──▶ values ──display──▶ text
//!                      │                                                        │
//!                      └─(later) cas::lower ──▶ Expr ──ode──▶ closed form       └─ diag renders errors with a caret
//! ```
//!
//! Layers (each uses only those before it):
//! - [`os`]: plain wording for the operating system's errors.
//! - [`budget`]: resource limits per mode and their thread-local counters,
//!   used by the algebra, the interpreter and the grader alike.
//! - [`syntax`]: text → spanned AST. Architecture invariant: pest's types
//!   never leave `syntax`; precedence lives in one Pratt table.
//! - [`diag`]: renders errors. Architecture invariant: the only place that
//!   turns an error into terminal text.
//! - [`numeric`]: algorithms over `f64` (eigenvalues; the Runge–Kutta
//!   integrators behind ode45/ode23). Architecture invariant: knows nothing
//!   of the language; integrators take `FnMut(t, &[f64], &mut [f64])`.
//! - [`analysis`]: modal analysis, FRFs, equations of motion, transfer
//!   functions, over the algebra and the numerics; knows nothing of the
//!   language.
//! - [`plot`]: figures as data, rendered to SVG/PNG (plotters, embedded
//!   font) and braille. Architecture invariant: knows nothing of the
//!   language.
//! - [`lang`]: values, compiler, interpreter, builtins. Architecture
//!   invariant: names are resolved to slots once, before running; nothing a
//!   user types may panic — errors are values with spans.
//! - [`session`]: parse + run + render, shared by every front end.
//! - `cli`, `repl` (in the binary): options, exit codes, no mathematics.
//!
//! Architecture invariant (tests/tidy.rs): every file starts with a `//!`
//! saying what it owns, there is no `mod.rs`, and no layer names a layer
//! after it.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analysis;
pub mod budget;
pub mod cas;
pub mod diag;
pub mod grade;
pub mod lang;
pub mod numeric;
pub mod ode;
pub mod os;
pub mod plot;
pub mod session;
pub mod syntax;
