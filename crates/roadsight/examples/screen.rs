//! How a coarse screen ranks a scenario's candidate poses against the full resolution: uniform
//! poses of its first searched `[[sensors]]` entry (seeded), scored beside its fixed sensors on
//! the scenario's space and on one whose voxel is `V` times the edge, with `A` times fewer
//! azimuths; prints Spearman's rank correlation, how many of the best tenth the screen keeps in
//! its best fifth, and what a screened pose costs against a full one.
//!
//! `cargo run -p roadsight --example screen -- SCENARIO [POSES] [V,A ...]`
//! (default 300 poses; the pairs 1,2 1,4 2,1 2,2 2,4).
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::{Beams, Evaluator};
use roadsight::optimize::pose_cmaes::pose_of;
use roadsight::placement::screen::{Side, agreement, coarse_model};
use roadsight::scenario::Scenario;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .ok_or("give a scenario: screen SCENARIO [POSES] [V,A ...]")?;
    let n: usize = args.get(1).map_or(Ok(300), |s| s.parse())?;
    let pairs: Vec<(usize, usize)> = if args.len() > 2 {
        args[2..]
            .iter()
            .map(|p| {
                let (v, a) = p.split_once(',').ok_or("pairs are V,A")?;
                Ok((v.parse()?, a.parse()?))
            })
            .collect::<Result<_, Box<dyn std::error::Error>>>()?
    } else {
        vec![(1, 2), (1, 4), (2, 1), (2, 2), (2, 4)]
    };
    let sc = Scenario::from_file(path)?;
    let (cloud, space) = sc.load_space(rayon::current_num_threads(), 16 << 30)?;
    let searched = sc
        .sensors
        .iter()
        .find(|s| s.search.is_some())
        .ok_or("the scenario has no searched [[sensors]] entry")?;
    let search = searched.search.as_ref().ok_or("no search")?;
    let mut rng = Pcg64::seed_from_u64(1);
    let mut poses = Vec::new();
    while poses.len() < n {
        let u: Vec<f64> = (0..search.sections.len())
            .map(|_| rng.random::<f64>())
            .collect();
        let pose = pose_of(search, &u);
        if search.feasible(&pose) && space.contains(pose.position()) {
            poses.push(pose);
        }
    }
    let (full_eval, full_fixed) = side(&sc, &space)?;
    let full_pairs: Vec<_> = full_fixed.iter().map(|(b, p)| (b, *p)).collect();
    let full_union = full_eval.union_of(&full_pairs);
    let full_beams = Beams::new(&searched.model);
    let full = Side {
        eval: &full_eval,
        fixed: &full_union,
        beams: &full_beams,
    };
    println!(
        "{}: {} poses of \"{}\" ({}), space {:?} at {} m",
        sc.path.display(),
        poses.len(),
        searched.label,
        searched.model.name,
        space.dims(),
        space.voxel_m()
    );
    println!("voxel x  azimuths /  rho     top tenth kept  cost of a pose");
    for (v, a) in pairs {
        let coarse_space = if v == 1 {
            None
        } else {
            let spec = SpaceSpec {
                voxel_m: space.voxel_m() * v as f64,
                ..*space.spec()
            };
            Some(OccupancySpace::from_cloud(spec, &cloud)?)
        };
        let cs = coarse_space.as_ref().unwrap_or(&space);
        let (eval, fixed) = side(&sc, cs)?;
        let pairs: Vec<_> = fixed.iter().map(|(b, p)| (b, *p)).collect();
        let union = eval.union_of(&pairs);
        let beams = Beams::new(&coarse_model(&searched.model, a));
        let coarse = Side {
            eval: &eval,
            fixed: &union,
            beams: &beams,
        };
        let r = agreement(&full, &coarse, &poses);
        println!(
            "{v:>7}  {a:>10}  {:>6}  {:>14.2}  {:>14.3}",
            r.rho.map_or("-".into(), |x| format!("{x:.3}")),
            r.top_kept,
            r.cost_ratio()
        );
    }
    Ok(())
}

/// The evaluator of `space` with the scenario's traversal and metric, and its fixed sensors.
type Fixed = Vec<(Beams, roadsight::sensor::Pose)>;
fn side<'a>(
    sc: &Scenario,
    space: &'a OccupancySpace,
) -> Result<(Evaluator<'a>, Fixed), Box<dyn std::error::Error>> {
    let eval = Evaluator::new(space, sc.traversal, sc.metric);
    let fixed = sc
        .fixed_sensors(space)?
        .into_iter()
        .map(|(_, s, p)| (Beams::new(&s.model), p))
        .collect();
    Ok((eval, fixed))
}
