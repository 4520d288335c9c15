//! Cross-checking a closed-form answer against the adaptive Runge–Kutta
//! integrator: the design card's promise that every `dsolve` answer in a
//! lesson is confirmed by a second, independent method.
//!
//! Owns: the check itself. Given a linear constant-coefficient ODE
//! `a_n y⁽ⁿ⁾ + … + a_0 y = f(t)` and a candidate solution `y(t)`, start
//! Dormand–Prince 5(4) (tight tolerances: RelTol 1e-10, AbsTol 1e-12) from
//! the candidate's own value and derivatives at `t0`, integrate over a span
//! chosen from the ODE's time scales, and report the largest difference
//! between the two relative to the solution's size. A candidate that does
//! not satisfy the ODE drifts away from the integrated one, so the check
//! catches a wrong answer (the seed's `3/2 sin 4t − 1/4 cos 4t + 1/4` for
//! `x'' − 4x' + 16x = 0`) even when its initial values are right; the
//! conditions themselves are verified exactly by the `ode` layer.
//!
//! It must not print or know the language; the `dsolve` builtin records
//! checks and `odelab run` prints the table.

use nalgebra::DMatrix;

use crate::cas::{self, Expr};
use crate::numeric::rk::{self, Abort, Fallible, Options, Tableau};
use crate::ode::linear::LinearOde;

/// Relative tolerance of a passing check: max |analytic − numeric| must
/// stay below this times max(1, max |analytic|).
pub const TOLERANCE: f64 = 1e-6;

/// One completed comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossCheck {
    /// The ODE as MATLAB text (`D2x + 16*x = 0`).
    pub ode: String,
    /// The interval integrated.
    pub span: (f64, f64),
    /// max |analytic − numeric| over the integrator's output points.
    pub max_error: f64,
    /// max |analytic| over the same points.
    pub scale: f64,
    /// Whether `max_error <= TOLERANCE * max(1, scale)`.
    pub passed: bool,
    /// Steps the integrator took.
    pub steps: u64,
}

/// Why a check could not be run (not a failure: nothing was compared).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Skip {
    /// The answer still has arbitrary constants or symbolic parameters.
    #[error("the answer is not numeric: it has {0}")]
    NotNumeric(String),
    /// The forcing or the solution could not be evaluated at some time.
    #[error("cannot evaluate {0} numerically")]
    NotEvaluable(String),
    /// The integrator stopped (it reports why).
    #[error("the integrator stopped: {0}")]
    Integrator(String),
    /// An ODE of order 0 has nothing to integrate.
    #[error("not a differential equation")]
    NoOrder,
}

/// One equation's left side as MATLAB's legacy text: `4*D2x + 8*Dx + 12*x`;
/// `coeffs[j][k]` multiplies the k-th derivative of `unknowns[j]`.
fn lhs_text(coeffs: &[Vec<Expr>], unknowns: &[String]) -> String {
    let mut terms = Vec::new();
    for (row, unknown) in coeffs.iter().zip(unknowns) {
        for (k, a) in row.iter().enumerate().rev() {
            if a.is_zero() {
                continue;
            }
            let d = match k {
                0 => unknown.clone(),
                1 => format!("D{unknown}"),
                _ => format!("D{k}{unknown}"),
            };
            let text = cas::to_matlab(a);
            terms.push(if text == "1" {
                d
            } else if text == "-1" {
                format!("-{d}")
            } else if text
                .char_indices()
                .any(|(i, c)| i > 0 && (c == '+' || c == '-'))
            {
                format!("({text})*{d}")
            } else {
                format!("{text}*{d}")
            });
        }
    }
    terms.join(" + ").replace("+ -", "- ")
}

/// The ODE as MATLAB's legacy text: `4*D2x + 8*Dx + 12*x = 36`.
pub fn ode_text(ode: &LinearOde) -> String {
    format!(
        "{} = {}",
        lhs_text(
            std::slice::from_ref(&ode.coeffs),
            std::slice::from_ref(&ode.unknown)
        ),
        cas::to_matlab(&ode.forcing)
    )
}

fn constant(e: &Expr, what: &str) -> Result<f64, Skip> {
    e.eval_f64(&|_| None)
        .filter(|v| v.is_finite())
        .ok_or_else(|| Skip::NotNumeric(format!("{what} {}", cas::to_matlab(e))))
}

