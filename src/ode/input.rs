//! The input forms of `dsolve`, lowered to one representation: MATLAB's
//! legacy strings (`'D2x + 16*x = 0'`, `'Dx(0) = 6'`, an optional last
//! argument naming the variable) and the textbook prime notation
//! (`"x'' + 16x = 0"`, `"x'(0) = 6"`), read through `syntax::legacy`.
//!
//! Owns: telling equations from conditions, finding the unknowns (the
//! names that are differentiated), and reading `x`, `x(a)` and
//! `odelab_D(x, k[, a])` as the unknown function and its derivatives. It
//! must not solve anything.

use crate::cas::{self, Expr, LowerError};
use crate::syntax::ast::{BinOp, Expr as Ast, SExpr};
use crate::syntax::legacy::{parse_legacy, DERIVATIVE};
use crate::syntax::Span;

/// A problem read from strings: residuals of equations and conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    /// `lhs - rhs` of each differential equation.
    pub equations: Vec<Expr>,
    /// `lhs - rhs` of each condition.
    pub conditions: Vec<Expr>,
    /// The unknown functions, in order of appearance.
    pub unknowns: Vec<String>,
    /// The independent variable.
    pub var: String,
}

/// What is wrong with one of the strings, and where in it.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    /// The message.
    pub message: String,
    /// Which argument (0-based).
    pub arg: usize,
    /// Where in that argument.
    pub span: Option<Span>,
}

