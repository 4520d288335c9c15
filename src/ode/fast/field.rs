//! The fast path's numbers: rationals with machine-integer parts (`Rat`)
//! and the quadratic field Q(√d) over them (`Q`, `Field`).
//!
//! Owns: exact arithmetic that never allocates, and that reports an
//! overflow as `None` instead of wrapping: the fast path then declines and
//! the general path, on big rationals, decides (the seeds' numbers have a
//! few digits; a part past 2^63 is far outside anything a student types).
//! It must not know about ODEs; its only link to expressions is reading a
//! number of the field from one (`Field::of`) and writing one back.

use std::cmp::Ordering;

use num_rational::BigRational;
use num_traits::ToPrimitive;

use crate::cas::{Expr, Node, Number};

/// `n/d` in lowest terms, `d > 0`, `|n| ≤ i64::MAX` (so that negation
/// cannot overflow).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Rat {
    n: i64,
    d: i64,
}

fn gcd(mut a: u128, mut b: u128) -> u128 {
    // Machine words when both fit (almost always): 128-bit division is a
    // library call.
    if let (Ok(x), Ok(y)) = (u64::try_from(a), u64::try_from(b)) {
        return u128::from(gcd_u64(x, y));
    }
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// Binary gcd; `gcd(0, b) = b`.
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 {
        return b;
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

impl Rat {
    pub(super) const ZERO: Rat = Rat { n: 0, d: 1 };
    pub(super) const ONE: Rat = Rat { n: 1, d: 1 };

    /// An integer (`i64::MIN`, which no caller passes, taken as
    /// `-i64::MAX` to keep negation exact).
    pub(super) fn int(n: i64) -> Rat {
        Rat {
            n: n.max(-i64::MAX),
            d: 1,
        }
    }

    /// `n/d` reduced, or `None` when `d = 0` or a part does not fit.
    fn new(n: i128, d: i128) -> Option<Rat> {
        if d == 0 {
            return None;
        }
        // An integer (most values): nothing to reduce.
        if d == 1 {
            let n = i64::try_from(n).ok().filter(|n| *n != i64::MIN)?;
            return Some(Rat { n, d: 1 });
        }
        let g = gcd(n.unsigned_abs(), d.unsigned_abs()).max(1);
        // g ≤ |d| < 2^127, so it converts back.
        let g = i128::try_from(g).ok()?;
        let (mut n, mut d) = match (i64::try_from(n), i64::try_from(d), i64::try_from(g)) {
            // (Word division where it suffices; i64::MIN / -1 cannot occur
            // as g > 0.)
            (Ok(n), Ok(d), Ok(g)) => (i128::from(n / g), i128::from(d / g)),
            _ => (n / g, d / g),
        };
        if d < 0 {
            (n, d) = (-n, -d);
        }
        let n = i64::try_from(n).ok().filter(|n| *n != i64::MIN)?;
        Some(Rat {
            n,
            d: i64::try_from(d).ok()?,
        })
    }

    /// A big rational that fits.
    pub(super) fn from_big(r: &BigRational) -> Option<Rat> {
        Rat::new(
            i128::from(r.numer().to_i64()?),
            i128::from(r.denom().to_i64()?),
        )
    }

    pub(super) fn is_zero(self) -> bool {
        self.n == 0
    }

    pub(super) fn is_integer(self) -> bool {
        self.d == 1
    }

    /// The numerator, for an integer.
    pub(super) fn numer(self) -> i64 {
        self.n
    }

    /// The sign, as the order against 0.
    pub(super) fn signum(self) -> Ordering {
        self.n.cmp(&0)
    }

    pub(super) fn neg(self) -> Rat {
        Rat {
            n: -self.n,
            d: self.d,
        }
    }

    pub(super) fn add(self, o: Rat) -> Option<Rat> {
        if o.n == 0 {
            return Some(self);
        }
        if self.n == 0 {
            return Some(o);
        }
        if self.d == o.d {
            // (Integers, mostly: then nothing is left to reduce.)
            return Rat::new(i128::from(self.n) + i128::from(o.n), i128::from(self.d));
        }
        let (a, b, c, d) = (
            i128::from(self.n),
            i128::from(self.d),
            i128::from(o.n),
            i128::from(o.d),
        );
        // |a·d|, |c·b| < 2^126: the sum fits.
        Rat::new(a * d + c * b, b * d)
    }

    pub(super) fn sub(self, o: Rat) -> Option<Rat> {
        self.add(o.neg())
    }

    pub(super) fn mul(self, o: Rat) -> Option<Rat> {
        if self.n == 0 || o.n == 0 {
            return Some(Rat::ZERO);
        }
        if self == Rat::ONE {
            return Some(o);
        }
        if o == Rat::ONE {
            return Some(self);
        }
        if self.d == 1 && o.d == 1 {
            let n = self.n.checked_mul(o.n).filter(|n| *n != i64::MIN)?;
            return Some(Rat { n, d: 1 });
        }
        Rat::new(
            i128::from(self.n) * i128::from(o.n),
            i128::from(self.d) * i128::from(o.d),
        )
    }

    pub(super) fn div(self, o: Rat) -> Option<Rat> {
        Rat::new(
            i128::from(self.n) * i128::from(o.d),
            i128::from(self.d) * i128::from(o.n),
        )
    }

    /// The exact order (the cross products fit in an `i128`).
    pub(super) fn cmp(self, o: Rat) -> Ordering {
        (i128::from(self.n) * i128::from(o.d)).cmp(&(i128::from(o.n) * i128::from(self.d)))
    }

    /// The same number in the algebra.
    pub(super) fn to_number(self) -> Number {
        Number::frac(self.n, self.d)
    }

    /// The same number as an expression.
    pub(super) fn to_expr(self) -> Expr {
        if self.d == 1 {
            Expr::int(self.n)
        } else {
            Expr::num(self.to_number())
        }
    }
}

/// `a + b·√d` in the problem's field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Q {
    pub(super) a: Rat,
    pub(super) b: Rat,
}

impl Q {
    pub(super) const ZERO: Q = Q {
        a: Rat::ZERO,
        b: Rat::ZERO,
    };
    pub(super) const ONE: Q = Q {
        a: Rat::ONE,
        b: Rat::ZERO,
    };

    pub(super) fn rational(a: Rat) -> Q {
        Q { a, b: Rat::ZERO }
    }

    pub(super) fn int(n: i64) -> Q {
        Q::rational(Rat::int(n))
    }

    pub(super) fn is_zero(self) -> bool {
        self.a.is_zero() && self.b.is_zero()
    }

    pub(super) fn add(self, o: Q) -> Option<Q> {
        Some(Q {
            a: self.a.add(o.a)?,
            b: self.b.add(o.b)?,
        })
    }

    pub(super) fn neg(self) -> Q {
        Q {
            a: self.a.neg(),
            b: self.b.neg(),
        }
    }

    pub(super) fn sub(self, o: Q) -> Option<Q> {
        self.add(o.neg())
    }
}

/// Q(√d), `d` a square-free integer above 1 fixed by the first surd met
/// (until then, the rationals).
#[derive(Default)]
pub(super) struct Field {
    d: Option<i64>,
    /// `√d` as an expression, built once.
    surd: Option<Expr>,
}

impl Field {
    fn d(&self) -> Rat {
        Rat::int(self.d.unwrap_or(1))
    }

    pub(super) fn mul(&self, x: Q, y: Q) -> Option<Q> {
        if y.b.is_zero() && x.b.is_zero() {
            return Some(Q::rational(x.a.mul(y.a)?));
        }
        Some(Q {
            a: x.a.mul(y.a)?.add(self.d().mul(x.b)?.mul(y.b)?)?,
            b: x.a.mul(y.b)?.add(x.b.mul(y.a)?)?,
        })
    }

    /// `1/x = (a - b√d)/(a² - d·b²)`; the norm is non-zero for `x ≠ 0`
    /// because √d is irrational.
    pub(super) fn inv(&self, x: Q) -> Option<Q> {
        let norm = x.a.mul(x.a)?.sub(self.d().mul(x.b)?.mul(x.b)?)?;
        if norm.is_zero() {
            return None;
        }
        Some(Q {
            a: x.a.div(norm)?,
            b: x.b.neg().div(norm)?,
        })
    }

    pub(super) fn div(&self, x: Q, y: Q) -> Option<Q> {
        if y.b.is_zero() && x.b.is_zero() {
            return Some(Q::rational(x.a.div(y.a)?));
        }
        self.mul(x, self.inv(y)?)
    }

    /// The sign of `a + b√d`, exactly (`None` on an overflow).
    pub(super) fn sign(&self, x: Q) -> Option<Ordering> {
        let (sa, sb) = (x.a.signum(), x.b.signum());
        if sb == Ordering::Equal || sa == sb {
            return Some(if sa == Ordering::Equal { sb } else { sa });
        }
        if sa == Ordering::Equal {
            return Some(sb);
        }
        // Opposite signs: whichever of a² and d·b² is larger wins.
        let by_a = x.a.mul(x.a)?.cmp(self.d().mul(x.b)?.mul(x.b)?);
        Some(match by_a {
            Ordering::Greater => sa,
            Ordering::Less => sb,
            Ordering::Equal => Ordering::Equal,
        })
    }

    /// `√n` for a square-free integer `n > 1`: fixes the field's surd, or
    /// declines a second one.
    fn surd(&mut self, n: i64) -> Option<Q> {
        match self.d {
            Some(d) if d != n => return None,
            Some(_) => {}
            None => {
                self.d = Some(n);
                self.surd = Some(Expr::pow(Expr::int(n), Expr::frac(1, 2)));
            }
        }
        Some(Q {
            a: Rat::ZERO,
            b: Rat::ONE,
        })
    }

    /// A number of the field written as an expression (`3/2`,
    /// `-15/26*sqrt(13) - 3/2`).
    pub(super) fn of(&mut self, e: &Expr) -> Option<Q> {
        match e.node() {
            Node::Num(n) => n.as_rational().and_then(Rat::from_big).map(Q::rational),
            Node::Pow(b, x) if x == &Expr::frac(1, 2) => {
                let r = Rat::from_big(b.as_number()?.as_rational()?)?;
                if !r.is_integer() || r.numer() <= 1 {
                    return None;
                }
                self.surd(r.numer())
            }
            Node::Mul(fs) => {
                let mut out = Q::ONE;
                for f in fs {
                    let v = self.of(f)?;
                    out = self.mul(out, v)?;
                }
                Some(out)
            }
            Node::Add(ts) => {
                let mut out = Q::ZERO;
                for t in ts {
                    out = out.add(self.of(t)?)?;
                }
                Some(out)
            }
            _ => None,
        }
    }

    /// `√r` for a rational `r ≥ 0`, reduced by the algebra kernel
    /// (`√12 = 2√3`), if it lies in the field.
    pub(super) fn sqrt(&mut self, r: Rat) -> Option<Q> {
        let root = Expr::pow(Expr::num(r.to_number()), Expr::frac(1, 2));
        self.of(&root)
    }

    /// `√d` as an expression (`None` in the rationals).
    pub(super) fn surd_expr(&self) -> Option<Expr> {
        self.surd.clone()
    }

    /// `x` as an expression.
    pub(super) fn to_expr(&self, x: Q) -> Expr {
        let a = x.a.to_expr();
        if x.b.is_zero() {
            return a;
        }
        let b = x.b.to_expr();
        match self.surd_expr() {
            Some(surd) => a.plus(&b.times(&surd)),
            // (No surd was met, so b is 0; written out all the same.)
            None => a.plus(&b),
        }
    }
}
