//! The commands that choose and decorate figures and axes: `figure`,
//! `subplot`, `hold`, `grid`, `axis`, `xlim`/`ylim`, labels, `legend`,
//! `text`, `close`, `clf`, `gcf`.
//!
//! Owns: their argument rules (MATLAB's, including command syntax such as
//! `hold on` and `axis tight equal`). It must not add series.

use super::super::super::error::{invalid, EvalResult};
use super::super::super::interp::Ctx;
use super::super::super::value::Value;
use super::super::Outputs;
use crate::plot::{Axes, Legend, LegendLocation, Limits};

fn word(v: &Value, func: &str) -> EvalResult<String> {
    v.to_str(&format!("{func}'s option"))
        .map(|s| s.to_ascii_lowercase())
}

/// A positive whole number that names a figure.
pub(super) fn figure_number(v: &Value, func: &str) -> EvalResult<u32> {
    let n = v
        .to_f64("a figure handle")
        .map_err(|_| invalid(format!("{func}: a figure is named by its number")))?;
    if n.fract() != 0.0 || !(1.0..=1e6).contains(&n) {
        return Err(invalid(format!(
            "{func}: a figure number is a whole number from 1 (not {n})"
        )));
    }
    Ok(n as u32)
}

/// Most figures open at once: each is drawn to two files at the end of a
/// run, and a `figure` call in a long loop is a mistake worth a clear
/// error rather than thousands of files.
pub const MAX_OPEN_FIGURES: usize = 1000;

pub(super) fn figure(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let opens_one = match args.first() {
        Some(v) if !v.is_string() => {
            let n = figure_number(v, "figure")?;
            ctx.figures.get(n).is_none()
        }
        _ => true,
    };
    if opens_one && ctx.figures.open().len() >= MAX_OPEN_FIGURES {
        return Err(invalid(format!(
            "figure: {MAX_OPEN_FIGURES} figures are open already; close some (close all) or reuse one with figure(n)"
        )));
    }
    let number = match args.first() {
        Some(v) if !v.is_string() => {
            let n = figure_number(v, "figure")?;
            ctx.figures.select(n);
            n
        }
        // figure('Name', 'x', ...): properties are accepted.
        _ => ctx.figures.new_figure(),
    };
    Ok(handle(number, nargout))
}

fn handle(number: u32, nargout: usize) -> Outputs {
    if nargout > 0 {
        Value::Num(f64::from(number)).into()
    } else {
        Outputs::None
    }
}

pub(super) fn gcf(ctx: &mut Ctx, _: &[Value], _: usize) -> EvalResult<Outputs> {
    Ok(Value::Num(f64::from(ctx.figures.current_number())).into())
}

pub(super) fn subplot(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    // Whole numbers from 1; sizes past 32 are refused below, with the
    // limit in the message.
    let whole = |v: &Value, what: &str| -> EvalResult<usize> {
        let n = v.to_f64(&format!("subplot's {what}"))?;
        if n.is_nan() || n.fract() != 0.0 || n < 1.0 {
            return Err(invalid(format!(
                "subplot: the {what} must be a whole number from 1 (not {n})"
            )));
        }
        Ok(n.min(1e9) as usize)
    };
    let (rows, cols, cells) = match args {
        [mnp] => {
            // subplot(211): three digits, none of them 0.
            let v = whole(mnp, "panel code")?;
            let digits = (v / 100, (v / 10) % 10, v % 10);
            if !(111..=999).contains(&v) || digits.1 == 0 || digits.2 == 0 {
                return Err(invalid(
                    "subplot: use subplot(m, n, p), or three digits from 1 to 9 such as subplot(211)",
                ));
            }
            (digits.0, digits.1, vec![digits.2])
        }
        [m, n, p] => {
            let ps = p.to_f64_vec("subplot's panel")?;
            let mut cells = Vec::with_capacity(ps.len());
            for q in ps {
                cells.push(whole(&Value::Num(q), "panel")?);
            }
            (
                whole(m, "number of rows")?,
                whole(n, "number of columns")?,
                cells,
            )
        }
        _ => return Err(invalid("subplot: use subplot(m, n, p)")),
    };
    if rows > 32 || cols > 32 {
        return Err(invalid("subplot: at most 32 rows and 32 columns"));
    }
    let (Some(&first), Some(&last)) = (cells.iter().min(), cells.iter().max()) else {
        return Err(invalid("subplot: give the panel number p"));
    };
    if first == 0 || last > rows * cols {
        return Err(invalid(format!(
            "subplot: index {last} exceeds the number of panels ({rows}×{cols} = {})",
            rows * cols
        )));
    }
    ctx.figures.current().subplot((rows, cols), (first, last));
    Ok(Outputs::None)
}

