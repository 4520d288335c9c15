//! Modal analysis of linear vibrating systems `M q'' + C q' + K q = 0`:
//! the standard eigenproblem `eig(A)`, the generalised one `eig(K, M)`,
//! the Cholesky factor, `modal(M, C, K)` (natural frequencies, damping
//! ratios, mode shapes), the exact eigenvalues of a symbolic matrix, and
//! the diagnostics that say when the input looks physically wrong.
//!
//! Owns: [`eig`], [`eig_pair`], [`cholesky`], [`modal`],
//! [`symbolic_eigenvalues`], [`ModalError`] and [`Diagnostic`]. It must
//! never print or know the language's values: diagnostics are data, and
//! the builtins turn them into warnings.
//!
//! Algorithms.
//! - Symmetric-definite `K v = λ M v` (Golub & Van Loan, *Matrix
//!   Computations*, 4th ed., §8.7.2, the method of LAPACK's `dsygv`):
//!   `M = L Lᵀ` (Cholesky, G&VL Algorithm 4.2.1), the symmetric
//!   `L⁻¹ K L⁻ᵀ = W Λ Wᵀ`, then `V = L⁻ᵀ W`, so `Vᵀ M V = I` as MATLAB
//!   normalises; eigenvalues ascending.
//! - Otherwise (K or M not symmetric, or M not positive definite) with
//!   M invertible: the eigen-decomposition of `M⁻¹ K` (LU solve),
//!   eigenvalues sorted by real part, then by imaginary part descending,
//!   so a conjugate pair is adjacent with the positive imaginary part
//!   first. Vectors are scaled as MATLAB's QZ path (LAPACK's `dggev`)
//!   scales them: the largest component has `|re| + |im| = 1` (MATLAB:
//!   "the 2-norm of each eigenvector is not necessarily 1"). MATLAB's QZ
//!   order is LAPACK's; ours is sorted. A singular M is refused
//!   ([`ModalError::SingularMass`]) rather than given infinite
//!   eigenvalues.
//! - Sign convention (ours; LAPACK fixes none, so columns may be the
//!   negatives of MATLAB's): in every eigenvector the first component of
//!   largest modulus is real and positive.
//! - Damping: the eigenvalues of the state matrix
//!   `[0 I; −M⁻¹K −M⁻¹C]`, `λ = −ζω ± iω√(1−ζ²)`, give `ω = |λ|` and
//!   `ζ = −Re λ / |λ|` (what MATLAB's `damp` reports), with or without
//!   proportional damping.
//! - Symbolic eigenvalues: the characteristic polynomial `det(λI − A)` by
//!   the Faddeev–LeVerrier recurrence (exact, divisions only by integers),
//!   then `cas::solve_polynomial`.

use std::fmt;

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::cas::{self, CasResult, Expr};
use crate::numeric::eigen::vectors;

/// Why a modal computation refused its input. Names are those of the
/// arguments (`K`, `M`, `C`, `A`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// `eig([1 2 3], eye(3))`.
    #[error("{name} must be a square matrix, not {rows}-by-{cols}")]
    NotSquare {
        /// The argument.
        name: &'static str,
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
    },
    /// `eig(eye(2), eye(3))`.
    #[error("{a} and {b} must be the same size ({a} is {an}-by-{an}, {b} is {bn}-by-{bn})")]
    SizeMismatch {
        /// The first argument.
        a: &'static str,
        /// Its order.
        an: usize,
        /// The second argument.
        b: &'static str,
        /// Its order.
        bn: usize,
    },
    /// `modal([], [], [])`.
    #[error("{name} is empty: a system needs at least one degree of freedom")]
    Empty {
        /// The argument.
        name: &'static str,
    },
    /// `eig([1 NaN; 0 1], eye(2))`.
    #[error("{name} must not contain NaN or Inf (see {name}({row},{col}))")]
    NotFinite {
        /// The argument.
        name: &'static str,
        /// First offending row (1-based).
        row: usize,
        /// Its column (1-based).
        col: usize,
    },
    /// `eig(eye(2), [1 0; 0 0])`.
    #[error("M is singular: every coordinate needs inertia (a massless coordinate has no natural frequency; eliminate it or give it mass)")]
    SingularMass,
    /// An eigenvalue iteration hit its limit.
    #[error("the eigenvalue iteration did not converge")]
    NoConvergence,
    /// `frf(M, C, K, NaN)`.
    #[error("frequencies must be finite, not {value}")]
    BadFrequency {
        /// The frequency.
        value: f64,
    },
    /// `peaks(M, C, K, 3, 1, w)` on a 2-DOF system.
    #[error("H({row},{col}) does not exist for a system with {n} degrees of freedom")]
    NoSuchEntry {
        /// Row (1-based).
        row: usize,
        /// Column (1-based).
        col: usize,
        /// Degrees of freedom.
        n: usize,
    },
}

