//! The scalar fast lane: arithmetic on real double scalars without
//! building `Value`s.
//!
//! Owns: `Scalar`, a compact form of an expression made only of real
//! constants, variables, one-subscript reads of real arrays and `+ - * / ^`
//! and unary minus, and its evaluation to `Option<f64>`. Evaluation only
//! reads the frame, so when it meets anything else at run time (a matrix,
//! a complex result, an index out of range) it answers `None` and the
//! interpreter evaluates the ordinary tree instead — same result, errors
//! included. `Y(i-1)` becomes one `ElemOffset` instruction (a peephole
//! superinstruction), which is what makes the seeds' Euler loops fast.
//! It must not change any result the general path would give.

use std::rc::Rc;

use super::array::NumClass;
use super::compile::{Node, Slot};
use super::ops::pow_real;
use super::value::Value;
use crate::syntax::ast::{BinOp, UnOp};

/// Arithmetic operators of the fast lane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScalarOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*` or `.*`
    Mul,
    /// `/` or `./`
    Div,
    /// `^` or `.^`
    Pow,
}

/// A real-scalar expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Scalar {
    /// A real constant.
    Const(f64),
    /// A variable that must hold a real scalar.
    Slot(Slot),
    /// `a(k)`: element `k` of a real array variable.
    Elem {
        /// The array's slot.
        array: Slot,
        /// The 1-based index.
        index: Box<Scalar>,
    },
    /// `a(i + offset)` with `i` a variable: the common `Y(i-1)`.
    ElemOffset {
        /// The array's slot.
        array: Slot,
        /// The index variable's slot.
        index: Slot,
        /// Added to the index.
        offset: f64,
    },
    /// `-x`
    Neg(Box<Scalar>),
    /// `a op b`
    Bin(ScalarOp, Box<Scalar>, Box<Scalar>),
}

/// The fast form of a node, when it has one.
pub fn scalar_form(node: &Node) -> Option<Scalar> {
    match node {
        Node::Const(Value::Num(v)) => Some(Scalar::Const(*v)),
        Node::Var { slot, .. } => Some(Scalar::Slot(*slot)),
        Node::Scalar { fast, .. } => Some(fast.tree().clone()),
        Node::VarIndex {
            slot,
            args,
            uses_end: false,
            ..
        } if args.len() == 1 => {
            let index = scalar_form(&args[0])?;
            Some(match index {
                Scalar::Slot(i) => Scalar::ElemOffset {
                    array: *slot,
                    index: i,
                    offset: 0.0,
                },
                Scalar::Bin(op @ (ScalarOp::Add | ScalarOp::Sub), a, b) => match (*a, *b) {
                    (Scalar::Slot(i), Scalar::Const(c)) => Scalar::ElemOffset {
                        array: *slot,
                        index: i,
                        offset: if op == ScalarOp::Add { c } else { -c },
                    },
                    (a, b) => Scalar::Elem {
                        array: *slot,
                        index: Box::new(Scalar::Bin(op, Box::new(a), Box::new(b))),
                    },
                },
                other => Scalar::Elem {
                    array: *slot,
                    index: Box::new(other),
                },
            })
        }
        Node::Unary {
            op: UnOp::Neg, arg, ..
        } => Some(Scalar::Neg(Box::new(scalar_form(arg)?))),
        Node::Unary {
            op: UnOp::Plus,
            arg,
            ..
        } => scalar_form(arg),
        Node::Binary { op, lhs, rhs, .. } => {
            let op = match op {
                BinOp::Add => ScalarOp::Add,
                BinOp::Sub => ScalarOp::Sub,
                BinOp::Mul | BinOp::MatMul => ScalarOp::Mul,
                BinOp::Div | BinOp::MatDiv => ScalarOp::Div,
                BinOp::Pow | BinOp::MatPow => ScalarOp::Pow,
                _ => return None,
            };
            Some(Scalar::Bin(
                op,
                Box::new(scalar_form(lhs)?),
                Box::new(scalar_form(rhs)?),
            ))
        }
        _ => None,
    }
}

/// Whether wrapping `node` in a fast form pays (it is more than a leaf).
pub fn worth_wrapping(node: &Node) -> bool {
    matches!(
        node,
        Node::Binary { .. } | Node::Unary { .. } | Node::VarIndex { .. }
    )
}

/// A compiled evaluator: reads the frame, answers `None` to step aside.
type Eval = Rc<dyn Fn(&[Option<Value>]) -> Option<f64>>;

/// Deepest tree compiled (the closures recurse once per level).
const MAX_DEPTH: usize = 64;

/// A scalar expression compiled into nested closures, one per node, each
/// specialised to its operator: no dispatch on node kinds at run time and
/// no allocation (closure compilation, as in Feeley and Lapalme's
/// "Using closures for code generation", 1987).
#[derive(Clone)]
pub struct Code {
    tree: Scalar,
    run: Eval,
}

