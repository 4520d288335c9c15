//! Concatenation: `[a b; c d]` and `{a, b}`, as `horzcat`/`vertcat` do.
//!
//! Owns: the size rules (empty `[]` operands are skipped, rows must agree
//! in height, stacked rows in width), class rules (char wins over numbers,
//! logical stays logical only with logical), and cell concatenation. It
//! must not know about syntax.

use std::rc::Rc;

use super::array::{Array, NumClass};
use super::error::{type_error, ErrorKind, EvalResult};
use super::value::{CellArray, Value};

/// Concatenate rows of values into one matrix (`[...]`).
pub fn concat(rows: Vec<Vec<Value>>) -> EvalResult<Value> {
    if rows.iter().flatten().any(|v| matches!(v, Value::Cell(_))) {
        let cells: Vec<Vec<Value>> = rows
            .into_iter()
            .map(|r| {
                r.into_iter()
                    .map(|v| match v {
                        Value::Cell(_) => v,
                        other => Value::Cell(Rc::new(CellArray {
                            rows: 1,
                            cols: 1,
                            data: vec![other],
                        })),
                    })
                    .collect()
            })
            .collect();
        return concat_cells(cells);
    }
    if let [row] = rows.as_slice() {
        if let [single] = row.as_slice() {
            return Ok(single.clone());
        }
    }
    if rows.iter().flatten().any(|v| matches!(v, Value::Sym(_))) {
        return super::symbolic::concat(rows);
    }
    let mut stacked = Vec::with_capacity(rows.len());
    for row in rows {
        let mut arrays = Vec::with_capacity(row.len());
        for v in &row {
            match v {
                Value::Struct(_) | Value::Func(_) => {
                    if row.len() == 1 {
                        arrays.push(None);
                        continue;
                    }
                    return Err(type_error(format!(
                        "Concatenation of {} values is not supported.",
                        v.class_name()
                    )));
                }
                _ => arrays.push(Some(v.to_array()?.into_owned())),
            }
        }
        if arrays.iter().any(|a| a.is_none()) {
            if let [Some(_)] | [] = arrays.as_slice() {
            } else {
                return Ok(row.into_iter().next().unwrap_or_else(Value::empty));
            }
        }
        let arrays: Vec<Array> = arrays.into_iter().flatten().collect();
        stacked.push(horzcat(&arrays)?);
    }
    Ok(Value::from_array(vertcat(&stacked)?))
}

fn result_class(parts: &[&Array]) -> NumClass {
    if parts.iter().any(|a| a.class() == NumClass::Char) {
        NumClass::Char
    } else if !parts.is_empty() && parts.iter().all(|a| a.class() == NumClass::Logical) {
        NumClass::Logical
    } else {
        NumClass::Double
    }
}

/// `[a, b, ...]`.
pub fn horzcat(parts: &[Array]) -> EvalResult<Array> {
    let kept: Vec<&Array> = parts
        .iter()
        .filter(|a| !(a.rows() == 0 && a.cols() == 0))
        .collect();
    let class = result_class(&parts.iter().collect::<Vec<_>>());
    let Some(first) = kept.first() else {
        return Ok(Array::empty().with_class(class));
    };
    let rows = first.rows();
    if kept.iter().any(|a| a.rows() != rows) {
        return Err(ErrorKind::ConcatMismatch.into());
    }
    let cols = kept.iter().fold(0usize, |n, a| n.saturating_add(a.cols()));
    // `s = [s s]` in a loop doubles: refused at the element limit, before
    // the allocation that would fail.
    super::index::check_size((rows, cols))?;
    let mut re = Vec::with_capacity(rows * cols);
    for a in &kept {
        re.extend_from_slice(a.re());
    }
    let out = if kept.iter().any(|a| a.is_complex()) {
        let mut im = Vec::with_capacity(rows * cols);
        for a in &kept {
            match a.im() {
                Some(v) => im.extend_from_slice(v),
                None => im.extend(std::iter::repeat_n(0.0, a.len())),
            }
        }
        Array::complex(rows, cols, re, im)
    } else {
        Array::new(rows, cols, re)
    };
    Ok(out.with_class(class))
}

/// `[a; b; ...]`: the transpose of the side-by-side transposes.
pub fn vertcat(parts: &[Array]) -> EvalResult<Array> {
    if let [single] = parts {
        return Ok(single.clone());
    }
    let turned: Vec<Array> = parts.iter().map(|a| a.transpose(false)).collect();
    Ok(horzcat(&turned)?.transpose(false))
}

fn concat_cells(rows: Vec<Vec<Value>>) -> EvalResult<Value> {
    let mut row_cells = Vec::new();
    for row in rows {
        let parts: Vec<Rc<CellArray>> = row
            .into_iter()
            .filter_map(|v| match v {
                Value::Cell(c) if !c.data.is_empty() => Some(c),
                _ => None,
            })
            .collect();
        if parts.is_empty() {
            continue;
        }
        let r = parts[0].rows;
        if parts.iter().any(|p| p.rows != r) {
            return Err(ErrorKind::ConcatMismatch.into());
        }
        let cols = parts.iter().fold(0usize, |n, p| n.saturating_add(p.cols));
        super::index::check_size((r, cols))?;
        let mut data = Vec::with_capacity(r * cols);
        for p in &parts {
            data.extend(p.data.iter().cloned());
        }
        row_cells.push(CellArray {
            rows: r,
            cols,
            data,
        });
    }
    Ok(Value::Cell(Rc::new(stack_cells(row_cells)?)))
}

fn stack_cells(rows: Vec<CellArray>) -> EvalResult<CellArray> {
    let Some(first) = rows.first() else {
        return Ok(CellArray::default());
    };
    let cols = first.cols;
    if rows.iter().any(|r| r.cols != cols) {
        return Err(ErrorKind::ConcatMismatch.into());
    }
    let total = rows.iter().fold(0usize, |n, r| n.saturating_add(r.rows));
    super::index::check_size((total, cols))?;
    let mut data = Vec::with_capacity(total * cols);
    for c in 0..cols {
        for r in &rows {
            data.extend(r.data[c * r.rows..(c + 1) * r.rows].iter().cloned());
        }
    }
    Ok(CellArray {
        rows: total,
        cols,
        data,
    })
}

/// `{a, b; c, d}`: each element becomes one cell, so cells nest
/// (`{1, {2}}` holds a cell), as in MATLAB and Octave.
pub fn cell_literal(rows: Vec<Vec<Value>>) -> EvalResult<Value> {
    let row_cells: Vec<CellArray> = rows
        .into_iter()
        .filter(|r| !r.is_empty())
        .map(|r| CellArray {
            rows: 1,
            cols: r.len(),
            data: r,
        })
        .collect();
    Ok(Value::Cell(Rc::new(stack_cells(row_cells)?)))
}
