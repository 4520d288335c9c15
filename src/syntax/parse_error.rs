//! pest's failures → `SyntaxError`s in the user's words.
//!
//! Owns: naming what the parser expected ("expected `end` to close `if` at
//! 1:1", "unexpected `*`: expected an expression") from pest's rule lists,
//! and what it found instead. It must not parse anything itself.

use super::error::SyntaxError;
use super::parser::Rule;
use super::span::{LineIndex, Span};

pub(super) fn convert_error(src: &str, e: pest::error::Error<Rule>) -> SyntaxError {
    use pest::error::{ErrorVariant, InputLocation};
    let at = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let lines = LineIndex::new(src);
    let found = describe_found(src, at);
    let message = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            let mut wanted: Vec<&str> = positives.iter().filter_map(|r| describe(*r)).collect();
            wanted.sort();
            wanted.dedup();
            if wanted.contains(&"an expression") {
                wanted.retain(|w| *w != "`end`");
            }
            let opener = unclosed_block(src, at);
            if let Some((kw, pos)) = opener.filter(|_| found == "end of input") {
                let (l, c) = lines.line_col(pos);
                format!("expected `end` to close `{kw}` at {l}:{c}")
            } else if wanted.is_empty() {
                format!("unexpected {found}")
            } else if wanted.len() > 4 {
                format!("unexpected {found}: expected an expression or the end of the statement")
            } else {
                format!("unexpected {found}: expected {}", join_or(&wanted))
            }
        }
        ErrorVariant::CustomError { message } => message.clone(),
    };
    let end = src[at..].chars().next().map_or(at, |c| at + c.len_utf8());
    SyntaxError::new(message, Span::new(at, end))
}

fn describe(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::expr | Rule::mexpr | Rule::expr_stmt => "an expression",
        Rule::prefix_op | Rule::number | Rule::ident | Rule::paren | Rule::matrix => {
            "an expression"
        }
        Rule::infix_op => "an operator",
        Rule::terminator => "`;`, `,` or a new line",
        Rule::kw_end => "`end`",
        Rule::call_args | Rule::args => "`(`",
        Rule::fn_params => "`(`",
        Rule::statement | Rule::stmt => "a statement",
        _ => return None,
    })
}

fn describe_found(src: &str, at: usize) -> String {
    match src[at..].chars().next() {
        None => "end of input".to_string(),
        Some('\n') | Some('\r') => "end of line".to_string(),
        // A control character (a NUL in a script) is named, not echoed:
        // written raw, it made the error output binary.
        Some(c) if c.is_control() => format!("control character U+{:04X}", u32::from(c)),
        Some(_) => {
            let word: String = src[at..]
                .chars()
                .take_while(|c| !c.is_whitespace() && !c.is_control())
                .take(12)
                .collect();
            format!("`{word}`")
        }
    }
}

fn join_or(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// The innermost block keyword before `at` that has no matching `end`,
/// by a rough count of keywords (good enough to name the culprit).
fn unclosed_block(src: &str, at: usize) -> Option<(&'static str, usize)> {
    let mut stack: Vec<(&'static str, usize)> = Vec::new();
    let bytes = src.as_bytes();
    let mut i = 0;
    let mut depth = 0i32; // bracket depth: `end` inside brackets is an index
    while i < at.min(src.len()) {
        let c = bytes[i];
        if c == b'%' {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        match c {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            _ => {}
        }
        if c.is_ascii_alphabetic() && (i == 0 || !is_word_byte(bytes[i - 1])) {
            let start = i;
            while i < bytes.len() && is_word_byte(bytes[i]) {
                i += 1;
            }
            let word = &src[start..i];
            match word {
                "if" | "for" | "while" | "switch" | "try" | "function" | "parfor" => {
                    let kw = match word {
                        "if" => "if",
                        "for" | "parfor" => "for",
                        "while" => "while",
                        "switch" => "switch",
                        "try" => "try",
                        _ => "function",
                    };
                    stack.push((kw, start));
                }
                "end" | "endif" | "endfor" | "endwhile" | "endswitch" | "endfunction"
                | "end_try_catch"
                    if depth == 0 =>
                {
                    stack.pop();
                }
                _ => {}
            }
            continue;
        }
        i += 1;
    }
    stack.into_iter().rfind(|(kw, _)| *kw != "function")
}

fn is_word_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}
