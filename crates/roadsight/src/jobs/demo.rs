//! `roadsight demo`: Kim et al.'s question, AutoSCOOP and a placement with proof on the real
//! sample site compiled into the library (Helsinki, from OpenStreetMap), in about a minute.

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::evaluate::{fixed_sensors, load, percent, space_info};
use super::outputs::{
    DemoAutoscoop, DemoCase, DemoGa, DemoPoles, DemoRun, DemoSensor, LabelledPose, Outcome,
};
use super::text::{Table, pose_cells, thousands};
use super::{Ctx, Output, done};
use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluator};
use crate::placement::Method;
use crate::scenario::Scenario;
use crate::sensor::{self, Pose};
use crate::{Error, Result};

/// The sample site and its scenario, compiled into the binary so `demo` runs anywhere.
/// The real sample site: a signal-controlled intersection of central Helsinki built from
/// OpenStreetMap (ODbL), with its poles.
const HELSINKI: [(&str, &[u8]); 7] = [
    (
        "kim.toml",
        include_bytes!("../../../../examples/helsinki/kim.toml"),
    ),
    (
        "autoscoop.toml",
        include_bytes!("../../../../examples/helsinki/autoscoop.toml"),
    ),
    (
        "roads-centre.geojson",
        include_bytes!("../../../../examples/helsinki/roads-centre.geojson"),
    ),
    (
        "site.laz",
        include_bytes!("../../../../examples/helsinki/site.laz"),
    ),
    (
        "scenario.toml",
        include_bytes!("../../../../examples/helsinki/scenario.toml"),
    ),
    (
        "poles.csv",
        include_bytes!("../../../../examples/helsinki/poles.csv"),
    ),
    (
        "roads.geojson",
        include_bytes!("../../../../examples/helsinki/roads.geojson"),
    ),
];

/// The GA budget of the demo: small, so it runs in seconds (the paper's is 100 x 300).
const DEMO_POPULATION: usize = 24;
const DEMO_GENERATIONS: usize = 12;

/// Writes the embedded sample site to a private temporary folder, removed on drop.
struct SampleDir(PathBuf);

impl SampleDir {
    fn new() -> Result<SampleDir> {
        let dir = std::env::temp_dir().join(format!("roadsight-demo-{}", std::process::id()));
        super::create_dir(&dir)?;
        Ok(SampleDir(dir))
    }
}

