//! A quick scan before the grammar runs: brackets, quotes and depth.
//!
//! Owns: the errors a recursive-descent parser reports badly or not at all —
//! an unclosed or mismatched bracket (named with the position of its
//! opening), an unterminated string, and input nested so deeply (brackets or
//! runs of prefix operators) that parsing it would exhaust the stack. It
//! tells a quote from a transpose the way MATLAB does: `'` right after a
//! name, a number, a closing bracket, `.` or another `'` transposes;
//! anywhere else it opens a string. It must not build any tree.

use super::error::SyntaxError;
use super::span::{LineIndex, Span};

/// Deepest bracket nesting accepted.
pub const MAX_NESTING: usize = 256;
/// Longest run of prefix operators (`- - ~ + x`) accepted.
pub const MAX_OPERATOR_RUN: usize = 64;

/// Longest source accepted. The grammar's parser holds about 160 bytes
/// per byte of input at its peak (a 10 MB script took 1.6 GB) and cannot
/// be stopped part way, so a 50 MB script would end in a failed
/// allocation; every course script is a few kilobytes.
pub const MAX_SOURCE_BYTES: usize = 8 << 20;

/// Check the length, brackets, quotes and nesting depth of `src`.
pub fn check(src: &str) -> Result<(), SyntaxError> {
    if src.len() > MAX_SOURCE_BYTES {
        let mut at = MAX_SOURCE_BYTES;
        while !src.is_char_boundary(at) {
            at -= 1;
        }
        return Err(SyntaxError::new(
            format!(
                "the script is {} bytes long; odelab reads scripts of at most 8 MiB (split it into several files)",
                src.len()
            ),
            Span::new(at, at),
        ));
    }
    let bytes = src.as_bytes();
    let lines = LineIndex::new(src);
    let mut stack: Vec<(u8, usize)> = Vec::new();
    let mut operator_run = 0usize;
    let mut blocks = 0usize;
    let mut i = 0;
    let mut prev: u8 = b'\n'; // last significant byte, for quote/transpose
    let mut prev_adjacent = false; // whether `prev` touches the current byte
    let mut line_start = true;
    while i < bytes.len() {
        let c = bytes[i];
        // Block comments: `%{` alone on a line, up to `%}` alone on a line.
        if line_start && is_block_open(src, i) {
            i = skip_block_comment(src, i);
            prev = b'\n';
            prev_adjacent = false;
            continue;
        }
        match c {
            b'%' | b'#' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'.' if src[i..].starts_with("...") => {
                // Continuation: the rest of the line is ignored.
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                i += 1;
                prev_adjacent = false;
                continue;
            }
            b'\'' if !(prev_adjacent && is_transposable(prev)) => {
                i = skip_string(src, i, b'\'', &lines)?;
                prev = b'\'';
                prev_adjacent = true;
                line_start = false;
                operator_run = 0;
                continue;
            }
            b'"' => {
                i = skip_string(src, i, b'"', &lines)?;
                prev = b'\'';
                prev_adjacent = true;
                line_start = false;
                operator_run = 0;
                continue;
            }
            b'(' | b'[' | b'{' => {
                if stack.len() >= MAX_NESTING {
                    return Err(SyntaxError::new(
                        format!("nesting too deep: more than {MAX_NESTING} levels of brackets"),
                        Span::new(i, i + 1),
                    ));
                }
                stack.push((c, i));
                operator_run = 0;
            }
            b')' | b']' | b'}' => match stack.pop() {
                Some((open, _)) if closer(open) == c => {}
                Some((open, at)) => {
                    let (line, col) = lines.line_col(at);
                    return Err(SyntaxError::new(
                        format!(
                            "expected `{}` to close `{}` at {line}:{col}, found `{}`",
                            closer(open) as char,
                            open as char,
                            c as char
                        ),
                        Span::new(i, i + 1),
                    ));
                }
                None => {
                    return Err(SyntaxError::new(
                        format!(
                            "unexpected `{}`: there is no `{}` to close",
                            c as char,
                            opener(c) as char
                        ),
                        Span::new(i, i + 1),
                    ));
                }
            },
            b'-' | b'+' | b'~' | b'!' | b'@' => {
                operator_run += 1;
                if operator_run > MAX_OPERATOR_RUN {
                    return Err(SyntaxError::new(
                        format!("too many operators in a row (more than {MAX_OPERATOR_RUN})"),
                        Span::new(i, i + 1),
                    ));
                }
            }
            b' ' | b'\t' | b'\r' => {}
            c if c.is_ascii_alphabetic() && !(prev_adjacent && is_word(prev)) => {
                // A word: block keywords open and `end` closes (outside
                // brackets, where `end` is an index).
                let start = i;
                while i < bytes.len() && is_word(bytes[i]) {
                    i += 1;
                }
                match &src[start..i] {
                    "if" | "for" | "parfor" | "while" | "switch" | "try" | "function" => {
                        blocks += 1;
                        if blocks > MAX_NESTING {
                            return Err(SyntaxError::new(
                                format!("blocks nested too deeply: more than {MAX_NESTING} levels"),
                                Span::new(start, i),
                            ));
                        }
                    }
                    "end" | "endif" | "endfor" | "endwhile" | "endswitch" | "endfunction"
                    | "end_try_catch"
                        if stack.is_empty() =>
                    {
                        blocks = blocks.saturating_sub(1);
                    }
                    _ => {}
                }
                operator_run = 0;
                line_start = false;
                prev = bytes[i - 1];
                prev_adjacent = true;
                continue;
            }
            _ => operator_run = 0,
        }
        if c == b'\n' {
            line_start = true;
        } else if c != b' ' && c != b'\t' {
            line_start = false;
        }
        prev_adjacent = !(c == b' ' || c == b'\t' || c == b'\n' || c == b'\r');
        if prev_adjacent {
            prev = c;
        }
        i += 1;
    }
    if let Some((open, at)) = stack.pop() {
        let (line, col) = lines.line_col(at);
        return Err(SyntaxError::new(
            format!(
                "expected `{}` to close `{}` at {line}:{col}",
                closer(open) as char,
                open as char
            ),
            Span::new(at, at + 1),
        ));
    }
    Ok(())
}

