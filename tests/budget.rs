//! The resource budgets end to end: the hostile inputs, each run
//! under the grading budget, must stop with a clear error naming the
//! limit (and a caret where there is a place to point at); the generous
//! budget must still run what the grading one refuses; and nothing a
//! session held is lost when a budget runs out.
//!
//! The limits themselves are `odelab::budget::Limits::GRADING` and
//! `GENEROUS`; the numbers in the expected messages are those presets.

use std::time::Duration;

use odelab::budget::Limits;
use odelab::session::{eval_within, run_and_render, SharedBuffer};

/// The grading budget without its clock: each test here is about one
/// other limit, and on a loaded machine the 2 s clock could be hit first
/// (it was, in a CI run beside two fuzzers). The clock has its own test.
const GRADING_UNTIMED: Limits = Limits {
    wall: None,
    ..Limits::GRADING
};

fn strict(src: &str) -> (String, String) {
    let (out, err) = eval_within(src, GRADING_UNTIMED);
    (
        out,
        err.unwrap_or_else(|| panic!("{src:?} must fail under the grading budget")),
    )
}

#[test]
fn an_endless_loop_stops_at_the_step_limit_with_a_caret() {
    let (_, err) = strict("while true; end");
    assert!(
        err.starts_with(
            "error: more than 10000000 loop iterations and calls (the grading budget): \
             does a loop never end?"
        ),
        "{err}"
    );
    assert!(err.contains("1 | while true; end\n  |       ^^^^"), "{err}");
    let (_, err) = strict("x = 0;\nwhile x >= 0\n  x = x + 1;\nend");
    assert!(err.contains("2 | while x >= 0\n  |       ^^^^^^"), "{err}");
    let (_, err) = strict("for k = 1:1e9\n  y = k;\nend");
    assert!(err.contains("loop iterations"), "{err}");
}

#[test]
fn try_catch_cannot_swallow_a_spent_budget() {
    let (out, err) =
        strict("while true\n try\n  while true; end\n catch\n  disp('caught')\n end\nend");
    assert!(!out.contains("caught"), "{out}");
    assert!(err.contains("loop iterations"), "{err}");
}

#[test]
fn recursion_without_a_base_case_stops_at_the_grading_depth() {
    let (_, err) = strict("function r = g(n)\n  r = g(n + 1);\nend\ng(1)");
    assert!(
        err.starts_with("error: Maximum recursion limit of 64 reached in 'g'."),
        "{err}"
    );
    let (_, err) = strict("h = @(f, n) f(f, n + 1); h(h, 1)");
    assert!(err.contains("Maximum recursion limit of 64"), "{err}");
    // MATLAB's own limit in the generous budget.
    let (_, err) = eval_within(
        "function r = g(n)\n  r = g(n + 1);\nend\ng(1)",
        Limits::GENEROUS,
    );
    assert!(err.is_some_and(|e| e.contains("Maximum recursion limit of 256")));
}

#[test]
fn huge_ranges_and_arrays_are_refused_before_allocating() {
    // 2^22 = 4194304 elements in the grading budget, 2^28 otherwise.
    let (_, err) = strict("x = 1:1e12;");
    assert!(
        err.starts_with(
            "error: Requested array of 1000000000000 elements exceeds the limit of 4194304 elements."
        ),
        "{err}"
    );
    let (_, err) = strict("a = zeros(3000);");
    assert!(
        err.contains("9000000 elements exceeds the limit of 4194304"),
        "{err}"
    );
    // 1e20 + 1 elements: past usize, whose wrapped count gave an empty
    // range.
    let (_, err) = strict("x = 0:1e-20:1;");
    assert!(
        err.starts_with("error: Requested array of 100000000000000000000 elements exceeds"),
        "{err}"
    );
    let (out, err) = eval_within("a = zeros(3000); disp(numel(a))", Limits::GENEROUS);
    assert_eq!((out.as_str(), err), ("9000000\n", None));
}

