//! Printing expressions in MATLAB syntax, so that the text parses back to
//! the same `Expr`.
//!
//! Owns: the textual form `3/2*sin(4*t)`, `x^2 - 2*x + 1`,
//! `exp(-t)*cos(2*t)`, `sqrt(3)`, `x/2`: a coefficient first (as `p/q*`;
//! a unit fraction `1/q` as `/q` after the factors), negative powers as
//! division, exponent 1/2 as `sqrt`, and `-` for negative terms.
//!
//! The order (the same in all three printers):
//! - terms by decreasing total degree in the symbols, ties in graded
//!   lexicographic order (`a^3 + 3*a^2*b + 3*a*b^2 + b^3`); a derivative
//!   counts its order (`diff(x(t), t, 2) + 16*x(t)`); constants last —
//!   irrational ones, then the number, then imaginary ones (`2 + 2*sqrt(3)*i`);
//! - factors: numbers and surds, `pi`, symbols and their powers,
//!   exponentials, sums, other functions, unknown functions, and `i` last
//!   (`sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)`, `exp(-t)*(C1*cos(2*t) +
//!   C2*sin(2*t))`).
//!
//! It also owns the layout decisions the LaTeX (`latex.rs`) and 2-D
//! (`pretty.rs`) printers share with it, so that the three agree: the
//! textbook order of terms and the sign of each, a term split into
//! coefficient, numerator and denominator, which factors and bases need
//! brackets, and how a symbol name splits into a letter and its
//! subscripts. It must not change the expression.

use num_bigint::{BigInt, BigUint};
use num_traits::{One, ToPrimitive};

use super::expr::{Constant, Expr, Func, Node};
use super::number::Number;

/// MATLAB text of an expression.
pub fn to_matlab(e: &Expr) -> String {
    // Room for most answers at once (growing a string step by step cost
    // more than printing it).
    let mut out = String::with_capacity(64);
    write_sum(&mut out, e);
    out
}

/// MATLAB text of an expression, appended to `out`.
pub(crate) fn write_matlab(out: &mut String, e: &Expr) {
    write_sum(out, e);
}

fn write_number(out: &mut String, n: &Number) {
    match n.as_rational() {
        Some(r) if r.is_integer() => write_int(out, r.numer()),
        Some(r) => {
            write_int(out, r.numer());
            out.push('/');
            write_int(out, r.denom());
        }
        None => out.push_str(&float_text(n.to_f64())),
    }
}

/// An integer's decimal digits (a machine word without going through the
/// big integer's radix conversion or the formatter).
fn write_int(out: &mut String, n: &BigInt) {
    match n.to_i64() {
        Some(v) => {
            if v < 0 {
                out.push('-');
            }
            push_u64(out, v.unsigned_abs());
        }
        None => out.push_str(&n.to_string()),
    }
}

/// A magnitude's decimal digits.
fn write_uint(out: &mut String, n: &BigUint) {
    match n.to_u64() {
        Some(v) => push_u64(out, v),
        None => out.push_str(&n.to_string()),
    }
}

fn push_u64(out: &mut String, mut v: u64) {
    let mut digits = [0u8; 20];
    let mut at = digits.len();
    loop {
        at -= 1;
        digits[at] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    for &d in &digits[at..] {
        out.push(char::from(d));
    }
}

/// An inexact number's text, visibly inexact (`2.0`, never `2`), in
/// exponent form beyond Python's `repr` thresholds (below 1e-4, from
/// 1e16): `6.4e-50`, not fifty zeros.
pub(crate) fn float_text(v: f64) -> String {
    let magnitude = v.abs();
    if v.is_finite() && v != 0.0 && !(1e-4..1e16).contains(&magnitude) {
        let text = format!("{v:e}");
        return match text.split_once('e') {
            Some((mantissa, exp)) if !mantissa.contains('.') => format!("{mantissa}.0e{exp}"),
            _ => text,
        };
    }
    if v.fract() == 0.0 && magnitude < 1e15 {
        format!("{v:.1}")
    } else {
        format!("{v}")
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
    match f.base().node() {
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
    factor_rank(a)
        .cmp(&factor_rank(b))
        .then_with(|| match (a.base().node(), b.base().node()) {
            (Node::Call(f, x), Node::Call(g, y)) if factor_rank(a) == 5 => x
                .first()
                .zip(y.first())
                .map_or(std::cmp::Ordering::Equal, |(x, y)| x.cmp_canonical(y))
                .then(f.cmp(g)),
            _ => std::cmp::Ordering::Equal,
        })
}

/// Precedence levels of the printed forms.
const SUM: u8 = 1;
const PRODUCT: u8 = 2;
const POWER: u8 = 3;

/// How tightly the printed form of `e` binds: a sum (or a negative
/// number) loosest, an atom or a call tightest.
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

/// One term of a sum laid out as a signed quotient: `-3*x/y^2` is
/// negative, coefficient 3, numerator `[x]`, denominator `[y^2]`.
pub(crate) struct Term<'a> {
    /// Whether the term prints after a minus sign.
    pub(crate) negative: bool,
    /// The coefficient as it stands in the term, sign included (`None`
    /// for none, an exact 1); it prints by its magnitude.
    coefficient: Option<&'a Number>,
    /// The factors without a negative numeric exponent, in print order
    /// (`print_order`).
    pub(crate) numer: Vec<Expr>,
    /// The factors with a negative numeric exponent, that exponent negated.
    pub(crate) denom: Vec<Expr>,
}

/// The magnitude of a term's coefficient.
enum Magnitude<'a> {
    /// An exact 1 (no coefficient written in the term).
    One,
    /// An exact `p/q`, `p ≠ 0`, by the magnitudes of its parts.
    Exact(&'a BigUint, &'a BigUint),
    /// An inexact value's magnitude.
    Inexact(f64),
}

impl Magnitude<'_> {
    fn is_exact_one(&self) -> bool {
        match self {
            Magnitude::One => true,
            Magnitude::Exact(p, q) => p.is_one() && q.is_one(),
            Magnitude::Inexact(_) => false,
        }
    }
}

