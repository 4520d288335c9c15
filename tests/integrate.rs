//! `ode45`, `ode23`, `deval`, `odeset`/`odeget` and the fixed-step
//! teaching solvers, run through the language. Expected numbers come from
//! exact solutions (noted at each test), from MATLAB's own printout for
//! `ode45(@(t,x) -2*x+t, [0 10], 0)` (57 rows, 15 mesh points, 14/2/97),
//! or from the method's recurrence computed here by hand.

#[path = "support/session_check.rs"]
mod session_check;
use odelab::session::eval_to_string;
use session_check::{check, check_error};

/// Run `src`, which must not fail, and read every number it prints.
fn numbers(src: &str) -> Vec<f64> {
    let (out, err) = eval_to_string(src);
    assert_eq!(err, None, "unexpected error for {src:?}");
    out.split_whitespace()
        .map(|w| {
            w.parse()
                .unwrap_or_else(|_| panic!("not a number: {w:?} in {out:?}"))
        })
        .collect()
}

/// The seed oscillator x'' + 16 x = 0, x(0) = 0, x'(0) = 6: x = 1.5 sin 4t.
const OSCILLATOR: &str = "[t, y] = ode45(@(t,y)[y(2); -16*y(1)], [0 15], [0 6]);";

#[test]
fn seed_oscillator_matches_the_exact_solution() {
    let v = numbers(&format!(
        "{OSCILLATOR}\nfprintf('%d %d %.17g %.17g\\n', size(y, 1), size(y, 2), max(abs(y(:,1) - 1.5*sin(4*t))), max(abs(y(:,2) - 6*cos(4*t))))"
    ));
    let (rows, cols, err_x, err_v) = (v[0], v[1], v[2], v[3]);
    assert_eq!(cols, 2.0);
    // Refine 4: four output points per step plus t0.
    assert_eq!((rows - 1.0) % 4.0, 0.0);
    // RelTol 1e-3 per step over 60 oscillation radians: the global error is
    // of the order of 1e-2 relative to the amplitude (MATLAB's is alike),
    // far from an unconverged answer.
    assert!(err_x < 1.5 * 1e-2, "x error {err_x}");
    assert!(err_v < 6.0 * 1e-2, "x' error {err_v}");
    // t is a column starting at t0 and ending at tf exactly.
    check(
        &format!("{OSCILLATOR}\nfprintf('%d %g %g\\n', size(t, 2), t(1), t(end))"),
        "1 0 15\n",
    );
}

#[test]
fn matlab_480688_rows_mesh_and_stats() {
    check(
        "[t, x] = ode45(@(t,x) -2*x+t, [0 10], 0, odeset('Stats', 'on'));\nfprintf('%d %d\\n', numel(t), size(x, 2))",
        "14 successful steps\n2 failed attempts\n97 function evaluations\n57 1\n",
    );
    check(
        "sol = ode45(@(t,x) -2*x+t, [0 10], 0);\nfprintf('%d %d %d %d %d %s\\n', numel(sol.x), size(sol.y, 2), sol.stats.nsteps, sol.stats.nfailed, sol.stats.nfevals, sol.solver)",
        "15 15 14 2 97 ode45\n",
    );
    // Stats off (the default) prints nothing.
    check("[t, x] = ode45(@(t,x) -2*x+t, [0 10], 0);", "");
    check(
        "[t, x] = ode45(@(t,x) -2*x+t, [0 10], 0, odeset('Stats', 'off'));",
        "",
    );
}

#[test]
fn a_long_tspan_gives_exactly_those_rows() {
    // x' = -2x + t, x(0) = 0: x = t/2 - 1/4 + exp(-2t)/4.
    let v = numbers(
        "ts = 0:0.25:10;\n[t, x] = ode45(@(t,x) -2*x+t, ts, 0);\nfprintf('%d %d %.17g\\n', numel(t), isequal(t, ts'), max(abs(x - (t/2 - 1/4 + exp(-2*t)/4))))",
    );
    assert_eq!(v[0], 41.0);
    assert_eq!(v[1], 1.0);
    assert!(v[2] < 1e-3, "error {}", v[2]);
    // Backward in time, too.
    check(
        "[t, x] = ode45(@(t,x) -x, [1 0.5 0], 1);\nfprintf('%g ', t); fprintf('\\n')",
        "1 0.5 0 \n",
    );
}

