//! The parser: structure (fully parenthesised), whitespace rules inside
//! brackets, statements and commands, and error positions.

use odelab::syntax::ast::{Expr, Stmt};
use odelab::syntax::{parse_program, LineIndex};

/// Print an expression with every operation parenthesised, to show structure.
fn shape(e: &Expr) -> String {
    match e {
        Expr::Number(v, _) => format!("{v}"),
        Expr::Imag(v) => format!("{v}i"),
        Expr::Str(s, _) => format!("'{s}'"),
        Expr::Ident(n) => n.clone(),
        Expr::End => "end".into(),
        Expr::Colon => ":".into(),
        Expr::Matrix(rows) => format!("[{}]", rows_shape(rows)),
        Expr::Cell(rows) => format!("{{{}}}", rows_shape(rows)),
        Expr::Paren(x) => shape(&x.node),
        Expr::Unary(op, x) => format!("({op:?} {})", shape(&x.node)),
        Expr::Binary(op, a, b) => {
            format!("({} {} {})", shape(&a.node), op.symbol(), shape(&b.node))
        }
        Expr::Range { start, step, stop } => match step {
            Some(s) => format!(
                "({}:{}:{})",
                shape(&start.node),
                shape(&s.node),
                shape(&stop.node)
            ),
            None => format!("({}:{})", shape(&start.node), shape(&stop.node)),
        },
        Expr::Transpose(t, x) => format!("({} {t:?}')", shape(&x.node)),
        Expr::Call(f, args) => format!(
            "{}({})",
            shape(&f.node),
            args.iter()
                .map(|a| shape(&a.node))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Expr::CellIndex(f, args) => format!(
            "{}{{{}}}",
            shape(&f.node),
            args.iter()
                .map(|a| shape(&a.node))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Expr::Field(x, n) => format!("{}.{n}", shape(&x.node)),
        Expr::DynField(x, n) => format!("{}.({})", shape(&x.node), shape(&n.node)),
        Expr::AnonFn { params, body } => format!("@({}) {}", params.join(","), shape(&body.node)),
        Expr::FuncHandle(n) => format!("@{n}"),
    }
}

/// Rows of a matrix or cell literal: elements by `, `, rows by `; `.
fn rows_shape(rows: &[Vec<odelab::syntax::ast::SExpr>]) -> String {
    rows.iter()
        .map(|r| {
            r.iter()
                .map(|x| shape(&x.node))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect::<Vec<_>>()
        .join("; ")
}

fn check(src: &str, expected: &str) {
    let program =
        parse_program(src).unwrap_or_else(|e| panic!("{src:?} failed to parse: {}", e.message));
    let got = match &program.body[0].node {
        Stmt::Expr { expr, .. } => shape(&expr.node),
        Stmt::Assign { value, .. } => shape(&value.node),
        other => format!("{other:?}"),
    };
    assert_eq!(got, expected, "structure of {src:?}");
}

fn check_error(src: &str, line_col: (usize, usize), message: &str) {
    let e = match parse_program(src) {
        Ok(_) => panic!("{src:?} should not parse"),
        Err(e) => e,
    };
    assert!(
        e.message.contains(message),
        "message for {src:?}: {}",
        e.message
    );
    assert_eq!(
        LineIndex::new(src).line_col(e.span.start as usize),
        line_col,
        "position for {src:?}"
    );
}

#[test]
fn precedence_is_matlabs() {
    check("-2^2", "(Neg (2 ^ 2))");
    check("2^3^2", "((2 ^ 3) ^ 2)");
    check("2^-2", "(2 ^ (Neg 2))");
    check("2^-2^3", "((2 ^ (Neg 2)) ^ 3)");
    check("a*b+c*d", "((a * b) + (c * d))");
    check("a-b-c", "((a - b) - c)");
    check("a/b/c", "((a / b) / c)");
    check("1:2:10", "(1:2:10)");
    check("(1:2):10", "((1:2):10)");
    check("a+1:b-1", "((a + 1):(b - 1))");
    check("a<b==c", "((a < b) == c)");
    check("a|b&c", "(a | (b & c))");
    check("a||b&&c", "(a || (b && c))");
    check("~a==b", "((Not a) == b)");
    check("-a'", "(Neg (a Conjugate'))");
    check("a^b'", "((a ^ b) Conjugate')");
    check("a.^2.'", "((a .^ 2) Plain')");
    check("x.*y./z", "((x .* y) ./ z)");
    check("A\\b", "(A \\ b)");
    check("1.*2", "(1 .* 2)");
    check("3./x", "(3 ./ x)");
    check("a~=b", "(a != b)");
    check("a!=b", "(a != b)");
}

#[test]
fn numbers_and_strings() {
    check("1e-3", "0.001");
    check(".5", "0.5");
    check("4j", "4i");
    check("2.5i", "2.5i");
    check("'it''s'", "'it's'");
    check("\"say \"\"hi\"\"\"", "'say \"hi\"'");
    check("1d2", "100");
}

#[test]
fn whitespace_inside_brackets() {
    check("[1 -2]", "[1, (Neg 2)]");
    check("[1 - 2]", "[(1 - 2)]");
    check("[1 -2 + 3]", "[1, ((Neg 2) + 3)]");
    check("[1 , 2]", "[1, 2]");
    check("[a' b']", "[(a Conjugate'), (b Conjugate')]");
    check("[a 'b']", "[a, 'b']");
    check("[x (1)]", "[x, 1]");
    check("[x(1)]", "[x(1)]");
    check("[1 2\n3 4]", "[1, 2; 3, 4]");
    check("[1 2 % first row\n 3 4]", "[1, 2; 3, 4]");
    check("[1, 2, ...\n 3]", "[1, 2, 3]");
    check("[1 2;]", "[1, 2]");
    check("[]", "[]");
    check("{1, 'a'; 2, 'b'}", "{1, 'a'; 2, 'b'}");
    check("[f(1, 2) g{3}]", "[f(1, 2), g{3}]");
    check("[a.b c]", "[a.b, c]");
}

#[test]
fn postfix_and_functions() {
    check(
        "@(t,y) [y(2); -16*y(1)]",
        "@(t,y) [y(2); ((Neg 16) * y(1))]",
    );
    check("@sin", "@sin");
    check("s.a.b(2).c", "s.a.b(2).c");
    check("s.(name)", "s.(name)");
    check("x(end)", "x(end)");
    check("x(end-1, :)", "x((end - 1), :)");
    check("c{end}", "c{end}");
    check("f()", "f()");
    check("x = a (1)", "a(1)");
}

#[test]
fn statements_and_commands() {
    let p = parse_program("%% Title here\nhold on\nformat long;\nsyms x(t) positive\nx = 1; y = 2, z = 3\nfunction r = f(a)\nr = a;\nend\n").unwrap_or_default();
    let kinds: Vec<String> = p
        .body
        .iter()
        .map(|s| match &s.node {
            Stmt::Section(t) => format!("section {t}"),
            Stmt::Command {
                name, words, print, ..
            } => format!(
                "command {} {:?} {print}",
                name.node,
                words.iter().map(|w| w.node.clone()).collect::<Vec<_>>()
            ),
            Stmt::Assign { print, .. } => format!("assign {print}"),
            other => format!("{other:?}"),
        })
        .collect();
    assert_eq!(
        kinds,
        [
            "section Title here",
            "command hold [\"on\"] true",
            "command format [\"long\"] false",
            "command syms [\"x(t)\", \"positive\"] true",
            "assign false",
            "assign true",
            "assign true",
        ]
    );
    assert_eq!(p.functions.len(), 1);
    assert_eq!(p.functions[0].name.node, "f");
}

#[test]
fn blocks_comments_and_octave_spellings() {
    let src = "%{\nignored ( [ '\n%}\nif a, b = 1; elseif c\n d = 2\nelse\n e = 3;\nend\nfor (k = 1:3) disp(k); endfor\nwhile x > 0\n x = x - 1; % count down\nendwhile\nswitch s\n case {1, 2}\n  y = 1;\n otherwise\n  y = 2;\nend\ntry\n error('x');\ncatch err\n disp(err.message)\nend_try_catch\n";
    let p = parse_program(src).unwrap_or_else(|e| panic!("{}", e.message));
    assert_eq!(p.body.len(), 5);
}

#[test]
fn an_unclosed_block_comment_runs_to_the_end_of_the_file() {
    // As in MATLAB: everything after a `%{` line that is never closed is
    // comment (found by the hostile-input suite: the lines ran as code).
    for src in [
        "x = 1\n%{\nnever closed\n",
        "x = 1\n%{\nnever closed",
        "x = 1\n%{",
        "x = 1\n  #{  \n  y = 2\n",
    ] {
        let p = parse_program(src).unwrap_or_else(|e| panic!("{src:?}: {}", e.message));
        assert_eq!(p.body.len(), 1, "{src:?}");
    }
    // A closed one ends where it closes.
    let p = parse_program("%{\nz\n%}\nx = 1\ny = 2\n").expect("parses");
    assert_eq!(p.body.len(), 2);
}

#[test]
fn a_script_past_the_size_limit_is_refused_before_parsing() {
    // The grammar's parser holds about 160 bytes per byte at its peak: a
    // 50 MB script aborted in a 5 GiB allocation.
    let line = "x = 1 + 2;\n";
    let src = line.repeat((8 << 20) / line.len() + 1);
    let e = match parse_program(&src) {
        Err(e) => e,
        Ok(_) => panic!("parsed {} bytes", src.len()),
    };
    assert!(
        e.message.starts_with(&format!(
            "the script is {} bytes long; odelab reads scripts of at most 8 MiB",
            src.len()
        )),
        "{}",
        e.message
    );
    assert_eq!(e.span.start as usize, 8 << 20);
    // At the limit it is read: one long comment of 8 MiB.
    let src = format!("%{}", "a".repeat((8 << 20) - 1));
    assert!(parse_program(&src).is_ok_and(|p| p.body.is_empty()));
}

#[test]
fn errors_point_where_the_problem_is() {
    check_error("x = (1 + 2", (1, 5), "expected `)` to close `(` at 1:5");
    check_error(
        "x = [1 2\ny = 3",
        (1, 5),
        "expected `]` to close `[` at 1:5",
    );
    check_error(
        "x = (1 + 2]",
        (1, 11),
        "expected `)` to close `(` at 1:5, found `]`",
    );
    check_error("x = 1 + 2)", (1, 10), "unexpected `)`");
    check_error("y = 'abc", (1, 5), "unterminated string");
    check_error("1 +* 2", (1, 4), "unexpected `*`");
    check_error(
        "for k = 1:3\n disp(k)\n",
        (3, 1),
        "expected `end` to close `for` at 1:1",
    );
    check_error("x = = 2", (1, 5), "unexpected `=`");
}
