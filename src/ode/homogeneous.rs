//! The homogeneous solution: the characteristic polynomial's roots, exact
//! where `cas::solve` finds them, turned into a real basis — `t^j*exp(r*t)`
//! for a real root of multiplicity m (j < m), and `t^j*exp(a*t)*cos(b*t)`,
//! `t^j*exp(a*t)*sin(b*t)` for a conjugate pair a ± b·i.
//!
//! Owns: `CharRoot` and `basis`. Roots with symbolic parts are sorted into
//! real and complex by what the assumptions say of their signs; when
//! nothing decides, it is an error naming the expression, never a silently
//! complex answer.

use crate::cas::{self, Assumptions, Constant, Expr, Func, Sign};

use super::error::{OdeError, OdeResult};
use super::linear::LinearOde;

/// The characteristic variable's name (not a name users type).
pub const CHAR_VAR: &str = "odelab_r";

/// A root of the characteristic polynomial, split into real and imaginary
/// parts.
#[derive(Debug, Clone, PartialEq)]
pub struct CharRoot {
    /// Real part.
    pub re: Expr,
    /// Imaginary part (zero for a real root).
    pub im: Expr,
    /// Multiplicity.
    pub multiplicity: u32,
    /// Whether exact.
    pub exact: bool,
}

impl CharRoot {
    /// The root as one expression `re + im*i`.
    pub fn value(&self) -> Expr {
        self.re.plus(&self.im.times(&Expr::constant(Constant::I)))
    }
}

/// The characteristic polynomial `Σ a_k r^k` in `CHAR_VAR`.
pub fn characteristic(ode: &LinearOde) -> Expr {
    let r = Expr::sym(CHAR_VAR);
    cas::poly::from_coefficients(&ode.coeffs, &r)
}

/// The roots of the characteristic polynomial (each conjugate pair once,
/// with positive imaginary part), real roots first by value.
pub fn roots(ode: &LinearOde, a: &Assumptions, forced: Option<Sign>) -> OdeResult<Vec<CharRoot>> {
    roots_forced(&ode.coeffs, a, forced)
}

/// The roots of `Σ c[k] r^k` (each conjugate pair once, with positive
/// imaginary part).
pub fn roots_of(coeffs: &[Expr], a: &Assumptions) -> OdeResult<Vec<CharRoot>> {
    roots_forced(coeffs, a, None)
}

/// `roots_of`, with the sign of a symbolic quadratic's discriminant given
/// (one case of a case split) when the assumptions do not decide it.
pub fn roots_forced(
    coeffs: &[Expr],
    a: &Assumptions,
    forced: Option<Sign>,
) -> OdeResult<Vec<CharRoot>> {
    let r = Expr::sym(CHAR_VAR);
    let p = cas::poly::from_coefficients(coeffs, &r);
    // The quadratic case with symbolic coefficients decides its
    // discriminant's sign from the assumptions.
    if coeffs.len() == 3 && coeffs.iter().any(|c| !c.is_constant()) {
        return symbolic_quadratic(coeffs, a, forced);
    }
    let found = cas::solve_polynomial(&p, CHAR_VAR).map_err(|e| match e {
        // The characteristic variable by the name the steps print.
        cas::CasError::NotPolynomial { expr, what, .. } => cas::CasError::NotPolynomial {
            expr: cas::substitute(&expr, &[(CHAR_VAR, Expr::sym("r"))]),
            what,
            var: "r".into(),
        },
        e => e,
    })?;
    let mut out = Vec::new();
    for r in found {
        let (re, im) = cas::solve::re_im(&r.value);
        let (re, im) = (cas::simplify(&re, a), cas::simplify(&im, a));
        // cos(|w| t), sin(|w| t) span what cos(w t), sin(w t) do.
        let im = match im.node() {
            crate::cas::Node::Call(Func::Abs, u)
                if u.len() == 1 && a.decide_sign(&u[0]) != Sign::Unknown =>
            {
                u[0].clone()
            }
            _ => im,
        };
        let sign = a.decide_sign(&im);
        match sign {
            Sign::Zero => merge_root(
                &mut out,
                CharRoot {
                    re,
                    im: Expr::int(0),
                    multiplicity: r.multiplicity,
                    exact: r.exact,
                },
            ),
            Sign::Positive => merge_root(
                &mut out,
                CharRoot {
                    re,
                    im,
                    multiplicity: r.multiplicity,
                    exact: r.exact,
                },
            ),
            Sign::Negative => {}
            _ => return Err(OdeError::UndecidedSign { expr: im }),
        }
    }
    Ok(out)
}

