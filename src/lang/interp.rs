//! The interpreter: runs compiled statements over a frame of slots.
//!
//! Owns: execution (statements, control flow, calls, indexing through
//! `index`), the workspace that persists between REPL lines, user-defined
//! functions, the call stack and its recursion limit, and Ctrl-C checks.
//! It must not parse text or format numbers itself (`display` does).

use std::collections::HashMap;
use std::io::Write;
use std::rc::Rc;
use std::sync::atomic::Ordering;

use crate::syntax::ast::{self};
use crate::syntax::Span;

use super::array::Array;
use super::assign::store_element;
use super::builtins::{self};
use super::compile::{
    is_empty_literal, Compiler, FastStore, Node, Op, PathStep, Scope, Slot, Store, Target,
};
use super::display::{self, Format};
use super::error::{ErrorKind, EvalError, EvalResult};
use super::function::Callee;
use super::index::{self, Sub};
use super::range::{range_count, range_last};
use super::scalar;
use super::value::{CellArray, Struct, Value};

/// `x(k) = v` through the scalar fast lane; false when it must go the
/// general way (nothing is changed then).
#[inline]
fn fast_store(frame: &mut Frame, f: &FastStore) -> bool {
    match (scalar::eval(frame, &f.value), scalar::eval(frame, &f.index)) {
        (Some(v), Some(k)) => store_element(frame, f.slot, k, v),
        _ => false,
    }
}

/// Set by the Ctrl-C handler; checked at every loop iteration and call
/// here, and by the algebra's long loops (through `budget::expired`).
pub use crate::budget::INTERRUPTED;

/// Deepest user-function recursion under the budget in force (MATLAB's
/// default of 256 in the generous budget).
pub fn max_recursion() -> usize {
    crate::budget::limits().recursion
}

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
    /// How many warnings were raised, shown or not (compilation of
    /// numeric functions folds a constant only if it raised none).
    pub warnings_raised: u64,
    /// What is assumed of symbols (`syms m positive`, `assume(c >= 0)`).
    pub assumptions: crate::cas::Assumptions,
    /// The figures `plot`, `subplot`, `title`, ... build.
    pub figures: crate::plot::Figures,
    /// When set (by `odelab run`), every `dsolve` answer with conditions
    /// is cross-checked against ode45 and recorded here.
    pub crosschecks: Option<Vec<CrossRecord>>,
    /// The statement being run (for the cross-check table's line numbers).
    pub statement: Option<crate::syntax::Span>,
    /// The budget each run of source text gets (`session::run_source`):
    /// generous in the REPL and lessons, strict with `--budget grading`.
    pub limits: crate::budget::Limits,
}

/// One cross-check of a `dsolve` answer, and where it was asked for.
#[derive(Debug, Clone)]
pub struct CrossRecord {
    /// The statement that called `dsolve`.
    pub span: Option<crate::syntax::Span>,
    /// The comparison, or why none was made.
    pub result: Result<crate::analysis::crosscheck::CrossCheck, crate::analysis::crosscheck::Skip>,
}

impl Ctx {
    /// Write text to the output, ignoring a closed pipe. Beyond the
    /// budget's output allowance nothing more is written (the next step
    /// then stops the script with the budget's error).
    pub fn print(&mut self, text: &str) {
        let mut allowed = crate::budget::output(text.len());
        // A cut inside a character would leave invalid UTF-8: cut before it.
        while !text.is_char_boundary(allowed) {
            allowed -= 1;
        }
        let _ = self.out.write_all(&text.as_bytes()[..allowed]);
    }

