//! What each fuzz target asserts, shared by the libFuzzer targets
//! (`fuzz_targets/*.rs`, run with `cargo fuzz`) and by
//! `tests/fuzz_regressions.rs`, which replays the committed inputs under
//! `fuzz/regressions/` as ordinary tests so that CI checks them without a
//! nightly toolchain.
//!
//! Each check asserts more than "did not crash" where it can: a parse
//! error's span lies inside the text; every graded answer gets a score in
//! [0, 1] and one line of valid JSON; `dsolve` gives an answer (verified by
//! substitution inside the solver) or an error, never a panic.

use std::time::Duration;

/// The parser on arbitrary bytes.
pub fn parse(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Err(e) = odelab::syntax::parse_program(&text) {
        assert!(e.span.start <= e.span.end, "span {:?}", e.span);
        assert!(
            e.span.end as usize <= text.len() + 1,
            "span {:?} past {}",
            e.span,
            text.len()
        );
    }
}

const PROBLEMS: &[&str] = &[
    include_str!("../lessons/grading/free-vibration.toml"),
    include_str!("../lessons/grading/general.toml"),
    include_str!("../lessons/grading/overdamped.toml"),
    include_str!("../lessons/grading/resonance.toml"),
    include_str!("../lessons/grading/natural-frequency.toml"),
    include_str!("../lessons/grading/equation-of-motion.toml"),
];

thread_local! {
    static PARSED: Vec<odelab::grade::problem::Problem> = PROBLEMS
        .iter()
        .map(|t| odelab::grade::problem::parse(t).expect("the sample problems parse"))
        .collect();
}

/// The grader: the first byte picks a sample problem, the rest is the
/// answer as typed.
pub fn grade(data: &[u8]) {
    let Some((&which, rest)) = data.split_first() else {
        return;
    };
    let answer = String::from_utf8_lossy(rest);
    PARSED.with(|problems| {
        let problem = &problems[which as usize % problems.len()];
        let v = odelab::grade::grade_within(problem, "fuzz", &answer, Duration::from_millis(200));
        let json = v.to_json();
        assert!(!json.contains('\n'), "one line: {json}");
        let parsed: serde_json::Value = serde_json::from_str(&json).expect("valid JSON");
        let score = parsed["score"].as_f64().expect("a score");
        assert!((0.0..=1.0).contains(&score), "score {score}");
    });
}

/// `dsolve`: up to four lines, the ODE then its conditions.
pub fn dsolve(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let args: Vec<String> = text.split('\n').take(4).map(str::to_string).collect();
    if args.iter().any(|a| a.len() > 300) {
        return;
    }
    // Under the grading budget (2 s): a slow input ends with the budget's
    // error instead of reading as a hang.
    let limits = odelab::budget::Limits::GRADING;
    if let Ok(out) = odelab::session::dsolve_within(&args, None, true, false, limits) {
        let parsed: serde_json::Value = serde_json::from_str(out.trim()).expect("valid JSON");
        // One answer (`solutions`), or the regimes of a symbolic split,
        // each with its condition and its own `solutions`.
        let answers: Vec<&serde_json::Value> = match parsed.get("cases") {
            Some(serde_json::Value::Array(cases)) => cases.iter().collect(),
            _ => vec![&parsed],
        };
        for a in answers {
            assert!(a.get("solutions").is_some_and(|s| s.is_object()), "{out}");
        }
    }
}

// ---------------------------------------------------------------------------
// The interpreter on generated scripts

/// Builtins a generated script may not call: they sleep, write files or
/// read the terminal.
const UNSAFE_BUILTINS: &[&str] = &[
    "pause",
    "saveas",
    "print",
    "exportgraphics",
    "beep",
    "clc",
    "more",
    "grade",
    "shg",
    "drawnow",
];