#[test]
fn events_stop_a_falling_ball_at_the_ground() {
    // y'' = -9.81 from 10 m at rest: the ground at t = sqrt(2*10/9.81).
    let prog = "function [value, isterminal, direction] = ground(t, y)\n  value = y(1); isterminal = 1; direction = -1;\nend\n";
    let v = numbers(&format!(
        "{prog}opts = odeset('Events', @ground);\n[t, y, te, ye, ie] = ode45(@(t,y)[y(2); -9.81], [0 5], [10 0], opts);\nfprintf('%.17g %.17g %.17g %d %d %.17g\\n', te, ye(1), ye(2), ie, numel(te), t(end))"
    ));
    let exact = (2.0 * 10.0 / 9.81f64).sqrt();
    assert!((v[0] - exact).abs() < 1e-9, "te = {}", v[0]);
    assert!(v[1].abs() < 1e-9, "height at the event {}", v[1]);
    assert!((v[2] + 9.81 * exact).abs() < 1e-6, "speed {}", v[2]);
    assert_eq!((v[3], v[4]), (1.0, 1.0));
    assert_eq!(v[5], v[0], "a terminal event ends the output");
    // The struct form carries xe, ye (one column per event) and ie.
    let v = numbers(&format!(
        "{prog}sol = ode45(@(t,y)[y(2); -9.81], [0 5], [10 0], odeset('Events', @ground));\nfprintf('%.17g %d %d %d\\n', sol.xe, size(sol.ye, 1), size(sol.ye, 2), sol.ie)"
    ));
    assert!((v[0] - exact).abs() < 1e-9);
    assert_eq!(&v[1..], &[2.0, 1.0, 1.0]);
}

#[test]
fn non_terminal_events_are_all_reported_one_based() {
    // x = sin t crosses zero at pi, 2 pi, 3 pi; the second function,
    // x - 2, never does. Only the first is listed: ie = 1 each time.
    let prog = "function [v, term, dir] = ev(t, y)\n  v = [y(1); y(1) - 2]; term = [0; 0]; dir = [0; 0];\nend\n";
    let v = numbers(&format!(
        "{prog}[t, y, te, ye, ie] = ode45(@(t,y)[y(2); -y(1)], [0.5 10], [sin(0.5) cos(0.5)], odeset('Events', @ev, 'RelTol', 1e-8, 'AbsTol', 1e-10));\nfprintf('%.10f %d\\n', [te ie]')"
    ));
    assert_eq!(v.len(), 6);
    for (k, pair) in v.chunks(2).enumerate() {
        let want = std::f64::consts::PI * (k + 1) as f64;
        assert!((pair[0] - want).abs() < 1e-6, "event {k}: {}", pair[0]);
        assert_eq!(pair[1], 1.0);
    }
}

