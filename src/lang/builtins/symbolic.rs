//! Symbolic builtins: `sym`, `syms`, `diff`, `subs`, `simplify`, `expand`,
//! `factor`, `collect`, `solve`, `limit`, `taylor`, `char`, `double`,
//! `vpa`, `isAlways`, `symvar`, `coeffs`, `sym2poly`, `poly2sym`,
//! `numden`, `lhs`, `rhs`, `assume`, `assumeAlso`, `assumptions`,
//! `matlabFunction`, and the symbolic forms of `isequal`.
//!
//! Owns: reading MATLAB's argument conventions (default variable, the
//! `'Order'` pair, struct or several outputs from `solve`) and turning them
//! into calls of `cas`. Names that also have a numeric meaning (`diff`,
//! `double`, `char`, `isequal`) are in `OVERLOADS`, used when an argument
//! is symbolic. It must not implement algebra itself.

use std::rc::Rc;

use crate::cas::{self, Expr, Facts, Func, Point};

use super::super::array::Array;
use super::super::error::{invalid, type_error, EvalError, EvalResult};
use super::super::interp::{Ctx, Interp};
use super::super::symbolic::{parse_syms, to_sym, Relation, SymValue};
use super::super::value::{Struct, Value};
use super::{higher, pure, Builtin, Outputs, PureFn, VARIADIC};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("sym", 1, 2, "sym(x): x as an exact symbolic value (0.1 -> 1/10, pi -> pi); sym('a'): the symbol a; sym('a', 'positive')", sym),
    pure("syms", 0, VARIADIC, "syms x t, syms x(t), syms m k positive: create symbolic variables and functions", syms),
    pure("subs", 2, 3, "subs(f, old, new): replace old (symbols) by new (values or expressions); subs(f, new) replaces the default variable", subs),
    pure("simplify", 1, VARIADIC, "simplify(f): the shortest equivalent form found (identities, cancelling, collecting)", simplify),
    pure("expand", 1, 1, "expand(f): products and powers multiplied out", expand),
    pure("factor", 1, 2, "factor(p): factors of a polynomial over the rationals, as a row", factor),
    pure("collect", 1, 2, "collect(f, x): terms grouped by powers of x", collect),
    pure("solve", 1, VARIADIC, "solve(eq, x): roots of a polynomial equation or the solution of linear equations; S = solve(eqs, vars) is a struct, [a, b] = solve(...)", solve),
    pure("limit", 1, 4, "limit(f, x, a): the limit as x -> a (a may be Inf)", limit),
    pure("taylor", 1, VARIADIC, "taylor(f, x, a, 'Order', n): Taylor polynomial (terms below (x-a)^n; n = 6 by default)", taylor),
    pure("pretty", 1, 1, "pretty(f): show f in two dimensions (fractions stacked, exponents raised)", pretty),
    pure("latex", 1, 1, "latex(f): the LaTeX text of f", latex),
    pure("vpa", 1, 2, "vpa(f, d): numbers in f as decimals of d significant digits (at most 16 here)", vpa),
    pure("isAlways", 1, 1, "isAlways(cond): whether a symbolic equation or inequality holds for all values", is_always),
    pure("symvar", 1, 2, "symvar(f): the symbols in f, sorted; symvar(f, n): the n closest to x", symvar),
    pure("coeffs", 1, 3, "coeffs(p, x): non-zero coefficients, lowest degree first; coeffs(p, x, 'All'): all, highest first", coeffs),
    pure("sym2poly", 1, 1, "sym2poly(p): coefficients of a polynomial as doubles, highest power first", sym2poly),
    pure("poly2sym", 1, 2, "poly2sym(c, x): the polynomial with coefficients c (highest power first)", poly2sym),
    pure("numden", 1, 1, "[n, d] = numden(f): numerator and denominator", numden),
    pure("lhs", 1, 1, "lhs(eq): the left side of an equation", lhs),
    pure("rhs", 1, 1, "rhs(eq): the right side of an equation", rhs),
    pure("assume", 1, 2, "assume(x, 'positive'), assume(x > 0), assume(x >= 0), assume(x, 'clear'): replace what is assumed of x", assume),
    pure("assumeAlso", 1, 2, "assumeAlso(x, 'positive'), assumeAlso(x >= 0): add to what is assumed of x", assume_also),
    pure("assumptions", 0, 1, "assumptions(): what is assumed, as relations", assumptions),
    pure("heaviside", 1, 1, "heaviside(x): the unit step (1/2 at 0)", heaviside),
    pure("dirac", 1, 1, "dirac(x): the Dirac delta (Inf at 0, else 0)", dirac),
    higher("matlabFunction", 1, VARIADIC, "matlabFunction(f, 'Vars', {t, y}): a fast numeric function handle computing f", matlab_function),
];

/// Symbolic meanings of names that also have numeric ones.
#[rustfmt::skip]
pub const OVERLOADS: &[(&str, PureFn)] = &[
    ("diff", diff),
    ("double", double),
    ("char", char_fn),
    ("isequal", isequal),
    ("factor", factor),
    ("sin", sym_sin), ("cos", sym_cos), ("tan", sym_tan), ("exp", sym_exp),
    ("log", sym_log), ("sqrt", sym_sqrt), ("abs", sym_abs), ("sign", sym_sign),
    ("asin", sym_asin), ("acos", sym_acos), ("atan", sym_atan), ("sinh", sym_sinh),
    ("cosh", sym_cosh), ("tanh", sym_tanh), ("heaviside", sym_heaviside), ("dirac", sym_dirac),
    ("sum", sym_sum), ("prod", sym_prod), ("real", sym_real), ("imag", sym_imag),
];

