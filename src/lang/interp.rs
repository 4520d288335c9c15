//! The interpreter: runs compiled statements over a frame of slots.
//!
//! Owns: execution (statements, control flow, calls, indexing through
//! `index`), the workspace that persists between REPL lines, user-defined
//! functions, the call stack and its recursion limit, and Ctrl-C checks.
//! It must not parse text or format numbers itself (`display` does).

use std::collections::HashMap;
use std::io::Write;
use std::rc::Rc;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::syntax::ast::{self, BinOp};
use crate::syntax::Span;

use super::array::{Array, NumClass};
use super::builtins::{self, Imp, Outputs};
use super::compile::{is_empty_literal, Compiler, Node, Op, PathStep, Scope, Slot, Store, Target};
use super::display::{self, Format};
use super::error::{type_error, ErrorKind, EvalError, EvalResult};
use super::function::{Callee, FuncValue};
use super::index::{self, Sub};
use super::ops;
use super::scalar;
use super::value::{CellArray, Struct, Value};

/// Set by the Ctrl-C handler; checked at every loop iteration and call.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// MATLAB's default recursion limit.
pub const MAX_RECURSION: usize = 256;

/// A frame: one slot per variable of a scope.
pub type Frame = Vec<Option<Value>>;

/// What builtins may touch: output, settings, random state, timers.
pub struct Ctx {
    /// Where display and `disp`/`fprintf` write.
    pub out: Box<dyn Write>,
    /// `format short` / `format long`.
    pub format: Format,
    /// State of `rand`/`randn` (xorshift64*), seeded by `rng`.
    pub rng_state: u64,
    /// Start of `tic`.
    pub tic: Option<std::time::Instant>,
    /// Warnings turned off by `warning off`.
    pub warnings_off: bool,
}

impl Ctx {
    /// Write text to the output, ignoring a closed pipe.
    pub fn print(&mut self, text: &str) {
        let _ = self.out.write_all(text.as_bytes());
    }

    /// Print a warning the way MATLAB does.
    pub fn warn(&mut self, message: &str) {
        if !self.warnings_off {
            let _ = self.out.flush();
            eprintln!("warning: {message}");
        }
    }
}

/// A compiled user-defined function.
#[derive(Debug)]
pub struct UserFunction {
    /// Its name.
    pub name: Rc<str>,
    params: Vec<Slot>,
    varargin: Option<Slot>,
    outputs: Vec<Slot>,
    varargout: Option<Slot>,
    n_slots: usize,
    body: Vec<Op>,
}

/// Control flow leaving a block.
enum Flow {
    Normal,
    Break,
    Continue,
    Return,
}

struct CallInfo {
    nargin: usize,
    nargout: usize,
}

/// The interpreter and its workspace.
pub struct Interp {
    /// Output and settings shared with builtins.
    pub ctx: Ctx,
    scope: Scope,
    workspace: Frame,
    functions: Vec<Rc<UserFunction>>,
    function_index: HashMap<String, usize>,
    globals: HashMap<String, Value>,
    end_stack: Vec<Value>,
    calls: Vec<CallInfo>,
}

impl Interp {
    /// An interpreter writing to `out`.
    pub fn new(out: Box<dyn Write>) -> Interp {
        Interp {
            ctx: Ctx {
                out,
                format: Format::Short,
                rng_state: 0x853c_49e6_748f_ea9b,
                tic: None,
                warnings_off: false,
            },
            scope: Scope::default(),
            workspace: Vec::new(),
            functions: Vec::new(),
            function_index: HashMap::new(),
            globals: HashMap::new(),
            end_stack: Vec::new(),
            calls: Vec::new(),
        }
    }

