//! Eigenvectors of small dense matrices, bounded: the symmetric case
//! through nalgebra's `SymmetricEigen::try_new` (an iteration limit, so it
//! gives up instead of hanging), the general real and complex cases by
//! inverse iteration on eigenvalues from [`super::real_eigenvalues`] or
//! [`super::complex_eigenvalues`].
//!
//! Owns: [`symmetric`], [`general`], [`general_complex`] and the sign
//! convention [`normalize_column`]. It knows nothing of the language, of
//! what the matrix means (stiffness, state matrix) or of warnings: it
//! returns `None` when an iteration does not converge and the caller
//! decides what to say.
//!
//! Inverse iteration: for each computed eigenvalue λ, solve
//! `(H − λI) x_{k+1} = x_k` on the Hessenberg form `H = Qᴴ A Q` (an
//! O(n²) LU each), then `v = Q x`, a few times in complex arithmetic from the
//! all-ones start (Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! §7.6.1; Wilkinson's remark that one or two steps suffice when λ is
//! accurate). A zero pivot of the LU factorisation is replaced by
//! `eps·‖A‖`, as LAPACK's `xLAEIN` does, so an exactly singular `A − λI`
//! still yields its null vector. Vectors of one cluster of equal
//! eigenvalues are orthogonalised against each other at every step (as
//! EISPACK's `tinvit` does), which gives independent vectors for a
//! repeated eigenvalue with a full eigenspace; when that fails (a
//! defective matrix) the plain iterate is kept, so the vectors are nearly
//! parallel as MATLAB's are for `eig([1 1; 0 1])`. A conjugate pair gets
//! conjugate vectors.
//!
//! Written here rather than taken from nalgebra because nalgebra has no
//! eigenvectors of non-symmetric matrices.
//!
//! Normalisation: every vector has unit 2-norm (MATLAB's `[V, D] =
//! eig(A)`), and — the sign convention, which is ours — its first
//! component of largest modulus (ties within 1e-8 relative go to the
//! earliest) is real and positive. LAPACK fixes no sign, so a column may
//! be the negative of MATLAB's (or, complex, differ by a unit factor).

use nalgebra::DMatrix;
use num_complex::Complex64;

/// Eigenvalues and unit eigenvectors (columns, in the same order).
#[derive(Debug, Clone, PartialEq)]
pub struct Eigen {
    /// The eigenvalues.
    pub values: Vec<Complex64>,
    /// The eigenvectors, column `k` for `values[k]`.
    pub vectors: DMatrix<Complex64>,
}

/// Real symmetric eigenvalues, ascending, with orthonormal real
/// eigenvectors.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricEigen {
    /// The eigenvalues, ascending.
    pub values: Vec<f64>,
    /// Orthonormal eigenvectors, column `k` for `values[k]`.
    pub vectors: DMatrix<f64>,
}

/// Iteration limit for nalgebra's symmetric QR (per matrix).
fn symmetric_limit(n: usize) -> usize {
    100 * n.max(10)
}

/// The eigen-decomposition of a real symmetric matrix (only the lower
/// triangle is read, as LAPACK's `dsyev` does): eigenvalues ascending,
/// orthonormal eigenvectors with the sign convention of the module doc.
/// `None` when the iteration does not converge or an entry is not finite.
pub fn symmetric(a: &DMatrix<f64>) -> Option<SymmetricEigen> {
    let n = a.nrows();
    if n != a.ncols() || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    if n == 0 {
        return Some(SymmetricEigen {
            values: Vec::new(),
            vectors: DMatrix::zeros(0, 0),
        });
    }
    // Make it exactly symmetric from the lower triangle.
    let mut s = a.clone();
    for j in 0..n {
        for i in 0..j {
            s[(i, j)] = s[(j, i)];
        }
    }
    let e = nalgebra::SymmetricEigen::try_new(s, f64::EPSILON, symmetric_limit(n))?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&p, &q| e.eigenvalues[p].total_cmp(&e.eigenvalues[q]));
    let values = order.iter().map(|&k| e.eigenvalues[k]).collect();
    let mut vectors = DMatrix::zeros(n, n);
    for (j, &k) in order.iter().enumerate() {
        let mut col: Vec<f64> = e.eigenvectors.column(k).iter().copied().collect();
        normalize_real(&mut col);
        vectors.set_column(j, &nalgebra::DVector::from_vec(col));
    }
    Some(SymmetricEigen { values, vectors })
}