/// Each element of a symbolic argument through `f`, with the result
/// checked (`log(sym(0))` is refused by `check`).
fn map_elements(args: &[Value], f: &dyn Fn(&Expr) -> Expr) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    sym_value(s.map(&mut |e| {
        let out = f(e);
        cas::check(&out)?;
        Ok(out)
    })?)
}

macro_rules! elementary {
    ($($name:ident => $func:expr),* $(,)?) => {$(
        fn $name(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
            map_elements(args, &|e| Expr::call($func, vec![e.clone()]))
        }
    )*};
}

elementary! {
    sym_sin => Func::Sin, sym_cos => Func::Cos, sym_tan => Func::Tan, sym_exp => Func::Exp,
    sym_log => Func::Log, sym_abs => Func::Abs, sym_sign => Func::Sign, sym_asin => Func::Asin,
    sym_acos => Func::Acos, sym_atan => Func::Atan, sym_sinh => Func::Sinh, sym_cosh => Func::Cosh,
    sym_tanh => Func::Tanh, sym_heaviside => Func::Heaviside, sym_dirac => Func::Dirac,
}

fn sym_sqrt(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    map_elements(args, &|e| Expr::pow(e.clone(), Expr::frac(1, 2)))
}

fn sym_real(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    map_elements(args, &|e| cas::solve::re_im(e).0)
}

fn sym_imag(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    map_elements(args, &|e| cas::solve::re_im(e).1)
}

/// `sum`/`prod` of a symbolic vector, or of each column of a matrix.
fn reduce(args: &[Value], combine: fn(Vec<Expr>) -> Expr) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let (r, c) = s.size();
    if r == 1 || c == 1 {
        return sym_value(SymValue::scalar(combine(s.elements().to_vec())));
    }
    let cols = (0..c)
        .map(|j| combine(s.elements()[j * r..(j + 1) * r].to_vec()))
        .collect();
    sym_value(SymValue::matrix(1, c, cols))
}

fn sym_sum(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    reduce(args, Expr::add)
}

fn sym_prod(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    reduce(args, Expr::mul)
}

/// `heaviside(x)` for numbers: 0, 1/2 at 0, 1 (MATLAB's convention).
fn heaviside(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let a = args[0].to_array()?;
    let out: Vec<f64> = a
        .re()
        .iter()
        .map(|&x| {
            if x > 0.0 {
                1.0
            } else if x < 0.0 {
                0.0
            } else if x == 0.0 {
                0.5
            } else {
                f64::NAN
            }
        })
        .collect();
    one(Value::from_array(Array::new(a.rows(), a.cols(), out)))
}

/// `dirac(x)` for numbers: Inf at 0, 0 elsewhere.
fn dirac(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let a = args[0].to_array()?;
    let out: Vec<f64> = a
        .re()
        .iter()
        .map(|&x| {
            if x == 0.0 {
                f64::INFINITY
            } else if x.is_nan() {
                f64::NAN
            } else {
                0.0
            }
        })
        .collect();
    one(Value::from_array(Array::new(a.rows(), a.cols(), out)))
}

fn one(v: Value) -> EvalResult<Outputs> {
    Ok(Outputs::One(v))
}

/// A symbolic result, checked (depth, division by zero, huge powers).
fn sym_value(s: SymValue) -> EvalResult<Outputs> {
    for e in s.elements().iter().chain(s.rhs().unwrap_or(&[])) {
        cas::check(e)?;
    }
    one(s.into_value())
}

/// The expression of a 1×1 argument.
fn scalar_arg(v: &Value, func: &str) -> EvalResult<Expr> {
    let s = to_sym(v)?;
    s.as_scalar().cloned().ok_or_else(|| {
        invalid(format!(
            "{func}: expected a scalar, not a {}x{} array",
            s.size().0,
            s.size().1
        ))
    })
}

/// A symbol argument (`x` or `'x'`).
fn symbol_arg(v: &Value, func: &str) -> EvalResult<String> {
    if let Ok(text) = v.to_str(func) {
        return Ok(text);
    }
    let e = scalar_arg(v, func)?;
    e.as_symbol().map(str::to_string).ok_or_else(|| {
        invalid(format!(
            "{func}: '{}' is not a symbolic variable",
            cas::to_matlab(&e)
        ))
    })
}

/// MATLAB's default variable: the symbol closest to `x` in the alphabet
/// (after `x` wins a tie), or the formal argument of a function.
fn default_var(s: &SymValue) -> Option<String> {
    if let Some(v) = s.vars().and_then(|v| v.first()) {
        return Some(v.to_string());
    }
    ranked_by_closeness(s.symbols())
        .into_iter()
        .next()
        .map(|n| n.to_string())
}

fn ranked_by_closeness(mut names: Vec<Rc<str>>) -> Vec<Rc<str>> {
    let key = |n: &Rc<str>| {
        let c = n.chars().next().unwrap_or('x').to_ascii_lowercase() as i32;
        let d = c - 'x' as i32;
        (d.abs(), d < 0, n.clone())
    };
    names.sort_by_key(key);
    names
}

