//! Modal analysis and FRFs: `eig(A)`, `[V, D] = eig(A)`, `eig(K, M)`,
//! symbolic `eig`, `chol`, `issymmetric`, `modal(M, C, K)`, the FRF
//! mathematics of `analysis::frf`, and their errors and warnings.
//!
//! Expected values come from routes independent of ours, each named at
//! its test: hand derivations (written out), SymPy's exact roots of the
//! characteristic polynomial, SciPy's `scipy.linalg.eigh(K, M)` /
//! `eig` (LAPACK), and GNU Octave 8 (`octave --no-gui --eval ...`, the
//! commands in the comments). Vectors are compared up to the sign
//! convention stated in `analysis::modal` (the first component of largest
//! modulus is positive), which is ours, not LAPACK's.

// Reference values are pasted as the tools printed them (17 digits).
#![allow(clippy::excessive_precision)]

use nalgebra::DMatrix;
use num_complex::Complex64;
use odelab::analysis::frf;
use odelab::analysis::modal::{self, Diagnostic, Method, ModalError, PairOptions};
use odelab::session::eval_to_string;

fn mat(rows: usize, data: &[f64]) -> DMatrix<f64> {
    DMatrix::from_row_slice(rows, data.len() / rows, data)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[track_caller]
fn assert_close(got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!(close(*g, *w, tol), "{got:?} vs {want:?}");
    }
}

/// Run code; the numbers it prints (one per line, `%.17g`).
#[track_caller]
fn numbers(code: &str) -> Vec<f64> {
    let (out, err) = eval_to_string(code);
    assert!(err.is_none(), "{code}: {err:?}");
    out.split_whitespace()
        .map(|w| {
            w.parse()
                .unwrap_or_else(|_| panic!("not a number: {w} in {out}"))
        })
        .collect()
}

/// The error text of code that must fail.
#[track_caller]
fn error(code: &str) -> String {
    let (_, err) = eval_to_string(code);
    err.unwrap_or_else(|| panic!("{code} should fail"))
}

/// The warnings (stderr) of code run by the binary.
fn warnings(code: &str) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_odelab"))
        .args(["-e", code])
        .output()
        .expect("the odelab binary runs");
    assert!(
        out.status.success(),
        "{code}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// max |K V − M V D| / max |K|.
fn residual(k: &DMatrix<f64>, m: &DMatrix<f64>, d: &modal::Decomposition) -> f64 {
    let kc = k.map(|x| Complex64::new(x, 0.0));
    let mc = m.map(|x| Complex64::new(x, 0.0));
    let dd = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(d.values.clone()));
    let r = &kc * &d.vectors - &mc * &d.vectors * dd;
    r.iter().map(|z| z.norm()).fold(0.0, f64::max) / k.amax().max(1.0)
}

/// max |V' M V − I|.
fn mass_orthonormality(m: &DMatrix<f64>, v: &DMatrix<Complex64>) -> f64 {
    let vr = v.map(|z| z.re);
    let g = vr.transpose() * m * &vr - DMatrix::identity(m.nrows(), m.nrows());
    g.amax()
}

// ------------------------------------------------------------ eig(A)

/// Seed 000: `A = [[-(k1+k2), k2]/m1; [k2, -(k2+k3)]/m2]` with the
/// seed's defaults m1 = m2 = k1 = k2 = k3 = 1 is [-2 1; 1 -2]. By hand:
/// det(A − λI) = (λ+2)² − 1, λ = −3, −1; vectors (1, −1)/√2 and
/// (1, 1)/√2. Octave: `[V,D] = eig([-2 1; 1 -2])` gives
/// V = [0.7071 0.7071; -0.7071 0.7071], D = diag(-3, -1).
#[test]
fn seed_two_mass_state_matrix() {
    let got = numbers(
        "m1=1; m2=1; k1=1; k2=1; k3=1;
         A=[ [-(k1+k2), k2]/m1; [k2, -(k2+k3)]/m2 ];
         [eigenvectors, eigenvalues]=eig(A);
         fprintf('%.17g\\n', diag(eigenvalues), eigenvectors);",
    );
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_close(&got, &[-3.0, -1.0, h, -h, h, h], 1e-14);
    // The seed's sort (ascending eigenvalues = highest frequency first)
    // leaves this order as it is.
    let sorted = numbers(
        "A=[-2 1; 1 -2]; [V, D]=eig(A); [~,ix]=sort(diag(D)); V=V(:,ix); fprintf('%.17g\\n', ix);",
    );
    assert_eq!(sorted, vec![1.0, 2.0]);
}

