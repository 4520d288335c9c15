//! Polynomials in one variable: coefficient extraction from an `Expr`
//! (coefficients may be any expressions free of the variable:
//! `4*s^2 + 8*sqrt(3)*s + 12`), and exact arithmetic on polynomials with
//! rational coefficients — division with remainder, gcd, derivative,
//! square-free decomposition (Yun's algorithm), rational roots (the
//! rational root theorem) — what `factor`, `solve` and rational-function
//! cancellation stand on.
//!
//! Owns: `coefficients`, `from_coefficients` and `RatPoly`. It must not
//! find irrational roots (that is `solve`'s job).
//!
//! References: D. Y. Y. Yun, "On square-free decomposition algorithms",
//! SYMSAC 1976; K. O. Geddes, S. R. Czapor, G. Labahn, *Algorithms for
//! Computer Algebra*, Kluwer 1992, ch. 2 and 8.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::error::{CasError, CasResult};
use super::expand::expand;
use super::expr::{Expr, Node};
use super::number::Number;

/// Highest degree handled (a guard against `x^1000000`).
pub const MAX_DEGREE: usize = 1_000;

/// The coefficients of `e` as a polynomial in `x`, lowest degree first
/// (`[c0, c1, ...]`, no trailing zeros); an error when `e` is not one.
pub fn coefficients(e: &Expr, x: &str) -> CasResult<Vec<Expr>> {
    let not_poly = || CasError::NotPolynomial {
        expr: e.clone(),
        what: "a polynomial",
        var: x.to_string(),
    };
    let expanded = expand(e)?;
    let terms = match expanded.node() {
        Node::Add(t) => t.clone(),
        _ => vec![expanded.clone()],
    };
    let mut out: Vec<Vec<Expr>> = Vec::new();
    for t in terms {
        let (k, c) = split_monomial(&t, x).ok_or_else(not_poly)?;
        if k > MAX_DEGREE {
            return Err(not_poly());
        }
        if out.len() <= k {
            out.resize(k + 1, Vec::new());
        }
        out[k].push(c);
    }
    let mut coeffs: Vec<Expr> = out.into_iter().map(Expr::add).collect();
    while coeffs.last().is_some_and(Expr::is_zero) {
        coeffs.pop();
    }
    Ok(coeffs)
}

/// A term as `c * x^k` with `c` free of `x`.
fn split_monomial(t: &Expr, x: &str) -> Option<(usize, Expr)> {
    if t.free_of(x) {
        return Some((0, t.clone()));
    }
    let power_of_x = |f: &Expr| -> Option<usize> {
        let (b, p) = f.split_power();
        if b.as_symbol() != Some(x) {
            return None;
        }
        usize::try_from(p.as_number()?.as_i64()?).ok()
    };
    match t.node() {
        Node::Mul(factors) => {
            let mut k = None;
            let mut rest = Vec::new();
            for f in factors {
                if f.free_of(x) {
                    rest.push(f.clone());
                } else if k.is_none() {
                    k = Some(power_of_x(f)?);
                } else {
                    return None;
                }
            }
            Some((k?, Expr::mul(rest)))
        }
        _ => Some((power_of_x(t)?, Expr::int(1))),
    }
}

/// `c0 + c1*x + c2*x^2 + ...`.
pub fn from_coefficients(coeffs: &[Expr], x: &Expr) -> Expr {
    Expr::add(
        coeffs
            .iter()
            .enumerate()
            .map(|(k, c)| c.times(&Expr::pow(x.clone(), Expr::int(k as i64))))
            .collect(),
    )
}

/// A polynomial with rational coefficients, lowest degree first, with no
/// trailing zeros (the zero polynomial is empty).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RatPoly(Vec<BigRational>);

impl RatPoly {
    /// From coefficients, lowest degree first.
    pub fn new(mut c: Vec<BigRational>) -> RatPoly {
        while c.last().is_some_and(Zero::is_zero) {
            c.pop();
        }
        RatPoly(c)
    }

