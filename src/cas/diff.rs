//! Derivatives: `differentiate(e, x)`, by the sum, product, power and
//! chain rules with one table entry per known function.
//!
//! Owns: the derivative rules. Results go through the canonical
//! constructors, so `diff(x^2, x)` is `2*x` with nothing left to tidy. It
//! must not simplify beyond that (no trigonometric identities).
//!
//! Conventions (those of MATLAB's Symbolic Math Toolbox): `diff(abs(x))`
//! is `sign(x)`, `diff(sign(x))` is `2*dirac(x)`, `diff(heaviside(x))` is
//! `dirac(x)`, `diff(dirac(x))` is `dirac(1, x)`, and `diff(tan(x))` is
//! `tan(x)^2 + 1`. An unknown function `x(t)` differentiates to
//! `diff(x(t), t)`, and `x(g(t))` by the chain rule.

use super::error::{CasError, CasResult};
use super::expr::{Constant, Expr, Func, Node};

/// The derivative of `e` with respect to the symbol `x`.
///
/// Once the budget is spent it gives up: a NaN stands for the derivatives
/// it has not taken (the spent budget is sticky, so whoever asked returns
/// the budget's error, not this value). Derivatives can grow without
/// bound — a product of n factors has an n-term derivative of n-factor
/// products — and nothing else in the rules reads the clock.
pub fn differentiate(e: &Expr, x: &str) -> Expr {
    if e.free_of(x) {
        return Expr::int(0);
    }
    if crate::budget::expired_now_and_then() || (is_wide(e) && crate::budget::expired()) {
        return gave_up();
    }
    match e.node() {
        Node::Num(_) | Node::Const(_) => Expr::int(0),
        Node::Sym(s) => Expr::int(i64::from(&**s == x)),
        Node::Add(terms) => {
            // Refused by the size the product rule will give, before any
            // of it is built, or else by what the terms' derivatives are.
            let bound = terms.iter().map(|t| product_rule_width(t, None)).sum();
            if too_wide(bound)
                && too_wide(terms.iter().map(|t| product_rule_width(t, Some(x))).sum())
            {
                return too_large();
            }
            let terms: Vec<Expr> = terms.iter().map(|t| differentiate(t, x)).collect();
            if too_wide(terms.iter().map(width_as_terms).sum()) {
                return too_large();
            }
            Expr::add(terms)
        }
        Node::Mul(factors) => {
            // (f g h)' = f' g h + f g' h + f g h'
            if too_wide(product_rule_width(e, None)) && too_wide(product_rule_width(e, Some(x))) {
                return too_large();
            }
            let mut terms = Vec::with_capacity(factors.len());
            for (k, f) in factors.iter().enumerate() {
                let d = differentiate(f, x);
                if d.is_zero() {
                    continue;
                }
                let mut product: Vec<Expr> = factors.to_vec();
                product[k] = d;
                terms.push(Expr::mul(product));
            }
            Expr::add(terms)
        }
        Node::Pow(b, p) => {
            let db = differentiate(b, x);
            if p.free_of(x) {
                // (b^p)' = p b^(p-1) b'
                return Expr::mul(vec![
                    p.clone(),
                    Expr::pow(b.clone(), p.minus(&Expr::int(1))),
                    db,
                ]);
            }
            // (b^p)' = b^p (p' log b + p b'/b)
            let dp = differentiate(p, x);
            let log_b = match b.node() {
                Node::Const(Constant::E) => Expr::int(1),
                _ => Expr::call(Func::Log, vec![b.clone()]),
            };
            e.times(&dp.times(&log_b).plus(&p.times(&db).divide(b)))
        }
        Node::Call(f, args) => match args.as_slice() {
            [u] => derivative_of(*f, u).times(&differentiate(u, x)),
            // dirac(n, u)' = dirac(n + 1, u) u'
            [n, u] if *f == Func::Dirac => {
                Expr::call(Func::Dirac, vec![n.plus(&Expr::int(1)), u.clone()])
                    .times(&differentiate(u, x))
            }
            _ => Expr::int(0),
        },
        Node::Fun(name, order, arg) => {
            Expr::fun(name, order + 1, arg.clone()).times(&differentiate(arg, x))
        }
    }
}