/// Seed 000 with m1 = 2 (the GUI's m1 box): A = [-1 1/2; 1 -2], not
/// symmetric. By hand: trace −3, det 2 − 1/2 = 3/2, λ = (−3 ∓ √3)/2.
#[test]
fn seed_two_mass_state_matrix_unequal_masses() {
    let a = mat(2, &[-1.0, 0.5, 1.0, -2.0]);
    let d = modal::eig(&a).expect("eig");
    assert_eq!(d.method, Method::General);
    let s3 = 3f64.sqrt();
    assert_close(
        &d.real_values().expect("real"),
        &[(-3.0 - s3) / 2.0, (-3.0 + s3) / 2.0],
        1e-14,
    );
    assert!(residual(&a, &DMatrix::identity(2, 2), &d) < 1e-14);
    for j in 0..2 {
        let norm = d.vectors.column(j).norm();
        assert!(close(norm, 1.0, 1e-14), "unit 2-norm: {norm}");
    }
}

/// `eig([0 1; -4 -0.4])`: the state matrix of x'' + 0.4x' + 4x = 0, by
/// hand λ = −0.2 ± i√3.96. Octave's V(:,1) is
/// [0.0447 + 0.4450i; -0.8944]; ours is that times −1 (largest component
/// positive), so V(2,1) = +0.8944 = 2/√5 and V(1,1) = λ̄-scaled.
#[test]
fn complex_pair_is_adjacent_and_conjugate() {
    let got = numbers(
        "[V, D] = eig([0 1; -4 -0.4]); e = diag(D);
         fprintf('%.17g\\n', real(e), imag(e), real(V(2,:)), imag(V(2,:)), abs(V(1,1) - conj(V(1,2))));",
    );
    let w = 3.96f64.sqrt();
    let v2 = 2.0 / 5f64.sqrt();
    assert_close(&got, &[-0.2, -0.2, w, -w, v2, v2, 0.0, 0.0, 0.0], 1e-13);
}

/// A general matrix with real eigenvalues: Octave's
/// `eig([1 2 3; 0 4 5; 1 0 6])` is 7.0410, 1.0885, 2.8705 (LAPACK's
/// order); ours is sorted. SymPy's roots of λ³ − 11λ² + 31λ − 22
/// (nroots): 1.0884966859249758, 2.8705387191975595, 7.0409645948774647.
#[test]
fn general_real_eigenvalues_sorted() {
    let got = numbers("fprintf('%.17g\\n', eig([1 2 3; 0 4 5; 1 0 6]));");
    assert_close(
        &got,
        &[1.0884966859249758, 2.8705387191975595, 7.0409645948774647],
        1e-13,
    );
}

/// `e = eig(A)` skips the eigenvectors (ten times the work for a large
/// A): the values and their order must be those of `[V, D] = eig(A)`.
#[test]
fn eigenvalues_alone_are_those_of_the_full_decomposition() {
    let got = numbers(
        "A = [0 1 0; 0 0 1; -6 -11 -6] + [0 0 0; 0 0 0; 0 0 0.5]; A(1, 3) = 2;
         e = eig(A); [V, D] = eig(A); E = eig(A, 'matrix');
         fprintf('%.17g\\n', numel(e), max(abs(e - diag(D))), max(max(abs(E - D))));",
    );
    assert_eq!(got, vec![3.0, 0.0, 0.0]);
    // The companion matrix of (λ + 1)(λ² + 4): -1 and ±2i, sorted by
    // real part, the pair's positive imaginary part first.
    let got = numbers("e = eig([0 1 0; 0 0 1; -4 -4 -1]); fprintf('%.17g\\n', real(e), imag(e));");
    assert_close(&got, &[-1.0, 0.0, 0.0, 0.0, 2.0, -2.0], 1e-13);
}

/// Hermitian input: real eigenvalues ascending. By hand
/// [2 i; −i 2] has λ = 1, 3.
#[test]
fn hermitian_complex_matrix() {
    let got = numbers("e = eig([2 1i; -1i 2]); fprintf('%.17g\\n', e, isreal(e));");
    assert_close(&got, &[1.0, 3.0, 1.0], 1e-14);
}

#[test]
fn vector_and_matrix_flags() {
    let got = numbers("[V, D] = eig([2 0; 0 3], 'vector'); fprintf('%d\\n', size(D), size(V));");
    assert_eq!(got, vec![2.0, 1.0, 2.0, 2.0]);
    let got = numbers("D = eig([2 0; 0 3], 'matrix'); fprintf('%d\\n', size(D));");
    assert_eq!(got, vec![2.0, 2.0]);
}

// ------------------------------------------------------ symbolic eig

#[test]
fn symbolic_eigenvalues_are_exact() {
    let (out, err) = eval_to_string("e = eig(sym([2 -1; -1 2]))");
    assert!(err.is_none(), "{err:?}");
    assert_eq!(out.trim(), "e =\n[ 1]\n[ 3]");
    // By hand: ((2k − λ)/… ) — eig([2k −k; −k 2k]/m) = k/m, 3k/m.
    let (out, err) = eval_to_string("syms k m positive; e = eig([2*k -k; -k 2*k]/m)");
    assert!(err.is_none(), "{err:?}");
    assert_eq!(out.trim(), "e =\n[   k/m]\n[ 3*k/m]");
    // λ² − 5λ − 2: (5 ∓ √33)/2.
    let (out, _) = eval_to_string("e = eig(sym([1 2; 3 4]))");
    assert_eq!(
        out.trim(),
        "e =\n[ -sqrt(33)/2 + 5/2]\n[  sqrt(33)/2 + 5/2]"
    );
}

