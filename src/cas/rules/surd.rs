//! Rules for square roots of numbers in denominators.

use num_rational::BigRational;

use super::super::expr::{Expr, Node};
use super::super::number::Number;
use super::Rule;

/// `1/(p + q*sqrt(c)) = (p - q*sqrt(c))/(p^2 - q^2*c)`, `i` counting as
/// `sqrt(-1)`
pub const RATIONALISE: Rule = Rule {
    name: "rationalise the denominator",
    rewrite: "1/(p + q*sqrt(c)) = (p - q*sqrt(c))/(p^2 - c*q^2)",
    apply: rationalise,
};

/// `p + q*sqrt(c)` with rationals `p`, `q` and the surd `sqrt(c)`.
fn surd_parts(e: &Expr) -> Option<(BigRational, BigRational, Expr)> {
    let Node::Add(terms) = e.node() else {
        return None;
    };
    let mut p = None;
    let mut q = None;
    let mut root: Option<Expr> = None;
    for t in terms {
        if let Some(r) = t.as_number().and_then(Number::as_rational) {
            p = Some(r.clone());
            continue;
        }
        let (c, rest) = t.split_coefficient();
        let (b, x) = rest.split_power();
        // i is sqrt(-1) here: 1/(p + q*i) = (p - q*i)/(p^2 + q^2).
        let is_sqrt = (b.as_number().is_some_and(Number::is_exact)
            && x.as_number() == Some(&Number::frac(1, 2)))
            || matches!(rest.node(), Node::Const(super::super::expr::Constant::I));
        if !is_sqrt || q.is_some() {
            return None;
        }
        q = Some(c.as_rational()?.clone());
        root = Some(rest);
    }
    Some((p?, q?, root?))
}

fn rationalise(e: &Expr, _: &super::Assumptions) -> Option<Expr> {
    let Node::Pow(b, n) = e.node() else {
        return None;
    };
    let k = n.as_number()?.as_i64()?;
    if k >= 0 {
        return None;
    }
    let (p, q, root) = surd_parts(b)?;
    let r = |x: BigRational| Expr::num(Number::Rational(x));
    let conjugate = r(p.clone()).minus(&r(q.clone()).times(&root));
    let norm = r(p.clone() * p).minus(&r(q.clone() * q).times(&root).times(&root));
    let inverse = conjugate.divide(&norm);
    Some(Expr::pow(inverse, Expr::int(-k)))
}
