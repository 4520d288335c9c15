//! Modal analysis builtins: `eig`, `chol`, `issymmetric`, `modal`, `frf`.
//!
//! Owns: MATLAB's argument and output conventions for these (`e =
//! eig(A)`, `[V, D] = eig(A)`, `eig(K, M)`, the `'vector'`/`'matrix'`
//! and `'chol'`/`'qz'` flags, `[R, p] = chol(A)`), the symbolic form of
//! `eig`, and turning `analysis::modal`'s diagnostics into warnings and
//! its errors into messages. It must not compute: every eigenvalue comes
//! from `analysis::modal` (and through it `numeric::eigen`).
//!
//! Orders (documented in `help eig` too): a real symmetric (or complex
//! Hermitian) `A` gives real eigenvalues ascending; a general real `A`
//! gives them sorted by real part, conjugate pairs adjacent with the
//! positive imaginary part first (MATLAB's order is LAPACK's unsorted
//! Schur order, so it may differ); a general complex `A` the order of
//! the complex Schur form;
//! `eig(K, M)` with symmetric K and symmetric positive definite M gives
//! real eigenvalues ascending and `V'*M*V = I`; other pairs are sorted by
//! real part. Eigenvector signs follow our convention (the first
//! component of largest modulus is real and positive), which may differ
//! from MATLAB's (LAPACK fixes no sign).
use std::rc::Rc;

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::super::array::Array;
use super::super::error::{invalid, type_error, EvalResult};
use super::super::interp::Ctx;
use super::super::ops::{from_cmat, to_cmat, to_rmat};
use super::super::symbolic::{to_sym, SymValue};
use super::super::value::{Struct, Value};
use super::linalg::numeric;
use super::{pure, Builtin, Outputs};
use crate::analysis::frf;
use crate::analysis::modal::{self, Decomposition, ModalError, PairOptions};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("eig", 1, 3, "e = eig(A), [V, D] = eig(A): eigenvalues (a column) and eigenvectors (unit 2-norm, A*V = V*D); real symmetric A: ascending; otherwise sorted by real part, conjugate pairs adjacent. e = eig(K, M), [V, D] = eig(K, M): K*V = M*V*D; symmetric K and positive definite M: ascending, V'*M*V = I (natural frequencies sqrt(e)). Warns when K or M is not symmetric, M not positive definite, or the eigenvalues of an undamped system are complex. eig(sym(A)): exact eigenvalues; [V, D] = eig(sym(A)): exact vectors (null-space bases, free component 1). Flags 'vector', 'matrix', 'chol', 'qz'. Signs of vectors may differ from MATLAB's", eig),
    pure("chol", 1, 2, "R = chol(A): upper triangular R with R'*R = A (A symmetric positive definite; only its upper triangle is read); [R, p] = chol(A): p = 0, or the order of the first minor that is not positive definite", chol),
    pure("issymmetric", 1, 2, "issymmetric(A): whether A is square and A == A.' exactly; issymmetric(A, 'skew'): A == -A.'", issymmetric),
    pure("frf", 4, 4, "H = frf(M, C, K, w): receptances H(:,:,k) = inv(K - w(k)^2*M + 1i*w(k)*C) for the frequencies w in rad/s (an n-by-n-by-numel(w) array, as the loop H(:,:,k) = inv(...) builds); H11 = squeeze(H(1,1,:)). Warns at frequencies where the dynamic stiffness is singular (their H is Inf)", frf_fn),
    pure("modal", 2, 3, "s = modal(M, C, K) (or modal(M, K)): struct with wn (undamped natural frequencies, rad/s, ascending), fn (Hz), zeta (damping ratios from the state-space poles), wd (damped natural frequencies, rad/s), shapes (mode shapes as columns, V'*M*V = I), poles (state-space eigenvalues) and proportional (whether C is proportional damping)", modal_fn),
];

fn modal_error(func: &str, e: ModalError) -> super::super::error::EvalError {
    invalid(format!("{func}: {e}"))
}

/// A real square numeric argument as a matrix.
fn real_matrix(v: &Value, func: &str, name: &str) -> EvalResult<DMatrix<f64>> {
    let a = numeric(v, func)?;
    if a.is_complex() {
        return Err(invalid(format!("{func}: {name} must be real")));
    }
    Ok(to_rmat(&a))
}

