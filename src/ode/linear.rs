//! Linear constant-coefficient ODEs: `a_n x⁽ⁿ⁾ + … + a_1 x' + a_0 x = f(t)`,
//! read off an equation in canonical form, and the operator `L` applied to
//! a candidate.
//!
//! Owns: `LinearOde` and its extraction (which refuses nonlinear terms and
//! variable coefficients, naming the term). It must not solve anything.

use crate::cas::{self, Expr, Node};

use super::error::{OdeError, OdeResult};

/// The highest derivative order read. The characteristic polynomial's
/// numeric roots stop converging well before its degree limit
/// (`cas::poly::MAX_DEGREE`): order 600 gave wrong roots (caught by the
/// check by substitution, after 9 s) and order 1000 took 27 s. Order 200
/// takes a quarter of a second, the same limit as a transfer function's
/// (`analysis::lti::MAX_ORDER`).
pub const MAX_ORDER: usize = 200;

/// `Σ coeffs[k] * x^(k) = forcing`, in the unknown `x` of `var`.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearOde {
    /// The unknown function's name.
    pub unknown: String,
    /// The independent variable.
    pub var: String,
    /// `a_0, a_1, …, a_n` (free of `var` and of the unknown), `a_n ≠ 0`.
    pub coeffs: Vec<Expr>,
    /// The right-hand side `f(t)`.
    pub forcing: Expr,
}

impl LinearOde {
    /// The order `n`.
    pub fn order(&self) -> usize {
        self.coeffs.len().saturating_sub(1)
    }

    /// Whether `f = 0`.
    pub fn is_homogeneous(&self) -> bool {
        self.forcing.is_zero()
    }

    /// `L[y] = Σ a_k y^(k)`.
    pub fn apply(&self, y: &Expr) -> cas::CasResult<Expr> {
        Ok(Expr::add(self.terms(y)?))
    }

    /// The terms `a_k y^(k)` of `L[y]`, each on its own. `y` may be a
    /// student's answer or a high-order solution, so each derivative is
    /// held to the budget: its size to the node limit, and the clock (or
    /// Ctrl-C) looked at between derivatives.
    pub fn terms(&self, y: &Expr) -> cas::CasResult<Vec<Expr>> {
        let limit = crate::budget::limits().nodes;
        let mut terms = Vec::with_capacity(self.coeffs.len());
        let mut d = y.clone();
        for (k, a) in self.coeffs.iter().enumerate() {
            if k > 0 {
                d = cas::differentiate(&d, &self.var);
                if !d.size_within(limit) {
                    return Err(cas::CasError::TooManyNodes {
                        what: "a derivative",
                        limit,
                    });
                }
                if crate::budget::expired() {
                    return Err(cas::CasError::OutOfTime);
                }
            }
            if !a.is_zero() {
                terms.push(a.times(&d));
            }
        }
        Ok(terms)
    }

    /// The equation as MATLAB text, `diff(x(t), t, 2) + 16*x(t) == 0`.
    pub fn text(&self) -> String {
        format!(
            "{} == {}",
            cas::to_matlab(&self.lhs()),
            cas::to_matlab(&self.forcing)
        )
    }

    /// The equation in LaTeX.
    pub fn latex(&self) -> String {
        format!(
            "{}={}",
            cas::to_latex(&self.lhs()),
            cas::to_latex(&self.forcing)
        )
    }

    /// `text` and `latex` together, building the left-hand side once.
    pub fn text_and_latex(&self) -> (String, String) {
        let lhs = self.lhs();
        (
            format!(
                "{} == {}",
                cas::to_matlab(&lhs),
                cas::to_matlab(&self.forcing)
            ),
            format!("{}={}", cas::to_latex(&lhs), cas::to_latex(&self.forcing)),
        )
    }

    /// `Σ a_k x^(k)` as an expression.
    pub fn lhs(&self) -> Expr {
        Expr::add(
            self.coeffs
                .iter()
                .enumerate()
                .map(|(k, a)| a.times(&Expr::fun(&self.unknown, k as u32, Expr::sym(&self.var))))
                .collect(),
        )
    }
}

