//! The walks against obviously correct references over seeded random grids and beams.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::raycast::{self, Ray, bresenham};

fn random_space(rng: &mut Pcg64, density: f64) -> OccupancySpace {
    random_space_of(rng, density, 0.4)
}

/// As [`random_space`] with voxels of `voxel_m`; a voxel of 0.5 m puts the space's corner on
/// whole metres, so that a sensor can stand exactly on a voxel corner.
fn random_space_of(rng: &mut Pcg64, density: f64, voxel_m: f64) -> OccupancySpace {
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
        ]
        .map(|m: f64| if voxel_m == 0.5 { m.round() } else { m }),
        max: [0.0; 3],
        voxel_m,
    };
    let spec = SpaceSpec {
        max: [
            spec.min[0] + dims[0] as f64 * voxel_m,
            spec.min[1] + dims[1] as f64 * voxel_m,
            dims[2] as f64 * voxel_m,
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

/// Every packet kernel this CPU runs, whatever `ROADSIGHT_KERNEL` says; says which (see
/// [`crate::report_kernels`]).
fn kernels(test: &str) -> Vec<roadsight::raycast::packet::Isa> {
    use roadsight::raycast::packet::Isa;
    let all = [
        (Isa::Avx512, "packet-avx512"),
        (Isa::Avx2, "packet-avx2"),
        (Isa::Scalar, "packet-scalar"),
    ];
    crate::report_kernels(test, &all.map(|(isa, name)| (name, isa.supported())));
    all.into_iter()
        .map(|(isa, _)| isa)
        .filter(|isa| isa.supported())
        .collect()
}

/// Each fan kernel this CPU runs ([`fan::cover_with`], the AVX-512 kernel directly) against the
/// plain walk on random grids: LO (paths) and surface (hits), 6 and 10 channels, sensors
/// anywhere and on voxel corners facing along an axis.
#[test]
fn each_fan_kernel_covers_what_the_plain_walk_covers() {
    use std::path::Path;

    use roadsight::grid::BitGrid;
    use roadsight::objective::{Beams, Evaluator, Kernel, Metric};
    use roadsight::raycast::Traversal;
    use roadsight::raycast::fan::{self, FanBuffers, FanKernel};
    use roadsight::sensor::{Pose, SensorModel};
    let all = [
        (FanKernel::Avx512, "fan-avx512"),
        (FanKernel::Layers, "fan-layers"),
    ];
    crate::report_kernels(
        "each_fan_kernel_covers_what_the_plain_walk_covers",
        &all.map(|(k, name)| (name, k.supported())),
    );
    let mut rng = Pcg64::seed_from_u64(2718);
    let models = [
        "name='a'\nkind='spinning_lidar'\nrange_m=9\nmin_range_m=0.7\nhorizontal_resolution_deg=3\n\
         elevations_deg=[-60, -30, -10, -2, 0, 0.5, 3, 20, 45, 89]\n",
        "name='b'\nkind='spinning_lidar'\nrange_m=14\nmin_range_m=0\nhorizontal_resolution_deg=5\n\
         elevations_deg=[-25, -15, -9, -5, -3, -1]\n",
    ];
    let beams: Vec<Beams> = models
        .iter()
        .map(|t| Beams::new(&SensorModel::from_toml_str(t, Path::new("t.toml")).unwrap()))
        .collect();
    let mut bufs = FanBuffers::default();
    let mut checked = 0;
    for case in 0..120 {
        let density = rng.random_range(0.0..0.15);
        let space = random_space_of(&mut rng, density, if case % 5 == 0 { 0.5 } else { 0.4 });
        let spec = space.spec();
        let b = &beams[case % beams.len()];
        let f = b.fan.as_ref().unwrap();
        let mut pose = Pose {
            x: rng.random_range(spec.min[0]..spec.max[0]),
            y: rng.random_range(spec.min[1]..spec.max[1]),
            z: rng.random_range(0.0..spec.max[2]),
            yaw_deg: rng.random_range(-180.0..180.0),
            ..Pose::default()
        };
        let inv = 1.0 / space.voxel_m();
        let mut origin = [
            (pose.x - spec.min[0]) * inv,
            (pose.y - spec.min[1]) * inv,
            (pose.z - spec.min[2]) * inv,
        ];
        if case % 5 == 0 {
            // On a voxel corner, facing along an axis.
            origin[0] = origin[0].round().max(1.0);
            origin[1] = origin[1].round().max(1.0);
            pose.x = spec.min[0] + origin[0] / inv;
            pose.y = spec.min[1] + origin[1] / inv;
            pose.yaw_deg = 90.0 * (case % 4) as f64;
        }
        if !fan::applies(&space, origin) {
            continue;
        }
        for metric in [Metric::Lo, Metric::Surface] {
            let plain = Evaluator::new(&space, Traversal::Exact, metric)
                .with_kernel(Kernel::Plain)
                .union_of(&[(b, pose)])
                .voxels;
            let mut first: Option<BitGrid> = None;
            for (kernel, name) in all.iter().filter(|k| k.0.supported()) {
                let mut out = BitGrid::new(space.voxel_count());
                fan::cover_with(
                    *kernel,
                    &space,
                    f,
                    origin,
                    pose.yaw_deg.to_radians(),
                    b.range_m * inv,
                    b.min_range_m * inv,
                    metric == Metric::Lo,
                    &mut bufs,
                    &mut out,
                );
                // Generic poses: exactly the plain walk's voxels. A sensor on a voxel corner
                // facing along an axis sends beams exactly through voxel edges (the 45 degree
                // azimuths): which of the two voxels an edge divides such a beam enters is
                // decided by the last bit of its direction, which the fan walk computes as
                // cos and sin of its azimuth and the plain walk by rotating the beam, so there
                // the two may differ by a voxel a beam (ARCHITECTURE.md, the kernels).
                let differ = (0..out.len())
                    .filter(|&v| out.get(v) != plain.get(v))
                    .count();
                if case % 5 == 0 {
                    assert!(
                        differ <= 3 + plain.count_ones() / 50,
                        "case {case} {name} {metric:?} {pose:?}: {differ} voxels differ"
                    );
                } else {
                    assert!(
                        differ == 0,
                        "case {case} {name} {metric:?} {pose:?} dims {:?}: {} voxels against {}",
                        space.dims(),
                        out.count_ones(),
                        plain.count_ones()
                    );
                }
                // The two kernels agree exactly everywhere, ties included.
                match &first {
                    None => first = Some(out),
                    Some(f) => assert!(*f == out, "case {case} {metric:?}: the kernels differ"),
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 150, "{checked}");
}

#[test]
fn packets_report_the_hits_and_paths_of_the_plain_walk() {
    use roadsight::raycast::packet::{self, LANES, Packet};
    let isas = &kernels("packets_report_the_hits_and_paths_of_the_plain_walk");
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
}

/// Beams whose crossings of two axes nearly coincide at every step (times within 10^-9 to 10^-4
/// of each other, relatively), and ranges and `t_min_hit` just off a crossing: where single
/// precision cannot tell the two apart, the AVX2 kernel must hand the lane to the plain walk.
#[test]
fn packets_decide_near_ties_as_the_plain_walk() {
    use roadsight::raycast::packet::{self, LANES, Packet};
    let isas = kernels("packets_decide_near_ties_as_the_plain_walk");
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
