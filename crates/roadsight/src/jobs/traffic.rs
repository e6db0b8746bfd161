//! Road users in the jobs: a scenario's `[traffic]` loaded for its space, what a placement sees
//! of it (the `traffic` block of `evaluate` and `optimize` results), and `roadsight traffic`,
//! which makes the traffic of a site with SUMO.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::text::thousands;
use super::{Ctx, Outcome, Output, done};
use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluator, Metric};
use crate::raycast::Traversal;
use crate::scenario::Scenario;
use crate::sensor::Pose;
use crate::traffic::{Class, TrafficModel, fcd, sumo};
use crate::{Error, Result};

/// The scenario's road users for `space`, when it has a `[traffic]` table (boxes outside the
/// space left out and counted).
///
/// # Errors
/// Those of reading the CSV or FCD file, in the scenario's context.
pub fn load(sc: &Scenario, space: &OccupancySpace) -> Result<Option<TrafficModel>> {
    let Some(spec) = &sc.traffic else {
        return Ok(None);
    };
    let t = spec
        .load(sc.origin.as_ref(), space)
        .map_err(|e| e.context(format!("scenario {}: [traffic]", sc.path.display())))?;
    Ok(Some(TrafficModel::new(space, t, spec)))
}

pub use super::outputs::{ClassSeen, RoadUsers, TrafficResult};

/// What `sensors` see of `model`'s road users, and their traffic entropy, their beams walked by
/// `traversal`; `sc` (the scenario, if any) names the traffic file.
pub fn summarize(
    traversal: Traversal,
    sc: Option<&Scenario>,
    space: &OccupancySpace,
    model: &TrafficModel,
    sensors: &[(&Beams, Pose)],
) -> TrafficResult {
    let seen_eval =
        Evaluator::new(space, traversal, Metric::RoadUsersSeen).with_traffic(Some(model));
    let entropy_eval =
        Evaluator::new(space, traversal, Metric::TrafficEntropy).with_traffic(Some(model));
    let each = seen_eval.points_of(sensors);
    let scene = &model.scene;
    let mut sum = vec![0u16; scene.pairs()];
    let mut reached = vec![0u8; scene.pairs()];
    for p in &each {
        for (i, v) in p.iter().enumerate() {
            sum[i] = sum[i].saturating_add(*v);
            if *v > 0 {
                reached[i] = reached[i].saturating_add(1);
            }
        }
    }
    let is_seen = |i: usize| sum[i] >= scene.min_points[i];
    let seen = (0..scene.pairs()).filter(|&i| is_seen(i)).count();
    let mut by_class: BTreeMap<String, ClassSeen> = BTreeMap::new();
    for c in Class::ALL {
        let idx: Vec<usize> = (0..scene.pairs())
            .filter(|&i| scene.class[i] == c)
            .collect();
        if !idx.is_empty() {
            by_class.insert(
                c.name().into(),
                ClassSeen {
                    pairs: idx.len(),
                    seen: idx.iter().filter(|&&i| is_seen(i)).count(),
                },
            );
        }
    }
    let per_frame = scene
        .traffic
        .frames
        .iter()
        .enumerate()
        .map(|(f, fr)| {
            let (a, b) = (scene.first_pair[f], scene.first_pair[f + 1]);
            super::outputs::FrameSeen {
                frame: fr.frame,
                pairs: b - a,
                seen: (a..b).filter(|&i| is_seen(i)).count(),
            }
        })
        .collect();
    let pairs = scene.pairs();
    let entropy = entropy_eval.evaluate(sensors).total;
    TrafficResult {
        source: sc
            .and_then(|sc| sc.traffic.as_ref())
            .map(|t| t.file().to_path_buf())
            .unwrap_or_default(),
        frames: scene.traffic.frames.len(),
        outside_space: scene
            .traffic
            .outside
            .iter()
            .map(|(c, n)| (c.name().to_string(), *n))
            .collect(),
        traffic_entropy_bits: entropy as f64 / 1000.0,
        traffic_entropy_total_bits: model.weights.total() as f64 / 1000.0,
        road_users: RoadUsers {
            pairs,
            seen,
            seen_fraction: if pairs == 0 {
                0.0
            } else {
                seen as f64 / pairs as f64
            },
            by_class,
            seen_by_two_or_more: (0..pairs)
                .filter(|&i| is_seen(i) && reached[i] >= 2)
                .count(),
            seen_alone: each.iter().map(|p| scene.seen(p)).collect(),
        },
        per_frame,
        pair_seen: (0..pairs).map(is_seen).collect(),
    }
}

