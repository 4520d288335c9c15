//! Control builtins: `tf`, `pid`, `feedback`, `series`, `parallel`,
//! `pole`, `zero`, `dcgain`, `damp`, `step`, `impulse`, `lsim`,
//! `stepinfo`, `bode`, `margin`, `pzmap`, `tfdata`, and the operators on
//! transfer functions.
//!
//! Owns: adapting values to `analysis::lti` and its errors to messages
//! (each prefixed with the builtin's name), and drawing responses when
//! called without outputs — through the same `plot`, `semilogx`,
//! `subplot`, `title`, `xlabel`, `ylabel` builtins a script would call.
//! The mathematics lives in `analysis::lti`; the text in [`show`]. It
//! must not compute responses itself.

mod show;

use std::rc::Rc;

use num_complex::Complex64;

use crate::analysis::lti::{frequency, response, stepinfo, LtiError, Tf};
use crate::syntax::ast::{BinOp, UnOp};

use super::super::array::{Array, NumClass};
use super::super::error::{invalid, type_error, EvalError, EvalResult};
use super::super::interp::Ctx;
use super::super::value::{Struct, Value};
use super::{pure, Builtin, Imp, Outputs, VARIADIC};

pub use show::{disp_text, display_text};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("tf", 1, 3, "tf(num, den): the transfer function num(s)/den(s) (coefficients highest power first); tf('s'): the Laplace variable, so 1/(m*s^2 + c*s + k) builds one; tf(k): a static gain", tf_builtin),
    pure("pid", 0, 4, "pid(Kp, Ki, Kd): the parallel PID controller Kp + Ki/s + Kd*s (missing gains are 0); behaves as a tf in arithmetic", pid_builtin),
    pure("feedback", 2, 3, "feedback(G, H): the closed loop G/(1 + G*H); feedback(G, H, +1) for positive feedback", feedback_builtin),
    pure("series", 2, 2, "series(G, H): G*H, the systems one after the other", series_builtin),
    pure("parallel", 2, 2, "parallel(G, H): G + H, the systems side by side", parallel_builtin),
    pure("pole", 1, 1, "pole(sys): the poles of a transfer function, as a column", pole_builtin),
    pure("zero", 1, 1, "zero(sys): the zeros of a transfer function, as a column", zero_builtin),
    pure("dcgain", 1, 1, "dcgain(sys): the steady-state gain G(0) (Inf for a pole at 0)", dcgain_builtin),
    pure("damp", 1, 1, "damp(sys): table of poles, damping ratios, natural frequencies and time constants; [wn, zeta, p] = damp(sys), sorted by frequency", damp_builtin),
    pure("step", 1, VARIADIC, "step(sys), step(sys, t), step(sys, Tfinal): unit step response (closed form from the poles); [y, t] = step(...) returns it, without outputs it is plotted (step(sys1, sys2, ..., t) plots several)", step_builtin),
    pure("impulse", 1, VARIADIC, "impulse(sys), impulse(sys, t), impulse(sys, Tfinal): unit impulse response; [y, t] = impulse(...) returns it, without outputs it is plotted", impulse_builtin),
    pure("lsim", 3, 3, "lsim(sys, u, t): response to the input samples u at times t (linear between samples), from rest; y = lsim(...)", lsim_builtin),
    pure("stepinfo", 1, VARIADIC, "stepinfo(sys), stepinfo(y, t), stepinfo(y, t, yfinal, yinit): RiseTime (10-90 %), TransientTime, SettlingTime (2 %), SettlingMin, SettlingMax, Overshoot, Undershoot, Peak, PeakTime as a struct; options 'SettlingTimeThreshold', ST and 'RiseTimeLimits', [lo hi]", stepinfo_builtin),
    pure("bode", 1, 2, "bode(sys), bode(sys, w), bode(sys, {wmin, wmax}): frequency response; [mag, phase, w] = bode(...) gives |G(jw)| (absolute) and the phase in degrees, w in rad/s", bode_builtin),
    pure("margin", 1, 1, "[Gm, Pm, Wcg, Wcp] = margin(sys): gain margin (absolute), phase margin (degrees) and their crossover frequencies (Inf and NaN when there is no crossing)", margin_builtin),
    pure("pzmap", 1, 1, "pzmap(sys): plot poles (x) and zeros (o); [p, z] = pzmap(sys)", pzmap_builtin),
    pure("tfdata", 1, 2, "[num, den] = tfdata(sys, 'v'): the coefficient rows (without 'v', in 1x1 cells)", tfdata_builtin),
];