impl Drop for SampleDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// `roadsight demo`; with `out`, each part's report there (`kim`, `autoscoop`, `poles`).
///
/// # Errors
/// When a file cannot be written (the sample site is part of the library).
pub fn demo(out: Option<&Path>, ctx: &Ctx<'_>) -> Result<Output> {
    let limit = ctx.limit_bytes;
    let dir = SampleDir::new()?;
    let started = Instant::now();
    // Kim et al.'s question on the real sample site, Helsinki.
    let hel_dir = write_helsinki(&dir.0)?;
    let opt = Scenario::from_file(hel_dir.join("kim.toml"))?;
    let (space, load_ms) = load(&opt, limit)?;
    let f = fixed_sensors(&opt, &space)?;
    if f.is_empty() {
        return Err(Error::Input(
            "the Helsinki Kim scenario must hold the fixed reference sensor".into(),
        ));
    }
    let eval = Evaluator::new(&space, opt.traversal, opt.metric);
    let vls_model = sensor::preset("vls128")?;
    let vls = Beams::new(&vls_model);
    let reference = f[0].pose;
    // The GA places the added lidars (Kim et al.'s Table 3).
    let mut params =
        super::optimize::params(&opt, None, Some(DEMO_POPULATION), Some(DEMO_GENERATIONS))?;
    params.seed = 1;
    // At the demo's small budget the paper's exhaustive 2-opt would walk most of the poses
    // (about 10,700 against 600); the demo samples it, as it says.
    params.two_opt = crate::optimize::ga::TwoOpt::Sampled;
    let sensors = opt.sequential_sensors(eval.space)?;
    let placed = crate::optimize::sequential::place(&sensors, eval, &params, |_, _, _| {})?;
    // The single VLS-128 as the paper has it (S1): placed by the same GA at the same budget,
    // alone, over the first added lidar's search space.
    let vls_placed = crate::optimize::sequential::place_alone(
        &sensors,
        &vls_model,
        "VLS-128 (GA)",
        eval,
        &params,
    )?;
    let vls_pose = vls_placed.pose;
    let ga_beams: Vec<Beams> = placed
        .iter()
        .map(|p| Beams::new(&opt.sensors[p.index].model))
        .collect();
    let mut cases: Vec<(String, Vec<(&Beams, Pose)>)> = vec![
        (
            "1 x VLS-128 (placed by the GA)".into(),
            vec![(&vls, vls_pose)],
        ),
        (
            "1 x VLS-128 at the reference pose (extra)".into(),
            vec![(&vls, reference)],
        ),
        (
            "1 x Pandar40P (reference)".into(),
            vec![(&f[0].beams, reference)],
        ),
    ];
    for n in 2..=placed.len() {
        cases.push((
            format!("{n} x Pandar40P (reference + {} by the GA)", n - 1),
            ga_beams
                .iter()
                .zip(&placed)
                .take(n)
                .map(|(b, p)| (b, p.pose))
                .collect(),
        ));
    }
    let kim = Kim {
        results: cases.iter().map(|(_, s)| eval.evaluate(s)).collect(),
        cases,
        evaluations: placed
            .iter()
            .chain(std::iter::once(&vls_placed))
            .filter_map(|p| p.ga.as_ref())
            .map(|g| g.evaluations)
            .sum(),
        seed: params.seed,
    };
    let autoscoop = demo_autoscoop(&hel_dir, &space)?;
    let (hel_sc, hel) = demo_helsinki(&hel_dir, &space)?;
    let said = match out {
        Some(out) => demo_reports(
            ctx, out, &hel_dir, &opt, &space, eval, &placed, &ga_beams, &autoscoop, &hel,
        )?,
        None => String::new(),
    };
    let elapsed_s = started.elapsed().as_secs_f64();
    let result = DemoRun {
        space: space_info(&opt, &space),
        site: "helsinki".into(),
        cases: kim.demo_cases(&space),
        load_ms,
        elapsed_s,
        ga: DemoGa {
            population: DEMO_POPULATION,
            generations: DEMO_GENERATIONS,
            seed: kim.seed,
            evaluations: kim.evaluations,
        },
        autoscoop: DemoAutoscoop {
            coverage: autoscoop.coverage,
            sensors: autoscoop.sensors.len(),
            masts: autoscoop.masts.len(),
            cluster_ratio: autoscoop.cluster_ratio,
            overlap_factor: autoscoop.overlap_factor,
            epochs_per_sensor: autoscoop.epochs_per_sensor,
        },
        helsinki: DemoPoles {
            lo: hel.lo,
            discrete_lo: hel.fixed_lo + hel.plan.value,
            optimal: hel.plan.optimal,
            gap: hel.plan.gap,
            candidates: hel.sizes[0],
            sensors: hel
                .sensors
                .iter()
                .map(|s| LabelledPose {
                    label: s.label.clone(),
                    model: s.model.clone(),
                    pose: s.pose,
                })
                .collect(),
        },
    };
    let vls_label = "VLS-128 (GA)".to_string();
    let poses = std::iter::once((&vls_label, &vls_pose))
        .chain(f.iter().map(|s| (&s.label, &s.pose)).take(1))
        .chain(placed.iter().skip(1).map(|p| (&p.label, &p.pose)));
    let mut s = kim.text(&opt, &space, poses);
    s += &autoscoop_text(&autoscoop);
    s += &poles_text(&hel, hel_sc);
    s += &said;
    if out.is_none() {
        s += "\nsee it: `roadsight demo --out DIR` also writes each part's report.html (3D view, maps),\n\
              coverage clouds for CloudCompare, sensors.geojson for QGIS (Helsinki's) and ROS 2 static transforms\n";
    }
    s += &format!(
        "\ndone in {:.1} s (map read and voxelised in {load_ms:.0} ms)\n",
        started.elapsed().as_secs_f64()
    );
    done(&s, Outcome::Demo(Box::new(result)))
}

