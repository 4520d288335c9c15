//! Solving: the roots of one polynomial equation, and linear systems over
//! exact numbers.
//!
//! Owns: `solve_polynomial` — exact roots to degree 2 whatever the
//! coefficients (the quadratic formula, with `i` when the discriminant is
//! negative), rational roots at any degree (from `poly`), quadratics in
//! `x^2` (the frequency equations of two-mass systems), and numeric roots
//! otherwise, each marked inexact; and `solve_linear` — Gaussian
//! elimination with exact pivots (a pivot is non-zero when its expanded,
//! denominator-rationalised form is not zero), which the ODE solver uses
//! for the constants of an initial-value problem. It must not guess: a
//! system it cannot decide is an error.
//!
//! The numeric fallback is the Aberth–Ehrlich iteration (O. Aberth, "Iteration
//! methods for finding all zeros of a polynomial simultaneously", Math.
//! Comp. 27, 1973) started on a circle of the Cauchy bound.

use num_complex::Complex64;
use num_rational::BigRational;
use num_traits::Signed;

use super::assume::{Assumptions, Sign};
use super::error::{CasError, CasResult};
use super::expand::expand;
use super::expr::{Constant, Expr, Func, Node};
use super::number::Number;
use super::poly::{coefficients, RatPoly};
use super::simplify::normal;

/// A root of a polynomial.
#[derive(Debug, Clone, PartialEq)]
pub struct Root {
    /// The value (with `i` for complex roots).
    pub value: Expr,
    /// How many times it repeats.
    pub multiplicity: u32,
    /// Whether exact (numeric roots are floats).
    pub exact: bool,
}

/// The roots of the polynomial `e` in `x`, with multiplicities (ordered by
/// real part, then imaginary part).
pub fn solve_polynomial(e: &Expr, x: &str) -> CasResult<Vec<Root>> {
    let c = coefficients(e, x)?;
    // x^m divides: the root 0 of multiplicity m, then the rest (so that
    // `sqrt(2)*x^3 + x` is a quadratic, solved exactly).
    let zeros = c.iter().take_while(|k| k.is_zero()).count();
    let mut roots = Vec::new();
    if zeros > 0 && zeros + 1 < c.len() {
        roots.push(Root {
            value: Expr::int(0),
            multiplicity: zeros as u32,
            exact: true,
        });
    }
    let c = if zeros + 1 < c.len() {
        &c[zeros..]
    } else {
        &c[..]
    };
    roots.extend(if c.len() <= 3 {
        // Degree 1 and 2: the formula directly (it finds rational roots
        // too, through exact square roots).
        expr_poly_roots(c, e, x)?
    } else if let Some(p) = RatPoly::from_exprs(c) {
        rational_poly_roots(&p)
    } else {
        expr_poly_roots(c, e, x)?
    });
    roots.sort_by(|a, b| {
        let (ra, ia) = numeric_value(&a.value);
        let (rb, ib) = numeric_value(&b.value);
        ra.total_cmp(&rb).then(ia.total_cmp(&ib))
    });
    Ok(roots)
}

fn numeric_value(e: &Expr) -> (f64, f64) {
    let (re, im) = re_im(e);
    (
        re.eval_f64(&|_| None).unwrap_or(0.0),
        im.eval_f64(&|_| None).unwrap_or(0.0),
    )
}

/// The real and imaginary parts of an expression whose symbols are real:
/// the terms with a factor `i`, and the rest.
pub fn re_im(e: &Expr) -> (Expr, Expr) {
    let e = expand(e).unwrap_or_else(|_| e.clone());
    let terms = match e.node() {
        Node::Add(t) => t.clone(),
        _ => vec![e.clone()],
    };
    let i = Expr::constant(Constant::I);
    let (mut re, mut im) = (Vec::new(), Vec::new());
    for t in terms {
        let without = t.divide(&i);
        if without.free_of_i() {
            im.push(without);
        } else {
            re.push(t);
        }
    }
    (Expr::add(re), Expr::add(im))
}

