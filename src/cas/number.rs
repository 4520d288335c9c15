//! Exact and inexact numbers of the algebra.
//!
//! Owns: `Number` — an exact big rational, or an inexact `f64` kept as its
//! own kind so that it never mixes silently with exact values (a float in
//! an operation makes the result a float, visibly), and the conversion of
//! a typed decimal to the rational MATLAB's `sym` gives it (`0.4/1000` →
//! `1/2500`). It must not know about expressions.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Largest exponent an exact power may have under the budget in force
/// (`2^(10^10)` is refused; `budget::Limits::exponent`).
pub fn max_exact_exponent() -> u64 {
    crate::budget::limits().exponent
}

/// A number in an expression.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Number {
    /// Exact.
    Rational(BigRational),
    /// Inexact, stored by its bits so that `Eq`/`Hash` are total.
    Float(u64),
}

/// By the parts of the reduced fraction. `num_rational`'s own `Hash`
/// walks the continued fraction recursively, one stack frame per partial
/// quotient: a rational of a few hundred digits overflowed the fuzzer's
/// 8 MiB stack (found by the dsolve fuzzer). Every `BigRational` here is
/// kept reduced (`BigRational::new`, `from_integer`, `from_float`), so
/// equal values have equal parts, as `Eq` requires.
impl std::hash::Hash for Number {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        match self {
            Number::Rational(r) => {
                state.write_u8(0);
                r.numer().hash(state);
                r.denom().hash(state);
            }
            Number::Float(bits) => {
                state.write_u8(1);
                bits.hash(state);
            }
        }
    }
}

impl Number {
    /// An exact integer.
    pub fn int(n: i64) -> Number {
        Number::Rational(BigRational::from_integer(BigInt::from(n)))
    }

    /// An exact fraction `n/d` (`d` non-zero).
    pub fn frac(n: i64, d: i64) -> Number {
        if d == 0 {
            return Number::float(f64::NAN);
        }
        small_ratio(i128::from(n), i128::from(d))
    }

    /// An inexact value.
    pub fn float(v: f64) -> Number {
        // One NaN and one zero, so that equal-looking floats are equal.
        let v = if v.is_nan() {
            f64::NAN
        } else if v == 0.0 {
            0.0
        } else {
            v
        };
        Number::Float(v.to_bits())
    }

    /// The value as an `f64` (rationals rounded).
    pub fn to_f64(&self) -> f64 {
        match self {
            Number::Rational(r) => rational_to_f64(r),
            Number::Float(b) => f64::from_bits(*b),
        }
    }

    /// The total order of numbers in canonical forms: by value as a float
    /// (NaN last), the inexact first, and two exact numbers with one float
    /// by their exact values — the order of a key, so a total order.
    /// (`partial_cmp` with NaN as equal to everything was not one: NaN =
    /// 2.0, NaN < 1 and 1 < 2.0, and the sort panicked, found by the grade
    /// fuzzer.)
    pub fn cmp_canonical(&self, other: &Number) -> std::cmp::Ordering {
        if let (Some((a, b)), Some((c, d))) = (self.small_parts(), other.small_parts()) {
            // Parts below 2^53 are exact as floats and their quotient is
            // correctly rounded, so the float order never contradicts the
            // exact one and the whole order is the exact one: a/b vs c/d
            // with b, d > 0, without converting anything (sorting a sum
            // of (t - k) factors spent most of its time in conversions).
            return (i128::from(a) * i128::from(d)).cmp(&(i128::from(c) * i128::from(b)));
        }
        self.cmp_by_key(other)
    }

    /// The order's definition: the key (value as a float, exactness,
    /// exact value) compared lexicographically.
    fn cmp_by_key(&self, other: &Number) -> std::cmp::Ordering {
        self.to_f64()
            .total_cmp(&other.to_f64())
            .then_with(|| self.is_exact().cmp(&other.is_exact()))
            .then_with(|| match (self.as_rational(), other.as_rational()) {
                (Some(x), Some(y)) => x.cmp(y),
                _ => std::cmp::Ordering::Equal,
            })
    }

    /// An exact number's numerator and (positive) denominator, when both
    /// are below 2^53 in magnitude.
    fn small_parts(&self) -> Option<(i64, i64)> {
        const EXACT_IN_F64: u64 = 1 << 53;
        let Number::Rational(r) = self else {
            return None;
        };
        let (n, d) = (r.numer().to_i64()?, r.denom().to_i64()?);
        (n.unsigned_abs() < EXACT_IN_F64 && d.unsigned_abs() < EXACT_IN_F64).then_some((n, d))
    }

