//! The grader, end to end: problems in the contract's TOML, answers as
//! students type them, verdicts checked against hand-derived facts (each
//! derivation in a comment), the course's real mistakes, hostile input,
//! and the CLI's JSON lines, order and exit codes.

use odelab::grade::{self, problem, Verdict};

fn verdict(problem_toml: &str, answer: &str) -> Verdict {
    let p = problem::parse(problem_toml).unwrap_or_else(|e| panic!("problem: {e}"));
    // A long allowance: these tests are about verdicts, and the 50 ms of
    // a marking run could run out on a loaded machine.
    grade::grade_within(&p, "a", answer, std::time::Duration::from_secs(10))
}

fn check(v: &Verdict, name: &str) -> Option<bool> {
    v.checks.iter().find(|(k, _)| k == name).map(|(_, b)| *b)
}

const FREE: &str = r#"
id = "free"
type = "solution"
ode = "D2x + 16*x = 0"
conditions = ["x(0) = 0", "Dx(0) = 6"]
"#;

// x = A cos 4t + B sin 4t; x(0) = A = 0; x'(0) = 4B = 6 → B = 3/2.
#[test]
fn the_seed_answer_in_every_typed_form_is_correct() {
    for a in [
        "3/2*sin(4*t)",
        "1.5sin(4t)",
        "3/2 sin(4t)",
        "x(t) = 3/2 sin(4t)",
        "x = (3/2)·sin(4t)",
        "1.5 * sin(4 * t)",
        "sin(4t)*3/2",
        "3*sin(2t)*cos(2t)", // 3 sin 2t cos 2t = 3/2 sin 4t
        "(3/2)*(e^(4it) - e^(-4it))/(2i)",
        "6/4*sin(4t)",
    ] {
        let v = verdict(FREE, a);
        assert!(v.correct, "{a}: {}", v.feedback);
        assert_eq!(v.score, 1.0, "{a}");
    }
}

// The seed's wrong "solution" of the damped problem, graded against the
// undamped IVP it came with: 3/2 sin 4t − 1/4 cos 4t + 1/4. Substituted,
// x'' + 16x = 16·(1/4) = 4; x(0) = −1/4 + 1/4 = 0 and x'(0) = 6 hold.
#[test]
fn the_seeds_wrong_answer_fails_the_ode_with_the_constant_named() {
    let v = verdict(FREE, "3/2*sin(4*t) - 1/4*cos(4*t) + 1/4");
    assert!(!v.correct);
    assert_eq!(check(&v, "ode"), Some(false));
    assert_eq!(check(&v, "x(0) = 0"), Some(true));
    assert_eq!(check(&v, "Dx(0) = 6"), Some(true));
    assert_eq!(v.score, 0.5);
    assert!(v.feedback.contains("the residual is 4"), "{}", v.feedback);
    assert!(v.feedback.contains("constant term"), "{}", v.feedback);
}

// 6 sin 4t: x'' + 16x = 0 holds, x(0) = 0, but x'(0) = 24.
#[test]
fn a_wrong_amplitude_satisfies_the_ode_but_not_the_velocity() {
    let v = verdict(FREE, "6*sin(4*t)");
    assert_eq!(v.score, 0.75);
    assert!(
        v.feedback
            .contains("satisfies the ODE but x'(0) = 24, not 6"),
        "{}",
        v.feedback
    );
}

// 3/2 sin 2t: x'' + 16x = (−4 + 16)·3/2 sin 2t = 18 sin 2t; x'(0) = 3.
#[test]
fn a_wrong_frequency_is_named() {
    let v = verdict(FREE, "3/2*sin(2*t)");
    assert!(v.feedback.contains("18*sin(2*t)"), "{}", v.feedback);
    assert!(
        v.feedback.contains("frequency 2 rad/s does not match"),
        "{}",
        v.feedback
    );
    assert!(
        v.feedback.contains("the natural frequency 4 rad/s"),
        "{}",
        v.feedback
    );
    assert_eq!(v.score, 0.25);
}