    /// Names of the workspace's variables that have values.
    pub fn variable_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .scope
            .iter()
            .filter(|(_, s)| self.workspace.get(*s).is_some_and(|v| v.is_some()))
            .map(|(n, _)| n.to_string())
            .collect();
        v.sort();
        v
    }

    /// A workspace variable's value.
    pub fn variable(&self, name: &str) -> Option<&Value> {
        let slot = self.scope.get(name)?;
        self.workspace.get(slot)?.as_ref()
    }

    /// Set a workspace variable.
    pub fn set_variable(&mut self, name: &str, value: Value) {
        let slot = self.scope.slot(name);
        if self.workspace.len() <= slot {
            self.workspace.resize(slot + 1, None);
        }
        self.workspace[slot] = Some(value);
    }

    /// Names of user functions defined so far.
    pub fn function_names(&self) -> Vec<String> {
        self.function_index.keys().cloned().collect()
    }

    fn resolver(&self) -> impl Fn(&str) -> Callee + '_ {
        move |name: &str| {
            if let Some(&k) = self.function_index.get(name) {
                Callee::User(k)
            } else if let Some(k) = builtins::lookup(name) {
                Callee::Builtin(k)
            } else {
                Callee::Unknown(Rc::from(name))
            }
        }
    }

    /// Run a parsed program in the workspace.
    pub fn run_program(&mut self, program: &ast::Program) -> EvalResult<()> {
        // Register every function first so bodies can call each other.
        let first_new = self.functions.len();
        for f in &program.functions {
            let k = match self.function_index.get(&f.name.node) {
                Some(&k) => k,
                None => {
                    let k = self.functions.len();
                    self.function_index.insert(f.name.node.clone(), k);
                    self.functions.push(Rc::new(UserFunction {
                        name: Rc::from(f.name.node.as_str()),
                        params: Vec::new(),
                        varargin: None,
                        outputs: Vec::new(),
                        varargout: None,
                        n_slots: 0,
                        body: Vec::new(),
                    }));
                    k
                }
            };
            let _ = first_new;
            let compiled = self.compile_function(f)?;
            self.functions[k] = Rc::new(compiled);
        }
        let ops = {
            let resolve = self.resolver();
            let mut scope = self.scope.clone();
            let ops = Compiler::new(&mut scope, &resolve).compile_body(&program.body);
            drop(resolve);
            self.scope = scope;
            ops?
        };
        let mut frame = std::mem::take(&mut self.workspace);
        frame.resize(self.scope.len(), None);
        let result = self.exec_block(&mut frame, &ops);
        self.workspace = frame;
        match result {
            Ok(_) => Ok(()),
            Err(e) => Err(e),
        }
    }

    fn compile_function(&self, f: &ast::Function) -> EvalResult<UserFunction> {
        let resolve = self.resolver();
        let mut scope = Scope::default();
        let mut params = Vec::new();
        let mut varargin = None;
        for (k, p) in f.params.iter().enumerate() {
            let name = if p.node == "~" {
                format!("~{k}")
            } else {
                p.node.clone()
            };
            let s = scope.slot(&name);
            if p.node == "varargin" && k + 1 == f.params.len() {
                varargin = Some(s);
            } else {
                params.push(s);
            }
        }
        let mut outputs = Vec::new();
        let mut varargout = None;
        for (k, o) in f.outputs.iter().enumerate() {
            let s = scope.slot(&o.node);
            if o.node == "varargout" && k + 1 == f.outputs.len() {
                varargout = Some(s);
            } else {
                outputs.push(s);
            }
        }
        let body = Compiler::new(&mut scope, &resolve).compile_body(&f.body)?;
        Ok(UserFunction {
            name: Rc::from(f.name.node.as_str()),
            params,
            varargin,
            outputs,
            varargout,
            n_slots: scope.len(),
            body,
        })
    }

    // ------------------------------------------------------------ statements

    fn exec_block(&mut self, frame: &mut Frame, ops: &[Op]) -> EvalResult<Flow> {
        for op in ops {
            match self.exec(frame, op)? {
                Flow::Normal => {}
                other => return Ok(other),
            }
        }
        Ok(Flow::Normal)
    }

    fn show(&mut self, name: &str, v: &Value) {
        let text = display::display(name, v, self.ctx.format);
        self.ctx.print(&text);
    }

    fn exec(&mut self, frame: &mut Frame, op: &Op) -> EvalResult<Flow> {
        match op {
            Op::Expr {
                node,
                name,
                print,
                span,
            } => {
                if let Some(n) = name {
                    let v = self.eval(frame, node)?;
                    if *print {
                        self.show(n, &v);
                    }
                    return Ok(Flow::Normal);
                }
                let out = self.eval_multi(frame, node, 0).map_err(|e| e.at(*span))?;
                if let Some(v) = out.first() {
                    if *print {
                        self.show("ans", &v);
                    }
                    let slot = self.scope_slot_for_ans(frame);
                    if let Some(s) = slot {
                        frame[s] = Some(v);
                    }
                }
            }
            Op::Assign {
                fast,
                target,
                value,
                print,
                span,
            } => {
                if let Some(f) = fast {
                    if let (Some(v), Some(k)) =
                        (scalar::eval(frame, &f.value), scalar::eval(frame, &f.index))
                    {
                        if store_element(frame, f.slot, k, v) {
                            if *print {
                                self.show_target(frame, target);
                            }
                            return Ok(Flow::Normal);
                        }
                    }
                }
                if is_empty_literal(value) && !target.path.is_empty() {
                    self.delete(frame, target).map_err(|e| e.at(*span))?;
                } else {
                    let v = self.eval(frame, value)?;
                    self.assign(frame, target, v)
                        .map_err(|e| e.at(target.span))?;
                }
                if *print {
                    self.show_target(frame, target);
                }
            }
            Op::MultiAssign {
                targets,
                value,
                print,
                span,
            } => {
                let outs = self
                    .eval_multi(frame, value, targets.len())
                    .map_err(|e| e.at(*span))?
                    .into_vec();
                let needed = targets
                    .iter()
                    .rposition(|t| t.is_some())
                    .map_or(0, |k| k + 1);
                if outs.len() < needed {
                    return Err(EvalError::from(ErrorKind::TooManyOutputs).at(*span));
                }
                for (t, v) in targets.iter().zip(outs) {
                    if let Some(t) = t {
                        self.assign(frame, t, v).map_err(|e| e.at(t.span))?;
                        if *print {
                            self.show_target(frame, t);
                        }
                    }
                }
            }
            Op::If { arms, otherwise } => {
                for (cond, body) in arms {
                    if self.condition(frame, cond)? {
                        return self.exec_block(frame, body);
                    }
                }
                return self.exec_block(frame, otherwise);
            }
            Op::For {
                var,
                values,
                body,
                span,
            } => return self.exec_for(frame, var, values, body, *span),
            Op::While { cond, body } => loop {
                check_interrupt()?;
                if !self.condition(frame, cond)? {
                    break;
                }
                match self.exec_block(frame, body)? {
                    Flow::Break => break,
                    Flow::Return => return Ok(Flow::Return),
                    _ => {}
                }
            },
            Op::Switch {
                subject,
                cases,
                otherwise,
            } => {
                let s = self.eval(frame, subject)?;
                for (case, body) in cases {
                    let c = self.eval(frame, case)?;
                    if switch_matches(&s, &c)? {
                        return self.exec_block(frame, body);
                    }
                }
                return self.exec_block(frame, otherwise);
            }
            Op::Try {
                body,
                catch_var,
                handler,
            } => match self.exec_block(frame, body) {
                Ok(flow) => return Ok(flow),
                Err(e) if *e.kind == ErrorKind::Interrupted => return Err(e),
                Err(e) => {
                    if let Some(t) = catch_var {
                        let err = error_struct(&e);
                        self.assign(frame, t, err)?;
                    }
                    return self.exec_block(frame, handler);
                }
            },
            Op::Break(_) => return Ok(Flow::Break),
            Op::Continue(_) => return Ok(Flow::Continue),
            Op::Return => return Ok(Flow::Return),
            Op::Global(names) => {
                for n in names {
                    self.globals
                        .entry(n.to_string())
                        .or_insert_with(Value::empty);
                }
            }
            Op::Command {
                callee,
                words,
                print,
                span,
            } => {
                let out = self
                    .call(callee, words.clone(), 0)
                    .map_err(|e| e.at(*span))?;
                if let Some(v) = out.first() {
                    if *print {
                        self.show("ans", &v);
                    }
                }
            }
            Op::Clear { slots } => match slots {
                None => frame.iter_mut().for_each(|s| *s = None),
                Some(list) => {
                    for &s in list {
                        frame[s] = None;
                    }
                }
            },
            Op::Section(_) => {}
        }
        Ok(Flow::Normal)
    }

    fn scope_slot_for_ans(&mut self, frame: &mut Frame) -> Option<Slot> {
        // `ans` lives in the workspace frame only when this frame is it.
        if frame.len() >= self.scope.len() {
            if let Some(s) = self.scope.get("ans") {
                return (s < frame.len()).then_some(s);
            }
            let s = self.scope.slot("ans");
            if frame.len() <= s {
                frame.resize(s + 1, None);
            }
            return Some(s);
        }
        None
    }

    fn show_target(&mut self, frame: &Frame, t: &Target) {
        let v = match &t.store {
            Store::Slot(s) => frame[*s].clone(),
            Store::Global(n) => self.globals.get(n.as_ref()).cloned(),
        };
        if let Some(v) = v {
            self.show(&t.name, &v);
        }
    }

    fn condition(&mut self, frame: &mut Frame, cond: &Node) -> EvalResult<bool> {
        let v = self.eval(frame, cond)?;
        v.is_true().map_err(|e| match cond.span() {
            Some(s) => e.at(s),
            None => e,
        })
    }

    fn exec_for(
        &mut self,
        frame: &mut Frame,
        var: &Target,
        values: &Node,
        body: &[Op],
        span: Span,
    ) -> EvalResult<Flow> {
        // Ranges are iterated without building the vector.
        if let Node::Range {
            start, step, stop, ..
        } = values
        {
            let a = self
                .eval(frame, start)?
                .to_f64("range start")
                .map_err(|e| e.at(span))?;
            let s = match step {
                Some(s) => self
                    .eval(frame, s)?
                    .to_f64("range step")
                    .map_err(|e| e.at(span))?,
                None => 1.0,
            };
            let b = self
                .eval(frame, stop)?
                .to_f64("range end")
                .map_err(|e| e.at(span))?;
            let n = range_count(a, s, b);
            let last = range_last(a, s, b, n);
            for k in 0..n {
                check_interrupt()?;
                let v = Value::Num(if k <= n / 2 {
                    a + k as f64 * s
                } else {
                    last - (n - 1 - k) as f64 * s
                });
                match &var.store {
                    Store::Slot(slot) => frame[*slot] = Some(v),
                    Store::Global(_) => self.assign(frame, var, v)?,
                }
                match self.exec_block(frame, body)? {
                    Flow::Break => break,
                    Flow::Return => return Ok(Flow::Return),
                    _ => {}
                }
            }
            return Ok(Flow::Normal);
        }
        let v = self.eval(frame, values)?;
        let (rows, cols) = v.size();
        for c in 0..cols {
            check_interrupt()?;
            let item = match &v {
                Value::Cell(cell) => Value::Cell(Rc::new(CellArray {
                    rows,
                    cols: 1,
                    data: cell.data[c * rows..(c + 1) * rows].to_vec(),
                })),
                Value::Struct(_) | Value::Func(_) => v.clone(),
                _ => {
                    let subs = [
                        Sub::All,
                        Sub::List {
                            at: vec![c],
                            shape: (1, 1),
                            mask: false,
                        },
                    ];
                    index::index(&v, &subs)?
                }
            };
            self.assign(frame, var, item)?;
            match self.exec_block(frame, body)? {
                Flow::Break => break,
                Flow::Return => return Ok(Flow::Return),
                _ => {}
            }
        }
        Ok(Flow::Normal)
    }

    // ------------------------------------------------------------ expressions

    /// Evaluate to exactly one value.
    pub fn eval(&mut self, frame: &mut Frame, node: &Node) -> EvalResult<Value> {
        match node {
            Node::Scalar { fast, slow } => match scalar::eval(frame, fast) {
                Some(v) => Ok(Value::Num(v)),
                None => self.eval(frame, slow),
            },
            Node::Const(v) => Ok(v.clone()),
            Node::Var {
                slot,
                fallback,
                span,
                name,
            } => match &frame[*slot] {
                Some(v) => Ok(v.clone()),
                None => self.call_value_result(fallback, Vec::new(), name, *span),
            },
            Node::Binary { op, lhs, rhs, span } => {
                match op {
                    BinOp::AndAnd => {
                        let a = self.short_circuit_operand(frame, lhs, "&&")?;
                        if !a {
                            return Ok(Value::Bool(false));
                        }
                        let b = self.short_circuit_operand(frame, rhs, "&&")?;
                        return Ok(Value::Bool(b));
                    }
                    BinOp::OrOr => {
                        let a = self.short_circuit_operand(frame, lhs, "||")?;
                        if a {
                            return Ok(Value::Bool(true));
                        }
                        let b = self.short_circuit_operand(frame, rhs, "||")?;
                        return Ok(Value::Bool(b));
                    }
                    _ => {}
                }
                let a = self.eval(frame, lhs)?;
                let b = self.eval(frame, rhs)?;
                if let (Value::Num(x), Value::Num(y)) = (&a, &b) {
                    match op {
                        BinOp::Add => return Ok(Value::Num(x + y)),
                        BinOp::Sub => return Ok(Value::Num(x - y)),
                        BinOp::Mul | BinOp::MatMul => return Ok(Value::Num(x * y)),
                        _ => {}
                    }
                }
                ops::binary(*op, &a, &b).map_err(|e| e.at(*span))
            }
            Node::VarIndex {
                slot,
                name,
                fallback,
                args,
                uses_end,
                span,
            } => {
                if frame[*slot].is_none() {
                    let argv = self.eval_args(frame, args)?;
                    return self.call_value_result(fallback, argv, name, *span);
                }
                // Fast path: one real scalar subscript into a real array.
                if let [arg] = args.as_slice() {
                    if !*uses_end {
                        let k = self.eval(frame, arg)?;
                        if let (Value::Num(x), Some(Value::Array(a))) = (&k, &frame[*slot]) {
                            let i = *x as usize;
                            if *x >= 1.0
                                && i as f64 == *x
                                && i <= a.len()
                                && a.class() == NumClass::Double
                                && !a.is_complex()
                            {
                                return Ok(Value::Num(a.re()[i - 1]));
                            }
                        }
                        let base = frame[*slot].clone().ok_or_else(|| undefined(name))?;
                        return self.index_value(base, vec![k], *span);
                    }
                }
                let base = frame[*slot].clone().ok_or_else(|| undefined(name))?;
                let argv = self.eval_subscripts(frame, &base, args, *uses_end)?;
                self.index_value(base, argv, *span)
            }
            Node::Unary { op, arg, span } => {
                let v = self.eval(frame, arg)?;
                ops::unary(*op, &v).map_err(|e| e.at(*span))
            }
            _ => {
                let span = node.span();
                let out = self.eval_multi(frame, node, 1)?;
                match out.first() {
                    Some(v) => Ok(v),
                    None => Err(no_value(node, span)),
                }
            }
        }
    }

    fn short_circuit_operand(
        &mut self,
        frame: &mut Frame,
        node: &Node,
        op: &str,
    ) -> EvalResult<bool> {
        let v = self.eval(frame, node)?;
        if v.numel() != 1 {
            let e = type_error(format!(
                "Operands to the {op} operator must be convertible to logical scalar values."
            ));
            return Err(match node.span() {
                Some(s) => e.at(s),
                None => e,
            });
        }
        v.is_true()
    }

    fn call_value_result(
        &mut self,
        callee: &Callee,
        args: Vec<Value>,
        name: &str,
        span: Span,
    ) -> EvalResult<Value> {
        let out = self.call(callee, args, 1).map_err(|e| e.at(span))?;
        out.first().ok_or_else(|| {
            EvalError::from(ErrorKind::NoValue {
                name: name.to_string(),
            })
            .at(span)
        })
    }

    fn eval_args(&mut self, frame: &mut Frame, args: &[Node]) -> EvalResult<Vec<Value>> {
        let mut out = Vec::with_capacity(args.len());
        for a in args {
            match a {
                // `c{:}` as an argument expands to all the elements.
                Node::CellIndex { .. } => {
                    let vs = self.eval_multi(frame, a, usize::MAX)?;
                    out.extend(vs.into_vec());
                }
                Node::Colon => out.push(Value::str(":")),
                _ => out.push(self.eval(frame, a)?),
            }
        }
        Ok(out)
    }

    fn eval_subscripts(
        &mut self,
        frame: &mut Frame,
        base: &Value,
        args: &[Node],
        uses_end: bool,
    ) -> EvalResult<Vec<Value>> {
        if uses_end {
            self.end_stack.push(base.clone());
            let r = self.eval_args(frame, args);
            self.end_stack.pop();
            r
        } else {
            self.eval_args(frame, args)
        }
    }

    /// `base(args)`: an index, or a call when `base` is a function handle.
    fn index_value(&mut self, base: Value, args: Vec<Value>, span: Span) -> EvalResult<Value> {
        if let Value::Func(f) = &base {
            let out = self.call_function(f, args, 1).map_err(|e| e.at(span))?;
            return out
                .first()
                .ok_or_else(|| EvalError::from(ErrorKind::NoValue { name: f.text() }).at(span));
        }
        let subs = args
            .iter()
            .map(index::to_sub)
            .collect::<EvalResult<Vec<_>>>()
            .map_err(|e| e.at(span))?;
        index::index(&base, &subs).map_err(|e| e.at(span))
    }

    /// Evaluate a node that may produce several values (a call, `c{:}`).
    pub fn eval_multi(
        &mut self,
        frame: &mut Frame,
        node: &Node,
        nargout: usize,
    ) -> EvalResult<Outputs> {
        match node {
            Node::Call { callee, args, span } => {
                let argv = self.eval_args(frame, args)?;
                self.call(callee, argv, nargout).map_err(|e| e.at(*span))
            }
            Node::Var {
                slot,
                fallback,
                span,
                ..
            } if frame[*slot].is_none() => self
                .call(fallback, Vec::new(), nargout)
                .map_err(|e| e.at(*span)),
            Node::VarIndex {
                slot,
                fallback,
                args,
                span,
                ..
            } => match frame[*slot].clone() {
                None => {
                    let argv = self.eval_args(frame, args)?;
                    self.call(fallback, argv, nargout).map_err(|e| e.at(*span))
                }
                Some(Value::Func(f)) => {
                    let argv = self.eval_args(frame, args)?;
                    self.call_function(&f, argv, nargout)
                        .map_err(|e| e.at(*span))
                }
                Some(_) => self.eval(frame, node).map(Outputs::One),
            },
            Node::Index {
                base,
                args,
                uses_end,
                span,
            } => {
                let b = self.eval(frame, base)?;
                let argv = self.eval_subscripts(frame, &b, args, *uses_end)?;
                if let Value::Func(f) = &b {
                    return self
                        .call_function(f, argv, nargout)
                        .map_err(|e| e.at(*span));
                }
                self.index_value(b, argv, *span).map(Outputs::One)
            }
            Node::CellIndex {
                base,
                args,
                uses_end,
                span,
            } => {
                let b = self.eval(frame, base)?;
                let argv = self.eval_subscripts(frame, &b, args, *uses_end)?;
                let subs = argv
                    .iter()
                    .map(index::to_sub)
                    .collect::<EvalResult<Vec<_>>>()
                    .map_err(|e| e.at(*span))?;
                let vals = index::cell_index(&b, &subs).map_err(|e| e.at(*span))?;
                Ok(match vals.len() {
                    0 => Outputs::None,
                    1 => Outputs::One(vals.into_iter().next().unwrap_or_else(Value::empty)),
                    _ => Outputs::Many(vals),
                })
            }
            _ => self.eval_single(frame, node).map(Outputs::One),
        }
    }

    fn eval_single(&mut self, frame: &mut Frame, node: &Node) -> EvalResult<Value> {
        match node {
            Node::Const(_)
            | Node::Scalar { .. }
            | Node::Var { .. }
            | Node::Binary { .. }
            | Node::VarIndex { .. }
            | Node::Unary { .. } => self.eval(frame, node),
            Node::Global { name, span } => self
                .globals
                .get(name.as_ref())
                .cloned()
                .ok_or_else(|| undefined(name).at(*span)),
            Node::Field { base, name, span } => {
                let b = self.eval(frame, base)?;
                get_field(&b, name).map_err(|e| e.at(*span))
            }
            Node::DynField { base, name, span } => {
                let b = self.eval(frame, base)?;
                let n = self
                    .eval(frame, name)?
                    .to_str("field name")
                    .map_err(|e| e.at(*span))?;
                get_field(&b, &n).map_err(|e| e.at(*span))
            }
            Node::Range {
                start,
                step,
                stop,
                span,
            } => {
                let a = self.eval(frame, start)?;
                let s = match step {
                    Some(s) => Some(self.eval(frame, s)?),
                    None => None,
                };
                let b = self.eval(frame, stop)?;
                make_range(&a, s.as_ref(), &b).map_err(|e| e.at(*span))
            }
            Node::Matrix { rows, span } => {
                let mut vals = Vec::with_capacity(rows.len());
                for row in rows {
                    let mut r = Vec::with_capacity(row.len());
                    for e in row {
                        match e {
                            Node::CellIndex { .. } => {
                                r.extend(self.eval_multi(frame, e, usize::MAX)?.into_vec())
                            }
                            _ => r.push(self.eval(frame, e)?),
                        }
                    }
                    vals.push(r);
                }
                super::concat::concat(vals).map_err(|e| e.at(*span))
            }
            Node::CellLit { rows, span } => {
                let mut vals = Vec::with_capacity(rows.len());
                for row in rows {
                    let mut r = Vec::with_capacity(row.len());
                    for e in row {
                        r.push(self.eval(frame, e)?);
                    }
                    vals.push(r);
                }
                super::concat::cell_literal(vals).map_err(|e| e.at(*span))
            }
            Node::Transpose {
                conjugate,
                arg,
                span,
            } => {
                let v = self.eval(frame, arg)?;
                ops::transpose(&v, *conjugate).map_err(|e| e.at(*span))
            }
            Node::AnonFn { code, captures } => {
                let mut captured = Vec::with_capacity(code.n_slots);
                captured.extend(captures.iter().map(|&s| frame[s].clone()));
                Ok(Value::Func(Rc::new(FuncValue::Anon {
                    code: code.clone(),
                    captured,
                })))
            }
            Node::Handle { name, callee } => Ok(Value::Func(Rc::new(FuncValue::Named {
                name: name.clone(),
                callee: callee.clone(),
            }))),
            Node::End {
                position,
                count,
                span,
            } => {
                let base = self.end_stack.last().ok_or_else(|| {
                    EvalError::from(ErrorKind::Misplaced {
                        message: "'end' can only be used inside the subscripts of an array".into(),
                    })
                    .at(*span)
                })?;
                let (r, c) = base.size();
                let v = if *count == 1 {
                    r * c
                } else if *position == 0 {
                    r
                } else if *position == 1 {
                    c
                } else {
                    1
                };
                Ok(Value::Num(v as f64))
            }
            Node::Colon => Ok(Value::str(":")),
            Node::Call { .. } | Node::Index { .. } | Node::CellIndex { .. } => {
                let span = node.span();
                self.eval_multi(frame, node, 1)?
                    .first()
                    .ok_or_else(|| no_value(node, span))
            }
        }
    }

    // ------------------------------------------------------------ calls

    /// Call what a name resolved to.
    pub fn call(
        &mut self,
        callee: &Callee,
        args: Vec<Value>,
        nargout: usize,
    ) -> EvalResult<Outputs> {
        match callee {
            Callee::Builtin(id) => {
                let b = builtins::get(*id);
                if args.len() < b.min_args {
                    return Err(ErrorKind::NotEnoughInputs.into());
                }
                if args.len() > b.max_args {
                    return Err(ErrorKind::TooManyInputs.into());
                }
                match b.imp {
                    Imp::Pure(f) => f(&mut self.ctx, &args, nargout),
                    Imp::Interp(f) => f(self, args, nargout),
                }
            }
            Callee::User(k) => {
                let f = self.functions[*k].clone();
                self.call_user(&f, args, nargout)
            }
            Callee::Unknown(name) => {
                // A function defined after this code was compiled (REPL).
                if let Some(&k) = self.function_index.get(name.as_ref()) {
                    let f = self.functions[k].clone();
                    return self.call_user(&f, args, nargout);
                }
                Err(undefined(name))
            }
        }
    }

    /// Call a function handle.
    pub fn call_function(
        &mut self,
        f: &FuncValue,
        args: Vec<Value>,
        nargout: usize,
    ) -> EvalResult<Outputs> {
        match f {
            FuncValue::Named { callee, .. } => self.call(callee, args, nargout),
            FuncValue::Anon { code, captured } => {
                check_interrupt()?;
                if args.len() > code.n_params {
                    return Err(ErrorKind::TooManyInputs.into());
                }
                if self.calls.len() >= MAX_RECURSION {
                    return Err(ErrorKind::RecursionLimit {
                        name: code.text.clone(),
                        limit: MAX_RECURSION,
                    }
                    .into());
                }
                let mut frame: Frame = Vec::with_capacity(code.n_slots);
                let n_args = args.len();
                frame.extend(args.into_iter().map(Some));
                frame.resize(code.n_params, None);
                frame.extend(captured.iter().cloned());
                frame.resize(code.n_slots, None);
                self.calls.push(CallInfo {
                    nargin: n_args,
                    nargout,
                });
                let r = self.eval_multi(&mut frame, &code.body, nargout.max(1));
                self.calls.pop();
                r
            }
        }
    }

    /// Call any callable value (a handle, or a function name as a string).
    pub fn call_value(
        &mut self,
        f: &Value,
        args: Vec<Value>,
        nargout: usize,
    ) -> EvalResult<Outputs> {
        match f {
            Value::Func(h) => self.call_function(h, args, nargout),
            v if v.is_string() => {
                let name = v.to_str("function name")?;
                let callee = (self.resolver())(&name);
                self.call(&callee, args, nargout)
            }
            other => Err(type_error(format!(
                "Expected a function handle or a function name, not a {}.",
                other.class_name()
            ))),
        }
    }

    fn call_user(
        &mut self,
        f: &UserFunction,
        args: Vec<Value>,
        nargout: usize,
    ) -> EvalResult<Outputs> {
        check_interrupt()?;
        if self.calls.len() >= MAX_RECURSION {
            return Err(ErrorKind::RecursionLimit {
                name: f.name.to_string(),
                limit: MAX_RECURSION,
            }
            .into());
        }
        if args.len() > f.params.len() && f.varargin.is_none() {
            return Err(ErrorKind::TooManyInputs.into());
        }
        if nargout > f.outputs.len().max(1) && f.varargout.is_none() {
            return Err(ErrorKind::TooManyOutputs.into());
        }
        let mut frame: Frame = vec![None; f.n_slots];
        let n_args = args.len();
        let mut rest = Vec::new();
        for (k, a) in args.into_iter().enumerate() {
            match f.params.get(k) {
                Some(&s) => frame[s] = Some(a),
                None => rest.push(a),
            }
        }
        if let Some(s) = f.varargin {
            let n = rest.len();
            frame[s] = Some(Value::Cell(Rc::new(CellArray {
                rows: 1,
                cols: n,
                data: rest,
            })));
        }
        self.calls.push(CallInfo {
            nargin: n_args,
            nargout,
        });
        let r = self.exec_block(&mut frame, &f.body);
        self.calls.pop();
        r?;
        let mut outs = Vec::new();
        let wanted = nargout.max(1);
        for (k, &s) in f.outputs.iter().enumerate() {
            if k >= wanted {
                break;
            }
            match frame[s].take() {
                Some(v) => outs.push(v),
                None if k == 0 && nargout == 0 => break,
                None => {
                    return Err(ErrorKind::Invalid {
                        message: format!(
                            "Output argument '{}' (and possibly others) not assigned a value in the execution with '{}' function.",
                            self.output_name(f, k),
                            f.name
                        ),
                    }
                    .into())
                }
            }
        }
        if let (Some(s), true) = (f.varargout, outs.len() < wanted) {
            if let Some(Value::Cell(c)) = frame[s].take() {
                outs.extend(c.data.iter().take(wanted - outs.len()).cloned());
            }
        }
        Ok(match outs.len() {
            0 => Outputs::None,
            1 => Outputs::One(outs.pop().unwrap_or_else(Value::empty)),
            _ => Outputs::Many(outs),
        })
    }

    fn output_name(&self, _f: &UserFunction, k: usize) -> String {
        format!("output {}", k + 1)
    }

    /// `nargin` of the innermost call.
    pub fn nargin(&self) -> Option<usize> {
        self.calls.last().map(|c| c.nargin)
    }

    /// `nargout` of the innermost call.
    pub fn nargout(&self) -> Option<usize> {
        self.calls.last().map(|c| c.nargout)
    }

    // ------------------------------------------------------------ assignment

    fn assign(&mut self, frame: &mut Frame, t: &Target, v: Value) -> EvalResult<()> {
        if t.path.is_empty() {
            match &t.store {
                Store::Slot(s) => frame[*s] = Some(v),
                Store::Global(n) => {
                    self.globals.insert(n.to_string(), v);
                }
            }
            return Ok(());
        }
        let current = self.take_store(frame, &t.store);
        // Evaluate the subscripts before changing anything; `end` sees
        // the value as it is before the assignment.
        let steps = match self.eval_path(frame, t, current.as_ref()) {
            Ok(s) => s,
            Err(e) => {
                if let Some(c) = current {
                    self.restore_store(frame, &t.store, c);
                }
                return Err(e);
            }
        };
        let new = assign_path(current.clone(), &steps, v);
        match new {
            Ok(val) => {
                self.restore_store(frame, &t.store, val);
                Ok(())
            }
            Err(e) => {
                if let Some(c) = current {
                    self.restore_store(frame, &t.store, c);
                }
                Err(e)
            }
        }
    }

    fn take_store(&mut self, frame: &mut Frame, store: &Store) -> Option<Value> {
        match store {
            Store::Slot(s) => frame[*s].take(),
            Store::Global(n) => self.globals.remove(n.as_ref()),
        }
    }

    fn restore_store(&mut self, frame: &mut Frame, store: &Store, v: Value) {
        match store {
            Store::Slot(s) => frame[*s] = Some(v),
            Store::Global(n) => {
                self.globals.insert(n.to_string(), v);
            }
        }
    }

    fn eval_path(
        &mut self,
        frame: &mut Frame,
        t: &Target,
        current: Option<&Value>,
    ) -> EvalResult<Vec<(Step, Span)>> {
        let mut steps = Vec::with_capacity(t.path.len());
        // The value at each depth, for `end`.
        let mut at: Option<Value> = current.cloned();
        for (step, span) in &t.path {
            let s = match step {
                PathStep::Paren(args) | PathStep::Brace(args) => {
                    let base = at.clone().unwrap_or_else(Value::empty);
                    let vals = self.eval_subscripts(frame, &base, args, t.uses_end)?;
                    let next = at.as_ref().and_then(|b| {
                        let subs: Vec<Sub> =
                            vals.iter().filter_map(|v| index::to_sub(v).ok()).collect();
                        if matches!(step, PathStep::Brace(_)) {
                            index::cell_index(b, &subs)
                                .ok()
                                .and_then(|v| v.into_iter().next())
                        } else {
                            index::index(b, &subs).ok()
                        }
                    });
                    at = next;
                    if matches!(step, PathStep::Brace(_)) {
                        Step::Brace(vals)
                    } else {
                        Step::Subs(vals)
                    }
                }
                PathStep::Field(name) => {
                    at = at.as_ref().and_then(|b| get_field(b, name).ok());
                    Step::Field(name.to_string())
                }
                PathStep::DynField(node) => {
                    let n = self
                        .eval(frame, node)?
                        .to_str("field name")
                        .map_err(|e| e.at(*span))?;
                    at = at.as_ref().and_then(|b| get_field(b, &n).ok());
                    Step::Field(n)
                }
            };
            steps.push((s, *span));
        }
        // `at` held clones that would force copies; drop them before writing.
        drop(at);
        Ok(steps)
    }

    fn delete(&mut self, frame: &mut Frame, t: &Target) -> EvalResult<()> {
        let current = self.take_store(frame, &t.store);
        let steps = match self.eval_path(frame, t, current.as_ref()) {
            Ok(s) => s,
            Err(e) => {
                if let Some(c) = current {
                    self.restore_store(frame, &t.store, c);
                }
                return Err(e);
            }
        };
        let result = delete_path(current.clone(), &steps);
        match result {
            Ok(v) => {
                self.restore_store(frame, &t.store, v);
                Ok(())
            }
            Err(e) => {
                if let Some(c) = current {
                    self.restore_store(frame, &t.store, c);
                }
                Err(e)
            }
        }
    }
}

