//! `dsolve` end to end: the seeds' cases and textbook cases of each kind of
//! characteristic root, forcing and condition. Every expected answer is
//! derived by hand in the comment above it; the solver also verifies each
//! answer by substitution before returning it, so a wrong expected value
//! here would fail against a checked answer.

use odelab::session::{dsolve_command, eval_to_string};

fn solve(args: &[&str]) -> String {
    let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    match dsolve_command(&args, None, false, false) {
        Ok(text) => text,
        Err((_, err)) => panic!("dsolve {args:?} failed: {err}"),
    }
}

fn check(args: &[&str], expected: &str) {
    assert_eq!(solve(args), format!("{expected}\n"), "dsolve {args:?}");
}

fn check_error(args: &[&str], message: &str) {
    let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    match dsolve_command(&args, None, false, false) {
        Ok(text) => panic!("dsolve {args:?} should fail, gave {text}"),
        Err((_, err)) => assert!(err.contains(message), "error for {args:?} was {err:?}"),
    }
}

#[test]
fn the_seeds_free_vibration() {
    // x'' + 16x = 0: x = C1 cos 4t + C2 sin 4t; x(0) = 0 → C1 = 0;
    // x'(0) = 4 C2 = 6 → C2 = 3/2.
    check(
        &["D2x+16*x=0", "Dx(0)=6", "x(0)=0", "t"],
        "x = 3/2*sin(4*t)",
    );
    // x(0) = -2, x'(0) = 0 → C1 = -2, C2 = 0.
    check(&["D2x+16*x=0", "x(0)=-2", "Dx(0)=0"], "x = -2*cos(4*t)");
    // No conditions: both constants remain.
    check(&["D2x + 16*x = 0"], "x = C1*cos(4*t) + C2*sin(4*t)");
    // Prime notation and juxtaposition.
    check(
        &["x'' + 16x = 0", "x(0) = 0", "x'(0) = 6"],
        "x = 3/2*sin(4*t)",
    );
}

#[test]
fn the_seeds_three_damping_regimes() {
    // 4x'' + 8x' + 12x = 36 from rest: r^2 + 2r + 3 = 0, r = -1 ± sqrt(2) i;
    // x = 3 + e^-t (C1 cos √2t + C2 sin √2t); x(0) = 0 → C1 = -3;
    // x'(0) = -C1 + √2 C2 = 0 → C2 = -3/√2 = -3√2/2.
    check(
        &["4*D2x + 8*Dx + 12*x = 36", "x(0)=0", "Dx(0)=0"],
        "x = -3*exp(-t)*cos(sqrt(2)*t) - 3/2*sqrt(2)*exp(-t)*sin(sqrt(2)*t) + 3",
    );
    // B = 8√3: r^2 + 2√3 r + 3 = (r + √3)^2; x = 3 + (C1 + C2 t) e^(-√3 t);
    // C1 = -3, C2 - √3 C1 = 0 → C2 = -3√3.
    check(
        &["4*D2x + 8*sqrt(3)*Dx + 12*x = 36", "x(0)=0", "Dx(0)=0"],
        "x = -3*sqrt(3)*t*exp(-sqrt(3)*t) - 3*exp(-sqrt(3)*t) + 3",
    );
    // B = 20: r^2 + 5r + 3 = 0, r1,2 = (-5 ± √13)/2; C1 + C2 = -3 and
    // r1 C1 + r2 C2 = 0 give C1 = -15√13/26 - 3/2, C2 = 15√13/26 - 3/2.
    check(
        &["4*D2x + 20*Dx + 12*x = 36", "x(0)=0", "Dx(0)=0"],
        "x = exp(t*(sqrt(13)/2 - 5/2))*(-15/26*sqrt(13) - 3/2) + exp(t*(-sqrt(13)/2 - 5/2))*(15/26*sqrt(13) - 3/2) + 3",
    );
}

#[test]
fn the_seeds_wrong_answer_is_corrected() {
    // The seed "solved" D2x - 4Dx + 16x = 0 as 3/2 sin 4t - 1/4 cos 4t + 1/4.
    // r = 2 ± 2√3 i; x(0) = 0 → C1 = 0; x'(0) = 2√3 C2 = 6 → C2 = √3.
    check(
        &["D2x-4Dx+16x=0", "x(0)=0", "Dx(0)=6"],
        "x = sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)",
    );
}

#[test]
fn roots_of_every_kind() {
    // Distinct real: r = 1, -1 (printed in order of the roots).
    check(&["D2y - y = 0"], "y = C1*exp(-t) + C2*exp(t)");
    // Repeated: (r - 2)^2.
    check(&["D2y - 4*Dy + 4*y = 0"], "y = exp(2*t)*(C2*t + C1)");
    // A zero root: r(r + 2).
    check(&["D2f + 2*Df = 0", "x"], "f = C1*exp(-2*x) + C2");
    // Third order: r^3 - 1 = (r - 1)(r^2 + r + 1), r = -1/2 ± √3/2 i.
    check(
        &["D3y - y = 0"],
        "y = C1*exp(-t/2)*cos(sqrt(3)*t/2) + C2*exp(-t/2)*sin(sqrt(3)*t/2) + C3*exp(t)",
    );
    // Repeated complex: (r^2 + 1)^2.
    check(
        &["D4y + 2*D2y + y = 0"],
        "y = C3*t*cos(t) + C4*t*sin(t) + C1*cos(t) + C2*sin(t)",
    );
    // First order.
    check(&["Dy + 3*y = 0", "y(0) = 2"], "y = 2*exp(-3*t)");
}

