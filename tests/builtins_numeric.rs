//! Numeric builtins (reductions, orderings, linear algebra, polynomials,
//! interpolation) run through the interpreter.
//!
//! Expected values come from GNU Octave 7 running the same code, except
//! the rows marked as MATLAB rules (where Octave differs from MATLAB), and
//! the hand-checked cases at the end. Each case prints
//! "class RxC: elements..." so that shape, class and values are all
//! compared; `Approx` rounds to 10 decimals where LAPACK and our
//! eigenvalue iteration may differ in the last bits.

use std::{cell::RefCell, io::Write, rc::Rc};

use Kind::*;

struct Buf(Rc<RefCell<Vec<u8>>>);

impl Write for Buf {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().extend_from_slice(b);
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

fn interp() -> (odelab::lang::Interp, Rc<RefCell<Vec<u8>>>) {
    let buf = Rc::new(RefCell::new(Vec::new()));
    (odelab::lang::Interp::new(Box::new(Buf(buf.clone()))), buf)
}

fn run(src: &str) -> String {
    let (mut it, buf) = interp();
    let p = odelab::syntax::parse_program(src).unwrap();
    if let Err(e) = it.run_program(&p) {
        panic!("error {e} running:\n{src}");
    }
    let s = String::from_utf8(buf.borrow().clone()).unwrap();
    s
}

/// The message of the error `src` raises.
fn run_err(src: &str) -> String {
    let (mut it, _) = interp();
    let p = odelab::syntax::parse_program(src).unwrap();
    match it.run_program(&p) {
        Ok(()) => panic!("expected an error from: {src}"),
        Err(e) => e.to_string(),
    }
}

/// How a case prints its value (`+ 0` turns -0 into 0).
#[derive(Clone, Copy)]
enum Kind {
    /// 15 significant digits.
    Exact,
    /// 17 significant digits: every bit.
    Full,
    /// Rounded to 10 decimals.
    Approx,
    /// (re,im) pairs, 15 digits.
    Complex,
    /// (re,im) pairs rounded to 10 decimals.
    ComplexApprox,
}

fn printer(kind: Kind) -> &'static str {
    match kind {
        Exact => "printf(' %.15g', vq + 0);",
        Full => "printf(' %.17g', vq + 0);",
        Approx => "printf(' %.12g', round(vq * 1e10) / 1e10 + 0);",
        Complex => "printf(' (%.15g,%.15g)', [real(vq(:)) imag(vq(:))].' + 0);",
        ComplexApprox => {
            "printf(' (%.12g,%.12g)', round([real(vq(:)) imag(vq(:))].' * 1e10) / 1e10 + 0);"
        }
    }
}

/// Run every (setup, expression, kind, expected line) in one program.
fn check(cases: &[(&str, &str, Kind, &str)]) {
    let mut src = String::new();
    for (setup, expr, kind, _) in cases {
        src.push_str(&format!(
            "{setup}\nvq = {expr}; printf('%s %dx%d:', class(vq), size(vq, 1), size(vq, 2)); if ~isempty(vq), {} end; printf('\\n');\n",
            printer(*kind)
        ));
    }
    let out = run(&src);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), cases.len(), "output:\n{out}");
    for ((setup, expr, _, expected), got) in cases.iter().zip(lines) {
        assert_eq!(got, *expected, "{setup} {expr}");
    }
}

#[test]
fn sum_prod_mean() {
    check(&[
        ("", "sum([1 2; 3 4])", Exact, "double 1x2: 4 6"),
        ("", "sum([1 2; 3 4], 2)", Exact, "double 2x1: 3 7"),
        ("", "sum([1 2 3])", Exact, "double 1x1: 6"),
        ("", "sum([1; 2; 3])", Exact, "double 1x1: 6"),
        ("", "sum([])", Exact, "double 1x1: 0"),
        ("", "sum(zeros(0, 3))", Exact, "double 1x3: 0 0 0"),
        ("", "sum(zeros(3, 0))", Exact, "double 1x0:"),
        ("", "sum(zeros(1, 0))", Exact, "double 1x1: 0"),
        ("", "sum([], 1)", Exact, "double 1x0:"), // MATLAB rule, by hand (Octave 7 differs)
        ("", "sum([], 2)", Exact, "double 0x1:"),
        ("", "sum([true true false])", Exact, "double 1x1: 2"),
        ("", "sum('abc')", Exact, "double 1x1: 294"),
        ("", "sum([1 2; 3 4], 3)", Exact, "double 2x2: 1 3 2 4"),
        ("", "sum(5)", Exact, "double 1x1: 5"),
        (
            "",
            "sum([0.1 0.2 0.3])",
            Full,
            "double 1x1: 0.60000000000000009",
        ),
        ("", "sum([1e16 1 1 -1e16])", Full, "double 1x1: 0"),
        ("", "sum([1+2i, 3-1i])", Complex, "double 1x1: (4,1)"),
        ("", "sum([1+2i; 3-2i])", Complex, "double 1x1: (4,0)"),
        ("", "prod([1 2 3 4])", Exact, "double 1x1: 24"),
        ("", "prod([])", Exact, "double 1x1: 1"),
        ("", "prod([1 2; 3 4])", Exact, "double 1x2: 3 8"),
        ("", "prod([1 2; 3 4], 2)", Exact, "double 2x1: 2 12"),
        ("", "prod([1i 1i])", Complex, "double 1x1: (-1,0)"),
        ("", "prod(zeros(0, 3))", Exact, "double 1x3: 1 1 1"),
        ("", "prod([true true])", Exact, "double 1x1: 1"),
        ("", "mean([1 2 3 4])", Exact, "double 1x1: 2.5"),
        ("", "mean([1 2; 3 4])", Exact, "double 1x2: 2 3"),
        ("", "mean([1 2; 3 4], 2)", Exact, "double 2x1: 1.5 3.5"),
        ("", "mean([])", Exact, "double 1x1: NaN"),
        ("", "mean([true false])", Exact, "double 1x1: 0.5"),
        ("", "mean([1+1i 3+3i])", Complex, "double 1x1: (2,2)"),
        ("", "mean(7)", Exact, "double 1x1: 7"),
    ]);
}

