//! Saving figures from a script: `saveas`, `print`, `exportgraphics`.
//!
//! Owns: their argument rules (which figure, which file, which format).
//! It must not render; `plot::save` does, atomically.

use std::path::Path;

use super::super::super::error::{invalid, EvalResult};
use super::super::super::interp::Ctx;
use super::super::super::value::Value;
use super::super::Outputs;
use super::axes::figure_number;
use crate::plot::{self, Format};

fn save(
    ctx: &mut Ctx,
    number: Option<u32>,
    file: &str,
    format: Option<Format>,
    func: &str,
) -> EvalResult<Outputs> {
    if file.trim().is_empty() {
        return Err(invalid(format!("{func}: give a file name")));
    }
    let number = match number {
        Some(n) => n,
        None => ctx.figures.current_number(),
    };
    let Some(fig) = ctx.figures.get(number) else {
        return Err(invalid(format!("{func}: there is no figure {number}")));
    };
    plot::save(fig, Path::new(file), format).map_err(|e| invalid(format!("{func}: {e}")))?;
    Ok(Outputs::None)
}

fn format_name(name: &str, func: &str) -> EvalResult<Format> {
    Format::from_name(name).ok_or_else(|| {
        invalid(format!(
            "{func}: cannot write the format '{name}' (odelab writes png and svg)"
        ))
    })
}

pub(super) fn saveas(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let number = figure_number(&args[0], "saveas")?;
    let file = args[1].to_str("saveas's file name")?;
    let format = match args.get(2) {
        Some(f) => Some(format_name(&f.to_str("saveas's format")?, "saveas")?),
        None => None,
    };
    save(ctx, Some(number), &file, format, "saveas")
}

pub(super) fn print(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let mut number = None;
    let mut format = None;
    let mut file = None;
    for a in args {
        if !a.is_string() {
            number = Some(figure_number(a, "print")?);
            continue;
        }
        let text = a.to_str("print's option")?;
        if let Some(f) = text.strip_prefix("-f") {
            let n: f64 = f.parse().map_err(|_| {
                invalid(format!("print: '{text}' does not name a figure (use -f2)"))
            })?;
            number = Some(figure_number(&Value::Num(n), "print")?);
        } else if text.starts_with("-d") {
            format = Some(format_name(&text, "print")?);
        } else if text.starts_with('-') {
            // -r300, -painters, -noui: resolution and renderer options.
        } else {
            file = Some(text);
        }
    }
    let Some(file) = file else {
        return Err(invalid(
            "print: give a file name, e.g. print('-dpng', 'response') (printers are not supported)",
        ));
    };
    if format.is_none()
        && Path::new(&file)
            .extension()
            .and_then(|e| e.to_str())
            .and_then(Format::from_name)
            .is_none()
    {
        return Err(invalid(format!(
            "print: '{file}' has no .png or .svg extension; add one or give -dpng / -dsvg"
        )));
    }
    save(ctx, number, &file, format, "print")
}

pub(super) fn exportgraphics(ctx: &mut Ctx, args: &[Value], _: usize) -> EvalResult<Outputs> {
    let number = figure_number(&args[0], "exportgraphics")?;
    let file = args[1].to_str("exportgraphics's file name")?;
    if !args.len().is_multiple_of(2) {
        return Err(invalid(
            "exportgraphics: after the file name, options come in pairs ('Resolution', 300)",
        ));
    }
    save(ctx, Some(number), &file, None, "exportgraphics")
}
