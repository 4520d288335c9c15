//! Syntax: source text → a spanned AST.
//!
//! Owns: the grammar (`grammar/odelab.pest`), the AST, spans and syntax
//! errors. pest's types never leave this module. It must not know about
//! values, the interpreter or the algebra: they read the AST it produces.

pub mod ast;
mod error;
pub mod legacy;
pub mod lenient;
mod parse_error;
mod parser;
mod precheck;
pub use precheck::MAX_SOURCE_BYTES;
pub mod pretty;
mod span;

pub use error::SyntaxError;
pub use parser::{parse_expression_at, parse_program};
pub use span::{LineIndex, Span, Spanned};
