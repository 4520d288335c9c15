//! Symbolic values in the language: `syms`, `sym`, the symbolic builtins
//! and operators, end to end. Expected outputs are derived by hand (each
//! noted) and follow MATLAB's conventions for which value comes back;
//! the text follows odelab's printer (`3/2*sin(4*t)`, textbook order).

#[path = "support/session_check.rs"]
mod session_check;
use session_check::{check, check_error};

#[test]
fn syms_creates_variables_and_functions() {
    check("syms x t\nclass(x)", "ans = sym\n");
    check("syms x t\nx + t", "ans = t + x\n");
    check("syms x(t)\nx", "x(t) = x(t)\n");
    // syms x(t) creates t as well, as MATLAB does.
    check("syms x(t)\nt^2", "ans = t^2\n");
    check("syms y(t)\nDy = diff(y, t);\nDy(0)", "ans = Dy(0)\n");
    check("syms y(t)\ny(0) == 1", "ans = y(0) == 1\n");
    check_error("syms 2x", "not a valid variable name");
}

#[test]
fn doubles_become_the_exact_numbers_sym_gives() {
    check("sym(0.1)", "ans = 1/10\n");
    check("sym(0.4/1000)", "ans = 1/2500\n");
    check("sym(1.5)", "ans = 3/2\n");
    check("sym(1/3)", "ans = 1/3\n");
    check("sym(pi)", "ans = pi\n");
    check("sym(pi/4)", "ans = pi/4\n");
    check("sym(sqrt(2))", "ans = sqrt(2)\n");
    check("sym(-sqrt(3)/2)", "ans = -sqrt(3)/2\n");
    check("sym(1e-10)", "ans = 1/10000000000\n");
    check("sym([1 0.5])", "ans =\n[ 1, 1/2]\n");
    check("sym('a')", "ans = a\n");
    check("sym('x^2 + 1')", "ans = x^2 + 1\n");
}

#[test]
fn arithmetic_mixes_doubles_and_symbols_exactly() {
    check("syms x\nx/2", "ans = x/2\n");
    check("syms x\nx^2*x", "ans = x^3\n");
    check("syms x\n0.1*x + x/10", "ans = x/5\n");
    check("syms x\n(x + 1) - (1 + x)", "ans = 0\n");
    // (x + 1)^2 stays a power until expanded.
    check("syms x\n(x+1)^2", "ans = (x + 1)^2\n");
    check(
        "syms x\nA = [x 1; 2 x];\nA*A",
        "ans =\n[ x^2 + 2,     2*x]\n[     4*x, x^2 + 2]\n",
    );
    check("syms x\nA = [x 1; 2 x];\nA'", "ans =\n[ x, 2]\n[ 1, x]\n");
    check("syms x\n[x 1] .* [2 x]", "ans =\n[ 2*x, x]\n");
    // 2a + b = 1, a + 3b = 2: a = 1/5, b = 3/5.
    check(
        "A = sym([2 1; 1 3]); b = sym([1; 2]);\nA\\b",
        "ans =\n[ 1/5]\n[ 3/5]\n",
    );
    check("syms x\nv = [x 2*x 3*x];\nv(2)", "ans = 2*x\n");
}

#[test]
fn calculus() {
    check("syms x\ndiff(x^3)", "ans = 3*x^2\n");
    check("syms x\ndiff(sin(x)*x, x)", "ans = x*cos(x) + sin(x)\n");
    // (3/2 sin 4t)'' = -24 sin 4t, so x'' + 16x = 0.
    check(
        "syms t\nf = 3/2*sin(4*t);\ndiff(f, t, 2)",
        "ans = -24*sin(4*t)\n",
    );
    check(
        "syms t\nf = 3/2*sin(4*t);\ndiff(f, t, t) + 16*f",
        "ans = 0\n",
    );
    check(
        "syms t\nf = 3/2*sin(4*t);\ndiff(f, 2)",
        "ans = -24*sin(4*t)\n",
    );
    check(
        "syms x(t)\ndiff(x, t, 2) + 16*x == 0",
        "ans = diff(x(t), t, 2) + 16*x(t) == 0\n",
    );
    // g = e^-t cos 2t solves g'' + 2g' + 5g = 0 (roots -1 ± 2i).
    check(
        "syms t\ng = exp(-t)*cos(2*t);\nsimplify(diff(g, t, 2) + 2*diff(g, t) + 5*g)",
        "ans = 0\n",
    );
    check("syms x\nlimit((x^2-1)/(x-1), x, 1)", "ans = 2\n");
    check("syms x\nlimit(sin(x)/x, x, 0)", "ans = 1\n");
    check("syms x\nlimit(1/x, x, Inf)", "ans = 0\n");
    // (1/m)^(1/2) = m^(-1/2) only for m > 0 (m = -1: sqrt(-1) = i but
    // 1/sqrt(-1) = -i), so the rewrite waits for the assumption.
    check(
        "syms k m positive\nsimplify(sqrt(k/m) - sqrt(k)/sqrt(m))",
        "ans = 0\n",
    );
    check(
        "syms m\nsimplify(sqrt(1/m) - 1/sqrt(m))",
        "ans = sqrt(1/m) - 1/sqrt(m)\n",
    );
    // The resonant limit as w -> sqrt(k/m), written as the course writes
    // it: by l'Hopital on F*(cos(w*t) - cos(wn*t))/(k - m*w^2) with
    // wn = sqrt(k/m), the limit is F*t*sin(wn*t)/(2*m*wn) =
    // F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t).
    check(
        "syms t w\nsyms m k F positive\n\
         y = F*(cos(w*t) - cos(sqrt(k)*t/sqrt(m)))/(k - m*w^2);\n\
         simplify(limit(y, w, sqrt(k/m)) - F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t))",
        "ans = 0\n",
    );
    check("syms x\ntaylor(sin(x))", "ans = x^5/120 - x^3/6 + x\n");
    check(
        "syms x\ntaylor(exp(x), x, 'Order', 3)",
        "ans = x^2/2 + x + 1\n",
    );
    check(
        "syms x\ntaylor(exp(x), x, 1, 'Order', 2)",
        "ans = exp(1)*(x - 1) + exp(1)\n",
    );
}

