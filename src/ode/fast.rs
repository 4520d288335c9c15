//! The fast exact path for numeric equations of order one and two. When
//! every number in the equation, its forcing and its conditions lies in one
//! quadratic field Q(√d) — as in every seed problem (`16`, `8*sqrt(3)`,
//! `36`, conditions at 0) — the characteristic roots, the undetermined
//! coefficients, the constants and the check by substitution are done in
//! that field's exact arithmetic (pairs of rationals `a + b√d`) on
//! exponential polynomials `Σ c·t^k·exp(α·t)·{1, cos(β·t), sin(β·t)}`, whose
//! derivatives are again such sums. The general path builds and normalises
//! expressions at every stage instead, which is where almost all of its
//! time goes; the method is the same (Boyce & DiPrima, *Elementary
//! Differential Equations*, §3.5 and §4.3: characteristic roots, then
//! undetermined coefficients with the factor t^s at resonance).
//!
//! Owns: the field, the exponential polynomials and `solve`. It must give
//! the same answer and the same steps as the general path (the tests hold
//! the two together), and it declines (`None`) — never fails — on anything
//! outside its scope: a parameter, a second surd, a condition away from 0,
//! some conditions but fewer than the order, an equation of order three
//! or more.
//! The general path then decides, errors included.

mod field;

use std::cmp::Ordering;

use crate::cas::{Assumptions, Expr, Func, Node};

use super::classify::classify;
use super::explain;
use super::homogeneous::{basis, CharRoot};
use super::linear::LinearOde;
use super::particular::trial_terms;
use super::solve::{constant_names, presented, Problem, Solution};
use field::{Field, Rat, Q};

/// The oscillating factor of a term.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Wave {
    One,
    Cos,
    Sin,
}

/// `c · t^k · exp(rate·t) · wave(freq·t)`.
#[derive(Debug, Clone, Copy)]
struct Term {
    c: Q,
    k: u32,
    rate: Q,
    freq: Q,
    wave: Wave,
}

impl Term {
    fn same_shape(&self, o: &Term) -> bool {
        self.k == o.k && self.wave == o.wave && self.rate == o.rate && self.freq == o.freq
    }

    fn with(&self, c: Q, k: u32, wave: Wave) -> Term {
        Term {
            c,
            k,
            wave,
            ..*self
        }
    }
}

/// A sum of terms of distinct shapes, none zero.
type ExpPoly = Vec<Term>;

fn push(p: &mut ExpPoly, t: Term) -> Option<()> {
    if t.c.is_zero() {
        return Some(());
    }
    match p.iter().position(|u| u.same_shape(&t)) {
        Some(i) => {
            p[i].c = p[i].c.add(t.c)?;
            if p[i].c.is_zero() {
                p.remove(i);
            }
        }
        None => p.push(t),
    }
    Some(())
}

fn derivative(f: &Field, p: &ExpPoly) -> Option<ExpPoly> {
    let mut out = Vec::with_capacity(2 * p.len());
    for t in p {
        if t.k > 0 {
            let c = f.mul(t.c, Q::int(i64::from(t.k)))?;
            push(&mut out, t.with(c, t.k - 1, t.wave))?;
        }
        if !t.rate.is_zero() {
            push(&mut out, t.with(f.mul(t.c, t.rate)?, t.k, t.wave))?;
        }
        match t.wave {
            Wave::One => {}
            Wave::Cos => push(&mut out, t.with(f.mul(t.c, t.freq)?.neg(), t.k, Wave::Sin))?,
            Wave::Sin => push(&mut out, t.with(f.mul(t.c, t.freq)?, t.k, Wave::Cos))?,
        }
    }
    Some(out)
}

/// `L[y] = Σ coeffs[j] · y^(j)`.
fn apply(f: &Field, coeffs: &[Q], y: &ExpPoly) -> Option<ExpPoly> {
    let mut out = Vec::new();
    let mut d = y.clone();
    for (j, a) in coeffs.iter().enumerate() {
        if j > 0 {
            d = derivative(f, &d)?;
        }
        for t in &d {
            push(&mut out, t.with(f.mul(*a, t.c)?, t.k, t.wave))?;
        }
    }
    Some(out)
}