/// Eigenvalues of a general real matrix (the Francis QR of
/// [`super::real_eigenvalues`], in its order: the Schur form's diagonal,
/// conjugate pairs adjacent with the positive imaginary part first) and
/// unit eigenvectors by inverse iteration. `None` when the QR does not
/// converge or an entry is not finite.
pub fn general(a: &DMatrix<f64>) -> Option<Eigen> {
    let values = general_values(a)?;
    if values.is_empty() {
        return Some(Eigen {
            values,
            vectors: DMatrix::zeros(0, 0),
        });
    }
    // Iterate on the Hessenberg form H = Qᵀ A Q (each LU of H − λI costs
    // O(n²), so all the vectors cost O(n³)), then v = Q x.
    let hess = nalgebra::linalg::Hessenberg::new(a.clone());
    let (q, h) = (hess.q(), hess.h());
    let ch = h.map(|x| Complex64::new(x, 0.0));
    let x = inverse_iteration(&ch, &values, true);
    let vectors = back_transform(&q.map(|x| Complex64::new(x, 0.0)), &x);
    Some(Eigen { values, vectors })
}

/// The eigenvalues [`general`] gives, in its order, without the vectors
/// (whose inverse iteration costs ten times the QR: `e = eig(A)` of a
/// 400-by-400 matrix took 1.3 s with them, 0.12 s without).
pub fn general_values(a: &DMatrix<f64>) -> Option<Vec<Complex64>> {
    let n = a.nrows();
    if n != a.ncols() || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    if n == 0 {
        return Some(Vec::new());
    }
    let h = nalgebra::linalg::Hessenberg::new(super::balance(a.clone())).h();
    super::real_eigenvalues(h)
}

/// Eigenvalues (nalgebra's complex Schur form, bounded) and unit
/// eigenvectors of a complex matrix. `None` when the iteration does not
/// converge or an entry is not finite.
pub fn general_complex(a: &DMatrix<Complex64>) -> Option<Eigen> {
    let n = a.nrows();
    if n != a.ncols() || a.iter().any(|z| !z.is_finite()) {
        return None;
    }
    if n == 0 {
        return Some(Eigen {
            values: Vec::new(),
            vectors: DMatrix::zeros(0, 0),
        });
    }
    let values = super::complex_eigenvalues(a.clone())?;
    let hess = nalgebra::linalg::Hessenberg::new(a.clone());
    let (q, h) = (hess.q(), hess.h());
    let x = inverse_iteration(&h, &values, false);
    let vectors = back_transform(&q, &x);
    Some(Eigen { values, vectors })
}

/// `V = Q X`, each column normalised again (Q is unitary, so only the
/// sign convention and rounding change).
fn back_transform(q: &DMatrix<Complex64>, x: &DMatrix<Complex64>) -> DMatrix<Complex64> {
    let mut v = q * x;
    for j in 0..v.ncols() {
        let mut col: Vec<Complex64> = v.column(j).iter().copied().collect();
        normalize_column(&mut col);
        v.set_column(j, &nalgebra::DVector::from_vec(col));
    }
    v
}

/// Steps of inverse iteration per eigenvalue.
const STEPS: usize = 3;

/// One unit eigenvector per eigenvalue, by inverse iteration. With
/// `real_input`, the second of a conjugate pair takes the conjugate of
/// the first's vector.
fn inverse_iteration(
    a: &DMatrix<Complex64>,
    values: &[Complex64],
    real_input: bool,
) -> DMatrix<Complex64> {
    let n = a.nrows();
    let norm = a
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    // Eigenvalues this close are one cluster (a defective pair comes out
    // about sqrt(eps) apart).
    let cluster = 1e-6 * norm;
    let mut vectors = DMatrix::<Complex64>::zeros(n, n);
    for k in 0..values.len() {
        let lambda = values[k];
        if real_input
            && lambda.im < 0.0
            && k > 0
            && (values[k - 1] - lambda.conj()).norm() <= cluster
        {
            let prev: Vec<Complex64> = vectors.column(k - 1).iter().map(|z| z.conj()).collect();
            let mut col = prev;
            normalize_column(&mut col);
            vectors.set_column(k, &nalgebra::DVector::from_vec(col));
            continue;
        }
        let peers: Vec<Vec<Complex64>> = (0..k)
            .filter(|&j| (values[j] - lambda).norm() <= cluster)
            .map(|j| vectors.column(j).iter().copied().collect())
            .collect();
        let mut col = iterate(a, lambda, norm, &peers);
        if real_input && lambda.im == 0.0 {
            for z in &mut col {
                z.im = 0.0;
            }
        }
        normalize_column(&mut col);
        vectors.set_column(k, &nalgebra::DVector::from_vec(col));
    }
    vectors
}

