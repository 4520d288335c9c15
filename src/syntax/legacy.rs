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

use super::ast::{Expr, SExpr, UnOp};
use super::error::SyntaxError;
use super::parser::{bp, infix, number};
use super::span::{Span, Spanned};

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
    // Digits only, so parsing fails only past u32::MAX: such an order is
    // still a derivative (refused later for its order), not a name.
    let order = if digits == 0 {
        1
    } else {
        order.parse().unwrap_or(u32::MAX)
    };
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
    let mut e = match quick(&rw.text) {
        Some(e) => e,
        None => super::parse_expression_at(&rw.text, 0).map_err(|mut err| {
            err.span = remap(err.span);
            err
        })?,
    };
    remap_spans(&mut e, &remap);
    Ok(e)
}

/// The rewritten text read directly, when it has the usual shape of an
/// ODE string: numbers, names, calls, brackets, `+ - * / ^` (and their
/// element-wise forms), `==`, spaces. It gives exactly the tree the grammar
/// and its Pratt table give (the same table, `parser::infix` and `bp`),
/// and `None` — leaving the text to the grammar, which also reports every
/// error — at anything else or anything doubtful. The grammar's
/// general-purpose parser costs more than the rest of a numeric `dsolve`.
fn quick(text: &str) -> Option<SExpr> {
    let mut q = Quick {
        s: text.as_bytes(),
        i: 0,
        depth: 0,
    };
    q.ws();
    let e = q.expr()?;
    q.ws();
    (q.i == q.s.len()).then_some(e)
}

/// Deepest bracket nesting `quick` reads (far inside the grammar's limit).
const QUICK_DEPTH: usize = 32;
/// Longest run of signs `quick` reads (far inside the grammar's limit).
const QUICK_SIGNS: usize = 8;

struct Quick<'a> {
    s: &'a [u8],
    i: usize,
    depth: usize,
}

/// The flat sequence the grammar makes of one expression.
enum Token {
    Prefix(UnOp, Span),
    Operand(SExpr),
    Call(Vec<SExpr>, Span),
    Infix(&'static str),
}

/// Whether the grammar reads `word` as a keyword, not an identifier.
fn is_keyword(word: &str) -> bool {
    matches!(
        word,
        "if" | "elseif"
            | "else"
            | "for"
            | "while"
            | "switch"
            | "case"
            | "otherwise"
            | "try"
            | "catch"
            | "function"
            | "break"
            | "continue"
            | "return"
            | "global"
            | "persistent"
            | "endfunction"
            | "endif"
            | "endfor"
            | "endwhile"
            | "endswitch"
            | "end_try_catch"
            | "end"
    )
}

impl Quick<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn at(&self, k: usize) -> Option<u8> {
        self.s.get(self.i + k).copied()
    }

