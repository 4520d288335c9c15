//! The commands that add series: `plot`, `semilogx`, `semilogy`,
//! `loglog`, `stem`, `stairs`, `scatter`, `line`, `fplot`.
//!
//! Owns: MATLAB's argument grammar — groups of `x, y[, spec]` or
//! `y[, spec]`, then name–value properties that apply to every line of the
//! call — and the matrix rules (each column of `Y` is a line; a vector `x`
//! pairs with the dimension of `Y` that matches its length). It must not
//! draw.

use std::rc::Rc;

use super::super::super::array::{Array, NumClass};
use super::super::super::error::{invalid, EvalResult};
use super::super::super::interp::{Ctx, Interp};
use super::super::super::value::Value;
use super::super::Outputs;
use super::axes::label_text;
use crate::plot::{Color, LineKind, Marker, Scale, SeriesKind, Style};

/// One line to add: points, style, legend text.
struct Line {
    x: Vec<f64>,
    y: Vec<f64>,
    style: Style,
    label: Option<String>,
}

fn data(v: &Value, func: &str) -> EvalResult<Rc<Array>> {
    match v {
        Value::Sym(_) => Err(invalid(format!(
            "{func}: the data is symbolic; plot it with fplot(expr, [a b]), or make numbers with double(subs(expr, t, tt))"
        ))),
        Value::Lti(_) => Err(invalid(format!(
            "{func}: to plot a transfer function use step(sys), impulse(sys) or bode(sys)"
        ))),
        _ => {
            let a = v.to_array().map_err(|_| {
                invalid(format!(
                    "{func}: data must be numeric, not a {}",
                    v.class_name()
                ))
            })?;
            if a.class() == NumClass::Char {
                return Err(invalid(format!("{func}: data must be numeric, not text")));
            }
            if a.is_nd() {
                return Err(invalid(format!(
                    "{func}: data must be a vector or a matrix, not an array of {} dimensions (use squeeze)",
                    a.ndims()
                )));
            }
            Ok(Rc::new(a.into_owned()))
        }
    }
}

fn columns(a: &Array) -> Vec<Vec<f64>> {
    let (r, c) = (a.rows(), a.cols());
    (0..c)
        .map(|j| a.re()[j * r..(j + 1) * r].to_vec())
        .collect()
}

fn rows_of(a: &Array) -> Vec<Vec<f64>> {
    let (r, c) = (a.rows(), a.cols());
    (0..r)
        .map(|i| (0..c).map(|j| a.re()[j * r + i]).collect())
        .collect()
}

/// The lines of matrix `m` that pair with a vector of `n` elements: its
/// columns when it has `n` rows, otherwise its rows when it has `n`
/// columns (MATLAB's rule; a square matrix pairs by columns).
fn lines_matching(
    m: &Array,
    n: usize,
    vector: &str,
    matrix: &str,
    func: &str,
) -> EvalResult<Vec<Vec<f64>>> {
    if m.rows() == n {
        Ok(columns(m))
    } else if m.cols() == n {
        Ok(rows_of(m))
    } else {
        Err(invalid(format!(
            "{func}: {vector} has {n} elements but {matrix} is {}×{}; one of {matrix}'s dimensions must match",
            m.rows(),
            m.cols()
        )))
    }
}

/// The lines of one `x, y` pair (MATLAB's rules for vectors and matrices).
fn pair_lines(x: &Array, y: &Array, func: &str) -> EvalResult<Vec<(Vec<f64>, Vec<f64>)>> {
    if x.is_empty() && y.is_empty() {
        return Ok(Vec::new());
    }
    let xv = x.is_vector() || x.is_scalar();
    let yv = y.is_vector() || y.is_scalar();
    match (xv, yv) {
        (true, true) => {
            if x.len() != y.len() {
                return Err(invalid(format!(
                    "{func}: vectors must be the same length (x has {}, y has {})",
                    x.len(),
                    y.len()
                )));
            }
            Ok(vec![(x.re().to_vec(), y.re().to_vec())])
        }
        (true, false) => {
            let ys = lines_matching(y, x.len(), "x", "y", func)?;
            Ok(ys.into_iter().map(|c| (x.re().to_vec(), c)).collect())
        }
        (false, true) => {
            let xs = lines_matching(x, y.len(), "y", "x", func)?;
            Ok(xs.into_iter().map(|c| (c, y.re().to_vec())).collect())
        }
        (false, false) => {
            if (x.rows(), x.cols()) != (y.rows(), y.cols()) {
                return Err(invalid(format!(
                    "{func}: x and y matrices must be the same size ({}×{} and {}×{})",
                    x.rows(),
                    x.cols(),
                    y.rows(),
                    y.cols()
                )));
            }
            Ok(columns(x).into_iter().zip(columns(y)).collect())
        }
    }
}