/// A math error as a message naming the builtin.
fn err(func: &str, e: LtiError) -> EvalError {
    invalid(format!("{func}: {e}"))
}

fn tf_value(t: Tf) -> Value {
    Value::Lti(Rc::new(t))
}

/// A transfer function, or a real scalar taken as a static gain.
fn system(v: &Value, func: &str) -> EvalResult<Rc<Tf>> {
    match v {
        Value::Lti(t) => Ok(t.clone()),
        Value::Num(x) => Tf::gain(*x).map(Rc::new).map_err(|e| err(func, e)),
        Value::Bool(b) => Tf::gain(f64::from(u8::from(*b)))
            .map(Rc::new)
            .map_err(|e| err(func, e)),
        other => Err(type_error(format!(
            "{func}: expected a transfer function (tf), not a {}",
            other.class_name()
        ))),
    }
}

/// A real coefficient vector (row, column or scalar).
fn coefficients(v: &Value, func: &str, what: &str) -> EvalResult<Vec<f64>> {
    let a = v.to_array().map_err(|_| {
        type_error(format!(
            "{func}: the {what} must be a numeric vector of coefficients, not a {}",
            v.class_name()
        ))
    })?;
    if a.class() == NumClass::Char {
        return Err(type_error(format!(
            "{func}: the {what} must be a numeric vector of coefficients, not text"
        )));
    }
    if a.is_empty() {
        return Err(invalid(format!("{func}: the {what} must not be empty")));
    }
    if !a.is_vector() {
        return Err(invalid(format!(
            "{func}: the {what} must be a row vector of coefficients (highest power first), not a {}x{} matrix",
            a.rows(),
            a.cols()
        )));
    }
    if a.is_complex() {
        return Err(invalid(format!("{func}: the {what} must be real")));
    }
    Ok(a.re().to_vec())
}

/// A real vector of samples (times, inputs, frequencies).
fn samples(v: &Value, func: &str, what: &str) -> EvalResult<Vec<f64>> {
    let a = v.to_array().map_err(|_| {
        type_error(format!(
            "{func}: {what} must be a numeric vector, not a {}",
            v.class_name()
        ))
    })?;
    if a.class() == NumClass::Char {
        return Err(type_error(format!(
            "{func}: {what} must be numeric, not text"
        )));
    }
    if !a.is_vector() && !a.is_empty() {
        return Err(invalid(format!("{func}: {what} must be a vector")));
    }
    if a.is_complex() {
        return Err(invalid(format!("{func}: {what} must be real")));
    }
    Ok(a.re().to_vec())
}

fn real_scalar(v: &Value, func: &str, what: &str) -> EvalResult<f64> {
    match v {
        Value::Num(_) | Value::Bool(_) => v.to_f64(what),
        Value::Array(a) if a.is_scalar() && !a.is_complex() && a.class() != NumClass::Char => {
            Ok(a.re()[0])
        }
        _ => Err(invalid(format!(
            "{func}: {what} must be a real scalar (a pid controller is SISO)"
        ))),
    }
}

fn column(v: Vec<f64>) -> Value {
    Value::from_array(Array::column(v))
}

fn complex_column(v: &[Complex64]) -> Value {
    if v.is_empty() {
        return Value::from_array(Array::zeros(0, 1));
    }
    Value::from_array(Array::from_complex(v.len(), 1, v))
}

/// Frequency-response data as MATLAB returns it: a 1×1×N array (one
/// input, one output, N frequencies); `squeeze(mag)` is the column.
fn response_shape(v: Vec<f64>) -> Value {
    let n = v.len();
    Value::from_array(Array::row(v).with_dims(&[1, 1, n]))
}

// ---------------------------------------------------------------- operators

/// A prefix operator on a transfer function.
pub fn unary(op: UnOp, v: &Value) -> EvalResult<Value> {
    let t = system(v, "operator")?;
    match op {
        UnOp::Neg => Ok(tf_value(t.neg())),
        UnOp::Plus => Ok(tf_value(t.plain())),
        UnOp::Not => Err(type_error(
            "Operator '~' is not supported for operands of type 'tf'.",
        )),
    }
}