/// Values a generated expression starts from.
const LEAVES: &[&str] = &[
    "0",
    "1",
    "-2",
    "2.5",
    "1e308",
    "-1e-308",
    "NaN",
    "Inf",
    "-Inf",
    "pi",
    "1i",
    "3+4i",
    "[]",
    "''",
    "'abc'",
    "\"str\"",
    "true",
    "false",
    "[1 2 3]",
    "[1; 2]",
    "[1 2; 3 4]",
    "{1, 'a'}",
    "{}",
    "1:5",
    "zeros(2, 0)",
    "eye(3)",
    "struct('f', 1)",
    "sym('t')",
    "t",
    "@sin",
    "@(u) u.^2",
    "'D2x + 16*x = 0'",
    "10^10",
    "1e6",
    "x",
    "y",
    "a",
    "b",
    "k",
    "s",
];

const VARS: &[&str] = &["x", "y", "a", "b", "k", "s"];

/// Symbolic leaves in `t` (declared by the script's prologue), for the
/// algebra's builtins with sensible arguments.
const SYM_LEAVES: &[&str] = &[
    "t",
    "w",
    "sin(t)",
    "cos(2*t)",
    "exp(-t)",
    "t^2",
    "1/(t + 1)",
    "sqrt(t)",
    "log(t)",
    "3",
    "sym(1)/3",
    "heaviside(t - 1)",
    "abs(t)",
    "w*t",
];

/// Templates of symbolic calls: `#` is a symbolic expression.
const SYM_CALLS: &[&str] = &[
    "diff(#, t)",
    "diff(#, t, 2)",
    "int(#, t)",
    "int(#, t, 0, 1)",
    "simplify(#)",
    "expand(#)",
    "factor(#)",
    "collect(#, t)",
    "subs(#, t, 2)",
    "subs(#, t, w)",
    "limit(#, t, 0)",
    "taylor(#, t, 'Order', 4)",
    "laplace(#)",
    "ilaplace(#)",
    "solve(# == 0, t)",
    "double(subs(#, t, 0.5))",
    "char(#)",
    "latex(#)",
    "pretty(#)",
    "matlabFunction(#)",
    "fplot(#, [0 1])",
    "vpa(#, 8)",
    "numden(#)",
    "symvar(#)",
    "isAlways(# == #)",
];

/// Whole calls of the numeric and control builtins with arguments of the
/// right shape (random arguments rarely get past their checks).
const NUMERIC_CALLS: &[&str] = &[
    "ode45(@(t, y) -y, [0 1], 1)",
    "ode23(@(t, y) [y(2); -4*y(1)], [0 2], [1 0])",
    "ode15s(@(t, y) -100*(y - cos(t)), [0 1], 0)",
    "ode45('D2x + 16*x = 0', [0 1], [0 6])",
    "dsolve('D2x + 4*Dx + 13*x = 0', 'x(0) = 1', 'Dx(0) = 0')",
    "dsolve('D2x + x = cos(t)')",
    "dsolve('Dx = y', 'Dy = -x')",
    "euler(@(t, y) -y, [0 1], 1, 0.1)",
    "tf(1, [1 2 5])",
    "step(tf(1, [1 2 5]))",
    "bode(tf(1, [1 1]))",
    "stepinfo(tf(4, [1 2 4]))",
    "eig([2 -1; -1 2], [1 0; 0 2])",
    "roots([1 3 2])",
    "polyfit(1:4, [1 4 9 16], 2)",
    "interp1(1:3, [2 4 8], 2.5)",
    "trapz(0:0.1:1, (0:0.1:1).^2)",
    "fzero(@(x) x^2 - 2, 1)",
    "sprintf('%d %s %g %5.2f\\n', 3, 'ab', pi, -1)",
    "num2str(pi, 8)",
    "strsplit('a,b,,c', ',')",
    "regexprep('abc', '(b)', '[$1]')",
    "cellfun(@numel, {'a', 'bcd'})",
    "arrayfun(@(v) v^2, 1:3)",
    "fieldnames(struct('p', 1, 'q', 2))",
];