    /// From expression coefficients, when they are all exact rationals.
    pub fn from_exprs(c: &[Expr]) -> Option<RatPoly> {
        c.iter()
            .map(|e| e.as_number().and_then(Number::as_rational).cloned())
            .collect::<Option<Vec<_>>>()
            .map(RatPoly::new)
    }

    /// The coefficients, lowest degree first.
    pub fn coeffs(&self) -> &[BigRational] {
        &self.0
    }

    /// The degree (`None` for the zero polynomial).
    pub fn degree(&self) -> Option<usize> {
        self.0.len().checked_sub(1)
    }

    /// Whether zero.
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// The leading coefficient (zero for the zero polynomial).
    pub fn lead(&self) -> BigRational {
        self.0.last().cloned().unwrap_or_else(BigRational::zero)
    }

    /// Divided by its leading coefficient.
    pub fn monic(&self) -> RatPoly {
        let l = self.lead();
        if l.is_zero() {
            return self.clone();
        }
        RatPoly::new(self.0.iter().map(|c| c / &l).collect())
    }

    /// `self * other`.
    pub fn mul(&self, other: &RatPoly) -> RatPoly {
        if self.is_zero() || other.is_zero() {
            return RatPoly(Vec::new());
        }
        let mut c = vec![BigRational::zero(); self.0.len() + other.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in other.0.iter().enumerate() {
                c[i + j] += a * b;
            }
        }
        RatPoly::new(c)
    }

    /// `(quotient, remainder)`; `None` when dividing by zero.
    pub fn div_rem(&self, d: &RatPoly) -> Option<(RatPoly, RatPoly)> {
        let dd = d.degree()?;
        let mut r = self.0.clone();
        let lead = d.lead();
        let mut q = vec![BigRational::zero(); r.len().saturating_sub(dd)];
        while r.len() > dd && !r.is_empty() {
            let k = r.len() - 1 - dd;
            let c = &r[r.len() - 1] / &lead;
            for (j, dc) in d.0.iter().enumerate() {
                r[k + j] -= &c * dc;
            }
            q[k] = c;
            r.pop();
            while r.last().is_some_and(Zero::is_zero) {
                r.pop();
            }
        }
        Some((RatPoly::new(q), RatPoly::new(r)))
    }

    /// The monic greatest common divisor (Euclid).
    pub fn gcd(&self, other: &RatPoly) -> RatPoly {
        let (mut a, mut b) = (self.clone(), other.clone());
        while !b.is_zero() {
            let r = match a.div_rem(&b) {
                Some((_, r)) => r,
                None => break,
            };
            a = b;
            b = r;
        }
        a.monic()
    }

