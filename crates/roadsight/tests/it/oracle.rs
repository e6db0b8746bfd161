//! The walks against obviously correct references over seeded random grids and beams.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::raycast::{self, Ray, bresenham};

fn random_space(rng: &mut Pcg64, density: f64) -> OccupancySpace {
    let dims = [
        rng.random_range(3..14usize),
        rng.random_range(3..14usize),
        rng.random_range(2..9usize),
    ];
    let spec = SpaceSpec {
        min: [
            rng.random_range(-50.0..50.0),
            rng.random_range(-50.0..50.0),
            0.0,
        ],
        max: [0.0; 3],
        voxel_m: 0.4,
    };
    let spec = SpaceSpec {
        max: [
            spec.min[0] + dims[0] as f64 * 0.4,
            spec.min[1] + dims[1] as f64 * 0.4,
            dims[2] as f64 * 0.4,
        ],
        ..spec
    };
    let mut s = OccupancySpace::empty(spec).unwrap();
    assert_eq!(s.dims(), dims);
    for i in 0..dims[0] {
        for j in 0..dims[1] {
            for k in 0..dims[2] {
                if rng.random_bool(density) {
                    s.set_weighted([i, j, k]);
                }
            }
        }
    }
    s
}

fn random_ray(rng: &mut Pcg64, dims: [usize; 3], inside: bool) -> Ray {
    let origin = if inside {
        [
            rng.random_range(0.0..dims[0] as f64),
            rng.random_range(0.0..dims[1] as f64),
            rng.random_range(0.0..dims[2] as f64),
        ]
    } else {
        [
            rng.random_range(-5.0..dims[0] as f64 + 5.0),
            rng.random_range(-5.0..dims[1] as f64 + 5.0),
            rng.random_range(-5.0..dims[2] as f64 + 5.0),
        ]
    };
    let mut d = [0.0f64; 3];
    loop {
        for c in &mut d {
            *c = rng.random_range(-1.0..1.0);
        }
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if n > 0.1 && n <= 1.0 {
            d = d.map(|c| c / n);
            break;
        }
    }
    Ray {
        origin,
        dir: d,
        t_max: rng.random_range(1.0..40.0),
        t_min_hit: rng.random_range(0.0..2.0),
    }
}

/// Every voxel the segment `[0, t_max]` crosses with positive length, sorted by entry, found by
/// intersecting the segment with each voxel's box (no stepping at all).
fn brute_force(space: &OccupancySpace, ray: &Ray) -> Option<Vec<u32>> {
    let [w, d, h] = space.dims();
    let mut hits: Vec<(f64, usize)> = Vec::new();
    for k in 0..h {
        for j in 0..d {
            for i in 0..w {
                let lo = [i as f64, j as f64, k as f64];
                let (mut t0, mut t1) = (0.0f64, ray.t_max);
                for a in 0..3 {
                    if ray.dir[a] == 0.0 {
                        if ray.origin[a] < lo[a] || ray.origin[a] >= lo[a] + 1.0 {
                            t1 = -1.0;
                        }
                    } else {
                        let ta = (lo[a] - ray.origin[a]) / ray.dir[a];
                        let tb = (lo[a] + 1.0 - ray.origin[a]) / ray.dir[a];
                        t0 = t0.max(ta.min(tb));
                        t1 = t1.min(ta.max(tb));
                    }
                }
                if t1 > t0 {
                    hits.push((t0, space.index([i, j, k])));
                }
            }
        }
    }
    hits.sort_by(|a, b| a.0.total_cmp(&b.0));
    let inside = space.contains([
        space.spec().min[0] + ray.origin[0] * 0.4,
        space.spec().min[1] + ray.origin[1] * 0.4,
        space.spec().min[2] + ray.origin[2] * 0.4,
    ]);
    let mut path = Vec::new();
    for (n, (t, idx)) in hits.iter().enumerate() {
        path.push(*idx as u32);
        let own = n == 0 && inside;
        if !own && *t >= ray.t_min_hit && space.is_weighted(*idx) {
            return Some(path);
        }
    }
    None
}

#[test]
fn exact_walk_equals_brute_force_box_intersection() {
    let mut rng = Pcg64::seed_from_u64(20230808);
    let mut path = Vec::new();
    let mut hits = 0;
    for case in 0..500 {
        let density = rng.random_range(0.0..0.15);
        let space = random_space(&mut rng, density);
        for r in 0..40 {
            let ray = random_ray(&mut rng, space.dims(), r % 2 == 0);
            let got = raycast::exact::walk(&space, &ray, &mut path);
            let want = brute_force(&space, &ray);
            match (&got, &want) {
                (Some(hit), Some(p)) => {
                    hits += 1;
                    assert_eq!(&path, p, "case {case} ray {r}: {ray:?}");
                    assert_eq!(Some(hit), p.last());
                }
                (None, None) => {}
                _ => panic!("case {case} ray {r}: walk {got:?} vs oracle {want:?} for {ray:?}"),
            }
        }
    }
    assert!(hits > 1000, "too few hits to mean anything: {hits}");
}