#[test]
fn a_substitution_that_doubles_stops_at_the_node_limit() {
    // Each subs doubles the tree (shared subtrees count every time, as
    // every walk visits them); 2^18 nodes pass the grading limit of
    // 200 000 nodes near the seventeenth.
    let (_, err) = strict("syms x; e = x; for k = 1:60, e = subs(e, x, e^2 + x); end");
    assert!(
        err.starts_with("error: the result of subs would have more than 200000 nodes"),
        "{err}"
    );
    let (out, err) = eval_within(
        "syms x; e = x; for k = 1:3, e = subs(e, x, e^2 + x); end; disp(subs(e, x, 1))",
        GRADING_UNTIMED,
    );
    // e_k(x) = e_{k-1}(e_{k-1}(x)^2 + x) with e_0(x) = x: e_1(1) = 2,
    // e_2(1) = e_1(5) = 30, e_3(1) = e_2(901), worked in Python's
    // integers.
    assert_eq!((out.as_str(), err), ("436239829831924368848730\n", None));
}

#[test]
fn a_slow_loop_body_still_meets_the_deadline() {
    // Found by the hostile-input suite: with the clock read every 1024
    // steps, a loop whose body takes 10 ms ran 10 s past a 2 s deadline.
    // The clock is now read after each slow step. Measured: the run
    // stops, with the time error; how soon is not asserted.
    let limits = Limits {
        wall: Some(Duration::from_millis(300)),
        ..Limits::GRADING
    };
    let (_, err) = eval_within("x = ones(1, 4e6); while true, y = x + 1; end", limits);
    let err = err.unwrap_or_default();
    assert!(
        err.starts_with("error: time limit of 0.3 s exceeded"),
        "{err}"
    );
}

#[test]
fn concatenation_that_doubles_stops_at_the_element_limit() {
    // Found by the hostile-input suite: `s = [s s]` forty times asked for
    // 2^40 elements, past every limit, and aborted in the allocator.
    // 2^23 = 8388608 is the first size past the grading limit of 2^22.
    for (src, elements) in [
        ("s = 'a'; for k = 1:40, s = [s s]; end", 8_388_608),
        ("s = 1; for k = 1:40, s = [s; s]; end", 8_388_608),
        ("c = {1}; for k = 1:40, c = [c c]; end", 8_388_608),
        ("c = {1}; for k = 1:40, c = [c; c]; end", 8_388_608),
        ("syms x; s = x; for k = 1:40, s = [s s]; end", 8_388_608),
    ] {
        let (_, err) = strict(src);
        assert!(
            err.starts_with(&format!(
                "error: Requested array of {elements} elements exceeds the limit of 4194304 elements."
            )),
            "{src}: {err}"
        );
    }
    // Up to the limit it is built: 2^22 characters.
    let (out, err) = eval_within(
        "s = 'a'; for k = 1:22, s = [s s]; end; disp(numel(s))",
        GRADING_UNTIMED,
    );
    assert_eq!((out.as_str(), err), ("4194304\n", None));
}

#[test]
fn exact_numbers_too_large_are_refused() {
    let (_, err) = strict("x = sym(2)^(10^10);");
    assert!(
        err.starts_with("error: exponent too large for exact arithmetic"),
        "{err}"
    );
    // 3^2000 passes the generous limit (10 000) but not the grading one (1 000).
    let (_, err) = strict("x = sym(3)^2000;");
    assert!(
        err.starts_with("error: exponent too large for exact arithmetic: 3^2000"),
        "{err}"
    );
    let (out, err) = eval_within("x = sym(3)^2000; disp(x == 3^sym(2000))", Limits::GENEROUS);
    assert!(err.is_none(), "{err:?}");
    assert!(!out.is_empty());
    // A power of a power: each exponent is small, the result is not
    // (151 000 bits; found by the grade fuzzer, whose run then spent its
    // time printing the base). The base has 6505 digits: 772*log10(266666373)
    // = 6504.8 by Python.
    let (_, err) = strict("x = (sym(266666373)^772)^7;");
    assert!(
        err.starts_with(
            "error: exponent too large for exact arithmetic: (a number of about 6505 digits)^7"
        ),
        "{err}"
    );
}