    /// Whether exact.
    pub fn is_exact(&self) -> bool {
        matches!(self, Number::Rational(_))
    }

    /// Whether exactly zero.
    pub fn is_zero(&self) -> bool {
        match self {
            Number::Rational(r) => r.is_zero(),
            Number::Float(b) => f64::from_bits(*b) == 0.0,
        }
    }

    /// Whether exactly one.
    pub fn is_one(&self) -> bool {
        match self {
            Number::Rational(r) => r.is_one(),
            Number::Float(b) => f64::from_bits(*b) == 1.0,
        }
    }

    /// Whether exactly -1 (a reciprocal's exponent).
    pub fn is_int_minus_one(&self) -> bool {
        matches!(self, Number::Rational(r) if r.is_integer() && r.numer().to_i64() == Some(-1))
    }

    /// Whether negative.
    pub fn is_negative(&self) -> bool {
        match self {
            Number::Rational(r) => r.is_negative(),
            Number::Float(b) => f64::from_bits(*b) < 0.0,
        }
    }

    /// The exact rational, if exact.
    pub fn as_rational(&self) -> Option<&BigRational> {
        match self {
            Number::Rational(r) => Some(r),
            Number::Float(_) => None,
        }
    }

    /// The value as a small integer, when it is one exactly.
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Number::Rational(r) if r.is_integer() => r.numer().to_i64(),
            _ => None,
        }
    }

    /// `a + b` (inexact when either is).
    pub fn add(&self, other: &Number) -> Number {
        match (self, other) {
            (Number::Rational(a), Number::Rational(b)) => {
                if let (Some((an, ad)), Some((bn, bd))) = (small(a), small(b)) {
                    // Parts below 2^63: the sum's parts fit in i128.
                    return small_ratio(an * bd + bn * ad, ad * bd);
                }
                // Integers need no gcd (the reduction dominates big sums).
                if a.is_integer() && b.is_integer() {
                    return Number::Rational(BigRational::from_integer(a.numer() + b.numer()));
                }
                if out_of_time(a, b) {
                    return Number::float(f64::NAN);
                }
                Number::Rational(add_reduced(a, b))
            }
            _ => Number::float(self.to_f64() + other.to_f64()),
        }
    }

    /// `a * b`.
    pub fn mul(&self, other: &Number) -> Number {
        match (self, other) {
            (Number::Rational(a), Number::Rational(b)) => {
                if let (Some((an, ad)), Some((bn, bd))) = (small(a), small(b)) {
                    return small_ratio(an * bn, ad * bd);
                }
                if a.is_integer() && b.is_integer() {
                    return Number::Rational(BigRational::from_integer(a.numer() * b.numer()));
                }
                if out_of_time(a, b) {
                    return Number::float(f64::NAN);
                }
                Number::Rational(mul_reduced(a, b))
            }
            _ => Number::float(self.to_f64() * other.to_f64()),
        }
    }

    /// `|a|`.
    pub fn abs(&self) -> Number {
        if self.is_negative() {
            self.neg()
        } else {
            self.clone()
        }
    }

    /// `-a`.
    pub fn neg(&self) -> Number {
        match self {
            Number::Rational(a) => Number::Rational(-a),
            Number::Float(_) => Number::float(-self.to_f64()),
        }
    }

    /// `a ^ n` for an integer `n`, exactly when possible; `None` when the
    /// result would be exact but too large, or `0 ^ -n`.
    pub fn powi(&self, n: i64) -> Option<Number> {
        match self {
            Number::Rational(a) => {
                if n.unsigned_abs() > max_exact_exponent() {
                    return None;
                }
                if a.is_zero() && n < 0 {
                    return None;
                }
                // The result's size, not just the exponent: powers of powers
                // (266666373^772^7, 151 000 bits) stay within 64 bits per
                // unit of the exponent limit (64 000 bits when grading),
                // which bounds the cost of every later product and print.
                let bits = a.numer().bits().max(a.denom().bits());
                let max_bits = max_exact_exponent().saturating_mul(64).min(1_000_000);
                if bits.saturating_mul(n.unsigned_abs()) > max_bits {
                    return None;
                }
                Some(Number::Rational(match n {
                    // (Quotients ask for these all the time; the general
                    // power squares and reduces.)
                    1 => a.clone(),
                    -1 => a.recip(),
                    _ => num_traits::pow::Pow::pow(a, n as i32),
                }))
            }
            Number::Float(_) => Some(Number::float(self.to_f64().powi(n as i32))),
        }
    }

    /// The exact rational a decimal literal denotes (`1.5e-3` → 3/2000,
    /// `7450580596990936989` exactly); `None` when it is not one.
    pub fn from_literal(text: &str) -> Option<Number> {
        // Plain digits that fit a machine word (most literals).
        if !text.is_empty() && text.len() <= 18 && text.bytes().all(|b| b.is_ascii_digit()) {
            return text.parse::<i64>().ok().map(Number::int);
        }
        let (mantissa, exp) = match text.split_once(['e', 'E']) {
            Some((m, e)) => (m, e.parse::<i64>().ok()?),
            None => (text, 0),
        };
        if exp.unsigned_abs() > 400 || mantissa.is_empty() {
            return None;
        }
        let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        if !int.chars().chain(frac.chars()).all(|c| c.is_ascii_digit()) {
            return None;
        }
        let digits = format!("{int}{frac}");
        let n: BigInt = if digits.is_empty() {
            BigInt::zero()
        } else {
            digits.parse().ok()?
        };
        let shift = exp - frac.len() as i64;
        let ten = BigInt::from(10);
        let r = if shift >= 0 {
            BigRational::from_integer(n * num_traits::pow::Pow::pow(&ten, shift as u32))
        } else {
            BigRational::new(n, num_traits::pow::Pow::pow(&ten, (-shift) as u32))
        };
        Some(Number::Rational(r))
    }

    /// The exact rational a double stands for, as MATLAB's `sym` reads
    /// it: the fraction with the smallest denominator that rounds to the
    /// same double (`0.1` → `1/10`, `1/3` → `1/3`, `0.4/1000` → `1/2500`),
    /// found among the continued-fraction convergents; the exact binary
    /// value when none is found.
    pub fn from_decimal(v: f64) -> Number {
        if !v.is_finite() {
            return Number::float(v);
        }
        let exact = || match BigRational::from_float(v) {
            Some(r) => Number::Rational(r),
            None => Number::float(v),
        };
        if v.fract() == 0.0 {
            return exact();
        }
        let (mut p0, mut q0) = (BigInt::one(), BigInt::zero());
        let (mut p1, mut q1) = (BigInt::from(v.floor() as i64), BigInt::one());
        let Some(mut x) = BigRational::from_float(v) else {
            return Number::float(v);
        };
        // MATLAB's "modest-sized p*10^q" form: a double whose shortest
        // decimal has few digits is that decimal (sym(1e-20) is 1/10^20,
        // where the convergents first reach 1/100000000000000005484).
        let decimal = || {
            let text = format!("{:e}", v.abs());
            let digits = text.split('e').next().map_or(0, |m| m.len());
            let d = Number::from_literal(&text).filter(|_| digits <= 10)?;
            Some(if v < 0.0 { d.neg() } else { d })
        };
        for _ in 0..64 {
            let candidate = BigRational::new(p1.clone(), q1.clone());
            if rational_to_f64(&candidate) == v {
                if candidate.denom().bits() > 20 {
                    if let Some(d) = decimal() {
                        return d;
                    }
                }
                return Number::Rational(candidate);
            }
            let frac = &x - x.floor();
            if frac.is_zero() {
                break;
            }
            x = frac.recip();
            let a = x.floor().to_integer();
            let p2 = &a * &p1 + &p0;
            let q2 = &a * &q1 + &q0;
            p0 = std::mem::replace(&mut p1, p2);
            q0 = std::mem::replace(&mut q1, q2);
        }
        exact()
    }
}

