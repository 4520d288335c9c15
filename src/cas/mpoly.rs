//! Polynomials in several symbols with integer coefficients, sparse, in
//! lexicographic order: enough for rational functions to cancel common
//! factors in several symbols (`(a^2*b - a*b^2)/(a*b*(a - b))` → 1),
//! which the univariate gcd of `poly` cannot see.
//!
//! The gcd is GCDHEU, the heuristic gcd by integer evaluation: substitute
//! a large integer `ξ` for one symbol, take the gcd of the images
//! (recursively, down to integers), read the gcd back from its `ξ`-adic
//! digits, and keep it only if it divides both polynomials exactly. A
//! result is therefore always a common divisor; the theorem behind the
//! choice of `ξ` makes it the greatest one, and after six values of `ξ`
//! the algorithm gives up (`None`). B. W. Char, K. O. Geddes and
//! G. H. Gonnet, "GCDHEU: heuristic polynomial GCD algorithm based on
//! integer GCD computation", J. Symbolic Computation 7 (1989) 31–48;
//! Geddes, Czapor and Labahn, *Algorithms for Computer Algebra* (1992),
//! §7.7.
//!
//! Owns: `MPoly`, its conversion from and to expanded `Expr`s of symbols,
//! exact division and `gcd`. It must not factor, and it must not accept
//! anything but symbols (a `sqrt` or `exp` atom makes the conversion
//! fail, so the caller keeps its own path).

use std::rc::Rc;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::expr::{Expr, Node};
use super::number::Number;

/// Most terms a polynomial may have here (larger ones are left alone).
const MAX_TERMS: usize = 400;
/// Highest degree in one symbol.
const MAX_DEGREE: u32 = 64;
/// Most division steps in one exact division.
const MAX_DIVISION_STEPS: usize = 20_000;

type Monomial = Vec<u32>;

/// `Σ c·x^m` over the symbols of a shared list, terms in decreasing
/// lexicographic order of their exponents, no zero coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct MPoly {
    terms: Vec<(Monomial, BigInt)>,
}

impl MPoly {
    fn from_terms(mut terms: Vec<(Monomial, BigInt)>) -> MPoly {
        terms.sort_by(|a, b| b.0.cmp(&a.0));
        let mut out: Vec<(Monomial, BigInt)> = Vec::with_capacity(terms.len());
        for (m, c) in terms {
            match out.last_mut() {
                Some(last) if last.0 == m => last.1 += c,
                _ => out.push((m, c)),
            }
        }
        out.retain(|(_, c)| !c.is_zero());
        MPoly { terms: out }
    }

    fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Whether of degree 0 in every symbol.
    pub fn is_constant(&self) -> bool {
        self.terms.iter().all(|(m, _)| m.iter().all(|&e| e == 0))
    }

    fn degree_in(&self, var: usize) -> u32 {
        self.terms.iter().map(|(m, _)| m[var]).max().unwrap_or(0)
    }

    fn content(&self) -> BigInt {
        self.terms.iter().fold(BigInt::zero(), |g, (_, c)| g.gcd(c))
    }

    fn max_norm(&self) -> BigInt {
        self.terms
            .iter()
            .map(|(_, c)| c.abs())
            .max()
            .unwrap_or_default()
    }

    /// Whether the leading coefficient is negative.
    pub fn leads_negative(&self) -> bool {
        self.terms.first().is_some_and(|(_, c)| c.is_negative())
    }

    /// `-self`.
    pub fn negated(&self) -> MPoly {
        self.scaled(&BigInt::from(-1))
    }

    fn scaled(&self, k: &BigInt) -> MPoly {
        MPoly::from_terms(self.terms.iter().map(|(m, c)| (m.clone(), c * k)).collect())
    }

