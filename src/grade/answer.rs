//! A typed answer read into algebra: the limits that need no parsing
//! (length, control characters, nesting), the lenient rewrite, the parse
//! (with a caret under the problem, in the student's own text), the
//! lowering to `Expr`, and the problem's parameters substituted.
//!
//! Owns: [`Read`] and [`read`]. It must not check the mathematics beyond
//! what the algebra itself refuses (`check`: huge exact powers, depth).

use crate::cas::{self, Expr, LowerError};
use crate::syntax::ast::{BinOp, Expr as Ast};
use crate::syntax::legacy::parse_legacy;
use crate::syntax::Span;

use super::checks::capital;
use super::problem::{Kind, Problem};
use crate::syntax::lenient::{self, Context, Normalized};

/// Longest answer read, in bytes.
pub const MAX_BYTES: usize = 20_000;

/// An answer read.
#[derive(Debug, Clone)]
pub struct Read {
    /// The text as rewritten ("read as").
    pub read_as: String,
    /// The expression (an expression answer), or `lhs - rhs` of an
    /// equation answer with `Fun` nodes for the unknown.
    pub expr: Expr,
    /// Whether a number was written with a decimal point.
    pub decimals: bool,
    /// The words of the answer (names and functions), for form checks.
    pub words: Vec<String>,
}

/// Why an answer could not be read; the sentence for the student.
#[derive(Debug, Clone, PartialEq)]
pub struct Unreadable {
    /// The sentence.
    pub message: String,
    /// What the check is called in the JSON.
    pub check: &'static str,
}

fn unreadable(check: &'static str, message: String) -> Unreadable {
    Unreadable { message, check }
}

/// A caret picture under `span` of the student's text.
fn caret(text: &str, span: Span, n: &Normalized) -> String {
    let start = n.source_position(span.start as usize).min(text.len());
    let end = n
        .source_position((span.end as usize).saturating_sub(1))
        .max(start)
        .min(text.len());
    let shown: String = text.chars().take(120).collect();
    let col = text[..start].chars().count();
    let width = text[start..end.min(text.len())].chars().count().max(1);
    if col >= 120 {
        return String::new();
    }
    format!(
        "\n    {shown}\n    {}{}",
        " ".repeat(col),
        "^".repeat(width.min(120 - col))
    )
}

/// Read `text` as an answer to `problem`.
pub fn read(text: &str, problem: &Problem) -> Result<Read, Unreadable> {
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err(unreadable("parses", "The answer is empty.".into()));
    }
    if text.len() > MAX_BYTES {
        return Err(unreadable(
            "parses",
            format!(
                "The answer is too long to check ({} characters; the limit is {MAX_BYTES}).",
                text.chars().count()
            ),
        ));
    }
    let equation = problem.kind == Kind::Equation;
    let text = if problem.kind == Kind::Expression {
        without_unit(text, problem)
    } else {
        text
    };
    let names: Vec<String> = problem
        .params
        .iter()
        .map(|(n, _)| n.clone())
        .chain(problem.symbols.iter().cloned())
        .collect();
    let cx = Context {
        var: &problem.var,
        unknown: &problem.unknown,
        names: &names,
        equation,
    };
    let n = lenient::normalize(text, &cx)
        .map_err(|r| unreadable("parses", format!("{}.", capital(&r.to_string()))))?;
    let parsed = if equation {
        parse_legacy(&n.text, 0)
    } else {
        crate::syntax::parse_expression_at(&n.text, 0)
    };
    let ast = parsed.map_err(|e| {
        unreadable(
            "parses",
            format!(
                "I could not read the answer: {}.{}",
                strip_position(&e.message),
                caret(text, e.span, &n)
            ),
        )
    })?;
    let is_equation = matches!(ast.node, Ast::Binary(BinOp::Eq, ..));
    let expr = if equation {
        crate::ode::input::lower_equation(
            &ast,
            std::slice::from_ref(&problem.unknown),
            &problem.var,
        )
    } else {
        if is_equation {
            return Err(unreadable(
                "parses",
                "Give an expression, not an equation.".into(),
            ));
        }
        cas::lower(&ast)
    }
    .map_err(|e| lower_message(&e, text, &n))?;
    cas::check(&expr).map_err(|e| {
        let sentence = match e {
            cas::CasError::DivisionByZero { expr } => {
                format!("The answer divides by zero: {}.", cas::to_matlab(&expr))
            }
            _ => format!("The answer is too complex to check ({e})."),
        };
        unreadable("parses", sentence)
    })?;
    if let Some(x) = huge_exponent(&expr) {
        return Err(unreadable(
            "parses",
            format!("The answer is too complex to check (the exponent {x} is too large)."),
        ));
    }
    let pairs: Vec<(&str, Expr)> = problem
        .params
        .iter()
        .map(|(n, v)| (n.as_str(), v.clone()))
        .collect();
    let expr = if pairs.is_empty() {
        expr
    } else {
        cas::substitute(&expr, &pairs)
    };
    let decimals = has_decimal(&n.text);
    let words = words(&n.text);
    Ok(Read {
        read_as: n.text,
        expr,
        decimals,
        words,
    })
}

