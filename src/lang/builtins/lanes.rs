//! Lanes: the one-dimensional slices of an array along a dimension, and
//! MATLAB's rule for the default dimension (the first whose size is not 1).
//!
//! Owns: the shared machinery of reductions (`reduce`) and statistics
//! (`stats`), so both agree on dimensions, `'all'` and empty inputs.

use std::borrow::Cow;

use super::super::array::Array;
use super::super::error::{invalid, type_error, EvalResult};
use super::super::value::Value;
use super::Outputs;

/// The one-dimensional slices ("lanes") of a rows × cols array along `dim`.
/// Lane `k` of the result is element `k` of the reduced array, for every
/// dimension, so reductions can fill their output in order.
#[derive(Clone, Copy)]
pub(super) struct Lanes {
    rows: usize,
    cols: usize,
    pub(super) dim: usize,
}

impl Lanes {
    pub(super) fn new(rows: usize, cols: usize, dim: usize) -> Lanes {
        Lanes { rows, cols, dim }
    }

    pub(super) fn count(self) -> usize {
        match self.dim {
            1 => self.cols,
            2 => self.rows,
            _ => self.rows * self.cols,
        }
    }

    pub(super) fn len(self) -> usize {
        match self.dim {
            1 => self.rows,
            2 => self.cols,
            _ => 1,
        }
    }

    /// Column-major index of element `i` of lane `k`.
    pub(super) fn at(self, k: usize, i: usize) -> usize {
        match self.dim {
            1 => k * self.rows + i,
            2 => i * self.rows + k,
            _ => k,
        }
    }

    /// The shape with this lane's length replaced by `n`.
    pub(super) fn shape(self, n: usize) -> (usize, usize) {
        match self.dim {
            1 => (n, self.cols),
            2 => (self.rows, n),
            _ => (self.rows, self.cols),
        }
    }

    pub(super) fn iter<T: Copy>(self, data: &[T], k: usize) -> impl Iterator<Item = T> + '_ {
        (0..self.len()).map(move |i| data[self.at(k, i)])
    }
}

/// MATLAB's default dimension: the first whose size is not 1.
pub(super) fn default_dim(a: &Array) -> usize {
    if a.rows() != 1 || a.cols() == 1 {
        1
    } else {
        2
    }
}

/// A dimension argument: a positive integer.
pub(super) fn dim_value(v: &Value, func: &str) -> EvalResult<usize> {
    let d = v.to_f64(&format!("{func}: dimension"))?;
    if d >= 1.0 && d.fract() == 0.0 && d.is_finite() {
        Ok(d as usize)
    } else {
        Err(invalid(format!(
            "{func}: dimension must be a positive integer scalar"
        )))
    }
}

/// The lanes a reduction runs along: `dim`, `'all'`, or the default. With
/// `empty_to_scalar`, a 0×0 input reduces to one value (`sum([]) == 0`).
pub(super) fn reduction_lanes(
    a: &Array,
    dim: Option<&Value>,
    func: &str,
    empty_to_scalar: bool,
) -> EvalResult<Lanes> {
    match dim {
        Some(v) if v.is_string() => {
            let s = v.to_str(func)?;
            if s.eq_ignore_ascii_case("all") {
                // Column-major data read as one column is every element.
                Ok(Lanes::new(a.len(), 1, 1))
            } else {
                Err(invalid(format!("{func}: unknown option '{s}'")))
            }
        }
        Some(v) => Ok(Lanes::new(a.rows(), a.cols(), dim_value(v, func)?)),
        None if empty_to_scalar && a.rows() == 0 && a.cols() == 0 => Ok(Lanes::new(0, 1, 1)),
        None => Ok(Lanes::new(a.rows(), a.cols(), default_dim(a))),
    }
}

/// The argument as an array, or an error naming the function.
pub(super) fn numeric<'a>(v: &'a Value, func: &str) -> EvalResult<Cow<'a, Array>> {
    v.to_array().map_err(|_| {
        type_error(format!(
            "{func}: argument must be numeric, not {}",
            v.class_name()
        ))
    })
}

pub(super) fn make(rows: usize, cols: usize, re: Vec<f64>, im: Option<Vec<f64>>) -> Array {
    match im {
        Some(im) => Array::complex(rows, cols, re, im),
        None => Array::new(rows, cols, re),
    }
}

pub(super) fn one(a: Array) -> EvalResult<Outputs> {
    Ok(Outputs::One(Value::from_array(a)))
}