/// The lines of `y` alone: against 1..n, or real against imaginary.
fn single_lines(y: &Array) -> Vec<(Vec<f64>, Vec<f64>)> {
    if y.is_complex() {
        let im = y.im().map(<[f64]>::to_vec).unwrap_or_default();
        return vec![(y.re().to_vec(), im)];
    }
    if y.is_empty() {
        return Vec::new();
    }
    if y.is_vector() || y.is_scalar() {
        let n = y.len();
        return vec![((1..=n).map(|k| k as f64).collect(), y.re().to_vec())];
    }
    let idx: Vec<f64> = (1..=y.rows()).map(|k| k as f64).collect();
    columns(y).into_iter().map(|c| (idx.clone(), c)).collect()
}

fn spec_of(v: &Value, func: &str) -> EvalResult<Style> {
    let text = v.to_str("a line spec")?;
    Style::parse_spec(&text).map_err(|e| invalid(format!("{func}: {}", e.message)))
}

/// Parse `x1, y1, spec1, x2, y2, ..., name, value, ...`.
fn parse(args: &[Value], func: &str) -> EvalResult<Vec<Line>> {
    let mut lines: Vec<Line> = Vec::new();
    let mut k = 0;
    while k < args.len() {
        let a = &args[k];
        if a.is_string() {
            let text = a.to_str("a line spec")?;
            if lines.is_empty() && Style::is_spec(&text) {
                return Err(invalid(format!(
                    "{func}: the line spec '{text}' must follow the data it styles"
                )));
            }
            break;
        }
        let first = data(a, func)?;
        let second = match args.get(k + 1) {
            Some(b) if !b.is_string() => Some(data(b, func)?),
            _ => None,
        };
        let group = match &second {
            Some(y) => {
                k += 2;
                if first.is_complex() || y.is_complex() {
                    // MATLAB plots the real parts (with a warning).
                    pair_lines(&real(&first), &real(y), func)?
                } else {
                    pair_lines(&first, y, func)?
                }
            }
            None => {
                k += 1;
                single_lines(&first)
            }
        };
        let mut style = Style::default();
        if let Some(s) = args.get(k) {
            if s.is_string() {
                let text = s.to_str("a line spec")?;
                if Style::is_spec(&text) {
                    style = spec_of(s, func)?;
                    k += 1;
                } else if !is_property(&text) && k + 1 == args.len() {
                    return Err(neither(&text, func));
                }
            }
        }
        lines.extend(group.into_iter().map(|(x, y)| Line {
            x,
            y,
            style,
            label: None,
        }));
    }
    properties(&args[k..], &mut lines, func)?;
    Ok(lines)
}

fn real(a: &Array) -> Array {
    Array::new(a.rows(), a.cols(), a.re().to_vec())
}

/// The line properties `plot` and its family read (the last ones are
/// accepted and ignored).
const PROPERTIES: &[&str] = &[
    "linewidth",
    "markersize",
    "color",
    "linestyle",
    "marker",
    "displayname",
    "markerfacecolor",
    "markeredgecolor",
    "linejoin",
    "visible",
    "tag",
    "clipping",
];

fn is_property(name: &str) -> bool {
    PROPERTIES.contains(&name.to_ascii_lowercase().as_str())
}

/// `plot(x, 'q')`: most likely a spec with a typo, not a property without
/// its value; say which character is wrong.
fn neither(text: &str, func: &str) -> super::super::super::error::EvalError {
    let why = match Style::parse_spec(text) {
        Err(e) => e.message,
        Ok(_) => "a line spec has at most four characters".into(),
    };
    invalid(format!(
        "{func}: '{text}' is neither a line spec nor a property: {why}"
    ))
}

