//! The result CSV's cost per line: one row of 500 Reals (the closed loop records about 500 outputs)
//! formatted as the writer thread does (`Row::write_line`: zmij, std's text), beside the same
//! values printed with std's `{:?}` (what the writer did before) as the baseline of the same run.
#![allow(clippy::unwrap_used, clippy::indexing_slicing)]

use co_sim_master::output::Row;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use model_description::BaseType;
use std::io::Write;

const COLUMNS: usize = 500;

/// Row-like values: positions (m), velocities (m/s), tensions (N), small angles (rad).
fn values() -> Vec<f64> {
    let mut s: u64 = 0x1234_5678_9abc_def1;
    (0..COLUMNS)
        .map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let scale = [1.0, 20.0, 3.0, 0.01][i % 4];
            (s as f64 / u64::MAX as f64 - 0.5) * scale
        })
        .collect()
}

fn csv_line(c: &mut Criterion) {
    let values = values();
    let kinds = vec![BaseType::Real; COLUMNS];
    let mut row = Row::with_capacity(COLUMNS);
    for x in &values {
        row.push_number(*x);
    }
    let mut line = Vec::with_capacity(26 * (COLUMNS + 1));
    let mut group = c.benchmark_group("csv-line");
    group.throughput(Throughput::Elements(COLUMNS as u64));
    group.bench_function("std {:?} (before)", |b| {
        b.iter(|| {
            line.clear();
            let _ = write!(line, "{:?}", 0.002f64);
            for x in &values {
                let _ = write!(line, ",{x:?}");
            }
            line.push(b'\n');
            line.len()
        })
    });
    group.bench_function("Row::write_line", |b| {
        b.iter(|| {
            row.write_line(&mut line, 0.002, &kinds);
            line.len()
        })
    });
    group.finish();
}

criterion_group!(benches, csv_line);
criterion_main!(benches);
