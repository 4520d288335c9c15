//! The LaTeX and 2-D printers: input → expected text, one `check` helper
//! per printer. Expected strings are worked by hand from the conventions
//! in the module docs of `cas::latex` and `cas::pretty` (one fraction per
//! term, factors in canonical order, terms in textbook order).

use odelab::cas::{to_latex, to_pretty, Constant, Expr, Func, Number};

fn parse(text: &str) -> Expr {
    let ast = odelab::syntax::parse_expression_at(text, 0)
        .unwrap_or_else(|e| panic!("{text:?} does not parse: {}", e.message));
    odelab::cas::lower(&ast).unwrap_or_else(|e| panic!("{text:?} does not lower: {e}"))
}

fn check_latex(e: &Expr, expected: &str) {
    assert_eq!(
        to_latex(e),
        expected,
        "LaTeX of {}",
        odelab::cas::to_matlab(e)
    );
}

/// `expected` is given line by line, trailing spaces already trimmed.
fn check_pretty(e: &Expr, expected: &[&str]) {
    assert_eq!(
        to_pretty(e),
        expected.join("\n"),
        "2-D form of {}",
        odelab::cas::to_matlab(e)
    );
}

fn t() -> Expr {
    Expr::sym("t")
}

#[test]
fn latex_of_the_seeds_answers() {
    for (input, expected) in [
        ("3/2*sin(4*t)", r"\frac{3\,\sin\left(4\,t\right)}{2}"),
        ("-2*cos(4*t)", r"-2\,\cos\left(4\,t\right)"),
        (
            "sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)",
            r"\sqrt{3}\,{\mathrm{e}}^{2\,t}\,\sin\left(2\,\sqrt{3}\,t\right)",
        ),
        // The product holding a sum takes the minus sign into the sum.
        (
            "-(3 + 3*sqrt(3)*t)*exp(-sqrt(3)*t) + 3",
            r"{\mathrm{e}}^{-\sqrt{3}\,t}\,\left(-3\,\sqrt{3}\,t-3\right)+3",
        ),
        // Factors in canonical order: the sum before the call.
        (
            "exp(-t)*(C1*cos(2*t) + C2*sin(2*t))",
            r"{\mathrm{e}}^{-t}\,\left(C_{1}\,\cos\left(2\,t\right)+C_{2}\,\sin\left(2\,t\right)\right)",
        ),
        (
            "F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t)",
            r"\frac{F\,t\,\sin\left(t\,\sqrt{\frac{k}{m}}\right)}{2\,\sqrt{k\,m}}",
        ),
        ("x^2 - 2*x + 1", r"x^{2}-2\,x+1"),
        ("1/(s^2 + 2*s + 5)", r"\frac{1}{s^{2}+2\,s+5}"),
    ] {
        check_latex(&parse(input), expected);
    }
}

#[test]
fn latex_of_coefficients_and_quotients() {
    for (input, expected) in [
        ("-x/2", r"-\frac{x}{2}"),
        ("x - 1/2", r"x-\frac{1}{2}"),
        ("-3/4", r"-\frac{3}{4}"),
        ("-5", "-5"),
        ("0", "0"),
        ("1/(2*x)", r"\frac{1}{2\,x}"),
        ("x^-2", r"\frac{1}{x^{2}}"),
        ("x^(-1/2)", r"\frac{1}{\sqrt{x}}"),
        ("y/sqrt(x)", r"\frac{y}{\sqrt{x}}"),
        ("x/y/z", r"\frac{x}{y\,z}"),
        ("(x + 1)/(x - 1)", r"\frac{x+1}{x-1}"),
        ("(a + b)*(c + d)", r"\left(a+b\right)\,\left(c+d\right)"),
        ("s/(s^2 + 4) + 1", r"\frac{s}{s^{2}+4}+1"),
        ("-2/3*t^2 + 5/2*t", r"-\frac{2\,t^{2}}{3}+\frac{5\,t}{2}"),
        // Two numbers side by side are kept apart by a dot.
        ("3*2^t", r"3\cdot 2^{t}"),
        ("2*sqrt(3)", r"2\,\sqrt{3}"),
    ] {
        check_latex(&parse(input), expected);
    }
    // An inexact coefficient goes whole into the numerator.
    let x = Expr::sym("x");
    check_latex(&Expr::num(Number::float(1.5)).times(&x), r"1.5\,x");
    check_latex(&Expr::num(Number::float(2.0)).times(&x), r"2.0\,x");
}

