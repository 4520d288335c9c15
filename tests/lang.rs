//! The language end to end: source text in, displayed text out.
//!
//! Every expected output below was produced by GNU Octave 7.3 running the
//! same code (`octave --no-gui -q`), or derived by hand where noted.

use odelab::session::eval_to_string;

#[path = "support/session_check.rs"]
mod session_check;
use session_check::{check, check_error};

#[test]
fn scalars_display_like_octave() {
    check("x = 5", "x = 5\n");
    check("y = 1.5", "y = 1.5000\n");
    check("z = 123456.7", "z = 1.2346e+05\n");
    check("w = 1234.5", "w = 1234.5\n");
    check("d = -0.001234", "d = -1.2340e-03\n");
    check("a2 = 0.01234", "a2 = 0.012340\n");
    check("b1 = 1/3", "b1 = 0.3333\n");
    check("b3 = NaN", "b3 = NaN\n");
    check("b4 = -Inf", "b4 = -Inf\n");
    check("i3 = 1234567", "i3 = 1234567\n");
    check("i4 = 99999999", "i4 = 1.0000e+08\n");
    check("v = true", "v = 1\n");
    check("z1 = 3+4i", "z1 =  3 + 4i\n");
    check("d5 = 0.5+2i", "d5 =  0.5000 + 2.0000i\n");
    check("t = 'abc'", "t = abc\n");
    check("u = []", "u = [](0x0)\n");
    check("k = 1:0", "k = [](1x0)\n");
    check("3 + 4", "ans = 7\n");
}

#[test]
fn format_long() {
    check("format long\nl1 = pi", "l1 = 3.141592653589793\n");
    check("format long\nl5 = 1/3", "l5 = 0.333333333333333\n");
    check("format long\nl6 = 12345.678", "l6 = 12345.67800000000\n");
    check("format long\nl2 = 0.01234", "l2 = 1.234000000000000e-02\n");
}

#[test]
fn matrices_display_like_octave() {
    check("a = [1 2; 3 4]", "a =\n\n   1   2\n   3   4\n\n");
    check(
        "b = [1 2.5; -3 4]",
        "b =\n\n   1.0000   2.5000\n  -3.0000   4.0000\n\n",
    );
    check("c = [1 1000.5]", "c =\n\n   1.0000e+00   1.0005e+03\n\n");
    check("b9 = [100.5 2]", "b9 =\n\n   100.5000     2.0000\n\n");
    check("c3 = [-1 -2]", "c3 =\n\n  -1  -2\n\n");
    check("b5 = [1 NaN]", "b5 =\n\n     1   NaN\n\n");
    check("c5 = [0.5; -0.25]", "c5 =\n\n   0.5000\n  -0.2500\n\n");
    check(
        "c6 = 1:10",
        "c6 =\n\n    1    2    3    4    5    6    7    8    9   10\n\n",
    );
    check("i6 = [99999 -2]", "i6 =\n\n   99999      -2\n\n");
    check(
        "d2 = [1 2; 3 4] == [1 0; 3 0]",
        "d2 =\n\n  1  0\n  1  0\n\n",
    );
    check("z2 = [1+2i 3-4i]", "z2 =\n\n   1 + 2i   3 - 4i\n\n");
    check(
        "i7 = 1:20",
        "i7 =\n\n Columns 1 through 16:\n\n    1    2    3    4    5    6    7    8    9   10   11   12   13   14   15   16\n\n Columns 17 through 20:\n\n   17   18   19   20\n\n",
    );
}

#[test]
fn other_values_display_like_octave() {
    check("f = @(t,y) t+y", "f =\n\n@(t, y) t + y\n\n");
    check(
        "f = @(t,y)[y(2); -16*y(1)]",
        "f =\n\n@(t, y) [y(2); -16 * y(1)]\n\n",
    );
    check("h = @sin", "h = @sin\n");
    check(
        "s.a = 1; s.b = 'hi'; s",
        "s =\n\n  scalar structure containing the fields:\n\n    a = 1\n    b = hi\n\n",
    );
    check("r = {1, 'a'}", "r =\n{\n  [1,1] = 1\n  [1,2] = a\n}\n\n");
}

