//! Limits at a point: `limit(e, x, a)` by substitution when the value is
//! defined, and otherwise by l'Hôpital's rule on the numerator and
//! denominator (bounded to a few rounds) — enough for rational functions and
//! for the resonant limit ω → ωn of the forced oscillator's answer; limits
//! at ±∞ of rational functions by comparing degrees.
//!
//! Under assumptions (`syms k m positive`) the point and the zero tests
//! are simplified with them, so `w -> sqrt(k/m)` meets the solver's
//! `sqrt(k)/sqrt(m)`.
//!
//! Owns: `limit`. It must not guess: an indeterminate form it cannot
//! resolve is an error.

use super::assume::Assumptions;
use super::check::check;
use super::diff::differentiate;
use super::error::{CasError, CasResult};
use super::expr::Expr;
use super::poly::coefficients;
use super::rational::numer_denom;
use super::simplify::{normal, simplify};
use super::subs::substitute;

/// Rounds of l'Hôpital's rule before giving up.
const MAX_ROUNDS: usize = 8;

/// Where the limit is taken.
#[derive(Debug, Clone, PartialEq)]
pub enum Point {
    /// A finite point.
    At(Expr),
    /// `+Inf`.
    PlusInfinity,
    /// `-Inf`.
    MinusInfinity,
}

/// The limit of `e` as `x` → `point`.
pub fn limit(e: &Expr, x: &str, point: &Point) -> CasResult<Expr> {
    limit_under(e, x, point, &Assumptions::new())
}

/// Zero in the cheap form, or once simplified under the assumptions.
fn vanishes(v: &Expr, assumptions: &Assumptions) -> bool {
    v.is_zero() || simplify(v, assumptions).is_zero()
}

/// The limit of `e` as `x` → `point`, under what is assumed of the symbols.
pub fn limit_under(e: &Expr, x: &str, point: &Point, assumptions: &Assumptions) -> CasResult<Expr> {
    let unknown = |p: Expr| CasError::LimitUnknown {
        expr: e.clone(),
        var: x.to_string(),
        point: p,
    };
    let a = match point {
        Point::At(a) => simplify(a, assumptions),
        Point::PlusInfinity | Point::MinusInfinity => {
            return limit_at_infinity(e, x).ok_or_else(|| unknown(Expr::sym("Inf")));
        }
    };
    let (mut n, mut d) = numer_denom(&normal(e));
    for _ in 0..=MAX_ROUNDS {
        let nv = normal(&substitute(&n, &[(x, a.clone())]));
        let dv = normal(&substitute(&d, &[(x, a.clone())]));
        if !vanishes(&dv, assumptions) {
            let v = normal(&nv.divide(&dv));
            check(&v)?;
            return Ok(v);
        }
        if !vanishes(&nv, assumptions) {
            // c/0: infinite or no limit; odelab has no infinity in Expr.
            return Err(unknown(a));
        }
        n = normal(&differentiate(&n, x));
        d = normal(&differentiate(&d, x));
    }
    Err(unknown(a))
}

/// The limit at ±∞ of a rational function (a finite value only, the same
/// at both ends).
fn limit_at_infinity(e: &Expr, x: &str) -> Option<Expr> {
    let (n, d) = numer_denom(&normal(e));
    let cn = coefficients(&n, x).ok()?;
    let cd = coefficients(&d, x).ok()?;
    match cn.len().cmp(&cd.len()) {
        std::cmp::Ordering::Less => Some(Expr::int(0)),
        std::cmp::Ordering::Equal => Some(normal(&cn.last()?.divide(cd.last()?))),
        std::cmp::Ordering::Greater => None,
    }
}