/// Symbolic vectors: by hand, A − I = [1 −1; −1 1] gives x1 = x2 and
/// A − 3I = [−1 −1; −1 −1] gives x1 = −x2; with the free component 1,
/// V = [1 −1; 1 1], which is also MATLAB's answer. A repeated eigenvalue
/// with a full eigenspace (2I) gives V = I; A*V = V*D holds exactly for
/// the surds of [1 2; 3 4].
#[test]
fn symbolic_eigenvectors() {
    let (out, err) = eval_to_string("[V, D] = eig(sym([2 -1; -1 2]))");
    assert!(err.is_none(), "{err:?}");
    assert_eq!(out.trim(), "V =\n[ 1, -1]\n[ 1,  1]\nD =\n[ 1, 0]\n[ 0, 3]");
    let (out, err) =
        eval_to_string("A = sym([1 2; 3 4]); [V, D] = eig(A); R = simplify(A*V - V*D)");
    assert!(err.is_none(), "{err:?}");
    assert_eq!(out.trim(), "R =\n[ 0, 0]\n[ 0, 0]");
    let (out, err) = eval_to_string("[V, D] = eig(sym([2 0; 0 2]))");
    assert!(err.is_none(), "{err:?}");
    assert_eq!(out.trim(), "V =\n[ 1, 0]\n[ 0, 1]\nD =\n[ 2, 0]\n[ 0, 2]");
}

/// The corrected three-mass K over M = 100 I: SymPy's
/// `Matrix([[60,-20,0],[-20,30,-10],[0,-10,10]]).charpoly()` is
/// λ³ − 100λ² + 2200λ − 8000 (by hand: trace 100, principal minors
/// 1400 + 600 + 200, det 8000), with no rational roots, so the roots are
/// numeric: 4.5249338683502352, 25.134647773614852, 70.340418358034912.
#[test]
fn symbolic_three_mass() {
    let got = numbers(
        "e = eig(sym([6000 -2000 0; -2000 3000 -1000; 0 -1000 1000]/100)); fprintf('%.17g\\n', double(e));",
    );
    assert_close(
        &got,
        &[4.5249338683502352, 25.134647773614852, 70.340418358034912],
        1e-12,
    );
    let e: Vec<odelab::cas::Expr> = [60, -20, 0, -20, 30, -10, 0, -10, 10]
        .iter()
        .map(|&v| odelab::cas::Expr::int(v))
        .collect();
    let p = modal::characteristic_polynomial(&e, 3).expect("small");
    let want: Vec<odelab::cas::Expr> = [-8000, 2200, -100, 1]
        .iter()
        .map(|&v| odelab::cas::Expr::int(v))
        .collect();
    assert_eq!(p, want);
}

// ---------------------------------------------------------- eig(K, M)

/// Two equal masses m, wall–k–m–k–m (free end). By hand:
/// K = k[2 −1; −1 1], det(K − ω²M) = 0 gives
/// (2k − mω²)(k − mω²) − k² = 0, ω² = (k/m)(3 ∓ √5)/2. With k = 3, m = 2.
/// SciPy: `eigh([[6,-3],[-3,3]], [[2,0],[0,2]])` → 0.57294901687515765,
/// 3.9270509831248424.
#[test]
fn two_mass_chain_by_hand() {
    let (k, m) = (3.0, 2.0);
    let kk = mat(2, &[2.0 * k, -k, -k, k]);
    let mm = mat(2, &[m, 0.0, 0.0, m]);
    let d = modal::eig_pair(&kk, &mm, PairOptions::default()).expect("eig");
    assert_eq!(d.method, Method::Cholesky);
    let s5 = 5f64.sqrt();
    let want = [k / m * (3.0 - s5) / 2.0, k / m * (3.0 + s5) / 2.0];
    assert_close(&d.real_values().expect("real"), &want, 1e-14);
    assert_close(&want, &[0.57294901687515765, 3.9270509831248424], 1e-15);
    assert!(mass_orthonormality(&mm, &d.vectors) < 1e-14);
    assert!(residual(&kk, &mm, &d) < 1e-14);
    // Mode 1 in phase (golden ratio: x2/x1 = (1+√5)/2), mode 2 opposite.
    let v = d.vectors.map(|z| z.re);
    assert!(close(v[(1, 0)] / v[(0, 0)], (1.0 + s5) / 2.0, 1e-13));
    assert!(close(v[(1, 1)] / v[(0, 1)], (1.0 - s5) / 2.0, 1e-13));
    assert!(d.diagnostics.is_empty());
}