/// Inverse iteration for one eigenvalue; `peers` are the unit vectors
/// already found for equal eigenvalues.
fn iterate(
    a: &DMatrix<Complex64>,
    lambda: Complex64,
    norm: f64,
    peers: &[Vec<Complex64>],
) -> Vec<Complex64> {
    let n = a.nrows();
    let mut b = a.clone();
    for i in 0..n {
        b[(i, i)] -= lambda;
    }
    let lu = ComplexLu::new(b, f64::EPSILON * norm);
    let start = vec![Complex64::new(1.0, 0.0); n];
    let plain = run(&lu, start.clone(), &[]);
    if peers.is_empty() {
        return plain;
    }
    let orthogonal = run(&lu, start, peers);
    // Keep the orthogonalised vector only if it is still an eigenvector.
    let tol = 1e3 * (n as f64) * f64::EPSILON * norm;
    if residual(a, lambda, &orthogonal) <= tol.max(residual(a, lambda, &plain) * 10.0) {
        orthogonal
    } else {
        plain
    }
}

fn run(lu: &ComplexLu, start: Vec<Complex64>, peers: &[Vec<Complex64>]) -> Vec<Complex64> {
    let n = start.len();
    let mut x = start;
    for _ in 0..STEPS {
        if !orthogonalise(&mut x, peers) {
            // x lay (numerically) in the span of the peers: restart from
            // the first unit vector that does not.
            let fresh = (0..n).find_map(|j| {
                let mut e = vec![Complex64::new(0.0, 0.0); n];
                e[j] = Complex64::new(1.0, 0.0);
                orthogonalise(&mut e, peers).then_some(e)
            });
            match fresh {
                Some(e) => x = e,
                None => break,
            }
        }
        lu.solve(&mut x);
        if x.iter().any(|z| !z.is_finite()) {
            // Overflow: the shift is an eigenvalue to all digits; keep
            // the direction of the infinite components.
            for z in &mut x {
                *z = if z.is_finite() {
                    Complex64::new(0.0, 0.0)
                } else {
                    Complex64::new(
                        if z.re.is_infinite() {
                            z.re.signum()
                        } else {
                            0.0
                        },
                        if z.im.is_infinite() {
                            z.im.signum()
                        } else {
                            0.0
                        },
                    )
                };
            }
        }
    }
    if !orthogonalise(&mut x, peers) {
        let _ = unit(&mut x);
    }
    x
}

/// Remove the components along `peers` (twice: classical Gram–Schmidt
/// needs the second pass when much cancels) and scale to unit 2-norm;
/// `false` when less than 1e-3 of the length remains, i.e. `x` lay in
/// their span up to rounding.
fn orthogonalise(x: &mut [Complex64], peers: &[Vec<Complex64>]) -> bool {
    let length = |x: &[Complex64]| x.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let before = length(x);
    if before == 0.0 || !before.is_finite() {
        return false;
    }
    for _ in 0..2 {
        project_out(x, peers);
    }
    if length(x) <= 1e-3 * before {
        return false;
    }
    unit(x).is_some()
}

fn project_out(x: &mut [Complex64], peers: &[Vec<Complex64>]) {
    for p in peers {
        let dot: Complex64 = p.iter().zip(x.iter()).map(|(u, v)| u.conj() * v).sum();
        for (xi, pi) in x.iter_mut().zip(p) {
            *xi -= dot * pi;
        }
    }
}

/// Scale to unit 2-norm; `None` when the vector is (numerically) zero.
fn unit(x: &mut [Complex64]) -> Option<()> {
    let big = x.iter().map(|z| z.norm()).fold(0.0, f64::max);
    if big == 0.0 || !big.is_finite() {
        return None;
    }
    let norm = big * x.iter().map(|z| (z / big).norm_sqr()).sum::<f64>().sqrt();
    for z in x.iter_mut() {
        *z /= norm;
    }
    Some(())
}

fn residual(a: &DMatrix<Complex64>, lambda: Complex64, x: &[Complex64]) -> f64 {
    let n = a.nrows();
    (0..n)
        .map(|i| {
            let ax: Complex64 = (0..n).map(|j| a[(i, j)] * x[j]).sum();
            (ax - lambda * x[i]).norm_sqr()
        })
        .sum::<f64>()
        .sqrt()
}

/// Unit 2-norm, then the first component of largest modulus (ties within
/// 1e-8 relative) made real and positive. A zero vector is left as is.
pub fn normalize_column(x: &mut [Complex64]) {
    if unit(x).is_none() {
        return;
    }
    let big = x.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let Some(lead) = x.iter().position(|z| z.norm() >= big * (1.0 - 1e-8)) else {
        return;
    };
    let phase = x[lead].conj() / x[lead].norm();
    for z in x.iter_mut() {
        *z *= phase;
    }
    x[lead].im = 0.0;
}

