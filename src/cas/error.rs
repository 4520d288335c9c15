//! Errors of the algebra kernel.
//!
//! Owns: `CasError`, one variant per way an algebraic operation can refuse
//! its input, each documented with an input that triggers it. It must not
//! know about spans or the terminal: the interpreter attaches the span of
//! the expression being evaluated as the error passes through.

use super::expr::{Expr, Node};
use super::print::to_matlab;

/// The power in an error message: a base of thousands of digits is
/// described, not printed (printing it cost more than the refusal saved,
/// and nobody reads it).
fn brief(e: &Expr) -> String {
    let digits = |x: &Expr| {
        let r = x.as_number()?.as_rational()?;
        let bits = r.numer().bits().max(r.denom().bits());
        (bits > 200).then(|| (bits as f64 * std::f64::consts::LOG10_2).round() as u64)
    };
    match e.node() {
        Node::Pow(b, x) => match digits(b) {
            Some(n) => format!("(a number of about {n} digits)^{}", to_matlab(x)),
            None => to_matlab(e),
        },
        _ => to_matlab(e),
    }
}

/// Why an algebraic operation refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CasError {
    /// `1/sym(0)`, `subs(1/x, x, 0)`. The expression is the zero to a
    /// negative power that was found, `0^(-1)`: an internal form, so the
    /// message does not show it.
    #[error("division by zero")]
    DivisionByZero {
        /// The expression that divides by zero.
        expr: Expr,
    },
    /// `sym(2)^(10^10)`.
    #[error("exponent too large for exact arithmetic: {}", brief(.expr))]
    ExponentTooLarge {
        /// The power that was refused.
        expr: Expr,
    },
    /// `f = x; for k = 1:5000, f = sin(f); end`.
    #[error("expression nested deeper than {limit} levels")]
    TooDeep {
        /// The limit.
        limit: u32,
    },
    /// The budget in force ran out (time, or Ctrl-C) before the work was
    /// done; `budget::exhausted` says which.
    #[error("stopped before finishing: the time budget ran out")]
    OutOfTime,
    /// `diff(x^x, x, 200)`: a result too large to print or use.
    #[error("{what} would have more than {limit} nodes (the budget's limit)")]
    TooManyNodes {
        /// The operation's result.
        what: &'static str,
        /// The limit.
        limit: usize,
    },
    /// `expand((x + y + z)^200)`.
    #[error("{what} would have more than {limit} terms")]
    TooLarge {
        /// The operation.
        what: &'static str,
        /// The limit.
        limit: usize,
    },
    /// `coeffs(sin(x), x)`, `solve(x^2 + y == 0, [x y])` when not linear.
    #[error("{} is not {what} in {var}", to_matlab(.expr))]
    NotPolynomial {
        /// The expression.
        expr: Expr,
        /// "a polynomial", "linear".
        what: &'static str,
        /// The variable.
        var: String,
    },
    /// `diff(x, 2.5)`, `taylor(f, x, 'Order', -1)`.
    #[error("{0}")]
    BadArgument(String),
    /// A linear system with no solution or infinitely many.
    #[error("the linear system is {0}")]
    Singular(&'static str),
    /// `limit(sin(1/x), x, 0)`: no rule decides it.
    #[error("cannot find the limit of {} as {var} -> {}", to_matlab(.expr), to_matlab(.point))]
    LimitUnknown {
        /// The expression.
        expr: Expr,
        /// The variable.
        var: String,
        /// The point.
        point: Expr,
    },
}

/// Results of the algebra kernel.
pub type CasResult<T> = Result<T, CasError>;