#[test]
fn constants_left_in_a_particular_solution_are_named() {
    let v = verdict(FREE, "C1*cos(4t) + C2*sin(4t)");
    assert!(!v.correct);
    assert_eq!(check(&v, "ode"), Some(true));
    assert!(
        v.feedback.contains("still contains C1, C2"),
        "{}",
        v.feedback
    );
}

#[test]
fn decimals_are_compared_within_the_tolerance() {
    // 1.5 sin 4t + 1e-9: residual 16e-9 against terms of size ~24.
    assert!(verdict(FREE, "1.5*sin(4*t) + 1e-9").correct);
    // 1.49 sin 4t: x'(0) = 5.96, 0.7% off: wrong at 1e-6.
    let v = verdict(FREE, "1.49*sin(4*t)");
    assert_eq!(check(&v, "Dx(0) = 6"), Some(false));
    let loose = format!("{FREE}\ntolerance = 0.01\n");
    assert!(verdict(&loose, "1.49*sin(4*t)").correct);
    // An exact answer is held to exactness: 149/100 is not 3/2.
    assert!(!verdict(&loose, "149/100*sin(4*t)").correct);
}

#[test]
fn hostile_and_broken_answers_get_clear_verdicts() {
    let cases: Vec<(String, &str)> = vec![
        (String::new(), "empty"),
        ("   ".into(), "empty"),
        ("3/2*sin(4*t".into(), "could not read"),
        ("sin(t)\u{0}".into(), "control character"),
        ("\u{1b}[31m3/2*sin(4t)".into(), "control character"),
        ("x(t) = ".into(), "could not read"),
        ("foo(t)".into(), "not a function"),
        ("3/2*sin(4*t) = 0".into(), "not an equation"),
        ("t^(10^10)".into(), "too complex"),
        ("exp(exp(exp(exp(1000))))".into(), "could not evaluate"),
        (
            format!("{}t{}", "(".repeat(5000), ")".repeat(5000)),
            "nested",
        ),
        ("t+".repeat(100_000), "too long"),
        ("'; DROP TABLE answers; --".into(), "could not read"),
        ("system('rm -rf /')".into(), "not a function"),
        ("$(reboot)".into(), "could not read"),
        ("3/2*sin(4*x)".into(), "in terms of t"),
        // 0/0 read as 0 once, and 0 satisfies the homogeneous ODE.
        ("0/0".into(), "divides by zero: 0^(-1)"),
        ("0*(1/0)*sin(4*t)".into(), "divides by zero"),
        ("1/0".into(), "divides by zero"),
    ];
    for (a, expected) in cases {
        let v = verdict(FREE, &a);
        assert!(!v.correct, "{a:.40}");
        assert_eq!(v.score, 0.0, "{a:.40}: {}", v.feedback);
        assert!(
            v.feedback.contains(expected),
            "{a:.40}: expected '{expected}' in '{}'",
            v.feedback
        );
    }
}

#[test]
fn a_syntax_error_gets_a_caret_under_the_typed_text() {
    let v = verdict(FREE, "3/2*sin(4t))");
    let lines: Vec<&str> = v.feedback.lines().collect();
    let text = lines
        .iter()
        .position(|l| l.trim() == "3/2*sin(4t))")
        .unwrap_or(usize::MAX);
    let caret = lines.get(text + 1).unwrap_or(&"");
    // The extra ')' is the 12th character.
    assert_eq!(caret.find('^').map(|c| c - 4), Some(11), "{}", v.feedback);
}

const GENERAL: &str = r#"
id = "general"
type = "general"
ode = "D2x + 4*x = 0"
"#;

// Basis cos 2t, sin 2t (r = ±2i).
#[test]
fn general_solutions_with_any_constant_names() {
    for a in [
        "C1*cos(2t) + C2*sin(2t)",
        "A cos(2t) + B sin(2t)",
        "c1*sin(2*t) + c2*cos(2*t)",
        "K*cos(2*t + phi)", // amplitude-phase: ∂/∂K, ∂/∂phi independent
        "a*(cos(2t) + sin(2t)) + b*(cos(2t) - sin(2t))",
    ] {
        let v = verdict(GENERAL, a);
        assert!(v.correct, "{a}: {}", v.feedback);
    }
}