/// The real form of [`normalize_column`]: unit 2-norm, first component of
/// largest modulus positive.
pub fn normalize_real(x: &mut [f64]) {
    let big = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if big == 0.0 || !big.is_finite() {
        return;
    }
    let norm = big * x.iter().map(|v| (v / big).powi(2)).sum::<f64>().sqrt();
    let lead = x
        .iter()
        .position(|v| v.abs() >= big * (1.0 - 1e-8))
        .unwrap_or(0);
    let s = if x[lead] < 0.0 { -1.0 } else { 1.0 } / norm;
    for v in x.iter_mut() {
        *v *= s;
    }
}

/// `P B = L U` of a complex matrix with partial pivoting; pivots smaller
/// than `floor` are replaced by `floor` (LAPACK `xLAEIN`'s perturbation).
struct ComplexLu {
    lu: DMatrix<Complex64>,
    perm: Vec<usize>,
}

impl ComplexLu {
    fn new(mut a: DMatrix<Complex64>, floor: f64) -> ComplexLu {
        let n = a.nrows();
        let floor = floor.max(f64::MIN_POSITIVE);
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let p = (k..n)
                .max_by(|&i, &j| a[(i, k)].norm().total_cmp(&a[(j, k)].norm()))
                .unwrap_or(k);
            if p != k {
                a.swap_rows(p, k);
                perm.swap(p, k);
            }
            if a[(k, k)].norm() < floor {
                a[(k, k)] = Complex64::new(floor, 0.0);
            }
            let pivot = a[(k, k)];
            for i in k + 1..n {
                let f = a[(i, k)] / pivot;
                a[(i, k)] = f;
                if f != Complex64::new(0.0, 0.0) {
                    for j in k + 1..n {
                        let u = a[(k, j)];
                        a[(i, j)] -= f * u;
                    }
                }
            }
        }
        ComplexLu { lu: a, perm }
    }

    fn solve(&self, x: &mut [Complex64]) {
        let n = self.lu.nrows();
        let b: Vec<Complex64> = self.perm.iter().map(|&p| x[p]).collect();
        x.copy_from_slice(&b);
        for i in 0..n {
            for j in 0..i {
                let l = self.lu[(i, j)];
                x[i] -= l * x[j];
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..n {
                let u = self.lu[(i, j)];
                x[i] -= u * x[j];
            }
            x[i] /= self.lu[(i, i)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(a: &DMatrix<f64>) {
        let e = general(a).expect("converges");
        let ca = a.map(|x| Complex64::new(x, 0.0));
        for (k, &l) in e.values.iter().enumerate() {
            let v: Vec<Complex64> = e.vectors.column(k).iter().copied().collect();
            let norm: f64 = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-12);
            assert!(residual(&ca, l, &v) < 1e-10, "{a} {l}");
        }
    }

    #[test]
    fn vectors_satisfy_a_v_equals_lambda_v() {
        check(&DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.4]));
        check(&DMatrix::from_row_slice(
            3,
            3,
            &[1.0, 2.0, 3.0, 0.0, 4.0, 5.0, 1.0, 0.0, 6.0],
        ));
        check(&DMatrix::from_row_slice(
            3,
            3,
            &[1.0, 2.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0],
        ));
    }

    #[test]
    fn repeated_eigenvalue_with_full_eigenspace_gets_independent_vectors() {
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0]);
        let e = general(&a).expect("converges");
        let ones: Vec<usize> = (0..3)
            .filter(|&k| (e.values[k].re - 1.0).abs() < 1e-9)
            .collect();
        assert_eq!(ones.len(), 2);
        let u = e.vectors.column(ones[0]);
        let v = e.vectors.column(ones[1]);
        let dot: Complex64 = u.iter().zip(v.iter()).map(|(x, y)| x.conj() * y).sum();
        assert!(dot.norm() < 1e-8, "{dot}");
    }

    #[test]
    fn repeated_eigenvalue_whose_start_vector_is_an_eigenvector() {
        // 2I plus a speck above the diagonal: not symmetric, the all-ones
        // start is already an eigenvector, and the other two must still
        // be independent of it.
        let mut a = DMatrix::<f64>::identity(3, 3) * 2.0;
        a[(0, 1)] = 1e-20;
        let e = general(&a).expect("converges");
        let g = e.vectors.adjoint() * &e.vectors;
        assert!((g - DMatrix::identity(3, 3)).norm() < 1e-8, "{}", e.vectors);
    }

    #[test]
    fn symmetric_is_ascending_and_signed() {
        let a = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -1.0, 2.0]);
        let e = symmetric(&a).expect("converges");
        assert!((e.values[0] - 1.0).abs() < 1e-14 && (e.values[1] - 3.0).abs() < 1e-14);
        assert!(e.vectors[(0, 0)] > 0.0 && e.vectors[(0, 1)] > 0.0);
        assert!(e.vectors[(1, 1)] < 0.0);
    }
}
