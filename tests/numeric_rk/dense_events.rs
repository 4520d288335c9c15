//! Dense output (`deval`, the interpolants' order), event location and
//! backward integration, against exact solutions.

use super::{ball, ode23, ode45, problems, run, tols};
use odelab::numeric::rk::{
    deval, solve, solve_fixed, Direction, Error, Events, Options, StopReason, Tableau,
};

#[test]
fn dense_output_is_accurate_between_steps() {
    for method in [ode45(), ode23()] {
        let p = &problems()[1];
        let sol = run(&method, p, &tols(1e-9, 1e-12));
        let x: Vec<f64> = (0..=1500).map(|k| 0.01 * k as f64).collect();
        let y = deval(&sol, &x).unwrap();
        let dy = sol.deval_derivative(&x).unwrap();
        for (i, &t) in x.iter().enumerate() {
            let want = (p.exact)(t);
            assert!(
                (y[2 * i] - want[0]).abs() < 2e-7,
                "{} at {t}",
                method.name()
            );
            // y' of the interpolant against f(t, y) = [v, -16 x].
            assert!(
                (dy[2 * i] - want[1]).abs() < 1e-5,
                "{} at {t}",
                method.name()
            );
            assert!((dy[2 * i + 1] + 16.0 * want[0]).abs() < 1e-4);
        }
        // At mesh points deval returns the steps' values exactly.
        let mesh = sol.mesh_t().to_vec();
        assert_eq!(deval(&sol, &mesh).unwrap(), sol.mesh_y());
    }
}

/// The points `[t, y]` holds between steps (Refine, or a longer tspan)
/// come from the same interpolant `deval` evaluates: the same bits.
#[test]
fn refined_and_requested_output_is_the_dense_output() {
    for method in [ode45(), ode23()] {
        for p in &problems() {
            let refine = Options {
                refine: Some(4),
                ..tols(1e-6, 1e-9)
            };
            let sol = run(&method, p, &refine);
            assert!(sol.len() > sol.mesh_t().len(), "{}", method.name());
            let y = deval(&sol, &sol.t).unwrap();
            assert_eq!(y, sol.y, "{} on {}", method.name(), p.name);
            let tspan: Vec<f64> = (0..=40).map(|k| p.tspan[1] * k as f64 / 40.0).collect();
            let at = solve(&method, p.f, &tspan, p.y0, &tols(1e-6, 1e-9), None).unwrap();
            assert_eq!(at.t, tspan);
            let y = deval(&at, &at.t).unwrap();
            assert_eq!(y, at.y, "{} on {} at tspan", method.name(), p.name);
        }
    }
}

#[test]
fn ode45_interpolant_is_fourth_order() {
    // Halving the step of one DP5 step scales the interpolation error at
    // mid-step by about 2^5 (local error of an order-4 continuous extension).
    let f = |_t: f64, y: &[f64], dy: &mut [f64]| dy[0] = -y[0];
    let mid_error = |h: f64| {
        let opts = Options {
            initial_step: Some(h),
            max_step: Some(h),
            rel_tol: 1e-2,
            abs_tol: vec![1.0],
            ..Options::default()
        };
        let sol = solve(&ode45(), f, &[0.0, 10.0 * h], &[1.0], &opts, None).unwrap();
        assert_eq!(sol.mesh_t()[1], h);
        let y = deval(&sol, &[0.5 * h]).unwrap()[0];
        (y - (-0.5 * h).exp()).abs()
    };
    let order = (mid_error(0.2) / mid_error(0.1)).log2();
    assert!((order - 5.0).abs() < 0.3, "observed {order}");
}

#[test]
fn deval_refuses_points_outside_the_solution() {
    let p = &problems()[0];
    let sol = run(&ode45(), p, &Options::default());
    assert!(
        matches!(deval(&sol, &[5.5]), Err(Error::DevalOutside { from, to, .. }) if from == 0.0 && to == 5.0)
    );
    assert!(matches!(
        deval(&sol, &[-1e-9]),
        Err(Error::DevalOutside { .. })
    ));
    assert!(matches!(
        deval(&sol, &[f64::NAN]),
        Err(Error::DevalOutside { .. })
    ));
    let fixed = solve_fixed(&Tableau::rk4(), p.f, &p.tspan, p.y0, 0.1).unwrap();
    assert_eq!(deval(&fixed, &[1.0]), Err(Error::NoDenseOutput));
}