/// Something about the input that is allowed but looks physically wrong.
/// `Display` gives the warning text.
#[derive(Debug, Clone, PartialEq)]
pub enum Diagnostic {
    /// `K(i,j) != K(j,i)` beyond a relative tolerance; `row < col`,
    /// 1-based, the first such entry row by row.
    NotSymmetric {
        /// `K`, `M` or `C`.
        name: &'static str,
        /// Row.
        row: usize,
        /// Column.
        col: usize,
    },
    /// A symmetric M with no Cholesky factor.
    NotPositiveDefinite {
        /// `M`.
        name: &'static str,
    },
    /// `eig(K, M)` with eigenvalues off the real axis.
    ComplexEigenvalues,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Diagnostic::NotSymmetric { name, row, col } => {
                let why = match *name {
                    "K" => "a passive spring network has a symmetric stiffness matrix",
                    "M" => "a mass matrix is symmetric (kinetic energy is a quadratic form)",
                    "C" => "a network of viscous dampers has a symmetric damping matrix",
                    _ => "the matrix was expected to be symmetric",
                };
                write!(
                    f,
                    "{name} is not symmetric: {why} — check {name}({row},{col}) against {name}({col},{row})"
                )
            }
            Diagnostic::NotPositiveDefinite { name } => write!(
                f,
                "{name} is not positive definite: kinetic energy must be positive for every motion — check the masses and inertias"
            ),
            Diagnostic::ComplexEigenvalues => write!(
                f,
                "complex eigenvalues for an undamped system: the natural frequencies of a passive system are real — check that K and M are symmetric"
            ),
        }
    }
}

/// Which method solved a generalised problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Symmetric K, symmetric positive definite M: real eigenvalues
    /// ascending, `Vᵀ M V = I` (`eig(A)` of a symmetric A is the case
    /// M = I: orthonormal vectors).
    Cholesky,
    /// `eig(M⁻¹ K)`: vectors with largest `|re| + |im|` equal to 1
    /// (LAPACK's `dggev`), sorted by real part.
    General,
}

/// Eigenvalues and eigenvectors of `eig(A)` or `eig(K, M)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Decomposition {
    /// The eigenvalues (real ones have a zero imaginary part).
    pub values: Vec<Complex64>,
    /// The eigenvectors, column `k` for `values[k]`.
    pub vectors: DMatrix<Complex64>,
    /// How they were computed.
    pub method: Method,
    /// What looked wrong in the input.
    pub diagnostics: Vec<Diagnostic>,
}

impl Decomposition {
    /// The eigenvalues, when all are real.
    pub fn real_values(&self) -> Option<Vec<f64>> {
        self.values
            .iter()
            .map(|z| (z.im == 0.0).then_some(z.re))
            .collect()
    }
}

/// Square, finite; `allow_empty` for `eig([])`.
pub(super) fn validate(
    a: &DMatrix<f64>,
    name: &'static str,
    allow_empty: bool,
) -> Result<(), ModalError> {
    if a.nrows() != a.ncols() {
        return Err(ModalError::NotSquare {
            name,
            rows: a.nrows(),
            cols: a.ncols(),
        });
    }
    if a.is_empty() && !allow_empty {
        return Err(ModalError::Empty { name });
    }
    // Row by row, so the reported entry is the one a reader meets first.
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            if !a[(i, j)].is_finite() {
                return Err(ModalError::NotFinite {
                    name,
                    row: i + 1,
                    col: j + 1,
                });
            }
        }
    }
    Ok(())
}

