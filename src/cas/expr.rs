//! Expressions in a canonical form, built only by smart constructors.
//!
//! Owns: `Expr` — immutable and shared (`Rc`), with few node kinds (number,
//! symbol, constant, n-ary sum, n-ary product, power, function call; no
//! subtraction or division: a − b is a + (−1)·b, a/b is a·b⁻¹, as in
//! symbolica's `Atom`). The constructors flatten, sort, fold numbers and
//! collect like terms (`2*x + 3*x` → `5*x`) and like factors (`x*x` →
//! `x^2`), so equal expressions are structurally equal and `x+1 == 1+x`.
//! It must not print, parse or simplify beyond that canonical form.

use std::cmp::Ordering;
use std::rc::Rc;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::number::Number;

/// Known functions (nothing matches on names after lowering).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    /// `exp` (first, so that exponentials print before trigonometric factors)
    Exp,
    /// `sin`
    Sin,
    /// `cos`
    Cos,
    /// `tan`
    Tan,
    /// `log` (natural)
    Log,
    /// `abs`
    Abs,
    /// `sign`
    Sign,
    /// `asin`
    Asin,
    /// `acos`
    Acos,
    /// `atan`
    Atan,
    /// `sinh`
    Sinh,
    /// `cosh`
    Cosh,
    /// `tanh`
    Tanh,
    /// `heaviside`
    Heaviside,
    /// `dirac`
    Dirac,
}

impl Func {
    /// The MATLAB name.
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Exp => "exp",
            Func::Log => "log",
            Func::Abs => "abs",
            Func::Sign => "sign",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Tanh => "tanh",
            Func::Heaviside => "heaviside",
            Func::Dirac => "dirac",
        }
    }

    /// The function of a MATLAB name.
    pub fn from_name(name: &str) -> Option<Func> {
        Some(match name {
            "sin" => Func::Sin,
            "cos" => Func::Cos,
            "tan" => Func::Tan,
            "exp" => Func::Exp,
            "log" => Func::Log,
            "abs" => Func::Abs,
            "sign" => Func::Sign,
            "asin" => Func::Asin,
            "acos" => Func::Acos,
            "atan" => Func::Atan,
            "sinh" => Func::Sinh,
            "cosh" => Func::Cosh,
            "tanh" => Func::Tanh,
            "heaviside" => Func::Heaviside,
            "dirac" => Func::Dirac,
            _ => return None,
        })
    }
}

/// Named constants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Constant {
    /// π
    Pi,
    /// e, the base of natural logarithms
    E,
    /// the imaginary unit
    I,
}

/// A node. Fields are reached only through `Expr`'s accessors.
#[derive(Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A number.
    Num(Number),
    /// A constant.
    Const(Constant),
    /// A symbol.
    Sym(Rc<str>),
    /// A sum of at least two terms, sorted, no two alike, no nested sums.
    Add(Vec<Expr>),
    /// A product of at least two factors: at most one number (first), then
    /// sorted factors with distinct bases, no nested products.
    Mul(Vec<Expr>),
    /// `base ^ exponent`, exponent not 0 or 1.
    Pow(Expr, Expr),
    /// A known function applied to its arguments.
    Call(Func, Vec<Expr>),
    /// An unknown function of one variable, differentiated `order` times
    /// and applied to an argument: `x(t)` is `Fun("x", 0, t)`,
    /// `diff(x(t), t, 2)` is `Fun("x", 2, t)` and the condition `Dx(0)`
    /// is `Fun("x", 1, 0)` (the ODE solver's unknowns).
    Fun(Rc<str>, u32, Expr),
}

/// An expression in canonical form.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Expr(Rc<Inner>);

/// The coefficient-free part of a term, as `Expr::add` compares it: one
/// factor (never a product), or the factors of a product (at least two).
/// Ordered and compared exactly as the expression it stands for.
#[derive(Clone, Copy)]
enum Rest<'a> {
    One(&'a Expr),
    Many(&'a [Expr]),
}

impl Rest<'_> {
    /// `cmp_canonical` of the expressions the views stand for (a product
    /// against a non-product compares by rank alone).
    fn cmp(&self, other: &Rest) -> Ordering {
        match (self, other) {
            (Rest::One(a), Rest::One(b)) => a.cmp_canonical(b),
            (Rest::Many(a), Rest::Many(b)) => cmp_lists(a, b),
            (Rest::Many(_), Rest::One(b)) => 3.cmp(&rank(b.node())),
            (Rest::One(a), Rest::Many(_)) => rank(a.node()).cmp(&3),
        }
    }

    /// A product with a sum among its factors.
    fn holds_sum(&self) -> bool {
        match self {
            Rest::One(_) => false,
            Rest::Many(f) => f.iter().any(|x| matches!(x.node(), Node::Add(_))),
        }
    }

    fn build(&self) -> Expr {
        match self {
            Rest::One(e) => (*e).clone(),
            Rest::Many(f) => Expr::make(Node::Mul(f.to_vec())),
        }
    }
}

impl PartialEq for Rest<'_> {
    fn eq(&self, other: &Rest) -> bool {
        match (self, other) {
            (Rest::One(a), Rest::One(b)) => a == b,
            (Rest::Many(a), Rest::Many(b)) => a == b,
            _ => false,
        }
    }
}

/// A product's numeric coefficient as its number factors are met: an
/// exact 1 not yet written down, one number factor's own node (reused as
/// the product's coefficient, no new number built), or a product of
/// several. (1 * n is n: floats are stored normalised.)
enum Coefficient {
    One,
    Node(Expr),
    Value(Number),
}

impl Coefficient {
    /// Multiply by the number node `n`.
    fn times(&mut self, n: &Expr) {
        let Some(v) = n.as_number() else {
            return;
        };
        *self = match std::mem::replace(self, Coefficient::One) {
            Coefficient::One => Coefficient::Node(n.clone()),
            Coefficient::Node(e) => {
                Coefficient::Value(e.as_number().map_or_else(|| v.clone(), |c| c.mul(v)))
            }
            Coefficient::Value(c) => Coefficient::Value(c.mul(v)),
        };
    }

    fn number(&self) -> Option<&Number> {
        match self {
            Coefficient::One => None,
            Coefficient::Node(e) => e.as_number(),
            Coefficient::Value(c) => Some(c),
        }
    }

    fn is_exact_zero(&self) -> bool {
        self.number().is_some_and(|c| c.is_zero() && c.is_exact())
    }

    fn is_exact_one(&self) -> bool {
        self.number().is_none_or(|c| c.is_one() && c.is_exact())
    }

    fn into_expr(self) -> Expr {
        match self {
            Coefficient::One => Expr::int(1),
            Coefficient::Node(e) => e,
            Coefficient::Value(c) => Expr::num(c),
        }
    }
}

/// The smallest integer kept ready-made.
const SMALL_MIN: i64 = -16;
/// How many integers, from `SMALL_MIN` on, are kept ready-made.
const SMALL_COUNT: usize = 49;

/// Numbers every construction asks for (the exponent 1 of every
/// `split_power`, the -1 of every negation, the 1/2 of every root): built
/// once per thread and shared, so that asking costs a reference count
/// rather than three allocations, and comparing with them is a pointer
/// test.
struct Small {
    ints: Vec<Expr>,
    half: Expr,
    minus_half: Expr,
}

