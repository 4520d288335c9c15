//! Random input never panics: token soup from the language's own pieces,
//! and raw bytes, through the parser and (when they parse) the interpreter.
//! A fixed-seed generator keeps every run the same; loops are left out of
//! the soup so that every program ends.

use odelab::session::eval_to_string;

#[path = "support/rng.rs"]
mod rng;
use rng::Rng;

const TOKENS: &[&str] = &[
    "x",
    "y",
    "A",
    "s",
    "c",
    "f",
    "1",
    "0",
    "2.5",
    "-3",
    "1e3",
    "4i",
    "pi",
    "end",
    ":",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ",",
    ";",
    "\n",
    " ",
    "+",
    "-",
    "*",
    "/",
    "\\",
    "^",
    ".*",
    "./",
    ".^",
    "'",
    ".'",
    "==",
    "~=",
    "<",
    ">=",
    "&",
    "|",
    "&&",
    "||",
    "~",
    "=",
    ".",
    "a",
    "@",
    "@(t)",
    "'str'",
    "\"dq\"",
    "%c\n",
    "...\n",
    "if",
    "else",
    "end",
    "switch",
    "case",
    "try",
    "catch",
    "sin",
    "disp",
    "zeros",
    "size",
    "numel",
    "x(2)",
    "A(1,:)",
    "s.f",
    "c{1}",
    "[1 2; 3 4]",
    "{1, 'a'}",
    "ones(2)",
    "sprintf('%d', 3)",
    "function",
    "return",
    "break",
    "hold on",
    "format long",
    "é",
    "\t",
];

#[test]
fn token_soup_never_panics() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..3000 {
        let n = 1 + (rng.next() % 24) as usize;
        let src: String = (0..n).map(|_| rng.pick(TOKENS)).collect();
        let (_, err) = eval_to_string(&src);
        if let Some(e) = err {
            assert!(e.starts_with("error: "), "report for {src:?}: {e}");
            assert!(!e.contains("internal"), "internal error for {src:?}: {e}");
        }
    }
}

#[test]
fn raw_bytes_never_panic() {
    let mut rng = Rng(12345);
    for _ in 0..2000 {
        let n = (rng.next() % 40) as usize;
        let bytes: Vec<u8> = (0..n).map(|_| (rng.next() % 128) as u8).collect();
        let src = String::from_utf8_lossy(&bytes)
            .replace("while", "w")
            .replace("for", "f");
        let (_, err) = eval_to_string(&src);
        if let Some(e) = err {
            assert!(e.starts_with("error: "), "report for {src:?}: {e}");
        }
    }
}