/// The span to integrate from `t0`, from the eigenvalues of the system's
/// state matrix (for one ODE, the companion matrix of its characteristic
/// polynomial): about three periods of the slowest oscillation or five
/// time constants of the slowest decay, shorter when a mode grows (so
/// that the solution stays representable), within [0.5, 20].
fn span_from(state: &DMatrix<f64>, t0: f64) -> (f64, f64) {
    let mut base: f64 = 0.0;
    let mut growth: f64 = 0.0;
    if state.nrows() > 0 {
        for l in state.complex_eigenvalues().iter() {
            if l.im.abs() > 1e-9 {
                base = base.max(3.0 * std::f64::consts::TAU / l.im.abs());
            }
            if l.re < -1e-9 {
                base = base.max(5.0 / -l.re);
            } else if l.re > 1e-9 {
                growth = growth.max(l.re);
            }
        }
    }
    let mut span = if base > 0.0 { base } else { 10.0 };
    if growth > 0.0 {
        span = span.min(6.0 / growth);
    }
    (t0, t0 + span.clamp(0.5, 20.0))
}

/// A linear system `Σ_j Σ_k c_ijk x_j^(k) = f_i` in first-order form:
/// the state holds each unknown's derivatives below its highest order.
struct FirstOrder {
    /// Highest derivative order of each unknown.
    orders: Vec<usize>,
    /// Where each unknown's derivatives start in the state.
    offsets: Vec<usize>,
    /// `A⁻¹`: A holds the coefficients of the highest derivatives.
    lead_inverse: DMatrix<f64>,
    /// `L`: the coefficients of the state in each equation.
    lower: DMatrix<f64>,
    /// The forcing of each equation.
    forcing: Vec<Expr>,
}

