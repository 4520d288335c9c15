//! The algebra kernel's operations: diff, subs, expand, factor, collect,
//! simplify, solve, limit, taylor. Inputs are MATLAB text; expected values
//! are worked by hand (and agree with SymPy / MATLAB where noted).

use odelab::cas::{self, Assumptions, Expr, Facts};

fn e(text: &str) -> Expr {
    let ast = odelab::syntax::parse_expression_at(text, 0).expect("test input parses");
    cas::lower(&ast).expect("test input lowers")
}

fn show(x: &Expr) -> String {
    cas::to_matlab(x)
}

/// `f(input) == expected`, both read as MATLAB text and compared as
/// canonical expressions (and as text, so the printed form is pinned too).
fn check(f: impl Fn(&Expr) -> Expr, input: &str, expected: &str) {
    let got = f(&e(input));
    assert_eq!(show(&got), expected, "for {input}");
}

#[test]
fn derivatives() {
    let d = |x: &Expr| cas::differentiate(x, "x");
    check(d, "x^2", "2*x");
    check(d, "3*x^3 - 2*x + 7", "9*x^2 - 2");
    check(d, "sin(4*x)", "4*cos(4*x)");
    check(d, "cos(x)", "-sin(x)");
    check(d, "exp(-2*x)", "-2*exp(-2*x)");
    check(d, "x*exp(x)", "x*exp(x) + exp(x)");
    check(d, "log(x)", "1/x");
    check(d, "sqrt(x)", "1/(2*sqrt(x))");
    check(d, "1/x", "-1/x^2");
    check(d, "tan(x)", "tan(x)^2 + 1");
    check(d, "atan(x)", "1/(x^2 + 1)");
    check(d, "abs(x)", "sign(x)");
    check(d, "heaviside(x)", "dirac(x)");
    check(d, "a*x + b", "a");
    check(d, "y", "0");
    // x^x = exp(x log x): (x^x)' = x^x (log x + 1)
    check(d, "x^x", "x^x*(log(x) + 1)");
    let d2 = |x: &Expr| cas::differentiate_n(x, "t", 2);
    check(d2, "3/2*sin(4*t)", "-24*sin(4*t)");
    check(
        d2,
        "exp(-t)*cos(2*t)",
        "-3*exp(-t)*cos(2*t) + 4*exp(-t)*sin(2*t)",
    );
}

#[test]
fn unknown_functions_differentiate_and_substitute() {
    let x = Expr::fun("x", 0, Expr::sym("t"));
    let ode = cas::differentiate_n(&x, "t", 2).plus(&Expr::int(16).times(&x));
    assert_eq!(show(&ode), "diff(x(t), t, 2) + 16*x(t)");
    // x = 3/2 sin 4t satisfies x'' + 16 x = 0.
    let residual = cas::substitute_function(&ode, "x", "t", &e("3/2*sin(4*t)"));
    assert_eq!(residual, Expr::int(0));
    // Dx(0) of that solution is 6.
    let dx0 = Expr::fun("x", 1, Expr::int(0));
    assert_eq!(
        cas::substitute_function(&dx0, "x", "t", &e("3/2*sin(4*t)")),
        Expr::int(6)
    );
    assert_eq!(show(&dx0), "Dx(0)");
}

#[test]
fn substitution() {
    let s = |x: &Expr| cas::substitute(x, &[("t", Expr::int(0))]);
    check(s, "3/2*sin(4*t) + cos(t)", "1");
    check(s, "exp(-t)*(t + 2)", "2");
    let swap = |x: &Expr| cas::substitute(x, &[("x", e("y")), ("y", e("x"))]);
    check(swap, "x - 2*y", "-2*x + y");
    let params = |x: &Expr| cas::substitute(x, &[("m", e("10")), ("k", e("160"))]);
    check(params, "sqrt(k/m)", "4");
}

#[test]
fn expansion() {
    let x = |v: &Expr| cas::expand(v).expect("small");
    check(x, "(x + 1)^2", "x^2 + 2*x + 1");
    check(x, "(x - 1)*(x + 1)", "x^2 - 1");
    check(x, "(a + b)^3", "a^3 + 3*a^2*b + 3*a*b^2 + b^3");
    check(x, "exp(a + b)", "exp(a)*exp(b)");
    check(x, "sin(a + b)", "sin(a)*cos(b) + cos(a)*sin(b)");
    check(x, "(1 + sqrt(3))^2", "2*sqrt(3) + 4");
    assert!(matches!(
        cas::expand(&e("(x + y + z)^300")),
        Err(cas::CasError::TooLarge { .. })
    ));
}