fn sum(f: &Field, parts: &[(Q, &ExpPoly)]) -> Option<ExpPoly> {
    let mut out = Vec::new();
    for (c, p) in parts {
        for t in *p {
            push(&mut out, t.with(f.mul(*c, t.c)?, t.k, t.wave))?;
        }
    }
    Some(out)
}

/// The `j`-th derivative at 0 (`exp(0) = cos(0) = 1`, `sin(0) = 0`).
fn at_zero(f: &Field, p: &ExpPoly, j: u32) -> Option<Q> {
    let mut d = p.clone();
    for _ in 0..j {
        d = derivative(f, &d)?;
    }
    d.iter()
        .filter(|t| t.k == 0 && t.wave != Wave::Sin)
        .try_fold(Q::ZERO, |acc, t| acc.add(t.c))
}

/// `u`'s coefficient when `u = c·t`.
fn linear_in(f: &mut Field, u: &Expr, var: &str) -> Option<Q> {
    match u.node() {
        Node::Sym(s) if &**s == var => Some(Q::ONE),
        Node::Mul(fs) => {
            let mut c = Q::ONE;
            let mut seen = false;
            for x in fs {
                match x.node() {
                    Node::Sym(s) if &**s == var && !seen => seen = true,
                    _ => {
                        let v = f.of(x)?;
                        c = f.mul(c, v)?;
                    }
                }
            }
            seen.then_some(c)
        }
        _ => None,
    }
}

/// An expression in `var` as an exponential polynomial over the field.
fn exp_poly(f: &mut Field, e: &Expr, var: &str) -> Option<ExpPoly> {
    let terms = match e.node() {
        Node::Add(ts) => ts.as_slice(),
        _ if e.is_zero() => &[],
        _ => std::slice::from_ref(e),
    };
    let mut out = Vec::new();
    for term in terms {
        let factors = match term.node() {
            Node::Mul(fs) => fs.as_slice(),
            _ => std::slice::from_ref(term),
        };
        let mut t = Term {
            c: Q::ONE,
            k: 0,
            rate: Q::ZERO,
            freq: Q::ZERO,
            wave: Wave::One,
        };
        for x in factors {
            match x.node() {
                Node::Sym(s) if &**s == var => t.k += 1,
                Node::Pow(b, p) if matches!(b.node(), Node::Sym(s) if &**s == var) => {
                    let k = p.as_number()?.as_i64().filter(|k| (1..=64).contains(k))?;
                    t.k += k as u32;
                }
                Node::Call(Func::Exp, u) if u.len() == 1 => {
                    let r = linear_in(f, &u[0], var)?;
                    t.rate = t.rate.add(r)?;
                }
                Node::Call(g @ (Func::Cos | Func::Sin), u)
                    if u.len() == 1 && t.wave == Wave::One =>
                {
                    t.freq = linear_in(f, &u[0], var)?;
                    t.wave = if *g == Func::Cos {
                        Wave::Cos
                    } else {
                        Wave::Sin
                    };
                }
                _ => {
                    let v = f.of(x)?;
                    t.c = f.mul(t.c, v)?;
                }
            }
        }
        // cos(-b t) = cos(b t), sin(-b t) = -sin(b t).
        if t.wave != Wave::One && f.sign(t.freq)? == Ordering::Less {
            t.freq = t.freq.neg();
            if t.wave == Wave::Sin {
                t.c = t.c.neg();
            }
        }
        push(&mut out, t)?;
    }
    Some(out)
}