fn operand(v: &Value, op: &str) -> EvalResult<Rc<Tf>> {
    match v {
        Value::Lti(t) => Ok(t.clone()),
        Value::Num(x) => Tf::gain(*x).map(Rc::new).map_err(|e| err(op, e)),
        Value::Bool(b) => Ok(Rc::new(
            Tf::gain(f64::from(u8::from(*b))).map_err(|e| err(op, e))?,
        )),
        Value::Array(a) if a.is_scalar() && !a.is_complex() && a.class() != NumClass::Char => {
            Tf::gain(a.re()[0]).map(Rc::new).map_err(|e| err(op, e))
        }
        other => Err(type_error(format!(
            "Operator '{op}' is not supported between a transfer function and a {} {} (only scalars and SISO transfer functions combine).",
            {
                let (r, c) = other.size();
                format!("{r}x{c}")
            },
            other.class_name()
        ))),
    }
}

/// A binary operator with a transfer function on at least one side.
pub fn binary(op: BinOp, a: &Value, b: &Value) -> EvalResult<Value> {
    let sym = op.symbol();
    let map = |r: Result<Tf, LtiError>| r.map(tf_value).map_err(|e| err(sym, e));
    match op {
        BinOp::Add => map(operand(a, sym)?.add(&*operand(b, sym)?)),
        BinOp::Sub => map(operand(a, sym)?.sub(&*operand(b, sym)?)),
        BinOp::MatMul | BinOp::Mul => map(operand(a, sym)?.mul(&*operand(b, sym)?)),
        BinOp::MatDiv | BinOp::Div => map(operand(a, sym)?.div(&*operand(b, sym)?)),
        BinOp::MatLeftDiv | BinOp::LeftDiv => map(operand(b, sym)?.div(&*operand(a, sym)?)),
        BinOp::MatPow | BinOp::Pow => {
            let base = operand(a, sym)?;
            if matches!(b, Value::Lti(_)) {
                return Err(type_error(
                    "The exponent of a transfer function power must be an integer scalar.",
                ));
            }
            let k = b.to_f64("the exponent").map_err(|_| {
                type_error("The exponent of a transfer function power must be an integer scalar.")
            })?;
            if k.fract() != 0.0 || !k.is_finite() || k.abs() > 1e6 {
                return Err(invalid(
                    "Transfer functions can only be raised to integer powers.",
                ));
            }
            map(base.powi(k as i64))
        }
        _ => Err(type_error(format!(
            "Operator '{sym}' is not supported for transfer functions."
        ))),
    }
}

// ---------------------------------------------------------------- builders

fn tf_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    if args.len() == 1 {
        if args[0].is_string() {
            let name = args[0].to_str("tf")?;
            return match name.as_str() {
                "s" => Ok(tf_value(Tf::s()).into()),
                "z" | "q" | "z^-1" => Err(invalid(
                    "tf: discrete-time transfer functions are not supported; use tf('s')",
                )),
                other => Err(invalid(format!(
                    "tf: unknown variable '{other}'; use tf('s')"
                ))),
            };
        }
        if let Value::Lti(t) = &args[0] {
            return Ok(tf_value(t.plain()).into());
        }
        let k = coefficients(&args[0], "tf", "gain")?;
        if k.len() != 1 {
            return Err(invalid(
                "tf: a single argument must be a scalar gain or 's'",
            ));
        }
        return Ok(tf_value(Tf::gain(k[0]).map_err(|e| err("tf", e))?).into());
    }
    if args.len() == 3 {
        return Err(invalid(
            "tf: discrete-time transfer functions (a sample time) are not supported",
        ));
    }
    let num = coefficients(&args[0], "tf", "numerator")?;
    let den = coefficients(&args[1], "tf", "denominator")?;
    Ok(tf_value(Tf::new(&num, &den).map_err(|e| err("tf", e))?).into())
}

fn pid_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let names = ["Kp", "Ki", "Kd", "Tf"];
    let mut g = [0.0; 4];
    if args.is_empty() {
        g[0] = 1.0;
    }
    for (k, a) in args.iter().enumerate() {
        if matches!(a, Value::Lti(_)) {
            return Err(invalid(
                "pid: converting a transfer function to a pid is not supported; give the gains pid(Kp, Ki, Kd)",
            ));
        }
        g[k] = real_scalar(a, "pid", names[k])?;
        if !g[k].is_finite() {
            return Err(invalid(format!("pid: {} must be finite", names[k])));
        }
    }
    if g[3] != 0.0 {
        return Err(invalid(
            "pid: a derivative filter (Tf) is not supported yet; use pid(Kp, Ki, Kd)",
        ));
    }
    Ok(tf_value(Tf::pid(g[0], g[1], g[2]).map_err(|e| err("pid", e))?).into())
}