#[test]
fn disp_forms() {
    check("disp(pi)", "3.1416\n");
    check("disp([1 2 3])", "   1   2   3\n");
    check("disp([1.5 2])", "   1.5000   2.0000\n");
    check("disp('hi')", "hi\n");
}

#[test]
fn precedence_follows_matlab() {
    check("disp(-2^2)", "-4\n");
    check("disp(2^3^2)", "64\n");
    check("disp(2^-2)", "0.2500\n");
    check("disp(2^-2^3)", "0.015625\n");
    check("disp(1:3 == 1:3)", "  1  1  1\n");
    check("disp([1 -2])", "   1  -2\n");
    check("disp([1 - 2])", "-1\n");
    check("a = [1 2]; disp([a' a'])", "   1   1\n   2   2\n");
    check("disp(~0 + 1)", "2\n");
}

#[test]
fn seed_euler_loop_matches_octave() {
    // The seed's Euler loop for y' = t + y, y(0) = 6, h = 0.001 on [0, 1]
    // (its `T(1)=t(0)` typo fixed). Octave prints the same two numbers; the
    // exact solution is 7e^t - t - 1, so y(1) = 7e - 2 = 17.027972799213...
    let src = "f=@(t,y)t+y;\nt0=0;\ny0=6;\nh=0.001;\ntn=1;\nn=(tn-t0)/h;\nT(1)=t0;\nY(1)=y0;\nfor i=2:n+1\nY(i)= Y(i-1)+ h*feval(f,T(i-1),Y(i-1));\nT(i)=T(i-1)+h;\nend\nprintf('%.12f\\n', Y(end))\nprintf('%.12f\\n', 7*exp(1)-1-1)\ndisp(numel(T))";
    check(src, "17.018467525651\n17.027972799213\n1001\n");
}

#[test]
fn growth_pattern_and_ranges() {
    check(
        "X = []; x = 0;\nfor t = 0:0.01:10; X = [X x]; x = x + 1; end\ndisp(size(X))",
        "      1   1001\n",
    );
    check("disp(numel(0:0.1:1))", "11\n");
    check("x = 0:0.1:1; printf('%.17g\\n', x(end))", "1\n");
    check("x(end+1) = 7", "x = 7\n");
    check("x = 5; x(3) = 1", "x =\n\n   5   0   1\n\n");
    check(
        "A = eye(2); A(3, 3) = 9",
        "A =\n\n   1   0   0\n   0   1   0\n   0   0   9\n\n",
    );
    check("x = 1:5; x(2) = []", "x =\n\n   1   3   4   5\n\n");
    check("x = 1:5; x([1 end]) = []", "x =\n\n   2   3   4\n\n");
}

#[test]
fn semi_implicit_euler_of_function_3() {
    // Semi-implicit (symplectic) Euler for x'' + 16x = 0, x(0)=0, v(0)=6:
    // v += -16 x h; x += v h. Values from Octave running the same loop.
    let src = "h = 0.01; x = 0; v = 6;\nfor k = 1:100\n  v = v - 16*x*h;\n  x = x + v*h;\nend\nprintf('%.10f %.10f\\n', x, v)";
    let (out, err) = eval_to_string(src);
    assert_eq!(err, None);
    // Exact solution at t = 1: x = 1.5 sin 4 = -1.1352..., v = 6 cos 4 = -3.9218...;
    // symplectic Euler stays within O(h) of it.
    let nums: Vec<f64> = out.split_whitespace().map(|s| s.parse().unwrap()).collect();
    assert!((nums[0] - 1.5 * 4f64.sin()).abs() < 0.05, "{out}");
    assert!((nums[1] - 6.0 * 4f64.cos()).abs() < 0.2, "{out}");
}

#[test]
fn local_functions_like_the_two_mass_rhs() {
    let src = "y = masses(0, [1; 0; 0; 0]);\ndisp(y')\nfunction dy = masses(t, y)\n  m1 = 1; m2 = 2; k1 = 10; k2 = 20;\n  dy = zeros(4, 1);\n  dy(1) = y(3);\n  dy(2) = y(4);\n  dy(3) = (-(k1 + k2)*y(1) + k2*y(2))/m1;\n  dy(4) = (k2*y(1) - k2*y(2))/m2;\nend\n";
    // By hand: dy = [0; 0; -30; 10].
    check(src, "    0    0  -30   10\n");
}