#[test]
fn odeset_and_odeget_round_trip() {
    check(
        "o = odeset('RelTol', 1e-6, 'AbsTol', [1e-8 1e-9]);\nfprintf('%g %g %g\\n', odeget(o, 'RelTol'), odeget(o, 'AbsTol'))",
        "1e-06 1e-08 1e-09\n",
    );
    // Names in any case and by unambiguous prefix; unset gives [] or the default.
    check(
        "o = odeset('reltol', 1e-4, 'maxst', 0.5, 'stats', 'on');\nfprintf('%g %g %s %d %g\\n', o.RelTol, odeget(o, 'MaxStep'), odeget(o, 'Stats'), isempty(odeget(o, 'InitialStep')), odeget(o, 'InitialStep', 7))",
        "0.0001 0.5 on 1 7\n",
    );
    // odeset(old, ...) updates; odeset(old, new) merges.
    check(
        "o = odeset('RelTol', 1e-6, 'AbsTol', 1e-9);\np = odeset(o, 'RelTol', 1e-3);\nq = odeset(o, odeset('Refine', 8));\nfprintf('%g %g %g %g\\n', p.RelTol, p.AbsTol, q.RelTol, q.Refine)",
        "0.001 1e-09 1e-06 8\n",
    );
    // Every MATLAB name is a field; Jacobian is stored.
    check(
        "o = odeset('Jacobian', [0 1; -16 0], 'OutputFcn', @disp);\nfprintf('%d %d %d\\n', isfield(o, 'NormControl'), isequal(o.Jacobian, [0 1; -16 0]), isa(o.OutputFcn, 'function_handle'))",
        "1 1 1\n",
    );
    check_error("odeset('Foo', 1)", "unknown option 'Foo'");
    check_error("odeset('M', 1)", "ambiguous");
    check_error("odeset('RelTol')", "name-value pairs");
    check_error("odeset('Stats', 'maybe')", "'on' or 'off'");
    check_error("odeset('RelTol', 'x')", "RelTol");
    check_error("odeget(odeset(), 'Bogus')", "unknown option 'Bogus'");
    check_error("odeget(3, 'RelTol')", "options struct");
}

#[test]
fn options_reach_the_integrator() {
    // Tighter tolerances: far more accurate on the oscillator.
    let v = numbers(
        "[t, y] = ode45(@(t,y)[y(2); -16*y(1)], [0 15], [0 6], odeset('RelTol', 1e-8, 'AbsTol', 1e-10));\nfprintf('%.17g\\n', max(abs(y(:,1) - 1.5*sin(4*t))))",
    );
    assert!(v[0] < 1e-6, "error {}", v[0]);
    // Refine 1: one row per step; MaxStep bounds every step.
    check(
        "sol = ode45(@(t,x) -2*x+t, [0 10], 0);\n[t, x] = ode45(@(t,x) -2*x+t, [0 10], 0, odeset('Refine', 1));\nfprintf('%d\\n', isequal(t', sol.x))",
        "1\n",
    );
    check(
        "sol = ode45(@(t,x) -x, [0 10], 1, odeset('MaxStep', 0.25));\nfprintf('%d\\n', max(diff(sol.x)) <= 0.25 * 1.1)",
        "1\n",
    );
    // A constant mass matrix: 2 x' = -x gives x = exp(-t/2).
    let v = numbers(
        "[t, x] = ode45(@(t,x) -x, [0 2], 1, odeset('Mass', 2, 'RelTol', 1e-8));\nfprintf('%.17g\\n', x(end))",
    );
    assert!((v[0] - (-1.0f64).exp()).abs() < 1e-7);
    // NormControl on still integrates accurately.
    let v = numbers(
        "[t, y] = ode45(@(t,y)[y(2); -16*y(1)], [0 1], [0 6], odeset('NormControl', 'on', 'RelTol', 1e-6));\nfprintf('%.17g\\n', abs(y(end,1) - 1.5*sin(4)))",
    );
    assert!(v[0] < 1e-4);
}

