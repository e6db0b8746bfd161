//! Placing lidars for LO over candidates: the candidate poses of the searched `[[sensors]]`
//! entries (their groups), what each sees beyond the fixed sensors (walked once per distinct
//! model and pose, after a check that their sets fit in memory), the discrete answer of
//! [`super::max_coverage_starts`] or [`super::min_cost`], and its refinement, a race of
//! coordinate climbs from it and the next best selections ([`super::refine::refine_race`]).

use roaring::RoaringBitmap;

use super::greedy::Constraints;
use super::params::PlacementParams;
use super::refine::{RefineParams, refine_race};
use super::sets::CoverageSets;
use super::{Method, Plan};
use crate::Result;
use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluator, Fixed, Scratch};
use crate::optimize::pose_cmaes::{JointOutcome, JointSensor, PoseCmaes, place_joint};
use crate::optimize::search::SearchSpace;
use crate::sensor::Pose;

/// One `[[sensors]]` entry the methods choose from.
pub struct Group {
    /// Its label.
    pub label: String,
    /// Its model's name.
    pub model: String,
    /// Its model's beams.
    pub beams: Beams,
    /// Its beams on `auto`'s screen (`None`: the full beams).
    pub screen: Option<Beams>,
    /// Its search space (none for a list of poles).
    pub search: Option<SearchSpace>,
    /// How many of it may be placed.
    pub count: usize,
    /// The price of one.
    pub price: f64,
}

/// The candidates of a scenario: their groups, and each candidate's group and pose.
pub struct Candidates {
    /// The groups.
    pub groups: Vec<Group>,
    /// Per candidate, its group's index and its pose.
    pub of: Vec<(usize, Pose)>,
}

impl Candidates {
    /// The constraints of a choice among them: at most each group's count, its price, the
    /// `budget`.
    pub fn constraints(&self, budget: Option<f64>) -> Constraints {
        Constraints {
            group: self.of.iter().map(|(g, _)| *g).collect(),
            max_per_group: self.groups.iter().map(|g| g.count).collect(),
            cost: self.of.iter().map(|(g, _)| self.groups[*g].price).collect(),
            budget,
        }
    }
}

/// Whether a refined pose stays where the group allows: inside its search bounds and mount
/// areas (components not searched unchanged), or, for a pole list, on its pole.
fn allowed(group: &Group, start: &Pose, q: &Pose, space: &OccupancySpace) -> bool {
    let v = |p: &Pose| [p.x, p.y, p.z, p.roll_deg, p.pitch_deg, p.yaw_deg];
    let (a, b) = (v(start), v(q));
    if !space.contains(q.position()) {
        return false;
    }
    match &group.search {
        None => (0..3).all(|c| a[c] == b[c]),
        Some(s) => {
            (0..6).all(|c| match s.sections.iter().find(|x| x.component == c) {
                Some(sec) => b[c] >= sec.lo && b[c] <= sec.hi,
                None => b[c] == a[c],
            }) && s.feasible(q)
        }
    }
}

/// The walk of the candidates, as [`solve`] reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Walk {
    /// It starts, with this many distinct candidates.
    Start(usize),
    /// So many are walked.
    Step(usize),
    /// All are.
    Done(usize),
}

/// What [`solve`] found.
pub struct Solved {
    /// The discrete answer.
    pub plan: Plan,
    /// Its refinement.
    pub refined: Refined,
    /// The candidates walked (distinct model and pose).
    pub unique: usize,
    /// Candidates, merged elements, matrix size.
    pub sizes: [usize; 3],
}

