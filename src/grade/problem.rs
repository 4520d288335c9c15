//! A grading problem: `PROBLEM.toml` read, checked and prepared once —
//! the ODE and its conditions lowered with the parameters substituted, its
//! linear form, classification and characteristic roots (for feedback),
//! the reference, the weights.
//!
//! Owns: the problem file's contract (keys, types, defaults; an unknown
//! key is an error naming its line, so a teacher's typo never silently
//! changes a marking scheme) and [`Problem`]. It must not look at answers.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::cas::{self, Assumptions, Expr, Node};
use crate::ode::linear::LinearOde;
use crate::ode::{self, Classification};
use crate::syntax::legacy::parse_legacy;

/// What kind of answer a problem asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A function satisfying the ODE and every condition.
    Solution,
    /// The general solution, with as many independent constants as the order.
    General,
    /// An expression equivalent to `reference`.
    Expression,
    /// An equation of motion equivalent to the reference ODE.
    Equation,
    /// The damping regime of the ODE.
    Classification,
}

impl Kind {
    fn from_name(s: &str) -> Option<Kind> {
        Some(match s {
            "solution" => Kind::Solution,
            "general" => Kind::General,
            "expression" => Kind::Expression,
            "equation" => Kind::Equation,
            "classification" => Kind::Classification,
            _ => return None,
        })
    }
}

/// Score weights by check group.
#[derive(Debug, Clone, PartialEq)]
pub struct Weights {
    /// Satisfying the ODE.
    pub ode: f64,
    /// All conditions together (split evenly).
    pub conditions: f64,
    /// The constants of a general solution (count and independence).
    pub constants: f64,
}

/// One condition `x^(k)(a) = v`.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// As the teacher wrote it.
    pub text: String,
    /// The derivative's order.
    pub order: u32,
    /// The point `a`.
    pub point: Expr,
    /// The value `v`.
    pub value: Expr,
}

impl Condition {
    /// `x(0)`, `x'(0)`, `x''(pi)`, for feedback.
    pub fn label(&self, unknown: &str) -> String {
        format!(
            "{unknown}{}({})",
            "'".repeat(self.order as usize),
            cas::to_matlab(&self.point)
        )
    }
}

/// The ODE of a problem, prepared.
#[derive(Debug, Clone)]
pub struct Ode {
    /// `lhs - rhs`, parameters substituted, with `Fun` nodes for the unknown.
    pub residual: Expr,
    /// The linear constant-coefficient form, when it is one.
    pub linear: Option<LinearOde>,
    /// The order.
    pub order: usize,
    /// Second-order figures.
    pub classification: Option<Classification>,
    /// The characteristic roots (numeric values, conjugates once), when
    /// the general solution could be found.
    pub roots: Vec<(f64, f64, u32)>,
}

/// A prepared problem.
#[derive(Debug, Clone)]
pub struct Problem {
    /// `id`.
    pub id: String,
    /// `type`.
    pub kind: Kind,
    /// The independent variable.
    pub var: String,
    /// The unknown function.
    pub unknown: String,
    /// Parameters with values, substituted everywhere.
    pub params: Vec<(String, Expr)>,
    /// Symbols of the problem that answers may use (parameters without
    /// values).
    pub symbols: Vec<String>,
    /// The ODE (solution, general, classification; equation's reference).
    pub ode: Option<Ode>,
    /// The conditions (solution).
    pub conditions: Vec<Condition>,
    /// The reference expression (expression), parameters substituted.
    pub reference: Option<Expr>,
    /// Relative tolerance for answers written with decimals.
    pub tolerance: f64,
    /// Score weights.
    pub weights: Weights,
    /// Words an answer must not contain (`forbid = ["diff"]`).
    pub forbid: Vec<String>,
    /// Whether decimals are refused (`exact = true`).
    pub exact: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    id: String,
    #[serde(rename = "type")]
    kind: String,
    ode: Option<String>,
    #[serde(default)]
    conditions: Vec<String>,
    var: Option<String>,
    unknown: Option<String>,
    reference: Option<String>,
    tolerance: Option<f64>,
    #[serde(default)]
    params: BTreeMap<String, toml::Value>,
    #[serde(default)]
    weights: BTreeMap<String, f64>,
    #[serde(default)]
    forbid: Vec<String>,
    exact: Option<bool>,
    /// Text for people (the question); not used in marking.
    #[allow(dead_code)]
    question: Option<String>,
    #[allow(dead_code)]
    title: Option<String>,
}