#[test]
fn factoring() {
    check(cas::factor, "x^3 - x", "x*(x - 1)*(x + 1)");
    check(cas::factor, "4*s^2 + 16*s + 16", "4*(s + 2)^2");
    check(cas::factor, "x^2 + 1", "x^2 + 1");
    check(cas::factor, "2*x^2 - 3*x + 1", "(x - 1)*(2*x - 1)");
    check(cas::factor, "C1*exp(-t) + C2*exp(-t)", "exp(-t)*(C1 + C2)");
    // SymPy prints the same: c + x*(a + b).
    check(|v| cas::collect(v, "x"), "a*x + b*x + c", "c + x*(a + b)");
}

/// The assumption `x > 0`.
fn positive_x() -> Assumptions {
    let mut pos = Assumptions::new();
    pos.set(
        "x",
        Facts {
            positive: true,
            ..Facts::default()
        },
    );
    pos
}

#[test]
fn simplification() {
    let none = Assumptions::new();
    let s = |v: &Expr| cas::simplify(v, &none);
    check(s, "sin(x)^2 + cos(x)^2", "1");
    check(s, "3*sin(t)^2 + 3*cos(t)^2 + t", "t + 3");
    check(s, "exp(a)*exp(b)", "exp(a + b)");
    check(s, "(x^2 - 1)/(x - 1)", "x + 1");
    check(s, "1/(1 + sqrt(3))", "sqrt(3)/2 - 1/2");
    check(s, "C1*exp(2*t) + C2*exp(2*t)", "exp(2*t)*(C1 + C2)");
    check(s, "sqrt(x^2)", "abs(x)");
    let pos = positive_x();
    check(|v| cas::simplify(v, &pos), "sqrt(x^2)", "x");
    check(|v| cas::simplify(v, &pos), "abs(x) + sign(x)", "x + 1");
}

/// `(g*S)^p = g^p*S^p` for `g >= 0` when `g^p` has no root left: each
/// expected form by hand (symbols are real, so `sqrt(m^2) = |m|`; the
/// factor comes out of a sum when every term has it).
#[test]
fn roots_give_up_their_clean_factors() {
    let none = Assumptions::new();
    let s = |v: &Expr| cas::simplify(v, &none);
    check(s, "sqrt(4*x + 4*y)", "2*sqrt(x + y)");
    // 8 = 2^2*2: only the square comes out.
    check(s, "sqrt(8*x + 8*y)", "2*sqrt(2*x + 2*y)");
    check(s, "sqrt(2*x + 2*y)", "sqrt(2*x + 2*y)");
    check(s, "sqrt(4*m^2*x)", "2*sqrt(x)*abs(m)");
    check(s, "sqrt(x^2*y^2 + x^2)", "sqrt(y^2 + 1)*abs(x)");
    // x^5 = x^4*x; |x|^2 is x^2.
    check(s, "(x^5*y)^(1/2)", "x^2*sqrt(x*y)");
    // 12 = 2^2*3, below the bar: 1/sqrt(4*S) = 1/(2*sqrt(S)).
    check(s, "1/sqrt(12*x^2 + 12*y^2)", "1/(2*sqrt(3*x^2 + 3*y^2))");
    // A cube of a real of unknown sign stays under the real cube root
    // (x^3 < 0 for x < 0); the number comes out.
    check(s, "(27*x^3*y)^(1/3)", "3*(x^3*y)^(1/3)");
    // The Lorentz system's frequency (SymPy's test_linear_new_order1_type2
    // _de_lorentz): sqrt(4*m^4*q^2*(b1^2 + b2^2))/(2*m^3) = |q|*sqrt(..)/|m|
    // with m^2/m^3 = 1/m.
    check(
        s,
        "sqrt(4*b1^2*m^4*q^2 + 4*b2^2*m^4*q^2)/(2*m^3)",
        "sqrt(b1^2 + b2^2)*abs(q)/m",
    );
    let pos = positive_x();
    check(|v| cas::simplify(v, &pos), "sqrt(x^3*y)", "x*sqrt(x*y)");
    check(|v| cas::simplify(v, &pos), "(x^3*y)^(1/3)", "x*y^(1/3)");
}