/// The demo's part of Kim et al.: each case (its sensors), its evaluation, and the GA's poses
/// walked and seed.
struct Kim<'a> {
    cases: Vec<(String, Vec<(&'a Beams, Pose)>)>,
    results: Vec<crate::objective::Evaluation>,
    evaluations: usize,
    seed: u64,
}

impl Kim<'_> {
    /// The cases as the demo's JSON has them.
    fn demo_cases(&self, space: &OccupancySpace) -> Vec<DemoCase> {
        self.cases
            .iter()
            .zip(&self.results)
            .map(|((name, s), r)| DemoCase {
                case: name.clone(),
                lo: r.total,
                lo_percent: percent(r.total, space),
                beams: s.iter().map(|(b, _)| b.dirs.len()).sum(),
                sensors: s
                    .iter()
                    .zip(&r.gain)
                    .map(|((b, p), &gain)| DemoSensor {
                        model: b.name.clone(),
                        pose: *p,
                        gain,
                    })
                    .collect(),
            })
            .collect()
    }

    /// The demo's text of Kim et al.'s comparison: the space, the cases' LO and the lidars'
    /// `poses`.
    fn text<'p>(
        &self,
        opt: &Scenario,
        space: &OccupancySpace,
        poses: impl Iterator<Item = (&'p String, &'p Pose)>,
    ) -> String {
        let [w, d, h] = space.dims();
        let mut s = format!(
            "roadsight demo: the comparison of Kim et al. 2023 (one VLS-128 or several Pandar40P?)\n\
             on the real sample site shipped with roadsight: the signal-controlled intersection of\n\
             Kaivokatu, central Helsinki, built from OpenStreetMap (\u{a9} OpenStreetMap contributors, ODbL)\n\n\
             space  {w} x {d} x {h} voxels of {} m ({} m x {} m x {} m), {} weighted\n\
             walk   {}, metric {} (voxels traversed up to and including the first hit)\n\n",
            space.voxel_m(),
            w as f64 * space.voxel_m(),
            d as f64 * space.voxel_m(),
            h as f64 * space.voxel_m(),
            thousands(space.weighted_count()),
            opt.traversal.name(),
            opt.metric.name(),
        );
        let mut t = Table::new(&["case", "beams", "LO", "%LO"]);
        for ((name, set), r) in self.cases.iter().zip(&self.results) {
            t.row(vec![
                name.clone(),
                thousands(set.iter().map(|(b, _)| b.dirs.len()).sum()),
                thousands(r.total),
                format!("{:.2}", percent(r.total, space)),
            ]);
        }
        s += &t.render();
        s += "\nposes (x, y, z m; roll, pitch, yaw deg):\n";
        for (label, p) in poses {
            s += &format!(
                "  {:<22} {:>7.2} {:>7.2} {:>5.2}   {:>5.1} {:>5.1} {:>6.1}\n",
                label, p.x, p.y, p.z, p.roll_deg, p.pitch_deg, p.yaw_deg
            );
        }
        s += &format!(
            "\nthe GA ran with population {DEMO_POPULATION} and {DEMO_GENERATIONS} generations per added lidar \
             (the VLS-128 alone, as the paper's S1, then each Pandar40P beside the fixed reference) \
             and 20 sampled 2-opt pairs a generation ({} poses walked; the paper's budget is \
             100 x 300 with 2-opt to a local optimum: `roadsight optimize examples/helsinki/kim.toml --out DIR`)\n",
            self.evaluations
        );
        s
    }
}

