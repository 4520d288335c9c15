//! The element operations of compiled numeric functions: one real result
//! from one or two real operands, or `None` where the interpreter's answer
//! would not be a real double (a complex power, `sqrt` of a negative, NaN
//! in `&`), so the caller steps aside and lets the interpreter decide.
//!
//! Owns: the operator and function tables (`BinKind`, `UnKind`), which
//! builtin names and operators map to them, and the scalar kernels. Each
//! kernel is the interpreter's own f64 code — `ops::pow_real`, `f64::sin`
//! exactly as `builtins::elementary` applies it, and so on — so results
//! are bit-identical. Five of them (`mod`, `rem`, `sign`, `heaviside` and
//! two-argument `max`/`min`) live privately in their builtin files and are
//! restated here; `tests/native_rhs.rs` checks them against the builtins,
//! bit for bit, on ±0, ±Inf, NaN, halves and ordinary values. It must not
//! know about registers or `Value`s.

use std::cmp::Ordering;

use crate::syntax::ast::{BinOp, UnOp};

use super::super::ops::pow_real;

/// A two-operand element operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BinKind {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `.*` (and `*` with a scalar)
    Mul,
    /// `./` (and `/` by a scalar)
    Div,
    /// `.\` (and `\` with a scalar on the left): `b / a`
    LeftDiv,
    /// `.^` (and `^` of scalars)
    Pow,
    /// `==`
    Eq,
    /// `~=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `&` (element-wise)
    And,
    /// `|` (element-wise)
    Or,
    /// `atan2(y, x)`
    Atan2,
    /// `hypot(a, b)`
    Hypot,
    /// `mod(x, y)`
    Mod,
    /// `rem(x, y)`
    Rem,
    /// `max(a, b)`
    Max,
    /// `min(a, b)`
    Min,
}

/// A one-operand element operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnKind {
    /// `-x`
    Neg,
    /// `~x`
    Not,
    /// `sqrt`
    Sqrt,
    /// `exp`
    Exp,
    /// `log`
    Log,
    /// `log10`
    Log10,
    /// `log2`
    Log2,
    /// `sin`
    Sin,
    /// `cos`
    Cos,
    /// `tan`
    Tan,
    /// `asin`
    Asin,
    /// `acos`
    Acos,
    /// `atan`
    Atan,
    /// `sinh`
    Sinh,
    /// `cosh`
    Cosh,
    /// `tanh`
    Tanh,
    /// `floor`
    Floor,
    /// `ceil`
    Ceil,
    /// `round` (halves away from zero)
    Round,
    /// `fix`
    Fix,
    /// `abs`
    Abs,
    /// `sign`
    Sign,
    /// `heaviside`
    Heaviside,
    /// `x^2` (`pow_real` multiplies).
    Square,
    /// `x^n` for a constant integer `n`, `|n| <= 64`, not 2 (`powi`).
    Powi(i32),
    /// `x^p` for a constant finite non-integer `p` (its bits): complex,
    /// so declined, for negative `x`.
    PowFraction(u64),
    /// `x^p` for any other constant `p` (its bits): `powf`.
    Powf(u64),
}

impl UnKind {
    /// `x^p` for a constant `p`, as `binary(Pow, x, p)` computes it.
    pub fn power(p: f64) -> UnKind {
        if p == 2.0 {
            UnKind::Square
        } else if p.fract() == 0.0 && p.abs() <= 64.0 {
            UnKind::Powi(p as i32)
        } else if p.is_finite() && p.fract() != 0.0 {
            UnKind::PowFraction(p.to_bits())
        } else {
            UnKind::Powf(p.to_bits())
        }
    }
}

/// The element operation of an operator, when it is one (`*`, `/`, `\`
/// and `^` are element-wise only with scalar operands; the caller checks).
pub fn bin_of_op(op: BinOp) -> Option<BinKind> {
    Some(match op {
        BinOp::Add => BinKind::Add,
        BinOp::Sub => BinKind::Sub,
        BinOp::Mul | BinOp::MatMul => BinKind::Mul,
        BinOp::Div | BinOp::MatDiv => BinKind::Div,
        BinOp::LeftDiv | BinOp::MatLeftDiv => BinKind::LeftDiv,
        BinOp::Pow | BinOp::MatPow => BinKind::Pow,
        BinOp::Eq => BinKind::Eq,
        BinOp::Ne => BinKind::Ne,
        BinOp::Lt => BinKind::Lt,
        BinOp::Le => BinKind::Le,
        BinOp::Gt => BinKind::Gt,
        BinOp::Ge => BinKind::Ge,
        BinOp::And => BinKind::And,
        BinOp::Or => BinKind::Or,
        BinOp::AndAnd | BinOp::OrOr => return None,
    })
}

/// The element operation of a prefix operator (`+x` is `x` itself).
pub fn un_of_op(op: UnOp) -> Option<UnKind> {
    match op {
        UnOp::Neg => Some(UnKind::Neg),
        UnOp::Not => Some(UnKind::Not),
        UnOp::Plus => None,
    }
}