// ------------------------------------------------------------ creation

fn facts_from(word: &str) -> EvalResult<Option<Facts>> {
    Ok(Some(match word {
        "positive" => Facts {
            positive: true,
            nonnegative: true,
            real: true,
            ..Facts::default()
        },
        "nonnegative" => Facts {
            nonnegative: true,
            real: true,
            ..Facts::default()
        },
        "real" | "rational" => Facts {
            real: true,
            ..Facts::default()
        },
        "integer" => Facts {
            integer: true,
            real: true,
            ..Facts::default()
        },
        "clear" => return Ok(None),
        other => {
            return Err(invalid(format!(
                "unknown assumption '{other}': use positive, nonnegative, real, integer or clear"
            )))
        }
    }))
}

fn sym(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    if let Some(flag) = args.get(1) {
        let word = flag.to_str("sym")?;
        let name = s
            .as_scalar()
            .and_then(|e| e.as_symbol().map(str::to_string))
            .ok_or_else(|| invalid("sym: an assumption needs a variable name"))?;
        let facts = facts_from(&word)?.unwrap_or_default();
        ctx.assumptions.set(&name, facts);
    }
    sym_value(s)
}

/// `syms` (called by the compiled `syms` command with its words): the new
/// values, in the order `parse_syms` lists the names.
fn syms(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let words: Vec<String> = args
        .iter()
        .map(|a| a.to_str("syms"))
        .collect::<EvalResult<_>>()?;
    let decl = parse_syms(&words).map_err(invalid)?;
    let facts = match &decl.flag {
        Some(f) => facts_from(f)?,
        None => None,
    };
    let mut out = Vec::new();
    for (name, vars) in &decl.names {
        if decl.flag.is_some() {
            ctx.assumptions.set(name, facts.unwrap_or_default());
        }
        let value = match vars {
            Some(vars) => {
                let arg = vars
                    .first()
                    .map(|v| Expr::sym(v))
                    .unwrap_or_else(|| Expr::int(0));
                SymValue::function(
                    SymValue::scalar(Expr::fun(name, 0, arg)),
                    vars.iter().map(|v| Rc::from(v.as_str())).collect(),
                )
            }
            None => SymValue::scalar(Expr::sym(name)),
        };
        out.push(value.into_value());
    }
    Ok(Outputs::Many(out))
}

// ------------------------------------------------------------ calculus

fn diff(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    // diff(f), diff(f, n), diff(f, t), diff(f, t, n), diff(f, t, t, ...).
    let mut var = None;
    let mut mentions = 0u32;
    let mut count = None;
    for a in &args[1..] {
        match a {
            Value::Num(n) => {
                if *n < 0.0 || n.fract() != 0.0 || *n > 1000.0 {
                    return Err(invalid(
                        "diff: the order must be a non-negative integer up to 1000",
                    ));
                }
                if count.is_some() {
                    return Err(invalid("diff: give the order once"));
                }
                count = Some(*n as u32);
            }
            other => {
                let v = symbol_arg(other, "diff")?;
                if var.as_ref().is_some_and(|w| *w != v) {
                    return Err(invalid("diff: mixed partial derivatives are not supported"));
                }
                var = Some(v);
                mentions += 1;
            }
        }
    }
    let order = count.unwrap_or(mentions.max(1));
    let Some(var) = var.or_else(|| default_var(&f)) else {
        // A constant: its derivative is 0.
        return sym_value(f.map(&mut |_| Ok(Expr::int(0)))?);
    };
    sym_value(
        f.map(&mut |e| cas::differentiate_n_bounded(e, &var, order).map_err(EvalError::from))?,
    )
}

