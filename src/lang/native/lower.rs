//! From an anonymous function's compiled body (`code::Node`) to register
//! code (`vm::Instr`), for known input sizes; named functions are inlined
//! statement by statement (`statements`).
//!
//! Owns: the decision, node by node, of what is a constant and what is
//! computed per call, and the shapes of everything. Three rules keep the
//! answers the interpreter's, bit for bit:
//! - **Constants are the interpreter's own values.** A node whose inputs
//!   are all known (literals, captured variables, extra parameters, `pi`,
//!   a named function's globals, `(-M)\K`, `inv(M)`, `A(2, 3)`) is
//!   evaluated once, here, by the very
//!   functions the interpreter calls (`ops::binary`, `Interp::call`,
//!   `concat::concat`, indexing) — and only for builtins without output or
//!   state (`kernels::foldable`); one that warns is not folded.
//! - **Shapes are traced, not re-derived.** Indexing (`y(4:6)`, `y(end)`,
//!   `y([2 1])`), `[a; b]` and transposes are run on a stand-in array whose
//!   elements are register numbers; what comes back says which registers
//!   the result is made of. MATLAB's rules (orientation of a linear index,
//!   skipped empties, `end`) therefore cannot drift from the interpreter's,
//!   and whatever it refuses (`y(3)` of a 2-vector, `[1 2; 3]`) is refused
//!   here too — the function is then left to the interpreter, which raises
//!   the error in its own words when it is called.
//! - **Per-call arithmetic is element-wise, `*` or `&&`/`||`** on real
//!   doubles, with the kernels of `kernels`; a power with a constant
//!   exponent takes its branch of `pow_real` now (`x^2` is `x*x`, as
//!   there), and a computation written twice (`sin(y(2))` in the
//!   cart–pendulum) is done once — the operations are pure, so the first
//!   result has the later ones' bits.
//!
//! Anything else — a user function with loops or effects, cells, strings,
//! a run-time subscript, `A \ y` with `y` computed per call, a body whose
//! size depends on values — is refused with a reason ([`Reject`]). It must
//! not run per-call code.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::rc::Rc;

use crate::syntax::ast::{BinOp, UnOp};
use crate::syntax::Span;

use super::super::array::{Array, NumClass};
use super::super::builtins::{self, Imp};
use super::super::compile::{max_expr_depth, Node};
use super::super::concat;
use super::super::error::EvalResult;
use super::super::eval::get_field;
use super::super::function::{Callee, FuncValue};
use super::super::interp::{max_recursion, Interp};
use super::super::ops;
use super::super::range::make_range;
use super::super::value::Value;
use super::kernels::{self, BinKind, Builtin as Kernel, UnKind};
use super::vm::{self, Instr, Reg};

mod statements;

/// Why a function is left to the interpreter.
pub type Reject = String;

type Lower<T> = Result<T, Reject>;

/// The most registers one function may use (32 MB of `f64`).
const MAX_REGISTERS: usize = 1 << 22;

/// How deep calls of captured handles are inlined.
const MAX_INLINE: usize = 16;

/// What an expression compiles to.
#[derive(Debug, Clone)]
enum Operand {
    /// A value known now.
    Const(Value),
    /// A real double array computed per call: its elements' registers,
    /// column-major.
    Regs {
        /// The registers.
        at: Rc<[Reg]>,
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
    },
}

impl Operand {
    fn numel(&self) -> usize {
        match self {
            Operand::Const(v) => v.numel(),
            Operand::Regs { at, .. } => at.len(),
        }
    }

    fn size(&self) -> (usize, usize) {
        match self {
            Operand::Const(v) => v.size(),
            Operand::Regs { rows, cols, .. } => (*rows, *cols),
        }
    }
}

/// An instruction by what it computes, so that a repeated computation
/// (`sin(y(2))` four times in the cart–pendulum) is done once: the
/// operations are pure, so the first result is the later ones' bits.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Key {
    Un(UnKind, Reg),
    Bin(BinKind, Reg, Reg),
    UnN(UnKind, Rc<[Reg]>),
    BinN(BinKind, Rc<[Reg]>, Rc<[Reg]>),
    ShortCircuit(bool, Reg, Reg),
    MatMul(Rc<[Reg]>, Rc<[Reg]>, usize),
}

