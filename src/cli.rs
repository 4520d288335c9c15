//! Command-line options and the non-interactive front ends: `run`, `-e`,
//! and a script on standard input.
//!
//! Owns: option parsing (clap), which files a `run` covers, and the exit
//! code of each outcome. It must do no mathematics: it calls
//! `odelab::session` and prints what `diag` rendered.

use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::time::Duration;

use clap::{Parser, Subcommand};
use odelab::budget::Limits;
use odelab::lang::Interp;
use odelab::session;

/// Exit code: everything ran.
pub const EXIT_OK: u8 = 0;
/// Exit code: a script raised an error (or a check failed).
pub const EXIT_FAILED: u8 = 1;
/// Exit code: the command line itself was wrong.
pub const EXIT_USAGE: u8 = 2;

#[derive(Parser)]
#[command(
    name = "odelab",
    version,
    about = "A symbolic + numeric teaching engine for differential equations in mechanical vibrations"
)]
struct Cli {
    /// Run CODE and print like the REPL.
    #[arg(
        short = 'e',
        long = "eval",
        value_name = "CODE",
        allow_hyphen_values = true
    )]
    eval: Option<String>,
    /// Resource limits for running code: `default` (no clock, sizes as
    /// memory allows) or `grading` (2 s, 10 million loop iterations and
    /// calls, 1 MiB of output, smaller sizes) — per REPL line, per lesson.
    #[arg(long, global = true, value_name = "MODE", value_parser = parse_budget)]
    budget: Option<Limits>,
    /// Wall-clock limit in seconds for running code (tightens `--budget`).
    #[arg(long, global = true, value_name = "SECONDS", value_parser = parse_seconds)]
    time_limit: Option<Duration>,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run lesson scripts (files, or every .m file in a directory).
    Run {
        /// Scripts or directories.
        #[arg(required = true)]
        paths: Vec<PathBuf>,
        /// Where figures are written.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Solve a linear constant-coefficient ODE in closed form.
    Dsolve {
        /// The equation (MATLAB's legacy syntax or primes), then conditions
        /// (one that starts with a minus sign is taken as it is).
        #[arg(required = true)]
        args: Vec<String>,
        /// The independent variable (default t).
        #[arg(long)]
        var: Option<String>,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
        /// Print the explained steps first.
        #[arg(long)]
        steps: bool,
    },
    /// Mark typed answers: PROBLEM.toml and ANSWERS.csv (header id,answer).
    Grade {
        /// The problem file.
        problem: PathBuf,
        /// The answers (`-` for standard input).
        answers: PathBuf,
        /// One JSON object per answer per line.
        #[arg(long)]
        json: bool,
        /// Worker threads (default: one per core).
        #[arg(long)]
        jobs: Option<usize>,
    },
}

/// Entry point of the worker thread.
pub fn main() -> u8 {
    let cli = match Cli::try_parse_from(equations_after_double_dash(std::env::args_os().collect()))
    {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { EXIT_USAGE } else { EXIT_OK };
        }
    };
    install_interrupt_handler();
    let mut limits = cli.budget.unwrap_or(Limits::GENEROUS);
    if let Some(t) = cli.time_limit {
        limits = limits.with_wall(t);
    }
    let _ = LIMITS.set(limits);
    if let Some(code) = cli.eval {
        return run_text(&code, "<-e>");
    }
    match cli.command {
        Some(Command::Run { paths, out }) => run_paths(&paths, &out),
        Some(Command::Dsolve {
            args,
            var,
            json,
            steps,
        }) => match session::dsolve_within(&args, var.as_deref(), json, steps, limits) {
            Ok(text) => {
                print!("{text}");
                EXIT_OK
            }
            Err((out, err)) => {
                print!("{out}");
                eprint!("{err}");
                EXIT_FAILED
            }
        },
        Some(Command::Grade {
            problem,
            answers,
            json,
            jobs,
        }) => grade(&problem, &answers, json, jobs),
        None => {
            if std::io::stdin().is_terminal() {
                crate::repl::run(limits)
            } else {
                let src = match read_at_most(std::io::stdin(), odelab::syntax::MAX_SOURCE_BYTES) {
                    Ok(Some(bytes)) => String::from_utf8(bytes),
                    Ok(None) => {
                        eprintln!("odelab: standard input is longer than 8 MiB; odelab reads scripts of at most 8 MiB");
                        return EXIT_USAGE;
                    }
                    Err(e) => {
                        eprintln!("odelab: standard input: {}", odelab::os::describe(&e));
                        return EXIT_USAGE;
                    }
                };
                let Ok(src) = src else {
                    eprintln!("odelab: standard input is not valid UTF-8 text");
                    return EXIT_USAGE;
                };
                run_text(&src, "<stdin>")
            }
        }
    }
}

