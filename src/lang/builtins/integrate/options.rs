//! `odeset` and `odeget`, and reading an options struct into the
//! integrators' [`Options`].
//!
//! Owns: MATLAB's option names (matched case-insensitively, by exact name
//! or unambiguous prefix), their type checks, and the mapping of each
//! onto `numeric::rk::Options` or onto what the language layer does
//! itself (`Stats`, `Events`, and for ode15s `Jacobian`, `MaxOrder`,
//! `BDF`). It must not integrate, and must not judge values the engine
//! checks (tolerances, step sizes, the mass matrix, the Jacobian's size,
//! MaxOrder's range).
//!
//! An options value is a plain struct with MATLAB's field names (every
//! name present, unset ones `[]`), so `opts.RelTol` and `struct(...)`
//! built by hand both work.

use std::rc::Rc;

use nalgebra::DMatrix;

use crate::numeric::rk::{ErrorNorm, Options};

use super::super::super::error::{invalid, type_error, EvalResult};
use super::super::super::interp::Ctx;
use super::super::super::value::{Struct, Value};
use super::super::Outputs;

/// MATLAB's `odeset` names, in its order.
const NAMES: &[&str] = &[
    "AbsTol",
    "BDF",
    "Events",
    "InitialSlope",
    "InitialStep",
    "Jacobian",
    "JConstant",
    "JPattern",
    "Mass",
    "MassSingular",
    "MaxOrder",
    "MaxStep",
    "MStateDependence",
    "MvPattern",
    "NonNegative",
    "NormControl",
    "OutputFcn",
    "OutputSel",
    "Refine",
    "RelTol",
    "Stats",
    "Vectorized",
];

/// What the solvers take from an options struct.
pub(in super::super) struct Settings {
    /// The engine's options.
    pub(in super::super) opts: Options,
    /// `Stats`, 'on'.
    pub(in super::super) stats: bool,
    /// `Events`: the event function.
    pub(in super::super) events: Option<Value>,
    /// `Jacobian`: a constant matrix or a function `J(t, y)` (ode15s; the
    /// explicit solvers ignore it, as MATLAB's do).
    pub(in super::super) jacobian: Option<Value>,
    /// `MaxOrder` (ode15s).
    pub(in super::super) max_order: Option<usize>,
    /// `BDF` 'on' (ode15s).
    pub(in super::super) bdf: bool,
}

/// The canonical name for `given`: an exact match (ignoring case) or the
/// only name it is a prefix of.
fn resolve(caller: &str, given: &str) -> EvalResult<&'static str> {
    let lower = given.to_ascii_lowercase();
    if let Some(name) = NAMES.iter().find(|n| n.eq_ignore_ascii_case(given)) {
        return Ok(name);
    }
    let matches: Vec<&'static str> = NAMES
        .iter()
        .copied()
        .filter(|n| !lower.is_empty() && n.to_ascii_lowercase().starts_with(&lower))
        .collect();
    match matches.as_slice() {
        [one] => Ok(one),
        [] => Err(invalid(format!(
            "{caller}: unknown option '{given}' (options are {})",
            NAMES.join(", ")
        ))),
        many => Err(invalid(format!(
            "{caller}: option '{given}' is ambiguous: it could be {}",
            many.join(", ")
        ))),
    }
}

/// `on`/`off` (or a logical), for `Stats` and `NormControl`.
fn on_off(caller: &str, name: &str, v: &Value) -> EvalResult<bool> {
    if let Value::Bool(b) = v {
        return Ok(*b);
    }
    match v
        .to_str(name)
        .ok()
        .map(|s| s.to_ascii_lowercase())
        .as_deref()
    {
        Some("on") => Ok(true),
        Some("off") => Ok(false),
        _ => Err(invalid(format!("{caller}: {name} must be 'on' or 'off'"))),
    }
}

fn is_callable(v: &Value) -> bool {
    matches!(v, Value::Func(_)) || v.is_string()
}