/// `x(k) = v` in place when `x` is unset, a real scalar, or a uniquely
/// held real row or column and `k` is within it or one past a row's end.
/// Returns false (changing nothing) when the general path must decide.
fn store_element(frame: &mut Frame, slot: Slot, k: f64, v: f64) -> bool {
    if k.is_nan() || !(1.0..=9.0e15).contains(&k) || (k as usize) as f64 != k {
        return false;
    }
    let i = k as usize - 1;
    match &mut frame[slot] {
        cell @ None if i == 0 => {
            *cell = Some(Value::Num(v));
            true
        }
        Some(Value::Num(old)) => match i {
            0 => {
                *old = v;
                true
            }
            1 => {
                let row = Array::row(vec![*old, v]);
                frame[slot] = Some(Value::Array(Rc::new(row)));
                true
            }
            _ => false,
        },
        Some(Value::Array(a)) => {
            let Some(arr) = Rc::get_mut(a) else {
                return false;
            };
            if arr.class() != NumClass::Double || arr.is_complex() {
                return false;
            }
            if i < arr.len() {
                arr.re_mut()[i] = v;
                return true;
            }
            if i == arr.len() && arr.rows() == 1 && arr.len() < index::MAX_ELEMENTS {
                arr.re_mut().push(v);
                let n = arr.len();
                arr.set_shape(1, n);
                return true;
            }
            false
        }
        _ => false,
    }
}