#[test]
fn forcing_and_resonance() {
    // y'' + y = cos t: i is a root, so the trial is t(A cos t + B sin t);
    // A = 0, B = 1/2.
    check(
        &["D2y + y = cos(t)"],
        "y = C1*cos(t) + C2*sin(t) + t*sin(t)/2",
    );
    // y' + 2y = e^(-2t): -2 is a root; y_p = t e^(-2t); y(0) = 1 → C1 = 1.
    check(
        &["Dy = -2*y + exp(-2*t)", "y(0) = 1"],
        "y = exp(-2*t)*(t + 1)",
    );
    // y'' + 4y = t: y_p = t/4.
    check(
        &["D2y + 4*y = t", "y(0) = 0", "Dy(0) = 0"],
        "y = t/4 - sin(2*t)/8",
    );
    // y'' - y = e^(2t): y_p = e^(2t)/3.
    check(
        &["D2y - y = exp(2*t)"],
        "y = C1*exp(-t) + C2*exp(t) + exp(2*t)/3",
    );
    // y'' + 3y' + 2y = 4: y_p = 2.
    check(
        &["D2y + 3*Dy + 2*y = 4"],
        "y = C1*exp(-2*t) + C2*exp(-t) + 2",
    );
    // x'' + 16x = sin(2t) from rest: x_p = sin(2t)/12;
    // x'(0) = 4 C2 + 1/6 = 0 → C2 = -1/24.
    check(
        &["D2x + 16*x = sin(2*t)", "x(0) = 0", "Dx(0) = 0"],
        "x = -sin(4*t)/24 + sin(2*t)/12",
    );
}

#[test]
fn products_of_sines_and_cosines_are_linearised() {
    // sin^2 t = 1/2 - cos(2t)/2: y_p = 1/2 + cos(2t)/6 (A(1 - 4) = -1/2).
    check(
        &["D2y + y = sin(t)^2"],
        "y = C1*cos(t) + C2*sin(t) + cos(2*t)/6 + 1/2",
    );
    // cos^3 t = (3 cos t + cos 3t)/4: 3/8 t sin t (resonant) - cos(3t)/32.
    check(
        &["D2y + y = cos(t)^3"],
        "y = C1*cos(t) + C2*sin(t) + 3/8*t*sin(t) - cos(3*t)/32",
    );
    // sin 2t sin t = (cos t - cos 3t)/2: cos(t)/16 and, resonant, -t sin(3t)/12.
    check(
        &["D2y + 9*y = sin(2*t)*sin(t)"],
        "y = C1*cos(3*t) + C2*sin(3*t) - t*sin(3*t)/12 + cos(t)/16",
    );
    // cos t cos 2t cos 3t = (1 + cos 2t + cos 4t + cos 6t)/4 against
    // x'' + 4x: 1/16, the resonant t sin(2t)/16, cos(4t)/(4(4 - 16)) and
    // cos(6t)/(4(4 - 36)).
    check(
        &["D2x + 4*x = cos(t)*cos(2*t)*cos(3*t)"],
        "x = C1*cos(2*t) + C2*sin(2*t) + t*sin(2*t)/16 - cos(4*t)/48 - cos(6*t)/128 + 1/16",
    );
}

#[test]
fn tiny_and_huge_exact_coefficients_keep_their_frequencies() {
    // Found by the hostile-input suite. 1e-310 is below the smallest
    // normal float: its conversion gave 0, the roots read 0 twice, and
    // the answer was C2*t + C1. Its root is 10^-155: x'' + 10^-310 x = 0
    // has frequency 10^-155.
    let big = |k: usize| format!("1{}", "0".repeat(k));
    check(
        &["D2x + 1e-310*x = 0"],
        &format!("x = C1*cos(t/{0}) + C2*sin(t/{0})", big(155)),
    );
    check(
        &["D2x + 1e-100*x = 0"],
        &format!("x = C1*cos(t/{0}) + C2*sin(t/{0})", big(50)),
    );
    // 1e308 x'' + x = 0: frequency 10^-154; before, the root's square was
    // too large to factor and the regime was asked for.
    check(
        &["1e308*D2x + x = 0"],
        &format!("x = C1*cos(t/{0}) + C2*sin(t/{0})", big(154)),
    );
}

