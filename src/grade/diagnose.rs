//! Naming the mistake when a solution fails the ODE, for linear
//! constant-coefficient problems: the answer and the forcing are split
//! into modes t^p·e^(a·t)·(cos|sin)(b·t) and held against the
//! characteristic roots — a frequency that is not the natural one, the
//! critically-damped form used for an overdamped system, a missing
//! particular solution, resonance without its factor t.
//!
//! Owns: the modes and the hints. It must not decide correctness: the
//! checks have done that; this only explains a failure already found.

use crate::cas::{self, Expr, Func, Node};
use crate::grade::checks::{show, show_approx};
use crate::grade::problem::{Ode, Problem};
use crate::grade::zero::{decide, Tolerance};
use crate::ode::Regime;

/// One mode t^power · e^(rate·t) · trig(freq·t).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Mode {
    power: u32,
    rate: f64,
    freq: f64,
}

fn linear_rate(arg: &Expr, var: &str) -> Option<f64> {
    let d = cas::differentiate(arg, var);
    if !d.free_of(var) {
        return None;
    }
    d.eval_f64(&|_| None)
}

fn mode_of(term: &Expr, var: &str) -> Option<Mode> {
    let factors = match term.node() {
        Node::Mul(f) => f.clone(),
        _ => vec![term.clone()],
    };
    let mut m = Mode {
        power: 0,
        rate: 0.0,
        freq: 0.0,
    };
    for f in &factors {
        if f.free_of(var) {
            continue;
        }
        match f.node() {
            Node::Sym(s) if **s == *var => m.power += 1,
            Node::Pow(b, e) if b.as_symbol() == Some(var) => {
                m.power += u32::try_from(e.as_number()?.as_i64()?).ok()?;
            }
            Node::Call(Func::Exp, a) => m.rate += linear_rate(a.first()?, var)?,
            Node::Call(Func::Sin | Func::Cos, a) if m.freq == 0.0 => {
                m.freq = linear_rate(a.first()?, var)?.abs();
            }
            _ => return None,
        }
    }
    Some(m)
}

fn modes(e: &Expr, var: &str) -> Vec<Mode> {
    let x = cas::expand(e).unwrap_or_else(|_| e.clone());
    let terms = match x.node() {
        Node::Add(t) => t.clone(),
        _ => vec![x],
    };
    terms
        .iter()
        .filter(|t| !t.free_of(var))
        .filter_map(|t| mode_of(t, var))
        .collect()
}

/// Equal for the purpose of a hint (an answer with decimals names its
/// frequency to a few digits).
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-4 * a.abs().max(b.abs()).max(1.0)
}