#[test]
fn deval_evaluates_the_continuous_solution() {
    // x' = -2x + t, x(0) = 0: x = t/2 - 1/4 + exp(-2t)/4.
    let v = numbers(
        "sol = ode45(@(t,x) -2*x+t, [0 10], 0, odeset('RelTol', 1e-6, 'AbsTol', 1e-9));\nts = linspace(0, 10, 37);\nx = deval(sol, ts);\nfprintf('%d %d %.17g %d\\n', size(x, 1), size(x, 2), max(abs(x - (ts/2 - 1/4 + exp(-2*ts)/4))), isequal(deval(ts, sol), x))",
    );
    assert_eq!(&v[..2], &[1.0, 37.0]);
    assert!(v[2] < 1e-5, "deval error {}", v[2]);
    assert_eq!(v[3], 1.0);
    // At mesh points deval gives the mesh values; rows per component; idx.
    check(
        "sol = ode45(@(t,y)[y(2); -16*y(1)], [0 1], [0 6]);\ny = deval(sol, sol.x);\nfprintf('%d %d %d\\n', isequal(y, sol.y), size(deval(sol, [0.1 0.2 0.3]), 1), isequal(deval(sol, [0.1 0.2], 2), deval(sol, [0.1 0.2])(2, :)))",
        "1 2 1\n",
    );
    // ode23 solutions too.
    let v = numbers(
        "sol = ode23(@(t,x) -x, [0 1], 1, odeset('RelTol', 1e-6));\nfprintf('%.17g\\n', abs(deval(sol, 0.5) - exp(-0.5)))",
    );
    assert!(v[0] < 1e-5);
    check_error(
        "sol = ode45(@(t,x) -x, [0 1], 1); deval(sol, 2)",
        "outside the interval",
    );
    check_error(
        "sol = euler(@(t,x) -x, [0 1], 1, 0.1); deval(sol, 0.5)",
        "no continuous extension",
    );
    check_error("deval(struct('a', 1), 0.5)", "no field 'solver'");
    check_error(
        "sol = ode45(@(t,x) -x, [0 1], 1); sol.x(end) = []; deval(sol, 0.5)",
        "inconsistent",
    );
    check_error("deval(1, 2)", "deval(sol, t)");
}

#[test]
fn legacy_equation_strings_give_the_same_numbers_as_handles() {
    check(
        &format!("{OSCILLATOR}\n[t2, y2] = ode45('D2x + 16*x = 0', [0 15], [0 6]);\nfprintf('%d %d\\n', isequal(t, t2), isequal(y, y2))"),
        "1 1\n",
    );
    // A forced, damped equation with t in it, and a nonlinear one.
    check(
        "[t, y] = ode45(@(t,y)[y(2); cos(2*t) - 0.5*y(2) - 4*y(1)], [0 5], [1 0]);\n[t2, y2] = ode45('D2x + 0.5*Dx + 4*x = cos(2*t)', [0 5], [1 0]);\nfprintf('%d\\n', max(abs(y(:) - y2(:))) < 1e-12 && isequal(t, t2))",
        "1\n",
    );
    check(
        "[t, y] = ode45(@(t,y)[y(2); -sin(y(1))], [0 3], [1 0]);\n[t2, y2] = ode45('D2x + sin(x) = 0', [0 3], [1 0]);\nfprintf('%d\\n', max(abs(y(:) - y2(:))) < 1e-12)",
        "1\n",
    );
    // A first-order equation, and a fixed-step solver with a string.
    check(
        "[t, y] = euler('Dy = t + y', [0 1], 1, 0.1);\n[t2, y2] = euler(@(t,y) t + y, [0 1], 1, 0.1);\nfprintf('%d\\n', max(abs(y - y2)) < 1e-14)",
        "1\n",
    );
    // MATLAB's older form: extra arguments after opts go to f (a seed's
    // damped oscillator, ode45(@f, [0,10], [y0,v0], [], omega0, p)).
    check(
        "function dYdt = f(t, Y, omega0, p)\n  dYdt = [Y(2); -omega0^2*Y(1) - 2*p*Y(2)];\nend\n[t, Y] = ode45(@f, [0, 10], [0.1, 0], [], 4, 0.05);\n[t2, Y2] = ode45(@(t,Y) [Y(2); -16*Y(1) - 0.1*Y(2)], [0, 10], [0.1, 0]);\nfprintf('%d\\n', isequal(Y, Y2))",
        "1\n",
    );
    check_error(
        "ode45('D2x + x = 0', [0 1], [0 1], [], 3)",
        "extra parameters",
    );
    // matlabFunction handles are ordinary handles.
    check(
        "syms t y\nf = matlabFunction(-2*y + t, 'Vars', [t y]);\n[t1, x1] = ode45(f, [0 10], 0);\n[t2, x2] = ode45(@(t,x) -2*x+t, [0 10], 0);\nfprintf('%d\\n', max(abs(x1 - x2)) < 1e-12)",
        "1\n",
    );
    check_error(
        "ode45('D2x + 16*x = 0', [0 1], 0)",
        "order 2, so y0 needs 2 values",
    );
    check_error("ode45('D2x + k*x = 0', [0 1], [0 1])", "uses 'k'");
    check_error("ode45('x(0) = 1', [0 1], 1)", "no derivative");
    check_error(
        "ode45('sin(D2x) + x = 0', [0 1], [0 1])",
        "highest derivative",
    );
}

