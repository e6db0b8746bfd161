//! `roadsight city plan` and `city merge`: every signal-controlled junction of an area as a
//! site of its own (built by `site from-osm`, its sensors placed on its poles), and one budget
//! shared among the sites by marginal gain ([`crate::city`]).
//!
//! A plan is three steps, so that a cluster can run the middle one anywhere:
//! 1. [`prepare`]: the junctions of the area, written with the plan's settings to
//!    `DIR/city-plan.json` (every shard and every Ray task reads it);
//! 2. [`run_site`] for each junction: `DIR/sites/ID/` with the site's files, its placement in
//!    `results/` and, written last and atomically, `site.json` (the sensors in greedy order
//!    with their gains, and the bound for every count): a site with `site.json` is done, and
//!    a killed run loses only the sites in flight;
//! 3. [`merge`]: the budget shared among the finished sites, and `city.csv`, `city.geojson`,
//!    `city.json` and `city.html`.
//!
//! [`plan`] runs the three on this machine, the sites in parallel over the cores within the
//! memory limit.

use std::borrow::Cow;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::optimize::OptimizeOpts;
use super::outputs::{Outcome, to_json_file, write_csv};
use super::text::thousands;
use super::{Ctx, Observer, Output, Progress, Stage, done};
use crate::city::{self, Area, Junction, SiteGains};
use crate::geo::Origin;
use crate::grid::BitGrid;
use crate::objective::{Beams, Metric};
use crate::scenario::{MethodName, Scenario};
use crate::sensor::Pose;
use crate::site::osm::Osm;
use crate::{Error, Result};

/// The plan's file in its folder.
pub const PLAN_FILE: &str = "city-plan.json";

/// What a city plan runs with (`roadsight city plan`'s flags).
#[derive(Debug, Clone, PartialEq)]
pub struct CityOpts {
    /// The OpenStreetMap extract (PBF or XML).
    pub osm: PathBuf,
    /// Where the junctions are sought.
    pub area: Area,
    /// Signals closer than this are one junction, metres (30).
    pub radius_m: f64,
    /// Half the side of each site's square, metres (60).
    pub site_radius_m: f64,
    /// Point spacing of the sites' surfaces, metres (0.2).
    pub spacing_m: f64,
    /// The sites' voxel edge, metres (0.4).
    pub voxel_m: f64,
    /// The sensor model placed (a preset).
    pub model: String,
    /// Sensors each site may get at most (2).
    pub sensors_per_site: usize,
    /// Sensors in all (none: every site gets its `sensors_per_site`).
    pub budget: Option<usize>,
    /// The price of one sensor, for a budget in money and the city's cost.
    pub price: Option<f64>,
    /// How each site is placed: `Greedy`, `Exact` (on its poles), `Ga` or `Cmaes` (over its
    /// square).
    pub method: MethodName,
    /// Take the sites an earlier run finished.
    pub resume: bool,
    /// Only the junctions `i` of `n` (index modulo `n`), for a job array; then no merge.
    pub shard: Option<(usize, usize)>,
}

impl CityOpts {
    /// The default `radius_m`: signals closer than 30 m are one junction.
    pub const RADIUS_M: f64 = 30.0;
    /// The default `site_radius_m`: a site is a 120 m square.
    pub const SITE_RADIUS_M: f64 = 60.0;
    /// The default `spacing_m` of the sites' surfaces.
    pub const SPACING_M: f64 = 0.2;
    /// The default `voxel_m` of the sites' spaces.
    pub const VOXEL_M: f64 = 0.4;
    /// The default sensor model.
    pub const MODEL: &'static str = "pandar40p";
    /// The default `sensors_per_site`.
    pub const SENSORS_PER_SITE: usize = 2;
    /// The default method: greedy on each site's poles.
    pub const METHOD: MethodName = MethodName::GREEDY;

    /// A plan of `osm` over `area` with the defaults above (no budget, no price, no resume, no
    /// shard): what the command line and Python start from.
    pub fn new(osm: PathBuf, area: Area) -> CityOpts {
        CityOpts {
            osm,
            area,
            radius_m: CityOpts::RADIUS_M,
            site_radius_m: CityOpts::SITE_RADIUS_M,
            spacing_m: CityOpts::SPACING_M,
            voxel_m: CityOpts::VOXEL_M,
            model: CityOpts::MODEL.into(),
            sensors_per_site: CityOpts::SENSORS_PER_SITE,
            budget: None,
            price: None,
            method: CityOpts::METHOD,
            resume: false,
            shard: None,
        }
    }
}

/// `DIR/city-plan.json`: the settings and the junctions of a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CityPlan {
    /// The roadsight that wrote it.
    pub version: String,
    /// The extract.
    pub osm: PathBuf,
    /// The area's `[min_lon, min_lat, max_lon, max_lat]`.
    pub area_bounds: [f64; 4],
    /// The area's polygons (`[lon, lat]` rings, each polygon's outline first), when it was
    /// given as `--polygon`; empty for a `--bbox`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub area_polygons: Vec<Vec<Vec<[f64; 2]>>>,
    /// Signals closer than this are one junction, metres.
    pub radius_m: f64,
    /// Half the side of each site's square, metres.
    pub site_radius_m: f64,
    /// Point spacing, metres.
    pub spacing_m: f64,
    /// Voxel edge, metres.
    pub voxel_m: f64,
    /// The sensor model.
    pub model: String,
    /// Sensors per site at most.
    pub sensors_per_site: usize,
    /// Sensors in all, if limited.
    pub budget: Option<usize>,
    /// The price of one sensor, if given.
    pub price: Option<f64>,
    /// How each site is placed: `greedy`, `exact`, `ga` or `cmaes`.
    pub method: MethodName,
    /// The junctions, by id.
    pub junctions: Vec<Junction>,
}