/// `odelab dsolve 'Dx - a*y = 0' '-a*x + Dy = 0'`: an equation or condition
/// may start with a minus sign. Clap would take it for an option, so such
/// arguments (anything after `dsolve` that starts with `-` but does not
/// look like an option: it has a space, `=`, `*`, `(`, …) are moved after a
/// `--`, in order, with the options kept in front.
fn equations_after_double_dash(argv: Vec<std::ffi::OsString>) -> Vec<std::ffi::OsString> {
    let is_dsolve = argv.get(1).is_some_and(|a| a == "dsolve");
    if !is_dsolve || argv.iter().any(|a| a == "--") {
        return argv;
    }
    let looks_like_option = |a: &str| {
        a.starts_with("--var=")
            || a[1..]
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    };
    let starts_an_equation = |a: &std::ffi::OsString| {
        a.to_str()
            .is_some_and(|a| a.starts_with('-') && a.len() > 1 && !looks_like_option(a))
    };
    if !argv[2..].iter().any(starts_an_equation) {
        return argv;
    }
    let mut options = Vec::new();
    let mut rest = Vec::new();
    let mut args = argv[2..].iter();
    while let Some(a) = args.next() {
        let text = a.to_str().unwrap_or("");
        if text.starts_with('-') && !starts_an_equation(a) {
            options.push(a.clone());
            if text == "--var" {
                options.extend(args.next().cloned());
            }
        } else {
            rest.push(a.clone());
        }
    }
    let mut out = argv[..2].to_vec();
    out.extend(options);
    out.push("--".into());
    out.extend(rest);
    out
}

fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| {
        odelab::lang::interp::INTERRUPTED.store(true, std::sync::atomic::Ordering::Relaxed);
    });
}

/// The limits chosen on the command line, for every interpreter made.
static LIMITS: std::sync::OnceLock<Limits> = std::sync::OnceLock::new();

fn parse_budget(name: &str) -> Result<Limits, String> {
    Limits::named(name).ok_or_else(|| format!("unknown budget '{name}' (default, grading)"))
}

fn parse_seconds(text: &str) -> Result<Duration, String> {
    match text.parse::<f64>() {
        Ok(s) if s > 0.0 && s <= 1e6 => Ok(Duration::from_secs_f64(s)),
        _ => Err(format!("'{text}' is not a number of seconds in (0, 1e6]")),
    }
}

fn stdout_interp() -> Interp {
    let mut interp = Interp::new(Box::new(std::io::BufWriter::new(std::io::stdout())));
    interp.ctx.limits = LIMITS.get().copied().unwrap_or(Limits::GENEROUS);
    interp
}

fn run_text(src: &str, name: &str) -> u8 {
    let mut interp = stdout_interp();
    let result = session::run_and_render(&mut interp, src, name);
    let _ = interp.ctx.out.flush();
    match result {
        Ok(()) => EXIT_OK,
        Err(report) => {
            eprint!("{report}");
            EXIT_FAILED
        }
    }
}

/// The scripts a `run` covers: files as given, directories' `.m` files sorted.
fn scripts(paths: &[PathBuf]) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| {
                    format!(
                        "cannot read directory {}: {}",
                        p.display(),
                        odelab::os::describe(&e)
                    )
                })?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.extension().is_some_and(|x| x == "m"))
                .collect();
            found.sort();
            out.extend(found);
        } else if p.exists() {
            // A file, or a device such as /dev/stdin.
            out.push(p.clone());
        } else {
            return Err(format!("no such file or directory: {}", p.display()));
        }
    }
    Ok(out)
}

/// Write every figure a lesson drew as `<lesson>-fig<N>.svg` and `.png`
/// in `out`; returns how many files were written.
fn write_figures(interp: &Interp, lesson: &Path, out: &Path) -> Result<usize, String> {
    let figures = interp.ctx.figures.open();
    if figures.iter().all(|f| f.is_blank()) {
        return Ok(0);
    }
    std::fs::create_dir_all(out).map_err(|e| {
        format!(
            "cannot create {}: {}",
            out.display(),
            odelab::os::describe(&e)
        )
    })?;
    let stem = lesson
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "script".into());
    let mut written = 0;
    for fig in figures.iter().filter(|f| !f.is_blank()) {
        for format in [odelab::plot::Format::Svg, odelab::plot::Format::Png] {
            let name = format!("{stem}-fig{}.{}", fig.number, format.extension());
            odelab::plot::save(fig, &out.join(name), Some(format)).map_err(|e| e.to_string())?;
            written += 1;
        }
    }
    Ok(written)
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

