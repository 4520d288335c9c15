//! Compiled right-hand sides (`lang::native`) against the interpreter:
//! the same numbers bit for bit — per call, and for whole ode45, ode23,
//! euler and euler_cromer runs — for the seeds' and the classic problems;
//! bodies outside the compiled subset fall back and still work; errors
//! read exactly as before.

use odelab::lang::native::{self, NativeFn};
use odelab::lang::{Interp, Value};
use odelab::session::{eval_to_string, run_source};

/// This thread's heap allocations so far (odelab's allocator counts
/// them), to show that a compiled call makes none.
fn allocations() -> u64 {
    odelab_memory::allocations()
}

/// Turns compilation off on this thread until dropped.
struct Interpreted;

impl Interpreted {
    fn new() -> Interpreted {
        native::set_enabled(false);
        Interpreted
    }
}

impl Drop for Interpreted {
    fn drop(&mut self) {
        native::set_enabled(true);
    }
}

fn interp() -> Interp {
    Interp::new(Box::new(std::io::sink()))
}

/// Run `setup`, which defines `f`, and return the interpreter and `f`.
fn handle(setup: &str) -> (Interp, Value) {
    let mut it = interp();
    if let Err(e) = run_source(&mut it, setup) {
        panic!("setup {setup:?} failed: {e:?}");
    }
    let f = it.variable("f").cloned().expect("setup defines f");
    (it, f)
}

