//! Rules for trigonometric functions.

use super::super::expr::{Expr, Func, Node};
use super::Rule;

/// `c*R*sin(u)^2 + c*R*cos(u)^2 = c*R`
pub const PYTHAGORAS: Rule = Rule {
    name: "Pythagorean identity",
    rewrite: "sin(u)^2 + cos(u)^2 = 1",
    apply: pythagoras,
};

/// `c*sin(u)*cos(u) = c/2*sin(2*u)`
pub const DOUBLE_ANGLE: Rule = Rule {
    name: "double-angle formula",
    rewrite: "2*sin(u)*cos(u) = sin(2*u)",
    apply: double_angle,
};

fn double_angle(e: &Expr, _: &super::Assumptions) -> Option<Expr> {
    let Node::Mul(factors) = e.node() else {
        return None;
    };
    let argument = |f: &Expr, g: Func| match f.node() {
        Node::Call(h, a) if *h == g && a.len() == 1 => Some(a[0].clone()),
        _ => None,
    };
    for (i, f) in factors.iter().enumerate() {
        let Some(u) = argument(f, Func::Sin) else {
            continue;
        };
        let Some(j) = factors
            .iter()
            .position(|g| argument(g, Func::Cos).as_ref() == Some(&u))
        else {
            continue;
        };
        let mut out: Vec<Expr> = factors
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != i && *k != j)
            .map(|(_, x)| x.clone())
            .collect();
        out.push(Expr::frac(1, 2));
        out.push(Expr::call(Func::Sin, vec![Expr::int(2).times(&u)]));
        return Some(Expr::mul(out));
    }
    None
}

fn pythagoras(e: &Expr, _: &super::Assumptions) -> Option<Expr> {
    let Node::Add(terms) = e.node() else {
        return None;
    };
    for (i, t) in terms.iter().enumerate() {
        let Some(u) = squared_call(t, Func::Sin) else {
            continue;
        };
        let sin2 = Expr::pow(Expr::call(Func::Sin, vec![u.clone()]), Expr::int(2));
        let cos2 = Expr::pow(Expr::call(Func::Cos, vec![u]), Expr::int(2));
        let rest = t.divide(&sin2);
        let partner = rest.times(&cos2);
        if let Some(j) = terms.iter().position(|x| *x == partner) {
            let mut out: Vec<Expr> = terms
                .iter()
                .enumerate()
                .filter(|(k, _)| *k != i && *k != j)
                .map(|(_, x)| x.clone())
                .collect();
            out.push(rest);
            return Some(Expr::add(out));
        }
    }
    None
}

/// The argument `u` when `t` has a factor `f(u)^2`.
fn squared_call(t: &Expr, f: Func) -> Option<Expr> {
    let factors = match t.node() {
        Node::Mul(fs) => fs.clone(),
        _ => vec![t.clone()],
    };
    factors.iter().find_map(|x| match x.node() {
        Node::Pow(b, p) if p.is_int(2) => match b.node() {
            Node::Call(g, a) if *g == f && a.len() == 1 => Some(a[0].clone()),
            _ => None,
        },
        _ => None,
    })
}
