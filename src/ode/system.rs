//! Systems of linear constant-coefficient ODEs in several unknowns
//! (`Dx = y, Dy = -x`; `M x'' + K x = 0` written out), solved by the
//! operator-determinant method: with `P(s)` the matrix of the equations'
//! coefficient polynomials, every component is a combination of the real
//! basis belonging to the roots of `det P(s)`; an ansatz with unknown
//! coefficients, equated term by term, leaves exactly as many free
//! coefficients as the solution space has dimensions, and those become
//! `C1, C2, …`. The determinant is taken block by block: the strongly
//! connected components of "equation `i` involves unknown `j`" (Tarjan,
//! SIAM J. Comput. 1 (1972)) put the operator in block-triangular form,
//! whose determinant is the product of the diagonal blocks'. A forcing
//! gets a polynomial-times-exponential trial of degree raised by the
//! resonance multiplicity, found the same way.
//!
//! Owns: `SystemProblem`, `SystemSolution` and `dsolve_system`. It must
//! not read text (see `input`).

use crate::cas::{self, Assumptions, Expr};

use super::error::{OdeError, OdeResult};
use super::explain;
use super::homogeneous::{basis, merge_root, roots_of, CharRoot, CHAR_VAR};
use super::linear::extract_many;
use super::particular::{coefficient_equations, families, trial_terms};
use super::solve::{
    choose_constants, constant_names, multiplied_out, physical_fallback, renumber, vanishes, Step,
};

/// Equations in several unknowns with their conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemProblem {
    /// `lhs - rhs` of each equation.
    pub equations: Vec<Expr>,
    /// The unknowns, in output order.
    pub unknowns: Vec<String>,
    /// The independent variable.
    pub var: String,
    /// Conditions `lhs - rhs = 0`.
    pub conditions: Vec<Expr>,
}

/// The answer for a system.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemSolution {
    /// Each unknown with its solution.
    pub values: Vec<(String, Expr)>,
    /// The roots of the determinant.
    pub roots: Vec<CharRoot>,
    /// Constants left.
    pub constants: Vec<String>,
    /// Whether the roots were exact.
    pub exact: bool,
    /// The explanation.
    pub steps: Vec<Step>,
}

/// Most unknowns (the determinant is expanded by cofactors).
const MAX_UNKNOWNS: usize = 6;

fn determinant(m: &[Vec<Expr>]) -> Expr {
    match m.len() {
        0 => Expr::int(1),
        1 => m[0][0].clone(),
        n => Expr::add(
            (0..n)
                .filter(|&j| !m[0][j].is_zero())
                .map(|j| {
                    let minor: Vec<Vec<Expr>> = m[1..]
                        .iter()
                        .map(|row| {
                            row.iter()
                                .enumerate()
                                .filter(|(k, _)| *k != j)
                                .map(|(_, e)| e.clone())
                                .collect()
                        })
                        .collect();
                    let sign = if j % 2 == 0 { 1 } else { -1 };
                    Expr::int(sign).times(&m[0][j]).times(&determinant(&minor))
                })
                .collect(),
        ),
    }
}

/// The unknowns grouped into the diagonal blocks of a block-triangular
/// form of `m` (the strongly connected components of "equation `i`
/// involves unknown `j`", by Tarjan's algorithm), each block in
/// increasing order.
fn diagonal_blocks(m: &[Vec<Expr>]) -> Vec<Vec<usize>> {
    struct Search<'a> {
        m: &'a [Vec<Expr>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        blocks: Vec<Vec<usize>>,
    }
    impl Search<'_> {
        // Recursion depth is at most the number of unknowns (≤ MAX_UNKNOWNS).
        fn visit(&mut self, v: usize) {
            self.index[v] = Some(self.next);
            self.low[v] = self.next;
            self.next += 1;
            self.stack.push(v);
            self.on_stack[v] = true;
            for w in 0..self.m.len() {
                if w == v || self.m[v][w].is_zero() {
                    continue;
                }
                match self.index[w] {
                    None => {
                        self.visit(w);
                        self.low[v] = self.low[v].min(self.low[w]);
                    }
                    Some(iw) if self.on_stack[w] => self.low[v] = self.low[v].min(iw),
                    Some(_) => {}
                }
            }
            if Some(self.low[v]) == self.index[v] {
                let mut block = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack[w] = false;
                    block.push(w);
                    if w == v {
                        break;
                    }
                }
                block.sort_unstable();
                self.blocks.push(block);
            }
        }
    }
    let n = m.len();
    let mut search = Search {
        m,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        blocks: Vec::new(),
    };
    for v in 0..n {
        if search.index[v].is_none() {
            search.visit(v);
        }
    }
    search.blocks.sort_by_key(|b| b[0]);
    search.blocks
}

