//! The legacy ODE-string sub-language of MATLAB's `dsolve` and the prime
//! notation of textbooks, read leniently as students type them:
//! `D2x + 4Dx + 16x = 0`, `Dx(0) = 6`, `x'' + 16x = 0`, `x'(0) = 6`.
//!
//! Owns: rewriting such a string into ordinary expression syntax —
//! `D2x` → `odelab_D(x, 2)`, `Dx(0)` → `odelab_D(x, 1, 0)`, `x''` the same
//! way, a number juxtaposed with a name or a bracket multiplied (`4Dx`,
//! `16x`, `2(x + 1)`), and `=` read as `==` — then parsing it, with every
//! span mapped back to the text the student typed so carets land on their
//! characters. It must not know what the derivatives mean: the ODE layer
//! reads `odelab_D`.

use super::ast::SExpr;
use super::error::SyntaxError;
use super::span::Span;

/// The call the rewrite uses for a derivative: `odelab_D(name, order)` or
/// `odelab_D(name, order, point)`.
pub const DERIVATIVE: &str = "odelab_D";

/// A rewritten string and, for each of its bytes, the byte of the original
/// it came from.
struct Rewrite {
    text: String,
    origin: Vec<usize>,
}

impl Rewrite {
    fn push(&mut self, s: &str, from: usize) {
        self.text.push_str(s);
        self.origin.extend(std::iter::repeat_n(from, s.len()));
    }

    fn push_char(&mut self, c: char, from: usize) {
        let mut buf = [0u8; 4];
        self.push(c.encode_utf8(&mut buf), from);
    }
}

fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic()
}

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The end of the identifier starting at `i` (exclusive).
fn name_end(chars: &[(usize, char)], mut i: usize) -> usize {
    while i < chars.len() && is_name_char(chars[i].1) {
        i += 1;
    }
    i
}

/// Rewrite legacy text into expression syntax.
fn rewrite(source: &str) -> Rewrite {
    let chars: Vec<(usize, char)> = source.char_indices().collect();
    let mut out = Rewrite {
        text: String::with_capacity(source.len() + 16),
        origin: Vec::with_capacity(source.len() + 16),
    };
    let at = |k: usize| chars.get(k).map(|c| c.1);
    let byte = |k: usize| chars.get(k).map_or(source.len(), |c| c.0);
    let mut i = 0;
    // Whether the previous significant token ends an operand (a number,
    // a name or a closing bracket), for juxtaposition.
    let mut after_number = false;
    let mut after_operand = false;
    while i < chars.len() {
        let (pos, c) = chars[i];
        // A name: maybe a derivative D<k><name>, maybe primed.
        if is_name_start(c)
            && !(after_number && matches!(c, 'e' | 'E') && exponent_follows(&chars, i))
        {
            if after_number || after_operand {
                out.push("*", pos);
            }
            let end = name_end(&chars, i);
            let word: String = chars[i..end].iter().map(|c| c.1).collect();
            let (base, order) = match legacy_derivative(&word) {
                Some((order, base)) => (base.to_string(), Some(order)),
                None => (word.clone(), None),
            };
            // Primes after the name: x'' is the second derivative.
            let mut j = end;
            let mut primes = 0u32;
            while at(j) == Some('\'') {
                primes += 1;
                j += 1;
            }
            let order = match (order, primes) {
                (None, 0) => None,
                (Some(k), p) => Some(k + p),
                (None, p) => Some(p),
            };
            match order {
                None => out.push(&word, pos),
                Some(k) => {
                    out.push(DERIVATIVE, pos);
                    out.push("(", pos);
                    out.push(&base, pos);
                    out.push(&format!(", {k}"), pos);
                    if at(j) == Some('(') {
                        // Dx(0): the point becomes the third argument.
                        out.push(", ", byte(j));
                        i = j + 1;
                        after_number = false;
                        after_operand = false;
                        continue;
                    }
                    out.push(")", byte(j.saturating_sub(1)));
                }
            }
            i = j;
            after_number = false;
            after_operand = true;
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && at(i + 1).is_some_and(|d| d.is_ascii_digit())) {
            if after_operand && !after_number {
                out.push("*", pos);
            }
            // The whole number, exponent included.
            let mut j = i;
            while at(j).is_some_and(|d| d.is_ascii_digit() || d == '.') {
                j += 1;
            }
            if matches!(at(j), Some('e' | 'E')) && exponent_follows(&chars, j) {
                j += 1;
                if matches!(at(j), Some('+' | '-')) {
                    j += 1;
                }
                while at(j).is_some_and(|d| d.is_ascii_digit()) {
                    j += 1;
                }
            }
            for &(at, d) in &chars[i..j] {
                out.push_char(d, at);
            }
            i = j;
            after_number = true;
            after_operand = true;
            continue;
        }
        match c {
            '(' => {
                if after_number || (after_operand && prev_is_close(&out.text)) {
                    out.push("*", pos);
                }
                out.push("(", pos);
                after_operand = false;
            }
            ')' | ']' => {
                out.push_char(c, pos);
                after_operand = true;
            }
            '=' => {
                let prev = out.text.trim_end().chars().last();
                let next = at(i + 1);
                if next == Some('=') {
                    out.push("==", pos);
                    i += 2;
                    after_number = false;
                    after_operand = false;
                    continue;
                }
                if matches!(prev, Some('<' | '>' | '~' | '=')) {
                    out.push("=", pos);
                } else {
                    out.push("==", pos);
                }
                after_operand = false;
            }
            ' ' | '\t' => {
                out.push_char(c, pos);
                i += 1;
                continue;
            }
            _ => {
                out.push_char(c, pos);
                after_operand = false;
            }
        }
        after_number = false;
        i += 1;
    }
    out
}