/// The demo's text of AutoSCOOP's run.
fn autoscoop_text(autoscoop: &crate::optimize::es::EsResult) -> String {
    let mut s = format!(
        "\nAutoSCOOP (Hermann et al.): autoscoop-camera on the poles within 35 m of the centre, added\n\
         by the evolution strategy (mu {}, lambda {}, at most {} epochs per sensor) until {:.0} % of\n\
         the carriageways within 30 m is covered:\n\n",
        DEMO_ES[0],
        DEMO_ES[1],
        DEMO_ES[2],
        100.0 * DEMO_GOAL
    );
    s += &super::optimize::table_iii(&autoscoop.sensors).render();
    s += &format!(
        "\n{:.2} % of {} target cells covered by {} cameras on {} masts (cluster ratio {:.2}), overlap factor {:.2}\n\
         (the full run: `roadsight optimize examples/helsinki/autoscoop.toml --out DIR`)\n",
        100.0 * autoscoop.coverage,
        autoscoop.target_cells,
        autoscoop.sensors.len(),
        autoscoop.masts.len(),
        autoscoop.cluster_ratio,
        autoscoop.overlap_factor
    );
    s
}

/// The demo's text of the placement with proof on the Helsinki poles (`voxels` in its space).
fn poles_text(hel: &super::placement::LoPlacement, voxels: usize) -> String {
    let mut s = format!(
        "\nPlacements with proof on the Helsinki site: its {} poles (signals, lamps) the candidates;\n\
         the best 2 x Pandar40P by branch and bound, turned on their poles:\n\n",
        hel.sizes[0]
    );
    let mut t = Table::new(&["sensor", "x", "y", "z", "roll", "pitch", "yaw", "LO alone"]);
    for (i, sensor) in hel.sensors.iter().enumerate() {
        let mut row = vec![sensor.label.clone()];
        row.extend(pose_cells(&sensor.pose));
        row.push(thousands(hel.alone[i]));
        t.row(row);
    }
    s += &t.render();
    s += &format!(
        "\nLO {} over the poles ({}), refined to {} ({:.2} % of the {} voxels)\n\
         (the full run: `roadsight optimize examples/helsinki/scenario.toml --out DIR`;\n\
         your own site: `roadsight site from-osm FILE.osm.pbf --center LAT,LON --out DIR`)\n",
        thousands((hel.fixed_lo + hel.plan.value) as usize),
        if hel.plan.optimal {
            "proven optimal".to_string()
        } else {
            format!("gap {:.2} %", 100.0 * hel.plan.gap)
        },
        thousands(hel.lo),
        100.0 * hel.lo as f64 / voxels.max(1) as f64,
        thousands(voxels),
    );
    s
}