type CheckRow = (
    String,
    usize,
    Result<odelab::analysis::crosscheck::CrossCheck, odelab::analysis::crosscheck::Skip>,
);

/// The table `odelab run` ends with: every `dsolve` answer with
/// conditions, integrated by ode45 and compared; and how many failed.
fn crosscheck_table(rows: &[CheckRow]) -> (String, usize) {
    use odelab::lang::printf::c_general;
    let mut cells: Vec<[String; 6]> = vec![[
        "lesson".into(),
        "line".into(),
        "ODE".into(),
        "span".into(),
        "max |analytic - ode45|".into(),
        "result".into(),
    ]];
    let mut failures = 0;
    for (lesson, line, result) in rows {
        let row = match result {
            Ok(c) => {
                if !c.passed {
                    failures += 1;
                }
                [
                    lesson.clone(),
                    line.to_string(),
                    c.ode.clone(),
                    format!(
                        "[{}, {}]",
                        c_general(c.span.0, 4, false),
                        c_general(c.span.1, 4, false)
                    ),
                    format!("{:.0e}", c.max_error),
                    if c.passed {
                        "pass".into()
                    } else {
                        "FAIL".into()
                    },
                ]
            }
            Err(skip) => [
                lesson.clone(),
                line.to_string(),
                String::new(),
                String::new(),
                String::new(),
                format!("not checked: {skip}"),
            ],
        };
        cells.push(row);
    }
    let widths: Vec<usize> = (0..6)
        .map(|k| {
            cells
                .iter()
                .map(|r| r[k].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = format!(
        "\nCross-checks: each dsolve answer with conditions, integrated by ode45 (RelTol 1e-10, AbsTol 1e-12) from its own initial values; pass when the gap is below {:.0e} of the solution's size\n",
        odelab::analysis::crosscheck::TOLERANCE
    );
    for (k, r) in cells.iter().enumerate() {
        let line: Vec<String> = r
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(j, (c, w))| {
                if j == 1 {
                    format!("{c:>w$}")
                } else {
                    format!("{c:<w$}")
                }
            })
            .collect();
        out.push_str(line.join("  ").trim_end());
        out.push('\n');
        if k == 0 {
            let rule: Vec<String> = widths.iter().map(|w| "-".repeat(*w)).collect();
            out.push_str(&rule.join("  "));
            out.push('\n');
        }
    }
    let passed = rows
        .iter()
        .filter(|r| matches!(&r.2, Ok(c) if c.passed))
        .count();
    out.push_str(&format!(
        "{passed} passed, {failures} failed, {} not checked\n",
        rows.len() - passed - failures
    ));
    (out, failures)
}

/// All of `input` if it has at most `limit` bytes, `None` if it has more
/// (reading stops one byte past: a device such as /dev/zero never ends).
fn read_at_most(input: impl Read, limit: usize) -> std::io::Result<Option<Vec<u8>>> {
    let mut bytes = Vec::new();
    input.take(limit as u64 + 1).read_to_end(&mut bytes)?;
    Ok((bytes.len() <= limit).then_some(bytes))
}

/// Largest answers file `odelab grade` reads: 10 000 answers at the
/// grader's 20 000 characters each, and room to spare.
const MAX_ANSWERS_BYTES: usize = 1 << 30;

/// A script's text; the error says where a file stops being UTF-8 text
/// (line and column of the first byte that is not).
fn read_script(file: &Path) -> Result<String, String> {
    // At most one byte past the parser's limit: a device such as
    // /dev/zero never ends.
    let bytes = std::fs::File::open(file)
        .and_then(|f| read_at_most(f, odelab::syntax::MAX_SOURCE_BYTES))
        .map_err(|e| format!("cannot read: {}", odelab::os::describe(&e)))?
        .ok_or("longer than 8 MiB; odelab reads scripts of at most 8 MiB (split it into several files)")?;
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let before = &bytes[..at];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |k| k + 1);
        let column = String::from_utf8_lossy(&before[line_start..])
            .chars()
            .count()
            + 1;
        format!(
            "not UTF-8 text: byte 0x{:02x} at {line}:{column} (save the file as UTF-8)",
            bytes[at]
        )
    })
}

