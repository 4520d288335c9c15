//! Text builtins on char arrays and cell arrays of strings: `strcmp`,
//! `strcmpi`, `upper`, `lower`, `strtrim`, `strcat`, `strsplit`,
//! `strjoin`, `blanks`, `isspace` (searching is in `search`).
//!
//! Owns: MATLAB's cellstr conventions. A cell argument makes the result
//! element-wise over the cell (same shape; a 1×1 cell pairs with any
//! shape), a char argument counts as one string, and results that are
//! strings are 1×n rows (1×0 when empty), as MATLAB returns them.

use std::rc::Rc;

use super::super::array::{Array, NumClass};
use super::super::error::{invalid, type_error, EvalResult};
use super::super::index::check_size;
use super::super::interp::Ctx;
use super::super::value::{CellArray, Value};
use super::{pure, Builtin, Outputs, VARIADIC};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("strcmp", 2, 2, "strcmp(a, b): whether two strings are equal (same size and characters); element-wise when either is a cell", |_, a, _| compare(a, "strcmp", false)),
    pure("strcmpi", 2, 2, "strcmpi(a, b): strcmp ignoring case", |_, a, _| compare(a, "strcmpi", true)),
    pure("upper", 1, 1, "upper(s): upper-case (of each string, for a cell)", |_, a, _| Ok(change_case(&a[0], true).into())),
    pure("lower", 1, 1, "lower(s): lower-case (of each string, for a cell)", |_, a, _| Ok(change_case(&a[0], false).into())),
    pure("strtrim", 1, 1, "strtrim(s): without leading and trailing white space (of each string, for a cell)", strtrim),
    pure("strcat", 1, VARIADIC, "strcat(a, b, ...): strings side by side, trailing white space of char arguments dropped; a cell if any argument is one", strcat),
    pure("strsplit", 1, 4, "strsplit(s, delim), [c, matches] = strsplit(...): pieces between delimiters (white space by default) as a 1-by-n cell; 'CollapseDelimiters', false keeps empty pieces", strsplit),
    pure("strjoin", 1, 2, "strjoin(c, delim): the strings of cell c joined by delim (' ' by default; escapes like \\n allowed)", strjoin),
    pure("blanks", 1, 1, "blanks(n): a string of n spaces", blanks),
    pure("isspace", 1, 1, "isspace(s): true where s has a white-space character", isspace),
];

// ---------------------------------------------------------------- helpers

/// A 1×n char row (1×0 when empty, as MATLAB's string functions return).
pub(super) fn char_row(chars: &[char]) -> Value {
    let codes: Vec<f64> = chars.iter().map(|&c| f64::from(u32::from(c))).collect();
    Value::from_array(Array::new(1, codes.len(), codes).with_class(NumClass::Char))
}

/// A rows × cols cell array.
pub(super) fn new_cell(rows: usize, cols: usize, data: Vec<Value>) -> Value {
    Value::Cell(Rc::new(CellArray { rows, cols, data }))
}

fn to_char(code: f64) -> char {
    char::from_u32(code as u32).unwrap_or('\u{fffd}')
}

/// The characters of a char row vector (`[]` counts as ''), or None.
pub(super) fn row_chars(v: &Value) -> Option<Vec<char>> {
    match v {
        Value::Array(a) if a.class() == NumClass::Char && a.rows() <= 1 => {
            Some(a.re().iter().map(|&x| to_char(x)).collect())
        }
        Value::Array(a) if a.is_empty() => Some(Vec::new()),
        _ => None,
    }
}

/// [`row_chars`], or an error naming the function and the argument.
pub(super) fn row_text(v: &Value, func: &str, what: &str) -> EvalResult<Vec<char>> {
    row_chars(v).ok_or_else(|| {
        type_error(format!(
            "{func}: {what} must be a string (a char row vector), not a {}",
            describe(v)
        ))
    })
}

