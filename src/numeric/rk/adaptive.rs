//! The one adaptive Runge–Kutta engine: MATLAB's ode45/ode23 main loop,
//! driven by an adaptive [`Tableau`].
//!
//! Owns: checking the arguments (`odearguments.m`'s rules), the initial
//! step, the step-size control, output at refined or requested points,
//! calling event location, and the statistics. Must never contain a
//! method's coefficients (they are tableau data) nor copy this loop per
//! method.
//!
//! The rules, as in MATLAB's `ode45.m`/`ode23.m` (Shampine & Reichelt 1997):
//! - `threshold = AbsTol / RelTol`; the error of a step of size `h` is
//!   `|h| max_i |Σ E_j k_j|_i / max(|y_i|, |y_new_i|, threshold_i)`
//!   (`NormControl`: the 2-norm version), accepted when `≤ RelTol`.
//! - Initial step: `min(hmax, |tspan(2) - tspan(1)|)`, cut to `1/rh` where
//!   `rh = ‖f0 ./ max(|y0|, threshold)‖∞ / (0.8 RelTol^pow)`, at least `hmin`.
//! - `hmin = 16 eps(t)`; a step within 10 % of `tf` is stretched to it.
//! - First failure: `h ← max(hmin, h max(floor, 0.8 (RelTol/err)^pow))`;
//!   further failures of the same step halve it. After a step that never
//!   failed: `h ← h / max(1.25 (err/RelTol)^pow, 0.2)`.
//! - Statistics: one evaluation at `t0` (two with a mass matrix), then
//!   `stages - 1` per attempt (first same as last).
//!
//! Stiffness (not in MATLAB's ode45): Hairer's test from the DOPRI5 code
//! (Hairer, Nørsett & Wanner, "Solving Ordinary Differential Equations I",
//! 2nd ed., §IV.2 and the code's `STIFFNESS DETECTION`). For a pair whose
//! last two stages both sit at `c = 1` (Dormand–Prince), `h ρ` with
//! `ρ = ‖k7 - k6‖₂ / ‖g7 - g6‖₂` (`g_i` the stage arguments) estimates
//! `|h λ|` for the dominant eigenvalue `λ` of the Jacobian; DOPRI5's
//! stability region reaches about 3.3 along the negative real axis, so
//! `h ρ > 3.25` means the step is held down by stability. When that holds
//! on 15 accepted steps, with no run of 6 calm steps in between, the
//! solution gets one [`Warning::AppearsStiff`]. DOPRI5 tests every 1000th
//! step until the first positive test; here every accepted step is tested,
//! which costs one combination of the stages. The test only observes: the
//! steps, output and statistics are those without it.
//!
//! Cost: after the right-hand side, the work of a step is its stage
//! combinations (`stages.rs`), one pass over the components that forms
//! and weighs the error estimate together, one for the stiffness test,
//! the step's interpolant as a polynomial in `s` (formed once, MATLAB's
//! `ntrp45` form) and its values at the Refine points, and the appends
//! to the output — no allocation (the output vectors grow geometrically,
//! starting from room for 256 steps or the steps MaxStep allows) and no
//! temporary vector. Every sum is formed in the same order as a plain
//! loop over the stages would form it, so these are the bits of the
//! straightforward code; the one `powf` per step stays, since no cheaper
//! formula has its exact results.
//!
//! One deliberate difference: MATLAB accepts a step whose error estimate
//! is NaN (its test is `err > rtol`); here it counts as a failure, so a
//! step into a region where `f` is not finite shrinks, and ends in
//! [`Error::NonFinite`] if even `hmin` does not help.

use std::cell::{Cell, RefCell};
use std::sync::Arc;

use super::eps_of;
use super::events::{EventState, Events, StepView};
use super::mass::{Mass, System};
use super::options::{Error, ErrorNorm, Options, Warning, MAX_REFINE, MAX_STORED_VALUES};
use super::rhs::Rhs;
use super::short;
use super::solution::{Interpolant, Mesh, Solution, Stats, StopReason};
use super::stages::{fold, Weights, Work};
use super::tableau::{Adaptive, Tableau};

