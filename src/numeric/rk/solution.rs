//! What an integration returns: the output points, the events, statistics,
//! why it stopped, and every accepted step with the data its interpolant
//! needs, so [`deval`] can evaluate the solution anywhere inside.
//!
//! Owns: [`Solution`], [`Stats`] (printed as MATLAB's three `Stats` lines,
//! six for an implicit method), [`StopReason`] and `deval` (MATLAB's
//! `deval.m` semantics: exact values at mesh points, the step's interpolant
//! on the right-open interval `[t_i, t_{i+1})`, an error outside
//! `[t0, tf]`). The mesh carries either Runge–Kutta stage slopes or the
//! backward differences of the stiff solver (`numeric::stiff`), whose
//! interpolant that module evaluates. Must never integrate.

use std::fmt;
use std::sync::Arc;

use super::options::{Error, Warning};
use super::tableau::{Adaptive, Tableau};
use crate::numeric::stiff::dense as backward;

/// Counts as MATLAB's `odeset('Stats', 'on')` reports them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub n_steps: u64,
    /// Rejected step attempts.
    pub n_failed: u64,
    /// Calls of `f` (for ode45: one at `t0`, six per attempted step, and
    /// one more at `t0` with a mass matrix).
    pub n_fevals: u64,
    /// The linear algebra of an implicit method (ode15s); `None` for the
    /// explicit ones.
    pub implicit: Option<ImplicitStats>,
}

/// What MATLAB's implicit solvers count besides steps and evaluations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ImplicitStats {
    /// Jacobians formed (MATLAB's `npds`): by finite differences or by
    /// calling the `Jacobian` function; a constant Jacobian is not counted.
    pub n_jacobians: u64,
    /// LU factorisations of the iteration matrix (`ndecomps`).
    pub n_lu: u64,
    /// Linear systems solved with those factors (`nsolves`).
    pub n_solves: u64,
}

impl fmt::Display for Stats {
    /// MATLAB's three lines (six for an implicit method), without a
    /// trailing newline.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} successful steps\n{} failed attempts\n{} function evaluations",
            self.n_steps, self.n_failed, self.n_fevals
        )?;
        if let Some(i) = &self.implicit {
            write!(
                f,
                "\n{} partial derivatives\n{} LU decompositions\n{} solutions of linear systems",
                i.n_jacobians, i.n_lu, i.n_solves
            )?;
        }
        Ok(())
    }
}

/// Why the integration ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// It reached the end of `tspan`.
    Finished,
    /// A terminal event occurred; `index` is its 0-based position in the
    /// event function's values (MATLAB's `ie` is this plus one).
    TerminalEvent {
        /// Which event.
        index: usize,
    },
    /// The step size fell below `16 eps(t)` (see [`Error::StepTooSmall`]).
    StepTooSmall,
}

/// The result of an integration. State vectors are stored row-major:
/// row `i` of `y` is the state at `t[i]`, as in MATLAB's `[t, y]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Components of the state.
    pub n_eq: usize,
    /// Output times: every step plus `Refine - 1` interpolated points
    /// inside each when `tspan` has two elements, otherwise exactly the
    /// `tspan` points reached (and a terminal event's time).
    pub t: Vec<f64>,
    /// States at `t`, row-major (`t.len() × n_eq`).
    pub y: Vec<f64>,
    /// Event times, in the order found.
    pub te: Vec<f64>,
    /// States at the events, row-major.
    pub ye: Vec<f64>,
    /// Which event function value crossed zero, 0-based.
    pub ie: Vec<usize>,
    /// Steps, failures, function evaluations.
    pub stats: Stats,
    /// Why it ended.
    pub stop: StopReason,
    /// Things worth telling the user.
    pub warnings: Vec<Warning>,
    pub(crate) mesh: Mesh,
}

/// The accepted steps: MATLAB's `sol.x`, `sol.y` and the data the
/// interpolant reads (`sol.idata.f3d` for ode45/ode23, `sol.idata.dif3d`
/// for ode15s).
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Mesh {
    pub(crate) t: Vec<f64>,
    pub(crate) y: Vec<f64>,
    /// Per step, `stages × n_eq` values, stage-major: Runge–Kutta slopes,
    /// or for [`Interpolant::BackwardDifferences`] the differences
    /// `∇^1 … ∇^stages` of the step's end value (zero beyond its order).
    pub(crate) k: Vec<f64>,
    pub(crate) stages: usize,
    pub(crate) interpolant: Option<Interpolant>,
}