thread_local! {
    static SMALL: Small = Small {
        ints: (0..SMALL_COUNT as i64)
            .map(|k| Expr::num(Number::int(SMALL_MIN + k)))
            .collect(),
        half: Expr::num(Number::frac(1, 2)),
        minus_half: Expr::num(Number::frac(-1, 2)),
    };
}

/// A node with its depth (a leaf is 1), kept so that depth budgets cost
/// nothing to check.
#[derive(Debug, PartialEq, Eq, Hash)]
struct Inner {
    node: Node,
    depth: u32,
}

impl Expr {
    /// The node.
    pub fn node(&self) -> &Node {
        &self.0.node
    }

    /// Nesting depth: 1 for a leaf, 1 + the deepest operand otherwise.
    pub fn depth(&self) -> u32 {
        self.0.depth
    }

    /// Wrap a node, recording its depth.
    fn make(node: Node) -> Expr {
        let below = match &node {
            Node::Num(_) | Node::Const(_) | Node::Sym(_) => 0,
            Node::Add(v) | Node::Mul(v) | Node::Call(_, v) => {
                v.iter().map(Expr::depth).max().unwrap_or(0)
            }
            Node::Pow(b, e) => b.depth().max(e.depth()),
            Node::Fun(_, _, a) => a.depth(),
        };
        Expr(Rc::new(Inner {
            node,
            depth: below.saturating_add(1),
        }))
    }

    /// A number.
    pub fn num(n: Number) -> Expr {
        Expr::make(Node::Num(n))
    }

    /// An exact integer.
    pub fn int(n: i64) -> Expr {
        match n.checked_sub(SMALL_MIN).map(usize::try_from) {
            Some(Ok(k)) if k < SMALL_COUNT => SMALL.with(|s| s.ints[k].clone()),
            _ => Expr::num(Number::int(n)),
        }
    }

    /// An exact fraction.
    pub fn frac(n: i64, d: i64) -> Expr {
        match (n, d) {
            (1, 2) => SMALL.with(|s| s.half.clone()),
            (-1, 2) => SMALL.with(|s| s.minus_half.clone()),
            _ if d == 1 => Expr::int(n),
            _ => Expr::num(Number::frac(n, d)),
        }
    }

    /// A symbol.
    pub fn sym(name: &str) -> Expr {
        Expr::make(Node::Sym(Rc::from(name)))
    }

    /// The `order`-th derivative of the unknown function `name`, at `arg`.
    pub fn fun(name: &str, order: u32, arg: Expr) -> Expr {
        Expr::make(Node::Fun(Rc::from(name), order, arg))
    }

    /// A constant.
    pub fn constant(c: Constant) -> Expr {
        Expr::make(Node::Const(c))
    }

    /// The number, if this is one.
    pub fn as_number(&self) -> Option<&Number> {
        match self.node() {
            Node::Num(n) => Some(n),
            _ => None,
        }
    }

    /// Whether this is exactly the number `v`.
    pub fn is_int(&self, v: i64) -> bool {
        self.as_number().and_then(Number::as_i64) == Some(v)
    }

    /// Whether this node is an exact zero to a negative exact power:
    /// `0^(-1)`, a division by zero (the constructors keep it, and
    /// `check` reports it).
    pub fn is_zero_to_negative_power(&self) -> bool {
        match self.node() {
            Node::Pow(b, x) => {
                let exact = |e: &Expr, test: fn(&Number) -> bool| {
                    e.as_number().is_some_and(|n| n.is_exact() && test(n))
                };
                exact(b, Number::is_zero) && exact(x, Number::is_negative)
            }
            _ => false,
        }
    }

    /// `a + b`.
    pub fn plus(&self, other: &Expr) -> Expr {
        Expr::add(vec![self.clone(), other.clone()])
    }

    /// `a * b`.
    pub fn times(&self, other: &Expr) -> Expr {
        Expr::mul(vec![self.clone(), other.clone()])
    }

    /// `-a`.
    pub fn negate(&self) -> Expr {
        Expr::mul(vec![Expr::int(-1), self.clone()])
    }

    /// `a - b`.
    pub fn minus(&self, other: &Expr) -> Expr {
        self.plus(&other.negate())
    }

    /// `a / b`.
    pub fn divide(&self, other: &Expr) -> Expr {
        self.times(&Expr::pow(other.clone(), Expr::int(-1)))
    }

    /// A canonical sum.
    pub fn add(terms: Vec<Expr>) -> Expr {
        if let [a, b] = terms.as_slice() {
            if let Some(sum) = simple_sum(a, b) {
                return sum;
            }
        }
        Expr::add_by_rules(terms)
    }

    /// [`Expr::add`] without its shortcut for simple pairs.
    fn add_by_rules(terms: Vec<Expr>) -> Expr {
        let mut constant: Option<Number> = None;
        let mut flat: Vec<Expr> = Vec::with_capacity(terms.len());
        let mut pending = terms;
        while let Some(t) = pending.pop() {
            match t.node() {
                Node::Add(inner) => pending.extend(inner.iter().cloned()),
                // (0 + n is n: floats are stored normalised.)
                Node::Num(n) => {
                    constant = Some(match constant {
                        None => n.clone(),
                        Some(c) => c.add(n),
                    })
                }
                _ => flat.push(t),
            }
        }
        // Each term as its coefficient and the rest, the rest only viewed
        // (built only when like terms merge).
        let mut pairs: Vec<(Rest, Option<&Number>, &Expr)> = flat
            .iter()
            .map(|t| {
                let (c, rest) = t.coefficient_view();
                (rest, c, t)
            })
            .collect();
        pairs.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out: Vec<Expr> = Vec::with_capacity(pairs.len() + 1);
        let mut distributed = false;
        let mut i = 0;
        while i < pairs.len() {
            let mut j = i + 1;
            while j < pairs.len() && pairs[j].0 == pairs[i].0 {
                j += 1;
            }
            let holds_sum = pairs[i].0.holds_sum();
            if j == i + 1 && !holds_sum {
                // A term alone is already `c * rest` in canonical form.
                out.push(pairs[i].2.clone());
                i = j;
                continue;
            }
            let one = Number::int(1);
            let mut c = pairs[i].1.unwrap_or(&one).clone();
            for pair in &pairs[i + 1..j] {
                c = c.add(pair.1.unwrap_or(&one));
            }
            if !c.is_zero() || !c.is_exact() {
                let rest = pairs[i].0.build();
                if holds_sum && !(c.is_one() && c.is_exact()) {
                    // y*(x + 1) + y*(x + 1) is y*(2*x + 2): the coefficient
                    // goes into the sum, as `mul` puts it, so the form is
                    // unique; the new term may now match another.
                    out.push(Expr::mul(vec![Expr::num(c), rest]));
                    distributed = true;
                } else {
                    out.push(Expr::with_coefficient(c, &rest));
                }
            }
            i = j;
        }
        let constant = constant.unwrap_or_else(|| Number::int(0));
        if !constant.is_zero() || (!constant.is_exact() && out.is_empty()) {
            out.push(Expr::num(constant));
        }
        if distributed {
            // Each pass merges terms or changes nothing more: it ends.
            return Expr::add(out);
        }
        out.sort_by(|a, b| a.cmp_canonical(b));
        match out.len() {
            0 => Expr::int(0),
            1 => out.pop().unwrap_or_else(|| Expr::int(0)),
            _ => Expr::make(Node::Add(out)),
        }
    }