fn describe(v: &Value) -> String {
    let (r, c) = v.size();
    format!("{r}x{c} {}", v.class_name())
}

/// MATLAB's white space (`isspace`): space, \t, \n, \v, \f, \r.
pub(super) fn is_space_code(code: f64) -> bool {
    code == 32.0 || (9.0..=13.0).contains(&code)
}

/// `f` on a value, or on each element of a cell (a cell of the same shape).
pub(super) fn per_string(v: &Value, f: &dyn Fn(&Value) -> EvalResult<Value>) -> EvalResult<Value> {
    match v {
        Value::Cell(c) => {
            let data = c.data.iter().map(f).collect::<EvalResult<Vec<_>>>()?;
            Ok(new_cell(c.rows, c.cols, data))
        }
        other => f(other),
    }
}

/// The backslash escapes MATLAB expands in delimiters (`strsplit`,
/// `strjoin`): \n \t \r \f \v \a \b \0 and \\.
pub(super) fn expand_escapes(s: &[char]) -> Vec<char> {
    let mut out = Vec::with_capacity(s.len());
    let mut it = s.iter().copied().peekable();
    while let Some(c) = it.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        let e = match it.peek() {
            Some('n') => '\n',
            Some('t') => '\t',
            Some('r') => '\r',
            Some('f') => '\u{c}',
            Some('v') => '\u{b}',
            Some('a') => '\u{7}',
            Some('b') => '\u{8}',
            Some('0') => '\0',
            Some('\\') => '\\',
            _ => {
                out.push('\\');
                continue;
            }
        };
        it.next();
        out.push(e);
    }
    out
}

// ------------------------------------------------------------- comparison

fn fold(code: f64, ignore_case: bool) -> f64 {
    if !ignore_case {
        return code;
    }
    let c = to_char(code);
    let mut low = c.to_lowercase();
    match (low.next(), low.next()) {
        (Some(l), None) => f64::from(u32::from(l)),
        _ => code,
    }
}

/// MATLAB's equality of two strings: both char, same size and characters
/// (any two empty strings are equal); anything else is simply false.
fn same_text(a: &Value, b: &Value, ignore_case: bool) -> bool {
    let (Value::Array(x), Value::Array(y)) = (a, b) else {
        return false;
    };
    if x.class() != NumClass::Char || y.class() != NumClass::Char {
        return false;
    }
    if x.is_empty() && y.is_empty() {
        return true;
    }
    x.rows() == y.rows()
        && x.cols() == y.cols()
        && x.re()
            .iter()
            .zip(y.re())
            .all(|(&p, &q)| fold(p, ignore_case) == fold(q, ignore_case))
}

fn compare(args: &[Value], func: &str, ignore_case: bool) -> EvalResult<Outputs> {
    let eq = |x: &Value, y: &Value| same_text(x, y, ignore_case);
    let logical = |rows: usize, cols: usize, data: Vec<bool>| -> EvalResult<Outputs> {
        Ok(Value::from_array(Array::logical(rows, cols, data)).into())
    };
    match (&args[0], &args[1]) {
        (Value::Cell(x), Value::Cell(y)) => {
            // A 1×1 cell pairs with every element of the other.
            if x.data.len() == 1 {
                let data = y.data.iter().map(|v| eq(&x.data[0], v)).collect();
                logical(y.rows, y.cols, data)
            } else if y.data.len() == 1 || (x.rows, x.cols) == (y.rows, y.cols) {
                let pick = |k: usize| &y.data[if y.data.len() == 1 { 0 } else { k }];
                let data = x
                    .data
                    .iter()
                    .enumerate()
                    .map(|(k, v)| eq(v, pick(k)))
                    .collect();
                logical(x.rows, x.cols, data)
            } else {
                Err(invalid(format!(
                    "{func}: cell arrays must be the same size or either one 1x1 ({}x{} and {}x{})",
                    x.rows, x.cols, y.rows, y.cols
                )))
            }
        }
        (Value::Cell(c), s) | (s, Value::Cell(c)) => {
            logical(c.rows, c.cols, c.data.iter().map(|v| eq(v, s)).collect())
        }
        (a, b) => Ok(Value::Bool(eq(a, b)).into()),
    }
}

