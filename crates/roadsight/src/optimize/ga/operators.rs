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

/// `k` neighbours of `c` for the 2-opt step, drawn uniformly from the chromosomes that differ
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
