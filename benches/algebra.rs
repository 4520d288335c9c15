//! Algebra kernel speed (issue 3's targets).
//!
//! `cargo bench --bench algebra` — reports
//! - `seed_answers`: parse + lower + simplify + print of the seeds'
//!   closed-form answers (all eight together);
//! - `cart_pendulum_lagrange`: the partial derivatives of the cart–pendulum
//!   Lagrangian L = T − V in the generalised coordinates and velocities
//!   (x, θ, ẋ, θ̇ as symbols), each expanded and simplified, then printed.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use odelab::cas::{self, Assumptions, Expr};

/// Closed forms from the seeds (and their corrections): free vibration,
/// the three damping regimes of 4x'' + Bx' + 12x = 36 from rest, the growing
/// solution of the negatively damped case, and the resonant limit.
const SEED_ANSWERS: &[&str] = &[
    "3/2*sin(4*t)",
    "-2*cos(4*t)",
    "3 - 3*exp(-t)*(cos(sqrt(2)*t) + sqrt(2)/2*sin(sqrt(2)*t))",
    "-(3 + 3*sqrt(3)*t)*exp(-sqrt(3)*t) + 3",
    "3 + (-15/26*sqrt(13) - 3/2)*exp((sqrt(13)/2 - 5/2)*t) + (15/26*sqrt(13) - 3/2)*exp((-sqrt(13)/2 - 5/2)*t)",
    "sqrt(3)*exp(2*t)*sin(2*sqrt(3)*t)",
    "exp(-t)*(C1*cos(2*t) + C2*sin(2*t))",
    "F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t)",
];

fn lower(text: &str) -> Expr {
    let ast = odelab::syntax::parse_expression_at(text, 0).expect("bench input parses");
    cas::lower(&ast).expect("bench input lowers")
}

fn seed_answers(c: &mut Criterion) {
    let none = Assumptions::new();
    c.bench_function("seed_answers", |b| {
        b.iter(|| {
            SEED_ANSWERS
                .iter()
                .map(|s| cas::to_matlab(&cas::simplify(&lower(black_box(s)), &none)).len())
                .sum::<usize>()
        })
    });
}

fn cart_pendulum(c: &mut Criterion) {
    let none = Assumptions::new();
    let lagrangian = lower(
        "1/2*M*xd^2 + 1/2*m*((xd + l*thd*cos(th))^2 + (l*thd*sin(th))^2) - 1/2*k*x^2 - m*g*l*(1 - cos(th))",
    );
    c.bench_function("cart_pendulum_lagrange", |b| {
        b.iter(|| {
            ["x", "th", "xd", "thd"]
                .iter()
                .map(|q| {
                    let d = cas::differentiate(black_box(&lagrangian), q);
                    let d = cas::expand(&d).unwrap_or(d);
                    cas::to_matlab(&cas::simplify(&d, &none)).len()
                })
                .sum::<usize>()
        })
    });
}

criterion_group!(benches, seed_answers, cart_pendulum);
criterion_main!(benches);