/// The roots by their decimal values (an exact rational stays as it is);
/// `None` when a root has parameters in it.
fn decimal_roots(rs: Vec<CharRoot>) -> Option<Vec<CharRoot>> {
    let rational = |e: &Expr| e.as_number().is_some_and(|n| n.is_exact());
    let decimal = |e: &Expr| -> Option<Expr> {
        if rational(e) {
            return Some(e.clone());
        }
        let v = e.eval_f64(&|_| None).filter(|v| v.is_finite())?;
        Some(Expr::num(cas::Number::float(v)))
    };
    rs.into_iter()
        .map(|r| {
            Some(CharRoot {
                exact: r.exact && rational(&r.re) && rational(&r.im),
                re: decimal(&r.re)?,
                im: decimal(&r.im)?,
                multiplicity: r.multiplicity,
            })
        })
        .collect()
}

/// `Σ_k a_k D^k y`.
fn apply(coeffs: &[Expr], y: &Expr, var: &str) -> Expr {
    let mut d = y.clone();
    let mut terms = Vec::new();
    for (k, a) in coeffs.iter().enumerate() {
        if k > 0 {
            d = cas::differentiate(&d, var);
        }
        if !a.is_zero() {
            terms.push(a.times(&d));
        }
    }
    Expr::add(terms)
}

/// Solve a system.
pub fn dsolve_system(p: &SystemProblem, a: &Assumptions) -> OdeResult<SystemSolution> {
    match system_or_decimal(p, a) {
        Err(OdeError::UndecidedSign { expr }) => {
            let (mut solution, step) =
                physical_fallback(&p.equations, &p.var, a, expr, |positive| {
                    system_or_decimal(p, positive)
                })?;
            solution.steps.insert(0, step);
            Ok(solution)
        }
        other => other,
    }
}

/// The system solved with its exact roots, or, when exact elimination
/// cannot see the dependencies among the ansatz's coefficients (nested
/// surds such as `sqrt(2 + sqrt(2))*sqrt(2 - sqrt(2))`, which no rule
/// reduces to `sqrt(2)`), with the roots' decimal values: marked inexact,
/// as a numeric root is.
fn system_or_decimal(p: &SystemProblem, a: &Assumptions) -> OdeResult<SystemSolution> {
    match system_under(p, a, false) {
        Err(e @ OdeError::IncompleteSolution { .. }) => system_under(p, a, true).map_err(|_| e),
        other => other,
    }
}