#[test]
fn terminal_event_stops_a_falling_ball_at_sqrt_2h_over_g() {
    let (h, g) = (10.0, 9.81);
    for method in [ode45(), ode23()] {
        let mut ground = |_t: f64, y: &[f64], v: &mut [f64]| v[0] = y[0];
        let events = Events {
            function: &mut ground,
            terminal: vec![true],
            direction: vec![Direction::Falling],
        };
        let sol = solve(
            &method,
            ball,
            &[0.0, 5.0],
            &[h, 0.0],
            &Options::default(),
            Some(events),
        )
        .unwrap();
        let want = (2.0f64 * h / g).sqrt();
        assert_eq!(sol.stop, StopReason::TerminalEvent { index: 0 });
        assert_eq!(sol.ie, vec![0]);
        // The motion is quadratic, which both methods and interpolants
        // reproduce exactly: the event is located to rounding.
        assert!(
            (sol.te[0] - want).abs() < 1e-12,
            "{}: {}",
            method.name(),
            sol.te[0]
        );
        assert!(sol.ye[0].abs() < 1e-12);
        assert!((sol.ye[1] + g * want).abs() < 1e-10);
        // The event point ends the output and the mesh, as in MATLAB.
        assert_eq!(sol.t.last(), Some(&sol.te[0]));
        assert_eq!(sol.row(sol.len() - 1), sol.event_row(0));
        assert_eq!(sol.mesh_t().last(), Some(&sol.te[0]));
        // The shortened last step still interpolates the same parabola.
        let mesh = sol.mesh_t();
        let inside = 0.5 * (mesh[mesh.len() - 2] + mesh[mesh.len() - 1]);
        let y = deval(&sol, &[inside]).unwrap();
        assert!((y[0] - (h - 0.5 * g * inside * inside)).abs() < 1e-12);
    }
}

#[test]
fn sine_zero_crossings_respect_direction() {
    // y' = cos t from y(1) = sin 1: y = sin t crosses zero at π, 2π, 3π.
    let f = |t: f64, _y: &[f64], dy: &mut [f64]| dy[0] = t.cos();
    let pi = std::f64::consts::PI;
    for (direction, want) in [
        (Direction::Any, vec![pi, 2.0 * pi, 3.0 * pi]),
        (Direction::Rising, vec![2.0 * pi]),
        (Direction::Falling, vec![pi, 3.0 * pi]),
    ] {
        let mut g = |_t: f64, y: &[f64], v: &mut [f64]| v[0] = y[0];
        let events = Events {
            function: &mut g,
            terminal: vec![false],
            direction: vec![direction],
        };
        let y0 = [1.0f64.sin()];
        let sol = solve(
            &ode45(),
            f,
            &[1.0, 10.0],
            &y0,
            &tols(1e-10, 1e-12),
            Some(events),
        )
        .unwrap();
        assert_eq!(sol.te.len(), want.len(), "{direction:?}: {:?}", sol.te);
        for (te, w) in sol.te.iter().zip(&want) {
            assert!((te - w).abs() < 1e-9, "{direction:?}: {te} vs {w}");
        }
        assert_eq!(sol.stop, StopReason::Finished);
        assert_eq!(sol.t.last(), Some(&10.0));
    }
}

/// An event function that is zero at t0 is reported just after t0 (at
/// half of odezero's tolerance), and even a terminal one does not stop
/// there — MATLAB's odezero behaves so (its `tL ~= t0` test).
#[test]
fn an_event_zero_at_the_start_is_reported_but_does_not_stop() {
    let f = |t: f64, _y: &[f64], dy: &mut [f64]| dy[0] = t.cos();
    let mut g = |_t: f64, y: &[f64], v: &mut [f64]| v[0] = y[0];
    let events = Events {
        function: &mut g,
        terminal: vec![true],
        direction: vec![Direction::Any],
    };
    let sol = solve(
        &ode45(),
        f,
        &[0.0, 4.0],
        &[0.0],
        &tols(1e-10, 1e-12),
        Some(events),
    )
    .unwrap();
    assert_eq!(sol.ie, vec![0, 0]);
    assert!(sol.te[0] > 0.0 && sol.te[0] < 1e-15);
    assert!((sol.te[1] - std::f64::consts::PI).abs() < 1e-9);
    assert_eq!(sol.stop, StopReason::TerminalEvent { index: 0 });
}