/// An evaluated assignment step.
enum Step {
    Subs(Vec<Value>),
    Brace(Vec<Value>),
    Field(String),
}

fn undefined(name: &str) -> EvalError {
    ErrorKind::Undefined {
        name: name.to_string(),
    }
    .into()
}

fn no_value(node: &Node, span: Option<Span>) -> EvalError {
    let name = match node {
        Node::Call {
            callee: Callee::Builtin(k),
            ..
        } => builtins::get(*k).name.to_string(),
        _ => "the expression".to_string(),
    };
    let e = EvalError::from(ErrorKind::NoValue { name });
    match span {
        Some(s) => e.at(s),
        None => e,
    }
}

fn check_interrupt() -> EvalResult<()> {
    if INTERRUPTED.load(Ordering::Relaxed) {
        INTERRUPTED.store(false, Ordering::Relaxed);
        return Err(ErrorKind::Interrupted.into());
    }
    Ok(())
}

fn get_field(v: &Value, name: &str) -> EvalResult<Value> {
    match v {
        Value::Struct(s) => s
            .get(name)
            .cloned()
            .ok_or_else(|| type_error(format!("Reference to non-existent field '{name}'."))),
        other => Err(type_error(format!(
            "Dot indexing is not supported for variables of this type ({}).",
            other.class_name()
        ))),
    }
}