/// One sensor of a site, in the greedy order the city takes them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CitySensor {
    /// Its label.
    pub label: String,
    /// Its model.
    pub model: String,
    /// Its pose in the site's frame (east-north-up metres around the junction's centre).
    pub pose: Pose,
    /// Its longitude and latitude, degrees.
    pub lon_lat: [f64; 2],
    /// LO it adds to the site's sensors before it.
    pub gain: usize,
}

/// `DIR/sites/ID/site.json`: a finished site.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SiteRun {
    /// The junction.
    pub junction: Junction,
    /// Its sensors in greedy order.
    pub sensors: Vec<CitySensor>,
    /// LO of the first 1, 2, ... sensors.
    pub lo_by_count: Vec<usize>,
    /// No `k` candidates reach more LO than entry `k - 1` (greedy and exact; empty for GA and
    /// CMA-ES sites, which have no bound).
    pub bounds: Vec<f64>,
    /// Voxels of the site's space.
    pub voxels: usize,
    /// Mount candidates the placement chose from (greedy, exact), or poses walked (GA, CMA-ES).
    pub candidates: usize,
    /// What answered: `greedy`, `exact`, `ga` or `cmaes`.
    pub answered_by: String,
    /// Seconds the site took.
    pub elapsed_s: f64,
}

pub use super::outputs::{CityRow, CityRun};

/// The plan's settings and junctions, written to `DIR/city-plan.json` (an existing plan there
/// must have the same settings).
///
/// # Errors
/// Bad input (the extract, the area, a setting), an area without signals, or a plan in `DIR`
/// made with other settings.
pub fn prepare(opts: &CityOpts, out: &Path, ctx: &Ctx<'_>) -> Result<CityPlan> {
    check(opts)?;
    prepare_parsed(opts, out, &read_extract(&opts.osm, ctx)?)
}

/// The extract at `path`, its reading shown as a stage.
fn read_extract(path: &Path, ctx: &Ctx<'_>) -> Result<Osm> {
    let stage = Stage::new(ctx.observer, "reading the extract", None);
    let osm = crate::site::osm::read_osm(path)?;
    stage.done(1);
    Ok(osm)
}

/// `given`, or the extract read from `path` when the caller has none.
fn extract<'a>(given: Option<&'a Osm>, path: &Path) -> Result<Cow<'a, Osm>> {
    Ok(match given {
        Some(o) => Cow::Borrowed(o),
        None => Cow::Owned(crate::site::osm::read_osm(path)?),
    })
}

/// The settings a plan refuses before reading its extract.
fn check(opts: &CityOpts) -> Result<()> {
    if opts.sensors_per_site == 0 {
        return Err(Error::Input("--sensors-per-site must be at least 1".into()));
    }
    use crate::placement::Method;
    use crate::plan::MethodKind;
    if !matches!(
        opts.method.kind(),
        MethodKind::Pose(_) | MethodKind::Candidates(Method::Greedy | Method::Exact)
    ) {
        return Err(Error::Input(format!(
            "--method: a city plan places each site with greedy, exact (on its poles), or one of {} (over its space)",
            crate::optimize::registry::names().join(", ")
        )));
    }
    if let Some((i, n)) = opts.shard
        && (n == 0 || i >= n)
    {
        return Err(Error::Input(format!(
            "--shard {i}/{n}: give I/N with 0 <= I < N"
        )));
    }
    crate::sensor::preset(&opts.model)?;
    Ok(())
}

/// Why an area holds no junction, of three causes a user can act on: the area misses the
/// extract (and, when its latitudes and longitudes swapped would meet it, says so), or it
/// meets the extract and holds no signal (and how many the extract has elsewhere).
fn no_junctions(osm: &Osm, area: &city::Area, path: &Path) -> Error {
    let p = path.display();
    let mut ext = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for &[lon, lat] in osm.nodes.values() {
        ext = [
            ext[0].min(lon),
            ext[1].min(lat),
            ext[2].max(lon),
            ext[3].max(lat),
        ];
    }
    if osm.nodes.is_empty() {
        return Error::Input(format!("{p}: the extract holds no node; check the file"));
    }
    let meets = |a: [f64; 4]| a[0] <= ext[2] && a[2] >= ext[0] && a[1] <= ext[3] && a[3] >= ext[1];
    let b = area.bounds();
    let spans = format!(
        "the extract spans longitudes {:.4} to {:.4}, latitudes {:.4} to {:.4}",
        ext[0], ext[2], ext[1], ext[3]
    );
    if !meets(b) {
        let swapped = [b[1], b[0], b[3], b[2]];
        if meets(swapped) {
            return Error::Input(format!(
                "{p}: the area lies outside the extract, but would meet it with latitude and longitude swapped ({spans}): --bbox takes MINLON,MINLAT,MAXLON,MAXLAT, e.g. --bbox={},{},{},{}",
                swapped[0], swapped[1], swapped[2], swapped[3]
            ));
        }
        return Error::Input(format!(
            "{p}: the area (longitudes {} to {}, latitudes {} to {}) lies outside the extract ({spans}); give an area inside it, or an extract that covers the area",
            b[0], b[2], b[1], b[3]
        ));
    }
    let signals = osm
        .node_tags
        .values()
        .filter(|t| t.get("highway").is_some_and(|h| h == "traffic_signals"))
        .count();
    let elsewhere = if signals == 0 {
        "the extract has none at all: plan an extract that maps its signals".to_string()
    } else {
        format!("the extract has {signals} elsewhere: widen --bbox or --polygon")
    };
    Error::Input(format!(
        "{p}: no node tagged highway=traffic_signals inside the area; {elsewhere}"
    ))
}