impl FirstOrder {
    fn new(coeffs: &[Vec<Vec<Expr>>], forcing: Vec<Expr>) -> Result<FirstOrder, Skip> {
        let m = forcing.len();
        let unknowns = coeffs.first().map_or(0, Vec::len);
        if m != unknowns || m == 0 {
            return Err(Skip::NotNumeric(format!(
                "{m} equations for {unknowns} unknowns"
            )));
        }
        let orders: Vec<usize> = (0..m)
            .map(|j| {
                coeffs
                    .iter()
                    .filter_map(|eq| eq[j].iter().rposition(|c| !c.is_zero()))
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        if orders.contains(&0) {
            return Err(Skip::NoOrder);
        }
        let mut offsets = Vec::with_capacity(m);
        let mut size = 0;
        for &n in &orders {
            offsets.push(size);
            size += n;
        }
        let mut lead = DMatrix::zeros(m, m);
        let mut lower = DMatrix::zeros(m, size);
        for (i, eq) in coeffs.iter().enumerate() {
            for (j, row) in eq.iter().enumerate() {
                for (k, c) in row.iter().enumerate() {
                    if c.is_zero() {
                        continue;
                    }
                    let v = constant(c, "the coefficient")?;
                    if k == orders[j] {
                        lead[(i, j)] = v;
                    } else {
                        lower[(i, offsets[j] + k)] = v;
                    }
                }
            }
        }
        let lead_inverse = lead.try_inverse().ok_or_else(|| {
            Skip::NotNumeric("a singular matrix of highest-derivative coefficients".into())
        })?;
        Ok(FirstOrder {
            orders,
            offsets,
            lead_inverse,
            lower,
            forcing,
        })
    }

    fn size(&self) -> usize {
        self.lower.ncols()
    }

    /// The state matrix of the homogeneous system (for the span).
    fn state_matrix(&self) -> DMatrix<f64> {
        let n = self.size();
        let mut f = DMatrix::zeros(n, n);
        let top = -(&self.lead_inverse * &self.lower);
        for (j, (&off, &order)) in self.offsets.iter().zip(&self.orders).enumerate() {
            for k in 0..order - 1 {
                f[(off + k, off + k + 1)] = 1.0;
            }
            for c in 0..n {
                f[(off + order - 1, c)] = top[(j, c)];
            }
        }
        f
    }
}

/// Compare a system's solution (`values[j]` solves for `unknowns[j]`)
/// with Dormand–Prince on the equations (`lhs - rhs` each), from the
/// solution's own state at `t0`.
pub fn check_system(
    values: &[Expr],
    unknowns: &[String],
    equations: &[Expr],
    var: &str,
    t0: f64,
    span: Option<(f64, f64)>,
) -> Result<CrossCheck, Skip> {
    let mut coeffs = Vec::with_capacity(equations.len());
    let mut forcing = Vec::with_capacity(equations.len());
    let mut texts = Vec::with_capacity(equations.len());
    for e in equations {
        let (c, f) = crate::ode::linear::extract_many(e, unknowns, var)
            .map_err(|e| Skip::NotNumeric(e.to_string()))?;
        texts.push(format!(
            "{} = {}",
            lhs_text(&c, unknowns),
            cas::to_matlab(&f)
        ));
        coeffs.push(c);
        forcing.push(f);
    }
    compare(values, &coeffs, forcing, var, t0, span, texts.join("; "))
}

/// Compare `solution` with Dormand–Prince on `ode`, starting at `t0` from
/// the solution's own initial values, over `span` (default: from the
/// ODE's time scales).
pub fn check(
    solution: &Expr,
    ode: &LinearOde,
    t0: f64,
    span: Option<(f64, f64)>,
) -> Result<CrossCheck, Skip> {
    compare(
        std::slice::from_ref(solution),
        &[vec![ode.coeffs.clone()]],
        vec![ode.forcing.clone()],
        &ode.var,
        t0,
        span,
        ode_text(ode),
    )
}

fn compare(
    values: &[Expr],
    coeffs: &[Vec<Vec<Expr>>],
    forcing: Vec<Expr>,
    var: &str,
    t0: f64,
    span: Option<(f64, f64)>,
    text: String,
) -> Result<CrossCheck, Skip> {
    let mut free: Vec<String> = values
        .iter()
        .chain(&forcing)
        .flat_map(Expr::symbols)
        .filter(|s| &**s != var)
        .map(|s| s.to_string())
        .collect();
    if !free.is_empty() {
        free.sort();
        free.dedup();
        return Err(Skip::NotNumeric(free.join(", ")));
    }
    let system = FirstOrder::new(coeffs, forcing)?;
    if values.len() != system.orders.len() {
        return Err(Skip::NotNumeric("a solution for every unknown".into()));
    }
    let at = |e: &Expr, t: f64| e.eval_f64(&|s| (s == var).then_some(t));
    // The initial state from the candidate itself.
    let mut y0 = vec![0.0; system.size()];
    for (j, value) in values.iter().enumerate() {
        let mut derivative = value.clone();
        for k in 0..system.orders[j] {
            y0[system.offsets[j] + k] =
                at(&derivative, t0)
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        Skip::NotEvaluable(format!("derivative {k} of the solution at t = {t0}"))
                    })?;
            derivative = cas::differentiate(&derivative, var);
        }
    }
    let span = span.unwrap_or_else(|| span_from(&system.state_matrix(), t0));
    let m = system.orders.len();
    let mut rest = vec![0.0; m];
    let rhs = Fallible(|t: f64, y: &[f64], dy: &mut [f64]| {
        for (i, (forcing, r)) in system.forcing.iter().zip(rest.iter_mut()).enumerate() {
            let mut acc = at(forcing, t).filter(|v| v.is_finite()).ok_or(Abort)?;
            for (c, &v) in system.lower.row(i).iter().zip(y) {
                acc -= c * v;
            }
            *r = acc;
        }
        for j in 0..m {
            let (off, order) = (system.offsets[j], system.orders[j]);
            dy[off..off + order - 1].copy_from_slice(&y[off + 1..off + order]);
            dy[off + order - 1] = (0..m).map(|i| system.lead_inverse[(j, i)] * rest[i]).sum();
        }
        Ok(())
    });
    let opts = Options {
        rel_tol: 1e-10,
        abs_tol: vec![1e-12],
        ..Options::default()
    };
    let sol = rk::solve(
        &Tableau::dormand_prince(),
        rhs,
        &[span.0, span.1],
        &y0,
        &opts,
        None,
    )
    .map_err(|e| match e {
        rk::Error::Aborted { .. } => Skip::NotEvaluable("the forcing".into()),
        other => Skip::Integrator(other.to_string()),
    })?;
    let n = system.size();
    let mut max_error: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for (row, &t) in sol.t.iter().enumerate() {
        for (j, value) in values.iter().enumerate() {
            let exact = at(value, t)
                .filter(|v| v.is_finite())
                .ok_or_else(|| Skip::NotEvaluable(format!("the solution at t = {t}")))?;
            max_error = max_error.max((exact - sol.y[row * n + system.offsets[j]]).abs());
            scale = scale.max(exact.abs());
        }
    }
    Ok(CrossCheck {
        ode: text,
        span,
        max_error,
        scale,
        passed: max_error <= TOLERANCE * scale.max(1.0),
        steps: sol.stats.n_steps,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::input::from_strings;
    use crate::ode::linear::extract;

    fn ode_of(text: &str) -> LinearOde {
        let p = from_strings(&[text.to_string()]).unwrap();
        extract(&p.equations[0], &p.unknowns[0], &p.var).unwrap()
    }

    fn expr(text: &str) -> Expr {
        cas::lower(&crate::syntax::parse_expression_at(text, 0).unwrap()).unwrap()
    }

    #[test]
    fn the_course_answer_passes_and_the_seed_mistake_fails() {
        let ode = ode_of("D2x + 16*x = 0");
        let ok = check(&expr("3/2*sin(4*t)"), &ode, 0.0, None).unwrap();
        assert!(ok.passed, "{ok:?}");
        assert_eq!(ok.ode, "D2x + 16*x = 0");
        // The seed's "solution" of x'' - 4x' + 16x = 0 starts at x(0) = 0,
        // x'(0) = 6 but is not a solution.
        let seed = check(
            &expr("3/2*sin(4*t) - 1/4*cos(4*t) + 1/4"),
            &ode_of("D2x - 4*Dx + 16*x = 0"),
            0.0,
            None,
        )
        .unwrap();
        assert!(!seed.passed);
        assert!(seed.max_error > 1.0);
    }

    #[test]
    fn forced_and_growing() {
        // 4x'' + 8x' + 12x = 36 from rest: x = 3 - 3 e^{-t}(cos √2 t + sin(√2 t)/√2).
        let c = check(
            &expr("3 - 3*exp(-t)*(cos(sqrt(2)*t) + sin(sqrt(2)*t)/sqrt(2))"),
            &ode_of("4*D2x + 8*Dx + 12*x = 36"),
            0.0,
            None,
        )
        .unwrap();
        assert!(c.passed, "{c:?}");
        // Growing: x'' - 4x' + 16x = 0, x = √3 e^{2t} sin(2√3 t) (hand).
        let g = check(
            &expr("sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)"),
            &ode_of("D2x - 4*Dx + 16*x = 0"),
            0.0,
            None,
        )
        .unwrap();
        assert!(g.passed, "{g:?}");
        assert!(g.span.1 <= 3.0 + 1e-12, "growth 2 limits the span to 6/2");
    }

    #[test]
    fn systems() {
        // x1'' = -2 x1 + x2, x2'' = x1 - 2 x2 from x1 = 1, rest 0 (hand:
        // modes 1 and sqrt(3), x1 = (cos t + cos(sqrt(3) t))/2).
        let p = from_strings(&[
            "D2x1 + 2*x1 - x2 = 0".to_string(),
            "D2x2 - x1 + 2*x2 = 0".to_string(),
        ])
        .unwrap();
        let good = [
            expr("cos(t)/2 + cos(sqrt(3)*t)/2"),
            expr("cos(t)/2 - cos(sqrt(3)*t)/2"),
        ];
        let c = check_system(&good, &p.unknowns, &p.equations, &p.var, 0.0, None).unwrap();
        assert!(c.passed, "{c:?}");
        assert_eq!(c.ode, "D2x1 + 2*x1 - x2 = 0; -x1 + D2x2 + 2*x2 = 0");
        // Swapping the modes' signs breaks it.
        let bad = [
            expr("cos(t)/2 + cos(sqrt(3)*t)/2"),
            expr("cos(t)/2 + cos(sqrt(3)*t)/2"),
        ];
        let c = check_system(&bad, &p.unknowns, &p.equations, &p.var, 0.0, None).unwrap();
        assert!(!c.passed);
        // First order: x' = y, y' = -x from (1, 0).
        let q = from_strings(&["Dx = y".to_string(), "Dy = -x".to_string()]).unwrap();
        let c = check_system(
            &[expr("cos(t)"), expr("-sin(t)")],
            &q.unknowns,
            &q.equations,
            &q.var,
            0.0,
            None,
        )
        .unwrap();
        assert!(c.passed, "{c:?}");
    }

    #[test]
    fn symbols_skip() {
        let e = check(&expr("C1*cos(4*t)"), &ode_of("D2x + 16*x = 0"), 0.0, None);
        assert_eq!(e, Err(Skip::NotNumeric("C1".into())));
    }

    /// The span chosen for one homogeneous ODE with these coefficients
    /// (lowest order first), through the same state matrix as a check.
    fn default_span(coeffs: &[i64], t0: f64) -> (f64, f64) {
        let row: Vec<Expr> = coeffs.iter().map(|&c| Expr::int(c)).collect();
        let system = FirstOrder::new(&[vec![row]], vec![Expr::int(0)]).unwrap();
        span_from(&system.state_matrix(), t0)
    }

    #[test]
    fn spans() {
        // x'' + 16x: period π/2, three periods.
        let (_, b) = default_span(&[16, 0, 1], 0.0);
        assert!((b - 1.5 * std::f64::consts::PI).abs() < 1e-9);
        // x' + x: five time constants.
        assert_eq!(default_span(&[1, 1], 2.0), (2.0, 7.0));
        // x'' = 0: no time scale.
        assert_eq!(default_span(&[0, 0, 1], 0.0), (0.0, 10.0));
    }
}
