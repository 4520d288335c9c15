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
use super::super::value::Value;
use super::{pure, Builtin, Outputs, VARIADIC};

pub const BUILTINS: &[Builtin] = &[
    pure("disp", 1, 1, "disp(x): show x without its name", disp),
    pure(
        "display",
        1,
        1,
        "display(x): show x as a statement without ';' would",
        display_fn,
    ),
    pure(
        "fprintf",
        0,
        VARIADIC,
        "fprintf(format, args...): formatted output (fprintf(1, ...) too)",
        fprintf,
    ),
    pure(
        "printf",
        0,
        VARIADIC,
        "printf(format, args...): formatted output",
        fprintf,
    ),
    pure(
        "sprintf",
        1,
        VARIADIC,
        "sprintf(format, args...): formatted text",
        sprintf,
    ),
    pure(
        "num2str",
        1,
        2,
        "num2str(x), num2str(x, digits), num2str(x, format): number as text",
        num2str,
    ),
    pure(
        "mat2str",
        1,
        2,
        "mat2str(A), mat2str(A, digits): text that evaluates to A",
        mat2str,
    ),
    pure(
        "error",
        1,
        VARIADIC,
        "error(message), error(id, format, args...): raise an error",
        error,
    ),
    pure(
        "warning",
        0,
        VARIADIC,
        "warning(message), warning off, warning on: print a warning",
        warning,
    ),
    pure(
        "format",
        0,
        1,
        "format short | format long: digits shown",
        format,
    ),
    pure("tic", 0, 0, "tic: start a stopwatch", tic),
    pure("toc", 0, 1, "toc: seconds since tic", toc),
    pure(
        "clc",
        0,
        0,
        "clc: clear the screen (does nothing in scripts)",
        |_, _, _| Ok(Outputs::None),
    ),
    pure("beep", 0, 0, "beep: does nothing", |_, _, _| {
        Ok(Outputs::None)
    }),
    pure(
        "more",
        0,
        1,
        "more off: does nothing (no pager)",
        |_, _, _| Ok(Outputs::None),
    ),
    pure(
        "pause",
        0,
        1,
        "pause(t): does nothing in odelab (scripts never wait)",
        |_, _, _| Ok(Outputs::None),
    ),
    pure(
        "help",
        0,
        1,
        "help NAME: show the help of a builtin; help: list them",
        help,
    ),
    pure(
        "drawnow",
        0,
        VARIADIC,
        "drawnow: does nothing",
        |_, _, _| Ok(Outputs::None),
    ),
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
    let which = match args.first() {
        Some(v) => v.to_str("format")?.to_ascii_lowercase(),
        None => "short".into(),
    };
    ctx.format = match which.as_str() {
        "long" | "longg" | "long g" => Format::Long,
        "short" | "shortg" | "short g" | "compact" | "loose" => Format::Short,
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

/// One argument element for a format: a number or a whole string.
enum Item {
    Num(f64),
    Text(String),
}

fn flatten_args(args: &[Value]) -> EvalResult<Vec<Item>> {
    let mut items = Vec::new();
    for a in args {
        match a {
            v if v.is_string() => items.push(Item::Text(v.to_str("")?)),
            Value::Cell(c) => {
                for v in &c.data {
                    items.extend(flatten_args(std::slice::from_ref(v))?);
                }
            }
            Value::Bool(b) => items.push(Item::Num(f64::from(u8::from(*b)))),
            v if v.is_numeric_like() => {
                let arr = v.to_array()?;
                items.extend(arr.re().iter().map(|&x| Item::Num(x)));
            }
            other => {
                return Err(invalid(format!(
                    "format: wrong type argument '{}'",
                    other.class_name()
                )))
            }
        }
    }
    Ok(items)
}

/// Undo the escapes MATLAB interprets in format strings.
fn unescape(fmt: &str) -> String {
    let mut out = String::with_capacity(fmt.len());
    let mut chars = fmt.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('a') => out.push('\u{7}'),
            Some('\\') => out.push('\\'),
            Some('"') => out.push('"'),
            Some('\'') => out.push('\''),
            Some(other) => {
                out.push('\\');
                out.push(other);
            }
            None => out.push('\\'),
        }
    }
    out
}

struct Spec {
    flags: String,
    width: Option<usize>,
    precision: Option<usize>,
    conv: char,
}

enum Piece {
    Lit(String),
    Spec(Spec),
}