fn same_size(
    a: &DMatrix<f64>,
    an: &'static str,
    b: &DMatrix<f64>,
    bn: &'static str,
) -> Result<(), ModalError> {
    if a.nrows() != b.nrows() {
        return Err(ModalError::SizeMismatch {
            a: an,
            an: a.nrows(),
            b: bn,
            bn: b.nrows(),
        });
    }
    Ok(())
}

/// Relative tolerance of the symmetry test, against the largest entry.
pub const SYMMETRY_TOLERANCE: f64 = 1e-10;

/// The first entry (row by row, `row < col`, 1-based) where `a` is not
/// symmetric: `|a_ij − a_ji| > SYMMETRY_TOLERANCE · max |a|`.
pub fn asymmetry(a: &DMatrix<f64>) -> Option<(usize, usize)> {
    let scale = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let tol = SYMMETRY_TOLERANCE * scale;
    let n = a.nrows().min(a.ncols());
    for i in 0..n {
        for j in i + 1..n {
            if (a[(i, j)] - a[(j, i)]).abs() > tol {
                return Some((i + 1, j + 1));
            }
        }
    }
    None
}

/// `(a + aᵀ)/2`.
fn symmetric_part(a: &DMatrix<f64>) -> DMatrix<f64> {
    (a + a.transpose()) * 0.5
}

/// The lower Cholesky factor `L` of a symmetric matrix (`a = L Lᵀ`; only
/// the lower triangle is read), by Golub & Van Loan's Algorithm 4.2.1.
/// `Err(k)` (1-based) when the leading `k`-by-`k` minor is not positive
/// definite, which is MATLAB's `p` of `[R, p] = chol(A)`.
pub fn cholesky(a: &DMatrix<f64>) -> Result<DMatrix<f64>, usize> {
    let n = a.nrows();
    let mut l = DMatrix::<f64>::zeros(n, n);
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if d.is_nan() || d <= 0.0 || !d.is_finite() {
            return Err(j + 1);
        }
        let d = d.sqrt();
        l[(j, j)] = d;
        for i in j + 1..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s / d;
        }
    }
    Ok(l)
}

/// `[V, D] = eig(A)`: for a symmetric `A` (exactly, as MATLAB tests it)
/// real eigenvalues ascending and orthonormal vectors; otherwise unit
/// vectors and the eigenvalues sorted by real part, then imaginary part
/// descending (a conjugate pair adjacent, positive imaginary part first).
/// MATLAB lists a general matrix's eigenvalues in LAPACK's Schur order,
/// which is not sorted, so the order may differ from MATLAB's; sorting
/// makes ours predictable. `eig([])` is empty.
pub fn eig(a: &DMatrix<f64>) -> Result<Decomposition, ModalError> {
    validate(a, "A", true)?;
    if a == &a.transpose() {
        let e = vectors::symmetric(a).ok_or(ModalError::NoConvergence)?;
        return Ok(Decomposition {
            values: e.values.iter().map(|&x| Complex64::new(x, 0.0)).collect(),
            vectors: e.vectors.map(|x| Complex64::new(x, 0.0)),
            method: Method::Cholesky,
            diagnostics: Vec::new(),
        });
    }
    let e = vectors::general(a).ok_or(ModalError::NoConvergence)?;
    let (values, vectors) = sorted(e.values, e.vectors);
    Ok(Decomposition {
        values,
        vectors,
        method: Method::General,
        diagnostics: Vec::new(),
    })
}

/// `e = eig(A)`: the eigenvalues of [`eig`], in its order, without
/// computing the vectors.
pub fn eig_values(a: &DMatrix<f64>) -> Result<Vec<Complex64>, ModalError> {
    validate(a, "A", true)?;
    if a == &a.transpose() {
        return Ok(eig(a)?.values);
    }
    let values = vectors::general_values(a).ok_or(ModalError::NoConvergence)?;
    Ok(sorted_values(values))
}

/// Options of [`eig_pair`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PairOptions {
    /// Use the general method even when K and M are symmetric-definite
    /// (MATLAB's `'qz'`).
    pub general: bool,
}