#[test]
fn cumulative() {
    check(&[
        ("", "cumsum([1 2 3])", Exact, "double 1x3: 1 3 6"),
        ("", "cumsum([1 2; 3 4])", Exact, "double 2x2: 1 4 2 6"),
        ("", "cumsum([1 2; 3 4], 2)", Exact, "double 2x2: 1 3 3 7"),
        ("", "cumsum([])", Exact, "double 0x0:"),
        ("", "cumsum([1; 2; 3])", Exact, "double 3x1: 1 3 6"),
        (
            "",
            "cumsum([1i 2 3i])",
            Complex,
            "double 1x3: (0,1) (2,1) (2,4)",
        ),
        ("", "cumprod([1 2 3 4])", Exact, "double 1x4: 1 2 6 24"),
        ("", "cumprod([1 2; 3 4])", Exact, "double 2x2: 1 3 2 8"),
        ("", "cumprod([1 2; 3 4], 2)", Exact, "double 2x2: 1 3 2 12"),
        (
            "",
            "cumprod([1i 1i 1i])",
            Complex,
            "double 1x3: (0,1) (-1,0) (0,-1)",
        ),
        ("", "cummax([1 3 2 5 4])", Exact, "double 1x5: 1 3 3 5 5"),
        ("", "cummin([5 3 4 1 2])", Exact, "double 1x5: 5 3 3 1 1"),
        ("", "cummax([NaN 1 NaN 3])", Exact, "double 1x4: NaN 1 1 3"),
        (
            "",
            "cummin([NaN 1 NaN 3 0])",
            Exact,
            "double 1x5: NaN 1 1 1 0",
        ),
        ("", "cummax([1 3; 2 1])", Exact, "double 2x2: 1 2 3 3"),
        ("", "cummax([1 3; 2 1], 2)", Exact, "double 2x2: 1 2 3 2"),
    ]);
}

#[test]
fn max_min() {
    check(&[
        ("", "max([3 1 4 1 5])", Exact, "double 1x1: 5"),
        ("[m, i] = max([3 1 4 1 5]);", "i", Exact, "double 1x1: 5"),
        ("", "max([1 5; 7 2])", Exact, "double 1x2: 7 5"),
        ("[m, i] = max([1 5; 7 2]);", "i", Exact, "double 1x2: 2 1"),
        ("", "max([1 5; 7 2], [], 2)", Exact, "double 2x1: 5 7"),
        (
            "[m, i] = max([1 5; 7 2], [], 2);",
            "i",
            Exact,
            "double 2x1: 2 1",
        ),
        ("", "max([1 5; 7 2], [], 1)", Exact, "double 1x2: 7 5"),
        ("", "max([1 5; 7 2], 3)", Exact, "double 2x2: 3 7 5 3"),
        ("", "max([1 2 3], [2; 0])", Exact, "double 2x3: 2 1 2 2 3 3"),
        (
            "[m, i] = max([NaN 2 5 5 NaN]);",
            "m",
            Exact,
            "double 1x1: 5",
        ),
        (
            "[m, i] = max([NaN 2 5 5 NaN]);",
            "i",
            Exact,
            "double 1x1: 3",
        ),
        ("[m, i] = max([NaN NaN]);", "m", Exact, "double 1x1: NaN"),
        ("[m, i] = max([NaN NaN]);", "i", Exact, "double 1x1: 1"),
        ("", "max([NaN 1], [2 NaN])", Exact, "double 1x2: 2 1"),
        ("", "min([4 2 8; 1 9 0])", Exact, "double 1x3: 1 2 0"),
        ("[m, i] = min([4 2 2]);", "i", Exact, "double 1x1: 2"),
        ("", "max([])", Exact, "double 0x0:"),
        ("", "max(zeros(0, 3))", Exact, "double 0x3:"),
        ("", "max(zeros(3, 0))", Exact, "double 1x0:"),
        ("", "min([])", Exact, "double 0x0:"),
        ("", "max([-5, 1+1i])", Exact, "double 1x1: -5"),
        ("", "max([1-1i, 1+1i])", Complex, "double 1x1: (1,1)"),
        ("", "min([1-1i, 1+1i])", Complex, "double 1x1: (1,-1)"),
        ("[m, i] = max([1i, -1]);", "i", Exact, "double 1x1: 2"),
        ("", "max([true false])", Exact, "logical 1x1: 1"),
        ("", "max('ab')", Exact, "double 1x1: 98"),
        ("", "max(true, false)", Exact, "logical 1x1: 1"),
        ("", "max(3, 7)", Exact, "double 1x1: 7"),
        ("", "min(NaN, 2)", Exact, "double 1x1: 2"),
        ("", "max(NaN, NaN)", Exact, "double 1x1: NaN"),
        ("", "min([3 -1; -2 5], [], 2)", Exact, "double 2x1: -1 -2"),
        ("", "max(-0.5, [-1 0 1])", Exact, "double 1x3: -0.5 0 1"),
        (
            "[m, i] = max([2 7; 9 1; 9 3]);",
            "i",
            Exact,
            "double 1x2: 2 1",
        ),
    ]);
}