/// The value of a metric for people: bits for the entropy (kept in millibits), else as is.
pub fn metric_value(metric: Metric, v: usize) -> f64 {
    match metric {
        Metric::TrafficEntropy => v as f64 / 1000.0,
        _ => v as f64,
    }
}

/// `roadsight traffic`'s settings (`TrafficOpts::default()`: the command line's defaults),
/// readable from a table of these names (unknown keys refused).
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrafficOpts {
    /// Seconds of traffic to simulate.
    pub duration_s: f64,
    /// SUMO's and randomTrips' seed.
    pub seed: u64,
    /// Cars inserted per hour over the network.
    pub vehicles_per_hour: f64,
    /// Bicycles per hour.
    pub bicycles_per_hour: f64,
    /// Pedestrians per hour.
    pub pedestrians_per_hour: f64,
    /// Frames per second written to `traffic.csv`.
    pub rate_hz: f64,
    /// SUMO's step, seconds.
    pub step_s: f64,
}

impl Default for TrafficOpts {
    fn default() -> Self {
        TrafficOpts {
            duration_s: 120.0,
            seed: 1,
            vehicles_per_hour: 1200.0,
            bicycles_per_hour: 200.0,
            pedestrians_per_hour: 1200.0,
            rate_hz: 10.0,
            step_s: 0.1,
        }
    }
}

/// The `[traffic]` block `roadsight traffic` writes.
fn traffic_block() -> String {
    "[traffic]\n# Made by `roadsight traffic` with SUMO from site.osm (fcd.xml holds SUMO's own output).\npath = \"traffic.csv\"\n".to_string()
}

/// `text` with its `[traffic]` table (up to the next table header) replaced by `block`, or
/// `block` appended.
pub fn with_traffic_block(text: &str, block: &str) -> String {
    let mut out = String::new();
    let mut skipping = false;
    let mut replaced = false;
    for line in text.split_inclusive('\n') {
        let head = line.split('#').next().unwrap_or("").trim();
        let is_header = head.starts_with('[') && head.ends_with(']') && !head.contains('=');
        if is_header {
            skipping = false;
            if head == "[traffic]" {
                skipping = true;
                replaced = true;
                out.push_str(block);
                out.push('\n');
                continue;
            }
        }
        if !skipping {
            out.push_str(line);
        }
    }
    if !replaced {
        if !out.ends_with('\n') {
            out.push('\n');
        }
        out.push('\n');
        out.push_str(block);
    }
    out
}

