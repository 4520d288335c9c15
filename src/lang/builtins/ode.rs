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
    let answer = ode::solve_parsed(&parsed, &ctx.assumptions)?;
    if steps {
        ctx.print(&answer.steps_text());
    }
    Ok(match answer {
        ode::Answer::One(s) => Outputs::One(SymValue::scalar(s.value).into_value()),
        ode::Answer::Cases(cases) => {
            // One row per case, and a warning that says which is which.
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
            Outputs::One(SymValue::matrix(n, 1, values).into_value())
        }
        // [x, y] = dsolve(...) gives each; one output is a struct, as in MATLAB.
        ode::Answer::System(s) if nargout > 1 => Outputs::Many(
            s.values
                .into_iter()
                .map(|(_, v)| SymValue::scalar(v).into_value())
                .collect(),
        ),
        ode::Answer::System(s) => {
            let mut fields = super::super::value::Struct::new();
            for (name, v) in s.values {
                fields.set(&name, SymValue::scalar(v).into_value());
            }
            Outputs::One(Value::Struct(std::rc::Rc::new(fields)))
        }
    })
}

/// Equations and conditions given as symbolic values.
fn from_symbolic(args: &[Value]) -> EvalResult<input::Parsed> {
    let mut equations = Vec::new();
    let mut conditions = Vec::new();
    for (k, a) in args.iter().enumerate() {
        let s = to_sym(a)?;
        // The first argument holds the equations, the rest conditions.
        if k == 0 {
            equations.extend(s.as_zeros());
        } else {
            conditions.extend(s.as_zeros());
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