/// Name–value pairs that apply to every line of the call.
fn properties(rest: &[Value], lines: &mut [Line], func: &str) -> EvalResult<()> {
    // A spec where a property name should be: plot(x, y, 'r', 'b').
    for (k, v) in rest.iter().enumerate().step_by(2) {
        let Ok(text) = v.to_str("a property") else {
            continue;
        };
        if !is_property(&text) && Style::is_spec(&text) {
            return Err(invalid(format!(
                "{func}: the line spec '{text}' must follow the data it styles (one spec after each x, y pair)"
            )));
        }
        if k + 1 == rest.len() {
            if !is_property(&text) {
                return Err(neither(&text, func));
            }
            return Err(invalid(format!(
                "{func}: property '{text}' has no value (properties come in pairs, e.g. 'LineWidth', 2)"
            )));
        }
    }
    for pair in rest.chunks(2) {
        let name = pair[0].to_str("a property name").map_err(|_| {
            invalid(format!(
                "{func}: expected a property name such as 'LineWidth'"
            ))
        })?;
        let value = &pair[1];
        let positive = |what: &str| -> EvalResult<f64> {
            let v = value.to_f64(&format!("{func}'s {what}"))?;
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(invalid(format!("{func}: {what} must be a positive number")))
            }
        };
        match name.to_ascii_lowercase().as_str() {
            "linewidth" => {
                let w = positive("LineWidth")?;
                lines.iter_mut().for_each(|l| l.style.width = w);
            }
            "markersize" => {
                let m = positive("MarkerSize")?;
                lines.iter_mut().for_each(|l| l.style.marker_size = m);
            }
            "color" => {
                let c = color_value(value, func)?;
                lines.iter_mut().for_each(|l| l.style.color = Some(c));
            }
            "linestyle" => {
                let text = value.to_str("LineStyle")?;
                let kind = LineKind::from_name(&text).ok_or_else(|| {
                    invalid(format!(
                        "{func}: LineStyle '{text}' is not one of - -- : -. none"
                    ))
                })?;
                lines.iter_mut().for_each(|l| l.style.line = kind);
            }
            "marker" => {
                let text = value.to_str("Marker")?;
                let m = Marker::from_name(&text).ok_or_else(|| {
                    invalid(format!(
                        "{func}: Marker '{text}' is not one of o + * . x s d ^ v > < p h none"
                    ))
                })?;
                lines.iter_mut().for_each(|l| l.style.marker = m);
            }
            "displayname" => {
                let text = label_text(value, func)?;
                lines.iter_mut().for_each(|l| l.label = Some(text.clone()));
            }
            other if is_property(other) => {}
            _ => {
                // A short unknown name may be a mistyped spec: say both.
                let spec = match Style::parse_spec(&name) {
                    Err(e) if name.chars().count() <= 4 => {
                        format!("; as a line spec: {}", e.message)
                    }
                    _ => String::new(),
                };
                return Err(invalid(format!(
                    "{func}: unknown property '{name}' (use LineWidth, MarkerSize, Color, LineStyle, Marker or DisplayName){spec}"
                )));
            }
        }
    }
    Ok(())
}

fn color_value(v: &Value, func: &str) -> EvalResult<Color> {
    if v.is_string() {
        let name = v.to_str("Color")?;
        return Color::from_name(&name)
            .ok_or_else(|| invalid(format!("{func}: '{name}' is not a colour (use r g b c m y k w, a name such as 'red', or [r g b])")));
    }
    let rgb = v.to_f64_vec("Color")?;
    match rgb.as_slice() {
        [r, g, b] => Color::from_unit_rgb([*r, *g, *b]).ok_or_else(|| {
            invalid(format!(
                "{func}: an RGB colour has three values between 0 and 1"
            ))
        }),
        _ => Err(invalid(format!(
            "{func}: an RGB colour has three values between 0 and 1"
        ))),
    }
}

fn add(
    ctx: &mut Ctx,
    args: &[Value],
    func: &str,
    scales: Option<(Scale, Scale)>,
    kind: SeriesKind,
    markers_only: bool,
) -> EvalResult<Outputs> {
    let lines = parse(args, func)?;
    let ax = ctx.figures.current_axes();
    if let Some((xs, ys)) = scales {
        ax.prepare(xs, ys);
    }
    for mut l in lines {
        if markers_only {
            if l.style.marker == Marker::None {
                l.style.marker = Marker::Circle;
            }
            l.style.line = LineKind::None;
        }
        ax.add(l.x, l.y, l.style, kind, l.label);
    }
    Ok(Outputs::None)
}

const LIN: Option<(Scale, Scale)> = Some((Scale::Linear, Scale::Linear));

pub(super) fn plot(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(ctx, args, "plot", LIN, SeriesKind::Line, false)
}

pub(super) fn semilogx(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(
        ctx,
        args,
        "semilogx",
        Some((Scale::Log, Scale::Linear)),
        SeriesKind::Line,
        false,
    )
}

pub(super) fn semilogy(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(
        ctx,
        args,
        "semilogy",
        Some((Scale::Linear, Scale::Log)),
        SeriesKind::Line,
        false,
    )
}

pub(super) fn loglog(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(
        ctx,
        args,
        "loglog",
        Some((Scale::Log, Scale::Log)),
        SeriesKind::Line,
        false,
    )
}

/// The arguments without MATLAB's `'filled'` flag (markers are drawn
/// outlined either way).
fn without_filled(args: &[Value]) -> Vec<Value> {
    args.iter()
        .filter(|v| {
            !(v.is_string()
                && v.to_str("an option")
                    .is_ok_and(|t| t.eq_ignore_ascii_case("filled")))
        })
        .cloned()
        .collect()
}