/// `[V, D] = eig(K, M)`: `K v = λ M v`, with the method and diagnostics
/// of the module doc.
pub fn eig_pair(
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
    options: PairOptions,
) -> Result<Decomposition, ModalError> {
    validate(k, "K", false)?;
    validate(m, "M", false)?;
    same_size(k, "K", m, "M")?;
    let mut diagnostics = Vec::new();
    let k_asym = asymmetry(k);
    if let Some((row, col)) = k_asym {
        diagnostics.push(Diagnostic::NotSymmetric {
            name: "K",
            row,
            col,
        });
    }
    let m_asym = asymmetry(m);
    if let Some((row, col)) = m_asym {
        diagnostics.push(Diagnostic::NotSymmetric {
            name: "M",
            row,
            col,
        });
    }
    let chol = if m_asym.is_none() {
        let c = cholesky(&symmetric_part(m));
        if c.is_err() {
            diagnostics.push(Diagnostic::NotPositiveDefinite { name: "M" });
        }
        c.ok()
    } else {
        None
    };
    if let (Some(l), None, false) = (&chol, k_asym, options.general) {
        let (values, vectors) = cholesky_pair(&symmetric_part(k), l)?;
        return Ok(Decomposition {
            values: values.iter().map(|&x| Complex64::new(x, 0.0)).collect(),
            vectors: vectors.map(|x| Complex64::new(x, 0.0)),
            method: Method::Cholesky,
            diagnostics,
        });
    }
    let a = solve_mass(m, k)?;
    let e = vectors::general(&a).ok_or(ModalError::NoConvergence)?;
    let (values, mut vectors) = sorted(e.values, e.vectors);
    for j in 0..vectors.ncols() {
        let big = vectors
            .column(j)
            .iter()
            .map(|z| z.re.abs() + z.im.abs())
            .fold(0.0, f64::max);
        if big > 0.0 && big.is_finite() {
            vectors.column_mut(j).iter_mut().for_each(|z| *z /= big);
        }
    }
    let scale = values.iter().map(|z| z.norm()).fold(0.0, f64::max);
    if values.iter().any(|z| z.im.abs() > 1e-10 * scale) {
        diagnostics.push(Diagnostic::ComplexEigenvalues);
    }
    Ok(Decomposition {
        values,
        vectors,
        method: Method::General,
        diagnostics,
    })
}

/// `L⁻¹ K L⁻ᵀ = W Λ Wᵀ`, `V = L⁻ᵀ W`, signs by the module's convention.
fn cholesky_pair(
    k: &DMatrix<f64>,
    l: &DMatrix<f64>,
) -> Result<(Vec<f64>, DMatrix<f64>), ModalError> {
    let x = l
        .solve_lower_triangular(k)
        .ok_or(ModalError::NoConvergence)?;
    let c = l
        .solve_lower_triangular(&x.transpose())
        .ok_or(ModalError::NoConvergence)?;
    let e = vectors::symmetric(&symmetric_part(&c)).ok_or(ModalError::NoConvergence)?;
    let mut v = l
        .tr_solve_lower_triangular(&e.vectors)
        .ok_or(ModalError::NoConvergence)?;
    for j in 0..v.ncols() {
        let mut col: Vec<f64> = v.column(j).iter().copied().collect();
        let big = col.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if let Some(lead) = col.iter().position(|x| x.abs() >= big * (1.0 - 1e-8)) {
            if col[lead] < 0.0 {
                col.iter_mut().for_each(|x| *x = -*x);
            }
        }
        v.set_column(j, &nalgebra::DVector::from_vec(col));
    }
    Ok((e.values, v))
}