fn subs(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let mut functions: Vec<(Expr, Expr)> = Vec::new();
    let (old, new): (Vec<String>, SymValue) = if args.len() == 2 {
        let v = default_var(&f).ok_or_else(|| invalid("subs: no variable to substitute"))?;
        (vec![v], to_sym(&args[1])?)
    } else {
        let olds: Vec<Expr> = match &args[1] {
            Value::Cell(c) => c
                .data
                .iter()
                .map(|v| match v.to_str("subs") {
                    Ok(text) => Ok(Expr::sym(&text)),
                    Err(_) => scalar_arg(v, "subs"),
                })
                .collect::<EvalResult<Vec<_>>>()?,
            v if v.is_string() => vec![Expr::sym(&v.to_str("subs")?)],
            v => to_sym(v)?.elements().to_vec(),
        };
        // Unknown functions and their derivatives (`x(t)`, `diff(x, t)`)
        // stand in for placeholder symbols while substituting.
        let mut names = Vec::with_capacity(olds.len());
        for (k, o) in olds.iter().enumerate() {
            match (o.as_symbol(), o.node()) {
                (Some(name), _) => names.push(name.to_string()),
                (None, cas::Node::Fun(..)) => {
                    let holder = format!("\u{1}subs{k}");
                    functions.push((o.clone(), Expr::sym(&holder)));
                    names.push(holder);
                }
                _ => {
                    return Err(invalid(
                        "subs: the old values must be symbolic variables or functions such as x(t) and diff(x(t), t)",
                    ))
                }
            }
        }
        let new = match &args[2] {
            Value::Cell(c) => {
                let parts = c
                    .data
                    .iter()
                    .map(|v| scalar_arg(v, "subs"))
                    .collect::<EvalResult<Vec<_>>>()?;
                SymValue::matrix(1, parts.len(), parts)
            }
            v => to_sym(v)?,
        };
        (names, new)
    };
    let body = SymValue::matrix(f.size().0, f.size().1, f.elements().to_vec());
    let body = match (f.rhs(), f.relation()) {
        (Some(r), Some(rel)) => SymValue::relations(body, rel, r.to_vec()),
        _ => body,
    };
    // Refused past the node limit, counted no further than it: `e =
    // subs(e, x, e^2 + x)` doubles the tree at each call (its shared
    // subtrees count every time, as every later walk visits them), and
    // without this the walks took minutes by the thirtieth.
    let limit = crate::budget::limits().nodes;
    let checked = |e: Expr| -> EvalResult<Expr> {
        if !e.size_within(limit) {
            return Err(cas::CasError::TooManyNodes {
                what: "the result of subs",
                limit,
            }
            .into());
        }
        cas::check(&e)?;
        Ok(e)
    };
    let body = if functions.is_empty() {
        body
    } else {
        body.map(&mut |e| {
            Ok(e.map_bottom_up(
                &mut |node| match functions.iter().find(|(from, _)| *from == node) {
                    Some((_, to)) => to.clone(),
                    None => node,
                },
            ))
        })?
    };
    // subs(x^2, x, [1 2 3]): one old symbol, many values, scalar f.
    if old.len() == 1 && new.elements().len() > 1 && f.elements().len() == 1 {
        let (r, c) = new.size();
        let data = new
            .elements()
            .iter()
            .map(|v| {
                checked(cas::substitute(
                    &body.elements()[0],
                    &[(old[0].as_str(), v.clone())],
                ))
            })
            .collect::<EvalResult<Vec<_>>>()?;
        return sym_value(SymValue::matrix(r, c, data));
    }
    if old.len() != new.elements().len() {
        return Err(invalid(format!(
            "subs: {} old values but {} new ones",
            old.len(),
            new.elements().len()
        )));
    }
    let pairs: Vec<(&str, Expr)> = old
        .iter()
        .map(String::as_str)
        .zip(new.elements().iter().cloned())
        .collect();
    sym_value(body.map(&mut |e| checked(cas::substitute(e, &pairs)))?)
}

fn simplify(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let a = ctx.assumptions.clone();
    sym_value(f.map(&mut |e| Ok(cas::simplify(e, &a)))?)
}

fn expand(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    sym_value(f.map(&mut |e| Ok(cas::expand(e)?))?)
}

/// MATLAB's `factor` of a symbolic expression: a row of its factors
/// (repeated factors repeat; the numeric content first, unless it is 1).
fn factor(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let e = scalar_arg(&args[0], "factor")?;
    if let Some(n) = e.as_number().and_then(|n| n.as_i64()) {
        // factor(sym(12)) = [2, 2, 3]
        let mut out = Vec::new();
        let mut m = n.unsigned_abs();
        if n < 0 {
            out.push(Expr::int(-1));
        }
        let mut p = 2u64;
        while p * p <= m {
            while m % p == 0 {
                out.push(Expr::int(p as i64));
                m /= p;
            }
            p += 1;
        }
        if m > 1 || out.is_empty() {
            out.push(Expr::int(m as i64));
        }
        let n = out.len();
        return sym_value(SymValue::matrix(1, n, out));
    }
    let var = match args.get(1) {
        Some(v) => Some(symbol_arg(v, "factor")?),
        None => match e.symbols().as_slice() {
            [one] => Some(one.to_string()),
            _ => None,
        },
    };
    let (n, d) = cas::numer_denom(&e);
    let list = |p: &Expr| -> Vec<Expr> {
        match var.as_deref().and_then(|v| cas::factor_list(p, v)) {
            Some((content, factors)) => {
                let mut out = Vec::new();
                if !content.is_one() {
                    out.push(Expr::num(content));
                }
                for (f, m) in factors {
                    out.extend(std::iter::repeat_n(f, m as usize));
                }
                out
            }
            None => vec![cas::factor(p)],
        }
    };
    let mut out = list(&n);
    if !d.is_int(1) {
        out.extend(list(&d).into_iter().map(|f| Expr::pow(f, Expr::int(-1))));
    }
    let k = out.len();
    sym_value(SymValue::matrix(1, k, out))
}

fn collect(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let var = match args.get(1) {
        Some(v) => symbol_arg(v, "collect")?,
        None => default_var(&f).unwrap_or_else(|| "x".into()),
    };
    sym_value(f.map(&mut |e| Ok(cas::collect(e, &var)))?)
}