impl Expr {
    /// Whether the imaginary unit does not occur.
    pub fn free_of_i(&self) -> bool {
        match self.node() {
            Node::Const(Constant::I) => false,
            _ => self.operands().all(Expr::free_of_i),
        }
    }
}

fn rat(r: &BigRational) -> Expr {
    Expr::num(Number::Rational(r.clone()))
}

fn rational_poly_roots(p: &RatPoly) -> Vec<Root> {
    let mut out = Vec::new();
    for (factor, m) in p.square_free() {
        let mut rest = factor;
        for r in rest.rational_roots() {
            out.push(Root {
                value: rat(&r),
                multiplicity: m,
                exact: true,
            });
            let linear = RatPoly::new(vec![-r.clone(), num_traits::One::one()]);
            if let Some((q, _)) = rest.div_rem(&linear) {
                rest = q;
            }
        }
        let c: Vec<Expr> = rest.coeffs().iter().map(rat).collect();
        for v in exact_or_numeric(&c) {
            out.push(Root {
                exact: v.is_exact_tree(),
                value: v,
                multiplicity: m,
            });
        }
    }
    out
}

impl Expr {
    /// Whether no inexact number occurs.
    pub fn is_exact_tree(&self) -> bool {
        match self.node() {
            Node::Num(n) => n.is_exact(),
            _ => self.operands().all(Expr::is_exact_tree),
        }
    }
}

/// Roots of a square-free polynomial (lowest coefficient first) with no
/// rational roots: exact for degree ≤ 2 and for quadratics in x², numeric
/// otherwise.
fn exact_or_numeric(c: &[Expr]) -> Vec<Expr> {
    match c.len() {
        0 | 1 => Vec::new(),
        2 => vec![c[0].negate().divide(&c[1])],
        3 => quadratic(&c[2], &c[1], &c[0], true).into_iter().collect(),
        5 if c[1].is_zero() && c[3].is_zero() => biquadratic(c),
        _ => binomial(c).unwrap_or_else(|| numeric_roots(c)),
    }
}

/// The roots of `c[4] x^4 + c[2] x^2 + c[0]`: `±sqrt(y)` for each root `y`
/// of the quadratic in `x^2`, a complex `y` square-rooted in real and
/// imaginary parts (so `x^4 + 4` gives `±1 ± i`, not `sqrt(2*i)`).
fn biquadratic(c: &[Expr]) -> Vec<Expr> {
    let mut out = Vec::new();
    // The roots y themselves are square-rooted next, so their signs must
    // show: x^4 - a^2 gives y = ±abs(a), not ±a. A discriminant that is a
    // square of a polynomial gives ys without roots when their signs show
    // anyway: x^4 + (a^2 + b^2) x^2 + a^2 b^2 gives y = -a^2, -b^2, not
    // (-a^2 - b^2 ± sqrt((a^2 - b^2)^2))/2, whose sign nothing decides.
    let squared = quadratic(&c[4], &c[2], &c[0], true);
    let ys = if squared.iter().all(|y| sign_of(y).is_some()) {
        squared
    } else {
        quadratic(&c[4], &c[2], &c[0], false)
    };
    for y in ys {
        let r = complex_sqrt(&y);
        out.push(normal(&r.negate()));
        out.push(r);
    }
    out
}

/// The principal square root of a constant `u + v*i` with real `u`, `v`:
/// `p + q*i` with `p = sqrt((|y| + u)/2)`, `q = sign(v)*sqrt((|y| - u)/2)`.
fn complex_sqrt(y: &Expr) -> Expr {
    let (u, v) = re_im(y);
    if v.is_zero() {
        return sqrt_signed(y);
    }
    let half = Expr::frac(1, 2);
    let modulus = Expr::pow(normal(&u.times(&u).plus(&v.times(&v))), half.clone());
    let p = Expr::pow(normal(&modulus.plus(&u).times(&half)), half.clone());
    let q = Expr::pow(normal(&modulus.minus(&u).times(&half)), half);
    let q = match v.eval_f64(&|_| None) {
        Some(s) if s < 0.0 => q.negate(),
        _ => q,
    };
    normal(&p.plus(&q.times(&Expr::constant(Constant::I))))
}