#[test]
fn substitution() {
    check("syms t\nsubs(3/2*sin(4*t), t, pi/8)", "ans = 3/2\n");
    check("syms x\nsubs(x^2, x, [1 2 3])", "ans =\n[ 1, 4, 9]\n");
    check("syms m k\nsubs(sqrt(k/m), [m k], [10 160])", "ans = 4\n");
    check("syms m k\nsubs(sqrt(k/m), {m, k}, {10, 160})", "ans = 4\n");
    check("syms x y\nsubs(x + y, x, y^2)", "ans = y^2 + y\n");
    check("syms t\ndouble(subs(exp(-t), t, 1))", "ans = 0.3679\n");
    check_error("syms x\nsubs(1/x, x, 0)", "division by zero");
}

#[test]
fn algebra() {
    check("syms x\nexpand((x - 1)^3)", "ans = x^3 - 3*x^2 + 3*x - 1\n");
    check("syms x\nfactor(x^2 - 4*x + 4)", "ans =\n[ x - 2, x - 2]\n");
    check("factor(sym(12))", "ans =\n[ 2, 2, 3]\n");
    check("syms x\nsimplify(sin(x)^2 + cos(x)^2)", "ans = 1\n");
    check("syms x\nsimplify((x^2 - 1)/(x - 1))", "ans = x + 1\n");
    check("syms x\nsimplify(sqrt(x^2))", "ans = abs(x)\n");
    check("syms m positive\nsimplify(sqrt(m^2))", "ans = m\n");
    check("syms c\nassume(c >= 0)\nsimplify(abs(c))", "ans = c\n");
    check(
        "syms c\nassume(c, 'positive')\nassume(c, 'clear')\nsimplify(abs(c))",
        "ans = abs(c)\n",
    );
    check(
        "syms x\n[n, d] = numden((x+1)/(x^2-1))",
        "n = 1\nd = x - 1\n",
    );
    check(
        "syms x\ncoeffs(16*x^2 + 19*x + 11)",
        "ans =\n[ 11, 19, 16]\n",
    );
    check("syms x\ncoeffs(x^2 + 1, x, 'All')", "ans =\n[ 1, 0, 1]\n");
    check(
        "syms x\nsym2poly(x^3 - 2*x + 5)",
        "ans =\n\n   1   0  -2   5\n\n",
    );
    check("syms x\npoly2sym([1 0 -2 5])", "ans = x^3 - 2*x + 5\n");
    check(
        "syms x\neq = x^2 == 4;\n[lhs(eq), rhs(eq)]",
        "ans =\n[ x^2, 4]\n",
    );
}

#[test]
fn solving() {
    check("syms x\nsolve(x^2 == 4)", "ans =\n[ -2]\n[  2]\n");
    // The seed's overdamped case: 4s^2 + 20s + 12 = 0, s = (-5 ± sqrt(13))/2.
    check(
        "syms s\nsolve(4*s^2 + 20*s + 12 == 0, s)",
        "ans =\n[ -sqrt(13)/2 - 5/2]\n[  sqrt(13)/2 - 5/2]\n",
    );
    check("syms s\nsolve(s^2 + 16, s)", "ans =\n[ -4*i]\n[  4*i]\n");
    check("syms a x\nsolve(a*x == 3, x)", "ans = 3/a\n");
    check(
        "syms x y\nS = solve([x + y == 3, x - y == 1], [x y]);\nS.x, S.y",
        "ans = 2\nans = 1\n",
    );
    check(
        "syms x y\n[a, b] = solve([x + y == 3, x - y == 1], [x y])",
        "a = 2\nb = 1\n",
    );
    check_error(
        "syms x y\nsolve([x + y == 1, 2*x + 2*y == 2], [x y])",
        "infinitely many",
    );
}

