//! Interpreter speed on the seeds' Euler loop (issue 2's target).
//!
//! `cargo bench --bench interpreter` — reports the time of 10^6 iterations of
//! `Y(i)=Y(i-1)+h*(T(i-1)+Y(i-1)); T(i)=T(i-1)+h;` (h = 1e-6), parsing and
//! compiling included.

use criterion::{criterion_group, criterion_main, Criterion};
use odelab::diag::Report;
use odelab::lang::Interp;

const EULER: &str = "h = 1e-6;\nn = 1/h;\nT(1) = 0;\nY(1) = 6;\nfor i = 2:n\n  Y(i) = Y(i-1) + h*(T(i-1) + Y(i-1));\n  T(i) = T(i-1) + h;\nend\n";

fn euler_loop(c: &mut Criterion) {
    let mut group = c.benchmark_group("interpreter");
    group.sample_size(10);
    group.bench_function("euler_loop_1e6", |b| {
        b.iter(|| {
            let mut interp = Interp::new(Box::new(std::io::sink()));
            odelab::session::run_source(&mut interp, EULER).map_err(|e| e.message())
        })
    });
    group.finish();
}

criterion_group!(benches, euler_loop);
criterion_main!(benches);