/// What a builtin called with run-time arguments compiles to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Builtin {
    /// An element function of one argument.
    Unary(UnKind),
    /// An element function of two arguments with implicit expansion.
    Binary(BinKind),
    /// An operator spelled as a function (`plus`, `mtimes`, `uplus`...):
    /// compiled exactly as the operator, which is what the builtin calls.
    Operator(BinOp),
    /// `uplus(x)`: the argument.
    Identity,
}

/// The run-time meaning of builtin `name` with `n_args` arguments, when
/// compiled code has one.
pub fn builtin(name: &str, n_args: usize) -> Option<Builtin> {
    use UnKind as U;
    let unary = match name {
        "sqrt" => Some(U::Sqrt),
        "exp" => Some(U::Exp),
        "log" => Some(U::Log),
        "log10" => Some(U::Log10),
        "log2" => Some(U::Log2),
        "sin" => Some(U::Sin),
        "cos" => Some(U::Cos),
        "tan" => Some(U::Tan),
        "asin" => Some(U::Asin),
        "acos" => Some(U::Acos),
        "atan" => Some(U::Atan),
        "sinh" => Some(U::Sinh),
        "cosh" => Some(U::Cosh),
        "tanh" => Some(U::Tanh),
        "floor" => Some(U::Floor),
        "ceil" => Some(U::Ceil),
        "round" => Some(U::Round),
        "fix" => Some(U::Fix),
        "abs" => Some(U::Abs),
        "sign" => Some(U::Sign),
        "heaviside" => Some(U::Heaviside),
        "uminus" => Some(U::Neg),
        "not" => Some(U::Not),
        _ => None,
    };
    if let Some(u) = unary {
        return (n_args == 1).then_some(Builtin::Unary(u));
    }
    if name == "uplus" {
        return (n_args == 1).then_some(Builtin::Identity);
    }
    let binary = match name {
        "atan2" => Some(BinKind::Atan2),
        "hypot" => Some(BinKind::Hypot),
        "mod" => Some(BinKind::Mod),
        "rem" => Some(BinKind::Rem),
        "max" => Some(BinKind::Max),
        "min" => Some(BinKind::Min),
        _ => None,
    };
    if let Some(b) = binary {
        return (n_args == 2).then_some(Builtin::Binary(b));
    }
    let op = match name {
        "plus" => BinOp::Add,
        "minus" => BinOp::Sub,
        "times" => BinOp::Mul,
        "rdivide" => BinOp::Div,
        "ldivide" => BinOp::LeftDiv,
        "mtimes" => BinOp::MatMul,
        "mrdivide" => BinOp::MatDiv,
        "mldivide" => BinOp::MatLeftDiv,
        "power" => BinOp::Pow,
        "mpower" => BinOp::MatPow,
        "eq" => BinOp::Eq,
        "ne" => BinOp::Ne,
        "lt" => BinOp::Lt,
        "le" => BinOp::Le,
        "gt" => BinOp::Gt,
        "ge" => BinOp::Ge,
        "and" => BinOp::And,
        "or" => BinOp::Or,
        _ => return None,
    };
    (n_args == 2).then_some(Builtin::Operator(op))
}

/// Builtins that may be evaluated once, when the function is compiled,
/// because all their arguments are constants: deterministic, without
/// output or state (no `rand`, `disp`, `tic`). They are run through the
/// interpreter itself, so a folded constant is the value each call would
/// have computed.
pub fn foldable(name: &str) -> bool {
    builtin(name, 1).is_some()
        || builtin(name, 2).is_some()
        || matches!(
            name,
            "pi" | "Inf"
                | "inf"
                | "NaN"
                | "nan"
                | "eps"
                | "true"
                | "false"
                | "zeros"
                | "ones"
                | "eye"
                | "diag"
                | "inv"
                | "det"
                | "trace"
                | "transpose"
                | "ctranspose"
                | "reshape"
                | "repmat"
                | "kron"
                | "linspace"
                | "sum"
                | "prod"
                | "mean"
                | "cumsum"
                | "norm"
                | "numel"
                | "length"
                | "size"
                | "double"
                | "real"
                | "imag"
                | "conj"
                | "nthroot"
                | "horzcat"
                | "vertcat"
                | "expm"
                | "xor"
        )
}

/// Builtins whose answer depends only on the shapes of their arguments
/// (`numel(y)`, `size(y, 1)`): with run-time arguments they are still
/// evaluated when compiling, on stand-ins of the right shapes.
pub fn shape_only(name: &str) -> bool {
    matches!(
        name,
        "numel"
            | "length"
            | "size"
            | "isempty"
            | "ndims"
            | "isscalar"
            | "isvector"
            | "isrow"
            | "iscolumn"
    )
}

