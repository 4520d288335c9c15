//! Rules that use what is assumed of signs.

use super::super::assume::Assumptions;
use super::super::expr::{Expr, Func, Node};
use super::Rule;

/// `abs(x) = x` for `x >= 0`, `-x` for `x <= 0`
pub const ABS: Rule = Rule {
    name: "absolute value of a known sign",
    rewrite: "abs(x) = x when x >= 0",
    apply: abs,
};

/// `sign(x) = 1` for `x > 0`, `-1` for `x < 0`
pub const SIGN: Rule = Rule {
    name: "sign of a known sign",
    rewrite: "sign(x) = 1 when x > 0",
    apply: sign,
};

/// `(a*b)^p = a^p*b^p` for `a, b >= 0`
pub const SPLIT_ROOT: Rule = Rule {
    name: "root of a product of nonnegatives",
    rewrite: "(a*b)^p = a^p*b^p when a, b >= 0",
    apply: split_root,
};

/// `(b^a)^r = b^(a*r)` for `b > 0` and real numbers `a`, `r`
pub const POWER_OF_POWER: Rule = Rule {
    name: "power of a power of a positive",
    rewrite: "(b^a)^r = b^(a*r) when b > 0",
    apply: power_of_power,
};

fn argument(e: &Expr, f: Func) -> Option<&Expr> {
    match e.node() {
        Node::Call(g, a) if *g == f && a.len() == 1 => Some(&a[0]),
        _ => None,
    }
}

fn abs(e: &Expr, a: &Assumptions) -> Option<Expr> {
    let x = argument(e, Func::Abs)?;
    let s = a.sign_of(x);
    if s.is_nonnegative() {
        Some(x.clone())
    } else if matches!(
        s,
        super::super::assume::Sign::Negative | super::super::assume::Sign::Nonpositive
    ) {
        Some(x.negate())
    } else {
        None
    }
}

fn sign(e: &Expr, a: &Assumptions) -> Option<Expr> {
    let x = argument(e, Func::Sign)?;
    match a.sign_of(x) {
        super::super::assume::Sign::Positive => Some(Expr::int(1)),
        super::super::assume::Sign::Negative => Some(Expr::int(-1)),
        super::super::assume::Sign::Zero => Some(Expr::int(0)),
        _ => None,
    }
}

fn split_root(e: &Expr, a: &Assumptions) -> Option<Expr> {
    let Node::Pow(b, p) = e.node() else {
        return None;
    };
    let Node::Mul(factors) = b.node() else {
        return None;
    };
    if !factors.iter().all(|f| a.sign_of(f).is_nonnegative()) {
        return None;
    }
    Some(Expr::mul(
        factors
            .iter()
            .map(|f| Expr::pow(f.clone(), p.clone()))
            .collect(),
    ))
}

fn power_of_power(e: &Expr, a: &Assumptions) -> Option<Expr> {
    let Node::Pow(inner, r) = e.node() else {
        return None;
    };
    let Node::Pow(b, p) = inner.node() else {
        return None;
    };
    // Exponents are numbers (real in odelab); a numeric base is the
    // constructor's business.
    if r.as_number().is_none() || p.as_number().is_none() || b.as_number().is_some() {
        return None;
    }
    if !a.sign_of(b).is_positive() {
        return None;
    }
    Some(Expr::pow(b.clone(), p.times(r)))
}
