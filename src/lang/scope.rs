//! Scopes: which names are variables where.
//!
//! Owns: the name → slot map of a script workspace, function or anonymous
//! function; the variables a body may assign (so reads of them resolve to
//! slots); the free names of an anonymous function (what it captures); and
//! whether a subscript mentions `end`. It must not build executable code.

use std::collections::{BTreeSet, HashMap};
use std::rc::Rc;

use crate::syntax::ast::{Expr, LValue, SExpr, SStmt, Stmt};

use super::code::Slot;

/// Name → slot map of one scope (a script workspace or a function).
#[derive(Debug, Default, Clone)]
pub struct Scope {
    slots: HashMap<String, Slot>,
    names: Vec<Rc<str>>,
    pub(super) globals: BTreeSet<String>,
}

impl Scope {
    /// The slot of a variable, allocating one when new.
    pub fn slot(&mut self, name: &str) -> Slot {
        if let Some(&s) = self.slots.get(name) {
            return s;
        }
        let s = self.names.len();
        self.slots.insert(name.to_string(), s);
        self.names.push(Rc::from(name));
        s
    }

    /// The slot of a variable, if it is one.
    pub fn get(&self, name: &str) -> Option<Slot> {
        self.slots.get(name).copied()
    }

    /// Number of slots.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether there are no variables.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The name of a slot.
    pub fn name(&self, slot: Slot) -> &Rc<str> {
        &self.names[slot]
    }

    /// All (name, slot) pairs.
    pub fn iter(&self) -> impl Iterator<Item = (&str, Slot)> {
        self.slots.iter().map(|(k, &v)| (k.as_str(), v))
    }
}

/// Whether a subscript mentions `end` of the index it belongs to.
pub(super) fn mentions_end(e: &SExpr) -> bool {
    match &e.node {
        Expr::End => true,
        // `end` inside a nested index refers to that index, not this one.
        Expr::Call(b, _) | Expr::CellIndex(b, _) => mentions_end(b),
        Expr::Paren(x) | Expr::Unary(_, x) | Expr::Transpose(_, x) | Expr::Field(x, _) => {
            mentions_end(x)
        }
        Expr::DynField(a, b) | Expr::Binary(_, a, b) => mentions_end(a) || mentions_end(b),
        Expr::Range { start, step, stop } => {
            mentions_end(start)
                || step.as_ref().is_some_and(|s| mentions_end(s))
                || mentions_end(stop)
        }
        Expr::Matrix(rows) | Expr::Cell(rows) => rows.iter().flatten().any(mentions_end),
        _ => false,
    }
}

/// Names an expression reads that are not bound by its own anonymous
/// functions' parameters.
pub(super) fn free_idents(e: &SExpr, bound: &mut Vec<String>, out: &mut BTreeSet<String>) {
    let mut go = |x: &SExpr, bound: &mut Vec<String>| free_idents(x, bound, out);
    match &e.node {
        Expr::Ident(n) if !bound.contains(n) => {
            out.insert(n.clone());
        }
        Expr::Matrix(rows) | Expr::Cell(rows) => {
            for x in rows.iter().flatten() {
                go(x, bound);
            }
        }
        Expr::Paren(x) | Expr::Unary(_, x) | Expr::Transpose(_, x) | Expr::Field(x, _) => {
            go(x, bound)
        }
        Expr::Binary(_, a, b) | Expr::DynField(a, b) => {
            go(a, bound);
            go(b, bound);
        }
        Expr::Range { start, step, stop } => {
            go(start, bound);
            if let Some(s) = step {
                go(s, bound);
            }
            go(stop, bound);
        }
        Expr::Call(b, args) | Expr::CellIndex(b, args) => {
            go(b, bound);
            for a in args {
                go(a, bound);
            }
        }
        Expr::AnonFn { params, body } => {
            let n = bound.len();
            bound.extend(params.iter().cloned());
            go(body, bound);
            bound.truncate(n);
        }
        _ => {}
    }
}

/// Every variable a body may assign (so that reads of it resolve to a slot).
pub(super) fn collect_assigned(body: &[SStmt], names: &mut Vec<String>, globals: &mut Vec<String>) {
    for s in body {
        match &s.node {
            Stmt::Assign { targets, .. } => {
                for t in targets {
                    if let LValue::Var { name, .. } = &t.node {
                        names.push(name.node.clone());
                    }
                }
            }
            Stmt::For { var, body, .. } => {
                names.push(var.node.clone());
                collect_assigned(body, names, globals);
            }
            Stmt::While { body, .. } => collect_assigned(body, names, globals),
            Stmt::If { arms, otherwise } => {
                for (_, b) in arms {
                    collect_assigned(b, names, globals);
                }
                if let Some(b) = otherwise {
                    collect_assigned(b, names, globals);
                }
            }
            Stmt::Switch {
                cases, otherwise, ..
            } => {
                for (_, b) in cases {
                    collect_assigned(b, names, globals);
                }
                if let Some(b) = otherwise {
                    collect_assigned(b, names, globals);
                }
            }
            Stmt::Try {
                body,
                catch_var,
                handler,
            } => {
                collect_assigned(body, names, globals);
                if let Some(v) = catch_var {
                    names.push(v.node.clone());
                }
                collect_assigned(handler, names, globals);
            }
            Stmt::Global(vs) | Stmt::Persistent(vs) => {
                globals.extend(vs.iter().map(|v| v.node.clone()));
            }
            Stmt::Expr { .. } => names.push("ans".into()),
            Stmt::Command { name, words, .. } if name.node == "syms" => {
                let texts: Vec<String> = words.iter().map(|w| w.node.clone()).collect();
                if let Ok(decl) = super::symbolic::parse_syms(&texts) {
                    names.extend(decl.names.into_iter().map(|(n, _)| n));
                }
            }
            _ => {}
        }
    }
}
