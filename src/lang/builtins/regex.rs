//! A small regular-expression engine for `regexprep` (`search`).
//!
//! Owns: the pattern syntax (MATLAB's common subset: literals, `.`,
//! classes `[a-z]`/`[^...]`, `\d \w \s` and their negations, `^ $`,
//! `\< \>` word edges, groups `(...)` and `(?:...)`, `|`, and the
//! quantifiers `* + ? {m,n}` with lazy `?` forms) and matching by a Pike
//! VM: every thread advances in step, so the time is linear in the text
//! for a given pattern and no input can make it recurse deeply or run
//! away. Look-around and back-references are rejected with an error.
//! `.` matches any character and `^ $` only the ends of the text, as
//! MATLAB's defaults are.

use super::super::error::{invalid, EvalResult};

/// Longest pattern accepted, and most instructions after expanding `{m,n}`.
const MAX_PATTERN: usize = 1000;
const MAX_PROGRAM: usize = 20_000;

// ----------------------------------------------------------------- parse

#[derive(Debug, Clone)]
enum Item {
    Range(char, char),
    Digit(bool),
    Word(bool),
    Space(bool),
}

#[derive(Debug, Clone)]
enum Node {
    Char(char),
    Any,
    Class(Vec<Item>, bool),
    Start,
    End,
    WordStart,
    WordEnd,
    Group(Box<Node>, Option<usize>),
    Concat(Vec<Node>),
    Alt(Vec<Node>),
    Repeat(Box<Node>, usize, Option<usize>, bool),
}

struct Parser<'a> {
    s: &'a [char],
    at: usize,
    groups: usize,
    depth: usize,
}

fn err(msg: impl std::fmt::Display) -> super::super::error::EvalError {
    invalid(format!("regexprep: {msg}"))
}