/// `sqrt(y)` for a constant `y`, as `i*sqrt(-y)` when `y` is negative.
pub fn sqrt_signed(y: &Expr) -> Expr {
    let y = normal(y);
    let half = Expr::frac(1, 2);
    if sign_of(&y) == Some(false) {
        return Expr::constant(Constant::I).times(&Expr::pow(normal(&y.negate()), half));
    }
    Expr::pow(y, half)
}

/// Whether a constant is nonnegative (`Some(true)`), nonpositive
/// (`Some(false)`), or neither is evident (`abs(k)` and `k^2` are
/// nonnegative for every real `k`).
fn sign_of(y: &Expr) -> Option<bool> {
    match Assumptions::default().decide_sign(y) {
        Sign::Positive | Sign::Nonnegative | Sign::Zero => Some(true),
        Sign::Negative | Sign::Nonpositive => Some(false),
        Sign::Unknown => None,
    }
}

/// The roots of `c[n] x^n + c[0]` for `3 <= n <= 12`: `|w|^(1/n)` times the n-th
/// roots of `sign(w)` for `w = -c[0]/c[n]` (`x^6 - k^6` gives `±|k|` and
/// `|k|*(±1/2 ± sqrt(3)/2*i)`); `None` for other polynomials, or when the
/// sign of `w` is not evident.
fn binomial(c: &[Expr]) -> Option<Vec<Expr>> {
    // Up to degree 12, where the roots of unity have short exact forms.
    let n = c.len().checked_sub(1).filter(|n| (3..=12).contains(n))?;
    if !c[1..n].iter().all(Expr::is_zero) {
        return None;
    }
    let w = normal(&c[0].negate().divide(&c[n]));
    // An odd power of an expression of unknown sign, x^3 - a^3: its real
    // root times the n-th roots of unity, whatever the sign of a.
    if sign_of(&w).is_none() && n % 2 == 1 {
        let b = odd_root(&w, n as i64)?;
        let i = Expr::constant(Constant::I);
        return Some(
            (0..n as i64)
                .map(|j| {
                    let turn = Expr::frac(2 * j, n as i64).times(&Expr::constant(Constant::Pi));
                    let unit = Expr::call(Func::Cos, vec![turn.clone()])
                        .plus(&i.times(&Expr::call(Func::Sin, vec![turn])));
                    normal(&b.times(&unit))
                })
                .collect(),
        );
    }
    let positive = sign_of(&w)?;
    let magnitude = if positive {
        w.clone()
    } else {
        normal(&w.negate())
    };
    let rho = Expr::pow(magnitude, Expr::frac(1, n as i64));
    let i = Expr::constant(Constant::I);
    Some(
        (0..n as i64)
            .map(|j| {
                let turn = Expr::frac(2 * j + i64::from(!positive), n as i64)
                    .times(&Expr::constant(Constant::Pi));
                let unit = Expr::call(Func::Cos, vec![turn.clone()])
                    .plus(&i.times(&Expr::call(Func::Sin, vec![turn])));
                normal(&rho.times(&unit))
            })
            .collect(),
    )
}

/// The real `n`-th root (odd `n`) of a monomial that is an `n`-th power:
/// `-8*a^3*b^6` gives `-2*a*b^2`; `None` otherwise.
fn odd_root(w: &Expr, n: i64) -> Option<Expr> {
    let factors = match w.node() {
        Node::Mul(fs) => fs.clone(),
        _ => vec![w.clone()],
    };
    let mut out = Vec::with_capacity(factors.len());
    for f in &factors {
        if let Some(r) = f.as_number().and_then(Number::as_rational) {
            let root = Expr::pow(Expr::num(Number::Rational(r.abs())), Expr::frac(1, n));
            root.as_number()?;
            out.push(if r.is_negative() { root.negate() } else { root });
            continue;
        }
        let (b, k) = f.split_power();
        let k = k.as_number()?.as_i64()?;
        if k % n != 0 {
            return None;
        }
        out.push(Expr::pow(b, Expr::int(k / n)));
    }
    Some(Expr::mul(out))
}

