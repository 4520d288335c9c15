//! LaTeX for expressions, in the style of MATLAB's `latex()`.
//!
//! Owns the LaTeX spelling of each form; the layout (term order, signs,
//! what goes over and under a fraction bar, which bases are bracketed,
//! how a name splits into letter and subscripts) comes from `print.rs`,
//! so that the MATLAB text, the LaTeX and the 2-D form agree. The
//! conventions:
//!
//! - A term is one fraction, as MATLAB prints it: the coefficient's
//!   numerator joins the other factors on top and its denominator the
//!   factors below (`3/2*sin(4*t)` → `\frac{3\,\sin\left(4\,t\right)}{2}`,
//!   `x/(2*y)` → `\frac{x}{2\,y}`); a minus sign stands before the
//!   fraction (`-\frac{x}{2}`). Terms follow each other in textbook order
//!   with a bare `+` or `-` (`x^{2}-2\,x+1`).
//! - Factors are separated by a thin space `\,`; by `\cdot ` when the next
//!   factor starts with a digit, so that two numbers never run together
//!   (`3\cdot 2^{t}`). A sum among other factors is bracketed with
//!   `\left(…\right)`; alone over or under a bar it is not.
//! - Powers: `x^{2}`, a numeric exponent as MATLAB writes it (`x^{2/3}`),
//!   `\sqrt{3}` and `\sqrt[3]{x}` for the exponents 1/2 and 1/n; a base
//!   other than a name without subscript or a number goes in braces,
//!   bracketed when it binds looser than a power
//!   (`{\left(x+1\right)}^{2}`,
//!   `{x_{1}}^{2}`, `{\sin\left(t\right)}^{2}`).
//! - `exp(u)` is `{\mathrm{e}}^{u}`, `e` is `\mathrm{e}`, `pi` is `\pi`,
//!   `i` is `\mathrm{i}`; `log` is `\ln`, `abs` is `\left|x\right|`, `asin`
//!   is `\arcsin`, `dirac` is `\delta`, `sign` and `heaviside` are upright
//!   words; every other argument list is in `\left(…\right)`.
//! - Names: a Greek name is its letter (`theta` → `\theta`), a one-letter
//!   name stays, a longer one is upright (`\mathrm{Fs}`); trailing digits
//!   and `_` parts are subscripts (`x1` → `x_{1}`, `omega_n` →
//!   `\omega _{n}` as MATLAB spaces it).
//! - Unknown functions: `x\left(t\right)`; a derivative in Leibniz form
//!   with an upright d (`\frac{\mathrm{d}}{\mathrm{d}t}\,x\left(t\right)`,
//!   `\frac{\mathrm{d}^{2}}{\mathrm{d}t^{2}}\,x\left(t\right)`), at a point
//!   with primes (`Dx(0)` → `x'\left(0\right)`, the fourth on as
//!   `x^{(4)}\left(0\right)`).
//!
//! It must not change the expression, nor decide a layout question that
//! `print.rs` answers for all printers.

use super::expr::{Constant, Expr, Func, Node};
use super::print::{
    greek_letter, primes, raised_base_needs_parens, root_index, signed_terms, split_name,
    to_matlab, Row, Term,
};

/// LaTeX of an expression (math mode, without delimiters).
pub fn to_latex(e: &Expr) -> String {
    let mut out = String::new();
    for (k, term) in signed_terms(e).iter().enumerate() {
        out.push_str(term.sign(k, false));
        out.push_str(&quotient(term));
    }
    out
}

fn quotient(term: &Term) -> String {
    match term.stacked() {
        (top, None) => product(&top),
        (top, Some(bottom)) => format!("\\frac{{{}}}{{{}}}", product(&top), product(&bottom)),
    }
}

fn product(row: &Row) -> String {
    let factors = row.factors.iter().map(|f| {
        if row.brackets(f) {
            paren(&to_latex(f))
        } else {
            power(f)
        }
    });
    let mut out = String::new();
    for item in row.coefficient.iter().cloned().chain(factors) {
        if !out.is_empty() {
            let digit = item.starts_with(|c: char| c.is_ascii_digit());
            out.push_str(if digit { "\\cdot " } else { "\\," });
        }
        out.push_str(&item);
    }
    out
}

