//! `dsolve` in the language: legacy strings (`dsolve('D2x+16*x=0',
//! 'Dx(0)=6', 'x(0)=0', 't')`), prime notation, and the modern symbolic
//! form (`dsolve(diff(x,t,2) + 16*x == 0, [x(0) == 0, Dx(0) == 6])`).
//!
//! Owns: reading the arguments into an `ode::Problem` and the result back
//! into a symbolic value; `'Steps', true` prints the explanation. It must
//! not solve anything itself.

use crate::cas::Expr;
use crate::ode::{self, input, linear};

use super::super::error::{invalid, EvalResult};
use super::super::interp::Ctx;
use super::super::symbolic::{to_sym, SymValue};
use super::super::value::Value;
use super::{pure, Builtin, Outputs, VARIADIC};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("dsolve", 1, VARIADIC, "dsolve('D2x + 16*x = 0', 'x(0) = 0', 'Dx(0) = 6'): closed-form solution of a linear constant-coefficient ODE; also dsolve(eq, conds) with syms x(t), and 'Steps', true", dsolve),
];

fn dsolve(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    // Trailing options.
    let mut args: Vec<Value> = args.to_vec();
    let mut steps = false;
    if args.len() >= 2 {
        let name = args[args.len() - 2].to_str("dsolve").ok();
        if name
            .as_deref()
            .is_some_and(|n| n.eq_ignore_ascii_case("steps"))
        {
            steps = args[args.len() - 1].is_true()?;
            args.truncate(args.len() - 2);
        }
    }
    let parsed = if args.iter().all(Value::is_string) {
        let texts: Vec<String> = args
            .iter()
            .map(|a| a.to_str("dsolve"))
            .collect::<EvalResult<_>>()?;
        input::from_strings(&texts).map_err(|e| {
            let rendered = e.render(&texts);
            invalid(format!(
                "dsolve: {}",
                rendered.trim_end().trim_start_matches("error: ")
            ))
        })?
    } else {
        from_symbolic(&args)?
    };
    let [unknown] = parsed.unknowns.as_slice() else {
        let problem = ode::SystemProblem {
            equations: parsed.equations.clone(),
            unknowns: parsed.unknowns.clone(),
            var: parsed.var.clone(),
            conditions: parsed.conditions.clone(),
        };
        let solution = ode::dsolve_system(&problem, &ctx.assumptions)?;
        if steps {
            for s in &solution.steps {
                ctx.print(&format!("{}: {}\n", s.title, s.text));
            }
        }
        // [x, y] = dsolve(...) gives each; one output is a struct, as in MATLAB.
        if nargout > 1 {
            return Ok(Outputs::Many(
                solution
                    .values
                    .into_iter()
                    .map(|(_, v)| SymValue::scalar(v).into_value())
                    .collect(),
            ));
        }
        let mut s = super::super::value::Struct::new();
        for (name, v) in solution.values {
            s.set(&name, SymValue::scalar(v).into_value());
        }
        return Ok(Outputs::One(Value::Struct(std::rc::Rc::new(s))));
    };
    let [equation] = parsed.equations.as_slice() else {
        return Err(invalid(
            "dsolve: give one differential equation for one unknown",
        ));
    };
    let problem = ode::Problem {
        equation: equation.clone(),
        unknown: unknown.clone(),
        var: parsed.var.clone(),
        conditions: parsed.conditions.clone(),
    };
    let solution = match ode::dsolve(&problem, &ctx.assumptions) {
        Ok(s) => s,
        Err(ode::OdeError::UndecidedSign { .. }) => {
            // The parameters decide the regime: one row per case, and a
            // warning that says which is which (never a silent choice).
            let cases = ode::dsolve_cases(&problem, &ctx.assumptions)?;
            let conditions: Vec<String> = cases
                .iter()
                .enumerate()
                .map(|(k, c)| format!("row {}: {}", k + 1, c.condition))
                .collect();
            ctx.warn(&format!(
                "dsolve: the answer depends on the parameters; {} (use assume(...) to choose)",
                conditions.join("; ")
            ));
            let n = cases.len();
            let values = cases.into_iter().map(|c| c.solution.value).collect();
            return Ok(Outputs::One(SymValue::matrix(n, 1, values).into_value()));
        }
        Err(e) => return Err(e.into()),
    };
    if steps {
        let mut text = String::new();
        for s in &solution.steps {
            text.push_str(&format!("{}: {}\n", s.title, s.text));
        }
        ctx.print(&text);
    }
    Ok(Outputs::One(SymValue::scalar(solution.value).into_value()))
}

/// Equations and conditions given as symbolic values.
fn from_symbolic(args: &[Value]) -> EvalResult<input::Parsed> {
    let mut equations = Vec::new();
    let mut conditions = Vec::new();
    for (k, a) in args.iter().enumerate() {
        let s = to_sym(a)?;
        for e in s.as_zeros() {
            let mut names = Vec::new();
            linear::unknowns_in(&e, &mut names);
            if k == 0 {
                equations.push(e);
            } else {
                conditions.push(e);
            }
        }
    }
    let mut unknowns = Vec::new();
    for e in &equations {
        linear::unknowns_in(e, &mut unknowns);
    }
    // Outputs come in alphabetical order of the unknowns, as MATLAB's do.
    unknowns.sort();
    let var = equations
        .iter()
        .find_map(function_variable)
        .ok_or_else(|| {
            invalid("dsolve: the equation has no unknown function; declare it with syms x(t)")
        })?;
    Ok(input::Parsed {
        equations,
        conditions,
        unknowns,
        var,
    })
}

/// The variable of the first unknown function applied to a symbol.
fn function_variable(e: &Expr) -> Option<String> {
    if let crate::cas::Node::Fun(_, _, arg) = e.node() {
        if let Some(s) = arg.as_symbol() {
            return Some(s.to_string());
        }
    }
    e.children().iter().find_map(function_variable)
}
