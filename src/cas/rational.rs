//! Rational functions: an expression as one fraction `N/D` (`together`),
//! and common polynomial factors of `N` and `D` cancelled (`cancel`:
//! `(x^2 - 1)/(x - 1)` → `x + 1`).
//!
//! Owns: numerator/denominator splitting and cancellation by polynomial
//! gcd in each symbol in turn (over the rationals). It must not expand
//! functions' arguments or apply identities.

use super::expand::expand;
use super::expr::{Expr, Node};
use super::number::Number;
use super::poly::{coefficients, RatPoly};

/// `(N, D)` with `e = N/D` and `D` free of negative powers.
pub fn numer_denom(e: &Expr) -> (Expr, Expr) {
    match e.node() {
        Node::Num(n) => match n.as_rational() {
            Some(r) => (
                Expr::num(Number::Rational(r.numer().clone().into())),
                Expr::num(Number::Rational(r.denom().clone().into())),
            ),
            None => (e.clone(), Expr::int(1)),
        },
        Node::Pow(b, p) => match p.as_number() {
            Some(n) if n.is_negative() => (Expr::int(1), Expr::pow(b.clone(), Expr::num(n.neg()))),
            _ => (e.clone(), Expr::int(1)),
        },
        Node::Mul(factors) => {
            let (mut n, mut d) = (Vec::new(), Vec::new());
            for f in factors {
                let (a, b) = numer_denom(f);
                n.push(a);
                d.push(b);
            }
            (Expr::mul(n), Expr::mul(d))
        }
        Node::Add(terms) => {
            let parts: Vec<(Expr, Expr)> = terms.iter().map(numer_denom).collect();
            if parts.iter().all(|(_, d)| d.is_int(1)) {
                return (e.clone(), Expr::int(1));
            }
            let denom = common_multiple(parts.iter().map(|(_, d)| d));
            let numer = Expr::add(
                parts
                    .iter()
                    .map(|(n, d)| n.times(&denom.divide(d)))
                    .collect(),
            );
            (numer, denom)
        }
        _ => (e.clone(), Expr::int(1)),
    }
}

/// A common multiple of denominators: each base with its largest
/// exponent, the least common multiple of the numbers.
fn common_multiple<'a>(ds: impl Iterator<Item = &'a Expr>) -> Expr {
    let mut bases: Vec<(Expr, Expr)> = Vec::new();
    let mut number = num_bigint::BigInt::from(1);
    for d in ds {
        let factors = match d.node() {
            Node::Mul(f) => f.clone(),
            _ => vec![d.clone()],
        };
        for f in factors {
            if let Some(r) = f.as_number().and_then(Number::as_rational) {
                number = num_integer::Integer::lcm(&number, r.numer());
                continue;
            }
            let (b, p) = f.split_power();
            match bases.iter_mut().find(|(x, _)| *x == b) {
                Some(slot) => {
                    let bigger = match (slot.1.as_number(), p.as_number()) {
                        (Some(a), Some(c)) => c.to_f64() > a.to_f64(),
                        _ => false,
                    };
                    if bigger {
                        slot.1 = p;
                    }
                }
                None => bases.push((b, p)),
            }
        }
    }
    let mut out: Vec<Expr> = bases.into_iter().map(|(b, p)| Expr::pow(b, p)).collect();
    out.push(Expr::num(Number::Rational(number.into())));
    Expr::mul(out)
}

/// `e` as one fraction with common polynomial factors cancelled; `None`
/// when `e` has no denominator or an expansion is too large.
pub fn cancel(e: &Expr) -> Option<Expr> {
    let (n, d) = numer_denom(e);
    if d.is_int(1) {
        return None;
    }
    let mut n = expand(&n).ok()?;
    let mut d = expand(&d).ok()?;
    for s in n.symbols().into_iter().chain(d.symbols()) {
        let (Ok(cn), Ok(cd)) = (coefficients(&n, &s), coefficients(&d, &s)) else {
            continue;
        };
        let (Some(pn), Some(pd)) = (RatPoly::from_exprs(&cn), RatPoly::from_exprs(&cd)) else {
            continue;
        };
        let g = pn.gcd(&pd);
        if g.degree().unwrap_or(0) == 0 {
            continue;
        }
        let (Some((qn, _)), Some((qd, _))) = (pn.div_rem(&g), pd.div_rem(&g)) else {
            continue;
        };
        let x = Expr::sym(&s);
        n = qn.to_expr(&x);
        d = qd.to_expr(&x);
    }
    // Several symbols: try the factors of each side as exact divisors of
    // the other ((x^2 - y^2)/(x - y) = x + y).
    let (n, d) = cancel_factors(n, d);
    let (d, n) = cancel_factors(d, n);
    Some(n.divide(&d))
}

/// The factors of `e` (a product's factors, or `e` itself) as (base, power).
fn factor_powers(e: &Expr) -> Vec<(Expr, i64)> {
    let factors = match e.node() {
        Node::Mul(f) => f.clone(),
        _ => vec![e.clone()],
    };
    factors
        .iter()
        .filter_map(|f| {
            let (b, p) = f.split_power();
            let k = p.as_number().and_then(Number::as_i64)?;
            (k > 0 && matches!(b.node(), Node::Add(_))).then_some((b, k))
        })
        .collect()
}

/// Divide `top` by those factors of `bottom` that divide it exactly.
fn cancel_factors(top: Expr, bottom: Expr) -> (Expr, Expr) {
    let mut top = top;
    let mut bottom = bottom;
    // Only modest multivariate factors: single-symbol ones were cancelled
    // by the gcd above, and trial division of big ones costs more than it
    // finds.
    if top.size() > 120 {
        return (top, bottom);
    }
    for (base, power) in factor_powers(&bottom) {
        if base.symbols().len() < 2 || base.size() > 30 {
            continue;
        }
        for _ in 0..power.min(8) {
            let Some(q) = base
                .symbols()
                .iter()
                .find_map(|s| divide_exact(&top, &base, s))
            else {
                break;
            };
            top = q;
            bottom = bottom.divide(&base);
        }
    }
    (top, bottom)
}

/// `n / f` when `f` divides `n` exactly as polynomials in `s` (with
/// coefficients in the other symbols), by long division.
pub fn divide_exact(n: &Expr, f: &Expr, s: &str) -> Option<Expr> {
    let cn = coefficients(&expand(n).ok()?, s).ok()?;
    let cf = coefficients(&expand(f).ok()?, s).ok()?;
    if cf.len() < 2 || cn.len() < cf.len() || cn.len() > 64 {
        return None;
    }
    let lead = cf.last()?.clone();
    let mut r = cn;
    let mut q = vec![Expr::int(0); r.len() - cf.len() + 1];
    for k in (0..q.len()).rev() {
        let c = super::simplify::normal(&r[k + cf.len() - 1].divide(&lead));
        for (j, fc) in cf.iter().enumerate() {
            // Each step normalises coefficients that may be large
            // expressions in the other symbols: the clock is looked at
            // between them (a typed answer spent 15 s here under ASAN).
            if crate::budget::expired() {
                return None;
            }
            r[k + j] = super::simplify::normal(&r[k + j].minus(&c.times(fc)));
        }
        q[k] = c;
    }
    if !r.iter().all(Expr::is_zero) {
        return None;
    }
    Some(super::poly::from_coefficients(&q, &Expr::sym(s)))
}