/// [`prepare`] with the extract `osm` read already.
fn prepare_parsed(opts: &CityOpts, out: &Path, osm: &Osm) -> Result<CityPlan> {
    let junctions = city::junctions(osm, &opts.area, opts.radius_m)?;
    if junctions.is_empty() {
        return Err(no_junctions(osm, &opts.area, &opts.osm));
    }
    let plan = CityPlan {
        version: env!("CARGO_PKG_VERSION").into(),
        osm: opts.osm.clone(),
        area_bounds: opts.area.bounds(),
        area_polygons: match &opts.area {
            city::Area::Polygons(p) => p.clone(),
            city::Area::BBox(_) => Vec::new(),
        },
        radius_m: opts.radius_m,
        site_radius_m: opts.site_radius_m,
        spacing_m: opts.spacing_m,
        voxel_m: opts.voxel_m,
        model: opts.model.clone(),
        sensors_per_site: opts.sensors_per_site,
        budget: opts.budget,
        price: opts.price,
        method: opts.method,
        junctions,
    };
    let path = out.join(PLAN_FILE);
    if path.exists() {
        let old = read_plan(out)?;
        if old != plan {
            return Err(Error::Input(format!(
                "{}: a plan with other settings or junctions is there ({}); use another --out, or the same flags",
                path.display(),
                differing(&old, &plan)
            )));
        }
        if !opts.resume && opts.shard.is_none() {
            return Err(Error::Input(format!(
                "{} holds a plan already: add --resume to continue it (finished sites are kept), or use another --out",
                out.display()
            )));
        }
    } else {
        super::create_dir(out)?;
        crate::fsutil::write_file(&path, to_json_file(&plan)?.as_bytes())?;
    }
    Ok(plan)
}

/// The searches of GA and CMA-ES sites: their sensors over the site's square, 3 to 8 m up,
/// tilted up to 10 degrees, one after another, at a budget a city can afford (the GA 20 x 15
/// without 2-opt, CMA-ES 300 poses a sensor; edit `sites/ID/scenario.toml` and rerun a site
/// for more).
fn searched(plan: &CityPlan) -> String {
    let r = 0.9 * plan.site_radius_m;
    let mut t = format!(
        "# {n} x {model} searched over the site by {method} (roadsight city plan --method {method}),\n\
         # one after another, 3 to 8 m up.\n",
        n = plan.sensors_per_site,
        model = plan.model,
        method = plan.method.name()
    );
    for k in 1..=plan.sensors_per_site {
        let _ = write!(
            t,
            "[[sensors]]\nname = \"{} #{k}\"\nmodel = \"{}\"\n\
             search = {{ x = [{:.1}, {r:.1}], y = [{:.1}, {r:.1}], z = [3.0, 8.0], roll_deg = [-10.0, 10.0], pitch_deg = [-10.0, 10.0] }}\n\n",
            plan.method.name().to_uppercase(),
            plan.model,
            -r,
            -r,
        );
    }
    t += &format!(
        "[optimize]\nmethod = \"{}\"\nseed = 1\n",
        plan.method.name()
    );
    t += if plan.method == MethodName::GA {
        "population = 20\ngenerations = 15\ntwo_opt = \"off\"\n"
    } else {
        "evaluations = 300\n"
    };
    t
}

/// The first field two plans differ in, for the message.
fn differing(a: &CityPlan, b: &CityPlan) -> String {
    let (a, b) = (serde_json::to_value(a), serde_json::to_value(b));
    if let (Ok(serde_json::Value::Object(a)), Ok(serde_json::Value::Object(b))) = (a, b) {
        for (k, v) in &a {
            if b.get(k) != Some(v) {
                let given = b.get(k).map(ToString::to_string).unwrap_or_default();
                return format!("`{k}` was {v}, now {given}");
            }
        }
    }
    "they differ".into()
}

/// The plan in `out` (`city-plan.json`).
///
/// # Errors
/// [`Error::Input`] when there is none, or it does not parse.
pub fn read_plan(out: &Path) -> Result<CityPlan> {
    let path = out.join(PLAN_FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| {
        Error::Input(format!(
            "{}; run `roadsight city plan ... --out {}` first",
            Error::io(&path, e),
            out.display()
        ))
    })?;
    serde_json::from_str(&text)
        .map_err(|e| Error::parse(&path, Some(e.line()), format!("not a city plan: {e}")))
}