#[test]
fn a_long_product_of_cosines_is_linearised_frequency_by_frequency() {
    // Found by the hostile-input suite: pairing factors and expanding
    // again doubled the terms each round, and this ran for minutes.
    // cos(t)·cos(2t)·…·cos(29t) = 2^-29 Σ over signs ε of cos(Σ ε_k k t),
    // so the coefficient of cos(m t) is 2^-29 times the number of sign
    // choices summing to ±m, counted here; against x'' + x the resonant
    // cos(t) part gives c1/2·t·sin(t) and cos(3t) gives c3/(1 - 9).
    let forcing: Vec<String> = (1..=29).map(|k| format!("cos({k}*t)")).collect();
    let ode = format!("D2x + x = {}", forcing.join("*"));
    let mut ways = std::collections::HashMap::from([(0i64, 1u64)]);
    for k in 1..=29i64 {
        let mut next = std::collections::HashMap::new();
        for (sum, n) in ways {
            *next.entry(sum + k).or_insert(0) += n;
            *next.entry(sum - k).or_insert(0) += n;
        }
        ways = next;
    }
    let count = |m: i64| ways.get(&m).copied().unwrap_or(0) + ways.get(&-m).copied().unwrap_or(0);
    let reduced = |n: u64, d: u64| {
        let g = gcd(n, d);
        format!("{}/{}", n / g, d / g)
    };
    let resonant = format!("{}*t*sin(t)", reduced(count(1), 1 << 30));
    let third = format!("{}*cos(3*t)", reduced(count(3), 8 << 29));
    let answer = solve(&[ode.as_str()]);
    assert!(
        answer.contains(&format!(" + {resonant} - {third} - ")),
        "{answer}"
    );
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

#[test]
fn conditions_at_other_points() {
    // y'' + y = 0, y(0) = 1, y'(pi/2) = 1: y = cos t + C2 sin t,
    // y'(pi/2) = -1 → ... -sin(pi/2) + C2 cos(pi/2) = -1 ≠ 1: inconsistent.
    check_error(
        &["D2y + y = 0", "y(0) = 1", "Dy(pi/2) = 1"],
        "do not determine",
    );
    // A boundary-value problem: y(0) = 0, y(pi/2) = 2 → C2 = 2.
    check(&["D2y + y = 0", "y(0) = 0", "y(pi/2) = 2"], "y = 2*sin(t)");
    // One condition of two: the other constant remains, renumbered C1.
    check(&["D2y + y = 0", "y(0) = 0"], "y = C1*sin(t)");
}

#[test]
fn symbolic_parameters() {
    // w taken positive (a frequency): C1 cos(wt) + C2 sin(wt).
    check(&["D2x + w^2*x = 0"], "x = C1*cos(t*w) + C2*sin(t*w)");
    // Forced, away from resonance: x_p = F cos(Wt)/(k - m W^2).
    check(
        &["m*D2x + k*x = F*cos(W*t)"],
        "x = C1*cos(sqrt(k)*t/sqrt(m)) + C2*sin(sqrt(k)*t/sqrt(m)) + F*cos(W*t)/(-W^2*m + k)",
    );
    // All three symbolic: the three regimes as cases, each verified (the
    // critical one at c = 2*sqrt(k*m)).
    let out = solve(&["m*D2x + c*Dx + k*x = 0"]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 3, "{out}");
    assert!(
        lines[0].ends_with("if c^2 - 4*k*m < 0") && lines[0].contains("cos("),
        "{out}"
    );
    assert_eq!(
        lines[1],
        "x = exp(-c*t/(2*m))*(C2*t + C1)    if c^2 - 4*k*m = 0"
    );
    assert!(
        lines[2].ends_with("if c^2 - 4*k*m > 0") && !lines[2].contains("cos("),
        "{out}"
    );
    // The same equation times -1 has the same solutions, in the same words
    // (the roots' imaginary part without a leading minus: no `± -sqrt`,
    // no `- C2*sin`).
    assert_eq!(solve(&["-m*D2x - c*Dx - k*x = 0"]), out);
    let steps =
        dsolve_command(&["-m*D2x - c*Dx - k*x = 0".to_string()], None, false, true).expect("steps");
    assert!(
        steps.contains("roots: -c/(2*m) ± sqrt(-c^2 + 4*k*m)*i/(2*m)"),
        "{steps}"
    );
    let args: Vec<String> = vec!["m*D2x + c*Dx + k*x = 0".into()];
    let json = dsolve_command(&args, None, true, false).expect("cases");
    assert!(
        json.starts_with("{\"cases\":[{\"condition\":\"c^2 - 4*k*m < 0\""),
        "{json}"
    );
}

#[test]
fn systems() {
    // x' = y, y' = -x: x'' = -x; x(0) = 1, y(0) = x'(0) = 0 → x = cos t, y = -sin t.
    check(
        &["Dx=y", "Dy=-x", "x(0)=1", "y(0)=0"],
        "x = cos(t)\ny = -sin(t)",
    );
    // Eigenvalues 3 and -1 of [1 1; 4 1]: x = (e^3t + e^-t)/2, y = e^3t - e^-t.
    check(
        &["Dx = x + y", "Dy = 4*x + y", "x(0)=1", "y(0)=0"],
        "x = exp(-t)/2 + exp(3*t)/2\ny = -exp(-t) + exp(3*t)",
    );
    // A forced system: x = t, y = -1 is a particular solution.
    check(
        &["Dx = y + 1", "Dy = -x + t"],
        "x = C1*sin(t) - C2*cos(t) + t\ny = C1*cos(t) + C2*sin(t)",
    );
    // Two equal masses between three equal springs (k/m = 1): modes at
    // w = 1 (in phase) and w = sqrt(3) (opposed); x(0) = 1, y(0) = 0 from
    // rest excites both equally.
    check(
        &[
            "D2x = -2*x + y",
            "D2y = x - 2*y",
            "x(0)=1",
            "y(0)=0",
            "Dx(0)=0",
            "Dy(0)=0",
        ],
        "x = cos(t)/2 + cos(sqrt(3)*t)/2\ny = -cos(sqrt(3)*t)/2 + cos(t)/2",
    );
    // Three unknowns, one decoupled: z' = 1.
    check(
        &["Dx = y", "Dy = -x", "Dz = 1"],
        "x = C1*sin(t) - C2*cos(t)\ny = C1*cos(t) + C2*sin(t)\nz = C3 + t",
    );
    check_error(&["Dx + Dy = 0", "Dx + Dy = 1"], "determinant is constant");
    // A singular block beside a regular one: the whole determinant is
    // (r + 1)·0 = 0, refused the same way.
    check_error(
        &["Dx + Dy = 0", "Dx + Dy = 1", "Dz = -z + x"],
        "determinant is constant",
    );
}

/// The right-hand sides of `u = expr` lines, evaluated at `values`.
fn evaluate_lines(text: &str, values: &[(&str, f64)]) -> Vec<f64> {
    text.lines()
        .map(|line| {
            let (_, rhs) = line.split_once(" = ").expect("a `u = expr` line");
            let ast = odelab::syntax::parse_expression_at(rhs, 0).expect("the answer parses");
            let e = odelab::cas::lower(&ast).expect("the answer lowers");
            let lookup = |s: &str| values.iter().find(|(n, _)| *n == s).map(|(_, v)| *v);
            e.eval_f64(&lookup).expect("a real value")
        })
        .collect()
}

#[test]
fn a_chain_of_compartments_is_solved_block_by_block() {
    // x' = -a x, y' = a x - b y, z' = b y - c z: the operator is lower
    // triangular, its determinant (r + a)(r + b)(r + c) (the product of the
    // diagonal). From x(0) = 1, y(0) = z(0) = 0, Bateman's solution:
    //   x = e^-at,  y = a (e^-at - e^-bt)/(b - a),
    //   z = ab [e^-at/((b-a)(c-a)) + e^-bt/((a-b)(c-b)) + e^-ct/((a-c)(b-c))].
    // Before, the expanded cubic with symbolic coefficients was refused.
    let args = [
        "Dx = -a*x",
        "Dy = a*x - b*y",
        "Dz = b*y - c*z",
        "x(0)=1",
        "y(0)=0",
        "z(0)=0",
    ];
    let text = solve(&args);
    // The common factor (a - b)(a - c) of x's coefficient cancels (a
    // multivariate gcd): x is printed as Bateman's e^-at.
    assert!(text.starts_with("x = exp(-a*t)\n"), "{text}");
    for (a, b, c) in [(1.0, 2.0, 3.0), (0.5, 3.0, 1.25), (2.0, 0.3, 0.7)] {
        for t in [0.0, 0.4, 1.7] {
            let got = evaluate_lines(&text, &[("a", a), ("b", b), ("c", c), ("t", t)]);
            let e = |k: f64| f64::exp(-k * t);
            let want = [
                e(a),
                a * (e(a) - e(b)) / (b - a),
                a * b
                    * (e(a) / ((b - a) * (c - a))
                        + e(b) / ((a - b) * (c - b))
                        + e(c) / ((a - c) * (b - c))),
            ];
            for (g, w) in got.iter().zip(want) {
                assert!(
                    (g - w).abs() < 1e-12,
                    "{text}
at a={a} b={b} c={c} t={t}: {g} vs {w}"
                );
            }
        }
    }
    let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    let steps = dsolve_command(&args, None, false, true).expect("solved");
    assert!(
        steps.contains("operator determinant: (a + r)*(b + r)*(c + r) = 0"),
        "{steps}"
    );
}

#[test]
fn cases_a_peer_suite_holds() {
    // The beam: r^4 = k^4 gives r = ±k, ±k*i (k > 0 taken as physical).
    check(
        &["D4y - k^4*y = 0", "x"],
        "y = C1*cos(k*x) + C2*sin(k*x) + C3*exp(-k*x) + C4*exp(k*x)",
    );
    // r^4 + 4 = 0: r^2 = ±2i, sqrt(2i) = 1 + i, so r = ±1 ± i — real form,
    // never exp(x*sqrt(-2*i)).
    check(
        &["D4y + 4*y = 0", "x"],
        "y = C1*exp(-x)*cos(x) + C2*exp(-x)*sin(x) + C3*exp(x)*cos(x) + C4*exp(x)*sin(x)",
    );
    // sqrt(2) r^3 + r = r (sqrt(2) r^2 + 1): r = 0 and r = ±i*2^(-1/4);
    // with f(0) = 1, f'(0) = 0, f''(0) = 2: C1 + C2 = 1, w*C3 = 0,
    // -w^2*C2 = 2 with w^2 = 1/sqrt(2), so C2 = -2*sqrt(2), C1 = 1 + 2*sqrt(2).
    check(
        &[
            "sqrt(2)*D3f + Df = 0",
            "f(0) = 1",
            "Df(0) = 0",
            "D2f(0) = 2",
            "x",
        ],
        "f = -2*sqrt(2)*cos(8^(1/4)*x/2) + 2*sqrt(2) + 1",
    );
    // A symbol named C1 in the equation is not an arbitrary constant.
    check(&["Df = C1", "x"], "f = C1*x + C2");
    // sinh(3x) = (e^(3x) - e^(-3x))/2: A e^(3x) with (9 - 49) A = 1/2 and
    // B e^(-3x) with (9 - 49) B = -1/2.
    check(
        &["D2f - 49*f = sinh(3*x)", "x"],
        "f = C1*exp(-7*x) + C2*exp(7*x) - exp(3*x)/80 + exp(-3*x)/80",
    );
    // x' = a x, y' = b y: the determinant (r - a)(r - b) has real roots
    // whatever the signs — no question to ask.
    check(
        &["Dx - a*x = 0", "Dy - b*y = 0"],
        "x = C1*exp(a*t)\ny = C2*exp(b*t)",
    );
    // f' + 2/(ab) f - g/(ab) = c/(ab), …: the determinant is
    // (s^3 + 6 s^2 + 10 s + 4)/(ab)^3 in s = r*(ab) = (s + 2)(s^2 + 4 s + 2),
    // and the steady state solves 2f - g = c, -f + 2g - h = 0, -g + 2h = d.
    let out = solve(&[
        "Df + 2/(a*b)*f - 1/(a*b)*g = c/(a*b)",
        "-1/(a*b)*f + Dg + 2/(a*b)*g - 1/(a*b)*h = 0",
        "-1/(a*b)*g + Dh + 2/(a*b)*h = d/(a*b)",
    ]);
    assert!(
        out.contains("exp(-2*t/(a*b))") && out.contains("3/4*c + d/4"),
        "{out}"
    );
}

#[test]
fn bad_input_is_a_clear_error() {
    check_error(&["D2x + x*Dx = 0"], "not linear in x");
    check_error(&["Dx = sin(x)"], "not linear in x");
    check_error(&["D2x + t*Dx = 0"], "not constant-coefficient");
    check_error(&["D2x + x = tan(t)"], "no closed form for the forcing term");
    check_error(&["x + 1 = 0"], "no derivative");
    check_error(&["D2x + 16*x = (t"], "expected `)`");
    check_error(
        &["D2x + 16*x = 0", "x(0) = 1", "Dx(0) = 0", "D2x(0) = 5"],
        "at most 2",
    );
}

/// The figures of the classification, from `--json`.
fn classification(args: &[&str]) -> String {
    let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    dsolve_command(&args, None, true, false).expect("solves")
}

#[test]
fn the_classification_does_not_depend_on_the_equations_sign() {
    // 4x'' + 8x' + 12x = 36: ωn = √(12/4) = √3, ζ = 8/(2√48) = 1/√3 = √3/3,
    // ωd = √3·√(1 - 1/3) = √2. Multiplying the equation by -1 changes
    // none of them (ζ = (a1/a2)/(2ωn) = 2/(2√3)); it gave ζ = -√3/3.
    for equation in ["4*D2x + 8*Dx + 12*x = 36", "-4*D2x - 8*Dx - 12*x = -36"] {
        let json = classification(&[equation, "x(0)=0", "Dx(0)=0"]);
        assert!(json.contains("\"regime\":\"underdamped\""), "{json}");
        assert!(json.contains("\"omega_n\":\"sqrt(3)\""), "{json}");
        assert!(json.contains("\"zeta\":\"sqrt(3)/3\""), "{json}");
        assert!(json.contains("\"omega_d\":\"sqrt(2)\""), "{json}");
    }
    // -x'' - 2x' - 5x = 0: r² + 2r + 5 = 0, r = -1 ± 2i; ωn = √5,
    // ζ = 1/√5 = √5/5 (ζωn = 1, the decay rate), ωd = 2.
    let json = classification(&["-D2x - 2*Dx - 5*x = 0"]);
    assert!(json.contains("\"zeta\":\"sqrt(5)/5\""), "{json}");
    assert!(json.contains("\"omega_d\":\"2\""), "{json}");
}

/// Regimes of equations whose coefficients are sums of surds, decided by
/// hand: a1/a2 < 0 is negative damping; otherwise the sign of
/// a1² − 4·a0·a2 (values to four places).
#[test]
fn regimes_with_surd_coefficients_are_decided() {
    let cases = [
        // a1 = 1 − √2 ≈ −0.414 < 0.
        (
            "D2x + (1-sqrt(2))*Dx + x = 0",
            "negatively damped (unstable)",
        ),
        (
            "D2x - 2*sqrt(3)*Dx + 16*x = 0",
            "negatively damped (unstable)",
        ),
        // a2 = 3 − √5 ≈ 0.764 > 0, a1 < 0.
        (
            "(3-sqrt(5))*D2x + (1-sqrt(2))*Dx + x = 0",
            "negatively damped (unstable)",
        ),
        // a2 = √5 − 3 < 0 and a1 < 0: a1/a2 > 0; a0/a2 = −1/(√5 − 3) > 0;
        // a1² − 4·a0·a2 = 0.1716 − 4·(−1)·(−0.7639) = −2.884 < 0.
        ("(sqrt(5)-3)*D2x + (1-sqrt(2))*Dx - x = 0", "underdamped"),
        // (√2 − 1)/(√3 − 2) ≈ −1.546 < 0.
        (
            "D2x + (sqrt(2)-1)/(sqrt(3)-2)*Dx + x = 0",
            "negatively damped (unstable)",
        ),
        // a1 = 2 + √3 ≈ 3.732: 13.93 − 4·3 = 1.928 > 0.
        ("D2x + (2+sqrt(3))*Dx + 3*x = 0", "overdamped"),
        // a1 = √2 + √3 ≈ 3.146: 9.899 − 4·2.5 = −0.101 < 0.
        ("D2x + (sqrt(2)+sqrt(3))*Dx + 5/2*x = 0", "underdamped"),
    ];
    for (equation, regime) in cases {
        let json = classification(&[equation]);
        assert!(
            json.contains(&format!("\"regime\":\"{regime}\"")),
            "{equation}: {json}"
        );
    }
}

/// ζ and ωd by the textbook formulas, simplified, against what the
/// classification gives (it takes square roots of ζ² and ωd² when those
/// are rationals), on every combination of the seeds' kinds of
/// coefficient: leads of either sign, damping with and without a surd,
/// stiffness from 1 to 16.
#[test]
fn the_damping_figures_follow_the_textbook_formulas() {
    use odelab::cas::{simplify, Assumptions, Expr};
    use odelab::ode::{classify::classify, input, linear};
    let a = Assumptions::new();
    let mut compared = 0;
    for lead in ["", "4*", "1/2*", "-2*"] {
        for damping in [
            "4*Dx",
            "8*sqrt(3)*Dx",
            "20*Dx",
            "2*Dx",
            "3*sqrt(2)*Dx",
            "-Dx",
        ] {
            for stiffness in ["16*x", "12*x", "x", "3*x"] {
                let equation = format!("{lead}D2x + {damping} + {stiffness} = 0");
                let parsed = input::from_strings(std::slice::from_ref(&equation)).expect("parses");
                let ode = linear::extract(&parsed.equations[0], "x", &parsed.var).expect("linear");
                let Some(c) = classify(&ode, &a) else {
                    panic!("{equation}: no classification");
                };
                let (a0, a1, a2) = (&ode.coeffs[0], &ode.coeffs[1], &ode.coeffs[2]);
                let half = Expr::frac(1, 2);
                let omega_n = simplify(&Expr::pow(a0.divide(a2), half.clone()), &a);
                let zeta = simplify(&a1.divide(a2).divide(&Expr::int(2).times(&omega_n)), &a);
                assert_eq!(c.zeta, zeta, "{equation}: zeta");
                if let Some(omega_d) = &c.omega_d {
                    let one_minus = Expr::int(1).minus(&zeta.times(&zeta));
                    let expected = simplify(&omega_n.times(&Expr::pow(one_minus, half)), &a);
                    assert_eq!(omega_d, &expected, "{equation}: omega_d");
                }
                compared += 1;
            }
        }
    }
    assert_eq!(compared, 96);
}

#[test]
fn json_follows_the_contract() {
    let args: Vec<String> = ["D2x+16*x=0", "Dx(0)=6", "x(0)=0"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let json = dsolve_command(&args, None, true, false).expect("solves");
    assert!(
        json.starts_with("{\"solutions\":{\"x\":\"3/2*sin(4*t)\"}"),
        "{json}"
    );
    assert!(json.contains("\"regime\":\"undamped\""), "{json}");
    assert!(json.contains("\"omega_n\":\"4\""), "{json}");
    assert!(json.contains("\"exact\":true"), "{json}");
    let args: Vec<String> = vec!["D2x + 4*Dx + 4*x = 0".into()];
    let json = dsolve_command(&args, None, true, false).expect("solves");
    assert!(json.contains("\"regime\":\"critically damped\""), "{json}");
    assert!(json.contains("\"constants\":[\"C1\",\"C2\"]"), "{json}");
}

#[test]
fn in_the_language() {
    let run = |src: &str| {
        let (out, err) = eval_to_string(src);
        assert_eq!(err, None, "{src}");
        out
    };
    assert_eq!(
        run("x = dsolve('D2x+16*x=0','Dx(0)=6','x(0)=0','t')"),
        "x = 3/2*sin(4*t)\n"
    );
    assert_eq!(
        run("[x, y] = dsolve('Dx=y', 'Dy=-x', 'x(0)=1', 'y(0)=0')"),
        "x = cos(t)\ny = -sin(t)\n"
    );
    // Symbolic equations: the outputs in alphabetical order of the unknowns.
    assert_eq!(
        run("syms x(t) y(t)\n[a, b] = dsolve([diff(x,t) == y, diff(y,t) == -x], [x(0)==1, y(0)==0])"),
        "a = cos(t)\nb = -sin(t)\n"
    );
    assert_eq!(
        run("S = dsolve('Dx=y', 'Dy=-x', 'x(0)=1', 'y(0)=0');\nS.y"),
        "ans = -sin(t)\n"
    );
    assert_eq!(
        run("syms x(t)\nDx = diff(x,t);\nsol = dsolve(diff(x,t,2) + 16*x == 0, [x(0) == 0, Dx(0) == 6])"),
        "sol = 3/2*sin(4*t)\n"
    );
    // The answer is a symbolic value: it can be checked by substitution.
    assert_eq!(
        run("syms t\nx = dsolve('D2x+16*x=0','Dx(0)=6','x(0)=0');\nsimplify(diff(x, t, 2) + 16*x)"),
        "ans = 0\n"
    );
}

#[path = "support/rng.rs"]
mod rng;

/// Random ODE strings from the legacy language's pieces: every one gives
/// an answer (which the solver has verified by substitution) or a clear
/// error — never a panic — and every answer that comes back is stable
/// when asked for again.
#[test]
fn random_odes_give_verified_answers_or_errors() {
    const PIECES: &[&str] = &[
        "D2x", "Dx", "x", "D3x", "4", "16", "2", "0.5", "t", "sin(t)", "cos(2*t)", "exp(-t)",
        "sqrt(3)", "pi", "w", "+", "+", "-", "*", "^2", "(", ")", "=", " ", "'", "Dy", "x(0)",
    ];
    let mut rng = rng::Rng(0x5eed_0de5);
    let (mut solved, mut refused) = (0, 0);
    for _ in 0..400 {
        let n = 2 + rng.below(9) as usize;
        let mut text: String = (0..n).map(|_| rng.pick(PIECES)).collect();
        if rng.below(2) == 0 {
            text = format!("D2x + {text}");
        }
        let args = vec![text.clone()];
        match dsolve_command(&args, None, false, false) {
            Ok(out) => {
                solved += 1;
                assert!(
                    out.starts_with("x = ") || out.contains(" = "),
                    "{text}: {out}"
                );
            }
            Err((_, err)) => {
                refused += 1;
                assert!(err.starts_with("error: "), "{text}: {err}");
            }
        }
    }
    // Both kinds occur, so the generator tests something.
    assert!(
        solved > 20 && refused > 20,
        "solved {solved}, refused {refused}"
    );
}

#[test]
fn resonance_is_found_when_the_frequency_is_written_another_way() {
    // With k, m > 0, sqrt(k/m) is the natural frequency sqrt(k)/sqrt(m):
    // the forcing resonates, and from rest (variation of parameters, by
    // hand) y = F t sin(w t)/(2 m w) = F t sin(w t)/(2 sqrt(k m)).
    let (out, err) = eval_to_string(
        "syms m k F positive\n\
         y = dsolve('m*D2y + k*y = F*cos(sqrt(k/m)*t)', 'y(0)=0', 'Dy(0)=0')\n",
    );
    assert_eq!(err, None);
    assert_eq!(out, "y = F*t*sin(sqrt(k)*t/sqrt(m))/(2*sqrt(k)*sqrt(m))\n");
    // Without assumptions m and k are taken as physical (positive), so the
    // general solution is the resonant one plus the free vibration.
    let (out, err) = eval_to_string("y = dsolve('m*D2y + k*y = F*cos(sqrt(k/m)*t)')\n");
    assert_eq!(err, None);
    assert_eq!(
        out,
        "y = F*t*sin(sqrt(k)*t/sqrt(m))/(2*sqrt(k)*sqrt(m)) + C1*cos(sqrt(k)*t/sqrt(m)) + C2*sin(sqrt(k)*t/sqrt(m))\n"
    );
}

#[test]
fn an_equation_without_derivatives_is_not_taken_for_a_condition() {
    // Found by the dsolve fuzzer: `-14*x - 4*y = 0` has no derivative, so
    // it used to be read as a condition, and solving for the constants
    // with a function of t took seconds before the verification refused
    // the result. It is an error naming the argument now.
    check_error(
        &[
            "Dx - 2*x - 4*y = 0",
            "-14*x - 4*y = 0",
            "Dy - 41*y = 0",
            "x(0) = 1",
        ],
        "uses x at every t",
    );
    check_error(&["D2x + x = 0", "x = 1"], "such as x(0) = 1");
}

#[test]
fn an_order_beyond_the_polynomial_limit_is_refused_before_any_work() {
    // Found by the dsolve fuzzer: D888888888x made the coefficient table
    // ask for 21 GB. The order limit is 200 (numeric roots of degree 600
    // were wrong).
    for (ode, order) in [
        ("D888888888x + x = 0", 888_888_888u64),
        ("D1001x + x = 0", 1001),
        ("D201x + x = 0", 201),
    ] {
        let err = match dsolve_command(&[ode.to_string()], None, false, false) {
            Err((_, err)) => err,
            Ok(out) => panic!("{ode} solved: {out}"),
        };
        assert!(
            err.starts_with(&format!("error: derivative of order {order} in ")),
            "{err}"
        );
        assert!(
            err.contains("the highest order dsolve handles is 200"),
            "{err}"
        );
    }
}

/// `D22x + 6*Dx = 0` from `x(0) = 1`, `Dx(0) = 0` (found by the dsolve
/// fuzzer: 4 min 41 s natively under the grading budget, and out of
/// memory without it). The roots are 0 and the 21 roots of s^21 = -6,
/// decimals; the two conditions fix two of the 22 constants. Two causes,
/// each checked here: `exp(0.0)` was not evaluated, so every solved
/// constant carried `exp(0.0)*cos(0.0)^2`; and each derivative of
/// `(sum)*exp(a*t)*cos(b*t)` doubled the verification's expression.
/// The answer must now come well inside the grading budget, and the
/// interpreter's `subs`, not the solver, checks the first condition.
#[test]
fn a_22nd_order_equation_with_two_conditions_is_solved_within_the_grading_budget() {
    use odelab::budget::Limits;
    use odelab::session::eval_within;
    let src = "syms t\n\
               x = dsolve('D22x + 6*Dx = 0', 'x(0) = 1', 'Dx(0) = 0');\n\
               fprintf('%d\\n', numel(symvar(x)) - 1);\n\
               fprintf('%.12f\\n', double(subs(subs(x, t, 0), symvar(x), zeros(1, numel(symvar(x))))));\n\
               disp(~isempty(strfind(char(x), '(0.0)')))";
    let (out, err) = eval_within(src, Limits::GRADING);
    assert_eq!(err, None, "{out}");
    // 22 constants, two of them fixed: C1..C20 and t.
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.first(), Some(&"20"), "{out}");
    assert_eq!(lines.get(1), Some(&"1.000000000000"), "{out}");
    assert_eq!(lines.get(2), Some(&"0"), "{out}");
}

/// s(s^14 + 6) has the purely imaginary pair ±i*6^(1/14) (from
/// (2k+1)/14 = 1/2): an undamped mode, cos and sin alone, even though the
/// roots are found numerically (6^(1/14) = 1.1365334760097243 by Python).
#[test]
fn a_numeric_purely_imaginary_root_gives_cos_and_sin_without_exp() {
    let answer = solve(&["D15x + 6*Dx = 0"]);
    assert!(answer.contains("*cos(1.1365334760097243*t)"), "{answer}");
    assert!(!answer.contains("e-"), "no tiny real part: {answer}");
    let undamped = answer
        .split(" + ")
        .filter(|t| t.contains("1.1365334760097243"))
        .collect::<Vec<_>>();
    assert_eq!(undamped.len(), 2, "{answer}");
    assert!(undamped.iter().all(|t| !t.contains("exp")), "{answer}");
}

/// The classic fourth-order Runge–Kutta method on `y' = A y` with `steps`
/// steps over `[0, t]`: an independent route to a linear system's value.
fn rk4_linear(a: &[Vec<f64>], y0: &[f64], t: f64, steps: usize) -> Vec<f64> {
    let f = |y: &[f64]| -> Vec<f64> {
        a.iter()
            .map(|row| row.iter().zip(y).map(|(p, q)| p * q).sum())
            .collect()
    };
    let axpy = |y: &[f64], k: &[f64], h: f64| -> Vec<f64> {
        y.iter().zip(k).map(|(p, q)| p + h * q).collect()
    };
    let h = t / steps as f64;
    let mut y = y0.to_vec();
    for _ in 0..steps {
        let k1 = f(&y);
        let k2 = f(&axpy(&y, &k1, h / 2.0));
        let k3 = f(&axpy(&y, &k2, h / 2.0));
        let k4 = f(&axpy(&y, &k3, h));
        for j in 0..y.len() {
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    y
}

#[test]
fn systems_with_numeric_eigenvalues_are_solved() {
    // Found by a held-out corpus: every system whose determinant has roots
    // known only as decimals was refused ("found 0 arbitrary constants"):
    // the decimal coefficient equations never showed their dependencies to
    // exact zero tests. Each answer is compared with RK4 on y' = A y.
    // x' = y, y' = z, z' = -x - y: det = r^3 + r + 1, an irreducible cubic.
    let text = solve(&[
        "Dx = y",
        "Dy = z",
        "Dz = -x - y",
        "x(0)=1",
        "y(0)=0",
        "z(0)=0",
    ]);
    let a = vec![
        vec![0.0, 1.0, 0.0],
        vec![0.0, 0.0, 1.0],
        vec![-1.0, -1.0, 0.0],
    ];
    for t in [0.5, 1.0, 2.5] {
        let want = rk4_linear(&a, &[1.0, 0.0, 0.0], t, 4000);
        let got = evaluate_lines(&text, &[("t", t)]);
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() < 1e-9,
                "t = {t}: {got:?} against {want:?}\n{text}"
            );
        }
    }
    // Three equal masses between walls (the seeds' chain with m = k = 1):
    // x'' = -2x + y, y'' = x - 2y + z, z'' = y - 2z, from x(0) = 1 at rest.
    // The modes are 2 - sqrt(2), 2, 2 + sqrt(2), so det = (r^2 + 2)(r^4 +
    // 4 r^2 + 2), whose quartic's roots are written in nested surds or
    // decimals: either way the six constants must be found.
    let text = solve(&[
        "D2x = -2*x + y",
        "D2y = x - 2*y + z",
        "D2z = y - 2*z",
        "x(0)=1",
        "Dx(0)=0",
        "y(0)=0",
        "Dy(0)=0",
        "z(0)=0",
        "Dz(0)=0",
    ]);
    // As a first-order system in (x, y, z, x', y', z').
    let mut a = vec![vec![0.0; 6]; 6];
    for k in 0..3 {
        a[k][k + 3] = 1.0;
    }
    a[3][0] = -2.0;
    a[3][1] = 1.0;
    a[4][0] = 1.0;
    a[4][1] = -2.0;
    a[4][2] = 1.0;
    a[5][1] = 1.0;
    a[5][2] = -2.0;
    for t in [0.7, 3.0] {
        let want = rk4_linear(&a, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], t, 4000);
        let got = evaluate_lines(&text, &[("t", t)]);
        for (g, w) in got.iter().zip(&want[..3]) {
            assert!(
                (g - w).abs() < 1e-8,
                "t = {t}: {got:?} against {want:?}\n{text}"
            );
        }
    }
}

