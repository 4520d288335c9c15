//! Transfer functions (issue 7, item 4): `tf`, `pid`, arithmetic,
//! `feedback`, poles, `step`, `impulse`, `lsim`, `stepinfo`, `bode`,
//! `margin`, `damp`, their display and their errors.
//!
//! Every expected value comes from a route independent of the code under
//! test: a closed form derived by hand (named in the test), SciPy
//! (`scipy.signal`, the command in a comment; its `step` integrates the
//! state-space form by matrix exponentials), GNU Octave's `roots` and
//! `residue`, MATLAB's own printed output (quoted from its documentation)
//! or the Dormand–Prince integrator of `numeric::rk` on the ODE written
//! out by hand.

use odelab::analysis::lti::{frequency, response, stepinfo, Tf};
use odelab::numeric::rk::{solve, Options, Tableau};
use odelab::session::eval_to_string;

/// Output of running `src`; panics (test failure) on an error.
fn run(src: &str) -> String {
    let (out, err) = eval_to_string(src);
    assert!(err.is_none(), "error {err:?} running:\n{src}");
    out
}

/// The rendered error of running `src` (which must fail).
fn error(src: &str) -> String {
    let (_, err) = eval_to_string(src);
    match err {
        Some(e) => e,
        None => panic!("expected an error from:\n{src}"),
    }
}

/// The numbers `src` prints with `fprintf('%.17g\n', ...)`.
fn numbers(src: &str) -> Vec<f64> {
    run(src)
        .split_whitespace()
        .map(|w| match w {
            "Inf" => f64::INFINITY,
            "-Inf" => f64::NEG_INFINITY,
            "NaN" => f64::NAN,
            _ => w.parse().unwrap_or_else(|_| panic!("not a number: {w}")),
        })
        .collect()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b || (a - b).abs() <= tol * b.abs().max(1.0)
}

#[track_caller]
fn assert_close(got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "got {got:?}, want {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!(close(*g, *w, tol), "got {got:?}\nwant {want:?}");
    }
}

/// A system and its step response by hand.
type Case = (Tf, fn(f64) -> f64);
/// Numerator, denominator, SciPy's step and impulse at four times.
type ScipyCase = (&'static [f64], &'static [f64], [f64; 4], [f64; 4]);

fn tf(num: &[f64], den: &[f64]) -> Tf {
    Tf::new(num, den).unwrap()
}

// ------------------------------------------------------------- display

#[test]
fn display_centres_the_shorter_polynomial_over_the_rule() {
    // MATLAB pads the shorter line by floor(difference / 2): its output for
    // tf(100, [1 50 100]) is "        100" over 16 dashes (13 = 16 - 3, 6
    // spaces after the 2 of the indent), and for tf([0.15 8], [1 0]) the
    // `s` sits 4 columns in.
    assert_eq!(
        run("sys = tf(0.1, [1 4 16])"),
        "sys =\n \n       0.1\n  --------------\n  s^2 + 4 s + 16\n \nContinuous-time transfer function.\n\n"
    );
    assert_eq!(
        run("G = tf(100, [1 50 100])"),
        "G =\n \n        100\n  ----------------\n  s^2 + 50 s + 100\n \nContinuous-time transfer function.\n\n"
    );
    assert_eq!(
        run("PI = tf([0.15 8], [1 0])"),
        "PI =\n \n  0.15 s + 8\n  ----------\n      s\n \nContinuous-time transfer function.\n\n"
    );
}

#[test]
fn display_of_signs_units_exponents_and_gains() {
    assert_eq!(
        run("tf([-1 2], [1 -3 0.5])"),
        "ans =\n \n      -s + 2\n  ---------------\n  s^2 - 3 s + 0.5\n \nContinuous-time transfer function.\n\n"
    );
    // `%.4g` with the exponent's `+` dropped, as MATLAB prints 2.612e04.
    assert_eq!(
        run("tf(1, [1 26120])"),
        "ans =\n \n       1\n  ------------\n  s + 2.612e04\n \nContinuous-time transfer function.\n\n"
    );
    assert_eq!(run("tf(5)"), "ans =\n \n  5\n \nStatic gain.\n\n");
    assert_eq!(
        run("s = tf('s'); H = (s + 1)^3"),
        "H =\n \n  s^3 + 3 s^2 + 3 s + 1\n \nContinuous-time transfer function.\n\n"
    );
    assert_eq!(
        run("s = tf('s'); s^-1"),
        "ans =\n \n  1\n  -\n  s\n \nContinuous-time transfer function.\n\n"
    );
}

#[test]
fn the_seed_open_loop_displays_as_matlab() {
    let out = run("m = 10; c = 20; k = 160; s = tf('s'); P = 1/(m*s^2 + c*s + k)");
    assert_eq!(
        out,
        "P =\n \n           1\n  -------------------\n  10 s^2 + 20 s + 160\n \nContinuous-time transfer function.\n\n"
    );
}

#[test]
fn pid_controllers_display_their_gains() {
    assert_eq!(
        run("C1 = pid(350, 0, 0)"),
        "C1 =\n \n  Kp = 350\n \nP-only controller.\n\n"
    );
    assert_eq!(
        run("C = pid(1, 2, 3)"),
        "C =\n \n             1\n  Kp + Ki * --- + Kd * s\n             s\n\n  with Kp = 1, Ki = 2, Kd = 3\n \nContinuous-time PID controller in parallel form.\n\n"
    );
    assert_eq!(
        run("C = pid(30, 70)"),
        "C =\n \n             1\n  Kp + Ki * ---\n             s\n\n  with Kp = 30, Ki = 70\n \nContinuous-time PI controller in parallel form.\n\n"
    );
    assert_eq!(
        run("C = pid(350, 0, 50)"),
        "C =\n \n  Kp + Kd * s\n\n  with Kp = 350, Kd = 50\n \nContinuous-time PD controller in parallel form.\n\n"
    );
    assert_eq!(run("class(pid(1, 2))"), "ans = pid\n");
    assert_eq!(run("class(tf(1, [1 2]))"), "ans = tf\n");
    // A pid in arithmetic is a plain tf.
    assert_eq!(run("class(pid(1, 2) * tf(1, [1 2]))"), "ans = tf\n");
}