fn solve(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let eqs = to_sym(&args[0])?;
    let mut vars: Vec<String> = Vec::new();
    for a in &args[1..] {
        match a {
            Value::Cell(c) => {
                for v in &c.data {
                    vars.push(symbol_arg(v, "solve")?);
                }
            }
            v if v.is_string() => {
                let text = v.to_str("solve")?;
                // Name-value options such as 'Real', true are accepted and ignored.
                if matches!(
                    text.as_str(),
                    "Real" | "ReturnConditions" | "IgnoreAnalyticConstraints" | "MaxDegree"
                ) {
                    break;
                }
                vars.push(text);
            }
            v => {
                for e in to_sym(v)?.elements() {
                    vars.push(
                        e.as_symbol()
                            .map(str::to_string)
                            .ok_or_else(|| invalid("solve: variables must be symbols"))?,
                    );
                }
            }
        }
    }
    let zeros = eqs.as_zeros();
    if vars.is_empty() {
        let ranked = ranked_by_closeness(eqs.symbols());
        let n = zeros.len().min(ranked.len());
        let mut chosen: Vec<Rc<str>> = ranked.into_iter().take(n.max(1)).collect();
        chosen.sort();
        vars = chosen.iter().map(|s| s.to_string()).collect();
    }
    if vars.is_empty() {
        return Err(invalid("solve: no variable to solve for"));
    }
    if let ([eq], [x]) = (zeros.as_slice(), vars.as_slice()) {
        let roots = match cas::solve_polynomial(eq, x) {
            Ok(r) => {
                if r.iter().any(|root| !root.exact) {
                    ctx.warn(&format!(
                        "solve: no exact roots found for {}; the roots shown are numeric",
                        cas::to_matlab(eq)
                    ));
                }
                r.into_iter().map(|r| r.value).collect::<Vec<_>>()
            }
            Err(cas::CasError::NotPolynomial { .. }) => {
                // Not a polynomial: maybe linear in x after all (a*x = b).
                cas::solve_linear(std::slice::from_ref(eq), &[x.as_str()])?
            }
            Err(e) => return Err(e.into()),
        };
        let n = roots.len();
        return sym_value(SymValue::matrix(n, 1, roots));
    }
    let names: Vec<&str> = vars.iter().map(String::as_str).collect();
    let values = cas::solve_linear(&zeros, &names)?;
    if nargout > 1 {
        return Ok(Outputs::Many(
            values
                .into_iter()
                .map(|v| SymValue::scalar(v).into_value())
                .collect(),
        ));
    }
    let mut s = Struct::new();
    for (name, v) in vars.iter().zip(values) {
        s.set(name, SymValue::scalar(v).into_value());
    }
    one(Value::Struct(Rc::new(s)))
}

fn point_of(v: &Value) -> EvalResult<Point> {
    if let Value::Num(x) = v {
        if x.is_infinite() {
            return Ok(if *x > 0.0 {
                Point::PlusInfinity
            } else {
                Point::MinusInfinity
            });
        }
    }
    Ok(Point::At(scalar_arg(v, "limit")?))
}

fn limit(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let rest: Vec<&Value> = args[1..]
        .iter()
        .filter(|v| {
            !(v.is_string() && matches!(v.to_str("limit").as_deref(), Ok("left" | "right")))
        })
        .collect();
    let (var, point) = match rest.as_slice() {
        [] => (default_var(&f), Point::At(Expr::int(0))),
        [a] => (default_var(&f), point_of(a)?),
        [x, a, ..] => (Some(symbol_arg(x, "limit")?), point_of(a)?),
    };
    let Some(var) = var else {
        return sym_value(f);
    };
    let a = ctx.assumptions.clone();
    sym_value(f.map(&mut |e| Ok(cas::limit_under(e, &var, &point, &a)?))?)
}

fn taylor(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let mut positional = Vec::new();
    let mut order = 6u32;
    let mut point = None;
    let mut k = 1;
    while k < args.len() {
        let a = &args[k];
        if a.is_string()
            && matches!(
                a.to_str("taylor").as_deref(),
                Ok("Order" | "ExpansionPoint")
            )
        {
            let value = args
                .get(k + 1)
                .ok_or_else(|| invalid("taylor: a name needs a value"))?;
            if a.to_str("taylor").as_deref() == Ok("Order") {
                let n = value.to_f64("taylor order")?;
                if n < 0.0 || n.fract() != 0.0 {
                    return Err(invalid("taylor: the order must be a non-negative integer"));
                }
                order = n.min(f64::from(u32::MAX)) as u32;
            } else {
                point = Some(scalar_arg(value, "taylor")?);
            }
            k += 2;
            continue;
        }
        positional.push(a);
        k += 1;
    }
    let var = match positional.first() {
        Some(v) => symbol_arg(v, "taylor")?,
        None => default_var(&f).unwrap_or_else(|| "x".into()),
    };
    let a = match (point, positional.get(1)) {
        (Some(p), _) => p,
        (None, Some(v)) => scalar_arg(v, "taylor")?,
        (None, None) => Expr::int(0),
    };
    sym_value(f.map(&mut |e| Ok(cas::taylor(e, &var, &a, order)?))?)
}

// ------------------------------------------------------------ numbers and text

/// The numeric value of a constant expression (complex when it has `i`).
fn evaluate(e: &Expr) -> EvalResult<num_complex::Complex64> {
    let undefined = || {
        type_error(format!(
            "Unable to convert expression containing symbolic variables into double array: {}",
            cas::to_matlab(e)
        ))
    };
    if !e.is_constant() {
        return Err(undefined());
    }
    let (re, im) = cas::solve::re_im(e);
    let re = re.eval_f64(&|_| None).ok_or_else(undefined)?;
    let im = im.eval_f64(&|_| None).ok_or_else(undefined)?;
    Ok(num_complex::Complex64::new(re, im))
}

fn double(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let values = s
        .elements()
        .iter()
        .map(evaluate)
        .collect::<EvalResult<Vec<_>>>()?;
    let (r, c) = s.size();
    one(Value::from_array(Array::from_complex(r, c, &values)))
}