/// Seed 002, cart–pendulum with M = 10, m = 2, k = 40, g = 9.81 and the
/// seed's pendulum length `I=0.5` (read as l = 0.5 m):
/// M_matrix = [M+m m*l; m m*l] = [12 1; 2 1], K_matrix = [k 0; 0 m*g].
/// By hand det(K − λM) = 10λ² − 275.44λ + 784.8; SymPy: λ = 3443/250 ∓
/// √6949249/250 = 3.2274286952953844, 24.316571304704616 (the seed's
/// closed form (kl + g(m+M) ∓ √((kl + g(m+M))² − 4gklM))/(2lM) agrees).
/// The seed's M is not symmetric (its second row is the pendulum equation
/// not multiplied by l), so MATLAB and we take the general path; the
/// frequencies are still right.
#[test]
fn seed_cart_pendulum() {
    let want = [3.2274286952953844, 24.316571304704616];
    let mm = mat(2, &[12.0, 1.0, 2.0, 1.0]);
    let kk = mat(2, &[40.0, 0.0, 0.0, 2.0 * 9.81]);
    let d = modal::eig_pair(&kk, &mm, PairOptions::default()).expect("eig");
    assert_eq!(d.method, Method::General);
    assert_close(&d.real_values().expect("real"), &want, 1e-13);
    assert!(residual(&kk, &mm, &d) < 1e-13);
    assert_eq!(
        d.diagnostics,
        vec![Diagnostic::NotSymmetric {
            name: "M",
            row: 1,
            col: 2
        }]
    );
    // Symmetric form (pendulum row times l): M = [12 1; 1 0.5],
    // K = [40 0; 0 9.81]; same λ, and V'MV = I. SciPy eigh gives
    // V = [[-0.2788, -0.1492], [-0.1098, 1.5453]] (our signs: column 1
    // negated).
    let ms = mat(2, &[12.0, 1.0, 1.0, 0.5]);
    let ks = mat(2, &[40.0, 0.0, 0.0, 9.81]);
    let d = modal::eig_pair(&ks, &ms, PairOptions::default()).expect("eig");
    assert_eq!(d.method, Method::Cholesky);
    assert_close(&d.real_values().expect("real"), &want, 1e-13);
    assert!(mass_orthonormality(&ms, &d.vectors) < 1e-14);
    let v = d.vectors.map(|z| z.re);
    assert_close(
        &[v[(0, 0)], v[(1, 0)], v[(0, 1)], v[(1, 1)]],
        &[
            0.27880084064026467,
            0.10978263466166815,
            -0.14923166975639507,
            1.5452986032242255,
        ],
        1e-12,
    );
    // The seed's script, as typed (f in Hz).
    let got = numbers(
        "M = 10; m = 2; k = 40; g = 9.81; l = 0.5;
         M_matrix = [M+m m*l; m m*l]; K_matrix = [k 0; 0 m*g];
         [V, D] = eig(K_matrix, M_matrix); f = sqrt(diag(D))/(2*pi);
         fprintf('%.17g\\n', f);",
    );
    assert_close(&got, &[0.28592258372178925, 0.7848222389044506], 1e-12);
}