#[test]
fn control_flow() {
    check(
        "s = 0; for k = 1:10, if mod(k, 2) == 0, continue; end; s = s + k; end; disp(s)",
        "25\n",
    );
    check(
        "k = 0; while true; k = k + 1; if k >= 5, break; end; end; disp(k)",
        "5\n",
    );
    check(
        "x = 'b'; switch x; case 'a'; disp(1); case {'b', 'c'}; disp(2); otherwise; disp(3); end",
        "2\n",
    );
    check(
        "try; error('my:id', 'bad %d', 3); catch e; disp(e.message); disp(e.identifier); end",
        "bad 3\nmy:id\n",
    );
    check("[m, i] = size(ones(2, 3)); disp([m i])", "   2   3\n");
    check("f = @(x) x.^2; g = @(h, v) h(v) + 1; disp(g(f, 3))", "10\n");
    check("a = 2; f = @(x) a*x; a = 100; disp(f(3))", "6\n");
}

#[test]
fn strings_and_printf() {
    check(
        "fprintf('%d apples and %s\\n', 3, 'pears')",
        "3 apples and pears\n",
    );
    check(
        "fprintf('%5.2f|', [1 2 3]); fprintf('\\n')",
        " 1.00| 2.00| 3.00|\n",
    );
    check("disp(sprintf('%d', 1.5))", "1.500000e+00\n");
    check("disp(num2str(pi))", "3.1416\n");
    check("disp(num2str(100))", "100\n");
    check("disp(mat2str([1 2; 3 4]))", "[1 2;3 4]\n");
    check("x = 'it''s'", "x = it's\n");
}

#[test]
fn linear_solve_and_matrix_power() {
    check(
        "A = [2 1; 1 3]; b = [3; 5]; x = A\\b; printf('%.12g %.12g\\n', x)",
        "0.8 1.4\n",
    );
    check("disp([1 1; 0 1]^3)", "   1   3\n   0   1\n");
    check("disp(sqrt(-4))", " 0 + 2i\n");
    check("x = sqrt(-4)", "x =  0 + 2i\n");
}

#[test]
fn run_time_errors_name_the_problem() {
    check_error("xx + 1", "Undefined function or variable 'xx'.");
    check_error(
        "x = [1 2 3]; x(4)",
        "Index exceeds the number of array elements (3).",
    );
    check_error(
        "x = [1 2 3]; x(0)",
        "Array indices must be positive integers or logical values.",
    );
    check_error(
        "x = [1 2 3]; x(1.5)",
        "Array indices must be positive integers or logical values.",
    );
    check_error(
        "[1 2; 3]",
        "Dimensions of arrays being concatenated are not consistent.",
    );
    check_error("sin(1, 2)", "Too many input arguments.");
    check_error(
        "function r = f(x)\nr = f(x);\nend\nf(1)",
        "Maximum recursion limit",
    );
    check_error("[1 2] + [1 2 3]", "incompatible sizes");
    check_error(
        "[1 2] * [3 4]",
        "Incorrect dimensions for matrix multiplication",
    );
    check_error("A = ones(2); A(7) = 1", "ambiguous dimension");
    check_error("zeros(1e6, 1e6)", "exceeds the limit");
    check_error("x = 1:1e12;", "exceeds the limit");
}

#[test]
fn parse_errors_point_at_the_problem() {
    check_error("[1 2", "expected `]` to close `[` at 1:1");
    check_error("1 +* 2", "unexpected `*`");
    check_error("x = 'abc", "unterminated string");
    check_error("if 1\nx = 2", "expected `end` to close `if` at 1:1");
    let deep = format!("{}1{}", "(".repeat(100_000), ")".repeat(100_000));
    check_error(&deep, "nesting too deep");
    let unary = format!("{}1", "-".repeat(100_000));
    check_error(&unary, "too many operators in a row");
}

#[test]
fn caret_is_under_the_problem() {
    let (_, err) = eval_to_string("y = 1;\nz = y + qq;");
    let err = err.unwrap_or_default();
    assert!(err.contains("--> <input>:2:9"), "{err}");
    assert!(err.contains("2 | z = y + qq;\n  |         ^^\n"), "{err}");
}