/// `Σ c·t^k·exp(rate·t)·wave(freq·t)` as an expression.
fn to_expr(f: &Field, p: &ExpPoly, var: &str) -> Expr {
    let t = Expr::sym(var);
    Expr::add(
        p.iter()
            .map(|u| {
                // One product of all the factors (what multiplying them in
                // turn gives, in canonical form, without the steps between).
                let mut factors = vec![
                    f.to_expr(u.c),
                    Expr::pow(t.clone(), Expr::int(i64::from(u.k))),
                ];
                if !u.rate.is_zero() {
                    factors.push(Expr::call(Func::Exp, vec![f.to_expr(u.rate).times(&t)]));
                }
                let wave = match u.wave {
                    Wave::One => None,
                    Wave::Cos => Some(Func::Cos),
                    Wave::Sin => Some(Func::Sin),
                };
                if let Some(g) = wave {
                    factors.push(Expr::call(g, vec![f.to_expr(u.freq).times(&t)]));
                }
                Expr::mul(factors)
            })
            .collect(),
    )
}

/// A characteristic root: real with its multiplicity, or a pair
/// `re ± im·i` with `im > 0`.
enum Root {
    Real(Q, u32),
    Pair(Q, Q),
}

fn roots(f: &mut Field, a: &[Q]) -> Option<Vec<Root>> {
    match a {
        [a0, a1] => Some(vec![Root::Real(f.div(a0.neg(), *a1)?, 1)]),
        [a0, a1, a2] => {
            let disc = f.mul(*a1, *a1)?.sub(f.mul(Q::int(4), f.mul(*a0, *a2)?)?)?;
            if !disc.b.is_zero() {
                return None;
            }
            let two_a2 = f.mul(Q::int(2), *a2)?;
            let re = f.div(a1.neg(), two_a2)?;
            match disc.a.signum() {
                Ordering::Equal => Some(vec![Root::Real(re, 2)]),
                Ordering::Greater => {
                    let root = f.sqrt(disc.a)?;
                    let s = f.div(root, two_a2)?;
                    let (r1, r2) = (re.sub(s)?, re.add(s)?);
                    Some(if f.sign(r2.sub(r1)?)? == Ordering::Less {
                        vec![Root::Real(r2, 1), Root::Real(r1, 1)]
                    } else {
                        vec![Root::Real(r1, 1), Root::Real(r2, 1)]
                    })
                }
                Ordering::Less => {
                    let root = f.sqrt(disc.a.neg())?;
                    let mut im = f.div(root, two_a2)?;
                    if f.sign(im)? == Ordering::Less {
                        im = im.neg();
                    }
                    Some(vec![Root::Pair(re, im)])
                }
            }
        }
        _ => None,
    }
}

/// The real basis, in `homogeneous::basis`'s order.
fn basis_terms(roots: &[Root]) -> Vec<ExpPoly> {
    let mut out = Vec::new();
    let one = |k, rate: Q, freq: Q, wave| {
        vec![Term {
            c: Q::ONE,
            k,
            rate,
            freq,
            wave,
        }]
    };
    for r in roots {
        match r {
            Root::Real(v, m) => {
                for j in 0..*m {
                    out.push(one(j, *v, Q::ZERO, Wave::One));
                }
            }
            Root::Pair(re, im) => {
                out.push(one(0, *re, *im, Wave::Cos));
                out.push(one(0, *re, *im, Wave::Sin));
            }
        }
    }
    out
}

fn multiplicity(roots: &[Root], rate: Q, freq: Q) -> u32 {
    roots
        .iter()
        .map(|r| match r {
            Root::Real(v, m) if freq.is_zero() && *v == rate => *m,
            Root::Pair(re, im) if *re == rate && *im == freq => 1,
            _ => 0,
        })
        .sum()
}

