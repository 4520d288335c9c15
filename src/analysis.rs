//! Vibration analysis and control over the algebra kernel and the
//! numerics: modal analysis, frequency response functions, equations of
//! motion and linearisation, transfer functions.
//!
//! Owns: the mathematics of issue 7 as plain Rust over `Expr`, `f64`,
//! `Complex64` and `nalgebra` matrices. It must not know about the
//! language's values, spans or the terminal; the builtins in `lang` adapt
//! values to these functions and these functions' errors to messages.

pub mod crosscheck;
pub mod eom;
pub mod frf;
pub mod lti;
pub mod modal;