/// Integrate `y' = f(t, y)` (or `M y' = f(t, y)` with `opts.mass`) over
/// `tspan` from `y0` with an adaptive pair — MATLAB's
/// `ode45(f, tspan, y0, opts)` for [`Tableau::dormand_prince`] and
/// `ode23` for [`Tableau::bogacki_shampine`].
///
/// `tspan` is `[t0, tf]` (output at every step, refined) or longer and
/// monotone (output exactly there); `tf < t0` integrates backward.
///
/// ```
/// use odelab::numeric::rk::{solve, Options, Tableau};
/// let sol = solve(&Tableau::dormand_prince(), |_t: f64, y: &[f64], dy: &mut [f64]| dy[0] = -y[0],
///                 &[0.0, 1.0], &[1.0], &Options::default(), None).unwrap();
/// assert_eq!(sol.len() as u64, 4 * sol.stats.n_steps + 1);
/// assert!((sol.y[sol.len() - 1] - (-1.0f64).exp()).abs() < 1e-4);
/// ```
pub fn solve<R: Rhs>(
    method: &Tableau,
    mut f: R,
    tspan: &[f64],
    y0: &[f64],
    opts: &Options,
    events: Option<Events<'_>>,
) -> Result<Solution, Error> {
    let ad = method.adaptive().ok_or(Error::NotAdaptive {
        method: method.name(),
    })?;
    let (t0, tf) = check_tspan(tspan)?;
    check_state(y0)?;
    let n = y0.len();
    let tdir = (tf - t0).signum();
    let mut warnings = Vec::new();
    let tol = Tolerances::new(opts, n, &mut warnings)?;
    // MATLAB takes |MaxStep| and |InitialStep| and refuses only zero.
    let hmax = match opts.max_step.map(f64::abs) {
        None => 0.1 * (tf - t0).abs(),
        Some(m) if m > 0.0 => m.min((tf - t0).abs()),
        Some(_) => {
            return Err(Error::MaxStepNotPositive {
                value: opts.max_step.unwrap_or_default(),
            })
        }
    };
    let htry = match opts.initial_step.map(f64::abs) {
        None => None,
        Some(h) if h > 0.0 => Some(h),
        Some(_) => {
            return Err(Error::InitialStepNotPositive {
                value: opts.initial_step.unwrap_or_default(),
            })
        }
    };
    let refine = opts.refine.unwrap_or(ad.refine).max(1);
    if refine > MAX_REFINE {
        return Err(Error::RefineTooLarge { value: refine });
    }

    let mut stats = Stats::default();
    let mut work = Work::new(method, n);
    // MATLAB evaluates f(t0, y0) once to check it, and once more through
    // the mass matrix when there is one; both count.
    f.eval(t0, y0, &mut work.k[..n])
        .map_err(|_| Error::Aborted { t: t0 })?;
    stats.n_fevals += 1;
    let mass = opts.mass.as_ref().map(|m| Mass::new(m, n)).transpose()?;
    let mut sys = System { f: &mut f, mass };
    if sys.mass.is_some() {
        sys.eval(t0, y0, &mut work.k[..n])
            .map_err(|_| Error::Aborted { t: t0 })?;
        stats.n_fevals += 1;
    }
    if work.k[..n].iter().any(|v| !v.is_finite()) {
        return Err(Error::NonFinite { t: t0 });
    }
    let mut events = events.map(|e| EventState::new(e, t0, y0)).transpose()?;

    let s = method.stages();
    // The propagated solution's weights: the last stage is f(tnew, ynew).
    let b = Weights::new(&method.b()[..s - 1], n);
    let error_weights = Weights::new(&ad.error, n);
    let mut rec = Recorder::new(method, ad, n, t0, y0);
    // At least as many steps as MaxStep allows, and no fewer than 256
    // (MATLAB's `ode45.m` starts from a chunk of 100 and grows by
    // chunks): most runs then never copy their output, and the room is
    // only address space until used.
    rec.reserve(
        ((tf - t0).abs() / hmax).clamp(256.0, 1e4) as usize + 2,
        if tspan.len() > 2 { 0 } else { refine },
    );
    let pow = ad.exponent;
    let rtol = tol.rel;
    let hmin0 = 16.0 * eps_of(t0);
    let mut absh = match htry {
        Some(h) => h.max(hmin0).min(hmax),
        None => {
            let mut absh = hmax.min((tspan[1] - tspan[0]).abs());
            let rh = tol.scaled_norm(&work.k[..n], y0) / (0.8 * rtol.powf(pow));
            if absh * rh > 1.0 {
                absh = 1.0 / rh;
            }
            absh.max(hmin0)
        }
    };

    let mut stiffness = StiffnessTest::new(method, n);
    // The step's interpolant for event location, formed only for a step
    // in which an event function changes sign (the room is reused).
    let event_q = RefCell::new(Vec::new());
    let mut t = t0;
    let mut y = y0.to_vec();
    let mut ynew = vec![0.0; n];
    let mut error = ErrorEstimate::new(&tol, y0);
    let mut next = 1;
    loop {
        let hmin = 16.0 * eps_of(t);
        absh = absh.max(hmin).min(hmax);
        let mut h = tdir * absh;
        let mut done = false;
        if 1.1 * absh >= (tf - t).abs() {
            h = tf - t;
            absh = h.abs();
            done = true;
        }
        // One step: retry with smaller h until the error test passes.
        let mut no_failed = true;
        let (mut tnew, err) = loop {
            work.fill(method, &mut sys, (t, &y), h, 1..s - 1)
                .map_err(|_| Error::Aborted { t })?;
            let tnew = if done { tf } else { t + h };
            h = tnew - t;
            work.advance(&y, h, &b, &mut ynew);
            sys.eval(tnew, &ynew, &mut work.k[(s - 1) * n..])
                .map_err(|_| Error::Aborted { t: tnew })?;
            stats.n_fevals += (s - 1) as u64;
            let err = absh * error.of(&tol, &work, &error_weights, &y, &ynew);
            if err <= rtol {
                break (tnew, err);
            }
            stats.n_failed += 1;
            if absh <= hmin {
                if !err.is_finite() {
                    return Err(Error::NonFinite { t });
                }
                let partial = rec.finish(stats, StopReason::StepTooSmall, warnings);
                return Err(Error::StepTooSmall {
                    t,
                    h_min: hmin,
                    partial: Box::new(partial),
                });
            }
            absh = if no_failed {
                no_failed = false;
                // A NaN ratio loses to the floor in f64::max.
                hmin.max(absh * ad.first_shrink_floor.max(0.8 * (rtol / err).powf(pow)))
            } else {
                hmin.max(0.5 * absh)
            };
            h = tdir * absh;
            done = false;
        };
        stats.n_steps += 1;
        if let Some(test) = stiffness.as_mut() {
            if test.stiff_after(&work) {
                warnings.push(Warning::AppearsStiff { t: tnew });
            }
        }

        let mut stop = None;
        if let Some(ev) = events.as_mut() {
            let (k, y_start, formed) = (&work.k, &y, Cell::new(false));
            let dense = |x: f64, out: &mut [f64]| {
                if !formed.replace(true) {
                    ad.polynomial(k, h, n, &mut event_q.borrow_mut());
                }
                ad.value(&event_q.borrow(), y_start, (x - t) / h, out);
            };
            let view = StepView {
                t,
                y: &y,
                tnew,
                ynew: &ynew,
                dense: &dense,
            };
            let found = ev.locate(&view, t0)?;
            for (te, ye, ie) in &found.hits {
                rec.event(*te, ye, *ie);
            }
            if let (Some(index), Some((te, ye, _))) = (found.stop, found.hits.last()) {
                refit(method, ad, t, h, *te, &mut work.k, n);
                tnew = *te;
                ynew.copy_from_slice(ye);
                h = tnew - t;
                done = true;
                stop = Some(index);
            }
        }

        rec.step(tnew, &ynew, &work.k);
        if rec.stored() > MAX_STORED_VALUES {
            let stiff_since = warnings.iter().find_map(|w| match w {
                Warning::AppearsStiff { t } => Some(*t),
                _ => None,
            });
            return Err(match stiff_since {
                Some(since) => Error::Stiff { t: tnew, since },
                None => Error::TooMuchOutput { t: tnew },
            });
        }
        if tspan.len() > 2 {
            let mut prepared = false;
            while next < tspan.len() {
                let tn = tspan[next];
                if tdir * (tnew - tn) < 0.0 {
                    if stop.is_some() {
                        rec.output(tnew, &ynew);
                    }
                    break;
                }
                if tn == tnew {
                    rec.output(tn, &ynew);
                } else {
                    if !prepared {
                        rec.prepare(h, &work.k);
                        prepared = true;
                    }
                    rec.output_interpolated(tn, t, &y, h);
                }
                next += 1;
            }
        } else {
            if refine > 1 {
                rec.prepare(h, &work.k);
                rec.output_refined(refine, t, tnew, &y, h);
            }
            rec.output(tnew, &ynew);
        }

        if done {
            let reason = match stop {
                Some(index) => StopReason::TerminalEvent { index },
                None => StopReason::Finished,
            };
            return Ok(rec.finish(stats, reason, warnings));
        }
        if no_failed {
            // err may be 0: then the step grows fivefold.
            let temp = 1.25 * (err / rtol).powf(pow);
            absh = if temp > 0.2 { absh / temp } else { 5.0 * absh };
        }
        t = tnew;
        std::mem::swap(&mut y, &mut ynew);
        error.accept();
        let (first, rest) = work.k.split_at_mut(n);
        short::copy(first, &rest[(s - 2) * n..]);
    }
}