/// The finished site `id` in `out`, if its `site.json` is there.
///
/// # Errors
/// A `site.json` that does not parse.
pub fn read_site(out: &Path, id: &str) -> Result<Option<SiteRun>> {
    let path = out.join("sites").join(id).join("site.json");
    match std::fs::read_to_string(&path) {
        Ok(text) => serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| Error::parse(&path, Some(e.line()), format!("not a finished site: {e}"))),
        Err(_) => Ok(None),
    }
}

/// An observer for one site among many: its own progress is not shown (the city's bar is),
/// cancellation is the city's.
struct Quiet<'a>(&'a dyn Observer);

impl Observer for Quiet<'_> {
    fn cancelled(&self) -> bool {
        self.0.cancelled()
    }
}

/// Builds and places the site of junction `id` of the plan in `out` (`sites/ID/`, `site.json`
/// last): what one shard's loop or one Ray task runs. `osm` is the extract, when the caller
/// has read it already.
///
/// # Errors
/// Bad input (an unknown junction), or what the site's jobs fail with.
pub fn run_site(
    plan: &CityPlan,
    out: &Path,
    id: &str,
    osm: Option<&Osm>,
    ctx: &Ctx<'_>,
) -> Result<SiteRun> {
    let started = std::time::Instant::now();
    let j = plan.junctions.iter().find(|j| j.id == id).ok_or_else(|| {
        Error::Input(format!(
            "no junction {id} in {}",
            out.join(PLAN_FILE).display()
        ))
    })?;
    let dir = out.join("sites").join(id);
    if dir.exists() {
        std::fs::remove_dir_all(&dir).map_err(|e| Error::write(&dir, e))?;
    }
    let osm = extract(osm, &plan.osm)?;
    let osm = osm.as_ref();
    let quiet = Quiet(ctx.observer);
    // The site's placement writes result.json and history.csv; its report, of the sensors
    // the city gives it, is the merge's (`site_reports`).
    let sctx = Ctx {
        observer: &quiet,
        reports: false,
        ..*ctx
    };
    let origin = Origin {
        lat: j.lat,
        lon: j.lon,
        height_m: 0.0,
    };
    let how = super::site::OsmSite {
        site: crate::site::SiteOptions {
            origin,
            radius_m: plan.site_radius_m,
            spacing_m: plan.spacing_m,
        },
        voxel_m: plan.voxel_m,
        model: plan.model.clone(),
        count: plan.sensors_per_site,
        // A pose search searches the site, not its poles.
        sensors_toml: plan.method.is_pose_search().then(|| searched(plan)),
    };
    super::site::from_osm_parsed(osm, &plan.osm, &how, &dir, &sctx)
        .map_err(|e| e.context(format!("junction {id}")))?;
    let scenario = dir.join("scenario.toml");
    let sc = if plan.method.is_pose_search() {
        Scenario::from_file(&scenario)?
    } else {
        // Over the candidates only (no refinement), so that every value has its bound.
        let mut no_refine = toml::Table::new();
        no_refine.insert("refine".into(), toml::Value::Boolean(false));
        Scenario::from_file(&scenario)?.with_optimize(&no_refine)?
    };
    let opts = OptimizeOpts {
        method: Some(plan.method),
        ..OptimizeOpts::default()
    };
    let output = super::optimize::run(&sc, &dir.join("results"), &opts, &sctx)
        .map_err(|e| e.context(format!("junction {id}")))?;
    // The sensors placed, how many candidates, what answered and the bounds of each count.
    let SiteAnswer {
        placed,
        candidates,
        answered_by,
        mut bounds,
        all,
    } = SiteAnswer::of(id, &output)?;
    // The chosen sensors in greedy order: each the one adding the most to those before it.
    let scoring = super::evaluate::Scoring::load(&sc, ctx.limit_bytes)?;
    let eval = scoring.evaluator(Metric::Lo);
    let beams = Beams::new(&crate::sensor::preset(&plan.model)?);
    let sets: Vec<BitGrid> = placed
        .par_iter()
        .map(|p| eval.cover(&beams, &p.pose))
        .collect();
    let order = crate::placement::greedy_order(&sets, scoring.space.voxel_count());
    let lo_by_count: Vec<usize> = order.iter().map(|o| o.total).collect();
    let sensors: Vec<CitySensor> = order
        .iter()
        .map(|o| {
            let p = &placed[o.index];
            CitySensor {
                label: p.label.clone(),
                model: p.model.clone(),
                pose: p.pose,
                lon_lat: origin.to_wgs84(p.pose.x, p.pose.y),
                gain: o.gain,
            }
        })
        .collect();
    // The bounds of counts the greedy gave none for (a budget, several entries): the bound of
    // all the site's sensors holds for fewer too. A GA or CMA-ES site has none.
    if let Some(all) = all {
        bounds.resize(sensors.len(), all);
    }
    for (b, v) in bounds.iter_mut().zip(&lo_by_count) {
        *b = b.max(*v as f64);
    }
    let site = SiteRun {
        junction: j.clone(),
        sensors,
        lo_by_count,
        bounds,
        voxels: scoring.space.voxel_count(),
        candidates,
        answered_by,
        elapsed_s: started.elapsed().as_secs_f64(),
    };
    crate::fsutil::write_file(&dir.join("site.json"), to_json_file(&site)?.as_bytes())?;
    Ok(site)
}