#[test]
fn general_solutions_with_too_few_or_dependent_constants() {
    let v = verdict(GENERAL, "C1*cos(2t)");
    assert_eq!(v.score, 0.5);
    assert!(
        v.feedback.contains("Only one arbitrary constant"),
        "{}",
        v.feedback
    );
    assert!(
        v.feedback.contains("a second-order ODE needs two"),
        "{}",
        v.feedback
    );
    let v = verdict(GENERAL, "C1*cos(2*t) + C2*2*cos(2*t)");
    assert_eq!(check(&v, "ode"), Some(true));
    assert_eq!(check(&v, "constants"), Some(false));
    assert!(
        v.feedback
            .contains("2*C2*cos(2*t) is not independent of C1*cos(2*t)"),
        "{}",
        v.feedback
    );
    let v = verdict(GENERAL, "a*cos(2t) + b*sin(2t) + c*cos(2t)");
    assert!(
        v.feedback.contains("Three arbitrary constants"),
        "{}",
        v.feedback
    );
    // cos 4t, sin 4t belong to x'' + 16x = 0.
    let v = verdict(GENERAL, "C1*cos(4t) + C2*sin(4t)");
    assert_eq!(check(&v, "ode"), Some(false));
    assert!(
        v.feedback.contains("the natural frequency 2 rad/s"),
        "{}",
        v.feedback
    );
}

// 4x'' + Bx' + 12x = 36 (seed 2). r = (−B ± √(B² − 192))/8.
// B = 20: r = (−5 ± √13)/2, overdamped, ζ = 20/(2√48) = 5/(2√3) ≈ 1.443.
const OVERDAMPED: &str = r#"
id = "overdamped"
type = "general"
ode = "4*D2x + 20*Dx + 12*x = 36"
"#;

#[test]
fn the_critically_damped_form_for_an_overdamped_system_is_named() {
    // The seed's mistake: the repeated-root form used for B = 20.
    let v = verdict(OVERDAMPED, "3 + (C1 + C2*t)*exp(-5/2*t)");
    assert_eq!(check(&v, "ode"), Some(false));
    assert!(
        v.feedback.contains("critically-damped form"),
        "{}",
        v.feedback
    );
    assert!(v.feedback.contains("overdamped"), "{}", v.feedback);
    let right = "3 + C1*exp((-5 + sqrt(13))/2*t) + C2*exp((-5 - sqrt(13))/2*t)";
    assert!(verdict(OVERDAMPED, right).correct);
    // Missing the particular solution 3 (the constant force 36/12).
    let v = verdict(
        OVERDAMPED,
        "C1*exp((-5 + sqrt(13))/2*t) + C2*exp((-5 - sqrt(13))/2*t)",
    );
    assert!(
        v.feedback
            .contains("missing the particular solution: the forcing 36 is not matched"),
        "{}",
        v.feedback
    );
}

// y'' + y = cos t, y(0) = y'(0) = 0: y = t sin(t)/2 (resonance).
const RESONANCE: &str = r#"
id = "resonance"
type = "solution"
ode = "D2y + y = cos(t)"
conditions = ["y(0) = 0", "Dy(0) = 0"]
"#;

#[test]
fn resonance_needs_the_factor_t() {
    assert!(verdict(RESONANCE, "t*sin(t)/2").correct);
    assert!(verdict(RESONANCE, "t/2 sin t").correct);
    let v = verdict(RESONANCE, "sin(t)/2");
    assert!(
        v.feedback.contains("forcing frequency equals ωn = 1 rad/s"),
        "{}",
        v.feedback
    );
    assert!(v.feedback.contains("factor t"), "{}", v.feedback);
}

const OMEGA: &str = r#"
id = "wn"
type = "expression"
reference = "sqrt(k/m)"
[params]
m = 10
k = 160
"#;

