//! Symbolic values in the language: matrices of `cas::Expr` (a scalar is
//! 1×1), symbolic equations (`lhs == rhs`, element by element) and
//! symbolic functions (`syms x(t)`: an expression with its formal
//! arguments, called to substitute them).
//!
//! Owns: `SymValue`, turning other values into symbolic ones (a double
//! becomes the exact number MATLAB's `sym` gives it: `0.1` → `1/10`,
//! `pi` → `pi`, `sqrt(2)` → `sqrt(2)`), the operators on symbolic operands
//! (element-wise with implicit expansion, matrix products, integer matrix
//! powers, `==` building equations), indexing, and the display text. It
//! must not implement algebra: every rewrite is `cas`'s.

use std::rc::Rc;

use num_traits::ToPrimitive;

use crate::cas::{self, Constant, Expr, Number};
use crate::syntax::ast::{BinOp, UnOp};

use super::error::{invalid, type_error, EvalResult};
use super::value::Value;

/// How the two sides of a symbolic relation compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Relation {
    /// `==`
    #[default]
    Eq,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl Relation {
    /// The operator's text.
    pub fn symbol(self) -> &'static str {
        match self {
            Relation::Eq => "==",
            Relation::Lt => "<",
            Relation::Le => "<=",
            Relation::Gt => ">",
            Relation::Ge => ">=",
        }
    }
}

/// A matrix of expressions, or of equations, or a symbolic function.
#[derive(Debug, Clone, PartialEq)]
pub struct SymValue {
    rows: usize,
    cols: usize,
    /// Elements, column-major (for equations: the left-hand sides).
    data: Vec<Expr>,
    /// Right-hand sides, for equations and inequalities.
    rhs: Option<Vec<Expr>>,
    /// How the sides relate (when `rhs` is present).
    relation: Relation,
    /// Formal arguments, for a symbolic function `x(t)`.
    vars: Option<Rc<[Rc<str>]>>,
}

impl SymValue {
    /// A 1×1 expression.
    pub fn scalar(e: Expr) -> SymValue {
        SymValue::matrix(1, 1, vec![e])
    }

    /// A rows × cols matrix (column-major data).
    pub fn matrix(rows: usize, cols: usize, data: Vec<Expr>) -> SymValue {
        SymValue {
            rows,
            cols,
            data,
            rhs: None,
            relation: Relation::Eq,
            vars: None,
        }
    }

    /// A symbolic function: `body` with formal arguments `vars`.
    pub fn function(body: SymValue, vars: Vec<Rc<str>>) -> SymValue {
        SymValue {
            vars: Some(vars.into()),
            ..body
        }
    }

    /// Relations `lhs op rhs` (equations for `==`).
    pub fn relations(lhs: SymValue, relation: Relation, rhs: Vec<Expr>) -> SymValue {
        SymValue {
            rhs: Some(rhs),
            relation,
            vars: None,
            ..lhs
        }
    }

    /// How the sides relate, when this holds relations.
    pub fn relation(&self) -> Option<Relation> {
        self.rhs.as_ref().map(|_| self.relation)
    }

