//! Text to numbers and back: `str2double`, `str2num`, `int2str`.
//!
//! Owns: the number syntax these accept. `str2double` reads one real or
//! complex number (`'-1.5e3'`, `'Inf'`, `'1,000'`, `'2 - 3i'`) and gives
//! NaN for anything else. `str2num` reads a numeric matrix literal
//! (`'[1 2; 3 4]'`, `'1 -2'`, `'2*pi'`) with its own small parser:
//! unlike MATLAB's, it never evaluates code, so names other than a few
//! constants make it fail (`[]`, and `ok` false).

use num_complex::Complex64;

use super::super::array::{Array, NumClass};
use super::super::error::{invalid, type_error, EvalResult};
use super::super::interp::Ctx;
use super::super::ops::pow_real;
use super::super::value::Value;
use super::strings::row_chars;
use super::{get, lookup, pure, Builtin, Imp, Outputs};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("str2double", 1, 1, "str2double(s): the number s spells (real or complex), NaN if it is not one; element-wise for a cell", str2double),
    pure("str2num", 1, 1, "str2num(s), [x, ok] = str2num(s): a numeric matrix literal such as '[1 2; 3 4]' read (not evaluated: only numbers, + - * / ^, parentheses, pi, Inf, NaN, eps, true, false)", str2num),
    pure("int2str", 1, 1, "int2str(x): x rounded to integers (halves away from zero), as num2str text", int2str),
];

// ------------------------------------------------------------ str2double

/// A cursor over the characters of a number.
struct Cursor<'a> {
    s: &'a [char],
    at: usize,
}

impl Cursor<'_> {
    fn peek(&self) -> Option<char> {
        self.s.get(self.at).copied()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn skip_spaces(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.at += 1;
        }
    }

    fn digits(&mut self) -> usize {
        let start = self.at;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.at += 1;
        }
        self.at - start
    }

    /// `+` or `-` as a sign (1 or -1).
    fn sign(&mut self) -> Option<f64> {
        if self.eat('+') {
            Some(1.0)
        } else if self.eat('-') {
            Some(-1.0)
        } else {
            None
        }
    }

    /// An unsigned decimal literal (`12`, `1.5`, `.5`, `5.`, `1e-3`),
    /// `Inf` or `NaN` (any case).
    fn unsigned(&mut self) -> Option<f64> {
        for (word, value) in [("inf", f64::INFINITY), ("nan", f64::NAN)] {
            let n = word.len();
            let here: String = self.s[self.at..].iter().take(n).collect();
            if here.eq_ignore_ascii_case(word) {
                self.at += n;
                return Some(value);
            }
        }
        let start = self.at;
        let whole = self.digits();
        let frac = if self.eat('.') { self.digits() } else { 0 };
        if whole + frac == 0 {
            self.at = start;
            return None;
        }
        if matches!(self.peek(), Some('e' | 'E')) {
            self.at += 1;
            let _ = self.sign();
            if self.digits() == 0 {
                // `1e` is not a number at all.
                return None;
            }
        }
        let text: String = self.s[start..self.at].iter().collect();
        text.parse().ok()
    }

    /// `[number][*]i` (or j): Some((value, imaginary)).
    fn term(&mut self) -> Option<(f64, bool)> {
        let value = self.unsigned();
        let star = value.is_some() && self.eat('*');
        if self.eat('i') || self.eat('j') {
            return Some((value.unwrap_or(1.0), true));
        }
        if star {
            return None;
        }
        value.map(|v| (v, false))
    }
}

/// One number, real or complex, as MATLAB's str2double reads it.
fn parse_number(text: &[char]) -> Option<Complex64> {
    // Commas are thousands separators ('1,000').
    let s: Vec<char> = text.iter().copied().filter(|&c| c != ',').collect();
    let mut p = Cursor { s: &s, at: 0 };
    p.skip_spaces();
    let sign = p.sign().unwrap_or(1.0);
    p.skip_spaces();
    let (first, first_imag) = p.term()?;
    let first = sign * first;
    p.skip_spaces();
    if p.peek().is_none() {
        return Some(if first_imag {
            Complex64::new(0.0, first)
        } else {
            Complex64::new(first, 0.0)
        });
    }
    // `a + bi`: a real part, a sign, an imaginary part, nothing more.
    if first_imag {
        return None;
    }
    let sign = p.sign()?;
    p.skip_spaces();
    let (second, imag) = p.term()?;
    p.skip_spaces();
    (imag && p.peek().is_none()).then(|| Complex64::new(first, sign * second))
}