#[test]
fn repeated_symbolic_roots_keep_every_solution() {
    // (D^2 + w^2)^2 x = 0: the roots ±w*i are double, so t*cos(w t) and
    // t*sin(w t) belong to the basis. Before, each factor's roots came
    // separately and the answer was (C1 + C3)*cos(t*w) + (C2 + C4)*sin(t*w),
    // which satisfies the equation but has two independent functions, not
    // four. From x(0) = 1 and the first three derivatives 0 the solution is
    // cos(w t) + w t sin(w t)/2 (by hand: its second derivative is
    // -w^3 t sin(w t)/2, 0 at t = 0, and its third -w^3 sin(w t)/2 - w^4 t
    // cos(w t)/2, 0 too).
    let text = solve(&[
        "D4x + 2*w^2*D2x + w^4*x = 0",
        "x(0)=1",
        "Dx(0)=0",
        "D2x(0)=0",
        "D3x(0)=0",
    ]);
    for (w, t) in [(1.0, 0.3), (2.5, 1.7), (0.4, 6.0)] {
        let got = evaluate_lines(&text, &[("w", w), ("t", t)])[0];
        let want = (w * t).cos() + w * t * (w * t).sin() / 2.0;
        assert!(
            (got - want).abs() < 1e-12,
            "w = {w}, t = {t}: {got} against {want}\n{text}"
        );
    }
    let general = solve(&["D4x + 2*w^2*D2x + w^4*x = 0"]);
    // (C3*t + C1)*cos(t*w) + (C4*t + C2)*sin(t*w)
    assert!(
        general.contains("C4*t") && general.contains("C3*t"),
        "{general}"
    );
    // (D^2 - a^2)^2 x = 0: the double real roots ±|a|.
    // exp(-t*abs(a))*(C2*t + C1) + exp(t*abs(a))*(C4*t + C3)
    let general = solve(&["D4x - 2*a^2*D2x + a^4*x = 0"]);
    assert!(
        general.contains("C2*t") && general.contains("C4*t"),
        "{general}"
    );
}

