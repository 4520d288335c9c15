//! Printing expressions in MATLAB syntax, so that the text parses back to
//! the same `Expr`.
//!
//! Owns: the textual form `3/2*sin(4*t)`, `x^2 - 2*x + 1`,
//! `exp(-t)*cos(2*t)`, `sqrt(3)`: a coefficient first (as `p/q*`),
//! negative powers as division, exponent 1/2 as `sqrt`, and `-` for
//! negative terms. Terms print in canonical order with the constant last.
//! It must not change the expression.

use super::expr::{Constant, Expr, Node};
use super::number::Number;

/// MATLAB text of an expression.
pub fn to_matlab(e: &Expr) -> String {
    let mut out = String::new();
    write_sum(&mut out, e);
    out
}

fn write_number(out: &mut String, n: &Number) {
    match n.as_rational() {
        Some(r) if r.is_integer() => out.push_str(&r.numer().to_string()),
        Some(r) => out.push_str(&format!("{}/{}", r.numer(), r.denom())),
        None => {
            let v = n.to_f64();
            if v.fract() == 0.0 && v.abs() < 1e15 {
                // Keep floats visibly inexact.
                out.push_str(&format!("{v:.1}"));
            } else {
                out.push_str(&format!("{v}"));
            }
        }
    }
}

/// The exponents of a term's symbols (integer powers only), and its
/// total degree. Constants come after every symbolic term: irrational ones
/// (`sqrt(3)`, `pi`) at -1, numbers at -2 and imaginary ones at -3, so
/// that a polynomial ends with its constant and a complex number reads
/// `a + b*i`; an unknown function counts its derivative order.
fn monomial(t: &Expr) -> (i64, Vec<(&str, i64)>) {
    fn walk<'a>(t: &'a Expr, out: &mut Vec<(&'a str, i64)>) -> i64 {
        match t.node() {
            Node::Sym(s) => {
                out.push((s, 1));
                1
            }
            Node::Pow(b, e) => match (b.node(), e.as_number().and_then(Number::as_i64)) {
                (Node::Sym(s), Some(k)) => {
                    out.push((s, k));
                    k
                }
                _ => 0,
            },
            Node::Fun(_, order, _) => i64::from(*order),
            Node::Mul(f) => f.iter().map(|x| walk(x, out).max(0)).sum(),
            _ => 0,
        }
    }
    let mut vars = Vec::new();
    let symbolic = !t.is_constant();
    let mut d = walk(t, &mut vars);
    if !symbolic {
        d = if !t.free_of_i() {
            -3
        } else if t.as_number().is_some() {
            -2
        } else {
            -1
        };
    }
    vars.sort();
    (d, vars)
}

/// Terms of a sum in textbook order: decreasing total degree, ties broken
/// lexicographically by symbol name with higher powers first (graded
/// lexicographic order: `a^3 + 3*a^2*b + 3*a*b^2 + b^3`), constants last,
/// imaginary constants after real ones.
pub(crate) fn ordered_terms(terms: &[Expr]) -> Vec<&Expr> {
    type Keyed<'a> = (i64, Vec<(&'a str, i64)>, &'a Expr);
    let mut keyed: Vec<Keyed> = terms
        .iter()
        .map(|t| {
            let (d, v) = monomial(t);
            (d, v, t)
        })
        .collect();
    keyed.sort_by(|a, b| {
        b.0.cmp(&a.0).then_with(|| {
            for (x, y) in a.1.iter().zip(&b.1) {
                let o = x.0.cmp(y.0).then(y.1.cmp(&x.1));
                if o != std::cmp::Ordering::Equal {
                    return o;
                }
            }
            b.1.len().cmp(&a.1.len())
        })
    });
    keyed.into_iter().map(|(_, _, t)| t).collect()
}

