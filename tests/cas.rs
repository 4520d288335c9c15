//! The algebra kernel: canonical forms and printing. Expected values are
//! worked by hand (and agree with what SymPy prints for the same inputs).

use odelab::cas::{to_matlab, Constant, Expr, Func, Number};

fn x() -> Expr {
    Expr::sym("x")
}

fn t() -> Expr {
    Expr::sym("t")
}

fn check(e: &Expr, expected: &str) {
    assert_eq!(to_matlab(e), expected);
}

#[test]
fn sums_and_products_are_canonical() {
    assert_eq!(x().plus(&Expr::int(1)), Expr::int(1).plus(&x()));
    assert_eq!(x().times(&x()), Expr::pow(x(), Expr::int(2)));
    assert_eq!(
        Expr::int(2).times(&x()).plus(&Expr::int(3).times(&x())),
        Expr::int(5).times(&x())
    );
    assert_eq!(x().minus(&x()), Expr::int(0));
    assert_eq!(x().divide(&x()), Expr::int(1));
    assert_eq!(x().times(&Expr::sym("y")), Expr::sym("y").times(&x()));
    // (x*y)^2 = x^2*y^2; (x^2)^3 = x^6
    let y = Expr::sym("y");
    assert_eq!(
        Expr::pow(x().times(&y), Expr::int(2)),
        Expr::pow(x(), Expr::int(2)).times(&Expr::pow(y.clone(), Expr::int(2)))
    );
    assert_eq!(
        Expr::pow(Expr::pow(x(), Expr::int(2)), Expr::int(3)),
        Expr::pow(x(), Expr::int(6))
    );
    check(
        &Expr::int(2).times(&x()).plus(&Expr::int(3).times(&x())),
        "5*x",
    );
}

#[test]
fn numbers_fold_exactly() {
    check(&Expr::frac(1, 2).plus(&Expr::frac(1, 3)), "5/6");
    check(&Expr::pow(Expr::int(2), Expr::int(10)), "1024");
    check(&Expr::pow(Expr::int(2), Expr::int(-2)), "1/4");
    check(&Expr::num(Number::from_decimal(0.4 / 1000.0)), "1/2500");
    check(&Expr::num(Number::from_decimal(1.5)), "3/2");
    check(&Expr::num(Number::from_decimal(1.0 / 3.0)), "1/3");
    check(&Expr::num(Number::from_decimal(0.1)), "1/10");
    check(&Expr::num(Number::from_decimal(-2.25)), "-9/4");
    // MATLAB's sym keeps a short decimal as p*10^q (its documented 'r'
    // form): the smallest-denominator fraction that rounds to 1e-20 is
    // 1/100000000000000005484, which is not what was typed.
    check(
        &Expr::num(Number::from_decimal(1e-20)),
        "1/100000000000000000000",
    );
    check(
        &Expr::num(Number::from_decimal(-3e-25)),
        "-3/10000000000000000000000000",
    );
    // 2^(10^10) stays unevaluated instead of exhausting memory.
    let huge = Expr::pow(Expr::int(2), Expr::int(10_000_000_000));
    assert!(huge.as_number().is_none());
}

#[test]
fn surds_are_reduced() {
    let sqrt = |e: Expr| Expr::pow(e, Expr::frac(1, 2));
    check(&sqrt(Expr::int(12)), "2*sqrt(3)");
    check(&sqrt(Expr::int(4)), "2");
    assert_eq!(Expr::pow(sqrt(Expr::int(3)), Expr::int(2)), Expr::int(3));
    // 1/sqrt(3) = sqrt(3)/3
    assert_eq!(
        Expr::pow(Expr::int(3), Expr::frac(-1, 2)),
        Expr::frac(1, 3).times(&sqrt(Expr::int(3)))
    );
    check(&sqrt(Expr::int(2)).times(&sqrt(Expr::int(2))), "2");
    check(&sqrt(Expr::int(2)).times(&sqrt(Expr::int(6))), "2*sqrt(3)");
    // Beyond a machine word: (2*3*7919)^2 * 1000003*1000033*1000037 (91
    // bits; the three are primes past the trial division's 10 000, by
    // SymPy's isprime), so the root is 47514*sqrt(1000073001431003663).
    let big = Number::from_literal("2257745002584913529992257948").expect("digits");
    check(&sqrt(Expr::num(big)), "47514*sqrt(1000073001431003663)");
    // A cube root of the same shape: 2^3 * 7919^3 * 1000003*1000033 (82
    // bits): 15838 * 1000036000099^(1/3).
    let cube = Number::from_literal("3972982483085888098586728").expect("digits");
    check(
        &Expr::pow(Expr::num(cube), Expr::frac(1, 3)),
        "15838*1000036000099^(1/3)",
    );
}

