//! The closed-form solver's driver: extract the linear ODE, find the
//! characteristic roots and the real basis, a particular solution, the
//! general solution with constants `C1, C2, …`, the constants from the
//! conditions (exact Gaussian elimination), then verify the answer by
//! substitution before returning it. Every stage records a `Step`, so the
//! explanation comes from the same code path as the answer.
//!
//! Owns: `Problem`, `Solution`, `Step` and `dsolve`. It must not parse
//! text (see `input`) or print anything beyond the steps' own text.

use crate::cas::{self, Assumptions, Expr};

use super::classify::{classify, Classification};
use super::error::{OdeError, OdeResult};
use super::explain;
use super::homogeneous::{basis, roots, CharRoot};
use super::linear::{extract, LinearOde};
use super::particular::{families, solve_family};
use crate::cas::Sign;

/// One ODE with its conditions, in canonical form.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// `lhs - rhs` of the equation.
    pub equation: Expr,
    /// The unknown function.
    pub unknown: String,
    /// The independent variable.
    pub var: String,
    /// Conditions `lhs - rhs = 0`, each mentioning the unknown at a point.
    pub conditions: Vec<Expr>,
}

/// One explained step: what it does and what it shows, kept as the
/// solver's own values and rendered as MATLAB text and LaTeX when first
/// read (`text`, `latex`), so that a solve whose steps nobody reads prints
/// none of them. Two steps are equal when they read the same.
#[derive(Debug, Clone)]
pub struct Step {
    /// What the step does.
    pub title: &'static str,
    shown: explain::Shown,
    rendered: std::cell::OnceCell<(String, String)>,
}

impl Step {
    pub(super) fn new(title: &'static str, shown: explain::Shown) -> Step {
        Step {
            title,
            shown,
            rendered: std::cell::OnceCell::new(),
        }
    }

    fn rendered(&self) -> &(String, String) {
        self.rendered.get_or_init(|| self.shown.render())
    }

    /// Its content in MATLAB text.
    pub fn text(&self) -> &str {
        &self.rendered().0
    }

    /// Its content in LaTeX.
    pub fn latex(&self) -> &str {
        &self.rendered().1
    }
}

impl PartialEq for Step {
    fn eq(&self, other: &Step) -> bool {
        self.title == other.title && self.text() == other.text() && self.latex() == other.latex()
    }
}

/// The answer and how it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The unknown's name.
    pub unknown: String,
    /// The independent variable.
    pub var: String,
    /// The solution.
    pub value: Expr,
    /// The ODE read from the input.
    pub ode: LinearOde,
    /// The characteristic roots (conjugate pairs once).
    pub roots: Vec<CharRoot>,
    /// Arbitrary constants left in the answer.
    pub constants: Vec<String>,
    /// Whether every root was found exactly.
    pub exact: bool,
    /// Second-order figures.
    pub classification: Option<Classification>,
    /// Expressions that must not vanish for the answer to hold (the
    /// non-resonance condition of a symbolic forcing frequency).
    pub valid_when_nonzero: Vec<Expr>,
    /// The explanation.
    pub steps: Vec<Step>,
}

/// Whether `e` is zero: numerically at several points (with every symbol given a value) to
/// 1e-9 relative to the sizes of `parts`, the pieces that sum to `e`
/// (numeric roots of an ill-conditioned polynomial leave rounding in
/// proportion to those; the canonical sum has already cancelled them), or
/// — when those points cannot be evaluated or disagree — because its
/// normal form, or the simplifier, shows it exactly.
///
/// The answer is the same whichever is tried first; the algebra comes
/// last because it is by far the dearer. With the roots of s^21 = -6 in
/// cos(k*pi/21) form, simplifying the residual of a 22nd-order equation
/// took minutes that the four evaluations do not need.
pub(crate) fn vanishes(e: &Expr, parts: &[Expr], a: &Assumptions) -> bool {
    if e.is_zero() || vanishes_numerically(e, parts) {
        return true;
    }
    let n = cas::normal(e);
    n.is_zero() || cas::simplify(&n, a).is_zero()
}