#[test]
fn expressions_that_explode_are_refused_by_size() {
    // Each derivative of x^x roughly doubles the tree.
    let (_, err) = strict("syms x; y = diff(x^x, x, 200);");
    assert!(
        err.starts_with("error: the derivative would have more than 200000 nodes"),
        "{err}"
    );
    let (_, err) = strict("syms x y z; e = expand((x + y + z)^300);");
    assert!(err.contains("would have more than 5000 terms"), "{err}");
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let deep = format!("x = {}1{};", "(".repeat(100_000), ")".repeat(100_000));
    let (_, err) = strict(&deep);
    assert!(err.contains("nest"), "{err}");
    let deep = format!("y = {}1;", "-".repeat(100_000));
    let (_, err) = strict(&deep);
    assert!(err.starts_with("error: "), "{err}");
}

#[test]
fn output_stops_at_the_allowance() {
    let (out, err) = strict("for k = 1:1e9\n  disp(k)\nend");
    assert!(out.len() <= 1 << 20, "{} bytes printed", out.len());
    assert!(
        out.len() > (1 << 20) - 16,
        "the allowance is used: {} bytes",
        out.len()
    );
    assert!(
        err.starts_with(
            "error: output larger than 1048576 bytes (the grading budget); the rest was not printed"
        ),
        "{err}"
    );
    // Ending right after the flood is still an error.
    let (_, err) = strict("disp(repmat('x', 1, 2000000))");
    assert!(err.contains("output larger than"), "{err}");
}

#[test]
fn the_clock_stops_a_loop_that_steps_would_allow() {
    let limits = Limits {
        steps: None,
        ..Limits::GRADING.with_wall(Duration::from_millis(100))
    };
    let started = std::time::Instant::now();
    let (_, err) = eval_within("while true; end", limits);
    let err = err.unwrap_or_default();
    assert!(
        err.starts_with("error: time limit of 0.1 s exceeded (the grading budget)"),
        "{err}"
    );
    // Generous: the clock is read every 1024 steps, so the stop is prompt
    // (a lax bound; the point is that it stops at all).
    assert!(started.elapsed() < Duration::from_secs(30));
}

#[test]
fn the_generous_budget_runs_what_grading_refuses() {
    // 10 000 001 iterations: one more than the grading budget's steps.
    let src = "s = 0;\nfor k = 1:10000001\n  s = s + 1;\nend\nfprintf('%d\\n', s)";
    let (out, err) = eval_within(src, Limits::GENEROUS);
    assert_eq!((out.as_str(), err), ("10000001\n", None));
    let (_, err) = eval_within(src, GRADING_UNTIMED);
    assert!(err.is_some_and(|e| e.contains("loop iterations")));
}

#[test]
fn a_spent_budget_loses_nothing_the_session_held() {
    let worker = std::thread::Builder::new()
        .stack_size(odelab::session::STACK_BYTES)
        .spawn(|| {
            let buf = SharedBuffer::default();
            let mut interp = odelab::lang::Interp::new(Box::new(buf.clone()));
            interp.ctx.limits = GRADING_UNTIMED;
            assert!(run_and_render(&mut interp, "x = 5;", "<1>").is_ok());
            let err = run_and_render(&mut interp, "while true; x = x + 0; end", "<2>");
            assert!(err.is_err_and(|e| e.contains("loop iterations")));
            // Each run gets the budget afresh, and the workspace survives.
            assert!(run_and_render(&mut interp, "for k = 1:1000; end\ndisp(x)", "<3>").is_ok());
            buf.text()
        })
        .expect("a thread");
    assert_eq!(worker.join().expect("no panic"), "5\n");
}