    /// The derivative.
    pub fn derivative(&self) -> RatPoly {
        RatPoly::new(
            self.0
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| c * BigRational::from_integer(BigInt::from(k)))
                .collect(),
        )
    }

    /// The value at `x`.
    pub fn eval(&self, x: &BigRational) -> BigRational {
        self.0
            .iter()
            .rev()
            .fold(BigRational::zero(), |acc, c| acc * x + c)
    }

    /// Square-free factors `[(a1, 1), (a2, 2), ...]` with `self` equal to
    /// `lead * a1 * a2^2 * ...`, each `ai` monic (Yun).
    pub fn square_free(&self) -> Vec<(RatPoly, u32)> {
        let mut out = Vec::new();
        if self.degree().unwrap_or(0) == 0 {
            return out;
        }
        let f = self.monic();
        let df = f.derivative();
        let a0 = f.gcd(&df);
        let (Some((mut b, _)), Some((c, _))) = (f.div_rem(&a0), df.div_rem(&a0)) else {
            return out;
        };
        let mut d = c.sub(&b.derivative());
        let mut k = 1;
        while b.degree().unwrap_or(0) > 0 && k <= MAX_DEGREE as u32 {
            let a = b.gcd(&d);
            let (Some((nb, _)), Some((nc, _))) = (b.div_rem(&a), d.div_rem(&a)) else {
                break;
            };
            if a.degree().unwrap_or(0) > 0 {
                out.push((a, k));
            }
            b = nb;
            d = nc.sub(&b.derivative());
            k += 1;
        }
        out
    }

    /// `self - other`.
    pub fn sub(&self, other: &RatPoly) -> RatPoly {
        let n = self.0.len().max(other.0.len());
        RatPoly::new(
            (0..n)
                .map(|k| {
                    let a = self.0.get(k).cloned().unwrap_or_else(BigRational::zero);
                    let b = other.0.get(k).cloned().unwrap_or_else(BigRational::zero);
                    a - b
                })
                .collect(),
        )
    }

    /// The same polynomial with integer coefficients and positive leading
    /// coefficient, and the rational factor taken out: `self = content *
    /// primitive`.
    pub fn primitive(&self) -> (BigRational, Vec<BigInt>) {
        if self.is_zero() {
            return (BigRational::zero(), Vec::new());
        }
        let lcm = self
            .0
            .iter()
            .fold(BigInt::one(), |acc, c| acc.lcm(c.denom()));
        let ints: Vec<BigInt> = self
            .0
            .iter()
            .map(|c| (c * BigRational::from_integer(lcm.clone())).to_integer())
            .collect();
        let mut g = ints.iter().fold(BigInt::zero(), |acc, c| acc.gcd(c));
        if self.lead().is_negative() {
            g = -g;
        }
        let prim = ints.iter().map(|c| c / &g).collect();
        (BigRational::new(g, lcm), prim)
    }

    /// The rational roots (each once), by the rational root theorem:
    /// p divides the constant term and q the leading coefficient of the
    /// primitive integer polynomial. Bounded: coefficients whose divisors
    /// would take too long to list give no roots, and the search stops
    /// (with the roots found so far) after [`MAX_ROOT_CANDIDATES`]
    /// candidates or when the budget is spent, which the caller sees as
    /// [`crate::budget::expired`]. Fewer roots leave a factor unsplit,
    /// never a wrong one.
    ///
    /// Each candidate costs one pass of integer Horner's rule on
    /// `q^n P(p/q)`, after two divisibility filters that reject most of
    /// them for free: `p - q` must divide `P(1)` and `p + q` must divide
    /// `P(-1)` (both follow from `P(x) = (q x - p) S(x)` with `S` integer,
    /// Gauss's lemma).
    pub fn rational_roots(&self) -> Vec<BigRational> {
        let mut roots = Vec::new();
        let (_, mut prim) = self.primitive();
        // x = 0 roots first.
        if prim.first().is_some_and(Zero::is_zero) {
            roots.push(BigRational::zero());
            while prim.first().is_some_and(Zero::is_zero) {
                prim.remove(0);
            }
        }
        if prim.len() < 2 {
            return roots;
        }
        let (Some(c0), Some(cn)) = (prim.first(), prim.last()) else {
            return roots;
        };
        let (Some(ps), Some(qs)) = (divisors(c0), divisors(cn)) else {
            return roots;
        };
        let at_one: BigInt = prim.iter().sum();
        let at_minus_one: BigInt = prim
            .iter()
            .enumerate()
            .map(|(k, c)| if k % 2 == 0 { c.clone() } else { -c })
            .sum();
        let divides = |d: &BigInt, n: &BigInt| !d.is_zero() && (n % d).is_zero();
        let mut tried = 0u32;
        for q in &qs {
            for a in &ps {
                if !a.gcd(q).is_one() {
                    continue;
                }
                for p in [a.clone(), -a] {
                    tried += 1;
                    if tried > MAX_ROOT_CANDIDATES
                        || (tried.is_multiple_of(64) && crate::budget::expired())
                    {
                        roots.sort();
                        return roots;
                    }
                    // At x = ±1 itself P vanishes exactly when the filter's
                    // divisor p ∓ q is zero; skip the filter then.
                    let pass = (p == *q || divides(&(&p - q), &at_one))
                        && (p == -q || divides(&(&p + q), &at_minus_one));
                    if pass && vanishes_at(&prim, &p, q) {
                        roots.push(BigRational::new(p, q.clone()));
                    }
                }
            }
        }
        roots.sort();
        roots
    }
}