fn feedback_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let g = system(&args[0], "feedback")?;
    let h = system(&args[1], "feedback")?;
    let sign = match args.get(2) {
        Some(v) => {
            let s = real_scalar(v, "feedback", "the sign")?;
            if s != 1.0 && s != -1.0 {
                return Err(invalid(
                    "feedback: the sign must be +1 (positive feedback) or -1 (negative, the default)",
                ));
            }
            s
        }
        None => -1.0,
    };
    Ok(tf_value(g.feedback(&h, sign).map_err(|e| err("feedback", e))?).into())
}

fn series_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let g = system(&args[0], "series")?;
    let h = system(&args[1], "series")?;
    Ok(tf_value(h.mul(&g).map_err(|e| err("series", e))?).into())
}

fn parallel_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let g = system(&args[0], "parallel")?;
    let h = system(&args[1], "parallel")?;
    Ok(tf_value(g.add(&h).map_err(|e| err("parallel", e))?).into())
}

fn tfdata_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let t = system(&args[0], "tfdata")?;
    let vector = match args.get(1) {
        Some(v) => {
            let s = v.to_str("tfdata")?;
            if s != "v" {
                return Err(invalid("tfdata: the second argument must be 'v'"));
            }
            true
        }
        None => false,
    };
    // MATLAB pads the numerator with leading zeros to the denominator's length.
    let n = t.num().len().max(t.den().len());
    let pad = |p: &[f64]| {
        let mut v = vec![0.0; n - p.len()];
        v.extend_from_slice(p);
        Value::row(v)
    };
    let (num, den) = (pad(t.num()), pad(t.den()));
    if vector {
        return Ok(Outputs::Many(vec![num, den]));
    }
    let cell = |v: Value| {
        Value::Cell(Rc::new(super::super::value::CellArray {
            rows: 1,
            cols: 1,
            data: vec![v],
        }))
    };
    Ok(Outputs::Many(vec![cell(num), cell(den)]))
}

// ---------------------------------------------------------------- analysis

fn pole_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let t = system(&args[0], "pole")?;
    let p = t.poles().map_err(|e| err("pole", e))?;
    Ok(complex_column(&p).into())
}

fn zero_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let t = system(&args[0], "zero")?;
    let z = t.zeros().map_err(|e| err("zero", e))?;
    Ok(complex_column(&z).into())
}

fn dcgain_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let t = system(&args[0], "dcgain")?;
    Ok(Value::Num(t.dcgain()).into())
}

fn damp_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let t = system(&args[0], "damp")?;
    let rows = t.damp().map_err(|e| err("damp", e))?;
    if nargout == 0 {
        ctx.print(&show::damp_table(&rows));
        return Ok(Outputs::None);
    }
    let wn = rows.iter().map(|r| r.0).collect();
    let zeta = rows.iter().map(|r| r.1).collect();
    let p: Vec<Complex64> = rows.iter().map(|r| r.2).collect();
    Ok(Outputs::Many(vec![
        column(wn),
        column(zeta),
        complex_column(&p),
    ]))
}

/// The times of a response: default, up to Tfinal, or as given.
fn times(t: &Tf, arg: Option<&Value>, func: &'static str) -> EvalResult<Vec<f64>> {
    match arg {
        None => response::default_time(t).map_err(|e| err(func, e)),
        Some(v) => {
            let s = samples(v, func, "the time")?;
            match s.len() {
                0 => Err(invalid(format!(
                    "{func}: the time vector must not be empty"
                ))),
                1 => response::time_to(t, s[0]).map_err(|e| err(func, e)),
                _ => {
                    response::check_times(&s).map_err(|e| err(func, e))?;
                    Ok(s)
                }
            }
        }
    }
}

/// Call another builtin by name, as a script would (the drawing path).
fn call(ctx: &mut Ctx, name: &str, args: &[Value]) -> EvalResult<()> {
    let Some(id) = super::lookup(name) else {
        return Ok(());
    };
    if let Imp::Pure(f) = super::get(id).imp {
        f(ctx, args, 0)?;
    }
    Ok(())
}