// ------------------------------------------------------ case and trimming

/// upper/lower of a char array (shape kept) or of each string of a cell.
/// Other values come back unchanged (`upper(5)` is 5, as in MATLAB).
fn change_case(v: &Value, upper: bool) -> Value {
    match v {
        Value::Array(a) if a.class() == NumClass::Char => {
            let mut out = (**a).clone();
            for x in out.re_mut().iter_mut() {
                let c = to_char(*x);
                let mut mapped: Box<dyn Iterator<Item = char>> = if upper {
                    Box::new(c.to_uppercase())
                } else {
                    Box::new(c.to_lowercase())
                };
                // Only one-to-one mappings: a char array keeps its size.
                if let (Some(m), None) = (mapped.next(), mapped.next()) {
                    *x = f64::from(u32::from(m));
                }
            }
            Value::Array(Rc::new(out))
        }
        Value::Cell(c) => new_cell(
            c.rows,
            c.cols,
            c.data.iter().map(|e| change_case(e, upper)).collect(),
        ),
        other => other.clone(),
    }
}

/// Columns `from..to` of a char array.
fn char_columns(a: &Array, from: usize, to: usize) -> Value {
    let r = a.rows();
    let data = a.re()[from * r..to * r].to_vec();
    Value::from_array(Array::new(r, to - from, data).with_class(NumClass::Char))
}

/// Whether column `j` of a char array is all white space (or NUL).
fn blank_column(a: &Array, j: usize) -> bool {
    (0..a.rows()).all(|i| {
        let x = a.at(i, j);
        is_space_code(x) || x == 0.0
    })
}

fn strtrim(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let trim = |v: &Value| -> EvalResult<Value> {
        match v {
            Value::Array(a) if a.class() == NumClass::Char => {
                // A char matrix loses the columns that are blank in every row.
                let mut from = 0;
                let mut to = a.cols();
                while from < to && blank_column(a, from) {
                    from += 1;
                }
                while to > from && blank_column(a, to - 1) {
                    to -= 1;
                }
                Ok(char_columns(a, from, to))
            }
            Value::Array(a) if a.is_empty() => Ok(v.clone()),
            other => Err(type_error(format!(
                "strtrim: S must be a string or a cell array of strings, not a {}",
                describe(other)
            ))),
        }
    };
    if let Value::Cell(c) = &args[0] {
        if c.data.iter().any(|e| matches!(e, Value::Cell(_))) {
            return Err(type_error(
                "strtrim: S must be a string or a cell array of strings",
            ));
        }
    }
    Ok(per_string(&args[0], &trim)?.into())
}

// ---------------------------------------------------------------- strcat

/// A char array without its trailing blank columns (MATLAB's `deblank`).
fn deblank(a: &Array) -> Array {
    let mut to = a.cols();
    while to > 0 && blank_column(a, to - 1) {
        to -= 1;
    }
    Array::new(a.rows(), to, a.re()[..a.rows() * to].to_vec()).with_class(a.class())
}