/// FNV-1a: the compiler's tables are keyed by small integers, for which
/// SipHash's protection against chosen keys buys nothing.
#[derive(Default)]
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }
}

type Table<K, V> = HashMap<K, V, BuildHasherDefault<Fnv>>;

/// A variable's binding while compiling: `None` when it has no value.
type Env = [Option<Operand>];

/// The compiled program: instructions, the register file with its
/// constants, and where the result is.
pub struct Program {
    /// Instructions, in order.
    pub code: Vec<Instr>,
    /// Initial registers: 0 is `t`, `1..=n` are `y`, then constants and
    /// results.
    pub regs: Vec<f64>,
    /// The registers of the output, in order.
    pub out: Vec<Reg>,
    /// Whether the code holds the values of global variables, which only
    /// stay right while no other code runs that could assign them.
    pub reads_globals: bool,
}

/// Compile `f`, called as `f(t, y, extra...)` with `y` a column of `n`
/// elements, returning `n_out` real values. `f` is an anonymous
/// function, a handle to a named function (`@ypms`), or the name itself
/// (`ode45('ypms', ...)`).
pub fn lower(
    it: &mut Interp,
    f: &Value,
    n: usize,
    extra: &[Value],
    n_out: usize,
) -> Lower<Program> {
    if it.calls.len() + 1 >= max_recursion() {
        return Err("at the recursion limit".into());
    }
    if n >= MAX_REGISTERS {
        return Err("too large to compile".into());
    }
    let mut b = Builder {
        it,
        regs: vec![0.0; n + 1],
        code: Vec::new(),
        consts: Table::default(),
        end: Vec::new(),
        inline_depth: 0,
        depth: 0,
        done: Table::default(),
        reads_globals: false,
    };
    let mut argv = vec![block(0, 1, 1), block(1, n, 1)];
    argv.extend(extra.iter().map(|v| Operand::Const(v.clone())));
    let result = match f {
        Value::Func(h) => match h.as_ref() {
            FuncValue::Anon { code, captured } => {
                if code.varargin {
                    return Err("varargin".into());
                }
                if argv.len() > code.n_params {
                    return Err("more arguments than parameters (Too many input arguments)".into());
                }
                let mut env: Vec<Option<Operand>> = Vec::with_capacity(code.n_slots);
                env.extend(argv.into_iter().map(Some));
                env.resize(code.n_params, None);
                env.extend(
                    captured
                        .iter()
                        .map(|v| v.as_ref().map(|v| Operand::Const(v.clone()))),
                );
                env.resize(code.n_slots.max(env.len()), None);
                b.node(&env, &code.body)?
            }
            FuncValue::Named { callee, .. } => b.call(callee, argv)?,
        },
        // A function's name, as `call_value` resolves it.
        v if v.is_string() => {
            let name = v.to_str("f").map_err(|e| e.to_string())?;
            let callee = (b.it.resolver())(&name);
            b.call(&callee, argv)?
        }
        _ => return Err("not a function handle".into()),
    };
    let out = b.output(result, n_out)?;
    Ok(Program {
        code: b.code,
        regs: b.regs,
        out,
        reads_globals: b.reads_globals,
    })
}

struct Builder<'a> {
    it: &'a mut Interp,
    regs: Vec<f64>,
    code: Vec<Instr>,
    /// Registers already holding a constant, by its bits.
    consts: Table<u64, Reg>,
    /// Shapes of the values being subscripted with `end` in scope.
    end: Vec<(usize, usize)>,
    inline_depth: usize,
    /// How deep `node` is recursing.
    depth: usize,
    /// Where each computation already done put its result.
    done: Table<Key, Reg>,
    /// Whether a global variable's value was taken as a constant.
    reads_globals: bool,
}

