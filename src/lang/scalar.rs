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

/// One instruction of the flattened (postfix) form.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Const(f64),
    Slot(u32),
    ElemOffset {
        array: u32,
        index: u32,
        offset: f64,
    },
    /// Pops the index.
    Elem(u32),
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

/// Deepest operand stack the flattened form may need.
const STACK: usize = 8;

/// A scalar expression flattened into postfix code for a loop with a small
/// fixed stack (no recursion, no allocation).
#[derive(Debug, Clone, PartialEq)]
pub struct Code {
    tree: Scalar,
    ops: Vec<Op>,
}

impl Code {
    /// Flatten a tree; `None` when it needs a deeper stack than `STACK`.
    pub fn new(tree: Scalar) -> Option<Code> {
        let mut ops = Vec::new();
        let depth = flatten(&tree, &mut ops)?;
        (depth <= STACK).then_some(Code { tree, ops })
    }

    /// The tree it came from.
    pub fn tree(&self) -> &Scalar {
        &self.tree
    }
}

/// Emit postfix code; returns the stack depth needed.
fn flatten(e: &Scalar, ops: &mut Vec<Op>) -> Option<usize> {
    let slot = |s: Slot| u32::try_from(s).ok();
    Some(match e {
        Scalar::Const(v) => {
            ops.push(Op::Const(*v));
            1
        }
        Scalar::Slot(s) => {
            ops.push(Op::Slot(slot(*s)?));
            1
        }
        Scalar::ElemOffset {
            array,
            index,
            offset,
        } => {
            ops.push(Op::ElemOffset {
                array: slot(*array)?,
                index: slot(*index)?,
                offset: *offset,
            });
            1
        }
        Scalar::Elem { array, index } => {
            let d = flatten(index, ops)?;
            ops.push(Op::Elem(slot(*array)?));
            d
        }
        Scalar::Neg(a) => {
            let d = flatten(a, ops)?;
            ops.push(Op::Neg);
            d
        }
        Scalar::Bin(op, a, b) => {
            let da = flatten(a, ops)?;
            let db = flatten(b, ops)?;
            ops.push(match op {
                ScalarOp::Add => Op::Add,
                ScalarOp::Sub => Op::Sub,
                ScalarOp::Mul => Op::Mul,
                ScalarOp::Div => Op::Div,
                ScalarOp::Pow => Op::Pow,
            });
            da.max(db + 1)
        }
    })
}

#[inline(always)]
fn slot_f64(frame: &[Option<Value>], slot: u32) -> Option<f64> {
    match frame.get(slot as usize) {
        Some(Some(Value::Num(v))) => Some(*v),
        _ => None,
    }
}

#[inline(always)]
fn element(frame: &[Option<Value>], array: u32, k: f64) -> Option<f64> {
    match frame.get(array as usize) {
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
pub fn eval(frame: &[Option<Value>], code: &Code) -> Option<f64> {
    // One instruction (a variable, `Y(i-1)`) needs no stack.
    if let [op] = code.ops.as_slice() {
        return match *op {
            Op::Const(v) => Some(v),
            Op::Slot(s) => slot_f64(frame, s),
            Op::ElemOffset {
                array,
                index,
                offset,
            } => element(frame, array, slot_f64(frame, index)? + offset),
            _ => None,
        };
    }
    let mut stack = [0.0f64; STACK];
    let mut sp = 0usize;
    for op in &code.ops {
        match *op {
            Op::Const(v) => {
                *stack.get_mut(sp)? = v;
                sp += 1;
            }
            Op::Slot(s) => {
                *stack.get_mut(sp)? = slot_f64(frame, s)?;
                sp += 1;
            }
            Op::ElemOffset {
                array,
                index,
                offset,
            } => {
                let k = slot_f64(frame, index)? + offset;
                *stack.get_mut(sp)? = element(frame, array, k)?;
                sp += 1;
            }
            Op::Elem(array) => {
                let top = stack.get_mut(sp.checked_sub(1)?)?;
                *top = element(frame, array, *top)?;
            }
            Op::Neg => {
                let top = stack.get_mut(sp.checked_sub(1)?)?;
                *top = -*top;
            }
            _ => {
                sp = sp.checked_sub(1)?;
                let y = *stack.get(sp)?;
                let x = stack.get_mut(sp.checked_sub(1)?)?;
                *x = match *op {
                    Op::Add => *x + y,
                    Op::Sub => *x - y,
                    Op::Mul => *x * y,
                    Op::Div => *x / y,
                    _ => {
                        // A negative base to a fractional power is complex.
                        if *x < 0.0 && y.is_finite() && (y as i64) as f64 != y {
                            return None;
                        }
                        pow_real(*x, y)
                    }
                };
            }
        }
    }
    if sp == 1 {
        Some(stack[0])
    } else {
        None
    }
}