fn on_off(args: &[Value], func: &str, current: bool) -> EvalResult<bool> {
    match args.first() {
        None => Ok(!current),
        Some(v) => match word(v, func)?.as_str() {
            "on" | "all" | "minor" => Ok(true),
            "off" => Ok(false),
            other => Err(invalid(format!(
                "{func}: use {func} on or {func} off, not '{other}'"
            ))),
        },
    }
}

pub(super) fn hold(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let ax = ctx.figures.current_axes();
    ax.hold = on_off(args, "hold", ax.hold)?;
    Ok(Outputs::None)
}

pub(super) fn grid(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    // grid(ax, 'on') is not supported: axes are chosen with subplot.
    let ax = ctx.figures.current_axes();
    ax.grid_lines = on_off(args, "grid", ax.grid_lines)?;
    Ok(Outputs::None)
}

/// The limits as drawn, for `v = axis` / `xlim`.
fn limits_now(ax: &Axes) -> [f64; 4] {
    ax.limits()
}

fn limit_pair(v: &Value, func: &str) -> EvalResult<Limits> {
    let lim = v.to_f64_vec(&format!("{func}'s limits"))?;
    match lim.as_slice() {
        [a, b] if a.is_finite() && b.is_finite() && a < b => Ok(Limits::Manual(*a, *b)),
        [a, b] if a.is_nan() || b.is_nan() || a >= b => Err(invalid(format!(
            "{func}: limits must be increasing, [a b] with a < b"
        ))),
        // -Inf or Inf: that end follows the data.
        [a, b] => Ok(Limits::Manual(*a, *b)),
        _ => Err(invalid(format!("{func}: give the limits as [a b]"))),
    }
}

pub(super) fn axis(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let ax = ctx.figures.current_axes();
    for a in args {
        if a.is_string() {
            match word(a, "axis")?.as_str() {
                "tight" => {
                    ax.xlim = Limits::Tight;
                    ax.ylim = Limits::Tight;
                }
                "auto" => {
                    ax.xlim = Limits::Auto;
                    ax.ylim = Limits::Auto;
                }
                "equal" | "image" => ax.equal = true,
                "normal" | "square" | "fill" | "vis3d" => ax.equal = false,
                "on" | "off" | "xy" | "ij" | "manual" | "padded" | "tickaligned" => {}
                other => {
                    return Err(invalid(format!(
                        "axis: unknown option '{other}' (use tight, equal, auto, normal, or [x0 x1 y0 y1])"
                    )))
                }
            }
        } else {
            let v = a.to_f64_vec("axis limits")?;
            if v.len() != 4 && v.len() != 6 {
                return Err(invalid("axis: give the limits as [x0 x1 y0 y1]"));
            }
            ax.xlim = limit_pair(&Value::row(v[0..2].to_vec()), "axis")?;
            ax.ylim = limit_pair(&Value::row(v[2..4].to_vec()), "axis")?;
        }
    }
    if nargout > 0 {
        return Ok(Value::row(limits_now(ax).to_vec()).into());
    }
    Ok(Outputs::None)
}

