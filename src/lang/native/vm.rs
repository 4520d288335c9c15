//! The register machine that runs a compiled numeric function.
//!
//! Owns: the instruction set (`Instr`) and its execution over one flat
//! register file of `f64`. Every register is written by at most one
//! instruction (single assignment), constants sit in registers filled
//! when the code is built, and every operand is a list of registers — so
//! `y(2)`, `y(4:6)`, a transposed vector or the pieces of `[a; b]` cost no
//! instruction at all, only a different list. Running allocates nothing
//! and never fails: an instruction whose interpreter counterpart would
//! not give a real double answers [`StepAside`]. It must not know about
//! the language's syntax or values.

use super::kernels::{self, BinKind, UnKind};

/// A register number.
pub type Reg = u32;

/// The machine declines this call; the interpreter must evaluate it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepAside;

/// One instruction; results go to fresh registers `dst..`.
#[derive(Debug, Clone)]
pub enum Instr {
    /// `dst = a + b` on scalars (the commonest operations have their own
    /// instructions, saving the second dispatch on `op`).
    Add {
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `dst = a - b` on scalars.
    Sub {
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `dst = a * b` on scalars.
    Mul {
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `dst = a / b` on scalars.
    Div {
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `dst = op(a, b)` on scalars.
    Bin {
        /// Operation.
        op: BinKind,
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `dst + k = op(a[k], b[k])`: element-wise, implicit expansion
    /// already spelled out in the lists.
    BinN {
        /// Operation.
        op: BinKind,
        /// First result register.
        dst: Reg,
        /// Left operands, one per result.
        a: Box<[Reg]>,
        /// Right operands, one per result.
        b: Box<[Reg]>,
    },
    /// `dst = op(a)` on a scalar.
    Un {
        /// Operation.
        op: UnKind,
        /// Result register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `dst + k = op(a[k])`.
    UnN {
        /// Operation.
        op: UnKind,
        /// First result register.
        dst: Reg,
        /// Operands, one per result.
        a: Box<[Reg]>,
    },
    /// `a && b` on scalars, as the interpreter decides it: NaN in a
    /// deciding operand is an error there, so a step aside here.
    AndAnd {
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `a || b` on scalars.
    OrOr {
        /// Result register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `dst = if cond { a } else { b }`: the merge of a variable after an
    /// `if` on a scalar, as the interpreter decides the branch (a NaN
    /// condition is an error there, so a step aside here).
    Select {
        /// Result register.
        dst: Reg,
        /// The condition.
        cond: Reg,
        /// The value when it holds.
        a: Reg,
        /// The value otherwise.
        b: Reg,
    },
    /// The matrix product of an `n×m` and an `m×p` matrix (column-major
    /// lists), summed exactly as `ops::matmul` does: for each result, the
    /// products with a non-zero right element, in order of `k`, added to 0.
    MatMul {
        /// First result register (`n*p` of them).
        dst: Reg,
        /// The left matrix.
        a: Box<[Reg]>,
        /// The right matrix.
        b: Box<[Reg]>,
        /// Rows of the left matrix.
        n: usize,
        /// Columns of the left matrix, rows of the right one.
        m: usize,
        /// Columns of the right matrix.
        p: usize,
        /// Whether the left matrix is computed at run time, so that a
        /// non-finite element must step aside (`ops::matmul` then sums
        /// through nalgebra, in another order).
        check_left: bool,
    },
    /// [`Instr::MatMul`] with a constant left matrix (finite, checked when
    /// compiling), held by value and row by row, so that each result is
    /// one pass over a contiguous row and a column of the right matrix
    /// gathered once: the same products, skipped and summed in the same
    /// order.
    MatMulConst {
        /// First result register (`n*p` of them).
        dst: Reg,
        /// The left matrix, row-major: `a[i * m + k]`.
        a: Box<[f64]>,
        /// The right matrix (column-major list of `m*p` registers).
        b: Box<[Reg]>,
        /// Rows of the left matrix.
        n: usize,
        /// Columns of the left matrix, at most [`MAT_CONST_INNER`].
        m: usize,
        /// Columns of the right matrix.
        p: usize,
    },
}

/// Longest inner dimension of an [`Instr::MatMulConst`]: a column of the
/// right matrix is gathered into a buffer of this size.
pub const MAT_CONST_INNER: usize = 16;

impl Instr {
    /// `dst = op(a, b)` on scalars, by its own instruction when it has one.
    pub fn scalar(op: BinKind, dst: Reg, a: Reg, b: Reg) -> Instr {
        match op {
            BinKind::Add => Instr::Add { dst, a, b },
            BinKind::Sub => Instr::Sub { dst, a, b },
            BinKind::Mul => Instr::Mul { dst, a, b },
            BinKind::Div => Instr::Div { dst, a, b },
            _ => Instr::Bin { op, dst, a, b },
        }
    }
}

/// Run `code` over `regs` (inputs already stored).
#[inline]
pub fn run(code: &[Instr], regs: &mut [f64]) -> Result<(), StepAside> {
    for ins in code {
        match ins {
            Instr::Add { dst, a, b } => {
                regs[*dst as usize] = regs[*a as usize] + regs[*b as usize];
            }
            Instr::Sub { dst, a, b } => {
                regs[*dst as usize] = regs[*a as usize] - regs[*b as usize];
            }
            Instr::Mul { dst, a, b } => {
                regs[*dst as usize] = regs[*a as usize] * regs[*b as usize];
            }
            Instr::Div { dst, a, b } => {
                regs[*dst as usize] = regs[*a as usize] / regs[*b as usize];
            }
            Instr::Bin { op, dst, a, b } => {
                let v =
                    kernels::binary(*op, regs[*a as usize], regs[*b as usize]).ok_or(StepAside)?;
                regs[*dst as usize] = v;
            }
            Instr::BinN { op, dst, a, b } => {
                let dst = *dst as usize;
                for (k, (&a, &b)) in a.iter().zip(b.iter()).enumerate() {
                    let v = kernels::binary(*op, regs[a as usize], regs[b as usize])
                        .ok_or(StepAside)?;
                    regs[dst + k] = v;
                }
            }
            Instr::Un { op, dst, a } => {
                regs[*dst as usize] = kernels::unary(*op, regs[*a as usize]).ok_or(StepAside)?;
            }
            Instr::UnN { op, dst, a } => {
                let dst = *dst as usize;
                for (k, &a) in a.iter().enumerate() {
                    regs[dst + k] = kernels::unary(*op, regs[a as usize]).ok_or(StepAside)?;
                }
            }
            Instr::AndAnd { dst, a, b } => {
                let x = regs[*a as usize];
                let v = if x.is_nan() {
                    return Err(StepAside);
                } else if x == 0.0 {
                    0.0
                } else {
                    truth(regs[*b as usize])?
                };
                regs[*dst as usize] = v;
            }
            Instr::OrOr { dst, a, b } => {
                let x = regs[*a as usize];
                let v = if x.is_nan() {
                    return Err(StepAside);
                } else if x != 0.0 {
                    1.0
                } else {
                    truth(regs[*b as usize])?
                };
                regs[*dst as usize] = v;
            }
            Instr::Select { dst, cond, a, b } => {
                let c = regs[*cond as usize];
                if c.is_nan() {
                    return Err(StepAside);
                }
                regs[*dst as usize] = if c != 0.0 {
                    regs[*a as usize]
                } else {
                    regs[*b as usize]
                };
            }
            Instr::MatMul {
                dst,
                a,
                b,
                n,
                m,
                p,
                check_left,
            } => {
                let (dst, n, m, p) = (*dst as usize, *n, *m, *p);
                if *check_left && a.iter().any(|&r| !regs[r as usize].is_finite()) {
                    return Err(StepAside);
                }
                for j in 0..p {
                    for i in 0..n {
                        let mut acc = 0.0;
                        for k in 0..m {
                            let ykj = regs[b[j * m + k] as usize];
                            if ykj == 0.0 {
                                continue;
                            }
                            acc += regs[a[k * n + i] as usize] * ykj;
                        }
                        regs[dst + j * n + i] = acc;
                    }
                }
            }
            Instr::MatMulConst { dst, a, b, n, m, p } => {
                matmul_const(regs, *dst as usize, a, b, (*n, *m, *p));
            }
        }
    }
    Ok(())
}

/// The product of [`Instr::MatMulConst`].
#[inline]
fn matmul_const(
    regs: &mut [f64],
    dst: usize,
    a: &[f64],
    b: &[Reg],
    (n, m, p): (usize, usize, usize),
) {
    let mut x = [0.0; MAT_CONST_INNER];
    let x = &mut x[..m];
    for j in 0..p {
        for (xk, &r) in x.iter_mut().zip(&b[j * m..(j + 1) * m]) {
            *xk = regs[r as usize];
        }
        for (i, row) in a.chunks_exact(m).take(n).enumerate() {
            let mut acc = 0.0;
            for (&aik, &xk) in row.iter().zip(x.iter()) {
                if xk != 0.0 {
                    acc += aik * xk;
                }
            }
            regs[dst + j * n + i] = acc;
        }
    }
}

/// A scalar's truth for `&&`/`||`: NaN is the interpreter's error.
#[inline(always)]
fn truth(x: f64) -> Result<f64, StepAside> {
    if x.is_nan() {
        Err(StepAside)
    } else if x != 0.0 {
        Ok(1.0)
    } else {
        Ok(0.0)
    }
}