impl Parser<'_> {
    fn peek(&self) -> Option<char> {
        self.s.get(self.at).copied()
    }

    fn alt(&mut self) -> EvalResult<Node> {
        let mut branches = vec![self.concat()?];
        while self.peek() == Some('|') {
            self.at += 1;
            branches.push(self.concat()?);
        }
        Ok(if branches.len() == 1 {
            branches.remove(0)
        } else {
            Node::Alt(branches)
        })
    }

    fn concat(&mut self) -> EvalResult<Node> {
        let mut items = Vec::new();
        while let Some(c) = self.peek() {
            if c == '|' || c == ')' {
                break;
            }
            let atom = self.atom()?;
            items.push(self.quantified(atom)?);
        }
        Ok(Node::Concat(items))
    }

    fn number(&mut self) -> Option<usize> {
        let start = self.at;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.at += 1;
        }
        let text: String = self.s[start..self.at].iter().collect();
        text.parse().ok()
    }

    fn quantified(&mut self, atom: Node) -> EvalResult<Node> {
        let (min, max) = match self.peek() {
            Some('*') => (0, None),
            Some('+') => (1, None),
            Some('?') => (0, Some(1)),
            Some('{') => {
                let save = self.at;
                self.at += 1;
                let min = self.number();
                let max = if self.peek() == Some(',') {
                    self.at += 1;
                    self.number()
                } else {
                    min
                };
                match (min, self.peek()) {
                    (Some(min), Some('}')) if max.is_none_or(|m| m >= min) => (min, max),
                    _ => {
                        // Not a quantifier: `{` is then a literal.
                        self.at = save;
                        return Ok(atom);
                    }
                }
            }
            _ => return Ok(atom),
        };
        self.at += 1;
        if matches!(
            atom,
            Node::Start | Node::End | Node::WordStart | Node::WordEnd
        ) {
            return Err(err("nothing to repeat"));
        }
        let greedy = if self.peek() == Some('?') {
            self.at += 1;
            false
        } else {
            true
        };
        if matches!(self.peek(), Some('*' | '+' | '?')) {
            return Err(err("possessive or repeated quantifiers are not supported"));
        }
        Ok(Node::Repeat(Box::new(atom), min, max, greedy))
    }

    fn atom(&mut self) -> EvalResult<Node> {
        let Some(c) = self.peek() else {
            return Err(err("unexpected end of pattern"));
        };
        self.at += 1;
        Ok(match c {
            '.' => Node::Any,
            '^' => Node::Start,
            '$' => Node::End,
            '[' => self.class()?,
            '(' => {
                self.depth += 1;
                if self.depth > 100 {
                    return Err(err("groups nested too deeply"));
                }
                let index = if self.s[self.at..].starts_with(&['?', ':']) {
                    self.at += 2;
                    None
                } else if self.peek() == Some('?') {
                    return Err(err("look-around and other (?...) groups are not supported"));
                } else {
                    self.groups += 1;
                    Some(self.groups)
                };
                let inner = self.alt()?;
                if self.peek() != Some(')') {
                    return Err(err("missing )"));
                }
                self.at += 1;
                self.depth -= 1;
                Node::Group(Box::new(inner), index)
            }
            ')' => return Err(err("unmatched )")),
            '*' | '+' | '?' => return Err(err("nothing to repeat")),
            '\\' => match self.escape()? {
                Esc::Char(c) => Node::Char(c),
                Esc::Item(i) => Node::Class(vec![i], false),
                Esc::WordStart => Node::WordStart,
                Esc::WordEnd => Node::WordEnd,
            },
            c => Node::Char(c),
        })
    }

    fn escape(&mut self) -> EvalResult<Esc> {
        let Some(c) = self.peek() else {
            return Err(err("pattern ends with \\"));
        };
        self.at += 1;
        Ok(match c {
            'd' | 'D' => Esc::Item(Item::Digit(c == 'd')),
            'w' | 'W' => Esc::Item(Item::Word(c == 'w')),
            's' | 'S' => Esc::Item(Item::Space(c == 's')),
            '<' => Esc::WordStart,
            '>' => Esc::WordEnd,
            'n' => Esc::Char('\n'),
            't' => Esc::Char('\t'),
            'r' => Esc::Char('\r'),
            'f' => Esc::Char('\u{c}'),
            'v' => Esc::Char('\u{b}'),
            'a' => Esc::Char('\u{7}'),
            'e' => Esc::Char('\u{1b}'),
            '1'..='9' => return Err(err("back-references are not supported")),
            c if c.is_ascii_alphanumeric() => return Err(err(format!("unknown escape \\{c}"))),
            c => Esc::Char(c),
        })
    }

    fn class(&mut self) -> EvalResult<Node> {
        let negated = self.peek() == Some('^');
        if negated {
            self.at += 1;
        }
        let mut items = Vec::new();
        let mut first = true;
        loop {
            let Some(c) = self.peek() else {
                return Err(err("missing ]"));
            };
            self.at += 1;
            // A `]` right after `[` or `[^` is a literal.
            if c == ']' && !first {
                break;
            }
            first = false;
            let lo = match c {
                '\\' => match self.escape()? {
                    Esc::Char(c) => c,
                    Esc::Item(i) => {
                        items.push(i);
                        continue;
                    }
                    _ => return Err(err("\\< and \\> cannot be in a class")),
                },
                c => c,
            };
            let is_range =
                self.peek() == Some('-') && self.s.get(self.at + 1).is_some_and(|&n| n != ']');
            if is_range {
                self.at += 1;
                let hi = match self.peek() {
                    Some('\\') => {
                        self.at += 1;
                        match self.escape()? {
                            Esc::Char(c) => c,
                            _ => return Err(err("bad range in class")),
                        }
                    }
                    Some(c) => {
                        self.at += 1;
                        c
                    }
                    None => return Err(err("missing ]")),
                };
                if hi < lo {
                    return Err(err(format!("bad range {lo}-{hi} in class")));
                }
                items.push(Item::Range(lo, hi));
            } else {
                items.push(Item::Range(lo, lo));
            }
        }
        Ok(Node::Class(items, negated))
    }
}

enum Esc {
    Char(char),
    Item(Item),
    WordStart,
    WordEnd,
}

// --------------------------------------------------------------- compile