fn char_fn(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let text = if s.size() == (1, 1) {
        super::super::symbolic::element_text(&s, 0)
    } else {
        let rows: Vec<String> = (0..s.size().0)
            .map(|i| {
                let items: Vec<String> = (0..s.size().1)
                    .map(|j| super::super::symbolic::element_text(&s, j * s.size().0 + i))
                    .collect();
                format!("[{}]", items.join(", "))
            })
            .collect();
        if rows.len() == 1 {
            rows[0].clone()
        } else {
            format!("[{}]", rows.join(", "))
        }
    };
    one(Value::str(&text))
}

/// Each element through a printer; a matrix as rows of elements.
fn printed(
    s: &SymValue,
    print: fn(&Expr) -> String,
    row: (&str, &str, &str),
    rows_sep: &str,
) -> String {
    let (r, c) = s.size();
    if r * c == 1 {
        return match (s.rhs(), s.relation()) {
            (Some(rhs), Some(rel)) => format!(
                "{} {} {}",
                print(&s.elements()[0]),
                rel.symbol(),
                print(&rhs[0])
            ),
            _ => print(&s.elements()[0]),
        };
    }
    let lines: Vec<String> = (0..r)
        .map(|i| {
            let items: Vec<String> = (0..c).map(|j| print(&s.elements()[j * r + i])).collect();
            format!("{}{}{}", row.0, items.join(row.1), row.2)
        })
        .collect();
    lines.join(rows_sep)
}

fn pretty(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let text = printed(&s, cas::to_pretty, ("", "    ", ""), "\n\n");
    ctx.print(&format!("{text}\n"));
    Ok(Outputs::None)
}

fn latex(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let (r, c) = s.size();
    let text = if r * c == 1 {
        printed(&s, cas::to_latex, ("", "", ""), "")
    } else {
        format!(
            "\\left(\\begin{{array}}{{{}}}{}\\end{{array}}\\right)",
            "c".repeat(c),
            printed(&s, cas::to_latex, ("", " & ", ""), "\\\\")
        )
    };
    one(Value::str(&text))
}

/// Round to `digits` significant digits.
fn round_to(v: f64, digits: u32) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let text = format!("{:.*e}", digits.saturating_sub(1) as usize, v);
    text.parse().unwrap_or(v)
}

fn vpa(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let digits = match args.get(1) {
        Some(d) => d.to_f64("vpa digits")?,
        None => 32.0,
    };
    if !(1.0..=1000.0).contains(&digits) {
        return Err(invalid("vpa: digits must be from 1 to 1000"));
    }
    // Double precision carries about 16 significant digits; more are not
    // invented.
    let digits = (digits as u32).min(16);
    let mut numeric = |e: &Expr| -> EvalResult<Expr> {
        Ok(e.map_bottom_up(&mut |node| {
            if node.is_constant()
                && node.free_of_i()
                && node.as_number().is_none_or(|n| n.is_exact())
            {
                if let Some(v) = node.eval_f64(&|_| None) {
                    return Expr::num(cas::Number::float(round_to(v, digits)));
                }
            }
            node
        }))
    };
    sym_value(s.map(&mut numeric)?)
}

fn is_always(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let rel = s.relation().unwrap_or(Relation::Eq);
    let zeros = s.as_zeros();
    let mut all = true;
    for d in &zeros {
        let d = cas::simplify(&cas::normal(d), &ctx.assumptions);
        let holds = match rel {
            Relation::Eq => d.is_zero(),
            _ => {
                let sign = ctx.assumptions.sign_of(&d);
                match rel {
                    Relation::Gt => sign == cas::Sign::Positive,
                    Relation::Ge => sign.is_nonnegative(),
                    Relation::Lt => sign == cas::Sign::Negative,
                    _ => matches!(
                        sign,
                        cas::Sign::Negative | cas::Sign::Nonpositive | cas::Sign::Zero
                    ),
                }
            }
        };
        all &= holds;
    }
    one(Value::Bool(all))
}

fn symvar(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let mut names = s.symbols();
    if let Some(n) = args.get(1) {
        let n = n.to_usize("symvar count")?;
        names = ranked_by_closeness(names).into_iter().take(n).collect();
    }
    let data: Vec<Expr> = names.iter().map(|n| Expr::sym(n)).collect();
    let k = data.len();
    sym_value(SymValue::matrix(1, k, data))
}

fn poly_var(f: &SymValue, arg: Option<&Value>, func: &str) -> EvalResult<String> {
    match arg {
        Some(v) => symbol_arg(v, func),
        None => default_var(f).ok_or_else(|| invalid(format!("{func}: no variable"))),
    }
}

fn coeffs(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let e = scalar_arg(&args[0], "coeffs")?;
    let all = args
        .iter()
        .skip(1)
        .any(|a| a.is_string() && a.to_str("coeffs").as_deref() == Ok("All"));
    let var_arg = args
        .get(1)
        .filter(|a| !(a.is_string() && a.to_str("coeffs").as_deref() == Ok("All")));
    let x = poly_var(&f, var_arg, "coeffs")?;
    let c = cas::poly::coefficients(&e, &x)?;
    let out: Vec<Expr> = if all {
        c.into_iter().rev().collect()
    } else {
        c.into_iter().filter(|k| !k.is_zero()).collect()
    };
    let n = out.len();
    sym_value(SymValue::matrix(1, n, out))
}

