//! Function values: handles to builtins, to user functions, and closures.
//!
//! Owns: `FuncValue`, `Callee` (what a name resolves to) and the compiled
//! form of anonymous functions. It must not run anything.

use std::rc::Rc;

use super::compile::Node;
use super::value::Value;

/// What a function name resolves to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Callee {
    /// A builtin, by its index in the builtin table.
    Builtin(usize),
    /// A user-defined function, by its index in the interpreter's table.
    User(usize),
    /// Nothing of that name (an error when called).
    Unknown(Rc<str>),
}

/// The compiled body of an anonymous function.
#[derive(Debug)]
pub struct AnonCode {
    /// Number of parameters (they occupy the first slots).
    pub n_params: usize,
    /// Whether the last parameter is `varargin` (it collects the rest).
    pub varargin: bool,
    /// Frame size: parameters, then captured variables.
    pub n_slots: usize,
    /// The body expression.
    pub body: Node,
    /// Source text as Octave displays it: `@(t, y) t + y`.
    pub text: String,
}

/// A function handle value.
#[derive(Debug)]
pub enum FuncValue {
    /// `@sin`, `@myfun`.
    Named {
        /// The name as written.
        name: Rc<str>,
        /// What it calls.
        callee: Callee,
    },
    /// `@(x) x + a`, with `a` captured when the handle was made.
    Anon {
        /// The compiled body.
        code: Rc<AnonCode>,
        /// Captured values, for slots `n_params..`.
        captured: Vec<Option<Value>>,
    },
}

impl FuncValue {
    /// The text `func2str` and display show.
    pub fn text(&self) -> String {
        match self {
            FuncValue::Named { name, .. } => format!("@{name}"),
            FuncValue::Anon { code, .. } => code.text.clone(),
        }
    }
}
