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
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// `(N, D)` with `e = N/D` and `D` free of negative powers.
pub fn numer_denom(e: &Expr) -> (Expr, Expr) {
    let (n, d) = split(e);
    (n, d.to_expr())
}

/// A denominator held apart until the end: a positive integer times
/// powers of bases, a sum base made primitive (integer coprime
/// coefficients, leading positive). Built as an `Expr` on the way, a
/// number times one sum would be distributed over it (`2*(x + y)` is
/// `2*x + 2*y`), and the quotient of a common multiple by that
/// denominator would no longer cancel.
#[derive(Debug, Clone)]
struct Denominator {
    number: BigInt,
    powers: Vec<(Expr, Number)>,
}

impl Denominator {
    fn one() -> Denominator {
        Denominator {
            number: BigInt::from(1),
            powers: Vec::new(),
        }
    }

    fn is_one(&self) -> bool {
        self.powers.is_empty() && self.number == BigInt::from(1)
    }

    /// Multiply in `base^exponent`.
    fn push(&mut self, base: Expr, exponent: Number) {
        match self.powers.iter_mut().find(|(b, _)| *b == base) {
            Some(slot) => slot.1 = slot.1.add(&exponent),
            None => self.powers.push((base, exponent)),
        }
    }

    /// `self^k` for a positive integer `k`.
    fn power(mut self, k: &Number) -> Denominator {
        let j = k.as_i64().map_or(1, |j| j.max(1)) as u32;
        self.number = self.number.pow(j);
        for (_, e) in self.powers.iter_mut() {
            *e = e.mul(k);
        }
        self
    }

    fn times(mut self, other: Denominator) -> Denominator {
        self.number *= other.number;
        for (b, k) in other.powers {
            self.push(b, k);
        }
        self
    }

    /// `self / d` for a `d` that divides `self` (each exponent of `d` at
    /// most `self`'s, its number a divisor).
    fn over(&self, d: &Denominator) -> Expr {
        let mut factors = vec![Expr::num(Number::Rational(
            (&self.number / &d.number).into(),
        ))];
        for (b, k) in &self.powers {
            let k = match d.powers.iter().find(|(x, _)| x == b) {
                Some((_, j)) => k.add(&j.neg()),
                None => k.clone(),
            };
            factors.push(Expr::pow(b.clone(), Expr::num(k)));
        }
        Expr::mul(factors)
    }

    fn to_expr(&self) -> Expr {
        let mut factors: Vec<Expr> = self
            .powers
            .iter()
            .map(|(b, k)| Expr::pow(b.clone(), Expr::num(k.clone())))
            .collect();
        factors.push(Expr::num(Number::Rational(self.number.clone().into())));
        Expr::mul(factors)
    }
}

/// Highest integer power that is put over one bar or made primitive
/// (`(x/2)^k` is `x^k/2^k`): the number's power is computed, and a typed
/// `(x/2)^(10^9)` must not ask for a billion-bit integer.
const MAX_SPLIT_POWER: i64 = 64;

/// `e = N / D`, with `D` held apart.
fn split(e: &Expr) -> (Expr, Denominator) {
    match e.node() {
        Node::Num(n) => match n.as_rational() {
            Some(r) => (
                Expr::num(Number::Rational(r.numer().clone().into())),
                Denominator {
                    number: r.denom().clone(),
                    powers: Vec::new(),
                },
            ),
            None => (e.clone(), Denominator::one()),
        },
        Node::Pow(b, p) => match p.as_number() {
            Some(k) if k.is_negative() => reciprocal_power(b, k.neg()),
            // (N/D)^k = N^k / D^k.
            Some(k)
                if k.as_i64()
                    .is_some_and(|j| (1..=MAX_SPLIT_POWER).contains(&j)) =>
            {
                let (nb, db) = split(b);
                if db.is_one() || !k.as_i64().is_some_and(|j| small_power(&db.number, j)) {
                    return (e.clone(), Denominator::one());
                }
                (Expr::pow(nb, p.clone()), db.power(k))
            }
            _ => (e.clone(), Denominator::one()),
        },
        Node::Mul(factors) => {
            let mut n = Vec::with_capacity(factors.len());
            let mut d = Denominator::one();
            for f in factors {
                let (a, b) = split(f);
                n.push(a);
                d = d.times(b);
            }
            (Expr::mul(n), d)
        }
        Node::Add(terms) => {
            let parts: Vec<(Expr, Denominator)> = terms.iter().map(split).collect();
            if parts.iter().all(|(_, d)| d.is_one()) {
                return (e.clone(), Denominator::one());
            }
            let denom = common_multiple(parts.iter().map(|(_, d)| d));
            let numer = Expr::add(parts.iter().map(|(n, d)| n.times(&denom.over(d))).collect());
            (numer, denom)
        }
        _ => (e.clone(), Denominator::one()),
    }
}