fn sym2poly(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let e = scalar_arg(&args[0], "sym2poly")?;
    let x = default_var(&f).unwrap_or_else(|| "x".into());
    let c = cas::poly::coefficients(&e, &x)?;
    let values = c
        .iter()
        .rev()
        .map(|k| evaluate(k).map(|z| z.re))
        .collect::<EvalResult<Vec<_>>>()?;
    one(Value::row(values))
}

fn poly2sym(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let c = to_sym(&args[0])?;
    let x = match args.get(1) {
        Some(v) => Expr::sym(&symbol_arg(v, "poly2sym")?),
        None => Expr::sym("x"),
    };
    let low_first: Vec<Expr> = c.elements().iter().rev().cloned().collect();
    sym_value(SymValue::scalar(cas::poly::from_coefficients(
        &low_first, &x,
    )))
}

fn numden(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let e = scalar_arg(&args[0], "numden")?;
    let e = cas::cancel(&e).unwrap_or(e);
    let (n, d) = cas::numer_denom(&e);
    Ok(Outputs::Many(vec![
        SymValue::scalar(n).into_value(),
        SymValue::scalar(d).into_value(),
    ]))
}

fn side(args: &[Value], left: bool) -> EvalResult<Outputs> {
    let s = to_sym(&args[0])?;
    let (r, c) = s.size();
    let data = match s.rhs() {
        Some(rhs) if !left => rhs.to_vec(),
        Some(_) => s.elements().to_vec(),
        None if left => s.elements().to_vec(),
        None => vec![Expr::int(0); r * c],
    };
    sym_value(SymValue::matrix(r, c, data))
}

fn lhs(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    side(args, true)
}

fn rhs(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    side(args, false)
}

// ------------------------------------------------------------ assumptions

/// The symbol and facts an `assume` call states.
fn stated(args: &[Value]) -> EvalResult<(String, Option<Facts>)> {
    if let Some(flag) = args.get(1) {
        let name = symbol_arg(&args[0], "assume")?;
        return Ok((name, facts_from(&flag.to_str("assume")?)?));
    }
    let s = to_sym(&args[0])?;
    let (Some(rel), Some(rhs)) = (s.relation(), s.rhs()) else {
        return Err(invalid(
            "assume: give a condition such as x > 0, or assume(x, 'positive')",
        ));
    };
    let (Some(l), Some(r)) = (s.elements().first(), rhs.first()) else {
        return Err(invalid("assume: empty condition"));
    };
    // x > 0, x >= 0, 0 < x, 0 <= x.
    let (name, rel) = match (l.as_symbol(), r.is_zero(), r.as_symbol(), l.is_zero()) {
        (Some(n), true, _, _) => (n.to_string(), rel),
        (_, _, Some(n), true) => (
            n.to_string(),
            match rel {
                Relation::Lt => Relation::Gt,
                Relation::Le => Relation::Ge,
                Relation::Gt => Relation::Lt,
                Relation::Ge => Relation::Le,
                Relation::Eq => Relation::Eq,
            },
        ),
        _ => {
            return Err(invalid(
                "assume: only x > 0 and x >= 0 (or assume(x, 'positive' | 'nonnegative' | 'real' | 'integer')) are understood",
            ))
        }
    };
    let word = match rel {
        Relation::Gt => "positive",
        Relation::Ge => "nonnegative",
        _ => {
            return Err(invalid(
                "assume: only x > 0 and x >= 0 are understood among relations",
            ))
        }
    };
    Ok((name, facts_from(word)?))
}

fn assume(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let (name, facts) = stated(args)?;
    ctx.assumptions.set(&name, facts.unwrap_or_default());
    Ok(Outputs::None)
}

fn assume_also(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let (name, facts) = stated(args)?;
    let old = ctx.assumptions.get(&name);
    let new = facts.unwrap_or_default();
    ctx.assumptions.set(
        &name,
        Facts {
            positive: old.positive || new.positive,
            nonnegative: old.nonnegative || new.nonnegative,
            real: old.real || new.real,
            integer: old.integer || new.integer,
        },
    );
    Ok(Outputs::None)
}

fn assumptions(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let only = match args.first() {
        Some(v) => Some(symbol_arg(v, "assumptions")?),
        None => None,
    };
    let mut lhs = Vec::new();
    let mut rels = Vec::new();
    for (name, f) in ctx.assumptions.iter() {
        if only.as_deref().is_some_and(|o| o != name) {
            continue;
        }
        if f.positive {
            lhs.push((Expr::sym(name), Relation::Gt));
        } else if f.nonnegative {
            lhs.push((Expr::sym(name), Relation::Ge));
        }
        if f.integer {
            rels.push(format!("in({name}, 'integer')"));
        }
    }
    let n = lhs.len();
    let relation = lhs.first().map_or(Relation::Gt, |(_, r)| *r);
    if lhs.iter().all(|(_, r)| *r == relation) {
        let data: Vec<Expr> = lhs.into_iter().map(|(e, _)| e).collect();
        return sym_value(SymValue::relations(
            SymValue::matrix(1, n, data),
            relation,
            vec![Expr::int(0); n],
        ));
    }
    // Mixed relations: shown as text, one per line.
    let text: Vec<String> = lhs
        .iter()
        .map(|(e, r)| format!("{} {} 0", cas::to_matlab(e), r.symbol()))
        .chain(rels)
        .collect();
    one(Value::str(&text.join("\n")))
}

