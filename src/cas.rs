//! The algebra kernel: exact numbers, canonical expressions, printing.
//!
//! Owns: `Number` (exact rationals and visibly inexact floats), `Expr`
//! (canonical by construction), printing (MATLAB text, LaTeX, and a 2-D
//! Unicode form, sharing one layout), and `lower`, the one bridge from the
//! syntax tree to `Expr`. It must not know about the language's values,
//! frames or the terminal.

pub mod expr;
pub mod latex;
pub mod lower;
pub mod number;
pub mod pretty;
pub mod print;

pub use expr::{Constant, Expr, Func, Node};
pub use latex::to_latex;
pub use lower::{lower, LowerError};
pub use number::Number;
pub use pretty::to_pretty;
pub use print::to_matlab;