    /// Print a warning the way MATLAB does.
    pub fn warn(&mut self, message: &str) {
        self.warnings_raised += 1;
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
    pub(super) params: Vec<Slot>,
    pub(super) varargin: Option<Slot>,
    pub(super) outputs: Vec<Slot>,
    pub(super) output_names: Vec<Rc<str>>,
    pub(super) varargout: Option<Slot>,
    pub(super) n_slots: usize,
    pub(super) body: Vec<Op>,
}

/// Control flow leaving a block.
pub(super) enum Flow {
    Normal,
    Break,
    Continue,
    Return,
}

pub(super) struct CallInfo {
    pub(super) nargin: usize,
    pub(super) nargout: usize,
}

/// The interpreter and its workspace.
pub struct Interp {
    /// Output and settings shared with builtins.
    pub ctx: Ctx,
    pub(super) scope: Scope,
    pub(super) workspace: Frame,
    pub(super) functions: Vec<Rc<UserFunction>>,
    pub(super) function_index: HashMap<String, usize>,
    pub(super) globals: HashMap<String, Value>,
    pub(super) end_stack: Vec<Value>,
    pub(super) calls: Vec<CallInfo>,
    pub(super) frame_pool: Vec<Frame>,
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
                warnings_raised: 0,
                assumptions: crate::cas::Assumptions::new(),
                figures: crate::plot::Figures::default(),
                crosschecks: None,
                statement: None,
                limits: crate::budget::Limits::GENEROUS,
            },
            scope: Scope::default(),
            workspace: Vec::new(),
            functions: Vec::new(),
            function_index: HashMap::new(),
            globals: HashMap::new(),
            end_stack: Vec::new(),
            calls: Vec::new(),
            frame_pool: Vec::new(),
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