#[test]
fn numbers_and_text() {
    check("syms t\nchar(3/2*sin(4*t))", "ans = 3/2*sin(4*t)\n");
    check("double(sym(3)/4)", "ans = 0.7500\n");
    check("vpa(pi, 5)", "ans = 3.1416\n");
    check("syms x\nisAlways(sin(x)^2 + cos(x)^2 == 1)", "ans = 1\n");
    check("syms x\nisAlways(x + 1 == x)", "ans = 0\n");
    check("syms m positive\nisAlways(m + 1 > 0)", "ans = 1\n");
    check(
        "syms t\nlatex(3/2*sin(4*t))",
        "ans = \\frac{3\\,\\sin\\left(4\\,t\\right)}{2}\n",
    );
    check("syms x y\nsymvar(y + x + 1)", "ans =\n[ x, y]\n");
    check_error("syms x\ndouble(x + 1)", "Unable to convert");
}

#[test]
fn matlab_function_makes_a_fast_numeric_handle() {
    check("syms x\nf = matlabFunction(x^2 + 1);\nf(3)", "ans = 10\n");
    // Element-wise, as MATLAB's generated code is.
    check(
        "syms x\nf = matlabFunction(x^2 + 1);\nf([1 2])",
        "ans =\n\n   2   5\n\n",
    );
    check(
        "syms t y\nf = matlabFunction(t*y, 'Vars', {t, y});\nf(2, 3)",
        "ans = 6\n",
    );
    check_error(
        "syms t y\nf = matlabFunction(t*y, 'Vars', {t})",
        "'y' occurs in the expression",
    );
}

#[test]
fn indexed_assignment_builds_symbolic_matrices() {
    check(
        "syms k1 k2\nK = sym(zeros(2));\nK(1,1) = k1 + k2; K(1,2) = -k2; K(2,1) = -k2; K(2,2) = k2;\nK",
        "K =\n[ k1 + k2, -k2]\n[     -k2,  k2]\n",
    );
    // A double array becomes symbolic when a symbol goes in; growth pads with 0.
    check(
        "syms x\nA = [1 2; 3 4];\nA(2,2) = x",
        "A =\n[ 1, 2]\n[ 3, x]\n",
    );
    check("syms x\nv(3) = x", "v =\n[ 0, 0, x]\n");
}

#[test]
fn exact_complex_numbers() {
    // 1/(1 + i) = (1 - i)/2; 1/(2 - 3i) = (2 + 3i)/13.
    check("simplify(1/(1 + sym(1i)))", "ans = 1/2 - i/2\n");
    check("simplify(1/(2 - 3*sqrt(sym(-1))))", "ans = 2/13 + 3/13*i\n");
    check("sqrt(sym(-4))", "ans = 2*i\n");
    // (-8)^(3/2) = i^3 * 8^(3/2) = -16*sqrt(2)*i on the principal branch.
    check("sym(-8)^(3/2)", "ans = -16*sqrt(2)*i\n");
    check("double(sym(1i)^2)", "ans = -1\n");
}

#[test]
fn refusals_are_clear_errors() {
    check_error("sym(2)^(10^10)", "exponent too large for exact arithmetic");
    check_error("1/sym(0)", "division by zero");
    // Zero times an undefined quotient is undefined, not 0 (MATLAB: NaN).
    check_error("0/sym(0)", "division by zero");
    check_error("syms t\n0*(t/sym(0))", "division by zero");
    check("syms t\n0*sin(t)/(t + 1)", "ans = 0\n");
    check_error("syms x\nexpand((x + 1)^100000)", "more than");
    check_error("syms x\n[x 1] * [x 1]", "Incorrect dimensions");
    check_error(
        "syms x\nif x > 0, disp(1), end",
        "Conversion to logical from sym",
    );
}

#[test]
fn deep_nesting_is_refused_not_a_stack_overflow() {
    check_error(
        "syms x\nf = x;\nfor k = 1:5000\n  f = sin(f);\nend",
        "nested deeper than 2000 levels",
    );
    check_error(
        "syms x\nf = x;\nfor k = 1:5000\n  f = 1/(f + 1);\nend",
        "nested deeper than 2000 levels",
    );
}