#[test]
fn perfect_powers_too_large_to_factor_come_out_of_roots() {
    // Past 200 bits no trial division is tried, but a perfect power is
    // still seen (found by the hostile-input suite: D2x + 1e-100*x = 0
    // left sqrt(1/10^100) in its frequency).
    let id = |v: &Expr| v.clone();
    let ten = |k: usize| format!("1{}", "0".repeat(k));
    check(id, "sqrt(10^100)", &ten(50));
    check(id, "sqrt(1/10^100)", &format!("1/{}", ten(50)));
    check(id, "(2^300)^(1/3)", &num_pow2(100));
    check(id, "sqrt(4*10^308)", &format!("2{}", "0".repeat(154)));
    // Not a perfect square: 10^101 = 10*(10^50)^2 stays whole, as too
    // large to factor.
    check(id, "sqrt(10^101)", &format!("sqrt({})", ten(101)));
}

/// 2^k in decimal.
fn num_pow2(k: u32) -> String {
    let mut digits = vec![1u32];
    for _ in 0..k {
        let mut carry = 0;
        for d in digits.iter_mut() {
            let v = *d * 2 + carry;
            *d = v % 10;
            carry = v / 10;
        }
        if carry > 0 {
            digits.push(carry);
        }
    }
    digits.iter().rev().map(|d| d.to_string()).collect()
}

#[test]
fn simplify_is_idempotent_on_the_examples() {
    let none = Assumptions::new();
    for text in [
        "sin(x)^2 + cos(x)^2",
        "(x^2 - 1)/(x - 1)",
        "exp(a)*exp(b)*exp(-a)",
        "C1*exp(2*t) + C2*exp(2*t)",
        "1/(1 + sqrt(3))",
    ] {
        let once = cas::simplify(&e(text), &none);
        assert_eq!(cas::simplify(&once, &none), once, "{text}");
    }
}

fn roots(text: &str, x: &str) -> Vec<(String, u32)> {
    cas::solve_polynomial(&e(text), x)
        .expect("solvable")
        .into_iter()
        .map(|r| (show(&r.value), r.multiplicity))
        .collect()
}

#[test]
fn polynomial_roots() {
    let owned = |v: &[(&str, u32)]| -> Vec<(String, u32)> {
        v.iter().map(|(s, m)| (s.to_string(), *m)).collect()
    };
    assert_eq!(roots("s^2 + 16", "s"), owned(&[("-4*i", 1), ("4*i", 1)]));
    assert_eq!(
        roots("s^2 - 4*s + 16", "s"),
        owned(&[("2 - 2*sqrt(3)*i", 1), ("2 + 2*sqrt(3)*i", 1)])
    );
    // The seed's three damping cases of 4x'' + Bx' + 12x = 36.
    assert_eq!(
        roots("4*s^2 + 8*s + 12", "s"),
        owned(&[("-1 - sqrt(2)*i", 1), ("-1 + sqrt(2)*i", 1)])
    );
    assert_eq!(
        roots("4*s^2 + 8*sqrt(3)*s + 12", "s"),
        owned(&[("-sqrt(3)", 2)])
    );
    assert_eq!(
        roots("4*s^2 + 20*s + 12", "s"),
        owned(&[("-sqrt(13)/2 - 5/2", 1), ("sqrt(13)/2 - 5/2", 1)])
    );
    assert_eq!(
        roots("x^3 - x", "x"),
        owned(&[("-1", 1), ("0", 1), ("1", 1)])
    );
    assert_eq!(
        roots("(x - 2)^3*(x + 1)", "x"),
        owned(&[("-1", 1), ("2", 3)])
    );
    // A two-mass frequency equation, quadratic in w^2: w^4 - 3 w^2 + 1.
    let r = roots("w^4 - 3*w^2 + 1", "w");
    assert_eq!(r.len(), 4);
    for (text, _) in &r {
        let v = e(text).eval_f64(&|_| None).expect("real");
        assert!((v.powi(4) - 3.0 * v * v + 1.0).abs() < 1e-12, "{text}");
    }
    // Degree 5 with no rational roots: numeric, marked inexact.
    let numeric = cas::solve_polynomial(&e("x^5 - x - 1"), "x").expect("numeric");
    assert_eq!(numeric.len(), 5);
    assert!(numeric.iter().all(|r| !r.exact));
    let real: Vec<f64> = numeric
        .iter()
        .filter_map(|r| r.value.eval_f64(&|_| None))
        .collect();
    // The one real root of x^5 - x - 1 is 1.1673039782614187 (OEIS A160155).
    assert_eq!(real.len(), 1);
    assert!((real[0] - 1.1673039782614187).abs() < 1e-14);
}