/// What a site's placement answered: the sensors it placed, the candidates (or poses) it
/// scored, the method that answered, and its upper bounds (by count, and of them all).
struct SiteAnswer {
    placed: Vec<SitePlaced>,
    candidates: usize,
    answered_by: String,
    bounds: Vec<f64>,
    all: Option<f64>,
}

/// One sensor a site's placement placed.
struct SitePlaced {
    label: String,
    model: String,
    pose: crate::sensor::Pose,
}

impl SiteAnswer {
    /// The answer of junction `id`'s `output`: a placement over candidates (with bounds) or a
    /// pose search's (its searched sensors, no bounds).
    fn of(id: &str, output: &Output) -> Result<SiteAnswer> {
        let placed = |label: &str, model: &str, pose| SitePlaced {
            label: label.to_string(),
            model: model.to_string(),
            pose,
        };
        match output.result() {
            Some(Outcome::LoPlacement(run)) => Ok(SiteAnswer {
                placed: run
                    .sensors
                    .iter()
                    .map(|s| placed(&s.label, &s.model, s.pose))
                    .collect(),
                candidates: run.candidates,
                answered_by: run.answered_by.clone(),
                bounds: run.upper_bounds_by_count.clone(),
                all: run.upper_bound,
            }),
            Some(Outcome::Pose(run)) => Ok(SiteAnswer {
                placed: run
                    .sensors
                    .iter()
                    .filter(|s| !s.fixed)
                    .map(|s| placed(&s.label, &s.model, s.pose))
                    .collect(),
                candidates: run.evaluations,
                answered_by: run.header.method.clone(),
                bounds: Vec::new(),
                all: None,
            }),
            _ => Err(Error::Input(format!(
                "junction {id}: its placement did not run to its end"
            ))),
        }
    }
}

/// Runs the plan's sites in `out` that `shard` selects (all without one), in parallel within
/// the memory limit, skipping finished ones when `resume`; returns how many ran. `osm` is the
/// extract, when the caller has read it already.
///
/// # Errors
/// As [`run_site`]; the first failing site stops the others after their site.
pub fn run_sites(
    plan: &CityPlan,
    out: &Path,
    shard: Option<(usize, usize)>,
    resume: bool,
    osm: Option<&Osm>,
    ctx: &Ctx<'_>,
) -> Result<usize> {
    let mine: Vec<&Junction> = plan
        .junctions
        .iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|(k, n)| i % n == k))
        .map(|(_, j)| j)
        .collect();
    let mut todo = Vec::new();
    for j in &mine {
        if !(resume && read_site(out, &j.id)?.is_some()) {
            todo.push(*j);
        }
    }
    if todo.is_empty() {
        return Ok(0);
    }
    let osm = extract(osm, &plan.osm)?;
    let osm = osm.as_ref();
    // Sites in flight at once: as many as the memory limit holds (each its space, the
    // workers' scratch and a set per sensor), at most one per core.
    let side = (2.0 * plan.site_radius_m / plan.voxel_m).ceil() as u64;
    let per_site = crate::grid::estimate_bytes([side, side, 64], 1, plan.sensors_per_site + 1);
    let threads = super::evaluate::threads();
    let at_once = ((ctx.limit_bytes / per_site.max(1)) as usize).clamp(1, threads);
    let stage = Stage::new(ctx.observer, "sites", Some(todo.len() as u64)).kept();
    let run = |j: &&Junction| -> Result<()> {
        if ctx.observer.cancelled() {
            return Ok(());
        }
        let site_ctx = Ctx {
            limit_bytes: ctx.limit_bytes / at_once as u64,
            ..*ctx
        };
        let s = run_site(plan, out, &j.id, Some(osm), &site_ctx)?;
        stage.inc(&format!(
            "{}: LO {} with {}",
            j.id,
            thousands(s.lo_by_count.last().copied().unwrap_or(0)),
            super::text::counted(s.sensors.len(), "sensor", "sensors")
        ));
        Ok(())
    };
    let results: Vec<Result<()>> = if at_once == 1 {
        todo.iter().map(run).collect()
    } else {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(at_once)
            .build()
            .map_err(|e| Error::Input(format!("cannot start {at_once} threads: {e}")))?;
        pool.install(|| todo.par_iter().map(run).collect())
    };
    stage.finish();
    for r in results {
        r?;
    }
    Ok(todo.len())
}