/// Type checks odeset makes when an option is set.
fn check(name: &str, v: &Value) -> EvalResult<()> {
    let real_scalar = |v: &Value| v.is_numeric_like() && !v.is_string() && v.to_f64(name).is_ok();
    let ok = match name {
        "RelTol" | "MaxStep" | "InitialStep" => real_scalar(v),
        "AbsTol" => v.is_numeric_like() && !v.is_string() && v.to_f64_vec(name).is_ok(),
        "Refine" | "MaxOrder" => v.to_usize(name).is_ok(),
        "Stats" | "NormControl" | "BDF" => return on_off("odeset", name, v).map(|_| ()),
        "Jacobian" => {
            is_callable(v) || (v.is_numeric_like() && !v.is_string() && v.to_f64_vec(name).is_ok())
        }
        "Events" | "OutputFcn" => is_callable(v),
        "Mass" => {
            if matches!(v, Value::Func(_)) {
                return Err(invalid(
                    "odeset: Mass must be a constant matrix here; odelab's solvers (ode15s too) do not take a time- or state-dependent mass matrix",
                ));
            }
            v.is_numeric_like() && !v.is_string() && v.to_f64_vec(name).is_ok()
        }
        _ => true,
    };
    if ok {
        Ok(())
    } else {
        Err(type_error(format!(
            "odeset: invalid value for {name} ({})",
            match name {
                "RelTol" | "MaxStep" | "InitialStep" => "a real scalar is expected",
                "AbsTol" => "a real scalar or vector is expected",
                "Refine" | "MaxOrder" => "a positive integer is expected",
                "Events" | "OutputFcn" => "a function handle is expected",
                "Jacobian" => "a real matrix or a function handle is expected",
                _ => "a real matrix is expected",
            }
        )))
    }
}

/// Every option, unset.
fn empty_options() -> Struct {
    let mut s = Struct::new();
    for name in NAMES {
        s.set(name, Value::empty());
    }
    s
}

/// Copy the set (non-empty) fields of `from` into `into`.
fn merge(into: &mut Struct, from: &Struct) -> EvalResult<()> {
    for (k, v) in from.fields() {
        let name = resolve("odeset", k)?;
        if v.numel() > 0 {
            into.set(name, v.clone());
        }
    }
    Ok(())
}

/// `odeset('Name', value, ...)`, `odeset(old, 'Name', value, ...)`,
/// `odeset(old, new)`; with no arguments and no output, the list of names.
pub(in super::super) fn odeset(
    ctx: &mut Ctx,
    args: &[Value],
    nargout: usize,
) -> EvalResult<Outputs> {
    if args.is_empty() && nargout == 0 {
        let lines: Vec<String> = NAMES.iter().map(|n| format!("  {n}\n")).collect();
        ctx.print(&lines.concat());
        return Ok(Outputs::None);
    }
    let mut out = empty_options();
    let mut rest = args;
    while let Some((Value::Struct(s), tail)) = rest.split_first() {
        merge(&mut out, s)?;
        rest = tail;
    }
    if !rest.len().is_multiple_of(2) {
        return Err(invalid(
            "odeset: arguments must be an options struct and/or name-value pairs",
        ));
    }
    for pair in rest.chunks(2) {
        let given = pair[0]
            .to_str("odeset: option name")
            .map_err(|_| type_error("odeset: option names must be strings"))?;
        let name = resolve("odeset", &given)?;
        if pair[1].numel() > 0 || !pair[1].is_numeric_like() {
            check(name, &pair[1])?;
        }
        out.set(name, pair[1].clone());
    }
    Ok(Value::Struct(Rc::new(out)).into())
}

/// `odeget(opts, 'Name')` and `odeget(opts, 'Name', default)`: the value,
/// or the default (`[]`) when it is unset.
pub(in super::super) fn odeget(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let given = args[1]
        .to_str("odeget: option name")
        .map_err(|_| type_error("odeget: the option name must be a string"))?;
    let name = resolve("odeget", &given)?;
    let default = args.get(2).cloned().unwrap_or_else(Value::empty);
    let value = match &args[0] {
        Value::Struct(s) => s
            .fields()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.clone()),
        v if v.is_numeric_like() && v.numel() == 0 => None,
        _ => {
            return Err(type_error(
                "odeget: the first argument must be an options struct from odeset",
            ))
        }
    };
    Ok(match value {
        Some(v) if v.numel() > 0 => v,
        _ => default,
    }
    .into())
}

