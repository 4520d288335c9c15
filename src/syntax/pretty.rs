//! AST → source text, in the normalised layout Octave uses to display
//! anonymous functions (`@(t, y) [y(2); -16 * y(1)]`).
//!
//! Owns: printing expressions back as code. It must not evaluate anything.

use super::ast::{Expr, Quote, SExpr, Transpose, UnOp};

/// Print an expression as code.
pub fn expr_to_string(e: &SExpr) -> String {
    let mut out = String::new();
    write_expr(&mut out, e, false);
    out
}

fn write_list(out: &mut String, items: &[SExpr], bracketed: bool) {
    for (k, a) in items.iter().enumerate() {
        if k > 0 {
            out.push_str(", ");
        }
        write_expr(out, a, bracketed);
    }
}

fn write_rows(out: &mut String, rows: &[Vec<SExpr>]) {
    for (r, row) in rows.iter().enumerate() {
        if r > 0 {
            out.push_str("; ");
        }
        write_list(out, row, true);
    }
}

/// `bracketed`: inside `[]` or `{}`, where Octave writes `f(x)`; outside
/// them it writes `f (x)`.
fn write_expr(out: &mut String, e: &SExpr, bracketed: bool) {
    match &e.node {
        Expr::Number(v, _) => out.push_str(&format_number(*v)),
        Expr::Imag(v) => {
            out.push_str(&format_number(*v));
            out.push('i');
        }
        Expr::Str(s, Quote::Single) => {
            out.push('\'');
            out.push_str(&s.replace('\'', "''"));
            out.push('\'');
        }
        Expr::Str(s, Quote::Double) => {
            out.push('"');
            out.push_str(&s.replace('"', "\"\""));
            out.push('"');
        }
        Expr::Ident(n) => out.push_str(n),
        Expr::End => out.push_str("end"),
        Expr::Colon => out.push(':'),
        Expr::Matrix(rows) => {
            out.push('[');
            write_rows(out, rows);
            out.push(']');
        }
        Expr::Cell(rows) => {
            out.push('{');
            write_rows(out, rows);
            out.push('}');
        }
        Expr::Paren(inner) => {
            out.push('(');
            write_expr(out, inner, bracketed);
            out.push(')');
        }
        Expr::Unary(op, inner) => {
            out.push(match op {
                UnOp::Neg => '-',
                UnOp::Plus => '+',
                UnOp::Not => '~',
            });
            write_expr(out, inner, bracketed);
        }
        Expr::Binary(op, a, b) => {
            write_expr(out, a, bracketed);
            out.push(' ');
            out.push_str(match op.symbol() {
                "!=" => "~=",
                s => s,
            });
            out.push(' ');
            write_expr(out, b, bracketed);
        }
        Expr::Range { start, step, stop } => {
            write_expr(out, start, bracketed);
            out.push(':');
            if let Some(s) = step {
                write_expr(out, s, bracketed);
                out.push(':');
            }
            write_expr(out, stop, bracketed);
        }
        Expr::Transpose(t, inner) => {
            write_expr(out, inner, bracketed);
            out.push_str(match t {
                Transpose::Conjugate => "'",
                Transpose::Plain => ".'",
            });
        }
        Expr::Call(f, args) => {
            write_expr(out, f, bracketed);
            out.push_str(if bracketed { "(" } else { " (" });
            write_list(out, args, bracketed);
            out.push(')');
        }
        Expr::CellIndex(f, args) => {
            write_expr(out, f, bracketed);
            out.push_str(if bracketed { "{" } else { " {" });
            write_list(out, args, bracketed);
            out.push('}');
        }
        Expr::Field(s, name) => {
            write_expr(out, s, bracketed);
            out.push('.');
            out.push_str(name);
        }
        Expr::DynField(s, name) => {
            write_expr(out, s, bracketed);
            out.push_str(".(");
            write_expr(out, name, bracketed);
            out.push(')');
        }
        Expr::AnonFn { params, body } => {
            out.push_str("@(");
            out.push_str(&params.join(", "));
            out.push_str(") ");
            write_expr(out, body, bracketed);
        }
        Expr::FuncHandle(name) => {
            out.push('@');
            out.push_str(name);
        }
    }
}

/// Shortest text that reads back as the same `f64`.
pub fn format_number(v: f64) -> String {
    if v.is_infinite() {
        return if v > 0.0 { "Inf".into() } else { "-Inf".into() };
    }
    if v.is_nan() {
        return "NaN".into();
    }
    if v == v.trunc() && v.abs() < 1e15 {
        return format!("{}", v as i64);
    }
    let s = format!("{v}");
    if s.len() > 12 {
        let e = format!("{v:e}");
        if e.len() < s.len() {
            return e;
        }
    }
    s
}