    fn ws(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t')) {
            self.i += 1;
        }
    }

    /// `expr = term (ws infix ws term)*`, then the Pratt table.
    fn expr(&mut self) -> Option<SExpr> {
        let mut tokens = Vec::new();
        self.term(&mut tokens)?;
        loop {
            let save = self.i;
            self.ws();
            let Some(op) = self.infix_op() else {
                self.i = save;
                break;
            };
            tokens.push(op);
            self.ws();
            self.term(&mut tokens)?;
        }
        let mut tokens = tokens.into_iter().peekable();
        let e = pratt(&mut tokens, 0)?;
        tokens.peek().is_none().then_some(e)
    }

    /// An infix operator of the supported set; `None` (and nothing read)
    /// otherwise.
    fn infix_op(&mut self) -> Option<Token> {
        let (op, len): (&'static str, usize) = match (self.peek()?, self.at(1)) {
            (b'=', Some(b'=')) => ("==", 2),
            (b'+', _) => ("+", 1),
            (b'-', _) => ("-", 1),
            (b'*', _) => ("*", 1),
            (b'/', _) => ("/", 1),
            (b'^', _) => ("^", 1),
            (b'.', Some(b'*')) => (".*", 2),
            (b'.', Some(b'/')) => ("./", 2),
            (b'.', Some(b'^')) => (".^", 2),
            _ => return None,
        };
        // `==` must not run on into another `=`, nor `/`, `*` into an
        // operator of the grammar's that this reader does not know.
        if matches!(self.at(len), Some(b'=' | b'\\')) {
            return None;
        }
        self.i += len;
        Some(Token::Infix(op))
    }

    /// `term = (prefix ws)* primary postfix*`.
    fn term(&mut self, tokens: &mut Vec<Token>) -> Option<()> {
        let mut signs = 0;
        while let Some(c @ (b'-' | b'+')) = self.peek() {
            signs += 1;
            if signs > QUICK_SIGNS {
                return None;
            }
            let op = if c == b'-' { UnOp::Neg } else { UnOp::Plus };
            tokens.push(Token::Prefix(op, Span::new(self.i, self.i + 1)));
            self.i += 1;
            self.ws();
        }
        let start = self.i;
        let node = match self.peek()? {
            c if c.is_ascii_digit() || c == b'.' => self.number()?,
            c if c.is_ascii_alphabetic() => {
                while self
                    .peek()
                    .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_')
                {
                    self.i += 1;
                }
                let word = std::str::from_utf8(&self.s[start..self.i]).ok()?;
                if is_keyword(word) {
                    return None;
                }
                Expr::Ident(word.to_string())
            }
            b'(' => {
                self.i += 1;
                self.enter()?;
                self.ws();
                let inner = self.expr()?;
                self.ws();
                self.close()?;
                Expr::Paren(Box::new(inner))
            }
            _ => return None,
        };
        tokens.push(Token::Operand(Spanned::new(node, Span::new(start, self.i))));
        // Postfix: calls only (`f(x)`, `f (x)`); a transpose, a field or a
        // brace is left to the grammar.
        loop {
            match (self.peek(), self.at(1)) {
                (Some(b'\''), _) | (Some(b'{'), _) => return None,
                (Some(b'.'), Some(c)) if c == b'\'' || c == b'(' || c.is_ascii_alphabetic() => {
                    return None
                }
                _ => {}
            }
            let save = self.i;
            self.ws();
            match self.peek() {
                Some(b'(') => {
                    let open = self.i;
                    self.i += 1;
                    self.enter()?;
                    let args = self.args()?;
                    self.close()?;
                    tokens.push(Token::Call(args, Span::new(open, self.i)));
                }
                Some(b'{') => return None,
                _ => {
                    self.i = save;
                    return Some(());
                }
            }
        }
    }

    /// `args = ws (expr (ws , ws expr)*)? ws`, before the closing bracket.
    fn args(&mut self) -> Option<Vec<SExpr>> {
        let mut out = Vec::new();
        self.ws();
        if self.peek() == Some(b')') {
            return Some(out);
        }
        loop {
            out.push(self.expr()?);
            self.ws();
            if self.peek() != Some(b',') {
                return Some(out);
            }
            self.i += 1;
            self.ws();
        }
    }

    fn enter(&mut self) -> Option<()> {
        self.depth += 1;
        (self.depth <= QUICK_DEPTH).then_some(())
    }

    fn close(&mut self) -> Option<()> {
        if self.peek() != Some(b')') {
            return None;
        }
        self.i += 1;
        self.depth -= 1;
        Some(())
    }

    /// `digits (. digits)? (e|E|d|D (+|-)? digits)?` or `. digits …`, not
    /// followed by a letter (an imaginary unit, a name run on); `3.` before
    /// anything but an operator is left to the grammar.
    fn number(&mut self) -> Option<Expr> {
        let start = self.i;
        let digits = |q: &mut Self| {
            let from = q.i;
            while q.peek().is_some_and(|c| c.is_ascii_digit()) {
                q.i += 1;
            }
            q.i - from
        };
        let whole = digits(self);
        if self.peek() == Some(b'.') {
            match self.at(1) {
                Some(c) if c.is_ascii_digit() => {
                    self.i += 1;
                    digits(self);
                }
                // `3.*x`: the dot belongs to the operator.
                Some(b'*' | b'/' | b'^') if whole > 0 => {}
                _ => return None,
            }
        }
        if whole == 0 && self.s.get(start) != Some(&b'.') {
            return None;
        }
        if matches!(self.peek(), Some(b'e' | b'E' | b'd' | b'D')) {
            let sign = usize::from(matches!(self.at(1), Some(b'+' | b'-')));
            if self.at(1 + sign).is_some_and(|c| c.is_ascii_digit()) {
                self.i += 1 + sign;
                digits(self);
            }
        }
        if self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'.')
            && !matches!(
                (self.peek(), self.at(1)),
                (Some(b'.'), Some(b'*' | b'/' | b'^'))
            )
        {
            return None;
        }
        let text = std::str::from_utf8(&self.s[start..self.i]).ok()?;
        // Digits alone (most numbers): the value is the integer they spell,
        // exactly representable, as the grammar's reading gives it.
        if text.len() <= 15 && text.bytes().all(|b| b.is_ascii_digit()) {
            let v: u64 = text.parse().ok()?;
            return Some(Expr::Number(v as f64, std::rc::Rc::from(text)));
        }
        number(text, Span::new(start, self.i)).ok()
    }
}

