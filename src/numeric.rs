//! Numerics over `f64`: pure Rust, knowing nothing of the language.
//!
//! Owns: numerical algorithms the language calls (eigenvalues so far;
//! the integrators come with the ODE-solver issue).

pub mod eigen;
