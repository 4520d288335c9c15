//! Output and messages: `disp`, `display`, `fprintf`, `sprintf`,
//! `num2str`, `mat2str`, `error`, `warning`, `format`, `tic`/`toc`.
//!
//! Owns: MATLAB's format-string semantics (the format is reused until the
//! arguments run out; `%d` of a non-integer prints like `%e`; `\n`, `\t`,
//! `%%` escapes) and number-to-text conversions.

use super::super::array::NumClass;
use super::super::display::{self, Format};
use super::super::error::{invalid, ErrorKind, EvalResult};
use super::super::interp::Ctx;
use super::super::printf::{c_general, format_text, special};
use super::super::value::Value;
use super::{pure, Builtin, Outputs, VARIADIC};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("disp", 1, 1, "disp(x): show x without its name", disp),
    pure("display", 1, 1, "display(x): show x as a statement without ';' would", display_fn),
    pure("fprintf", 0, VARIADIC, "fprintf(format, args...): formatted output (fprintf(1, ...) too)", fprintf),
    pure("printf", 0, VARIADIC, "printf(format, args...): formatted output", fprintf),
    pure("sprintf", 1, VARIADIC, "sprintf(format, args...): formatted text", sprintf),
    pure("num2str", 1, 2, "num2str(x), num2str(x, digits), num2str(x, format): number as text", num2str),
    pure("mat2str", 1, 2, "mat2str(A), mat2str(A, digits): text that evaluates to A", mat2str),
    pure("error", 1, VARIADIC, "error(message), error(id, format, args...): raise an error", error),
    pure("warning", 0, VARIADIC, "warning(message), warning off, warning on: print a warning", warning),
    pure("format", 0, 2, "format short | format long: digits shown", format),
    pure("tic", 0, 0, "tic: start a stopwatch", tic),
    pure("toc", 0, 1, "toc: seconds since tic", toc),
    pure("clc", 0, 0, "clc: clear the screen (does nothing in scripts)", |_, _, _| Ok(Outputs::None)),
    pure("beep", 0, 0, "beep: does nothing", |_, _, _| {
        Ok(Outputs::None)
    }),
    pure("more", 0, 1, "more off: does nothing (no pager)", |_, _, _| Ok(Outputs::None)),
    pure("pause", 0, 1, "pause(t): does nothing in odelab (scripts never wait)", |_, _, _| Ok(Outputs::None)),
    pure("help", 0, 1, "help NAME: show the help of a builtin; help: list them", help),
    pure("drawnow", 0, VARIADIC, "drawnow: does nothing", |_, _, _| Ok(Outputs::None)),
];

fn disp(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let text = display::disp(&args[0], ctx.format);
    ctx.print(&text);
    Ok(Outputs::None)
}

fn display_fn(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let text = display::display("ans", &args[0], ctx.format);
    ctx.print(&text);
    Ok(Outputs::None)
}

fn format(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    // `format long g` arrives as two words.
    let mut which = String::new();
    for v in args {
        which.push_str(&v.to_str("format")?.to_ascii_lowercase());
    }
    if which.is_empty() {
        which.push_str("short");
    }
    ctx.format = match which.as_str() {
        "long" | "longg" | "longe" => Format::Long,
        "short" | "shortg" | "shorte" | "compact" | "loose" => Format::Short,
        other => {
            return Err(invalid(format!(
                "format: unknown format '{other}' (use short or long)"
            )))
        }
    };
    Ok(Outputs::None)
}

fn tic(ctx: &mut Ctx, _: &[Value], nargout: usize) -> EvalResult<Outputs> {
    ctx.tic = Some(std::time::Instant::now());
    Ok(if nargout > 0 {
        Value::Num(0.0).into()
    } else {
        Outputs::None
    })
}

fn toc(ctx: &mut Ctx, _: &[Value], nargout: usize) -> EvalResult<Outputs> {
    let t = ctx
        .tic
        .map(|s| s.elapsed().as_secs_f64())
        .ok_or_else(|| invalid("toc: call tic first"))?;
    if nargout == 0 {
        ctx.print(&format!("Elapsed time is {t:.6} seconds.\n"));
        return Ok(Outputs::None);
    }
    Ok(Value::Num(t).into())
}

fn error(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    if let Value::Struct(s) = &args[0] {
        let message = s
            .get("message")
            .and_then(|m| m.to_str("").ok())
            .unwrap_or_default();
        let identifier = s
            .get("identifier")
            .and_then(|m| m.to_str("").ok())
            .unwrap_or_default();
        return Err(ErrorKind::User {
            identifier,
            message,
        }
        .into());
    }
    let first = args[0].to_str("error: message")?;
    // error('pkg:id', fmt, ...) when the first argument looks like an id
    // and more arguments follow (or it has no spaces and a colon).
    let looks_like_id = first.contains(':') && !first.contains(' ') && !first.ends_with(':');
    let (identifier, message) = if looks_like_id && args.len() > 1 {
        (
            first,
            format_text(&args[1].to_str("error: format")?, &args[2..])?,
        )
    } else if args.len() > 1 {
        (String::new(), format_text(&first, &args[1..])?)
    } else {
        (String::new(), first)
    };
    Err(ErrorKind::User {
        identifier,
        message,
    }
    .into())
}