#[test]
fn scalar_fast_lane_keeps_matlab_semantics() {
    // Each expected value is MATLAB's (checked in Octave 7.3); the fast
    // lane must either agree or step aside.
    check("x = -8; y = x^(1/3)", "y =  1.0000 + 1.7321i\n");
    check(
        "Y = [1 2 3]; Z = Y; Y(1) = 5; disp(Z); disp(Y)",
        "   1   2   3\n   5   2   3\n",
    );
    check("c = 'abc'; c(2) = 65; disp(c)", "aAc\n");
    check("v = zeros(3, 1); v(2) = 4; disp(size(v))", "   3   1\n");
    check("v = zeros(2, 1); v(3) = 4; disp(size(v))", "   3   1\n");
    check("b = true; x = b + 1", "x = 2\n");
    check("f = @(k) k * 10; i = 2; y = f(i) + 1", "y = 21\n");
    check("z = [1+2i 3]; w = z(1) * 2", "w =  2 + 4i\n");
    check("x = 1; x(2) = 5", "x =\n\n   1   5\n\n");
    check("clear Y; Y(1) = 3; Y(2) = Y(1) + 1; disp(Y)", "   3   4\n");
    check_error(
        "Y = [1 2 3]; i = 4; Y(i) + 1",
        "Index exceeds the number of array elements (3).",
    );
    check_error(
        "Y = [1 2 3]; i = 0; Y(i) = 1",
        "Array indices must be positive integers or logical values.",
    );
    check_error(
        "Y = [1 2 3]; i = 1.5; z = Y(i - 1) * 2",
        "Array indices must be positive integers or logical values.",
    );
    check_error("A = ones(2); A(5) = 1", "ambiguous dimension");
}

#[test]
fn seed_function_3_and_the_three_cases_loop_match_octave() {
    // "Function 3" of the first seed exactly as printed (its off-by-one
    // update order included), and the loop building X1..X3 one element at a
    // time. Expected numbers printed by Octave 7.3 for the same code.
    let function_3 = "clear;\nm = 1;\nk = 1;\ntimef = 60;\nn = 1000;\nts = timef/n;\nv = zeros(1, n+1);\nx = zeros(1, n+1);\nt = zeros(1, n+1);\na = zeros(1, n+1);\nv(1) = 0;\nx(1) = 1;\nt(1) = 0;\nfor i = 1:n\nt(i+1) = t(i) + ts;\na(i+1) = -k*x(i)/m;\nx(i+1) = x(i) + v(i+1)*ts;\nv(i+1) = v(i) + a(i)*ts;\nend\nplot(t, x, 'r')\nxlabel('time')\nylabel('position')\nprintf('%.15g %.15g %.15g\\n', x(end), v(end), t(end))\n";
    check(function_3, "1 -59.9400000000008 60.0000000000008\n");
    let cases = "F = 36; K = 12; m = 4;\nX1=[]; X2=[]; X3=[]; T=[];\nfor t = 0:0.01:10;\nx1 = 0.3240*exp(-5.54*t) -3.3240*exp(-0.54*t)+3;\nx2=-(3+5.1963*t)*exp(-1.7321*t)+3;\nx3=-3*exp(-t)*(cos(sqrt(2)*t)+1/sqrt(2)*sin(sqrt(2)*t))+3;\nX1=[X1 x1];\nX2=[X2 x2];\nX3=[X3 x3];\nT=[T t];\nend\nprintf('%.15g %.15g %.15g %d\\n', X1(end), X2(end), X3(end), numel(T))\n";
    check(
        cases,
        "2.98498688494676 2.99999834934729 2.99990437012495 1001\n",
    );
    // The two-mass right-hand side with an ignored first parameter; by hand
    // for y = [1 0 0 0] and unit masses and springs: dy = [0; -2; 0; 1].
    let masses = "y = masses(0, [1 0 0 0], 1, 1, 1, 1, 1)\nfunction dy=masses(~,y,m1,m2,k1,k2,k3)\ndy=zeros(4,1);\ndy(1)=y(2);\ndy(2)=(-(k1+k2)*y(1) + k2*y(3))/m1;\ndy(3)=y(4);\ndy(4)=(k2*y(1) - (k2+k3)*y(3))/m2;\n";
    check(masses, "y =\n\n   0\n  -2\n   0\n   1\n\n");
}