    /// A term's numeric coefficient (`None` for an implicit exact 1) and a
    /// view of the rest: what `split_coefficient` gives, without building
    /// the rest.
    fn coefficient_view(&self) -> (Option<&Number>, Rest<'_>) {
        match self.node() {
            Node::Mul(f) => match f[0].node() {
                Node::Num(n) if f.len() == 2 => (Some(n), Rest::One(&f[1])),
                Node::Num(n) => (Some(n), Rest::Many(&f[1..])),
                _ => (None, Rest::Many(f)),
            },
            _ => (None, Rest::One(self)),
        }
    }

    /// Split a term into its numeric coefficient and the rest
    /// (`3*x*y` → (3, `x*y`); `x` → (1, `x`)).
    pub fn split_coefficient(&self) -> (Number, Expr) {
        match self.node() {
            Node::Num(n) => (n.clone(), Expr::int(1)),
            Node::Mul(f) => match f[0].node() {
                Node::Num(n) => {
                    let rest = if f.len() == 2 {
                        f[1].clone()
                    } else {
                        Expr::make(Node::Mul(f[1..].to_vec()))
                    };
                    (n.clone(), rest)
                }
                _ => (Number::int(1), self.clone()),
            },
            _ => (Number::int(1), self.clone()),
        }
    }

    /// `c * rest` where `rest` is canonical and has no coefficient.
    fn with_coefficient(c: Number, rest: &Expr) -> Expr {
        if c.is_one() && c.is_exact() {
            return rest.clone();
        }
        if rest.is_int(1) {
            return Expr::num(c);
        }
        let mut factors = vec![Expr::num(c)];
        match rest.node() {
            Node::Mul(f) => factors.extend(f.iter().cloned()),
            _ => factors.push(rest.clone()),
        }
        Expr::make(Node::Mul(factors))
    }

    /// Split a factor into base and exponent (`x^2` → (`x`, 2); `x` → (`x`, 1)).
    pub fn split_power(&self) -> (Expr, Expr) {
        match self.node() {
            Node::Pow(b, e) => (b.clone(), e.clone()),
            _ => (self.clone(), Expr::int(1)),
        }
    }