/// Add `root` to `roots`, adding multiplicities when it is already there
/// (two blocks of a system can share a root, `Dx = 0, Dy = 0`, and a
/// symbolic polynomial's roots can come once per factor, `(r^2 + w^2)^2`).
pub(super) fn merge_root(roots: &mut Vec<CharRoot>, root: CharRoot) {
    let same = |r: &CharRoot| {
        cas::normal(&r.re.minus(&root.re)).is_zero() && cas::normal(&r.im.minus(&root.im)).is_zero()
    };
    match roots.iter_mut().find(|r| same(r)) {
        Some(r) => {
            r.multiplicity += root.multiplicity;
            r.exact &= root.exact;
        }
        None => roots.push(root),
    }
}

/// `a2 r^2 + a1 r + a0` with symbolic coefficients.
fn symbolic_quadratic(
    c: &[Expr],
    a: &Assumptions,
    forced: Option<Sign>,
) -> OdeResult<Vec<CharRoot>> {
    let (a0, a1, a2) = (&c[0], &c[1], &c[2]);
    let disc = cas::normal(&a1.times(a1).minus(&Expr::int(4).times(a0).times(a2)));
    let two_a = Expr::int(2).times(a2);
    let re = cas::simplify(&a1.negate().divide(&two_a), a);
    let sign = match (a.decide_sign(&disc), forced) {
        (Sign::Positive | Sign::Negative | Sign::Zero, _) => a.decide_sign(&disc),
        (_, Some(f)) => f,
        (s, None) => s,
    };
    let root = |d: &Expr| cas::simplify(&Expr::pow(d.clone(), Expr::frac(1, 2)).divide(&two_a), a);
    // A discriminant that is a square (or minus one) of a polynomial, such
    // as (a - b)^2 or -4*w^2, gives real (or complex) roots whatever the
    // parameters' signs: nothing to decide.
    if forced.is_none() && !disc.is_zero() {
        let over_two_a = |p: &Expr| cas::simplify(&p.divide(&two_a), a);
        if let Some(p) = cas::solve::polynomial_sqrt(&disc) {
            let s = over_two_a(&p);
            return Ok([re.minus(&s), re.plus(&s)]
                .iter()
                .map(|r| CharRoot {
                    re: cas::simplify(r, a),
                    im: Expr::int(0),
                    multiplicity: 1,
                    exact: true,
                })
                .collect());
        }
        if let Some(q) = cas::solve::polynomial_sqrt(&cas::normal(&disc.negate())) {
            return Ok(vec![CharRoot {
                re,
                im: without_minus(over_two_a(&q)),
                multiplicity: 1,
                exact: true,
            }]);
        }
    }
    Ok(match sign {
        Sign::Zero => vec![CharRoot {
            re,
            im: Expr::int(0),
            multiplicity: 2,
            exact: true,
        }],
        Sign::Positive => {
            // Read without a minus, so that the roots come in the same
            // order whichever sign the equation was written with.
            let s = without_minus(root(&disc));
            vec![
                CharRoot {
                    re: cas::simplify(&re.minus(&s), a),
                    im: Expr::int(0),
                    multiplicity: 1,
                    exact: true,
                },
                CharRoot {
                    re: cas::simplify(&re.plus(&s), a),
                    im: Expr::int(0),
                    multiplicity: 1,
                    exact: true,
                },
            ]
        }
        Sign::Negative => vec![CharRoot {
            re,
            im: without_minus(root(&cas::normal(&disc.negate()))),
            multiplicity: 1,
            exact: true,
        }],
        _ => return Err(OdeError::UndecidedSign { expr: disc }),
    })
}

/// The imaginary part of a conjugate pair `re ± im i` (or the `s` of a
/// real pair `re ± s`) read without a leading minus: `-sqrt(4 k m - c^2)/(2 m)` (the formula's `2 a2` for an
/// equation written with `-m`) names the same pair as its negation, whose
/// basis `cos(im t), sin(im t)` reads as the textbook's, without a
/// `- C2*sin(...)`.
fn without_minus(im: Expr) -> Expr {
    if im.leads_negative() {
        im.negate()
    } else {
        im
    }
}

/// The real basis of the homogeneous solutions, in the order the constants
/// are numbered: for each root in turn, increasing powers of t; `cos`
/// before `sin`.
pub fn basis(roots: &[CharRoot], var: &str) -> Vec<Expr> {
    let t = Expr::sym(var);
    let mut out = Vec::new();
    for r in roots {
        let growth = if r.re.is_zero() {
            Expr::int(1)
        } else {
            Expr::call(Func::Exp, vec![r.re.times(&t)])
        };
        for j in 0..r.multiplicity {
            let power = Expr::pow(t.clone(), Expr::int(i64::from(j)));
            if r.im.is_zero() {
                out.push(power.times(&growth));
            } else {
                let w = r.im.times(&t);
                out.push(
                    power
                        .times(&growth)
                        .times(&Expr::call(Func::Cos, vec![w.clone()])),
                );
                out.push(power.times(&growth).times(&Expr::call(Func::Sin, vec![w])));
            }
        }
    }
    out
}