fn column(values: &[Complex64]) -> Value {
    Value::from_array(Array::from_complex(values.len(), 1, values))
}

fn diagonal(values: &[Complex64]) -> Value {
    let n = values.len();
    let mut d = vec![Complex64::new(0.0, 0.0); n * n];
    for (k, &z) in values.iter().enumerate() {
        d[k * n + k] = z;
    }
    Value::from_array(Array::from_complex(n, n, &d))
}

/// `eig`'s outputs: the eigenvalues as a column (`'vector'`) or a
/// diagonal matrix (`'matrix'`), and the vectors.
/// Eigenvalues as `eig` returns them: a column, or (`'matrix'`, or as
/// the second output) a diagonal matrix.
fn eigenvalues(values: &[Complex64], as_vector: bool) -> Value {
    if as_vector {
        column(values)
    } else {
        diagonal(values)
    }
}

fn outputs(d: &Decomposition, nargout: usize, vector_form: Option<bool>) -> Outputs {
    let values = |as_vector: bool| eigenvalues(&d.values, as_vector);
    if nargout < 2 {
        return Outputs::One(values(vector_form.unwrap_or(true)));
    }
    Outputs::Many(vec![
        Value::from_array(from_cmat(&d.vectors)),
        values(vector_form.unwrap_or(false)),
    ])
}

fn eig(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let mut vector_form = None;
    let mut options = PairOptions::default();
    let mut mats = Vec::new();
    for a in args {
        if a.is_string() {
            match a.to_str("eig: option")?.to_ascii_lowercase().as_str() {
                "vector" => vector_form = Some(true),
                "matrix" => vector_form = Some(false),
                "qz" => options.general = true,
                "chol" | "balance" | "nobalance" => {}
                other => return Err(invalid(format!("eig: unknown option '{other}'"))),
            }
        } else {
            mats.push(a);
        }
    }
    match mats.as_slice() {
        [a] if matches!(a, Value::Sym(_)) => symbolic_eig(ctx, a, nargout),
        [a] => {
            let arr = numeric(a, "eig")?;
            if arr.rows() != arr.cols() {
                return Err(invalid(format!(
                    "eig: A must be a square matrix, not {}-by-{}",
                    arr.rows(),
                    arr.cols()
                )));
            }
            if !super::linalg::all_finite(&arr) {
                return Err(invalid("eig: input must not contain NaN or Inf"));
            }
            if nargout < 2 && !arr.is_complex() {
                let values =
                    modal::eig_values(&to_rmat(&arr)).map_err(|e| modal_error("eig", e))?;
                // Without the vectors: ten times faster for a large A.
                return Ok(Outputs::One(eigenvalues(
                    &values,
                    vector_form.unwrap_or(true),
                )));
            }
            let d = if arr.is_complex() {
                complex_eig(&to_cmat(&arr))?
            } else {
                modal::eig(&to_rmat(&arr)).map_err(|e| modal_error("eig", e))?
            };
            Ok(outputs(&d, nargout, vector_form))
        }
        [k, m] => {
            if matches!(k, Value::Sym(_)) || matches!(m, Value::Sym(_)) {
                return Err(type_error(
                    "eig: the generalised problem eig(K, M) is numeric; use double(K) and double(M)",
                ));
            }
            let k = real_matrix(k, "eig", "K")?;
            let m = real_matrix(m, "eig", "M")?;
            let d = modal::eig_pair(&k, &m, options).map_err(|e| modal_error("eig", e))?;
            for diag in &d.diagnostics {
                ctx.warn(&diag.to_string());
            }
            Ok(outputs(&d, nargout, vector_form))
        }
        _ => Err(invalid("eig: expected eig(A) or eig(K, M)")),
    }
}

