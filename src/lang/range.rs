//! Ranges `a:s:b`: how many elements, and each element, as MATLAB
//! computes them.
//!
//! Owns: the element count with MATLAB's rounding tolerance (so `0:0.1:1`
//! has 11 elements) and elements computed from the nearer end (so the last
//! one is `b` exactly when it lands on it). It must not know about loops.

use super::array::{Array, NumClass};
use super::error::{ErrorKind, EvalResult};
use super::index;
use super::value::Value;

/// Number of elements of `a:s:b`, with MATLAB's tolerance so that
/// `0:0.1:1` has 11 elements.
pub fn range_count(a: f64, s: f64, b: f64) -> usize {
    if !(a.is_finite() && s.is_finite() && b.is_finite()) || s == 0.0 {
        return 0;
    }
    if (s > 0.0 && a > b) || (s < 0.0 && a < b) {
        return 0;
    }
    let q = (b - a) / s;
    let tol = 3.0 * f64::EPSILON * a.abs().max(b.abs()) / s.abs();
    (q + tol).floor() as usize + 1
}

/// The last element of a non-empty range: `b` itself when it lands on it.
pub(super) fn range_last(a: f64, s: f64, b: f64, n: usize) -> f64 {
    let last = a + n.saturating_sub(1) as f64 * s;
    if (last - b).abs() <= 3.0 * f64::EPSILON * a.abs().max(b.abs()) {
        b
    } else {
        last
    }
}

/// Element `k` of a range of `n` elements: computed from the nearer end,
/// so that the last element is `b` exactly when it lands on it.
pub fn range_element(a: f64, s: f64, b: f64, n: usize, k: usize) -> f64 {
    let last = range_last(a, s, b, n);
    if k <= n / 2 {
        a + k as f64 * s
    } else {
        last - (n - 1 - k) as f64 * s
    }
}

pub(super) fn make_range(a: &Value, s: Option<&Value>, b: &Value) -> EvalResult<Value> {
    let first = |v: &Value, what: &str| -> EvalResult<f64> {
        match v {
            Value::Num(x) => Ok(*x),
            _ => {
                let arr = v.to_array()?;
                if arr.is_empty() {
                    return Ok(f64::NAN);
                }
                let _ = what;
                Ok(arr.re()[0])
            }
        }
    };
    let x = first(a, "range start")?;
    let step = match s {
        Some(v) => first(v, "range step")?,
        None => 1.0,
    };
    let y = first(b, "range end")?;
    let n = range_count(x, step, y);
    if n > index::MAX_ELEMENTS {
        return Err(ErrorKind::TooLarge {
            elements: n as f64,
            limit: index::MAX_ELEMENTS,
        }
        .into());
    }
    let data: Vec<f64> = (0..n).map(|k| range_element(x, step, y, n, k)).collect();
    let is_char = a.is_string() && b.is_string();
    let arr = Array::new(1, n, data);
    Ok(Value::from_array(if is_char {
        arr.with_class(NumClass::Char)
    } else {
        arr
    }))
}