fn lower_message(e: &LowerError, text: &str, n: &Normalized) -> Unreadable {
    let (message, span) = match e {
        LowerError::UnknownFunction { name, span } => (
            format!("'{name}' is not a function I know (use sin, cos, exp, log, sqrt, ...)"),
            *span,
        ),
        LowerError::Arity { name, span } => (format!("{name} takes one argument"), *span),
        LowerError::Unsupported { what, span } => {
            (format!("{what} has no meaning in an answer"), *span)
        }
    };
    unreadable(
        "parses",
        format!("{}.{}", capital(&message), caret(text, span, n)),
    )
}

/// Whether a number is written with a decimal point or an exponent
/// (`1.5`, `.5`, `1e-3`): such answers are compared within the tolerance.
fn has_decimal(text: &str) -> bool {
    let b = text.as_bytes();
    (0..b.len()).any(|i| {
        let after_name = i > 0 && (b[i - 1].is_ascii_alphabetic() || b[i - 1] == b'_');
        let digit_before = i > 0 && b[i - 1].is_ascii_digit();
        match b[i] {
            b'.' => b.get(i + 1).is_some_and(u8::is_ascii_digit) && !after_name,
            b'e' | b'E' => {
                digit_before
                    && !(1..i)
                        .rev()
                        .take_while(|&k| b[k - 1].is_ascii_alphanumeric())
                        .any(|k| b[k - 1].is_ascii_alphabetic())
                    && matches!(b.get(i + 1), Some(b'-' | b'+' | b'0'..=b'9'))
            }
            _ => false,
        }
    })
}

fn words(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    for c in text.chars().chain(std::iter::once(' ')) {
        if c.is_ascii_alphanumeric() || c == '_' {
            cur.push(c);
        } else if !cur.is_empty() {
            if cur.starts_with(|c: char| c.is_ascii_alphabetic()) {
                out.push(std::mem::take(&mut cur));
            } else {
                cur.clear();
            }
        }
    }
    out
}

/// A parser message without its `at L:C` (positions in the rewritten
/// text mean nothing to the student; the caret shows the place).
fn strip_position(m: &str) -> &str {
    let m = m.trim_end_matches('.');
    match m.rfind(" at ") {
        Some(k) if m[k + 4..].chars().all(|c| c.is_ascii_digit() || c == ':') => &m[..k],
        _ => m,
    }
}

/// Units students write after a value (`4 rad/s`, `0.64 Hz`, `2.5 s`),
/// dropped from expression answers when no name of the problem is spelled
/// that way.
const UNITS: &[&str] = &[
    "rad/s", "rad/sec", "rad s^-1", "1/s", "/s", "Hz", "hz", "sec", "s", "N/m", "N*s/m", "Ns/m",
    "N·s/m", "kg", "m/s^2", "m/s", "mm", "m", "N", "J", "W",
];

fn without_unit<'a>(text: &'a str, p: &Problem) -> &'a str {
    let t = text.trim_end();
    for u in UNITS {
        if let Some(rest) = t.strip_suffix(u) {
            let declared = u
                .split(|c: char| !c.is_ascii_alphabetic())
                .any(|w| !w.is_empty() && (p.symbols.iter().any(|s| s == w) || p.var == w));
            let separated = rest.ends_with(|c: char| c.is_ascii_digit() || c == ' ' || c == ')');
            if !declared && separated && !rest.trim().is_empty() {
                return rest.trim_end();
            }
        }
    }
    text
}

/// Largest power an answer may raise to (degree of a polynomial, say).
const MAX_EXPONENT: f64 = 1000.0;

/// An exponent in `e` beyond [`MAX_EXPONENT`], printed.
fn huge_exponent(e: &Expr) -> Option<String> {
    if let crate::cas::Node::Pow(_, x) = e.node() {
        if x.eval_f64(&|_| None)
            .is_some_and(|v| v.is_nan() || v.abs() > MAX_EXPONENT)
        {
            return Some(cas::to_matlab(x));
        }
    }
    e.children().iter().find_map(huge_exponent)
}