/// `1 / b^k`. For an integer `k`, `b` is first made one fraction
/// `N/D` (so `1/(1/x + 1)` is `x/(x + 1)`), and `N^k` goes to the
/// denominator factor by factor (`denominator_of`).
fn reciprocal_power(b: &Expr, k: Number) -> (Expr, Denominator) {
    let opaque = |b: &Expr, k: Number| {
        let mut d = Denominator::one();
        d.push(b.clone(), k);
        (Expr::int(1), d)
    };
    let Some(j) = k.as_i64().filter(|j| (1..=MAX_SPLIT_POWER).contains(j)) else {
        return opaque(b, k);
    };
    let (nb, db) = split(b);
    if nb.is_zero() || !small_power(&db.number, j) {
        return opaque(b, k);
    }
    let Some((multiplier, d)) = denominator_of(&nb, j) else {
        return opaque(b, k);
    };
    let top = Expr::pow(db.to_expr(), Expr::int(j));
    (top.times(&multiplier), d)
}

/// `e^j` (`e` free of negative powers) as a denominator, with the number
/// that must multiply the numerator: a sum raised to an integer power is
/// made primitive (`1/(2*x + 2*y)` is `(1/2) / (x + y)`), its content
/// going to the number and the numerator.
fn denominator_of(e: &Expr, j: i64) -> Option<(Expr, Denominator)> {
    let mut d = Denominator::one();
    let mut multiplier = BigRational::one();
    let mut rest = Vec::new();
    let factors = match e.node() {
        Node::Mul(f) => f.clone(),
        _ => vec![e.clone()],
    };
    for f in factors {
        if let Some(r) = f.as_number().and_then(Number::as_rational) {
            if !small_power(r.numer(), j) || !small_power(r.denom(), j) {
                return None;
            }
            multiplier *= num_traits::pow::Pow::pow(r, j as u64);
            continue;
        }
        let (base, exponent) = f.split_power();
        let Some(power) = exponent
            .as_number()
            .map(|p| p.mul(&Number::int(j)))
            .filter(|p| p.is_exact())
        else {
            d.push(f.clone(), Number::int(j));
            continue;
        };
        let content = match (base.node(), power.as_i64()) {
            (Node::Add(terms), Some(m)) if (1..=MAX_SPLIT_POWER).contains(&m) => {
                sum_content(&base, terms).map(|c| (c, m))
            }
            _ => None,
        };
        match content {
            Some((c, m))
                if !c.is_one() && small_power(c.numer(), m) && small_power(c.denom(), m) =>
            {
                let primitive = Expr::mul(vec![Expr::num(Number::Rational(c.recip())), base]);
                d.push(primitive, power);
                multiplier *= num_traits::pow::Pow::pow(&c, m as u64);
            }
            _ if f.as_number().is_some() => rest.push(f.clone()),
            _ => d.push(base, power),
        }
    }
    // 1/(p/q) = (sign(p)·q) / |p|.
    d.number *= multiplier.numer().abs();
    let sign = if multiplier.is_negative() { -1 } else { 1 };
    let top = Expr::num(Number::Rational(
        (BigInt::from(sign) * multiplier.denom()).into(),
    ));
    // An inexact number stays a reciprocal in the numerator.
    let top = rest
        .into_iter()
        .fold(top, |acc, f| acc.times(&Expr::pow(f, Expr::int(-j))));
    Some((top, d))
}

