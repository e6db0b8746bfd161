//! The operators of Kim et al.'s GA on binary chromosomes (a `u64` holding the sections of a
//! [`SearchSpace`]).

use rand::RngExt;
use rand::seq::SliceRandom;
use rand_pcg::Pcg64;

use crate::optimize::search::SearchSpace;

/// Remainder stochastic sampling without replacement (Brindle 1980): each chromosome gets
/// `floor(e)` copies of its expected count `e = n * f / sum(f)`, then the remaining places go to
/// chromosomes drawn with probability of their fractional part, in passes over the population
/// in a random order, at most one extra copy each. With all fitness zero, every chromosome
/// gets one copy.
pub fn remainder_stochastic_sampling(pop: &[u64], fitness: &[usize], rng: &mut Pcg64) -> Vec<u64> {
    let n = pop.len();
    let total: f64 = fitness.iter().map(|&f| f as f64).sum();
    if total <= 0.0 {
        return pop.to_vec();
    }
    let mut pool = Vec::with_capacity(n);
    let mut fractions = Vec::with_capacity(n);
    for (i, &f) in fitness.iter().enumerate() {
        let e = n as f64 * f as f64 / total;
        let whole = e.floor() as usize;
        pool.extend(std::iter::repeat_n(pop[i], whole));
        fractions.push((i, e - whole as f64));
    }
    let mut taken = vec![false; n];
    while pool.len() < n {
        fractions.shuffle(rng);
        let mut progressed = false;
        for &(i, frac) in &fractions {
            if pool.len() == n {
                break;
            }
            if !taken[i] && frac > 0.0 && rng.random_bool(frac.min(1.0)) {
                taken[i] = true;
                pool.push(pop[i]);
                progressed = true;
            }
        }
        if !progressed && fractions.iter().all(|&(i, f)| taken[i] || f <= 0.0) {
            // Every fractional part is used: fill with the fittest.
            let best = (0..n).max_by_key(|&i| fitness[i]).unwrap_or(0);
            pool.resize(n, pop[best]);
        }
    }
    pool.truncate(n);
    pool
}

/// Crossover of random pairs: the pool is shuffled into pairs; each pair, with probability
/// `p`, swaps everything above a section boundary chosen at random (never inside a section).
pub fn crossover(pool: &mut [u64], space: &SearchSpace, p: f64, rng: &mut Pcg64) {
    pool.shuffle(rng);
    let boundaries: Vec<u32> = space.sections.iter().skip(1).map(|s| s.offset).collect();
    if boundaries.is_empty() {
        return;
    }
    let all = space.mask();
    for pair in pool.chunks_exact_mut(2) {
        if rng.random_bool(p) {
            let cut = boundaries[rng.random_range(0..boundaries.len())];
            let high = all & !((1u64 << cut) - 1);
            let (a, b) = (pair[0], pair[1]);
            pair[0] = (a & !high) | (b & high);
            pair[1] = (b & !high) | (a & high);
        }
    }
}

/// Mutation: each chromosome, with probability `p`, flips one random bit in each section.
pub fn mutate(pool: &mut [u64], space: &SearchSpace, p: f64, rng: &mut Pcg64) {
    for c in pool.iter_mut() {
        if rng.random_bool(p) {
            *c = flip_one_per_section(*c, space, rng);
        }
    }
}

/// Flips one random bit in each section of `c`.
pub fn flip_one_per_section(c: u64, space: &SearchSpace, rng: &mut Pcg64) -> u64 {
    space.sections.iter().fold(c, |c, s| {
        c ^ (1u64 << (s.offset + rng.random_range(0..s.bits)))
    })
}

/// Every chromosome that differs from `c` in exactly two bits lying in two different sections
/// (Kim et al.'s 2-opt neighbourhood, "all feasible combinations"), in a fixed order: section
/// pairs in chromosome order, then bit pairs. With a single section, every pair of two bits in
/// it. The default five sections of 10, 10, 6, 6 and 6 bits give 568.
pub fn two_opt_all(c: u64, space: &SearchSpace) -> Vec<u64> {
    let s = &space.sections;
    let mut out = Vec::new();
    if s.len() == 1 {
        for a in 0..s[0].bits {
            for b in a + 1..s[0].bits {
                out.push(c ^ (1u64 << (s[0].offset + a)) ^ (1u64 << (s[0].offset + b)));
            }
        }
        return out;
    }
    for i in 0..s.len() {
        for j in i + 1..s.len() {
            for a in 0..s[i].bits {
                for b in 0..s[j].bits {
                    out.push(c ^ (1u64 << (s[i].offset + a)) ^ (1u64 << (s[j].offset + b)));
                }
            }
        }
    }
    out
}