fn strcat(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    if args.iter().any(|v| matches!(v, Value::Cell(_))) {
        return strcat_cells(args);
    }
    // Char arrays, row by row; numbers count as character codes. Char
    // arguments lose trailing white space (MATLAB), numbers do not.
    let mut parts = Vec::with_capacity(args.len());
    for v in args {
        let a = v.to_array().map_err(|_| {
            type_error(format!(
                "strcat: arguments must be strings or cell arrays of strings, not a {}",
                describe(v)
            ))
        })?;
        let a = if a.class() == NumClass::Char {
            deblank(&a)
        } else {
            a.into_owned()
        };
        if !a.is_empty() {
            parts.push(a);
        }
    }
    let rows = parts.iter().map(Array::rows).max().unwrap_or(0);
    if parts.iter().any(|p| p.rows() != rows && p.rows() != 1) {
        return Err(invalid(
            "strcat: arguments must have the same number of rows, or be single rows",
        ));
    }
    if rows == 0 {
        return Ok(Value::str("").into());
    }
    let cols: usize = parts.iter().map(Array::cols).sum();
    let mut data = Vec::with_capacity(rows * cols);
    for p in &parts {
        for j in 0..p.cols() {
            for i in 0..rows {
                data.push(p.at(if p.rows() == 1 { 0 } else { i }, j));
            }
        }
    }
    Ok(Value::from_array(Array::new(rows, cols, data).with_class(NumClass::Char)).into())
}

/// strcat with a cell among the arguments: a cell result, element-wise
/// over the cells (which must agree in size unless 1×1); every char
/// argument is one string, with its trailing white space dropped.
fn strcat_cells(args: &[Value]) -> EvalResult<Outputs> {
    let mut shape: Option<(usize, usize)> = None;
    for v in args {
        if let Value::Cell(c) = v {
            if c.data.len() == 1 {
                continue;
            }
            match shape {
                None => shape = Some((c.rows, c.cols)),
                Some(s) if s == (c.rows, c.cols) => {}
                Some((r, k)) => {
                    return Err(invalid(format!(
                        "strcat: cell arguments must be the same size or 1x1 ({r}x{k} and {}x{})",
                        c.rows, c.cols
                    )))
                }
            }
        }
    }
    let (rows, cols) = shape.unwrap_or((1, 1));
    let mut out: Vec<Vec<char>> = vec![Vec::new(); rows * cols];
    for v in args {
        match v {
            Value::Cell(c) => {
                for (k, s) in out.iter_mut().enumerate() {
                    let e = &c.data[if c.data.len() == 1 { 0 } else { k }];
                    s.extend(row_text(e, "strcat", "each cell element")?);
                }
            }
            other => {
                let a = other.to_array()?;
                let a = if a.class() == NumClass::Char {
                    deblank(&a)
                } else {
                    a.into_owned()
                };
                if a.rows() > 1 {
                    return Err(invalid(
                        "strcat: a char matrix cannot be joined to a cell array",
                    ));
                }
                let text: Vec<char> = a.re().iter().map(|&x| to_char(x)).collect();
                for s in &mut out {
                    s.extend_from_slice(&text);
                }
            }
        }
    }
    let data = out.iter().map(|s| char_row(s)).collect();
    Ok(new_cell(rows, cols, data).into())
}

// ----------------------------------------------------------- split, join