    /// `split_power` by reference, `one` standing for the exponent 1.
    fn power_parts<'a>(&'a self, one: &'a Expr) -> (&'a Expr, &'a Expr) {
        match self.node() {
            Node::Pow(b, e) => (b, e),
            _ => (self, one),
        }
    }

    /// The base of a factor (`x` for `x^2` and for `x`).
    pub(crate) fn base(&self) -> &Expr {
        match self.node() {
            Node::Pow(b, _) => b,
            _ => self,
        }
    }

    /// A canonical product.
    pub fn mul(factors: Vec<Expr>) -> Expr {
        if let [a, b] = factors.as_slice() {
            if let Some(product) = simple_product(a, b) {
                return product;
            }
        }
        Expr::mul_by_rules(factors)
    }

    /// [`Expr::mul`] without its shortcut for simple pairs.
    fn mul_by_rules(factors: Vec<Expr>) -> Expr {
        let mut coefficient = Coefficient::One;
        // The factors other than numbers, each read as base and exponent
        // where needed (a base with one exponent keeps its factor as it was).
        let mut pairs: Vec<Expr> = Vec::with_capacity(factors.len() + 2);
        let mut pending = factors;
        while let Some(f) = pending.pop() {
            match f.node() {
                Node::Mul(inner) => pending.extend(inner.iter().cloned()),
                Node::Num(_) => coefficient.times(&f),
                _ => pairs.push(f),
            }
        }
        if coefficient.is_exact_zero() {
            // 0 times something undefined is undefined, not 0: 0/0 keeps
            // its 0^(-1), which `check` reports (it read as 0, and the
            // grader marked `x = 0/0` a solution).
            return match pairs.into_iter().find(divides_by_zero) {
                Some(undefined) => undefined,
                None => Expr::int(0),
            };
        }
        // Surds with the same root multiply under it: sqrt(2)*sqrt(6) =
        // sqrt(12). Each root's first surd, and the product of the bases
        // once a second one joins it.
        let mut surds: Vec<(Expr, Option<Number>)> = Vec::new();
        pairs.retain(|f| match surd_parts(f) {
            Some((bn, en)) => {
                match surds
                    .iter_mut()
                    .find(|(g, _)| surd_parts(g).is_some_and(|(_, x)| x == en))
                {
                    Some((g, product)) => {
                        let so_far = match product.take() {
                            Some(p) => p,
                            None => {
                                surd_parts(g).map_or_else(|| Number::int(1), |(b, _)| b.clone())
                            }
                        };
                        *product = Some(so_far.mul(bn));
                    }
                    None => surds.push((f.clone(), None)),
                }
                false
            }
            None => true,
        });
        for (first, product) in surds {
            // A surd met once is already the canonical power of its parts.
            let p = match product {
                None => first,
                Some(b) => {
                    let e = surd_parts(&first).map_or_else(|| Number::int(1), |(_, e)| e.clone());
                    Expr::pow(Expr::num(b), Expr::num(e))
                }
            };
            match p.node() {
                Node::Num(_) => coefficient.times(&p),
                Node::Mul(f) => {
                    for x in f {
                        match x.node() {
                            Node::Num(_) => coefficient.times(x),
                            _ => pairs.push(x.clone()),
                        }
                    }
                }
                _ => pairs.push(p),
            }
        }
        pairs.sort_by(|a, b| a.base().cmp_canonical(b.base()));
        let mut out: Vec<Expr> = Vec::with_capacity(pairs.len());
        // Whether some factor pushed has another base than its group (a
        // power that split, or one that the power rules rewrote): only
        // then can two factors of `out` share a base.
        let mut rebased = false;
        let mut i = 0;
        while i < pairs.len() {
            let mut j = i + 1;
            while j < pairs.len() && pairs[j].base() == pairs[i].base() {
                j += 1;
            }
            // A base met once keeps its factor as it was: `pow` of a
            // canonical power's parts gives that power back.
            let p = if j == i + 1 {
                pairs[i].clone()
            } else {
                let e = Expr::add(pairs[i..j].iter().map(|p| p.split_power().1).collect());
                Expr::pow(pairs[i].base().clone(), e)
            };
            match p.node() {
                Node::Num(_) => coefficient.times(&p),
                Node::Mul(inner) => {
                    // A power that split (surds: 12^(1/2) = 2*3^(1/2)).
                    rebased = true;
                    for f in inner {
                        match f.node() {
                            Node::Num(_) => coefficient.times(f),
                            _ => out.push(f.clone()),
                        }
                    }
                }
                _ => {
                    rebased |= p.base() != pairs[i].base();
                    out.push(p);
                }
            }
            i = j;
        }
        if coefficient.is_exact_zero() {
            return Expr::int(0);
        }
        out.sort_by(|a, b| a.cmp_canonical(b));
        // Factors that split could repeat a base (anywhere in the order:
        // sin(x)^-2 and sin(x) need not be neighbours); merge once more.
        let repeats = rebased && {
            let mut bases: Vec<&Expr> = out.iter().map(Expr::base).collect();
            bases.sort_by(|a, b| a.cmp_canonical(b));
            bases.windows(2).any(|w| w[0] == w[1])
        };
        if repeats {
            let mut again = out;
            again.push(coefficient.into_expr());
            return Expr::mul(again);
        }
        if out.is_empty() {
            return coefficient.into_expr();
        }
        // A number times a product with a sum in it goes into the (first)
        // sum: `-(y - x)` is `x - y` and `-3*(a + b)/c` is `(-3*a - 3*b)/c`,
        // so a product holding a sum never has a separate coefficient and
        // the form is unique.
        let exact_one = coefficient.is_exact_one();
        if !exact_one {
            if let Some(k) = out.iter().position(|f| matches!(f.node(), Node::Add(_))) {
                if let Node::Add(terms) = out[k].node() {
                    let c = coefficient.into_expr();
                    let spread = Expr::add(terms.iter().map(|t| c.times(t)).collect());
                    out[k] = spread;
                    return if out.len() == 1 {
                        out.pop().unwrap_or_else(|| Expr::int(0))
                    } else {
                        Expr::mul(out)
                    };
                }
            }
        }
        if exact_one && out.len() == 1 {
            return out.pop().unwrap_or_else(|| Expr::int(1));
        }
        if !exact_one {
            out.insert(0, coefficient.into_expr());
        }
        Expr::make(Node::Mul(out))
    }

    /// A canonical power.
    pub fn pow(base: Expr, exponent: Expr) -> Expr {
        if exponent.is_int(0) {
            return Expr::int(1);
        }
        if exponent.is_int(1) {
            return base;
        }
        if base.is_int(1) {
            return Expr::int(1);
        }
        if let (Node::Num(b), Node::Num(e)) = (base.node(), exponent.node()) {
            if let Some(n) = e.as_i64() {
                if let Some(v) = b.powi(n) {
                    return Expr::num(v);
                }
            } else if let (Some(br), Some(er)) = (b.as_rational(), e.as_rational()) {
                // 0^(p/q) = 0 for p/q > 0 (`sqrt(0)`; `rational_power`
                // leaves zero alone).
                if br.is_zero() && er.is_positive() {
                    return Expr::int(0);
                }
                if let Some(e) = rational_power(br, er) {
                    return e;
                }
            } else if !b.is_exact() || !e.is_exact() {
                return Expr::num(Number::float(b.to_f64().powf(e.to_f64())));
            }
        }
        let integer_exponent = exponent.as_number().and_then(Number::as_i64);
        match base.node() {
            // (b^a)^r = b^(a*r) for a positive number b: sqrt(sqrt(2)) =
            // 2^(1/4).
            Node::Pow(b, a)
                if b.as_number()
                    .is_some_and(|n| n.is_exact() && !n.is_negative() && !n.is_zero())
                    && a.as_number().is_some_and(Number::is_exact)
                    && exponent.as_number().is_some_and(Number::is_exact) =>
            {
                if let (Some(a), Some(r)) = (
                    a.as_number().and_then(Number::as_rational),
                    exponent.as_number().and_then(Number::as_rational),
                ) {
                    return Expr::pow(b.clone(), Expr::num(Number::Rational(a * r)));
                }
            }
            // (x^(2k))^r = abs(x)^(2k*r) when 2k*r is an integer (symbols
            // are real): sqrt(x^2) = abs(x).
            Node::Pow(b, a) if integer_exponent.is_none() => {
                if let (Some(k), Some(r)) = (
                    a.as_number().and_then(Number::as_i64),
                    exponent.as_number().and_then(Number::as_rational),
                ) {
                    let product = r * BigRational::from_integer(BigInt::from(k));
                    if k % 2 == 0 && product.is_integer() {
                        let abs = Expr::call(Func::Abs, vec![b.clone()]);
                        return Expr::pow(abs, Expr::num(Number::Rational(product)));
                    }
                }
            }
            // A sum to an integer power leads with a positive term:
            // (y - x)^2 = (x - y)^2 and 1/(-a - 1) = -1/(a + 1).
            Node::Add(terms) if integer_exponent.is_some() => {
                // The lead is chosen by the terms without their coefficients,
                // an order that negation does not change.
                let lead = terms
                    .iter()
                    .filter(|t| t.as_number().is_none())
                    .map(Expr::split_coefficient)
                    .min_by(|a, b| a.1.cmp_canonical(&b.1));
                if lead.is_some_and(|(c, _)| c.is_negative()) {
                    let n = integer_exponent.unwrap_or(1);
                    let flipped = Expr::pow(base.negate(), exponent.clone());
                    return if n % 2 == 0 {
                        flipped
                    } else {
                        flipped.negate()
                    };
                }
            }
            // (x^a)^n = x^(a*n) for integer n.
            Node::Pow(b, a) if exponent.as_number().and_then(Number::as_i64).is_some() => {
                return Expr::pow(b.clone(), a.times(&exponent));
            }
            // (a*b)^n = a^n * b^n for integer n.
            Node::Mul(f) if exponent.as_number().and_then(Number::as_i64).is_some() => {
                return Expr::mul(
                    f.iter()
                        .map(|x| Expr::pow(x.clone(), exponent.clone()))
                        .collect(),
                );
            }
            Node::Const(Constant::I) => {
                if let Some(n) = exponent.as_number().and_then(Number::as_i64) {
                    return match n.rem_euclid(4) {
                        0 => Expr::int(1),
                        1 => base,
                        2 => Expr::int(-1),
                        _ => Expr::constant(Constant::I).negate(),
                    };
                }
            }
            _ => {}
        }
        Expr::make(Node::Pow(base, exponent))
    }

    /// A function call, with exact values at exact points folded
    /// (`sin(0)`, `cos(pi)`, `exp(0)`, `log(1)`, `exp(log(x))`).
    pub fn call(f: Func, args: Vec<Expr>) -> Expr {
        if let [x] = args.as_slice() {
            if let Some(v) = exact_value(f, x) {
                return v;
            }
            // A function of a decimal is a decimal, as in SymPy and
            // MATLAB's vpa: exp(0.0) = 1.0. Left as a call, a condition at
            // t = 0 on an answer with decimal roots kept exp(0.0) and
            // cos(0.0)^2 in every constant, and the verification of a
            // 14th-order equation took seconds (found by the dsolve fuzzer).
            if let Node::Num(n) = x.node() {
                if !n.is_exact() {
                    let call = Expr::make(Node::Call(f, args.clone()));
                    match call.eval_f64(&|_| None) {
                        Some(v) if v.is_finite() => return Expr::num(Number::float(v)),
                        _ => return call,
                    }
                }
            }
            // Parity: an argument that leads with a minus sign comes out
            // (cos(-t) = cos(t), sin(-t) = -sin(t)), so each pair has one form.
            if x.leads_negative() {
                let even = matches!(f, Func::Cos | Func::Cosh | Func::Abs);
                let odd = matches!(
                    f,
                    Func::Sin
                        | Func::Tan
                        | Func::Sinh
                        | Func::Tanh
                        | Func::Asin
                        | Func::Atan
                        | Func::Sign
                );
                if even || odd {
                    let inner = Expr::call(f, vec![x.negate()]);
                    return if even { inner } else { inner.negate() };
                }
            }
        }
        Expr::make(Node::Call(f, args))
    }

    /// Whether the expression reads with a leading minus: a negative
    /// number, a product with a negative coefficient, or a sum whose lead
    /// term (by the coefficient-free order, which negation keeps) is one.
    pub fn leads_negative(&self) -> bool {
        match self.node() {
            Node::Num(n) => n.is_negative(),
            Node::Mul(_) => self.split_coefficient().0.is_negative(),
            Node::Add(terms) => terms
                .iter()
                .filter(|t| t.as_number().is_none())
                .map(Expr::split_coefficient)
                .min_by(|a, b| a.1.cmp_canonical(&b.1))
                .is_some_and(|(c, _)| c.is_negative()),
            _ => false,
        }
    }

    /// The total order of canonical forms: numbers, constants, symbols,
    /// powers and products by their bases, sums, calls.
    pub fn cmp_canonical(&self, other: &Expr) -> Ordering {
        match (self.node(), other.node()) {
            (Node::Num(a), Node::Num(b)) => a.cmp_canonical(b),
            (Node::Const(a), Node::Const(b)) => a.cmp(b),
            (Node::Sym(a), Node::Sym(b)) => a.cmp(b),
            // A power sorts with its base, then by exponent.
            (Node::Pow(..), _) | (_, Node::Pow(..))
                if matches!(self.node(), Node::Sym(_) | Node::Pow(..))
                    && matches!(other.node(), Node::Sym(_) | Node::Pow(..)) =>
            {
                let one = Expr::int(1);
                let (ba, ea) = self.power_parts(&one);
                let (bb, eb) = other.power_parts(&one);
                ba.cmp_canonical(bb).then_with(|| ea.cmp_canonical(eb))
            }
            (Node::Add(a), Node::Add(b)) | (Node::Mul(a), Node::Mul(b)) => cmp_lists(a, b),
            (Node::Call(f, a), Node::Call(g, b)) => f.cmp(g).then_with(|| cmp_lists(a, b)),
            (Node::Fun(f, m, a), Node::Fun(g, n, b)) => f
                .cmp(g)
                .then_with(|| m.cmp(n))
                .then_with(|| a.cmp_canonical(b)),
            (a, b) => rank(a).cmp(&rank(b)),
        }
    }
}