#[test]
fn failed_assignments_leave_the_variable_unchanged() {
    // MATLAB semantics (and Octave's): an assignment that errors changes nothing.
    check(
        "s.a = 1; try; s.b(0) = 1; catch; end; disp(isfield(s, 'b'))",
        "0\n",
    );
    check(
        "A = [1 2 3]; try; A(1:2) = [1 2 3]; catch; end; disp(A)",
        "   1   2   3\n",
    );
    check("x = 5; try; x(0) = 1; catch; end; disp(x)", "5\n");
    check(
        "c = {1, 2}; try; c{0} = 3; catch; end; disp(numel(c))",
        "2\n",
    );
    check(
        "A = ones(2); try; A(7) = 1; catch; end; disp(A)",
        "   1   1\n   1   1\n",
    );
    check(
        "s.a.b = 1; try; s.a.b(1.5) = 2; catch; end; disp(s.a.b)",
        "1\n",
    );
}

#[test]
fn assignment_copies_on_write() {
    check(
        "s = struct('a', 1); t = s; t.a = 2; disp(s.a); disp(t.a)",
        "1\n2\n",
    );
    check(
        "A = zeros(2); B = A; B(1, 1) = 5; disp(A(1, 1)); disp(B(1, 1))",
        "0\n5\n",
    );
    check(
        "c = {1, 2}; d = c; d{1} = 9; disp(c{1}); disp(d{1})",
        "1\n9\n",
    );
    check(
        "A = zeros(1, 3); for k = 1:3; A(1, k) = k^2; end; disp(A)",
        "   1   4   9\n",
    );
    check("c = {}; for k = 1:3; c{k} = k; end; disp(numel(c))", "3\n");
    check(
        "s.v = []; for k = 1:3; s.v(k) = k; end; disp(s.v)",
        "   1   2   3\n",
    );
}

#[test]
fn huge_sizes_are_refused_not_attempted() {
    check_error("A = 1; A(1e15, 1e15) = 1", "exceeds the limit");
    check_error("x = repmat(ones(1000), 1000, 1000);", "exceeds the limit");
    check_error("x = ones(1, 1e12);", "exceeds the limit");
    check_error("x = linspace(0, 1, 1e12);", "too many points");
    check_error("c = cell(1e6, 1e6);", "exceeds the limit");
}

#[test]
fn ranges_end_where_octave_ends_them() {
    // Octave 7.3 output for the same code: the last element is clipped to
    // the limit when rounding overshoots, and integral when base and step are.
    check(
        "n=1/1e-5; x=2:n; printf('%.17g %.17g %d\\n', n, x(end), numel(x)); y=0:0.1:1; printf('%.17g\\n', y(end)); z = 0:0.1:0.3; printf('%.17g ', z); printf('\\n'); w=1:0.2:2; printf('%.17g ', w); printf('\\n')",
        "99999.999999999985 100000 99999\n1\n0 0.10000000000000001 0.20000000000000001 0.29999999999999999 \n1 1.2 1.3999999999999999 1.6000000000000001 1.8 2 \n",
    );
    // The Euler loop with h = 1e-5 indexes Y(i) for every i of 2:1/h.
    check(
        "h = 1e-5; n = 1/h; Y(1) = 6; for i = 2:n; Y(i) = Y(i-1); end; disp(numel(Y))",
        "100000\n",
    );
    check("disp(10:-3:1)", "   10    7    4    1\n");
    check("disp(numel(1:0))", "0\n");
}

#[test]
fn scalar_store_loops_fall_back_mid_iteration() {
    // `Y` is shared with `W` when the loop starts, so its first store must
    // copy (the general path) while `T(i)` before it is done in place.
    check(
        "Y = [1 2]; W = Y; for i = 1:2; T(i) = i; Y(i) = 10*i; end; disp(W); disp(Y); disp(T)",
        "   1   2\n   10   20\n   1   2\n",
    );
    // A complex result in the middle of a store loop (Octave 7.3's output).
    check(
        "for k = 1:3; r(k) = (-1)^(k/2); end; disp(r)",
        "   0.0000 + 1.0000i  -1.0000 +      0i  -0.0000 - 1.0000i\n",
    );
}
