//! Products of sines and cosines turned into sums (the product-to-sum
//! formulas): `sin(a)*cos(b) = (sin(a + b) + sin(a - b))/2`,
//! `cos(a)*cos(b) = (cos(a - b) + cos(a + b))/2`,
//! `sin(a)*sin(b) = (cos(a - b) - cos(a + b))/2`, powers as repeated
//! products (`sin(t)^2 = 1/2 - cos(2*t)/2`) — so a forcing such as
//! `sin(t)^2` becomes terms undetermined coefficients can take.
//!
//! Owns: `linearize_trig`. It must not touch other functions.

use super::error::{CasError, CasResult};
use super::expand::expand;
use super::expr::{Expr, Func, Node};

/// `e` expanded, with every product of sines and cosines rewritten as a
/// sum of single sines and cosines.
///
/// Each term's trig factors are multiplied into a running sum of single
/// sines and cosines, one factor at a time, by the product-to-sum
/// formulas, with equal frequencies merged at every step. The sum holds at
/// most one entry per distinct argument, so `cos(t)*cos(2*t)*…*cos(29*t)`
/// takes 29 small steps (at most 436 frequencies); pairing the first two
/// factors and expanding the whole again, as this did before, doubled the
/// terms at each round and ran for minutes.
pub fn linearize_trig(e: &Expr) -> CasResult<Expr> {
    let expanded = expand(e)?;
    let terms = match expanded.node() {
        Node::Add(t) => t.clone(),
        _ => vec![expanded.clone()],
    };
    let mut out = Vec::with_capacity(terms.len());
    for t in &terms {
        out.push(linearize_term(t)?);
    }
    expand(&Expr::add(out))
}

/// One term of an expanded sum: its trig factors as a sum of single sines
/// and cosines, times the other factors.
fn linearize_term(t: &Expr) -> CasResult<Expr> {
    let (trig, rest) = trig_factors(t);
    if trig.len() < 2 {
        return Ok(t.clone());
    }
    let limit = crate::budget::limits().terms;
    // c·f(u) for each entry (is_sin, u) → c, in first-seen order.
    let mut sum = Waves::default();
    sum.add(false, Expr::int(0), Expr::int(1));
    for (s2, b) in trig {
        if crate::budget::expired() {
            return Err(CasError::OutOfTime);
        }
        let mut next = Waves::default();
        for (s1, a, c) in sum.entries {
            let half = c.times(&Expr::frac(1, 2));
            // sin a cos b = (sin(a + b) + sin(a - b))/2
            // cos a sin b = (sin(a + b) - sin(a - b))/2
            // cos a cos b = (cos(a + b) + cos(a - b))/2
            // sin a sin b = (-cos(a + b) + cos(a - b))/2
            let (is_sin, sum_sign, difference_sign) = match (s1, s2) {
                (true, false) => (true, 1, 1),
                (false, true) => (true, 1, -1),
                (false, false) => (false, 1, 1),
                (true, true) => (false, -1, 1),
            };
            let signed = |sign: i64| half.times(&Expr::int(sign));
            next.add(is_sin, a.minus(&b), signed(difference_sign));
            next.add(is_sin, a.plus(&b), signed(sum_sign));
        }
        next.entries.retain(|(_, _, c)| !c.is_zero());
        if next.entries.len() > limit {
            return Err(CasError::TooLarge {
                what: "the product of sines and cosines as a sum",
                limit,
            });
        }
        sum = next;
    }
    let waves = sum.entries.into_iter().map(|(is_sin, u, c)| {
        let f = if is_sin { Func::Sin } else { Func::Cos };
        c.times(&Expr::call(f, vec![u]))
    });
    let mut factors = rest;
    factors.push(Expr::add(waves.collect()));
    Ok(Expr::mul(factors))
}

/// A sum of single sines and cosines, c·sin(u) or c·cos(u), one entry per
/// function and argument (taken with a nonnegative lead: cos(-u) = cos(u),
/// sin(-u) = -sin(u), sin(0) = 0).
#[derive(Default)]
struct Waves {
    entries: Vec<(bool, Expr, Expr)>,
    index: std::collections::HashMap<(bool, Expr), usize>,
}

impl Waves {
    fn add(&mut self, is_sin: bool, u: Expr, c: Expr) {
        let (u, c) = if u.leads_negative() {
            let c = if is_sin { c.negate() } else { c };
            (u.negate(), c)
        } else {
            (u, c)
        };
        if is_sin && u.is_zero() {
            return;
        }
        match self.index.get(&(is_sin, u.clone())) {
            Some(&k) => self.entries[k].2 = self.entries[k].2.plus(&c),
            None => {
                self.index.insert((is_sin, u.clone()), self.entries.len());
                self.entries.push((is_sin, u, c));
            }
        }
    }
}

/// A trig factor: (is_sin, argument), once per unit of a power.
fn trig_factors(t: &Expr) -> (Vec<(bool, Expr)>, Vec<Expr>) {
    let factors = match t.node() {
        Node::Mul(f) => f.clone(),
        _ => vec![t.clone()],
    };
    let mut trig = Vec::new();
    let mut rest = Vec::new();
    for f in factors {
        let (b, p) = f.split_power();
        let n = p
            .as_number()
            .and_then(|n| n.as_i64())
            .filter(|n| (1..=64).contains(n));
        match (b.node(), n) {
            (Node::Call(g @ (Func::Sin | Func::Cos), a), Some(n)) if a.len() == 1 => {
                for _ in 0..n {
                    trig.push((*g == Func::Sin, a[0].clone()));
                }
            }
            _ => rest.push(f),
        }
    }
    (trig, rest)
}