/// `parser::Pratt::parse` over `Quick`'s tokens: the same binding powers,
/// the same associativity, the same spans.
fn pratt(tokens: &mut std::iter::Peekable<std::vec::IntoIter<Token>>, min_bp: u8) -> Option<SExpr> {
    let mut lhs = match tokens.next()? {
        Token::Prefix(op, sp) => {
            let operand = pratt(tokens, bp::PREFIX.max(min_bp))?;
            let span = sp.to(operand.span);
            Spanned::new(Expr::Unary(op, Box::new(operand)), span)
        }
        Token::Operand(e) => e,
        _ => return None,
    };
    loop {
        let lbp = match tokens.peek() {
            None => break,
            Some(Token::Call(..)) => bp::INDEX,
            Some(Token::Infix(op)) => infix(op)?.1,
            Some(_) => return None,
        };
        if lbp <= min_bp {
            break;
        }
        match tokens.next()? {
            Token::Call(args, sp) => {
                let span = lhs.span.to(sp);
                lhs = Spanned::new(Expr::Call(Box::new(lhs), args), span);
            }
            Token::Infix(op) => {
                let (op, bp) = infix(op)?;
                let rhs = pratt(tokens, bp)?;
                let span = lhs.span.to(rhs.span);
                lhs = Spanned::new(Expr::Binary(op, Box::new(lhs), Box::new(rhs)), span);
            }
            _ => return None,
        }
    }
    Some(lhs)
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
    use super::{quick, rewrite};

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

    /// The quick reader gives the grammar's tree, spans included, or
    /// leaves the text to the grammar.
    fn agrees(text: &str) -> bool {
        let grammar = super::super::parse_expression_at(text, 0);
        match quick(text) {
            Some(e) => {
                assert_eq!(Ok(e), grammar, "quick reading of {text:?}");
                true
            }
            None => false,
        }
    }

    #[test]
    fn quick_reading_is_the_grammars() {
        for text in [
            "odelab_D(x, 2)+16*x==0",
            "4*odelab_D(x, 2) + 8*sqrt(3)*odelab_D(x, 1) + 12*x == 36",
            "odelab_D(x, 1, 0)==6",
            "x(0) == 0",
            "-2^2",
            "2^-2",
            "2^3^2",
            "a - b - c",
            "a/b/c*d",
            "a*-b",
            "- - x",
            "+x",
            "-(x + 1)*y",
            "(((x)))",
            "f (x)",
            "f()",
            "f(a, b , c)",
            "(x)(1)",
            "2(x)",
            "x.^2 .* y ./ z",
            "3.*x",
            "1.5e-3*x",
            "2.5e2*x",
            ".5*x",
            "1e5 + 1E+5 + 1d5",
            "exp(-t)*cos(2*t) + t^2*sin(t)",
            "  D2x  ==  0  ",
            "a == b == c",
            "x_1 + y2",
            "heaviside(t - 1)",
        ] {
            assert!(agrees(text), "{text:?} was left to the grammar");
        }
        // Left to the grammar: what this reader does not know, and errors.
        for text in [
            "x'", "x.'", "[1 2]", "a:b", "x.y", "end", "if", "2i", "4x", "a < b", "'s'", "~x",
            "a ~= b", "a === b", "f(a,)", "(x", "x)", "", "3.", "3.x", "x{1}", "a \\ b", "1 +",
            "a = b", "x % c",
        ] {
            assert!(!agrees(text), "{text:?} read quickly");
        }
    }

    /// Every string of the dsolve corpus, rewritten, reads as the grammar
    /// reads it.
    #[test]
    fn quick_reading_of_the_corpus() {
        let corpus: serde_json::Value =
            serde_json::from_str(include_str!("../../tests/data/dsolve_corpus.json"))
                .expect("the corpus is JSON");
        let mut quick_ones = 0;
        for case in corpus.as_array().into_iter().flatten() {
            for key in ["ode", "conditions"] {
                for text in case[key].as_array().into_iter().flatten() {
                    let text = text.as_str().unwrap_or_default();
                    quick_ones += usize::from(agrees(&rewrite(text).text));
                }
            }
        }
        assert!(quick_ones > 800, "only {quick_ones} read quickly");
    }
}