#[test]
fn diff() {
    check(&[
        ("", "diff([1 4 9 16])", Exact, "double 1x3: 3 5 7"),
        ("", "diff([1 4 9 16], 2)", Exact, "double 1x2: 2 2"),
        ("", "diff([1 2; 4 8])", Exact, "double 1x2: 3 6"),
        (
            "",
            "diff([1 2 4; 4 8 16], 1, 2)",
            Exact,
            "double 2x2: 1 4 2 8",
        ),
        ("", "diff([1; 4; 9])", Exact, "double 2x1: 3 5"),
        ("", "diff([])", Exact, "double 0x0:"),
        ("", "diff(5)", Exact, "double 0x0:"),
        ("", "diff([1 2 3], 0)", Exact, "double 1x3: 1 2 3"),
        ("", "diff([1 2 4; 4 8 16], 3, 2)", Exact, "double 2x0:"),
        (
            "",
            "diff([1 2 4; 4 8 16; 9 10 20], 2)",
            Exact,
            "double 1x3: 2 -4 -8",
        ),
        (
            "",
            "diff([1i 3 2+2i])",
            Complex,
            "double 1x2: (3,-1) (-1,2)",
        ),
        ("", "diff([1 4 9 16], 3)", Exact, "double 1x1: 0"),
        ("", "diff([true false true])", Exact, "double 1x2: -1 1"),
    ]);
}

#[test]
fn sort() {
    check(&[
        ("", "sort([3 1 2])", Exact, "double 1x3: 1 2 3"),
        (
            "[s, i] = sort([3 1 2 1]);",
            "i",
            Exact,
            "double 1x4: 2 4 3 1",
        ),
        ("", "sort([3 1 2], 'descend')", Exact, "double 1x3: 3 2 1"),
        (
            "[s, i] = sort([2 1 2 1], 'descend');",
            "i",
            Exact,
            "double 1x4: 1 3 2 4",
        ),
        ("", "sort([3 1; 2 4])", Exact, "double 2x2: 2 3 1 4"),
        ("", "sort([3 1; 2 4], 2)", Exact, "double 2x2: 1 2 3 4"),
        (
            "[s, i] = sort([3 NaN 1 3 NaN 2]);",
            "s",
            Exact,
            "double 1x6: 1 2 3 3 NaN NaN",
        ),
        (
            "[s, i] = sort([3 NaN 1 3 NaN 2]);",
            "i",
            Exact,
            "double 1x6: 3 6 1 4 2 5",
        ),
        (
            "[s, i] = sort([3 NaN 1 3 NaN 2], 'descend');",
            "s",
            Exact,
            "double 1x6: NaN NaN 3 3 2 1",
        ),
        (
            "[s, i] = sort([3 NaN 1 3 NaN 2], 'descend');",
            "i",
            Exact,
            "double 1x6: 2 5 1 4 6 3",
        ),
        ("", "sort('hello')", Exact, "char 1x5: 101 104 108 108 111"),
        ("", "sort([true false true])", Exact, "logical 1x3: 0 1 1"),
        (
            "",
            "sort([1+1i, -2, 0.5])",
            Complex,
            "double 1x3: (0.5,0) (1,1) (-2,0)",
        ),
        ("", "sort([], 'descend')", Exact, "double 0x0:"),
        (
            "",
            "sort([3 1 2], 2, 'descend')",
            Exact,
            "double 1x3: 3 2 1",
        ),
        ("[s, i] = sort([5; 3; 4]);", "i", Exact, "double 3x1: 2 3 1"),
        (
            "[s, i] = sort([3 1; 2 4], 'descend');",
            "i",
            Exact,
            "double 2x2: 1 2 2 1",
        ),
    ]);
}

#[test]
fn find() {
    check(&[
        ("", "find([0 1 0 1])", Exact, "double 1x2: 2 4"),
        ("", "find([0; 1; 1])", Exact, "double 2x1: 2 3"),
        ("", "find([1 0; 0 1])", Exact, "double 2x1: 1 4"),
        ("[r, c] = find([1 0; 0 1]);", "r", Exact, "double 2x1: 1 2"),
        ("[r, c] = find([1 0; 0 1]);", "c", Exact, "double 2x1: 1 2"),
        (
            "[r, c, v] = find([0 5; 7 0]);",
            "r",
            Exact,
            "double 2x1: 2 1",
        ),
        (
            "[r, c, v] = find([0 5; 7 0]);",
            "c",
            Exact,
            "double 2x1: 1 2",
        ),
        (
            "[r, c, v] = find([0 5; 7 0]);",
            "v",
            Exact,
            "double 2x1: 7 5",
        ),
        ("", "find([0 1 1 1], 2)", Exact, "double 1x2: 2 3"),
        ("", "find([0 1 1 1], 2, 'last')", Exact, "double 1x2: 3 4"),
        ("", "find([])", Exact, "double 0x0:"),
        ("", "find(zeros(1, 3))", Exact, "double 1x0:"),
        ("", "find(zeros(3))", Exact, "double 0x1:"),
        ("", "find([0 NaN])", Exact, "double 1x1: 2"),
        ("", "find(5)", Exact, "double 1x1: 1"),
        ("", "find([1i 0])", Exact, "double 1x1: 1"),
        ("", "find([3 0 2] > 1)", Exact, "double 1x2: 1 3"),
        ("[r, c] = find([0 1 1]);", "c", Exact, "double 1x2: 2 3"),
    ]);
}