/// `M⁻¹ B` by LU, refusing an M singular to working precision
/// (reciprocal condition number in the 1-norm below `eps`).
fn solve_mass(m: &DMatrix<f64>, b: &DMatrix<f64>) -> Result<DMatrix<f64>, ModalError> {
    let inv = m.clone().try_inverse().ok_or(ModalError::SingularMass)?;
    let norm1 = |a: &DMatrix<f64>| {
        (0..a.ncols())
            .map(|j| a.column(j).iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    let rcond = 1.0 / (norm1(m) * norm1(&inv));
    if rcond.is_nan() || rcond < f64::EPSILON {
        return Err(ModalError::SingularMass);
    }
    m.clone().lu().solve(b).ok_or(ModalError::SingularMass)
}

/// Sort by real part ascending, then imaginary part descending (a
/// conjugate pair adjacent, positive imaginary part first).
fn sorted(
    values: Vec<Complex64>,
    vectors: DMatrix<Complex64>,
) -> (Vec<Complex64>, DMatrix<Complex64>) {
    let order = sorting_order(&values);
    let n = vectors.nrows();
    let mut v = DMatrix::<Complex64>::zeros(n, order.len());
    for (j, &k) in order.iter().enumerate() {
        v.set_column(j, &vectors.column(k));
    }
    (order.iter().map(|&k| values[k]).collect(), v)
}

/// The eigenvalues in [`sorted`]'s order.
fn sorted_values(values: Vec<Complex64>) -> Vec<Complex64> {
    sorting_order(&values).iter().map(|&k| values[k]).collect()
}

/// By real part, then imaginary part descending (a conjugate pair
/// adjacent, positive imaginary part first); stable.
fn sorting_order(values: &[Complex64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&p, &q| {
        let (a, b) = (values[p], values[q]);
        a.re.total_cmp(&b.re).then(b.im.total_cmp(&a.im))
    });
    order
}

/// The result of [`modal`].
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Undamped natural frequencies `sqrt(eig(K, M))`, rad/s, ascending
    /// (complex when an eigenvalue is negative or complex: an unstable or
    /// unphysical system).
    pub wn: Vec<Complex64>,
    /// The same in Hz: `wn / (2π)`.
    pub fn_hz: Vec<Complex64>,
    /// Damping ratios of the damped modes, matched to `wn` by order.
    pub zeta: Vec<f64>,
    /// Damped natural frequencies `|Im λ|` (0 for an overdamped mode).
    pub wd: Vec<f64>,
    /// Undamped mode shapes, column `r` for `wn[r]` (mass-normalised,
    /// `Φᵀ M Φ = I`, when K and M are symmetric-definite).
    pub shapes: DMatrix<Complex64>,
    /// The `2n` eigenvalues of the state matrix, by modulus, then by
    /// imaginary part descending.
    pub poles: Vec<Complex64>,
    /// Whether `Φᵀ C Φ` is diagonal (proportional, classical damping).
    pub proportional: bool,
    /// What looked wrong in the input.
    pub diagnostics: Vec<Diagnostic>,
}

/// One damped mode from the state-space poles.
struct DampedMode {
    wn: f64,
    zeta: f64,
    wd: f64,
}

/// `modal(M, C, K)`: the undamped modes of `(K, M)` and the damping of
/// each from the state matrix `[0 I; −M⁻¹K −M⁻¹C]`. Each conjugate pair of
/// poles is one mode (`ω = |λ|`, `ζ = −Re λ/|λ|`, `ω_d = |Im λ|`); real
/// poles (overdamped modes) are paired in order of modulus
/// (`ω = sqrt(λ₁λ₂)`, `ζ = −(λ₁+λ₂)/(2ω)`). The damped modes, sorted by
/// `ω`, are matched to the undamped ones by order, which is exact for
/// proportional damping and for light damping.
pub fn modal(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> Result<Modes, ModalError> {
    validate(m, "M", false)?;
    validate(c, "C", false)?;
    validate(k, "K", false)?;
    same_size(m, "M", c, "C")?;
    same_size(m, "M", k, "K")?;
    let n = m.nrows();
    let undamped = eig_pair(k, m, PairOptions::default())?;
    let mut diagnostics = undamped.diagnostics.clone();
    if let Some((row, col)) = asymmetry(c) {
        diagnostics.push(Diagnostic::NotSymmetric {
            name: "C",
            row,
            col,
        });
    }
    let wn: Vec<Complex64> = undamped.values.iter().map(|z| z.sqrt()).collect();
    let fn_hz = wn
        .iter()
        .map(|w| w / (2.0 * std::f64::consts::PI))
        .collect();

    let mk = solve_mass(m, k)?;
    let mc = solve_mass(m, c)?;
    let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -mk[(i, j)];
            a[(n + i, n + j)] = -mc[(i, j)];
        }
    }
    let h = nalgebra::linalg::Hessenberg::new(crate::numeric::eigen::balance(a)).h();
    let mut poles = crate::numeric::eigen::real_eigenvalues(h).ok_or(ModalError::NoConvergence)?;
    poles.sort_by(|a, b| a.norm().total_cmp(&b.norm()).then(b.im.total_cmp(&a.im)));
    let undamped_c = c.iter().all(|&x| x == 0.0);
    let mut modes = damped_modes(&poles);
    if undamped_c {
        for d in &mut modes {
            d.zeta = 0.0;
            d.wd = d.wn;
        }
    }
    modes.sort_by(|a, b| a.wn.total_cmp(&b.wn));
    let zeta = (0..n)
        .map(|r| modes.get(r).map_or(f64::NAN, |d| d.zeta))
        .collect();
    let wd = (0..n)
        .map(|r| modes.get(r).map_or(f64::NAN, |d| d.wd))
        .collect();

    let shapes = undamped.vectors.clone();
    let proportional = if undamped.method == Method::Cholesky {
        let phi = shapes.map(|z| z.re);
        let p = phi.transpose() * c * &phi;
        let diag = (0..n).fold(0.0_f64, |s, r| s.max(p[(r, r)].abs()));
        let off = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .fold(0.0_f64, |s, (i, j)| s.max(p[(i, j)].abs()));
        off <= 1e-8 * diag.max(f64::MIN_POSITIVE) || undamped_c
    } else {
        false
    };
    Ok(Modes {
        wn,
        fn_hz,
        zeta,
        wd,
        shapes,
        poles,
        proportional,
        diagnostics,
    })
}