// ------------------------------------------------------------ comparison

fn isequal(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let first = to_sym(&args[0])?;
    for other in &args[1..] {
        let o = to_sym(other)?;
        if o.size() != first.size() || o.relation() != first.relation() {
            return one(Value::Bool(false));
        }
        let same = |a: &[Expr], b: &[Expr]| {
            a.iter()
                .zip(b)
                .all(|(x, y)| cas::normal(&x.minus(y)).is_zero())
        };
        if !same(first.elements(), o.elements()) {
            return one(Value::Bool(false));
        }
        if let (Some(a), Some(b)) = (first.rhs(), o.rhs()) {
            if !same(a, b) {
                return one(Value::Bool(false));
            }
        }
    }
    one(Value::Bool(true))
}

// ------------------------------------------------------------ matlabFunction

/// `matlabFunction(f, 'Vars', {t, y})`: the MATLAB text of `f` with
/// element-wise operators, compiled once as an anonymous function, so that
/// calling it runs at the speed of hand-written code (the numeric
/// integrators call it).
fn matlab_function(interp: &mut Interp, args: Vec<Value>, _: usize) -> EvalResult<Outputs> {
    let f = to_sym(&args[0])?;
    let mut vars: Option<Vec<String>> = None;
    let mut k = 1;
    while k < args.len() {
        let name = args[k].to_str("matlabFunction")?;
        let value = args
            .get(k + 1)
            .ok_or_else(|| invalid(format!("matlabFunction: '{name}' needs a value")))?;
        match name.to_ascii_lowercase().as_str() {
            "vars" => {
                let list = match value {
                    Value::Cell(c) => c
                        .data
                        .iter()
                        .map(|v| symbol_arg(v, "matlabFunction"))
                        .collect::<EvalResult<Vec<_>>>()?,
                    v if v.is_string() => vec![v.to_str("matlabFunction")?],
                    v => to_sym(v)?
                        .elements()
                        .iter()
                        .map(|e| {
                            e.as_symbol().map(str::to_string).ok_or_else(|| {
                                invalid("matlabFunction: 'Vars' must name symbolic variables")
                            })
                        })
                        .collect::<EvalResult<Vec<_>>>()?,
                };
                vars = Some(list);
            }
            "file" | "outputs" | "optimize" | "sparse" => {}
            other => return Err(invalid(format!("matlabFunction: unknown option '{other}'"))),
        }
        k += 2;
    }
    let vars = match vars {
        Some(v) => v,
        None => {
            // States `Y[k]` become one vector input `Y`.
            let mut names: Vec<String> = Vec::new();
            for n in f.symbols() {
                let base = match n.split_once('[') {
                    Some((b, k)) if k.ends_with(']') => b.to_string(),
                    _ => n.to_string(),
                };
                if !names.contains(&base) {
                    names.push(base);
                }
            }
            names
        }
    };
    // A vector input `Y` stands for the states `Y[1]`, `Y[2]`, … that
    // odeToVectorField writes.
    let is_input = |s: &str| {
        vars.iter().any(|v| {
            v == s
                || s.strip_prefix(v.as_str())
                    .and_then(|rest| rest.strip_prefix('['))
                    .and_then(|rest| rest.strip_suffix(']'))
                    .is_some_and(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
        })
    };
    for e in f.elements() {
        if let Some(missing) = e.symbols().iter().find(|s| !is_input(s)) {
            return Err(invalid(format!(
                "matlabFunction: '{missing}' occurs in the expression but is not among the input variables"
            )));
        }
    }
    let (r, c) = f.size();
    let text_of = |k: usize| cas::to_matlab(&f.elements()[k]);
    let body = if r * c == 1 {
        text_of(0)
    } else {
        let rows: Vec<String> = (0..r)
            .map(|i| {
                (0..c)
                    .map(|j| text_of(j * r + i))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect();
        format!("[{}]", rows.join("; "))
    };
    let body = states_as_indexing(&body, &vars);
    let handle = interp.compile_anonymous(&vars, &body, true)?;
    one(handle)
}

/// The printed body with each state symbol `Y[k]` of an input `Y`
/// written `Y(k)`. Symbols print verbatim and `[` follows no name in
/// MATLAB text otherwise, so the rewrite touches states only.
fn states_as_indexing(body: &str, vars: &[String]) -> String {
    let mut out = body.to_string();
    for v in vars {
        let open = format!("{v}[");
        let mut result = String::with_capacity(out.len());
        let mut rest = out.as_str();
        while let Some(at) = rest.find(&open) {
            let before_ok = rest[..at]
                .chars()
                .next_back()
                .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
            let after = &rest[at + open.len()..];
            let digits = after.bytes().take_while(u8::is_ascii_digit).count();
            if before_ok && digits > 0 && after[digits..].starts_with(']') {
                result.push_str(&rest[..at]);
                result.push_str(&format!("{v}({})", &after[..digits]));
                rest = &after[digits + 1..];
            } else {
                result.push_str(&rest[..at + open.len()]);
                rest = after;
            }
        }
        result.push_str(rest);
        out = result;
    }
    out
}
