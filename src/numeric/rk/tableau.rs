//! Runge–Kutta methods as data: Butcher tableaus, and for the adaptive
//! pairs their error weights, step-control constants and continuous
//! extension.
//!
//! Owns: [`Tableau`] and its constructors, each citing its source, and
//! evaluating a step's interpolant. Must never hold an integration loop:
//! the adaptive engine (`adaptive.rs`) and the fixed-step runner
//! (`fixed.rs`) read these numbers and share `stages.rs`.
//!
//! Sources:
//! - J. R. Dormand and P. J. Prince, "A family of embedded Runge-Kutta
//!   formulae", J. Comput. Appl. Math. 6(1), 1980 (RK5(4)7FM); the
//!   fourth-order "free" interpolant MATLAB's `ntrp45` uses, as printed in
//!   Shampine & Reichelt, "The MATLAB ODE Suite", SIAM J. Sci. Comput.
//!   18(1), 1997.
//! - P. Bogacki and L. F. Shampine, "A 3(2) pair of Runge-Kutta formulas",
//!   Appl. Math. Lett. 2(4), 1989; its cubic Hermite interpolant (MATLAB's
//!   `ntrp23`).
//! - Euler (1768), Heun's improved Euler (1900) and Kutta's classical
//!   fourth-order method (1901), as in Hairer, Nørsett & Wanner, "Solving
//!   Ordinary Differential Equations I", §II.1.

use std::sync::Arc;

/// A Runge–Kutta method: nodes `c`, coupling `a` (strictly lower
/// triangular), weights `b`, and for the adaptive pairs their embedded
/// error estimate and continuous extension.
#[derive(Debug, Clone, PartialEq)]
pub struct Tableau {
    name: &'static str,
    order: u32,
    c: Vec<f64>,
    a: Vec<Vec<f64>>,
    b: Vec<f64>,
    /// Shared, so that every solution's interpolant refers to it
    /// instead of copying it.
    adaptive: Option<Arc<Adaptive>>,
}

/// What an adaptive, first-same-as-last pair adds to its tableau. The last
/// stage is `f(t + h, y_new)`, so its row of `a` equals `b`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Adaptive {
    /// `b - b̂`: the local error estimate is `h * Σ error[i] k[i]`.
    pub(crate) error: Vec<f64>,
    /// `1 / (embedded order + 1)`, MATLAB's `pow`.
    pub(crate) exponent: f64,
    /// Smallest factor the first failure of a step may shrink it by
    /// (ode45: 0.1, ode23: 0.5).
    pub(crate) first_shrink_floor: f64,
    /// Default number of output points per step (odeset `Refine`).
    pub(crate) refine: usize,
    /// `bi[i][j]` multiplies `s^(j+1) h k[i]` in `y(t + s h)`.
    pub(crate) interpolant: Vec<Vec<f64>>,
    /// `interpolant` padded to [`MAX_DEGREE`] powers per stage.
    padded: Vec<[f64; MAX_DEGREE]>,
}

/// Highest power of `s` an interpolant may have (ode45's is quartic).
const MAX_DEGREE: usize = 4;

/// Most stages an adaptive pair may have (ode45 has seven).
const MAX_STAGES: usize = 8;