/// Draw with `draw`, then put `hold` back as it was: a command that draws
/// several lines holds them itself, and must not leave the user's axes held.
fn keeping_hold(ctx: &mut Ctx, draw: impl FnOnce(&mut Ctx) -> EvalResult<()>) -> EvalResult<()> {
    let held = ctx.figures.current_axes().hold;
    let result = draw(ctx);
    ctx.figures.current_axes().hold = held;
    result
}

fn draw_time(ctx: &mut Ctx, t: &[f64], y: &[f64], title: &str) -> EvalResult<()> {
    call(
        ctx,
        "plot",
        &[Value::row(t.to_vec()), Value::row(y.to_vec())],
    )?;
    call(ctx, "title", &[Value::str(title)])?;
    call(ctx, "xlabel", &[Value::str("Time (seconds)")])?;
    call(ctx, "ylabel", &[Value::str("Amplitude")])
}

fn time_response(
    ctx: &mut Ctx,
    args: &[Value],
    nargout: usize,
    func: &'static str,
) -> EvalResult<Outputs> {
    // step(sys1, 'r--', sys2, ..., t): systems (each with an optional line
    // style), then at most one time argument.
    let mut systems: Vec<(Rc<Tf>, Option<Value>)> = Vec::new();
    let mut time: Option<&Value> = None;
    for (k, a) in args.iter().enumerate() {
        match a {
            Value::Lti(t) if time.is_none() => systems.push((t.clone(), None)),
            _ if a.is_string() && !systems.is_empty() && time.is_none() => {
                if let Some(last) = systems.last_mut() {
                    last.1 = Some(a.clone());
                }
            }
            _ if k == 0 => systems.push((system(a, func)?, None)),
            _ if time.is_none() && k + 1 == args.len() => time = Some(a),
            _ => {
                return Err(invalid(format!(
                    "{func}: use {func}(sys), {func}(sys, t) or {func}(sys1, sys2, ..., t)"
                )))
            }
        }
    }
    if systems.len() > 1 && nargout > 0 {
        return Err(invalid(format!(
            "{func}: with output arguments, give one system"
        )));
    }
    let mut responses = Vec::with_capacity(systems.len());
    for (sys, spec) in &systems {
        sys.require_proper(func).map_err(|e| err(func, e))?;
        let t = times(sys, time, func)?;
        let y = if func == "step" {
            response::step(sys, &t)
        } else {
            response::impulse(sys, &t)
        }
        .map_err(|e| err(func, e))?;
        responses.push((t, y, spec.clone()));
    }
    if nargout == 0 {
        let title = if func == "step" {
            "Step Response"
        } else {
            "Impulse Response"
        };
        let many = responses.len() > 1;
        keeping_hold(ctx, |ctx| {
            for (k, (t, y, spec)) in responses.iter().enumerate() {
                if many && k == 1 {
                    call(ctx, "hold", &[Value::str("on")])?;
                }
                let mut plot_args = vec![Value::row(t.clone()), Value::row(y.clone())];
                plot_args.extend(spec.clone());
                call(ctx, "plot", &plot_args)?;
            }
            Ok(())
        })?;
        call(ctx, "title", &[Value::str(title)])?;
        call(ctx, "xlabel", &[Value::str("Time (seconds)")])?;
        call(ctx, "ylabel", &[Value::str("Amplitude")])?;
        return Ok(Outputs::None);
    }
    let Some((t, y, _)) = responses.pop() else {
        return Err(invalid(format!("{func}: give a system")));
    };
    Ok(Outputs::Many(vec![column(y), column(t)]))
}

fn step_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    time_response(ctx, args, nargout, "step")
}

fn impulse_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    time_response(ctx, args, nargout, "impulse")
}

fn lsim_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let sys = system(&args[0], "lsim")?;
    let u = samples(&args[1], "lsim", "the input u")?;
    let t = samples(&args[2], "lsim", "the time t")?;
    let y = response::lsim(&sys, &u, &t).map_err(|e| err("lsim", e))?;
    if nargout == 0 {
        keeping_hold(ctx, |ctx| {
            call(ctx, "plot", &[Value::row(t.clone()), Value::row(u)])?;
            call(ctx, "hold", &[Value::str("on")])?;
            draw_time(ctx, &t, &y, "Linear Simulation Results")
        })?;
        return Ok(Outputs::None);
    }
    Ok(Outputs::Many(vec![column(y), column(t)]))
}