/// A number for a sentence: an integer or a small fraction exactly,
/// otherwise four decimals.
fn number(x: f64) -> String {
    if (x - x.round()).abs() < 1e-9 {
        return format!("{}", x.round());
    }
    for q in 2..=12i64 {
        let p = x * q as f64;
        if (p - p.round()).abs() < 1e-9 {
            return format!("{}/{q}", p.round());
        }
    }
    let t = format!("{x:.4}");
    t.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn zeta_text(ode: &Ode) -> String {
    ode.classification
        .as_ref()
        .map(|c| format!(" (ζ = {})", show_approx(&c.zeta)))
        .unwrap_or_default()
}

/// Hints for an answer `y` that does not satisfy the ODE (at most two).
pub fn hints(y: &Expr, p: &Problem) -> Vec<String> {
    let Some(ode) = &p.ode else {
        return Vec::new();
    };
    let Some(linear) = &ode.linear else {
        return Vec::new();
    };
    let var = p.var.as_str();
    let mut out = Vec::new();
    let forcing_modes = modes(&linear.forcing, var);
    let regime = ode.classification.as_ref().map(|c| c.regime);
    // Missing particular solution: L[y] = 0 although f ≠ 0.
    if let Some(Ok(terms)) = (!linear.is_homogeneous()).then(|| linear.terms(y)) {
        let ly = Expr::add(terms.clone());
        if decide(&ly, &terms, var, Tolerance::EXACT).holds() {
            let resonant = forcing_modes.iter().find(|f| {
                f.freq > 0.0
                    && ode
                        .roots
                        .iter()
                        .any(|&(re, im, _)| near(re, f.rate) && near(im, f.freq))
            });
            out.push(match resonant {
                Some(f) => format!(
                    "Resonance: the forcing frequency equals ωn = {} rad/s, so the particular solution needs a factor {var} ({var}*sin, {var}*cos).",
                    number(f.freq)
                ),
                None => format!(
                    "It is missing the particular solution: the forcing {} is not matched (the answer solves the equation without forcing).",
                    show(&linear.forcing)
                ),
            });
            return out;
        }
    }
    if y.free_of(var) && (linear.is_homogeneous() || !linear.forcing.free_of(var)) {
        out.push(format!(
            "The answer does not depend on {var}; the motion should."
        ));
        return out;
    }
    let from_forcing = |m: &Mode| {
        forcing_modes
            .iter()
            .any(|f| near(f.rate, m.rate) && near(f.freq, m.freq))
    };
    let root_for = |m: &Mode| {
        ode.roots
            .iter()
            .find(|&&(re, im, _)| near(re, m.rate) && near(im, m.freq))
            .copied()
    };
    let answer_modes = modes(y, var);
    // (C1 + C2*t)*exp(r*t): the repeated-root form, right only when the
    // system is critically damped.
    for m in answer_modes.iter().filter(|m| !from_forcing(m)) {
        let repeated = ode
            .roots
            .iter()
            .any(|&(re, im, mult)| mult > 1 && near(re, m.rate) && im == 0.0);
        if m.power >= 1 && m.freq == 0.0 && !repeated {
            if let Some(r) = regime.filter(|r| *r != Regime::CriticallyDamped) {
                out.push(format!(
                    "This is the critically-damped form, (C1 + C2*{var})*exp(r*{var}); this system is {}{}.",
                    r.name(),
                    zeta_text(ode)
                ));
                return out;
            }
        }
    }
    for m in answer_modes {
        if from_forcing(&m) {
            continue;
        }
        if root_for(&m).is_some() {
            let (_, _, mult) = root_for(&m).unwrap_or((0.0, 0.0, 1));
            if m.power >= mult && !from_forcing(&Mode { power: 0, ..m }) {
                let name = regime.map_or("this system", |r| r.name());
                out.push(format!(
                    "A factor {var}^{} (the repeated-root, critically-damped form) does not belong here: this system is {name}{}.",
                    m.power,
                    zeta_text(ode)
                ).replace(&format!("{var}^1 "), &format!("{var} ")));
                break;
            }
            continue;
        }
        let oscillating_roots: Vec<f64> = ode
            .roots
            .iter()
            .filter(|r| r.1 > 0.0)
            .map(|r| r.1)
            .collect();
        if m.freq > 0.0 {
            match (oscillating_roots.first(), regime) {
                (Some(w), Some(r)) => {
                    let which = if r == Regime::Undamped { "natural" } else { "damped" };
                    out.push(format!(
                        "The frequency {} rad/s does not match the {which} frequency {} rad/s of this system.",
                        number(m.freq),
                        number(*w)
                    ));
                }
                (None, Some(r)) => out.push(format!(
                    "The answer oscillates, but this system is {}{}: its free motion does not oscillate.",
                    r.name(),
                    zeta_text(ode)
                )),
                _ => out.push(format!(
                    "The frequency {} rad/s does not match the characteristic roots.",
                    number(m.freq)
                )),
            }
            break;
        }
        if m.rate != 0.0 || m.power > 0 {
            match regime {
                Some(r @ (Regime::Underdamped | Regime::Undamped)) => out.push(format!(
                    "This is the form of a non-oscillating response, but this system is {}{}: the solution oscillates.",
                    r.name(),
                    zeta_text(ode)
                )),
                _ => {
                    let roots: Vec<String> = ode
                        .roots
                        .iter()
                        .map(|&(re, im, _)| {
                            if im > 0.0 {
                                format!("{} ± {}i", number(re), number(im))
                            } else {
                                number(re)
                            }
                        })
                        .collect();
                    out.push(format!(
                        "exp({}*{var}) does not solve the equation without forcing: the characteristic roots are {}.",
                        number(m.rate),
                        roots.join(" and ")
                    ));
                }
            }
            break;
        }
    }
    if let Some(Ok(ly)) = out.is_empty().then(|| linear.apply(y)) {
        let residual = cas::simplify(&ly.minus(&linear.forcing), &cas::Assumptions::new());
        if residual.free_of(var) && !residual.is_zero() {
            out.push(if linear.is_homogeneous() {
                "Check the constant term: a constant is not a solution of this equation.".to_string()
            } else {
                "Check the constant (particular) part of the answer: it must balance the constant force.".to_string()
            });
        }
    }
    out
}