/// The unique solution of `rows · x = rhs` (Gauss–Jordan with exact
/// pivots), or `None` when it is singular or inconsistent.
fn solve_linear(f: &Field, mut rows: Vec<Vec<Q>>, mut rhs: Vec<Q>, n: usize) -> Option<Vec<Q>> {
    let m = rows.len();
    let mut rank = 0;
    for col in 0..n {
        let pivot = (rank..m).find(|&r| !rows[r][col].is_zero())?;
        rows.swap(rank, pivot);
        rhs.swap(rank, pivot);
        let inv = f.inv(rows[rank][col])?;
        for x in rows[rank].iter_mut() {
            *x = f.mul(*x, inv)?;
        }
        rhs[rank] = f.mul(rhs[rank], inv)?;
        let (pivot_row, pivot_rhs) = (rows[rank].clone(), rhs[rank]);
        for (r, (row, value)) in rows.iter_mut().zip(rhs.iter_mut()).enumerate() {
            if r != rank && !row[col].is_zero() {
                let k = row[col];
                for (x, p) in row.iter_mut().zip(&pivot_row) {
                    *x = x.sub(f.mul(k, *p)?)?;
                }
                *value = value.sub(f.mul(k, pivot_rhs)?)?;
            }
        }
        rank += 1;
    }
    if rhs[rank..].iter().any(|v| !v.is_zero()) {
        return None;
    }
    rhs.truncate(n);
    Some(rhs)
}

/// One forcing family's particular solution: the trial's parts (powers
/// `s..=s+degree`, cos before sin) with their coefficients found.
struct FamilyAnswer {
    rate: Q,
    freq: Q,
    powers: std::ops::RangeInclusive<u32>,
    value: ExpPoly,
}

fn particular(
    f: &Field,
    coeffs: &[Q],
    roots: &[Root],
    forcing: &ExpPoly,
) -> Option<Vec<FamilyAnswer>> {
    let mut families: Vec<(Q, Q, ExpPoly)> = Vec::new();
    for t in forcing {
        match families
            .iter_mut()
            .find(|(r, w, _)| *r == t.rate && *w == t.freq)
        {
            Some(fam) => fam.2.push(*t),
            None => families.push((t.rate, t.freq, vec![*t])),
        }
    }
    let mut out = Vec::new();
    for (rate, freq, terms) in families {
        let s = multiplicity(roots, rate, freq);
        let degree = terms.iter().map(|t| t.k).max().unwrap_or(0);
        let waves: &[Wave] = if freq.is_zero() {
            &[Wave::One]
        } else {
            &[Wave::Cos, Wave::Sin]
        };
        let mut trial: Vec<ExpPoly> = Vec::new();
        for k in s..=s + degree {
            for &wave in waves {
                trial.push(vec![Term {
                    c: Q::ONE,
                    k,
                    rate,
                    freq,
                    wave,
                }]);
            }
        }
        let images: Vec<ExpPoly> = trial
            .iter()
            .map(|p| apply(f, coeffs, p))
            .collect::<Option<_>>()?;
        // One equation per shape met in the images or the forcing.
        let mut shapes: Vec<Term> = Vec::new();
        for t in images.iter().flatten().chain(&terms) {
            if !shapes.iter().any(|u| u.same_shape(t)) {
                shapes.push(*t);
            }
        }
        let coefficient = |p: &ExpPoly, shape: &Term| {
            p.iter()
                .find(|u| u.same_shape(shape))
                .map_or(Q::ZERO, |u| u.c)
        };
        let rows = shapes
            .iter()
            .map(|sh| images.iter().map(|im| coefficient(im, sh)).collect())
            .collect();
        let rhs = shapes.iter().map(|sh| coefficient(&terms, sh)).collect();
        let x = solve_linear(f, rows, rhs, trial.len())?;
        let parts: Vec<(Q, &ExpPoly)> = x.into_iter().zip(trial.iter()).collect();
        out.push(FamilyAnswer {
            rate,
            freq,
            powers: s..=s + degree,
            value: sum(f, &parts)?,
        });
    }
    Some(out)
}