#[test]
fn functions_at_exact_points() {
    let pi = Expr::constant(Constant::Pi);
    assert_eq!(Expr::call(Func::Sin, vec![Expr::int(0)]), Expr::int(0));
    assert_eq!(Expr::call(Func::Cos, vec![pi.clone()]), Expr::int(-1));
    check(
        &Expr::call(Func::Sin, vec![pi.times(&Expr::frac(1, 6))]),
        "1/2",
    );
    check(
        &Expr::call(Func::Cos, vec![pi.times(&Expr::frac(1, 4))]),
        "sqrt(2)/2",
    );
    check(
        &Expr::call(Func::Sin, vec![pi.times(&Expr::frac(1, 3))]),
        "sqrt(3)/2",
    );
    check(
        &Expr::call(Func::Cos, vec![pi.times(&Expr::frac(2, 3))]),
        "-1/2",
    );
    assert_eq!(Expr::call(Func::Exp, vec![Expr::int(0)]), Expr::int(1));
    assert_eq!(Expr::call(Func::Log, vec![Expr::int(1)]), Expr::int(0));
    assert_eq!(
        Expr::call(Func::Exp, vec![Expr::call(Func::Log, vec![x()])]),
        x()
    );
}

#[test]
fn printing_reads_like_a_textbook() {
    // The seed's answer: x = 3/2*sin(4*t).
    let s = Expr::call(Func::Sin, vec![Expr::int(4).times(&t())]);
    check(&Expr::frac(3, 2).times(&s), "3/2*sin(4*t)");
    // x^2 - 2*x + 1, in decreasing degree.
    let p = Expr::add(vec![
        Expr::pow(x(), Expr::int(2)),
        Expr::int(-2).times(&x()),
        Expr::int(1),
    ]);
    check(&p, "x^2 - 2*x + 1");
    // exp(-t)*cos(2*t) and a quotient
    let e = Expr::call(Func::Exp, vec![t().negate()])
        .times(&Expr::call(Func::Cos, vec![Expr::int(2).times(&t())]));
    check(&e, "exp(-t)*cos(2*t)");
    check(&x().divide(&Expr::sym("y")), "x/y");
    check(&Expr::int(1).divide(&x()), "1/x");
    check(&x().negate(), "-x");
    check(
        &Expr::pow(x().plus(&Expr::int(1)), Expr::int(2)),
        "(x + 1)^2",
    );
    // -(3 + 3*sqrt(3)*t)*exp(-sqrt(3)*t) + 3 expands to a sum of three terms.
    let r3 = Expr::pow(Expr::int(3), Expr::frac(1, 2));
    let decay = Expr::call(Func::Exp, vec![r3.times(&t()).negate()]);
    let v = Expr::add(vec![
        Expr::int(-3).times(&decay),
        Expr::int(-3).times(&r3).times(&t()).times(&decay),
        Expr::int(3),
    ]);
    check(&v, "-3*sqrt(3)*t*exp(-sqrt(3)*t) - 3*exp(-sqrt(3)*t) + 3");
    // A coefficient splits across the bar over a root or power of a sum,
    // which read back as printed; over a bare sum it leads, since
    // `1/(2*(x + y))` would read back as `1/(2*x + 2*y)`.
    let s = x().plus(&Expr::sym("y"));
    let half = Expr::frac(3, 2);
    for (exponent, text) in [
        (Expr::frac(-1, 2), "3/(2*sqrt(x + y))"),
        (Expr::int(-2), "3/(2*(x + y)^2)"),
        (Expr::int(-1), "3/2/(x + y)"),
    ] {
        let e = half.times(&Expr::pow(s.clone(), exponent));
        check(&e, text);
        assert_eq!(parse(text), e, "{text}");
    }
}