/// The two roots of `a x^2 + b x + c` (distinct: the caller has removed
/// repeated roots, or the discriminant is tested here). With `polynomial`,
/// a discriminant that is the square of a polynomial gives that polynomial
/// as its root (`(a - b)^2` gives roots `a` and `b`, not ones in `abs`).
fn quadratic(a: &Expr, b: &Expr, c: &Expr, polynomial: bool) -> Vec<Expr> {
    let disc = normal(&b.times(b).minus(&Expr::int(4).times(a).times(c)));
    let two_a = Expr::int(2).times(a);
    let minus_b = b.negate();
    if disc.is_zero() {
        return vec![normal(&minus_b.divide(&two_a)); 2];
    }
    // A symbolic discriminant that is a square, (a - b)^2: its root without
    // abs (the two roots are the same pair either way).
    let symbolic = polynomial && !disc.symbols().is_empty();
    let root = match (
        symbolic.then(|| polynomial_sqrt(&disc)).flatten(),
        symbolic
            .then(|| polynomial_sqrt(&normal(&disc.negate())))
            .flatten(),
    ) {
        (Some(p), _) => p,
        (None, Some(q)) => Expr::constant(Constant::I).times(&q),
        (None, None) => sqrt_signed(&disc),
    };
    vec![
        normal(&minus_b.minus(&root).divide(&two_a)),
        normal(&minus_b.plus(&root).divide(&two_a)),
    ]
}

/// A polynomial `p` with `p^2 = e`, for `e` a polynomial in its symbols
/// of even degree in the first of them (`a^2 - 2*a*b + b^2` gives `a - b`,
/// `a^4 - 2*a^2*b^2 + b^4` gives `a^2 - b^2`, `4*w^2` gives `2*w`), or a
/// positive number; `None` when `e` is not such a square. Found
/// coefficient by coefficient from the top, as a square root of a power
/// series is (`q_k = sqrt(c_2k)`, then each `q_j` from the coefficient of
/// `s^(k+j)`), and checked by squaring.
pub fn polynomial_sqrt(e: &Expr) -> Option<Expr> {
    let e = normal(e);
    if e.is_zero() {
        return Some(e);
    }
    if let Some(n) = e.as_number() {
        return (n.is_exact() && !n.is_negative()).then(|| Expr::pow(e.clone(), Expr::frac(1, 2)));
    }
    let symbols = e.symbols();
    let s = symbols.first()?;
    let c = coefficients(&e, s).ok()?;
    let degree = c.len().checked_sub(1)?;
    if degree == 0 || degree % 2 != 0 || degree > 16 {
        return None;
    }
    let k = degree / 2;
    let lead = polynomial_sqrt(&c[degree])?;
    if lead.is_zero() {
        return None;
    }
    let two_lead = Expr::int(2).times(&lead);
    let mut q = vec![Expr::int(0); k + 1];
    q[k] = lead;
    for j in (0..k).rev() {
        // The coefficient of s^(k+j) in p^2: 2 q_k q_j plus the products of
        // the q found already.
        let known: Vec<Expr> = (j + 1..=k)
            .filter_map(|a| {
                let b = (k + j).checked_sub(a)?;
                (b > j && b <= k).then(|| q[a].times(&q[b]))
            })
            .collect();
        q[j] = normal(&c[k + j].minus(&Expr::add(known)).divide(&two_lead));
    }
    let x = Expr::sym(s);
    let p = normal(&Expr::add(
        q.iter()
            .enumerate()
            .map(|(j, qj)| qj.times(&Expr::pow(x.clone(), Expr::int(j as i64))))
            .collect(),
    ));
    normal(&p.times(&p).minus(&e)).is_zero().then_some(p)
}

