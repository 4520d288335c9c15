//! The algebra kernel: exact numbers, canonical expressions, printing.
//!
//! Owns: `Number` (exact rationals and visibly inexact floats), `Expr`
//! (canonical by construction), MATLAB-syntax printing, and `lower`, the
//! one bridge from the syntax tree to `Expr`. It must not
//! know about the language's values, frames or the terminal.

pub mod expr;
pub mod lower;
pub mod number;
pub mod print;

pub use expr::{Constant, Expr, Func, Node};
pub use lower::{lower, LowerError};
pub use number::Number;
pub use print::to_matlab;