fn system_under(p: &SystemProblem, a: &Assumptions, decimal: bool) -> OdeResult<SystemSolution> {
    let n = p.unknowns.len();
    if n > MAX_UNKNOWNS {
        return Err(OdeError::NotAnOde(format!(
            "at most {MAX_UNKNOWNS} unknowns are supported"
        )));
    }
    if p.equations.len() != n {
        return Err(OdeError::NotAnOde(format!(
            "{} equations for {n} unknowns ({}): give one equation per unknown",
            p.equations.len(),
            p.unknowns.join(", ")
        )));
    }
    let mut operator = Vec::with_capacity(n);
    let mut forcing = Vec::with_capacity(n);
    for eq in &p.equations {
        let (c, f) = extract_many(eq, &p.unknowns, &p.var)?;
        operator.push(c);
        forcing.push(f);
    }
    let r = Expr::sym(CHAR_VAR);
    let matrix: Vec<Vec<Expr>> = operator
        .iter()
        .map(|row| {
            row.iter()
                .map(|c| cas::poly::from_coefficients(c, &r))
                .collect()
        })
        .collect();
    // The determinant of a block-triangular operator (an unknown that
    // does not feed back into the others) is the product of its diagonal
    // blocks' determinants: each is solved on its own, so a chain of
    // compartments gives linear factors, not one quartic.
    let mut factors = Vec::new();
    let mut rs: Vec<CharRoot> = Vec::new();
    let mut degree = 0;
    for block in diagonal_blocks(&matrix) {
        let sub: Vec<Vec<Expr>> = block
            .iter()
            .map(|&i| block.iter().map(|&j| matrix[i][j].clone()).collect())
            .collect();
        let det = cas::expand(&determinant(&sub))?;
        let coeffs = cas::poly::coefficients(&det, CHAR_VAR)?;
        degree += coeffs.len().saturating_sub(1);
        if coeffs.len() >= 2 {
            for root in roots_of(&coeffs, a)? {
                merge_root(&mut rs, root);
            }
        }
        factors.push(det);
    }
    // One singular block makes the whole determinant zero.
    if degree < 1 || factors.iter().any(Expr::is_zero) {
        return Err(OdeError::NotAnOde(
            "the system's operator determinant is constant: it determines the unknowns without integration constants, or not at all".into(),
        ));
    }
    if decimal {
        rs = decimal_roots(rs).ok_or(OdeError::IncompleteSolution {
            found: 0,
            expected: degree,
        })?;
    }
    let det = Expr::mul(factors);
    let shown = cas::substitute(&det, &[(CHAR_VAR, Expr::sym("r"))]);
    let mut steps = vec![explain::text(
        "operator determinant",
        format!("{} = 0", cas::to_matlab(&shown)),
        format!("{}=0", cas::to_latex(&shown)),
    )];
    let fundamental = basis(&rs, &p.var);
    let dimension = fundamental.len();

    // Homogeneous part: x_i = Σ_m c_im φ_m, constrained by the equations.
    let names: Vec<Vec<String>> = (0..n)
        .map(|i| (0..dimension).map(|m| format!("odelab_c{i}_{m}")).collect())
        .collect();
    let ansatz: Vec<Expr> = names
        .iter()
        .map(|row| {
            Expr::add(
                row.iter()
                    .zip(&fundamental)
                    .map(|(c, f)| Expr::sym(c).times(f))
                    .collect(),
            )
        })
        .collect();
    let mut equations = Vec::new();
    for row in &operator {
        let lhs = Expr::add(
            row.iter()
                .zip(&ansatz)
                .map(|(c, x)| apply(c, x, &p.var))
                .collect(),
        );
        equations.extend(coefficient_equations(&lhs, &p.var)?);
    }
    let flat: Vec<&str> = names.iter().flatten().map(String::as_str).collect();
    let solved = cas::solve_linear_free(&equations, &flat)?;
    if solved.free.len() != degree {
        return Err(OdeError::IncompleteSolution {
            found: solved.free.len(),
            expected: degree,
        });
    }
    let taken: Vec<Expr> = p.equations.iter().chain(&p.conditions).cloned().collect();
    let constants = constant_names(solved.free.len(), &taken);
    let renaming: Vec<(&str, Expr)> = solved
        .free
        .iter()
        .zip(&constants)
        .map(|(&k, c)| (flat[k], Expr::sym(c)))
        .collect();
    let coefficient_values: Vec<(&str, Expr)> = flat
        .iter()
        .zip(&solved.values)
        .map(|(n, v)| (*n, cas::substitute(v, &renaming)))
        .collect();
    let mut values: Vec<Expr> = ansatz
        .iter()
        .map(|x| cas::substitute(x, &coefficient_values))
        .collect();

    // Particular part, one forcing family at a time.
    let mut fams: Vec<(Expr, Expr, u32)> = Vec::new();
    let mut per_equation = Vec::with_capacity(n);
    for f in &forcing {
        let fs = families(f, &p.var)?;
        for fam in &fs {
            match fams
                .iter_mut()
                .find(|(r, w, _)| *r == fam.rate && *w == fam.frequency)
            {
                Some(slot) => slot.2 = slot.2.max(fam.degree),
                None => fams.push((fam.rate.clone(), fam.frequency.clone(), fam.degree)),
            }
        }
        per_equation.push(fs);
    }
    for (rate, frequency, degree) in fams {
        let s = rs
            .iter()
            .find(|root| {
                cas::normal(&root.re.minus(&rate)).is_zero()
                    && cas::normal(&root.im.minus(&frequency)).is_zero()
            })
            .map_or(0, |root| root.multiplicity);
        let mut trial_names = Vec::new();
        let trials: Vec<Expr> = (0..n)
            .map(|i| {
                let (trial, names) = trial_terms(
                    &p.var,
                    &rate,
                    &frequency,
                    0..=(degree + s),
                    &format!("odelab_p{i}_"),
                );
                trial_names.extend(names);
                trial
            })
            .collect();
        let mut eqs = Vec::new();
        for (row, fs) in operator.iter().zip(&per_equation) {
            let part: Vec<Expr> = fs
                .iter()
                .filter(|f| f.rate == rate && f.frequency == frequency)
                .flat_map(|f| f.terms.clone())
                .collect();
            let lhs = Expr::add(
                row.iter()
                    .zip(&trials)
                    .map(|(c, x)| apply(c, x, &p.var))
                    .collect(),
            );
            eqs.extend(coefficient_equations(&lhs.minus(&Expr::add(part)), &p.var)?);
        }
        let names: Vec<&str> = trial_names.iter().map(String::as_str).collect();
        let solved = cas::solve_linear_free(&eqs, &names)?;
        // Free trial coefficients add homogeneous solutions: take them 0.
        let zero: Vec<(&str, Expr)> = solved
            .free
            .iter()
            .map(|&k| (names[k], Expr::int(0)))
            .collect();
        let pairs: Vec<(&str, Expr)> = names
            .iter()
            .zip(&solved.values)
            .map(|(n, v)| (*n, cas::substitute(v, &zero)))
            .collect();
        for (v, trial) in values.iter_mut().zip(&trials) {
            *v = v.plus(&cas::substitute(trial, &pairs));
        }
    }

    // Conditions.
    let mut remaining = constants.clone();
    if !p.conditions.is_empty() {
        let eqs: Vec<Expr> = p
            .conditions
            .iter()
            .map(|c| {
                let mut e = c.clone();
                for (name, v) in p.unknowns.iter().zip(&values) {
                    e = cas::substitute_function(&e, name, &p.var, v);
                }
                cas::normal(&e)
            })
            .collect();
        if eqs.len() > constants.len() {
            return Err(OdeError::BadConditions(format!(
                "{} conditions but the solution has only {} constants",
                eqs.len(),
                constants.len()
            )));
        }
        let chosen = choose_constants(&eqs, &constants)?;
        let pairs: Vec<(&str, Expr)> = chosen
            .iter()
            .map(|(c, v)| (c.as_str(), v.clone()))
            .collect();
        for v in values.iter_mut() {
            *v = cas::substitute(v, &pairs);
        }
        let (renamed, left) = renumber(&remaining, &chosen, &taken);
        let pairs: Vec<(&str, Expr)> = renamed
            .iter()
            .map(|(c, e)| (c.as_str(), e.clone()))
            .collect();
        for v in values.iter_mut() {
            *v = cas::substitute(v, &pairs);
        }
        remaining = left;
    }
    let values: Vec<Expr> = values.iter().map(|v| cas::simplify(v, a)).collect();

    // Verification.
    let checked: Vec<Expr> = values.iter().map(multiplied_out).collect();
    let substituted = |e: &Expr| {
        p.unknowns
            .iter()
            .zip(&checked)
            .fold(e.clone(), |acc, (u, v)| {
                cas::substitute_function(&acc, u, &p.var, v)
            })
    };
    for (eq, name) in p.equations.iter().zip(&p.unknowns) {
        let r = substituted(eq);
        if !vanishes(&r, std::slice::from_ref(&r), a) {
            return Err(OdeError::VerificationFailed {
                solution: values[0].clone(),
                what: format!("the equation for {name}"),
            });
        }
    }
    for c in &p.conditions {
        let r = substituted(c);
        if !vanishes(&r, std::slice::from_ref(&r), a) {
            return Err(OdeError::VerificationFailed {
                solution: values[0].clone(),
                what: format!("the condition {} = 0", cas::to_matlab(c)),
            });
        }
    }
    for (u, v) in p.unknowns.iter().zip(&values) {
        steps.push(explain::text(
            "solution",
            format!("{u} = {}", cas::to_matlab(v)),
            format!("{u}={}", cas::to_latex(v)),
        ));
    }
    Ok(SystemSolution {
        values: p.unknowns.iter().cloned().zip(values).collect(),
        exact: rs.iter().all(|r| r.exact),
        roots: rs,
        constants: remaining,
        steps,
    })
}