/// What is wrong with a problem file, with the line when known.
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemError {
    /// The message.
    pub message: String,
    /// 1-based line in the file.
    pub line: Option<usize>,
}

impl std::fmt::Display for ProblemError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

/// The 1-based line where `key =` is set (or the key's table header).
fn line_of(text: &str, key: &str) -> Option<usize> {
    text.lines()
        .position(|l| {
            let l = l.trim_start();
            l.strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
                || l.starts_with(&format!("[{key}]"))
        })
        .map(|i| i + 1)
}

fn err(text: &str, key: &str, message: String) -> ProblemError {
    ProblemError {
        message,
        line: line_of(text, key),
    }
}

/// The TOML reader's message in the problem file's terms: serde's
/// `invalid type: string "x", expected f64` becomes `expected a number,
/// found the string "x"`, and fields are keys.
fn plain_toml_message(message: &str) -> String {
    let kind = |k: &str| -> String {
        match k.trim() {
            "f64" | "f32" => "a number".into(),
            "u8" | "u16" | "u32" | "u64" | "usize" | "i8" | "i16" | "i32" | "i64" | "isize" => {
                "a whole number".into()
            }
            "a sequence" => "a list [..]".into(),
            "a map" => "a table".into(),
            "a boolean" => "true or false".into(),
            other => [
                ("string ", "the string "),
                ("integer ", "the number "),
                ("floating point ", "the number "),
            ]
            .iter()
            .find_map(|(serde, ours)| other.strip_prefix(serde).map(|v| format!("{ours}{v}")))
            .unwrap_or_else(|| other.to_string()),
        }
    };
    if let Some(rest) = message.strip_prefix("invalid type: ") {
        if let Some((found, expected)) = rest.split_once(", expected ") {
            return format!("expected {}, found {}", kind(expected), kind(found));
        }
    }
    if let Some(rest) = message.strip_prefix("missing field ") {
        return format!("missing key {}", rest.trim());
    }
    if let Some(rest) = message.strip_prefix("unknown field ") {
        return format!(
            "unknown key {}",
            rest.replace("expected one of", "the keys are")
        );
    }
    if message.contains("recursion limit exceeded") {
        return "nested too deeply".into();
    }
    message.to_string()
}