/// Split `stepinfo`'s arguments into positional ones and the thresholds
/// given by name.
fn step_options(args: &[Value]) -> EvalResult<(&[Value], stepinfo::Thresholds)> {
    let mut th = stepinfo::Thresholds::default();
    let first_name = args
        .iter()
        .position(|v| v.is_string())
        .unwrap_or(args.len());
    let (positional, named) = args.split_at(first_name);
    if named.len() % 2 != 0 {
        return Err(invalid(
            "stepinfo: options come in pairs, e.g. 'SettlingTimeThreshold', 0.05",
        ));
    }
    for pair in named.chunks(2) {
        let name = pair[0].to_str("stepinfo: an option name")?;
        match name.to_ascii_lowercase().as_str() {
            "settlingtimethreshold" => {
                let v = real_scalar(&pair[1], "stepinfo", "SettlingTimeThreshold")?;
                if !(v > 0.0 && v < 1.0) {
                    return Err(invalid(
                        "stepinfo: SettlingTimeThreshold must be between 0 and 1",
                    ));
                }
                th.settling = v;
            }
            "risetimelimits" | "risetimethreshold" => {
                let v = samples(&pair[1], "stepinfo", "RiseTimeLimits")?;
                if v.len() != 2 || !(0.0 <= v[0] && v[0] < v[1] && v[1] <= 1.0) {
                    return Err(invalid(
                        "stepinfo: RiseTimeLimits must be [lo hi] with 0 <= lo < hi <= 1",
                    ));
                }
                th.rise = (v[0], v[1]);
            }
            _ => {
                return Err(invalid(format!(
                    "stepinfo: unknown option '{name}' (use 'SettlingTimeThreshold' or 'RiseTimeLimits')"
                )))
            }
        }
    }
    Ok((positional, th))
}

fn stepinfo_builtin(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let (args, th) = step_options(args)?;
    let Some(first) = args.first() else {
        return Err(invalid("stepinfo: give a system or response data"));
    };
    let info = if let Value::Lti(t) = first {
        if args.len() > 1 {
            return Err(invalid(
                "stepinfo: give either a system, stepinfo(sys), or data, stepinfo(y, t)",
            ));
        }
        stepinfo::from_system_with(t, &th).map_err(|e| err("stepinfo", e))?
    } else {
        if args.len() > 4 {
            return Err(invalid("stepinfo: use stepinfo(y, t, yfinal, yinit)"));
        }
        let y = samples(first, "stepinfo", "the response y")?;
        let t = match args.get(1) {
            Some(v) => samples(v, "stepinfo", "the time t")?,
            None => (0..y.len()).map(|k| (k + 1) as f64).collect(),
        };
        if y.len() != t.len() {
            return Err(invalid(format!(
                "stepinfo: y and t must have the same length ({} and {})",
                y.len(),
                t.len()
            )));
        }
        if y.is_empty() {
            return Err(invalid("stepinfo: the response must not be empty"));
        }
        if t.iter().any(|v| !v.is_finite()) || t.windows(2).any(|w| w[1] <= w[0]) {
            return Err(invalid("stepinfo: the times t must be increasing"));
        }
        let yfinal = match args.get(2) {
            Some(v) => real_scalar(v, "stepinfo", "yfinal")?,
            None => y[y.len() - 1],
        };
        let yinit = match args.get(3) {
            Some(v) => real_scalar(v, "stepinfo", "yinit")?,
            None => 0.0,
        };
        stepinfo::from_samples_with(&y, &t, yfinal, yinit, &th)
    };
    let mut s = Struct::new();
    for (name, v) in info.fields() {
        s.set(name, Value::Num(v));
    }
    Ok(Value::Struct(Rc::new(s)).into())
}

