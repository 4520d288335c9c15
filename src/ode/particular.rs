//! A particular solution by undetermined coefficients: the forcing split
//! into families `t^d * exp(a*t) * (cos(b*t) | sin(b*t))`, a trial
//! `t^s * (polynomial of degree d) * exp(a*t) * (cos + sin)` for each,
//! multiplied by `t^s` when `a + b·i` is a characteristic root of
//! multiplicity `s` (resonance), and its coefficients from equating like
//! terms — a linear system solved exactly.
//!
//! Owns: the families, the trials and their coefficients. It must not
//! accept a forcing term outside the families: that is an error naming it.

use crate::cas::{self, Expr, Func, Node};

use super::error::{OdeError, OdeResult};
use super::homogeneous::CharRoot;
use super::linear::LinearOde;

/// One family of forcing terms.
#[derive(Debug, Clone, PartialEq)]
pub struct Family {
    /// The exponential rate `a`.
    pub rate: Expr,
    /// The frequency `b` (zero: no trigonometric factor).
    pub frequency: Expr,
    /// Highest power of t.
    pub degree: u32,
    /// The forcing terms of the family.
    pub terms: Vec<Expr>,
    /// The resonance multiplicity `s` (set by `trial`).
    pub resonance: u32,
}

/// How one forcing term is built: (rate, frequency, degree).
fn shape_of(term: &Expr, t: &str) -> OdeResult<(Expr, Expr, u32)> {
    let unsupported = || OdeError::UnsupportedForcing { term: term.clone() };
    let factors = match term.node() {
        Node::Mul(f) => f.clone(),
        _ => vec![term.clone()],
    };
    let mut rate = Expr::int(0);
    let mut frequency = Expr::int(0);
    let mut degree = 0u32;
    let mut trig = false;
    // The coefficient of t in a linear argument u = c*t.
    let linear = |u: &Expr| -> Option<Expr> {
        let c = cas::differentiate(u, t);
        let rest = cas::normal(&u.minus(&c.times(&Expr::sym(t))));
        (c.free_of(t) && rest.is_zero()).then_some(c)
    };
    for f in &factors {
        if f.free_of(t) {
            continue;
        }
        let (b, p) = f.split_power();
        match b.node() {
            Node::Sym(s) if &**s == t => {
                let k = p
                    .as_number()
                    .and_then(|n| n.as_i64())
                    .filter(|k| (0..=64).contains(k));
                degree += k.ok_or_else(unsupported)? as u32;
            }
            Node::Call(Func::Exp, a) if p.is_int(1) => {
                rate = rate.plus(&linear(&a[0]).ok_or_else(unsupported)?);
            }
            Node::Call(Func::Sin | Func::Cos, a) if p.is_int(1) && !trig => {
                frequency = linear(&a[0]).ok_or_else(unsupported)?;
                trig = true;
            }
            _ => return Err(unsupported()),
        }
    }
    Ok((cas::normal(&rate), cas::normal(&frequency), degree))
}

/// The forcing's terms grouped into families.
pub fn families(forcing: &Expr, t: &str) -> OdeResult<Vec<Family>> {
    let expanded = exp_powers(&cas::linearize_trig(&hyperbolic_as_exp(forcing))?, t);
    let terms = match expanded.node() {
        Node::Add(v) => v.clone(),
        _ if expanded.is_zero() => Vec::new(),
        _ => vec![expanded.clone()],
    };
    let mut out: Vec<Family> = Vec::new();
    for term in terms {
        let (rate, mut frequency, degree) = shape_of(&term, t)?;
        // cos(-b t) = cos(b t), sin(-b t) = -sin(b t): one family for ±b.
        if frequency.eval_f64(&|_| None).is_some_and(|v| v < 0.0) {
            frequency = frequency.negate();
        }
        match out
            .iter_mut()
            .find(|f| f.rate == rate && f.frequency == frequency)
        {
            Some(f) => {
                f.degree = f.degree.max(degree);
                f.terms.push(term);
            }
            None => out.push(Family {
                rate,
                frequency,
                degree,
                terms: vec![term],
                resonance: 0,
            }),
        }
    }
    Ok(out)
}