/// Places `cands` beside the fixed sensors (`fixed_union`, whose LO is `fixed_lo`) by `method`
/// with `p`: the best within the counts and budget, or with `p.goal_lo` the cheapest that
/// reaches it; then refined when `p.refine`. `walk` hears how the walk of the candidates goes.
/// `auto` walks the candidates with the groups' screen beams and races diverse starts
/// ([`super::auto`]); its lattice is fitted to its budget by the caller ([`super::auto::fit`]).
///
/// # Errors
/// [`crate::Error::MemoryLimit`] when the candidates' sets would not fit in
/// `p.memory_limit_bytes`; the solver's errors.
pub fn solve(
    eval: &Evaluator<'_>,
    fixed_union: &Fixed,
    fixed_lo: u64,
    cands: &Candidates,
    method: Method,
    p: &PlacementParams,
    walk: &(dyn Fn(Walk) + Sync),
) -> Result<Solved> {
    let auto = method == Method::Auto && p.goal_lo.is_none();
    fn walked_beams(g: &Group, auto: bool) -> &Beams {
        match (&g.screen, auto) {
            (Some(b), true) => b,
            _ => &g.beams,
        }
    }
    let pairs: Vec<(&Beams, Pose)> = cands
        .of
        .iter()
        .map(|(g, q)| (walked_beams(&cands.groups[*g], auto), *q))
        .collect();
    // Entries with the same model and search space share their candidates: walk each once.
    let (unique, slot) = super::distinct_poses(&pairs, |b| b.name.as_str());
    let unique: Vec<(&Beams, Pose)> = unique.into_iter().map(|i| pairs[i]).collect();
    let sample: Vec<(&Beams, Pose)> = super::sample_indices(unique.len(), 8)
        .into_iter()
        .map(|i| unique[i])
        .collect();
    super::check_sets_memory(
        super::mean_set_bytes(&super::lo_items(eval, fixed_union, &sample, |_| {})),
        unique.len(),
        p.memory_limit_bytes,
    )?;
    walk(Walk::Start(unique.len()));
    let walked = super::lo_items(eval, fixed_union, &unique, |d| walk(Walk::Step(d)));
    walk(Walk::Done(unique.len()));
    let items: Vec<RoaringBitmap> = slot.iter().map(|&u| walked[u].clone()).collect();
    drop(walked);
    let sets = CoverageSets::from_weighted_items(&items, |v| eval.item_weight(v));
    let cons = cands.constraints(p.budget);
    let plan = match p.goal_lo {
        None if auto => auto_starts(&sets, &items, &cons, p)?,
        None => super::max_coverage_starts(
            &sets,
            Some(&items),
            &cons,
            method,
            p.solver,
            p.time_limit_s,
            p.refine_starts,
        )?,
        Some(goal) => {
            let need = goal.saturating_sub(fixed_lo);
            super::min_cost(&sets, &cons, need, method, p.solver, p.time_limit_s)?
        }
    };
    let refined = refine(eval.space, eval, fixed_union, cands, &plan, p, auto);
    Ok(Solved {
        sizes: [sets.candidates(), sets.elements(), sets.nonzeros()],
        unique: unique.len(),
        plan,
        refined,
    })
}

/// `auto`'s discrete answer: branch and bound over the screened sets (the MILP's single answer
/// is not enough: it remembers no other selections), its [`super::auto::REMEMBERED`] best
/// selections in [`Plan::starts`] (the refinement picks its diverse starts from them).
fn auto_starts(
    sets: &CoverageSets,
    items: &[RoaringBitmap],
    cons: &Constraints,
    p: &PlacementParams,
) -> Result<Plan> {
    let mut plan = super::max_coverage_starts(
        sets,
        Some(items),
        cons,
        Method::Exact,
        p.solver,
        p.time_limit_s,
        super::auto::REMEMBERED,
    )?;
    if plan.starts.len() < 2 {
        let b = super::bnb::max_coverage_top(
            items,
            cons,
            &plan.chosen,
            p.time_limit_s,
            super::auto::REMEMBERED,
        );
        plan.starts = b.top.into_iter().map(|t| t.chosen).collect();
        plan.lead_with_chosen();
    }
    plan.method = "auto";
    Ok(plan)
}

/// A discrete answer after refinement: the selection it climbed from, the poses it reached,
/// the poses walked and the race (which start won, and how many starts climbed at each step).
pub struct Refined {
    /// The selection it climbed from: each sensor's group and starting pose.
    pub chosen: Vec<(usize, Pose)>,
    /// The poses it reached.
    pub poses: Vec<Pose>,
    /// Poses walked by the refinement.
    pub walked: usize,
    /// The race, when the refinement ran.
    pub race: Option<Race>,
    /// `auto`: which start (basin) won, by how much.
    pub basins: Option<super::auto::Basins>,
}

/// The refinement's race.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Race {
    /// Which start won (0: the discrete answer).
    pub start: usize,
    /// How many starts climbed at each step size.
    pub survivors: Vec<usize>,
}