    /// Each coefficient divided by `k` (which divides them all).
    fn divided(&self, k: &BigInt) -> MPoly {
        MPoly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), c / k)).collect(),
        }
    }

    /// The primitive part with a positive leading coefficient.
    fn primitive(&self) -> MPoly {
        let mut c = self.content();
        if self
            .terms
            .first()
            .is_some_and(|(_, lead)| lead.is_negative())
        {
            c = -c;
        }
        if c.is_zero() {
            return self.clone();
        }
        self.divided(&c)
    }

    /// `var := x`: the symbol's exponent becomes 0.
    fn evaluate(&self, var: usize, x: &BigInt) -> MPoly {
        MPoly::from_terms(
            self.terms
                .iter()
                .map(|(m, c)| {
                    let mut m = m.clone();
                    let e = std::mem::replace(&mut m[var], 0);
                    (m, c * num_traits::pow(x.clone(), e as usize))
                })
                .collect(),
        )
    }

    /// `self / g` when `g` divides `self` exactly (lexicographic division;
    /// a leading term that `g`'s does not divide means it does not).
    pub fn divide_exact(&self, g: &MPoly) -> Option<MPoly> {
        let (gm, gc) = g.terms.first()?;
        let mut r = self.clone();
        let mut q = Vec::new();
        for _ in 0..MAX_DIVISION_STEPS {
            let Some((rm, rc)) = r.terms.first() else {
                return Some(MPoly::from_terms(q));
            };
            if rm.iter().zip(gm).any(|(a, b)| a < b) {
                return None;
            }
            let (qc, rest) = rc.div_rem(gc);
            if !rest.is_zero() {
                return None;
            }
            let qm: Monomial = rm.iter().zip(gm).map(|(a, b)| a - b).collect();
            let product = g
                .terms
                .iter()
                .map(|(m, c)| (m.iter().zip(&qm).map(|(a, b)| a + b).collect(), -(c * &qc)));
            r = MPoly::from_terms(r.terms.iter().cloned().chain(product).collect());
            if r.terms.len() > 4 * MAX_TERMS || crate::budget::expired() {
                return None;
            }
            q.push((qm, qc));
        }
        None
    }

    /// The polynomial as an expression in `vars`.
    pub fn to_expr(&self, vars: &[Rc<str>]) -> Expr {
        Expr::add(
            self.terms
                .iter()
                .map(|(m, c)| {
                    let mut factors = vec![Expr::num(Number::Rational(c.clone().into()))];
                    for (v, &e) in vars.iter().zip(m) {
                        if e > 0 {
                            factors.push(Expr::pow(Expr::sym(v), Expr::int(i64::from(e))));
                        }
                    }
                    Expr::mul(factors)
                })
                .collect(),
        )
    }
}

/// `n` and `d` (expanded sums of products of symbols' powers and exact
/// numbers, in two or more symbols between them) as `(vars, N, D, s)`
/// with `n/d = s·N/D` and `N`, `D` integer polynomials in `vars`; `None`
/// when either is something else, too big, or in one symbol (`poly`'s
/// job).
pub fn from_fraction(n: &Expr, d: &Expr) -> Option<(Vec<Rc<str>>, MPoly, MPoly, Number)> {
    let mut vars: Vec<Rc<str>> = n.symbols();
    for s in d.symbols() {
        if !vars.contains(&s) {
            vars.push(s);
        }
    }
    if vars.len() < 2 {
        return None;
    }
    let (pn, sn) = from_expr(n, &vars)?;
    let (pd, sd) = from_expr(d, &vars)?;
    // n = pn/sn, d = pd/sd.
    let scale = Number::Rational(num_rational::BigRational::new(sd, sn));
    Some((vars, pn, pd, scale))
}

