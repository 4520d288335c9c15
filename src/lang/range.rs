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
    // Saturating: `0:1e-20:1` has 1e20 + 1 elements, past usize, and a
    // wrapped count of 0 gave an empty range instead of the size error.
    ((q + tol).floor() as usize).saturating_add(1)
}

/// The last element of a non-empty range, as Octave computes it
/// (`Range.cc`): `a + (n-1)*s`, clipped to `b` when rounding carried it
/// past `b` (so `0:0.1:0.3` ends at 0.3), and rounded when `a` and `s` are
/// integers (so `2:1/1e-5` ends at 100000, not 99999.999999999985).
pub(super) fn range_last(a: f64, s: f64, b: f64, n: usize) -> f64 {
    if n <= 1 {
        return a;
    }
    let mut last = a + (n - 1) as f64 * s;
    if (s > 0.0 && last >= b) || (s < 0.0 && last <= b) {
        last = b;
    }
    if a.round() == a && s.round() == s {
        last = last.round();
    }
    last
}

/// Element `k` of a range of `n` elements: `a + k*s`, and the last one
/// from `range_last`.
pub fn range_element(a: f64, s: f64, b: f64, n: usize, k: usize) -> f64 {
    if k + 1 == n {
        range_last(a, s, b, n)
    } else {
        a + k as f64 * s
    }
}

pub(super) fn make_range(a: &Value, s: Option<&Value>, b: &Value) -> EvalResult<Value> {
    // MATLAB uses the first element of a non-scalar bound.
    let first = |v: &Value| -> EvalResult<f64> {
        match v {
            Value::Num(x) => Ok(*x),
            _ => {
                let arr = v.to_array()?;
                Ok(arr.re().first().copied().unwrap_or(f64::NAN))
            }
        }
    };
    let x = first(a)?;
    let step = match s {
        Some(v) => first(v)?,
        None => 1.0,
    };
    let y = first(b)?;
    let n = range_count(x, step, y);
    if n > index::max_elements() {
        return Err(ErrorKind::TooLarge {
            // As a float, the count past usize is still right.
            elements: ((y - x) / step).floor() + 1.0,
            limit: index::max_elements(),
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