/// Whether `n^j` stays short enough to compute on the way (a few
/// thousand bits).
fn small_power(n: &BigInt, j: i64) -> bool {
    n.bits().saturating_mul(j.unsigned_abs()) <= 1 << 14
}

/// The content `c` of a sum with exact rational coefficients, so that the
/// sum is `c` times a primitive one (integer coprime coefficients, the
/// lead term's positive); `None` when a coefficient is not exact.
fn sum_content(sum: &Expr, terms: &[Expr]) -> Option<BigRational> {
    let c = rational_content(terms)?;
    Some(if sum.leads_negative() { -c } else { c })
}

/// The positive content of a sum's terms: the gcd of their rational
/// coefficients' numerators over the lcm of their denominators; `None`
/// when a coefficient is not exact or every one is zero.
pub(crate) fn rational_content(terms: &[Expr]) -> Option<BigRational> {
    let mut numer = BigInt::from(0);
    let mut denom = BigInt::from(1);
    for t in terms {
        let (c, _) = t.split_coefficient();
        let r = c.as_rational()?;
        numer = numer.gcd(r.numer());
        denom = denom.lcm(r.denom());
    }
    if numer.is_zero() {
        return None;
    }
    Some(BigRational::new(numer, denom))
}

/// A common multiple of denominators: each base with its largest
/// exponent, the least common multiple of the numbers.
fn common_multiple<'a>(ds: impl Iterator<Item = &'a Denominator>) -> Denominator {
    let mut out = Denominator::one();
    for d in ds {
        out.number = out.number.lcm(&d.number);
        for (b, k) in &d.powers {
            match out.powers.iter_mut().find(|(x, _)| x == b) {
                Some(slot) => {
                    if k.to_f64() > slot.1.to_f64() {
                        slot.1 = k.clone();
                    }
                }
                None => out.powers.push((b.clone(), k.clone())),
            }
        }
    }
    out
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
    if let Some(c) = cancel_in_several_symbols(&n, &d) {
        return Some(c);
    }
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

/// `n/d` in lowest terms when both are polynomials in two or more
/// symbols, by their multivariate gcd (`mpoly`), the denominator's lead
/// positive; `None` when they are not, or the gcd gives up.
fn cancel_in_several_symbols(n: &Expr, d: &Expr) -> Option<Expr> {
    let (vars, pn, pd, scale) = super::mpoly::from_fraction(n, d)?;
    let g = super::mpoly::gcd(&pn, &pd)?;
    let (mut qn, mut qd) = (pn.divide_exact(&g)?, pd.divide_exact(&g)?);
    if qd.leads_negative() {
        (qn, qd) = (qn.negated(), qd.negated());
    }
    Some(
        Expr::num(scale)
            .times(&qn.to_expr(&vars))
            .divide(&qd.to_expr(&vars)),
    )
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

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Expr {
        let ast = crate::syntax::parse_expression_at(text, 0).expect("parses");
        crate::cas::lower(&ast).expect("lowers")
    }

    #[test]
    fn denominators_that_differ_by_a_number_or_a_fraction_bar_cancel() {
        // Each is zero by hand: 2x + 2y = 2(x + y); -2x + 4y = -2(x - 2y);
        // 1/(1/x + 1) = x/(x + 1); (x/(y+1))^2 (y+1)^2 = x^2; and the last
        // is g/2 times b2^2 (b1^2 + b2^2)/(b3^2 (b1^2 + b2^2)) - b2^2/b3^2
        // + (b1^2 + b2^2)/(b1^2 + b2^2) - 1 (a pivot of the Lorentz-force
        // system, which had been taken for non-zero).
        let g = "sqrt(4*b1^2 + 4*b2^2 + 4*b3^2)";
        let pivot = format!(
            "1/2*b1^2*b2^2*{g}/(b3^2*(b1^2 + b2^2)) + 1/2*b2^4*{g}/(b3^2*(b1^2 + b2^2)) \
             + 1/2*b1^2*{g}/(b1^2 + b2^2) - b2^2*{g}/(2*b3^2) + 1/2*b2^2*{g}/(b1^2 + b2^2) - {g}/2"
        );
        for text in [
            "1/(2*x + 2*y) - 1/(x + y)/2",
            "3/(-2*x + 4*y) + 3/(2*(x - 2*y))",
            "1/(1/x + 1) - x/(x + 1)",
            "(x/(y + 1))^2*(y + 1)^2 - x^2",
            "1/(a*b*(a^2*c/(-a^2*b + a*b^2) - 2*a*b*c/(-a^2*b + a*b^2) + b^2*c/(-a^2*b + a*b^2) + a/b - 1)) - 1/((a - b)*(a - c))",
            pivot.as_str(),
        ] {
            let e = parse(text);
            assert!(crate::cas::normal(&e).is_zero(), "{text}");
        }
    }

    fn has_negative_power(e: &Expr) -> bool {
        match e.node() {
            Node::Pow(_, p) if p.as_number().is_some_and(Number::is_negative) => true,
            _ => e.children().iter().any(has_negative_power),
        }
    }

    #[test]
    fn only_small_powers_are_put_over_one_bar() {
        let (n, d) = numer_denom(&parse("(x/(2*y + 2))^3"));
        assert_eq!((n, d), (parse("x^3"), parse("8*(y + 1)^3")));
        // Past the cap the sum is not made primitive (no 2^k is computed).
        for k in ["65", "1000000000"] {
            let (n, d) = numer_denom(&parse(&format!("(x/(2*y + 2))^{k}")));
            assert_eq!(
                (n, d),
                (parse(&format!("x^{k}")), parse(&format!("(2*y + 2)^{k}")))
            );
        }
    }

    #[test]
    fn common_factors_in_several_symbols_cancel() {
        // By hand: a^2 b - a b^2 = ab(a - b); the Bateman chain's
        // coefficient is (a - b)(a - c) a b^2 (a - b) over the same;
        // (x^2 - y^2)/(x + y) = x - y; 6xy + 4 = 2(3xy + 2).
        for (text, want) in [
            ("(a^2*b - a*b^2)/(a*b*(a - b))", "1"),
            (
                "(a^2*(a^2*b^2 - a*b^3) + a*b*(-a^2*b^2 + a*b^3) + a*c*(-a^2*b^2 + a*b^3) + b*c*(a^2*b^2 - a*b^3))/(a*b*(a^3*b - 2*a^2*b^2 - a^2*b*c + a*b^3 + 2*a*b^2*c - b^3*c))",
                "1",
            ),
            ("(x^2 - y^2)/(3*x + 3*y)", "x/3 - y/3"),
            ("(6*x*y + 4)/(9*x*y + 6)", "2/3"),
            ("(a*b - b^2)/(b*c - a*c)", "-b/c"),
        ] {
            let got = crate::cas::normal(&parse(text));
            let want = parse(want);
            assert!(crate::cas::normal(&got.minus(&want)).is_zero(), "{text}: {}", crate::cas::to_matlab(&got));
            assert!(got.size() <= want.size() + 2, "{text}: {}", crate::cas::to_matlab(&got));
        }
    }

    #[test]
    fn the_fraction_has_the_value_of_the_expression() {
        let at = |s: &str| match s {
            "x" => Some(0.7),
            "y" => Some(-1.3),
            "a" => Some(2.5),
            _ => None,
        };
        for text in [
            "1/(2*x + 2*y) + a/(x + y)",
            "-3/(-2*x + 4*y)^2 + 1/(x - 2*y)/5",
            "1/(1/x + 1/y)^3 + 0.5/(3*x + 6)",
            "(x/(2*y + 2))^2 - sqrt(x + 4)/(4*a - 8*x)",
            "1/(x/(a + 1) - 1/(2*y))",
        ] {
            let e = parse(text);
            let (n, d) = numer_denom(&e);
            let value = e.eval_f64(&at).expect("real");
            let fraction = n.eval_f64(&at).expect("real") / d.eval_f64(&at).expect("real");
            assert!(
                (value - fraction).abs() < 1e-12 * value.abs().max(1.0),
                "{text}: {value} vs {fraction}"
            );
            assert!(
                !has_negative_power(&d),
                "{text}: denominator {}",
                crate::cas::to_matlab(&d)
            );
        }
    }
}