/// `roadsight traffic DIR`: SUMO's traffic on a site made by `site from-osm` (its `site.osm`
/// and `scenario.toml`): writes `DIR/sumo/` (network, trips, log), `DIR/fcd.xml`,
/// `DIR/traffic.csv` at `rate_hz`, and the scenario's `[traffic]` block.
///
/// # Errors
/// [`Error::Input`] when SUMO is missing (naming the install command) or one of its programs
/// fails (naming its log); bad input in the site's files.
pub fn make_traffic(dir: &Path, opts: &TrafficOpts, ctx: &Ctx<'_>) -> Result<Output> {
    let started = Instant::now();
    opts.validate()?;
    let osm = dir.join("site.osm");
    let scenario_path = dir.join("scenario.toml");
    if !osm.is_file() {
        return Err(Error::Input(format!(
            "{} is missing: `roadsight traffic` runs on a site made by `roadsight site from-osm FILE.osm.pbf --center LAT,LON --out {}`, which keeps its OpenStreetMap cut there",
            osm.display(),
            dir.display()
        )));
    }
    let sc = Scenario::from_file(&scenario_path)?;
    if sc.origin.is_none() {
        return Err(Error::Input(format!(
            "{}: needs `[site] origin`, where the site frame sits, to place SUMO's traffic",
            scenario_path.display()
        )));
    }
    let tools = sumo::Sumo::find()?;
    let work = dir.join("sumo");
    super::create_dir(&work)?;
    let run = SumoRun {
        tools: &tools,
        log: work.join("sumo.log"),
        net: work.join("net.net.xml"),
        work,
        ctx,
    };
    let _ = std::fs::remove_file(&run.log);
    run.netconvert(&osm)?;
    let routes = run.random_trips(opts)?;
    let fcd_path = dir.join("fcd.xml");
    run.sumo(opts, &routes, &fcd_path)?;
    run.stage("converting fcd.xml to traffic.csv");
    let source = fcd::FcdSource {
        path: fcd_path.clone(),
        coordinates: fcd::Coordinates::Net(run.net.clone()),
        vtypes: routes.clone(),
    };
    let read = fcd::read_fcd_at(&source, sc.origin.as_ref(), Some(opts.rate_hz))?;
    read.traffic.write_csv(&dir.join("traffic.csv"))?;
    let text = std::fs::read_to_string(&scenario_path).map_err(|e| Error::io(&scenario_path, e))?;
    crate::fsutil::write_file(
        &scenario_path,
        with_traffic_block(&text, &traffic_block()).as_bytes(),
    )?;
    let by = read.traffic.pairs_by_class();
    let users = read.ids.len();
    let summary = format!(
        "{}: {} s of traffic at {} Hz: {} frames, {} road users ({}), {} boxes\n\
         wrote {}, {} and the [traffic] block of {} ({:.1} s)\n\
         next: set `[evaluation] metric = \"road_users_seen\"` (or \"traffic_entropy\") in the scenario, then roadsight optimize {} --out {}\n",
        tools.version(),
        opts.duration_s,
        opts.rate_hz,
        read.traffic.frames.len(),
        thousands(users),
        by.iter()
            .map(|(c, n)| format!("{} {} boxes", thousands(*n), c.name()))
            .collect::<Vec<_>>()
            .join(", "),
        thousands(read.traffic.pairs()),
        fcd_path.display(),
        dir.join("traffic.csv").display(),
        scenario_path.display(),
        started.elapsed().as_secs_f64(),
        scenario_path.display(),
        dir.join("results").display(),
    );
    done(
        &summary,
        Outcome::Written(super::outputs::Written {
            files: vec![
                dir.join("fcd.xml"),
                dir.join("traffic.csv"),
                scenario_path.clone(),
                run.net,
            ],
        }),
    )
}

impl TrafficOpts {
    /// Checks the settings: positive durations, rates and step, rates per hour of at least 0
    /// and one above 0.
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming the flag, or [`Error::Input`] when every rate is 0.
    pub fn validate(&self) -> Result<()> {
        for (v, name) in [
            (self.duration_s, "--duration"),
            (self.rate_hz, "--rate"),
            (self.step_s, "--step"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::field(
                    name,
                    format!("must be a positive number, got {v}"),
                ));
            }
        }
        for (v, name) in [
            (self.vehicles_per_hour, "--vehicles-per-hour"),
            (self.bicycles_per_hour, "--bicycles-per-hour"),
            (self.pedestrians_per_hour, "--pedestrians-per-hour"),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::field(
                    name,
                    format!("must be a number of at least 0, got {v}"),
                ));
            }
        }
        if self.vehicles_per_hour + self.bicycles_per_hour + self.pedestrians_per_hour == 0.0 {
            return Err(Error::Input(
                "every rate is 0: give --vehicles-per-hour, --bicycles-per-hour or --pedestrians-per-hour above 0".into(),
            ));
        }
        Ok(())
    }
}

/// SUMO's programs run for one site: where they work, log and write the network.
struct SumoRun<'a> {
    tools: &'a sumo::Sumo,
    work: PathBuf,
    log: PathBuf,
    net: PathBuf,
    ctx: &'a Ctx<'a>,
}