#[test]
fn euler_follows_its_recurrence() {
    // y' = t + y, y(0) = 1, h = 0.1: y(n+1) = y(n) + h (t(n) + y(n)).
    let v =
        numbers("[t, y] = euler(@(t,y) t + y, [0 1], 1, 0.1);\nfprintf('%.17g %.17g\\n', [t y]')");
    assert_eq!(v.len(), 22);
    // The grid is t(k) = k h (computed from k, so rounding does not
    // accumulate) and each step is t(k+1) - t(k): the recurrence with that
    // step is reproduced exactly, the one with a constant 0.1 to rounding.
    let (mut y, mut y_const) = (1.0f64, 1.0f64);
    for (k, pair) in v.chunks(2).enumerate() {
        let t = k as f64 * 0.1;
        assert_eq!(pair[0], t, "t({k})");
        assert_eq!(pair[1], y, "y({k})");
        assert!((pair[1] - y_const).abs() < 1e-14, "y({k})");
        let h = (k + 1) as f64 * 0.1 - t;
        y += h * (t + y);
        y_const += 0.1 * (t + y_const);
    }
    // Exact 2e^t - t - 1 = 3.43656 at t = 1; the recurrence above ends at
    // 3.18748 (error 0.249), Heun's and RK4's far closer, in that order.
    let v = numbers(
        "e = 2*exp(1) - 2;\n[~, a] = euler(@(t,y) t + y, [0 1], 1, 0.1);\n[~, b] = heun(@(t,y) t + y, [0 1], 1, 0.1);\n[~, c] = rk4(@(t,y) t + y, [0 1], 1, 0.1);\nfprintf('%.17g %.17g %.17g\\n', abs(a(end) - e), abs(b(end) - e), abs(c(end) - e))",
    );
    assert!((0.248..0.25).contains(&v[0]), "Euler error {}", v[0]);
    assert!(v[1] < 1e-2 && v[1] > 1e-4, "Heun error {}", v[1]);
    assert!(v[2] < 1e-5, "RK4 error {}", v[2]);
    // Systems: rows per time, a column per component; a shortened last step.
    check(
        "[t, y] = rk4(@(t,y)[y(2); -16*y(1)], [0 1.05], [0 6], 0.1);\nfprintf('%d %d %.2f %.2f\\n', size(y, 1), size(y, 2), t(end), t(end) - t(end-1))",
        "12 2 1.05 0.05\n",
    );
    check(
        "sol = heun(@(t,y) -y, [0 1], 1, 0.5);\nfprintf('%s %d %g\\n', sol.solver, numel(sol.x), sol.y(end))",
        // Heun on y' = -y: each step multiplies by 1 - h + h^2/2 = 0.625.
        "heun 3 0.390625\n",
    );
}