#[test]
fn any_all() {
    check(&[
        ("", "any([0 0 1])", Exact, "logical 1x1: 1"),
        ("", "all([1 1 0])", Exact, "logical 1x1: 0"),
        ("", "any([0 1; 0 0])", Exact, "logical 1x2: 0 1"),
        ("", "all([1 1; 0 1])", Exact, "logical 1x2: 0 1"),
        ("", "any([0 1; 0 0], 2)", Exact, "logical 2x1: 1 0"),
        ("", "all([1 1; 0 1], 2)", Exact, "logical 2x1: 1 0"),
        ("", "any([])", Exact, "logical 1x1: 0"),
        ("", "all([])", Exact, "logical 1x1: 1"),
        ("", "any(zeros(0, 3))", Exact, "logical 1x3: 0 0 0"),
        ("", "all(zeros(0, 3))", Exact, "logical 1x3: 1 1 1"),
        ("", "any(NaN)", Exact, "logical 1x1: 0"),
        ("", "all([1 2 3])", Exact, "logical 1x1: 1"),
        ("", "any([0 0])", Exact, "logical 1x1: 0"),
        ("", "any(1i)", Exact, "logical 1x1: 1"),
    ]);
}

#[test]
fn trapz() {
    check(&[
        ("", "trapz([1 2 3])", Exact, "double 1x1: 4"),
        ("", "trapz([1 2 3], [1 4 9])", Exact, "double 1x1: 9"),
        ("", "trapz([0 1 3], [1 4 9])", Exact, "double 1x1: 15.5"),
        ("", "trapz([1 2; 3 4; 5 6])", Exact, "double 1x2: 6 8"),
        (
            "",
            "trapz([0 2 4], [1 2; 3 4; 5 6])",
            Exact,
            "double 1x2: 12 16",
        ),
        ("", "trapz([1 2; 3 4], 2)", Exact, "double 2x1: 1.5 3.5"),
        ("", "trapz([])", Exact, "double 1x1: 0"),
        ("", "trapz([0; 1; 3], [1; 4; 9])", Exact, "double 1x1: 15.5"),
        (
            "",
            "trapz(0:0.1:1, (0:0.1:1).^2)",
            Exact,
            "double 1x1: 0.335",
        ),
        ("", "trapz([1i 2 3])", Complex, "double 1x1: (3.5,0.5)"),
        (
            "",
            "trapz([0 2 4], [1 2; 3 4; 5 6], 1)",
            Exact,
            "double 1x2: 12 16",
        ),
    ]);
}

#[test]
fn norm() {
    check(&[
        ("", "norm([3 4])", Exact, "double 1x1: 5"),
        ("", "norm([3 4], 1)", Exact, "double 1x1: 7"),
        ("", "norm([3 -4], Inf)", Exact, "double 1x1: 4"),
        (
            "",
            "norm([1 2 3], 3)",
            Exact,
            "double 1x1: 3.30192724889463",
        ),
        (
            "",
            "norm([1 2; 3 4])",
            Exact,
            "double 1x1: 5.46498570421904",
        ),
        (
            "",
            "norm([1 2; 3 4], 'fro')",
            Exact,
            "double 1x1: 5.47722557505166",
        ),
        ("", "norm([1 2; 3 4], 1)", Exact, "double 1x1: 6"),
        ("", "norm([1 2; 3 4], Inf)", Exact, "double 1x1: 7"),
        ("", "norm([])", Exact, "double 1x1: 0"),
        ("", "norm(3+4i)", Exact, "double 1x1: 5"),
        (
            "",
            "norm([1e200 1e200])",
            Exact,
            "double 1x1: 1.4142135623731e+200",
        ),
        ("", "norm([1 -2], -Inf)", Exact, "double 1x1: 1"),
        ("", "norm([1; 2; 2])", Exact, "double 1x1: 3"),
        ("", "norm([3 4], 'inf')", Exact, "double 1x1: 4"),
        (
            "",
            "norm([1 2 3; 4 5 6])",
            Exact,
            "double 1x1: 9.50803200069572",
        ),
        ("", "norm([1 NaN])", Exact, "double 1x1: NaN"),
        (
            "",
            "norm([1i 1; 0 1])",
            Exact,
            "double 1x1: 1.61803398874989",
        ),
    ]);
}

