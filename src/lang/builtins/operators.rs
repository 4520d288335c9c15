//! The operators as functions: `plus`, `minus`, `times`, `mtimes`,
//! `power`, `eq`, `and`, `not`, ... and `xor`.
//!
//! Owns: only the names. Each one is the operator itself (`ops::binary`,
//! `ops::unary`), so `plus(a, b)` and `a + b` can never disagree, and
//! handles such as `@plus` work in `cellfun`, `arrayfun` and `feval`.

use crate::syntax::ast::{BinOp, UnOp};

use super::super::error::EvalResult;
use super::super::ops::{binary, unary};
use super::super::value::Value;
use super::{pure, Builtin, Outputs};

fn op2(op: BinOp, args: &[Value]) -> EvalResult<Outputs> {
    binary(op, &args[0], &args[1]).map(Outputs::One)
}

fn op1(op: UnOp, args: &[Value]) -> EvalResult<Outputs> {
    unary(op, &args[0]).map(Outputs::One)
}

/// `xor(a, b)`: true where exactly one is non-zero, with implicit expansion.
fn xor(args: &[Value]) -> EvalResult<Outputs> {
    // `~~x` is x as logical, so `~=` of the two is the exclusive or.
    let truth = |v: &Value| unary(UnOp::Not, v).and_then(|n| unary(UnOp::Not, &n));
    binary(BinOp::Ne, &truth(&args[0])?, &truth(&args[1])?).map(Outputs::One)
}

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("plus", 2, 2, "plus(a, b): a + b", |_, a, _| op2(BinOp::Add, a)),
    pure("minus", 2, 2, "minus(a, b): a - b", |_, a, _| op2(BinOp::Sub, a)),
    pure("times", 2, 2, "times(a, b): a .* b", |_, a, _| op2(BinOp::Mul, a)),
    pure("rdivide", 2, 2, "rdivide(a, b): a ./ b", |_, a, _| op2(BinOp::Div, a)),
    pure("ldivide", 2, 2, "ldivide(a, b): a .\\ b", |_, a, _| op2(BinOp::LeftDiv, a)),
    pure("mtimes", 2, 2, "mtimes(a, b): a * b (matrix product)", |_, a, _| op2(BinOp::MatMul, a)),
    pure("mrdivide", 2, 2, "mrdivide(a, b): a / b", |_, a, _| op2(BinOp::MatDiv, a)),
    pure("mldivide", 2, 2, "mldivide(a, b): a \\ b (solves a*x = b)", |_, a, _| op2(BinOp::MatLeftDiv, a)),
    pure("power", 2, 2, "power(a, b): a .^ b", |_, a, _| op2(BinOp::Pow, a)),
    pure("mpower", 2, 2, "mpower(a, b): a ^ b (matrix power)", |_, a, _| op2(BinOp::MatPow, a)),
    pure("uminus", 1, 1, "uminus(a): -a", |_, a, _| op1(UnOp::Neg, a)),
    pure("uplus", 1, 1, "uplus(a): +a", |_, a, _| op1(UnOp::Plus, a)),
    pure("eq", 2, 2, "eq(a, b): a == b", |_, a, _| op2(BinOp::Eq, a)),
    pure("ne", 2, 2, "ne(a, b): a ~= b", |_, a, _| op2(BinOp::Ne, a)),
    pure("lt", 2, 2, "lt(a, b): a < b", |_, a, _| op2(BinOp::Lt, a)),
    pure("le", 2, 2, "le(a, b): a <= b", |_, a, _| op2(BinOp::Le, a)),
    pure("gt", 2, 2, "gt(a, b): a > b", |_, a, _| op2(BinOp::Gt, a)),
    pure("ge", 2, 2, "ge(a, b): a >= b", |_, a, _| op2(BinOp::Ge, a)),
    pure("and", 2, 2, "and(a, b): a & b (element-wise, not short-circuit)", |_, a, _| op2(BinOp::And, a)),
    pure("or", 2, 2, "or(a, b): a | b (element-wise, not short-circuit)", |_, a, _| op2(BinOp::Or, a)),
    pure("not", 1, 1, "not(a): ~a", |_, a, _| op1(UnOp::Not, a)),
    pure("xor", 2, 2, "xor(a, b): true where exactly one of a and b is non-zero", |_, a, _| xor(a)),
];
