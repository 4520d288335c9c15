//! Builtins that call back into the interpreter: `feval`, `deal`,
//! `cellfun`, `arrayfun`, `assert`, `nargin`, `nargout`, `exist`.
//!
//! Owns: calling functions on values and MATLAB's `UniformOutput`
//! convention.

use std::rc::Rc;

use super::super::array::{Array, NumClass};
use super::super::error::{invalid, type_error, ErrorKind, EvalResult};
use super::super::interp::Interp;
use super::super::value::{CellArray, Value};
use super::types::values_equal;
use super::{higher, Builtin, Outputs, VARIADIC};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    higher("feval", 1, VARIADIC, "feval(f, args...): call a function handle or a function by name", feval),
    higher("deal", 1, VARIADIC, "[a, b] = deal(x, y): copy inputs to outputs", deal),
    higher("cellfun", 2, VARIADIC, "cellfun(f, c): apply f to each cell ('UniformOutput', false for a cell result)", cellfun),
    higher("arrayfun", 2, VARIADIC, "arrayfun(f, A): apply f to each element ('UniformOutput', false for a cell result)", arrayfun),
    higher("assert", 1, 3, "assert(cond), assert(cond, message), assert(observed, expected, tol)", assert),
    higher(
        "nargin",
        0,
        1,
        "nargin: number of arguments the current function was called with",
        |it, _, _| {
            it.nargin()
                .map(|n| Value::Num(n as f64).into())
                .ok_or_else(|| invalid("'nargin' is only valid inside a function"))
        },
    ),
    higher(
        "nargout",
        0,
        1,
        "nargout: number of outputs the current function was asked for",
        |it, _, _| {
            it.nargout()
                .map(|n| Value::Num(n as f64).into())
                .ok_or_else(|| invalid("'nargout' is only valid inside a function"))
        },
    ),
    higher("exist", 1, 2, "exist('name'): 1 for a variable, 2 for a function, 5 for a builtin, 0 if unknown", exist),
    higher(
        "isvariable",
        1,
        1,
        "isvariable('name'): whether the workspace has that variable",
        |it, a, _| {
            let name = a[0].to_str("isvariable")?;
            Ok(Value::Bool(it.variable(&name).is_some()).into())
        },
    ),
];

fn feval(it: &mut Interp, mut args: Vec<Value>, nargout: usize) -> EvalResult<Outputs> {
    let f = args.remove(0);
    it.call_value(&f, args, nargout)
}

fn deal(_: &mut Interp, args: Vec<Value>, nargout: usize) -> EvalResult<Outputs> {
    let n = nargout.max(1);
    if args.len() == 1 {
        return Ok(Outputs::Many(vec![args[0].clone(); n]));
    }
    if args.len() != n {
        return Err(invalid("deal: nargin > 1 and nargin != nargout"));
    }
    Ok(Outputs::Many(args))
}

/// Split trailing `'UniformOutput', false` / `'ErrorHandler'` options.
fn uniform_option(args: &mut Vec<Value>) -> EvalResult<bool> {
    let mut uniform = true;
    if args.len() >= 2 {
        let k = args.len() - 2;
        if args[k].is_string() && args[k].to_str("")?.eq_ignore_ascii_case("UniformOutput") {
            uniform = args[k + 1].is_true()?;
            args.truncate(k);
        }
    }
    Ok(uniform)
}

fn collect_uniform(
    results: Vec<Vec<Value>>,
    rows: usize,
    cols: usize,
    uniform: bool,
    nout: usize,
    name: &str,
) -> EvalResult<Outputs> {
    let mut outs = Vec::with_capacity(nout);
    for o in 0..nout {
        let column: Vec<Value> = results
            .iter()
            .map(|r| r.get(o).cloned().unwrap_or_else(Value::empty))
            .collect();
        if uniform {
            let mut data = Vec::with_capacity(column.len());
            let mut class = NumClass::Double;
            for v in &column {
                if v.numel() != 1 || !v.is_numeric_like() {
                    return Err(invalid(format!(
                        "{name}: all values must be scalars when UniformOutput = true; use the 'UniformOutput', false options"
                    )));
                }
                let a = v.to_array()?;
                if a.class() == NumClass::Logical {
                    class = NumClass::Logical;
                }
                data.push(a.re()[0]);
            }
            let arr = Array::new(rows, cols, data);
            outs.push(Value::from_array(
                if class == NumClass::Logical && column.iter().all(|v| v.class_name() == "logical")
                {
                    arr.with_class(NumClass::Logical)
                } else {
                    arr
                },
            ));
        } else {
            outs.push(Value::Cell(Rc::new(CellArray {
                rows,
                cols,
                data: column,
            })));
        }
    }
    Ok(if outs.len() == 1 {
        Outputs::One(outs.remove(0))
    } else {
        Outputs::Many(outs)
    })
}