/// A complex `A`: Hermitian ones get real eigenvalues ascending.
fn complex_eig(a: &DMatrix<Complex64>) -> EvalResult<Decomposition> {
    let e = crate::numeric::eigen::vectors::general_complex(a)
        .ok_or_else(|| invalid("eig: the eigenvalue iteration did not converge"))?;
    let hermitian = a == &a.adjoint();
    let (mut values, mut vectors) = (e.values, e.vectors);
    if hermitian {
        let mut order: Vec<usize> = (0..values.len()).collect();
        order.sort_by(|&p, &q| values[p].re.total_cmp(&values[q].re));
        let sorted: Vec<Complex64> = order
            .iter()
            .map(|&k| Complex64::new(values[k].re, 0.0))
            .collect();
        let mut v = DMatrix::zeros(vectors.nrows(), vectors.ncols());
        for (j, &k) in order.iter().enumerate() {
            v.set_column(j, &vectors.column(k));
        }
        values = sorted;
        vectors = v;
    }
    Ok(Decomposition {
        values,
        vectors,
        method: modal::Method::General,
        diagnostics: Vec::new(),
    })
}

fn symbolic_eig(ctx: &Ctx, a: &Value, nargout: usize) -> EvalResult<Outputs> {
    let s = to_sym(a)?;
    let (r, c) = s.size();
    if r != c {
        return Err(invalid(format!(
            "eig: A must be a square matrix, not {r}-by-{c}"
        )));
    }
    if s.relation().is_some() {
        return Err(type_error(
            "eig: argument must be a matrix, not an equation",
        ));
    }
    let simplify = |e: &crate::cas::Expr| crate::cas::simplify(e, &ctx.assumptions);
    if nargout >= 2 {
        let Some((values, vectors)) = modal::symbolic_eigenvectors(s.elements(), r)? else {
            return Err(invalid(
                "eig: no full set of exact eigenvectors (the matrix is defective, or the algebra cannot show that A - lambda*I is singular for an eigenvalue lambda); [V, D] = eig(double(A)) gives numeric ones",
            ));
        };
        let v: Vec<_> = vectors.iter().flatten().map(simplify).collect();
        let mut d = vec![crate::cas::Expr::int(0); r * r];
        for (k, e) in values.iter().enumerate() {
            d[k * r + k] = simplify(e);
        }
        for e in v.iter().chain(&d) {
            crate::cas::check(e)?;
        }
        return Ok(Outputs::Many(vec![
            SymValue::matrix(r, r, v).into_value(),
            SymValue::matrix(r, r, d).into_value(),
        ]));
    }
    // Simplified under what is assumed (`syms k m positive` turns
    // abs(k)/abs(m) into k/m).
    let values: Vec<_> = modal::symbolic_eigenvalues(s.elements(), r)?
        .iter()
        .map(simplify)
        .collect();
    for e in &values {
        crate::cas::check(e)?;
    }
    Ok(Outputs::One(
        SymValue::matrix(values.len(), 1, values).into_value(),
    ))
}

fn chol(_: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let a = numeric(&args[0], "chol")?;
    if args.len() > 1 {
        let opt = args[1].to_str("chol: option")?;
        if !opt.eq_ignore_ascii_case("upper") {
            return Err(invalid(format!(
                "chol: only the 'upper' factor is supported, not '{opt}'"
            )));
        }
    }
    if a.rows() != a.cols() {
        return Err(invalid("chol: Matrix must be square."));
    }
    if a.is_complex() {
        return Err(invalid("chol: complex matrices are not supported"));
    }
    if !super::linalg::all_finite(&a) {
        return Err(invalid("chol: input must not contain NaN or Inf"));
    }
    // The upper triangle of A is the lower triangle of A.'.
    let at = to_rmat(&a).transpose();
    let (r, p) = match modal::cholesky(&at) {
        Ok(l) => (l.transpose(), 0),
        Err(k) => {
            if nargout < 2 {
                return Err(invalid("chol: Matrix must be positive definite."));
            }
            // MATLAB: R is the factor of the leading (p-1)-by-(p-1) block.
            let q = k - 1;
            let block = at.view((0, 0), (q, q)).into_owned();
            let l = modal::cholesky(&block)
                .map_err(|_| invalid("chol: Matrix must be positive definite."))?;
            (l.transpose(), k)
        }
    };
    let rv = Value::from_array(Array::new(r.nrows(), r.ncols(), r.as_slice().to_vec()));
    if nargout < 2 {
        return Ok(Outputs::One(rv));
    }
    Ok(Outputs::Many(vec![rv, Value::Num(p as f64)]))
}