/// Bits past which one exact sum or product of fractions (a gcd of numbers
/// this long) is worth a look at the clock first.
const BIG_FRACTION_BITS: u64 = 4096;

/// `a * b` for reduced fractions by cross-cancellation (Knuth, *TAOCP*
/// vol. 2, §4.5.1): with `g1 = gcd(a.n, b.d)` and `g2 = gcd(b.n, a.d)`,
/// `(a.n/g1 · b.n/g2) / (a.d/g2 · b.d/g1)` is already reduced. The gcds
/// are of the operands, not of their product: `num_rational`'s `*`
/// reduces the product again, and for a 250 000-bit fraction times a
/// small one that second gcd took seconds under ASAN (the grade fuzzer's
/// `twin-towers-of-rational-powers`).
fn mul_reduced(a: &BigRational, b: &BigRational) -> BigRational {
    let g1 = a.numer().gcd(b.denom());
    let g2 = b.numer().gcd(a.denom());
    let n = (a.numer() / &g1) * (b.numer() / &g2);
    let d = (a.denom() / &g2) * (b.denom() / &g1);
    BigRational::new_raw(n, d)
}

/// `a + b` for reduced fractions (Henrici's algorithm, Knuth §4.5.1):
/// with `g = gcd(a.d, b.d)` and `t = a.n·(b.d/g) + b.n·(a.d/g)`, the sum
/// is `(t/g2) / ((a.d/g)·(b.d/g2))` for `g2 = gcd(t, g)`, reduced.
fn add_reduced(a: &BigRational, b: &BigRational) -> BigRational {
    let g = a.denom().gcd(b.denom());
    let t = a.numer() * (b.denom() / &g) + b.numer() * (a.denom() / &g);
    if t.is_zero() {
        return BigRational::zero();
    }
    let g2 = t.gcd(&g);
    BigRational::new_raw(&t / &g2, (a.denom() / &g) * (b.denom() / &g2))
}