impl SumoRun<'_> {
    /// Says which step runs.
    fn stage(&self, what: &str) {
        self.ctx.observer.note(&format!("roadsight: {what}"));
    }

    /// netconvert: the network from the site's OpenStreetMap cut `osm`.
    fn netconvert(&self, osm: &Path) -> Result<()> {
        self.stage("netconvert: the network from site.osm");
        sumo::run(
            &self.tools.netconvert,
            &[
                "--osm-files".into(),
                show(osm),
                "-o".into(),
                show(&self.net),
                "--geometry.remove".into(),
                "--ramps.guess".into(),
                "--junctions.join".into(),
                "--tls.guess-signals".into(),
                "--tls.discard-simple".into(),
                "--tls.join".into(),
                "--output.street-names".into(),
                "--no-warnings".into(),
            ],
            &self.log,
            "netconvert",
        )
    }

    /// randomTrips.py: the trips of each kind of road user with a rate above 0, each seeded
    /// from the run's seed; their route files.
    fn random_trips(&self, opts: &TrafficOpts) -> Result<Vec<PathBuf>> {
        let mut routes = Vec::new();
        let kinds: [(&str, f64, &[&str]); 3] = [
            (
                "cars",
                opts.vehicles_per_hour,
                &["--vehicle-class", "passenger", "--prefix", "car"],
            ),
            (
                "bicycles",
                opts.bicycles_per_hour,
                &["--vehicle-class", "bicycle", "--prefix", "bike"],
            ),
            (
                "pedestrians",
                opts.pedestrians_per_hour,
                &["--pedestrians", "--prefix", "ped"],
            ),
        ];
        for (k, (name, per_hour, extra)) in kinds.iter().enumerate() {
            if *per_hour <= 0.0 {
                continue;
            }
            self.stage(&format!("randomTrips.py: {name}"));
            let file = self.work.join(format!("{name}.rou.xml"));
            let mut args = vec![
                show(&self.tools.random_trips),
                "-n".into(),
                show(&self.net),
                "-o".into(),
                show(&file),
                // --validate routes the trips through duarouter, whose routes go here and not
                // to ./routes.rou.xml.
                "-r".into(),
                show(&self.work.join(format!("{name}.routes.xml"))),
                "-b".into(),
                "0".into(),
                "-e".into(),
                format!("{}", opts.duration_s),
                "-p".into(),
                format!("{:.6}", 3600.0 / per_hour),
                "--seed".into(),
                format!("{}", opts.seed.wrapping_mul(3).wrapping_add(k as u64)),
                "--validate".into(),
            ];
            args.extend(extra.iter().map(|s| s.to_string()));
            sumo::run(
                &self.tools.python,
                &args,
                &self.log,
                &format!("randomTrips.py ({name})"),
            )?;
            routes.push(file);
        }
        Ok(routes)
    }

    /// sumo: the traffic of `routes`, its floating car data written to `fcd` (whole or not at
    /// all).
    fn sumo(&self, opts: &TrafficOpts, routes: &[PathBuf], fcd: &Path) -> Result<()> {
        self.stage(&format!("sumo: {} s of traffic", opts.duration_s));
        let part = self.work.join("fcd.xml.part");
        sumo::run(
            &self.tools.sumo,
            &[
                "-n".into(),
                show(&self.net),
                "-r".into(),
                routes.iter().map(|r| show(r)).collect::<Vec<_>>().join(","),
                "--fcd-output".into(),
                show(&part),
                "--step-length".into(),
                format!("{}", opts.step_s),
                "--end".into(),
                format!("{}", opts.duration_s),
                "--seed".into(),
                format!("{}", opts.seed),
                "--no-step-log".into(),
                "--no-warnings".into(),
                "--ignore-route-errors".into(),
            ],
            &self.log,
            "sumo",
        )?;
        std::fs::rename(&part, fcd).map_err(|e| Error::write(fcd, e))
    }
}

/// A path as a program's argument.
fn show(p: &Path) -> String {
    p.display().to_string()
}