/// `a*b` at once when the general rules have nothing to do: an exact
/// number other than 0 and 1 times a factor that is neither a number, a
/// product nor a sum, or two factors that are none of these nor powers
/// of numbers, with different bases. The result is what [`Expr::mul`]'s
/// rules build (the coefficient first, then the factors in canonical
/// order); most products the solvers build are of this kind, and the
/// rules' vectors and sorts cost more than the product itself.
fn simple_product(a: &Expr, b: &Expr) -> Option<Expr> {
    let plain = |f: &Expr| match f.node() {
        Node::Num(_) | Node::Mul(_) | Node::Add(_) => false,
        Node::Pow(base, _) => base.as_number().is_none(),
        _ => true,
    };
    let coefficient = |n: &Number| n.is_exact() && !n.is_zero() && !n.is_one();
    // A number times one power of a number (a surd, `0^(-1)`) is also
    // left as it is: there is no second one to merge it with.
    let single = |f: &Expr| !matches!(f.node(), Node::Num(_) | Node::Mul(_) | Node::Add(_));
    let pair = match (a.as_number(), b.as_number()) {
        (Some(n), None) if coefficient(n) && single(b) => vec![a.clone(), b.clone()],
        (None, Some(n)) if coefficient(n) && single(a) => vec![b.clone(), a.clone()],
        (None, None) if plain(a) && plain(b) && a.base() != b.base() => match a.cmp_canonical(b) {
            Ordering::Greater => vec![b.clone(), a.clone()],
            _ => vec![a.clone(), b.clone()],
        },
        _ => return None,
    };
    Some(Expr::make(Node::Mul(pair)))
}

/// `a + b` at once when the general rules have nothing to do: a number
/// other than 0 and a term, or two terms that are not like terms, where
/// no term is a number, a sum, or a product holding a sum (whose
/// coefficient would be spread into it). The result is what
/// [`Expr::add`]'s rules build: the terms as they are, in canonical order.
fn simple_sum(a: &Expr, b: &Expr) -> Option<Expr> {
    let term = |t: &Expr| {
        !matches!(t.node(), Node::Num(_) | Node::Add(_)) && !t.coefficient_view().1.holds_sum()
    };
    let ordered = |x: &Expr, y: &Expr| match x.cmp_canonical(y) {
        Ordering::Greater => vec![y.clone(), x.clone()],
        _ => vec![x.clone(), y.clone()],
    };
    let pair = match (a.as_number(), b.as_number()) {
        (Some(n), None) if !n.is_zero() && term(b) => ordered(a, b),
        (None, Some(n)) if !n.is_zero() && term(a) => ordered(a, b),
        (None, None) if term(a) && term(b) => {
            if a.coefficient_view().1 == b.coefficient_view().1 {
                return None;
            }
            ordered(a, b)
        }
        _ => return None,
    };
    Some(Expr::make(Node::Add(pair)))
}

/// A surd's exact base and exponent: a power of an exact number to an
/// exact exponent that is not an integer (`sqrt(3)`, `2^(1/3)`).
fn surd_parts(f: &Expr) -> Option<(&Number, &Number)> {
    let Node::Pow(b, e) = f.node() else {
        return None;
    };
    match (b.as_number(), e.as_number()) {
        (Some(bn), Some(en)) if bn.is_exact() && en.is_exact() && en.as_i64().is_none() => {
            Some((bn, en))
        }
        _ => None,
    }
}

/// The order of node kinds in `cmp_canonical`.
fn rank(n: &Node) -> u8 {
    match n {
        Node::Num(_) => 0,
        Node::Const(_) => 1,
        Node::Sym(_) => 2,
        Node::Pow(..) => 2,
        Node::Mul(_) => 3,
        Node::Add(_) => 4,
        Node::Call(..) => 5,
        Node::Fun(..) => 6,
    }
}

fn cmp_lists(a: &[Expr], b: &[Expr]) -> Ordering {
    for (x, y) in a.iter().zip(b) {
        let o = x.cmp_canonical(y);
        if o != Ordering::Equal {
            return o;
        }
    }
    a.len().cmp(&b.len())
}