pub(super) fn stem(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(
        ctx,
        &without_filled(args),
        "stem",
        LIN,
        SeriesKind::Stem,
        false,
    )
}

pub(super) fn stairs(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(ctx, args, "stairs", LIN, SeriesKind::Stairs, false)
}

pub(super) fn scatter(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    // scatter(x, y, sz, c): size and colour arguments are not line specs.
    let args = &without_filled(args)[..];
    let cut = args.len().min(2);
    let (data_args, rest) = args.split_at(cut);
    let rest: Vec<Value> = rest
        .iter()
        .skip_while(|v| !v.is_string())
        .cloned()
        .collect();
    let mut all = data_args.to_vec();
    all.extend(rest);
    add(ctx, &all, "scatter", LIN, SeriesKind::Line, true)
}

pub(super) fn line(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    add(ctx, args, "line", None, SeriesKind::Line, false)
}

/// How many points `fplot` samples.
const FPLOT_POINTS: usize = 1001;

pub(super) fn fplot(it: &mut Interp, args: Vec<Value>, _: usize) -> EvalResult<Outputs> {
    let f = &args[0];
    let mut rest = &args[1..];
    let (a, b) = match rest.first() {
        Some(v) if !v.is_string() => {
            rest = &rest[1..];
            let r = v.to_f64_vec("fplot's interval")?;
            match r.as_slice() {
                [a, b] if a.is_finite() && b.is_finite() && a < b => (*a, *b),
                _ => {
                    return Err(invalid(
                        "fplot: the interval must be [a b] with finite a < b",
                    ))
                }
            }
        }
        _ => (-5.0, 5.0),
    };
    let t: Vec<f64> = (0..FPLOT_POINTS)
        .map(|k| a + (b - a) * k as f64 / (FPLOT_POINTS - 1) as f64)
        .collect();
    let y = match f {
        Value::Sym(s) => {
            let mut vars = s.symbols();
            vars.retain(|v| !matches!(&**v, "pi" | "i" | "Inf" | "NaN"));
            if s.vars().is_some_and(|v| v.len() == 1) {
                vars = s.vars().map(<[Rc<str>]>::to_vec).unwrap_or_default();
            }
            if vars.len() > 1 {
                let names: Vec<&str> = vars.iter().map(|v| &**v).collect();
                return Err(invalid(format!(
                    "fplot: the expression must have one variable, not {} ({}); substitute values with subs first",
                    names.len(),
                    names.join(", ")
                )));
            }
            let Some(expr) = s.as_scalar() else {
                return Err(invalid("fplot: give one expression (a 1-by-1 sym)"));
            };
            let name = vars.first().cloned();
            t.iter()
                .map(|&tv| {
                    expr.eval_f64(&|n| (Some(n) == name.as_deref()).then_some(tv))
                        .unwrap_or(f64::NAN)
                })
                .collect::<Vec<f64>>()
        }
        Value::Func(_) => sample_function(it, f, &t)?,
        _ => {
            return Err(invalid(
                "fplot: give a symbolic expression or a function handle, e.g. fplot(@(t) sin(4*t), [0 5])",
            ))
        }
    };
    let mut plot_args = vec![Value::row(t), Value::row(y)];
    plot_args.extend(rest.iter().cloned());
    add(
        &mut it.ctx,
        &plot_args,
        "fplot",
        LIN,
        SeriesKind::Line,
        false,
    )
}

/// Values of a handle at `t`: one vectorised call when it gives as many
/// values, otherwise one call per point (as `fplot` warns and does).
fn sample_function(it: &mut Interp, f: &Value, t: &[f64]) -> EvalResult<Vec<f64>> {
    if let Ok(out) = it.call_value(f, vec![Value::row(t.to_vec())], 1) {
        if let Some(v) = out.first() {
            if let Ok(a) = v.to_array() {
                if a.len() == t.len() && !a.is_complex() {
                    return Ok(a.re().to_vec());
                }
            }
        }
    }
    let mut y = Vec::with_capacity(t.len());
    for &tv in t {
        let out = it.call_value(f, vec![Value::Num(tv)], 1)?;
        let v = out
            .first()
            .ok_or_else(|| invalid("fplot: the function returned nothing"))?;
        let n = v.to_array().map(|a| a.len()).unwrap_or(1);
        if n > 1 {
            return Err(invalid(format!(
                "fplot: the function must give one value for each t, not {n} (at t = {tv})"
            )));
        }
        y.push(v.to_f64("fplot's function value").unwrap_or(f64::NAN));
    }
    Ok(y)
}
