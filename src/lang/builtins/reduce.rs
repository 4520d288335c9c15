//! Reductions and orderings along a dimension: `sum`, `prod`, `max`,
//! `min`, `mean`, `cumsum`, `cumprod`, `diff`, `sort`, `find`, `any`,
//! `all`, `trapz`.
//!
//! Owns: MATLAB's rule for the default dimension (the first one that is not
//! 1) and the shapes of results.

use super::{Builtin};

pub const BUILTINS: &[Builtin] = &[];