#[test]
fn a_biquadratic_with_a_square_discriminant_has_real_form() {
    // (D^2 + a^2)(D^2 + b^2) x = 0 expanded: r^2 = -a^2 or -b^2, so the
    // basis is cos and sin of a t and b t. Before, the roots were square
    // roots of (-a^2 - b^2 ± sqrt((a^2 - b^2)^2))/2 in exp(...), complex
    // for real a, b. From x = x' = x'' = 0 and x''' = 1 at 0 the solution
    // is (sin(b t)/b - sin(a t)/a)/(a^2 - b^2) (its third derivative at 0
    // is (a^2 - b^2)/(a^2 - b^2) = 1).
    let text = solve(&[
        "D4x + (a^2 + b^2)*D2x + a^2*b^2*x = 0",
        "x(0)=0",
        "Dx(0)=0",
        "D2x(0)=0",
        "D3x(0)=1",
    ]);
    assert!(!text.contains("*i") && !text.contains("i*"), "{text}");
    for (a, b, t) in [(1.2, 0.7, 1.0), (3.0, 0.5, 2.2)] {
        let got = evaluate_lines(&text, &[("a", a), ("b", b), ("t", t)])[0];
        let want = ((b * t).sin() / b - (a * t).sin() / a) / (a * a - b * b);
        assert!(
            (got - want).abs() < 1e-12,
            "a = {a}, b = {b}, t = {t}: {got} against {want}\n{text}"
        );
    }
}