/// `exp(u)^k = exp(k*u)` for integer `k`, and `exp(a)*exp(b) = exp(a +
/// b)`: `exp(-t)*sinh(t)` expands to `exp(t)*exp(-t)/2 - exp(-t)^2/2`,
/// which is `1/2 - exp(-2*t)/2`.
fn exp_powers(e: &Expr, t: &str) -> Expr {
    // The argument of `f` as a power of exp: exp(u)^k is (k*u).
    let exponent = |f: &Expr| -> Option<Expr> {
        let (b, k) = f.split_power();
        k.as_number().and_then(|n| n.as_i64())?;
        match b.node() {
            Node::Call(Func::Exp, u) if u.len() == 1 => Some(k.times(&u[0])),
            _ => None,
        }
    };
    // exp(u) as exp(the part of u free of t) times exp(the rest), as the
    // families want it: exp(x - 1) is exp(-1)*exp(x).
    let split = |u: Expr| -> Vec<Expr> {
        let u = cas::expand(&u).unwrap_or(u);
        let terms = match u.node() {
            Node::Add(ts) => ts.clone(),
            _ => vec![u.clone()],
        };
        let (free, rest): (Vec<Expr>, Vec<Expr>) = terms.into_iter().partition(|x| x.free_of(t));
        vec![
            Expr::call(Func::Exp, vec![Expr::add(free)]),
            Expr::call(Func::Exp, vec![Expr::add(rest)]),
        ]
    };
    e.map_bottom_up(&mut |x| match x.node() {
        Node::Pow(..) => exponent(&x).map_or(x, |u| Expr::mul(split(u))),
        // exp(a)*exp(b) = exp(a + b): exp(t)*exp(-t) is 1.
        Node::Mul(fs) if fs.iter().filter(|f| exponent(f).is_some()).count() > 1 => {
            let (exps, rest): (Vec<&Expr>, Vec<&Expr>) =
                fs.iter().partition(|f| exponent(f).is_some());
            let sum = Expr::add(exps.iter().filter_map(|f| exponent(f)).collect());
            let mut out: Vec<Expr> = rest.into_iter().cloned().collect();
            out.extend(split(sum));
            Expr::mul(out)
        }
        _ => x,
    })
}

/// `sinh(u) = (exp(u) - exp(-u))/2`, `cosh(u) = (exp(u) + exp(-u))/2`: a
/// hyperbolic forcing is two exponential families.
fn hyperbolic_as_exp(e: &Expr) -> Expr {
    e.map_bottom_up(&mut |x| match x.node() {
        Node::Call(f @ (Func::Sinh | Func::Cosh), u) if u.len() == 1 => {
            let up = Expr::call(Func::Exp, vec![u[0].clone()]);
            let down = Expr::call(Func::Exp, vec![u[0].negate()]);
            let sum = if *f == Func::Sinh {
                up.minus(&down)
            } else {
                up.plus(&down)
            };
            sum.divide(&Expr::int(2))
        }
        _ => x,
    })
}

/// The multiplicity of `rate + frequency*i` among the roots.
/// How often the forcing's rate + i·frequency is a characteristic root.
/// Equal under the assumptions counts: with `k, m > 0`, the forcing
/// frequency `sqrt(k/m)` is the root `sqrt(k)/sqrt(m)`.
fn multiplicity(roots: &[CharRoot], rate: &Expr, frequency: &Expr, a: &cas::Assumptions) -> u32 {
    let same = |x: &Expr, y: &Expr| {
        let d = cas::normal(&x.minus(y));
        d.is_zero() || cas::simplify(&d, a).is_zero()
    };
    roots
        .iter()
        .find(|r| same(&r.re, rate) && same(&r.im, frequency))
        .map_or(0, |r| r.multiplicity)
}