/// Builtins with several outputs, and how many to ask for.
const MULTI_OUTPUT: &[(&str, usize)] = &[
    ("size(#)", 2),
    ("max(#)", 2),
    ("min(#)", 2),
    ("sort(#)", 2),
    ("find(#)", 2),
    ("eig(#)", 2),
    ("ode45(@(t, y) -y, [0 1], #)", 2),
    ("meshgrid(#, #)", 2),
    ("unique(#)", 3),
    ("deal(#, #)", 2),
    ("f2(#)", 2),
];

const BINARY: &[&str] = &[
    "+", "-", "*", "/", ".*", "./", "^", ".^", "==", "~=", "<", ">=", "&", "|", "&&", "||", "\\",
    ":",
];

/// A script built from the bytes: each byte picks the next construct, so
/// the fuzzer's mutations stay inside the language and reach the
/// interpreter rather than the parser's error paths.
pub struct ScriptGen<'a> {
    data: &'a [u8],
    at: usize,
    builtins: Vec<&'static str>,
}

impl<'a> ScriptGen<'a> {
    /// A generator over `data`.
    pub fn new(data: &'a [u8]) -> Self {
        let builtins = odelab::lang::builtins::all()
            .iter()
            .map(|b| b.name)
            .filter(|n| !UNSAFE_BUILTINS.contains(n))
            .collect();
        ScriptGen {
            data,
            at: 0,
            builtins,
        }
    }

    fn byte(&mut self) -> usize {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b as usize
    }

    fn done(&self) -> bool {
        self.at >= self.data.len()
    }

