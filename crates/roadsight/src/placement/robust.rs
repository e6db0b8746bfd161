//! How robust a placement is: k-coverage, and what is lost when any one sensor fails.

use roaring::RoaringBitmap;

/// k-coverage and single-failure losses of a set of sensors.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Robustness {
    /// `k_coverage[k - 1]`: the items (voxels or cells) seen by at least `k` sensors, for `k`
    /// from 1 (the union) to the number of sensors.
    pub k_coverage: Vec<u64>,
    /// For each sensor, the items only it sees: what is lost when it fails.
    pub failure_loss: Vec<u64>,
    /// The sensor whose failure loses the most (none without sensors).
    pub worst_failure: Option<Failure>,
}

/// One sensor's failure: which, and the items only it sees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Failure {
    /// The sensor's index in the sets.
    pub sensor: usize,
    /// The items lost.
    pub loss: u64,
}

/// The robustness of sensors whose item sets are `sets` (one per sensor, fixed ones included).
pub fn robustness(sets: &[RoaringBitmap]) -> Robustness {
    let n = sets.len();
    // at_least[k] = items seen by at least k + 1 sensors, built by the usual running "seen
    // k times" sets: after adding set s, at_least[k] |= at_least[k - 1] & s.
    let mut at_least: Vec<RoaringBitmap> = vec![RoaringBitmap::new(); n];
    for s in sets {
        for k in (1..n).rev() {
            let more = &at_least[k - 1] & s;
            at_least[k] |= more;
        }
        if n > 0 {
            at_least[0] |= s;
        }
    }
    let k_coverage: Vec<u64> = at_least.iter().map(RoaringBitmap::len).collect();
    let failure_loss: Vec<u64> = (0..n)
        .map(|i| {
            let mut others = RoaringBitmap::new();
            for (j, s) in sets.iter().enumerate() {
                if j != i {
                    others |= s;
                }
            }
            sets[i].difference_len(&others)
        })
        .collect();
    let worst_failure = failure_loss
        .iter()
        .copied()
        .enumerate()
        .max_by(|a, b| a.1.cmp(&b.1).then_with(|| b.0.cmp(&a.0)))
        .map(|(sensor, loss)| Failure { sensor, loss });
    Robustness {
        k_coverage,
        failure_loss,
        worst_failure,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_what_each_sensor_alone_sees() {
        let sets = [
            RoaringBitmap::from_iter([1u32, 2, 3]),
            RoaringBitmap::from_iter([2u32, 3, 4]),
            RoaringBitmap::from_iter([3u32, 9]),
        ];
        let r = robustness(&sets);
        assert_eq!(r.k_coverage, vec![5, 2, 1]);
        assert_eq!(r.failure_loss, vec![1, 1, 1]);
        assert_eq!(r.worst_failure, Some(Failure { sensor: 0, loss: 1 }));
    }
}