/// The budget shared among the finished sites of the plan in `out` (`budget` instead of the
/// plan's), and the city's files: `city.csv`, `city.geojson`, `city.json`, `city.html`.
///
/// # Errors
/// A site of the plan not finished (naming it and how to run it), or a file that cannot be
/// written. `osm` is the extract (for the map's roads), when the caller has read it already.
pub fn merge(
    out: &Path,
    budget: Option<usize>,
    osm: Option<&Osm>,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    let plan = read_plan(out)?;
    let budget = budget.or(plan.budget);
    let mut sites = Vec::new();
    let mut missing = Vec::new();
    for j in &plan.junctions {
        match read_site(out, &j.id)? {
            Some(s) => sites.push(s),
            None => missing.push(j.id.clone()),
        }
    }
    if !missing.is_empty() {
        return Err(Error::Input(format!(
            "{}: {} of {} sites are not finished ({}{}); run their shards, or `roadsight city plan ... --out {} --resume`",
            out.display(),
            missing.len(),
            plan.junctions.len(),
            missing
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join(", "),
            if missing.len() > 5 { ", ..." } else { "" },
            out.display()
        )));
    }
    let gains: Vec<SiteGains> = sites
        .iter()
        .map(|s| SiteGains {
            gains: s.sensors.iter().map(|x| x.gain as f64).collect(),
            bounds: s.bounds.clone(),
        })
        .collect();
    let counts = city::allocate(&gains, budget);
    let total = city::total(&gains, &counts) as usize;
    site_reports(out, &sites, &counts, ctx)?;
    let bounded = sites.iter().all(|s| s.bounds.len() == s.sensors.len());
    let bound = bounded.then(|| city::bound(&gains, budget).max(total as f64));
    let rows: Vec<CityRow> = sites
        .iter()
        .zip(&counts)
        .map(|(s, &k)| CityRow {
            junction: s.junction.id.clone(),
            lat: s.junction.lat,
            lon: s.junction.lon,
            signals: s.junction.signals.len(),
            sensors: k,
            lo: if k == 0 { 0 } else { s.lo_by_count[k - 1] },
            bound: s.bounds.last().copied(),
            bound_given: if k == 0 {
                Some(0.0)
            } else {
                s.bounds.get(k - 1).copied()
            },
            gains: s.sensors[..k]
                .iter()
                .map(|x| x.gain.to_string())
                .collect::<Vec<_>>()
                .join(";"),
        })
        .collect();
    let placed: usize = counts.iter().sum();
    let run = CityRun {
        version: env!("CARGO_PKG_VERSION").into(),
        junctions: sites.len(),
        budget,
        sensors: placed,
        cost: plan.price.map(|p| p * placed as f64),
        total_lo: total,
        bound,
        gap: bound.map(|b| crate::placement::greedy::relative_gap(total as f64, b)),
        sites: rows.clone(),
    };
    write_csv(&out.join("city.csv"), &rows)?;
    crate::fsutil::write_file(
        &out.join("city.geojson"),
        geojson(&sites, &counts).as_bytes(),
    )?;
    crate::fsutil::write_file(&out.join("city.json"), to_json_file(&run)?.as_bytes())?;
    let osm = extract(osm, &plan.osm)?;
    let osm = osm.as_ref();
    crate::fsutil::write_file(
        &out.join("city.html"),
        html(&plan, osm, &sites, &counts, &run, ctx.reports).as_bytes(),
    )?;
    ctx.observer.progress(&Progress {
        stage: "merge",
        step: 1,
        steps: Some(1),
        best: Some(total as f64),
        evaluations: None,
        elapsed_s: 0.0,
        eta_s: None,
        message: "",
        done: true,
        keep: false,
        sensor: None,
        run: None,
    });
    let proof = match (bound, run.gap) {
        (Some(b), Some(g)) => format!(
            "bound {} (gap {:.2} %)",
            thousands(b.round() as usize),
            100.0 * g
        ),
        _ => "no bound (GA and CMA-ES sites have none)".into(),
    };
    let summary = format!(
        "{}, {}{}: LO {} in all, {proof}\n\
         wrote city.csv, city.geojson, city.json and city.html in {} (open city.html; each marker links to its site's report)\n",
        super::text::counted(sites.len(), "junction", "junctions"),
        super::text::counted(placed, "sensor", "sensors"),
        budget
            .map(|b| format!(" of a budget of {b}"))
            .unwrap_or_default(),
        thousands(total),
        out.display()
    );
    done(&summary, Outcome::City(Box::new(run)))
}

/// The folder of a site's report, under `sites/ID/`.
pub const REPORT_DIR: &str = "report";

/// Each site's report of the sensors the city gives it, as `roadsight evaluate --out` writes
/// it (`sites/ID/report/`: report.html, the maps, result.json, the sensors' files; coverage
/// clouds and 3D view only with `ctx.clouds`), where `ctx.reports`; none for a site given no
/// sensor. Reports of an earlier merge (another budget) are removed first.
fn site_reports(out: &Path, sites: &[SiteRun], counts: &[usize], ctx: &Ctx<'_>) -> Result<()> {
    let stage = Stage::new(
        ctx.observer,
        "site reports",
        Some(if ctx.reports { sites.len() as u64 } else { 0 }),
    );
    let quiet = Quiet(ctx.observer);
    let sctx = Ctx {
        observer: &quiet,
        ..*ctx
    };
    for (s, &k) in sites.iter().zip(counts) {
        let dir = out.join("sites").join(&s.junction.id);
        let rep = dir.join(REPORT_DIR);
        if rep.exists() {
            std::fs::remove_dir_all(&rep).map_err(|e| Error::write(&rep, e))?;
        }
        if !ctx.reports {
            continue;
        }
        if k == 0 {
            stage.inc(&format!("{}: no sensor, no report", s.junction.id));
            continue;
        }
        let mut sc = Scenario::from_file(dir.join("scenario.toml"))?;
        sc.sensors = s.sensors[..k]
            .iter()
            .map(|x| {
                Ok(crate::scenario::ScenarioSensor {
                    label: x.label.clone(),
                    model: crate::sensor::preset(&x.model)?,
                    pose: Some(x.pose),
                    search: None,
                    candidates: None,
                    count: None,
                    price: None,
                })
            })
            .collect::<Result<_>>()?;
        super::evaluate::evaluate(&sc, Some(&rep), &sctx)
            .map_err(|e| e.context(format!("junction {}'s report", s.junction.id)))?;
        stage.inc(&format!(
            "{}: {}",
            s.junction.id,
            super::text::counted(k, "sensor", "sensors")
        ));
    }
    Ok(())
}