/// Read and prepare a problem from the text of a `PROBLEM.toml`.
pub fn parse(text: &str) -> Result<Problem, ProblemError> {
    let raw: Raw = toml::from_str(text).map_err(|e| ProblemError {
        message: plain_toml_message(e.message()),
        line: e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1),
    })?;
    let kind = Kind::from_name(raw.kind.trim()).ok_or_else(|| {
        err(
            text,
            "type",
            format!(
                "type = \"{}\" is not a problem type; use solution, general, expression, equation or classification",
                raw.kind
            ),
        )
    })?;
    let var = raw.var.clone().unwrap_or_else(|| "t".into());
    if !is_name(&var) {
        return Err(err(
            text,
            "var",
            format!("var = \"{var}\" is not a variable name"),
        ));
    }
    let tolerance = raw.tolerance.unwrap_or(1e-6);
    if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
        return Err(err(
            text,
            "tolerance",
            format!("tolerance = {tolerance} must be a relative tolerance between 0 and 1"),
        ));
    }
    let params = read_params(text, &raw.params)?;
    let weights = read_weights(text, &raw.weights)?;
    let needs_ode = matches!(kind, Kind::Solution | Kind::General | Kind::Classification);
    let ode_text = match (&raw.ode, kind) {
        (Some(o), _) => Some(o.clone()),
        (None, Kind::Equation) => raw.reference.clone(),
        (None, _) if needs_ode => {
            return Err(err(
                text,
                "type",
                format!("a {} problem needs ode = \"...\"", raw.kind),
            ))
        }
        _ => None,
    };
    if kind == Kind::Expression && raw.reference.is_none() {
        return Err(err(
            text,
            "type",
            "an expression problem needs reference = \"...\"".into(),
        ));
    }
    if kind == Kind::Equation && ode_text.is_none() {
        return Err(err(
            text,
            "type",
            "an equation problem needs reference = \"...\" (the equation of motion)".into(),
        ));
    }
    let mut unknown = raw.unknown.clone().unwrap_or_default();
    let mut ode = None;
    let mut conditions = Vec::new();
    if let Some(o) = &ode_text {
        let key = if raw.ode.is_some() {
            "ode"
        } else {
            "reference"
        };
        let mut args = vec![o.clone()];
        if kind == Kind::Solution {
            args.extend(raw.conditions.iter().cloned());
        }
        args.push(var.clone());
        let parsed = ode::input::from_strings(&args).map_err(|e| {
            let which = if e.arg == 0 {
                key.to_string()
            } else {
                "conditions".to_string()
            };
            err(
                text,
                &which,
                format!("{which}: {}", e.render(&args).trim_end()),
            )
        })?;
        if parsed.equations.len() != 1 || parsed.unknowns.len() != 1 {
            return Err(err(
                text,
                key,
                "give one differential equation for one unknown".into(),
            ));
        }
        if unknown.is_empty() {
            unknown = parsed.unknowns[0].clone();
        } else if unknown != parsed.unknowns[0] {
            return Err(err(
                text,
                "unknown",
                format!(
                    "unknown = \"{unknown}\" but the ODE is in {}",
                    parsed.unknowns[0]
                ),
            ));
        }
        let pairs: Vec<(&str, Expr)> = params
            .iter()
            .map(|(n, v)| (n.as_str(), v.clone()))
            .collect();
        let residual = cas::substitute(&parsed.equations[0], &pairs);
        for (k, c) in parsed.conditions.iter().enumerate() {
            let c = cas::substitute(c, &pairs);
            let source = raw.conditions.get(k).cloned().unwrap_or_default();
            conditions.push(read_condition(&c, &unknown, source).ok_or_else(|| {
                err(
                    text,
                    "conditions",
                    format!(
                        "condition \"{}\" must give one value of {unknown} or a derivative at a point",
                        raw.conditions.get(k).map_or("", String::as_str)
                    ),
                )
            })?);
        }
        ode = Some(prepare_ode(residual, &unknown, &var));
    }
    if unknown.is_empty() {
        unknown = "x".into();
    }
    let reference = match (kind, &raw.reference) {
        (Kind::Expression, Some(r)) => {
            let e = parse_legacy(r, 0)
                .map_err(|e| err(text, "reference", format!("reference: {}", e.message)))?;
            let e =
                cas::lower(&e).map_err(|e| err(text, "reference", format!("reference: {e}")))?;
            let pairs: Vec<(&str, Expr)> = params
                .iter()
                .map(|(n, v)| (n.as_str(), v.clone()))
                .collect();
            Some(cas::substitute(&e, &pairs))
        }
        _ => None,
    };
    let mut symbols: Vec<String> = Vec::new();
    let mut note = |e: &Expr| {
        for s in e.symbols() {
            if *s != *var && !symbols.iter().any(|x| *x == *s) {
                symbols.push(s.to_string());
            }
        }
    };
    if let Some(o) = &ode {
        note(&o.residual);
    }
    conditions.iter().for_each(|c| {
        note(&c.point);
        note(&c.value);
    });
    if let Some(r) = &reference {
        note(r);
    }
    Ok(Problem {
        id: raw.id,
        kind,
        var,
        unknown,
        params,
        symbols,
        ode,
        conditions,
        reference,
        tolerance,
        weights,
        forbid: raw.forbid,
        exact: raw.exact.unwrap_or(false),
    })
}

