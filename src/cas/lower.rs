//! The one bridge from syntax to algebra: a parsed expression → `Expr`.
//!
//! Owns: reading the AST of an expression as mathematics — numbers as the
//! exact rationals MATLAB's `sym` gives them, names as symbols (`pi`, `i`,
//! `j` as constants), `+ - * / ^` and their element-wise forms, unary
//! minus, and calls of known functions (`sqrt(x)` is `x^(1/2)`). The
//! interpreter and the grader both come through here, so a student's answer
//! and a script's expression become the same `Expr`. It must not evaluate
//! anything numerically.

use crate::syntax::ast::{BinOp, Expr as Ast, SExpr, UnOp};
use crate::syntax::Span;

use super::expr::{Constant, Expr, Func};
use super::number::Number;

/// Why an expression cannot be read as mathematics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LowerError {
    /// `x == 1` where an expression is expected, `a & b`, a string.
    #[error("{what} has no meaning in an algebraic expression")]
    Unsupported {
        /// What was found.
        what: String,
        /// Where.
        span: Span,
    },
    /// `foo(x)` with `foo` not a known function.
    #[error("unknown function '{name}'")]
    UnknownFunction {
        /// The name.
        name: String,
        /// Where.
        span: Span,
    },
    /// `sin(x, y)`.
    #[error("{name} takes one argument")]
    Arity {
        /// The function.
        name: String,
        /// Where.
        span: Span,
    },
}

/// Read a parsed expression as an `Expr`.
pub fn lower(e: &SExpr) -> Result<Expr, LowerError> {
    lower_with(e, &|_| None)
}

/// What a caller reads its own way before `lower_with` does: the ODE layer
/// reads unknown functions (`x` as `x(t)`, `odelab_D(x, 2)`).
pub type Hook<'a> = dyn Fn(&SExpr) -> Option<Result<Expr, LowerError>> + 'a;

/// `lower`, asking `hook` first at every node.
pub fn lower_with(e: &SExpr, hook: &Hook) -> Result<Expr, LowerError> {
    if let Some(done) = hook(e) {
        return done;
    }
    let lower = |x: &SExpr| lower_with(x, hook);
    let unsupported = |what: &str| LowerError::Unsupported {
        what: what.to_string(),
        span: e.span,
    };
    Ok(match &e.node {
        Ast::Number(v, text) => {
            Expr::num(Number::from_literal(text).unwrap_or_else(|| Number::from_decimal(*v)))
        }
        Ast::Imag(v) => Expr::num(Number::from_decimal(*v)).times(&Expr::constant(Constant::I)),
        Ast::Ident(name) => match name.as_str() {
            "pi" => Expr::constant(Constant::Pi),
            "i" | "j" => Expr::constant(Constant::I),
            _ => Expr::sym(name),
        },
        Ast::Paren(inner) => lower(inner)?,
        Ast::Unary(UnOp::Neg, x) => lower(x)?.negate(),
        Ast::Unary(UnOp::Plus, x) => lower(x)?,
        // A chain `a + b - c + ...` (or `a*b/c*...`) is read along its left
        // spine without recursing, and built in one canonical sum (product):
        // long chains cost neither stack nor repeated re-sorting.
        Ast::Binary(
            op
            @ (BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::MatMul | BinOp::MatDiv),
            _,
            _,
        ) => {
            let additive = matches!(op, BinOp::Add | BinOp::Sub);
            let mut operands: Vec<(bool, &SExpr)> = Vec::new();
            let mut node = e;
            loop {
                match &node.node {
                    Ast::Binary(o @ (BinOp::Add | BinOp::Sub), l, r)
                        if additive && hook(node).is_none() =>
                    {
                        operands.push((*o == BinOp::Sub, r));
                        node = l;
                    }
                    Ast::Binary(
                        o @ (BinOp::Mul | BinOp::Div | BinOp::MatMul | BinOp::MatDiv),
                        l,
                        r,
                    ) if !additive && hook(node).is_none() => {
                        operands.push((matches!(o, BinOp::Div | BinOp::MatDiv), r));
                        node = l;
                    }
                    _ => break,
                }
            }
            let mut parts = Vec::with_capacity(operands.len() + 1);
            parts.push(lower(node)?);
            for (inverted, x) in operands.into_iter().rev() {
                let v = lower(x)?;
                parts.push(match (additive, inverted) {
                    (true, true) => v.negate(),
                    (false, true) => Expr::pow(v, Expr::int(-1)),
                    _ => v,
                });
            }
            if additive {
                Expr::add(parts)
            } else {
                Expr::mul(parts)
            }
        }
        Ast::Binary(op, a, b) => {
            let (a, b) = (lower(a)?, lower(b)?);
            match op {
                BinOp::Add => a.plus(&b),
                BinOp::Sub => a.minus(&b),
                BinOp::Mul | BinOp::MatMul => a.times(&b),
                BinOp::Div | BinOp::MatDiv => a.divide(&b),
                BinOp::LeftDiv | BinOp::MatLeftDiv => b.divide(&a),
                BinOp::Pow | BinOp::MatPow => Expr::pow(a, b),
                other => return Err(unsupported(&format!("the operator `{}`", other.symbol()))),
            }
        }
        Ast::Call(f, args) => {
            let Ast::Ident(name) = &f.node else {
                return Err(unsupported("an indexed expression"));
            };
            let arity = || LowerError::Arity {
                name: name.clone(),
                span: e.span,
            };
            let one = |args: &[SExpr]| -> Result<Expr, LowerError> {
                match args {
                    [x] => lower(x),
                    _ => Err(arity()),
                }
            };
            match name.as_str() {
                "sqrt" => Expr::pow(one(args)?, Expr::frac(1, 2)),
                "exp" if args.len() == 1 => Expr::call(Func::Exp, vec![one(args)?]),
                _ => match Func::from_name(name) {
                    Some(func) => Expr::call(func, vec![one(args)?]),
                    None => {
                        return Err(LowerError::UnknownFunction {
                            name: name.clone(),
                            span: e.span,
                        })
                    }
                },
            }
        }
        Ast::Str(..) => return Err(unsupported("a string")),
        _ => return Err(unsupported("this kind of expression")),
    })
}