fn assign_path(current: Option<Value>, steps: &[(Step, Span)], v: Value) -> EvalResult<Value> {
    let Some(((step, span), rest)) = steps.split_first() else {
        return Ok(v);
    };
    match step {
        Step::Field(name) => {
            let mut s = match current {
                Some(Value::Struct(s)) => s,
                None => Rc::new(Struct::new()),
                Some(Value::Array(a)) if a.is_empty() => Rc::new(Struct::new()),
                Some(other) => {
                    return Err(type_error(format!(
                        "Unable to perform assignment because dot indexing is not supported for variables of type '{}'.",
                        other.class_name()
                    ))
                    .at(*span))
                }
            };
            let inner = Rc::make_mut(&mut s);
            let old = inner.remove_for_update(name);
            let new = assign_path(old, rest, v)?;
            inner.set(name, new);
            Ok(Value::Struct(s))
        }
        Step::Subs(args) => {
            let subs = args
                .iter()
                .map(index::to_sub)
                .collect::<EvalResult<Vec<_>>>()
                .map_err(|e| e.at(*span))?;
            if rest.is_empty() {
                return assign_subs(current, &subs, v).map_err(|e| e.at(*span));
            }
            // `s(1).f = v` on a scalar struct, or `c(2){...}`: go through the element.
            let elem = match &current {
                Some(cur) => index::index(cur, &subs).ok(),
                None => None,
            };
            let elem = match elem {
                Some(Value::Cell(c)) if c.data.len() == 1 => Some(c.data[0].clone()),
                other => other,
            };
            let new_elem = assign_path(elem, rest, v)?;
            match (&current, &new_elem) {
                (None, Value::Struct(_)) | (Some(Value::Struct(_)), Value::Struct(_))
                    if subs
                        .iter()
                        .all(|s| matches!(s, Sub::List { at, .. } if at == &[0])) =>
                {
                    Ok(new_elem)
                }
                _ => assign_subs(current, &subs, new_elem).map_err(|e| e.at(*span)),
            }
        }
        Step::Brace(args) => {
            let subs = args
                .iter()
                .map(index::to_sub)
                .collect::<EvalResult<Vec<_>>>()
                .map_err(|e| e.at(*span))?;
            let mut cell = match current {
                Some(Value::Cell(c)) => c,
                None => Rc::new(CellArray::default()),
                Some(Value::Array(a)) if a.is_empty() => Rc::new(CellArray::default()),
                Some(_) => {
                    return Err(type_error(
                        "Unable to perform assignment because brace indexing is not supported for variables of this type.",
                    )
                    .at(*span))
                }
            };
            let new = if rest.is_empty() {
                v
            } else {
                let old = index::cell_index(&Value::Cell(cell.clone()), &subs)
                    .ok()
                    .and_then(|vs| vs.into_iter().next());
                assign_path(old, rest, v)?
            };
            index::assign_cell(Rc::make_mut(&mut cell), &subs, &[new]).map_err(|e| e.at(*span))?;
            Ok(Value::Cell(cell))
        }
    }
}