/// Group poles sorted by modulus into modes.
fn damped_modes(poles: &[Complex64]) -> Vec<DampedMode> {
    let scale = poles.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let real = |z: &Complex64| z.im.abs() <= 1e-12 * scale;
    let mut modes = Vec::new();
    for z in poles.iter().filter(|z| !real(z) && z.im > 0.0) {
        let w = z.norm();
        modes.push(DampedMode {
            wn: w,
            zeta: -z.re / w,
            wd: z.im.abs(),
        });
    }
    let reals: Vec<f64> = poles.iter().filter(|z| real(z)).map(|z| z.re).collect();
    for pair in reals.chunks(2) {
        match *pair {
            [p, q] => {
                let w = (p * q).abs().sqrt();
                modes.push(DampedMode {
                    wn: w,
                    zeta: if w > 0.0 {
                        -(p + q) / (2.0 * w)
                    } else {
                        f64::NAN
                    },
                    wd: 0.0,
                });
            }
            [p] => modes.push(DampedMode {
                wn: p.abs(),
                zeta: f64::NAN,
                wd: 0.0,
            }),
            _ => {}
        }
    }
    modes
}

/// The eigenvalues of a square symbolic matrix (column-major `entries`
/// of order `n`), exact where `cas::solve_polynomial` finds exact roots,
/// each repeated by its multiplicity, in `solve`'s order (by real part,
/// then imaginary part).
pub fn symbolic_eigenvalues(entries: &[Expr], n: usize) -> CasResult<Vec<Expr>> {
    let p = characteristic_polynomial(entries, n)?;
    let x = fresh_symbol(entries);
    let poly = cas::poly::from_coefficients(&p, &Expr::sym(&x));
    let mut out = Vec::new();
    for root in cas::solve_polynomial(&poly, &x)? {
        for _ in 0..root.multiplicity {
            out.push(root.value.clone());
        }
    }
    Ok(out)
}

/// Exact eigenvalues, each with its eigenvector (as many as the order).
pub type SymbolicEigen = (Vec<Expr>, Vec<Vec<Expr>>);