impl Builder<'_> {
    fn node(&mut self, env: &Env, node: &Node) -> Lower<Operand> {
        // Inlined handles nest their bodies: bound the whole recursion as
        // the compiler bounds one body.
        if self.depth >= max_expr_depth() {
            return Err("nested too deeply".into());
        }
        self.depth += 1;
        let r = self.node_inner(env, node);
        self.depth -= 1;
        r
    }

    fn node_inner(&mut self, env: &Env, node: &Node) -> Lower<Operand> {
        match node {
            Node::Const(v) => Ok(Operand::Const(v.clone())),
            Node::Scalar { slow, .. } => self.node(env, slow),
            Node::Var { slot, name, .. } => binding(env, *slot, name),
            Node::Unary { op, arg, .. } => {
                let a = self.node(env, arg)?;
                self.unary(*op, a)
            }
            Node::Binary { op, lhs, rhs, .. } => match op {
                BinOp::AndAnd | BinOp::OrOr => self.short_circuit(env, *op, lhs, rhs),
                _ => {
                    let a = self.node(env, lhs)?;
                    let b = self.node(env, rhs)?;
                    self.binary(*op, a, b)
                }
            },
            Node::VarIndex {
                slot,
                name,
                args,
                uses_end,
                span,
                ..
            } => {
                let base = binding(env, *slot, name)?;
                self.index(env, base, args, *uses_end, *span)
            }
            Node::Index {
                base,
                args,
                uses_end,
                span,
            } => {
                let base = self.node(env, base)?;
                self.index(env, base, args, *uses_end, *span)
            }
            Node::Call { callee, args, .. } => {
                let argv = self.args(env, args)?;
                self.call(callee, argv)
            }
            Node::Matrix { rows, .. } => self.matrix(env, rows),
            Node::Transpose { conjugate, arg, .. } => match self.node(env, arg)? {
                Operand::Const(v) => fold(ops::transpose(&v, *conjugate)),
                a => {
                    let v = self.tag(&[vec![a]])?;
                    self.untag(ops::transpose(&v[0][0], *conjugate))
                }
            },
            Node::Range {
                start, step, stop, ..
            } => {
                let a = self.constant(env, start, "a run-time range")?;
                let s = match step {
                    Some(s) => Some(self.constant(env, s, "a run-time range")?),
                    None => None,
                };
                let b = self.constant(env, stop, "a run-time range")?;
                fold(make_range(&a, s.as_ref(), &b))
            }
            Node::Field { base, name, .. } => {
                let b = self.constant(env, base, "a field of a run-time value")?;
                fold(get_field(&b, name))
            }
            Node::DynField { base, name, .. } => {
                let b = self.constant(env, base, "a field of a run-time value")?;
                let n = self.constant(env, name, "a run-time field name")?;
                let n = n.to_str("field name").map_err(|e| e.to_string())?;
                fold(get_field(&b, &n))
            }
            Node::End {
                position, count, ..
            } => {
                let &(r, c) = self.end.last().ok_or("'end' outside subscripts")?;
                let v = if *count == 1 {
                    r * c
                } else if *position == 0 {
                    r
                } else if *position == 1 {
                    c
                } else {
                    1
                };
                Ok(Operand::Const(Value::Num(v as f64)))
            }
            Node::Colon => Ok(Operand::Const(Value::str(":"))),
            // A global read by a function that does not write it: its value
            // now, which the caller must keep from changing while the code
            // runs (see `Program::reads_globals`).
            Node::Global { name, .. } => {
                let v = self
                    .it
                    .globals
                    .get(name.as_ref())
                    .cloned()
                    .ok_or_else(|| format!("the global '{name}' has no value"))?;
                self.reads_globals = true;
                Ok(Operand::Const(v))
            }
            Node::CellIndex { .. } | Node::CellLit { .. } => Err("cell arrays".into()),
            Node::AnonFn { .. } | Node::Handle { .. } => {
                Err("a function handle made per call".into())
            }
            Node::Exist { .. } => Err("exist".into()),
        }
    }

    /// A node that must be a constant.
    fn constant(&mut self, env: &Env, node: &Node, what: &str) -> Lower<Value> {
        match self.node(env, node)? {
            Operand::Const(v) => Ok(v),
            Operand::Regs { .. } => Err(what.into()),
        }
    }

    /// Arguments as `eval_args` makes them (`:` is the string `':'`).
    fn args(&mut self, env: &Env, args: &[Node]) -> Lower<Vec<Operand>> {
        args.iter()
            .map(|a| match a {
                Node::CellIndex { .. } => Err("c{:} as an argument".into()),
                _ => self.node(env, a),
            })
            .collect()
    }

    // ------------------------------------------------------------ operators

    fn unary(&mut self, op: UnOp, a: Operand) -> Lower<Operand> {
        if let Operand::Const(v) = &a {
            return fold(ops::unary(op, v));
        }
        match kernels::un_of_op(op) {
            None => Ok(a),
            Some(u) => self.map(u, a),
        }
    }

    fn binary(&mut self, op: BinOp, a: Operand, b: Operand) -> Lower<Operand> {
        if let (Operand::Const(x), Operand::Const(y)) = (&a, &b) {
            return fold(ops::binary(op, x, y));
        }
        let scalar = |o: &Operand| o.numel() == 1;
        match op {
            BinOp::MatMul if !scalar(&a) && !scalar(&b) => self.matmul(a, b),
            BinOp::MatDiv if !scalar(&b) => Err("a matrix right division computed per call".into()),
            BinOp::MatLeftDiv if !scalar(&a) => {
                Err("a linear solve computed per call (write the constant part as (A\\B)*y)".into())
            }
            BinOp::MatPow if !(scalar(&a) && scalar(&b)) => {
                Err("a matrix power computed per call".into())
            }
            _ => match kernels::bin_of_op(op) {
                Some(k) => self.zip(k, a, b),
                None => Err("short-circuit operator".into()),
            },
        }
    }

    fn short_circuit(&mut self, env: &Env, op: BinOp, lhs: &Node, rhs: &Node) -> Lower<Operand> {
        let and = op == BinOp::AndAnd;
        let a = self.node(env, lhs)?;
        if a.numel() != 1 {
            return Err("&& or || of a non-scalar".into());
        }
        if let Operand::Const(v) = &a {
            let t = v.is_true().map_err(|e| e.to_string())?;
            // Decided by the left operand: the right one is never evaluated.
            if t != and {
                return Ok(Operand::Const(Value::Bool(t)));
            }
        }
        let b = self.node(env, rhs)?;
        if b.numel() != 1 {
            return Err("&& or || of a non-scalar".into());
        }
        if let (Operand::Const(_), Operand::Const(v)) = (&a, &b) {
            let t = v.is_true().map_err(|e| e.to_string())?;
            return Ok(Operand::Const(Value::Bool(t)));
        }
        let x = self.regs_of(&a)?.0[0];
        let y = self.regs_of(&b)?.0[0];
        let (dst, new) = self.result(Key::ShortCircuit(and, x, y), 1)?;
        if new {
            self.code.push(if and {
                Instr::AndAnd { dst, a: x, b: y }
            } else {
                Instr::OrOr { dst, a: x, b: y }
            });
        }
        Ok(scalar_at(dst))
    }

    /// An element-wise unary operation on a run-time value.
    fn map(&mut self, op: UnKind, a: Operand) -> Lower<Operand> {
        let (at, rows, cols) = self.regs_of(&a)?;
        let key = match *at {
            [a] => Key::Un(op, a),
            _ => Key::UnN(op, at.clone()),
        };
        let (dst, new) = self.result(key, at.len())?;
        if new {
            self.code.push(match *at {
                [a] => Instr::Un { op, dst, a },
                _ => Instr::UnN {
                    op,
                    dst,
                    a: at.iter().copied().collect(),
                },
            });
        }
        Ok(block(dst, rows, cols))
    }

    /// An element-wise binary operation with implicit expansion.
    fn zip(&mut self, op: BinKind, a: Operand, b: Operand) -> Lower<Operand> {
        // A constant exponent picks its branch of `pow_real` now.
        if let (BinKind::Pow, Operand::Regs { .. }, Operand::Const(p)) = (op, &a, &b) {
            if let [p] = numeric(p)?.as_slice() {
                return self.map(UnKind::power(*p), a);
            }
        }
        let (ra, ar, ac) = self.regs_of(&a)?;
        let (rb, br, bc) = self.regs_of(&b)?;
        if let ([x], [y]) = (&*ra, &*rb) {
            let (x, y) = (*x, *y);
            let (dst, new) = self.result(Key::Bin(op, x, y), 1)?;
            if new {
                self.code.push(Instr::scalar(op, dst, x, y));
            }
            return Ok(block(dst, 1, 1));
        }
        let (rows, cols) = ops::broadcast_shape(&Array::zeros(ar, ac), &Array::zeros(br, bc))
            .map_err(|e| e.to_string())?;
        let pick = |regs: &[Reg], r: usize, c: usize, i: usize, j: usize| {
            let i = if r == 1 { 0 } else { i };
            let j = if c == 1 { 0 } else { j };
            regs[j * r + i]
        };
        let mut xs = Vec::with_capacity(rows * cols);
        let mut ys = Vec::with_capacity(rows * cols);
        for j in 0..cols {
            for i in 0..rows {
                xs.push(pick(&ra, ar, ac, i, j));
                ys.push(pick(&rb, br, bc, i, j));
            }
        }
        let (xs, ys): (Rc<[Reg]>, Rc<[Reg]>) = (xs.into(), ys.into());
        let (dst, new) = self.result(Key::BinN(op, xs.clone(), ys.clone()), xs.len())?;
        if new {
            self.code.push(match (&*xs, &*ys) {
                (&[a], &[b]) => Instr::scalar(op, dst, a, b),
                _ => Instr::BinN {
                    op,
                    dst,
                    a: xs.iter().copied().collect(),
                    b: ys.iter().copied().collect(),
                },
            });
        }
        Ok(block(dst, rows, cols))
    }

    /// `a * b` of matrices (neither a scalar).
    fn matmul(&mut self, a: Operand, b: Operand) -> Lower<Operand> {
        let (n, m) = a.size();
        let (mb, p) = b.size();
        if m != mb {
            return Err("matrix product of mismatched sizes".into());
        }
        let check_left = match &a {
            Operand::Regs { .. } => true,
            Operand::Const(v) => {
                let values = numeric(v)?;
                if values.iter().any(|x| !x.is_finite()) {
                    return Err("a constant matrix with Inf or NaN in a product".into());
                }
                if m <= vm::MAT_CONST_INNER && m > 0 {
                    return self.matmul_const(&a, &values, b, (n, m, p));
                }
                false
            }
        };
        let (xa, _, _) = self.regs_of(&a)?;
        let (xb, _, _) = self.regs_of(&b)?;
        let (dst, new) = self.result(Key::MatMul(xa.clone(), xb.clone(), n), n * p)?;
        if new {
            self.code.push(Instr::MatMul {
                dst,
                a: xa.iter().copied().collect(),
                b: xb.iter().copied().collect(),
                n,
                m,
                p,
                check_left,
            });
        }
        Ok(block(dst, n, p))
    }

    /// `a * b` for a constant `a` (`n×m`, column-major `values`, finite).
    fn matmul_const(
        &mut self,
        a: &Operand,
        values: &[f64],
        b: Operand,
        (n, m, p): (usize, usize, usize),
    ) -> Lower<Operand> {
        // Keyed by the constant's registers, as `Instr::MatMul` is, so that
        // the same product is computed once.
        let xa = self.regs_of(a)?.0;
        let (xb, _, _) = self.regs_of(&b)?;
        let (dst, new) = self.result(Key::MatMul(xa, xb.clone(), n), n * p)?;
        if new {
            let mut rows = Vec::with_capacity(n * m);
            for i in 0..n {
                rows.extend((0..m).map(|k| values[k * n + i]));
            }
            self.code.push(Instr::MatMulConst {
                dst,
                a: rows.into(),
                b: xb.iter().copied().collect(),
                n,
                m,
                p,
            });
        }
        Ok(block(dst, n, p))
    }

    // ------------------------------------------------------ calls, indexing

    fn call(&mut self, callee: &Callee, argv: Vec<Operand>) -> Lower<Operand> {
        let id = match callee {
            Callee::Builtin(id) => id,
            Callee::User(k) => return self.call_user(*k, argv),
            // A function defined after the caller was compiled (the REPL),
            // found as `Interp::call` finds it.
            Callee::Unknown(name) => {
                return match self.it.function_index.get(name.as_ref()) {
                    Some(&k) => self.call_user(k, argv),
                    None => Err("a call of an unknown function".into()),
                }
            }
        };
        let b = builtins::get(*id);
        if argv.len() < b.min_args || argv.len() > b.max_args {
            return Err(format!("{} with {} arguments", b.name, argv.len()));
        }
        if argv.iter().all(|a| matches!(a, Operand::Const(_)))
            && kernels::foldable(b.name)
            && matches!(b.imp, Imp::Pure(_))
        {
            let values = argv
                .into_iter()
                .filter_map(|a| match a {
                    Operand::Const(v) => Some(v),
                    Operand::Regs { .. } => None,
                })
                .collect();
            return self.fold_call(callee, values);
        }
        if kernels::shape_only(b.name) && matches!(b.imp, Imp::Pure(_)) {
            let values = argv
                .into_iter()
                .map(|a| match a {
                    Operand::Const(v) => v,
                    Operand::Regs { rows, cols, .. } => Value::from_array(Array::zeros(rows, cols)),
                })
                .collect();
            return self.fold_call(callee, values);
        }
        let kernel = kernels::builtin(b.name, argv.len())
            .ok_or_else(|| format!("{} is not compiled", b.name))?;
        let mut argv = argv.into_iter();
        let (Some(x), y) = (argv.next(), argv.next()) else {
            return Err(format!("{} without arguments", b.name));
        };
        match (kernel, y) {
            (Kernel::Identity, None) => Ok(x),
            (Kernel::Unary(u), None) => self.map(u, x),
            (Kernel::Binary(k), Some(y)) => self.zip(k, x, y),
            (Kernel::Operator(op), Some(y)) => self.binary(op, x, y),
            _ => Err(format!("{} with this many arguments", b.name)),
        }
    }

    /// A builtin on constants, run now by the interpreter (warnings off;
    /// one that would warn is left to run per call, warning each time).
    fn fold_call(&mut self, callee: &Callee, values: Vec<Value>) -> Lower<Operand> {
        let before = self.it.ctx.warnings_raised;
        let off = std::mem::replace(&mut self.it.ctx.warnings_off, true);
        let r = self.it.call(callee, values, 1);
        self.it.ctx.warnings_off = off;
        if self.it.ctx.warnings_raised != before {
            return Err("a constant that warns".into());
        }
        match r {
            Ok(out) => out
                .first()
                .map(Operand::Const)
                .ok_or_else(|| "a call without a value".into()),
            Err(e) => Err(e.to_string()),
        }
    }

    /// A handle called with `argv`: a builtin, or an anonymous function
    /// inlined with its parameters bound to the arguments.
    fn call_function(&mut self, f: &FuncValue, argv: Vec<Operand>) -> Lower<Operand> {
        match f {
            FuncValue::Named { callee, .. } => self.call(callee, argv),
            FuncValue::Anon { code, captured } => {
                if code.varargin {
                    return Err("varargin".into());
                }
                if argv.len() > code.n_params {
                    return Err("Too many input arguments".into());
                }
                if self.inline_depth >= MAX_INLINE
                    || self.it.calls.len() + 2 + self.inline_depth >= max_recursion()
                {
                    return Err("handles nested too deeply".into());
                }
                let mut env: Vec<Option<Operand>> = argv.into_iter().map(Some).collect();
                env.resize(code.n_params, None);
                env.extend(
                    captured
                        .iter()
                        .map(|v| v.as_ref().map(|v| Operand::Const(v.clone()))),
                );
                env.resize(code.n_slots.max(env.len()), None);
                self.inline_depth += 1;
                let r = self.node(&env, &code.body);
                self.inline_depth -= 1;
                r
            }
        }
    }

    fn index(
        &mut self,
        env: &Env,
        base: Operand,
        args: &[Node],
        uses_end: bool,
        span: Span,
    ) -> Lower<Operand> {
        if let Operand::Const(Value::Func(f)) = &base {
            if uses_end {
                return Err("'end' in the arguments of a call".into());
            }
            let argv = self.args(env, args)?;
            return self.call_function(f, argv);
        }
        if uses_end {
            self.end.push(base.size());
        }
        let argv = self.args(env, args);
        if uses_end {
            self.end.pop();
        }
        let mut subs = Vec::with_capacity(args.len());
        for a in argv? {
            match a {
                Operand::Const(v) => subs.push(v),
                Operand::Regs { .. } => return Err("a subscript computed per call".into()),
            }
        }
        match base {
            Operand::Const(v) => fold(self.it.index_value(v, subs, span)),
            // `y(k)`: what the interpreter's one-subscript fast path gives.
            Operand::Regs { at, .. } if matches!(subs.as_slice(), [Value::Num(k)] if *k >= 1.0 && k.fract() == 0.0 && *k <= at.len() as f64) =>
            {
                let k = match subs.as_slice() {
                    [Value::Num(k)] => *k as usize,
                    _ => 1,
                };
                Ok(block(at[k - 1], 1, 1))
            }
            regs => {
                let mut v = self.tag(&[vec![regs]])?;
                let stand_in = v.swap_remove(0).swap_remove(0);
                let r = self.it.index_value(stand_in, subs, span);
                self.untag(r)
            }
        }
    }

    fn matrix(&mut self, env: &Env, rows: &[Vec<Node>]) -> Lower<Operand> {
        let mut parts = Vec::with_capacity(rows.len());
        for row in rows {
            let mut r = Vec::with_capacity(row.len());
            for e in row {
                if matches!(e, Node::CellIndex { .. }) {
                    return Err("c{:} in brackets".into());
                }
                r.push(self.node(env, e)?);
            }
            parts.push(r);
        }
        if parts
            .iter()
            .flatten()
            .all(|p| matches!(p, Operand::Const(_)))
        {
            let values = parts
                .into_iter()
                .map(|r| {
                    r.into_iter()
                        .filter_map(|p| match p {
                            Operand::Const(v) => Some(v),
                            Operand::Regs { .. } => None,
                        })
                        .collect()
                })
                .collect();
            return fold(concat::concat(values));
        }
        let v = self.tag(&parts)?;
        self.untag(concat::concat(v))
    }

    /// Stand-ins for `parts` whose elements are their register numbers
    /// (plus one), for running a shape-only operation (indexing,
    /// concatenation, transpose) the interpreter's way.
    fn tag(&mut self, parts: &[Vec<Operand>]) -> Lower<Vec<Vec<Value>>> {
        let mut tagged = Vec::with_capacity(parts.len());
        for row in parts {
            let mut r = Vec::with_capacity(row.len());
            for p in row {
                let (at, rows, cols) = self.regs_of(p)?;
                let tags = at.iter().map(|&g| f64::from(g) + 1.0).collect();
                r.push(Value::from_array(Array::new(rows, cols, tags)));
            }
            tagged.push(r);
        }
        Ok(tagged)
    }

    /// The registers a shape-only operation on stand-ins picked.
    fn untag(&self, r: EvalResult<Value>) -> Lower<Operand> {
        let v = r.map_err(|e| e.to_string())?;
        let a = v.to_array().map_err(|e| e.to_string())?;
        if a.is_complex() || a.class() == NumClass::Char {
            return Err("not a real array".into());
        }
        let n = self.regs.len();
        let at = a
            .re()
            .iter()
            .map(|&tag| {
                let k = tag - 1.0;
                if k >= 0.0 && k < n as f64 && k.fract() == 0.0 {
                    Ok(k as Reg)
                } else {
                    Err("a shape operation that made new values".to_string())
                }
            })
            .collect::<Lower<Rc<[Reg]>>>()?;
        Ok(Operand::Regs {
            at,
            rows: a.rows(),
            cols: a.cols(),
        })
    }

    // ------------------------------------------------------------ registers

    /// Where the result of `key` (`k` registers) goes, and whether it is
    /// new (to be computed) or already computed there.
    fn result(&mut self, key: Key, k: usize) -> Lower<(Reg, bool)> {
        if let Some(&dst) = self.done.get(&key) {
            return Ok((dst, false));
        }
        let dst = self.fresh(k)?;
        self.done.insert(key, dst);
        Ok((dst, true))
    }

    /// `k` new registers, numbered consecutively.
    fn fresh(&mut self, k: usize) -> Lower<Reg> {
        let start = self.regs.len();
        if start + k > MAX_REGISTERS {
            return Err("too large to compile".into());
        }
        self.regs.resize(start + k, 0.0);
        Ok(start as Reg)
    }

    /// The registers of an operand, constants stored once each.
    fn regs_of(&mut self, o: &Operand) -> Lower<(Rc<[Reg]>, usize, usize)> {
        match o {
            Operand::Regs { at, rows, cols } => Ok((at.clone(), *rows, *cols)),
            Operand::Const(v) => {
                let values = numeric(v)?;
                let (rows, cols) = v.size();
                let mut at = Vec::with_capacity(values.len());
                for x in values {
                    let reg = match self.consts.get(&x.to_bits()) {
                        Some(&r) => r,
                        None => {
                            let r = self.fresh(1)?;
                            self.regs[r as usize] = x;
                            self.consts.insert(x.to_bits(), r);
                            r
                        }
                    };
                    at.push(reg);
                }
                Ok((at.into(), rows, cols))
            }
        }
    }

    /// The registers to copy the result from: exactly `n_out` real values,
    /// as `write_values` demands.
    fn output(&mut self, result: Operand, n_out: usize) -> Lower<Vec<Reg>> {
        if let Operand::Const(v) = &result {
            if v.is_string() || !v.is_numeric_like() {
                return Err("the result is not numeric".into());
            }
        }
        let (at, _, _) = self.regs_of(&result)?;
        if at.len() != n_out {
            return Err(format!("{} values for {n_out}", at.len()));
        }
        Ok(at.to_vec())
    }
}

/// A variable's operand, or the reason it has none.
fn binding(env: &Env, slot: usize, name: &str) -> Lower<Operand> {
    env.get(slot)
        .cloned()
        .flatten()
        .ok_or_else(|| format!("'{name}' has no value"))
}

/// A constant computed by the interpreter's own function.
fn fold(r: EvalResult<Value>) -> Lower<Operand> {
    r.map(Operand::Const).map_err(|e| e.to_string())
}

/// The real elements of a numeric (double or logical) constant.
fn numeric(v: &Value) -> Lower<Vec<f64>> {
    match v {
        Value::Num(x) => Ok(vec![*x]),
        Value::Bool(b) => Ok(vec![if *b { 1.0 } else { 0.0 }]),
        Value::Array(a) if !a.is_complex() && a.class() != NumClass::Char => Ok(a.re().to_vec()),
        other => Err(format!("a {} constant", other.class_name())),
    }
}

fn scalar_at(r: Reg) -> Operand {
    block(r, 1, 1)
}

/// `rows × cols` consecutive registers from `start`.
fn block(start: Reg, rows: usize, cols: usize) -> Operand {
    Operand::Regs {
        at: (start..start + (rows * cols) as Reg).collect(),
        rows,
        cols,
    }
}