/// Where a factor prints in a product: numbers and surds, then `pi`, then
/// symbols and their powers, then exponentials, then sums, then other
/// functions, then unknown functions, and `i` last (`sqrt(3)*exp(2*t)*
/// sin(2*sqrt(3)*t)`, `exp(-t)*(C1*cos(2*t) + C2*sin(2*t))`, `2*sqrt(3)*i`).
fn factor_rank(f: &Expr) -> u8 {
    let (b, _) = f.split_power();
    match b.node() {
        Node::Num(_) => 0,
        Node::Const(Constant::I) => 9,
        Node::Const(_) => 1,
        Node::Sym(_) => 2,
        Node::Call(super::expr::Func::Exp, _) => 3,
        Node::Add(_) => 4,
        Node::Call(..) => 5,
        Node::Fun(..) => 6,
        _ => 7,
    }
}

/// Factors by rank; functions of the same rank by argument, so that
/// `sin(a)*cos(b) + cos(a)*sin(b)` reads as a textbook writes it.
fn print_order(a: &Expr, b: &Expr) -> std::cmp::Ordering {
    factor_rank(a).cmp(&factor_rank(b)).then_with(|| {
        match (a.split_power().0.node(), b.split_power().0.node()) {
            (Node::Call(f, x), Node::Call(g, y)) if factor_rank(a) == 5 => x
                .first()
                .zip(y.first())
                .map_or(std::cmp::Ordering::Equal, |(x, y)| x.cmp_canonical(y))
                .then(f.cmp(g)),
            _ => std::cmp::Ordering::Equal,
        }
    })
}

/// A product split for printing: the rational coefficient, the factors
/// above the bar and those below it (with positive exponents), each in
/// print order.
pub(crate) struct Fraction {
    /// The numeric coefficient.
    pub coefficient: Number,
    /// Factors with positive (or symbolic) exponents.
    pub numer: Vec<Expr>,
    /// Factors that had negative numeric exponents, now positive.
    pub denom: Vec<Expr>,
}

/// Split a term into a [`Fraction`].
pub(crate) fn fraction(e: &Expr) -> Fraction {
    let (coefficient, rest) = e.split_coefficient();
    let factors = match rest.node() {
        Node::Mul(f) => f.clone(),
        _ if rest.is_int(1) => Vec::new(),
        _ => vec![rest.clone()],
    };
    let mut numer = Vec::new();
    let mut denom = Vec::new();
    for f in factors {
        let (b, x) = f.split_power();
        match x.as_number() {
            Some(n) if n.is_negative() => denom.push(Expr::pow(b, Expr::num(n.neg()))),
            _ => numer.push(f),
        }
    }
    numer.sort_by(print_order);
    denom.sort_by(print_order);
    Fraction {
        coefficient,
        numer,
        denom,
    }
}

/// Precedence levels of the printed forms.
const SUM: u8 = 1;
const PRODUCT: u8 = 2;
const POWER: u8 = 3;

fn level(e: &Expr) -> u8 {
    match e.node() {
        Node::Add(_) => SUM,
        Node::Mul(_) => PRODUCT,
        Node::Num(n) if n.is_negative() => SUM,
        Node::Num(n) if n.as_rational().is_some_and(|r| !r.is_integer()) => PRODUCT,
        Node::Pow(..) => POWER,
        _ => 4,
    }
}

fn write_at(out: &mut String, e: &Expr, min: u8) {
    if level(e) < min {
        out.push('(');
        write_sum(out, e);
        out.push(')');
    } else {
        write_sum(out, e);
    }
}

fn write_sum(out: &mut String, e: &Expr) {
    match e.node() {
        Node::Add(terms) => {
            // Textbook order: decreasing degree, the constant last.
            let ordered = ordered_terms(terms);
            for (k, t) in ordered.iter().enumerate() {
                let (c, rest) = t.split_coefficient();
                if k == 0 {
                    write_product(out, t);
                } else if c.is_negative() {
                    out.push_str(" - ");
                    write_product(out, &Expr::mul(vec![Expr::num(c.neg()), rest]));
                } else {
                    out.push_str(" + ");
                    write_product(out, t);
                }
            }
        }
        _ => write_product(out, e),
    }
}