/// After a terminal event at `te`, make the step's data describe
/// `[t, te]`: the slopes become the interpolant's derivative at
/// `t + c_i (te - t)`, as MATLAB does, so the interpolant of the shortened
/// step is the same polynomial.
fn refit(method: &Tableau, ad: &Adaptive, t: f64, h: f64, te: f64, k: &mut [f64], n: usize) {
    let mut q = Vec::new();
    ad.polynomial(k, 1.0, n, &mut q);
    for (i, &c) in method.c().iter().enumerate().skip(1) {
        let s = (t + (te - t) * c - t) / h;
        ad.slope(&q, s, &mut k[i * n..(i + 1) * n]);
    }
}

/// Hairer's stiffness detection (see the module doc): counts accepted
/// steps whose `h ρ` exceeds the stability boundary.
struct StiffnessTest {
    /// `b - a[s-2]`: `g7 - g6 = h Σ weights_j k_j`.
    weights: Weights,
    /// `Σ weights_j k_j`.
    scratch: Vec<f64>,
    stages: usize,
    stiff_steps: u32,
    calm_steps: u32,
    warned: bool,
}

impl StiffnessTest {
    /// DOPRI5's boundary along the negative real axis, less a margin.
    const BOUNDARY: f64 = 3.25;
    /// Stiff steps before the warning.
    const STIFF_STEPS: u32 = 15;
    /// Consecutive calm steps that reset the count.
    const CALM_STEPS: u32 = 6;