/// A condition `Σ coeff·x^(j)(0) + constant = 0`: its derivative terms and
/// its constant.
fn condition(f: &mut Field, c: &Expr, unknown: &str) -> Option<(Vec<(Q, u32)>, Q)> {
    let terms = match c.node() {
        Node::Add(ts) => ts.as_slice(),
        _ => std::slice::from_ref(c),
    };
    let mut derivs = Vec::new();
    let mut constant = Q::ZERO;
    for term in terms {
        let factors = match term.node() {
            Node::Mul(fs) => fs.as_slice(),
            _ => std::slice::from_ref(term),
        };
        let mut coeff = Q::ONE;
        let mut order = None;
        for x in factors {
            match x.node() {
                Node::Fun(name, j, point)
                    if &**name == unknown && point.is_zero() && order.is_none() =>
                {
                    order = Some(*j);
                }
                _ => {
                    let v = f.of(x)?;
                    coeff = f.mul(coeff, v)?;
                }
            }
        }
        match order {
            Some(j) => derivs.push((coeff, j)),
            None => constant = constant.add(coeff)?,
        }
    }
    Some((derivs, constant))
}

/// `Σ c·y^(j)(0)` over a condition's derivative terms.
fn evaluate(f: &Field, poly: &ExpPoly, derivs: &[(Q, u32)]) -> Option<Q> {
    derivs.iter().try_fold(Q::ZERO, |acc, (c, j)| {
        acc.add(f.mul(*c, at_zero(f, poly, *j)?)?)
    })
}