#[test]
fn values_at_points_agree_with_floating_point() {
    let e = Expr::frac(3, 2).times(&Expr::call(Func::Sin, vec![Expr::int(4).times(&t())]));
    let v = e
        .eval_f64(&|n| (n == "t").then_some(0.3))
        .unwrap_or(f64::NAN);
    assert!((v - 1.5 * (1.2f64).sin()).abs() < 1e-15);
}

#[path = "support/rng.rs"]
mod rng;
use rng::Rng;

/// A random expression built with the constructors, and its value at
/// x = 0.7, y = -1.3 computed directly in floating point alongside.
fn random_expr(rng: &mut Rng, depth: u32) -> (Expr, f64) {
    let (x, y) = (0.7f64, -1.3f64);
    if depth == 0 || rng.below(4) == 0 {
        return match rng.below(5) {
            0 => (Expr::sym("x"), x),
            1 => (Expr::sym("y"), y),
            2 => {
                let n = rng.below(7) as i64 - 3;
                (Expr::int(n), n as f64)
            }
            3 => {
                let (n, d) = (rng.below(9) as i64 - 4, rng.below(4) as i64 + 1);
                (Expr::frac(n, d), n as f64 / d as f64)
            }
            _ => (Expr::constant(Constant::Pi), std::f64::consts::PI),
        };
    }
    let (a, va) = random_expr(rng, depth - 1);
    let (b, vb) = random_expr(rng, depth - 1);
    match rng.below(7) {
        0 => (a.plus(&b), va + vb),
        1 => (a.minus(&b), va - vb),
        2 => (a.times(&b), va * vb),
        3 if vb != 0.0 && !b.is_int(0) => (a.divide(&b), va / vb),
        4 => {
            let n = rng.below(4) as i64;
            (Expr::pow(a, Expr::int(n)), va.powi(n as i32))
        }
        // (Small arguments only: the float oracle loses digits on big ones.)
        5 if va.abs() < 100.0 => (Expr::call(Func::Sin, vec![a]), va.sin()),
        // (Far from 0: the float oracle cannot tell a rounded 0 from 1e-16.)
        6 if va > 1e-6 => (Expr::pow(a, Expr::frac(1, 2)), va.sqrt()),
        _ if va.abs() < 100.0 => (Expr::call(Func::Cos, vec![a]), va.cos()),
        _ => (a.plus(&b), va + vb),
    }
}

#[test]
fn constructors_keep_the_value() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let point = |n: &str| match n {
        "x" => Some(0.7),
        "y" => Some(-1.3),
        _ => None,
    };
    for k in 0..20000 {
        let (e, v) = random_expr(&mut rng, 5);
        let got = e.eval_f64(&point).unwrap_or(f64::NAN);
        if !v.is_finite() || v.abs() > 1e8 {
            continue;
        }
        let tol = 1e-9 * v.abs().max(1.0);
        assert!(
            (got - v).abs() <= tol,
            "case {k}: {} = {got}, expected {v}",
            to_matlab(&e)
        );
    }
}

#[test]
fn construction_is_idempotent() {
    // Rebuilding a canonical sum or product from its parts gives it back.
    let mut rng = Rng(99);
    for _ in 0..20000 {
        let (e, _) = random_expr(&mut rng, 4);
        let rebuilt = match e.node() {
            odelab::cas::Node::Add(t) => Expr::add(t.clone()),
            odelab::cas::Node::Mul(f) => Expr::mul(f.clone()),
            odelab::cas::Node::Pow(b, x) => Expr::pow(b.clone(), x.clone()),
            _ => e.clone(),
        };
        assert_eq!(rebuilt, e, "{}", to_matlab(&e));
    }
}

fn parse(text: &str) -> Expr {
    let ast = odelab::syntax::parse_expression_at(text, 0)
        .unwrap_or_else(|e| panic!("{text:?} does not parse: {}", e.message));
    odelab::cas::lower(&ast).unwrap_or_else(|e| panic!("{text:?} does not lower: {e}"))
}