    pub(super) fn resolver(&self) -> impl Fn(&str) -> Callee + '_ {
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
        // Register every function's name first, so that bodies compiled
        // next resolve calls to each other whatever their order.
        let mut slots = Vec::with_capacity(program.functions.len());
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
                        output_names: Vec::new(),
                        varargout: None,
                        n_slots: 0,
                        body: Vec::new(),
                    }));
                    k
                }
            };
            slots.push(k);
        }
        for (f, k) in program.functions.iter().zip(slots) {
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

    /// The anonymous function `@(vars) body` compiled from MATLAB text,
    /// with matrix operators made element-wise when asked
    /// (`matlabFunction`).
    pub fn compile_anonymous(
        &mut self,
        vars: &[String],
        body: &str,
        elementwise: bool,
    ) -> EvalResult<Value> {
        let text = format!("@({}) {body}", vars.join(", "));
        let mut ast = crate::syntax::parse_expression_at(&text, 0).map_err(|e| {
            super::error::invalid(format!("cannot compile '{text}': {}", e.message))
        })?;
        if elementwise {
            super::symbolic::make_elementwise(&mut ast);
        }
        let node = {
            let resolve = self.resolver();
            let mut scope = Scope::default();
            Compiler::new(&mut scope, &resolve).root(&ast)?
        };
        let mut frame: Frame = Vec::new();
        self.eval(&mut frame, &node)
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
            output_names: f
                .outputs
                .iter()
                .map(|o| Rc::from(o.node.as_str()))
                .collect(),
            outputs,
            varargout,
            n_slots: scope.len(),
            body,
        })
    }

    // ------------------------------------------------------------ statements

    pub(super) fn exec_block(&mut self, frame: &mut Frame, ops: &[Op]) -> EvalResult<Flow> {
        for op in ops {
            // The scalar store `x(k) = v` is tried here, before entering the
            // large `exec`, because scalar loops are made of little else.
            if let Op::Assign {
                fast: Some(f),
                print: false,
                ..
            } = op
            {
                if fast_store(frame, f) {
                    continue;
                }
            }
            match self.exec(frame, op)? {
                Flow::Normal => {}
                other => return Ok(other),
            }
        }
        Ok(Flow::Normal)
    }

    pub(super) fn show(&mut self, name: &str, v: &Value) {
        let text = display::display(name, v, self.ctx.format);
        self.ctx.print(&text);
    }

    pub(super) fn exec(&mut self, frame: &mut Frame, op: &Op) -> EvalResult<Flow> {
        match op {
            Op::Expr {
                node,
                ans,
                name,
                print,
                span,
            } => {
                self.ctx.statement = Some(*span);
                if let Some(n) = name {
                    let v = self.eval(frame, node)?;
                    if *print {
                        self.show(n, &v);
                    }
                    return Ok(Flow::Normal);
                }
                let out = self.eval_multi(frame, node, 0).map_err(|e| e.at(*span))?;
                // `c{:}` shows every element as `ans`, and keeps the last.
                for v in out.into_vec() {
                    if *print {
                        self.show("ans", &v);
                    }
                    frame[*ans] = Some(v);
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
                if is_empty_literal(value)
                    && matches!(target.path.last(), Some((PathStep::Paren(_), _)))
                {
                    self.delete(frame, target).map_err(|e| e.at(*span))?;
                } else {
                    self.ctx.statement = Some(*span);
                    let v = self.eval(frame, value)?;
                    // A scalar computed the general way (`h*feval(f, t, y)`)
                    // can still be stored in place.
                    let stored = match (&v, &target.fast_index, &target.store) {
                        (Value::Num(x), Some(index), Store::Slot(slot)) => {
                            scalar::eval(frame, index)
                                .is_some_and(|k| store_element(frame, *slot, k, *x))
                        }
                        _ => false,
                    };
                    if !stored {
                        self.assign(frame, target, v)
                            .map_err(|e| e.at(target.span))?;
                    }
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
                self.ctx.statement = Some(*span);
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
            Op::While { cond, body, span } => loop {
                check_interrupt().map_err(|e| e.at(*span))?;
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
                // Neither Ctrl-C nor a spent budget may be caught: the
                // handler would run on (and a loop around it forever).
                Err(e) if matches!(*e.kind, ErrorKind::Interrupted | ErrorKind::Budget(_)) => {
                    return Err(e)
                }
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

    pub(super) fn show_target(&mut self, frame: &Frame, t: &Target) {
        let v = match &t.store {
            Store::Slot(s) => frame[*s].clone(),
            Store::Global(n) => self.globals.get(n.as_ref()).cloned(),
        };
        if let Some(v) = v {
            self.show(&t.name, &v);
        }
    }

    pub(super) fn condition(&mut self, frame: &mut Frame, cond: &Node) -> EvalResult<bool> {
        let v = self.eval(frame, cond)?;
        v.is_true().map_err(|e| match cond.span() {
            Some(s) => e.at(s),
            None => e,
        })
    }

    pub(super) fn exec_for(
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
            if n == 0 {
                // MATLAB leaves the variable empty after a loop that never ran.
                self.assign(frame, var, Value::from_array(Array::new(1, 0, Vec::new())))?;
                return Ok(Flow::Normal);
            }
            let last = range_last(a, s, b, n);
            // A body made only of scalar stores (`Y(i) = Y(i-1) + h*...`)
            // runs them directly; the first that cannot be done in place
            // hands the rest of that iteration to the general path.
            let stores: Option<Vec<&FastStore>> = body
                .iter()
                .map(|op| match op {
                    Op::Assign {
                        fast: Some(f),
                        print: false,
                        ..
                    } => Some(f.as_ref()),
                    _ => None,
                })
                .collect();
            for k in 0..n {
                check_interrupt().map_err(|e| e.at(span))?;
                let v = Value::Num(if k + 1 == n { last } else { a + k as f64 * s });
                match &var.store {
                    Store::Slot(slot) => frame[*slot] = Some(v),
                    Store::Global(_) => self.assign(frame, var, v)?,
                }
                let mut from = 0;
                if let Some(stores) = &stores {
                    from = stores
                        .iter()
                        .position(|f| !fast_store(frame, f))
                        .unwrap_or(body.len());
                }
                if from == body.len() {
                    continue;
                }
                match self.exec_block(frame, &body[from..])? {
                    Flow::Break => break,
                    Flow::Return => return Ok(Flow::Return),
                    _ => {}
                }
            }
            return Ok(Flow::Normal);
        }
        let v = self.eval(frame, values)?;
        let (rows, cols) = v.size();
        if cols == 0 || rows == 0 {
            self.assign(
                frame,
                var,
                Value::from_array(Array::new(rows.min(1), 0, Vec::new())),
            )?;
        }
        for c in 0..cols {
            check_interrupt().map_err(|e| e.at(span))?;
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
}

/// A builtin's error, or the budget's when one ran out on the way (a
/// refusal such as "too many terms" may only be the clock running out).
pub(super) fn blame_budget(e: EvalError) -> EvalError {
    match crate::budget::exhausted() {
        Some(x) if !matches!(*e.kind, ErrorKind::Budget(_) | ErrorKind::Interrupted) => EvalError {
            kind: Box::new(ErrorKind::from(x)),
            ..e
        },
        _ => e,
    }
}

/// Called at every loop iteration and call: Ctrl-C, and one step of the
/// budget (which also reads the clock now and then).
pub(super) fn check_interrupt() -> EvalResult<()> {
    if INTERRUPTED.load(Ordering::Relaxed) {
        INTERRUPTED.store(false, Ordering::Relaxed);
        return Err(ErrorKind::Interrupted.into());
    }
    crate::budget::step().map_err(|e| ErrorKind::from(e).into())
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
