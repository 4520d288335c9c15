#!/usr/bin/env python3
"""Side-by-side: odelab's simplify against SymPy's on the same expressions.

Not part of the test suite (SymPy is a reference tool, not a dependency).
Run from the project root after `cargo build --release`:

    python3 tools/sympy_compare.py

For each expression it prints both simplified forms in MATLAB syntax
(SymPy's through its Octave printer) with their lengths, checks that the
two agree in value at a few random points, and ends with a count of where
odelab's form is as short as or shorter than SymPy's.
"""
import random
import subprocess

import sympy as sp
from sympy.printing.octave import octave_code

EXPRESSIONS = [
    "3/2*sin(4*t)",
    "-2*cos(4*t)",
    "3 - 3*exp(-t)*(cos(sqrt(2)*t) + sqrt(2)/2*sin(sqrt(2)*t))",
    "-(3 + 3*sqrt(3)*t)*exp(-sqrt(3)*t) + 3",
    "3 + (-15/26*sqrt(13) - 3/2)*exp((sqrt(13)/2 - 5/2)*t) + (15/26*sqrt(13) - 3/2)*exp((-sqrt(13)/2 - 5/2)*t)",
    "sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)",
    "exp(-t)*(C1*cos(2*t) + C2*sin(2*t))",
    "F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t)",
    "sin(x)^2 + cos(x)^2",
    "3*sin(t)^2 + 3*cos(t)^2 + t",
    "exp(a)*exp(b)",
    "(x^2 - 1)/(x - 1)",
    "1/(1 + sqrt(3))",
    "C1*exp(2*t) + C2*exp(2*t)",
    "(x + 1)^2 - x^2 - 2*x",
    "x/(x^2 + x)",
    "(s^2 + 2*s + 1)/(s + 1)",
    "exp(-t)*cos(2*t)*5 + exp(-t)*cos(2*t)",
    "2*sin(x)*cos(x)",
    "(a + b)^2 - (a - b)^2",
    "1/(s + 1) - 1/(s + 2)",
    "t*exp(-2*t) + 2*t*exp(-2*t)",
    "sqrt(12)*x + sqrt(3)*x",
    "exp(log(x))",
]

SYMBOLS = "t x a b s k m F C1 C2".split()


def odelab_simplify(texts):
    script = "syms " + " ".join(SYMBOLS) + "\n"
    for t in texts:
        script += f"disp(simplify(sym('{t}')))\n"
    out = subprocess.run(
        ["./target/release/odelab", "-e", script], capture_output=True, text=True
    )
    return out.stdout.strip().split("\n")


def main():
    syms = {n: sp.Symbol(n) for n in SYMBOLS}
    ours = odelab_simplify(EXPRESSIONS)
    as_short = 0
    for text, mine in zip(EXPRESSIONS, ours):
        e = sp.sympify(text.replace("^", "**"), locals=syms)
        theirs = octave_code(sp.simplify(e))
        mine_e = sp.sympify(mine.replace("^", "**"), locals={**syms, "i": sp.I})
        rng = random.Random(1)
        for _ in range(3):
            point = {s: rng.uniform(0.5, 2.0) for s in syms.values()}
            a = complex(e.evalf(subs=point))
            b = complex(mine_e.evalf(subs=point))
            assert abs(a - b) <= 1e-9 * max(1.0, abs(a)), (text, mine, a, b)
        ok = len(mine) <= len(theirs)
        as_short += ok
        print(f"{'ok ' if ok else 'LONGER'} {len(mine):3} {mine}\n       {len(theirs):3} {theirs}\n")
    print(f"odelab as short or shorter on {as_short} of {len(EXPRESSIONS)}")


if __name__ == "__main__":
    main()