#[test]
fn bresenham_walk_follows_the_reference_line_to_the_exit_voxel() {
    let mut rng = Pcg64::seed_from_u64(7);
    let mut path = Vec::new();
    for _ in 0..200 {
        // An empty grid: the walk must run the whole line from the start voxel to the exit.
        let mut space = random_space(&mut rng, 0.0);
        let [w, d, h] = space.dims();
        let ray = Ray {
            t_min_hit: 0.0,
            ..random_ray(&mut rng, space.dims(), true)
        };
        assert!(bresenham::walk(&space, &ray, &mut path).is_none());
        let (t0, t1) = ray.clip(space.dims()).unwrap();
        let at = |t: f64| {
            [0, 1, 2].map(|a| {
                let c = (ray.origin[a] + ray.dir[a] * t).floor() as isize;
                c.clamp(0, [w, d, h][a] as isize - 1)
            })
        };
        let mut want = Vec::new();
        bresenham::line::<()>(at(t0), at(t1), |v| {
            want.push(space.index([v[0] as usize, v[1] as usize, v[2] as usize]) as u32);
            None
        });
        assert_eq!(path, want);
        // Consecutive voxels are 26-neighbours.
        for p in path.windows(2) {
            let a = space.voxel(p[0] as usize);
            let b = space.voxel(p[1] as usize);
            assert!((0..3).all(|i| a[i].abs_diff(b[i]) <= 1));
        }
        // Weight the exit voxel: the line stops there.
        if let Some(&last) = path.last()
            && path.len() > 1
        {
            space.set_weighted(space.voxel(last as usize));
            assert_eq!(bresenham::walk(&space, &ray, &mut path), Some(last));
        }
    }
}

#[test]
fn axis_aligned_beams_agree_between_traversals() {
    let mut rng = Pcg64::seed_from_u64(3);
    let mut a = Vec::new();
    let mut b = Vec::new();
    for _ in 0..200 {
        let space = random_space(&mut rng, 0.1);
        let dims = space.dims();
        let axis = rng.random_range(0..3usize);
        let mut dir = [0.0; 3];
        dir[axis] = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        let origin = [0, 1, 2].map(|i| rng.random_range(0..dims[i]) as f64 + 0.5);
        let ray = Ray {
            origin,
            dir,
            t_max: 100.0,
            t_min_hit: 0.0,
        };
        let ha = raycast::exact::walk(&space, &ray, &mut a);
        let hb = bresenham::walk(&space, &ray, &mut b);
        assert_eq!(ha, hb);
        if ha.is_some() {
            assert_eq!(a, b);
        }
    }
}

/// Every packet kernel this CPU runs, whatever `ROADSIGHT_NO_SIMD` says.
fn kernels() -> Vec<roadsight::raycast::packet::Isa> {
    use roadsight::raycast::packet::Isa;
    [Isa::Avx512, Isa::Avx2, Isa::Scalar]
        .into_iter()
        .filter(|isa| isa.supported())
        .collect()
}

#[test]
fn packets_report_the_hits_and_paths_of_the_plain_walk() {
    use roadsight::raycast::packet::{self, LANES, Packet};
    let isas = &kernels();
    let mut rng = Pcg64::seed_from_u64(4242);
    let mut path = Vec::new();
    let mut pk = Packet::default();
    let mut hits = 0;
    for case in 0..300 {
        let density = rng.random_range(0.0..0.15);
        let space = random_space(&mut rng, density);
        let t_min = rng.random_range(0.0..2.0);
        for _ in 0..6 {
            let n = rng.random_range(1..=LANES);
            let rays: Vec<Ray> = (0..n)
                .map(|r| {
                    let mut ray = Ray {
                        t_min_hit: t_min,
                        ..random_ray(&mut rng, space.dims(), r % 3 != 0)
                    };
                    // Beams along a grid plane (a level channel, an azimuth along an axis)
                    // and sensors on voxel corners: the start's special cases.
                    if rng.random_bool(0.3) {
                        ray.dir[rng.random_range(0..3)] = 0.0;
                        let n = ray.dir.iter().map(|c| c * c).sum::<f64>().sqrt();
                        ray.dir = ray.dir.map(|c| c / n);
                    }
                    if rng.random_bool(0.2) {
                        ray.origin = ray.origin.map(f64::round);
                    }
                    ray
                })
                .collect();
            // Recording paths (LO: the AVX2 kernel walks in single precision) and not
            // (surface, ground hits: the hits' distances too).
            for (&isa, record) in isas.iter().flat_map(|i| [(i, true), (i, false)]) {
                packet::walk_with(&space, &rays, record, isa, &mut pk);
                for (l, ray) in rays.iter().enumerate() {
                    let to_hit = raycast::exact::walk_to_hit(&space, ray, &mut path);
                    let want = to_hit.map(|(i, _)| i);
                    let what = format!("case {case} lane {l} {isa:?} record {record}: {ray:?}");
                    assert_eq!(pk.hits[l], want, "{what}");
                    if let Some((_, t)) = to_hit
                        && !record
                    {
                        // The same bits: hit points are computed from it.
                        assert_eq!(pk.hit_t[l].to_bits(), t.to_bits(), "{what}");
                    }
                    if want.is_some() && record {
                        hits += 1;
                        assert_eq!(
                            pk.path(l).collect::<Vec<_>>(),
                            path,
                            "case {case} lane {l} {isa:?}"
                        );
                    }
                }
            }
        }
    }
    assert!(hits > 1000, "{hits}");
    eprintln!("packet kernels checked on this CPU: {isas:?}");
}