/// The numeric half of [`vanishes`]: `e` at four points, against the
/// sizes of `parts` there.
fn vanishes_numerically(e: &Expr, parts: &[Expr]) -> bool {
    let mut names = e.symbols();
    names.extend(parts.iter().flat_map(Expr::symbols));
    let scale = |k: usize, name: &str| {
        let h = name.bytes().fold(k as u64 * 7919 + 17, |h, b| {
            h.wrapping_mul(31).wrapping_add(u64::from(b))
        });
        0.3 + (h % 1000) as f64 / 700.0
    };
    (0..4).all(|k| {
        let at = |s: &str| names.iter().position(|x| &**x == s).map(|_| scale(k, s));
        let size: Option<f64> = parts.iter().map(|t| t.eval_f64(&at).map(f64::abs)).sum();
        let v = e.eval_f64(&at);
        matches!((v, size), (Some(v), Some(size)) if v.abs() <= 1e-9 * size.max(1.0))
    })
}

/// An answer in the form its derivatives are taken in for the check: sums
/// multiplied out. The shown form keeps each basis function's
/// coefficient as one sum, `(c1*C1 + c2*C2 + 1)*exp(a*t)*cos(b*t)`, and
/// every derivative of such a product makes two, whose sum factors differ
/// and so never gather: the 14th derivative of a 14th-order answer was
/// 2^14 times its size. Multiplied out, like terms gather and each
/// derivative has at most twice the answer's terms. When the expansion
/// is refused (too large, out of time) the shown form is used.
pub(crate) fn multiplied_out(value: &Expr) -> Expr {
    cas::expand(value).unwrap_or_else(|_| value.clone())
}

/// Solve one linear constant-coefficient ODE with its conditions.
pub fn dsolve(p: &Problem, a: &Assumptions) -> OdeResult<Solution> {
    match solve_under(p, a) {
        Err(OdeError::UndecidedSign { expr }) => {
            let (mut solution, step) = physical_fallback(
                std::slice::from_ref(&p.equation),
                &p.var,
                a,
                expr,
                |positive| solve_under(p, positive),
            )?;
            solution.steps.insert(1, step);
            Ok(solution)
        }
        other => other,
    }
}

/// After an undecided sign: parameters of unknown sign are physical ones
/// (masses, stiffnesses, frequencies), so solve again with them positive,
/// and say so in a step. The original error when there is no such
/// parameter.
pub(crate) fn physical_fallback<T>(
    equations: &[Expr],
    var: &str,
    a: &Assumptions,
    undecided: Expr,
    solve: impl Fn(&Assumptions) -> OdeResult<T>,
) -> OdeResult<(T, Step)> {
    let (positive, named) = physical(equations, var, a);
    if named.is_empty() {
        return Err(OdeError::UndecidedSign { expr: undecided });
    }
    let solution = solve(&positive)?;
    let text = format!(
        "{} > 0 (physical parameters; use assume(...) to say otherwise)",
        named.join(", ")
    );
    let step = explain::text("assumption", text.clone(), format!("\\text{{{text}}}"));
    Ok((solution, step))
}

fn solve_under(p: &Problem, a: &Assumptions) -> OdeResult<Solution> {
    solve_case(p, a, None, true)
}

/// `dsolve` by the general path alone, never the fast numeric one: what the
/// fast path is held to in its tests.
#[cfg(test)]
pub(crate) fn dsolve_general(p: &Problem, a: &Assumptions) -> OdeResult<Solution> {
    solve_case(p, a, None, false)
}

/// One case of the damping split: the discriminant's sign taken as given.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The condition, as MATLAB text (`c^2 - 4*k*m < 0`).
    pub condition: String,
    /// The solution under it.
    pub solution: Solution,
}

