//! The `odelab` binary: exit codes, where output goes, error reports.

use std::io::Write;
use std::process::{Command, Stdio};

fn odelab(args: &[&str], stdin: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_odelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the odelab binary runs");
    if let Some(mut input) = child.stdin.take() {
        let _ = input.write_all(stdin.as_bytes());
    }
    let out = child.wait_with_output().expect("odelab finishes");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn eval_prints_like_the_repl() {
    let (code, out, _) = odelab(&["-e", "x = 3/2*2, y = [1 2 3];, disp(y)"], "");
    assert_eq!(code, 0);
    assert_eq!(out, "x = 3\n   1   2   3\n");
}

#[test]
fn script_on_stdin_runs() {
    let (code, out, _) = odelab(&[], "a = 2;\nb = a^10\n");
    assert_eq!(code, 0);
    assert_eq!(out, "b = 1024\n");
}

#[test]
fn run_error_exits_1_with_caret() {
    let (code, _, err) = odelab(&["-e", "y = 1;\nz = y + qq;"], "");
    assert_eq!(code, 1);
    assert!(
        err.contains("error: Undefined function or variable 'qq'."),
        "{err}"
    );
    assert!(err.contains("--> <-e>:2:9"), "{err}");
    assert!(err.contains("  |         ^^"), "{err}");
}

#[test]
fn operating_system_errors_are_worded_plainly() {
    // Found by the hostile-input suite: Rust's `stream did not contain
    // valid UTF-8` and `(os error 2)` reached the user.
    let dir = std::env::temp_dir().join(format!("odelab-cli-os-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let bad = dir.join("latin1.m");
    std::fs::write(&bad, b"x = 1;\ny = \xff + 2\n").expect("written");
    let (code, _, err) = odelab(&["run", bad.to_str().unwrap_or_default()], "");
    assert_eq!(code, 1);
    assert!(
        err.contains("latin1.m: not UTF-8 text: byte 0xff at 2:5"),
        "{err}"
    );
    let (code, _, err) = odelab(
        &["-e", "plot(1:3); saveas(gcf, '/nonexistent-dir/x.png')"],
        "",
    );
    assert_eq!(code, 1);
    assert!(err.contains("no such file or directory"), "{err}");
    assert!(!err.contains("os error") && !err.contains("UTF-8"), "{err}");
    // A device is read like a file: /dev/null is an empty script, and
    // /dev/zero is refused one byte past 8 MiB instead of read for ever.
    let (code, _, err) = odelab(&["run", "/dev/null"], "");
    assert_eq!((code, err.as_str()), (0, ""));
    let (code, _, err) = odelab(&["run", "/dev/zero"], "");
    assert_eq!(code, 1);
    assert!(err.contains("/dev/zero: longer than 8 MiB"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_control_character_in_a_script_is_named_not_echoed() {
    let (code, _, err) = odelab(&[], "x = 1;\0y = 2\n");
    assert_eq!(code, 1);
    assert!(err.contains("unexpected control character U+0000"), "{err}");
    // The snippet shows its picture, one column wide, under the caret.
    assert!(
        err.contains("1 | x = 1;\u{2400}y = 2\n  |       ^"),
        "{err}"
    );
    assert!(!err.contains('\0'), "{err:?}");
}

#[test]
fn malformed_input_is_an_error_not_a_crash() {
    for src in [
        "[1 2",
        "1 +* 2",
        "x = 'abc",
        "x(0)",
        "x = 1; x(1.5)",
        "undefined_thing",
        "f(",
        ")",
        "end",
        "if",
        "for i",
        "@",
        "[1 2; 3]",
        "a.b.c = 1; a.b(",
        "x = 1\u{0}",
        "'''",
    ] {
        // Through standard input, which (unlike arguments) may hold NUL.
        let (code, _, err) = odelab(&[], src);
        assert_eq!(code, 1, "exit code for {src:?}: {err}");
        assert!(err.starts_with("error: "), "report for {src:?}: {err}");
        assert!(!err.contains("panicked"), "panic for {src:?}: {err}");
    }
}

#[test]
fn deep_nesting_is_refused_cleanly() {
    let deep = format!("x = {}1{}", "(".repeat(100_000), ")".repeat(100_000));
    let (code, _, err) = odelab(&[], &deep);
    assert_eq!(code, 1);
    assert!(err.contains("nesting too deep"), "{err}");
    // Nesting below the limit still works.
    let ok = format!("disp({}1{})", "(".repeat(200), ")".repeat(200));
    let (code, out, err) = odelab(&["-e", &ok], "");
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, "1\n");
}

#[test]
fn deeply_nested_blocks_are_refused_cleanly() {
    let deep = format!("{}{}", "if 1\n".repeat(100_000), "end\n".repeat(100_000));
    let (code, _, err) = odelab(&[], &deep);
    assert_eq!(code, 1);
    assert!(err.contains("blocks nested too deeply"), "{err}");
    let ok = format!(
        "{}x = 1;\n{}disp(x)\n",
        "if 1\n".repeat(200),
        "end\n".repeat(200)
    );
    let (code, out, err) = odelab(&[], &ok);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, "1\n");
}

#[test]
fn long_sums_do_not_overflow_the_stack() {
    let sum = format!("disp({})", vec!["1"; 1500].join("+"));
    let (code, out, err) = odelab(&["-e", &sum], "");
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, "1500\n");
}

#[test]
fn run_reports_every_failing_script() {
    let dir = std::env::temp_dir().join(format!("odelab-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("a.m"), "error('first');\n").expect("write");
    std::fs::write(dir.join("b.m"), "disp(2)\n").expect("write");
    std::fs::write(dir.join("c.m"), "undefined_c\n").expect("write");
    let (code, out, err) = odelab(&["run", dir.to_str().unwrap_or(".")], "");
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(code, 1);
    assert_eq!(out, "2\n");
    assert!(err.contains("error: first"), "{err}");
    assert!(err.contains("'undefined_c'"), "{err}");
    assert!(err.contains("2 of 3 scripts failed"), "{err}");
}

#[test]
fn bad_usage_exits_2() {
    let (code, _, _) = odelab(&["--no-such-flag"], "");
    assert_eq!(code, 2);
    let (code, _, err) = odelab(&["run", "/no/such/file.m"], "");
    assert_eq!(code, 2);
    assert!(err.contains("no such file"), "{err}");
}

#[test]
fn dsolve_prints_the_answer_and_json() {
    let (code, out, _) = odelab(&["dsolve", "D2x+16*x=0", "Dx(0)=6", "x(0)=0"], "");
    assert_eq!((code, out.as_str()), (0, "x = 3/2*sin(4*t)\n"));
    let (code, out, _) = odelab(&["dsolve", "D2f + 2*Df = 0", "--var", "x", "--json"], "");
    assert_eq!(code, 0);
    assert!(
        out.starts_with("{\"solutions\":{\"f\":\"C1*exp(-2*x) + C2\"}"),
        "{out}"
    );
    assert_eq!(out.lines().count(), 1, "one JSON object: {out}");
    let (code, out, _) = odelab(
        &["dsolve", "D2x+16*x=0", "x(0)=0", "Dx(0)=6", "--steps"],
        "",
    );
    assert_eq!(code, 0);
    assert!(
        out.contains("characteristic equation: r^2 + 16 = 0"),
        "{out}"
    );
    assert!(out.ends_with("x = 3/2*sin(4*t)\n"), "{out}");
}

#[test]
fn dsolve_takes_equations_that_start_with_a_minus_sign() {
    // x' = a y, y' = a x: x = -C1 e^(-at) + C2 e^(at), y = C1 e^(-at) + C2 e^(at).
    let (code, out, err) = odelab(&["dsolve", "Dx - a*y = 0", "-a*x + Dy = 0", "--json"], "");
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("\"x\":\"-C1*exp(-a*t) + C2*exp(a*t)\""),
        "{out}"
    );
    // No stiffness term: omega_n = 0 and zeta infinite, never 2*0^(-1).
    let (_, out, _) = odelab(&["dsolve", "D2f + 2*Df = 0", "x", "--json"], "");
    assert!(out.contains("\"omega_n\":\"0\",\"zeta\":\"Inf\""), "{out}");
    // A mistyped option is still an option error.
    let (code, _, err) = odelab(&["dsolve", "D2x = -x", "--jsn"], "");
    assert_eq!(code, 2);
    assert!(err.contains("--jsn"), "{err}");
}

#[test]
fn dsolve_errors_exit_1_with_a_caret() {
    let (code, out, err) = odelab(&["dsolve", "D2x + x*Dx = 0", "--json"], "");
    assert_eq!(code, 1);
    assert!(out.starts_with("{\"error\":\"not linear in x"), "{out}");
    assert!(err.contains("^^^^"), "{err}");
    let (code, _, err) = odelab(&["dsolve", "D2x + 16*x = foo(t)"], "");
    assert_eq!(code, 1);
    assert!(
        err.contains("unknown function 'foo'") && err.contains("^^^^^^"),
        "{err}"
    );
}