/// A particular solution for one family, with the trial used.
pub fn solve_family(
    ode: &LinearOde,
    roots: &[CharRoot],
    family: &mut Family,
    a: &cas::Assumptions,
) -> OdeResult<(Expr, Expr)> {
    family.resonance = multiplicity(roots, &family.rate, &family.frequency, a);
    let (trial, unknowns) = trial_terms(
        &ode.var,
        &family.rate,
        &family.frequency,
        family.resonance..=family.resonance + family.degree,
        "odelab_",
    );
    // Like terms in t must cancel: one equation per distinct t-dependence.
    let residual = ode.apply(&trial)?.minus(&Expr::add(family.terms.clone()));
    let equations = coefficient_equations(&residual, &ode.var)?;
    let names: Vec<&str> = unknowns.iter().map(String::as_str).collect();
    let values = cas::solve_linear(&equations, &names).map_err(|e| match e {
        cas::CasError::Singular(_) => OdeError::UnsupportedForcing {
            term: Expr::add(family.terms.clone()),
        },
        other => OdeError::Cas(other),
    })?;
    let pairs: Vec<(&str, Expr)> = names.iter().copied().zip(values).collect();
    Ok((trial.clone(), cas::substitute(&trial, &pairs)))
}

/// One equation per distinct dependence on `var` in `residual` (expanded):
/// the coefficients of independent functions of `var` must each vanish.
pub(crate) fn coefficient_equations(residual: &Expr, var: &str) -> OdeResult<Vec<Expr>> {
    let expanded = cas::expand(residual)?;
    let terms = match expanded.node() {
        Node::Add(v) => v.clone(),
        _ if expanded.is_zero() => Vec::new(),
        _ => vec![expanded.clone()],
    };
    let mut groups: Vec<(Expr, Vec<Expr>)> = Vec::new();
    for term in terms {
        let factors = match term.node() {
            Node::Mul(f) => f.clone(),
            _ => vec![term.clone()],
        };
        let (dep, free): (Vec<Expr>, Vec<Expr>) =
            factors.into_iter().partition(|f| !f.free_of(var));
        let key = Expr::mul(dep);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some(g) => g.1.push(Expr::mul(free)),
            None => groups.push((key, vec![Expr::mul(free)])),
        }
    }
    Ok(groups.into_iter().map(|(_, c)| Expr::add(c)).collect())
}

/// `Σ_k (A_k cos(w t) + B_k sin(w t)) t^k e^(a t)` over the powers `k`
/// (only the `A_k` terms when `w = 0`), with the unknown coefficients
/// named `{prefix}A{k}`, `{prefix}B{k}`: the trial of undetermined
/// coefficients, for one equation or one component of a system.
pub(crate) fn trial_terms(
    var: &str,
    rate: &Expr,
    frequency: &Expr,
    powers: std::ops::RangeInclusive<u32>,
    prefix: &str,
) -> (Expr, Vec<String>) {
    let t = Expr::sym(var);
    let growth = if rate.is_zero() {
        Expr::int(1)
    } else {
        Expr::call(Func::Exp, vec![rate.times(&t)])
    };
    let w = frequency.times(&t);
    let mut names = Vec::new();
    let mut parts = Vec::new();
    for k in powers {
        let base = Expr::pow(t.clone(), Expr::int(i64::from(k))).times(&growth);
        let a = format!("{prefix}A{k}");
        if frequency.is_zero() {
            parts.push(Expr::sym(&a).times(&base));
            names.push(a);
        } else {
            let b = format!("{prefix}B{k}");
            parts.push(
                Expr::sym(&a)
                    .times(&base)
                    .times(&Expr::call(Func::Cos, vec![w.clone()])),
            );
            parts.push(
                Expr::sym(&b)
                    .times(&base)
                    .times(&Expr::call(Func::Sin, vec![w.clone()])),
            );
            names.push(a);
            names.push(b);
        }
    }
    (Expr::add(parts), names)
}
