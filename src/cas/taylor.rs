//! Taylor polynomials: `taylor(f, x, a, order)` = Σ_{k<order}
//! f⁽ᵏ⁾(a)/k! (x − a)ᵏ, with MATLAB's convention that the order is the
//! first power left out (the default, 6, keeps terms through (x − a)⁵).
//!
//! Owns: `taylor`. It must not handle poles (a derivative undefined at
//! `a` is an error from `check`).

use super::check::check;
use super::diff::differentiate;
use super::error::{CasError, CasResult};
use super::expr::Expr;
use super::number::Number;
use super::simplify::normal;
use super::subs::substitute;

/// Highest order accepted.
pub const MAX_ORDER: u32 = 64;

/// The Taylor polynomial of `f` in `x` about `a`, of the given order.
pub fn taylor(f: &Expr, x: &str, a: &Expr, order: u32) -> CasResult<Expr> {
    if order > MAX_ORDER {
        return Err(CasError::BadArgument(format!(
            "taylor order {order} is above the limit of {MAX_ORDER}"
        )));
    }
    let mut terms = Vec::new();
    let mut d = f.clone();
    let mut factorial = Number::int(1);
    let shift = Expr::sym(x).minus(a);
    for k in 0..order {
        if k > 0 {
            d = differentiate(&d, x);
            factorial = factorial.mul(&Number::int(i64::from(k)));
        }
        let at = normal(&substitute(&d, &[(x, a.clone())]));
        check(&at)?;
        if at.is_zero() {
            continue;
        }
        let coefficient = at.divide(&Expr::num(factorial.clone()));
        terms.push(coefficient.times(&Expr::pow(shift.clone(), Expr::int(i64::from(k)))));
    }
    Ok(Expr::add(terms))
}