#[test]
fn det_inv_trace_rank() {
    check(&[
        ("", "det([1 2; 3 4])", Exact, "double 1x1: -2"),
        ("", "det([2 0 0; 0 3 0; 0 0 4])", Exact, "double 1x1: 24"),
        ("", "det([1 2 3 4; 5 6 7 8; 2 6 4 8; 3 1 1 2])", Exact, "double 1x1: 72"),
        ("", "det([])", Exact, "double 1x1: 1"),
        ("", "det([1+1i 0; 0 2])", Complex, "double 1x1: (2,2)"),
        ("", "det(5)", Exact, "double 1x1: 5"),
        ("", "det([4 3; 6 3])", Exact, "double 1x1: -6"),
        ("", "inv([1 2; 3 4])", Exact, "double 2x2: -2 1.5 1 -0.5"),
        ("", "inv([2 0; 0 4])", Exact, "double 2x2: 0.5 0 0 0.25"),
        ("", "inv([4 1 0 0; 1 4 1 0; 0 1 4 1; 0 0 1 4])", Approx, "double 4x4: 0.2679425837 -0.0717703349 0.019138756 -0.004784689 -0.0717703349 0.2870813397 -0.0765550239 0.019138756 0.019138756 -0.0765550239 0.2870813397 -0.0717703349 -0.004784689 0.019138756 -0.0717703349 0.2679425837"),
        ("", "inv([4 7 2 3; 0 5 1 2; 1 0 3 1; 2 1 1 4])", Approx, "double 4x4: 0.2631578947 0.0631578947 -0.0421052632 -0.1368421053 -0.3684210526 0.1315789474 0.0789473684 0.1315789474 -0.0526315789 -0.0526315789 0.3684210526 -0.0526315789 0 -0.1 -0.1 0.3"),
        ("", "inv(4)", Exact, "double 1x1: 0.25"),
        ("", "inv([])", Exact, "double 0x0:"),
        ("", "inv([1i 0; 0 2])", Complex, "double 2x2: (0,-1) (0,0) (0,0) (0.5,0)"),
        ("", "inv([2 1 0; 1 2 1; 0 1 2])", Exact, "double 3x3: 0.75 -0.5 0.25 -0.5 1 -0.5 0.25 -0.5 0.75"),
        ("", "trace([1 2; 3 4])", Exact, "double 1x1: 5"),
        ("", "trace(7)", Exact, "double 1x1: 7"),
        ("", "rank([1 2; 2 4])", Exact, "double 1x1: 1"),
        ("", "rank(eye(3))", Exact, "double 1x1: 3"),
        ("", "rank([1 2 3; 4 5 6; 7 8 9])", Exact, "double 1x1: 2"),
        ("", "rank([1 2 3; 2 4 6])", Exact, "double 1x1: 1"),
        ("", "rank(zeros(2))", Exact, "double 1x1: 0"),
        ("", "rank([])", Exact, "double 1x1: 0"),
    ]);
}

#[test]
fn diag_transpose_kron_dot_cross() {
    check(&[
        ("", "diag([1 2 3])", Exact, "double 3x3: 1 0 0 0 2 0 0 0 3"),
        ("", "diag([1 2], 1)", Exact, "double 3x3: 0 0 0 1 0 0 0 2 0"),
        (
            "",
            "diag([1 2], -1)",
            Exact,
            "double 3x3: 0 1 0 0 0 2 0 0 0",
        ),
        ("", "diag([1 2; 3 4])", Exact, "double 2x1: 1 4"),
        ("", "diag([1 2 3; 4 5 6], 1)", Exact, "double 2x1: 2 6"),
        ("", "diag([1 2 3; 4 5 6], -1)", Exact, "double 1x1: 4"),
        ("", "diag([])", Exact, "double 0x0:"),
        ("", "diag([1; 2])", Exact, "double 2x2: 1 0 0 2"),
        ("", "diag(5)", Exact, "double 1x1: 5"),
        ("", "diag([1 2 3; 4 5 6], 5)", Exact, "double 0x1:"),
        ("", "transpose([1 2; 3 4])", Exact, "double 2x2: 1 2 3 4"),
        (
            "",
            "transpose([1+1i 2])",
            Complex,
            "double 2x1: (1,1) (2,0)",
        ),
        (
            "",
            "ctranspose([1+1i 2])",
            Complex,
            "double 2x1: (1,-1) (2,0)",
        ),
        ("", "kron([1 2], [1; 1])", Exact, "double 2x2: 1 1 2 2"),
        (
            "",
            "kron([1 2; 3 4], [1 1])",
            Exact,
            "double 2x4: 1 3 1 3 2 4 2 4",
        ),
        (
            "",
            "kron(eye(2), [1 2; 3 4])",
            Exact,
            "double 4x4: 1 3 0 0 2 4 0 0 0 0 1 3 0 0 2 4",
        ),
        (
            "",
            "kron([1 1i], [1i; 2])",
            Complex,
            "double 2x2: (0,1) (2,0) (-1,0) (0,2)",
        ),
        ("", "dot([1 2 3], [4 5 6])", Exact, "double 1x1: 32"),
        ("", "dot([1 2 3], [4; 5; 6])", Exact, "double 1x1: 32"),
        ("", "dot([1i 1], [1i 1])", Exact, "double 1x1: 2"),
        ("", "dot([1i 2], [1 1])", Complex, "double 1x1: (2,-1)"),
        (
            "",
            "dot([1 2; 3 4], [1 2; 3 4])",
            Exact,
            "double 1x2: 10 20",
        ),
        ("", "cross([1 0 0], [0 1 0])", Exact, "double 1x3: 0 0 1"),
        (
            "",
            "cross([1; 2; 3], [4; 5; 6])",
            Exact,
            "double 3x1: -3 6 -3",
        ),
        (
            "",
            "cross([1 2 3; 4 5 6; 7 8 10], eye(3))",
            Exact,
            "double 3x3: 0 7 -4 -8 0 2 6 -3 0",
        ),
    ]);
}