    /// The test for `method`, if its last two stages share `c = 1`.
    fn new(method: &Tableau, n: usize) -> Option<StiffnessTest> {
        let s = method.stages();
        let c = method.c();
        if s < 3 || c[s - 1] != 1.0 || c[s - 2] != 1.0 {
            return None;
        }
        let a6 = &method.a()[s - 2];
        let weights: Vec<f64> = method.b()[..s - 1]
            .iter()
            .enumerate()
            .map(|(j, &b)| b - a6.get(j).copied().unwrap_or(0.0))
            .collect();
        Some(StiffnessTest {
            weights: Weights::new(&weights, n),
            scratch: vec![0.0; n],
            stages: s,
            stiff_steps: 0,
            calm_steps: 0,
            warned: false,
        })
    }

    /// Record an accepted step whose stages are in `work`; true the one
    /// time the problem is judged stiff.
    fn stiff_after(&mut self, work: &Work) -> bool {
        if self.warned {
            return false;
        }
        let (s, k) = (self.stages, &work.k);
        let n = self.scratch.len();
        work.combine(&self.weights, &mut self.scratch);
        let (mut num, mut den) = (0.0, 0.0);
        let (k6, k7) = (&k[(s - 2) * n..(s - 1) * n], &k[(s - 1) * n..s * n]);
        for ((&a, &b), &g) in k6.iter().zip(k7).zip(&self.scratch) {
            num += (b - a) * (b - a);
            den += g * g;
        }
        // h ρ = ‖k7 - k6‖ / ‖Σ w_j k_j‖: the factor h cancels.
        if den.is_nan() || den <= 0.0 || !num.is_finite() {
            return false;
        }
        if num > Self::BOUNDARY * Self::BOUNDARY * den {
            self.calm_steps = 0;
            self.stiff_steps += 1;
            if self.stiff_steps >= Self::STIFF_STEPS {
                self.warned = true;
                return true;
            }
        } else {
            self.calm_steps += 1;
            if self.calm_steps >= Self::CALM_STEPS {
                self.stiff_steps = 0;
            }
        }
        false
    }
}