/// What stands for a derivative not taken once the budget is spent.
fn gave_up() -> Expr {
    Expr::num(super::number::Number::float(f64::NAN))
}

/// The operands a sum of these terms has at its top two levels: one per
/// factor of each product term, one per other term. The product rule's
/// results are measured by this before they are built, since sorting a
/// sum of n products of n factors into canonical order costs n² log n
/// comparisons of factors — longer than any budget — before any clock is
/// read again.
fn width_as_terms(e: &Expr) -> usize {
    fn width(e: &Expr) -> usize {
        match e.node() {
            Node::Mul(factors) => factors.len(),
            _ => 1,
        }
    }
    match e.node() {
        Node::Add(terms) => terms.iter().map(width).sum(),
        _ => width(e),
    }
}

/// Whether `e` is a sum or product of so many operands that the rules'
/// work on it is worth a look at the clock of its own: once the budget is
/// spent, only every 64th call of [`differentiate`] is told so, and each
/// of the other 63 would still apply the product rule to its node.
fn is_wide(e: &Expr) -> bool {
    const WIDE: usize = 16;
    matches!(e.node(), Node::Add(ops) | Node::Mul(ops) if ops.len() >= WIDE)
}

/// The operands (by [`width_as_terms`]) of the product rule's result on
/// `e`: n products of n factors for a product whose n factors all depend
/// on `x`, one for anything else. Without `x`, the bound that counts every
/// factor as depending on it (cheaper: no factor is searched).
fn product_rule_width(e: &Expr, x: Option<&str>) -> usize {
    let Node::Mul(factors) = e.node() else {
        return 1;
    };
    let varying = match x {
        Some(x) => factors.iter().filter(|f| !f.free_of(x)).count(),
        None => factors.len(),
    };
    varying.saturating_mul(factors.len())
}

/// Whether a result `width` operands wide is past the budget's node limit.
fn too_wide(width: usize) -> bool {
    width > crate::budget::limits().nodes
}

/// Give up on a result too large to build: the budget is marked spent (a
/// sticky [`crate::budget::Exhausted::Nodes`]), so whoever asked returns
/// the budget's error.
fn too_large() -> Expr {
    crate::budget::exceed_nodes();
    gave_up()
}

/// The `n`-th derivative.
pub fn differentiate_n(e: &Expr, x: &str, n: u32) -> Expr {
    let mut d = e.clone();
    for _ in 0..n {
        if d.is_zero() {
            break;
        }
        d = differentiate(&d, x);
    }
    d
}

/// The `n`-th derivative of a user's expression, refused once it grows
/// past the budget's node limit (`diff(x^x, x, 200)` doubles in size at
/// every order, a product of 773 factors is refused before its second
/// derivative is built) or the budget runs out.
///
/// A result refused for its size is this call's error only: it runs under
/// a budget of its own, so the enclosing one is not marked spent and a
/// script that catches the error goes on.
pub fn differentiate_n_bounded(e: &Expr, x: &str, n: u32) -> CasResult<Expr> {
    let limit = crate::budget::limits().nodes;
    let too_many = CasError::TooManyNodes {
        what: "the derivative",
        limit,
    };
    let (d, hit) = crate::budget::within(crate::budget::limits(), || {
        let mut d = e.clone();
        for _ in 0..n {
            if d.is_zero() {
                break;
            }
            d = differentiate(&d, x);
            if !d.size_within(limit) {
                return None;
            }
            if crate::budget::expired() {
                break;
            }
        }
        Some(d)
    });
    match (d, hit) {
        (None, _) | (_, Some(crate::budget::Exhausted::Nodes { .. })) => Err(too_many),
        (Some(_), Some(_)) => {
            // Time, memory or Ctrl-C: the enclosing budget's own limits,
            // which it records again here, so the error names them.
            crate::budget::expired();
            Err(CasError::OutOfTime)
        }
        (Some(d), None) => Ok(d),
    }
}

