//! Rules that use what is assumed of signs.

use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive};

use super::super::assume::Assumptions;
use super::super::expr::{extract_root, Constant, Expr, Func, Node};
use super::super::number::Number;
use super::super::rational::rational_content;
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

/// `(g*S)^p = g^p*S^p` for a nonnegative `g` whose power is free of roots:
/// the perfect powers in a product, or in the content of a sum
pub const ROOT_CONTENT: Rule = Rule {
    name: "take a nonnegative factor out of a root",
    rewrite: "(g*S)^p = g^p*S^p when g >= 0 and g^p has no root",
    apply: root_content,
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

/// A factor under a root of index `d` (an exponent `n/d`, `d > 1`): the
/// part of it that comes out clean, as `(taken, taken^(n/d))` with
/// `taken >= 0` — the perfect `d`-th powers of a rational number
/// (`8 = 2^2*2` under a square root gives `(4, 2)`), or the power `b^k'` of
/// a real base with `k'` the largest multiple of `d` in `k` (`x^5` under a
/// square root gives `(x^4, x^2)`, `x^2` gives `(x^2, abs(x))`).
fn clean_part(f: &Expr, (n, d): (i64, i64), a: &Assumptions) -> Option<(Expr, Expr)> {
    if let Some(r) = f.as_number().and_then(Number::as_rational) {
        let q = u32::try_from(d).ok()?;
        let (top, _) = extract_root(&r.numer().abs(), q)?;
        let (bottom, _) = extract_root(r.denom(), q)?;
        if top.is_one() && bottom.is_one() {
            return None;
        }
        let root = BigRational::new(top, bottom);
        let power = |k: i64| Number::Rational(root.clone()).powi(k).map(Expr::num);
        return Some((power(d)?, power(n)?));
    }
    let (b, k) = f.split_power();
    let k = k.as_number()?.as_i64()?;
    let kept = (k / d) * d;
    if kept == 0 || !real_valued(&b) {
        return None;
    }
    let taken = Expr::pow(b.clone(), Expr::int(kept));
    if !a.sign_of(&taken).is_nonnegative() {
        return None;
    }
    // |b|^j is b^j for even j.
    let j = kept / d * n;
    let base = if j % 2 == 0 || a.sign_of(&b).is_nonnegative() {
        b
    } else {
        Expr::call(Func::Abs, vec![b])
    };
    let power = Expr::pow(base, Expr::int(j));
    Some((taken, power))
}

/// Whether `e` is real for real symbols (no `i`, no function that can
/// leave the reals), so that an even power of it is nonnegative.
fn real_valued(e: &Expr) -> bool {
    match e.node() {
        Node::Num(_) | Node::Sym(_) | Node::Const(Constant::Pi | Constant::E) => true,
        Node::Add(ts) | Node::Mul(ts) => ts.iter().all(real_valued),
        Node::Pow(b, p) => p.as_number().and_then(Number::as_i64).is_some() && real_valued(b),
        Node::Call(
            Func::Exp
            | Func::Sin
            | Func::Cos
            | Func::Abs
            | Func::Sign
            | Func::Atan
            | Func::Sinh
            | Func::Cosh
            | Func::Tanh,
            args,
        ) => args.iter().all(real_valued),
        _ => false,
    }
}

/// The factors of a term, numbers first (a lone factor is a list of one).
fn factors_of(e: &Expr) -> Vec<Expr> {
    match e.node() {
        Node::Mul(fs) => fs.clone(),
        _ => vec![e.clone()],
    }
}

fn root_content(e: &Expr, a: &Assumptions) -> Option<Expr> {
    let Node::Pow(b, p) = e.node() else {
        return None;
    };
    let r = p.as_number()?.as_rational()?;
    if r.is_integer() {
        return None;
    }
    let index = (r.numer().to_i64()?, r.denom().to_i64()?);
    // The candidates: a product's own factors, or what every term of a sum
    // has in common — its rational content and each base to its least
    // exponent.
    let candidates = match b.node() {
        Node::Mul(fs) => fs.clone(),
        Node::Add(terms) => common_factors(terms)?,
        _ => return None,
    };
    let (taken, outside): (Vec<Expr>, Vec<Expr>) = candidates
        .iter()
        .filter_map(|f| clean_part(f, index, a))
        .unzip();
    if taken.is_empty() {
        return None;
    }
    let inside = b.divide(&Expr::mul(taken));
    let inside = match inside.node() {
        Node::Mul(_) if matches!(b.node(), Node::Add(_)) => {
            super::super::expand::expand(&inside).ok()?
        }
        _ => inside,
    };
    // sqrt(-y^2) stays: |y|*sqrt(-1) would bring in i.
    if inside.as_number().is_some_and(Number::is_negative) {
        return None;
    }
    Some(Expr::mul(outside).times(&Expr::pow(inside, p.clone())))
}

/// What every term of a sum has in common: its rational content, and each
/// base that is in every term with a positive integer exponent, to the
/// least of them.
fn common_factors(terms: &[Expr]) -> Option<Vec<Expr>> {
    let mut out = vec![Expr::num(Number::Rational(rational_content(terms)?))];
    let (_, first) = terms.first()?.split_coefficient();
    for f in factors_of(&first) {
        let (base, k) = f.split_power();
        let Some(mut least) = k.as_number().and_then(Number::as_i64) else {
            continue;
        };
        for t in &terms[1..] {
            let (_, rest) = t.split_coefficient();
            let k = factors_of(&rest).iter().find_map(|g| {
                let (b, k) = g.split_power();
                (b == base).then(|| k.as_number().and_then(Number::as_i64))?
            });
            least = least.min(k.unwrap_or(0));
        }
        if least > 0 {
            out.push(Expr::pow(base, Expr::int(least)));
        }
    }
    Some(out)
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