/// A second-order equation whose regime the parameters decide: the three
/// cases (discriminant negative, zero, positive), each solved and checked
/// (the zero case by substituting the parameter value that makes it so).
pub fn dsolve_cases(p: &Problem, a: &Assumptions) -> OdeResult<Vec<Case>> {
    let positive = physical(std::slice::from_ref(&p.equation), &p.var, a).0;
    let ode = extract(&p.equation, &p.unknown, &p.var)?;
    if ode.order() != 2 {
        return Err(OdeError::NotAnOde(
            "case splits are for second-order equations".into(),
        ));
    }
    let (a0, a1, a2) = (&ode.coeffs[0], &ode.coeffs[1], &ode.coeffs[2]);
    let disc = cas::normal(&a1.times(a1).minus(&Expr::int(4).times(a0).times(a2)));
    let d = cas::to_matlab(&disc);
    let mut out = Vec::new();
    for (sign, rel) in [
        (Sign::Negative, "<"),
        (Sign::Zero, "="),
        (Sign::Positive, ">"),
    ] {
        let solution = solve_case(p, &positive, Some((sign, disc.clone())), false)?;
        out.push(Case {
            condition: format!("{d} {rel} 0"),
            solution,
        });
    }
    Ok(out)
}

/// The assumptions with every parameter of unknown sign taken positive,
/// and their names.
fn physical(equations: &[Expr], var: &str, a: &Assumptions) -> (Assumptions, Vec<String>) {
    let mut positive = a.clone();
    let mut named = Vec::new();
    for s in equations.iter().flat_map(Expr::symbols) {
        if *s != *var && a.get(&s) == cas::Facts::default() && !named.iter().any(|n| *n == *s) {
            positive.set(
                &s,
                cas::Facts {
                    positive: true,
                    nonnegative: true,
                    real: true,
                    integer: false,
                },
            );
            named.push(s.to_string());
        }
    }
    (positive, named)
}

/// A value of one parameter that makes `disc` zero (for checking the
/// critically damped case): the first symbol it can be solved for, taking
/// the positive root when there is one.
fn making_zero(disc: &Expr, a: &Assumptions) -> Option<(String, Expr)> {
    for s in disc.symbols() {
        let Ok(roots) = cas::solve_polynomial(disc, &s) else {
            continue;
        };
        let pick = roots
            .iter()
            .map(|r| cas::simplify(&r.value, a))
            .find(|v| a.decide_sign(v) == Sign::Positive)
            .or_else(|| roots.last().map(|r| r.value.clone()));
        if let Some(v) = pick {
            return Some((s.to_string(), v));
        }
    }
    None
}