fn assign_subs(current: Option<Value>, subs: &[Sub], v: Value) -> EvalResult<Value> {
    match (current, v) {
        (Some(Value::Cell(mut c)), Value::Cell(rhs)) => {
            index::assign_cell(Rc::make_mut(&mut c), subs, &rhs.data)?;
            Ok(Value::Cell(c))
        }
        (None, Value::Cell(rhs)) => {
            let mut c = CellArray::default();
            index::assign_cell(&mut c, subs, &rhs.data)?;
            Ok(Value::Cell(Rc::new(c)))
        }
        (Some(Value::Cell(_)), other) => Err(type_error(format!(
            "Conversion to cell from {} is not possible; use braces: c{{...}} = value.",
            other.class_name()
        ))),
        (cur, Value::Struct(s)) if cur.is_none() || matches!(&cur, Some(Value::Struct(_))) => {
            if subs
                .iter()
                .all(|x| matches!(x, Sub::List { at, .. } if at == &[0]))
            {
                Ok(Value::Struct(s))
            } else {
                Err(type_error("Struct arrays are not supported."))
            }
        }
        (cur, Value::Func(f))
            if cur.is_none()
                && subs
                    .iter()
                    .all(|x| matches!(x, Sub::List { at, .. } if at == &[0])) =>
        {
            Ok(Value::Func(f))
        }
        (cur, rhs) => {
            let rhs_arr = rhs.to_array()?;
            let mut arr = match cur {
                None => Array::empty(),
                Some(Value::Array(a)) => Rc::try_unwrap(a).unwrap_or_else(|rc| (*rc).clone()),
                Some(other) if other.is_numeric_like() => other.to_array()?.into_owned(),
                Some(other) => {
                    return Err(type_error(format!(
                        "Unable to perform indexed assignment into a {}.",
                        other.class_name()
                    )))
                }
            };
            index::assign_array(&mut arr, subs, &rhs_arr)?;
            Ok(Value::from_array(arr))
        }
    }
}