/// Refines the discrete answer `plan` over `cands` when `p` asks for it: a climb from it and
/// up to `refine_starts - 1` of the next best selections, raced by successive halving within
/// `refine_evaluations` walked poses. For `auto`, in two stages: up to `refine_starts` diverse
/// selections ([`super::auto::diverse`]) race in half of the budget; then the joint stage,
/// CMA-ES with all the lidars together ([`place_joint`], its first step
/// [`super::auto::JOINT_SIGMA0`]) from the race's winner and from its best finisher in another
/// basin, each in half of the rest, so that the top of a basin a coordinate climb stops short
/// of is still reached. Every poses walked counts in `refine_evaluations`.
fn refine(
    space: &OccupancySpace,
    eval: &Evaluator<'_>,
    fixed_union: &Fixed,
    cands: &Candidates,
    plan: &Plan,
    p: &PlacementParams,
    auto: bool,
) -> Refined {
    let chosen: Vec<(usize, Pose)> = plan.chosen.iter().map(|&c| cands.of[c]).collect();
    let mut refined = Refined {
        poses: chosen.iter().map(|(_, q)| *q).collect(),
        chosen,
        walked: 0,
        race: None,
        basins: None,
    };
    if !(p.refine && !refined.chosen.is_empty() && p.refine_evaluations > 0) {
        return refined;
    }
    let of = |set: &[usize]| -> Vec<(usize, Pose)> { set.iter().map(|&c| cands.of[c]).collect() };
    let race = |starts: &[Vec<(usize, Pose)>], budget: usize| {
        let start_poses: Vec<Vec<Pose>> = starts
            .iter()
            .map(|s| s.iter().map(|(_, q)| *q).collect())
            .collect();
        refine_race(
            &start_poses,
            &vec![true; starts.first().map_or(0, Vec::len)],
            &RefineParams {
                steps: p.candidate_step.map(|s| s * p.refine_first_step),
                halvings: p.refine_halvings,
                max_evaluations: budget,
                seed: p.seed,
            },
            &RoaringBitmap::new(),
            |k, i, q| allowed(&cands.groups[starts[k][i].0], &start_poses[k][i], q, space),
            |k, i, q| {
                eval.items(
                    fixed_union,
                    &cands.groups[starts[k][i].0].beams,
                    q,
                    &mut Scratch::new(space),
                )
            },
        )
    };
    if !auto {
        let starts: Vec<Vec<(usize, Pose)>> = plan
            .starts
            .iter()
            .take(p.refine_starts.max(1))
            .map(|s| of(s))
            .collect();
        if let Some(r) = race(&starts, p.refine_evaluations) {
            refined.walked = r.evaluations;
            refined.race = Some(Race {
                start: r.start,
                survivors: r.survivors,
            });
            refined.chosen = starts[r.start].clone();
            refined.poses = r.best.poses;
        }
        return refined;
    }
    // auto, stage 1: the basins.
    let all: Vec<Vec<(usize, Pose)>> = plan.starts.iter().map(|s| of(s)).collect();
    let all_poses: Vec<Vec<Pose>> = all
        .iter()
        .map(|s| s.iter().map(|(_, q)| *q).collect())
        .collect();
    let apart = super::auto::min_apart(p);
    let keep = super::auto::diverse(&all_poses, p.refine_starts.max(1), apart);
    let basins: Vec<Vec<(usize, Pose)>> = keep.iter().map(|&k| all[k].clone()).collect();
    let Some(first) = race(&basins, p.refine_evaluations / 2) else {
        return refined;
    };
    let won = keep[first.start];
    refined.basins = Some(super::auto::Basins::new(first.values.clone(), first.start));
    refined.race = Some(Race {
        start: first.start,
        survivors: first.survivors.clone(),
    });
    refined.walked = first.evaluations;
    refined.chosen = all[won].clone();
    refined.poses = first.best.poses.clone();
    // Stage 2, the joint stage: CMA-ES from the race's two best finishers in different basins
    // (the winner and the best start ending at least the diversity's distance from it), all
    // their lidars together, each in half of the rest (lists of poles have no search space:
    // their race's answer stands).
    let left = p.refine_evaluations.saturating_sub(first.evaluations);
    let mut order: Vec<usize> = (0..first.values.len()).collect();
    order.sort_by(|&a, &b| first.values[b].cmp(&first.values[a]).then(a.cmp(&b)));
    let mut finalists = vec![first.start];
    if let Some(&o) = order.iter().find(|&&o| {
        o != first.start
            && super::auto::apart(&first.finals[o], &first.finals[first.start]) >= apart
    }) {
        finalists.push(o);
    }
    let k = refined.chosen.len();
    let share = left.saturating_sub(k) / finalists.len();
    // The race's answer scored as the joint stage scores (with traffic, by the full rule).
    let set: Vec<(&Beams, Pose)> = refined
        .chosen
        .iter()
        .zip(&refined.poses)
        .map(|((g, _), q)| (&cands.groups[*g].beams, *q))
        .collect();
    let mut best = eval.score_set_with(fixed_union, &set, &mut Scratch::new(space));
    refined.walked += k;
    for &f in &finalists {
        let sel = &basins[f];
        let spaces: Option<Vec<&SearchSpace>> = sel
            .iter()
            .map(|(g, _)| cands.groups[*g].search.as_ref())
            .collect();
        let Some(spaces) = spaces.filter(|_| share > 2 * k) else {
            continue;
        };
        let sensors: Vec<JointSensor<'_>> = sel
            .iter()
            .zip(&spaces)
            .zip(&first.finals[f])
            .map(|(((g, _), space), pose)| JointSensor {
                beams: &cands.groups[*g].beams,
                space,
                pose: *pose,
            })
            .collect();
        let cm = PoseCmaes {
            joint_evaluations: Some(share - k),
            joint_sigma0: super::auto::JOINT_SIGMA0,
            seed: p.seed,
            ..PoseCmaes::default()
        };
        if let JointOutcome::Done(j) =
            place_joint(*eval, fixed_union, &sensors, &cm, None, |_, _| {}, |_| true)
        {
            refined.walked += j.evaluations;
            if j.lo > best {
                best = j.lo;
                refined.chosen = sel.clone();
                refined.poses = j.poses;
            }
        }
    }
    refined
}