fn solve_case(
    p: &Problem,
    a: &Assumptions,
    forced: Option<(Sign, Expr)>,
    fast: bool,
) -> OdeResult<Solution> {
    let ode = extract(&p.equation, &p.unknown, &p.var)?;
    if fast && forced.is_none() {
        if let Some(solution) = super::fast::solve(p, &ode, a) {
            return Ok(solution);
        }
    }
    let mut steps = vec![explain::equation(&ode), explain::characteristic(&ode)];
    let n = ode.order();
    let rs = roots(&ode, a, forced.as_ref().map(|f| f.0))?;
    // The zero case holds only where the discriminant vanishes: check it
    // there.
    let on_zero: Vec<(String, Expr)> = match &forced {
        Some((Sign::Zero, disc)) => making_zero(disc, a).into_iter().collect(),
        _ => Vec::new(),
    };
    let restrict = |e: &Expr| {
        let pairs: Vec<(&str, Expr)> = on_zero
            .iter()
            .map(|(n, v)| (n.as_str(), v.clone()))
            .collect();
        cas::substitute(e, &pairs)
    };
    let exact = rs.iter().all(|r| r.exact);
    steps.push(explain::roots(&rs));
    let classification = classify(&ode, a);
    if let Some(c) = &classification {
        steps.push(explain::damping(c));
    }

    let fundamental = basis(&rs, &p.var);
    // A root counted twice gives a basis function twice and so fewer
    // independent solutions than the order: never return that answer.
    let distinct = fundamental
        .iter()
        .enumerate()
        .filter(|(k, f)| !fundamental[..*k].contains(f))
        .count();
    if distinct != n || fundamental.len() != n {
        return Err(OdeError::IncompleteSolution {
            found: distinct,
            expected: n,
        });
    }
    let taken: Vec<Expr> = std::iter::once(p.equation.clone())
        .chain(p.conditions.iter().cloned())
        .collect();
    let names = constant_names(fundamental.len(), &taken);
    let homogeneous = Expr::add(
        fundamental
            .iter()
            .zip(&names)
            .map(|(f, c)| Expr::sym(c).times(f))
            .collect(),
    );
    steps.push(explain::expr("homogeneous solution", &homogeneous));

    let mut particular = Expr::int(0);
    let mut valid_when_nonzero: Vec<Expr> = Vec::new();
    for mut family in families(&ode.forcing, &p.var)? {
        let (trial, yp) = solve_family(&ode, &rs, &mut family, a)?;
        // The unknown coefficients by the names a textbook gives them.
        let shown: Vec<(String, Expr)> = trial
            .symbols()
            .iter()
            .filter_map(|s| {
                s.strip_prefix("odelab_")
                    .map(|n| (s.to_string(), Expr::sym(n)))
            })
            .collect();
        let pairs: Vec<(&str, Expr)> = shown.iter().map(|(n, e)| (n.as_str(), e.clone())).collect();
        let trial = cas::substitute(&trial, &pairs);
        steps.push(explain::trial(
            &trial,
            &p.var,
            &family.rate,
            &family.frequency,
            family.resonance,
        ));
        steps.push(explain::expr("particular solution", &yp));
        // A denominator with parameters in it: the answer holds only where
        // it does not vanish (away from resonance).
        let (_, d) = cas::numer_denom(&yp);
        for f in match d.node() {
            cas::Node::Mul(fs) => fs.clone(),
            _ => vec![d.clone()],
        } {
            let (base, _) = f.split_power();
            if !base.is_constant() && !valid_when_nonzero.contains(&base) {
                steps.push(explain::text(
                    "valid when",
                    format!("{} ≠ 0", cas::to_matlab(&base)),
                    format!("{}\\neq 0", cas::to_latex(&base)),
                ));
                valid_when_nonzero.push(base);
            }
        }
        particular = particular.plus(&yp);
    }
    let general = homogeneous.plus(&particular);
    steps.push(explain::expr("general solution", &general));

    // Constants from the conditions.
    let equations: Vec<Expr> = p
        .conditions
        .iter()
        .map(|c| cas::normal(&cas::substitute_function(c, &p.unknown, &p.var, &general)))
        .collect();
    if equations.len() > n {
        return Err(OdeError::BadConditions(format!(
            "{} conditions for an equation of order {n}: at most {n} can be met",
            equations.len()
        )));
    }
    let mut value = general.clone();
    let mut remaining: Vec<String> = names.clone();
    if !equations.is_empty() {
        steps.push(explain::conditions(&equations));
        let chosen = choose_constants(&equations, &names)?;
        let pairs: Vec<(&str, Expr)> = chosen
            .iter()
            .map(|(c, v)| (c.as_str(), v.clone()))
            .collect();
        steps.push(explain::constants(&chosen));
        value = cas::substitute(&general, &pairs);
        let (renamed, left) = renumber(&remaining, &chosen, &taken);
        let pairs: Vec<(&str, Expr)> = renamed
            .iter()
            .map(|(c, e)| (c.as_str(), e.clone()))
            .collect();
        value = cas::substitute(&value, &pairs);
        remaining = left;
    }
    let (value, shown) = presented(&value, &p.var, &remaining, a);

    // Verification by substitution, never skipped.
    let checked = multiplied_out(&value);
    let mut parts = ode.terms(&checked)?;
    parts.push(ode.forcing.negate());
    let parts: Vec<Expr> = parts.iter().map(&restrict).collect();
    let residual = Expr::add(parts.clone());
    if !vanishes(&residual, &parts, a) {
        return Err(OdeError::VerificationFailed {
            solution: value,
            what: "the equation".into(),
        });
    }
    for c in &p.conditions {
        let r = restrict(&cas::substitute_function(c, &p.unknown, &p.var, &checked));
        if !vanishes(&r, std::slice::from_ref(&r), a) {
            return Err(OdeError::VerificationFailed {
                solution: value,
                what: format!("the condition {} = 0", cas::to_matlab(c)),
            });
        }
    }
    steps.push(explain::expr_with_text("solution", &value, shown));
    steps.push(explain::check());
    Ok(Solution {
        unknown: p.unknown.clone(),
        var: p.var.clone(),
        value,
        ode,
        roots: rs,
        constants: remaining,
        exact,
        classification,
        valid_when_nonzero,
        steps,
    })
}

