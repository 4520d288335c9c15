//! Syntax errors: what went wrong and where, in the user's words.
//!
//! Owns: `SyntaxError`. Rendering (carets, colours, JSON) is `diag`'s job.

use super::span::Span;

/// A problem found while reading source text.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct SyntaxError {
    /// The sentence shown to the user, e.g. "expected `)` to close `(` at 1:4".
    pub message: String,
    /// Where the caret goes.
    pub span: Span,
}

impl SyntaxError {
    /// An error at `span`.
    pub fn new(message: impl Into<String>, span: Span) -> Self {
        SyntaxError {
            message: message.into(),
            span,
        }
    }
}