fn warning(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let Some(first) = args.first() else {
        return Ok(Outputs::None);
    };
    let text = first.to_str("warning: message")?;
    match text.as_str() {
        "off" => {
            ctx.warnings_off = true;
            return Ok(Outputs::None);
        }
        "on" => {
            ctx.warnings_off = false;
            return Ok(Outputs::None);
        }
        _ => {}
    }
    let looks_like_id = text.contains(':') && !text.contains(' ') && args.len() > 1;
    let message = if looks_like_id {
        format_text(&args[1].to_str("warning: format")?, &args[2..])?
    } else if args.len() > 1 {
        format_text(&text, &args[1..])?
    } else {
        text
    };
    ctx.warn(&message);
    Ok(Outputs::None)
}

fn fprintf(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let mut rest = args;
    // fprintf(1, ...) and fprintf(2, ...) name stdout and stderr.
    let mut to_stderr = false;
    if let Some(Value::Num(fid)) = rest.first() {
        if rest.len() >= 2 && (*fid == 1.0 || *fid == 2.0) {
            to_stderr = *fid == 2.0;
            rest = &rest[1..];
        }
    }
    let Some(fmt) = rest.first() else {
        return Ok(Outputs::None);
    };
    let text = if fmt.is_string() {
        format_text(&fmt.to_str("fprintf: format")?, &rest[1..])?
    } else {
        // fprintf(x) with a number prints it like %g... MATLAB needs a format.
        format_text("%g\n", rest)?
    };
    if to_stderr {
        eprint!("{text}");
    } else {
        ctx.print(&text);
    }
    Ok(Outputs::None)
}

fn sprintf(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let fmt = args[0].to_str("sprintf: format")?;
    Ok(Value::str(&format_text(&fmt, &args[1..])?).into())
}

fn num2str(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let v = &args[0];
    if v.is_string() {
        return Ok(v.clone().into());
    }
    let a = v.to_array()?;
    if let Some(f) = args.get(1) {
        if f.is_string() {
            let text = format_text(&f.to_str("num2str: format")?, std::slice::from_ref(v))?;
            return Ok(Value::str(text.trim()).into());
        }
        let digits = f.to_usize("num2str: precision")?.clamp(1, 17);
        if a.is_complex() {
            return Ok(one_or_rows(&complex_rows(&a, digits + 7, digits)).into());
        }
        if a.is_scalar() {
            return Ok(Value::str(&c_general(a.re()[0], digits, false)).into());
        }
        // A precision for a matrix: `%{p+7}.{p}g` per column (Octave).
        let cell = move |x: f64| pad_left(c_general(x, digits, false), digits + 7);
        return Ok(one_or_rows(&rows_of(&a, cell)).into());
    }
    if a.is_complex() {
        // Octave's num2str.m: one field width from the largest part.
        let largest = a
            .re()
            .iter()
            .chain(a.im().unwrap_or(&[]))
            .filter(|x| x.is_finite())
            .fold(0.0f64, |m, x| m.max(x.abs()));
        let magnitude = if largest > 0.0 {
            largest.log10().floor() as i64
        } else {
            0
        };
        let integers = a
            .re()
            .iter()
            .chain(a.im().unwrap_or(&[]))
            .all(|x| !x.is_finite() || x.fract() == 0.0);
        let rows = if integers {
            let d = (magnitude + 3).max(1) as usize;
            complex_rows(&a, d, d)
        } else {
            let d = (magnitude + 5).clamp(5, 16) as usize;
            complex_rows(&a, d + 7, d)
        };
        return Ok(one_or_rows(&rows).into());
    }
    if a.is_scalar() {
        return Ok(Value::str(&num_scalar(a.re()[0])).into());
    }
    // Matrices, as Octave's num2str.m lays them out: every column in one
    // field width from the largest magnitude (integers: its digits + 2,
    // at least 5 with Inf/NaN about; others `%{d+7}.{d}g` with
    // d = max(floor(log10 max|x|) + 5, 5)), then the blank columns common
    // to all rows trimmed.
    let finite_max = a
        .re()
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let magnitude = if finite_max > 0.0 {
        finite_max.log10().floor() as i64
    } else {
        0
    };
    let all_int = a.re().iter().all(|x| !x.is_finite() || x.fract() == 0.0);
    let rows = if all_int {
        let mut width = (magnitude.max(0) + 1 + 2) as usize;
        if a.re().iter().any(|x| !x.is_finite()) {
            width = width.max(5);
        }
        rows_of(&a, move |x| pad_left(num_scalar(x), width))
    } else {
        let digits = (magnitude + 5).clamp(5, 16) as usize;
        rows_of(&a, move |x| {
            pad_left(c_general(x, digits, false), digits + 7)
        })
    };
    Ok(one_or_rows(&rows).into())
}

/// One line as a char row vector, several as a char matrix.
fn one_or_rows(lines: &[String]) -> Value {
    match lines {
        [one] => Value::str(one),
        _ => super::types::char_rows(lines),
    }
}