/// `b^(p/q)` for rationals, as `c * n^(1/q)` with `c` rational and `n` an
/// integer free of q-th powers (`12^(1/2)` → `2*3^(1/2)`, `3^(-1/2)` →
/// `3^(1/2)/3`, `2^(3/2)` → `2*2^(1/2)`, `4^(1/2)` → `2`); `None` for
/// large roots or huge numbers. A negative base with a half-integer
/// exponent takes the principal branch: `(-b)^(p/2) = i^p * b^(p/2)`
/// (`sqrt(-4)` → `2*i`).
fn rational_power(b: &BigRational, e: &BigRational) -> Option<Expr> {
    if b.is_negative() && e.denom() == &BigInt::from(2) {
        let p = e.numer().to_i64()?;
        let positive = rational_power(&-b, e)?;
        return Some(Expr::pow(Expr::constant(Constant::I), Expr::int(p)).times(&positive));
    }
    if b.is_negative() || b.is_zero() || e.denom() > &BigInt::from(12) {
        return None;
    }
    let q = e.denom().to_i64()?;
    let p = e.numer().to_i64()?;
    let whole = p.div_euclid(q);
    let r = p.rem_euclid(q); // 0 < r < q
    let coefficient = Number::Rational(b.clone()).powi(whole)?;
    // Square roots of small rationals (the surds of every numeric ODE): the
    // same steps in machine words. Below 10^8 no square of a prime past
    // the trial division's 10 000 can remain under the root, so the
    // perfect-power reduction below has nothing to do.
    if q == 2 {
        if let (Some(bn), Some(bd)) = (b.numer().to_u64(), b.denom().to_u64()) {
            if let Some(n) = bn.checked_mul(bd).filter(|n| *n < 100_000_000) {
                // m = b, and n = m's numerator times its denominator.
                let (outside, inside) = extract_root_u64(n, 2, 2);
                let c = coefficient.mul(&Number::frac(outside as i64, bd as i64));
                if inside == 1 {
                    return Some(Expr::num(c));
                }
                let surd = Expr::make(Node::Pow(Expr::int(inside as i64), Expr::frac(1, 2)));
                return Some(Expr::with_coefficient(c, &surd));
            }
        }
    }
    let m = Number::Rational(b.clone()).powi(r)?;
    let m = m.as_rational()?.clone();
    // m^(1/q) = (n * d^(q-1))^(1/q) / d for m = n/d.
    let n = m.numer() * num_traits::pow::Pow::pow(m.denom(), (q - 1) as u32);
    let (outside, mut inside) = extract_root(&n, q as u32)?;
    let c = coefficient.mul(&Number::Rational(BigRational::new(
        outside,
        m.denom().clone(),
    )));
    if inside.is_one() {
        return Some(Expr::num(c));
    }
    // A perfect d-th power under a q-th root with d | q: 4^(1/4) = 2^(1/2),
    // one form for one number.
    let mut q = q;
    let mut d = q;
    while d > 1 {
        if q % d == 0 {
            let r = num_integer::Roots::nth_root(&inside, d as u32);
            if num_traits::pow::Pow::pow(&r, d as u32) == inside {
                inside = r;
                q /= d;
                d = q;
                continue;
            }
        }
        d -= 1;
    }
    let surd = Expr::make(Node::Pow(
        Expr::num(Number::Rational(BigRational::from_integer(inside))),
        Expr::frac(1, q),
    ));
    Some(Expr::with_coefficient(c, &surd))
}

/// `n = outside^q * inside` with `inside` free of q-th powers of primes up
/// to 10 000 (`None` for numbers too large to factor that way).
pub(crate) fn extract_root(n: &BigInt, q: u32) -> Option<(BigInt, BigInt)> {
    if n.bits() > 200 {
        // Too large to factor, but a perfect power is still seen:
        // sqrt(10^100) is 10^50.
        return exact_root(n, q).map(|r| (r, BigInt::one()));
    }
    // Machine integers: the same trial division without allocating.
    if let Some(m) = n.to_u64() {
        let (outside, inside) = extract_root_u64(m, q, 2);
        return Some((BigInt::from(outside), BigInt::from(inside)));
    }
    let mut inside = n.clone();
    let mut outside = BigInt::one();
    for p in 2..=TRIAL_PRIMES_UP_TO {
        // A remainder by a machine word first: p^q can divide only if p
        // does (composite p never do, their primes' powers are gone), and
        // the word remainder is far cheaper than p^q's (a 200-bit number
        // took 10-20 ms per root, found by the grade fuzzer).
        if !(&inside % p).is_zero() {
            continue;
        }
        let pq = num_traits::pow::Pow::pow(BigInt::from(p), q);
        while (&inside % &pq).is_zero() {
            inside /= &pq;
            outside *= p;
        }
        if let Some(m) = inside.to_u64() {
            let (more, rest) = extract_root_u64(m, q, p + 1);
            return Some((outside * more, BigInt::from(rest)));
        }
    }
    Some((outside, inside))
}

/// `n^(1/q)` when `n` is a perfect `q`-th power, for `n` up to the
/// exponent limit's size (Newton's integer root, then one check).
fn exact_root(n: &BigInt, q: u32) -> Option<BigInt> {
    const MOST_BITS: u64 = 100_000;
    if q == 0 || n.bits() > MOST_BITS || (n.is_negative() && q.is_multiple_of(2)) {
        return None;
    }
    let r = num_integer::Roots::nth_root(n, q);
    (num_traits::pow::Pow::pow(&r, q) == *n).then_some(r)
}

/// The trial division's bound: primes up to it are taken out of a root.
const TRIAL_PRIMES_UP_TO: u64 = 10_000;

/// `extract_root` on a machine word, trying divisors from `from` on.
fn extract_root_u64(m: u64, q: u32, from: u64) -> (u64, u64) {
    let (mut inside, mut outside) = (m, 1u64);
    let mut p = from;
    while p <= TRIAL_PRIMES_UP_TO && p.saturating_mul(p) <= inside {
        if inside % p != 0 {
            p += 1;
            continue;
        }
        if let Some(pq) = p.checked_pow(q) {
            while inside % pq == 0 {
                inside /= pq;
                outside *= p;
            }
        }
        p += 1;
    }
    (outside, inside)
}

/// Whether some node of `e` is an exact zero to a negative power (a
/// division by zero the constructors left for `check` to report).
/// Iterative: `e` may be as deep as the depth limit allows.
fn divides_by_zero(e: &Expr) -> bool {
    let mut pending = vec![e];
    while let Some(e) = pending.pop() {
        if e.is_zero_to_negative_power() {
            return true;
        }
        pending.extend(e.operands());
    }
    false
}

/// Exact values of functions at exact points.
fn exact_value(f: Func, x: &Expr) -> Option<Expr> {
    let pi = Expr::constant(Constant::Pi);
    let zero = x.is_int(0);
    match f {
        Func::Sin | Func::Tan | Func::Sinh | Func::Tanh | Func::Asin | Func::Atan if zero => {
            Some(Expr::int(0))
        }
        Func::Cos | Func::Exp | Func::Cosh if zero => Some(Expr::int(1)),
        Func::Log if x.is_int(1) => Some(Expr::int(0)),
        Func::Exp => match x.node() {
            Node::Call(Func::Log, a) if a.len() == 1 => Some(a[0].clone()),
            _ => None,
        },
        Func::Log => match x.node() {
            Node::Call(Func::Exp, a) if a.len() == 1 => Some(a[0].clone()),
            Node::Const(Constant::E) => Some(Expr::int(1)),
            _ => None,
        },
        Func::Sin | Func::Cos => {
            // x = (p/q)*pi with small q: the values every textbook lists.
            let (c, rest) = x.split_coefficient();
            if rest != pi {
                return None;
            }
            let r = c.as_rational()?;
            let q = r.denom().to_i64()?;
            let p = r.numer().mod_floor(&(2 * r.denom())).to_i64()?;
            let (num, den) = (p, q); // angle = num/den * pi in [0, 2pi)
            let sixths = if 6 % den == 0 {
                Some(num * (6 / den))
            } else {
                None
            };
            let quarters = if 4 % den == 0 {
                Some(num * (4 / den))
            } else {
                None
            };
            // cos(x) = sin(x + pi/2): three sixths, or two quarters, on.
            match f {
                Func::Sin => sixths
                    .and_then(sin_sixths)
                    .or_else(|| quarters.and_then(sin_quarters)),
                _ => sixths
                    .and_then(|k| sin_sixths((k + 3).rem_euclid(12)))
                    .or_else(|| quarters.and_then(|k| sin_quarters((k + 2).rem_euclid(8)))),
            }
        }
        Func::Abs => match x.node() {
            Node::Num(n) if n.is_exact() => {
                Some(Expr::num(if n.is_negative() { n.neg() } else { n.clone() }))
            }
            // A constant of known sign from its structure alone (no
            // floating point): abs(pi) = pi, abs(-2*sqrt(3)) = 2*sqrt(3).
            // Left alone, abs(pi)/abs(pi) would print a form that reads
            // back cancelled (found by the algebra fuzzer).
            _ if x.is_constant() => match super::assume::Assumptions::new().sign_of(x) {
                super::assume::Sign::Positive | super::assume::Sign::Nonnegative => Some(x.clone()),
                super::assume::Sign::Negative | super::assume::Sign::Nonpositive => {
                    Some(Expr::int(-1).times(x))
                }
                _ => None,
            },
            _ => None,
        },
        _ => None,
    }
}