/// `f(t, y, extra...)` through the interpreter, as ode45 calls it.
fn interpreted(it: &mut Interp, f: &Value, t: f64, y: &[f64], extra: &[Value]) -> Option<Vec<f64>> {
    let mut args = vec![Value::Num(t), Value::column(y.to_vec())];
    args.extend_from_slice(extra);
    let v = it.call_value(f, args, 1).ok()?.first()?;
    v.to_f64_vec("f").ok()
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Deterministic sample states around `y0` (a small linear congruential
/// generator, so failures reproduce).
fn samples(y0: &[f64], count: usize) -> Vec<(f64, Vec<f64>)> {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = vec![(0.0, y0.to_vec())];
    for _ in 0..count {
        let t = 20.0 * next() - 2.0;
        let y = y0
            .iter()
            .map(|&v| (v.abs() + 1.0) * (4.0 * next() - 2.0))
            .collect();
        out.push((t, y));
    }
    out
}

/// `f` compiles, and agrees with the interpreter bit for bit on every
/// sample (none of these functions goes complex, so the compiled code
/// answers every call itself).
fn check_calls(setup: &str, y0: &[f64], extra: &[Value]) -> NativeFn {
    let (mut it, f) = handle(setup);
    let n = y0.len();
    let mut c = NativeFn::compile(&mut it, &f, n, extra, n)
        .unwrap_or_else(|why| panic!("{setup:?} was not compiled: {why}"));
    let mut out = vec![0.0; n];
    for (t, y) in samples(y0, 200) {
        let want = interpreted(&mut it, &f, t, &y, extra);
        match (c.eval(t, &y, &mut out), want) {
            (Ok(()), Some(w)) => assert!(
                same_bits(&out, &w),
                "{setup:?} at t = {t}, y = {y:?}: compiled {out:?}, interpreted {w:?}\n{}",
                c.listing()
            ),
            (Ok(()), None) => {
                panic!("{setup:?} at t = {t}, y = {y:?}: compiled {out:?}, interpreter fails")
            }
            (Err(_), w) => {
                panic!("{setup:?} at t = {t}, y = {y:?}: stepped aside, interpreted {w:?}")
            }
        }
    }
    c
}

/// The problems of the seeds and the classic references: setup (defining
/// `f`), tspan, y0. Named functions are in [`USER_FUNCTIONS`].
const PROBLEMS: &[(&str, &str, &str)] = &[
    ("f = @(t,y)[y(2); -16*y(1)];", "[0 15]", "[0 6]"),
    ("m = 1; c = 0.5; k = 16; f = @(t,y) [y(2); -(c*y(2) + k*y(1))/m];", "[0 10]", "[1 0]"),
    ("F0 = 2; w = 3; f = @(t,y) [y(2); F0*cos(w*t) - 0.1*y(2) - 16*y(1)];", "[0 20]", "[0 0]"),
    // Resonance: forcing at the natural frequency sqrt(k/m).
    ("k = 16; m = 1; F = 1; w = sqrt(k/m); f = @(t,y) [y(2); (F*cos(w*t) - k*y(1))/m];", "[0 30]", "[0 0]"),
    ("mu = 1; f = @(t,y) [y(2); mu*(1-y(1)^2)*y(2)-y(1)];", "[0 20]", "[2 0]"),
    ("sigma = 10; rho = 28; beta = 8/3; f = @(t,y) [sigma*(y(2)-y(1)); y(1)*(rho-y(3))-y(2); y(1)*y(2)-beta*y(3)];", "[0 20]", "[1 1 1]"),
    (ARENSTORF, "[0 17.0652165601579625588917206249]", "[0.994 0 0 -2.00158510637908252240537862224]"),
    (CART_PENDULUM, "[0 10]", "[0 0.5 0 0]"),
    ("M = diag([1 2 3]); K = 100*[2 -1 0; -1 2 -1; 0 -1 1]; f = @(t,y)[y(4:6); -M\\K*y(1:3)];", "[0 5]", "[0.1 0 0 0 0 0]"),
    ("M = [2 0; 0 1]; K = [3 -1; -1 1]; f = @(t,y) [y(3:4); -inv(M)*K*y(1:2)];", "[0 10]", "[1 0 0 0]"),
    // Piecewise forcing, switched on and off by comparisons.
    ("f = @(t,y) [y(2); (t > 1 && t < 2)*5 - 4*y(1) - 0.2*y(2)];", "[0 6]", "[0 0]"),
    ("f = @(t,y) [y(2); 3*heaviside(t - 1) - 3*(t >= 4).*(t < 5) - y(1)];", "[0 6]", "[0 0]"),
    ("f = @(t,y) [y(2); (mod(t, 2) < 1 || t > 5) - y(1)];", "[0 6]", "[0 0]"),
    // Captured handles are inlined, nested too.
    ("F = @(t) 10*cos(2*t); f = @(t,y) [y(2); F(t) - 16*y(1)];", "[0 10]", "[0 0]"),
    ("g = @(x) x.^2; F = @(t, a) a*g(t); f = @(t,y) [y(2); F(t, 0.5) - y(1)];", "[0 3]", "[1 0]"),
    ("s = @sin; f = @(t,y) [y(2); s(t) - y(1)];", "[0 3]", "[1 0]"),
    // Matrices, element-wise vectors, y(end), transposes, row results.
    ("A = [0 1; -16 -0.5]; f = @(t,y) A*y;", "[0 5]", "[0 6]"),
    ("f = @(t,y) -[1; 2; 3].*y + exp(-t);", "[0 2]", "[1 1 1]"),
    ("f = @(t,y) [y(end); -y(end-1)];", "[0 3]", "[1 0]"),
    ("f = @(t,y) [y(2), -16*y(1)]';", "[0 3]", "[0 6]"),
    ("f = @(t,y) [y(2) -16*y(1)];", "[0 3]", "[0 6]"),
    ("p.k = 16; p.m = 2; f = @(t,y) [y(2); -p.k/p.m*y(1)];", "[0 3]", "[0 6]"),
    ("f = @(t,y) -2*y + t;", "[0 10]", "0"),
    // Shape queries of y are constants.
    ("f = @(t,y) [y(numel(y)/2+1:end); -16*y(1:numel(y)/2)] + zeros(size(y));", "[0 3]", "[0 6]"),
    ("f = @(t,y) [atan2(y(2), y(1)) + hypot(y(1), y(2)); max(y(1), 0) - min(y(2), 1) + abs(y(1))*sign(y(2)) + floor(t) - rem(t, 0.3) + mod(t, 0.7)];", "[0 2]", "[1 1]"),
    ("f = @(t,y) [tanh(y(2)) + sinh(0.1*y(1)) - cosh(0.1*t); atan(y(1)) - tan(0.1*t) + exp(-t^2)*log(1 + t^2) + sqrt(1 + y(1)^2)];", "[0 2]", "[1 1]"),
];

const ARENSTORF: &str = "mu = 0.012277471; mup = 1 - mu; f = @(t,y) [y(3); y(4); y(1) + 2*y(4) - mup*(y(1)+mu)/((y(1)+mu)^2+y(2)^2)^1.5 - mu*(y(1)-mup)/((y(1)-mup)^2+y(2)^2)^1.5; y(2) - 2*y(3) - mup*y(2)/((y(1)+mu)^2+y(2)^2)^1.5 - mu*y(2)/((y(1)-mup)^2+y(2)^2)^1.5];";

/// The nonlinear cart with a pendulum: y = [x; theta; x'; theta'].
const CART_PENDULUM: &str = "M = 2; m = 0.5; l = 0.8; g = 9.81; den = @(th) M + m*sin(th)^2; f = @(t,y) [y(3); y(4); m*sin(y(2))*(l*y(4)^2 + g*cos(y(2)))/den(y(2)); (-m*l*y(4)^2*cos(y(2))*sin(y(2)) - (M + m)*g*sin(y(2)))/(l*den(y(2)))];";

fn row_vector(text: &str) -> Vec<f64> {
    text.trim_matches(|c| c == '[' || c == ']')
        .split_whitespace()
        .map(|w| w.parse().expect("a number"))
        .collect()
}

#[test]
fn compiled_functions_agree_with_the_interpreter_call_by_call() {
    for (setup, _, y0) in PROBLEMS {
        check_calls(setup, &row_vector(y0), &[]);
    }
}

#[test]
fn a_compiled_call_allocates_nothing() {
    for (setup, _, y0) in PROBLEMS {
        let (mut it, f) = handle(setup);
        let y0 = row_vector(y0);
        let n = y0.len();
        let mut c = NativeFn::compile(&mut it, &f, n, &[], n).expect("compiled");
        let mut out = vec![0.0; n];
        let before = allocations();
        for k in 0..1000 {
            let _ = c.eval(0.01 * k as f64, &y0, &mut out);
        }
        assert_eq!(allocations(), before, "{setup:?} allocated");
        // The interpreter allocates at least y's column on every call.
        let before = allocations();
        let _ = interpreted(&mut it, &f, 0.5, &y0, &[]);
        assert!(allocations() > before);
    }
}

#[test]
fn matlab_function_handles_are_compiled() {
    // matlabFunction makes an ordinary anonymous function (element-wise).
    let c = check_calls(
        "syms t y\nf = matlabFunction(-2*y^3 + t*cos(y), 'Vars', [t y]);",
        &[0.5],
        &[],
    );
    assert!(!c.is_empty());
}

#[test]
fn extra_parameters_are_compiled_as_constants() {
    let c = check_calls(
        "f = @(t, y, w, z) [y(2); -w^2*y(1) - 2*z*y(2)];",
        &[0.1, 0.0],
        &[Value::Num(4.0), Value::Num(0.05)],
    );
    // w^2 is folded: one instruction fewer than a per-call power.
    assert!(c.len() <= 5, "{}", c.listing());
}

#[test]
fn constants_are_folded_and_pieces_of_y_cost_nothing() {
    // [y(2); -16*y(1)]: one multiplication; y(2) is read in place.
    let (mut it, f) = handle("f = @(t,y)[y(2); -16*y(1)];");
    let c = NativeFn::compile(&mut it, &f, 2, &[], 2).expect("compiled");
    assert_eq!(c.len(), 1, "{}", c.listing());
    // -M\K is computed once; per call only the product remains.
    let (mut it, f) = handle(
        "M = diag([1 2 3]); K = 100*[2 -1 0; -1 2 -1; 0 -1 1]; f = @(t,y)[y(4:6); -M\\K*y(1:3)];",
    );
    let c = NativeFn::compile(&mut it, &f, 6, &[], 6).expect("compiled");
    assert_eq!(c.len(), 1, "{}", c.listing());
}

/// Run `script` (which sets t and y) with and without compilation and
/// require identical t, y and printed output.
fn check_same_run(script: &str) {
    let run = || {
        let mut it = interp();
        if let Err(e) = run_source(&mut it, script) {
            panic!("{script:?} failed: {e:?}");
        }
        let get = |name: &str| {
            it.variable(name)
                .and_then(|v| v.to_f64_vec(name).ok())
                .unwrap_or_else(|| panic!("{script:?} sets {name}"))
        };
        (get("t"), get("y"))
    };
    let (t1, y1) = run();
    let (t2, y2) = {
        let _off = Interpreted::new();
        run()
    };
    assert!(same_bits(&t1, &t2), "t differs for {script:?}");
    assert!(same_bits(&y1, &y2), "y differs for {script:?}");
    let (out1, err1) = eval_to_string(script);
    let (out2, err2) = {
        let _off = Interpreted::new();
        eval_to_string(script)
    };
    assert_eq!((out1, err1), (out2, err2), "output of {script:?}");
}

#[test]
fn ode45_runs_are_identical_with_and_without_compilation() {
    for (setup, tspan, y0) in PROBLEMS {
        check_same_run(&format!(
            "{setup}\n[t, y] = ode45(f, {tspan}, {y0}, odeset('Stats', 'on'));"
        ));
    }
}

#[test]
fn other_solvers_and_options_are_identical_too() {
    let osc = "f = @(t,y)[y(2); -16*y(1)];\n";
    for call in [
        "[t, y] = ode23(f, [0 15], [0 6]);",
        "[t, y] = ode45(f, [0 15], [0 6], odeset('RelTol', 1e-10, 'AbsTol', 1e-12));",
        "[t, y] = ode45(f, 0:0.5:15, [0 6]);",
        "[t, y] = euler(f, [0 2], [0 6], 0.01);",
        "[t, y] = heun(f, [0 2], [0 6], 0.01);",
        "[t, y] = rk4(f, [0 2], [0 6], 0.01);",
        "[t, y] = euler_cromer(f, [0 2], [0 6], 0.01);",
        "[t, y] = ode45(f, [0 15], [0 6], odeset('Mass', [2 0; 0 1]));",
    ] {
        check_same_run(&format!("{osc}{call}"));
    }
    check_same_run(
        "f = @(t, y, w, z) [y(2); -w^2*y(1) - 2*z*y(2)];\n[t, y] = ode45(f, [0 10], [0.1 0], [], 4, 0.05);",
    );
}

#[test]
fn functions_outside_the_subset_fall_back_and_still_work() {
    let cases = [
        // A user function with a loop, directly and behind an anonymous
        // wrapper (straight-line ones compile: see the tests below).
        "function dy = osc(t, y)\n  dy = y;\n  for k = 1:1\n    dy = [y(2); -16*y(1)];\n  end\nend\nf = @osc;",
        "function dy = osc(t, y, k)\n  dy = [y(2); -k*y(1)]\nend\nk = 16; f = @(t,y) osc(t, y, k);",
        // Cells, effects, run-time subscripts, a per-call linear solve.
        "c = {16}; f = @(t,y) [y(2); -c{1}*y(1)];",
        "f = @(t,y) [y(2); -16*y(1) + 0*rand];",
        "f = @(t,y) [y(2); -16*y(min(2, 1 + floor(t)))];",
        "M = [1 0; 0 2]; f = @(t,y) M\\[y(2); -16*y(1)];",
        "f = @(t,y) [y(2); -16*y(1)] + 0*numel(num2str(t));",
    ];
    for setup in cases {
        let (mut it, f) = handle(setup);
        assert!(
            NativeFn::compile(&mut it, &f, 2, &[], 2).is_err(),
            "{setup:?} should not be compiled"
        );
        check_same_run(&format!("{setup}\n[t, y] = ode45(f, [0 2], [0 6]);"));
    }
    // A handle named by a string, and a legacy equation string.
    check_same_run(
        "function dy = osc(t, y)\n  dy = [y(2); -16*y(1)];\nend\n[t, y] = ode45('osc', [0 2], [0 6]);",
    );
    check_same_run("[t, y] = ode45('D2x + 16*x = 0', [0 2], [0 6]);");
}

#[test]
fn steps_aside_where_the_interpreter_goes_complex_and_agrees_again() {
    // sqrt of a negative is complex: the interpreter's own error, in both paths.
    for script in [
        "[t, y] = ode45(@(t,y) sqrt(y) - 2, [0 3], 1);",
        "[t, y] = ode45(@(t,y) (y - 2)^0.5, [0 1], 1);",
        "[t, y] = ode45(@(t,y) [y(2); -y(1)] + (t > 0.5 && NaN), [0 1], [0 1]);",
    ] {
        let on = eval_to_string(script);
        let off = {
            let _off = Interpreted::new();
            eval_to_string(script)
        };
        assert!(on.1.is_some(), "{script:?} should fail");
        assert_eq!(on, off, "{script:?}");
    }
    // A complex intermediate that comes back real: the step aside gives the
    // interpreter's number.
    check_same_run("[t, y] = ode45(@(t,y) -y + real(sqrt(-1 - t)^2) + 1 + t, [0 1], 1);");
}

#[test]
fn errors_read_exactly_as_from_the_interpreter() {
    for (script, part) in [
        ("ode45(@(t,y) y(3), [0 1], [1 2])", "Index exceeds"),
        (
            "ode45(@(t,y) [y; 1], [0 1], [1 2])",
            "returned 3 values for 2 equations",
        ),
        (
            "ode45(@(t,y) 1, [0 1], [0 6])",
            "returned 1 value for 2 equations",
        ),
        ("ode45(@(t) t, [0 1], 1)", "Too many input arguments"),
        (
            "ode45(@(t,y) [1 2] + [1 2 3], [0 1], 1)",
            "incompatible sizes",
        ),
        ("ode45(@(t,y) y(0), [0 1], 1)", "positive integers"),
        ("ode45(@(t,y) 'ab', [0 1], [1 1])", "real numeric vector"),
        ("ode45(@(t,y) [1 2; 3], [0 1], [1 1])", "not consistent"),
        (
            "ode45(@(t,y) undefined_thing(y), [0 1], 0)",
            "undefined_thing",
        ),
        (
            "ode45(@(t,y) sin(y, 2), [0 1], 0)",
            "Too many input arguments",
        ),
        ("ode45(@(t,y,p) y*p, [0 1], 0)", "'p'"),
        (
            "euler_cromer(@(t,y) y, [0 1], [1 2 3], 0.1)",
            "even number of values",
        ),
    ] {
        let on = eval_to_string(script);
        let off = {
            let _off = Interpreted::new();
            eval_to_string(script)
        };
        let err =
            on.1.clone()
                .unwrap_or_else(|| panic!("{script:?} should fail"));
        assert!(err.contains(part), "{script:?}: {err:?}, wanted {part:?}");
        assert_eq!(on, off, "{script:?}");
    }
}

/// Values where kernels disagree if they differ at all.
const AWKWARD: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    -0.5,
    1.5,
    -1.5,
    2.5,
    -2.5,
    3.0,
    -7.0,
    0.3,
    0.7,
    1e300,
    -1e-300,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
];

#[test]
fn element_kernels_agree_bit_for_bit_on_awkward_values() {
    let unary = [
        "-y",
        "~y",
        "sqrt(y)",
        "exp(y)",
        "log(y)",
        "log10(y)",
        "log2(y)",
        "sin(y)",
        "cos(y)",
        "tan(y)",
        "asin(y)",
        "acos(y)",
        "atan(y)",
        "sinh(y)",
        "cosh(y)",
        "tanh(y)",
        "floor(y)",
        "ceil(y)",
        "round(y)",
        "fix(y)",
        "abs(y)",
        "sign(y)",
        "heaviside(y)",
        "uminus(y)",
        "not(y)",
        "+y",
        "y.^2",
        "y.^3",
        "y.^-1",
        "y.^0",
        "y.^0.5",
        "y.^1.5",
        "y.^-0.5",
        "y.^70",
        "y.^Inf",
        "y.^-Inf",
        "y.^NaN",
        "power(y, 2)",
        "y.^1e20",
    ];
    for body in unary {
        let (mut it, f) = handle(&format!("f = @(t,y) {body};"));
        let n = AWKWARD.len();
        let mut c = NativeFn::compile(&mut it, &f, n, &[], n)
            .unwrap_or_else(|why| panic!("{body} not compiled: {why}"));
        // Whole vectors at once, and each value alone.
        let mut out = vec![0.0; n];
        if c.eval(0.0, AWKWARD, &mut out).is_ok() {
            let want = interpreted(&mut it, &f, 0.0, AWKWARD, &[]).expect("real");
            assert!(same_bits(&out, &want), "{body}: {out:?} vs {want:?}");
        }
        let (mut it, f) = handle(&format!("f = @(t,y) {body};"));
        let mut c = NativeFn::compile(&mut it, &f, 1, &[], 1).expect("compiled");
        for &x in AWKWARD {
            let mut out = [0.0];
            let want = interpreted(&mut it, &f, 0.0, &[x], &[]);
            match (c.eval(0.0, &[x], &mut out), want) {
                (Ok(()), Some(w)) => {
                    assert!(same_bits(&out, &w), "{body} at {x}: {out:?} vs {w:?}")
                }
                (Ok(()), None) => panic!("{body} at {x}: compiled {out:?}, interpreted not real"),
                // (-1e-300)^1.5 is complex but underflows to a real 0.
                (Err(_), Some(w)) => assert!(
                    body.contains('.') && x < 0.0,
                    "{body} at {x}: stepped aside, interpreted {w:?}"
                ),
                (Err(_), None) => {}
            }
        }
    }
    let binary = [
        "y(1) + y(2)",
        "y(1) - y(2)",
        "y(1) * y(2)",
        "y(1) / y(2)",
        "y(1) \\ y(2)",
        "y(1) ^ y(2)",
        "y(1) .^ y(2)",
        "y(1) == y(2)",
        "y(1) ~= y(2)",
        "y(1) < y(2)",
        "y(1) <= y(2)",
        "y(1) > y(2)",
        "y(1) >= y(2)",
        "y(1) & y(2)",
        "y(1) | y(2)",
        "y(1) && y(2)",
        "y(1) || y(2)",
        "atan2(y(1), y(2))",
        "hypot(y(1), y(2))",
        "mod(y(1), y(2))",
        "rem(y(1), y(2))",
        "max(y(1), y(2))",
        "min(y(1), y(2))",
        "power(y(1), y(2))",
        "times(y(1), y(2))",
        "ldivide(y(1), y(2))",
    ];
    for body in binary {
        let (mut it, f) = handle(&format!("f = @(t,y) [{body}; 0];"));
        let mut c = NativeFn::compile(&mut it, &f, 2, &[], 2)
            .unwrap_or_else(|why| panic!("{body} not compiled: {why}"));
        for &x in AWKWARD {
            for &z in AWKWARD {
                let mut out = [0.0; 2];
                let want = interpreted(&mut it, &f, 0.0, &[x, z], &[]);
                match (c.eval(0.0, &[x, z], &mut out), want) {
                    (Ok(()), Some(w)) => {
                        assert!(
                            same_bits(&out, &w),
                            "{body} at ({x}, {z}): {out:?} vs {w:?}"
                        )
                    }
                    (Ok(()), None) => {
                        panic!("{body} at ({x}, {z}): compiled {out:?}, interpreted not real")
                    }
                    // A negative base to a fractional power is complex in
                    // the interpreter, real again only when it underflows
                    // to 0 ((-1e-300)^1.5): stepping aside is still right.
                    (Err(_), Some(w)) => assert!(
                        (body.contains('^') || body.contains("power")) && x < 0.0,
                        "{body} at ({x}, {z}): stepped aside, interpreted {w:?}"
                    ),
                    (Err(_), None) => {}
                }
            }
        }
    }
}

#[test]
fn matrix_products_sum_in_the_interpreters_order() {
    // Zeros in y are skipped as ops::matmul skips them; Inf in a per-call
    // left matrix steps aside (the interpreter then sums another way).
    check_calls(
        "A = [1e16 1 -1e16; 0.1 0.2 0.3; -5 0 5]; f = @(t,y) A*y + [y'; y'; y']*y;",
        &[0.0, 1.0, 0.0],
        &[],
    );
    let (mut it, f) = handle("f = @(t,y) [y'; y'] * y;");
    let mut c = NativeFn::compile(&mut it, &f, 2, &[], 2).expect("compiled");
    let mut out = [0.0; 2];
    assert!(c.eval(0.0, &[f64::INFINITY, 0.0], &mut out).is_err());
}

/// Named functions with straight-line bodies, as the seeds write them:
/// setup (defining the functions and `f`), tspan, y0.
const USER_FUNCTIONS: &[(&str, &str, &str)] = &[
    // Seed 1 (its appendix 5): `[t,x] = ode45('F', [0,15], [0,6])`.
    (
        "function xp = F(t,x)\nxp = zeros(2,1);\nxp(1) = x(2);\nxp(2) = -16*x(1);\nend\nf = 'F';",
        "[0 15]",
        "[0 6]",
    ),
    // Seed 2 (lesson 11): ypms built element by element, then transposed.
    (
        "function ypms = ypms(t,y)\nypms(1) = y(2);\nypms(2) = cos(1*t) - y(1);\nypms = [ypms(1) ypms(2)]';\nend\nf = @ypms;",
        "[0 30]",
        "[0 0]",
    ),
    // Seed 3: the three masses in series, parameters in globals.
    (THREE_MASSES_GLOBAL, "[0 20]", "[0.1 0 0 0 0 0.1]"),
    // Parameters through an anonymous wrapper; locals; shape queries.
    (
        "function dy = masses(t, y, M, K)\n  n = numel(y)/2;\n  dy = [y(n+1:end); -(M\\K)*y(1:n)];\nend\nM = diag([1 2 3]); K = 100*[2 -1 0; -1 2 -1; 0 -1 1]; f = @(t,y) masses(t, y, M, K);",
        "[0 5]",
        "[0.1 0 0 0 0 0]",
    ),
    // The cart-pendulum: locals, a helper function called twice.
    (
        "function d = den(th, M, m)\n  d = M + m*sin(th)^2;\nend\nfunction dy = cart(t, y)\n  M = 2; m = 0.5; l = 0.8; g = 9.81;\n  s = sin(y(2)); c = cos(y(2));\n  dy = [y(3); y(4); m*s*(l*y(4)^2 + g*c)/den(y(2), M, m); (-m*l*y(4)^2*c*s - (M + m)*g*s)/(l*den(y(2), M, m))];\nend\nf = @cart;",
        "[0 10]",
        "[0 0.5 0 0]",
    ),
    // if / elseif / else on scalars (a stiffening spring, a force switched
    // on), and a final return.
    (
        "function dy = stop(t, y)\n  if y(1) > 0.5\n    k = 40;\n  elseif y(1) < -0.5\n    k = 30;\n  else\n    k = 16;\n  end\n  F = 0;\n  if t > 2, F = 1; end\n  dy = [y(2); F - k*y(1) - 0.1*y(2)];\n  return\nend\nf = @stop;",
        "[0 10]",
        "[1 0]",
    ),
    // Growing by `end + 1`; a function called through a captured handle.
    (
        "function dy = grow(t, y)\n  dy = y(2);\n  dy(end+1, 1) = -16*y(1);\nend\ng = @grow; f = @(t,y) g(t, y) + 0;",
        "[0 5]",
        "[0 6]",
    ),
];

/// Seed 3's `FreeResponse` for the three masses in series.
const THREE_MASSES_GLOBAL: &str = "global m1 m2 m3 k1 k2 k3 c1 c2 c3\nm1 = 100; m2 = 100; m3 = 100; k1 = 4000; k2 = 2000; k3 = 1000; c1 = 5; c2 = 10; c3 = 15;\nf = @FreeResponse;\nfunction dx = FreeResponse(t,x)\nglobal m1 m2 m3 k1 k2 k3 c1 c2 c3\ndx = zeros(6,1);\ndx(1) = x(4);\ndx(2) = x(5);\ndx(3) = x(6);\ndx(4) = (-(c1+c2)*x(4)-(k1+k2)*x(1)+c2*x(5)+k2*x(2))/m1;\ndx(5) = (c2*x(4)+k2*x(1)-(c2+c3)*x(5)-(k2+k3)*x(2)+c3*x(6)+k3*x(3))/m2;\ndx(6) = (c3*x(5)+k3*x(2)-c3*x(6)-k3*x(3))/m3;\nend";

#[test]
fn straight_line_user_functions_compile_and_agree_call_by_call() {
    for (setup, _, y0) in USER_FUNCTIONS {
        let c = check_calls(setup, &row_vector(y0), &[]);
        assert!(!c.reads_globals() || setup.contains("global"), "{setup:?}");
    }
    // The seed's globals are constants of the code, and it says so.
    let (mut it, f) = handle(THREE_MASSES_GLOBAL);
    let c = NativeFn::compile(&mut it, &f, 6, &[], 6).expect("compiled");
    assert!(c.reads_globals());
    // zeros(2,1) then xp(1) = ..., xp(2) = ...: one multiplication.
    let (mut it, f) = handle(USER_FUNCTIONS[0].0);
    let c = NativeFn::compile(&mut it, &f, 2, &[], 2).expect("compiled");
    assert_eq!(c.len(), 1, "{}", c.listing());
}

#[test]
fn ode45_runs_with_user_functions_are_identical_with_and_without_compilation() {
    for (setup, tspan, y0) in USER_FUNCTIONS {
        check_same_run(&format!(
            "{setup}\n[t, y] = ode45(f, {tspan}, {y0}, odeset('Stats', 'on'));"
        ));
    }
    // The seed's own call, by name; other solvers; a user function with
    // extra parameters in MATLAB's older form.
    let (osc, _, _) = USER_FUNCTIONS[0];
    for call in [
        "[t, y] = ode45('F', [0 15], [0 6]);",
        "[t, y] = ode23(@F, [0 15], [0 6]);",
        "[t, y] = ode15s(@F, [0 15], [0 6]);",
        "[t, y] = rk4('F', [0 2], [0 6], 0.01);",
    ] {
        check_same_run(&format!("{osc}\n{call}"));
    }
    check_same_run(
        "function dY = f(t, Y, omega0, p)\n  y = Y(1); v = Y(2);\n  dY = [v; -omega0^2*y - 2*p*v];\nend\n[t, y] = ode45(@f, [0 10], [0.1 0], [], 4, 0.05);",
    );
}

#[test]
fn user_functions_outside_the_subset_fall_back_and_still_work() {
    let osc = "dy = [y(2); -16*y(1)];";
    let cases = [
        // A loop, a display, a global written, a switch, deleting elements,
        // a variable read before it is set, nargin, an output left unset on
        // one branch (never at these times), a field assignment, several
        // outputs of a call.
        format!("function dy = g(t, y)\n  for k = 1:1\n    {osc}\n  end\nend"),
        format!(
            "function dy = g(t, y)\n  {}\nend",
            osc.trim_end_matches(';')
        ),
        format!("global k\nk = 16;\nfunction dy = g(t, y)\n  global k\n  k = 16;\n  {osc}\nend"),
        format!("function dy = g(t, y)\n  switch 1\n    case 1\n      {osc}\n  end\nend"),
        format!("function dy = g(t, y)\n  {osc}\n  dy(3) = 1;\n  dy(3) = [];\nend"),
        // (pi is the function until the variable pi is assigned.)
        "function dy = g(t, y)\n  dy = [y(2); -16*y(1)] + 0*pi;\n  pi = 3;\nend".to_string(),
        format!("function dy = g(t, y)\n  {osc}\n  if nargin > 5, dy = 0; end\nend"),
        "function dy = g(t, y)\n  if t < 100, dy = [y(2); -16*y(1)]; end\nend".to_string(),
        format!("function dy = g(t, y)\n  s.a = 1;\n  {osc}\nend"),
        format!("function dy = g(t, y)\n  [r, c] = size(y);\n  {osc}\nend"),
    ];
    for body in &cases {
        let setup = format!("{body}\nf = @g;");
        let (mut it, f) = handle(&setup);
        assert!(
            NativeFn::compile(&mut it, &f, 2, &[], 2).is_err(),
            "{setup:?} should not be compiled"
        );
        check_same_run(&format!("{setup}\n[t, y] = ode45(f, [0 2], [0 6]);"));
    }
}

#[test]
fn a_global_an_event_function_may_change_keeps_the_function_interpreted() {
    // The event function doubles k at every call: the right-hand side must
    // read it afresh each time, so it is not compiled with k's value.
    let script = "global k\nk = 1;\nfunction dy = g(t, y)\n  global k\n  dy = [y(2); -min(k, 16)*y(1)];\nend\nfunction [v, term, dir] = ev(t, y)\n  global k\n  k = 2*k;\n  v = y(1) - 10; term = 0; dir = 0;\nend\n[t, y] = ode45(@g, [0 2], [0 6], odeset('Events', @ev));";
    check_same_run(script);
    // Without the event function the same right-hand side compiles.
    check_same_run(
        "global k\nk = 16;\nfunction dy = g(t, y)\n  global k\n  dy = [y(2); -k*y(1)];\nend\n[t, y] = ode45(@g, [0 2], [0 6]);",
    );
}

#[test]
fn user_function_errors_read_exactly_as_from_the_interpreter() {
    for (script, part) in [
        (
            "function dy = g(t, y)\n  if t > 100, dy = y; end\nend\node45(@g, [0 1], [1 2])",
            "not assigned",
        ),
        (
            "function dy = g(t, y)\n  dy = zeros(2, 1);\n  dy(3, 2) = y(1);\nend\node45(@g, [0 1], [1 2])",
            "returned 6 values for 2 equations",
        ),
        (
            "function dy = g(t, y)\n  dy = y(3);\nend\node45(@g, [0 1], [1 2])",
            "Index exceeds",
        ),
        (
            "function dy = g(t, y)\n  dy = [y(2); -y(1)];\nend\node45(@(t,y) g(t, y, 1), [0 1], [1 2])",
            "Too many input arguments",
        ),
    ] {
        let on = eval_to_string(script);
        let off = {
            let _off = Interpreted::new();
            eval_to_string(script)
        };
        let err =
            on.1.clone()
                .unwrap_or_else(|| panic!("{script:?} should fail"));
        assert!(err.contains(part), "{script:?}: {err:?}, wanted {part:?}");
        assert_eq!(on, off, "{script:?}");
    }
}

/// Products with a constant left matrix (`Instr::MatMulConst`) skip and
/// sum exactly as the interpreter's `ops::matmul` does: zeros, negative
/// zeros and infinities in the right matrix, several right columns, and
/// and an inner dimension past the gathered column (17 > 16), which
/// keeps the general product.
#[test]
fn constant_matrix_products_match_the_interpreter_on_zeros_and_infinities() {
    let setups = [
        "A = [0.1 -0.2 0.7; 0 3 -1; 1e300 1 1e-300]; f = @(t,y) A*[y(1); 0; y(2)] + [0; 0; y(3)];",
        "A = [0.1 0.2 0.3; 1/3 1/7 1/9; 1e16 1 -1e16]; f = @(t,y) A*y;",
        "function d = g(t, y, A)\n  P = A*[y(1) y(2); y(3) 0; -y(1) y(2)];\n  d = [P(1,1); P(2,2); P(1,2) + P(2,1)];\nend\nA = [1 2 3; -4 5 -6]; f = @(t,y) g(t, y, A);",
        "A = reshape(1:51, 3, 17) - 20; f = @(t,y) A*[y; y; y; y; y; y(1:2)];",
    ];
    let states: [&[f64]; 6] = [
        &[0.0, 0.0, 0.0],
        &[-0.0, 1.0, -0.0],
        &[f64::INFINITY, 0.0, 1.0],
        &[1.0, f64::NEG_INFINITY, 0.0],
        &[1e308, 1e308, -1e308],
        &[0.25, -3.5, 7.0],
    ];
    for setup in setups {
        let (mut it, f) = handle(setup);
        let mut c = NativeFn::compile(&mut it, &f, 3, &[], 3)
            .unwrap_or_else(|why| panic!("{setup:?} was not compiled: {why}"));
        let wide = setup.contains("17");
        assert_eq!(
            c.listing().contains("MatMulConst"),
            !wide,
            "{}",
            c.listing()
        );
        let mut out = [0.0; 3];
        for y in states {
            let want = interpreted(&mut it, &f, 0.0, y, &[]).expect("interpreted");
            match c.eval(0.0, y, &mut out) {
                Ok(()) => assert!(
                    same_bits(&out, &want),
                    "{setup:?} at {y:?}: compiled {out:?}, interpreted {want:?}"
                ),
                Err(_) => panic!("{setup:?} at {y:?}: stepped aside"),
            }
        }
    }
}