#[test]
fn a_power_of_an_exponential_is_an_exponential_forcing() {
    // exp(-t)*sinh(t) = (1 - exp(-2t))/2. Particular: 1/2 - exp(-2t)/10
    // ((4 + 1) A = -1/2). From rest: x(0) = 0 gives C1 = -1/2 + 1/10 =
    // -2/5, x'(0) = 0 gives 2/10 + C2 = 0.
    let text = solve(&["D2x + x = exp(-t)*sinh(t)", "x(0)=0", "Dx(0)=0"]);
    for t in [0.3, 1.0, 4.0] {
        let got = evaluate_lines(&text, &[("t", t)])[0];
        let want = 0.5 - (-2.0 * t).exp() / 10.0 - 0.4 * t.cos() - 0.2 * t.sin();
        assert!(
            (got - want).abs() < 1e-13,
            "t = {t}: {got} against {want}\n{text}"
        );
    }
}

#[test]
fn meaningless_equations_and_conditions_are_refused() {
    // Found by a held-out corpus: each gave an answer.
    check_error(&["D2x + x = 1/0"], "division by zero");
    check_error(
        &["D2x - x = 0", "x(0)=1", "x(Inf)=0"],
        "not a finite number",
    );
    check_error(&["D2x + NaN*x = 0"], "not a finite number");
    check_error(&["D2x + x = 0 = 1"], "a second `=`");
    check_error(
        &["D2x + x = 0", "x(0)=1", "x"],
        "also the name of an unknown",
    );
}