impl Term<'_> {
    fn magnitude(&self) -> Magnitude<'_> {
        match self.coefficient {
            None => Magnitude::One,
            Some(c) => match c.as_rational() {
                Some(r) => Magnitude::Exact(r.numer().magnitude(), r.denom().magnitude()),
                None => Magnitude::Inexact(c.to_f64().abs()),
            },
        }
    }

    /// Whether the coefficient must be written: it is not an exact 1, or
    /// nothing else stands in the numerator.
    fn shows_coefficient(&self) -> bool {
        !self.magnitude().is_exact_one() || self.numer.is_empty()
    }

    /// The term as a stacked fraction: the row above the bar, and the
    /// row below it when there is one. The coefficient's numerator (unless
    /// it is a 1 other factors make unnecessary) joins the factors above,
    /// its denominator (unless 1) the factors below; an inexact
    /// coefficient goes whole above.
    pub(crate) fn stacked(&self) -> (Row<'_>, Option<Row<'_>>) {
        let (above, below) = match self.magnitude() {
            Magnitude::One => (self.numer.is_empty().then_some(RowNumber::One), None),
            Magnitude::Exact(p, q) => (
                (!p.is_one() || self.numer.is_empty()).then_some(RowNumber::Exact(p)),
                (!q.is_one()).then_some(RowNumber::Exact(q)),
            ),
            Magnitude::Inexact(v) => (Some(RowNumber::Inexact(v)), None),
        };
        let bar = below.is_some() || !self.denom.is_empty();
        let top = Row {
            coefficient: above,
            factors: &self.numer,
        };
        let bottom = bar.then_some(Row {
            coefficient: below,
            factors: &self.denom,
        });
        (top, bottom)
    }

    /// The sign written before this term when it is the `k`-th: nothing
    /// or `-` before the first, ` + ` or ` - ` between terms (`+`, `-`
    /// when not `spaced`, as LaTeX spaces them itself).
    pub(crate) fn sign(&self, k: usize, spaced: bool) -> &'static str {
        match (k, self.negative, spaced) {
            (0, false, _) => "",
            (0, true, _) | (_, true, false) => "-",
            (_, false, false) => "+",
            (_, true, true) => " - ",
            (_, false, true) => " + ",
        }
    }
}

/// One side of a stacked fraction: a coefficient, then factors.
pub(crate) struct Row<'a> {
    /// The number written first, if any.
    pub(crate) coefficient: Option<RowNumber<'a>>,
    /// The factors after it.
    pub(crate) factors: &'a [Expr],
}

/// The number a row starts with: a part of a coefficient.
pub(crate) enum RowNumber<'a> {
    /// 1 (a coefficient 1 with nothing else above the bar).
    One,
    /// An exact part's magnitude.
    Exact(&'a BigUint),
    /// An inexact coefficient's magnitude.
    Inexact(f64),
}

impl RowNumber<'_> {
    /// Its text, appended to `out`.
    pub(crate) fn write(&self, out: &mut String) {
        match self {
            RowNumber::One => out.push('1'),
            RowNumber::Exact(n) => write_uint(out, n),
            RowNumber::Inexact(v) => out.push_str(&float_text(*v)),
        }
    }

    /// Its text.
    pub(crate) fn text(&self) -> String {
        let mut out = String::new();
        self.write(&mut out);
        out
    }
}