/// The demo's reports: `out/kim`, `out/autoscoop`, `out/poles`.
#[allow(clippy::too_many_arguments)]
fn demo_reports(
    ctx: &Ctx<'_>,
    out: &Path,
    hel_dir: &Path,
    opt: &Scenario,
    space: &OccupancySpace,
    eval: Evaluator<'_>,
    placed: &[crate::optimize::sequential::Placed],
    ga_beams: &[Beams],
    autoscoop: &crate::optimize::es::EsResult,
    hel: &super::placement::LoPlacement,
) -> Result<String> {
    use super::report::{Report, sensor_out, write_and_say};
    let mut said = String::from("\n");
    let pairs: Vec<(&Beams, Pose)> = ga_beams
        .iter()
        .zip(placed)
        .map(|(b, p)| (b, p.pose))
        .collect();
    let r = eval.evaluate(&pairs);
    let kim = super::optimize::ga_report(
        opt,
        placed,
        &r,
        ga_beams,
        "demo: Kim et al.'s question on Helsinki (reference + 2 by the GA)".into(),
        vec![format!(
            "LO {} of {} voxels ({:.2} %), GA population {DEMO_POPULATION}, {DEMO_GENERATIONS} generations",
            thousands(r.total),
            thousands(space.voxel_count()),
            percent(r.total, space)
        )],
        "LO",
    );
    let folder = |name: &str| -> Result<PathBuf> {
        let d = out.join(name);
        super::create_dir(&d)?;
        Ok(d)
    };
    said += &write_and_say(ctx, &folder("kim")?, opt, space, &kim)?;
    let as_sc = Scenario::from_file(hel_dir.join("autoscoop.toml"))?;
    let cam = Beams::new(&as_sc.sensors[0].model);
    let auto = Report {
        title: "demo: AutoSCOOP on Helsinki (cameras on the poles)".into(),
        summary: vec![format!(
            "{:.2} % of {} target cells covered by {} cameras on {} masts",
            100.0 * autoscoop.coverage,
            autoscoop.target_cells,
            autoscoop.sensors.len(),
            autoscoop.masts.len()
        )],
        sensors: autoscoop
            .sensors
            .iter()
            .enumerate()
            .map(|(i, s)| {
                (
                    sensor_out(
                        &as_sc,
                        &format!("camera {}", i + 1),
                        &as_sc.sensors[0].model.name,
                        s.pose,
                        s.covered_m2,
                        s.fitness,
                        Some(s.mast),
                    ),
                    &cam,
                )
            })
            .collect(),
        series: Vec::new(),
        value_name: "covered m2",
        axes: ["sensors added", "target covered, %"],
        extra_html: String::new(),
    };
    said += &write_and_say(ctx, &folder("autoscoop")?, &as_sc, space, &auto)?;
    let pole_sc = Scenario::from_file(hel_dir.join("scenario.toml"))?;
    let pole_beams = super::placement::lo_beams(&pole_sc, hel)?;
    let poles = super::placement::lo_report(
        &pole_sc,
        hel,
        &pole_beams,
        "demo: two Pandar40P on the Helsinki poles, proven optimal among them".into(),
        vec![format!("LO {} after refinement", thousands(hel.lo))],
        "LO",
    );
    said += &write_and_say(ctx, &folder("poles")?, &pole_sc, space, &poles)?;
    Ok(said)
}

/// The demo's third part: exact placement of two Pandar40P on the Helsinki poles. Returns the
/// grid's voxel count and the placement.
fn demo_helsinki(
    hel: &Path,
    space: &OccupancySpace,
) -> Result<(usize, super::placement::LoPlacement)> {
    let sc = Scenario::from_file(hel.join("scenario.toml"))?;
    let mut p = sc.plan.placement.clone();
    p.refine_evaluations = p.refine_evaluations.min(100);
    let r = super::placement::place_lo(&sc, space, Method::Exact, &p, &super::Silent)?;
    Ok((space.voxel_count(), r))
}

/// Writes the Helsinki sample into `dir/helsinki`.
fn write_helsinki(dir: &Path) -> Result<PathBuf> {
    let hel = dir.join("helsinki");
    super::create_dir(&hel)?;
    for (name, bytes) in HELSINKI {
        crate::fsutil::write_file(&hel.join(name), bytes).map_err(|e| {
            e.context(format!(
                "writing the Helsinki sample into {}",
                hel.display()
            ))
        })?;
    }
    Ok(hel)
}

/// The ES budget of the demo: mu, lambda, the epoch limit (the example scenario's is 40, 20, 100;
/// the runs converge in about 10 epochs a sensor).
const DEMO_ES: [usize; 3] = [8, 4, 12];

/// The coverage goal of the demo's AutoSCOOP run (the paper's rho).
const DEMO_GOAL: f64 = 0.97;

/// AutoSCOOP on the Helsinki sample at the demo's budget.
fn demo_autoscoop(dir: &Path, space: &OccupancySpace) -> Result<crate::optimize::es::EsResult> {
    let sc = Scenario::from_file(dir.join("autoscoop.toml"))?;
    let mut p = sc.plan.es.clone();
    p.goal = DEMO_GOAL;
    (p.mu, p.lambda, p.max_epochs) = (DEMO_ES[0], DEMO_ES[1], DEMO_ES[2]);
    let model = sc
        .sensors
        .first()
        .map(|s| s.model.clone())
        .ok_or_else(|| Error::Input("the AutoSCOOP sample has no sensor model".into()))?;
    super::optimize::run_autoscoop(&sc, space, &p, 1.0, &model, |_, _| {})
}
