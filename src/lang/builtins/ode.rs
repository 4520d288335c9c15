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
    pure("crosscheck", 2, 3, "crosscheck(sol, 'D2x + 16*x = 0'[, [t0 tf]]): integrate the ODE with ode45 (RelTol 1e-10) from the solution's own initial values and compare; prints the comparison\n  r = crosscheck(...) returns passed, max_error, scale, span, ode, steps", crosscheck),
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
    if ctx.crosschecks.is_some() {
        record_crosscheck(ctx, &answer, &parsed);
    }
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

/// The point the conditions are given at (the first, for a boundary-value
/// problem): where the cross-check starts.
fn condition_point(conditions: &[Expr], unknown: &str) -> Option<f64> {
    fn find(e: &Expr, unknown: &str) -> Option<f64> {
        if let crate::cas::Node::Fun(f, _, arg) = e.node() {
            if &**f == unknown {
                return arg.eval_f64(&|_| None);
            }
        }
        e.children().iter().find_map(|c| find(c, unknown))
    }
    conditions.iter().find_map(|c| find(c, unknown))
}

/// Under `odelab run`: cross-check an answer that has conditions against
/// ode45 (cases of a symbolic regime split are not numeric; skipped).
fn record_crosscheck(ctx: &mut Ctx, answer: &ode::Answer, parsed: &input::Parsed) {
    use crate::analysis::crosscheck;
    let result = match answer {
        ode::Answer::One(s) => {
            let Some(t0) = condition_point(&parsed.conditions, &s.unknown) else {
                return;
            };
            crosscheck::check(&s.value, &s.ode, t0, None)
        }
        ode::Answer::System(s) => {
            let Some(t0) = s
                .values
                .iter()
                .find_map(|(u, _)| condition_point(&parsed.conditions, u))
            else {
                return;
            };
            let (unknowns, values): (Vec<String>, Vec<Expr>) = s.values.iter().cloned().unzip();
            crosscheck::check_system(&values, &unknowns, &parsed.equations, &parsed.var, t0, None)
        }
        ode::Answer::Cases(_) => return,
    };
    let span = ctx.statement;
    if let Some(log) = ctx.crosschecks.as_mut() {
        log.push(super::super::interp::CrossRecord { span, result });
    }
}

/// `crosscheck(sol, ode[, [t0 tf]])`: integrate `ode` with ode45 from the
/// solution's own initial values and compare.
fn crosscheck(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let value = match &args[0] {
        v if v.is_string() => {
            let text = v.to_str("crosscheck's solution")?;
            let e = crate::syntax::parse_expression_at(&text, 0).map_err(|e| {
                invalid(format!(
                    "crosscheck: cannot read the solution: {}",
                    e.message
                ))
            })?;
            crate::cas::lower(&e).map_err(|e| invalid(format!("crosscheck: {e}")))?
        }
        v => to_sym(v)?
            .as_scalar()
            .cloned()
            .ok_or_else(|| invalid("crosscheck: give one solution (a 1-by-1 sym)"))?,
    };
    let parsed = if args[1].is_string() {
        let text = args[1].to_str("crosscheck's ODE")?;
        input::from_strings(std::slice::from_ref(&text)).map_err(|e| {
            let rendered = e.render(std::slice::from_ref(&text));
            invalid(format!(
                "crosscheck: {}",
                rendered.trim_end().trim_start_matches("error: ")
            ))
        })?
    } else {
        from_symbolic(&args[1..2])?
    };
    let ([unknown], [equation]) = (parsed.unknowns.as_slice(), parsed.equations.as_slice()) else {
        return Err(invalid("crosscheck: give one ODE for one unknown"));
    };
    // A solution written with the unknown's name for the variable (x(t)).
    let ode = linear::extract(equation, unknown, &parsed.var)
        .map_err(|e| invalid(format!("crosscheck: {e}")))?;
    let span = match args.get(2) {
        Some(v) => {
            let r = v.to_f64_vec("crosscheck's span")?;
            match r.as_slice() {
                [a, b] if a.is_finite() && b.is_finite() && a != b => Some((*a, *b)),
                _ => return Err(invalid("crosscheck: the span is [t0 tf] with t0 != tf")),
            }
        }
        None => None,
    };
    let t0 = span.map_or(0.0, |s| s.0);
    let c = crate::analysis::crosscheck::check(&value, &ode, t0, span)
        .map_err(|e| invalid(format!("crosscheck: {e}")))?;
    if nargout == 0 {
        ctx.print(&format!("crosscheck: {}\n", crosscheck_line(&c)));
        return Ok(Outputs::None);
    }
    let mut fields = super::super::value::Struct::new();
    fields.set("passed", Value::Bool(c.passed));
    fields.set("max_error", Value::Num(c.max_error));
    fields.set("scale", Value::Num(c.scale));
    fields.set("span", Value::row(vec![c.span.0, c.span.1]));
    fields.set("ode", Value::str(&c.ode));
    fields.set("steps", Value::Num(c.steps as f64));
    Ok(Value::Struct(std::rc::Rc::new(fields)).into())
}

/// One line: what was compared and how it came out.
pub(crate) fn crosscheck_line(c: &crate::analysis::crosscheck::CrossCheck) -> String {
    format!(
        "{} on [{}, {}]: max |analytic - numeric| = {:.1e} ({})",
        c.ode,
        crate::lang::printf::c_general(c.span.0, 4, false),
        crate::lang::printf::c_general(c.span.1, 4, false),
        c.max_error,
        if c.passed { "pass" } else { "FAIL" }
    )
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