pub(crate) fn check_tspan(tspan: &[f64]) -> Result<(f64, f64), Error> {
    let (Some(&t0), Some(&tf)) = (tspan.first(), tspan.last()) else {
        return Err(Error::TspanTooShort { len: tspan.len() });
    };
    if tspan.len() < 2 {
        return Err(Error::TspanTooShort { len: tspan.len() });
    }
    if tspan.iter().any(|t| !t.is_finite()) {
        return Err(Error::TspanNotFinite);
    }
    if t0 == tf {
        return Err(Error::TspanEndpointsEqual);
    }
    let tdir = (tf - t0).signum();
    if tspan.windows(2).any(|w| tdir * (w[1] - w[0]) <= 0.0) {
        return Err(Error::TspanNotMonotonic);
    }
    Ok((t0, tf))
}

pub(crate) fn check_state(y0: &[f64]) -> Result<(), Error> {
    if y0.is_empty() {
        return Err(Error::EmptyState);
    }
    if y0.iter().any(|v| !v.is_finite()) {
        return Err(Error::StateNotFinite);
    }
    Ok(())
}

/// RelTol, the thresholds `AbsTol/RelTol` and the norm they are used in.
pub(crate) struct Tolerances {
    pub(crate) rel: f64,
    pub(crate) threshold: Vec<f64>,
    pub(crate) norm: ErrorNorm,
}