/// The answer as it is shown. With numbers for coefficients, the sum the
/// solver built is already collected term by term; the one shorter form
/// `simplify` finds for it is a factor common to every term taken out
/// (`exp(-2*t)*(cos(2*sqrt(3)*t) + …)`), so that is the only one tried
/// (the full search costs most of a numeric solve). With parameters, the
/// full `simplify`.
/// Returned with its MATLAB text, which the choice prints anyway.
pub(super) fn presented(
    value: &Expr,
    var: &str,
    constants: &[String],
    a: &Assumptions,
) -> (Expr, String) {
    let numeric = value
        .symbols()
        .iter()
        .all(|s| &**s == var || constants.iter().any(|c| c == &**s));
    if !numeric {
        let shown = cas::simplify(value, a);
        let text = cas::to_matlab(&shown);
        return (shown, text);
    }
    let common = cas::factor::common_factor(value);
    let text = cas::to_matlab(value);
    if common.same(value) {
        return (common, text);
    }
    let factored = cas::to_matlab(&common);
    if factored.len() < text.len() {
        (common, factored)
    } else {
        (value.clone(), text)
    }
}

/// `count` names `C1, C2, …` for arbitrary constants, skipping any that
/// the problem itself uses as a symbol (`Df = C1` gets `C2`).
pub(crate) fn constant_names(count: usize, taken: &[Expr]) -> Vec<String> {
    let used: Vec<std::rc::Rc<str>> = taken.iter().flat_map(Expr::symbols).collect();
    (1..)
        .map(|k| format!("C{k}"))
        .filter(|c| !used.iter().any(|u| **u == **c))
        .take(count)
        .collect()
}

/// The constants left once `chosen` are fixed, renumbered `C1, C2, …` in
/// order (skipping names the problem uses): the renaming to apply, and the
/// new names.
pub(crate) fn renumber(
    constants: &[String],
    chosen: &[(String, Expr)],
    taken: &[Expr],
) -> (Vec<(String, Expr)>, Vec<String>) {
    let left: Vec<&String> = constants
        .iter()
        .filter(|c| !chosen.iter().any(|(d, _)| d == *c))
        .collect();
    let names = constant_names(left.len(), taken);
    let renamed = left
        .iter()
        .zip(&names)
        .map(|(c, n)| ((*c).clone(), Expr::sym(n)))
        .collect();
    (renamed, names)
}

/// Values of some of the constants that satisfy the condition equations:
/// all of them when there are as many conditions as constants, otherwise
/// the first subset (in order) that the equations determine.
pub(crate) fn choose_constants(
    equations: &[Expr],
    names: &[String],
) -> OdeResult<Vec<(String, Expr)>> {
    let m = equations.len();
    let mut subsets: Vec<Vec<usize>> = Vec::new();
    let n = names.len();
    let mut pick = |subset: Vec<usize>| subsets.push(subset);
    combinations(n, m, &mut Vec::new(), 0, &mut pick);
    let mut last = None;
    for subset in subsets {
        let chosen: Vec<&str> = subset.iter().map(|&k| names[k].as_str()).collect();
        match cas::solve_linear(equations, &chosen) {
            // The values may mention the constants left free; those remain.
            Ok(values) => {
                return Ok(chosen.iter().map(|c| c.to_string()).zip(values).collect());
            }
            Err(e) => last = Some(e),
        }
    }
    Err(match last {
        Some(cas::CasError::Singular(what)) => OdeError::BadConditions(format!(
            "the conditions do not determine the constants: the system for them is {what}"
        )),
        Some(other) => OdeError::Cas(other),
        None => OdeError::BadConditions("no conditions".into()),
    })
}

fn combinations(
    n: usize,
    m: usize,
    current: &mut Vec<usize>,
    from: usize,
    out: &mut dyn FnMut(Vec<usize>),
) {
    if current.len() == m {
        out(current.clone());
        return;
    }
    for k in from..n {
        current.push(k);
        combinations(n, m, current, k + 1, out);
        current.pop();
    }
}