    /// Rows and columns.
    pub fn size(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    /// The elements, column-major.
    pub fn elements(&self) -> &[Expr] {
        &self.data
    }

    /// The right-hand sides, when these are equations.
    pub fn rhs(&self) -> Option<&[Expr]> {
        self.rhs.as_deref()
    }

    /// The formal arguments, when this is a symbolic function.
    pub fn vars(&self) -> Option<&[Rc<str>]> {
        self.vars.as_deref()
    }

    /// The symbols in every element (both sides of relations), sorted,
    /// without repeats.
    pub fn symbols(&self) -> Vec<Rc<str>> {
        let mut names: Vec<Rc<str>> = self
            .data
            .iter()
            .chain(self.rhs.iter().flatten())
            .flat_map(Expr::symbols)
            .collect();
        names.sort();
        names.dedup();
        names
    }

    /// The single element of a 1×1 value.
    pub fn as_scalar(&self) -> Option<&Expr> {
        match self.data.as_slice() {
            [e] => Some(e),
            _ => None,
        }
    }

    /// Each equation as `lhs - rhs` (an expression is its own left side
    /// with zero on the right, as `solve(x^2 - 4)` reads it).
    pub fn as_zeros(&self) -> Vec<Expr> {
        match &self.rhs {
            Some(r) => self.data.iter().zip(r).map(|(a, b)| a.minus(b)).collect(),
            None => self.data.clone(),
        }
    }

    /// The same shape with `f` applied to every expression (both sides of
    /// equations; a function stays a function).
    pub fn map(&self, f: &mut dyn FnMut(&Expr) -> EvalResult<Expr>) -> EvalResult<SymValue> {
        let data = self
            .data
            .iter()
            .map(&mut *f)
            .collect::<EvalResult<Vec<_>>>()?;
        let rhs = match &self.rhs {
            Some(r) => Some(r.iter().map(&mut *f).collect::<EvalResult<Vec<_>>>()?),
            None => None,
        };
        Ok(SymValue {
            rows: self.rows,
            cols: self.cols,
            data,
            rhs,
            relation: self.relation,
            vars: self.vars.clone(),
        })
    }

    /// `self(subs) = rhs`, growing with zeros as arrays do.
    pub fn assign(&mut self, subs: &[super::index::Sub], rhs: &SymValue) -> EvalResult<()> {
        if self.rhs.is_some() || rhs.rhs.is_some() {
            return Err(invalid(
                "Indexed assignment into symbolic equations is not supported.",
            ));
        }
        let (shape, at) = super::index::plan_write((self.rows, self.cols), subs, rhs.data.len())?;
        if rhs.data.len() != 1 && rhs.data.len() != at.len() {
            return Err(super::error::ErrorKind::AssignCount.into());
        }
        super::index::check_size(shape)?;
        super::index::regrow(&mut self.data, (self.rows, self.cols), shape, Expr::int(0));
        self.rows = shape.0;
        self.cols = shape.1;
        self.vars = None;
        for (n, &k) in at.iter().enumerate() {
            self.data[k] = rhs.data[if rhs.data.len() == 1 { 0 } else { n }].clone();
        }
        Ok(())
    }

    /// The value, with a 1×1 result kept symbolic.
    pub fn into_value(self) -> Value {
        Value::Sym(Rc::new(self))
    }

    /// The transpose.
    pub fn transpose(&self) -> SymValue {
        let t = |v: &[Expr]| {
            let mut out = Vec::with_capacity(v.len());
            for i in 0..self.rows {
                for j in 0..self.cols {
                    out.push(v[j * self.rows + i].clone());
                }
            }
            out
        };
        SymValue {
            rows: self.cols,
            cols: self.rows,
            data: t(&self.data),
            rhs: self.rhs.as_deref().map(t),
            relation: self.relation,
            vars: None,
        }
    }
}

/// The exact number MATLAB's `sym` gives a double (its default 'r' flag):
/// a fraction p/q with a small denominator, a rational multiple of `pi`,
/// or a rational multiple of the square root of an integer; otherwise the
/// fraction with the smallest denominator that rounds to the same double.
pub fn sym_from_double(v: f64) -> Expr {
    if !v.is_finite() {
        return Expr::num(Number::float(v));
    }
    let plain = Number::from_decimal(v);
    let modest = plain
        .as_rational()
        .is_some_and(|r| r.denom().bits() <= 16 && r.numer().bits() <= 53);
    if modest || v == 0.0 {
        return Expr::num(plain);
    }
    // p/q * pi and sqrt(p/q) with q up to 1000 that give back exactly v.
    for q in 1..=1000i64 {
        let qf = q as f64;
        let p = (v / std::f64::consts::PI * qf).round();
        if p != 0.0 && p.abs() < 1e9 && p / qf * std::f64::consts::PI == v {
            return Expr::frac(p as i64, q).times(&Expr::constant(Constant::Pi));
        }
        let p = (v * v * qf).round();
        if p > 0.0 && p < 1e9 && (p / qf).sqrt() == v.abs() {
            let root = Expr::pow(Expr::frac(p as i64, q), Expr::frac(1, 2));
            return if v < 0.0 { root.negate() } else { root };
        }
    }
    Expr::num(plain)
}

/// Whether a value takes part in symbolic arithmetic.
pub fn is_sym(v: &Value) -> bool {
    matches!(v, Value::Sym(_))
}

/// A value as a symbolic one: numbers exactly (`sym_from_double`), complex
/// numbers with `i`, logicals as 0/1, text as an expression.
pub fn to_sym(v: &Value) -> EvalResult<SymValue> {
    match v {
        Value::Sym(s) => Ok((**s).clone()),
        Value::Num(x) => Ok(SymValue::scalar(sym_from_double(*x))),
        Value::Bool(b) => Ok(SymValue::scalar(Expr::int(i64::from(*b)))),
        Value::Complex(c) => Ok(SymValue::scalar(complex_expr(c.re, c.im))),
        Value::Array(a) if a.class() == super::array::NumClass::Char => {
            Ok(SymValue::scalar(parse_text(&v.to_str("sym")?)?))
        }
        Value::Array(a) => {
            let data = (0..a.len())
                .map(|k| {
                    let c = a.get_c(k);
                    complex_expr(c.re, c.im)
                })
                .collect();
            Ok(SymValue::matrix(a.rows(), a.cols(), data))
        }
        other => Err(type_error(format!(
            "Unable to convert a value of class '{}' to sym.",
            other.class_name()
        ))),
    }
}

fn complex_expr(re: f64, im: f64) -> Expr {
    let r = sym_from_double(re);
    if im == 0.0 {
        r
    } else {
        r.plus(&sym_from_double(im).times(&Expr::constant(Constant::I)))
    }
}

/// MATLAB text read as an expression (`sym('x^2 + 1')`, a student's
/// answer); a name alone is a symbol.
pub fn parse_text(text: &str) -> EvalResult<Expr> {
    let ast = crate::syntax::parse_expression_at(text.trim(), 0).map_err(|e| {
        invalid(format!(
            "cannot read '{text}' as an expression: {}",
            e.message
        ))
    })?;
    cas::lower(&ast).map_err(|e| invalid(format!("cannot read '{text}' as an expression: {e}")))
}

/// `op a` on a symbolic operand.
pub fn unary(op: UnOp, v: &SymValue) -> EvalResult<Value> {
    match op {
        UnOp::Neg => Ok(v
            .map(&mut |e| {
                let n = e.negate();
                cas::check(&n)?;
                Ok(n)
            })?
            .into_value()),
        UnOp::Plus => Ok(Value::Sym(Rc::new(v.clone()))),
        UnOp::Not => Err(type_error(
            "Operator '~' is not supported for symbolic expressions.",
        )),
    }
}

/// `a op b` where either operand is symbolic.
pub fn binary(op: BinOp, a: &Value, b: &Value) -> EvalResult<Value> {
    let (x, y) = (to_sym(a)?, to_sym(b)?);
    let scalar = |s: &SymValue| s.rows * s.cols == 1;
    let out = match op {
        BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::LeftDiv | BinOp::Pow => {
            elementwise(&x, &y, &mut |p, q| Ok(apply(op, p, q)))?
        }
        BinOp::MatMul if scalar(&x) || scalar(&y) => {
            elementwise(&x, &y, &mut |p, q| Ok(p.times(q)))?
        }
        BinOp::MatMul => matmul(&x, &y)?,
        BinOp::MatDiv if scalar(&y) => elementwise(&x, &y, &mut |p, q| Ok(p.divide(q)))?,
        BinOp::MatLeftDiv if scalar(&x) => elementwise(&x, &y, &mut |p, q| Ok(q.divide(p)))?,
        BinOp::MatLeftDiv => left_divide(&x, &y)?,
        BinOp::MatPow if scalar(&x) && scalar(&y) => {
            elementwise(&x, &y, &mut |p, q| Ok(Expr::pow(p.clone(), q.clone())))?
        }
        BinOp::MatPow => matrix_power(&x, &y)?,
        BinOp::Eq | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => {
            let relation = match op {
                BinOp::Lt => Relation::Lt,
                BinOp::Le => Relation::Le,
                BinOp::Gt => Relation::Gt,
                BinOp::Ge => Relation::Ge,
                _ => Relation::Eq,
            };
            let lhs = elementwise(&x, &y, &mut |p, _| Ok(p.clone()))?;
            let rhs = elementwise(&x, &y, &mut |_, q| Ok(q.clone()))?;
            SymValue::relations(lhs, relation, rhs.data)
        }
        BinOp::Ne => {
            // Decidable only when the difference is a number.
            let d = elementwise(&x, &y, &mut |p, q| Ok(cas::normal(&p.minus(q))))?;
            return decide(&d, |e| !e.is_zero());
        }
        _ => {
            return Err(type_error(format!(
                "Operator '{}' is not supported for symbolic expressions.",
                op.symbol()
            )))
        }
    };
    for e in &out.data {
        cas::check(e)?;
    }
    Ok(out.into_value())
}

fn decide(d: &SymValue, f: impl Fn(&Expr) -> bool) -> EvalResult<Value> {
    if d.data.iter().all(|e| e.as_number().is_some()) {
        let bits: Vec<bool> = d.data.iter().map(f).collect();
        return Ok(match bits.as_slice() {
            [b] => Value::Bool(*b),
            _ => Value::from_array(super::array::Array::logical(d.rows, d.cols, bits)),
        });
    }
    Err(type_error(
        "Symbolic comparison is undecidable here; use isAlways to test it.",
    ))
}

fn apply(op: BinOp, p: &Expr, q: &Expr) -> Expr {
    match op {
        BinOp::Add => p.plus(q),
        BinOp::Sub => p.minus(q),
        BinOp::Mul => p.times(q),
        BinOp::Div => p.divide(q),
        BinOp::LeftDiv => q.divide(p),
        _ => Expr::pow(p.clone(), q.clone()),
    }
}

/// Element-wise with implicit expansion (a dimension of 1 stretches).
fn elementwise(
    x: &SymValue,
    y: &SymValue,
    f: &mut dyn FnMut(&Expr, &Expr) -> EvalResult<Expr>,
) -> EvalResult<SymValue> {
    let dim = |a: usize, b: usize| -> EvalResult<usize> {
        if a == b || b == 1 {
            Ok(a)
        } else if a == 1 {
            Ok(b)
        } else {
            Err(super::error::ErrorKind::SizeMismatch {
                a: format!("{}x{}", x.rows, x.cols),
                b: format!("{}x{}", y.rows, y.cols),
            }
            .into())
        }
    };
    let rows = dim(x.rows, y.rows)?;
    let cols = dim(x.cols, y.cols)?;
    let at = |s: &SymValue, i: usize, j: usize| {
        let (i, j) = (
            if s.rows == 1 { 0 } else { i },
            if s.cols == 1 { 0 } else { j },
        );
        s.data[j * s.rows + i].clone()
    };
    let mut data = Vec::with_capacity(rows * cols);
    for j in 0..cols {
        for i in 0..rows {
            data.push(f(&at(x, i, j), &at(y, i, j))?);
        }
    }
    Ok(SymValue::matrix(rows, cols, data))
}

fn matmul(x: &SymValue, y: &SymValue) -> EvalResult<SymValue> {
    if x.cols != y.rows {
        return Err(super::error::ErrorKind::MatMulMismatch {
            a: format!("{}x{}", x.rows, x.cols),
            b: format!("{}x{}", y.rows, y.cols),
        }
        .into());
    }
    let mut data = Vec::with_capacity(x.rows * y.cols);
    for j in 0..y.cols {
        for i in 0..x.rows {
            let terms = (0..x.cols)
                .map(|k| x.data[k * x.rows + i].times(&y.data[j * y.rows + k]))
                .collect();
            data.push(Expr::add(terms));
        }
    }
    Ok(SymValue::matrix(x.rows, y.cols, data))
}

/// `A \ b` for a square symbolic `A`, exactly.
fn left_divide(a: &SymValue, b: &SymValue) -> EvalResult<SymValue> {
    if a.rows != a.cols || a.rows != b.rows {
        return Err(invalid("Matrix dimensions must agree for A\\b."));
    }
    let n = a.rows;
    let names: Vec<String> = (0..n).map(|k| format!("odelab_unknown_{k}")).collect();
    let unknowns: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut data = Vec::with_capacity(n * b.cols);
    for col in 0..b.cols {
        let eqs: Vec<Expr> = (0..n)
            .map(|i| {
                let lhs = Expr::add(
                    (0..n)
                        .map(|k| a.data[k * n + i].times(&Expr::sym(&names[k])))
                        .collect(),
                );
                lhs.minus(&b.data[col * n + i])
            })
            .collect();
        data.extend(cas::solve_linear(&eqs, &unknowns)?);
    }
    Ok(SymValue::matrix(n, b.cols, data))
}

fn matrix_power(x: &SymValue, y: &SymValue) -> EvalResult<SymValue> {
    let n = y
        .as_scalar()
        .and_then(|e| e.as_number())
        .and_then(Number::as_i64)
        .filter(|n| (0..=64).contains(n))
        .ok_or_else(|| {
            invalid("A symbolic matrix power needs an integer exponent from 0 to 64.")
        })?;
    if x.rows != x.cols {
        return Err(invalid("Matrix must be square for a matrix power."));
    }
    let size = x.rows;
    let identity = SymValue::matrix(
        size,
        size,
        (0..size * size)
            .map(|k| Expr::int(i64::from(k % size == k / size)))
            .collect(),
    );
    let mut out = identity;
    for _ in 0..n {
        out = matmul(&out, x)?;
    }
    Ok(out)
}

/// `s(args)`: a symbolic function called (its formal arguments replaced)
/// or a matrix indexed by positive integers.
pub fn index(s: &SymValue, args: &[Value]) -> EvalResult<Value> {
    if let Some(vars) = &s.vars {
        if args.len() != vars.len() {
            return Err(invalid(format!(
                "Symbolic function expected {} input arguments but received {}.",
                vars.len(),
                args.len()
            )));
        }
        let mut pairs = Vec::with_capacity(vars.len());
        for (v, a) in vars.iter().zip(args) {
            let value = to_sym(a)?;
            let e = value
                .as_scalar()
                .cloned()
                .ok_or_else(|| invalid("Arguments of a symbolic function must be scalars."))?;
            pairs.push((v.to_string(), e));
        }
        let borrowed: Vec<(&str, Expr)> =
            pairs.iter().map(|(n, e)| (n.as_str(), e.clone())).collect();
        let body = SymValue {
            vars: None,
            ..s.clone()
        };
        return Ok(body
            .map(&mut |e| Ok(cas::substitute(e, &borrowed)))?
            .into_value());
    }
    let position = |v: &Value, bound: usize| -> EvalResult<Vec<usize>> {
        let xs = v.to_f64_vec("index")?;
        xs.iter()
            .map(|x| {
                let k = x.to_usize().filter(|k| *k >= 1 && *k as f64 == *x);
                match k {
                    Some(k) if k <= bound => Ok(k - 1),
                    Some(k) => {
                        Err(super::error::ErrorKind::IndexOutOfBounds { index: k, bound }.into())
                    }
                    None => Err(super::error::ErrorKind::BadIndex.into()),
                }
            })
            .collect()
    };
    let pick = |v: &[Expr], ks: &[usize]| ks.iter().map(|k| v[*k].clone()).collect::<Vec<_>>();
    let is_colon = |v: &Value| v.is_string() && v.to_str("index").is_ok_and(|t| t == ":");
    match args {
        [k] => {
            let ks = if is_colon(k) {
                (0..s.data.len()).collect()
            } else {
                position(k, s.data.len())?
            };
            let (rows, cols) = if is_colon(k) || s.cols == 1 {
                (ks.len(), 1)
            } else {
                (1, ks.len())
            };
            Ok(SymValue {
                rows,
                cols,
                data: pick(&s.data, &ks),
                rhs: s.rhs.as_ref().map(|r| pick(r, &ks)),
                relation: s.relation,
                vars: None,
            }
            .into_value())
        }
        [i, j] => {
            let is = if is_colon(i) {
                (0..s.rows).collect()
            } else {
                position(i, s.rows)?
            };
            let js = if is_colon(j) {
                (0..s.cols).collect()
            } else {
                position(j, s.cols)?
            };
            let ks: Vec<usize> = js
                .iter()
                .flat_map(|j| is.iter().map(move |i| j * s.rows + i))
                .collect();
            Ok(SymValue {
                rows: is.len(),
                cols: js.len(),
                data: pick(&s.data, &ks),
                rhs: s.rhs.as_ref().map(|r| pick(r, &ks)),
                relation: s.relation,
                vars: None,
            }
            .into_value())
        }
        _ => Err(invalid("Symbolic arrays take one or two subscripts.")),
    }
}

/// The text of one element (`x == 1` for an equation).
pub fn element_text(s: &SymValue, k: usize) -> String {
    let lhs = cas::to_matlab(&s.data[k]);
    match &s.rhs {
        Some(r) => format!("{lhs} {} {}", s.relation.symbol(), cas::to_matlab(&r[k])),
        None => lhs,
    }
}

/// How `x = ...` shows a symbolic value: one line for a scalar
/// (`x = 3/2*sin(4*t)`; a function as `x(t) = ...`), MATLAB's bracketed
/// rows for a matrix.
pub fn display(name: &str, s: &SymValue) -> String {
    let head = match &s.vars {
        Some(v) => format!("{name}({})", v.join(", ")),
        None => name.to_string(),
    };
    if s.rows * s.cols == 1 {
        return format!("{head} = {}\n", element_text(s, 0));
    }
    if s.data.is_empty() {
        return format!("{head} = [](sym {}x{})\n", s.rows, s.cols);
    }
    format!("{head} =\n{}\n", matrix_text(s))
}

/// `[ a, b]` rows with columns padded to a common width, as MATLAB shows
/// symbolic matrices.
pub fn matrix_text(s: &SymValue) -> String {
    let texts: Vec<String> = (0..s.data.len()).map(|k| element_text(s, k)).collect();
    let widths: Vec<usize> = (0..s.cols)
        .map(|j| {
            (0..s.rows)
                .map(|i| texts[j * s.rows + i].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for i in 0..s.rows {
        out.push('[');
        for j in 0..s.cols {
            let t = &texts[j * s.rows + i];
            let pad = widths[j] - t.chars().count();
            out.push_str(&" ".repeat(pad + 1));
            out.push_str(t);
            if j + 1 < s.cols {
                out.push(',');
            }
        }
        out.push_str("]\n");
    }
    out.pop();
    out
}

/// `[a b; c d]` with symbolic parts: every part made symbolic, rows of
/// equal height joined, then stacked; relations join only relations of the
/// same kind.
pub fn concat(rows: Vec<Vec<Value>>) -> EvalResult<Value> {
    let mut stacked: Vec<SymValue> = Vec::with_capacity(rows.len());
    for row in rows {
        let parts: Vec<SymValue> = row
            .iter()
            .filter(|v| v.numel() > 0)
            .map(to_sym)
            .collect::<EvalResult<_>>()?;
        if parts.is_empty() {
            continue;
        }
        stacked.push(join(&parts, true)?);
    }
    if stacked.is_empty() {
        return Ok(Value::empty());
    }
    Ok(join(&stacked, false)?.into_value())
}

/// Side by side (`horizontal`) or stacked.
fn join(parts: &[SymValue], horizontal: bool) -> EvalResult<SymValue> {
    let relation = parts[0].relation();
    if parts.iter().any(|p| p.relation() != relation) {
        return Err(invalid(
            "Cannot concatenate symbolic equations with expressions or other relations.",
        ));
    }
    let mismatch = || EvalResult::<SymValue>::Err(super::error::ErrorKind::ConcatMismatch.into());
    let (rows, cols) = if horizontal {
        let r = parts[0].rows;
        if parts.iter().any(|p| p.rows != r) {
            return mismatch();
        }
        (r, parts.iter().map(|p| p.cols).sum())
    } else {
        let c = parts[0].cols;
        if parts.iter().any(|p| p.cols != c) {
            return mismatch();
        }
        (parts.iter().map(|p| p.rows).sum(), c)
    };
    super::index::check_size((rows, cols))?;
    let gather = |side: &dyn Fn(&SymValue) -> &[Expr]| -> Vec<Expr> {
        let mut out = Vec::with_capacity(rows * cols);
        if horizontal {
            for p in parts {
                out.extend_from_slice(side(p));
            }
        } else {
            for j in 0..cols {
                for p in parts {
                    out.extend_from_slice(&side(p)[j * p.rows..(j + 1) * p.rows]);
                }
            }
        }
        out
    };
    let data = gather(&|p: &SymValue| p.data.as_slice());
    let rhs = relation.map(|_| gather(&|p: &SymValue| p.rhs.as_deref().unwrap_or(&[])));
    Ok(SymValue {
        rows,
        cols,
        data,
        rhs,
        relation: relation.unwrap_or_default(),
        vars: None,
    })
}

/// What a `syms` command declares: names (with formal arguments for
/// functions such as `x(t)`), then the arguments not declared themselves
/// (MATLAB's `syms x(t)` creates `t` too), and one assumption word.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SymsDecl {
    /// Names in output order, with formal arguments for functions.
    pub names: Vec<(String, Option<Vec<String>>)>,
    /// `positive`, `real`, `integer`, `nonnegative`, `rational` or `clear`.
    pub flag: Option<String>,
}

/// The words that are assumptions rather than names.
pub const SYMS_FLAGS: &[&str] = &[
    "real",
    "positive",
    "integer",
    "rational",
    "nonnegative",
    "clear",
];

/// Read the words of `syms x y(t) positive`.
pub fn parse_syms(words: &[String]) -> Result<SymsDecl, String> {
    let mut decl = SymsDecl::default();
    let valid = |n: &str| {
        n.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
    };
    let mut implied: Vec<String> = Vec::new();
    for w in words {
        let w = w.trim();
        if SYMS_FLAGS.contains(&w) {
            decl.flag = Some(w.to_string());
            continue;
        }
        let (name, args) = match w.split_once('(') {
            Some((n, rest)) => {
                let inner = rest
                    .strip_suffix(')')
                    .ok_or_else(|| format!("syms: '{w}' is missing its closing parenthesis"))?;
                let args: Vec<String> = inner.split(',').map(|a| a.trim().to_string()).collect();
                if let Some(bad) = args.iter().find(|a| !valid(a)) {
                    return Err(format!("syms: '{bad}' is not a valid variable name"));
                }
                (n.trim().to_string(), Some(args))
            }
            None => (w.to_string(), None),
        };
        if !valid(&name) {
            return Err(format!("syms: '{name}' is not a valid variable name"));
        }
        if let Some(a) = &args {
            implied.extend(a.iter().cloned());
        }
        decl.names.push((name, args));
    }
    for a in implied {
        if !decl.names.iter().any(|(n, _)| *n == a) {
            decl.names.push((a, None));
        }
    }
    Ok(decl)
}

/// Make every matrix operator element-wise (`*` → `.*`, `/` → `./`,
/// `^` → `.^`), as the text `matlabFunction` writes, so the function
/// works on arrays of inputs too.
pub fn make_elementwise(e: &mut crate::syntax::ast::SExpr) {
    use crate::syntax::ast::Expr as Ast;
    match &mut e.node {
        Ast::Binary(op, a, b) => {
            *op = match *op {
                BinOp::MatMul => BinOp::Mul,
                BinOp::MatDiv => BinOp::Div,
                BinOp::MatLeftDiv => BinOp::LeftDiv,
                BinOp::MatPow => BinOp::Pow,
                other => other,
            };
            make_elementwise(a);
            make_elementwise(b);
        }
        Ast::Unary(_, a) | Ast::Paren(a) | Ast::Transpose(_, a) => make_elementwise(a),
        Ast::Call(f, args) => {
            make_elementwise(f);
            args.iter_mut().for_each(make_elementwise);
        }
        Ast::Matrix(rows) | Ast::Cell(rows) => rows.iter_mut().flatten().for_each(make_elementwise),
        Ast::AnonFn { body, .. } => make_elementwise(body),
        _ => {}
    }
}