/// Kim et al.'s 2-opt as a local search: from `start` (scored `start_score`), every feasible
/// neighbour of [`two_opt_all`] is scored (`score` takes a batch and returns one score each),
/// the best replaces the current chromosome when it scores higher (the first of equals, in
/// the neighbourhood's order), and this repeats until no neighbour improves, or until `go_on`
/// (asked before each round) says stop. Returns the local optimum (or the best so far) and its
/// score.
pub fn two_opt_descent(
    start: u64,
    start_score: usize,
    space: &SearchSpace,
    feasible: impl Fn(u64) -> bool,
    mut score: impl FnMut(&[u64]) -> Vec<usize>,
    mut go_on: impl FnMut() -> bool,
) -> (u64, usize) {
    let (mut best, mut best_score) = (start, start_score);
    loop {
        if !go_on() {
            return (best, best_score);
        }
        let neighbours: Vec<u64> = two_opt_all(best, space)
            .into_iter()
            .filter(|&c| feasible(c))
            .collect();
        let scores = score(&neighbours);
        let (n, n_score) = super::best_of(&neighbours, &scores);
        if n_score <= best_score {
            return (best, best_score);
        }
        (best, best_score) = (n, n_score);
    }
}

/// `k` neighbours of `c` for the sampled 2-opt step, drawn uniformly from the chromosomes that differ
/// from `c` in exactly two bits lying in two different sections. With a single section, the two
/// bits lie in that section.
pub fn two_opt_neighbours(c: u64, space: &SearchSpace, k: usize, rng: &mut Pcg64) -> Vec<u64> {
    let s = &space.sections;
    (0..k)
        .map(|_| {
            if s.len() == 1 {
                let a = rng.random_range(0..s[0].bits);
                let mut b = rng.random_range(0..s[0].bits);
                if s[0].bits > 1 {
                    while b == a {
                        b = rng.random_range(0..s[0].bits);
                    }
                }
                return c ^ (1u64 << (s[0].offset + a)) ^ (1u64 << (s[0].offset + b));
            }
            let i = rng.random_range(0..s.len());
            let mut j = rng.random_range(0..s.len() - 1);
            if j >= i {
                j += 1;
            }
            c ^ (1u64 << (s[i].offset + rng.random_range(0..s[i].bits)))
                ^ (1u64 << (s[j].offset + rng.random_range(0..s[j].bits)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;

    fn space() -> SearchSpace {
        let t: toml::Table =
            toml::from_str("x = [0.0, 1.0]\ny = [0.0, 1.0]\nz = [0.0, 1.0]").unwrap();
        SearchSpace::from_table(&t, "s").unwrap()
    }

    #[test]
    fn sampling_gives_the_whole_part_of_the_expected_counts() {
        let mut rng = Pcg64::seed_from_u64(1);
        let pop: Vec<u64> = (0..10).collect();
        // Expected counts 10 * f / 100: 4.5 for chromosome 0, 2.5 for 1, 0.3 for the others.
        let fitness = [45, 25, 3, 3, 3, 3, 3, 3, 3, 9];
        for _ in 0..50 {
            let pool = remainder_stochastic_sampling(&pop, &fitness, &mut rng);
            assert_eq!(pool.len(), 10);
            let count = |c: u64| pool.iter().filter(|&&p| p == c).count();
            assert!((4..=5).contains(&count(0)), "{pool:?}");
            assert!((2..=3).contains(&count(1)), "{pool:?}");
            for c in 2..10 {
                assert!(count(c) <= 1);
            }
        }
        // All zero: the population as it is.
        assert_eq!(remainder_stochastic_sampling(&pop, &[0; 10], &mut rng), pop);
    }

    #[test]
    fn crossover_cuts_only_at_section_boundaries() {
        let s = space();
        let mut rng = Pcg64::seed_from_u64(2);
        let full = s.mask();
        for _ in 0..200 {
            let mut pool = vec![0u64, full];
            crossover(&mut pool, &s, 1.0, &mut rng);
            // Each child is made of whole sections of its parents.
            for c in &pool {
                for sec in &s.sections {
                    let part = c & sec.mask();
                    assert!(part == 0 || part == sec.mask(), "{c:b}");
                }
            }
            assert_eq!(pool[0] ^ pool[1], full);
            assert!(pool[0] != 0 && pool[0] != full);
        }
        let mut pool = vec![0u64, full];
        crossover(&mut pool, &s, 0.0, &mut rng);
        assert_eq!(pool[0] ^ pool[1], full);
        assert!(pool.contains(&0));
    }

    #[test]
    fn mutation_flips_exactly_one_bit_per_section() {
        let s = space();
        let mut rng = Pcg64::seed_from_u64(3);
        for _ in 0..200 {
            let c = rng.random::<u64>() & s.mask();
            let m = flip_one_per_section(c, &s, &mut rng);
            for sec in &s.sections {
                assert_eq!(((c ^ m) & sec.mask()).count_ones(), 1);
            }
            assert_eq!((c ^ m) & !s.mask(), 0);
        }
    }

    #[test]
    fn the_whole_two_opt_neighbourhood_is_every_pair_across_sections_once() {
        let s = space();
        let c = 0b1011_0110_1001u64 & s.mask();
        let all = two_opt_all(c, &s);
        let b: Vec<u64> = s.sections.iter().map(|x| u64::from(x.bits)).collect();
        let expected = b[0] * b[1] + b[0] * b[2] + b[1] * b[2];
        assert_eq!(all.len() as u64, expected);
        let distinct: std::collections::HashSet<u64> = all.iter().copied().collect();
        assert_eq!(distinct.len(), all.len());
        for n in &all {
            assert_eq!((n ^ c).count_ones(), 2);
            let touched = s
                .sections
                .iter()
                .filter(|sec| (n ^ c) & sec.mask() != 0)
                .count();
            assert_eq!(touched, 2);
        }
        // The default five sections: the 568 the paper's chromosome has.
        let t: toml::Table = toml::from_str(
            "x = [0.0, 1.0]\ny = [0.0, 1.0]\nz = [0.0, 1.0]\nroll_deg = [-1.0, 1.0]\npitch_deg = [-1.0, 1.0]",
        )
        .unwrap();
        let five = SearchSpace::from_table(&t, "s").unwrap();
        assert_eq!(two_opt_all(0, &five).len(), 568);
    }

    #[test]
    fn two_opt_descent_ends_in_a_local_optimum_of_the_neighbourhood() {
        // A toy objective over three 10-bit sections: a sum of per-section scores with several
        // local optima, plus a coupling term, so a descent has to move more than once.
        let t: toml::Table = toml::from_str(
            "x = [0.0, 1.0]\ny = [0.0, 1.0]\nz = [0.0, 1.0]\nbits = { x = 10, y = 10, z = 10 }",
        )
        .unwrap();
        let s = SearchSpace::from_table(&t, "s").unwrap();
        let value = |c: u64| -> usize {
            let v: Vec<i64> = s
                .sections
                .iter()
                .map(|sec| ((c & sec.mask()) >> sec.offset) as i64)
                .collect();
            let bump = |x: i64, at: i64| 2000 - (x - at).abs().min(2000);
            (bump(v[0], 700)
                + bump(v[1], 300)
                + bump(v[2], 512)
                + (v[0] ^ v[1]).count_ones() as i64) as usize
        };
        // Infeasible: the z section's top bit set.
        let feasible = |c: u64| (c >> (s.sections[2].offset + 9)) & 1 == 0;
        let mut rng = Pcg64::seed_from_u64(5);
        for _ in 0..20 {
            let start = rng.random::<u64>() & s.mask() & !(1 << (s.sections[2].offset + 9));
            let mut batches = 0;
            let (best, score) = two_opt_descent(
                start,
                value(start),
                &s,
                feasible,
                |cs| {
                    batches += 1;
                    assert!(
                        cs.iter().all(|&c| feasible(c)),
                        "an infeasible neighbour was scored"
                    );
                    cs.iter().map(|&c| value(c)).collect()
                },
                || true,
            );
            assert_eq!(score, value(best));
            assert!(score >= value(start));
            assert!(feasible(best));
            // No feasible neighbour is better: a local optimum.
            for n in two_opt_all(best, &s) {
                assert!(!feasible(n) || value(n) <= score, "{n:b} beats {best:b}");
            }
            // One batch per move and one to confirm the optimum.
            assert!(batches >= 1);
            if score > value(start) {
                assert!(batches >= 2);
            }
        }
    }

    #[test]
    fn two_opt_neighbours_differ_in_two_sections() {
        let s = space();
        let mut rng = Pcg64::seed_from_u64(4);
        for n in two_opt_neighbours(0, &s, 100, &mut rng) {
            assert_eq!(n.count_ones(), 2);
            let touched = s.sections.iter().filter(|sec| n & sec.mask() != 0).count();
            assert_eq!(touched, 2);
        }
    }
}