impl Tolerances {
    /// Check `opts`' tolerances for an `n`-component system (raising a
    /// tiny RelTol with a warning, as MATLAB does).
    pub(crate) fn new(
        opts: &Options,
        n: usize,
        warnings: &mut Vec<Warning>,
    ) -> Result<Tolerances, Error> {
        let mut rel = opts.rel_tol;
        if !(rel > 0.0 && rel.is_finite()) {
            return Err(Error::RelTolNotPositive { value: rel });
        }
        let floor = 100.0 * f64::EPSILON;
        if rel < floor {
            rel = floor;
            warnings.push(Warning::RelTolIncreased { to: rel });
        }
        let abs = &opts.abs_tol;
        if let Some(&bad) = abs.iter().find(|&&a| !(a > 0.0 && a.is_finite())) {
            return Err(Error::AbsTolNotPositive { value: bad });
        }
        match (opts.error_norm, abs.len()) {
            (_, 0) => {
                return Err(Error::AbsTolSize {
                    expected: n,
                    got: 0,
                })
            }
            (ErrorNorm::Euclidean, len) if len != 1 => {
                return Err(Error::NormControlNeedsScalarAbsTol { got: len })
            }
            (ErrorNorm::Componentwise, len) if len != 1 && len != n => {
                return Err(Error::AbsTolSize {
                    expected: n,
                    got: len,
                })
            }
            _ => {}
        }
        let threshold = if abs.len() == 1 {
            vec![abs[0] / rel; n]
        } else {
            abs.iter().map(|a| a / rel).collect()
        };
        Ok(Tolerances {
            rel,
            threshold,
            norm: opts.error_norm,
        })
    }

    /// `‖v ./ max(|y|, threshold)‖∞` (or its 2-norm form), for the
    /// initial step.
    fn scaled_norm(&self, v: &[f64], y: &[f64]) -> f64 {
        match self.norm {
            ErrorNorm::Componentwise => v
                .iter()
                .zip(y)
                .zip(&self.threshold)
                .map(|((&vi, &yi), &th)| (vi / yi.abs().max(th)).abs())
                .fold(0.0, f64::max),
            ErrorNorm::Euclidean => norm2(v) / norm2(y).max(self.threshold[0]),
        }
    }
}

pub(crate) fn norm2(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// A step's weighted error norm, without the factor `|h|`: the error
/// estimate `Σ E_j k_j` formed and weighed in one pass over the
/// components. `NormControl` needs the whole estimate and the 2-norms of
/// the states, kept here from one step to the next.
struct ErrorEstimate {
    /// The estimate, or for the max norm its weighed components.
    fe: Vec<f64>,
    norm_y: f64,
    norm_ynew: f64,
}

impl ErrorEstimate {
    fn new(tol: &Tolerances, y0: &[f64]) -> ErrorEstimate {
        let euclidean = tol.norm == ErrorNorm::Euclidean;
        ErrorEstimate {
            fe: vec![0.0; y0.len()],
            norm_y: if euclidean { norm2(y0) } else { 0.0 },
            norm_ynew: 0.0,
        }
    }

    /// The norm for a step from `y` to `ynew` with stages `work.k`.
    fn of(&mut self, tol: &Tolerances, work: &Work, e: &Weights, y: &[f64], ynew: &[f64]) -> f64 {
        match tol.norm {
            ErrorNorm::Componentwise => {
                let th = &tol.threshold;
                fold(e.terms(), &work.k, false, &mut self.fe, |c, fe| {
                    (fe / y[c].abs().max(ynew[c].abs()).max(th[c])).abs()
                });
                let mut worst: f64 = 0.0;
                for &err in &self.fe {
                    // NaN must win, so that a non-finite step fails.
                    if err.is_nan() {
                        return err;
                    }
                    if err > worst {
                        worst = err;
                    }
                }
                worst
            }
            ErrorNorm::Euclidean => {
                work.combine(e, &mut self.fe);
                self.norm_ynew = norm2(ynew);
                norm2(&self.fe) / self.norm_y.max(self.norm_ynew).max(tol.threshold[0])
            }
        }
    }

    /// The step was accepted: its end is the next one's start.
    fn accept(&mut self) {
        self.norm_y = self.norm_ynew;
    }
}

/// Collects output points, mesh steps and events into a [`Solution`].
struct Recorder<'t> {
    ad: &'t Adaptive,
    n: usize,
    sol: Solution,
    /// The current step's interpolant ([`Adaptive::polynomial`]).
    q: Vec<f64>,
}

impl<'t> Recorder<'t> {
    /// Values reserved up front at most (512 KB).
    const RESERVE: usize = 1 << 16;