use num_integer::Integer;

/// sin(k*pi/6) for k in 0..12.
fn sin_sixths(k: i64) -> Option<Expr> {
    let half = Expr::frac(1, 2);
    let root3 = Expr::pow(Expr::int(3), Expr::frac(1, 2)).times(&half);
    Some(match k.rem_euclid(12) {
        0 | 6 => Expr::int(0),
        1 | 5 => half,
        2 | 4 => root3,
        3 => Expr::int(1),
        7 | 11 => half.negate(),
        8 | 10 => root3.negate(),
        9 => Expr::int(-1),
        _ => return None,
    })
}

/// sin(k*pi/4) for k in 0..8.
fn sin_quarters(k: i64) -> Option<Expr> {
    let r = Expr::pow(Expr::int(2), Expr::frac(1, 2)).times(&Expr::frac(1, 2));
    Some(match k.rem_euclid(8) {
        0 | 4 => Expr::int(0),
        1 | 3 => r,
        2 => Expr::int(1),
        5 | 7 => r.negate(),
        6 => Expr::int(-1),
        _ => return None,
    })
}

impl Expr {
    /// The value at a point (symbols looked up by `lookup`), as `f64`.
    pub fn eval_f64(&self, lookup: &dyn Fn(&str) -> Option<f64>) -> Option<f64> {
        Some(match self.node() {
            Node::Num(n) => n.to_f64(),
            Node::Const(Constant::Pi) => std::f64::consts::PI,
            Node::Const(Constant::E) => std::f64::consts::E,
            Node::Const(Constant::I) | Node::Fun(..) => return None,
            Node::Sym(s) => lookup(s)?,
            Node::Add(t) => t.iter().map(|x| x.eval_f64(lookup)).sum::<Option<f64>>()?,
            Node::Mul(f) => f
                .iter()
                .map(|x| x.eval_f64(lookup))
                .product::<Option<f64>>()?,
            Node::Pow(b, e) => b.eval_f64(lookup)?.powf(e.eval_f64(lookup)?),
            // dirac(n, x): zero away from x = 0.
            Node::Call(Func::Dirac, a) if a.len() == 2 => {
                let x = a[1].eval_f64(lookup)?;
                if x == 0.0 {
                    f64::NAN
                } else {
                    0.0
                }
            }
            Node::Call(f, a) => {
                let x = a.first()?.eval_f64(lookup)?;
                match f {
                    Func::Sin => x.sin(),
                    Func::Cos => x.cos(),
                    Func::Tan => x.tan(),
                    Func::Exp => x.exp(),
                    Func::Log => x.ln(),
                    Func::Abs => x.abs(),
                    Func::Sign => x.signum(),
                    Func::Asin => x.asin(),
                    Func::Acos => x.acos(),
                    Func::Atan => x.atan(),
                    Func::Sinh => x.sinh(),
                    Func::Cosh => x.cosh(),
                    Func::Tanh => x.tanh(),
                    Func::Heaviside => {
                        if x > 0.0 {
                            1.0
                        } else if x < 0.0 {
                            0.0
                        } else {
                            0.5
                        }
                    }
                    Func::Dirac => {
                        if x == 0.0 {
                            f64::INFINITY
                        } else {
                            0.0
                        }
                    }
                }
            }
        })
    }
}

impl Expr {
    /// The operands of this node, in order (empty for leaves).
    pub fn children(&self) -> Vec<Expr> {
        match self.node() {
            Node::Num(_) | Node::Const(_) | Node::Sym(_) => Vec::new(),
            Node::Add(v) | Node::Mul(v) | Node::Call(_, v) => v.clone(),
            Node::Pow(b, e) => vec![b.clone(), e.clone()],
            Node::Fun(_, _, a) => vec![a.clone()],
        }
    }

    /// The operands of this node, in order, without collecting them.
    pub fn operands(&self) -> impl Iterator<Item = &Expr> {
        let (first, second): (&[Expr], Option<&Expr>) = match self.node() {
            Node::Num(_) | Node::Const(_) | Node::Sym(_) => (&[], None),
            Node::Add(v) | Node::Mul(v) | Node::Call(_, v) => (v, None),
            Node::Pow(b, e) => (std::slice::from_ref(b), Some(e)),
            Node::Fun(_, _, a) => (std::slice::from_ref(a), None),
        };
        first.iter().chain(second)
    }