/// `op(x, y)`, or `None` where the interpreter's result is not a real
/// double or is an error (the caller steps aside).
#[inline(always)]
pub fn binary(op: BinKind, x: f64, y: f64) -> Option<f64> {
    Some(match op {
        BinKind::Add => x + y,
        BinKind::Sub => x - y,
        BinKind::Mul => x * y,
        BinKind::Div => x / y,
        BinKind::LeftDiv => y / x,
        BinKind::Pow => {
            // `ops::binary`: a negative base to a finite fractional power is complex.
            if x < 0.0 && y.fract() != 0.0 && y.is_finite() {
                return None;
            }
            pow_real(x, y)
        }
        BinKind::Eq => truth(x == y),
        BinKind::Ne => truth(x != y),
        BinKind::Lt => truth(x < y),
        BinKind::Le => truth(x <= y),
        BinKind::Gt => truth(x > y),
        BinKind::Ge => truth(x >= y),
        // NaN in `&` or `|` is an error ("NaN's cannot be converted to logicals.").
        BinKind::And => {
            if x.is_nan() || y.is_nan() {
                return None;
            }
            truth(x != 0.0 && y != 0.0)
        }
        BinKind::Or => {
            if x.is_nan() || y.is_nan() {
                return None;
            }
            truth(x != 0.0 || y != 0.0)
        }
        BinKind::Atan2 => x.atan2(y),
        BinKind::Hypot => x.hypot(y),
        BinKind::Mod => mod_real(x, y),
        BinKind::Rem => rem_real(x, y),
        BinKind::Max => extremum(x, y, Ordering::Greater),
        BinKind::Min => extremum(x, y, Ordering::Less),
    })
}

/// `op(x)`, or `None` outside the real domain (where the interpreter
/// answers with a complex number).
#[inline(always)]
pub fn unary(op: UnKind, x: f64) -> Option<f64> {
    let in_unit = || (-1.0..=1.0).contains(&x) || x.is_nan();
    let non_negative = || x >= 0.0 || x.is_nan();
    Some(match op {
        UnKind::Neg => -x,
        UnKind::Not => truth(x == 0.0),
        UnKind::Sqrt if non_negative() => x.sqrt(),
        UnKind::Log if non_negative() => x.ln(),
        UnKind::Log10 if non_negative() => x.log10(),
        UnKind::Log2 if non_negative() => x.log2(),
        UnKind::Asin if in_unit() => x.asin(),
        UnKind::Acos if in_unit() => x.acos(),
        UnKind::Sqrt | UnKind::Log | UnKind::Log10 | UnKind::Log2 | UnKind::Asin | UnKind::Acos => {
            return None
        }
        UnKind::Exp => x.exp(),
        UnKind::Sin => x.sin(),
        UnKind::Cos => x.cos(),
        UnKind::Tan => x.tan(),
        UnKind::Atan => x.atan(),
        UnKind::Sinh => x.sinh(),
        UnKind::Cosh => x.cosh(),
        UnKind::Tanh => x.tanh(),
        UnKind::Floor => x.floor(),
        UnKind::Ceil => x.ceil(),
        UnKind::Round => x.round(),
        UnKind::Fix => x.trunc(),
        UnKind::Abs => x.abs(),
        UnKind::Sign => sign_real(x),
        UnKind::Heaviside => heaviside_real(x),
        UnKind::Square => x * x,
        UnKind::Powi(n) => x.powi(n),
        UnKind::PowFraction(_) if x < 0.0 => return None,
        UnKind::PowFraction(p) | UnKind::Powf(p) => x.powf(f64::from_bits(p)),
    })
}

#[inline(always)]
fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// `builtins::elementary`'s `mod`: the sign of the divisor, `mod(x, 0) == x`,
/// results within rounding of `y` snapped to 0.
fn mod_real(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        return x;
    }
    let r = x - (x / y).floor() * y;
    if (r - y).abs() < y.abs() * f64::EPSILON * 4.0 {
        0.0
    } else {
        r
    }
}

/// `builtins::elementary`'s `rem`: the sign of the dividend, `rem(x, 0)` NaN.
fn rem_real(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        return f64::NAN;
    }
    x - (x / y).trunc() * y
}

/// `builtins::elementary`'s `sign` of a real: -1, 1, or `x` itself (±0, NaN).
fn sign_real(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x
    }
}

/// `builtins::symbolic`'s numeric `heaviside`: 0, 1/2 at 0, 1; NaN stays NaN.
fn heaviside_real(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        0.0
    } else if x == 0.0 {
        0.5
    } else {
        f64::NAN
    }
}

/// `builtins::reduce`'s two-argument `max`/`min`: NaN loses to a number,
/// ties keep the first argument.
fn extremum(p: f64, q: f64, wanted: Ordering) -> f64 {
    let pick_q = p.is_nan() || (!q.is_nan() && q.partial_cmp(&p) == Some(wanted));
    if pick_q {
        q
    } else {
        p
    }
}