#[test]
fn several_events_are_reported_in_time_order_with_their_index() {
    // Oscillator x = 1.5 sin 4t: x crosses 0 at kπ/4, v = 6 cos 4t at
    // π/8 + kπ/4; a terminal event when t reaches 1.
    let p = &problems()[1];
    let mut g = |t: f64, y: &[f64], v: &mut [f64]| {
        v[0] = y[0];
        v[1] = y[1];
        v[2] = t - 1.0;
    };
    let events = Events {
        function: &mut g,
        terminal: vec![false, false, true],
        direction: vec![Direction::Any; 3],
    };
    let sol = solve(
        &ode45(),
        p.f,
        &p.tspan,
        p.y0,
        &tols(1e-10, 1e-12),
        Some(events),
    )
    .unwrap();
    // x(0) = 0 is reported just after t0 (see
    // an_event_zero_at_the_start_is_reported_but_does_not_stop).
    let q = std::f64::consts::FRAC_PI_8;
    let want = [(0.0, 0), (q, 1), (2.0 * q, 0), (1.0, 2)];
    assert_eq!(sol.ie, want.iter().map(|w| w.1).collect::<Vec<_>>());
    for (te, (w, _)) in sol.te.iter().zip(&want) {
        assert!((te - w).abs() < 1e-9);
    }
    assert_eq!(sol.stop, StopReason::TerminalEvent { index: 2 });
    assert!((sol.t.last().unwrap() - 1.0).abs() < 1e-12);
}

#[test]
fn terminal_event_with_requested_points_ends_the_output_at_the_event() {
    let mut ground = |_t: f64, y: &[f64], v: &mut [f64]| v[0] = y[0];
    let events = Events {
        function: &mut ground,
        terminal: vec![true],
        direction: vec![Direction::Any],
    };
    let tspan = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5];
    let sol = solve(
        &ode45(),
        ball,
        &tspan,
        &[10.0, 0.0],
        &Options::default(),
        Some(events),
    )
    .unwrap();
    let te = (20.0f64 / 9.81).sqrt();
    assert_eq!(&sol.t[..3], &tspan[..3]);
    assert_eq!(sol.t.len(), 4);
    assert!((sol.t[3] - te).abs() < 1e-12);
}

#[test]
fn backward_integration() {
    // y' = -y from y(2) = e^-2 back to t = 0 gives 1.
    let f = |_t: f64, y: &[f64], dy: &mut [f64]| dy[0] = -y[0];
    for method in [ode45(), ode23()] {
        let sol = solve(
            &method,
            f,
            &[2.0, 0.0],
            &[(-2.0f64).exp()],
            &tols(1e-8, 1e-12),
            None,
        )
        .unwrap();
        assert_eq!(sol.t.last(), Some(&0.0));
        assert!(sol.t.windows(2).all(|w| w[1] < w[0]));
        assert!(
            (sol.y.last().unwrap() - 1.0).abs() < 1e-6,
            "{}",
            method.name()
        );
        let mid = deval(&sol, &[1.0]).unwrap()[0];
        assert!((mid - (-1.0f64).exp()).abs() < 1e-7);
    }
    // The oscillator backward from t = 0 to -2.
    let p = &problems()[1];
    let sol = solve(&ode45(), p.f, &[0.0, -2.0], p.y0, &tols(1e-9, 1e-12), None).unwrap();
    let want = (p.exact)(-2.0);
    let got = sol.row(sol.len() - 1).unwrap();
    assert!((got[0] - want[0]).abs() < 1e-6 && (got[1] - want[1]).abs() < 1e-5);
    // A backward terminal event: the ball thrown up from the ground at
    // t = 0, followed back in time to when it left the ground.
    let mut ground = |_t: f64, y: &[f64], v: &mut [f64]| v[0] = y[0];
    let events = Events {
        function: &mut ground,
        terminal: vec![true],
        direction: vec![Direction::Falling],
    };
    let sol = solve(
        &ode45(),
        ball,
        &[1.0, -5.0],
        &[5.0, 0.0],
        &Options::default(),
        Some(events),
    )
    .unwrap();
    let te = 1.0 - (10.0f64 / 9.81).sqrt();
    assert!((sol.te[0] - te).abs() < 1e-12, "{}", sol.te[0]);
}

/// An event function with a jump instead of a zero: regula falsi stalls
/// on it, the bisection fallback still brackets the jump to odezero's
/// tolerance.
#[test]
fn an_event_function_with_a_jump_is_located() {
    let f = |_t: f64, _y: &[f64], dy: &mut [f64]| dy[0] = 1.0;
    let calls = std::cell::Cell::new(0);
    let mut g = |_t: f64, y: &[f64], v: &mut [f64]| {
        calls.set(calls.get() + 1);
        v[0] = if y[0] < 0.3 { -1.0 } else { 1e6 };
    };
    let events = Events {
        function: &mut g,
        terminal: vec![true],
        direction: vec![Direction::Rising],
    };
    let sol = solve(
        &ode45(),
        f,
        &[0.0, 1.0],
        &[0.0],
        &Options::default(),
        Some(events),
    )
    .unwrap();
    assert!((sol.te[0] - 0.3).abs() < 1e-14, "{}", sol.te[0]);
    assert!(sol.ye[0] >= 0.3);
    assert!(calls.get() < 200, "{} evaluations", calls.get());
}