/// `[V, D] = eig(A)` of a symbolic matrix: the eigenvalues as
/// [`symbolic_eigenvalues`] gives them and, for each distinct one, a basis
/// of the null space of `A − λI` by exact Gauss–Jordan elimination
/// (`cas::solve_linear_free`), each free unknown set to 1 in turn (the
/// basis MATLAB's symbolic `eig` returns: `eig(sym([2 -1; -1 2]))` has
/// `V = [1 -1; 1 1]`). `None` when the vectors do not make a full set (a
/// defective matrix, or an eigenvalue the elimination cannot prove to
/// make `A − λI` singular, such as a numeric root).
pub fn symbolic_eigenvectors(entries: &[Expr], n: usize) -> CasResult<Option<SymbolicEigen>> {
    let values = symbolic_eigenvalues(entries, n)?;
    let base = fresh_symbol(entries);
    let unknowns: Vec<String> = (0..n).map(|i| format!("{base}_v{}", i + 1)).collect();
    let names: Vec<&str> = unknowns.iter().map(String::as_str).collect();
    let (mut out_values, mut vectors) = (Vec::new(), Vec::new());
    let mut k = 0;
    while k < values.len() {
        let lambda = values[k].clone();
        let repeats = values[k..].iter().take_while(|v| **v == lambda).count();
        k += repeats;
        if !lambda.is_exact_tree() {
            return Ok(None);
        }
        let eqs: Vec<Expr> = (0..n)
            .map(|i| {
                Expr::add(
                    (0..n)
                        .map(|j| {
                            let a = entries[j * n + i].clone();
                            let a = if i == j { a.minus(&lambda) } else { a };
                            a.times(&Expr::sym(names[j]))
                        })
                        .collect(),
                )
            })
            .collect();
        let solved = cas::solve_linear_free(&eqs, &names)?;
        if solved.free.len() != repeats {
            return Ok(None);
        }
        for &f in &solved.free {
            let pairs: Vec<(&str, Expr)> = solved
                .free
                .iter()
                .map(|&g| (names[g], Expr::int(i64::from(g == f))))
                .collect();
            let v: Vec<Expr> = solved
                .values
                .iter()
                .map(|x| cas::normal(&cas::substitute(x, &pairs)))
                .collect();
            vectors.push(v);
            out_values.push(lambda.clone());
        }
    }
    Ok(Some((out_values, vectors)))
}

/// A symbol name that does not occur in `entries`.
fn fresh_symbol(entries: &[Expr]) -> String {
    let mut name = String::from("lambda");
    while entries.iter().any(|e| !e.free_of(&name)) {
        name.push('_');
    }
    name
}

/// Coefficients of `det(xI − A)`, lowest degree first (monic), by the
/// Faddeev–LeVerrier recurrence: `M_1 = I`, `c_{n-k} = −tr(A M_k)/k`,
/// `M_{k+1} = A M_k + c_{n-k} I`.
pub fn characteristic_polynomial(entries: &[Expr], n: usize) -> CasResult<Vec<Expr>> {
    let at = |m: &[Expr], i: usize, j: usize| m[j * n + i].clone();
    let identity = |c: &Expr| -> Vec<Expr> {
        (0..n * n)
            .map(|k| {
                if k % n == k / n {
                    c.clone()
                } else {
                    Expr::int(0)
                }
            })
            .collect()
    };
    let mut coeffs = vec![Expr::int(0); n + 1];
    coeffs[n] = Expr::int(1);
    let mut mk = identity(&Expr::int(1));
    for k in 1..=n {
        // A M_k
        let mut am = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                let terms = (0..n)
                    .map(|l| at(entries, i, l).times(&at(&mk, l, j)))
                    .collect();
                am.push(cas::expand(&Expr::add(terms))?);
            }
        }
        let trace = Expr::add((0..n).map(|i| at(&am, i, i)).collect());
        let c = cas::normal(&trace.times(&Expr::frac(-1, k as i64)));
        coeffs[n - k] = c.clone();
        if k < n {
            let id = identity(&c);
            mk = am
                .iter()
                .zip(&id)
                .map(|(a, b)| cas::expand(&a.plus(b)))
                .collect::<CasResult<_>>()?;
        }
    }
    Ok(coeffs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_reports_the_failing_minor() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        assert_eq!(cholesky(&a), Err(2));
        let b = DMatrix::from_row_slice(2, 2, &[4.0, 2.0, 2.0, 2.0]);
        let l = cholesky(&b).expect("positive definite");
        assert!((&l * l.transpose() - b).norm() < 1e-14);
    }

    #[test]
    fn characteristic_polynomial_of_a_two_by_two() {
        let e: Vec<Expr> = [2, -1, -1, 2].iter().map(|&v| Expr::int(v)).collect();
        let c = characteristic_polynomial(&e, 2).expect("small");
        assert_eq!(c, vec![Expr::int(3), Expr::int(-4), Expr::int(1)]);
    }
}