fn is_identifier(s: &str) -> bool {
    let s = s.trim();
    s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The name and order of a derivative call `odelab_D(x, k, ...)`.
fn derivative_call(e: &SExpr) -> Option<(&str, u32, Option<&SExpr>)> {
    let Ast::Call(f, args) = &e.node else {
        return None;
    };
    if !matches!(&f.node, Ast::Ident(n) if n == DERIVATIVE) {
        return None;
    }
    let name = match &args.first()?.node {
        Ast::Ident(n) => n.as_str(),
        _ => return None,
    };
    let order = match &args.get(1)?.node {
        Ast::Number(v, _) => *v as u32,
        _ => return None,
    };
    Some((name, order, args.get(2)))
}

/// Names differentiated anywhere in `e`.
fn differentiated(e: &SExpr, out: &mut Vec<String>) {
    if let Some((name, _, _)) = derivative_call(e) {
        if !out.iter().any(|n| n == name) {
            out.push(name.to_string());
        }
    }
    match &e.node {
        Ast::Binary(_, a, b) => {
            differentiated(a, out);
            differentiated(b, out);
        }
        Ast::Unary(_, a) | Ast::Paren(a) => differentiated(a, out),
        Ast::Call(f, args) => {
            differentiated(f, out);
            args.iter().for_each(|a| differentiated(a, out));
        }
        _ => {}
    }
}

/// Whether `e` has a derivative with no point (`D2x`, not `Dx(0)`).
fn has_free_derivative(e: &SExpr) -> bool {
    if let Some((_, _, None)) = derivative_call(e) {
        return true;
    }
    match &e.node {
        Ast::Binary(_, a, b) => has_free_derivative(a) || has_free_derivative(b),
        Ast::Unary(_, a) | Ast::Paren(a) => has_free_derivative(a),
        Ast::Call(_, args) => args.iter().any(has_free_derivative),
        _ => false,
    }
}

/// Lower an equation or condition with the unknowns read as functions of
/// `var`; `a == b` becomes `a - b`.
pub fn lower_equation(e: &SExpr, unknowns: &[String], var: &str) -> Result<Expr, LowerError> {
    let t = Expr::sym(var);
    let hook = move |node: &SExpr| -> Option<Result<Expr, LowerError>> {
        if let Some((name, order, point)) = derivative_call(node) {
            return Some(match point {
                None => Ok(Expr::fun(name, order, t.clone())),
                Some(p) => lower_equation(p, unknowns, var).map(|a| Expr::fun(name, order, a)),
            });
        }
        match &node.node {
            Ast::Ident(n) if unknowns.iter().any(|u| u == n) => {
                Some(Ok(Expr::fun(n, 0, t.clone())))
            }
            Ast::Call(f, args) => match (&f.node, args.as_slice()) {
                (Ast::Ident(n), [a]) if unknowns.iter().any(|u| u == n) => {
                    Some(lower_equation(a, unknowns, var).map(|a| Expr::fun(n, 0, a)))
                }
                _ => None,
            },
            Ast::Binary(BinOp::Eq, a, b) => Some(
                lower_equation(a, unknowns, var)
                    .and_then(|l| lower_equation(b, unknowns, var).map(|r| l.minus(&r))),
            ),
            _ => None,
        }
    };
    cas::lower_with(e, &hook)
}

/// Read `dsolve`'s string arguments.
pub fn from_strings(args: &[String]) -> Result<Parsed, InputError> {
    let mut texts: Vec<&str> = args.iter().map(String::as_str).collect();
    let mut var = "t".to_string();
    if texts.len() > 1 {
        if let Some(last) = texts.last() {
            if is_identifier(last) && !last.contains('=') {
                var = last.trim().to_string();
                texts.pop();
            }
        }
    }
    let mut parsed = Vec::with_capacity(texts.len());
    for (k, text) in texts.iter().enumerate() {
        let e = parse_legacy(text, 0).map_err(|err| InputError {
            message: err.message,
            arg: k,
            span: Some(err.span),
        })?;
        if let Ast::Binary(BinOp::Eq, a, b) = &e.node {
            if let Some(span) = equals_sign_inside(a).or_else(|| equals_sign_inside(b)) {
                return Err(InputError {
                    message: "a second `=` in one equation: give each equation or condition as its own argument".into(),
                    arg: k,
                    span: Some(span),
                });
            }
        }
        if !matches!(e.node, Ast::Binary(BinOp::Eq, ..)) && !has_free_derivative(&e) {
            return Err(InputError {
                message: "expected an equation or a condition such as x(0) = 1".into(),
                arg: k,
                span: Some(e.span),
            });
        }
        parsed.push(e);
    }
    let mut unknowns = Vec::new();
    for e in &parsed {
        differentiated(e, &mut unknowns);
    }
    // Solutions come in alphabetical order of the unknowns, as MATLAB's do.
    unknowns.sort();
    if unknowns.is_empty() {
        return Err(InputError {
            message: "no derivative in the equation: write D2x, Dx or x'' for the derivatives of the unknown".into(),
            arg: 0,
            span: None,
        });
    }
    if unknowns.contains(&var) {
        return Err(InputError {
            message: format!(
                "the independent variable `{var}` is also the name of an unknown: name one of them otherwise"
            ),
            arg: texts.len().min(args.len().saturating_sub(1)),
            span: None,
        });
    }
    let mut out = Parsed {
        equations: Vec::new(),
        conditions: Vec::new(),
        unknowns: unknowns.clone(),
        var: var.clone(),
    };
    for (k, e) in parsed.iter().enumerate() {
        let lowered = lower_equation(e, &unknowns, &var).map_err(|err| InputError {
            message: err.to_string(),
            arg: k,
            span: lower_span(&err),
        })?;
        if let Some(message) = undefined(&lowered) {
            return Err(InputError {
                message,
                arg: k,
                span: Some(e.span),
            });
        }
        if has_free_derivative(e) {
            out.equations.push(lowered);
        } else if let Some(name) = unknown_at_every_point(&lowered, &unknowns, &var) {
            // `-14*x - 4*y = 0`: no derivative, yet not a condition at a
            // point either; solving it as a condition would be nonsense.
            return Err(InputError {
                message: format!(
                    "this has no derivative, so it would be a condition, but it uses {name} at every {var}: a condition gives a value at a point, such as {name}(0) = 1 (algebraic equations are not supported; eliminate the unknown first)"
                ),
                arg: k,
                span: Some(e.span),
            });
        } else {
            out.conditions.push(lowered);
        }
    }
    if out.equations.is_empty() {
        return Err(InputError {
            message: "no differential equation among the arguments".into(),
            arg: 0,
            span: None,
        });
    }
    Ok(out)
}

/// Where an `=` sits inside one side of an equation (`D2x + x = 0 = 1`).
fn equals_sign_inside(e: &SExpr) -> Option<Span> {
    if matches!(e.node, Ast::Binary(BinOp::Eq, ..)) {
        return Some(e.span);
    }
    match &e.node {
        Ast::Binary(_, a, b) => equals_sign_inside(a).or_else(|| equals_sign_inside(b)),
        Ast::Unary(_, a) | Ast::Paren(a) => equals_sign_inside(a),
        Ast::Call(_, args) => args.iter().find_map(equals_sign_inside),
        _ => None,
    }
}

/// Why an equation or condition has no value: a division by zero
/// (`D2x + x = 1/0`), or an unknown at a point that is not a finite number
/// (`x(Inf) = 0`, a limit rather than a condition).
fn undefined(e: &Expr) -> Option<String> {
    if let Err(err) = crate::cas::check::check(e) {
        return Some(err.to_string());
    }
    point_not_finite(e)
}

fn point_not_finite(e: &Expr) -> Option<String> {
    // `Inf` and `NaN` are not parameters.
    if let Some(name) = e.as_symbol() {
        if matches!(name, "Inf" | "inf" | "NaN" | "nan") {
            return Some(format!(
                "{name} is not a finite number: give coefficients and points as numbers or parameters"
            ));
        }
    }
    if let crate::cas::Node::Fun(f, _, arg) = e.node() {
        if arg.is_constant() && !arg.eval_f64(&|_| None).is_some_and(f64::is_finite) {
            return Some(format!(
                "a condition on {f} at {} is not at a finite point: give the value at a number, such as {f}(0) = 1",
                crate::cas::to_matlab(arg)
            ));
        }
    }
    e.children().iter().find_map(point_not_finite)
}

/// The first unknown that `e` uses as a function of the variable itself
/// (`x(t)`), not at a point (`x(0)`).
fn unknown_at_every_point(e: &Expr, unknowns: &[String], var: &str) -> Option<String> {
    if let crate::cas::Node::Fun(f, _, arg) = e.node() {
        if unknowns.iter().any(|u| u == &**f) && arg.as_symbol() == Some(var) {
            return Some(f.to_string());
        }
    }
    e.children()
        .iter()
        .find_map(|c| unknown_at_every_point(c, unknowns, var))
}

impl crate::diag::Report for InputError {
    fn message(&self) -> String {
        self.message.clone()
    }

    fn span(&self) -> Option<Span> {
        self.span
    }
}

impl InputError {
    /// The error rendered with a caret under the argument's text.
    pub fn render(&self, args: &[String]) -> String {
        let text = args.get(self.arg).map_or("", String::as_str);
        crate::diag::render(self, text, &format!("argument {}", self.arg + 1))
    }
}

fn lower_span(e: &LowerError) -> Option<Span> {
    match e {
        LowerError::Unsupported { span, .. }
        | LowerError::UnknownFunction { span, .. }
        | LowerError::Arity { span, .. } => Some(*span),
    }
}