#[test]
fn bad_calls_give_clear_errors() {
    // Budgets, not memory exhausted: a Refine of a billion, and a MaxStep
    // that would take 10^12 steps (the answer alone would be 8 TB).
    check_error(
        "ode45(@(t,y) -y, [0 1], 1, odeset('Refine', 1e9))",
        "Refine must be at most 100000",
    );
    check_error(
        "ode45(@(t,y) -y, [0 1], 1, odeset('MaxStep', 1e-12))",
        "more than 20000000 values",
    );
    check_error(
        "ode45(@(t,y) 1, [0 1], [0 6])",
        "ode45: f returned 1 value for 2 equations",
    );
    check_error(
        "ode23(@(t,y) [1; 2; 3], [0 1], 0)",
        "ode23: f returned 3 values for 1 equation",
    );
    check_error("ode45(@(t,y) 'ab', [0 1], [1 1])", "real numeric vector");
    check_error("ode45(@(t,y) y, 1, 0)", "at least two elements");
    check_error(
        "ode45(@(t,y) y, [0 2 1], 0)",
        "strictly increasing or strictly decreasing",
    );
    check_error("ode45(@(t,y) y, [1 1], 0)", "must be different");
    check_error(
        "ode45(@(t,y) y, [0 1], [1 2; 3 4])",
        "y0 must be a real vector",
    );
    check_error("ode45(@(t,y) y, [0 1], [])", "empty");
    check_error("ode45(3, [0 1], 1)", "f must be a function handle");
    check_error("ode45(@(t,y) y, [0 1], 1, 5)", "struct from odeset");
    check_error(
        "ode45(@(t,y) -y, [0 1], 1, odeset('RelTol', 0))",
        "RelTol must be a positive scalar",
    );
    // MATLAB takes |MaxStep| and refuses zero; NaN is refused too.
    for h in ["0", "NaN"] {
        for name in ["MaxStep", "InitialStep"] {
            check_error(
                &format!("ode45(@(t,y) -y, [0 1], 1, odeset('{name}', {h}))"),
                &format!("{name} must be greater than zero"),
            );
        }
    }
    check_error(
        "ode45(@(t,y) -y, [0 1], 1, odeset('Mass', eye(2)))",
        "mass matrix must be 1-by-1",
    );
    check_error(
        "ode45(@(t,y) -y, [0 1], 1, odeset('NonNegative', 1))",
        "NonNegative",
    );
    check_error(
        "euler(@(t,y) -y, [0 1], 1, 0)",
        "step size h must be positive",
    );
    check_error(
        "euler(@(t,y) -y, [0 0.5 1], 1, 0.1)",
        "fixed-step method takes tspan",
    );
    // Errors raised inside f (or the event function) are the user's own.
    check_error(
        "ode45(@(t,y) error('my:id', 'boom at t = %g', t), [0 1], 0)",
        "boom at t = 0",
    );
    check_error(
        "ode45(@(t,y) undefined_thing(y), [0 1], 0)",
        "undefined_thing",
    );
    check_error(
        "function [v, a, b] = ev(t, y)\n  v = y; a = 1; b = 0;\n  if t > 0.5\n    error('late event');\n  end\nend\node45(@(t,y) 1, [0 1], 0, odeset('Events', @ev))",
        "late event",
    );
    check_error(
        "ode45(@(t,y) 1, [0 1], 0, odeset('Events', @(t,y) y))",
        "[value, isterminal, direction]",
    );
    // A solution that blows up warns and returns what it computed.
    check(
        "[t, y] = ode45(@(t,y) y^2, [0 2], 1);\nfprintf('%d\\n', t(end) < 1.001 && t(end) > 0.99)",
        "1\n",
    );
}