    /// Whether both are the very same node (not merely equal ones).
    pub fn same(&self, other: &Expr) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }

    /// Whether this is a leaf (a number, constant or symbol).
    pub fn is_leaf(&self) -> bool {
        matches!(self.node(), Node::Num(_) | Node::Const(_) | Node::Sym(_))
    }

    /// The same kind of node over new operands, through the canonical
    /// constructors (the one rebuild every traversal uses).
    pub fn with_children(&self, mut children: Vec<Expr>) -> Expr {
        match self.node() {
            Node::Num(_) | Node::Const(_) | Node::Sym(_) => self.clone(),
            Node::Add(_) => Expr::add(children),
            Node::Mul(_) => Expr::mul(children),
            Node::Pow(..) => {
                let e = children.pop().unwrap_or_else(|| Expr::int(1));
                let b = children.pop().unwrap_or_else(|| Expr::int(1));
                Expr::pow(b, e)
            }
            Node::Call(f, _) => Expr::call(*f, children),
            Node::Fun(name, order, _) => {
                let a = children.pop().unwrap_or_else(|| Expr::int(0));
                Expr::fun(name, *order, a)
            }
        }
    }

    /// Rebuild bottom-up, replacing each node by `f` of it (children first).
    pub fn map_bottom_up(&self, f: &mut dyn FnMut(Expr) -> Expr) -> Expr {
        let children = self.children();
        let rebuilt = if children.is_empty() {
            self.clone()
        } else {
            let new: Vec<Expr> = children.iter().map(|c| c.map_bottom_up(f)).collect();
            if new == children {
                self.clone()
            } else {
                self.with_children(new)
            }
        };
        f(rebuilt)
    }

    /// Whether the symbol `name` does not occur (nor an unknown function
    /// of that name).
    pub fn free_of(&self, name: &str) -> bool {
        match self.node() {
            Node::Sym(s) => &**s != name,
            Node::Fun(f, _, a) => &**f != name && a.free_of(name),
            _ => self.operands().all(|c| c.free_of(name)),
        }
    }

    /// The symbols that occur, sorted and without repeats.
    pub fn symbols(&self) -> Vec<Rc<str>> {
        fn walk(e: &Expr, out: &mut Vec<Rc<str>>) {
            match e.node() {
                Node::Sym(s) => out.push(s.clone()),
                _ => e.operands().for_each(|c| walk(c, out)),
            }
        }
        let mut out = Vec::new();
        walk(self, &mut out);
        out.sort();
        out.dedup();
        out
    }

    /// Whether no symbol or unknown function occurs (a number, possibly
    /// with surds, `pi`, `i` and functions of those).
    pub fn is_constant(&self) -> bool {
        match self.node() {
            Node::Sym(_) | Node::Fun(..) => false,
            _ => self.operands().all(Expr::is_constant),
        }
    }

    /// The symbol's name, if this is one.
    pub fn as_symbol(&self) -> Option<&str> {
        match self.node() {
            Node::Sym(s) => Some(s),
            _ => None,
        }
    }

    /// Whether an exact or inexact zero.
    pub fn is_zero(&self) -> bool {
        self.as_number().is_some_and(Number::is_zero)
    }

    /// Number of nodes (the size budgets and "shorter form" choices use it).
    pub fn size(&self) -> usize {
        1 + self.operands().map(Expr::size).sum::<usize>()
    }

    /// Whether the tree has at most `limit` nodes, counting no further
    /// than that (shared subtrees count every time they appear, as they
    /// would when printed).
    pub fn size_within(&self, limit: usize) -> bool {
        fn count(e: &Expr, left: &mut usize) -> bool {
            if *left == 0 {
                return false;
            }
            *left -= 1;
            e.operands().all(|c| count(c, left))
        }
        let mut left = limit;
        count(self, &mut left)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Expressions of every kind the shortcuts look at: numbers (exact,
    /// zero, one, a float), symbols, constants, surds, an undefined
    /// `0^(-1)`, powers, calls, products with and without a sum in them,
    /// and sums.
    fn pool() -> Vec<Expr> {
        let x = Expr::sym("x");
        let y = Expr::sym("y");
        let sqrt = |n: i64| Expr::pow(Expr::int(n), Expr::frac(1, 2));
        let atoms = vec![
            Expr::int(0),
            Expr::int(1),
            Expr::int(-1),
            Expr::int(3),
            Expr::frac(-5, 2),
            Expr::num(Number::float(0.5)),
            Expr::num(Number::float(0.0)),
            x.clone(),
            y.clone(),
            Expr::constant(Constant::Pi),
            Expr::constant(Constant::I),
            sqrt(2),
            sqrt(3),
            sqrt(6),
            Expr::make(Node::Pow(Expr::int(0), Expr::int(-1))),
            Expr::pow(x.clone(), Expr::int(2)),
            Expr::pow(x.clone(), Expr::int(-1)),
            Expr::pow(y.clone(), Expr::frac(1, 2)),
            Expr::call(Func::Sin, vec![x.clone()]),
            Expr::call(Func::Exp, vec![x.clone()]),
            Expr::pow(Expr::call(Func::Sin, vec![x.clone()]), Expr::int(-2)),
        ];
        let mut all = atoms.clone();
        for a in &atoms {
            for b in [&x, &y, &atoms[3], &atoms[11]] {
                all.push(Expr::mul_by_rules(vec![a.clone(), b.clone()]));
                all.push(Expr::add_by_rules(vec![a.clone(), b.clone()]));
            }
        }
        let sum = Expr::add_by_rules(vec![x.clone(), Expr::int(1)]);
        all.push(Expr::mul_by_rules(vec![y.clone(), sum.clone()]));
        all.push(Expr::mul_by_rules(vec![sum.clone(), sum]));
        all
    }

    /// `cmp_canonical` is a total order (sorting panics on one that is
    /// not): antisymmetric and transitive on every triple of the pool,
    /// with NaN, infinities, huge exact numbers that are one float, and
    /// powers next to symbols and calls added.
    #[test]
    fn the_canonical_order_is_a_total_order() {
        let huge = |digits: &str| {
            // m·10^k beyond a float's range, as `72e707` is typed.
            let (m, k) = digits.split_once('e').unwrap_or((digits, "0"));
            let m = Number::from_literal(m.trim_start_matches('-')).expect("digits");
            let sign = if digits.starts_with('-') { -1 } else { 1 };
            let ten = Number::int(10)
                .powi(k.parse().expect("exponent"))
                .expect("a power");
            Expr::num(m.mul(&ten).mul(&Number::int(sign)))
        };
        let mut pool = pool();
        pool.extend([
            Expr::num(Number::float(f64::NAN)),
            Expr::num(Number::float(f64::INFINITY)),
            Expr::num(Number::float(f64::NEG_INFINITY)),
            Expr::num(Number::float(2.0)),
            Expr::num(Number::float(1.0)),
            huge("72e707"),
            huge("73e707"),
            huge("-72e707"),
            huge("100000000000000000000000000000001"),
            huge("100000000000000000000000000000002"),
            Expr::pow(Expr::sym("z"), Expr::int(3)),
            Expr::pow(Expr::call(Func::Cos, vec![Expr::sym("x")]), Expr::int(2)),
            Expr::pow(Expr::constant(Constant::Pi), Expr::int(2)),
            Expr::call(Func::Cos, vec![Expr::sym("x")]),
            Expr::fun("f", 1, Expr::sym("t")),
            Expr::pow(Expr::fun("f", 0, Expr::sym("t")), Expr::int(2)),
        ]);
        let order: Vec<Vec<Ordering>> = pool
            .iter()
            .map(|a| pool.iter().map(|b| a.cmp_canonical(b)).collect())
            .collect();
        let n = pool.len();
        for i in 0..n {
            for j in 0..n {
                assert_eq!(
                    order[i][j],
                    order[j][i].reverse(),
                    "{:?} vs {:?}",
                    pool[i],
                    pool[j]
                );
                if order[i][j] == Ordering::Greater {
                    continue;
                }
                for k in 0..n {
                    if order[j][k] != Ordering::Greater {
                        assert_ne!(
                            order[i][k],
                            Ordering::Greater,
                            "{:?} <= {:?} <= {:?}",
                            pool[i],
                            pool[j],
                            pool[k]
                        );
                    }
                }
            }
        }
    }

    /// The shortcuts for pairs give exactly what the rules give, on every
    /// pair of the pool in both orders.
    #[test]
    fn the_pair_shortcuts_agree_with_the_rules() {
        let pool = pool();
        let mut taken = (0, 0);
        for a in &pool {
            for b in &pool {
                let rules = Expr::mul_by_rules(vec![a.clone(), b.clone()]);
                if let Some(quick) = simple_product(a, b) {
                    assert_eq!(quick, rules, "{a:?} * {b:?}");
                    taken.0 += 1;
                }
                let rules = Expr::add_by_rules(vec![a.clone(), b.clone()]);
                if let Some(quick) = simple_sum(a, b) {
                    assert_eq!(quick, rules, "{a:?} + {b:?}");
                    taken.1 += 1;
                }
            }
        }
        // Both shortcuts were taken often enough for this to mean
        // something.
        assert!(taken.0 > 1000 && taken.1 > 1000, "{taken:?}");
    }
}
