//! Searching and replacing in text: `strfind`, `strrep`, `regexprep`,
//! and the tests `contains`, `startsWith`, `endsWith`, on a string or on
//! each string of a cell.
//!
//! Owns: MATLAB's match rules. `strfind` and `strrep` see overlapping
//! occurrences (`strrep('aaa', 'aa', 'X')` is 'XX'); `regexprep` replaces
//! leftmost non-overlapping matches, skips empty ones unless asked
//! ('emptymatch'), and expands `$0`..`$9` in the replacement.

use super::super::array::Array;
use super::super::error::{invalid, type_error, EvalResult};
use super::super::index::check_size;
use super::super::interp::Ctx;
use super::super::value::Value;
use super::regex::{compile, Regex};
use super::strings::{char_row, expand_escapes, new_cell, per_string, row_chars, row_text};
use super::{pure, Builtin, Outputs, VARIADIC};

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("strrep", 3, 3, "strrep(s, old, new): s with every occurrence of old, overlapping ones too, replaced by new", strrep),
    pure("strfind", 2, 4, "strfind(s, pat): start indices of pat in s, overlapping ones too; a cell of them for a cell s", strfind),
    pure("contains", 2, 4, "contains(s, pat), contains(s, pat, 'IgnoreCase', true): whether s holds pat (or any of a cell of patterns); a logical array for a cell s", contains),
    pure("startsWith", 2, 4, "startsWith(s, pat), ..., 'IgnoreCase', true: whether s begins with pat (or any of a cell of patterns)", starts_with),
    pure("endsWith", 2, 4, "endsWith(s, pat), ..., 'IgnoreCase', true: whether s ends with pat (or any of a cell of patterns)", ends_with),
    pure("regexprep", 3, VARIADIC, "regexprep(s, pat, rep), regexprep(..., 'once'/'ignorecase'/'emptymatch'): replace matches of a regular expression; $1..$9 in rep are the groups (no look-around or back-references)", regexprep),
];

fn err(msg: impl std::fmt::Display) -> super::super::error::EvalError {
    invalid(format!("regexprep: {msg}"))
}

// ----------------------------------------------------- strfind, strrep

/// Start positions (0-based) of every occurrence, overlapping ones too.
fn occurrences(s: &[char], pat: &[char]) -> Vec<usize> {
    if pat.is_empty() || pat.len() > s.len() {
        return Vec::new();
    }
    (0..=s.len() - pat.len())
        .filter(|&i| s[i..i + pat.len()] == *pat)
        .collect()
}

/// MATLAB's strrep: every occurrence, overlapping ones included, becomes
/// `rep` (`strrep('aaa', 'aa', 'X')` is 'XX'), and characters covered by
/// some occurrence are dropped.
fn replace_all(s: &[char], pat: &[char], rep: &[char]) -> EvalResult<Vec<char>> {
    let hits = occurrences(s, pat);
    if hits.is_empty() {
        return Ok(s.to_vec());
    }
    // At most the text plus one replacement per hit: refused beyond the
    // array limit before anything is built.
    check_size((
        1,
        s.len().saturating_add(hits.len().saturating_mul(rep.len())),
    ))?;
    let mut out = Vec::with_capacity(s.len());
    let mut next_hit = hits.iter().peekable();
    let mut covered_to = 0;
    for (i, &c) in s.iter().enumerate() {
        if next_hit.peek() == Some(&&i) {
            next_hit.next();
            out.extend_from_slice(rep);
            covered_to = i + pat.len();
        } else if i >= covered_to {
            out.push(c);
        }
    }
    Ok(out)
}

fn strrep(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let pat = row_text(&args[1], "strrep", "the pattern")?;
    let rep = row_text(&args[2], "strrep", "the replacement")?;
    let one = |v: &Value| -> EvalResult<Value> {
        let s = row_text(v, "strrep", "the text")?;
        Ok(char_row(&replace_all(&s, &pat, &rep)?))
    };
    Ok(per_string(&args[0], &one)?.into())
}