#[test]
fn polyval_roots_poly_conv() {
    check(&[
        ("", "polyval([1 2 3], 2)", Exact, "double 1x1: 11"),
        ("", "polyval([1 2 3], [0 1 2])", Exact, "double 1x3: 3 6 11"),
        ("", "polyval([1 0 -1], [1 2; 3 4])", Exact, "double 2x2: 0 8 3 15"),
        ("", "polyval([1 0 1], 1i)", Exact, "double 1x1: 0"),
        ("", "polyval(3, [1 2])", Exact, "double 1x2: 3 3"),
        ("", "polyval([1 0 0], 1+1i)", Complex, "double 1x1: (0,2)"),
        ("", "polyval([1i 1], 2)", Complex, "double 1x1: (1,2)"),
        ("", "polyval([2 -1 0.5], 0.1)", Exact, "double 1x1: 0.42"),
        ("", "roots([1 -3 2])", Exact, "double 2x1: 2 1"),
        ("", "roots([1 0 16])", Complex, "double 2x1: (0,4) (0,-4)"),
        ("", "roots([1 -6 11 -6])", Approx, "double 3x1: 3 2 1"),
        ("", "roots([0 0 1 -3 2])", Exact, "double 2x1: 2 1"),
        ("", "roots([1 -1 0 0])", Exact, "double 3x1: 0 0 1"), // MATLAB rule, by hand (Octave 7 differs)
        ("", "roots([2 -4])", Exact, "double 1x1: 2"),
        ("", "roots([1 2 3])", ComplexApprox, "double 2x1: (-1,1.4142135624) (-1,-1.4142135624)"),
        ("", "roots([1 0 0 -1])", ComplexApprox, "double 3x1: (-0.5,0.8660254038) (-0.5,-0.8660254038) (1,0)"),
        ("", "roots([1 -10 35 -50 24])", Approx, "double 4x1: 4 3 2 1"),
        ("", "roots([1 2 5])", Complex, "double 2x1: (-1,2) (-1,-2)"),
        ("", "roots([1 0 -1])", Exact, "double 2x1: -1 1"),
        ("", "roots([1 0 0 0 0 0 0 0 -1])", ComplexApprox, "double 8x1: (-1,0) (-0.7071067812,0.7071067812) (-0.7071067812,-0.7071067812) (0,1) (0,-1) (1,0) (0.7071067812,0.7071067812) (0.7071067812,-0.7071067812)"),
        ("", "roots([1 0 0 0 1])", ComplexApprox, "double 4x1: (-0.7071067812,0.7071067812) (-0.7071067812,-0.7071067812) (0.7071067812,0.7071067812) (0.7071067812,-0.7071067812)"),
        ("", "roots([2 0 0 0 0 1])", ComplexApprox, "double 5x1: (-0.8705505633,0) (-0.2690149185,0.827942786) (-0.2690149185,-0.827942786) (0.7042902002,0.5116967825) (0.7042902002,-0.5116967825)"),
        ("", "roots(5)", Exact, "double 0x1:"),
        ("", "roots([])", Exact, "double 0x1:"), // MATLAB rule, by hand (Octave 7 differs)
        ("", "roots([1 -2i])", Complex, "double 1x1: (0,2)"),
        ("", "roots([1 0 -2 0])", Approx, "double 3x1: 0 -1.4142135624 1.4142135624"), // MATLAB rule, by hand (Octave 7 differs)
        ("", "roots([1; -3; 2])", Exact, "double 2x1: 2 1"),
        ("", "roots([1 0.4 4])", Complex, "double 2x1: (-0.2,1.98997487421324) (-0.2,-1.98997487421324)"),
        ("", "roots([1 2 3 4 5 6 7])", ComplexApprox, "double 6x1: (-1.307869744,0.5932947074) (-1.307869744,-0.5932947074) (0.7103788693,1.1068452984) (0.7103788693,-1.1068452984) (-0.4025091254,1.3416668278) (-0.4025091254,-1.3416668278)"),
        ("", "poly([2 1])", Exact, "double 1x3: 1 -3 2"),
        ("", "poly([1 2; 3 4])", Approx, "double 1x3: 1 -5 -2"),
        ("", "poly([])", Exact, "double 1x1: 1"),
        ("", "poly([1i -1i])", Exact, "double 1x3: 1 0 1"),
        ("", "poly([1i 2])", Complex, "double 1x3: (1,0) (-2,-1) (0,2)"),
        ("", "poly(eye(2))", Exact, "double 1x3: 1 -2 1"),
        ("", "poly([2 0; 0 3])", Exact, "double 1x3: 1 -5 6"),
        ("", "poly([0 1; -4 0])", Approx, "double 1x3: 1 0 4"),
        ("", "poly([2; 3])", Exact, "double 1x3: 1 -5 6"),
        ("", "poly(5)", Exact, "double 1x2: 1 -5"),
        ("", "poly([1 2 3; 4 5 6; 7 8 10])", Approx, "double 1x4: 1 -16 -12 3"),
        ("", "poly([0 1; -2 -3])", Approx, "double 1x3: 1 3 2"),
        ("", "poly([-1+2i, -1-2i])", Exact, "double 1x3: 1 2 5"),
        ("", "conv([1 2], [1 3])", Exact, "double 1x3: 1 5 6"),
        ("", "conv([1; 2], [1 2 3])", Exact, "double 1x4: 1 4 7 6"),
        ("", "conv([1 2 3], [1; 2])", Exact, "double 1x4: 1 4 7 6"),
        ("", "conv([1; 2], [3 4])", Exact, "double 1x3: 3 10 8"),
        ("", "conv([1 1], [1 -1])", Exact, "double 1x3: 1 0 -1"),
        ("", "conv(2, [1 2])", Exact, "double 1x2: 2 4"),
        ("", "conv([1i 1], [1i 1])", Complex, "double 1x3: (-1,0) (0,2) (1,0)"),
        ("", "conv([1 2 3], [4 5 6 7])", Exact, "double 1x6: 4 13 28 34 32 21"),
    ]);
}