/// `e` times the least common denominator of its coefficients, as an
/// integer polynomial, with that denominator.
fn from_expr(e: &Expr, vars: &[Rc<str>]) -> Option<(MPoly, BigInt)> {
    let terms = match e.node() {
        Node::Add(t) => t.as_slice(),
        _ => std::slice::from_ref(e),
    };
    if terms.len() > MAX_TERMS {
        return None;
    }
    let mut out = Vec::with_capacity(terms.len());
    let mut lcd = BigInt::one();
    for t in terms {
        let (c, rest) = t.split_coefficient();
        let c = c.as_rational()?.clone();
        let mut m = vec![0u32; vars.len()];
        let factors = match rest.node() {
            Node::Mul(f) => f.as_slice(),
            _ => std::slice::from_ref(&rest),
        };
        for f in factors {
            if f.is_int(1) {
                continue;
            }
            let (base, power) = f.split_power();
            let name = base.as_symbol()?;
            let k = power.as_number().and_then(Number::as_i64)?;
            let k = u32::try_from(k)
                .ok()
                .filter(|&k| k > 0 && k <= MAX_DEGREE)?;
            let slot = vars.iter().position(|v| &**v == name)?;
            m[slot] += k;
        }
        lcd = lcd.lcm(c.denom());
        out.push((m, c));
    }
    let terms = out
        .into_iter()
        .map(|(m, c)| (m, c.numer() * (&lcd / c.denom())))
        .collect();
    Some((MPoly::from_terms(terms), lcd))
}

/// The greatest common divisor of `f` and `g`, primitive with a positive
/// leading coefficient times the gcd of their contents; `None` when the
/// heuristic gives up or the work grows too large.
pub fn gcd(f: &MPoly, g: &MPoly) -> Option<MPoly> {
    let nvars = f.terms.first().or(g.terms.first())?.0.len();
    let mut calls = 0;
    heuristic_gcd(f, g, nvars, &mut calls)
}

/// Most recursive calls of one `gcd`: each level tries up to six points,
/// so without a cap the failures of many symbols would multiply.
const MAX_CALLS: usize = 2_000;

fn heuristic_gcd(f: &MPoly, g: &MPoly, nvars: usize, calls: &mut usize) -> Option<MPoly> {
    *calls += 1;
    if *calls > MAX_CALLS {
        return None;
    }
    if f.is_zero() {
        return Some(g.primitive().scaled(&g.content()));
    }
    if g.is_zero() {
        return Some(f.primitive().scaled(&f.content()));
    }
    let c = f.content().gcd(&g.content());
    let (f, g) = (f.primitive(), g.primitive());
    let Some(var) = (0..nvars).find(|&v| f.degree_in(v) > 0 || g.degree_in(v) > 0) else {
        return Some(MPoly::from_terms(vec![(vec![0; nvars], c)]));
    };
    let degree = f.degree_in(var).max(g.degree_in(var)) as u64;
    let mut xi: BigInt = f.max_norm().min(g.max_norm()) * 2 + 29;
    for _ in 0..6 {
        if xi.bits() * (degree + 1) > 20_000 || crate::budget::expired() {
            return None;
        }
        let (ff, gg) = (f.evaluate(var, &xi), g.evaluate(var, &xi));
        if !ff.is_zero() && !gg.is_zero() {
            if let Some(hh) = heuristic_gcd(&ff, &gg, nvars, calls) {
                let h = from_digits(&hh, var, &xi)?.primitive();
                if f.divide_exact(&h).is_some() && g.divide_exact(&h).is_some() {
                    return Some(h.scaled(&c));
                }
            }
        }
        // The growth factor of Char, Geddes and Gonnet (about 2.73).
        xi = xi * 73_794 / 27_011;
    }
    None
}