    fn pick<'s>(&mut self, from: &[&'s str]) -> &'s str {
        from[self.byte() % from.len()]
    }

    fn expr(&mut self, depth: usize) -> String {
        if depth == 0 || self.done() {
            return self.pick(LEAVES).to_string();
        }
        let d = depth - 1;
        match self.byte() % 14 {
            0..=2 => self.pick(LEAVES).to_string(),
            12 => {
                let call = self.pick(SYM_CALLS);
                let e = self.sym_expr(2);
                call.replace('#', &format!("({e})"))
            }
            13 => self.pick(NUMERIC_CALLS).to_string(),
            3 => format!("({} {} {})", self.expr(d), self.pick(BINARY), self.expr(d)),
            4 => format!("-{}", self.expr(d)),
            5 | 6 => {
                let k = self.byte() % self.builtins.len().max(1);
                let name = self.builtins[k];
                let n = self.byte() % 4;
                let args: Vec<String> = (0..n).map(|_| self.expr(d)).collect();
                format!("{name}({})", args.join(", "))
            }
            7 => match self.byte() % 3 {
                0 => format!("{}(end)", self.pick(VARS)),
                1 => format!("{}({}, end)", self.pick(VARS), self.expr(d)),
                _ => format!("{}({})", self.pick(VARS), self.expr(d)),
            },
            8 => format!(
                "[{}, {}; {} {}]",
                self.expr(d),
                self.expr(d),
                self.expr(d),
                self.expr(d)
            ),
            9 => format!("(@(x) {})", self.expr(d)),
            10 => format!("({})'", self.expr(d)),
            _ => format!("{{{}, {}}}", self.expr(d), self.expr(d)),
        }
    }

    /// A symbolic expression in `t` and `w`.
    fn sym_expr(&mut self, depth: usize) -> String {
        if depth == 0 || self.done() {
            return self.pick(SYM_LEAVES).to_string();
        }
        let d = depth - 1;
        match self.byte() % 6 {
            0 | 1 => self.pick(SYM_LEAVES).to_string(),
            2 => format!(
                "({} {} {})",
                self.sym_expr(d),
                self.pick(&["+", "-", "*", "/"]),
                self.sym_expr(d)
            ),
            3 => format!(
                "({})^{}",
                self.sym_expr(d),
                self.pick(&["2", "-1", "3", "1/2"])
            ),
            4 => format!(
                "{}({})",
                self.pick(&["sin", "cos", "exp", "log", "sqrt", "abs", "atan", "sinh"]),
                self.sym_expr(d)
            ),
            _ => format!("-{}", self.sym_expr(d)),
        }
    }

    fn block(&mut self, depth: usize, out: &mut String) {
        let n = 1 + self.byte() % 3;
        for _ in 0..n {
            self.statement(depth, out);
        }
    }

    fn statement(&mut self, depth: usize, out: &mut String) {
        let v = self.pick(VARS);
        let d = depth.saturating_sub(1);
        match self.byte() % 20 {
            0..=3 => out.push_str(&format!("{v} = {};\n", self.expr(3))),
            14 => {
                let (call, n) = MULTI_OUTPUT[self.byte() % MULTI_OUTPUT.len()];
                let e = self.expr(2);
                let names: Vec<&str> = (0..n).map(|_| self.pick(VARS)).collect();
                let call = call.replace('#', &e);
                out.push_str(&format!("[{}] = {call};\n", names.join(", ")));
            }
            15 => {
                // Structs and cells in nested positions.
                let target = match self.byte() % 5 {
                    0 => format!("{v}.f.g"),
                    1 => format!("{v}({}).f", self.expr(1)),
                    2 => format!("{v}{{{}}}.f", self.expr(1)),
                    3 => format!("{v}.f{{{}}}", self.expr(1)),
                    _ => format!("{v}.(b)"),
                };
                out.push_str(&format!("{target} = {};\n", self.expr(2)));
            }
            16 => out.push_str(&match self.byte() % 4 {
                0 => format!("{v}(end + 1) = {};\n", self.expr(2)),
                1 => format!("{v}({}) = [];\n", self.expr(1)),
                2 => format!("{v}(:, {}) = [];\n", self.expr(1)),
                _ => format!("{v} = {v}(:);\n"),
            }),
            17 => out.push_str(&format!("{v} = {};\n", self.sym_expr(3))),
            18 => out.push_str(&format!(
                "fprintf('{}\\n', {});\n",
                self.pick(&["%d", "%s", "%g", "%5.2f", "%x", "%c", "%e", "%%", "%-8s|"]),
                self.expr(2)
            )),
            19 => out.push_str(&format!("disp({});\n", self.expr(3))),
            4 => out.push_str(&format!("{v}({}) = {};\n", self.expr(2), self.expr(2))),
            5 => out.push_str(&format!("{}\n", self.expr(3))),
            6 if depth > 0 => {
                out.push_str(&format!("if {}\n", self.expr(2)));
                self.block(d, out);
                out.push_str("else\n");
                self.block(d, out);
                out.push_str("end\n");
            }
            7 if depth > 0 => {
                out.push_str(&format!("for {v} = {}\n", self.expr(2)));
                self.block(d, out);
                out.push_str("end\n");
            }
            8 if depth > 0 => {
                // Usually ends; when it does not, the budget stops it.
                out.push_str(&format!(
                    "n{depth} = 0;\nwhile n{depth} < {} \n",
                    self.expr(1)
                ));
                out.push_str(&format!("n{depth} = n{depth} + 1;\n"));
                self.block(d, out);
                out.push_str("end\n");
            }
            9 if depth > 0 => {
                out.push_str("try\n");
                self.block(d, out);
                out.push_str("catch err\n");
                self.block(d, out);
                out.push_str("end\n");
            }
            10 => out.push_str(&format!("{v}.f = {};\n", self.expr(2))),
            11 => out.push_str(&format!("{v} = f1({});\n", self.expr(2))),
            12 => out.push_str(&format!("syms {v}\n")),
            _ => out.push_str(&format!("{v}{{{}}} = {};\n", self.expr(1), self.expr(2))),
        }
    }

    /// The whole script: statements, then a function the script calls.
    pub fn script(mut self) -> String {
        let mut out = String::from(
            "x = 1; y = [2 3]; a = [1 2; 3 4]; b = 'abc'; k = 3; s = struct('f', 1);\n\
             syms t w\n",
        );
        while !self.done() && out.len() < 4000 {
            // Most statements are guarded, so that one error does not end
            // the run and later statements see what earlier ones built.
            if self.byte().is_multiple_of(4) {
                self.statement(3, &mut out);
            } else {
                out.push_str("try\n");
                self.statement(3, &mut out);
                out.push_str("catch\nend\n");
            }
        }
        out.push_str("function r = f1(p)\n");
        let mut body = String::new();
        self.block(2, &mut body);
        out.push_str(&body.replace('x', "p"));
        out.push_str("r = p;\nend\n");
        // Two outputs, the second only when asked for.
        out.push_str("function [r, q] = f2(p)\nr = p;\nif nargout > 1\n");
        let mut body = String::new();
        self.block(1, &mut body);
        out.push_str(&body.replace('x', "p"));
        out.push_str("q = numel(p);\nend\nend\n");
        out
    }
}