/// The roots of `Σ c_j x^j` when `c_j = α_j·c_n·λ^(n-j)` for numbers `α_j`
/// and `λ = c_(n-1)/c_n` (a polynomial in `x/λ` with numeric coefficients,
/// as a chain of compartments gives: `x^3 + 6*x^2/(a*b) + 10*x/(a*b)^2 +
/// 4/(a*b)^3`): `λ` times the roots of `Σ α_j y^j`.
fn scaled_roots(c: &[Expr], x: &str) -> Option<Vec<Root>> {
    let n = c.len().checked_sub(1)?;
    if n < 3 || c[n - 1].is_zero() {
        return None;
    }
    let lambda = normal(&c[n - 1].divide(&c[n]));
    if lambda.symbols().is_empty() {
        return None;
    }
    let alphas: Vec<Expr> = (0..=n)
        .map(|j| {
            let scale = c[n].times(&Expr::pow(lambda.clone(), Expr::int((n - j) as i64)));
            let a = normal(&c[j].divide(&scale));
            a.as_number().is_some().then_some(a)
        })
        .collect::<Option<_>>()?;
    let y = Expr::sym(x);
    let scaled = super::poly::from_coefficients(&alphas, &y);
    let roots = solve_polynomial(&scaled, x).ok()?;
    Some(
        roots
            .into_iter()
            .map(|r| Root {
                value: normal(&lambda.times(&r.value)),
                ..r
            })
            .collect(),
    )
}

/// Roots of a polynomial whose coefficients are not all rational.
fn expr_poly_roots(c: &[Expr], e: &Expr, x: &str) -> CasResult<Vec<Root>> {
    let exact = |v: Expr, m| Root {
        value: v,
        multiplicity: m,
        exact: true,
    };
    Ok(match c.len() {
        0 | 1 => Vec::new(),
        2 => vec![exact(normal(&c[0].negate().divide(&c[1])), 1)],
        3 => {
            let r = quadratic(&c[2], &c[1], &c[0], true);
            if r[0] == r[1] {
                vec![exact(r[0].clone(), 2)]
            } else {
                r.into_iter().map(|v| exact(v, 1)).collect()
            }
        }
        5 if c[1].is_zero() && c[3].is_zero() => {
            biquadratic(c).into_iter().map(|v| exact(v, 1)).collect()
        }
        _ => {
            if let Some(roots) = binomial(c) {
                return Ok(roots.into_iter().map(|v| exact(v, 1)).collect());
            }
            if let Some(roots) = scaled_roots(c, x) {
                return Ok(roots);
            }
            if c.iter().any(|k| k.eval_f64(&|_| None).is_none()) {
                return Err(CasError::NotPolynomial {
                    expr: e.clone(),
                    what: "a polynomial with numeric coefficients (degree 3 or more)",
                    var: x.to_string(),
                });
            }
            numeric_roots(c)
                .into_iter()
                .map(|v| Root {
                    value: v,
                    multiplicity: 1,
                    exact: false,
                })
                .collect()
        }
    })
}

/// Numeric roots as float expressions (`re + im*i`), by Aberth–Ehrlich.
fn numeric_roots(c: &[Expr]) -> Vec<Expr> {
    let coeffs: Option<Vec<f64>> = c.iter().map(|k| k.eval_f64(&|_| None)).collect();
    let Some(coeffs) = coeffs else {
        return Vec::new();
    };
    let mut z = aberth(&coeffs);
    // Real coefficients: complex roots come in exact conjugate pairs.
    let mut paired = vec![false; z.len()];
    for k in 0..z.len() {
        if paired[k] || z[k].im <= 1e-12 * z[k].norm().max(1.0) {
            continue;
        }
        let partner = (0..z.len())
            .filter(|&j| j != k && !paired[j] && z[j].im < 0.0)
            .min_by(|&a, &b| {
                (z[a] - z[k].conj())
                    .norm()
                    .total_cmp(&(z[b] - z[k].conj()).norm())
            });
        if let Some(j) = partner {
            let re = (z[k].re + z[j].re) / 2.0;
            let im = (z[k].im - z[j].im) / 2.0;
            z[k] = Complex64::new(re, im);
            z[j] = Complex64::new(re, -im);
            paired[k] = true;
            paired[j] = true;
        }
    }
    z.into_iter()
        .map(|z| {
            // A real part lost in the rounding of the root is zero: a
            // polynomial with a factor s^2 + w^2 (an undamped mode) must
            // give cos and sin, not exp(6.4e-50*t) times them.
            let tiny = 1e-12 * z.norm().max(1.0);
            let re = Expr::num(Number::float(if z.re.abs() <= tiny { 0.0 } else { z.re }));
            if z.im.abs() <= tiny {
                re
            } else {
                re.plus(&Expr::num(Number::float(z.im)).times(&Expr::constant(Constant::I)))
            }
        })
        .collect()
}