fn is_word(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn is_transposable(prev: u8) -> bool {
    prev.is_ascii_alphanumeric() || matches!(prev, b'_' | b')' | b']' | b'}' | b'.' | b'\'')
}

fn closer(open: u8) -> u8 {
    match open {
        b'(' => b')',
        b'[' => b']',
        _ => b'}',
    }
}

fn opener(close: u8) -> u8 {
    match close {
        b')' => b'(',
        b']' => b'[',
        _ => b'{',
    }
}

/// Skip a quoted string starting at `start`; doubled quotes are escapes.
fn skip_string(
    src: &str,
    start: usize,
    quote: u8,
    lines: &LineIndex,
) -> Result<usize, SyntaxError> {
    let bytes = src.as_bytes();
    let mut i = start + 1;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' | b'\r' => break,
            c if c == quote => {
                if bytes.get(i + 1) == Some(&quote) {
                    i += 2;
                    continue;
                }
                return Ok(i + 1);
            }
            _ => i += 1,
        }
    }
    let (line, col) = lines.line_col(start);
    Err(SyntaxError::new(
        format!(
            "unterminated string starting at {line}:{col}: add a closing `{}`",
            quote as char
        ),
        Span::new(start, start + 1),
    ))
}

fn is_block_open(src: &str, i: usize) -> bool {
    let rest = &src[i..];
    let trimmed = rest.trim_start_matches([' ', '\t']);
    (trimmed.starts_with("%{") || trimmed.starts_with("#{"))
        && trimmed[2..]
            .split('\n')
            .next()
            .is_some_and(|tail| tail.trim().is_empty())
}

fn skip_block_comment(src: &str, start: usize) -> usize {
    let mut offset = start;
    for (n, line) in src[start..].split_inclusive('\n').enumerate() {
        offset += line.len();
        let t = line.trim();
        if n > 0 && (t == "%}" || t == "#}") {
            return offset;
        }
    }
    src.len()
}