fn issymmetric(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let skew = match args.get(1) {
        None => false,
        Some(v) => match v
            .to_str("issymmetric: option")?
            .to_ascii_lowercase()
            .as_str()
        {
            "skew" => true,
            "nonskew" => false,
            other => {
                return Err(invalid(format!(
                    "issymmetric: option must be 'skew' or 'nonskew', not '{other}'"
                )))
            }
        },
    };
    if let Value::Sym(s) = &args[0] {
        let (r, c) = s.size();
        if r != c || s.relation().is_some() {
            return Ok(Value::Bool(false).into());
        }
        let e = s.elements();
        let ok = (0..r).all(|i| {
            (0..r).all(|j| {
                let (x, y) = (&e[j * r + i], &e[i * r + j]);
                if skew {
                    crate::cas::normal(&x.plus(y)).is_zero()
                } else {
                    x == y || crate::cas::normal(&x.minus(y)).is_zero()
                }
            })
        });
        return Ok(Value::Bool(ok).into());
    }
    let a = match &args[0] {
        Value::Cell(_) | Value::Struct(_) | Value::Func(_) => {
            return Err(type_error(format!(
                "issymmetric: argument must be numeric, not {}",
                args[0].class_name()
            )))
        }
        v => numeric(v, "issymmetric")?,
    };
    let n = a.rows();
    if n != a.cols() {
        return Ok(Value::Bool(false).into());
    }
    let ok = (0..n).all(|i| {
        (0..n).all(|j| {
            let (x, y) = (a.get_c(j * n + i), a.get_c(i * n + j));
            if skew {
                x == -y
            } else {
                x == y
            }
        })
    });
    Ok(Value::Bool(ok).into())
}

fn modal_fn(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let m = real_matrix(&args[0], "modal", "M")?;
    let (c, k) = if args.len() == 3 {
        (
            real_matrix(&args[1], "modal", "C")?,
            real_matrix(&args[2], "modal", "K")?,
        )
    } else {
        let k = real_matrix(&args[1], "modal", "K")?;
        (DMatrix::zeros(k.nrows(), k.ncols()), k)
    };
    let modes = modal::modal(&m, &c, &k).map_err(|e| modal_error("modal", e))?;
    for d in &modes.diagnostics {
        ctx.warn(&d.to_string());
    }
    let mut s = Struct::new();
    s.set("wn", column(&modes.wn));
    s.set("fn", column(&modes.fn_hz));
    s.set("zeta", Value::column(modes.zeta.clone()));
    s.set("wd", Value::column(modes.wd.clone()));
    s.set("shapes", Value::from_array(from_cmat(&modes.shapes)));
    s.set("poles", column(&modes.poles));
    s.set("proportional", Value::Bool(modes.proportional));
    Ok(Value::Struct(Rc::new(s)).into())
}

fn frf_fn(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let m = real_matrix(&args[0], "frf", "M")?;
    let c = real_matrix(&args[1], "frf", "C")?;
    let k = real_matrix(&args[2], "frf", "K")?;
    let w = numeric(&args[3], "frf")?;
    if w.is_complex() {
        return Err(invalid("frf: the frequencies w must be real (rad/s)"));
    }
    let sizes = [m.shape(), c.shape(), k.shape()];
    if sizes.iter().any(|s| *s != sizes[0]) {
        return Err(invalid(format!(
            "frf: M, C and K must have the same size, not {}x{}, {}x{} and {}x{}",
            sizes[0].0, sizes[0].1, sizes[1].0, sizes[1].1, sizes[2].0, sizes[2].1
        )));
    }
    let n = m.nrows();
    let count = w.len();
    super::super::index::check_size((n * n, count))?;
    let h = frf::frf(&m, &c, &k, w.re()).map_err(|e| modal_error("frf", e))?;
    if let Some(first) = h.singular.first() {
        ctx.warn(&format!(
            "frf: K - w^2*M + i*w*C is singular at w = {first} rad/s ({} frequencies in all): an undamped resonance; H is Inf there",
            h.singular.len()
        ));
    }
    let mut data = Vec::with_capacity(n * n * count);
    for page in &h.h {
        data.extend(page.iter().copied());
    }
    let out = Array::from_complex(1, data.len(), &data).with_dims(&[n, n, count]);
    Ok(Value::from_array(out).into())
}
