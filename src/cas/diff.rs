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
    if crate::budget::expired_now_and_then() {
        return Expr::num(super::number::Number::float(f64::NAN));
    }
    match e.node() {
        Node::Num(_) | Node::Const(_) => Expr::int(0),
        Node::Sym(s) => Expr::int(i64::from(&**s == x)),
        Node::Add(terms) => Expr::add(terms.iter().map(|t| differentiate(t, x)).collect()),
        Node::Mul(factors) => {
            // (f g h)' = f' g h + f g' h + f g h'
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
/// every order) or the budget runs out.
pub fn differentiate_n_bounded(e: &Expr, x: &str, n: u32) -> CasResult<Expr> {
    let limit = crate::budget::limits().nodes;
    let mut d = e.clone();
    for _ in 0..n {
        if d.is_zero() {
            break;
        }
        d = differentiate(&d, x);
        if !d.size_within(limit) {
            return Err(CasError::TooManyNodes {
                what: "the derivative",
                limit,
            });
        }
        if crate::budget::expired() {
            return Err(CasError::OutOfTime);
        }
    }
    Ok(d)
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