fn one_limit(ctx: &mut Ctx, args: &[Value], nargout: usize, x: bool) -> EvalResult<Outputs> {
    let func = if x { "xlim" } else { "ylim" };
    let ax = ctx.figures.current_axes();
    if let Some(a) = args.first() {
        let lim = if a.is_string() {
            match word(a, func)?.as_str() {
                "auto" => Limits::Auto,
                "tight" => Limits::Tight,
                "manual" => {
                    let v = limits_now(ax);
                    if x {
                        Limits::Manual(v[0], v[1])
                    } else {
                        Limits::Manual(v[2], v[3])
                    }
                }
                other => {
                    return Err(invalid(format!(
                        "{func}: use {func}([a b]), {func} auto or {func} tight, not '{other}'"
                    )))
                }
            }
        } else {
            limit_pair(a, func)?
        };
        if x {
            ax.xlim = lim;
        } else {
            ax.ylim = lim;
        }
    }
    if nargout > 0 || args.is_empty() {
        let v = limits_now(ax);
        let pair = if x { [v[0], v[1]] } else { [v[2], v[3]] };
        return Ok(Value::row(pair.to_vec()).into());
    }
    Ok(Outputs::None)
}

pub(super) fn xlim(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    one_limit(ctx, args, nargout, true)
}

pub(super) fn ylim(ctx: &mut Ctx, args: &[Value], nargout: usize) -> EvalResult<Outputs> {
    one_limit(ctx, args, nargout, false)
}

/// Label text: a string, a cell array of lines (joined), or a number.
pub(super) fn label_text(v: &Value, func: &str) -> EvalResult<String> {
    match v {
        Value::Cell(c) => {
            let lines: Vec<String> = c
                .data
                .iter()
                .map(|l| label_text(l, func))
                .collect::<EvalResult<_>>()?;
            Ok(lines.join("  "))
        }
        Value::Array(a) if a.class() == super::super::super::array::NumClass::Char => {
            // A char matrix: one line per row.
            let rows = a.rows();
            if rows <= 1 {
                return Ok(a.to_string_lossy());
            }
            let text: Vec<String> = (0..rows)
                .map(|r| {
                    (0..a.cols())
                        .filter_map(|c| char::from_u32(a.at(r, c) as u32))
                        .collect::<String>()
                        .trim_end()
                        .to_string()
                })
                .collect();
            Ok(text.join("  "))
        }
        Value::Num(n) => Ok(crate::lang::printf::c_general(*n, 5, false)),
        _ => v.to_str(func).map_err(|_| {
            invalid(format!(
                "{func}: the text must be a string, not a {}",
                v.class_name()
            ))
        }),
    }
}

/// `xlabel(text, 'FontSize', 12, ...)`: the text, properties accepted.
fn label_arg(args: &[Value], func: &str) -> EvalResult<String> {
    let Some(first) = args.first() else {
        return Err(invalid(format!("{func}: give the text")));
    };
    if args.len().is_multiple_of(2) {
        return Err(invalid(format!(
            "{func}: after the text, properties come in pairs ('FontSize', 12)"
        )));
    }
    label_text(first, func)
}

pub(super) fn xlabel(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let text = label_arg(args, "xlabel")?;
    ctx.figures.current_axes().xlabel = Some(text);
    Ok(Outputs::None)
}

pub(super) fn ylabel(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let text = label_arg(args, "ylabel")?;
    ctx.figures.current_axes().ylabel = Some(text);
    Ok(Outputs::None)
}

pub(super) fn title(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let text = label_arg(args, "title")?;
    ctx.figures.current_axes().title = Some(text);
    Ok(Outputs::None)
}

pub(super) fn sgtitle(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let text = label_arg(args, "sgtitle")?;
    ctx.figures.current().title = Some(text);
    Ok(Outputs::None)
}