/// Seed 002, three masses hung from the ceiling by three springs in series
/// (ceiling–k1–m1–k2–m2–k3–m3), m = 100 kg each, k1 = 4000, k2 = 2000,
/// k3 = 1000 N/m. The potential energy ½k1x1² + ½k2(x2−x1)² + ½k3(x3−x2)²
/// gives the symmetric K = [k1+k2 −k2 0; −k2 k2+k3 −k3; 0 −k3 k3] (gravity
/// only shifts the equilibrium). SciPy `eigh(K, 100*eye(3))`: λ =
/// 4.524933868350234, 25.134647773614848, 70.34041835803492;
/// f = 0.33855267516464405, 0.7979148235958375, 1.3348196924990772 Hz.
#[test]
fn three_mass_corrected() {
    let kk = mat(
        3,
        &[
            6000.0, -2000.0, 0.0, -2000.0, 3000.0, -1000.0, 0.0, -1000.0, 1000.0,
        ],
    );
    let mm = DMatrix::identity(3, 3) * 100.0;
    let d = modal::eig_pair(&kk, &mm, PairOptions::default()).expect("eig");
    assert_eq!(d.method, Method::Cholesky);
    assert!(d.diagnostics.is_empty());
    assert_close(
        &d.real_values().expect("real"),
        &[4.524933868350234, 25.134647773614848, 70.34041835803492],
        1e-13,
    );
    assert!(mass_orthonormality(&mm, &d.vectors) < 1e-14);
    assert!(residual(&kk, &mm, &d) < 1e-13);
    // SciPy's V with our signs (largest component positive).
    let v = d.vectors.map(|z| z.re);
    let want = mat(
        3,
        &[
            0.01705987100831625,
            0.04317041328365229,
            0.0885735638782717,
            0.0473198736191879,
            0.0752575832446576,
            -0.04579438529817295,
            0.0864279489623796,
            -0.04972536154812846,
            0.00758933838119055,
        ],
    );
    assert!((v - want).amax() < 1e-12);
    let got = numbers(
        "m1 = 100; m2 = 100; m3 = 100; k1 = 4000; k2 = 2000; k3 = 1000;
         M_matrix = [m1 0 0; 0 m2 0; 0 0 m3];
         K_matrix = [k1+k2, -k2, 0; -k2, k2+k3, -k3; 0, -k3, k3];
         [V, D] = eig(K_matrix, M_matrix); f = sqrt(diag(D))/(2*pi);
         fprintf('%.17g\\n', f, V'*M_matrix*V - eye(3));",
    );
    assert_close(
        &got[..3],
        &[0.33855267516464405, 0.7979148235958375, 1.3348196924990772],
        1e-12,
    );
    assert!(got[3..].iter().all(|x| x.abs() < 1e-13), "{got:?}");
}

/// The seed's K_matrix = [k1+k2, k2, 0; -k2, k2+k3, -k3; 0, -k3 k3]:
/// K(1,2) = +k2 where K(2,1) = −k2. Octave `[V,D] = eig(K, 100*eye(3))`:
/// 46.6254 ± 14.0250i and 6.7493 (V(:,3) = [-0.1221; 0.3251; 1.0000]).
/// By hand its characteristic polynomial (over M = 100 I) is
/// λ³ − 100λ² + 3200λ − 16000; numpy's roots: 6.749274169106299,
/// 46.625362915446836 ± 14.025006877075278i.
#[test]
fn seed_three_mass_wrong_k_warns() {
    let kk = mat(
        3,
        &[
            6000.0, 2000.0, 0.0, -2000.0, 3000.0, -1000.0, 0.0, -1000.0, 1000.0,
        ],
    );
    let mm = DMatrix::identity(3, 3) * 100.0;
    let d = modal::eig_pair(&kk, &mm, PairOptions::default()).expect("eig");
    assert_eq!(d.method, Method::General);
    let re: Vec<f64> = d.values.iter().map(|z| z.re).collect();
    let im: Vec<f64> = d.values.iter().map(|z| z.im).collect();
    assert_close(
        &re,
        &[6.749274169106299, 46.625362915446836, 46.625362915446836],
        1e-12,
    );
    assert_close(&im, &[0.0, 14.025006877075278, -14.025006877075278], 1e-12);
    assert!(residual(&kk, &mm, &d) < 1e-12);
    // Octave's (LAPACK dggev) scaling of the real vector.
    let v: Vec<f64> = d.vectors.column(0).iter().map(|z| z.re).collect();
    assert_close(&v, &[-0.1221, 0.3251, 1.0], 2e-3);
    assert_eq!(
        d.diagnostics,
        vec![
            Diagnostic::NotSymmetric {
                name: "K",
                row: 1,
                col: 2
            },
            Diagnostic::ComplexEigenvalues
        ]
    );
    let text = warnings(
        "K = [6000, 2000, 0; -2000, 3000, -1000; 0, -1000 1000]; [V, D] = eig(K, 100*eye(3));",
    );
    assert!(
        text.contains("warning: K is not symmetric: a passive spring network has a symmetric stiffness matrix — check K(1,2)"),
        "{text}"
    );
    assert!(
        text.contains("warning: complex eigenvalues for an undamped system"),
        "{text}"
    );
    // The corrected K raises nothing.
    let text = warnings(
        "K = [6000, -2000, 0; -2000, 3000, -1000; 0, -1000 1000]; e = eig(K, 100*eye(3));",
    );
    assert_eq!(text, "");
}

#[test]
fn mass_matrix_warnings() {
    // Symmetric but indefinite M: general path, warned.
    let text = warnings("e = eig([2 0; 0 1], [1 2; 2 1]);");
    assert!(text.contains("M is not positive definite"), "{text}");
    let text = warnings("e = eig([2 0; 0 1], [1 0.5; 0.2 1]);");
    assert!(
        text.contains("M is not symmetric: a mass matrix is symmetric (kinetic energy is a quadratic form) — check M(1,2) against M(2,1)"),
        "{text}"
    );
    // Rounding-sized asymmetry is not reported.
    let kk = mat(2, &[2.0, -1.0, -1.0 + 1e-13, 2.0]);
    let d = modal::eig_pair(&kk, &DMatrix::identity(2, 2), PairOptions::default()).expect("eig");
    assert!(d.diagnostics.is_empty());
    assert_eq!(d.method, Method::Cholesky);
}

/// `'qz'` forces the general path even on a symmetric-definite pair; the
/// eigenvalues agree.
#[test]
fn qz_flag() {
    let got = numbers("e = eig([6 -3; -3 3], [2 0; 0 2], 'qz'); fprintf('%.17g\\n', e);");
    assert_close(&got, &[0.57294901687515765, 3.9270509831248424], 1e-13);
}

// --------------------------------------------------------------- errors

#[test]
fn bad_input_is_refused_clearly() {
    let e = DMatrix::<f64>::identity(2, 2);
    let r = modal::eig_pair(&mat(1, &[1.0, 2.0, 3.0]), &e, PairOptions::default());
    assert_eq!(
        r.unwrap_err(),
        ModalError::NotSquare {
            name: "K",
            rows: 1,
            cols: 3
        }
    );
    let r = modal::eig_pair(&e, &DMatrix::identity(3, 3), PairOptions::default());
    assert!(matches!(r, Err(ModalError::SizeMismatch { .. })));
    let r = modal::eig_pair(&e, &mat(2, &[1.0, 0.0, 0.0, 0.0]), PairOptions::default());
    assert_eq!(r.unwrap_err(), ModalError::SingularMass);
    let r = modal::eig_pair(
        &mat(2, &[1.0, f64::NAN, 0.0, 1.0]),
        &e,
        PairOptions::default(),
    );
    assert_eq!(
        r.unwrap_err(),
        ModalError::NotFinite {
            name: "K",
            row: 1,
            col: 2
        }
    );
    let r = modal::eig_pair(
        &DMatrix::zeros(0, 0),
        &DMatrix::zeros(0, 0),
        PairOptions::default(),
    );
    assert_eq!(r.unwrap_err(), ModalError::Empty { name: "K" });

    for (code, want) in [
        ("eig([1 2 3])", "A must be a square matrix, not 1-by-3"),
        ("eig([1 NaN; 0 1])", "must not contain NaN or Inf"),
        (
            "eig(eye(2), eye(3))",
            "K and M must be the same size (K is 2-by-2, M is 3-by-3)",
        ),
        ("eig(eye(2), [1 0; 0 0])", "M is singular"),
        (
            "eig([1 Inf; 0 1], eye(2))",
            "K must not contain NaN or Inf (see K(1,2))",
        ),
        ("eig([], [])", "K is empty"),
        ("eig(eye(2), 'sideways')", "unknown option 'sideways'"),
        ("eig({1})", "must be numeric"),
        ("chol([1 2; 2 1])", "Matrix must be positive definite"),
        ("chol([1 2 3])", "Matrix must be square"),
        (
            "modal(eye(2), eye(3), eye(2))",
            "M and C must be the same size",
        ),
        ("modal([], [], [])", "M is empty"),
        (
            "modal(eye(2), zeros(2), [1 2 3])",
            "K must be a square matrix",
        ),
        ("modal([1 0; 0 0], zeros(2), eye(2))", "M is singular"),
        (
            "[V, D] = eig(sym([1 1; 0 1]))",
            "no full set of exact eigenvectors",
        ),
    ] {
        let text = error(code);
        assert!(text.contains(want), "{code}: {text}");
    }
    // eig([]) is empty, as in MATLAB.
    assert_eq!(numbers("fprintf('%d\\n', size(eig([])));"), vec![0.0, 1.0]);
}

// ------------------------------------------------------ chol, issymmetric

/// By hand: [4 2; 2 3] = R'R with R = [2 1; 0 √2].
#[test]
fn chol_is_upper() {
    let got = numbers("R = chol([4 2; 2 3]); fprintf('%.17g\\n', R);");
    assert_close(&got, &[2.0, 0.0, 1.0, 2f64.sqrt()], 1e-15);
    // [R, p] = chol(A): p is the first failing minor, R the factor before it.
    let got = numbers("[R, p] = chol([1 2; 2 1]); fprintf('%.17g\\n', p, R);");
    assert_eq!(got, vec![2.0, 1.0]);
    let got = numbers("[R, p] = chol([9 0; 0 4]); fprintf('%.17g\\n', p, R);");
    assert_eq!(got, vec![0.0, 3.0, 0.0, 0.0, 2.0]);
}

#[test]
fn issymmetric_is_exact() {
    let got = numbers(
        "fprintf('%d\\n', issymmetric([1 2; 2 1]), issymmetric([1 2; 2.0000001 1]), issymmetric([1 2 3]), issymmetric([0 1; -1 0], 'skew'), issymmetric(sym([1 2; 2 1])));",
    );
    assert_eq!(got, vec![1.0, 0.0, 0.0, 1.0, 1.0]);
}

// ---------------------------------------------------------------- modal

/// One DOF, m = 1, c = 0.4, k = 4: ωn = √(k/m) = 2, ζ = c/(2√(km)) = 0.1,
/// ωd = ωn√(1−ζ²) = 2√0.99; poles −0.2 ± 2√0.99 i (by hand).
#[test]
fn modal_single_dof_by_hand() {
    let s = modal::modal(&mat(1, &[1.0]), &mat(1, &[0.4]), &mat(1, &[4.0])).expect("modal");
    assert_close(
        &[s.wn[0].re, s.zeta[0], s.wd[0]],
        &[2.0, 0.1, 2.0 * 0.99f64.sqrt()],
        1e-14,
    );
    assert!(close(s.fn_hz[0].re, 1.0 / std::f64::consts::PI, 1e-14));
    assert!(s.proportional);
    let got = numbers(
        "s = modal(1, 0.4, 4); fprintf('%.17g\\n', s.wn, s.fn, s.zeta, s.wd, real(s.poles), imag(s.poles), s.shapes, s.proportional);",
    );
    let wd = 2.0 * 0.99f64.sqrt();
    assert_close(
        &got,
        &[
            2.0,
            1.0 / std::f64::consts::PI,
            0.1,
            wd,
            -0.2,
            -0.2,
            wd,
            -wd,
            1.0,
            1.0,
        ],
        1e-13,
    );
}

/// Proportional damping C = αM + βK on the two-mass chain of
/// `two_mass_chain_by_hand`: each mode has ζ_r = α/(2ω_r) + βω_r/2 (by
/// hand, from Φᵀ C Φ = αI + βΛ).
#[test]
fn modal_proportional_damping() {
    let (k, m, alpha, beta) = (3.0, 2.0, 0.1, 0.02);
    let kk = mat(2, &[2.0 * k, -k, -k, k]);
    let mm = mat(2, &[m, 0.0, 0.0, m]);
    let cc = &mm * alpha + &kk * beta;
    let s = modal::modal(&mm, &cc, &kk).expect("modal");
    assert!(s.proportional);
    let s5 = 5f64.sqrt();
    let w = [
        (k / m * (3.0 - s5) / 2.0).sqrt(),
        (k / m * (3.0 + s5) / 2.0).sqrt(),
    ];
    let wn: Vec<f64> = s.wn.iter().map(|z| z.re).collect();
    assert_close(&wn, &w, 1e-14);
    let zeta: Vec<f64> = w
        .iter()
        .map(|w| alpha / (2.0 * w) + beta * w / 2.0)
        .collect();
    assert_close(&s.zeta, &zeta, 1e-12);
    assert!(mass_orthonormality(&mm, &s.shapes) < 1e-14);
}

/// Non-proportional damping: the three-mass system with the seed's
/// C = [c1+c2 −c2 0; −c2 c2+c3 −c3; 0 −c3 c3], c = 5, 10, 15 N·s/m.
/// SciPy `eigvals` of the state matrix [0 I; −M⁻¹K −M⁻¹C], one per pair,
/// ζ = −Re λ/|λ|, sorted by |λ|: 0.00788554153189704, 0.02533097341621473,
/// 0.01564827251875528 (numpy
/// `np.linalg.eigvals`); |λ| = 2.12737456, 5.01386393, 8.38549083, close
/// to the undamped ωn (light damping).
#[test]
fn modal_three_mass_seed_damping() {
    let got = numbers(
        "M = 100*eye(3); C = [15 -10 0; -10 25 -15; 0 -15 15];
         K = [6000 -2000 0; -2000 3000 -1000; 0 -1000 1000];
         s = modal(M, C, K); fprintf('%.17g\\n', s.wn, s.zeta, s.proportional, s.wd);",
    );
    assert_close(
        &got[..3],
        &[2.1271891943008345, 5.013446695998158, 8.386919479644176],
        1e-13,
    );
    assert_close(
        &got[3..6],
        &[
            0.00788554153189704,
            0.02533097341621473,
            0.01564827251875528,
        ],
        1e-10,
    );
    assert_eq!(got[6], 0.0);
    // Damped natural frequencies Im λ (numpy).
    assert_close(
        &got[7..],
        &[2.1273084191855363, 5.012255073683452, 8.384464097461198],
        1e-12,
    );
}

#[test]
fn modal_warns_like_eig() {
    let text = warnings(
        "s = modal(100*eye(3), zeros(3), [6000, 2000, 0; -2000, 3000, -1000; 0, -1000 1000]);",
    );
    assert!(text.contains("K is not symmetric"), "{text}");
    let text = warnings("s = modal(eye(2), [1 0.5; 0 1], [2 -1; -1 2]);");
    assert!(text.contains("C is not symmetric"), "{text}");
}

// ------------------------------------------------------------------ FRF

/// One DOF: H(ω) = 1/(k − mω² + icω) by hand.
#[test]
fn frf_single_dof_by_hand() {
    let (m, c, k) = (mat(1, &[1.0]), mat(1, &[0.4]), mat(1, &[4.0]));
    let w = [0.0, 1.0, 2.0, 3.0];
    let f = frf::frf(&m, &c, &k, &w).expect("frf");
    for (wk, h) in w.iter().zip(&f.h) {
        let want = Complex64::new(1.0, 0.0) / Complex64::new(4.0 - wk * wk, 0.4 * wk);
        assert!((h[(0, 0)] - want).norm() < 1e-15, "{wk}");
    }
    assert!(f.singular.is_empty());
}

/// Two DOF (the cart–pendulum in symmetric form, with the seed's C = 2 on
/// the cart): H = adj(Z)/det(Z) for Z = K − ω²M + iωC, by hand for 2×2:
/// H11 = Z22/det, H12 = −Z12/det.
#[test]
fn frf_two_dof_matches_the_adjugate() {
    let m = mat(2, &[12.0, 1.0, 1.0, 0.5]);
    let c = mat(2, &[2.0, 0.0, 0.0, 0.0]);
    let k = mat(2, &[40.0, 0.0, 0.0, 9.81]);
    let w: Vec<f64> = (0..=50).map(|i| i as f64 * 0.1).collect();
    let f = frf::frf(&m, &c, &k, &w).expect("frf");
    for (wk, h) in w.iter().zip(&f.h) {
        let z =
            |i: usize, j: usize| Complex64::new(k[(i, j)] - wk * wk * m[(i, j)], wk * c[(i, j)]);
        let det = z(0, 0) * z(1, 1) - z(0, 1) * z(1, 0);
        assert!((h[(0, 0)] - z(1, 1) / det).norm() <= 1e-12 * h[(0, 0)].norm());
        assert!((h[(0, 1)] + z(0, 1) / det).norm() <= 1e-12 * h[(0, 1)].norm().max(1e-300));
    }
}

/// The peak of the one-DOF receptance: by hand |H| is largest at
/// ω = ωn√(1 − 2ζ²) with |H|max = 1/(2ζk√(1 − ζ²)); m = 1, c = 0.2,
/// k = 4: ζ = 0.05, ω = 2√0.995, |H| = 1/(0.4√0.9975).
#[test]
fn resonance_peak_single_dof() {
    let (m, c, k) = (mat(1, &[1.0]), mat(1, &[0.2]), mat(1, &[4.0]));
    let w: Vec<f64> = (0..=100).map(|i| i as f64 * 0.05).collect();
    let p = frf::peaks(&m, &c, &k, 1, 1, &w).expect("peaks");
    assert_eq!(p.len(), 1);
    assert!(close(p[0].w, 2.0 * 0.995f64.sqrt(), 1e-7), "{p:?}");
    assert!(
        close(p[0].magnitude, 1.0 / (0.4 * 0.9975f64.sqrt()), 1e-12),
        "{p:?}"
    );
    // Sampled data, refined by a parabola: close, not exact.
    let mag: Vec<f64> = w
        .iter()
        .map(|&x| 1.0 / Complex64::new(4.0 - x * x, 0.2 * x).norm())
        .collect();
    let g = frf::grid_peaks(&w, &mag);
    assert_eq!(g.len(), 1);
    assert!((g[0].w - 2.0 * 0.995f64.sqrt()).abs() < 0.01, "{g:?}");
    assert!(frf::peaks(&m, &c, &k, 2, 1, &w).is_err());
}

/// Three-mass system with the seed's damping: |H11| has three peaks, each
/// within 1 % of an undamped natural frequency (light damping; the
/// frequencies from `three_mass_corrected`).
#[test]
fn resonance_peaks_three_mass() {
    let m = DMatrix::identity(3, 3) * 100.0;
    let c = mat(3, &[15.0, -10.0, 0.0, -10.0, 25.0, -15.0, 0.0, -15.0, 15.0]);
    let k = mat(
        3,
        &[
            6000.0, -2000.0, 0.0, -2000.0, 3000.0, -1000.0, 0.0, -1000.0, 1000.0,
        ],
    );
    let w: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.01).collect();
    let p = frf::peaks(&m, &c, &k, 1, 1, &w).expect("peaks");
    let wn = [2.1271891943008345, 5.013446695998158, 8.386919479644176];
    assert_eq!(p.len(), 3, "{p:?}");
    for (peak, w) in p.iter().zip(wn) {
        assert!((peak.w - w).abs() < 0.01 * w, "{p:?}");
    }
}

/// An undamped system driven exactly at ωn = 2: the dynamic stiffness is
/// singular; H there is Inf (MATLAB's inv) and the frequency is listed.
#[test]
fn frf_singular_frequency_is_reported() {
    let (m, c, k) = (mat(1, &[1.0]), mat(1, &[0.0]), mat(1, &[4.0]));
    let f = frf::frf(&m, &c, &k, &[1.0, 2.0, 3.0]).expect("frf");
    assert_eq!(f.singular, vec![2.0]);
    assert!(f.h[1][(0, 0)].re.is_infinite());
    assert!(frf::frf(&m, &c, &k, &[f64::NAN]).is_err());
    assert!(matches!(
        frf::frf(&m, &mat(2, &[1.0, 0.0, 0.0, 1.0]), &k, &[1.0]),
        Err(ModalError::SizeMismatch { .. })
    ));
}