/// The interpreter on a generated script, under the grading budget (with
/// a shorter clock): it ends, with output or a rendered error that starts
/// with `error:` and is not an internal one, and the output stays inside
/// the allowance.
pub fn interp(data: &[u8]) {
    let src = ScriptGen::new(data).script();
    let limits = odelab::budget::Limits::GRADING.with_wall(Duration::from_millis(500));
    let buf = odelab::session::SharedBuffer::default();
    let mut interp = odelab::lang::Interp::new(Box::new(buf.clone()));
    interp.ctx.limits = limits;
    if let Err(report) = odelab::session::run_and_render(&mut interp, &src, "<fuzz>") {
        assert!(
            report.starts_with("error: "),
            "{report}\n--- script:\n{src}"
        );
        assert!(
            !report.contains("internal error"),
            "{report}\n--- script:\n{src}"
        );
    }
    let printed = buf.0.borrow().len() as u64;
    let allowance = limits.output_bytes.unwrap_or(u64::MAX);
    assert!(printed <= allowance, "{printed} bytes printed");
}

// ---------------------------------------------------------------------------
// The integrators on generated linear systems

/// `exp(M)` for a small matrix (row-major, n ≤ 3), by scaling and
/// squaring a Taylor series — written here, independent of odelab.
fn expm(m: &[f64], n: usize) -> Vec<f64> {
    let norm = m.iter().map(|x| x.abs()).sum::<f64>();
    let squarings = if norm > 0.5 {
        (norm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let scale = 0.5f64.powi(squarings);
    let a: Vec<f64> = m.iter().map(|x| x * scale).collect();
    let mul = |p: &[f64], q: &[f64]| -> Vec<f64> {
        (0..n * n)
            .map(|ij| (0..n).map(|k| p[ij / n * n + k] * q[k * n + ij % n]).sum())
            .collect()
    };
    let mut result: Vec<f64> = (0..n * n).map(|ij| f64::from(ij / n == ij % n)).collect();
    let mut term = result.clone();
    for k in 1..30 {
        term = mul(&term, &a).iter().map(|x| x / k as f64).collect();
        for (r, t) in result.iter_mut().zip(&term) {
            *r += t;
        }
    }
    for _ in 0..squarings {
        result = mul(&result, &result);
    }
    result
}

/// `x` with `a x = b` (n ≤ 3, Gaussian elimination with pivoting).
fn solve_small(a: &[f64], b: &[f64], n: usize) -> Vec<f64> {
    let mut m: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            let mut row = a[i * n..(i + 1) * n].to_vec();
            row.push(b[i]);
            row
        })
        .collect();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))
            .unwrap_or(c);
        m.swap(c, p);
        let pivot = m[c].clone();
        for row in m.iter_mut().skip(c + 1) {
            let f = row[c] / pivot[c];
            for (x, p) in row.iter_mut().zip(&pivot).skip(c) {
                *x -= f * p;
            }
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| m[r][k] * x[k]).sum();
        x[r] = (m[r][n] - s) / m[r][r];
    }
    x
}