fn parse_format(fmt: &str) -> Vec<Piece> {
    let fmt = unescape(fmt);
    let mut pieces = Vec::new();
    let mut lit = String::new();
    let chars: Vec<char> = fmt.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if chars[i] != '%' {
            lit.push(chars[i]);
            i += 1;
            continue;
        }
        if chars.get(i + 1) == Some(&'%') {
            lit.push('%');
            i += 2;
            continue;
        }
        let mut j = i + 1;
        let mut flags = String::new();
        while j < chars.len() && "-+ 0#".contains(chars[j]) {
            flags.push(chars[j]);
            j += 1;
        }
        let mut width = String::new();
        while j < chars.len() && chars[j].is_ascii_digit() {
            width.push(chars[j]);
            j += 1;
        }
        let mut precision = None;
        if j < chars.len() && chars[j] == '.' {
            j += 1;
            let mut p = String::new();
            while j < chars.len() && chars[j].is_ascii_digit() {
                p.push(chars[j]);
                j += 1;
            }
            precision = Some(p.parse().unwrap_or(0));
        }
        // Length modifiers are accepted and ignored.
        while j < chars.len() && "lhLqjzt".contains(chars[j]) {
            j += 1;
        }
        match chars.get(j) {
            Some(&c) if "diufFeEgGsScxXo".contains(c) => {
                if !lit.is_empty() {
                    pieces.push(Piece::Lit(std::mem::take(&mut lit)));
                }
                pieces.push(Piece::Spec(Spec {
                    flags,
                    width: width.parse().ok().map(|w: usize| w.min(1024)),
                    precision: precision.map(|p: usize| p.min(100)),
                    conv: c,
                }));
                i = j + 1;
            }
            _ => {
                lit.extend(&chars[i..j.min(chars.len())]);
                i = j;
            }
        }
    }
    if !lit.is_empty() {
        pieces.push(Piece::Lit(lit));
    }
    pieces
}

fn pad(s: String, spec: &Spec) -> String {
    let Some(w) = spec.width else { return s };
    let len = s.chars().count();
    if len >= w {
        return s;
    }
    let fill = w - len;
    if spec.flags.contains('-') {
        format!("{s}{}", " ".repeat(fill))
    } else if spec.flags.contains('0') && !matches!(spec.conv, 's' | 'c') {
        let (sign, digits) = match s.strip_prefix('-') {
            Some(d) => ("-", d.to_string()),
            None => match s.strip_prefix('+') {
                Some(d) => ("+", d.to_string()),
                None => ("", s.clone()),
            },
        };
        format!("{sign}{}{digits}", "0".repeat(fill))
    } else {
        format!("{}{s}", " ".repeat(fill))
    }
}

fn with_sign(s: String, x: f64, spec: &Spec) -> String {
    if x >= 0.0 && !s.starts_with('-') {
        if spec.flags.contains('+') {
            return format!("+{s}");
        }
        if spec.flags.contains(' ') {
            return format!(" {s}");
        }
    }
    s
}

/// C's `%e` with at least two exponent digits.
pub fn c_exp(x: f64, prec: usize, upper: bool) -> String {
    let s = format!("{x:.prec$e}");
    let s = match s.split_once('e') {
        Some((m, e)) => {
            let (sign, d) = match e.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', e),
            };
            format!("{m}e{sign}{d:0>2}")
        }
        None => s,
    };
    if upper {
        s.to_uppercase()
    } else {
        s
    }
}

/// C's `%g`.
pub fn c_general(x: f64, prec: usize, alt: bool) -> String {
    if !x.is_finite() {
        return special(x);
    }
    let p = if prec == 0 { 1 } else { prec };
    if x == 0.0 {
        return if x.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    let exp = x.abs().log10().floor() as i32;
    // Rounding can bump the exponent (9.99995 → 1.0000e+01).
    let e_form = c_exp(x, p - 1, false);
    let exp = e_form
        .split_once('e')
        .and_then(|(_, e)| e.parse::<i32>().ok())
        .unwrap_or(exp);
    let s = if exp < -4 || exp >= p as i32 {
        e_form
    } else {
        let decimals = (p as i32 - 1 - exp).max(0) as usize;
        format!("{x:.decimals$}")
    };
    if alt {
        return s;
    }
    strip_zeros(&s)
}

fn strip_zeros(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') {
                m.trim_end_matches('0').trim_end_matches('.')
            } else {
                m
            };
            format!("{m}e{e}")
        }
        None => {
            if s.contains('.') {
                s.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                s.to_string()
            }
        }
    }
}

fn special(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x > 0.0 {
        "Inf".into()
    } else {
        "-Inf".into()
    }
}

fn format_num(x: f64, spec: &Spec) -> String {
    let prec = spec.precision;
    let s = match spec.conv {
        'd' | 'i' | 'u' => {
            if !x.is_finite() {
                special(x)
            } else if x.fract() != 0.0 {
                // MATLAB prints non-integers given to %d in %e form.
                let alt = Spec {
                    flags: spec.flags.clone(),
                    width: spec.width,
                    precision: spec.precision,
                    conv: 'e',
                };
                return format_num(x, &alt);
            } else {
                format!("{}", x as i128)
            }
        }
        'f' | 'F' => {
            if x.is_finite() {
                format!("{x:.p$}", p = prec.unwrap_or(6))
            } else {
                special(x)
            }
        }
        'e' | 'E' => {
            if x.is_finite() {
                c_exp(x, prec.unwrap_or(6), spec.conv == 'E')
            } else {
                special(x)
            }
        }
        'g' | 'G' => {
            let s = c_general(x, prec.unwrap_or(6), spec.flags.contains('#'));
            if spec.conv == 'G' {
                s.to_uppercase()
            } else {
                s
            }
        }
        'x' | 'X' | 'o' => {
            if x.fract() != 0.0 || !x.is_finite() {
                c_exp(x, prec.unwrap_or(6), false)
            } else {
                let n = x as i128;
                match spec.conv {
                    'x' => format!("{n:x}"),
                    'X' => format!("{n:X}"),
                    _ => format!("{n:o}"),
                }
            }
        }
        'c' => char::from_u32(x as u32)
            .map(String::from)
            .unwrap_or_default(),
        's' => {
            // A number printed with %s is shown in shortest form.
            let s = c_general(x, 15, false);
            return pad(s, spec);
        }
        _ => String::new(),
    };
    pad(with_sign(s, x, spec), spec)
}