#[test]
fn interp1() {
    check(&[
        (
            "",
            "interp1([1 2 3], [10 20 30], 2.5)",
            Exact,
            "double 1x1: 25",
        ),
        (
            "",
            "interp1([1 2 3], [10 20 30], [0 1 1.5 3 4])",
            Exact,
            "double 1x5: NaN 10 15 30 NaN",
        ), // MATLAB rule, by hand (Octave 7 differs)
        (
            "",
            "interp1([1 2 3], [10 20 30], [1.4 1.5 2.6], 'nearest')",
            Exact,
            "double 1x3: 10 20 30",
        ),
        (
            "",
            "interp1([1 2 3], [10 20 30], [0 4], 'linear', 'extrap')",
            Exact,
            "double 1x2: 0 40",
        ),
        (
            "",
            "interp1([1 2 3], [10 20 30], [0 4], 'linear', -1)",
            Exact,
            "double 1x2: -1 -1",
        ),
        (
            "",
            "interp1([3 2 1], [30 20 10], 1.5)",
            Exact,
            "double 1x1: 15",
        ),
        (
            "",
            "interp1([1 2 3], [10 20 30], [1.5; 2.5])",
            Exact,
            "double 2x1: 15 25",
        ),
        (
            "",
            "interp1([1 2 3], [10 100; 20 200; 30 300], [1.5 2.5])",
            Exact,
            "double 2x2: 15 25 150 250",
        ),
        ("", "interp1([10 20 30], 1.5)", Exact, "double 1x1: 15"),
        (
            "",
            "interp1([1 2 3], [10 20 30], [1.5 2 2.5], 'previous')",
            Exact,
            "double 1x3: 10 20 20",
        ),
        (
            "",
            "interp1([1 2 3], [10 20 30], [1.5 2 2.5], 'next')",
            Exact,
            "double 1x3: 20 20 30",
        ),
        (
            "",
            "interp1([1 2 3], [10 20 30], [0 4], 'nearest', 'extrap')",
            Exact,
            "double 1x2: 10 30",
        ),
        (
            "",
            "interp1([0 1 4], [0 1 16], [0.5 2 3 NaN])",
            Exact,
            "double 1x4: 0.5 6 11 NaN",
        ), // MATLAB rule, by hand (Octave 7 differs)
        (
            "",
            "interp1([1 2 3], [10 20 30], [1.5 2.5; 1 3])",
            Exact,
            "double 2x2: 15 10 25 30",
        ),
        (
            "",
            "interp1([2 1 3], [20 10 30], 1.25)",
            Exact,
            "double 1x1: 12.5",
        ),
        (
            "",
            "interp1([1 2], [1i 2], 1.5)",
            Complex,
            "double 1x1: (1,0.5)",
        ),
        (
            "",
            "interp1([0 0.1 0.2], [1 2 4], 0.15)",
            Exact,
            "double 1x1: 3",
        ),
    ]);
}

#[test]
fn rounding_matches_left_to_right_evaluation() {
    check(&[
        (
            "",
            "sum(0.1 * ones(1, 10))",
            Full,
            "double 1x1: 0.99999999999999989",
        ),
        ("", "sum(1:100000)", Full, "double 1x1: 5000050000"),
        (
            "",
            "mean([0.1 0.2 0.3])",
            Full,
            "double 1x1: 0.20000000000000004",
        ),
        (
            "",
            "cumsum([0.1 0.2 0.3])",
            Full,
            "double 1x3: 0.10000000000000001 0.30000000000000004 0.60000000000000009",
        ),
        ("", "inv([1 2; 2 4])", Exact, "double 2x2: Inf Inf Inf Inf"),
        ("", "inv(0)", Exact, "double 1x1: Inf"),
        (
            "",
            "polyval([0.1 0.2 0.3], 0.7)",
            Full,
            "double 1x1: 0.48899999999999999",
        ),
        (
            "",
            "prod([0.1 0.2 0.3])",
            Full,
            "double 1x1: 0.006000000000000001",
        ),
        (
            "",
            "trapz([0 0.1 0.3], [0.2 0.5 0.7])",
            Full,
            "double 1x1: 0.15499999999999997",
        ),
        (
            "",
            "interp1([0 0.1 0.3], [0.2 0.5 0.7], 0.25)",
            Full,
            "double 1x1: 0.64999999999999991",
        ),
        (
            "",
            "conv([0.1 0.2], [0.3 0.4 0.5])",
            Full,
            "double 1x4: 0.029999999999999999 0.10000000000000001 0.13 0.10000000000000001",
        ),
        (
            "",
            "dot([0.1 0.2 0.3], [0.4 0.5 0.6])",
            Full,
            "double 1x1: 0.32000000000000001",
        ),
        (
            "",
            "norm([0.1 0.2 0.3])",
            Full,
            "double 1x1: 0.37416573867739417",
        ),
        ("", "cummin([3 1; 2 5])", Exact, "double 2x2: 3 2 1 1"),
        (
            "",
            "sort([3 1 2; 9 7 8], 2)",
            Exact,
            "double 2x3: 1 7 2 8 3 9",
        ),
        ("", "max([1 2; 3 4], [], 3)", Exact, "double 2x2: 1 3 2 4"),
    ]);
}