/// Solve `ode` with `p`'s conditions in the field, or decline.
pub(super) fn solve(p: &Problem, ode: &LinearOde, a: &Assumptions) -> Option<Solution> {
    let n = ode.order();
    if !(1..=2).contains(&n) || !(p.conditions.is_empty() || p.conditions.len() == n) {
        return None;
    }
    let mut f = Field::default();
    let coeffs: Vec<Q> = ode.coeffs.iter().map(|c| f.of(c)).collect::<Option<_>>()?;
    let forcing = exp_poly(&mut f, &ode.forcing, &p.var)?;
    let conditions: Vec<(Vec<(Q, u32)>, Q)> = p
        .conditions
        .iter()
        .map(|c| condition(&mut f, c, &p.unknown))
        .collect::<Option<_>>()?;
    let rs = roots(&mut f, &coeffs)?;
    let families = particular(&f, &coeffs, &rs, &forcing)?;
    let basis_polys = basis_terms(&rs);
    let yp: ExpPoly = sum(
        &f,
        &families
            .iter()
            .map(|fam| (Q::ONE, &fam.value))
            .collect::<Vec<_>>(),
    )?;

    // The check, in the field: L maps each basis function to 0 and the
    // particular solution to the forcing.
    let residual = sum(
        &f,
        &[(Q::ONE, &apply(&f, &coeffs, &yp)?), (Q::int(-1), &forcing)],
    )?;
    if !residual.is_empty() {
        return None;
    }
    for b in &basis_polys {
        if !apply(&f, &coeffs, b)?.is_empty() {
            return None;
        }
    }

    // The constants from the conditions.
    let mut rows: Vec<Vec<Q>> = Vec::with_capacity(conditions.len());
    let mut rhs: Vec<Q> = Vec::with_capacity(conditions.len());
    for (d, c) in &conditions {
        rows.push(
            basis_polys
                .iter()
                .map(|b| evaluate(&f, b, d))
                .collect::<Option<_>>()?,
        );
        rhs.push(c.add(evaluate(&f, &yp, d)?)?.neg());
    }
    let constants = if conditions.is_empty() {
        Vec::new()
    } else {
        solve_linear(&f, rows.clone(), rhs.clone(), n)?
    };
    let solution = if conditions.is_empty() {
        None
    } else {
        let parts: Vec<(Q, &ExpPoly)> = constants
            .iter()
            .copied()
            .zip(basis_polys.iter())
            .chain(std::iter::once((Q::ONE, &yp)))
            .collect();
        let solution = sum(&f, &parts)?;
        // The conditions, checked on the solution itself.
        for (d, c) in &conditions {
            if !c.add(evaluate(&f, &solution, d)?)?.is_zero() {
                return None;
            }
        }
        Some(solution)
    };

    // The steps, built as the general path builds them.
    let char_roots: Vec<CharRoot> = rs
        .iter()
        .map(|r| match r {
            Root::Real(v, m) => CharRoot {
                re: f.to_expr(*v),
                im: Expr::int(0),
                multiplicity: *m,
                exact: true,
            },
            Root::Pair(re, im) => CharRoot {
                re: f.to_expr(*re),
                im: f.to_expr(*im),
                multiplicity: 1,
                exact: true,
            },
        })
        .collect();
    let classification = classify(ode, a);
    let mut steps = vec![
        explain::equation(ode),
        explain::characteristic(ode),
        explain::roots(&char_roots),
    ];
    if let Some(c) = &classification {
        steps.push(explain::damping(c));
    }
    let taken: Vec<Expr> = std::iter::once(p.equation.clone())
        .chain(p.conditions.iter().cloned())
        .collect();
    let names = constant_names(n, &taken);
    let homogeneous = Expr::add(
        basis(&char_roots, &p.var)
            .iter()
            .zip(&names)
            .map(|(b, c)| Expr::sym(c).times(b))
            .collect(),
    );
    steps.push(explain::expr("homogeneous solution", &homogeneous));
    let mut particular_expr = Expr::int(0);
    for fam in &families {
        let (rate, freq) = (f.to_expr(fam.rate), f.to_expr(fam.freq));
        let (trial, _) = trial_terms(&p.var, &rate, &freq, fam.powers.clone(), "");
        steps.push(explain::trial(
            &trial,
            &p.var,
            &rate,
            &freq,
            *fam.powers.start(),
        ));
        let value = to_expr(&f, &fam.value, &p.var);
        steps.push(explain::expr("particular solution", &value));
        particular_expr = particular_expr.plus(&value);
    }
    let general = homogeneous.plus(&particular_expr);
    steps.push(explain::expr("general solution", &general));

    let ((value, shown), left) = match &solution {
        None => (presented(&general, &p.var, &names, a), names),
        Some(solution) => {
            let surd = |x: Rat| {
                let c = Expr::num(x.to_number());
                match f.surd_expr() {
                    Some(s) => c.times(&s),
                    None => c,
                }
            };
            // Expanded, as the general path's normal form prints them.
            let equations: Vec<Expr> = rows
                .iter()
                .zip(&rhs)
                .map(|(row, r)| {
                    let mut parts = Vec::new();
                    for (m, c) in row.iter().zip(&names) {
                        let sym = Expr::sym(c);
                        parts.push(Expr::num(m.a.to_number()).times(&sym));
                        parts.push(surd(m.b).times(&sym));
                    }
                    parts.push(f.to_expr(*r).negate());
                    Expr::add(parts)
                })
                .collect();
            steps.push(explain::conditions(&equations));
            let chosen: Vec<(String, Expr)> = names
                .iter()
                .zip(&constants)
                .map(|(c, v)| (c.clone(), f.to_expr(*v)))
                .collect();
            steps.push(explain::constants(&chosen));
            (
                presented(&to_expr(&f, solution, &p.var), &p.var, &[], a),
                Vec::new(),
            )
        }
    };
    steps.push(explain::expr_with_text("solution", &value, shown));
    steps.push(explain::check());
    Some(Solution {
        unknown: p.unknown.clone(),
        var: p.var.clone(),
        value,
        ode: ode.clone(),
        roots: char_roots,
        constants: left,
        exact: true,
        classification,
        valid_when_nonzero: Vec::new(),
        steps,
    })
}

#[cfg(test)]
mod tests {
    use super::super::input;
    use super::super::solve::dsolve_general;
    use super::*;

    fn problem(args: &[String]) -> Problem {
        let parsed = input::from_strings(args).expect("test input parses");
        Problem {
            equation: parsed.equations[0].clone(),
            unknown: parsed.unknowns[0].clone(),
            var: parsed.var,
            conditions: parsed.conditions,
        }
    }