impl Row<'_> {
    /// Whether factor `f` of this row is bracketed: a sum among other
    /// items is; a sum alone over or under a bar is not.
    pub(crate) fn brackets(&self, f: &Expr) -> bool {
        let items = self.factors.len() + usize::from(self.coefficient.is_some());
        matches!(f.node(), Node::Add(_)) && items > 1
    }
}

/// The terms of `e` (one term when it is not a sum) in textbook order
/// (`ordered_terms`), each split into sign and quotient.
pub(crate) fn signed_terms(e: &Expr) -> Vec<Term<'_>> {
    match e.node() {
        Node::Add(terms) => ordered_terms(terms).into_iter().map(split_term).collect(),
        _ => vec![split_term(e)],
    }
}

fn split_term(t: &Expr) -> Term<'_> {
    let (c, factors): (Option<&Number>, &[Expr]) = match t.node() {
        Node::Num(n) => (Some(n), &[]),
        Node::Mul(f) => match f[0].node() {
            Node::Num(n) => (Some(n), &f[1..]),
            _ => (None, f),
        },
        _ => (None, std::slice::from_ref(t)),
    };
    let mut numer = Vec::with_capacity(factors.len());
    let mut denom = Vec::new();
    for f in factors {
        let below = match f.node() {
            // (0^-2 stays as it is: below the bar it would fold to 0.)
            Node::Pow(b, x) if !b.is_zero() => match x.as_number() {
                Some(n) if n.is_int_minus_one() => Some(b.clone()),
                Some(n) if n.is_negative() => Some(Expr::pow(b.clone(), Expr::num(n.neg()))),
                _ => None,
            },
            _ => None,
        };
        match below {
            Some(d) => denom.push(d),
            None => numer.push(f.clone()),
        }
    }
    numer.sort_by(print_order);
    denom.sort_by(print_order);
    Term {
        negative: c.is_some_and(Number::is_negative),
        coefficient: c,
        numer,
        denom,
    }
}

/// `n` when the exponent `x` is exactly `1/n` with `n >= 2`: a root.
pub(crate) fn root_index(x: &Expr) -> Option<u32> {
    let r = x.as_number()?.as_rational()?;
    if !r.numer().is_one() {
        return None;
    }
    r.denom().to_u32().filter(|n| *n >= 2)
}

/// Whether `b` needs parentheses as the base of a raised exponent in the
/// two-dimensional printers: whatever `to_matlab` brackets, and also the
/// forms that print there as a power or an operator (`exp`, a derivative).
pub(crate) fn raised_base_needs_parens(b: &Expr) -> bool {
    match b.node() {
        Node::Call(Func::Exp, _) => true,
        Node::Fun(_, order, arg) => *order > 0 && arg.as_symbol().is_some(),
        _ => level(b) <= POWER,
    }
}

/// A symbol name split for display into its letter part and subscripts,
/// as MATLAB's `latex` reads names: `omega_n` → (`omega`, [`n`]),
/// `x1` → (`x`, [`1`]), `x_1_2` → (`x`, [`1`, `2`]), `t` → (`t`, []).
pub(crate) fn split_name(name: &str) -> (&str, Vec<&str>) {
    // Most names have neither part (`t`, `x`, `omega`).
    if !name.contains('_') && !name.ends_with(|c: char| c.is_ascii_digit()) {
        return (name, Vec::new());
    }
    let mut words = name.split('_').filter(|w| !w.is_empty());
    let first = words.next().unwrap_or(name);
    let mut subs: Vec<&str> = words.collect();
    // Trailing digits of the letter part are a subscript too (`x1`).
    let letters = first.trim_end_matches(|c: char| c.is_ascii_digit());
    if letters.is_empty() || letters.len() == first.len() {
        return (first, subs);
    }
    subs.insert(0, &first[letters.len()..]);
    (letters, subs)
}

/// The Greek letter a word names (`theta` → θ, `Omega` → Ω); only the
/// letters LaTeX has a command for, so that `\theta` is always valid.
pub(crate) fn greek_letter(word: &str) -> Option<char> {
    // (The names are two to seven letters long.)
    if !(2..=7).contains(&word.len()) {
        return None;
    }
    const GREEK: &[(&str, char)] = &[
        ("alpha", 'α'),
        ("beta", 'β'),
        ("gamma", 'γ'),
        ("delta", 'δ'),
        ("epsilon", 'ε'),
        ("zeta", 'ζ'),
        ("eta", 'η'),
        ("theta", 'θ'),
        ("iota", 'ι'),
        ("kappa", 'κ'),
        ("lambda", 'λ'),
        ("mu", 'μ'),
        ("nu", 'ν'),
        ("xi", 'ξ'),
        ("pi", 'π'),
        ("rho", 'ρ'),
        ("sigma", 'σ'),
        ("tau", 'τ'),
        ("upsilon", 'υ'),
        ("phi", 'φ'),
        ("chi", 'χ'),
        ("psi", 'ψ'),
        ("omega", 'ω'),
        ("Gamma", 'Γ'),
        ("Delta", 'Δ'),
        ("Theta", 'Θ'),
        ("Lambda", 'Λ'),
        ("Xi", 'Ξ'),
        ("Pi", 'Π'),
        ("Sigma", 'Σ'),
        ("Upsilon", 'Υ'),
        ("Phi", 'Φ'),
        ("Psi", 'Ψ'),
        ("Omega", 'Ω'),
    ];
    GREEK.iter().find(|(n, _)| *n == word).map(|(_, c)| *c)
}