fn paren(inner: &str) -> String {
    format!("\\left({inner}\\right)")
}

fn power(e: &Expr) -> String {
    let Node::Pow(b, x) = e.node() else {
        return atom(e);
    };
    match root_index(x) {
        Some(2) => format!("\\sqrt{{{}}}", to_latex(b)),
        Some(n) => format!("\\sqrt[{n}]{{{}}}", to_latex(b)),
        None => {
            let exponent = match x.as_number() {
                Some(_) => to_matlab(x),
                None => to_latex(x),
            };
            format!("{}^{{{exponent}}}", base(b))
        }
    }
}

fn base(b: &Expr) -> String {
    if raised_base_needs_parens(b) {
        return format!("{{{}}}", paren(&to_latex(b)));
    }
    let bare = match b.node() {
        Node::Num(_) => true,
        Node::Sym(s) => split_name(s).1.is_empty(),
        _ => false,
    };
    if bare {
        atom(b)
    } else {
        format!("{{{}}}", atom(b))
    }
}

fn atom(e: &Expr) -> String {
    match e.node() {
        Node::Const(Constant::Pi) => "\\pi".to_string(),
        Node::Const(Constant::E) => "\\mathrm{e}".to_string(),
        Node::Const(Constant::I) => "\\mathrm{i}".to_string(),
        Node::Sym(s) => symbol(s),
        Node::Call(f, args) => call(*f, args),
        Node::Fun(name, order, arg) => unknown(name, *order, arg),
        // Numbers, and sums or products the caller chose not to bracket.
        _ => to_latex(e),
    }
}

fn call(f: Func, args: &[Expr]) -> String {
    let inner = args.iter().map(to_latex).collect::<Vec<_>>().join(",");
    let name = match f {
        Func::Exp => return format!("{{\\mathrm{{e}}}}^{{{inner}}}"),
        Func::Abs => return format!("\\left|{inner}\\right|"),
        Func::Sin => "\\sin",
        Func::Cos => "\\cos",
        Func::Tan => "\\tan",
        Func::Log => "\\ln",
        Func::Sign => "\\mathrm{sign}",
        Func::Asin => "\\arcsin",
        Func::Acos => "\\arccos",
        Func::Atan => "\\arctan",
        Func::Sinh => "\\sinh",
        Func::Cosh => "\\cosh",
        Func::Tanh => "\\tanh",
        Func::Heaviside => "\\mathrm{heaviside}",
        Func::Dirac => "\\delta",
    };
    format!("{name}{}", paren(&inner))
}

/// `x(t)`, its derivatives, and their values at points.
fn unknown(name: &str, order: u32, arg: &Expr) -> String {
    let f = symbol(name);
    let at = paren(&to_latex(arg));
    match (order, arg.as_symbol()) {
        (0, _) => format!("{f}{at}"),
        (1, Some(v)) => format!(
            "\\frac{{\\mathrm{{d}}}}{{\\mathrm{{d}}{}}}\\,{f}{at}",
            symbol(v)
        ),
        (n, Some(v)) => format!(
            "\\frac{{\\mathrm{{d}}^{{{n}}}}}{{\\mathrm{{d}}{}^{{{n}}}}}\\,{f}{at}",
            symbol(v)
        ),
        (n, None) => match primes(n) {
            Some(marks) => format!("{f}{marks}{at}"),
            None => format!("{f}^{{({n})}}{at}"),
        },
    }
}

fn symbol(name: &str) -> String {
    let (letters, subs) = split_name(name);
    let mut out = word(letters);
    if subs.is_empty() {
        return out;
    }
    if greek_letter(letters).is_some() {
        out.push(' ');
    }
    let subs: Vec<String> = subs.into_iter().map(word).collect();
    out.push_str(&format!("_{{{}}}", subs.join(",")));
    out
}

fn word(w: &str) -> String {
    if greek_letter(w).is_some() {
        format!("\\{w}")
    } else if w.chars().count() == 1 || w.chars().all(|c| c.is_ascii_digit()) {
        w.to_string()
    } else {
        format!("\\mathrm{{{w}}}")
    }
}