/// ode45, ode23 and ode15s on `y' = A y + b` with A = −(B Bᵀ + c I)·s +
/// (S − Sᵀ) — every eigenvalue in the left half-plane, stiffness up to
/// 10³ for ode15s — against the exact solution
/// `e^{At} (y0 + A⁻¹b) − A⁻¹b`: each run must succeed, end at tf with
/// increasing times, and be within a (generous) multiple of its
/// tolerances there.
pub fn ode(data: &[u8]) {
    use odelab::numeric::rk::{self, Options, Tableau};
    use odelab::numeric::stiff::{self, Jacobian, NdfOptions};
    let mut bytes = data.iter().copied().chain(std::iter::repeat(0));
    let mut next = || bytes.next().unwrap_or(0);
    let unit = |b: u8| f64::from(b) / 127.5 - 1.0; // [-1, 1]
    let n = 1 + usize::from(next() % 3);
    let method = next() % 3;
    let stiffness = match method {
        2 => 10f64.powi(i32::from(next() % 4)),
        _ => 1.0 + f64::from(next() % 10),
    };
    let rel_tol = match (method, next() % 3) {
        (1, _) | (_, 0) => 1e-3,
        (_, 1) => 1e-6,
        _ => 1e-9,
    };
    let abs_tol = if next() % 2 == 0 {
        1e-6
    } else {
        rel_tol * 1e-3
    };
    let tf = 0.1 + 19.9 * f64::from(next()) / 255.0;
    let mut bm = vec![0.0; n * n];
    let mut sm = vec![0.0; n * n];
    for k in 0..n * n {
        bm[k] = 3.0 * unit(next());
        sm[k] = 5.0 * unit(next());
    }
    let c = 0.1 + f64::from(next()) / 64.0;
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            let bbt: f64 = (0..n).map(|k| bm[i * n + k] * bm[j * n + k]).sum();
            let p = bbt + if i == j { c } else { 0.0 };
            a[i * n + j] = -p * stiffness + sm[i * n + j] - sm[j * n + i];
        }
    }
    let b: Vec<f64> = (0..n).map(|_| 4.0 * unit(next())).collect();
    let y0: Vec<f64> = (0..n).map(|_| 5.0 * unit(next())).collect();
    let tspan: Vec<f64> = if next() % 2 == 0 {
        vec![0.0, tf]
    } else {
        (0..=4).map(|k| tf * f64::from(k) / 4.0).collect()
    };
    let rhs = |_t: f64, y: &[f64], dy: &mut [f64]| {
        for i in 0..n {
            dy[i] = b[i] + (0..n).map(|j| a[i * n + j] * y[j]).sum::<f64>();
        }
    };
    let opts = Options {
        rel_tol,
        abs_tol: vec![abs_tol],
        ..Options::default()
    };
    let sol = match method {
        0 => rk::solve(&Tableau::dormand_prince(), rhs, &tspan, &y0, &opts, None),
        1 => rk::solve(&Tableau::bogacki_shampine(), rhs, &tspan, &y0, &opts, None),
        _ => stiff::solve(
            rhs,
            &tspan,
            &y0,
            &opts,
            &NdfOptions::default(),
            Jacobian::FiniteDifferences,
            None,
        ),
    };
    let case = format!("method {method}, A = {a:?}, b = {b:?}, y0 = {y0:?}, tspan = {tspan:?}, RelTol {rel_tol}, AbsTol {abs_tol}");
    let sol = sol.unwrap_or_else(|e| panic!("{e:?}: {case}"));
    assert!(
        sol.t.windows(2).all(|w| w[0] < w[1]),
        "times not increasing: {case}"
    );
    assert_eq!(sol.t.first().copied(), Some(0.0), "{case}");
    assert_eq!(sol.t.last().copied(), Some(tf), "{case}");
    if tspan.len() > 2 {
        assert_eq!(sol.t, tspan, "output exactly at tspan: {case}");
    }
    // Exact: y(t) = e^{At} (y0 + A⁻¹ b) − A⁻¹ b.
    let shift = solve_small(&a, &b, n);
    let e = expm(&a.iter().map(|x| x * tf).collect::<Vec<_>>(), n);
    let exact: Vec<f64> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| e[i * n + j] * (y0[j] + shift[j]))
                .sum::<f64>()
                - shift[i]
        })
        .collect();
    let last = &sol.y[(sol.t.len() - 1) * n..];
    let size = exact.iter().chain(&y0).map(|x| x.abs()).fold(1.0, f64::max);
    for (got, want) in last.iter().zip(&exact) {
        let allowed = 1000.0 * (rel_tol * size + abs_tol);
        assert!(
            (got - want).abs() <= allowed,
            "y(tf) = {got}, exact {want} (allowed {allowed}): {case}"
        );
    }
}