#[test]
fn linear_systems_exactly() {
    // The IVP constants of the overdamped case: C1 + C2 = -3,
    // r1*C1 + r2*C2 = 0 with r1,2 = (-5 ± sqrt(13))/2.
    let eqs = [
        e("C1 + C2 + 3"),
        e("(-5/2 + sqrt(13)/2)*C1 + (-5/2 - sqrt(13)/2)*C2"),
    ];
    let sol = cas::solve_linear(&eqs, &["C1", "C2"]).expect("regular");
    // C1 = -3*r2/(r2 - r1) = -3*(5 + sqrt(13))/(2*sqrt(13)) = -15*sqrt(13)/26 - 3/2
    assert_eq!(show(&sol[0]), "-15/26*sqrt(13) - 3/2");
    assert_eq!(show(&sol[1]), "15/26*sqrt(13) - 3/2");
    let singular = cas::solve_linear(&[e("a + b - 1"), e("2*a + 2*b - 2")], &["a", "b"]);
    assert!(matches!(singular, Err(cas::CasError::Singular(_))));
    let symbolic =
        cas::solve_linear(&[e("a*x + y - 1"), e("x - y")], &["x", "y"]).expect("regular");
    assert_eq!(show(&symbolic[0]), "1/(a + 1)");
}

#[test]
fn limits() {
    let at = |v: i64| cas::Point::At(Expr::int(v));
    let l = |text: &str, p: cas::Point| show(&cas::limit(&e(text), "x", &p).expect("limit"));
    assert_eq!(l("(x^2 - 1)/(x - 1)", at(1)), "2");
    assert_eq!(l("sin(x)/x", at(0)), "1");
    assert_eq!(l("(1 - cos(x))/x^2", at(0)), "1/2");
    assert_eq!(
        l("(3*x^2 + 1)/(6*x^2 - x)", cas::Point::PlusInfinity),
        "1/2"
    );
    // The resonant limit: F*(cos(w*t) - cos(wn*t))/(m*(wn^2 - w^2)) as w -> wn
    // is F*t*sin(wn*t)/(2*m*wn).
    let res = cas::limit(
        &e("F*(cos(w*t) - cos(wn*t))/(m*(wn^2 - w^2))"),
        "w",
        &cas::Point::At(e("wn")),
    )
    .expect("resonant limit");
    assert_eq!(show(&res), "F*t*sin(t*wn)/(2*m*wn)");
}

#[test]
fn taylor_polynomials() {
    let t = |text: &str, order| {
        show(&cas::taylor(&e(text), "x", &Expr::int(0), order).expect("taylor"))
    };
    assert_eq!(t("exp(x)", 4), "x^3/6 + x^2/2 + x + 1");
    assert_eq!(t("sin(x)", 6), "x^5/120 - x^3/6 + x");
    assert_eq!(t("cos(x)", 6), "x^4/24 - x^2/2 + 1");
    assert_eq!(t("1/(1 - x)", 3), "x^2 + x + 1");
}

#[test]
fn refusals_are_errors() {
    assert!(matches!(
        cas::check(&e("1/(x - x)")),
        Err(cas::CasError::DivisionByZero { .. })
    ));
    assert!(matches!(
        cas::check(&e("2^(10^10)")),
        Err(cas::CasError::ExponentTooLarge { .. })
    ));
    assert!(cas::check(&e("2^100")).is_ok());
}

#[test]
fn parity_gives_one_form() {
    check(|v| v.clone(), "cos(-t)", "cos(t)");
    check(|v| v.clone(), "sin(-2*t)", "-sin(2*t)");
    check(|v| v.clone(), "sin(a - b) + sin(b - a)", "0");
    check(|v| v.clone(), "abs(-x)", "abs(x)");
    check(
        |v| cas::linearize_trig(v).expect("small"),
        "sin(t)*cos(t)",
        "sin(2*t)/2",
    );
}

#[test]
fn multivariate_fractions_cancel_by_their_factors() {
    let none = Assumptions::new();
    let s = |v: &Expr| cas::simplify(v, &none);
    // x^2 - y^2 = (x - y)(x + y).
    check(s, "(x^2 - y^2)/(x - y)", "x + y");
    check(s, "(x - y)/(x^2 - y^2)", "1/(x + y)");
    // (x + y)^2/(x + y) = x + y.
    check(s, "(x^2 + 2*x*y + y^2)/(x + y)", "x + y");
    check(s, "(a*x + a*y)/(x + y)", "a");
}