/// Candidates `p/q` [`RatPoly::rational_roots`] tries at most.
const MAX_ROOT_CANDIDATES: u32 = 1 << 20;

/// Whether the integer polynomial `c` (constant term first) vanishes at
/// `p/q`: `Σ c_k p^k q^(n-k) = 0`, by Horner's rule in integers.
fn vanishes_at(c: &[BigInt], p: &BigInt, q: &BigInt) -> bool {
    let mut acc = BigInt::zero();
    let mut q_power = BigInt::one();
    // acc_k = Σ_{j ≥ k} c_j p^(j-k) q^(n-j), built from the top: each step
    // multiplies by p and adds the next coefficient times q^(n-k).
    for ck in c.iter().rev() {
        acc = acc * p + ck * &q_power;
        q_power *= q;
    }
    acc.is_zero()
}

/// The positive divisors of `n` (`None` when `|n|` is beyond 10^12).
fn divisors(n: &BigInt) -> Option<Vec<BigInt>> {
    let n = n.abs().to_u64()?;
    if n == 0 || n > 1_000_000_000_000 {
        return None;
    }
    let mut small = Vec::new();
    let mut large = Vec::new();
    let mut d = 1u64;
    while d * d <= n {
        if n % d == 0 {
            small.push(BigInt::from(d));
            if d * d != n {
                large.push(BigInt::from(n / d));
            }
        }
        d += 1;
    }
    small.extend(large.into_iter().rev());
    Some(small)
}

impl RatPoly {
    /// The polynomial as an expression in `x`.
    pub fn to_expr(&self, x: &Expr) -> Expr {
        let c: Vec<Expr> = self
            .0
            .iter()
            .map(|r| Expr::num(Number::Rational(r.clone())))
            .collect();
        from_coefficients(&c, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(ints: &[i64]) -> RatPoly {
        RatPoly::new(
            ints.iter()
                .map(|&c| BigRational::from_integer(BigInt::from(c)))
                .collect(),
        )
    }

    fn rat(p: i64, q: i64) -> BigRational {
        BigRational::new(BigInt::from(p), BigInt::from(q))
    }

    /// Products of known linear factors `q x - p` (and factors with no
    /// rational root) have exactly those roots, each once.
    #[test]
    fn rational_roots_are_the_linear_factors_roots() {
        // (roots p/q as (p, q), other factors' coefficients)
        type Case<'a> = (&'a [(i64, i64)], &'a [&'a [i64]]);
        let cases: &[Case] = &[
            (&[(3, 2), (-5, 1), (-1, 3)], &[]),
            (&[(1, 1), (-1, 1), (1, 1)], &[&[1, 0, 1]]),
            (&[(7, 6), (0, 1), (-12, 35)], &[&[-2, 0, 1], &[1, 1, 1]]),
            (&[(2, 9), (2, 9), (-9, 2)], &[&[-3, 0, 0, 1]]),
            (&[], &[&[1, 0, 1], &[-2, 0, 1]]),
        ];
        for (linear, others) in cases {
            let mut p = poly(&[1]);
            for &(num, den) in linear.iter() {
                p = p.mul(&poly(&[-num, den]));
            }
            for &o in others.iter() {
                p = p.mul(&poly(o));
            }
            let mut want: Vec<BigRational> = linear.iter().map(|&(a, b)| rat(a, b)).collect();
            want.sort();
            want.dedup();
            assert_eq!(p.rational_roots(), want, "{linear:?} {others:?}");
        }
    }

    /// `x^773 + 7`-like polynomials with many divisors in both end
    /// coefficients: every candidate is rejected cheaply, none is a root.
    #[test]
    fn a_high_degree_polynomial_without_rational_roots_has_none() {
        let mut c = vec![BigInt::zero(); 774];
        c[0] = BigInt::from(720_720);
        c[773] = BigInt::from(55_440);
        c[1] = BigInt::from(-1);
        let p = RatPoly::new(c.into_iter().map(BigRational::from_integer).collect());
        assert!(p.rational_roots().is_empty());
    }
}
