//! The syntax tree of the odelab language, with spans on every node.
//!
//! Owns: the plain data the parser produces. It must not know the CAS, the
//! interpreter's values, or pest: it is what both the interpreter and the
//! algebra's lowering read.

use std::rc::Rc;

use super::span::{Span, Spanned};

/// An expression with its span.
pub type SExpr = Spanned<Expr>;

/// Binary operators, as MATLAB writes them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*` (matrix product)
    MatMul,
    /// `.*`
    Mul,
    /// `/` (matrix right division)
    MatDiv,
    /// `./`
    Div,
    /// `\` (matrix left division, solves linear systems)
    MatLeftDiv,
    /// `.\`
    LeftDiv,
    /// `^` (matrix power)
    MatPow,
    /// `.^`
    Pow,
    /// `==`
    Eq,
    /// `~=` or `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `&`
    And,
    /// `|`
    Or,
    /// `&&`
    AndAnd,
    /// `||`
    OrOr,
}

impl BinOp {
    /// The operator as written in source.
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::MatMul => "*",
            BinOp::Mul => ".*",
            BinOp::MatDiv => "/",
            BinOp::Div => "./",
            BinOp::MatLeftDiv => "\\",
            BinOp::LeftDiv => ".\\",
            BinOp::MatPow => "^",
            BinOp::Pow => ".^",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::And => "&",
            BinOp::Or => "|",
            BinOp::AndAnd => "&&",
            BinOp::OrOr => "||",
        }
    }
}

/// Prefix operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnOp {
    /// `-x`
    Neg,
    /// `+x`
    Plus,
    /// `~x` or `!x`
    Not,
}

/// Postfix transposes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Transpose {
    /// `x'`: complex-conjugate transpose.
    Conjugate,
    /// `x.'`: plain transpose.
    Plain,
}

/// How a string literal was quoted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quote {
    /// `'...'`: a char array.
    Single,
    /// `"..."`: a string (treated as a char row in odelab).
    Double,
}

/// An expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A real number literal: its value, and its digits as written (so
    /// that the algebra reads `7450580596990936989` or `0.1` exactly).
    Number(f64, Rc<str>),
    /// An imaginary literal such as `4i`.
    Imag(f64),
    /// A string literal, with its quotes removed and doubled quotes undone.
    Str(String, Quote),
    /// A name.
    Ident(String),
    /// `end` inside an index.
    End,
    /// A bare `:` inside an index (all elements).
    Colon,
    /// `[a b; c d]`: rows of elements.
    Matrix(Vec<Vec<SExpr>>),
    /// `{a, b; c, d}`.
    Cell(Vec<Vec<SExpr>>),
    /// `(e)`: kept so printing reproduces what was written.
    Paren(Box<SExpr>),
    /// A prefix operator.
    Unary(UnOp, Box<SExpr>),
    /// A binary operator.
    Binary(BinOp, Box<SExpr>, Box<SExpr>),
    /// `start:stop` or `start:step:stop`.
    Range {
        /// First value.
        start: Box<SExpr>,
        /// Increment (1 when absent).
        step: Option<Box<SExpr>>,
        /// Last value (inclusive bound).
        stop: Box<SExpr>,
    },
    /// `x'` or `x.'`.
    Transpose(Transpose, Box<SExpr>),
    /// `f(args)`: a call or an index, decided when names are resolved.
    Call(Box<SExpr>, Vec<SExpr>),
    /// `c{args}`.
    CellIndex(Box<SExpr>, Vec<SExpr>),
    /// `s.name`.
    Field(Box<SExpr>, String),
    /// `s.(expr)`.
    DynField(Box<SExpr>, Box<SExpr>),
    /// `@(params) body`.
    AnonFn {
        /// Parameter names (`~` for ignored ones).
        params: Vec<String>,
        /// The body.
        body: Box<SExpr>,
    },
    /// `@name`.
    FuncHandle(String),
}