/// MATLAB's `sprintf`: apply `fmt`, recycling it until the arguments run out.
pub fn format_text(fmt: &str, args: &[Value]) -> EvalResult<String> {
    let pieces = parse_format(fmt);
    let mut items = flatten_args(args)?;
    let n_specs = pieces
        .iter()
        .filter(|p| matches!(p, Piece::Spec(_)))
        .count();
    let mut out = String::new();
    if n_specs == 0 {
        for p in &pieces {
            if let Piece::Lit(s) = p {
                out.push_str(s);
            }
        }
        return Ok(out);
    }
    let mut k = 0;
    loop {
        for p in &pieces {
            match p {
                Piece::Lit(s) => out.push_str(s),
                Piece::Spec(spec) => {
                    // A string meeting a numeric conversion is its character
                    // codes, one element each (`sprintf('%d,', 'ab')` is
                    // `97,98,`), as MATLAB does.
                    if let (Some(Item::Text(t)), false) =
                        (items.get(k), matches!(spec.conv, 's' | 'c'))
                    {
                        let codes: Vec<Item> =
                            t.chars().map(|c| Item::Num(c as u32 as f64)).collect();
                        items.splice(k..=k, codes);
                    }
                    let Some(item) = items.get(k) else {
                        // Out of arguments: stop at the first unfilled spec,
                        // printing the literal text before it (MATLAB).
                        if items.is_empty() && k == 0 {
                            continue;
                        }
                        return Ok(out);
                    };
                    k += 1;
                    match item {
                        Item::Num(x) => out.push_str(&format_num(*x, spec)),
                        Item::Text(t) => {
                            if matches!(spec.conv, 's' | 'c') {
                                let t = match spec.precision {
                                    Some(p) => t.chars().take(p).collect(),
                                    None => t.clone(),
                                };
                                out.push_str(&pad(t, spec));
                            }
                        }
                    }
                }
            }
        }
        if k >= items.len() {
            break;
        }
        if out.len() > 64 << 20 {
            return Err(invalid("sprintf: output too large"));
        }
    }
    Ok(out)
}

fn num2str(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let v = &args[0];
    if v.is_string() {
        return Ok(v.clone().into());
    }
    if let Some(f) = args.get(1) {
        if f.is_string() {
            return Ok(Value::str(&format_text(
                &f.to_str("num2str: format")?,
                std::slice::from_ref(v),
            )?)
            .into());
        }
        let digits = f.to_usize("num2str: precision")?.clamp(1, 17);
        let a = v.to_array()?;
        let parts: Vec<String> = a
            .re()
            .iter()
            .map(|&x| c_general(x, digits, false))
            .collect();
        return Ok(Value::str(&parts.join("  ")).into());
    }
    let a = v.to_array()?;
    if a.is_complex() {
        let parts: Vec<String> = (0..a.len())
            .map(|k| {
                let c = a.get_c(k);
                let sign = if c.im < 0.0 { '-' } else { '+' };
                format!("{}{sign}{}i", num_scalar(c.re), num_scalar(c.im.abs()))
            })
            .collect();
        return Ok(Value::str(&parts.join("  ")).into());
    }
    if a.is_scalar() {
        return Ok(Value::str(&num_scalar(a.re()[0])).into());
    }
    // Matrices: one line per row, columns right-aligned.
    let cells: Vec<String> = a.re().iter().map(|&x| num_scalar(x)).collect();
    let w = cells.iter().map(|s| s.len()).max().unwrap_or(0);
    let mut lines = Vec::new();
    for r in 0..a.rows() {
        let row: Vec<String> = (0..a.cols())
            .map(|c| format!("{:>w$}", cells[c * a.rows() + r]))
            .collect();
        lines.push(row.join("  "));
    }
    let _ = NumClass::Char;
    if lines.len() == 1 {
        return Ok(Value::str(&lines[0]).into());
    }
    let width = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    let mut data = vec![32.0; lines.len() * width];
    for (r, l) in lines.iter().enumerate() {
        for (c, ch) in l.chars().enumerate() {
            data[c * lines.len() + r] = ch as u32 as f64;
        }
    }
    let arr = super::super::array::Array::new(lines.len(), width, data).with_class(NumClass::Char);
    Ok(Value::from_array(arr).into())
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
