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

/// Total degree of a term in its symbols (integer powers only); numbers
/// have degree -1 so that they print last.
fn degree(t: &Expr) -> i64 {
    match t.node() {
        Node::Num(_) => -1,
        Node::Sym(_) => 1,
        Node::Pow(b, e) if matches!(b.node(), Node::Sym(_)) => {
            e.as_number().and_then(Number::as_i64).unwrap_or(0)
        }
        Node::Mul(f) => f.iter().map(|x| degree(x).max(0)).sum(),
        _ => 0,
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
            let mut ordered: Vec<&Expr> = terms.iter().collect();
            ordered.sort_by_key(|t| std::cmp::Reverse(degree(t)));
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
    match e.node() {
        Node::Mul(factors) => {
            let (c, _) = e.split_coefficient();
            let mut numer: Vec<&Expr> = Vec::new();
            let mut denom: Vec<Expr> = Vec::new();
            for f in factors {
                if f.as_number().is_some() {
                    continue;
                }
                let (b, x) = f.split_power();
                match x.as_number() {
                    Some(n) if n.is_negative() => denom.push(Expr::pow(b, Expr::num(n.neg()))),
                    _ => numer.push(f),
                }
            }
            let mut first = true;
            if c.is_negative() {
                out.push('-');
            }
            let mag = if c.is_negative() { c.neg() } else { c.clone() };
            if !mag.is_one() || !mag.is_exact() || numer.is_empty() {
                write_number(out, &mag);
                first = false;
            }
            for f in numer {
                if !first {
                    out.push('*');
                }
                write_at(out, f, POWER);
                first = false;
            }
            for d in denom {
                out.push('/');
                write_at(out, &d, POWER + 1);
            }
        }
        _ => write_power(out, e),
    }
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
                write_at(out, &Expr::pow(b.clone(), Expr::num(n.neg())), POWER + 1);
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