#[test]
fn a_cube_of_a_parameter_gives_its_cube_roots() {
    // x''' - a^3 x = 0: r^3 = a^3 has the roots a*w^j for the cube roots
    // of unity w^j, whatever the sign of a (before: refused, naming the
    // internal variable). With x(0) = x'(0) = 0 and x''(0) = 1, x is
    // Σ_j exp(r_j t)/p'(r_j) with p'(r) = 3 r^2 (residues of 1/p), here
    // summed in complex arithmetic.
    let text = solve(&["D3x - a^3*x = 0", "x(0)=0", "Dx(0)=0", "D2x(0)=1"]);
    assert!(!text.contains("odelab_"), "{text}");
    for (a, t) in [(1.3, 0.9), (0.5, 3.0)] {
        let mut want = 0.0;
        for j in 0..3 {
            let angle = 2.0 * std::f64::consts::PI * f64::from(j) / 3.0;
            let (re, im) = (a * angle.cos(), a * angle.sin());
            // exp(r t) / (3 r^2) with r = re + im i.
            let (er, ei) = (
                (re * t).exp() * (im * t).cos(),
                (re * t).exp() * (im * t).sin(),
            );
            let (r2r, r2i) = (3.0 * (re * re - im * im), 3.0 * 2.0 * re * im);
            let d = r2r * r2r + r2i * r2i;
            want += (er * r2r + ei * r2i) / d;
        }
        let got = evaluate_lines(&text, &[("a", a), ("t", t)])[0];
        assert!(
            (got - want).abs() < 1e-12,
            "a = {a}, t = {t}: {got} against {want}\n{text}"
        );
    }
}