fn strfind(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let pat = row_text(&args[1], "strfind", "the pattern")?;
    let mut force_cell = false;
    match &args[2..] {
        [] => {}
        [name, value]
            if name
                .to_str("")
                .is_ok_and(|n| n.eq_ignore_ascii_case("ForceCellOutput")) =>
        {
            force_cell = value.is_true()?;
        }
        _ => {
            return Err(invalid(
                "strfind: the only option is 'ForceCellOutput', followed by true or false",
            ))
        }
    }
    let one = |v: &Value| -> EvalResult<Value> {
        let s = row_text(v, "strfind", "the text")?;
        let hits: Vec<f64> = occurrences(&s, &pat)
            .iter()
            .map(|&i| (i + 1) as f64)
            .collect();
        // No occurrence gives [] (0x0), as in MATLAB.
        Ok(if hits.is_empty() {
            Value::empty()
        } else {
            Value::row(hits)
        })
    };
    let out = per_string(&args[0], &one)?;
    if force_cell && !matches!(out, Value::Cell(_)) {
        return Ok(new_cell(1, 1, vec![out]).into());
    }
    Ok(out.into())
}

// ------------------------------------------ contains, startsWith, endsWith

/// MATLAB's text tests: `test(text, pattern)` for each string of
/// `args[0]` against any pattern of `args[1]` (a string or a cell of
/// them), ignoring case after `'IgnoreCase', true`. A scalar logical for
/// a string, a logical array of the cell's shape for a cell.
fn text_test(
    name: &str,
    args: &[Value],
    test: fn(&[char], &[char]) -> bool,
) -> EvalResult<Outputs> {
    let ignore_case = match &args[2..] {
        [] => false,
        [option, value]
            if option
                .to_str("")
                .is_ok_and(|n| n.eq_ignore_ascii_case("IgnoreCase")) =>
        {
            value.is_true()?
        }
        _ => {
            return Err(invalid(format!(
                "{name}: the only option is 'IgnoreCase', followed by true or false"
            )))
        }
    };
    let fold = |t: Vec<char>| -> Vec<char> {
        if ignore_case {
            t.into_iter().flat_map(char::to_lowercase).collect()
        } else {
            t
        }
    };
    let patterns: Vec<Vec<char>> = match &args[1] {
        Value::Cell(c) => c
            .data
            .iter()
            .map(|p| row_text(p, name, "each pattern").map(fold))
            .collect::<EvalResult<_>>()?,
        p => vec![fold(row_text(p, name, "the pattern")?)],
    };
    let one = |v: &Value| -> EvalResult<bool> {
        let text = fold(row_text(v, name, "the text")?);
        Ok(patterns.iter().any(|p| test(&text, p)))
    };
    Ok(match &args[0] {
        Value::Cell(c) => {
            let data = c.data.iter().map(one).collect::<EvalResult<Vec<_>>>()?;
            Value::from_array(Array::logical(c.rows, c.cols, data))
        }
        v => Value::Bool(one(v)?),
    }
    .into())
}

fn contains(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    // An empty pattern is found in every text, as in MATLAB.
    text_test("contains", args, |t, p| {
        p.is_empty() || t.windows(p.len()).any(|w| w == p)
    })
}

fn starts_with(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    text_test("startsWith", args, |t, p| t.starts_with(p))
}

fn ends_with(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    text_test("endsWith", args, |t, p| t.ends_with(p))
}

// -------------------------------------------------------------- regexprep

/// The replacement text for one match: `$0`..`$9` are the match and its
/// groups; `\$` is a dollar sign and other backslash escapes expand as
/// MATLAB expands them (`\n`, `\t`, ...). Appended to `out`, which may
/// not outgrow the budget's array limit (`$0` ten thousand times over a
/// long match would).
fn substitute(rep: &[char], s: &[char], caps: &[usize], out: &mut Vec<char>) -> EvalResult<()> {
    let mut k = 0;
    while k < rep.len() {
        match (rep[k], rep.get(k + 1).copied()) {
            ('\\', Some('$')) => {
                out.push('$');
                k += 2;
            }
            ('\\', Some(_)) => {
                out.extend(expand_escapes(&rep[k..k + 2]));
                k += 2;
            }
            ('$', Some(d)) if d.is_ascii_digit() => {
                let g = d as usize - '0' as usize;
                if let (Some(&a), Some(&b)) = (caps.get(2 * g), caps.get(2 * g + 1)) {
                    if a != usize::MAX && b != usize::MAX && a <= b {
                        check_size((1, out.len().saturating_add(b - a)))?;
                        out.extend_from_slice(&s[a..b]);
                    }
                }
                k += 2;
            }
            (c, _) => {
                out.push(c);
                k += 1;
            }
        }
    }
    check_size((1, out.len()))
}

