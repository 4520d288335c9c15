//! What each fuzz target asserts, shared by the libFuzzer targets
//! (`fuzz_targets/*.rs`, run with `cargo fuzz`) and by
//! `tests/fuzz_regressions.rs`, which replays the committed inputs under
//! `fuzz/regressions/` as ordinary tests so that CI checks them without a
//! nightly toolchain.
//!
//! Each check asserts more than "did not crash" where it can: a parse
//! error's span lies inside the text; every graded answer gets a score in
//! [0, 1] and one line of valid JSON; `dsolve` gives an answer (verified by
//! substitution inside the solver) or an error, never a panic.

use std::time::Duration;

/// The parser on arbitrary bytes.
pub fn parse(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Err(e) = odelab::syntax::parse_program(&text) {
        assert!(e.span.start <= e.span.end, "span {:?}", e.span);
        assert!(
            e.span.end as usize <= text.len() + 1,
            "span {:?} past {}",
            e.span,
            text.len()
        );
    }
}

const PROBLEMS: &[&str] = &[
    include_str!("../lessons/grading/free-vibration.toml"),
    include_str!("../lessons/grading/general.toml"),
    include_str!("../lessons/grading/overdamped.toml"),
    include_str!("../lessons/grading/resonance.toml"),
    include_str!("../lessons/grading/natural-frequency.toml"),
    include_str!("../lessons/grading/equation-of-motion.toml"),
];

thread_local! {
    static PARSED: Vec<odelab::grade::problem::Problem> = PROBLEMS
        .iter()
        .map(|t| odelab::grade::problem::parse(t).expect("the sample problems parse"))
        .collect();
}

/// The grader: the first byte picks a sample problem, the rest is the
/// answer as typed.
pub fn grade(data: &[u8]) {
    let Some((&which, rest)) = data.split_first() else {
        return;
    };
    let answer = String::from_utf8_lossy(rest);
    PARSED.with(|problems| {
        let problem = &problems[which as usize % problems.len()];
        let v = odelab::grade::grade_within(problem, "fuzz", &answer, Duration::from_millis(200));
        let json = v.to_json();
        assert!(!json.contains('\n'), "one line: {json}");
        let parsed: serde_json::Value = serde_json::from_str(&json).expect("valid JSON");
        let score = parsed["score"].as_f64().expect("a score");
        assert!((0.0..=1.0).contains(&score), "score {score}");
    });
}

/// `dsolve`: up to four lines, the ODE then its conditions.
pub fn dsolve(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let args: Vec<String> = text.split('\n').take(4).map(str::to_string).collect();
    if args.iter().any(|a| a.len() > 300) {
        return;
    }
    if let Ok(out) = odelab::session::dsolve_command(&args, None, true, false) {
        let parsed: serde_json::Value = serde_json::from_str(out.trim()).expect("valid JSON");
        // One answer (`solutions`), or the regimes of a symbolic split,
        // each with its condition and its own `solutions`.
        let answers: Vec<&serde_json::Value> = match parsed.get("cases") {
            Some(serde_json::Value::Array(cases)) => cases.iter().collect(),
            _ => vec![&parsed],
        };
        for a in answers {
            assert!(a.get("solutions").is_some_and(|s| s.is_object()), "{out}");
        }
    }
}