/// One step of an assignment target: `x(1,2)`, `x{3}`, `x.f`, `x.(n)`.
#[derive(Debug, Clone, PartialEq)]
pub enum Accessor {
    /// `(args)`
    Paren(Vec<SExpr>),
    /// `{args}`
    Brace(Vec<SExpr>),
    /// `.name`
    Field(String),
    /// `.(expr)`
    DynField(SExpr),
}

/// An assignment target.
#[derive(Debug, Clone, PartialEq)]
pub enum LValue {
    /// `~` in `[~, i] = max(x)`.
    Ignore,
    /// A variable, optionally indexed: `x`, `A(2,3)`, `s.f{2}`.
    Var {
        /// The variable.
        name: Spanned<String>,
        /// Accessors applied in order.
        path: Vec<Spanned<Accessor>>,
    },
}

/// A statement with its span.
pub type SStmt = Spanned<Stmt>;

/// A statement.
#[derive(Debug, Clone, PartialEq)]
pub enum Stmt {
    /// A bare expression; displayed as `ans = ...` unless `print` is false.
    Expr {
        /// The expression.
        expr: SExpr,
        /// Whether the result is shown (no trailing `;`).
        print: bool,
    },
    /// `lhs = rhs` or `[a, b] = rhs`.
    Assign {
        /// Targets (one unless written with brackets).
        targets: Vec<Spanned<LValue>>,
        /// Whether the targets were written in brackets.
        bracketed: bool,
        /// The value.
        value: SExpr,
        /// Whether the result is shown.
        print: bool,
    },
    /// Command syntax: `hold on`, `syms x t`.
    Command {
        /// The command name.
        name: Spanned<String>,
        /// Its words, as strings.
        words: Vec<Spanned<String>>,
        /// The whole command as written, for reading it as an expression
        /// when its name is a variable.
        source: String,
        /// Whether a result is shown.
        print: bool,
    },
    /// `if` / `elseif` / `else`.
    If {
        /// (condition, body) for `if` and each `elseif`.
        arms: Vec<(SExpr, Vec<SStmt>)>,
        /// The `else` body.
        otherwise: Option<Vec<SStmt>>,
    },
    /// `for var = values ... end`.
    For {
        /// Loop variable.
        var: Spanned<String>,
        /// Iterated value (its columns).
        values: SExpr,
        /// Body.
        body: Vec<SStmt>,
    },
    /// `while cond ... end`.
    While {
        /// Condition.
        cond: SExpr,
        /// Body.
        body: Vec<SStmt>,
    },
    /// `switch` / `case` / `otherwise`.
    Switch {
        /// The switched value.
        subject: SExpr,
        /// (case value, body).
        cases: Vec<(SExpr, Vec<SStmt>)>,
        /// The `otherwise` body.
        otherwise: Option<Vec<SStmt>>,
    },
    /// `try ... catch err ... end`.
    Try {
        /// Protected body.
        body: Vec<SStmt>,
        /// Variable receiving the error.
        catch_var: Option<Spanned<String>>,
        /// Handler.
        handler: Vec<SStmt>,
    },
    /// `break`.
    Break,
    /// `continue`.
    Continue,
    /// `return`.
    Return,
    /// `global a b`.
    Global(Vec<Spanned<String>>),
    /// `persistent a b`.
    Persistent(Vec<Spanned<String>>),
    /// A `%%` section title (lessons use them).
    Section(String),
}

/// A function defined in a script or file: `function [a, b] = f(x, y)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Function {
    /// Its name.
    pub name: Spanned<String>,
    /// Parameter names (`~` for ignored; `varargin` collects the rest).
    pub params: Vec<Spanned<String>>,
    /// Output names (`varargout` collects the rest).
    pub outputs: Vec<Spanned<String>>,
    /// Body.
    pub body: Vec<SStmt>,
    /// The whole definition.
    pub span: Span,
}

/// A parsed script: top-level statements and the functions it defines.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Program {
    /// Statements, in order.
    pub body: Vec<SStmt>,
    /// Functions, in order of definition.
    pub functions: Vec<Function>,
}