/// Replace the matches of `re` in `s`. Empty matches are skipped unless
/// `empty` (MATLAB's default 'noemptymatch': `regexprep('abc', 'x*', '-')`
/// is 'abc'). Refused when the text would outgrow the budget's array
/// limit (a replacement of 10^4 characters for each of 10^5 matches
/// asked for 6.5 GB in one go).
fn replace(s: &[char], re: &Regex, rep: &[char], once: bool, empty: bool) -> EvalResult<Vec<char>> {
    let mut out = Vec::with_capacity(s.len());
    let mut pos = 0;
    while pos <= s.len() {
        let Some(caps) = re.find(s, pos) else {
            break;
        };
        let (a, b) = (caps[0], caps[1]);
        out.extend_from_slice(&s[pos..a]);
        if b == a {
            if empty {
                substitute(rep, s, &caps, &mut out)?;
            }
            // Keep the next character and search on after it.
            if let Some(&c) = s.get(a) {
                out.push(c);
            }
            pos = a + 1;
            if empty && once {
                break;
            }
            continue;
        }
        substitute(rep, s, &caps, &mut out)?;
        pos = b;
        if once {
            break;
        }
    }
    if pos < s.len() {
        out.extend_from_slice(&s[pos..]);
    }
    check_size((1, out.len()))?;
    Ok(out)
}

fn strings_of(v: &Value, what: &str) -> EvalResult<Vec<Vec<char>>> {
    let bad = || {
        type_error(format!(
            "regexprep: {what} must be a string or a cell array of strings"
        ))
    };
    match v {
        Value::Cell(c) => c
            .data
            .iter()
            .map(|e| row_chars(e).ok_or_else(bad))
            .collect(),
        v => Ok(vec![row_chars(v).ok_or_else(bad)?]),
    }
}

fn regexprep(_: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let mut once = false;
    let mut ignore_case = false;
    let mut empty = false;
    for opt in &args[3..] {
        match opt
            .to_str("regexprep: option")?
            .to_ascii_lowercase()
            .as_str()
        {
            "once" => once = true,
            "ignorecase" => ignore_case = true,
            "matchcase" => ignore_case = false,
            "emptymatch" => empty = true,
            "noemptymatch" => empty = false,
            other => return Err(err(format!("unsupported option '{other}'"))),
        }
    }
    let pats = strings_of(&args[1], "the pattern")?;
    let reps = strings_of(&args[2], "the replacement")?;
    if reps.len() != 1 && reps.len() != pats.len() {
        return Err(err("a cell of replacements must have one per pattern"));
    }
    let res = pats
        .iter()
        .map(|p| compile(p, ignore_case))
        .collect::<EvalResult<Vec<_>>>()?;
    // Several patterns apply one after another, each with its replacement.
    let apply = |v: &Value| -> EvalResult<Value> {
        let mut s = row_chars(v).ok_or_else(|| {
            type_error("regexprep: the text must be a string or a cell array of strings")
        })?;
        for (k, re) in res.iter().enumerate() {
            s = replace(
                &s,
                re,
                &reps[if reps.len() == 1 { 0 } else { k }],
                once,
                empty,
            )?;
        }
        Ok(char_row(&s))
    };
    match &args[0] {
        Value::Cell(c) => {
            let data = c.data.iter().map(apply).collect::<EvalResult<Vec<_>>>()?;
            Ok(new_cell(c.rows, c.cols, data).into())
        }
        v => Ok(apply(v)?.into()),
    }
}