fn run_paths(paths: &[PathBuf], out: &Path) -> u8 {
    let files = match scripts(paths) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("odelab: {e}");
            return EXIT_USAGE;
        }
    };
    let mut failed = Vec::new();
    let mut figure_files = 0;
    let mut checks = Vec::new();
    for file in &files {
        let name = file.display().to_string();
        let src = match read_script(file) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("odelab: {name}: {e}");
                failed.push(name);
                continue;
            }
        };
        let mut interp = stdout_interp();
        interp.ctx.crosschecks = Some(Vec::new());
        if let Err(report) = session::run_and_render(&mut interp, &src, &name) {
            let _ = interp.ctx.out.flush();
            eprint!("{report}");
            failed.push(name.clone());
        }
        let _ = interp.ctx.out.flush();
        let lines = odelab::syntax::LineIndex::new(&src);
        for record in interp.ctx.crosschecks.take().unwrap_or_default() {
            let line = record
                .span
                .map_or(0, |s| lines.line_col(s.start as usize).0);
            checks.push((file_name(file), line, record.result));
        }
        match write_figures(&interp, file, out) {
            Ok(n) => figure_files += n,
            Err(e) => {
                eprintln!("odelab: {name}: {e}");
                if !failed.contains(&name) {
                    failed.push(name);
                }
            }
        }
    }
    if figure_files > 0 {
        eprintln!("odelab: {figure_files} figure files in {}", out.display());
    }
    if !checks.is_empty() {
        let (table, failures) = crosscheck_table(&checks);
        print!("{table}");
        let _ = std::io::stdout().flush();
        if failures > 0 {
            eprintln!("odelab: {failures} cross-checks failed");
            failed.push(format!("{failures} cross-checks"));
        }
    }
    if failed.is_empty() {
        EXIT_OK
    } else {
        eprintln!(
            "odelab: {} of {} scripts failed: {}",
            failed.len(),
            files.len(),
            failed.join(", ")
        );
        EXIT_FAILED
    }
}

/// `odelab grade`: exit 0 whatever the answers' verdicts; 1 when the
/// problem file or the CSV cannot be used (the message names the line).
fn grade(problem: &Path, answers: &Path, json: bool, jobs: Option<usize>) -> u8 {
    use odelab::grade::batch;
    let problem_text = match std::fs::File::open(problem)
        .and_then(|f| read_at_most(f, odelab::syntax::MAX_SOURCE_BYTES))
    {
        Ok(Some(b)) => match String::from_utf8(b) {
            Ok(t) => t,
            Err(_) => {
                eprintln!("odelab grade: {}: not UTF-8 text", problem.display());
                return EXIT_FAILED;
            }
        },
        Ok(None) => {
            eprintln!("odelab grade: {}: longer than 8 MiB", problem.display());
            return EXIT_FAILED;
        }
        Err(e) => {
            eprintln!(
                "odelab grade: {}: {}",
                problem.display(),
                odelab::os::describe(&e)
            );
            return EXIT_FAILED;
        }
    };
    let csv = if answers == Path::new("-") {
        read_at_most(std::io::stdin(), MAX_ANSWERS_BYTES)
    } else {
        std::fs::File::open(answers).and_then(|f| read_at_most(f, MAX_ANSWERS_BYTES))
    };
    let csv = match csv {
        Ok(Some(b)) => b,
        Ok(None) => {
            eprintln!("odelab grade: {}: longer than 1 GiB", answers.display());
            return EXIT_FAILED;
        }
        Err(e) => {
            eprintln!(
                "odelab grade: {}: {}",
                answers.display(),
                odelab::os::describe(&e)
            );
            return EXIT_FAILED;
        }
    };
    let rows = match batch::read_csv(&csv) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("odelab grade: {}: {e}", answers.display());
            return EXIT_FAILED;
        }
    };
    let threads =
        jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let verdicts = match batch::grade_all(&problem_text, &rows, threads) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("odelab grade: {}: {e}", problem.display());
            return EXIT_FAILED;
        }
    };
    let out = if json {
        batch::json_lines(&verdicts)
    } else {
        batch::table(&verdicts)
    };
    let mut stdout = std::io::stdout().lock();
    if stdout
        .write_all(out.as_bytes())
        .and_then(|()| stdout.flush())
        .is_err()
    {
        return EXIT_FAILED;
    }
    EXIT_OK
}