#[derive(Debug, Clone)]
enum Inst {
    Char(char),
    Any,
    Class(Vec<Item>, bool),
    Start,
    End,
    WordStart,
    WordEnd,
    Save(usize),
    Split(usize, usize),
    Jmp(usize),
    Match,
}

fn emit(node: &Node, prog: &mut Vec<Inst>) -> EvalResult<()> {
    if prog.len() > MAX_PROGRAM {
        return Err(err("pattern too large once repetitions are expanded"));
    }
    match node {
        Node::Char(c) => prog.push(Inst::Char(*c)),
        Node::Any => prog.push(Inst::Any),
        Node::Class(items, neg) => prog.push(Inst::Class(items.clone(), *neg)),
        Node::Start => prog.push(Inst::Start),
        Node::End => prog.push(Inst::End),
        Node::WordStart => prog.push(Inst::WordStart),
        Node::WordEnd => prog.push(Inst::WordEnd),
        Node::Group(inner, None) => emit(inner, prog)?,
        Node::Group(inner, Some(k)) => {
            prog.push(Inst::Save(2 * k));
            emit(inner, prog)?;
            prog.push(Inst::Save(2 * k + 1));
        }
        Node::Concat(items) => {
            for n in items {
                emit(n, prog)?;
            }
        }
        Node::Alt(branches) => {
            // Split to each branch in order; every branch jumps to the end.
            let mut jumps = Vec::new();
            for (k, b) in branches.iter().enumerate() {
                if k + 1 < branches.len() {
                    let split = prog.len();
                    prog.push(Inst::Split(split + 1, 0));
                    emit(b, prog)?;
                    jumps.push(prog.len());
                    prog.push(Inst::Jmp(0));
                    let next = prog.len();
                    prog[split] = Inst::Split(split + 1, next);
                } else {
                    emit(b, prog)?;
                }
            }
            let end = prog.len();
            for j in jumps {
                prog[j] = Inst::Jmp(end);
            }
        }
        Node::Repeat(inner, min, max, greedy) => {
            for _ in 0..*min {
                emit(inner, prog)?;
            }
            let split = |a: usize, b: usize| {
                if *greedy {
                    Inst::Split(a, b)
                } else {
                    Inst::Split(b, a)
                }
            };
            match max {
                None => {
                    // L: split body, out; body; jmp L
                    let l = prog.len();
                    prog.push(Inst::Jmp(0));
                    emit(inner, prog)?;
                    prog.push(Inst::Jmp(l));
                    let out = prog.len();
                    prog[l] = split(l + 1, out);
                }
                Some(max) => {
                    // (body)? repeated max - min times, each skipping to the end.
                    let mut holes = Vec::new();
                    for _ in *min..*max {
                        holes.push(prog.len());
                        prog.push(Inst::Jmp(0));
                        emit(inner, prog)?;
                        if prog.len() > MAX_PROGRAM {
                            return Err(err("pattern too large once repetitions are expanded"));
                        }
                    }
                    let out = prog.len();
                    for h in holes {
                        prog[h] = split(h + 1, out);
                    }
                }
            }
        }
    }
    Ok(())
}

pub(super) struct Regex {
    prog: Vec<Inst>,
    slots: usize,
    ignore_case: bool,
}

pub(super) fn compile(pattern: &[char], ignore_case: bool) -> EvalResult<Regex> {
    if pattern.len() > MAX_PATTERN {
        return Err(err(format!(
            "patterns are limited to {MAX_PATTERN} characters"
        )));
    }
    let mut p = Parser {
        s: pattern,
        at: 0,
        groups: 0,
        depth: 0,
    };
    let node = p.alt()?;
    if p.at < pattern.len() {
        return Err(err("unmatched )"));
    }
    let mut prog = vec![Inst::Save(0)];
    emit(&node, &mut prog)?;
    prog.push(Inst::Save(1));
    prog.push(Inst::Match);
    Ok(Regex {
        prog,
        slots: 2 * (p.groups + 1),
        ignore_case,
    })
}

// ----------------------------------------------------------------- match

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

