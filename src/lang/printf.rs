//! MATLAB's format strings: the engine behind `sprintf`, `fprintf`,
//! `error` and `warning`.
//!
//! Owns: parsing `%[flags][width][.precision]conv` specs and the escapes
//! `\n \t \\ %%`, recycling the format until the arguments run out,
//! `%d` of a non-integer printing like `%e`, strings meeting numeric
//! conversions as their character codes, and C's `%e`/`%g` layouts. It must
//! not print anything itself.

use super::error::{invalid, EvalResult};
use super::value::Value;

/// One argument element for a format: a number or a whole string.
enum Item {
    Num(f64),
    Text(String),
}

fn flatten_args(args: &[Value]) -> EvalResult<Vec<Item>> {
    let mut items = Vec::new();
    for a in args {
        match a {
            // A char array is read column by column, as all arrays are.
            Value::Array(a) if a.class() == super::array::NumClass::Char => items.push(Item::Text(
                a.re()
                    .iter()
                    .map(|&c| char::from_u32(c as u32).unwrap_or('\u{fffd}'))
                    .collect(),
            )),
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
    /// `%*d`: the width comes from the next argument.
    star: bool,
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
        let star = chars.get(j) == Some(&'*');
        if star {
            j += 1;
        }
        while !star && j < chars.len() && chars[j].is_ascii_digit() {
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
                    star,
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

/// `NaN`, `Inf` or `-Inf`, as MATLAB prints them.
pub fn special(x: f64) -> String {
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
                    star: false,
                };
                return format_num(x, &alt);
            } else {
                // `%.3d` pads the digits with zeros to the precision.
                let digits = format!("{}", (x as i128).abs());
                let digits = match prec {
                    Some(p) if digits.len() < p => {
                        format!("{}{digits}", "0".repeat(p - digits.len()))
                    }
                    _ => digits,
                };
                if x < 0.0 {
                    format!("-{digits}")
                } else {
                    digits
                }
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
                let alt = spec.flags.contains('#') && n != 0;
                match (spec.conv, alt) {
                    ('x', false) => format!("{n:x}"),
                    ('x', true) => format!("{n:#x}"),
                    ('X', false) => format!("{n:X}"),
                    ('X', true) => format!("0X{n:X}"),
                    (_, false) => format!("{n:o}"),
                    (_, true) => format!("0{n:o}"),
                }
            }
        }
        'c' => char::from_u32(x as u32)
            .map(String::from)
            .unwrap_or_default(),
        's' => {
            // A whole number printed with %s is its character (MATLAB and
            // Octave); any other number is shown in shortest form.
            let s = match char::from_u32(x as u32) {
                Some(c) if x.fract() == 0.0 && (0.0..1114112.0).contains(&x) => c.to_string(),
                _ => c_general(x, 15, false),
            };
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
                    let starred;
                    let spec = if spec.star {
                        // `%*d` reads its width from the arguments first.
                        let width = match items.get(k) {
                            Some(Item::Num(w)) if *w >= 0.0 => Some((*w as usize).min(1024)),
                            _ => None,
                        };
                        k += 1;
                        starred = Spec {
                            flags: spec.flags.clone(),
                            width,
                            precision: spec.precision,
                            conv: spec.conv,
                            star: false,
                        };
                        &starred
                    } else {
                        spec
                    };
                    // A string meeting a numeric conversion is its character
                    // codes, one element each (`sprintf('%d,', 'ab')` is
                    // `97,98,`), as MATLAB does.
                    // `%c` takes one character at a time too.
                    if let (Some(Item::Text(t)), false) = (items.get(k), spec.conv == 's') {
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