/// How a step's continuous extension is formed from [`Mesh::k`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Interpolant {
    /// A Runge–Kutta pair's continuous extension from the step's start.
    RungeKutta(Arc<Adaptive>),
    /// The backward-difference (Newton) polynomial through the step's end,
    /// as MATLAB's `ntrp15s` (see `numeric::stiff::dense`).
    BackwardDifferences,
}

impl Solution {
    /// Output `t`, `y` over `mesh`, with no events yet, no statistics, and
    /// finished: what each solver starts from or builds at the end.
    pub(crate) fn new(n_eq: usize, t: Vec<f64>, y: Vec<f64>, mesh: Mesh) -> Solution {
        Solution {
            n_eq,
            t,
            y,
            te: Vec::new(),
            ye: Vec::new(),
            ie: Vec::new(),
            stats: Stats::default(),
            stop: StopReason::Finished,
            warnings: Vec::new(),
            mesh,
        }
    }

    /// Number of output points.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no output points (never, for a successful call).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The state at output point `i`, or `None` past the end.
    pub fn row(&self, i: usize) -> Option<&[f64]> {
        self.y.get(i * self.n_eq..(i + 1) * self.n_eq)
    }

    /// Component `j` at every output point (a column of MATLAB's `y`), or
    /// `None` past the last component.
    pub fn component(&self, j: usize) -> Option<Vec<f64>> {
        (j < self.n_eq).then(|| self.y.iter().skip(j).step_by(self.n_eq).copied().collect())
    }

    /// The state at event `i`.
    pub fn event_row(&self, i: usize) -> Option<&[f64]> {
        self.ye.get(i * self.n_eq..(i + 1) * self.n_eq)
    }

    /// The accepted step times, MATLAB's `sol.x`.
    pub fn mesh_t(&self) -> &[f64] {
        &self.mesh.t
    }

    /// The states at [`Self::mesh_t`], row-major (MATLAB's `sol.y'`).
    pub fn mesh_y(&self) -> &[f64] {
        &self.mesh.y
    }

    /// The stage slopes of every accepted step (MATLAB's `sol.idata.f3d`):
    /// per step, `stages × n_eq` values, stage-major. Empty for a
    /// fixed-step solution.
    pub fn mesh_slopes(&self) -> &[f64] {
        &self.mesh.k
    }

    /// A solution rebuilt from its mesh alone — MATLAB's `sol.x`, `sol.y`
    /// and `sol.idata.f3d` as [`Self::mesh_t`], [`Self::mesh_y`] and
    /// [`Self::mesh_slopes`] gave them — enough for [`deval`]. The output
    /// points are the mesh; statistics and events are not kept.
    /// [`Error::BadMesh`] when the sizes do not fit `method` and `n_eq`.
    pub fn from_mesh(
        method: &Tableau,
        n_eq: usize,
        t: Vec<f64>,
        y: Vec<f64>,
        k: Vec<f64>,
    ) -> Result<Solution, Error> {
        let interp = method.adaptive().ok_or(Error::NoDenseOutput)?.clone();
        let stages = method.stages();
        let steps = t.len().saturating_sub(1);
        let fits = n_eq > 0
            && !t.is_empty()
            && y.len() == t.len() * n_eq
            && k.len() == steps * stages * n_eq;
        let monotone = t.windows(2).all(|w| w[1] > w[0]) || t.windows(2).all(|w| w[1] < w[0]);
        if !fits || !monotone || t.iter().chain(&y).any(|v| !v.is_finite()) {
            return Err(Error::BadMesh);
        }
        let mesh = Mesh {
            t: t.clone(),
            y: y.clone(),
            k,
            stages,
            interpolant: Some(Interpolant::RungeKutta(interp)),
        };
        Ok(Solution::new(n_eq, t, y, mesh))
    }