impl Tableau {
    /// Dormand–Prince 5(4), MATLAB's ode45: seven stages, first same as
    /// last, local extrapolation (the fifth-order result is propagated),
    /// fourth-order free interpolant, Refine 4.
    pub fn dormand_prince() -> Tableau {
        let b = vec![
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
            0.0,
        ];
        Tableau {
            name: "Dormand-Prince 5(4)",
            order: 5,
            c: vec![0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0],
            a: vec![
                vec![],
                vec![0.2],
                vec![3.0 / 40.0, 9.0 / 40.0],
                vec![44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
                vec![
                    19372.0 / 6561.0,
                    -25360.0 / 2187.0,
                    64448.0 / 6561.0,
                    -212.0 / 729.0,
                ],
                vec![
                    9017.0 / 3168.0,
                    -355.0 / 33.0,
                    46732.0 / 5247.0,
                    49.0 / 176.0,
                    -5103.0 / 18656.0,
                ],
                b[..6].to_vec(),
            ],
            b,
            adaptive: Some(Arc::new(Adaptive::new(
                vec![
                    71.0 / 57600.0,
                    0.0,
                    -71.0 / 16695.0,
                    71.0 / 1920.0,
                    -17253.0 / 339200.0,
                    22.0 / 525.0,
                    -1.0 / 40.0,
                ],
                1.0 / 5.0,
                0.1,
                4,
                vec![
                    vec![1.0, -183.0 / 64.0, 37.0 / 12.0, -145.0 / 128.0],
                    vec![0.0, 0.0, 0.0, 0.0],
                    vec![0.0, 1500.0 / 371.0, -1000.0 / 159.0, 1000.0 / 371.0],
                    vec![0.0, -125.0 / 32.0, 125.0 / 12.0, -375.0 / 64.0],
                    vec![0.0, 9477.0 / 3392.0, -729.0 / 106.0, 25515.0 / 6784.0],
                    vec![0.0, -11.0 / 7.0, 11.0 / 3.0, -55.0 / 28.0],
                    vec![0.0, 1.5, -4.0, 2.5],
                ],
            ))),
        }
    }

    /// Bogacki–Shampine 3(2), MATLAB's ode23: four stages, first same as
    /// last, local extrapolation, cubic Hermite interpolant, Refine 1.
    pub fn bogacki_shampine() -> Tableau {
        let b = vec![2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0];
        Tableau {
            name: "Bogacki-Shampine 3(2)",
            order: 3,
            c: vec![0.0, 0.5, 0.75, 1.0],
            a: vec![vec![], vec![0.5], vec![0.0, 0.75], b[..3].to_vec()],
            b,
            adaptive: Some(Arc::new(Adaptive::new(
                vec![-5.0 / 72.0, 1.0 / 12.0, 1.0 / 9.0, -1.0 / 8.0],
                1.0 / 3.0,
                0.5,
                1,
                vec![
                    vec![1.0, -4.0 / 3.0, 5.0 / 9.0],
                    vec![0.0, 1.0, -2.0 / 3.0],
                    vec![0.0, 4.0 / 3.0, -8.0 / 9.0],
                    vec![0.0, -1.0, 1.0],
                ],
            ))),
        }
    }

    /// Forward Euler, order 1: `y_{n+1} = y_n + h f(t_n, y_n)`.
    pub fn euler() -> Tableau {
        Tableau::explicit("Euler", 1, vec![0.0], vec![vec![]], vec![1.0])
    }

    /// Heun's improved Euler, order 2: an Euler predictor, then the
    /// trapezoidal average of the two slopes.
    pub fn heun() -> Tableau {
        Tableau::explicit(
            "Heun (improved Euler)",
            2,
            vec![0.0, 1.0],
            vec![vec![], vec![1.0]],
            vec![0.5, 0.5],
        )
    }

    /// The classical fourth-order Runge–Kutta method.
    pub fn rk4() -> Tableau {
        Tableau::explicit(
            "classical Runge-Kutta 4",
            4,
            vec![0.0, 0.5, 0.5, 1.0],
            vec![vec![], vec![0.5], vec![0.0, 0.5], vec![0.0, 0.0, 1.0]],
            vec![1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
        )
    }

    fn explicit(
        name: &'static str,
        order: u32,
        c: Vec<f64>,
        a: Vec<Vec<f64>>,
        b: Vec<f64>,
    ) -> Tableau {
        Tableau {
            name,
            order,
            c,
            a,
            b,
            adaptive: None,
        }
    }

    /// The method's name, for messages.
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Order of the propagated solution.
    pub fn order(&self) -> u32 {
        self.order
    }

    /// Number of stages (function evaluations per step, less one for a
    /// first-same-as-last pair after its first step).
    pub fn stages(&self) -> usize {
        self.c.len()
    }

    /// Whether the method has an error estimate and interpolant, so
    /// [`super::solve`] can use it.
    pub fn is_adaptive(&self) -> bool {
        self.adaptive.is_some()
    }

    /// Default output points per step (odeset `Refine`): 4 for ode45, 1
    /// for ode23 and the fixed-step methods.
    pub fn default_refine(&self) -> usize {
        self.adaptive.as_ref().map_or(1, |a| a.refine)
    }

    pub(crate) fn c(&self) -> &[f64] {
        &self.c
    }

    pub(crate) fn a(&self) -> &[Vec<f64>] {
        &self.a
    }

    pub(crate) fn b(&self) -> &[f64] {
        &self.b
    }

    pub(crate) fn adaptive(&self) -> Option<&Arc<Adaptive>> {
        self.adaptive.as_ref()
    }

    /// Whether the last stage is `f(t + h, y_new)`, reusable as the next
    /// step's first.
    pub(crate) fn fsal(&self) -> bool {
        let s = self.c.len();
        s > 1 && self.c[s - 1] == 1.0 && self.a[s - 1].as_slice() == &self.b[..s - 1]
    }
}

impl Adaptive {
    /// The adaptive data; at most [`MAX_STAGES`] stages and an
    /// interpolant of degree at most [`MAX_DEGREE`] (both checked by the
    /// tests of every constructor).
    fn new(
        error: Vec<f64>,
        exponent: f64,
        first_shrink_floor: f64,
        refine: usize,
        interpolant: Vec<Vec<f64>>,
    ) -> Adaptive {
        let padded = interpolant
            .iter()
            .take(MAX_STAGES)
            .map(|row| {
                let mut p = [0.0; MAX_DEGREE];
                for (pj, &b) in p.iter_mut().zip(row) {
                    *pj = b;
                }
                p
            })
            .collect();
        Adaptive {
            error,
            exponent,
            first_shrink_floor,
            refine,
            interpolant,
            padded,
        }
    }

    /// One step's interpolant as a polynomial in `s`, MATLAB's
    /// `ntrp45`/`ntrp23` form `y + K (h BI) [s; s²; s³; s⁴]`:
    /// `q[c * 4 + j]` becomes the coefficient of `s^(j+1)` in component
    /// `c`, `Σ_i (scale bi[i][j]) k_i[c]` in stage order, from the stage
    /// slopes `k` (stage-major, `k[i * n + c]`). With `scale = h` it gives
    /// the values ([`Self::value`]), with `scale = 1` the slopes
    /// ([`Self::slope`]). Formed once per step, it makes each output point
    /// cost four multiply-adds per component, however many stages the
    /// pair has; the fixed width of four keeps every inner loop a whole
    /// vector operation, whatever `n` is.
    pub(crate) fn polynomial(&self, k: &[f64], scale: f64, n: usize, q: &mut Vec<f64>) {
        let stages = self.padded.len().min(k.len() / n.max(1));
        let mut w = [[0.0; MAX_DEGREE]; MAX_STAGES];
        for (wi, bi) in w.iter_mut().zip(&self.padded[..stages]) {
            for (wij, &b) in wi.iter_mut().zip(bi) {
                *wij = scale * b;
            }
        }
        q.clear();
        q.resize(MAX_DEGREE * n, 0.0);
        for (c, qc) in q.chunks_exact_mut(MAX_DEGREE).enumerate() {
            let mut acc = [0.0; MAX_DEGREE];
            for (i, wi) in w[..stages].iter().enumerate() {
                let kic = k[i * n + c];
                for j in 0..MAX_DEGREE {
                    acc[j] += wi[j] * kic;
                }
            }
            qc.copy_from_slice(&acc);
        }
    }

    /// `y(t + s h)` from the step's start `y` and its [`Self::polynomial`]
    /// `q` (scale `h`): `y + s (q_0 + s (q_1 + s (q_2 + s q_3)))`.
    pub(crate) fn value(&self, q: &[f64], y: &[f64], s: f64, out: &mut [f64]) {
        for ((o, &yc), qc) in out.iter_mut().zip(y).zip(q.chunks_exact(MAX_DEGREE)) {
            *o = yc + s * (qc[0] + s * (qc[1] + s * (qc[2] + s * qc[3])));
        }
    }

    /// `y'(t + s h)` from the step's [`Self::polynomial`] `q` with scale 1:
    /// `q_0 + s (2 q_1 + s (3 q_2 + s 4 q_3))`.
    pub(crate) fn slope(&self, q: &[f64], s: f64, out: &mut [f64]) {
        for (o, qc) in out.iter_mut().zip(q.chunks_exact(MAX_DEGREE)) {
            *o = qc[0] + s * (2.0 * qc[1] + s * (3.0 * qc[2] + s * (4.0 * qc[3])));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Tableau;

    /// Row sums of `a` are the nodes, weights sum to one, error weights to
    /// zero, and the interpolant reaches `b` at `s = 1`.
    #[test]
    fn tableaus_are_consistent() {
        for t in [
            Tableau::dormand_prince(),
            Tableau::bogacki_shampine(),
            Tableau::euler(),
            Tableau::heun(),
            Tableau::rk4(),
        ] {
            for (row, &c) in t.a().iter().zip(t.c()) {
                assert!((row.iter().sum::<f64>() - c).abs() < 1e-14, "{}", t.name());
            }
            assert!((t.b().iter().sum::<f64>() - 1.0).abs() < 1e-14);
            if let Some(ad) = t.adaptive() {
                assert!(t.fsal());
                assert!(ad.error.iter().sum::<f64>().abs() < 1e-14);
                assert!(ad.interpolant.len() <= super::MAX_STAGES);
                assert!(ad.interpolant.iter().all(|r| r.len() <= super::MAX_DEGREE));
                for (bi, row) in ad.interpolant.iter().zip(t.b()) {
                    assert!((bi.iter().sum::<f64>() - row).abs() < 1e-14);
                }
            }
        }
    }
}