/// MATLAB behaviour Octave 7 does not share, and exactness; by hand.
#[test]
fn matlab_rules_by_hand() {
    check(&[
        ("", "sum([1 2; 3 4], 'all')", Exact, "double 1x1: 10"),
        ("", "mean([1 2; 3 4], 'all')", Exact, "double 1x1: 2.5"),
        ("", "max([1 5; 7 2], [], 'all')", Exact, "double 1x1: 7"),
        // Column-major [1 7 5 2]: the 7 is element 2.
        (
            "[m, i] = max([1 5; 7 2], [], 'all');",
            "i",
            Exact,
            "double 1x1: 2",
        ),
        ("", "any([0 0; 0 1], 'all')", Exact, "logical 1x1: 1"),
        // A scalar counts as a row vector.
        ("", "find(0)", Exact, "double 1x0:"),
        // diff(X, n) moves to the next non-singleton dimension, then gives [].
        ("", "diff([1 2 3], 3)", Exact, "double 0x0:"),
        ("", "diff([1; 2; 3], 5)", Exact, "double 0x0:"),
        // diff(diff(X)): [3 3 4], then along the columns [0 1].
        ("", "diff([1 2 3; 4 5 7], 2)", Exact, "double 1x2: 0 1"),
        ("", "diff([1 2 3; 4 5 7], 2, 1)", Exact, "double 0x3:"),
        // Closed forms for small matrices: exact on integers.
        ("", "det([1 2; 3 4])", Full, "double 1x1: -2"),
        ("", "inv([1 2; 3 4])", Full, "double 2x2: -2 1.5 1 -0.5"),
        // Exactly singular (the determinant is 0): Inf, with a warning.
        (
            "",
            "inv([1 2 3; 4 5 6; 7 8 9])",
            Exact,
            "double 3x3: Inf Inf Inf Inf Inf Inf Inf Inf Inf",
        ),
        ("", "norm([3 4])", Full, "double 1x1: 5"),
        (
            "",
            "interp1([1 2 3], [10 20 30], [0 4])",
            Exact,
            "double 1x2: NaN NaN",
        ),
        // trapz(y, dim) when the second argument is a scalar.
        ("", "trapz([1 2 3], 2)", Exact, "double 1x1: 4"),
        ("", "trapz([1 2 3], 1)", Exact, "double 1x3: 0 0 0"),
        // x^2 (x - 1): the zero roots first, as MATLAB's roots.m lists them.
        ("", "roots([1 -1 0])", Exact, "double 2x1: 0 1"),
        ("", "max([true false], [], 2)", Exact, "logical 1x1: 1"),
        ("", "cummax([true false])", Exact, "logical 1x2: 1 1"),
    ]);
}

#[test]
fn multiple_outputs() {
    let out = run("[m, i] = min([4 2 2; 1 5 0]); disp(m); disp(i);\n[s, k] = sort([3 1 2], 'descend'); disp(s); disp(k);");
    assert_eq!(
        out,
        "   1   2   0\n   2   1   2\n   3   2   1\n   1   3   2\n"
    );
    assert!(run_err("[m, i] = max([1 2], [3 0]);").contains("two output"));
}

#[test]
fn errors_name_the_function() {
    let cases = [
        (
            "cross([1 2], [3 4])",
            "cross: both vectors must have 3 elements",
        ),
        ("det([1 2 3])", "det: matrix must be square"),
        ("inv(ones(2, 3))", "inv: matrix must be square"),
        ("trace([1 2])", "trace: matrix must be square"),
        (
            "sort([1 2], 'sideways')",
            "sort: mode must be 'ascend' or 'descend', not 'sideways'",
        ),
        ("roots([1 NaN])", "roots: input must not contain NaN or Inf"),
        ("roots([1 2; 3 4])", "roots: the input must be a vector"),
        ("sum({1})", "sum: argument must be numeric, not cell"),
        (
            "sum([1 2], 0)",
            "sum: dimension must be a positive integer scalar",
        ),
        ("sum([1 2], 'rows')", "sum: unknown option 'rows'"),
        (
            "max([1 2], 5, 2)",
            "max: the second argument must be [] when a dimension is given",
        ),
        (
            "interp1([1 1 2], [1 2 3], 1.5)",
            "interp1: the sample points x must be distinct",
        ),
        (
            "interp1([1 2 3], [1 2], 1.5)",
            "interp1: x and y must have the same length",
        ),
        ("find([1 2], 0)", "find: n must be a positive integer"),
        (
            "norm([1 2; 3 4], 3)",
            "norm: matrix norms are 1, 2, Inf and 'fro'",
        ),
        (
            "poly(ones(2, 3))",
            "poly: argument must be a vector or a square matrix",
        ),
        ("conv([1 2; 3 4], 1)", "conv: A must be a vector"),
        ("dot([1 2], [1 2 3])", "dot: A and B must be the same size"),
        ("diag([1 2], 0.5)", "diag: k must be an integer"),
    ];
    for (src, message) in cases {
        assert_eq!(run_err(&format!("x = {src};")), message, "{src}");
    }
    assert!(run_err("interp1([1 2], [3 4], 1.5, 'spline')")
        .starts_with("interp1: method 'spline' is not supported"));
}

/// The companion matrix of x^n - 1 is a cyclic permutation, on which
/// unshifted QR stalls; the exceptional shifts must get every root.
#[test]
fn roots_of_unity_converge() {
    for n in [4, 8, 12, 16] {
        let src = format!(
            "p = [1 zeros(1, {}) -1]; r = roots(p); printf('%d %.1e\\n', numel(r), max(abs(r.^{n} - 1)));",
            n - 1
        );
        let out = run(&src);
        let (count, err) = out.trim().split_once(' ').unwrap();
        assert_eq!(count, n.to_string());
        let err: f64 = err.parse().unwrap();
        assert!(err < 1e-12, "x^{n} - 1: residual {err}");
    }
}