// ωn = √(160/10) = 4 rad/s = 4/(2π) Hz ≈ 0.6366.
#[test]
fn expressions_and_the_hz_slip() {
    for a in ["4", "sqrt(16)", "4 rad/s", "sqrt(k/m)", "4.0"] {
        assert!(verdict(OMEGA, a).correct, "{a}");
    }
    let v = verdict(OMEGA, "0.6366");
    assert!(v.feedback.contains("Hz"), "{}", v.feedback);
    let v = verdict(OMEGA, "16");
    assert!(v.feedback.contains("square"), "{}", v.feedback);
    assert!(!verdict(OMEGA, "-4").correct);
}

const EOM: &str = r#"
id = "eom"
type = "equation"
reference = "m*D2x + c*Dx + k*x = F0*cos(w*t)"
[params]
m = 2
c = 4
k = 32
F0 = 10
w = 3
"#;

#[test]
fn equations_of_motion_up_to_a_factor_and_side() {
    for a in [
        "2x'' + 4x' + 32x = 10cos(3t)",
        "x'' + 2x' + 16x = 5cos(3t)",
        "-2x'' - 4x' - 32x + 10cos(3t) = 0",
        "2*D2x + 4*Dx + 32*x - 10*cos(3*t) = 0",
        "x'' = 5cos(3t) - 2x' - 16x",
    ] {
        let v = verdict(EOM, a);
        assert!(v.correct, "{a}: {}", v.feedback);
    }
    let v = verdict(EOM, "2x'' + 32x = 10cos(3t)");
    assert!(
        v.feedback.contains("damping) term is missing"),
        "{}",
        v.feedback
    );
    let v = verdict(EOM, "2x'' - 4x' + 32x = 10cos(3t)");
    assert!(v.feedback.contains("wrong sign"), "{}", v.feedback);
    let v = verdict(EOM, "2x'' + 4x' + 32x = 0");
    assert!(
        v.feedback.contains("forcing term is missing"),
        "{}",
        v.feedback
    );
    // The seed's dissipation slip: C·x'/2 gives half the damping.
    let v = verdict(EOM, "2x'' + 2x' + 32x = 10cos(3t)");
    assert!(
        v.feedback
            .contains("coefficient of the x' (damping) term should be 4"),
        "{}",
        v.feedback
    );
}

#[test]
fn classification_in_any_spelling() {
    let p = r#"
id = "c"
type = "classification"
ode = "4*D2x + 20*Dx + 12*x = 36"
"#;
    for a in ["overdamped", "Over-damped", "OVER DAMPED", " over_damped "] {
        assert!(verdict(p, a).correct, "{a}");
    }
    let v = verdict(p, "critically damped");
    assert!(v.feedback.contains("overdamped"), "{}", v.feedback);
    assert!(v.feedback.contains("1.443"), "{}", v.feedback);
    // B = 8√3: B² = 192 = 4·4·12, critical.
    let crit =
        "id = \"c\"\ntype = \"classification\"\node = \"4*D2x + 8*sqrt(3)*Dx + 12*x = 36\"\n";
    assert!(verdict(crit, "critically-damped").correct);
    // B = 8: ζ = 8/(2√48) = 1/√3 < 1.
    let under = "id = \"c\"\ntype = \"classification\"\node = \"4*D2x + 8*Dx + 12*x = 36\"\n";
    assert!(verdict(under, "under damped").correct);
    assert!(!verdict(under, "banana").correct);
}

#[test]
fn form_checks_the_teacher_switches_on() {
    let p = format!("{FREE}\nexact = true\nforbid = [\"diff\"]\n");
    assert!(verdict(&p, "3/2*sin(4*t)").correct);
    let v = verdict(&p, "1.5*sin(4*t)");
    assert!(v.feedback.contains("exact value"), "{}", v.feedback);
}