/// `f'(u)`, one entry per function.
fn derivative_of(f: Func, u: &Expr) -> Expr {
    let call = |g: Func| Expr::call(g, vec![u.clone()]);
    let one = Expr::int(1);
    let half = Expr::frac(1, 2);
    let u2 = Expr::pow(u.clone(), Expr::int(2));
    match f {
        Func::Exp => call(Func::Exp),
        Func::Sin => call(Func::Cos),
        Func::Cos => call(Func::Sin).negate(),
        Func::Tan => Expr::pow(call(Func::Tan), Expr::int(2)).plus(&one),
        Func::Log => Expr::pow(u.clone(), Expr::int(-1)),
        Func::Abs => call(Func::Sign),
        Func::Sign => Expr::int(2).times(&call(Func::Dirac)),
        Func::Asin => Expr::pow(one.minus(&u2), half.negate()),
        Func::Acos => Expr::pow(one.minus(&u2), half.negate()).negate(),
        Func::Atan => Expr::pow(u2.plus(&one), Expr::int(-1)),
        Func::Sinh => call(Func::Cosh),
        Func::Cosh => call(Func::Sinh),
        Func::Tanh => one.minus(&Expr::pow(call(Func::Tanh), Expr::int(2))),
        Func::Heaviside => call(Func::Dirac),
        Func::Dirac => Expr::call(Func::Dirac, vec![one, u.clone()]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::budget::{self, Exhausted, Limits};

    /// (t - 1)*(t - 2)*…*(t - n).
    fn product_of_linear_factors(n: i64) -> Expr {
        let t = Expr::sym("t");
        Expr::mul((1..=n).map(|k| t.minus(&Expr::int(k))).collect())
    }

    #[test]
    fn a_derivative_past_the_node_limit_is_refused_before_it_is_built() {
        // The second derivative of n factors has n(n - 1) terms of n
        // factors: 120·119·120 > 200 000, the grading budget's nodes.
        let p = product_of_linear_factors(120);
        let (d, hit) = budget::within(Limits::GRADING, || differentiate_n(&p, "t", 2));
        assert!(
            matches!(hit, Some(Exhausted::Nodes { limit: 200_000, .. })),
            "{hit:?}"
        );
        assert!(d.as_number().is_some_and(|n| n.to_f64().is_nan()));
        // Below the limit it is built: for 20 factors the sum over ordered
        // pairs i ≠ j of the product of the other 18, at t = 1/2.
        let p = product_of_linear_factors(20);
        let (d, hit) = budget::within(Limits::GRADING, || differentiate_n(&p, "t", 2));
        assert_eq!(hit, None);
        let t = 0.5;
        let mut by_hand = 0.0;
        for i in 1..=20 {
            for j in (1..=20).filter(|&j| j != i) {
                by_hand += (1..=20)
                    .filter(|&k| k != i && k != j)
                    .map(|k| t - f64::from(k))
                    .product::<f64>();
            }
        }
        let value = d.eval_f64(&|s| (s == "t").then_some(t));
        assert!(
            value.is_some_and(|v| (v - by_hand).abs() <= 1e-12 * by_hand.abs()),
            "{value:?} vs {by_hand}"
        );
    }

    #[test]
    fn a_users_derivative_too_large_is_an_error_that_spends_nothing() {
        let p = product_of_linear_factors(773);
        let (d, hit) = budget::within(Limits::GENEROUS, || {
            let d = differentiate_n_bounded(&p, "t", 2);
            // The enclosing budget is not spent: a script goes on.
            assert!(!budget::expired());
            d
        });
        assert_eq!(hit, None);
        assert!(
            matches!(
                d,
                Err(CasError::TooManyNodes {
                    limit: 1_000_000,
                    ..
                })
            ),
            "{d:?}"
        );
        // The first derivative of 773 factors is 773 products of 772 sums
        // of 3 nodes each, past a million nodes: refused by its size once
        // built. That of 300 factors (270 000 nodes) is built.
        let first = differentiate_n_bounded(&p, "t", 1);
        assert!(
            matches!(first, Err(CasError::TooManyNodes { .. })),
            "{first:?}"
        );
        let first = differentiate_n_bounded(&product_of_linear_factors(300), "t", 1);
        assert!(matches!(first.as_ref().map(Expr::node), Ok(Node::Add(t)) if t.len() == 300));
    }
}