/// `roadsight city plan`: [`prepare`], [`run_sites`] and, without a shard, [`merge`], the
/// extract read once for the three.
///
/// # Errors
/// As the three.
pub fn plan(opts: &CityOpts, out: &Path, ctx: &Ctx<'_>) -> Result<Output> {
    check(opts)?;
    let osm = read_extract(&opts.osm, ctx)?;
    let plan = prepare_parsed(opts, out, &osm)?;
    let ran = run_sites(&plan, out, opts.shard, opts.resume, Some(&osm), ctx)?;
    if let Some((i, n)) = opts.shard {
        return done(
            &format!(
                "shard {i}/{n}: {ran} sites placed in {}; when every shard is done: roadsight city merge {}\n",
                out.display(),
                out.display()
            ),
            Outcome::Written(super::outputs::Written {
                files: vec![out.join(PLAN_FILE)],
            }),
        );
    }
    merge(out, opts.budget, Some(&osm), ctx)
}

/// The city's sensors as GeoJSON points (WGS84), each with its site, model, pose and gain.
fn geojson(sites: &[SiteRun], counts: &[usize]) -> String {
    let mut c = crate::results::features::Collection::new(None);
    for (s, &k) in sites.iter().zip(counts) {
        for (r, x) in s.sensors[..k].iter().enumerate() {
            let sensor = crate::results::features::CitySensor {
                site: s.junction.id.clone(),
                rank: r + 1,
                model: x.model.clone(),
                pose: x.pose,
                gain: x.gain,
            };
            c.point(x.lon_lat, &sensor);
        }
    }
    c.to_text()
}