fn prev_is_close(text: &str) -> bool {
    text.trim_end().ends_with(')')
}

/// Whether `chars[i]` (an `e`/`E` after digits) starts an exponent.
fn exponent_follows(chars: &[(usize, char)], i: usize) -> bool {
    match chars.get(i + 1).map(|c| c.1) {
        Some(d) if d.is_ascii_digit() => true,
        Some('+' | '-') => chars.get(i + 2).is_some_and(|c| c.1.is_ascii_digit()),
        _ => false,
    }
}

/// `D2x` → (2, `x`), `Dx` → (1, `x`), `Dtheta` → (1, `theta`); `None`
/// for a word that is not one (`D` alone, `D2`).
pub fn legacy_derivative(word: &str) -> Option<(u32, &str)> {
    let rest = word.strip_prefix('D')?;
    let digits = rest.chars().take_while(char::is_ascii_digit).count();
    let (order, name) = rest.split_at(digits);
    if !name.chars().next().is_some_and(is_name_start) {
        return None;
    }
    let order = if digits == 0 { 1 } else { order.parse().ok()? };
    if order == 0 {
        return None;
    }
    Some((order, name))
}

/// Parse a legacy ODE string or condition (`D2x + 16x = 0`, `Dx(0) = 6`,
/// `x'' + 16x = 0`) as an expression with `odelab_D` derivative calls;
/// spans point into `source` (shifted by `offset`).
pub fn parse_legacy(source: &str, offset: usize) -> Result<SExpr, SyntaxError> {
    let rw = rewrite(source);
    let map = |p: usize| -> usize {
        let o = rw
            .origin
            .get(p)
            .copied()
            .unwrap_or(source.len())
            .min(source.len());
        o + offset
    };
    let remap = |s: Span| {
        Span::new(
            map(s.start as usize),
            map(s.end.saturating_sub(1) as usize) + 1,
        )
    };
    let mut e = super::parse_expression_at(&rw.text, 0).map_err(|mut err| {
        err.span = remap(err.span);
        err
    })?;
    remap_spans(&mut e, &remap);
    Ok(e)
}

fn remap_spans(e: &mut SExpr, f: &dyn Fn(Span) -> Span) {
    use super::ast::Expr as A;
    e.span = f(e.span);
    match &mut e.node {
        A::Binary(_, a, b) => {
            remap_spans(a, f);
            remap_spans(b, f);
        }
        A::Unary(_, a) | A::Paren(a) | A::Transpose(_, a) => remap_spans(a, f),
        A::Call(g, args) | A::CellIndex(g, args) => {
            remap_spans(g, f);
            args.iter_mut().for_each(|a| remap_spans(a, f));
        }
        A::Matrix(rows) | A::Cell(rows) => {
            rows.iter_mut().flatten().for_each(|a| remap_spans(a, f))
        }
        A::AnonFn { body, .. } => remap_spans(body, f),
        A::Range { .. } | A::Field(..) | A::DynField(..) => {}
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::rewrite;

    fn check(input: &str, expected: &str) {
        assert_eq!(rewrite(input).text, expected, "rewrite of {input:?}");
    }

    #[test]
    fn legacy_forms_rewrite_to_expressions() {
        check("D2x+16*x=0", "odelab_D(x, 2)+16*x==0");
        check("4Dx + 16x", "4*odelab_D(x, 1) + 16*x");
        check("Dx(0)=6", "odelab_D(x, 1, 0)==6");
        check("x(0) = 0", "x(0) == 0");
        check("x'' + 16x = 0", "odelab_D(x, 2) + 16*x == 0");
        check("x'(0) = 6", "odelab_D(x, 1, 0) == 6");
        check(
            "D3y - 1e-3*y = 2(t + 1)",
            "odelab_D(y, 3) - 1e-3*y == 2*(t + 1)",
        );
        check("Dy(pi/2)=1", "odelab_D(y, 1, pi/2)==1");
        check("x <= 1", "x <= 1");
        check("2.5e2x", "2.5e2*x");
    }
}
