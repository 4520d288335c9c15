//! Builtins about values themselves: sizes, classes, predicates,
//! conversions, structs, cells, comparison, and calling functions
//! (`feval`, `cellfun`, `arrayfun`, `assert`).
//!
//! Owns: introspection and conversion. Builtins that call back into the
//! interpreter are marked `higher`.

use std::rc::Rc;

use super::super::array::{Array, NumClass};
use super::super::error::{invalid, type_error, ErrorKind, EvalResult};
use super::super::interp::{Ctx, Interp};
use super::super::value::{CellArray, Struct, Value};
use super::{higher, pure, Builtin, Outputs, VARIADIC};

pub const BUILTINS: &[Builtin] = &[
    pure(
        "size",
        1,
        2,
        "size(A): [rows cols]; size(A, d): size along d; [r, c] = size(A)",
        size,
    ),
    pure(
        "length",
        1,
        1,
        "length(A): the largest dimension (0 if empty)",
        |_, a, _| {
            let (r, c) = a[0].size();
            Ok(Value::Num(if r * c == 0 { 0.0 } else { r.max(c) as f64 }).into())
        },
    ),
    pure("numel", 1, 1, "numel(A): number of elements", |_, a, _| {
        Ok(Value::Num(a[0].numel() as f64).into())
    }),
    pure(
        "ndims",
        1,
        1,
        "ndims(A): number of dimensions (2)",
        |_, _, _| Ok(Value::Num(2.0).into()),
    ),
    pure(
        "isempty",
        1,
        1,
        "isempty(A): true when A has no elements",
        |_, a, _| Ok(Value::Bool(a[0].numel() == 0).into()),
    ),
    pure(
        "isscalar",
        1,
        1,
        "isscalar(A): true when A is 1-by-1",
        |_, a, _| Ok(Value::Bool(a[0].size() == (1, 1)).into()),
    ),
    pure(
        "isvector",
        1,
        1,
        "isvector(A): true when A is 1-by-n or n-by-1",
        |_, a, _| {
            let (r, c) = a[0].size();
            Ok(Value::Bool((r == 1 || c == 1) && r * c >= 1).into())
        },
    ),
    pure(
        "ismatrix",
        1,
        1,
        "ismatrix(A): true for 2-D arrays",
        |_, _, _| Ok(Value::Bool(true).into()),
    ),
    pure(
        "isrow",
        1,
        1,
        "isrow(A): true when A is 1-by-n",
        |_, a, _| Ok(Value::Bool(a[0].size().0 == 1).into()),
    ),
    pure(
        "iscolumn",
        1,
        1,
        "iscolumn(A): true when A is n-by-1",
        |_, a, _| Ok(Value::Bool(a[0].size().1 == 1).into()),
    ),
    pure(
        "isreal",
        1,
        1,
        "isreal(A): true when A has no imaginary part",
        |_, a, _| {
            Ok(Value::Bool(match &a[0] {
                Value::Complex(_) => false,
                Value::Array(x) => !x.is_complex(),
                _ => true,
            })
            .into())
        },
    ),
    pure(
        "isnumeric",
        1,
        1,
        "isnumeric(A): true for double arrays",
        |_, a, _| Ok(Value::Bool(a[0].class_name() == "double").into()),
    ),
    pure(
        "ischar",
        1,
        1,
        "ischar(A): true for char arrays",
        |_, a, _| Ok(Value::Bool(a[0].is_string()).into()),
    ),
    pure(
        "iscell",
        1,
        1,
        "iscell(A): true for cell arrays",
        |_, a, _| Ok(Value::Bool(matches!(a[0], Value::Cell(_))).into()),
    ),
    pure(
        "isstruct",
        1,
        1,
        "isstruct(A): true for structs",
        |_, a, _| Ok(Value::Bool(matches!(a[0], Value::Struct(_))).into()),
    ),
    pure(
        "islogical",
        1,
        1,
        "islogical(A): true for logical arrays",
        |_, a, _| Ok(Value::Bool(a[0].class_name() == "logical").into()),
    ),
    pure(
        "is_function_handle",
        1,
        1,
        "is_function_handle(f): true for function handles",
        |_, a, _| Ok(Value::Bool(matches!(a[0], Value::Func(_))).into()),
    ),
    pure("isnan", 1, 1, "isnan(A): true where A is NaN", |_, a, _| {
        predicate(&a[0], |re, im| re.is_nan() || im.is_nan())
    }),
    pure(
        "isinf",
        1,
        1,
        "isinf(A): true where A is infinite",
        |_, a, _| predicate(&a[0], |re, im| re.is_infinite() || im.is_infinite()),
    ),
    pure(
        "isfinite",
        1,
        1,
        "isfinite(A): true where A is finite",
        |_, a, _| predicate(&a[0], |re, im| re.is_finite() && im.is_finite()),
    ),
    pure(
        "class",
        1,
        1,
        "class(A): the class name ('double', 'char', ...)",
        |_, a, _| Ok(Value::str(a[0].class_name()).into()),
    ),
    pure(
        "isa",
        2,
        2,
        "isa(A, 'class'): whether A is of that class ('numeric', 'float' too)",
        isa,
    ),
    pure("logical", 1, 1, "logical(A): convert to logical", logical),
    pure("double", 1, 1, "double(A): convert to double", |_, a, _| {
        let arr = a[0].to_array()?.into_owned().with_class(NumClass::Double);
        Ok(Value::from_array(arr).into())
    }),
    pure(
        "char",
        1,
        VARIADIC,
        "char(A): convert numbers to characters",
        char_fn,
    ),
    pure(
        "isfield",
        2,
        2,
        "isfield(s, 'name'): whether struct s has that field",
        isfield,
    ),
    pure(
        "fieldnames",
        1,
        1,
        "fieldnames(s): the field names as a cell column",
        fieldnames,
    ),
    pure(
        "rmfield",
        2,
        2,
        "rmfield(s, 'name'): s without that field",
        rmfield,
    ),
    pure(
        "isequal",
        2,
        VARIADIC,
        "isequal(A, B, ...): whether all are equal in size and value",
        isequal,
    ),
    pure(
        "strcmp",
        2,
        2,
        "strcmp(a, b): whether two strings are equal",
        |_, a, _| {
            Ok(Value::Bool(
                a[0].is_string() == a[1].is_string()
                    && a[0].is_string()
                    && a[0].to_str("")? == a[1].to_str("")?
                    || a[0].numel() == 0
                        && a[1].numel() == 0
                        && a[0].is_string()
                        && a[1].is_string(),
            )
            .into())
        },
    ),
    pure(
        "strcmpi",
        2,
        2,
        "strcmpi(a, b): strcmp ignoring case",
        |_, a, _| {
            Ok(Value::Bool(
                a[0].is_string()
                    && a[1].is_string()
                    && a[0].to_str("")?.to_lowercase() == a[1].to_str("")?.to_lowercase(),
            )
            .into())
        },
    ),
    pure("upper", 1, 1, "upper(s): upper-case", |_, a, _| {
        Ok(Value::str(&a[0].to_str("upper")?.to_uppercase()).into())
    }),
    pure("lower", 1, 1, "lower(s): lower-case", |_, a, _| {
        Ok(Value::str(&a[0].to_str("lower")?.to_lowercase()).into())
    }),
    pure(
        "strtrim",
        1,
        1,
        "strtrim(s): without leading and trailing white space",
        |_, a, _| Ok(Value::str(a[0].to_str("strtrim")?.trim()).into()),
    ),
    pure(
        "strcat",
        1,
        VARIADIC,
        "strcat(a, b, ...): join strings",
        |_, a, _| {
            let mut s = String::new();
            for v in a {
                s.push_str(v.to_str("strcat")?.trim_end());
            }
            Ok(Value::str(&s).into())
        },
    ),
    pure(
        "num2cell",
        1,
        1,
        "num2cell(A): a cell array with one element of A per cell",
        num2cell,
    ),
    pure(
        "func2str",
        1,
        1,
        "func2str(f): the text of a function handle",
        |_, a, _| match &a[0] {
            Value::Func(f) => Ok(Value::str(&f.text()).into()),
            _ => Err(type_error("func2str: argument must be a function handle")),
        },
    ),
    pure(
        "isvarname",
        1,
        1,
        "isvarname(s): whether s is a valid variable name",
        |_, a, _| {
            let s = a[0].to_str("isvarname")?;
            let ok = s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
                && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            Ok(Value::Bool(ok).into())
        },
    ),
    higher(
        "feval",
        1,
        VARIADIC,
        "feval(f, args...): call a function handle or a function by name",
        feval,
    ),
    higher(
        "deal",
        1,
        VARIADIC,
        "[a, b] = deal(x, y): copy inputs to outputs",
        deal,
    ),
    higher(
        "cellfun",
        2,
        VARIADIC,
        "cellfun(f, c): apply f to each cell ('UniformOutput', false for a cell result)",
        cellfun,
    ),
    higher(
        "arrayfun",
        2,
        VARIADIC,
        "arrayfun(f, A): apply f to each element ('UniformOutput', false for a cell result)",
        arrayfun,
    ),
    higher(
        "assert",
        1,
        3,
        "assert(cond), assert(cond, message), assert(observed, expected, tol)",
        assert,
    ),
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
    higher(
        "exist",
        1,
        2,
        "exist('name'): 1 for a variable, 2 for a function, 5 for a builtin, 0 if unknown",
        exist,
    ),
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

fn size(_: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let (r, c) = args[0].size();
    if let Some(d) = args.get(1) {
        let d = d.to_usize("size: dimension")?;
        let n = match d {
            1 => r,
            2 => c,
            0 => return Err(invalid("size: requested dimension DIM (= 0) out of range")),
            _ => 1,
        };
        return Ok(Value::Num(n as f64).into());
    }
    if nargout <= 1 {
        return Ok(Value::row(vec![r as f64, c as f64]).into());
    }
    let mut outs = vec![Value::Num(r as f64), Value::Num(c as f64)];
    outs.resize(nargout, Value::Num(1.0));
    Ok(Outputs::Many(outs))
}

fn predicate(v: &Value, f: impl Fn(f64, f64) -> bool) -> EvalResult<Outputs> {
    let a = v.to_array()?;
    let data = (0..a.len()).map(|k| {
        let c = a.get_c(k);
        f(c.re, c.im)
    });
    Ok(Value::from_array(Array::logical(a.rows(), a.cols(), data.collect())).into())
}

fn isa(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let class = args[1].to_str("isa: class name")?;
    let actual = args[0].class_name();
    let yes = match class.as_str() {
        "numeric" | "float" => actual == "double",
        c => c == actual,
    };
    Ok(Value::Bool(yes).into())
}

fn logical(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let a = args[0].to_array()?;
    if a.re().iter().any(|v| v.is_nan()) {
        return Err(type_error(
            "logical: NaN can't be converted to logical value",
        ));
    }
    let data = (0..a.len()).map(|k| a.get_c(k).norm() != 0.0).collect();
    Ok(Value::from_array(Array::logical(a.rows(), a.cols(), data)).into())
}

fn char_fn(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    if args.len() == 1 {
        if let Value::Cell(c) = &args[0] {
            let strs: Vec<String> = c
                .data
                .iter()
                .map(|v| v.to_str("char"))
                .collect::<EvalResult<_>>()?;
            return Ok(char_rows(&strs).into());
        }
        let a = args[0].to_array()?.into_owned();
        return Ok(Value::from_array(a.with_class(NumClass::Char)).into());
    }
    let strs: Vec<String> = args
        .iter()
        .map(|v| v.to_str("char"))
        .collect::<EvalResult<_>>()?;
    Ok(char_rows(&strs).into())
}

/// Stack strings as rows of a char matrix, padded with spaces.
fn char_rows(strs: &[String]) -> Value {
    let width = strs.iter().map(|s| s.chars().count()).max().unwrap_or(0);
    let rows = strs.len();
    let mut data = vec![32.0; rows * width];
    for (r, s) in strs.iter().enumerate() {
        for (c, ch) in s.chars().enumerate() {
            data[c * rows + r] = ch as u32 as f64;
        }
    }
    Value::from_array(Array::new(rows, width, data).with_class(NumClass::Char))
}

fn isfield(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let Value::Struct(s) = &args[0] else {
        return Ok(Value::Bool(false).into());
    };
    match &args[1] {
        Value::Cell(c) => {
            let data = c
                .data
                .iter()
                .map(|v| v.to_str("").is_ok_and(|n| s.get(&n).is_some()))
                .collect();
            Ok(Value::from_array(Array::logical(c.rows, c.cols, data)).into())
        }
        v => Ok(Value::Bool(v.to_str("").is_ok_and(|n| s.get(&n).is_some())).into()),
    }
}

fn fieldnames(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let Value::Struct(s) = &args[0] else {
        return Err(type_error("fieldnames: Invalid input argument"));
    };
    let data: Vec<Value> = s.fields().map(|(n, _)| Value::str(n)).collect();
    Ok(Value::Cell(Rc::new(CellArray {
        rows: data.len(),
        cols: 1,
        data,
    }))
    .into())
}

fn rmfield(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let Value::Struct(s) = &args[0] else {
        return Err(type_error("rmfield: first argument must be a struct"));
    };
    let name = args[1].to_str("rmfield: field name")?;
    let mut s: Struct = (**s).clone();
    if s.remove(&name).is_none() {
        return Err(invalid(format!(
            "rmfield: structure does not contain remove field {name}"
        )));
    }
    Ok(Value::Struct(Rc::new(s)).into())
}

/// Structural equality as `isequal` sees it (class of numbers ignored).
pub fn values_equal(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Cell(x), Value::Cell(y)) => {
            x.rows == y.rows
                && x.cols == y.cols
                && x.data.iter().zip(&y.data).all(|(p, q)| values_equal(p, q))
        }
        (Value::Struct(x), Value::Struct(y)) => {
            x.len() == y.len()
                && x.fields()
                    .all(|(n, v)| y.get(n).is_some_and(|w| values_equal(v, w)))
        }
        (Value::Func(x), Value::Func(y)) => Rc::ptr_eq(x, y),
        _ => match (a.to_array(), b.to_array()) {
            (Ok(x), Ok(y)) => {
                x.rows() == y.rows()
                    && x.cols() == y.cols()
                    && (0..x.len()).all(|k| x.get_c(k) == y.get_c(k))
            }
            _ => false,
        },
    }
}

fn isequal(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    Ok(Value::Bool(args.windows(2).all(|w| values_equal(&w[0], &w[1]))).into())
}

fn num2cell(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let (r, c) = args[0].size();
    let data = match &args[0] {
        Value::Cell(cell) => cell
            .data
            .iter()
            .map(|v| {
                Value::Cell(Rc::new(CellArray {
                    rows: 1,
                    cols: 1,
                    data: vec![v.clone()],
                }))
            })
            .collect(),
        v => {
            let a = v.to_array()?;
            (0..a.len())
                .map(|k| {
                    let sub = super::super::index::Sub::List {
                        at: vec![k],
                        shape: (1, 1),
                        mask: false,
                    };
                    super::super::index::index(v, &[sub])
                })
                .collect::<EvalResult<Vec<_>>>()?
        }
    };
    Ok(Value::Cell(Rc::new(CellArray {
        rows: r,
        cols: c,
        data,
    }))
    .into())
}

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

fn assert(it: &mut Interp, args: Vec<Value>, _: usize) -> EvalResult<Outputs> {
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
                let _ = it;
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