#[test]
fn bad_problem_files_name_the_line() {
    let bad =
        "id = \"x\"\ntype = \"solution\"\node = \"D2x + 16*x = 0\"\ncondition = [\"x(0) = 0\"]\n";
    let e = problem::parse(bad)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.starts_with("line 4"), "{e}");
    let bad = "id = \"x\"\ntype = \"solutoin\"\node = \"D2x + 16*x = 0\"\n";
    let e = problem::parse(bad)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("line 2") && e.contains("solutoin"), "{e}");
    let bad = "id = \"x\"\ntype = \"solution\"\node = \"D2x + 16*x = \"\n";
    assert!(problem::parse(bad).is_err());
    // The TOML reader's words (serde's `invalid type: string "x",
    // expected f64`, `missing field`) in the problem file's terms.
    for (bad, said) in [
        (
            format!("{FREE}tolerance = \"x\"\n"),
            "expected a number, found the string \"x\"",
        ),
        (
            "id = \"x\"\node = \"D2x = 0\"\n".to_string(),
            "missing key `type`",
        ),
        (format!("{FREE}tolernce = 1\n"), "unknown key `tolernce`"),
    ] {
        let e = problem::parse(&bad)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains(said), "{bad}: {e}");
        assert!(!e.contains("f64") && !e.contains("field"), "{e}");
    }
}

#[test]
fn a_problem_whose_ode_cannot_be_solved_is_still_graded_by_substitution() {
    // Found by the hostile-input suite: D1000x + x = 0 hung the grader
    // while it solved the ODE for its roots' hints (27 s per thread).
    // Past dsolve's order limit it is graded by substituting the answer.
    let p =
        "id = \"p\"\ntype = \"solution\"\node = \"D1000x + x = 0\"\nconditions = [\"x(0) = 1\"]\n";
    let v = verdict(p, "1");
    assert!(!v.correct);
    assert!(
        v.feedback.contains("does not satisfy the ODE"),
        "{}",
        v.feedback
    );
    // A forcing whose product-to-sum form has 436 frequencies.
    let forcing: Vec<String> = (1..=29).map(|k| format!("cos({k}*t)")).collect();
    let p = format!(
        "id = \"p\"\ntype = \"general\"\node = \"D2x + x = {}\"\n",
        forcing.join("*")
    );
    let v = verdict(&p, "C1*cos(t) + C2*sin(t)");
    assert!(!v.correct);
    assert!(
        v.feedback.contains("does not satisfy the ODE"),
        "{}",
        v.feedback
    );
}

#[test]
fn the_batch_keeps_input_order_and_writes_one_json_line_each() {
    let csv = "id,answer\n1,3/2*sin(4*t)\n2,\"3/2*sin(4*t), oops\"\n3,6*sin(4*t)\n4,\n";
    let rows = grade::batch::read_csv(csv.as_bytes()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(rows.len(), 4);
    let v = grade::batch::grade_all(FREE, &rows, 2).unwrap_or_else(|e| panic!("{e}"));
    let out = grade::batch::json_lines(&v);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 4);
    for (k, l) in lines.iter().enumerate() {
        assert!(
            l.starts_with(&format!("{{\"id\":\"{}\",\"score\":", k + 1)),
            "{l}"
        );
        assert!(l.contains("\"checks\":{"), "{l}");
    }
    assert!(lines[0].contains("\"correct\":true"));
    assert!(lines[2].contains("\"score\":0.75"));
}

#[test]
fn an_unusable_csv_names_the_line() {
    let e = grade::batch::read_csv(b"name,text\n1,2\n")
        .err()
        .unwrap_or_default();
    assert!(e.starts_with("line 1"), "{e}");
}

// ------------------------------------------------------------ the binary