fn str2double(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let nan = Complex64::new(f64::NAN, 0.0);
    let of = |v: &Value| row_chars(v).and_then(|s| parse_number(&s)).unwrap_or(nan);
    let (r, c, data) = match &args[0] {
        Value::Cell(cell) => (cell.rows, cell.cols, cell.data.iter().map(of).collect()),
        // Each row of a char matrix is one number.
        Value::Array(a) if a.class() == NumClass::Char && a.rows() > 1 => {
            let text = a.to_string_lossy();
            let chars: Vec<char> = text.chars().collect();
            let rows = chars
                .chunks(a.cols().max(1))
                .map(|row| parse_number(row).unwrap_or(nan))
                .collect();
            (a.rows(), 1, rows)
        }
        // Not text at all: NaN, as in MATLAB.
        v => (1, 1, vec![of(v)]),
    };
    Ok(Value::from_array(Array::from_complex(r, c, &data)).into())
}

// --------------------------------------------------------------- str2num

#[derive(Debug, Clone, Copy, PartialEq)]
enum Tok {
    Num(f64),
    Op(char),
    Open,
    Close,
    Comma,
}

/// Tokens of one row, each with whether white space came before it.
fn tokenize(row: &[char]) -> Option<Vec<(Tok, bool)>> {
    let mut out = Vec::new();
    let mut p = Cursor { s: row, at: 0 };
    loop {
        let before = p.at;
        p.skip_spaces();
        let spaced = p.at > before;
        let Some(c) = p.peek() else {
            return Some(out);
        };
        let tok = match c {
            '0'..='9' => Tok::Num(p.unsigned()?),
            '.' if p.s.get(p.at + 1).is_some_and(char::is_ascii_digit) => Tok::Num(p.unsigned()?),
            // `.*`, `./`, `.^` are the same as `*`, `/`, `^` on scalars.
            '.' if matches!(p.s.get(p.at + 1), Some('*' | '/' | '^')) => {
                p.at += 2;
                Tok::Op(p.s[p.at - 1])
            }
            '+' | '-' | '*' | '/' | '^' => {
                p.at += 1;
                Tok::Op(c)
            }
            '(' => {
                p.at += 1;
                Tok::Open
            }
            ')' => {
                p.at += 1;
                Tok::Close
            }
            ',' => {
                p.at += 1;
                Tok::Comma
            }
            c if c.is_ascii_alphabetic() => {
                let start = p.at;
                while p
                    .peek()
                    .is_some_and(|c| c.is_ascii_alphanumeric() || c == '_')
                {
                    p.at += 1;
                }
                let name: String = p.s[start..p.at].iter().collect();
                Tok::Num(match name.as_str() {
                    "pi" => std::f64::consts::PI,
                    "Inf" | "inf" => f64::INFINITY,
                    "NaN" | "nan" => f64::NAN,
                    "eps" => f64::EPSILON,
                    "true" => 1.0,
                    "false" => 0.0,
                    // Anything else would need evaluating code.
                    _ => return None,
                })
            }
            _ => return None,
        };
        out.push((tok, spaced));
    }
}

/// The expressions of one row of a matrix literal. As inside MATLAB's
/// brackets, a sign with space before it and none after starts a new
/// element (`1 -2` is two elements, `1 - 2` and `1-2` are one).
struct RowParser {
    toks: Vec<(Tok, bool)>,
    at: usize,
    depth: usize,
}

impl RowParser {
    fn peek(&self) -> Option<Tok> {
        self.toks.get(self.at).map(|t| t.0)
    }

    fn spaced(&self, k: usize) -> bool {
        self.toks.get(k).is_some_and(|t| t.1)
    }

    /// Whether a `+`/`-` here starts a new element: outside parentheses,
    /// with space before it and none after it (`[1 -2]`).
    fn starts_element(&self) -> bool {
        self.depth == 0 && self.spaced(self.at) && !self.spaced(self.at + 1)
    }

    fn sum(&mut self) -> Option<f64> {
        let mut v = self.product()?;
        while let Some(Tok::Op(op @ ('+' | '-'))) = self.peek() {
            if self.starts_element() {
                break;
            }
            self.at += 1;
            let w = self.product()?;
            v = if op == '+' { v + w } else { v - w };
        }
        Some(v)
    }

    fn product(&mut self) -> Option<f64> {
        let mut v = self.unary()?;
        while let Some(Tok::Op(op @ ('*' | '/'))) = self.peek() {
            self.at += 1;
            let w = self.unary()?;
            v = if op == '*' { v * w } else { v / w };
        }
        Some(v)
    }