fn write_product(out: &mut String, e: &Expr) {
    if !matches!(e.node(), Node::Mul(_)) {
        return write_power(out, e);
    }
    let Fraction {
        coefficient,
        numer,
        denom,
    } = fraction(e);
    if coefficient.is_negative() {
        out.push('-');
    }
    let mag = coefficient.abs();
    let factors = |out: &mut String, list: &[Expr], first: bool| {
        for (k, f) in list.iter().enumerate() {
            if k > 0 || !first {
                out.push('*');
            }
            write_at(out, f, POWER);
        }
    };
    match mag.as_rational() {
        // `3/2*sin(4*t)`: a rational coefficient leads when nothing is
        // below the bar...
        // (and when a sum is below it, since `2*(x + y)` would read back as
        // `2*x + 2*y`)...
        Some(r)
            if denom.is_empty()
                || r.is_integer()
                || denom
                    .iter()
                    .any(|d| matches!(d.split_power().0.node(), Node::Add(_))) =>
        {
            let lead = !mag.is_one() || numer.is_empty();
            if lead {
                write_number(out, &mag);
            }
            factors(out, &numer, !lead);
        }
        // ...and splits across it otherwise: `F*t/(2*m*wn)`, `1/(2*sqrt(x))`.
        Some(r) => {
            let p = Number::Rational(r.numer().clone().into());
            let q = Number::Rational(r.denom().clone().into());
            let lead = !p.is_one() || numer.is_empty();
            if lead {
                write_number(out, &p);
            }
            factors(out, &numer, !lead);
            let mut below = vec![Expr::num(q)];
            below.extend(denom);
            write_denominator(out, &below);
            return;
        }
        None => {
            write_number(out, &mag);
            factors(out, &numer, false);
        }
    }
    if !denom.is_empty() {
        write_denominator(out, &denom);
    }
}

/// `/x`, `/x^2`, `/(2*m*wn)`.
fn write_denominator(out: &mut String, below: &[Expr]) {
    out.push('/');
    if below.len() == 1 {
        write_at(out, &below[0], POWER);
        return;
    }
    out.push('(');
    for (k, f) in below.iter().enumerate() {
        if k > 0 {
            out.push('*');
        }
        write_at(out, f, POWER);
    }
    out.push(')');
}

fn write_power(out: &mut String, e: &Expr) {
    match e.node() {
        Node::Pow(b, x) => {
            if x.as_number() == Some(&Number::frac(1, 2)) {
                out.push_str("sqrt(");
                write_sum(out, b);
                out.push(')');
                return;
            }
            if let Some(n) = x.as_number().filter(|n| n.is_negative()) {
                out.push_str("1/");
                write_at(out, &Expr::pow(b.clone(), Expr::num(n.neg())), POWER);
                return;
            }
            write_at(out, b, POWER + 1);
            out.push('^');
            write_at(out, x, POWER + 1);
        }
        _ => write_atom(out, e),
    }
}

fn write_atom(out: &mut String, e: &Expr) {
    match e.node() {
        Node::Num(n) => write_number(out, n),
        Node::Const(Constant::Pi) => out.push_str("pi"),
        Node::Const(Constant::E) => out.push_str("exp(1)"),
        Node::Const(Constant::I) => out.push('i'),
        Node::Sym(s) => out.push_str(s),
        Node::Call(f, args) => {
            out.push_str(f.name());
            out.push('(');
            for (k, a) in args.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                write_sum(out, a);
            }
            out.push(')');
        }
        Node::Fun(name, order, arg) => match (order, arg.as_symbol()) {
            (0, _) => {
                out.push_str(name);
                out.push('(');
                write_sum(out, arg);
                out.push(')');
            }
            (n, Some(v)) => {
                out.push_str(&format!("diff({name}({v}), {v}"));
                if *n > 1 {
                    out.push_str(&format!(", {n}"));
                }
                out.push(')');
            }
            // A derivative at a point: the legacy condition notation.
            (n, None) => {
                out.push('D');
                if *n > 1 {
                    out.push_str(&n.to_string());
                }
                out.push_str(name);
                out.push('(');
                write_sum(out, arg);
                out.push(')');
            }
        },
        _ => write_sum(out, e),
    }
}