#[test]
fn latex_of_powers_and_roots() {
    for (input, expected) in [
        ("(x + 1)^2", r"{\left(x+1\right)}^{2}"),
        ("2^(x^2)", r"2^{x^{2}}"),
        ("(x^a)^b", r"{\left(x^{a}\right)}^{b}"),
        ("x^(2/3)", r"x^{2/3}"),
        ("x^(1/3)", r"\sqrt[3]{x}"),
        ("sqrt(x + 1)", r"\sqrt{x+1}"),
        ("sqrt(-x)", r"\sqrt{-x}"),
        ("sin(t)^2", r"{\sin\left(t\right)}^{2}"),
        ("exp(t)^2", r"{\left({\mathrm{e}}^{t}\right)}^{2}"),
        ("exp(-t/2)", r"{\mathrm{e}}^{-\frac{t}{2}}"),
        ("x1^2", r"{x_{1}}^{2}"),
        ("alpha^2", r"\alpha^{2}"),
    ] {
        check_latex(&parse(input), expected);
    }
}

#[test]
fn latex_of_names_constants_and_functions() {
    for (input, expected) in [
        ("theta", r"\theta"),
        ("omega_n", r"\omega _{n}"),
        ("x1", "x_{1}"),
        ("v_0", "v_{0}"),
        ("x_max", r"x_{\mathrm{max}}"),
        ("x_1_2", "x_{1,2}"),
        ("Fs", r"\mathrm{Fs}"),
        ("Omega", r"\Omega"),
        ("zeta*omega_n", r"\omega _{n}\,\zeta"),
        ("2*pi*t", r"2\,\pi\,t"),
        ("3 + 4*i", r"3+4\,\mathrm{i}"),
        ("exp(-i*omega*t)", r"{\mathrm{e}}^{-\omega\,t\,\mathrm{i}}"),
        ("log(x)", r"\ln\left(x\right)"),
        ("abs(x)", r"\left|x\right|"),
        ("sign(x)", r"\mathrm{sign}\left(x\right)"),
        ("asin(x)", r"\arcsin\left(x\right)"),
        ("sinh(x)", r"\sinh\left(x\right)"),
        ("heaviside(t - 1)", r"\mathrm{heaviside}\left(t-1\right)"),
        ("dirac(t)", r"\delta\left(t\right)"),
    ] {
        check_latex(&parse(input), expected);
    }
    check_latex(&Expr::constant(Constant::E), r"\mathrm{e}");
}

#[test]
fn latex_of_unknown_functions() {
    let x = |order, arg| Expr::fun("x", order, arg);
    check_latex(&x(0, t()), r"x\left(t\right)");
    check_latex(
        &x(1, t()),
        r"\frac{\mathrm{d}}{\mathrm{d}t}\,x\left(t\right)",
    );
    check_latex(
        &x(2, t()),
        r"\frac{\mathrm{d}^{2}}{\mathrm{d}t^{2}}\,x\left(t\right)",
    );
    check_latex(&x(1, Expr::int(0)), r"x'\left(0\right)");
    check_latex(&x(2, Expr::int(0)), r"x''\left(0\right)");
    check_latex(&x(4, Expr::int(0)), r"x^{(4)}\left(0\right)");
    check_latex(&Expr::fun("theta", 0, t()), r"\theta\left(t\right)");
    // m*x'' + k*x: both terms have degree 1, so canonical order (k < m).
    let ode = Expr::sym("m")
        .times(&x(2, t()))
        .plus(&Expr::sym("k").times(&x(0, t())));
    check_latex(
        &ode,
        r"m\,\frac{\mathrm{d}^{2}}{\mathrm{d}t^{2}}\,x\left(t\right)+k\,x\left(t\right)",
    );
    // A derivative raised to a power is bracketed.
    check_latex(
        &Expr::pow(x(1, t()), Expr::int(2)),
        r"{\left(\frac{\mathrm{d}}{\mathrm{d}t}\,x\left(t\right)\right)}^{2}",
    );
}

#[test]
fn pretty_forms_of_the_seeds_answers() {
    check_pretty(
        &parse("3/2*sin(4*t)"),
        &["3⋅sin(4⋅t)", "──────────", "    2"],
    );
    check_pretty(&parse("-2*cos(4*t)"), &["-2⋅cos(4⋅t)"]);
    check_pretty(
        &parse("sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)"),
        &["    2⋅t", "√3⋅ℯ   ⋅sin(2⋅√3⋅t)"],
    );
    check_pretty(
        &parse("-(3 + 3*sqrt(3)*t)*exp(-sqrt(3)*t) + 3"),
        &[" -√3⋅t", "ℯ     ⋅(-3⋅√3⋅t - 3) + 3"],
    );
    check_pretty(
        &parse("exp(-t)*(C1*cos(2*t) + C2*sin(2*t))"),
        &[" -t", "ℯ  ⋅(C₁⋅cos(2⋅t) + C₂⋅sin(2⋅t))"],
    );
    check_pretty(
        &parse("F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t)"),
        &[
            "       ⎛   ⎛k⎞⎞",
            "F⋅t⋅sin⎜t⋅√⎜─⎟⎟",
            "       ⎝   ⎝m⎠⎠",
            "───────────────",
            "   2⋅√(k⋅m)",
        ],
    );
    check_pretty(&parse("x^2 - 2*x + 1"), &["x² - 2⋅x + 1"]);
    check_pretty(
        &parse("1/(s^2 + 2*s + 5)"),
        &["     1", "────────────", "s² + 2⋅s + 5"],
    );
}

