//! Finding what the canonical constructors left unevaluated because it is
//! undefined or too big: `0^-1` (division by zero) and exact powers such as
//! `2^(10^10)`. The constructors never fail; operations that return to a
//! user pass their result through `check` so the refusal becomes an error.
//!
//! Owns: the scan. It must not rewrite anything.

use super::error::{CasError, CasResult};
use super::expr::{Expr, Node};

/// `Ok` when `e` holds no division by exact zero and no exact power too
/// large to evaluate.
pub fn check(e: &Expr) -> CasResult<()> {
    if let Node::Pow(b, x) = e.node() {
        if let (Some(bn), Some(xn)) = (b.as_number(), x.as_number()) {
            if bn.is_exact() && xn.is_exact() {
                if bn.is_zero() && xn.is_negative() {
                    return Err(CasError::DivisionByZero { expr: e.clone() });
                }
                if xn.as_rational().is_some_and(|r| r.is_integer()) {
                    return Err(CasError::ExponentTooLarge { expr: e.clone() });
                }
            }
        }
    }
    e.children().iter().try_for_each(check)
}