#[test]
fn damp_prints_matlabs_table() {
    // MATLAB's documentation of damp, for tf([2 5 1], [1 0 2 -3]).
    let want = concat!(
        "                                                                       \n",
        "         Pole              Damping       Frequency      Time Constant  \n",
        "                                       (rad/seconds)      (seconds)    \n",
        "                                                                       \n",
        "  1.00e+00                -1.00e+00       1.00e+00        -1.00e+00    \n",
        " -5.00e-01 + 1.66e+00i     2.89e-01       1.73e+00         2.00e+00    \n",
        " -5.00e-01 - 1.66e+00i     2.89e-01       1.73e+00         2.00e+00    \n",
        "\n",
    );
    assert_eq!(run("damp(tf([2 5 1], [1 0 2 -3]))"), want);
}

// ----------------------------------------------------------- arithmetic

#[test]
fn arithmetic_gives_matlabs_coefficients() {
    // By hand: products and sums of polynomials.
    let out = numbers(
        "s = tf('s'); G = 1/(10*s^2 + 20*s + 160);
         [n, d] = tfdata(G, 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata((s + 1)^3, 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(tf(1, [1 1]) + tf(2, [1 1]), 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(tf(1, [1 1]) - tf(1, [1 2]), 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(2 - s, 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(tf(1, [1 1]) / tf([1 3], [1 2]), 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(-tf(1, [1 1]), 'v'); fprintf('%.17g\\n', n, d);",
    );
    #[rustfmt::skip]
    let want = [
        0.0, 0.0, 1.0, 10.0, 20.0, 160.0,
        1.0, 3.0, 3.0, 1.0, 0.0, 0.0, 0.0, 1.0,
        // Equal denominators: numerators add (MATLAB does the same).
        0.0, 3.0, 1.0, 1.0,
        // (s + 2) - (s + 1) over (s + 1)(s + 2).
        0.0, 0.0, 1.0, 1.0, 3.0, 2.0,
        -1.0, 2.0, 0.0, 1.0,
        0.0, 1.0, 2.0, 1.0, 4.0, 3.0,
        0.0, -1.0, 1.0, 1.0,
    ];
    assert_close(&out, &want, 0.0);
}

#[test]
fn feedback_series_parallel() {
    // feedback(G, H) = nG dH / (dG dH + nG nH); with +1 the sign flips.
    let g = tf(&[1.0], &[1.0, 1.0]);
    let h = tf(&[2.0], &[1.0, 3.0]);
    let neg = g.feedback(&h, -1.0).unwrap();
    assert_eq!(
        (neg.num(), neg.den()),
        (&[1.0, 3.0][..], &[1.0, 4.0, 5.0][..])
    );
    let pos = g.feedback(&h, 1.0).unwrap();
    assert_eq!(
        (pos.num(), pos.den()),
        (&[1.0, 3.0][..], &[1.0, 4.0, 1.0][..])
    );
    let out = numbers(
        "G = tf(1, [1 1]); H = tf(2, [1 3]);
         [n, d] = tfdata(series(G, H), 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(parallel(G, H), 'v'); fprintf('%.17g\\n', n, d);
         [n, d] = tfdata(feedback(G, H, +1), 'v'); fprintf('%.17g\\n', n, d);",
    );
    #[rustfmt::skip]
    assert_close(&out, &[
        0.0, 0.0, 2.0, 1.0, 4.0, 3.0,
        0.0, 3.0, 5.0, 1.0, 4.0, 3.0,
        0.0, 1.0, 3.0, 1.0, 4.0, 1.0,
    ], 0.0);
}

#[test]
fn the_seed_closed_loops() {
    // The seed's m = 10, c = 20, k = 160 with Kp = 200, Ki = 70, Kd = 10:
    // T = C P / (1 + C P) by hand.
    let out = numbers(
        "m = 10; c = 20; k = 160; s = tf('s'); P = 1/(m*s^2 + c*s + k);
         T1 = feedback(pid(200, 0, 0)*P, 1); [n, d] = tfdata(T1, 'v'); fprintf('%.17g\\n', n, d);
         T2 = feedback(pid(0, 70, 0)*P, 1); [n, d] = tfdata(T2, 'v'); fprintf('%.17g\\n', n, d);
         T3 = feedback(pid(0, 0, 10)*P, 1); [n, d] = tfdata(T3, 'v'); fprintf('%.17g\\n', n, d);",
    );
    #[rustfmt::skip]
    assert_close(&out, &[
        0.0, 0.0, 200.0, 10.0, 20.0, 360.0,
        0.0, 0.0, 0.0, 70.0, 10.0, 20.0, 160.0, 70.0,
        0.0, 10.0, 0.0, 10.0, 30.0, 160.0,
    ], 0.0);
}

// ------------------------------------------------ poles, zeros, gains

#[test]
fn poles_zeros_and_dc_gain() {
    // 0.1/(s^2 + 16): poles ±4i exactly (the seed prints 0 ± 4.0000i),
    // dcgain 0.1/16.
    let out = numbers(
        "sys = tf(0.1, [1 0 16]); p = pole(sys); fprintf('%.17g\\n', real(p), imag(p), dcgain(sys));
         fprintf('%.17g\\n', pole(tf(1, [1 2 1])));
         fprintf('%.17g\\n', zero(tf([1 3 2], [1 2 3])));
         fprintf('%.17g\\n', dcgain(tf(1, [1 0])), dcgain(tf(-2, [1 3 0])), dcgain(tf([1 0], [1 0 4])));",
    );
    assert_close(
        &out,
        &[
            0.0,
            0.0,
            4.0,
            -4.0,
            0.1 / 16.0,
            // A double pole, exactly (the algebra kernel's roots).
            -1.0,
            -1.0,
            // Octave: roots([1 3 2]) = [-2; -1].
            -2.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
        ],
        1e-15,
    );
}

#[test]
fn damp_outputs_are_sorted_by_frequency() {
    // P = 1/(10 s^2 + 20 s + 160): wn = 4, zeta = 20/(2 sqrt(10*160)) = 1/4.
    let out = numbers(
        "[wn, z, p] = damp(tf(1, [10 20 160])); fprintf('%.17g\\n', wn, z, real(p), imag(p));",
    );
    let wd = 15f64.sqrt();
    assert_close(&out, &[4.0, 4.0, 0.25, 0.25, -1.0, -1.0, wd, -wd], 1e-14);
    // Octave roots([1 0 2 -3]): 1 and -0.5 ± 1.6583i; zeta of the real
    // unstable pole is -1, of the pair 0.5/sqrt(3).
    let out = numbers("[wn, z] = damp(tf([2 5 1], [1 0 2 -3])); fprintf('%.17g\\n', wn, z);");
    let w = 3f64.sqrt();
    assert_close(&out, &[1.0, w, w, -1.0, 0.5 / w, 0.5 / w], 1e-12);
}

// ------------------------------------------------------ time responses

#[test]
fn step_of_first_and_repeated_poles_matches_hand_formulas() {
    let t: Vec<f64> = (0..=40).map(|k| k as f64 * 0.25).collect();
    // 1/(s+1): 1 - e^-t.  1/(s+1)^2: 1 - e^-t (1 + t).
    // 1/(s+1)^3: 1 - e^-t (1 + t + t^2/2).  (s+2)/(s+1): 2 - e^-t.
    let cases: [Case; 4] = [
        (tf(&[1.0], &[1.0, 1.0]), |t| 1.0 - (-t).exp()),
        (tf(&[1.0], &[1.0, 2.0, 1.0]), |t| {
            1.0 - (-t).exp() * (1.0 + t)
        }),
        (tf(&[1.0], &[1.0, 3.0, 3.0, 1.0]), |t| {
            1.0 - (-t).exp() * (1.0 + t + t * t / 2.0)
        }),
        (tf(&[1.0, 2.0], &[1.0, 1.0]), |t| 2.0 - (-t).exp()),
    ];
    for (sys, f) in cases {
        let y = response::step(&sys, &t).unwrap();
        let want: Vec<f64> = t.iter().map(|&t| f(t)).collect();
        assert_close(&y, &want, 1e-13);
    }
}

#[test]
fn step_of_an_underdamped_pair_matches_the_textbook_formula() {
    // wn^2/(s^2 + 2 zeta wn s + wn^2):
    // 1 - e^{-zeta wn t} (cos wd t + zeta/sqrt(1-zeta^2) sin wd t).
    let (wn, zeta) = (4.0f64, 0.3f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let sys = tf(&[wn * wn], &[1.0, 2.0 * zeta * wn, wn * wn]);
    let t: Vec<f64> = (0..=60).map(|k| k as f64 * 0.05).collect();
    let y = response::step(&sys, &t).unwrap();
    let want: Vec<f64> = t
        .iter()
        .map(|&t| {
            1.0 - (-zeta * wn * t).exp()
                * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin())
        })
        .collect();
    assert_close(&y, &want, 1e-13);
    // The seed's undamped 0.1/(s^2 + 16): (0.1/16)(1 - cos 4t); its
    // impulse response (0.1/4) sin 4t.
    let sys = tf(&[0.1], &[1.0, 0.0, 16.0]);
    let y = response::step(&sys, &t).unwrap();
    let want: Vec<f64> = t
        .iter()
        .map(|&t| 0.1 / 16.0 * (1.0 - (4.0 * t).cos()))
        .collect();
    assert_close(&y, &want, 1e-14);
    let y = response::impulse(&sys, &t).unwrap();
    let want: Vec<f64> = t.iter().map(|&t| 0.1 / 4.0 * (4.0 * t).sin()).collect();
    assert_close(&y, &want, 1e-14);
}

#[test]
fn step_and_impulse_agree_with_scipy() {
    // python3 -c "from scipy import signal; import numpy as np;
    //   t = np.arange(0, 5.0000001, 0.5);
    //   print(signal.step(signal.lti(NUM, DEN), T=t)[1][[1, 2, 4, 10]])"
    // (and signal.impulse likewise), for the seed's I and D loops and
    // MATLAB's stepinfo example H = tf([8 18 32], [1 6 14 24]).
    let t = [0.5, 1.0, 2.0, 5.0];
    let cases: [ScipyCase; 3] = [
        (
            &[70.0],
            &[10.0, 20.0, 160.0, 70.0],
            [
                0.0955101487307668,
                0.36852439570257467,
                0.5630175225676857,
                0.8950720885760095,
            ],
            [
                0.4607038987798926,
                0.4791309482494267,
                0.1625480453793507,
                0.03822051181583168,
            ],
        ),
        (
            &[10.0, 0.0],
            &[10.0, 30.0, 160.0],
            [
                0.12231154670852347,
                -0.032294497773304884,
                0.012160363148144282,
                -4.536766808319048e-05,
            ],
            [
                -0.3154846914490894,
                -0.13983124079297402,
                0.002865822518822777,
                0.000594930731670192,
            ],
        ),
        (
            &[8.0, 18.0, 32.0],
            &[1.0, 6.0, 14.0, 24.0],
            [
                1.6600583052054527,
                1.503193844956503,
                1.2103673412662281,
                1.327845082928961,
            ],
            [
                0.5389257711835063,
                -0.6809570109907377,
                0.13165792197630244,
                0.011431259123504636,
            ],
        ),
    ];
    for (num, den, step, imp) in cases {
        let sys = tf(num, den);
        assert_close(&response::step(&sys, &t).unwrap(), &step, 1e-9);
        assert_close(&response::impulse(&sys, &t).unwrap(), &imp, 1e-9);
    }
}

#[test]
fn step_agrees_with_dormand_prince_on_the_ode() {
    // The seed's I loop 70/(10 s^3 + 20 s^2 + 160 s + 70) is the ODE
    // 10 y''' + 20 y'' + 160 y' + 70 y = 70 u, written out here by hand
    // as a first-order system in (y, y', y'') and integrated from rest.
    let rhs = |_t: f64, x: &[f64], dx: &mut [f64]| {
        dx[0] = x[1];
        dx[1] = x[2];
        dx[2] = (70.0 - 70.0 * x[0] - 160.0 * x[1] - 20.0 * x[2]) / 10.0;
    };
    let opts = Options {
        rel_tol: 1e-11,
        abs_tol: vec![1e-13],
        ..Options::default()
    };
    let tspan: Vec<f64> = (0..=30).map(|k| k as f64 * 0.5).collect();
    let sol = solve(
        &Tableau::dormand_prince(),
        rhs,
        &tspan,
        &[0.0; 3],
        &opts,
        None,
    )
    .unwrap();
    let y_rk = sol.component(0).unwrap();
    let sys = tf(&[70.0], &[10.0, 20.0, 160.0, 70.0]);
    let y = response::step(&sys, &sol.t).unwrap();
    assert_close(&y, &y_rk, 1e-8);
}

#[test]
fn step_without_a_time_vector_runs_until_settled() {
    // [y, t] = step(sys): t starts at 0, equally spaced, and the response
    // has settled by the end (within 0.1 % of the DC gain).
    let out = numbers(
        "[y, t] = step(tf(0.1, [1 4 16])); fprintf('%.17g\\n', t(1), t(2) - t(1), t(end) - t(end-1), abs(y(end) - 0.1/16)/(0.1/16) < 1e-3, size(y, 2));",
    );
    assert_eq!(out[0], 0.0);
    assert!(close(out[1], out[2], 1e-9));
    assert_eq!(&out[3..], &[1.0, 1.0]);
    // step(sys, Tfinal) ends at Tfinal; step(sys, t) uses t as given.
    let out = numbers(
        "[y, t] = step(tf(1, [1 1]), 3); fprintf('%.17g\\n', t(end));
         [y, t] = step(tf(1, [1 1]), [0 1 2]); fprintf('%.17g\\n', t, y);",
    );
    let e = std::f64::consts::E;
    assert_close(
        &out,
        &[3.0, 0.0, 1.0, 2.0, 0.0, 1.0 - 1.0 / e, 1.0 - 1.0 / (e * e)],
        1e-14,
    );
}

#[test]
fn lsim_is_exact_for_a_ramp_and_matches_step_for_ones() {
    // 1/(s+1) driven by u = t: y = t - 1 + e^-t (by hand); the input is
    // linear between samples, so the first-order hold is exact.
    let t: Vec<f64> = (0..=20).map(|k| k as f64 * 0.25).collect();
    let sys = tf(&[1.0], &[1.0, 1.0]);
    let y = response::lsim(&sys, &t, &t).unwrap();
    let want: Vec<f64> = t.iter().map(|&t| t - 1.0 + (-t).exp()).collect();
    assert_close(&y, &want, 1e-13);
    // A biproper system fed ones is its step response.
    let sys = tf(&[8.0, 18.0, 32.0, 1.0], &[1.0, 6.0, 14.0, 24.0]);
    let ones = vec![1.0; t.len()];
    assert_close(
        &response::lsim(&sys, &ones, &t).unwrap(),
        &response::step(&sys, &t).unwrap(),
        1e-11,
    );
    let out = numbers("t = 0:0.5:1; y = lsim(tf(1, [1 1]), t, t); fprintf('%.17g\\n', y);");
    assert_close(&out, &[0.0, (-0.5f64).exp() - 0.5, (-1.0f64).exp()], 1e-14);
}

// ----------------------------------------------------------- stepinfo

fn info(num: &[f64], den: &[f64]) -> stepinfo::StepInfo {
    stepinfo::from_system(&tf(num, den)).unwrap()
}

#[test]
fn stepinfo_of_the_p_loop_matches_second_order_formulas() {
    // T1 = 200/(10 s^2 + 20 s + 360) = 20/(s^2 + 2 s + 36): wn = 6,
    // zeta = 1/6, wd = sqrt(35). Overshoot exp(-zeta pi / sqrt(1-zeta^2))
    // = exp(-pi/sqrt(35)), peak time pi/wd, peak (200/360)(1 + overshoot).
    let s = info(&[200.0], &[10.0, 20.0, 360.0]);
    let wd = 35f64.sqrt();
    let os = (-std::f64::consts::PI / wd).exp();
    let yf = 200.0 / 360.0;
    assert!(close(s.overshoot, 100.0 * os, 1e-11), "{s:?}");
    assert!(
        close(s.peak_time, std::f64::consts::PI / wd, 1e-11),
        "{s:?}"
    );
    assert!(close(s.peak, yf * (1.0 + os), 1e-12), "{s:?}");
    assert!(close(s.settling_max, s.peak, 1e-15));
    // The first trough after the peak, at 2 pi/wd: yf (1 - os^2).
    assert!(close(s.settling_min, yf * (1.0 - os * os), 1e-11), "{s:?}");
    // Rise and settling from SciPy's step on a 2,000,001-point grid over
    // [0, 10] (linear interpolation between samples; the script is in the
    // comment of `stepinfo_of_the_i_and_d_loops`): 0.1947505693, 3.8214710419.
    assert!(close(s.rise_time, 0.1947505693, 1e-8), "{s:?}");
    assert!(close(s.settling_time, 3.8214710419, 1e-8), "{s:?}");
    assert_eq!(s.undershoot, 0.0);
    // Largest error is the initial one (the step itself): both times agree.
    assert_eq!(s.transient_time, s.settling_time);
}

#[test]
fn stepinfo_settling_time_by_a_second_method() {
    // For T1, y - yf = -yf e^{-t} (cos wd t + sin(wd t)/wd)... the settling
    // time is the last t with |y - yf| = 0.02 yf: found here by scanning
    // the hand formula backwards from t = 10 in steps of 1e-4 and
    // bisecting, independently of the library.
    let wd = 35f64.sqrt();
    let yf = 200.0 / 360.0;
    let err = |t: f64| (yf * (-t).exp() * ((wd * t).cos() + (wd * t).sin() / wd)).abs();
    let mut t = 10.0;
    while err(t) < 0.02 * yf {
        t -= 1e-4;
    }
    let (mut a, mut b) = (t, t + 1e-4);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if err(m) >= 0.02 * yf {
            a = m;
        } else {
            b = m;
        }
    }
    let s = info(&[200.0], &[10.0, 20.0, 360.0]);
    assert!(
        close(s.settling_time, a, 1e-12),
        "{} vs {a}",
        s.settling_time
    );
    // And the 10 %/90 % times on the same formula.
    let y = |t: f64| yf - yf * (-t).exp() * ((wd * t).cos() + (wd * t).sin() / wd);
    let first = |level: f64| {
        let mut t = 0.0;
        while y(t) < level * yf {
            t += 1e-5;
        }
        let (mut a, mut b) = (t - 1e-5, t);
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if y(m) < level * yf {
                a = m;
            } else {
                b = m;
            }
        }
        b
    };
    assert!(close(s.rise_time, first(0.9) - first(0.1), 1e-12));
}

#[test]
fn stepinfo_of_the_i_and_d_loops() {
    // SciPy reference, a dense grid and linear interpolation:
    //   t = np.linspace(0, T, 2000001); t, y = signal.step(signal.lti(num, den), T=t)
    //   yf = num(0)/den(0); rise = first(0.9) - first(0.1), first(l) the
    //   interpolated first crossing of l*yf; settling the interpolated last
    //   exit from |y - yf| <= 0.02 yf.
    // T2 = 70/(10 s^3 + 20 s^2 + 160 s + 70), monotone: over [0, 40],
    // rise 4.6193367476, settling
    // 8.636206848; it never overshoots, so the peak is the final value 1,
    // approached as t -> Inf.
    let s = info(&[70.0], &[10.0, 20.0, 160.0, 70.0]);
    assert!(close(s.rise_time, 4.6193367476, 1e-8), "{s:?}");
    assert!(close(s.settling_time, 8.636206848, 1e-8), "{s:?}");
    assert_eq!((s.overshoot, s.undershoot), (0.0, 0.0));
    assert!(close(s.settling_min, 0.9, 1e-12), "{s:?}");
    assert_eq!((s.peak, s.peak_time), (1.0, f64::INFINITY));
    // T3 = 10 s/(10 s^2 + 30 s + 160): its step is the impulse response of
    // 1/(s^2 + 3 s + 16), e^{-1.5 t} sin(wd t)/wd with wd = sqrt(13.75);
    // the final value is 0, so step-relative figures are NaN; the peak is
    // where tan(wd t) = wd/1.5.
    let s = info(&[10.0, 0.0], &[10.0, 30.0, 160.0]);
    let wd = 13.75f64.sqrt();
    let tp = (wd / 1.5).atan() / wd;
    assert!(close(s.peak_time, tp, 1e-11), "{s:?}");
    assert!(close(
        s.peak,
        (-1.5 * tp).exp() * (wd * tp).sin() / wd,
        1e-12
    ));
    assert!(s.rise_time.is_nan() && s.settling_time.is_nan() && s.overshoot.is_nan());
}

#[test]
fn stepinfo_of_matlabs_documented_examples() {
    // MATLAB's documentation: H = tf([8 18 32], [1 6 14 24]) has RiseTime
    // 0.2087, TransientTime = SettlingTime 3.4972, SettlingMin 1.1956,
    // SettlingMax 1.6871, Overshoot 26.5302, Peak 1.6871, PeakTime 0.5987.
    // MATLAB reads the peak off its sample grid; on the closed form (and
    // SciPy's 2,000,001-point step) the peak is 1.6872462 at 0.607945,
    // overshoot 26.5434651. Rise, settling and SettlingMin agree to
    // MATLAB's 4 digits.
    let s = info(&[8.0, 18.0, 32.0], &[1.0, 6.0, 14.0, 24.0]);
    assert!(close(s.rise_time, 0.2087, 5e-4), "{s:?}");
    assert!(close(s.settling_time, 3.4972, 5e-5), "{s:?}");
    assert!(close(s.transient_time, 3.4972, 5e-5), "{s:?}");
    assert!(close(s.settling_min, 1.1956, 5e-5), "{s:?}");
    assert!(close(s.peak, 1.6872462019, 1e-9), "{s:?}");
    assert!(close(s.peak_time, 0.607945, 2e-6), "{s:?}");
    assert!(close(s.overshoot, 26.543465145, 1e-8), "{s:?}");
    assert_eq!(s.undershoot, 0.0);
    // A MATLAB Answers example (A = [0 1; -30 -1.2], B = [0; 30],
    // C = [1 0]: 30/(s^2 + 1.2 s + 30)) prints Overshoot 70.7223 and
    // SettlingTime 6.4292 (off its samples); the exact overshoot is
    // exp(-0.6 pi/sqrt(29.64)), and SciPy's dense step settles at
    // 6.4305325983.
    let s = info(&[30.0], &[1.0, 1.2, 30.0]);
    let os = 100.0 * (-0.6 * std::f64::consts::PI / 29.64f64.sqrt()).exp();
    assert!(close(s.overshoot, os, 1e-11), "{s:?}");
    assert!(close(s.settling_time, 6.4292, 3e-4), "{s:?}");
    assert!(close(s.settling_time, 6.4305325983, 1e-8), "{s:?}");
}

#[test]
fn stepinfo_of_unstable_and_undamped_systems() {
    let s = info(&[1.0], &[1.0, -1.0]);
    assert!(s.rise_time.is_nan() && s.settling_time.is_nan() && s.overshoot.is_nan());
    assert_eq!((s.peak, s.peak_time), (f64::INFINITY, f64::INFINITY));
    // An integrator's step is a ramp: unstable too.
    let s = info(&[1.0], &[1.0, 0.0]);
    assert_eq!(s.peak, f64::INFINITY);
    // The seed's undamped 0.1/(s^2 + 16): (0.1/16)(1 - cos 4t) never
    // settles; peak 0.1/8 first at pi/4, overshoot 100 %.
    let s = info(&[0.1], &[1.0, 0.0, 16.0]);
    assert!(s.settling_time.is_nan() && s.transient_time.is_nan());
    assert!(close(s.peak, 0.1 / 8.0, 1e-13), "{s:?}");
    assert!(
        close(s.peak_time, std::f64::consts::FRAC_PI_4, 1e-11),
        "{s:?}"
    );
    assert!(close(s.overshoot, 100.0, 1e-10), "{s:?}");
}

#[test]
fn stepinfo_from_data() {
    // y = 1 - e^-t sampled every 1e-3 over [0, 10]; yfinal is the last
    // sample yN = 1 - e^-10. By hand: 10 % at -ln(1 - 0.1 yN), 90 % at
    // -ln(1 - 0.9 yN); settled when e^-t - e^-10 = 0.02 yN.
    let out = numbers(
        "t = 0:1e-3:10; y = 1 - exp(-t); S = stepinfo(y, t);
         fprintf('%.17g\\n', S.RiseTime, S.SettlingTime, S.Peak, S.PeakTime, S.Overshoot);",
    );
    let yn = 1.0 - (-10f64).exp();
    let rise = -(1.0 - 0.9 * yn).ln() + (1.0 - 0.1 * yn).ln();
    let settle = -(0.02 * yn + (-10f64).exp()).ln();
    // Linear interpolation on a 1e-3 grid: error about h^2 |y''| / 8.
    assert!(close(out[0], rise, 1e-6), "{out:?}");
    assert!(close(out[1], settle, 1e-6), "{out:?}");
    assert_close(&out[2..], &[yn, 10.0, 0.0], 1e-15);
    // The field names and their order are MATLAB's.
    let text = run("S = stepinfo(tf(1, [1 1])); disp(fieldnames(S)')");
    for name in [
        "RiseTime",
        "TransientTime",
        "SettlingTime",
        "SettlingMin",
        "SettlingMax",
        "Overshoot",
        "Undershoot",
        "Peak",
        "PeakTime",
    ] {
        assert!(text.contains(name), "{text}");
    }
}

// ------------------------------------------------------ frequency domain

#[test]
fn bode_magnitude_and_unwrapped_phase() {
    // 1/(s+1)^3 at w: |G| = (1 + w^2)^(-3/2), phase -3 atan(w) (degrees,
    // unwrapped: -252.87 at w = 10, not +107.13).
    let w = [0.1, 1.0, 10.0];
    let sys = tf(&[1.0], &[1.0, 3.0, 3.0, 1.0]);
    let (mag, phase) = frequency::bode(&sys, &w).unwrap();
    let m: Vec<f64> = w.iter().map(|w: &f64| (1.0 + w * w).powf(-1.5)).collect();
    let p: Vec<f64> = w
        .iter()
        .map(|w: &f64| -3.0 * w.atan().to_degrees())
        .collect();
    assert_close(&mag, &m, 1e-14);
    assert_close(&phase, &p, 1e-13);
    // SciPy: signal.bode(signal.lti([70], [10, 20, 160, 70]), w=[0.5, 4, 40])
    // -> |G| 0.6855315777796627, 0.28, 0.00011033977667119637 (from dB),
    //    phase -50.46384281323664, -180.0, -267.11504435974297.
    let out = numbers(
        "[mag, phase, w] = bode(tf(70, [10 20 160 70]), [0.5 4 40]); fprintf('%.17g\\n', mag, phase, w);",
    );
    #[rustfmt::skip]
    assert_close(&out, &[
        0.6855315777796627, 0.28, 0.00011033977667119637,
        -50.46384281323664, -180.0, -267.11504435974297,
        0.5, 4.0, 40.0,
    ], 1e-10);
    // Shapes as MATLAB's: mag and phase 1x1xN, w a column.
    assert_eq!(
        run("[m, p, w] = bode(tf(1, [1 1]), [1 2 3]); disp([size(m) size(p) size(w)])"),
        "   1   1   3   1   1   3   3   1\n"
    );
    assert_eq!(
        run("[m, p] = bode(tf(1, [1 1]), [1 2 3]); disp(size(squeeze(m)))"),
        "   3   1\n"
    );
}

#[test]
fn bode_default_grid_spans_the_poles() {
    // Poles at |p| = 4: a decade below 1 and above 10 at least.
    let out = numbers(
        "[m, p, w] = bode(tf(1, [1 0.4 16])); fprintf('%.17g\\n', w(1), w(end), max(m), all(diff(w) > 0));",
    );
    assert!(out[0] <= 0.4 && out[1] >= 40.0, "{out:?}");
    // The resonant peak 1/(2 zeta sqrt(1 - zeta^2)) / wn^2 with zeta = 0.05
    // is on the grid (its frequency wn sqrt(1 - 2 zeta^2) is added).
    let zeta: f64 = 0.05;
    let peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt()) / 16.0;
    assert!(close(out[2], peak, 1e-12), "{out:?}");
    assert_eq!(out[3], 1.0);
}

#[test]
fn margins_of_a_type_one_loop() {
    // G = 1/(s (s+1)(s+2)): the phase is -180 where w^2 = 2, |G(j sqrt 2)|
    // = 1/6, so Gm = 6 at sqrt(2). |G| = 1 where x = w^2 solves
    // x^3 + 5 x^2 + 4 x - 1 = 0; numpy.roots gives w = 0.4457479596318946,
    // Pm = 90 - atan(w) - atan(w/2) = 53.41078617769919 degrees.
    let out = numbers(
        "[Gm, Pm, Wcg, Wcp] = margin(tf(1, [1 3 2 0])); fprintf('%.17g\\n', Gm, Pm, Wcg, Wcp);",
    );
    assert_close(
        &out,
        &[6.0, 53.41078617769919, 2f64.sqrt(), 0.4457479596318946],
        1e-12,
    );
    // No crossing: Inf margins, NaN frequencies.
    let out = numbers(
        "[Gm, Pm, Wcg, Wcp] = margin(tf(0.5, [1 1])); fprintf('%.17g\\n', Gm, Pm, Wcg, Wcp);",
    );
    assert!(out[0].is_infinite() && out[1].is_infinite() && out[2].is_nan() && out[3].is_nan());
}

// -------------------------------------------------------------- errors

#[test]
fn bad_input_is_a_clear_error_with_a_caret() {
    let cases = [
        (
            "tf(1, [0 0])",
            "denominator of a transfer function must not be zero",
        ),
        ("tf([1 2; 3 4], 1)", "must be a row vector of coefficients"),
        ("tf(1, [1 NaN])", "must be finite"),
        ("tf('z')", "discrete-time"),
        ("tf(1, {1})", "numeric vector of coefficients"),
        (
            "step(tf([1 0 0], [1 1]))",
            "needs a proper transfer function",
        ),
        (
            "impulse(tf([1 0 0], [1 1]))",
            "needs a proper transfer function",
        ),
        (
            "lsim(tf([1 0], 1), [1 2], [0 1])",
            "needs a proper transfer function",
        ),
        (
            "lsim(tf(1, [1 1]), [1 2], [0 1 2])",
            "one value for each time",
        ),
        ("pid([1 2])", "must be a real scalar"),
        ("pid(1, 2, 3, 0.1)", "derivative filter"),
        ("bode(tf(1, [1 1]), [0 1])", "Frequencies must be positive"),
        ("bode(tf(1, [1 1]), [-1 1])", "Frequencies must be positive"),
        (
            "tf(1, [1 1]) + [1 2]",
            "only scalars and SISO transfer functions",
        ),
        (
            "tf(1, [1 1]) * eye(2)",
            "only scalars and SISO transfer functions",
        ),
        ("tf(1, [1 1])^0.5", "integer powers"),
        ("1/tf(0)", "Division by a zero transfer function"),
        ("feedback(tf(1, [1 1]), 1, 2)", "sign must be +1"),
        ("step(tf(1, [1 1]), -1)", "final time must be"),
        ("step(tf(1, [1 1]), [0 2 1])", "increasing"),
        ("stepinfo([1 2 3], [0 1])", "same length"),
        ("pole('abc')", "expected a transfer function"),
        ("tf(1, [1 1]) < 2", "not supported for transfer functions"),
    ];
    for (code, message) in cases {
        let e = error(code);
        assert!(e.contains(message), "{code}: {e}");
        assert!(e.contains('^'), "{code}: no caret in {e}");
    }
}

#[test]
fn control_builtins_have_help_and_survive_awkward_calls() {
    // The every_builtin test covers panics for all builtins; here the
    // family's help names each function's usage.
    for name in [
        "tf", "pid", "feedback", "series", "parallel", "pole", "zero", "dcgain", "damp", "step",
        "impulse", "lsim", "stepinfo", "bode", "margin", "pzmap", "tfdata",
    ] {
        let id = odelab::lang::builtins::lookup(name).unwrap_or_else(|| panic!("{name}"));
        let b = odelab::lang::builtins::get(id);
        assert!(b.help.contains(&format!("{name}(")), "{name}: {}", b.help);
    }
    // Plots without outputs run through the figure commands and print nothing.
    assert_eq!(
        run("s = tf('s'); P = 1/(10*s^2 + 20*s + 160); step(P); hold on; step(feedback(pid(200)*P, 1), 0:0.01:5); bode(P); impulse(P); pzmap(P); margin(P); lsim(P, ones(1, 11), 0:0.1:1);"),
        ""
    );
}

#[test]
fn stepinfo_options_and_data_arguments() {
    // MATLAB's documentation: stepinfo(H, 'SettlingTimeThreshold', 0.005)
    // gives 4.8896 for H = tf([8 18 32], [1 6 14 24]); SciPy's dense step
    // (as above) 4.889771042642879, and the 5 %-95 % rise 0.2393067528648358.
    let out = numbers(
        "H = tf([8 18 32], [1 6 14 24]);
         S = stepinfo(H, 'SettlingTimeThreshold', 0.005); fprintf('%.17g\\n', S.SettlingTime);
         S = stepinfo(H, 'RiseTimeLimits', [0.05 0.95]); fprintf('%.17g\\n', S.RiseTime);",
    );
    assert!(close(out[0], 4.8896, 1e-4), "{out:?}");
    assert_close(&out, &[4.889771042642879, 0.2393067528648358], 1e-8);
    // stepinfo(y, t, yfinal, yinit): a step from 1 to 3 sampled as
    // y = 3 - 2 e^-t; by hand the 10 %-90 % rise is ln 9 (exact for the
    // curve; linear interpolation on a 1e-4 grid is within 1e-7).
    let out = numbers(
        "t = 0:1e-4:20; y = 3 - 2*exp(-t); S = stepinfo(y, t, 3, 1); fprintf('%.17g\\n', S.RiseTime, S.Overshoot, S.Undershoot);",
    );
    assert_close(&out, &[9f64.ln(), 0.0, 0.0], 1e-7);
    for (code, message) in [
        (
            "stepinfo(tf(1, [1 1]), 'SettlingTimeThreshold', 2)",
            "between 0 and 1",
        ),
        (
            "stepinfo(tf(1, [1 1]), 'RiseTimeLimits', [0.9 0.1])",
            "RiseTimeLimits",
        ),
        ("stepinfo(tf(1, [1 1]), 'Bogus', 1)", "unknown option"),
        ("stepinfo(tf(1, [1 1]), 'SettlingTimeThreshold')", "pairs"),
    ] {
        let e = error(code);
        assert!(e.contains(message), "{code}: {e}");
    }
}

#[test]
fn step_plots_several_systems_and_returns_one() {
    assert_eq!(
        run("G = tf(1, [1 1]); H = tf(1, [1 2]); step(G, 'r--', H, 0:0.1:1); impulse(G, H);"),
        ""
    );
    let e = error("[y, t] = step(tf(1, [1 1]), tf(1, [1 2]));");
    assert!(e.contains("give one system"), "{e}");
}

#[test]
fn a_ninefold_pole_beyond_the_exact_route_is_still_accurate() {
    // 1/(s+1)^9 (degree 9: floating-point poles, split by rounding by
    // about eps^(1/9)). By hand: step 1 - e^-t sum_{j<9} t^j/j!, impulse
    // t^8 e^-t / 8!.
    let den = [1.0, 9.0, 36.0, 84.0, 126.0, 126.0, 84.0, 36.0, 9.0, 1.0];
    let sys = tf(&[1.0], &den);
    let t = [0.5, 1.0, 5.0, 10.0, 20.0];
    let step: Vec<f64> = t
        .iter()
        .map(|&t: &f64| {
            let mut term = 1.0;
            let mut sum = 0.0;
            for j in 0..9 {
                if j > 0 {
                    term *= t / j as f64;
                }
                sum += term;
            }
            1.0 - (-t).exp() * sum
        })
        .collect();
    let imp: Vec<f64> = t
        .iter()
        .map(|&t: &f64| t.powi(8) * (-t).exp() / 40320.0)
        .collect();
    let y = response::step(&sys, &t).unwrap();
    for (a, b) in y.iter().zip(&step) {
        assert!((a - b).abs() < 1e-12, "{y:?} vs {step:?}");
    }
    let y = response::impulse(&sys, &t).unwrap();
    for (a, b) in y.iter().zip(&imp) {
        assert!((a - b).abs() < 1e-12, "{y:?} vs {imp:?}");
    }
}

#[test]
fn response_plots_draw_into_the_figure_and_leave_hold_as_it_was() {
    let mut interp = odelab::lang::Interp::new(Box::new(std::io::sink()));
    odelab::session::run_source(
        &mut interp,
        "s1 = tf(1, [1 1]); s2 = tf(1, [1 2]);\n\
         step(s1, s2)\n\
         figure\n\
         pzmap(tf([1 3], [1 3 2]))\n\
         figure\n\
         bode(s1)\n",
    )
    .expect("runs");
    let figs = interp.ctx.figures.open();
    assert_eq!(figs.len(), 3);
    // Two step responses held together, then hold released.
    let ax = &figs[0].axes[0];
    assert_eq!(ax.series.len(), 2);
    assert!(!ax.hold, "step(s1, s2) must not leave the axes held");
    // s1's step response 1 - e^{-t} ends near 1 (hand).
    let last = *ax.series[0].y.last().expect("points");
    assert!((last - 1.0).abs() < 0.01, "{last}");
    // pzmap: poles -1, -2 as crosses, zero -3 as a circle.
    let pz = &figs[1].axes[0];
    assert_eq!(pz.series.len(), 2);
    let mut poles = pz.series[0].x.clone();
    poles.sort_by(f64::total_cmp);
    assert!((poles[0] + 2.0).abs() < 1e-9 && (poles[1] + 1.0).abs() < 1e-9);
    assert_eq!(pz.series[1].x, vec![-3.0]);
    assert!(!pz.hold);
    // bode: two panels, magnitude on a log frequency axis.
    let b = &figs[2];
    assert_eq!(b.axes.len(), 2);
    assert_eq!(b.axes[0].xscale, odelab::plot::Scale::Log);
    assert_eq!(b.axes[1].ylabel.as_deref(), Some("Phase (deg)"));
}