fn cellfun(it: &mut Interp, mut args: Vec<Value>, nargout: usize) -> EvalResult<Outputs> {
    let uniform = uniform_option(&mut args)?;
    let f = args.remove(0);
    let f = if f.is_string() {
        let name = f.to_str("")?;
        match name.as_str() {
            "isempty" | "length" | "numel" | "isclass" | "ndims" => f,
            _ => f,
        }
    } else {
        f
    };
    let cells: Vec<Rc<CellArray>> = args
        .iter()
        .map(|a| match a {
            Value::Cell(c) => Ok(c.clone()),
            _ => Err(type_error("cellfun: C must be a cell array")),
        })
        .collect::<EvalResult<_>>()?;
    let Some(first) = cells.first() else {
        return Err(ErrorKind::NotEnoughInputs.into());
    };
    let (rows, cols) = (first.rows, first.cols);
    if cells.iter().any(|c| c.rows != rows || c.cols != cols) {
        return Err(invalid(
            "cellfun: all the input arguments must have the same size and shape",
        ));
    }
    let nout = nargout.max(1);
    let mut results = Vec::with_capacity(rows * cols);
    for k in 0..rows * cols {
        let argv = cells.iter().map(|c| c.data[k].clone()).collect();
        results.push(it.call_value(&f, argv, nout)?.into_vec());
    }
    collect_uniform(results, rows, cols, uniform, nout, "cellfun")
}

fn arrayfun(it: &mut Interp, mut args: Vec<Value>, nargout: usize) -> EvalResult<Outputs> {
    let uniform = uniform_option(&mut args)?;
    let f = args.remove(0);
    let Some(first) = args.first() else {
        return Err(ErrorKind::NotEnoughInputs.into());
    };
    let (rows, cols) = first.size();
    if args.iter().any(|a| a.size() != (rows, cols)) {
        return Err(invalid(
            "arrayfun: all the input arguments must have the same size and shape",
        ));
    }
    let nout = nargout.max(1);
    let mut results = Vec::with_capacity(rows * cols);
    for k in 0..rows * cols {
        let sub = super::super::index::Sub::List {
            at: vec![k],
            shape: (1, 1),
            mask: false,
        };
        let argv = args
            .iter()
            .map(|a| match a {
                Value::Cell(c) => Ok(Value::Cell(Rc::new(CellArray {
                    rows: 1,
                    cols: 1,
                    data: vec![c.data[k].clone()],
                }))),
                _ => super::super::index::index(a, std::slice::from_ref(&sub)),
            })
            .collect::<EvalResult<Vec<_>>>()?;
        results.push(it.call_value(&f, argv, nout)?.into_vec());
    }
    collect_uniform(results, rows, cols, uniform, nout, "arrayfun")
}

fn assert(_: &mut Interp, args: Vec<Value>, _: usize) -> EvalResult<Outputs> {
    let fail = |message: String| -> EvalResult<Outputs> {
        Err(ErrorKind::User {
            identifier: "odelab:assert".into(),
            message,
        }
        .into())
    };
    match args.len() {
        1 => {
            if args[0].is_true()? {
                Ok(Outputs::None)
            } else {
                fail("assert (cond) failed".into())
            }
        }
        2 if args[1].is_string() => {
            if args[0].is_true()? {
                Ok(Outputs::None)
            } else {
                fail(args[1].to_str("assert: message")?)
            }
        }
        _ => {
            let (obs, exp) = (&args[0], &args[1]);
            let tol = match args.get(2) {
                Some(t) => t.to_f64("assert: tolerance")?,
                None => 0.0,
            };
            if tol == 0.0 {
                if values_equal(obs, exp) {
                    return Ok(Outputs::None);
                }
                return fail("ASSERT errors for: assert (cond,expected,tol)\n\n  Observed and expected values differ".into());
            }
            let (a, b) = (obs.to_array()?, exp.to_array()?);
            let (a_len, b_len) = (a.len(), b.len());
            if a_len != b_len && b_len != 1 {
                return fail(format!(
                    "ASSERT errors: dimensions don't match: observed {}x{}, expected {}x{}",
                    a.rows(),
                    a.cols(),
                    b.rows(),
                    b.cols()
                ));
            }
            for k in 0..a_len {
                let x = a.get_c(k);
                let y = b.get_c(if b_len == 1 { 0 } else { k });
                let err = (x - y).norm();
                // A negative tolerance is relative, as in Octave.
                let limit = if tol < 0.0 { tol.abs() * y.norm() } else { tol };
                if err > limit
                    || err.is_nan() != (x.re.is_nan() && y.re.is_nan())
                        && !(x.re.is_nan() && y.re.is_nan())
                {
                    return fail(format!(
                        "ASSERT errors: observed {} but expected {} (error {:.3e} exceeds tolerance {:.3e}) at element {}",
                        super::super::display::format_real_scalar(x.re, super::super::display::Format::Long),
                        super::super::display::format_real_scalar(y.re, super::super::display::Format::Long),
                        err,
                        limit,
                        k + 1
                    ));
                }
            }
            Ok(Outputs::None)
        }
    }
}

fn exist(it: &mut Interp, args: Vec<Value>, _: usize) -> EvalResult<Outputs> {
    let name = args[0].to_str("exist: name")?;
    let code = if it.variable(&name).is_some() {
        1.0
    } else if it.function_names().contains(&name) {
        2.0
    } else if super::lookup(&name).is_some() {
        5.0
    } else {
        0.0
    };
    Ok(Value::Num(code).into())
}
