//! The simplifier's rewrite rules, one per file by the operator or
//! function they rewrite (as cas-rs's `rules/`), each a `Rule` with a name
//! and a doc line stating its rewrite.
//!
//! Owns: the rule type and the list the driver walks. It must not traverse
//! expressions (the driver does) or record steps (the trace does).

mod exp;
mod sign;
mod surd;
mod trig;

use super::assume::Assumptions;
use super::expr::Expr;

/// One rewrite, tried at a single node.
pub struct Rule {
    /// A short name, shown in explained steps.
    pub name: &'static str,
    /// The rewrite, as a formula.
    pub rewrite: &'static str,
    /// The rewritten node, or `None` when the rule does not apply.
    pub apply: fn(&Expr, &Assumptions) -> Option<Expr>,
}

/// Every rule, in the order the driver tries them.
pub const RULES: &[Rule] = &[
    trig::PYTHAGORAS,
    trig::DOUBLE_ANGLE,
    exp::COMBINE,
    exp::POWER,
    surd::RATIONALISE,
    sign::ABS,
    sign::SIGN,
    sign::SPLIT_ROOT,
    sign::ROOT_CONTENT,
    sign::POWER_OF_POWER,
];
