//! Criterion benches of the placement methods on seeded random coverage instances shaped like
//! LO sets (long runs of items), so they need no map: merging into elements, lazy greedy with
//! its bound, branch and bound for two sensors, and a minimum cover with its dual bound and its
//! proof by branch and bound.

use criterion::{Criterion, criterion_group, criterion_main};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use roadsight::placement::greedy::{self, Constraints};
use roadsight::placement::sets::CoverageSets;
use roadsight::placement::{bnb, cover_bnb};
use roaring::RoaringBitmap;

/// `n` candidates over a million items, each seeing 40 runs of up to 2,000 items.
fn instance(n: usize) -> Vec<RoaringBitmap> {
    let mut rng = Pcg64::seed_from_u64(7);
    (0..n)
        .map(|_| {
            let mut s = RoaringBitmap::new();
            let centre = rng.random_range(0..1_000_000u32);
            for _ in 0..40 {
                let start = centre.saturating_add(rng.random_range(0..200_000u32)) % 1_000_000;
                let len = rng.random_range(100..2_000u32);
                s.insert_range(start..(start + len).min(1_000_000));
            }
            s
        })
        .collect()
}

fn benches(c: &mut Criterion) {
    let items = instance(500);
    let mut g = c.benchmark_group("placement");
    g.sample_size(10);
    g.bench_function("merge 500 candidates into elements", |b| {
        b.iter(|| CoverageSets::from_items(&items))
    });
    let sets = CoverageSets::from_items(&items);
    let cons = Constraints::cardinality(items.len(), 5);
    g.bench_function("lazy greedy, 5 of 500, with bound", |b| {
        b.iter(|| greedy::lazy_greedy(&sets, &cons))
    });
    let two = Constraints::cardinality(items.len(), 2);
    let start = greedy::lazy_greedy(&sets, &two)
        .map(|s| s.chosen)
        .unwrap_or_default();
    g.bench_function("branch and bound, 2 of 500", |b| {
        b.iter(|| bnb::max_coverage(&items, &two, &start, 60.0))
    });
    // A minimum cover of 90 % of what all see: the greedy cover with its swap descent, and the
    // dual bound's 300 subgradient steps.
    let all = Constraints::cardinality(items.len(), items.len());
    let goal = sets.total() * 9 / 10;
    g.bench_function("greedy cover of 90 %, with the descent", |b| {
        b.iter(|| greedy::greedy_cover(&sets, &all, goal))
    });
    let upper = greedy::greedy_cover(&sets, &all, goal).map_or(500.0, |s| s.chosen.len() as f64);
    g.bench_function("cover dual bound, 300 steps", |b| {
        b.iter(|| greedy::cover_dual_bound(&sets, &all, goal, upper, 300))
    });
    // A cover of 90 % over 20 of the candidates proven by the Lagrangian branch and bound
    // from the greedy's.
    let few = CoverageSets::from_items(&items[..20]);
    let all = Constraints::cardinality(20, 20);
    let goal = few.total() * 9 / 10;
    let cover = greedy::greedy_cover(&few, &all, goal)
        .map(|s| s.chosen)
        .unwrap_or_default();
    g.bench_function("cover branch and bound, 90 % of 20, from the greedy", |b| {
        b.iter(|| cover_bnb::min_cost(&few, &all, goal, &cover, 10.0))
    });
    g.finish();
}

criterion_group!(placement, benches);
criterion_main!(placement);