fn pad_left(s: String, width: usize) -> String {
    format!("{s:>width$}")
}

/// Each row of `a` with every element formatted by `cell`, then the blank
/// columns common to all rows removed from both ends (`strtrim` of a char
/// matrix).
fn rows_of(a: &super::super::array::Array, cell: impl Fn(f64) -> String) -> Vec<String> {
    let lines: Vec<String> = (0..a.rows())
        .map(|r| (0..a.cols()).map(|c| cell(a.at(r, c))).collect())
        .collect();
    trim_common(lines)
}

/// Complex elements as Octave's num2str.m prints them: the real part as
/// `%{w}.{d}g`, the imaginary part as `%-+{w}.{d}g`, then `i`, with the
/// padding before each `i` moved after it.
fn complex_rows(a: &super::super::array::Array, width: usize, digits: usize) -> Vec<String> {
    let lines: Vec<String> = (0..a.rows())
        .map(|r| {
            let mut line = String::new();
            for c in 0..a.cols() {
                let z = a.get_c(c * a.rows() + r);
                line.push_str(&pad_left(c_general(z.re, digits, false), width));
                let im = c_general(z.im, digits, false);
                let im = if im.starts_with('-') {
                    im
                } else {
                    format!("+{im}")
                };
                line.push_str(&format!("{im:<width$}"));
                line.push('i');
            }
            // "( +)i" → "i$1".
            let mut out = String::with_capacity(line.len());
            let mut spaces = 0;
            for ch in line.chars() {
                match ch {
                    ' ' => spaces += 1,
                    'i' => {
                        out.push('i');
                        out.extend(std::iter::repeat_n(' ', spaces));
                        spaces = 0;
                    }
                    other => {
                        out.extend(std::iter::repeat_n(' ', spaces));
                        spaces = 0;
                        out.push(other);
                    }
                }
            }
            out.extend(std::iter::repeat_n(' ', spaces));
            out
        })
        .collect();
    trim_common(lines)
}

/// Remove the blank columns common to all lines from both ends.
fn trim_common(lines: Vec<String>) -> Vec<String> {
    let lead = lines
        .iter()
        .map(|l| l.len() - l.trim_start().len())
        .min()
        .unwrap_or(0);
    let lines: Vec<String> = lines.iter().map(|l| l[lead..].to_string()).collect();
    let width = lines.iter().map(|l| l.trim_end().len()).max().unwrap_or(0);
    lines
        .into_iter()
        .map(|l| l[..width.min(l.len())].to_string())
        .collect()
}

/// num2str of one real number: integers exactly, others with
/// max(floor(log10|x|) + 5, 5) significant digits (`%g`-style).
fn num_scalar(x: f64) -> String {
    if !x.is_finite() {
        return special(x);
    }
    if x.fract() == 0.0 && x.abs() < 1e15 {
        return format!("{}", x as i128);
    }
    let digits = if x == 0.0 {
        0
    } else {
        x.abs().log10().floor() as i32
    };
    let sig = (digits + 5).clamp(5, 16) as usize;
    c_general(x, sig, false)
}

fn mat2str(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let digits = match args.get(1) {
        Some(v) => v.to_usize("mat2str: precision")?.clamp(1, 17),
        None => 15,
    };
    let v = &args[0];
    if v.is_string() {
        return Ok(Value::str(&format!("'{}'", v.to_str("")?.replace('\'', "''"))).into());
    }
    let a = v.to_array()?;
    if a.is_empty() {
        return Ok(Value::str("[]").into());
    }
    let logical = a.class() == NumClass::Logical;
    let one = |k: usize| -> String {
        let c = a.get_c(k);
        let f = |x: f64| {
            if logical {
                if x != 0.0 {
                    "true".into()
                } else {
                    "false".into()
                }
            } else {
                c_general(x, digits, false)
            }
        };
        if a.is_complex() {
            let sign = if c.im < 0.0 { "-" } else { "+" };
            format!("{}{sign}{}i", f(c.re), f(c.im.abs()))
        } else {
            f(c.re)
        }
    };
    if a.is_scalar() {
        return Ok(Value::str(&one(0)).into());
    }
    let rows: Vec<String> = (0..a.rows())
        .map(|r| {
            (0..a.cols())
                .map(|c| one(c * a.rows() + r))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    Ok(Value::str(&format!("[{}]", rows.join(";"))).into())
}

fn help(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    match args.first() {
        None => {
            let mut names: Vec<&str> = super::all().iter().map(|b| b.name).collect();
            names.sort_unstable();
            ctx.print(&format!(
                "Builtins (type `help NAME` for one):\n{}\n",
                names.join(" ")
            ));
        }
        Some(v) => {
            let name = v.to_str("help: name")?;
            match super::lookup(&name) {
                Some(k) => {
                    let b = super::get(k);
                    ctx.print(&format!("{}\n", b.help));
                }
                None => return Err(invalid(format!("help: no builtin called '{name}'"))),
            }
        }
    }
    Ok(Outputs::None)
}