fn odelab(args: &[&str], stdin: &str) -> (i32, String, String) {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let child = Command::new(env!("CARGO_BIN_EXE_odelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn();
    let Ok(mut child) = child else {
        panic!("the odelab binary does not run")
    };
    if let Some(mut input) = child.stdin.take() {
        let _ = input.write_all(stdin.as_bytes());
    }
    let Ok(out) = child.wait_with_output() else {
        panic!("odelab did not finish")
    };
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn temp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("odelab-grade-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join(name);
    if std::fs::write(&path, text).is_err() {
        panic!("cannot write {}", path.display());
    }
    path.to_string_lossy().into_owned()
}

#[test]
fn the_command_writes_json_lines_in_order_and_exits_0_for_wrong_answers() {
    let problem = temp_file("free.toml", FREE);
    let csv = "id,answer\nann,3/2*sin(4*t)\nbob,6*sin(4*t)\ncat,\"3/2*sin(4*t\"\n";
    let (code, out, err) = odelab(&["grade", &problem, "-", "--json"], csv);
    assert_eq!(code, 0, "{err}");
    let ids: Vec<&str> = out
        .lines()
        .map(|l| l.split('"').nth(3).unwrap_or(""))
        .collect();
    assert_eq!(ids, ["ann", "bob", "cat"]);
    assert!(out.lines().all(|l| l.starts_with('{') && l.ends_with('}')));
    // Without --json: the table and the class summary.
    let (code, out, _) = odelab(&["grade", &problem, "-"], csv);
    assert_eq!(code, 0);
    assert!(
        out.contains("3 answers: 1 fully correct, 1 partly correct, 1 with no credit"),
        "{out}"
    );
    assert!(out.contains("common mistakes:"), "{out}");
}

#[test]
fn an_unusable_problem_or_csv_exits_1_naming_the_line() {
    let bad = temp_file(
        "bad.toml",
        "id = \"x\"\ntype = \"solution\"\node = \"D2x + 16*x = 0\"\nconditons = []\n",
    );
    let (code, out, err) = odelab(&["grade", &bad, "-", "--json"], "id,answer\n1,t\n");
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert!(err.contains("line 4"), "{err}");
    let problem = temp_file("free2.toml", FREE);
    let (code, _, err) = odelab(&["grade", &problem, "-"], "id,answer\n1,\"t\n");
    assert_eq!(code, 1);
    assert!(
        err.contains("line 2") && err.contains("never closed"),
        "{err}"
    );
    let (code, _, err) = odelab(&["grade", &problem, "-"], "student,text\n1,t\n");
    assert_eq!(code, 1);
    assert!(err.contains("line 1"), "{err}");
}

#[test]
fn grade_in_the_language_returns_a_struct() {
    let script = "g = grade('6*sin(4*t)', 'type', 'solution', 'ode', 'D2x + 16*x = 0', 'conditions', {'x(0) = 0', 'Dx(0) = 6'}); \
                  disp(g.score); disp(g.correct); disp(g.checks.ode)";
    let (code, out, err) = odelab(&["-e", script], "");
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, "0.7500\n0\n1\n");
}

#[test]
fn the_sample_problem_set_scores_as_derived_by_hand() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("lessons/grading");
    let mut checked = 0;
    for name in [
        "free-vibration",
        "general",
        "overdamped",
        "natural-frequency",
        "equation-of-motion",
        "resonance",
    ] {
        let toml = std::fs::read_to_string(dir.join(format!("{name}.toml"))).unwrap_or_default();
        let csv = std::fs::read(dir.join(format!("{name}.csv"))).unwrap_or_default();
        let rows = grade::batch::read_csv(&csv).unwrap_or_else(|e| panic!("{name}: {e}"));
        let verdicts =
            grade::batch::grade_all(&toml, &rows, 2).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut reader = csv_rows(&csv);
        for (v, expected) in verdicts.iter().zip(reader.by_ref()) {
            assert_eq!(v.score, expected, "{name} {}: {}", v.id, v.feedback);
            checked += 1;
        }
    }
    assert_eq!(checked, 35);
}

/// The `expected` column, read without the grader's own CSV code.
fn csv_rows(bytes: &[u8]) -> std::vec::IntoIter<f64> {
    let text = String::from_utf8_lossy(bytes);
    text.lines()
        .skip(1)
        .map(|l| {
            l.rsplit(',')
                .next()
                .and_then(|x| x.trim().parse().ok())
                .unwrap_or(f64::NAN)
        })
        .collect::<Vec<_>>()
        .into_iter()
}

// 4x'' + 8x' + 12x = 36 from rest (seed 2, B = 8): r = -1 ± i√2,
// x = 3 - 3e^(-t)(cos √2 t + sin(√2 t)/√2); x'(0) = 3 - 3 = 0.
const UNDERDAMPED: &str = r#"
id = "under"
type = "solution"
ode = "4*D2x + 8*Dx + 12*x = 36"
conditions = ["x(0) = 0", "Dx(0) = 0"]
"#;

#[test]
fn the_underdamped_seed_case_typed_with_unicode() {
    for a in [
        "3 - 3*exp(-t)*(cos(sqrt(2)*t) + sin(sqrt(2)*t)/sqrt(2))",
        "3 - 3e^-t(cos(√2 t) + sin(√2 t)/√2)",
        "3 − 3e^(−t)·(cos(√2·t) + (√2/2)·sin(√2·t))",
    ] {
        let v = verdict(UNDERDAMPED, a);
        assert!(v.correct, "{a}: {}", v.feedback);
    }
    // Without the sine term x'(0) = 3·1 = 3 (from -(-3)e^0 cos 0).
    let v = verdict(UNDERDAMPED, "3 - 3*exp(-t)*cos(sqrt(2)*t)");
    assert!(v.feedback.contains("x'(0) = 3, not 0"), "{}", v.feedback);
    // ωd = √(12/4 − 1) = √2 ≈ 1.4142.
    let v = verdict(UNDERDAMPED, "3 - 3*exp(-t)*(cos(2*t) + sin(2*t)/2)");
    assert!(
        v.feedback.contains("the damped frequency 1.4142 rad/s"),
        "{}",
        v.feedback
    );
    let v = verdict(UNDERDAMPED, "3 - 3*exp(-2*t)");
    assert!(v.feedback.contains("underdamped"), "{}", v.feedback);
}

#[test]
fn first_order_and_other_variables() {
    let p = "id = \"decay\"\ntype = \"solution\"\node = \"Dx + 2*x = 0\"\nconditions = [\"x(0) = 3\"]\n";
    for a in ["3e^-2t", "3*exp(-2t)", "3/e^(2t)", "3 exp(-2 t)"] {
        assert!(verdict(p, a).correct, "{a}");
    }
    let p = "id = \"y\"\ntype = \"solution\"\node = \"D2y + y = 0\"\nvar = \"x\"\nconditions = [\"y(0) = 1\", \"Dy(0) = 0\"]\n";
    assert!(verdict(p, "cos(x)").correct);
    assert!(verdict(p, "y = cos x").correct);
    let v = verdict(p, "cos(t)");
    assert_eq!(v.score, 0.0);
    assert!(v.feedback.contains("in terms of x"), "{}", v.feedback);
}

#[test]
fn a_nonlinear_equation_of_motion_up_to_a_factor() {
    let p = "id = \"pendulum\"\ntype = \"equation\"\nreference = \"D2theta + g/L*sin(theta) = 0\"\n[params]\ng = 9.81\nL = 2\n";
    assert!(verdict(p, "theta'' + 9.81/2*sin(theta) = 0").correct);
    assert!(verdict(p, "2*theta'' + 9.81*sin(theta) = 0").correct);
    assert!(verdict(p, "-theta'' = 4.905 sin(theta)").correct);
    // The linearised equation is a different equation.
    assert!(!verdict(p, "theta'' + 9.81/2*theta = 0").correct);
}

#[path = "support/rng.rs"]
mod rng;

/// A minimal JSON check: balanced braces outside strings, escapes valid,
/// and the five keys of the contract in order.
fn well_formed(line: &str) -> bool {
    let mut depth = 0i32;
    let mut in_string = false;
    let mut escaped = false;
    for c in line.chars() {
        if in_string {
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, '\\') => escaped = true,
                (false, '"') => in_string = false,
                (false, c) if (c as u32) < 0x20 => return false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_string = true,
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        if depth < 0 {
            return false;
        }
    }
    let keys = [
        "\"id\":",
        "\"score\":",
        "\"correct\":",
        "\"feedback\":",
        "\"checks\":{",
    ];
    let mut at = 0;
    for k in keys {
        match line[at..].find(k) {
            Some(p) => at += p + k.len(),
            None => return false,
        }
    }
    depth == 0 && !in_string
}

#[test]
fn random_answers_always_get_a_bounded_well_formed_verdict() {
    const PIECES: &[&str] = &[
        "t",
        "x",
        "C1",
        "C2",
        "e",
        "pi",
        "i",
        "sin",
        "cos",
        "exp",
        "log",
        "sqrt",
        "(",
        ")",
        "[",
        "]",
        "+",
        "-",
        "*",
        "/",
        "^",
        "'",
        "=",
        ",",
        ".",
        "1",
        "2",
        "3/2",
        "4",
        "16",
        "0",
        " ",
        "e^",
        "√",
        "²",
        "−",
        "·",
        "1e308",
        "1e-308",
        "10^10",
        "\u{0}",
        "\"",
        "\\",
        "ln",
        "D2x",
        "Dx(0)",
        "x''",
        "abs",
        "heaviside",
        "diff",
        "foo",
        ";",
        "%",
        "@",
        "{",
        "}",
        "NaN",
        "Inf",
        "ⅈ",
        "😀",
    ];
    let problems = [FREE, GENERAL, OVERDAMPED, RESONANCE, OMEGA, EOM];
    let mut rng = rng::Rng(0x5eed_0dd1);
    for round in 0..1200 {
        let p = problems[round % problems.len()];
        let n = 1 + rng.below(14) as usize;
        let answer: String = (0..n).map(|_| rng.pick(PIECES)).collect();
        let v = verdict(p, &answer);
        assert!(
            (0.0..=1.0).contains(&v.score),
            "{answer:?}: score {}",
            v.score
        );
        assert!(!v.feedback.is_empty(), "{answer:?}");
        assert!(v.correct == (v.score == 1.0), "{answer:?}: {v:?}");
        let json = v.to_json();
        assert!(well_formed(&json), "{answer:?}: {json}");
    }
}

#[test]
fn weights_from_the_problem_file() {
    // ODE 0.2, conditions 0.8 split over two: 6 sin 4t earns 0.2 + 0.4.
    let p = format!("{FREE}\n[weights]\node = 0.2\nconditions = 0.8\n");
    assert_eq!(verdict(&p, "6*sin(4*t)").score, 0.6);
    // Only the ODE counts: a right ODE with wrong conditions scores 1 but
    // is not correct (a check failed), so the score stays below 1.
    let p = format!("{FREE}\n[weights]\nconditions = 0\n");
    let v = verdict(&p, "6*sin(4*t)");
    assert!(!v.correct);
    assert!(v.score < 1.0 && v.score > 0.99, "{}", v.score);
    let bad = format!("{FREE}\n[weights]\node = -1\n");
    assert!(problem::parse(&bad).is_err());
    let bad = format!("{FREE}\n[weights]\nstyle = 1\n");
    assert!(problem::parse(&bad).is_err());
}

// x'' + 7.5x' + x = 0: ζ = 7.5/(2·1·1) = 3.75, overdamped (the issue's own
// example of a feedback sentence).
#[test]
fn zeta_reads_as_a_decimal_when_it_is_one() {
    let p = "id = \"z\"\ntype = \"general\"\node = \"D2x + 7.5*Dx + x = 0\"\n";
    let v = verdict(p, "(C1 + C2*t)*exp(-3.75*t)");
    assert!(
        v.feedback.contains("critically-damped form"),
        "{}",
        v.feedback
    );
    assert!(
        v.feedback.contains("this system is overdamped (ζ = 3.75)"),
        "{}",
        v.feedback
    );
}
