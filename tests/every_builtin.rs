//! Every builtin, called with awkward arguments (none, empty, NaN, negative,
//! complex, strings, cells, structs, handles, matrices), answers with a
//! value or an error — never a panic.

use odelab::lang::builtins;
use odelab::session::eval_to_string;

const ARGS: &[&str] = &[
    "[]",
    "0",
    "-1",
    "2.5",
    "NaN",
    "Inf",
    "1+2i",
    "'ab'",
    "''",
    "{}",
    "{1, 'a'}",
    "struct('a', 1)",
    "@sin",
    "[1 2; 3 4]",
    "zeros(0, 3)",
    "true",
    "[1 NaN -2]",
    "3",
];

#[test]
fn every_builtin_survives_awkward_arguments() {
    let mut failures = Vec::new();
    for b in builtins::all() {
        let mut calls = vec![format!("{}()", b.name)];
        for a in ARGS {
            calls.push(format!("{}({a})", b.name));
        }
        for a in ARGS {
            for c in ["2", "[]", "'x'", "1:3", "-1"] {
                calls.push(format!("{}({a}, {c})", b.name));
            }
        }
        for call in calls {
            let (_, err) = eval_to_string(&format!("x = {call};"));
            if let Some(e) = err {
                if e.contains("internal error") {
                    failures.push(call);
                }
            }
        }
    }
    assert!(failures.is_empty(), "panicked: {failures:?}");
}