/// Whether one of the fractions `a` and `b` is long and the budget is
/// already spent: their exact sum or product is then not worth computing.
/// A spent budget is sticky and its holder discards what was computed, so
/// the NaN standing in for the result is never read as an answer; it only
/// ends a chain of products of huge fractions (the grade fuzzer's
/// `tower-of-rational-powers`: seconds under ASAN after the 200 ms clock)
/// at the first one after the deadline.
fn out_of_time(a: &BigRational, b: &BigRational) -> bool {
    let bits = |r: &BigRational| r.numer().bits() + r.denom().bits();
    bits(a).max(bits(b)) > BIG_FRACTION_BITS && crate::budget::expired()
}

/// A reduced rational's parts as machine integers, when both fit in an
/// `i64` (so that a sum or product of two such parts fits in an `i128`).
fn small(r: &BigRational) -> Option<(i128, i128)> {
    Some((
        i128::from(r.numer().to_i64()?),
        i128::from(r.denom().to_i64()?),
    ))
}

/// `n/d` (`d` non-zero) reduced, its denominator positive: the value
/// `BigRational::new` gives, with the gcd taken on machine integers (the
/// big-integer gcd and division were most of the cost of small sums).
fn small_ratio(n: i128, d: i128) -> Number {
    // Machine words when both parts fit (the usual case): gcd and division
    // in 64 bits.
    if let (Ok(n), Ok(d)) = (i64::try_from(n), i64::try_from(d)) {
        if n != i64::MIN && d != i64::MIN {
            let g = gcd_u64(n.unsigned_abs(), d.unsigned_abs()) as i64;
            let (n, d) = if d < 0 {
                (-n / g, -d / g)
            } else {
                (n / g, d / g)
            };
            return Number::Rational(BigRational::new_raw(BigInt::from(n), BigInt::from(d)));
        }
    }
    let g = gcd_u128(n.unsigned_abs(), d.unsigned_abs()) as i128;
    let (mut n, mut d) = (n / g, d / g);
    if d < 0 {
        n = -n;
        d = -d;
    }
    Number::Rational(BigRational::new_raw(BigInt::from(n), BigInt::from(d)))
}