    fn unary(&mut self) -> Option<f64> {
        match self.peek() {
            Some(Tok::Op('-')) => {
                self.at += 1;
                self.unary().map(|v| -v)
            }
            Some(Tok::Op('+')) => {
                self.at += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }

    /// `^` binds tighter than unary minus (`-2^2` is -4) and groups to
    /// the left (`2^3^2` is 64); its exponent may carry a sign (`2^-1`).
    fn power(&mut self) -> Option<f64> {
        let mut v = self.primary()?;
        while self.peek() == Some(Tok::Op('^')) {
            self.at += 1;
            let mut sign = 1.0;
            while let Some(Tok::Op(op @ ('+' | '-'))) = self.peek() {
                self.at += 1;
                if op == '-' {
                    sign = -sign;
                }
            }
            v = pow_real(v, sign * self.primary()?);
        }
        Some(v)
    }

    fn primary(&mut self) -> Option<f64> {
        match self.peek()? {
            Tok::Num(v) => {
                self.at += 1;
                Some(v)
            }
            Tok::Open => {
                self.at += 1;
                self.depth += 1;
                let v = self.sum()?;
                self.depth -= 1;
                (self.peek() == Some(Tok::Close)).then(|| self.at += 1)?;
                Some(v)
            }
            _ => None,
        }
    }

    /// The row's elements, separated by commas or white space.
    fn elements(&mut self) -> Option<Vec<f64>> {
        let mut out = Vec::new();
        while self.at < self.toks.len() {
            out.push(self.sum()?);
            if self.peek() == Some(Tok::Comma) {
                self.at += 1;
            } else if self.at < self.toks.len() && !self.spaced(self.at) {
                // Two values side by side without a separator (`2(3)`).
                return None;
            }
        }
        Some(out)
    }
}

/// A matrix literal's rows (`;` or newline between rows).
fn parse_matrix(text: &[char]) -> Option<Array> {
    let mut s: &[char] = text;
    while s.first().is_some_and(|c| c.is_whitespace()) {
        s = &s[1..];
    }
    while s.last().is_some_and(|c| c.is_whitespace()) {
        s = &s[..s.len() - 1];
    }
    if s.first() == Some(&'[') {
        if s.last() != Some(&']') {
            return None;
        }
        s = &s[1..s.len() - 1];
    }
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for row in s.split(|&c| c == ';' || c == '\n') {
        let toks = tokenize(row)?;
        if toks.is_empty() {
            continue;
        }
        let mut p = RowParser {
            toks,
            at: 0,
            depth: 0,
        };
        rows.push(p.elements()?);
    }
    let cols = rows.first().map_or(0, Vec::len);
    if rows.iter().any(|r| r.len() != cols) {
        return None;
    }
    let mut data = Vec::with_capacity(rows.len() * cols);
    for j in 0..cols {
        data.extend(rows.iter().map(|r| r[j]));
    }
    Some(Array::new(rows.len(), cols, data))
}

fn str2num(_: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let Value::Array(a) = &args[0] else {
        return Err(type_error("str2num: S must be a string"));
    };
    if a.class() != NumClass::Char && !a.is_empty() {
        return Err(type_error("str2num: S must be a string"));
    }
    // The rows of a char matrix are rows of the literal.
    let text = a.to_string_lossy();
    let mut chars: Vec<char> = Vec::with_capacity(text.len() + a.rows());
    for (k, c) in text.chars().enumerate() {
        if k > 0 && a.cols() > 0 && k % a.cols() == 0 {
            chars.push('\n');
        }
        chars.push(c);
    }
    let parsed = parse_matrix(&chars);
    let ok = parsed.is_some();
    let x = Value::from_array(parsed.unwrap_or_else(Array::empty));
    if nargout >= 2 {
        return Ok(Outputs::Many(vec![x, Value::Bool(ok)]));
    }
    Ok(x.into())
}

// --------------------------------------------------------------- int2str

fn int2str(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let a = args[0].to_array().map_err(|_| {
        type_error(format!(
            "int2str: argument must be numeric, not {}",
            args[0].class_name()
        ))
    })?;
    // The real part, rounded half away from zero; chars count as their
    // codes (MATLAB: int2str('a') is '97').
    let re = a.re().iter().map(|x| x.round()).collect();
    let rounded = Value::from_array(Array::new(a.rows(), a.cols(), re));
    // The text is num2str's, so the two always agree on layout.
    match lookup("num2str").map(|id| get(id).imp) {
        Some(Imp::Pure(num2str)) => num2str(ctx, &[rounded], 1),
        _ => Err(invalid("int2str: num2str is not available")),
    }
}