    /// A solution rebuilt from an ode15s mesh: times `t`, states `y`
    /// (row-major) and, per step, the [`backward::COLUMNS`] backward
    /// differences of its end value as [`Self::mesh_slopes`] gave them
    /// (MATLAB's `sol.idata.dif3d`). [`Error::BadMesh`] when the sizes do
    /// not fit or a value is not finite.
    pub fn from_backward_differences(
        n_eq: usize,
        t: Vec<f64>,
        y: Vec<f64>,
        dif: Vec<f64>,
    ) -> Result<Solution, Error> {
        let stages = backward::COLUMNS;
        let steps = t.len().saturating_sub(1);
        let fits = n_eq > 0
            && !t.is_empty()
            && y.len() == t.len() * n_eq
            && dif.len() == steps * stages * n_eq;
        let monotone = t.windows(2).all(|w| w[1] > w[0]) || t.windows(2).all(|w| w[1] < w[0]);
        if !fits || !monotone || t.iter().chain(&y).chain(&dif).any(|v| !v.is_finite()) {
            return Err(Error::BadMesh);
        }
        let mesh = Mesh {
            t: t.clone(),
            y: y.clone(),
            k: dif,
            stages,
            interpolant: Some(Interpolant::BackwardDifferences),
        };
        Ok(Solution::new(n_eq, t, y, mesh))
    }

    /// The solution at each of `x`, row-major (`x.len() × n_eq`).
    pub fn deval(&self, x: &[f64]) -> Result<Vec<f64>, Error> {
        self.evaluate(x, false)
    }

    /// The derivative of the interpolant at each of `x` (MATLAB's second
    /// output of `deval`), row-major.
    pub fn deval_derivative(&self, x: &[f64]) -> Result<Vec<f64>, Error> {
        self.evaluate(x, true)
    }

    fn evaluate(&self, x: &[f64], derivative: bool) -> Result<Vec<f64>, Error> {
        let mesh = &self.mesh;
        let interp = mesh.interpolant.as_ref().ok_or(Error::NoDenseOutput)?;
        let n = self.n_eq;
        let (Some(&from), Some(&to)) = (mesh.t.first(), mesh.t.last()) else {
            return Err(Error::NoDenseOutput);
        };
        let dir = if to < from { -1.0 } else { 1.0 };
        let last = mesh.t.len() - 1;
        let per_step = mesh.stages * n;
        let mut out = vec![0.0; x.len() * n];
        let (mut q, mut q_step) = (Vec::new(), None);
        for (&xi, row) in x.iter().zip(out.chunks_mut(n.max(1))) {
            let inside = dir * (xi - from) >= 0.0 && dir * (xi - to) <= 0.0;
            if !inside {
                return Err(Error::DevalOutside { t: xi, from, to });
            }
            // The last mesh point at or before xi (in the direction of
            // integration): xi lies in [t_i, t_{i+1}).
            let i = mesh.t.partition_point(|&tm| dir * (xi - tm) >= 0.0) - 1;
            if xi == mesh.t[i] && !derivative {
                row.copy_from_slice(&mesh.y[i * n..(i + 1) * n]);
                continue;
            }
            if last == 0 {
                // A solution that never took a step has no interpolant.
                return Err(Error::NoDenseOutput);
            }
            // At the final point use the last step, whose interpolant ends
            // there (s = 1); otherwise step i.
            let step = i.min(last.saturating_sub(1));
            let t0 = mesh.t[step];
            let h = mesh.t[step + 1] - t0;
            let s = (xi - t0) / h;
            let k = &mesh.k[step * per_step..(step + 1) * per_step];
            match interp {
                Interpolant::RungeKutta(ad) => {
                    // Points in the same step share its polynomial.
                    if q_step != Some(step) {
                        ad.polynomial(k, if derivative { 1.0 } else { h }, n, &mut q);
                        q_step = Some(step);
                    }
                    if derivative {
                        ad.slope(&q, s, row);
                    } else {
                        ad.value(&q, &mesh.y[step * n..(step + 1) * n], s, row);
                    }
                }
                Interpolant::BackwardDifferences => {
                    let end = &mesh.y[(step + 1) * n..(step + 2) * n];
                    if derivative {
                        backward::derivative(k, h, s - 1.0, row);
                    } else {
                        backward::value(end, k, s - 1.0, row);
                    }
                }
            }
        }
        Ok(out)
    }
}

/// MATLAB's `deval(sol, x)`: the solution at each of `x`, row-major.
pub fn deval(sol: &Solution, x: &[f64]) -> Result<Vec<f64>, Error> {
    sol.deval(x)
}
