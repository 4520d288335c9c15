//! Damping classification of a second-order equation `a2 x'' + a1 x' +
//! a0 x = f`: ωn = √(a0/a2), ζ = (a1/a2) / (2ωn) (a1 / (2√(a0·a2)) when
//! a2 > 0), ωd = ωn√(1 − ζ²), and
//! the regime by the sign of the discriminant a1² − 4·a0·a2 — undamped,
//! underdamped, critically damped, overdamped, or negatively damped
//! (a1/a2 < 0: the response grows, as in the seed's `D2x - 4Dx + 16x`).
//!
//! Owns: `Classification` and `classify`. It must not solve the equation.

use crate::cas::{self, Assumptions, Expr, Sign};

use super::linear::LinearOde;

/// The damping regime.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// No damping term: a pure oscillation.
    Undamped,
    /// ζ < 1: a decaying oscillation.
    Underdamped,
    /// ζ = 1: the fastest return without oscillating.
    CriticallyDamped,
    /// ζ > 1: a slow return without oscillating.
    Overdamped,
    /// Damping of the wrong sign: the response grows.
    NegativelyDamped,
    /// a0/a2 < 0: no oscillation about a stable rest point.
    Unstable,
}

impl Regime {
    /// The name used in JSON and in the explained steps.
    pub fn name(self) -> &'static str {
        match self {
            Regime::Undamped => "undamped",
            Regime::Underdamped => "underdamped",
            Regime::CriticallyDamped => "critically damped",
            Regime::Overdamped => "overdamped",
            Regime::NegativelyDamped => "negatively damped (unstable)",
            Regime::Unstable => "unstable (negative stiffness)",
        }
    }
}

/// The second-order figures.
#[derive(Debug, Clone, PartialEq)]
pub struct Classification {
    /// The regime.
    pub regime: Regime,
    /// Natural frequency ωn (rad per unit of the variable).
    pub omega_n: Expr,
    /// Damping ratio ζ.
    pub zeta: Expr,
    /// Damped frequency ωd, for underdamped motion.
    pub omega_d: Option<Expr>,
    /// The discriminant a1² − 4·a0·a2.
    pub discriminant: Expr,
    /// Why, in a sentence.
    pub reason: String,
}

fn sign(e: &Expr, a: &Assumptions) -> Sign {
    a.decide_sign(e)
}

/// The classification of a second-order equation (`None` for other orders
/// or when the signs are not decided).
pub fn classify(ode: &LinearOde, a: &Assumptions) -> Option<Classification> {
    if ode.order() != 2 {
        return None;
    }
    let (a0, a1, a2) = (&ode.coeffs[0], &ode.coeffs[1], &ode.coeffs[2]);
    let s = |e: Expr| cas::simplify(&e, a);
    let ratio = a0.divide(a2);
    let omega_n = s(Expr::pow(ratio.clone(), Expr::frac(1, 2)));
    // ζ² = a1²/(4·a0·a2), a rational for every numeric equation whose
    // coefficients are rationals or multiples of one surd (the seeds'):
    // then ζ and ωd are square roots of non-negative rationals, whose
    // canonical form is unique, and taking them is cheaper than
    // simplifying the quotients of surds in the textbook formulas (which
    // give the same numbers: `tests/dsolve.rs` holds the two together).
    let zeta_squared = (!a0.is_zero())
        .then(|| a1.times(a1).divide(&Expr::int(4).times(&a0.times(a2))))
        .filter(|z| {
            z.as_number()
                .is_some_and(|n| n.is_exact() && !n.is_negative())
        })
        .filter(|_| ratio.as_number().is_some_and(|n| !n.is_negative()));
    let root = |e: Expr| Expr::pow(e, Expr::frac(1, 2));
    // No stiffness term (a0 = 0): omega_n = 0 and zeta = c/(2*sqrt(k*m)) is
    // infinite, shown as MATLAB shows it (with no damping either, zeta = 0
    // as for every undamped equation).
    let zeta = if a0.is_zero() && !a1.is_zero() {
        Expr::sym("Inf")
    } else if a0.is_zero() {
        Expr::int(0)
    } else {
        // ζ = (a1/a2) / (2ωn). With a2 > 0 that is a1/(2√(a0·a2)), the
        // textbook form kept for display; with a2 < 0, √(a0·a2) = |a2|·ωn
        // and the sign turns (-4x'' - 8x' - 12x = -36 is the same motion as
        // 4x'' + 8x' + 12x = 36, and gave ζ = -√3/3).
        let negative = |e: &Expr| sign(e, a) == Sign::Negative;
        match &zeta_squared {
            Some(z2) if negative(&a1.divide(a2)) => root(z2.clone()).negate(),
            Some(z2) => root(z2.clone()),
            None => {
                let z = a1.divide(&Expr::int(2).times(&root(a0.times(a2))));
                s(if negative(a2) { z.negate() } else { z })
            }
        }
    };
    // Normalised for display and for the sign of symbolic coefficients; a
    // number (or, for the damping, any constant such as 2*sqrt(3)) is
    // already what `normal` would give the sign test.
    let normal_unless = |e: Expr, done: bool| if done { e } else { cas::normal(&e) };
    let disc = a1.times(a1).minus(&Expr::int(4).times(a0).times(a2));
    let disc = normal_unless(disc.clone(), disc.as_number().is_some());
    let stiffness = sign(&ratio, a);
    let damping_ratio = a1.divide(a2);
    let damping = sign(
        &normal_unless(damping_ratio.clone(), damping_ratio.is_constant()),
        a,
    );
    let d = cas::to_matlab(&disc);
    let (regime, reason) = if stiffness == Sign::Negative {
        (
            Regime::Unstable,
            "a0/a2 < 0: the restoring force pushes away from rest".to_string(),
        )
    } else if damping == Sign::Negative {
        (
            Regime::NegativelyDamped,
            "the damping coefficient has the opposite sign to the inertia: the response grows"
                .to_string(),
        )
    } else if damping == Sign::Zero {
        (Regime::Undamped, "no damping term: zeta = 0".to_string())
    } else {
        match sign(&disc, a) {
            Sign::Negative => (
                Regime::Underdamped,
                format!("a1^2 - 4*a0*a2 = {d} < 0, so zeta < 1"),
            ),
            Sign::Zero => (
                Regime::CriticallyDamped,
                "a1^2 - 4*a0*a2 = 0, so zeta = 1".to_string(),
            ),
            Sign::Positive => (
                Regime::Overdamped,
                format!("a1^2 - 4*a0*a2 = {d} > 0, so zeta > 1"),
            ),
            _ => return None,
        }
    };
    let omega_d = matches!(regime, Regime::Underdamped | Regime::Undamped).then(|| {
        if a0.is_zero() {
            return Expr::int(0);
        }
        match &zeta_squared {
            // ωd² = ωn²·(1 − ζ²), a rational too.
            Some(z2) => root(ratio.times(&Expr::int(1).minus(z2))),
            None => s(omega_n.times(&root(Expr::int(1).minus(&zeta.times(&zeta))))),
        }
    });
    Some(Classification {
        regime,
        omega_n,
        zeta,
        omega_d,
        discriminant: disc,
        reason,
    })
}