#[test]
fn printed_forms_parse_back_to_the_same_expression() {
    let mut rng = Rng(7);
    for _ in 0..20000 {
        let (e, _) = random_expr(&mut rng, 5);
        let text = to_matlab(&e);
        assert_eq!(parse(&text), e, "{text}");
    }
}

#[test]
fn typed_answers_lower_to_canonical_forms() {
    // Different ways a student writes the same answer meet in one Expr.
    assert_eq!(parse("1.5*sin(4*t)"), parse("3/2*sin(4*t)"));
    assert_eq!(parse("(3*sin(4*t))/2"), parse("3/2*sin(4*t)"));
    assert_eq!(parse("x+1"), parse("1+x"));
    assert_eq!(parse("0.4/1000"), Expr::frac(1, 2500));
    assert_eq!(parse("sqrt(12)"), parse("2*sqrt(3)"));
    assert_eq!(parse("1/sqrt(3)"), parse("sqrt(3)/3"));
    assert_eq!(parse("cos(pi)"), Expr::int(-1));
    assert_eq!(parse("x*x*x"), parse("x^3"));
    assert_eq!(parse("2^3^2"), Expr::int(64));
    assert_eq!(parse("-2^2"), Expr::int(-4));
    check(&parse("exp(-t)*cos(2*t) + 0"), "exp(-t)*cos(2*t)");
    assert!(odelab::cas::lower(
        &odelab::syntax::parse_expression_at("x == 1", 0)
            .unwrap_or_else(|e| panic!("{}", e.message))
    )
    .is_err());
    assert!(odelab::cas::lower(
        &odelab::syntax::parse_expression_at("foo(x)", 0)
            .unwrap_or_else(|e| panic!("{}", e.message))
    )
    .is_err());
}

#[test]
fn literals_are_read_exactly() {
    assert_eq!(
        parse("7450580596990936989"),
        Expr::num(
            odelab::cas::Number::from_literal("7450580596990936989")
                .unwrap_or_else(|| Number::int(0))
        )
    );
    check(
        &parse("7450580596990936989/134217728"),
        "7450580596990936989/134217728",
    );
    check(&parse("1.5e-3"), "3/2000");
    check(&parse("0.1 + 0.2"), "3/10");
}

/// A function of a decimal is a decimal (SymPy: exp(0.0) is 1.0): values
/// by Rust's f64, which is what the decimal stands for. A value that is
/// not a finite real (log of a negative, 1/0) stays a call.
#[test]
fn functions_of_decimals_are_evaluated() {
    let float = |v: f64| Expr::num(Number::float(v));
    assert_eq!(Expr::call(Func::Exp, vec![float(0.0)]), float(1.0));
    assert_eq!(Expr::call(Func::Cos, vec![float(0.0)]), float(1.0));
    assert_eq!(Expr::call(Func::Sin, vec![float(1.5)]), float(1.5f64.sin()));
    assert_eq!(
        Expr::call(Func::Exp, vec![float(-2.0)]),
        float((-2.0f64).exp())
    );
    let log = Expr::call(Func::Log, vec![float(-1.0)]);
    assert!(
        log.as_number().is_none(),
        "{}",
        odelab::cas::to_matlab(&log)
    );
    // Exact arguments keep their exact values and forms.
    assert_eq!(Expr::call(Func::Exp, vec![Expr::int(0)]), Expr::int(1));
    assert!(Expr::call(Func::Exp, vec![Expr::int(1)])
        .as_number()
        .is_none());
}

/// Decimals print as Python's repr does beyond its thresholds (exponent
/// form below 1e-4 and from 1e16), and always visibly inexact.
#[test]
fn tiny_and_huge_decimals_print_with_an_exponent() {
    let float = |v: f64| Expr::num(Number::float(v));
    check(&float(6.41333024332767e-50), "6.41333024332767e-50");
    check(&float(1e300), "1.0e300");
    check(&float(-2.5e-7), "-2.5e-7");
    check(&float(0.0001), "0.0001");
    check(&float(123.0), "123.0");
    check(&float(0.5), "0.5");
}