pub(super) fn text(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    if args[0].is_string() || args[1].is_string() {
        return Err(invalid(
            "text: give the position as numbers first, text(x, y, 'label')",
        ));
    }
    let x = args[0].to_f64("text's x")?;
    let y = args[1].to_f64("text's y")?;
    let s = label_text(&args[2], "text")?;
    ctx.figures.current_axes().texts.push((x, y, s));
    Ok(Outputs::None)
}

const LEGEND_PROPERTIES: &[&str] = &[
    "location",
    "orientation",
    "fontsize",
    "interpreter",
    "autoupdate",
    "box",
    "numcolumns",
    "textcolor",
    "fontname",
    "edgecolor",
    "color",
];

pub(super) fn legend(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let mut labels: Vec<String> = Vec::new();
    let mut location = LegendLocation::Best;
    let mut k = 0;
    while k < args.len() {
        let a = &args[k];
        if let Value::Cell(c) = a {
            for l in &c.data {
                labels.push(label_text(l, "legend")?);
            }
            k += 1;
            continue;
        }
        let text = label_text(a, "legend")?;
        let lower = text.to_ascii_lowercase();
        if k + 1 < args.len() && LEGEND_PROPERTIES.contains(&lower.as_str()) {
            if lower == "location" {
                let name = args[k + 1].to_str("legend's Location")?;
                location = LegendLocation::from_name(&name).ok_or_else(|| {
                    invalid(format!(
                        "legend: unknown Location '{name}' (use best, northeast, northwest, southeast, southwest)"
                    ))
                })?;
            }
            k += 2;
            continue;
        }
        if labels.is_empty() && args.len() == 1 {
            match lower.as_str() {
                "off" | "hide" => {
                    ctx.figures.current_axes().legend = None;
                    return Ok(Outputs::None);
                }
                "show" | "on" | "toggle" => {
                    let ax = ctx.figures.current_axes();
                    if ax.legend.is_none() {
                        ax.legend = Some(default_legend(ax));
                    }
                    return Ok(Outputs::None);
                }
                "boxoff" | "boxon" => return Ok(Outputs::None),
                _ => {}
            }
        }
        labels.push(text);
        k += 1;
    }
    let ax = ctx.figures.current_axes();
    let n = ax.series.len();
    let extra = labels.len() > n;
    labels.truncate(n);
    ax.legend = Some(if labels.is_empty() {
        Legend {
            location,
            ..default_legend(ax)
        }
    } else {
        Legend {
            labels,
            location,
            covered: n,
        }
    });
    if extra {
        ctx.warn("legend: Ignoring extra legend entries.");
    }
    Ok(Outputs::None)
}

/// `legend` alone: each series' DisplayName, or data1, data2, ...
fn default_legend(ax: &Axes) -> Legend {
    Legend {
        labels: ax
            .series
            .iter()
            .enumerate()
            .map(|(k, s)| s.label.clone().unwrap_or_else(|| format!("data{}", k + 1)))
            .collect(),
        location: LegendLocation::Best,
        covered: ax.series.len(),
    }
}

pub(super) fn close(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    match args.first() {
        None => {
            if let Some(n) = ctx.figures.peek_current().map(|f| f.number) {
                ctx.figures.close(n);
            }
        }
        Some(v) if v.is_string() => match word(v, "close")?.as_str() {
            "all" => ctx.figures.close_all(),
            other => {
                return Err(invalid(format!(
                    "close: use close, close(n) or close all, not '{other}'"
                )))
            }
        },
        Some(v) => {
            for n in v.to_f64_vec("close's figures")? {
                let n = figure_number(&Value::Num(n), "close")?;
                ctx.figures.close(n);
            }
        }
    }
    Ok(Outputs::None)
}

pub(super) fn clf(ctx: &mut Ctx, _: &[Value], _: usize) -> EvalResult<Outputs> {
    ctx.figures.current().clear();
    Ok(Outputs::None)
}