#[test]
fn pretty_fractions_share_the_baseline() {
    check_pretty(&parse("-x/2"), &[" x", "-─", " 2"]);
    check_pretty(&parse("x - 1/2"), &["    1", "x - ─", "    2"]);
    check_pretty(&parse("1/(2*x)"), &[" 1", "───", "2⋅x"]);
    check_pretty(&parse("x^-2"), &["1", "──", "x²"]);
    check_pretty(&parse("y/sqrt(x)"), &["y", "──", "√x"]);
    check_pretty(&parse("(x + 1)/(x - 1)"), &["x + 1", "─────", "x - 1"]);
    check_pretty(&parse("(a + b)*(c + d)"), &["(a + b)⋅(c + d)"]);
    check_pretty(&parse("s/(s^2 + 4) + 1"), &["  s", "────── + 1", "s² + 4"]);
    check_pretty(
        &parse("-2/3*t^2 + 5/2*t"),
        &[" 2⋅t²   5⋅t", "-──── + ───", "  3      2"],
    );
    check_pretty(&parse("3*2^t"), &["   t", "3⋅2"]);
    check_pretty(
        &Expr::num(Number::float(1.5)).times(&Expr::sym("x")),
        &["1.5⋅x"],
    );
}

#[test]
fn pretty_powers_and_roots() {
    check_pretty(&parse("(x + 1)^2"), &["(x + 1)²"]);
    check_pretty(&parse("(x + 1)^10"), &["(x + 1)¹⁰"]);
    check_pretty(&parse("2^(x^2)"), &[" x²", "2"]);
    check_pretty(&parse("(x^a)^b"), &["    b", "⎛ a⎞", "⎝x ⎠"]);
    check_pretty(&parse("x^(2/3)"), &[" 2/3", "x"]);
    check_pretty(&parse("x^(1/3)"), &["∛x"]);
    check_pretty(&parse("sqrt(3)"), &["√3"]);
    check_pretty(&parse("sqrt(x + 1)"), &["√(x + 1)"]);
    check_pretty(&parse("sqrt(-x)"), &["√(-x)"]);
    check_pretty(&parse("sin(t)^2"), &["sin(t)²"]);
    check_pretty(&parse("exp(t)^2"), &["    2", "⎛ t⎞", "⎝ℯ ⎠"]);
    check_pretty(&parse("exp(-t/2)"), &["  t", " -─", "  2", "ℯ"]);
}

#[test]
fn pretty_names_constants_and_functions() {
    for (input, expected) in [
        ("theta", "θ"),
        ("omega_n", "ωₙ"),
        ("x1", "x₁"),
        ("v_0", "v₀"),
        ("x_max", "xₘₐₓ"),
        // No subscript b in Unicode, and two subscripts: as typed.
        ("y_b", "y_b"),
        ("x_1_2", "x_1_2"),
        ("omega_n^2", "ωₙ²"),
        ("zeta*omega_n", "ωₙ⋅ζ"),
        ("2*pi*t", "2⋅π⋅t"),
        ("3 + 4*i", "3 + 4⋅i"),
        ("abs(x - 1)", "│x - 1│"),
        ("log(x)", "log(x)"),
        ("heaviside(t - 1)", "heaviside(t - 1)"),
    ] {
        check_pretty(&parse(input), &[expected]);
    }
    check_pretty(&parse("exp(-i*omega*t)"), &[" -ω⋅t⋅i", "ℯ"]);
}

#[test]
fn pretty_unknown_functions() {
    let x = |order, arg| Expr::fun("x", order, arg);
    check_pretty(&x(0, t()), &["x(t)"]);
    check_pretty(&x(1, t()), &["d", "──x(t)", "dt"]);
    check_pretty(&x(2, t()), &["d²", "───x(t)", "dt²"]);
    check_pretty(&x(1, Expr::int(0)), &["x'(0)"]);
    check_pretty(&x(4, Expr::int(0)), &["x⁽⁴⁾(0)"]);
    let ode = Expr::sym("m")
        .times(&x(2, t()))
        .plus(&Expr::sym("k").times(&x(0, t())));
    check_pretty(&ode, &["  d²", "m⋅───x(t) + k⋅x(t)", "  dt²"]);
    // The same expression built by the constructors and by the parser.
    let built = Expr::frac(3, 2).times(&Expr::call(Func::Sin, vec![Expr::int(4).times(&t())]));
    assert_eq!(to_pretty(&built), to_pretty(&parse("3/2*sin(4*t)")));
}
