//! Rules for the exponential.

use super::super::expr::{Expr, Func, Node};
use super::Rule;

/// `exp(a)*exp(b) = exp(a + b)`
pub const COMBINE: Rule = Rule {
    name: "combine exponentials",
    rewrite: "exp(a)*exp(b) = exp(a + b)",
    apply: combine,
};

/// `exp(a)^n = exp(n*a)`
pub const POWER: Rule = Rule {
    name: "power of an exponential",
    rewrite: "exp(a)^n = exp(n*a)",
    apply: power,
};

fn exp_arg(e: &Expr) -> Option<&Expr> {
    match e.node() {
        Node::Call(Func::Exp, a) if a.len() == 1 => Some(&a[0]),
        _ => None,
    }
}

fn combine(e: &Expr, _: &super::Assumptions) -> Option<Expr> {
    let Node::Mul(factors) = e.node() else {
        return None;
    };
    let args: Vec<Expr> = factors.iter().filter_map(exp_arg).cloned().collect();
    if args.len() < 2 {
        return None;
    }
    let mut out: Vec<Expr> = factors
        .iter()
        .filter(|f| exp_arg(f).is_none())
        .cloned()
        .collect();
    out.push(Expr::call(Func::Exp, vec![Expr::add(args)]));
    Some(Expr::mul(out))
}

fn power(e: &Expr, _: &super::Assumptions) -> Option<Expr> {
    let Node::Pow(b, n) = e.node() else {
        return None;
    };
    let a = exp_arg(b)?;
    Some(Expr::call(Func::Exp, vec![n.times(a)]))
}