fn item_matches(item: &Item, c: char) -> bool {
    match *item {
        Item::Range(lo, hi) => (lo..=hi).contains(&c),
        Item::Digit(yes) => c.is_ascii_digit() == yes,
        Item::Word(yes) => is_word(c) == yes,
        Item::Space(yes) => (c == ' ' || ('\t'..='\r').contains(&c)) == yes,
    }
}

impl Regex {
    fn same(&self, a: char, b: char) -> bool {
        a == b || self.ignore_case && a.to_lowercase().eq(b.to_lowercase())
    }

    fn in_class(&self, items: &[Item], negated: bool, c: char) -> bool {
        let hit = |c: char| items.iter().any(|i| item_matches(i, c));
        let found =
            hit(c) || self.ignore_case && (c.to_lowercase().any(hit) || c.to_uppercase().any(hit));
        found != negated
    }

    /// Follow the instructions that consume nothing from `pc`, adding the
    /// threads that wait on a character (or match) in priority order.
    fn add(
        &self,
        list: &mut Vec<(usize, Vec<usize>)>,
        seen: &mut [bool],
        pc: usize,
        caps: Vec<usize>,
        s: &[char],
        at: usize,
    ) {
        let mut stack = vec![(pc, caps)];
        while let Some((pc, mut caps)) = stack.pop() {
            if seen[pc] {
                continue;
            }
            seen[pc] = true;
            let before = at.checked_sub(1).map(|k| s[k]);
            let after = s.get(at).copied();
            match &self.prog[pc] {
                Inst::Jmp(t) => stack.push((*t, caps)),
                Inst::Split(a, b) => {
                    // The stack is LIFO: push the lower-priority branch first.
                    stack.push((*b, caps.clone()));
                    stack.push((*a, caps));
                }
                Inst::Save(k) => {
                    caps[*k] = at;
                    stack.push((pc + 1, caps));
                }
                Inst::Start if at == 0 => stack.push((pc + 1, caps)),
                Inst::End if at == s.len() => stack.push((pc + 1, caps)),
                Inst::WordStart if after.is_some_and(is_word) && !before.is_some_and(is_word) => {
                    stack.push((pc + 1, caps))
                }
                Inst::WordEnd if before.is_some_and(is_word) && !after.is_some_and(is_word) => {
                    stack.push((pc + 1, caps))
                }
                Inst::Start | Inst::End | Inst::WordStart | Inst::WordEnd => {}
                _ => list.push((pc, caps)),
            }
        }
    }

    /// The leftmost match starting at or after `from`: the capture slots
    /// (usize::MAX where a group did not take part).
    pub(super) fn find(&self, s: &[char], from: usize) -> Option<Vec<usize>> {
        let n = self.prog.len();
        let mut current: Vec<(usize, Vec<usize>)> = Vec::new();
        let mut matched: Option<Vec<usize>> = None;
        for at in from..=s.len() {
            let mut seen = vec![false; n];
            for (pc, _) in &current {
                seen[*pc] = true;
            }
            // A thread started here has the lowest priority: the earlier
            // starts are further left.
            if matched.is_none() {
                let mut fresh = Vec::new();
                let mut seen_fresh = vec![false; n];
                self.add(
                    &mut fresh,
                    &mut seen_fresh,
                    0,
                    vec![usize::MAX; self.slots],
                    s,
                    at,
                );
                current.extend(fresh.into_iter().filter(|(pc, _)| !seen[*pc]));
            }
            if current.is_empty() {
                if matched.is_some() {
                    break;
                }
                continue;
            }
            let mut next = Vec::new();
            let mut seen_next = vec![false; n];
            for (pc, caps) in current.drain(..) {
                let c = s.get(at).copied();
                let step = match (&self.prog[pc], c) {
                    (Inst::Match, _) => {
                        matched = Some(caps);
                        // Lower-priority threads lose to this match.
                        break;
                    }
                    (Inst::Char(x), Some(c)) => self.same(*x, c),
                    (Inst::Any, Some(_)) => true,
                    (Inst::Class(items, neg), Some(c)) => self.in_class(items, *neg, c),
                    _ => false,
                };
                if step {
                    self.add(&mut next, &mut seen_next, pc + 1, caps, s, at + 1);
                }
            }
            current = next;
        }
        matched
    }
}