/// Beams whose crossings of two axes nearly coincide at every step (times within 10^-9 to 10^-4
/// of each other, relatively), and ranges and `t_min_hit` just off a crossing: where single
/// precision cannot tell the two apart, the AVX2 kernel must hand the lane to the plain walk.
#[test]
fn packets_decide_near_ties_as_the_plain_walk() {
    use roadsight::raycast::packet::{self, LANES, Packet};
    let isas = kernels();
    let mut rng = Pcg64::seed_from_u64(77);
    let mut path = Vec::new();
    let mut pk = Packet::default();
    let mut steps = 0;
    // A grid large enough for the crossings to overtake each other before the beams leave.
    let dims = [40, 40, 16];
    let spec = SpaceSpec {
        min: [0.0; 3],
        max: dims.map(|n| n as f64 * 0.4),
        voxel_m: 0.4,
    };
    let mut space = OccupancySpace::empty(spec).unwrap();
    for _ in 0..300 {
        space.set_weighted(dims.map(|n| rng.random_range(0..n)));
    }
    for case in 0..300 {
        let t_min = rng.random_range(0.0..3.0);
        let rays: Vec<Ray> = (0..LANES)
            .map(|_| {
                let a = rng.random_range(0..3usize);
                let b = (a + rng.random_range(1..3usize)) % 3;
                let c = 3 - a - b;
                let mut o: [f64; 3] =
                    std::array::from_fn(|k| rng.random_range(0.0..dims[k] as f64));
                let near = |rng: &mut Pcg64| {
                    let e = 10f64.powf(rng.random_range(-9.0..-4.0));
                    if rng.random_bool(0.5) { e } else { -e }
                };
                let mut d = [0.0; 3];
                let (pa, pb) = (rng.random_bool(0.5), rng.random_bool(0.5));
                let e = near(&mut rng);
                d[a] = if pa { 1.0 } else { -1.0 };
                d[b] = (if pb { 1.0 } else { -1.0 }) * (1.0 + e);
                d[c] = rng.random_range(-0.2..0.2);
                // The distance to the first crossing of b nearly that of a: off by a little,
                // or such that b's crossings overtake a's near step `k`, where they are
                // within about `e` of each other.
                let to_a = if pa { 1.0 - o[a].fract() } else { o[a].fract() };
                let f = if rng.random_bool(0.5) {
                    to_a + near(&mut rng)
                } else {
                    to_a + e * (to_a + rng.random_range(0.0..20.0))
                };
                let f = f.clamp(1e-6, 1.0 - 1e-6);
                o[b] = o[b].floor() + if pb { 1.0 - f } else { f };
                let n = d.iter().map(|x| x * x).sum::<f64>().sqrt();
                let dir = d.map(|x| x / n);
                // A range just off the crossing times (multiples of 1/|dir[a]| after the first).
                let k = rng.random_range(1..40) as f64;
                let t_max = ((to_a + k) / dir[a].abs()) * (1.0 + near(&mut rng));
                Ray {
                    origin: o,
                    dir,
                    t_max,
                    t_min_hit: t_min,
                }
            })
            .collect();
        for &isa in &isas {
            packet::walk_with(&space, &rays, true, isa, &mut pk);
            for (l, ray) in rays.iter().enumerate() {
                let want = raycast::exact::walk(&space, ray, &mut path);
                assert_eq!(pk.hits[l], want, "case {case} lane {l} {isa:?}: {ray:?}");
                // Misses too: their paths are the walk's decisions as well.
                steps += path.len();
                assert_eq!(
                    pk.path(l).collect::<Vec<_>>(),
                    path,
                    "case {case} lane {l} {isa:?}: {ray:?}"
                );
            }
        }
    }
    assert!(steps > 5000, "{steps}");
}