/// The unknown functions an expression mentions, in order of appearance.
pub fn unknowns_in(e: &Expr, out: &mut Vec<String>) {
    if let Node::Fun(name, _, arg) = e.node() {
        if !out.iter().any(|n| n == &**name) {
            out.push(name.to_string());
        }
        unknowns_in(arg, out);
        return;
    }
    for c in e.operands() {
        unknowns_in(c, out);
    }
}

/// Read `lhs - rhs = 0` as a linear constant-coefficient ODE in `unknown`.
pub fn extract(residual: &Expr, unknown: &str, var: &str) -> OdeResult<LinearOde> {
    let (mut per_unknown, forcing) = extract_many(residual, &[unknown.to_string()], var)?;
    let mut coeffs = per_unknown.pop().unwrap_or_default();
    while coeffs.last().is_some_and(Expr::is_zero) {
        coeffs.pop();
    }
    if coeffs.len() < 2 {
        return Err(OdeError::NotAnOde(format!(
            "no derivative of {unknown} with respect to {var} in the equation"
        )));
    }
    Ok(LinearOde {
        unknown: unknown.to_string(),
        var: var.to_string(),
        coeffs,
        forcing,
    })
}

/// Read `lhs - rhs = 0` as `Σ_i Σ_k a_ik x_i^(k) = f`: the coefficients
/// `a_ik` for each unknown (lowest order first) and the forcing `f`.
pub fn extract_many(
    residual: &Expr,
    unknowns: &[String],
    var: &str,
) -> OdeResult<(Vec<Vec<Expr>>, Expr)> {
    let expanded = cas::expand(residual)?;
    let terms = match expanded.node() {
        Node::Add(t) => t.clone(),
        _ => vec![expanded.clone()],
    };
    let mut coeffs: Vec<Vec<Vec<Expr>>> = vec![Vec::new(); unknowns.len()];
    let mut forcing = Vec::new();
    let involves = |f: &Expr| unknowns.iter().any(|u| !f.free_of(u));
    for t in &terms {
        let not_linear = || OdeError::NotLinear {
            unknown: unknowns.join(", "),
            term: t.clone(),
        };
        let factors = match t.node() {
            Node::Mul(f) => f.clone(),
            _ => vec![t.clone()],
        };
        let mut derivative: Option<(usize, u32)> = None;
        let mut rest = Vec::new();
        for f in &factors {
            match f.node() {
                Node::Fun(name, k, arg) if unknowns.iter().any(|u| u == &**name) => {
                    if derivative.is_some() {
                        return Err(not_linear());
                    }
                    if arg.as_symbol() != Some(var) {
                        return Err(OdeError::NotAnOde(format!(
                            "the equation mentions {} — a value at a point belongs in a condition",
                            cas::to_matlab(f)
                        )));
                    }
                    let i = unknowns.iter().position(|u| u == &**name).unwrap_or(0);
                    derivative = Some((i, *k));
                }
                _ if involves(f) => return Err(not_linear()),
                _ => rest.push(f.clone()),
            }
        }
        let c = Expr::mul(rest);
        match derivative {
            None => forcing.push(c.negate()),
            Some((i, k)) => {
                if !c.free_of(var) {
                    return Err(OdeError::VariableCoefficient {
                        var: var.to_string(),
                        term: t.clone(),
                    });
                }
                let k = k as usize;
                // Refused before `coeffs` grows to k entries (D888888888x
                // asked for 21 GB: found by the dsolve fuzzer).
                if k > MAX_ORDER {
                    return Err(OdeError::NotAnOde(format!(
                        "derivative of order {k} in {}: the highest order dsolve handles is {MAX_ORDER}",
                        cas::to_matlab(t),
                    )));
                }
                if coeffs[i].len() <= k {
                    coeffs[i].resize(k + 1, Vec::new());
                }
                coeffs[i][k].push(c);
            }
        }
    }
    let per_unknown = coeffs
        .into_iter()
        .map(|c| c.into_iter().map(|c| cas::normal(&Expr::add(c))).collect())
        .collect();
    Ok((per_unknown, cas::normal(&Expr::add(forcing))))
}