fn strsplit(_: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let s = row_text(&args[0], "strsplit", "the text")?;
    let (delims, options) = match args.get(1) {
        Some(v)
            if v.is_string()
                && v.to_str("")
                    .is_ok_and(|n| n.eq_ignore_ascii_case("CollapseDelimiters")) =>
        {
            (None, &args[1..])
        }
        Some(v) => (Some(v), &args[2..]),
        None => (None, &args[1..]),
    };
    let mut collapse = true;
    match options {
        [] => {}
        [name, value]
            if name
                .to_str("")
                .is_ok_and(|n| n.eq_ignore_ascii_case("CollapseDelimiters")) =>
        {
            collapse = value.is_true()?;
        }
        _ => {
            return Err(invalid(
                "strsplit: the only option is 'CollapseDelimiters', followed by true or false",
            ))
        }
    }
    let mut delims: Vec<Vec<char>> = match delims {
        // MATLAB's default: any white-space character.
        None => [' ', '\u{c}', '\n', '\r', '\t', '\u{b}']
            .iter()
            .map(|&c| vec![c])
            .collect(),
        Some(Value::Cell(c)) => c
            .data
            .iter()
            .map(|d| row_text(d, "strsplit", "each delimiter").map(|d| expand_escapes(&d)))
            .collect::<EvalResult<_>>()?,
        Some(d) => vec![expand_escapes(&row_text(d, "strsplit", "the delimiter")?)],
    };
    // Where several delimiters match at one place, the first listed wins
    // (MATLAB's documented rule).
    delims.retain(|d| !d.is_empty());
    let matching = |i: usize| delims.iter().find(|d| s[i..].starts_with(d)).map(Vec::len);
    let mut pieces: Vec<Vec<char>> = vec![Vec::new()];
    let mut matches: Vec<Vec<char>> = Vec::new();
    let mut i = 0;
    let mut after_delim = false;
    while i < s.len() {
        match matching(i) {
            Some(n) => {
                if collapse && after_delim {
                    if let Some(m) = matches.last_mut() {
                        m.extend_from_slice(&s[i..i + n]);
                    }
                } else {
                    matches.push(s[i..i + n].to_vec());
                    pieces.push(Vec::new());
                }
                after_delim = true;
                i += n;
            }
            None => {
                if let Some(p) = pieces.last_mut() {
                    p.push(s[i]);
                }
                after_delim = false;
                i += 1;
            }
        }
    }
    let row_cell =
        |parts: &[Vec<char>]| new_cell(1, parts.len(), parts.iter().map(|p| char_row(p)).collect());
    if nargout >= 2 {
        return Ok(Outputs::Many(vec![row_cell(&pieces), row_cell(&matches)]));
    }
    Ok(row_cell(&pieces).into())
}

fn strjoin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let Value::Cell(c) = &args[0] else {
        return Err(type_error("strjoin: C must be a cell array of strings"));
    };
    // The strings of a cell may be one string shared many times over
    // (repmat): their total is refused beyond the array limit before any
    // is copied out.
    let total = c.data.iter().fold(0usize, |n, v| {
        let (r, k) = v.size();
        n.saturating_add(r.saturating_mul(k))
    });
    check_size((1, total))?;
    let strs = c
        .data
        .iter()
        .map(|v| row_text(v, "strjoin", "each element of C"))
        .collect::<EvalResult<Vec<_>>>()?;
    let gaps = strs.len().saturating_sub(1);
    let delims: Vec<Vec<char>> = match args.get(1) {
        None => vec![vec![' ']; gaps],
        Some(Value::Cell(d)) => {
            if d.data.len() != gaps {
                return Err(invalid(format!(
                    "strjoin: a cell of delimiters must have {gaps} elements (one fewer than C), not {}",
                    d.data.len()
                )));
            }
            d.data
                .iter()
                .map(|v| row_text(v, "strjoin", "each delimiter"))
                .collect::<EvalResult<_>>()?
        }
        Some(d) => vec![expand_escapes(&row_text(d, "strjoin", "the delimiter")?); gaps],
    };
    let joined = delims.iter().fold(total, |n, d| n.saturating_add(d.len()));
    check_size((1, joined))?;
    let mut out = Vec::with_capacity(joined);
    for (k, s) in strs.iter().enumerate() {
        if k > 0 {
            out.extend_from_slice(&delims[k - 1]);
        }
        out.extend_from_slice(s);
    }
    Ok(char_row(&out).into())
}

// ------------------------------------------------------ blanks, isspace

fn blanks(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let n = args[0].to_usize("blanks: N")?;
    check_size((1, n))?;
    Ok(char_row(&vec![' '; n]).into())
}

fn isspace(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let a = args[0].to_array().map_err(|_| {
        type_error(format!(
            "isspace: argument must be a char array, not a {}",
            describe(&args[0])
        ))
    })?;
    // Only characters can be white space; numbers give false everywhere.
    let is_char = a.class() == NumClass::Char;
    let data = a
        .re()
        .iter()
        .map(|&x| is_char && is_space_code(x))
        .collect();
    Ok(Value::from_array(Array::logical(a.rows(), a.cols(), data)).into())
}