fn frequencies(t: &Tf, arg: Option<&Value>, func: &'static str) -> EvalResult<Vec<f64>> {
    match arg {
        None => frequency::default_frequencies(t).map_err(|e| err(func, e)),
        Some(Value::Cell(c)) if c.data.len() == 2 => {
            let lo = real_scalar(&c.data[0], func, "wmin")?;
            let hi = real_scalar(&c.data[1], func, "wmax")?;
            if !(lo > 0.0 && hi > lo && hi.is_finite()) {
                return Err(invalid(format!(
                    "{func}: the range {{wmin, wmax}} needs 0 < wmin < wmax (rad/s)"
                )));
            }
            let decades = (hi / lo).log10();
            let n = ((decades * 50.0).ceil() as usize).clamp(2, 5000);
            Ok((0..=n)
                .map(|k| lo * 10f64.powf(decades * k as f64 / n as f64))
                .collect())
        }
        Some(v) => {
            let w = samples(v, func, "the frequencies")?;
            if w.is_empty() {
                return Err(invalid(format!(
                    "{func}: the frequencies must not be empty"
                )));
            }
            Ok(w)
        }
    }
}

fn bode_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let sys = system(&args[0], "bode")?;
    let w = frequencies(&sys, args.get(1), "bode")?;
    let (mag, phase) = frequency::bode(&sys, &w).map_err(|e| err("bode", e))?;
    if nargout == 0 {
        let db: Vec<f64> = mag.iter().map(|m| 20.0 * m.log10()).collect();
        call(
            ctx,
            "subplot",
            &[Value::Num(2.0), Value::Num(1.0), Value::Num(1.0)],
        )?;
        call(ctx, "semilogx", &[Value::row(w.clone()), Value::row(db)])?;
        call(ctx, "title", &[Value::str("Bode Diagram")])?;
        call(ctx, "ylabel", &[Value::str("Magnitude (dB)")])?;
        call(
            ctx,
            "subplot",
            &[Value::Num(2.0), Value::Num(1.0), Value::Num(2.0)],
        )?;
        call(ctx, "semilogx", &[Value::row(w), Value::row(phase)])?;
        call(ctx, "ylabel", &[Value::str("Phase (deg)")])?;
        call(ctx, "xlabel", &[Value::str("Frequency (rad/s)")])?;
        return Ok(Outputs::None);
    }
    Ok(Outputs::Many(vec![
        response_shape(mag),
        response_shape(phase),
        column(w),
    ]))
}

fn margin_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let sys = system(&args[0], "margin")?;
    let m = frequency::margins(&sys).map_err(|e| err("margin", e))?;
    if nargout == 0 {
        bode_builtin(ctx, &args[..1], 0)?;
        let text = format!(
            "Gm = {} dB (at {} rad/s), Pm = {} deg (at {} rad/s)",
            crate::lang::printf::c_general(20.0 * m.gain.log10(), 3, false),
            crate::lang::printf::c_general(m.w_gain, 3, false),
            crate::lang::printf::c_general(m.phase, 3, false),
            crate::lang::printf::c_general(m.w_phase, 3, false),
        );
        call(
            ctx,
            "subplot",
            &[Value::Num(2.0), Value::Num(1.0), Value::Num(1.0)],
        )?;
        call(ctx, "title", &[Value::str(&text)])?;
        return Ok(Outputs::None);
    }
    Ok(Outputs::Many(vec![
        Value::Num(m.gain),
        Value::Num(m.phase),
        Value::Num(m.w_gain),
        Value::Num(m.w_phase),
    ]))
}

fn pzmap_builtin(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let sys = system(&args[0], "pzmap")?;
    let p = sys.poles().map_err(|e| err("pzmap", e))?;
    let z = sys.zeros().map_err(|e| err("pzmap", e))?;
    if nargout == 0 {
        let re = |v: &[Complex64]| Value::row(v.iter().map(|c| c.re).collect());
        let im = |v: &[Complex64]| Value::row(v.iter().map(|c| c.im).collect());
        keeping_hold(ctx, |ctx| {
            call(ctx, "plot", &[re(&p), im(&p), Value::str("x")])?;
            call(ctx, "hold", &[Value::str("on")])?;
            call(ctx, "plot", &[re(&z), im(&z), Value::str("o")])
        })?;
        call(ctx, "title", &[Value::str("Pole-Zero Map")])?;
        call(ctx, "xlabel", &[Value::str("Real Axis (seconds^{-1})")])?;
        call(
            ctx,
            "ylabel",
            &[Value::str("Imaginary Axis (seconds^{-1})")],
        )?;
        return Ok(Outputs::None);
    }
    Ok(Outputs::Many(vec![complex_column(&p), complex_column(&z)]))
}