/// A colour of the viridis ramp for `t` in [0, 1].
fn ramp(t: f64) -> String {
    const STOPS: [[u8; 3]; 5] = [
        [68, 1, 84],
        [59, 82, 139],
        [33, 145, 140],
        [94, 201, 98],
        [253, 231, 37],
    ];
    let t = t.clamp(0.0, 1.0) * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let c: Vec<u8> = (0..3)
        .map(|a| {
            (f64::from(STOPS[i][a]) * (1.0 - f) + f64::from(STOPS[i + 1][a]) * f).round() as u8
        })
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `city.html`: an SVG map of the area (the extract's roads as the base layer, so nothing is
/// fetched when it is viewed), a marker per site coloured by its LO and linked to its report,
/// and the table of `city.csv`.
fn html(
    plan: &CityPlan,
    osm: &Osm,
    sites: &[SiteRun],
    counts: &[usize],
    run: &CityRun,
    reports: bool,
) -> String {
    // A site's report, where it has one (a site given no sensor has none).
    let link = |id: &str, k: usize, inner: String| {
        if reports && k > 0 {
            format!("<a href=\"sites/{id}/{REPORT_DIR}/report.html\">{inner}</a>")
        } else {
            inner
        }
    };
    let [a, b, c, d] = plan.area_bounds;
    // The area and a site's half side around it, on the local east-north plane.
    let margin = plan.site_radius_m / 111_320.0;
    let (lat0, lon0) = (0.5 * (b + d), 0.5 * (a + c));
    let origin = Origin {
        lat: lat0,
        lon: lon0,
        height_m: 0.0,
    };
    let lo = origin.to_site(a - margin * 2.0, b - margin);
    let hi = origin.to_site(c + margin * 2.0, d + margin);
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    let px = 900.0;
    let scale = px / w.max(1.0);
    let height = (h * scale).ceil();
    let xy = |lon: f64, lat: f64| {
        let p = origin.to_site(lon, lat);
        ((p[0] - lo[0]) * scale, (hi[1] - p[1]) * scale)
    };
    let inside = |lon: f64, lat: f64| {
        lon >= a - 2.0 * margin && lon <= c + 2.0 * margin && lat >= b - margin && lat <= d + margin
    };
    // `[lon, lat]` positions as an SVG `points` list.
    let points = |pts: &[[f64; 2]]| {
        let xy: Vec<String> = pts
            .iter()
            .map(|p| {
                let (x, y) = xy(p[0], p[1]);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        xy.join(" ")
    };
    let mut svg = String::new();
    let _ = write!(
        svg,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{px:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {px:.0} {height:.0}\" role=\"img\" aria-label=\"the city's sites\">\
         <rect width=\"100%\" height=\"100%\" fill=\"#f4f4f0\"/>"
    );
    for way in &osm.ways {
        let Some(kind) = way.tags.get("highway") else {
            continue;
        };
        let width = match kind.as_str() {
            "motorway" | "trunk" | "primary" => 3.0,
            "secondary" | "tertiary" => 2.2,
            "residential" | "unclassified" | "living_street" | "service" => 1.3,
            _ => 0.7,
        };
        let pts: Vec<[f64; 2]> = osm.way_coords(way);
        if !pts.iter().any(|p| inside(p[0], p[1])) {
            continue;
        }
        let _ = write!(
            svg,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"{width}\" stroke-linecap=\"round\"/>",
            points(&pts)
        );
    }
    // The area as given: its polygons' rings, or the box.
    if plan.area_polygons.is_empty() {
        let (x0, y0) = xy(a, d);
        let (x1, y1) = xy(c, b);
        let _ = write!(
            svg,
            "<rect class=\"area\" x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#555\" stroke-dasharray=\"6 4\"/>",
            x1 - x0,
            y1 - y0
        );
    }
    for ring in plan.area_polygons.iter().flatten() {
        let _ = write!(
            svg,
            "<polygon class=\"area\" points=\"{}\" fill=\"none\" stroke=\"#555\" stroke-dasharray=\"6 4\"/>",
            points(ring)
        );
    }
    let los: Vec<usize> = run.sites.iter().map(|r| r.lo).collect();
    let (min, max) = (
        los.iter().copied().min().unwrap_or(0) as f64,
        los.iter().copied().max().unwrap_or(1) as f64,
    );
    for ((s, &k), row) in sites.iter().zip(counts).zip(&run.sites) {
        let (x, y) = xy(s.junction.lon, s.junction.lat);
        let t = if max > min {
            (row.lo as f64 - min) / (max - min)
        } else {
            1.0
        };
        for sensor in &s.sensors[..k] {
            let (sx, sy) = xy(sensor.lon_lat[0], sensor.lon_lat[1]);
            let _ = write!(
                svg,
                "<line x1=\"{x:.1}\" y1=\"{y:.1}\" x2=\"{sx:.1}\" y2=\"{sy:.1}\" stroke=\"#333\" stroke-width=\"0.8\"/><circle cx=\"{sx:.1}\" cy=\"{sy:.1}\" r=\"2.5\" fill=\"#d62728\"/>"
            );
        }
        let id = escape(&s.junction.id);
        let marker = format!(
            "<circle class=\"site\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"8\" fill=\"{fill}\" stroke=\"#222\" stroke-width=\"1.2\"><title>{id}: {sensors}, LO {lo}</title></circle>",
            fill = ramp(t),
            sensors = super::text::counted(k, "sensor", "sensors"),
            lo = thousands(row.lo),
        );
        svg.push_str(&link(&id, k, marker));
    }
    svg.push_str("</svg>");
    let mut table = String::from(
        "<table><tr><th>junction</th><th>lat</th><th>lon</th><th>signals</th><th>sensors</th><th>LO</th><th>bound (given)</th><th>bound (site)</th><th>gains</th></tr>",
    );
    let bound = |b: Option<f64>| b.map_or_else(|| "-".into(), |b| thousands(b.round() as usize));
    for r in &run.sites {
        let id = escape(&r.junction);
        let _ = write!(
            table,
            "<tr><td>{}</td><td>{:.6}</td><td>{:.6}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            link(&id, r.sensors, id.clone()),
            r.lat,
            r.lon,
            r.signals,
            r.sensors,
            thousands(r.lo),
            bound(r.bound_given),
            bound(r.bound),
            escape(&r.gains),
        );
    }
    table.push_str("</table>");
    let legend = format!(
        "<div class=\"legend\">LO of a site's sensors: {min_lo}<span style=\"background:linear-gradient(to right,{},{},{},{},{})\"></span>{max_lo}; red dots: the sensors</div>",
        ramp(0.0),
        ramp(0.25),
        ramp(0.5),
        ramp(0.75),
        ramp(1.0),
        min_lo = thousands(min as usize),
        max_lo = thousands(max as usize)
    );
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>roadsight city plan</title>\
         <style>body{{font:14px sans-serif;margin:16px;color:#222}}table{{border-collapse:collapse;margin-top:12px}}\
         td,th{{border:1px solid #ccc;padding:2px 8px;text-align:right}}td:first-child{{text-align:left}}\
         .legend{{font-size:15px;margin:10px 0}}.legend span{{display:inline-block;width:420px;height:22px;vertical-align:middle;border:1px solid #888;margin:0 8px}}</style></head>\
         <body><h1>City plan: {n}, {k}</h1>\
         <p>LO {total} in all; {proof}{budget}. Roads: OpenStreetMap, (c) OpenStreetMap contributors, ODbL 1.0.</p>\
         {svg}{legend}{table}</body></html>\n",
        n = super::text::counted(sites.len(), "junction", "junctions"),
        k = super::text::counted(run.sensors, "sensor", "sensors"),
        total = thousands(run.total_lo),
        proof = match (run.bound, run.gap) {
            (Some(b), Some(g)) => format!(
                "bound {} (gap {:.2} %)",
                thousands(b.round() as usize),
                100.0 * g
            ),
            _ => "no bound (GA and CMA-ES sites have none)".into(),
        },
        budget = run
            .budget
            .map(|b| format!("; a budget of {b} sensors"))
            .unwrap_or_default(),
    )
}