/// Read an options struct (`None`: every default) for `caller`.
pub(in super::super) fn read(caller: &str, given: Option<&Struct>) -> EvalResult<Settings> {
    let mut settings = Settings {
        opts: Options::default(),
        stats: false,
        events: None,
        jacobian: None,
        max_order: None,
        bdf: false,
    };
    let Some(s) = given else {
        return Ok(settings);
    };
    let bad = |name: &str, what: &str| type_error(format!("{caller}: {name} must be {what}"));
    for (k, v) in s.fields() {
        let name = resolve(caller, k)?;
        if v.numel() == 0 && v.is_numeric_like() {
            continue;
        }
        let o = &mut settings.opts;
        match name {
            "RelTol" => o.rel_tol = v.to_f64(name).map_err(|_| bad(name, "a real scalar"))?,
            "AbsTol" => {
                o.abs_tol = v
                    .to_f64_vec(name)
                    .map_err(|_| bad(name, "a real scalar or vector"))?;
            }
            // MATLAB's odearguments takes |h| and refuses 0 ("MaxStep must
            // be greater than zero."); NaN too here.
            "MaxStep" | "InitialStep" => {
                let h = v.to_f64(name).map_err(|_| bad(name, "a real scalar"))?;
                if h == 0.0 || h.is_nan() {
                    return Err(bad(name, "greater than zero"));
                }
                if name == "MaxStep" {
                    o.max_step = Some(h);
                } else {
                    o.initial_step = Some(h);
                }
            }
            "Refine" => {
                o.refine = Some(
                    v.to_usize(name)
                        .map_err(|_| bad(name, "a positive integer"))?,
                );
            }
            "NormControl" => {
                o.error_norm = if on_off(caller, name, v)? {
                    ErrorNorm::Euclidean
                } else {
                    ErrorNorm::Componentwise
                };
            }
            "Stats" => settings.stats = on_off(caller, name, v)?,
            "Events" if is_callable(v) => settings.events = Some(v.clone()),
            "Events" => return Err(bad(name, "a function handle")),
            "Jacobian" if is_callable(v) => settings.jacobian = Some(v.clone()),
            "Jacobian" => {
                let a = v
                    .to_array()
                    .map_err(|_| bad(name, "a real matrix or a function handle"))?;
                if a.is_complex() || v.is_string() {
                    return Err(bad(name, "a real matrix or a function handle"));
                }
                settings.jacobian = Some(v.clone());
            }
            "MaxOrder" => {
                settings.max_order = Some(
                    v.to_usize(name)
                        .map_err(|_| bad(name, "a positive integer"))?,
                );
            }
            "BDF" => settings.bdf = on_off(caller, name, v)?,
            "Mass" => {
                if matches!(v, Value::Func(_)) {
                    return Err(invalid(format!(
                        "{caller}: only a constant Mass matrix is supported (odelab has no solver for a time- or state-dependent one)"
                    )));
                }
                let a = v.to_array().map_err(|_| bad(name, "a real matrix"))?;
                if a.is_complex() || a.is_empty() {
                    return Err(bad(name, "a real matrix"));
                }
                o.mass = Some(DMatrix::from_column_slice(a.rows(), a.cols(), a.re()));
            }
            "NonNegative" => {
                return Err(invalid(format!(
                    "{caller}: the NonNegative option is not supported yet"
                )))
            }
            // Used by MATLAB's implicit solvers (JConstant, JPattern,
            // Vectorized, MassSingular, ...: odelab's ode15s forms a dense
            // Jacobian and needs a nonsingular mass matrix) or for plotting
            // only (OutputFcn and OutputSel: no output functions are
            // called); ignored, as MATLAB's ode45 ignores what it does not use.
            _ => {}
        }
    }
    Ok(settings)
}