fn delete_path(current: Option<Value>, steps: &[(Step, Span)]) -> EvalResult<Value> {
    let Some(((step, span), rest)) = steps.split_first() else {
        return Ok(Value::empty());
    };
    let cur = current
        .ok_or_else(|| type_error("Cannot delete elements of an undefined variable.").at(*span))?;
    match step {
        Step::Subs(args) if rest.is_empty() => {
            let subs = args
                .iter()
                .map(index::to_sub)
                .collect::<EvalResult<Vec<_>>>()
                .map_err(|e| e.at(*span))?;
            let (r, c, keep) = index::delete(cur.size(), &subs).map_err(|e| e.at(*span))?;
            match &cur {
                Value::Cell(cell) => Ok(Value::Cell(Rc::new(CellArray {
                    rows: r,
                    cols: c,
                    data: keep.iter().map(|&k| cell.data[k].clone()).collect(),
                }))),
                _ => {
                    let a = cur.to_array()?;
                    let re = keep.iter().map(|&k| a.re()[k]).collect();
                    let out = match a.im() {
                        Some(im) => Array::complex(r, c, re, keep.iter().map(|&k| im[k]).collect()),
                        None => Array::new(r, c, re),
                    };
                    Ok(Value::from_array(out.with_class(a.class())))
                }
            }
        }
        Step::Field(name) if rest.is_empty() => Err(type_error(format!(
            "Use rmfield to remove the field '{name}'; `s.{name} = []` stores an empty value."
        ))
        .at(*span)),
        _ => {
            // Deleting deeper inside: rebuild the path with the deletion applied.
            let inner_steps = &steps[..1];
            let inner = match step {
                Step::Field(name) => get_field(&cur, name).ok(),
                Step::Subs(args) | Step::Brace(args) => {
                    let subs: Vec<Sub> =
                        args.iter().filter_map(|v| index::to_sub(v).ok()).collect();
                    if matches!(step, Step::Brace(_)) {
                        index::cell_index(&cur, &subs)
                            .ok()
                            .and_then(|v| v.into_iter().next())
                    } else {
                        index::index(&cur, &subs).ok()
                    }
                }
            };
            let new_inner = delete_path(inner, rest)?;
            assign_path(Some(cur), inner_steps, new_inner)
        }
    }
}

