//! The algebra kernel: exact numbers, canonical expressions, printing.
//!
//! Owns: `Number` (exact rationals and visibly inexact floats), `Expr`
//! (canonical by construction), the operations on it (diff, subs, expand,
//! factor, collect, simplify with its rules, solve, limit, taylor, under
//! assumptions), printing (MATLAB text, LaTeX, and a 2-D Unicode form,
//! sharing one layout), and `lower`, the one bridge from
//! the syntax tree to `Expr`. It must not
//! know about the language's values, frames or the terminal.

pub mod assume;
pub mod check;
pub mod diff;
pub mod error;
pub mod expand;
pub mod expr;
pub mod factor;
pub mod latex;
pub mod limit;
pub mod lower;
pub mod mpoly;
pub mod number;
pub mod poly;
pub mod pretty;
pub mod print;
pub mod rational;
mod rules;
pub mod simplify;
pub mod solve;
pub mod subs;
pub mod taylor;
pub mod trig;

pub use assume::{Assumptions, Facts, Sign};
pub use check::check;
pub use diff::{differentiate, differentiate_n, differentiate_n_bounded};
pub use error::{CasError, CasResult};
pub use expand::expand;
pub use expr::{Constant, Expr, Func, Node};
pub use factor::{collect, factor, factor_list};
pub use latex::to_latex;
pub use limit::{limit, limit_under, Point};
pub use lower::{lower, lower_with, Hook, LowerError};
pub use number::Number;
pub use pretty::to_pretty;
pub use print::to_matlab;
pub use rational::{cancel, numer_denom};
pub use simplify::{normal, simplify, simplify_traced, Step, Trace};
pub use solve::{solve_linear, solve_linear_free, solve_polynomial, LinearSolution, Root};
pub use subs::{substitute, substitute_function};
pub use taylor::taylor;
pub use trig::linearize_trig;