    /// Every combination of the seeds' kinds of coefficients, forcing and
    /// conditions: the fast path takes each, and gives exactly what the
    /// general path gives — answer, roots, classification and every step.
    #[test]
    fn agrees_with_the_general_path() {
        let a = Assumptions::new();
        let mut taken = 0;
        for lead in ["", "4*", "1/2*"] {
            for damping in [
                "",
                "+ 4*Dx",
                "- 4*Dx",
                "+ 8*sqrt(3)*Dx",
                "+ 20*Dx",
                "+ 2*Dx",
            ] {
                for stiffness in ["16*x", "12*x", "x", "0*x"] {
                    for forcing in [
                        "0",
                        "36",
                        "cos(t)",
                        "3*sin(4*t)",
                        "t",
                        "exp(-t)",
                        "t*exp(-2*t)",
                        "exp(-t)*cos(2*t)",
                        "sqrt(3)*cos(2*sqrt(3)*t)",
                    ] {
                        for conds in [&[][..], &["x(0)=0", "Dx(0)=6"], &["Dx(0)=-2", "x(0)=1"]] {
                            let mut args =
                                vec![format!("{lead}D2x {damping} + {stiffness} = {forcing}")];
                            args.extend(conds.iter().map(|c| c.to_string()));
                            let p = problem(&args);
                            let Ok(ode) =
                                super::super::linear::extract(&p.equation, &p.unknown, &p.var)
                            else {
                                continue;
                            };
                            let general = dsolve_general(&p, &a);
                            match solve(&p, &ode, &a) {
                                Some(fast) => {
                                    taken += 1;
                                    assert_eq!(Ok(fast), general, "{args:?}");
                                }
                                // Declined only for a second surd (a forcing
                                // in sqrt(3) with roots in sqrt(2)).
                                None => {
                                    let text = general
                                        .map_or(String::new(), |s| crate::cas::to_matlab(&s.value));
                                    let mut surds: Vec<&str> = text
                                        .split("sqrt(")
                                        .skip(1)
                                        .filter_map(|s| s.split(')').next())
                                        .collect();
                                    surds.sort_unstable();
                                    surds.dedup();
                                    assert!(surds.len() >= 2, "{args:?} declined: {text}");
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(taken > 1000, "the fast path took only {taken} cases");
    }

    #[test]
    fn first_order_and_general_solutions() {
        let a = Assumptions::new();
        for args in [
            &["Dy + 2*y = 0"][..],
            &["Dy + 2*y = 4", "y(0)=1"],
            &["Dy - y = t*exp(t)", "y(0)=0"],
            &["3*Dy + y = sin(t)"],
            &["D2y + y = cos(t)"],
            &["D2y + 2*Dy + y = t*exp(-t)"],
        ] {
            let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
            let p = problem(&args);
            let ode = super::super::linear::extract(&p.equation, &p.unknown, &p.var)
                .expect("test ODE is linear");
            let fast = solve(&p, &ode, &a).expect("in the fast path's scope");
            assert_eq!(Ok(fast), dsolve_general(&p, &a), "{args:?}");
        }
    }

    #[test]
    fn declines_what_is_outside_its_field() {
        let a = Assumptions::new();
        for args in [
            &["D2x + w^2*x = 0"][..],
            &["D2x + pi*x = 0"],
            &["D3x + x = 0"],
            &["D2x + 2*x = sqrt(3)"],
            &["D2x + x = 0", "x(1) = 0", "Dx(1) = 1"],
            &["D2x + x = 0", "x(0) = 1"],
            &["D2x + x = tan(t)"],
            &["D2x + x = exp(t^2)"],
        ] {
            let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
            let p = problem(&args);
            let Ok(ode) = super::super::linear::extract(&p.equation, &p.unknown, &p.var) else {
                continue;
            };
            assert!(solve(&p, &ode, &a).is_none(), "{args:?}");
        }
    }
}