#[test]
fn memory_that_grows_without_end_stops_at_the_allowance() {
    // Each `s.g = s` nests the struct one level deeper: memory grows by
    // a few hundred bytes per iteration, far below any size limit.
    let (_, err) = strict("s.a = 1;\nwhile true\n  s.g = s;\nend");
    assert!(
        err.starts_with("error: memory use above 256 MiB (the grading budget)"),
        "{err}"
    );
    assert!(err.contains("2 | while true\n  |       ^^^^"), "{err}");
    // No clock and no step count: the memory allowance alone stops it.
    let small = Limits {
        memory: Some(16 << 20),
        ..Limits::GENEROUS
    };
    let (_, err) = eval_within(
        "c = {};\nwhile true\n  c{end+1} = zeros(1, 1000);\nend",
        small,
    );
    let err = err.unwrap_or_default();
    assert!(
        err.starts_with("error: memory use above 16 MiB (the default budget)"),
        "{err}"
    );
}

#[test]
fn memory_freed_again_is_not_charged() {
    // 2000 arrays of 80 000 bytes is 160 MB allocated in all, but each
    // replaces the last: never more than two are alive.
    let small = Limits {
        memory: Some(16 << 20),
        ..Limits::GENEROUS
    };
    let (out, err) = eval_within(
        "for k = 1:2000\n  a = zeros(1, 10000);\nend\ndisp(numel(a))",
        small,
    );
    assert_eq!((out.as_str(), err), ("10000\n", None));
}

#[test]
fn the_verification_derivatives_are_held_to_the_node_limit() {
    // Third order, so the general path (the fast one takes orders one
    // and two): the answer has a dozen terms of about six nodes each and
    // its derivatives more, so over a limit of 30 the check stops with
    // the limit named instead of differentiating on.
    let small = Limits {
        nodes: 30,
        ..Limits::GENEROUS
    };
    let (_, err) = eval_within("x = dsolve('D3x + x = t^3*exp(t)*sin(t)')", small);
    let err = err.unwrap_or_default();
    // Refused either once a derivative is built or, by the product
    // rule's predicted width, before.
    assert!(
        err.contains("a derivative would have more than 30 nodes")
            || err.contains("an expression larger than 30 nodes"),
        "{err}"
    );
    let (out, err) = eval_within(
        "x = dsolve('D3x + x = t^3*exp(t)*sin(t)');",
        Limits::GENEROUS,
    );
    assert_eq!((out.as_str(), err), ("", None));
}

#[test]
fn output_is_cut_between_characters() {
    // 'é' is two bytes in UTF-8: an allowance of 5 bytes prints two of
    // them, not two and a half.
    let tiny = Limits {
        output_bytes: Some(5),
        ..Limits::GENEROUS
    };
    let (out, err) = eval_within("fprintf('%s', repmat(char(233), 1, 10))", tiny);
    assert_eq!(out, "éé");
    assert!(err.is_some_and(|e| e.contains("output larger than 5 bytes")));
}

#[test]
fn text_that_would_outgrow_the_array_limit_is_refused_before_it_is_built() {
    // Each asked for gigabytes in one allocation (found by hand after the
    // memory budget: one builtin call is not stopped between steps).
    for src in [
        "x = strrep(repmat('a', 1, 1e6), 'a', repmat('b', 1, 1e4));",
        "x = regexprep(repmat('a', 1, 1e5), 'a', repmat('$0', 1, 1e4));",
        "x = strjoin(repmat({repmat('a', 1, 1e4)}, 1, 1e5));",
        "x = strjoin(repmat({'a'}, 1, 1e5), repmat('-', 1, 1e4));",
    ] {
        let (_, err) = strict(src);
        assert!(
            err.contains("exceeds the limit of 4194304 elements"),
            "{src}: {err}"
        );
    }
}