impl Struct {
    /// Take a field's value out for updating (it is set again after).
    fn remove_for_update(&mut self, name: &str) -> Option<Value> {
        self.get_mut(name)
            .map(|v| std::mem::replace(v, Value::Num(0.0)))
    }
}

fn switch_matches(s: &Value, c: &Value) -> EvalResult<bool> {
    match c {
        Value::Cell(cell) => {
            for v in &cell.data {
                if switch_matches(s, v)? {
                    return Ok(true);
                }
            }
            Ok(false)
        }
        _ if c.is_string() || s.is_string() => {
            Ok(s.is_string() && c.is_string() && s.to_str("")? == c.to_str("")?)
        }
        _ => {
            if s.numel() == 0 || c.numel() == 0 {
                return Ok(false);
            }
            let x = s.to_array()?;
            let y = c.to_array()?;
            if !y.is_scalar() {
                return Ok(false);
            }
            Ok(x.is_scalar() && x.get_c(0) == y.get_c(0))
        }
    }
}

fn error_struct(e: &EvalError) -> Value {
    let mut s = Struct::new();
    s.set("message", Value::str(&e.kind.to_string()));
    s.set("identifier", Value::str(&e.identifier()));
    s.set("stack", Value::Struct(Rc::new(Struct::new())));
    Value::Struct(Rc::new(s))
}

/// Number of elements of `a:s:b`, with MATLAB's tolerance so that
/// `0:0.1:1` has 11 elements.
pub fn range_count(a: f64, s: f64, b: f64) -> usize {
    if !(a.is_finite() && s.is_finite() && b.is_finite()) || s == 0.0 {
        return 0;
    }
    if (s > 0.0 && a > b) || (s < 0.0 && a < b) {
        return 0;
    }
    let q = (b - a) / s;
    let tol = 3.0 * f64::EPSILON * a.abs().max(b.abs()) / s.abs();
    (q + tol).floor() as usize + 1
}

/// The last element of a non-empty range: `b` itself when it lands on it.
fn range_last(a: f64, s: f64, b: f64, n: usize) -> f64 {
    let last = a + n.saturating_sub(1) as f64 * s;
    if (last - b).abs() <= 3.0 * f64::EPSILON * a.abs().max(b.abs()) {
        b
    } else {
        last
    }
}

/// Element `k` of a range of `n` elements: computed from the nearer end,
/// so that the last element is `b` exactly when it lands on it.
pub fn range_element(a: f64, s: f64, b: f64, n: usize, k: usize) -> f64 {
    let last = range_last(a, s, b, n);
    if k <= n / 2 {
        a + k as f64 * s
    } else {
        last - (n - 1 - k) as f64 * s
    }
}

fn make_range(a: &Value, s: Option<&Value>, b: &Value) -> EvalResult<Value> {
    let first = |v: &Value, what: &str| -> EvalResult<f64> {
        match v {
            Value::Num(x) => Ok(*x),
            _ => {
                let arr = v.to_array()?;
                if arr.is_empty() {
                    return Ok(f64::NAN);
                }
                let _ = what;
                Ok(arr.re()[0])
            }
        }
    };
    let x = first(a, "range start")?;
    let step = match s {
        Some(v) => first(v, "range step")?,
        None => 1.0,
    };
    let y = first(b, "range end")?;
    let n = range_count(x, step, y);
    if n > index::MAX_ELEMENTS {
        return Err(ErrorKind::TooLarge {
            elements: n as f64,
            limit: index::MAX_ELEMENTS,
        }
        .into());
    }
    let data: Vec<f64> = (0..n).map(|k| range_element(x, step, y, n, k)).collect();
    let is_char = a.is_string() && b.is_string();
    let arr = Array::new(1, n, data);
    Ok(Value::from_array(if is_char {
        arr.with_class(NumClass::Char)
    } else {
        arr
    }))
}