/// Prime marks for a derivative at a point (`x'(0)`, `x''(0)`,
/// `x'''(0)`); `None` from the fourth on, which the printers write with
/// the order in parentheses.
pub(crate) fn primes(order: u32) -> Option<&'static str> {
    match order {
        1 => Some("'"),
        2 => Some("''"),
        3 => Some("'''"),
        _ => None,
    }
}

/// `e` as an operand binding at least as tightly as `min` (`POWER` or
/// more), bracketed when it binds looser.
fn write_at(out: &mut String, e: &Expr, min: u8) {
    if level(e) < min {
        out.push('(');
        write_sum(out, e);
        out.push(')');
    } else {
        write_power(out, e);
    }
}

fn write_sum(out: &mut String, e: &Expr) {
    for (k, term) in signed_terms(e).iter().enumerate() {
        out.push_str(term.sign(k, true));
        write_term(out, term);
    }
}

/// A term in MATLAB text: a rational coefficient leads when nothing is
/// below the bar (`3/2*sin(4*t)`), or when a bare sum is below it
/// (`2*(x + y)` would read back as `2*x + 2*y`), except that a unit fraction goes below
/// (`x/2`, `pi/4`); otherwise it splits across the bar (`F*t/(2*m*wn)`,
/// `1/(2*sqrt(x))`). Several factors below the bar are grouped: `/(m*wn)`.
fn write_term(out: &mut String, term: &Term) {
    let factors = |out: &mut String, list: &[Expr], first: bool| {
        for (k, f) in list.iter().enumerate() {
            if k > 0 || !first {
                out.push('*');
            }
            write_at(out, f, POWER);
        }
    };
    // Only a bare sum: `/(2*(x + y))` would read back as `1/(2*x + 2*y)`,
    // where `/(2*sqrt(x + y))` and `/(2*(x + y)^2)` read back as printed.
    let sum_below = term.denom.iter().any(|d| matches!(d.node(), Node::Add(_)));
    match term.magnitude() {
        Magnitude::Exact(p, q) if !(term.denom.is_empty() || q.is_one() || sum_below) => {
            let lead = !p.is_one() || term.numer.is_empty();
            if lead {
                write_uint(out, p);
            }
            factors(out, &term.numer, !lead);
            // `/(q*…)`: the coefficient's denominator and the factors below
            // (never alone here: `term.denom` is not empty).
            out.push_str("/(");
            write_uint(out, q);
            for f in &term.denom {
                out.push('*');
                write_at(out, f, POWER);
            }
            out.push(')');
        }
        // `x/2`, `sqrt(13)/2`, `pi/4`: a unit fraction goes below the bar.
        Magnitude::Exact(p, q)
            if p.is_one() && !q.is_one() && !term.numer.is_empty() && term.denom.is_empty() =>
        {
            factors(out, &term.numer, true);
            out.push('/');
            write_uint(out, q);
        }
        magnitude => {
            let lead = term.shows_coefficient();
            if lead {
                match magnitude {
                    Magnitude::One => out.push('1'),
                    Magnitude::Exact(p, q) => {
                        write_uint(out, p);
                        if !q.is_one() {
                            out.push('/');
                            write_uint(out, q);
                        }
                    }
                    Magnitude::Inexact(v) => out.push_str(&float_text(v)),
                }
            }
            factors(out, &term.numer, !lead);
            if !term.denom.is_empty() {
                write_denominator(out, &term.denom);
            }
        }
    }
}

/// `/x`, `/x^2`, `/(2*m*wn)`.
fn write_denominator(out: &mut String, below: &[Expr]) {
    out.push('/');
    if let [one] = below {
        write_at(out, one, POWER);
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
        // (A negative numeric exponent never gets here: `signed_terms`
        // moved it to a denominator.)
        Node::Pow(b, x) => {
            if root_index(x) == Some(2) {
                out.push_str("sqrt(");
                write_sum(out, b);
                out.push(')');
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
