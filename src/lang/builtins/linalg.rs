//! Linear algebra and polynomials: `norm`, `det`, `inv`, `trace`, `diag`,
//! `transpose`, `kron`, `dot`, `cross`, `polyval`, `roots`, `poly`,
//! `conv`, `interp1`.
//!
//! Owns: these functions over nalgebra; `roots` uses the eigenvalues of the
//! companion matrix, as MATLAB does.

use super::{Builtin};

pub const BUILTINS: &[Builtin] = &[];