/// Binary gcd on words; `gcd(0, d) = d`, and never 0.
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 {
        return b.max(1);
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// Binary gcd; `gcd(0, d) = d`, and never 0 for `d ≠ 0`.
fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if a == 0 {
        return b.max(1);
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// A big rational as the nearest `f64` (through its numerator and
/// denominator, scaled so neither overflows).
pub fn rational_to_f64(r: &BigRational) -> f64 {
    if let (Some(n), Some(d)) = (r.numer().to_f64(), r.denom().to_f64()) {
        if n.is_finite() && d.is_finite() && d != 0.0 {
            return n / d;
        }
    }
    // Huge parts: each shifted to 64 bits, divided, and scaled back by
    // the difference of the shifts. (Shifting both by the same amount
    // made 1/10^310 a 0 — its numerator shifted away — and a coefficient
    // of 1e-310 in an ODE read as zero.)
    let shift = |x: &BigInt| x.bits().saturating_sub(64);
    let (sn, sd) = (shift(r.numer()), shift(r.denom()));
    let n = (r.numer() >> sn as usize).to_f64().unwrap_or(f64::NAN);
    let d = (r.denom() >> sd as usize).to_f64().unwrap_or(f64::NAN);
    times_power_of_two(n / d, sn as i64 - sd as i64)
}

/// `x * 2^e` without overflowing or underflowing on the way (an
/// exponent past ±1000 is applied in steps).
fn times_power_of_two(mut x: f64, mut e: i64) -> f64 {
    const STEP: i32 = 1000;
    while e > i64::from(STEP) && x.is_finite() && x != 0.0 {
        x *= 2f64.powi(STEP);
        e -= i64::from(STEP);
    }
    while e < -i64::from(STEP) && x.is_finite() && x != 0.0 {
        x *= 2f64.powi(-STEP);
        e += i64::from(STEP);
    }
    // |e| ≤ 1000 now (or x is 0 or not finite).
    x * 2f64.powi(e.clamp(-i64::from(STEP), i64::from(STEP)) as i32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::hash_map::DefaultHasher;
    use std::hash::{Hash, Hasher};

    #[test]
    fn huge_and_tiny_fractions_convert_to_the_nearest_float() {
        let ten = |k: usize| num_traits::pow(BigInt::from(10), k);
        let close = |x: f64, want: f64| (x - want).abs() <= 1e-12 * want.abs();
        let tiny = |k: usize| rational_to_f64(&BigRational::new(BigInt::one(), ten(k)));
        // Subnormal, but not zero: 1e-310 and 1e-320 are floats.
        assert!(close(tiny(310), 1e-310), "{}", tiny(310));
        assert!((tiny(320) - 1e-320).abs() <= 1e-323, "{}", tiny(320));
        // Below the smallest subnormal (about 4.9e-324): zero.
        assert_eq!(tiny(330), 0.0);
        // Huge parts whose quotient is ordinary: 10^400/(3·10^399).
        let r = BigRational::new(ten(400), ten(399) * 3);
        assert!(close(rational_to_f64(&r), 10.0 / 3.0));
        // Past the largest float: infinite, with its sign.
        let r = BigRational::new(-ten(310), BigInt::from(7));
        assert_eq!(rational_to_f64(&r), f64::NEG_INFINITY);
        // 2^-1070 is scaled in two steps and is exact: the subnormal with
        // mantissa bit 4 (2^(4 - 1074)).
        let r = BigRational::new(BigInt::one(), num_traits::pow(BigInt::from(2), 1070));
        assert_eq!(rational_to_f64(&r), f64::from_bits(1 << 4));
    }

    #[test]
    fn numbers_sort_by_value_then_exactness() {
        let ratio = |n: i64, d: i64| Number::Rational(BigRational::new(n.into(), d.into()));
        let big = (1i64 << 53) + 1;
        let mut numbers = vec![
            Number::float(f64::NAN),
            Number::float(-0.5),
            Number::float(1.0 / 3.0),
            Number::float(2.0),
            ratio(big, 1),
            ratio(big - 2, 1),
            ratio(1, big),
            ratio(1, big - 2),
            long_fraction(200),
            long_fraction(201),
        ];
        for n in -7..=7 {
            for d in 1..=6 {
                numbers.push(ratio(n, d));
            }
        }
        for a in &numbers {
            for b in &numbers {
                assert_eq!(a.cmp_canonical(b), a.cmp_by_key(b), "{a:?} vs {b:?}");
            }
        }
        // By hand: 1/3 (exact) sorts after its float, and -7 before -1/6.
        assert!(ratio(1, 3).cmp_canonical(&Number::float(1.0 / 3.0)).is_gt());
        assert!(ratio(-7, 1).cmp_canonical(&ratio(-1, 6)).is_lt());
        // 2^53 + 1 and 2^53 - 1 are both exact, so their order is exact
        // although the first rounds to 2^53 as a float.
        assert!(ratio(big, 1).cmp_canonical(&ratio(big - 2, 1)).is_gt());
    }

    /// (3^k + 1)/2^k: a fraction of about 2.6 k bits with no common factor.
    fn long_fraction(k: u32) -> Number {
        let num = num_traits::pow(BigInt::from(3), k as usize) + 1;
        let den = num_traits::pow(BigInt::from(2), k as usize);
        Number::Rational(BigRational::new(num, den))
    }

    #[test]
    fn sums_and_products_of_fractions_are_num_rationals_reduced() {
        // The cross-cancelled forms against `num_rational`'s own
        // operators, which reduce by one gcd of the whole result.
        let parts = [
            0i64,
            1,
            -1,
            2,
            3,
            -6,
            12,
            35,
            1 << 40,
            -(1 << 41) * 3,
            999_983,
            2 * 999_983,
        ];
        let mut pool = Vec::new();
        for &n in &parts {
            for &d in &parts {
                if d != 0 {
                    let big = BigInt::from(3).pow(70) * BigInt::from(n);
                    pool.push(BigRational::new(BigInt::from(n), BigInt::from(d)));
                    pool.push(BigRational::new(
                        big,
                        BigInt::from(d) * BigInt::from(2).pow(65),
                    ));
                }
            }
        }
        for a in &pool {
            for b in &pool {
                let (p, s) = (mul_reduced(a, b), add_reduced(a, b));
                assert_eq!(p, a * b, "{a} * {b}");
                assert_eq!(s, a + b, "{a} + {b}");
                // Reduced, as `Hash` needs: the parts themselves agree.
                assert_eq!((p.numer(), p.denom()), ((a * b).numer(), (a * b).denom()));
                assert_eq!((s.numer(), s.denom()), ((a + b).numer(), (a + b).denom()));
            }
        }
    }

    /// Once the budget is spent, sums and products with a long fraction
    /// are not computed (NaN stands in, and the spent budget discards it);
    /// short ones, and any with time left, stay exact.
    #[test]
    fn long_fractions_are_not_combined_after_the_deadline() {
        use crate::budget::{within, Limits};
        use std::time::Duration;
        let (a, b) = (long_fraction(2000), long_fraction(2001));
        let exact = a.mul(&b);
        assert!(exact.is_exact());
        let ((late_product, small), hit) =
            within(Limits::GRADING.with_wall(Duration::ZERO), || {
                std::thread::sleep(Duration::from_millis(2));
                let short = long_fraction(100);
                (
                    (a.mul(&b), a.add(&b), Number::frac(1, 3).mul(&a)),
                    Number::frac(1, 3).mul(&short),
                )
            });
        assert!(hit.is_some());
        let (late_product, late_sum, late_small) = late_product;
        assert!(late_product.to_f64().is_nan() && late_sum.to_f64().is_nan());
        assert!(late_small.to_f64().is_nan(), "one long operand is enough");
        assert!(small.is_exact(), "short operands are exact either way");
        let ((on_time, _), hit) = within(Limits::GRADING, || (a.mul(&b), ()));
        assert!(hit.is_none());
        assert_eq!(on_time, exact);
    }

    fn hash_of(n: &Number) -> u64 {
        let mut h = DefaultHasher::new();
        n.hash(&mut h);
        h.finish()
    }

    /// F(3001)/F(3000), consecutive Fibonacci numbers: the continued
    /// fraction [1; 1, 1, ...] has 3000 terms, the longest for its size.
    /// Hashed on a 64 KiB stack, where one frame per term would overflow.
    #[test]
    fn a_long_continued_fraction_hashes_without_recursion() {
        let worker = std::thread::Builder::new().stack_size(64 << 10).spawn(|| {
            let (mut a, mut b) = (BigInt::one(), BigInt::one());
            for _ in 0..3000 {
                let c = &a + &b;
                a = std::mem::replace(&mut b, c);
            }
            let r = Number::Rational(BigRational::new(b.clone(), a.clone()));
            let same = Number::Rational(BigRational::new(b * 2, a * 2));
            (hash_of(&r), hash_of(&same), r == same)
        });
        let (h1, h2, equal) = worker
            .and_then(|w| w.join().map_err(|_| std::io::ErrorKind::Other.into()))
            .unwrap_or((0, 1, false));
        assert!(equal);
        assert_eq!(h1, h2, "equal values hash alike");
        assert_ne!(hash_of(&Number::int(2)), hash_of(&Number::frac(1, 2)));
        assert_ne!(hash_of(&Number::int(1)), hash_of(&Number::float(1.0)));
    }
}