    fn new(method: &Tableau, ad: &'t Arc<Adaptive>, n: usize, t0: f64, y0: &[f64]) -> Recorder<'t> {
        let mesh = Mesh {
            t: vec![t0],
            y: y0.to_vec(),
            k: Vec::new(),
            stages: method.stages(),
            interpolant: Some(Interpolant::RungeKutta(Arc::clone(ad))),
        };
        let sol = Solution::new(n, vec![t0], y0.to_vec(), mesh);
        Recorder {
            ad,
            n,
            sol,
            q: Vec::new(),
        }
    }

    /// Room for `steps` steps with `rows` output rows each, within
    /// [`Self::RESERVE`] values.
    fn reserve(&mut self, steps: usize, rows: usize) {
        let (n, stages) = (self.n, self.sol.mesh.stages);
        let per_step = 1 + n + stages * n + rows * (1 + n);
        let steps = steps.min(Self::RESERVE / per_step.max(1));
        let sol = &mut self.sol;
        sol.mesh.t.reserve(steps);
        sol.mesh.y.reserve(steps * n);
        sol.mesh.k.reserve(steps * stages * n);
        sol.t.reserve(steps * rows);
        sol.y.reserve(steps * rows * n);
    }

    fn step(&mut self, tnew: f64, ynew: &[f64], k: &[f64]) {
        self.sol.mesh.t.push(tnew);
        short::push(&mut self.sol.mesh.y, ynew);
        self.sol.mesh.k.extend_from_slice(k);
    }

    /// Values held so far (output, mesh, stage slopes).
    fn stored(&self) -> usize {
        self.sol.y.len() + self.sol.mesh.y.len() + self.sol.mesh.k.len()
    }

    fn output(&mut self, t: f64, y: &[f64]) {
        self.sol.t.push(t);
        short::push(&mut self.sol.y, y);
    }

    /// Form the interpolant of the step of length `h` with stage slopes
    /// `k`, for the outputs that follow.
    fn prepare(&mut self, h: f64, k: &[f64]) {
        self.ad.polynomial(k, h, self.n, &mut self.q);
    }

    /// The interpolant ([`Self::prepare`]d) at `x` in the step of length
    /// `h` from `(t, y)`, written straight into the output.
    fn output_interpolated(&mut self, x: f64, t: f64, y: &[f64], h: f64) {
        let start = self.sol.y.len();
        self.sol.y.resize(start + self.n, 0.0);
        self.ad
            .value(&self.q, y, (x - t) / h, &mut self.sol.y[start..]);
        self.sol.t.push(x);
    }

    /// The `refine - 1` points that divide the step from `(t, y)` to
    /// `tnew` (of length `h`) evenly, by the ([`Self::prepare`]d)
    /// interpolant.
    fn output_refined(&mut self, refine: usize, t: f64, tnew: f64, y: &[f64], h: f64) {
        let n = self.n;
        for j in 1..refine {
            let tr = t + (tnew - t) * (j as f64 / refine as f64);
            self.sol.t.push(tr);
            let start = self.sol.y.len();
            self.sol.y.resize(start + n, 0.0);
            self.ad
                .value(&self.q, y, (tr - t) / h, &mut self.sol.y[start..]);
        }
    }

    fn event(&mut self, te: f64, ye: &[f64], ie: usize) {
        debug_assert_eq!(ye.len(), self.n);
        self.sol.te.push(te);
        self.sol.ye.extend_from_slice(ye);
        self.sol.ie.push(ie);
    }

    fn finish(&mut self, stats: Stats, stop: StopReason, warnings: Vec<Warning>) -> Solution {
        let mut sol = std::mem::replace(
            &mut self.sol,
            Solution::new(self.n, Vec::new(), Vec::new(), Mesh::default()),
        );
        sol.stats = stats;
        sol.stop = stop;
        sol.warnings = warnings;
        sol
    }
}
