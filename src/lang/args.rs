//! Helpers for builtins reading their arguments.
//!
//! Owns: argument extraction with MATLAB-style messages naming the
//! function and the argument. It must not implement any builtin.

use super::error::{invalid, EvalResult};
use super::value::Value;

/// Argument `k` as a real scalar.
pub fn f64_arg(args: &[Value], k: usize, func: &str) -> EvalResult<f64> {
    args.get(k)
        .ok_or_else(|| invalid(format!("{func}: missing argument {}", k + 1)))?
        .to_f64(&format!("{func}: argument {}", k + 1))
}

/// Argument `k` as a string.
pub fn str_arg(args: &[Value], k: usize, func: &str) -> EvalResult<String> {
    args.get(k)
        .ok_or_else(|| invalid(format!("{func}: missing argument {}", k + 1)))?
        .to_str(&format!("{func}: argument {}", k + 1))
}

/// Dimensions from `f(n)`, `f(r, c)` or `f([r c])`, as `zeros` takes them.
pub fn dims_args(args: &[Value], func: &str) -> EvalResult<(usize, usize)> {
    let numeric: Vec<&Value> = args.iter().filter(|v| !v.is_string()).collect();
    let to_dim = |x: f64| -> EvalResult<usize> {
        if x.is_nan() {
            return Err(invalid(format!("{func}: NaN is not a valid dimension")));
        }
        if x.fract() != 0.0 || x.is_infinite() {
            return Err(invalid(format!(
                "{func}: dimensions must be integers, not {x}"
            )));
        }
        Ok(if x < 0.0 { 0 } else { x as usize })
    };
    let (r, c) = match numeric.as_slice() {
        [] => (1, 1),
        [v] => {
            let d = v.to_f64_vec(func)?;
            match d.as_slice() {
                [n] => (to_dim(*n)?, to_dim(*n)?),
                [r, c, rest @ ..] if rest.iter().all(|&x| x == 1.0) => (to_dim(*r)?, to_dim(*c)?),
                _ => return Err(invalid(format!("{func}: only 2-D arrays are supported"))),
            }
        }
        [r, c, rest @ ..] => {
            for x in rest {
                if x.to_f64(func)? != 1.0 {
                    return Err(invalid(format!("{func}: only 2-D arrays are supported")));
                }
            }
            (to_dim(r.to_f64(func)?)?, to_dim(c.to_f64(func)?)?)
        }
    };
    let n = r.saturating_mul(c);
    if n > super::index::MAX_ELEMENTS {
        return Err(super::error::ErrorKind::TooLarge {
            elements: r as f64 * c as f64,
            limit: super::index::MAX_ELEMENTS,
        }
        .into());
    }
    Ok((r, c))
}