impl std::fmt::Debug for Code {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.tree.fmt(f)
    }
}

impl PartialEq for Code {
    fn eq(&self, other: &Self) -> bool {
        self.tree == other.tree
    }
}

impl Code {
    /// Compile a tree; `None` when it is deeper than `MAX_DEPTH`.
    pub fn new(tree: Scalar) -> Option<Code> {
        let run = compile(&tree, 0)?;
        Some(Code { tree, run })
    }

    /// The tree it came from.
    pub fn tree(&self) -> &Scalar {
        &self.tree
    }
}

fn compile(e: &Scalar, depth: usize) -> Option<Eval> {
    if depth > MAX_DEPTH {
        return None;
    }
    Some(match e {
        Scalar::Const(v) => {
            let v = *v;
            Rc::new(move |_| Some(v))
        }
        Scalar::Slot(s) => {
            let s = *s;
            Rc::new(move |f| slot_f64(f, s))
        }
        Scalar::ElemOffset {
            array,
            index,
            offset,
        } => {
            let (array, index, offset) = (*array, *index, *offset);
            Rc::new(move |f| element(f, array, slot_f64(f, index)? + offset))
        }
        Scalar::Elem { array, index } => {
            let array = *array;
            let index = compile(index, depth + 1)?;
            Rc::new(move |f| element(f, array, index(f)?))
        }
        Scalar::Neg(a) => {
            let a = operand(a, depth + 1)?;
            Rc::new(move |f| Some(-a.eval(f)?))
        }
        Scalar::Bin(op, a, b) => {
            let a = operand(a, depth + 1)?;
            let b = operand(b, depth + 1)?;
            match op {
                ScalarOp::Add => Rc::new(move |f| Some(a.eval(f)? + b.eval(f)?)),
                ScalarOp::Sub => Rc::new(move |f| Some(a.eval(f)? - b.eval(f)?)),
                ScalarOp::Mul => Rc::new(move |f| Some(a.eval(f)? * b.eval(f)?)),
                ScalarOp::Div => Rc::new(move |f| Some(a.eval(f)? / b.eval(f)?)),
                ScalarOp::Pow => Rc::new(move |f| {
                    let (x, y) = (a.eval(f)?, b.eval(f)?);
                    // A negative base to a fractional power is complex.
                    if x < 0.0 && y.is_finite() && (y as i64) as f64 != y {
                        return None;
                    }
                    Some(pow_real(x, y))
                }),
            }
        }
    })
}

/// An operand of an operator: leaves are evaluated in place, without a
/// call through a closure (most operands of `h*(T(i-1) + Y(i-1))` are
/// leaves).
enum Operand {
    Const(f64),
    Slot(Slot),
    ElemOffset {
        array: Slot,
        index: Slot,
        offset: f64,
    },
    Node(Eval),
}

impl Operand {
    #[inline(always)]
    fn eval(&self, f: &[Option<Value>]) -> Option<f64> {
        match self {
            Operand::Const(v) => Some(*v),
            Operand::Slot(s) => slot_f64(f, *s),
            Operand::ElemOffset {
                array,
                index,
                offset,
            } => element(f, *array, slot_f64(f, *index)? + offset),
            Operand::Node(e) => e(f),
        }
    }
}

fn operand(e: &Scalar, depth: usize) -> Option<Operand> {
    Some(match e {
        Scalar::Const(v) => Operand::Const(*v),
        Scalar::Slot(s) => Operand::Slot(*s),
        Scalar::ElemOffset {
            array,
            index,
            offset,
        } => Operand::ElemOffset {
            array: *array,
            index: *index,
            offset: *offset,
        },
        other => Operand::Node(compile(other, depth)?),
    })
}

#[inline(always)]
fn slot_f64(frame: &[Option<Value>], slot: Slot) -> Option<f64> {
    match frame.get(slot) {
        Some(Some(Value::Num(v))) => Some(*v),
        _ => None,
    }
}

#[inline(always)]
fn element(frame: &[Option<Value>], array: Slot, k: f64) -> Option<f64> {
    match frame.get(array) {
        Some(Some(Value::Array(a))) => {
            // `as i64` is one instruction; `as usize` is not.
            let i = k as i64;
            if i < 1 || i as f64 != k || a.class() != NumClass::Double || a.is_complex() {
                return None;
            }
            a.re().get(i as usize - 1).copied()
        }
        Some(Some(Value::Num(v))) if k == 1.0 => Some(*v),
        _ => None,
    }
}

/// Evaluate, or `None` when the general path must decide.
#[inline]
pub fn eval(frame: &[Option<Value>], code: &Code) -> Option<f64> {
    (code.run)(frame)
}