/// All complex roots of `c[0] + c[1] x + ... + c[n] x^n`.
pub fn aberth(c: &[f64]) -> Vec<Complex64> {
    let mut c = c.to_vec();
    while c.last().is_some_and(|v| *v == 0.0) {
        c.pop();
    }
    let n = c.len().saturating_sub(1);
    if n == 0 {
        return Vec::new();
    }
    let lead = c[n];
    let bound = 1.0 + c[..n].iter().map(|v| (v / lead).abs()).fold(0.0, f64::max);
    let mut z: Vec<Complex64> = (0..n)
        .map(|k| Complex64::from_polar(bound, 0.4 + std::f64::consts::TAU * k as f64 / n as f64))
        .collect();
    let eval = |x: Complex64| -> (Complex64, Complex64) {
        let mut p = Complex64::new(0.0, 0.0);
        let mut dp = Complex64::new(0.0, 0.0);
        for &a in c.iter().rev() {
            dp = dp * x + p;
            p = p * x + a;
        }
        (p, dp)
    };
    for _ in 0..500 {
        let mut moved = 0.0f64;
        for k in 0..n {
            let (p, dp) = eval(z[k]);
            if p.norm() == 0.0 {
                continue;
            }
            let ratio = p / dp;
            let repulsion: Complex64 = (0..n)
                .filter(|&j| j != k)
                .map(|j| Complex64::new(1.0, 0.0) / (z[k] - z[j]))
                .sum();
            let w = ratio / (Complex64::new(1.0, 0.0) - ratio * repulsion);
            if w.is_finite() {
                z[k] -= w;
                moved = moved.max(w.norm() / z[k].norm().max(1e-300));
            }
        }
        if moved < 1e-15 {
            break;
        }
    }
    z
}

/// The solution of the linear equations `eqs[k] = 0` in `unknowns`
/// (an error when there is none, or more than one).
pub fn solve_linear(eqs: &[Expr], unknowns: &[&str]) -> CasResult<Vec<Expr>> {
    let solved = solve_linear_free(eqs, unknowns)?;
    if !solved.free.is_empty() {
        return Err(CasError::Singular(
            "underdetermined (infinitely many solutions)",
        ));
    }
    Ok(solved.values)
}

/// The value of a decimal (inexact) number.
fn inexact_value(e: &Expr) -> Option<f64> {
    e.as_number().filter(|n| !n.is_exact()).map(Number::to_f64)
}

/// Whether the decimal `next = v - product` is rounding error: below
/// `1e-9` of the terms it came from. Numeric characteristic roots make
/// the coefficient equations decimal, and a rank decided by exact zero
/// tests would see none of their dependencies (a numerical rank is
/// decided with a tolerance: Golub & Van Loan, Matrix Computations,
/// §5.4.1).
fn cancelled(next: &Expr, v: &Expr, product: &Expr) -> bool {
    let value = |e: &Expr| e.as_number().map(Number::to_f64);
    match (inexact_value(next), value(v), value(product)) {
        (Some(x), Some(a), Some(b)) => x.abs() <= 1e-9 * (a.abs() + b.abs()),
        _ => false,
    }
}