fn is_name(s: &str) -> bool {
    s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn read_params(
    text: &str,
    raw: &BTreeMap<String, toml::Value>,
) -> Result<Vec<(String, Expr)>, ProblemError> {
    let mut out = Vec::new();
    for (name, v) in raw {
        if !is_name(name) {
            return Err(err(text, name, format!("parameter '{name}' is not a name")));
        }
        let value = match v {
            toml::Value::Integer(n) => Expr::int(*n),
            toml::Value::Float(x) if x.is_finite() => Expr::num(cas::Number::from_decimal(*x)),
            toml::Value::String(s) => {
                let e = parse_legacy(s, 0)
                    .map_err(|e| err(text, name, format!("parameter {name}: {}", e.message)))?;
                cas::lower(&e).map_err(|e| err(text, name, format!("parameter {name}: {e}")))?
            }
            _ => {
                return Err(err(
                    text,
                    name,
                    format!("parameter {name} must be a number or an expression in quotes"),
                ))
            }
        };
        out.push((name.clone(), value));
    }
    Ok(out)
}

fn read_weights(text: &str, raw: &BTreeMap<String, f64>) -> Result<Weights, ProblemError> {
    let mut w = Weights {
        ode: 0.5,
        conditions: 0.5,
        constants: 0.5,
    };
    for (k, v) in raw {
        if !(v.is_finite() && *v >= 0.0) {
            return Err(err(
                text,
                k,
                format!("weight {k} = {v} must be a non-negative number"),
            ));
        }
        match k.as_str() {
            "ode" => w.ode = *v,
            "conditions" => w.conditions = *v,
            "constants" => w.constants = *v,
            other => {
                return Err(err(
                    text,
                    other,
                    format!(
                        "unknown weight '{other}'; the weights are ode, conditions and constants"
                    ),
                ))
            }
        }
    }
    Ok(w)
}

/// `Fun(x, k, a) - v` → the condition; `None` when it is not of that shape.
fn read_condition(residual: &Expr, unknown: &str, text: String) -> Option<Condition> {
    let mut found: Option<(u32, Expr)> = None;
    let mut count = 0;
    residual.map_bottom_up(&mut |e| {
        if let Node::Fun(name, order, point) = e.node() {
            if &**name == unknown {
                count += 1;
                found = Some((*order, point.clone()));
            }
        }
        e
    });
    let (order, point) = found?;
    if count != 1 {
        return None;
    }
    let marker = Expr::fun(unknown, order, point.clone());
    // residual = c*marker + rest with c a number: v = -rest/c.
    let rest = cas::substitute_function(residual, unknown, "odelab_none", &Expr::int(0));
    let coefficient = cas::normal(&residual.minus(&rest).divide(&marker));
    if !coefficient.free_of("odelab_none") || coefficient.is_zero() {
        return None;
    }
    let value = cas::simplify(&rest.negate().divide(&coefficient), &Assumptions::new());
    Some(Condition {
        text,
        order,
        point,
        value,
    })
}

/// The longest a problem's ODE may take to solve for its characteristic
/// roots (the problem is read once per grading thread).
const ROOTS_WALL: std::time::Duration = std::time::Duration::from_secs(5);

fn prepare_ode(residual: Expr, unknown: &str, var: &str) -> Ode {
    let linear = ode::linear::extract(&residual, unknown, var).ok();
    let assumptions = Assumptions::new();
    let order = match &linear {
        Some(l) => l.order(),
        None => max_order(&residual, unknown),
    };
    let classification = linear
        .as_ref()
        .and_then(|l| ode::classify::classify(l, &assumptions));
    let roots = linear
        .as_ref()
        .and_then(|l| {
            let problem = ode::Problem {
                equation: residual.clone(),
                unknown: unknown.to_string(),
                var: var.to_string(),
                conditions: Vec::new(),
            };
            // Only for the roots' hints: a problem whose ODE takes longer
            // than this to solve is graded without them.
            let limits = crate::budget::Limits::GENEROUS.with_wall(ROOTS_WALL);
            let (solved, _) = crate::budget::within(limits, || ode::dsolve(&problem, &assumptions));
            solved.ok().map(|s| (s, l))
        })
        .map(|(s, _)| {
            s.roots
                .iter()
                .filter_map(|r| {
                    let re = r.re.eval_f64(&|_| None)?;
                    let im = r.im.eval_f64(&|_| None)?;
                    Some((re, im.abs(), r.multiplicity))
                })
                .collect()
        })
        .unwrap_or_default();
    Ode {
        residual,
        linear,
        order,
        classification,
        roots,
    }
}

fn max_order(e: &Expr, unknown: &str) -> usize {
    let mut best = 0;
    e.map_bottom_up(&mut |x| {
        if let Node::Fun(name, order, _) = x.node() {
            if &**name == unknown {
                best = best.max(*order as usize);
            }
        }
        x
    });
    best
}
