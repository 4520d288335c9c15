//! Rendering errors for people: the message, `file:line:col`, the source
//! line and a caret under the problem.
//!
//! Owns: the one place errors become terminal text (and, for front ends
//! that want it, a JSON object). It is written by hand rather than with a
//! diagnostics crate because the output is part of golden lesson
//! transcripts and must be plain, stable text with no colour codes. It must
//! not decide what is an error.

use crate::syntax::{LineIndex, Span};

/// What `diag` needs of an error: its sentence and where it points.
pub trait Report {
    /// The sentence for the user.
    fn message(&self) -> String;
    /// Where the caret goes, when known.
    fn span(&self) -> Option<Span>;
}

/// Render an error with its location and a caret line.
pub fn render(error: &dyn Report, src: &str, file: &str) -> String {
    let mut out = format!("error: {}\n", error.message());
    let Some(span) = error.span() else {
        return out;
    };
    let lines = LineIndex::new(src);
    let start = (span.start as usize).min(src.len());
    let end = (span.end as usize).clamp(start, src.len());
    let (line, col) = lines.line_col(start);
    let text = lines.line_text(line);
    let gutter = line.to_string().len();
    // Show at most a window of a very long line around the caret.
    let (text, col) = window(text, col);
    out.push_str(&format!("{:gutter$}--> {file}:{line}:{col}\n", ""));
    out.push_str(&format!("{:gutter$} |\n", ""));
    out.push_str(&format!("{line} | {}\n", printable(&text)));
    let (end_line, end_col) = lines.line_col(end);
    let width = if end_line == line {
        end_col.saturating_sub(col).max(1)
    } else {
        text.chars().count().saturating_sub(col - 1).max(1)
    };
    out.push_str(&format!(
        "{:gutter$} | {}{}\n",
        "",
        " ".repeat(col - 1),
        "^".repeat(width.min(text.chars().count().saturating_sub(col - 1).max(1)))
    ));
    out
}

/// A source line as it can be shown, one character for one: a tab as a
/// space, other control characters (a NUL) as their pictures (U+2400…),
/// so the caret stays under its column and the output stays text.
fn printable(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            '\t' => ' ',
            c if u32::from(c) < 0x20 => char::from_u32(0x2400 + u32::from(c)).unwrap_or('?'),
            '\u{7f}' => '\u{2421}',
            c => c,
        })
        .collect()
}

/// A window of at most 100 characters of `text` around 1-based column `col`,
/// and the caret's column within it.
fn window(text: &str, col: usize) -> (String, usize) {
    const WIDTH: usize = 100;
    let n = text.chars().count();
    if n <= WIDTH {
        return (text.to_string(), col);
    }
    let start = col.saturating_sub(WIDTH / 2).min(n.saturating_sub(WIDTH));
    let shown: String = text.chars().skip(start).take(WIDTH).collect();
    let prefix = if start > 0 { "..." } else { "" };
    (format!("{prefix}{shown}"), col - start + prefix.len())
}

/// The error as one JSON object: `{"message", "line", "column"}`.
pub fn render_json(error: &dyn Report, src: &str) -> String {
    let (line, col) = match error.span() {
        Some(s) => LineIndex::new(src).line_col(s.start as usize),
        None => (0, 0),
    };
    format!(
        "{{\"message\":{},\"line\":{line},\"column\":{col}}}",
        json_string(&error.message())
    )
}

/// A JSON string literal.
pub fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