/// Every solution of a linear system: the unknowns left free keep their
/// own symbols, and the others are given in terms of them.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSolution {
    /// One value per unknown.
    pub values: Vec<Expr>,
    /// Which unknowns are free (indices, in order).
    pub free: Vec<usize>,
}

/// The general solution of the linear equations `eqs[k] = 0` (Gauss–Jordan
/// elimination with exact pivots); an error only when they are
/// inconsistent.
pub fn solve_linear_free(eqs: &[Expr], unknowns: &[&str]) -> CasResult<LinearSolution> {
    let n = unknowns.len();
    let zeros: Vec<(&str, Expr)> = unknowns.iter().map(|u| (*u, Expr::int(0))).collect();
    let mut rows: Vec<Vec<Expr>> = Vec::with_capacity(eqs.len());
    for eq in eqs {
        let eq = expand(eq)?;
        let mut row = Vec::with_capacity(n + 1);
        for u in unknowns {
            let a = normal(&super::diff::differentiate(&eq, u));
            if unknowns.iter().any(|v| !a.free_of(v)) {
                return Err(CasError::NotPolynomial {
                    expr: eq.clone(),
                    what: "linear",
                    var: unknowns.join(", "),
                });
            }
            row.push(a);
        }
        row.push(normal(&super::subs::substitute(&eq, &zeros).negate()));
        // A decimal entry that is rounding error of the others (-w^2 + 2
        // with w = 1.4142135623730951 is -4.4e-16) is zero.
        let largest = row
            .iter()
            .filter_map(|v| v.as_number().map(|n| n.to_f64().abs()))
            .fold(0.0, f64::max);
        for v in row.iter_mut() {
            if inexact_value(v).is_some_and(|x| x.abs() <= 1e-11 * largest) {
                *v = Expr::int(0);
            }
        }
        rows.push(row);
    }
    // Gauss–Jordan elimination with the simplest non-zero pivot, or among
    // decimals the largest (partial pivoting).
    let mut pivot_cols = Vec::new();
    let mut r = 0;
    for col in 0..n {
        let candidates = (r..rows.len()).filter(|&k| !rows[k][col].is_zero());
        let decimal = |k: &usize| inexact_value(&rows[*k][col]);
        let chosen = if candidates.clone().all(|k| decimal(&k).is_some()) {
            candidates.max_by(|a, b| {
                let (x, y) = (decimal(a).unwrap_or(0.0), decimal(b).unwrap_or(0.0));
                x.abs().total_cmp(&y.abs())
            })
        } else {
            candidates.min_by_key(|&k| rows[k][col].size())
        };
        let Some(p) = chosen else {
            continue;
        };
        rows.swap(r, p);
        let pivot = rows[r][col].clone();
        let inv = normal(&Expr::pow(pivot, Expr::int(-1)));
        for v in rows[r].iter_mut() {
            *v = normal(&v.times(&inv));
        }
        for k in 0..rows.len() {
            if k == r || rows[k][col].is_zero() {
                continue;
            }
            let factor = rows[k][col].clone();
            let pivot_row = rows[r].clone();
            for (v, p) in rows[k].iter_mut().zip(&pivot_row) {
                let product = factor.times(p);
                let next = normal(&v.minus(&product));
                *v = if cancelled(&next, v, &product) {
                    Expr::int(0)
                } else {
                    next
                };
            }
        }
        pivot_cols.push(col);
        r += 1;
    }
    if rows[r..].iter().any(|row| !row[n].is_zero()) {
        return Err(CasError::Singular("inconsistent (no solution)"));
    }
    let free: Vec<usize> = (0..n).filter(|c| !pivot_cols.contains(c)).collect();
    let mut values: Vec<Expr> = unknowns.iter().map(|u| Expr::sym(u)).collect();
    for (k, &col) in pivot_cols.iter().enumerate() {
        let mut v = rows[k][n].clone();
        for &j in &free {
            v = v.minus(&rows[k][j].times(&Expr::sym(unknowns[j])));
        }
        values[col] = normal(&v);
    }
    Ok(LinearSolution { values, free })
}