/// The polynomial whose value at `var = ξ` is `h`, its coefficients read
/// as the balanced `ξ`-adic digits of `h`'s.
fn from_digits(h: &MPoly, var: usize, xi: &BigInt) -> Option<MPoly> {
    let half = xi / 2;
    let mut rest = h.clone();
    let mut out = Vec::new();
    let mut power = 0u32;
    while !rest.is_zero() {
        if power > MAX_DEGREE {
            return None;
        }
        let digit: Vec<(Monomial, BigInt)> = rest
            .terms
            .iter()
            .map(|(m, c)| {
                let mut d = c.mod_floor(xi);
                if d > half {
                    d -= xi;
                }
                (m.clone(), d)
            })
            .collect();
        let next: Vec<(Monomial, BigInt)> = rest
            .terms
            .iter()
            .zip(&digit)
            .map(|((m, c), (_, d))| (m.clone(), (c - d) / xi))
            .collect();
        out.extend(digit.into_iter().map(|(mut m, d)| {
            m[var] = power;
            (m, d)
        }));
        rest = MPoly::from_terms(next);
        power += 1;
    }
    Some(MPoly::from_terms(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Expr {
        let ast = crate::syntax::parse_expression_at(text, 0).expect("parses");
        crate::cas::expand(&crate::cas::lower(&ast).expect("lowers")).expect("expands")
    }

    /// `gcd(g·p, g·q)` for a known `g` and coprime cofactors: `g` itself
    /// (up to sign and content), and the cofactors by exact division.
    #[test]
    fn the_gcd_of_products_is_their_common_factor() {
        let cases = [
            ("a - b", "a + b", "a*c - 1"),
            ("a*b + c^2", "a - c", "b^3 + 2"),
            ("3*a^2*b - 5*c + 7", "a*b*c + 1", "a^2 - b^2 + c"),
            ("x^2*y + y^3 - 4*z", "x + y + z", "x - y - z + 1"),
            ("(a + b)*(b + c)*(c + a)", "a*b*c - 2", "a + 2*b + 3*c"),
            ("k01 + k10", "k20 + k21 + k23 - k30", "k30*k01 + 1"),
        ];
        for (g, p, q) in cases {
            let (gp, gq) = (
                parse(&format!("({g})*({p})")),
                parse(&format!("({g})*({q})")),
            );
            let (vars, f, h, _) = from_fraction(&gp, &gq).expect("polynomials");
            let found = gcd(&f, &h).expect("the heuristic succeeds");
            let (_, want, _, _) = from_fraction(&parse(g), &parse(g)).expect("a polynomial");
            let want_vars = parse(g).symbols();
            // Compare as expressions: the variable lists may differ.
            let found_e = found.to_expr(&vars);
            let want_e = want.primitive().to_expr(&want_vars);
            assert_eq!(
                crate::cas::expand(&found_e.minus(&want_e)).expect("expands"),
                Expr::int(0),
                "gcd of ({g})({p}) and ({g})({q})"
            );
            assert!(f.divide_exact(&found).is_some() && h.divide_exact(&found).is_some());
        }
    }

    #[test]
    fn coprime_polynomials_have_a_constant_gcd_and_do_not_divide() {
        let (vars, f, g, _) =
            from_fraction(&parse("a^2 + b^2 + 1"), &parse("a*b - 3")).expect("polynomials");
        assert!(gcd(&f, &g).expect("succeeds").is_constant());
        assert!(f.divide_exact(&g).is_none());
        assert_eq!(vars.len(), 2);
        // Content: gcd(6ab + 4, 9ab + 6) = 3ab + 2, times gcd(2, 3) = 1.
        let (_, f, g, _) =
            from_fraction(&parse("6*a*b + 4"), &parse("9*a*b + 6")).expect("polynomials");
        let found = gcd(&f, &g).expect("succeeds");
        let (_, want, _, _) = from_fraction(&parse("3*a*b + 2"), &parse("a*b")).expect("poly");
        assert_eq!(found, want);
    }

    #[test]
    fn only_polynomials_in_symbols_convert() {
        for text in ["sqrt(a + b)*a + 1", "exp(a)*b", "a^(1/2) + b", "a/b + 1"] {
            assert!(
                from_fraction(&parse(text), &parse("a + b")).is_none(),
                "{text}"
            );
        }
        // A typed decimal is exact (as `sym` reads it); a float is not.
        assert!(from_fraction(&parse("0.5*a + b"), &parse("a + b")).is_some());
        let float = Expr::num(Number::float(0.5)).times(&Expr::sym("a"));
        assert!(from_fraction(&float, &parse("a + b")).is_none());
    }
}
