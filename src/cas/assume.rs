//! Assumptions on symbols — a small, explicit set: positive, nonnegative,
//! real, integer (`syms m k positive`, `assume(c >= 0)`) — and the sign
//! reasoning the simplifier asks of them.
//!
//! Owns: `Assumptions` and `sign_of`. Symbols are real-valued throughout
//! the kernel (odelab's symbols are physical quantities and times), so
//! "real" is recorded for the user's benefit but never changes an answer.
//! It must not rewrite expressions.

use std::collections::BTreeMap;
use std::rc::Rc;

use super::expr::{Constant, Expr, Func, Node};

/// What is assumed of one symbol.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Facts {
    /// `> 0`.
    pub positive: bool,
    /// `>= 0`.
    pub nonnegative: bool,
    /// Real (always true in the kernel; recorded for display).
    pub real: bool,
    /// An integer.
    pub integer: bool,
}

/// The assumptions in force.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Assumptions {
    facts: BTreeMap<Rc<str>, Facts>,
}

/// What is known of an expression's sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sign {
    /// `> 0`.
    Positive,
    /// `>= 0`.
    Nonnegative,
    /// `< 0`.
    Negative,
    /// `<= 0`.
    Nonpositive,
    /// `= 0`.
    Zero,
    /// Nothing known.
    Unknown,
}

impl Sign {
    fn negate(self) -> Sign {
        match self {
            Sign::Positive => Sign::Negative,
            Sign::Negative => Sign::Positive,
            Sign::Nonnegative => Sign::Nonpositive,
            Sign::Nonpositive => Sign::Nonnegative,
            s => s,
        }
    }

    /// `>= 0`.
    pub fn is_nonnegative(self) -> bool {
        matches!(self, Sign::Positive | Sign::Nonnegative | Sign::Zero)
    }

    /// `> 0`.
    pub fn is_positive(self) -> bool {
        self == Sign::Positive
    }
}

impl Assumptions {
    /// No assumptions.
    pub fn new() -> Assumptions {
        Assumptions::default()
    }

    /// Record facts about a symbol (replacing earlier ones, as MATLAB's
    /// `assume` does; `assumeAlso` would merge).
    pub fn set(&mut self, name: &str, facts: Facts) {
        if facts == Facts::default() {
            self.facts.remove(name);
        } else {
            self.facts.insert(Rc::from(name), facts);
        }
    }

    /// The facts about a symbol.
    pub fn get(&self, name: &str) -> Facts {
        self.facts.get(name).copied().unwrap_or_default()
    }

    /// Every symbol with facts, in name order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, Facts)> {
        self.facts.iter().map(|(k, v)| (&**k, *v))
    }

    /// The sign of `e`: from its value when it is a constant (`sqrt(13) - 5`
    /// is negative), otherwise from the assumptions (`sign_of`).
    pub fn decide_sign(&self, e: &Expr) -> Sign {
        if e.is_zero() {
            return Sign::Zero;
        }
        match e.eval_f64(&|_| None) {
            Some(v) if v.is_nan() => Sign::Unknown,
            Some(v) if v > 0.0 => Sign::Positive,
            Some(v) if v < 0.0 => Sign::Negative,
            Some(_) => Sign::Zero,
            None => self.sign_of(e),
        }
    }

    /// What can be said of the sign of `e`.
    pub fn sign_of(&self, e: &Expr) -> Sign {
        match e.node() {
            Node::Num(n) => {
                if n.is_zero() {
                    Sign::Zero
                } else if n.is_negative() {
                    Sign::Negative
                } else {
                    Sign::Positive
                }
            }
            Node::Const(Constant::Pi | Constant::E) => Sign::Positive,
            Node::Const(Constant::I) => Sign::Unknown,
            Node::Sym(s) => {
                let f = self.get(s);
                if f.positive {
                    Sign::Positive
                } else if f.nonnegative {
                    Sign::Nonnegative
                } else {
                    Sign::Unknown
                }
            }
            Node::Add(terms) => {
                let signs: Vec<Sign> = terms.iter().map(|t| self.sign_of(t)).collect();
                if signs.iter().all(|s| s.is_nonnegative()) {
                    if signs.iter().any(|s| s.is_positive()) {
                        Sign::Positive
                    } else {
                        Sign::Nonnegative
                    }
                } else if signs.iter().all(|s| s.negate().is_nonnegative()) {
                    if signs.contains(&Sign::Negative) {
                        Sign::Negative
                    } else {
                        Sign::Nonpositive
                    }
                } else {
                    Sign::Unknown
                }
            }
            Node::Mul(factors) => {
                let mut sign = Sign::Positive;
                for f in factors {
                    sign = match (sign, self.sign_of(f)) {
                        (_, Sign::Zero) | (Sign::Zero, _) => Sign::Zero,
                        (_, Sign::Unknown) | (Sign::Unknown, _) => return Sign::Unknown,
                        (a, Sign::Positive) => a,
                        (a, Sign::Negative) => a.negate(),
                        (a, Sign::Nonnegative) => weaken(a),
                        (a, Sign::Nonpositive) => weaken(a).negate(),
                    };
                }
                sign
            }
            Node::Pow(b, p) => {
                let even = p
                    .as_number()
                    .and_then(|n| n.as_i64())
                    .is_some_and(|k| k % 2 == 0);
                match self.sign_of(b) {
                    Sign::Positive => Sign::Positive,
                    Sign::Nonnegative => Sign::Nonnegative,
                    _ if even => Sign::Nonnegative,
                    s @ (Sign::Negative | Sign::Nonpositive)
                        if p.as_number().and_then(|n| n.as_i64()).is_some() =>
                    {
                        s
                    }
                    _ => Sign::Unknown,
                }
            }
            Node::Call(Func::Exp | Func::Cosh, _) => Sign::Positive,
            Node::Call(Func::Abs | Func::Heaviside, _) => Sign::Nonnegative,
            _ => Sign::Unknown,
        }
    }
}

fn weaken(s: Sign) -> Sign {
    match s {
        Sign::Positive => Sign::Nonnegative,
        Sign::Negative => Sign::Nonpositive,
        s => s,
    }
}
