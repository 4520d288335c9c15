//! Whether the answer satisfies the ODE: substituted into `lhs - rhs`, the
//! residual must vanish (for every value of any arbitrary constants:
//! they stay symbols, and the numeric fallback gives them values).
//!
//! Owns: the ODE check and the residual it leaves (for the diagnosis).
//! It must not phrase hints beyond the residual itself.

use super::{show, Finding, Group, Subject};
use crate::cas::{self, Assumptions, Expr, Node};
use crate::grade::zero::{decide, Zero};

/// The ODE check's result: the finding and, when it failed, the residual.
pub struct Outcome {
    /// The finding.
    pub finding: Finding,
    /// The simplified residual `L[answer] - f` when it is not zero.
    pub residual: Option<Expr>,
    /// Whether the residual could not be evaluated at all.
    pub undecided: bool,
}

/// The check.
pub fn check(s: &Subject) -> Option<Outcome> {
    let p = s.problem;
    let ode = p.ode.as_ref()?;
    let y = s.expr();
    let residual = cas::substitute_function(&ode.residual, &p.unknown, &p.var, y);
    // The sizes the residual is measured against: the equation's terms,
    // or (nonlinear, or an answer whose derivatives outgrow the budget)
    // the residual's own terms.
    let parts: Vec<Expr> = match ode.linear.as_ref().map(|l| (l, l.terms(y))) {
        Some((l, Ok(mut t))) => {
            t.push(l.forcing.clone());
            t
        }
        _ => match residual.node() {
            Node::Add(ts) => ts.clone(),
            _ => vec![residual.clone()],
        },
    };
    match decide(&residual, &parts, &p.var, s.tol) {
        Zero::Yes(_) => Some(Outcome {
            finding: Finding::pass("ode", Group::Ode),
            residual: None,
            undecided: false,
        }),
        Zero::No => {
            // The expanded residual names the mistake well enough; the
            // full simplifier only when that is long and time is left.
            let mut r = cas::normal(&residual);
            if show(&r).len() > 60 && !crate::budget::expired() {
                r = cas::simplify(&r, &Assumptions::new());
            }
            let shown = show(&r);
            let message = if shown.len() <= 60 && !crate::budget::expired() {
                format!("It does not satisfy the ODE: the residual is {shown} (left side minus right side, with the answer substituted), not 0.")
            } else {
                "It does not satisfy the ODE: with the answer substituted, the two sides differ.".to_string()
            };
            Some(Outcome {
                finding: Finding::fail("ode", Group::Ode, message),
                residual: Some(r),
                undecided: false,
            })
        }
        Zero::Unknown => Some(Outcome {
            finding: Finding::fail(
                "ode",
                Group::Gate,
                "I could not evaluate the answer in the ODE (its values overflow or are not real numbers).",
            ),
            residual: None,
            undecided: true,
        }),
    }
}