// ---------------------------------------------------------------------------
// The algebra kernel on generated expression trees

#[path = "../tests/support/cas_oracle.rs"]
mod cas_oracle;

/// The algebra on a recipe read from the bytes (depth ≤ 5), the same
/// properties as `tests/cas_props.rs` checks on proptest's trees: the
/// recipe's text rebuilds the tree; simplify, expand, factor and diff
/// print to text that parses back to the same `Expr`; simplify, expand
/// and factor keep the value at four exact points read from the bytes.
/// Under the grading budget (1 s): a run that hits it proves nothing and
/// is skipped.
pub fn cas(data: &[u8]) {
    use cas_oracle::{costly_to_expand, parse, same_values, Point, Tree};
    use odelab::cas::{self, Assumptions};
    let mut bytes = data.iter().copied();
    let tree = Tree::from_bytes(&mut bytes, 5);
    let mut coordinate = || {
        let b = bytes.next().unwrap_or(0);
        (i64::from(b % 19) - 9, 1 + i64::from(b / 19 % 4))
    };
    let points: Vec<Point> = (0..4)
        .map(|_| Point([coordinate(), coordinate(), coordinate()]))
        .collect();
    let limits = odelab::budget::Limits::GRADING.with_wall(Duration::from_secs(1));
    let (forms, hit) = odelab::budget::within(limits, || {
        let built = tree.build();
        if costly_to_expand(&built) {
            return None;
        }
        let none = Assumptions::new();
        let mut forms = vec![
            ("simplify", cas::simplify(&built, &none)),
            ("factor", cas::factor(&built)),
        ];
        if let Ok(x) = cas::expand(&built) {
            forms.push(("expand", x));
        }
        Some((built, forms))
    });
    let (Some((built, forms)), None) = (forms, hit) else {
        return;
    };
    let recipe = format!("{tree:?}");
    assert_eq!(
        parse(&recipe).as_ref(),
        Ok(&built),
        "the recipe {recipe} rebuilds its tree"
    );
    let derivative = ("diff", cas::differentiate(&built, "x"));
    for (name, g) in forms.iter().chain([&derivative]) {
        if cas::check(g).is_err() {
            continue;
        }
        let text = cas::to_matlab(g);
        let back = parse(&text);
        assert_eq!(
            back.as_ref(),
            Ok(g),
            "{name} of {recipe}: {text} reads back differently"
        );
    }
    for p in &points {
        if let Err(why) = same_values(&built, &forms, p) {
            panic!("{why}\nrecipe: {recipe}");
        }
    }
}