#[test]
fn euler_cromer_takes_its_two_half_steps_exactly() {
    // x'' = -16 x, x(0) = 0, v(0) = 6, h = 0.1: first v moves with the old
    // x, then x moves with the new v.
    let v = numbers(
        "[t, y] = euler_cromer(@(t,y)[y(2); -16*y(1)], [0 0.2], [0 6], 0.1);\nfprintf('%.17g %.17g %.17g\\n', [t y]')",
    );
    let (h, mut x, mut u) = (0.1f64, 0.0f64, 6.0f64);
    assert_eq!(&v[..3], &[0.0, 0.0, 6.0]);
    for (k, row) in v[3..].chunks(3).enumerate() {
        u += h * (-16.0 * x);
        x += h * u;
        assert_eq!(row, &[(k + 1) as f64 * 0.1, x, u], "step {}", k + 1);
    }
    assert_eq!(v.len(), 9);
    // By hand: v1 = 6, x1 = 0.6; v2 = 6 - 0.96 = 5.04, x2 = 0.6 + 0.504.
    assert!((v[4] - 0.6).abs() < 1e-15 && v[5] == 6.0);
    assert!((v[7] - 1.104).abs() < 1e-15 && (v[8] - 5.04).abs() < 1e-15);
    // The same method under its other name; two evaluations per step.
    check(
        "[t, y] = euler_cromer(@(t,y)[y(2); -16*y(1)], [0 1], [0 6], 0.1);\n[t2, y2] = symplectic_euler(@(t,y)[y(2); -16*y(1)], [0 1], [0 6], 0.1);\nsol = euler_cromer(@(t,y)[y(2); -16*y(1)], [0 1], [0 6], 0.1);\nfprintf('%d %s %d %d\\n', isequal(y, y2), sol.solver, sol.stats.nsteps, sol.stats.nfevals)",
        "1 euler_cromer 10 20\n",
    );
    // A legacy second-order equation string is [x; x'] too.
    check(
        "[t, y] = euler_cromer('D2x + 16*x = 0', [0 1], [0 6], 0.1);\n[t2, y2] = euler_cromer(@(t,y)[y(2); -16*y(1)], [0 1], [0 6], 0.1);\nfprintf('%d\\n', max(abs(y(:) - y2(:))) < 1e-14)",
        "1\n",
    );
    check_error(
        "euler_cromer(@(t,y) -y, [0 1], [1 2 3], 0.1)",
        "euler_cromer: y0 must hold positions then velocities",
    );
    check_error(
        "sol = euler_cromer(@(t,y) [y(2); -y(1)], [0 1], [1 0], 0.1); deval(sol, 0.5)",
        "no continuous extension",
    );
}

#[test]
fn euler_cromer_keeps_the_oscillator_energy_bounded_where_euler_grows_it() {
    // E = v^2/2 + 8 x^2 for x'' = -16 x; 10^4 steps of h = 0.01 (about 64
    // periods). Semi-implicit Euler conserves a nearby quadratic form, so
    // E stays within O(h) of E0 = 18; forward Euler multiplies it by
    // 1 + h^2 16 per step, e^16 in all.
    let v = numbers(
        "f = @(t,y)[y(2); -16*y(1)];\n[~, a] = euler_cromer(f, [0 100], [0 6], 0.01);\n[~, b] = euler(f, [0 100], [0 6], 0.01);\nEa = a(:,2).^2/2 + 8*a(:,1).^2;\nEb = b(:,2).^2/2 + 8*b(:,1).^2;\nfprintf('%d %.17g %.17g %.17g\\n', size(a, 1), max(abs(Ea - 18))/18, Ea(end)/18, Eb(end)/18)",
    );
    assert_eq!(v[0], 10001.0);
    assert!(v[1] < 0.05, "semi-implicit energy drift {}", v[1]);
    assert!((v[2] - 1.0).abs() < 0.05, "final energy ratio {}", v[2]);
    assert!(v[3] > 1e6, "forward Euler's energy ratio {}", v[3]);
}

#[test]
fn euler_cromer_converges_at_first_order() {
    // x'' = -x, x(0) = 1, v(0) = 0: x(1) = cos 1. Halving h halves the error.
    let v = numbers(
        "f = @(t,y)[y(2); -y(1)];\nfor h = [0.02 0.01 0.005 0.0025]\n  [~, y] = euler_cromer(f, [0 1], [1 0], h);\n  fprintf('%.17g\\n', abs(y(end, 1) - cos(1)));\nend",
    );
    assert_eq!(v.len(), 4);
    for w in v.windows(2) {
        let ratio = w[0] / w[1];
        assert!((1.8..2.2).contains(&ratio), "error ratio {ratio} in {v:?}");
    }
}
