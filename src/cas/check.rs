//! Finding what the canonical constructors left unevaluated because it is
//! undefined or too big: `0^-1` (division by zero) and exact powers such as
//! `2^(10^10)`, and expressions nested deeper than the traversals'
//! budget. The constructors never fail; operations that return to a user
//! pass their result through `check` so the refusal becomes an error.
//!
//! Owns: the scan. It must not rewrite anything.

use super::error::{CasError, CasResult};
use super::expr::{Expr, Node};

/// Deepest nesting an expression may have under the budget in force
/// (every traversal recurses, and the stack is finite; the generous
/// budget's 2000 is the hard cap the worker stacks are sized for).
pub fn max_depth() -> u32 {
    crate::budget::limits().depth
}

/// `Ok` when `e` is not nested too deeply and holds no division by exact
/// zero and no exact power too large to evaluate.
pub fn check(e: &Expr) -> CasResult<()> {
    let limit = max_depth();
    if e.depth() > limit {
        return Err(CasError::TooDeep { limit });
    }
    scan(e)
}

fn scan(e: &Expr) -> CasResult<()> {
    if e.is_zero_to_negative_power() {
        return Err(CasError::DivisionByZero { expr: e.clone() });
    }
    if let Node::Pow(b, x) = e.node() {
        if let (Some(bn), Some(xn)) = (b.as_number(), x.as_number()) {
            // (A power with an exact integer exponent that the
            // constructors left unevaluated was too large to evaluate.)
            if bn.is_exact() && xn.is_exact() && xn.as_rational().is_some_and(|r| r.is_integer()) {
                return Err(CasError::ExponentTooLarge { expr: e.clone() });
            }
        }
    }
    e.operands().try_for_each(scan)
}
