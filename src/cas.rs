//! The algebra kernel: exact numbers, canonical expressions, printing.
//!
//! Owns: `Number` (exact rationals and visibly inexact floats), `Expr`
//! (canonical by construction) and MATLAB-syntax printing. It must not
//! know about the language's values, frames or the terminal.

pub mod expr;
pub mod number;
pub mod print;

pub use expr::{Constant, Expr, Func, Node};
pub use number::Number;
pub use print::to_matlab;
