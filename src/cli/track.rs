//! `wheelroad track …`: the driving experiment on a road plan and the plan itself (docs/track.md).
//!
//! - `wheelroad track [--track …] [--surface …] …`: TrackDriver.fmu's driver and Car.fmu's car run
//!   in-process as the master runs `track_c1.ssp` (`wheelroad::vehicle::track_system`); the
//!   figures of the run, `--out` the time histories and the charts over s;
//! - `wheelroad track --compare`: the grip source's six cases in parallel, one table, overlaid charts;
//! - `wheelroad track plan`: summary, sampled CSV and the plan-view and curvature PNGs of a plan
//!   (`wheelroad::road::track`).

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{bail, Context as _, Result};
use clap::{Args, Subcommand};
use rayon::prelude::*;
use wheelroad::road::track::{load_plan, Plan};
use wheelroad::vehicle::track_system::{self, Run, Settings, Surface, GEAR, STEP};

use crate::cli::plot::track::{over_s_png, plan_view_png, Panel};
use crate::cli::progress;
use crate::cli::surface_args::SurfaceArgs;

/// `wheelroad track …`
#[derive(Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct TrackArgs {
    #[command(subcommand)]
    pub cmd: Option<TrackCmd>,
    #[command(flatten)]
    pub run: RunArgs,
}

/// `wheelroad track [--compare]`: the run of the driver and the car on the plan.
#[derive(Args)]
pub struct RunArgs {
    /// The plan: c1 (the built-in 2500 m C1 road) or a plan CSV file (docs/track.md)
    #[arg(long, default_value = "c1")]
    pub track: String,
    /// Surface: smooth, uneven (stochastic-uneven: pot-holes and bumps) or iso (an ISO 8608 class)
    #[arg(long, default_value = "smooth")]
    pub surface: String,
    // --unevenness, --path-const and --class (src/cli/surface_args.rs)
    #[command(flatten)]
    pub road: SurfaceArgs,
    /// Road friction scale μ_s (multiplies the tyres' grip)
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub mu_scale: f64,
    /// Seed of the surface
    #[arg(long, default_value_t = 1)]
    pub seed: u32,
    /// The driver's lateral acceleration a_y,max of its speed plan [m/s²]
    #[arg(long, default_value_t = 7.0, allow_negative_numbers = true)]
    pub ay_max: f64,
    /// The driver's preview time T_p [s]
    #[arg(long, default_value_t = 0.4, allow_negative_numbers = true)]
    pub preview: f64,
    /// Stop time [s]; the run ends at the plan's end (an error if it is not reached by then,
    /// unless --stop is given)
    #[arg(long, allow_negative_numbers = true)]
    pub stop: Option<f64>,
    /// The grip source's six cases (ideal 1, ideal 2, μ_s 0.8, μ_s 0.8 with 5/10/20 % unevenness) in parallel
    #[arg(long)]
    pub compare: bool,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write the time histories (CSV) and the charts over s (PNG) into this folder
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Subcommand)]
pub enum TrackCmd {
    /// The road plan: summary, sampled CSV, plan view and curvature diagram (PNG)
    Plan(PlanArgs),
}

/// `wheelroad track plan`
#[derive(Args)]
pub struct PlanArgs {
    /// The plan: c1 (the built-in 2500 m C1 road) or a plan CSV file (docs/track.md)
    #[arg(long, default_value = "c1")]
    pub track: String,
    /// Output folder for plan.csv, plan_view.png and curvature.png
    #[arg(long, default_value = "track-plan")]
    pub out: PathBuf,
    /// Sample spacing of plan.csv [m]
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub ds: f64,
}

/// `wheelroad track [plan]`.
pub fn run(a: &TrackArgs) -> Result<()> {
    match &a.cmd {
        Some(TrackCmd::Plan(p)) => plan_cmd(p),
        None if a.run.compare => compare_cmd(&a.run),
        None => run_cmd(&a.run),
    }
}

fn settings(a: &RunArgs) -> Result<Settings> {
    let class = a.road.road_class()?;
    let surface = match a.surface.as_str() {
        "smooth" => Surface::Smooth,
        "uneven" => Surface::Uneven { unevenness: a.road.unevenness, path_const: a.road.path_const },
        "iso" => Surface::Iso(class),
        s => bail!("--surface '{s}': give smooth, uneven or iso"),
    };
    a.road.check_uneven()?;
    if !(a.ay_max > 0.0 && a.ay_max.is_finite()) {
        bail!("--ay-max {} m/s2 must be > 0", a.ay_max);
    }
    if !(a.preview > 0.0 && a.preview.is_finite()) {
        bail!("--preview {} s must be > 0", a.preview);
    }
    if !(a.mu_scale > 0.0 && a.mu_scale <= 10.0) {
        bail!("--mu-scale {} must be in (0, 10]", a.mu_scale);
    }
    if let Some(t) = a.stop {
        if !(t > 0.0 && t.is_finite()) {
            bail!("--stop {t} s must be > 0");
        }
    }
    // A plan file is taken as given (relative to the working directory), named in full.
    let track = if a.track == "c1" {
        a.track.clone()
    } else {
        load_plan(&a.track, None).with_context(|| format!("--track {}", a.track))?;
        std::fs::canonicalize(&a.track).map(|p| p.display().to_string()).unwrap_or_else(|_| a.track.clone())
    };
    let s = Settings {
        track,
        surface,
        mu_scale: a.mu_scale,
        seed: a.seed,
        ay_max: a.ay_max,
        preview_time: a.preview,
        stop: a.stop.unwrap_or(track_system::STOP),
    };
    s.check().map_err(anyhow::Error::msg)?;
    Ok(s)
}

/// Every setting of a run, as JSON keys with units.
fn settings_json(s: &Settings) -> serde_json::Value {
    let (i, pc, class) = match s.surface {
        Surface::Smooth => (0.0, 0.0, None),
        Surface::Uneven { unevenness, path_const } => (unevenness, path_const, None),
        Surface::Iso(c) => (0.0, 0.0, Some(format!("{c:?}"))),
    };
    serde_json::json!({
        "track": s.track,
        "surface": s.surface.name(),
        "unevenness": i,
        "path_const_m": pc,
        "class": class,
        "mu_scale": s.mu_scale,
        "seed": s.seed,
        "driver_ay_max_ms2": s.ay_max,
        "preview_time_s": s.preview_time,
        "stop_s": s.stop,
        "step_s": STEP,
        "gear": GEAR,
    })
}

fn run_json(r: &Run) -> Result<serde_json::Value> {
    let mut v = serde_json::to_value(r.summary)?;
    if let (Some(o), serde_json::Value::Object(set)) = (v.as_object_mut(), settings_json(&r.settings)) {
        o.extend(set);
    }
    Ok(v)
}

fn bar(len: f64, json: bool, what: &str) -> Option<indicatif::ProgressBar> {
    let template = format!("{{bar:40}} {{pos}}/{{len}} m {what}, {{elapsed}} (eta {{eta}})");
    progress::bar(len.round().max(1.0) as u64, &template, !json)
}

fn run_cmd(a: &RunArgs) -> Result<()> {
    let s = settings(a)?;
    let plan = load_plan(&s.track, None).with_context(|| format!("--track {}", s.track))?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let b = bar(plan.length(), a.json, "driven");
    let t0 = std::time::Instant::now();
    let r = track_system::run(&s, a.stop.is_none(), &|x| progress::set(&b, x.max(0.0) as u64))
        .map_err(|e| anyhow::anyhow!("track run: {e}"))?;
    progress::clear(b);
    let wall = t0.elapsed().as_secs_f64();
    let mut written = Vec::new();
    if let Some(dir) = &a.out {
        written = write_run(dir, &plan, &r)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&run_json(&r)?)?);
    } else {
        print_run(&r, wall);
        for p in &written {
            println!("wrote {}", p.display());
        }
    }
    Ok(())
}

fn print_run(r: &Run, wall: f64) {
    let s = &r.settings;
    let m = &r.summary;
    let surface = match s.surface {
        Surface::Smooth => "smooth".to_string(),
        Surface::Uneven { unevenness, path_const } => {
            format!(
                "stochastic-uneven {:.0} %, path_const {:.0} mm, seed {}",
                unevenness * 100.0,
                path_const * 1e3,
                s.seed
            )
        }
        Surface::Iso(c) => format!("ISO 8608 class {c:?}, seed {}", s.seed),
    };
    println!(
        "track {}: {surface}, μ_s {}, driver a_y,max {} m/s², preview {} s; gear {GEAR}, step {STEP} s ({wall:.1} s wall)",
        s.track, s.mu_scale, s.ay_max, s.preview_time
    );
    let rows: [(&str, String); 17] = [
        ("distance", format!("{:.1} m", m.distance_m)),
        ("time", format!("{:.2} s", m.time_s)),
        ("speed max / mean", format!("{:.2} / {:.2} km/h", m.speed_max_kmh, m.speed_mean_kmh)),
        ("lateral offset max", format!("{:.3} m", m.lateral_offset_max_m)),
        ("a wheel left the lane", format!("{}", m.left_lane)),
        ("|a_y| max", format!("{:.2} m/s²", m.ay_max_ms2)),
        ("a_x min", format!("{:.2} m/s²", m.ax_min_ms2)),
        ("a_x max", format!("{:.2} m/s²", m.ax_max_ms2)),
        ("|yaw rate| max", format!("{:.4} rad/s", m.yaw_rate_max_rads)),
        ("|roll rate| max", format!("{:.4} rad/s", m.roll_rate_max_rads)),
        ("|v_y| max", format!("{:.4} m/s", m.vy_max_ms)),
        ("v_z std", format!("{:.5} m/s", m.vz_std_ms)),
        ("|κ| max", format!("{:.4}", m.kappa_abs_max)),
        ("|α| max", format!("{:.4} rad", m.alpha_abs_max_rad)),
        ("R_e std", format!("{:.3} mm", m.re_std_m * 1e3)),
        ("F_z std", format!("{:.1} N", m.fz_std_N)),
        ("lane", format!("{} m, centre {} m", r.lane_width, r.lane_centre)),
    ];
    for (k, v) in rows {
        println!("  {k:<24}{v}");
    }
}

/// `v` sampled at the stations `s` (the car's, non-decreasing up to jitter) on the grid `grid`:
/// linear between the samples around each grid point; the end values held outside the run.
fn resample(s: &[f64], v: &[f64], grid: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(grid.len());
    let mut k = 0;
    for &g in grid {
        while k < s.len() && s[k] < g {
            k += 1;
        }
        out.push(if k == 0 {
            v.first().copied().unwrap_or(0.0)
        } else if k >= s.len() {
            v[s.len() - 1]
        } else {
            let (s0, s1) = (s[k - 1], s[k]);
            let f = if s1 > s0 { (g - s0) / (s1 - s0) } else { 1.0 };
            v[k - 1] + f * (v[k] - v[k - 1])
        });
    }
    out
}

/// One chart over s: file name, title, panels of (y label, [(series label, column, scale)]).
type Chart = (&'static str, &'static str, Vec<(&'static str, Vec<(String, String, f64)>)>);

fn wheel_series(q: &str, scale: f64) -> Vec<(String, String, f64)> {
    wheelroad::vehicle::car::params::WHEELS
        .iter()
        .map(|w| (w.to_string(), format!("Car.wheel.{w}.{q}"), scale))
        .collect()
}

/// The source's charts over s (each with the curvature diagram above it).
fn charts() -> Vec<Chart> {
    let one = |label: &str, col: &str, scale: f64| vec![(label.to_string(), col.to_string(), scale)];
    vec![
        (
            "speed.png",
            "longitudinal speed",
            vec![(
                "speed [km/h]",
                vec![
                    ("v_x".to_string(), "Car.chassis.vx".to_string(), 3.6),
                    ("planned".to_string(), "Driver.driver.vPlan".to_string(), 3.6),
                ],
            )],
        ),
        (
            "velocities.png",
            "vertical and lateral velocity",
            vec![("v_z [m/s]", one("v_z", "Car.chassis.vz", 1.0)), ("v_y [m/s]", one("v_y", "Car.chassis.vy", 1.0))],
        ),
        (
            "rates.png",
            "roll and yaw rate",
            vec![
                ("roll rate [rad/s]", one("p", "Car.chassis.rollRate", 1.0)),
                ("yaw rate [rad/s]", one("r", "Car.chassis.yawRate", 1.0)),
            ],
        ),
        (
            "accelerations.png",
            "longitudinal and lateral acceleration",
            vec![("a_x [m/s²]", one("a_x", "Car.chassis.ax", 1.0)), ("a_y [m/s²]", one("a_y", "Car.chassis.ay", 1.0))],
        ),
        (
            "wheel_forces.png",
            "wheel forces",
            vec![
                ("F_z [kN]", wheel_series("Fz", 1e-3)),
                ("F_y [kN]", wheel_series("Fy", 1e-3)),
                ("F_x [kN]", wheel_series("Fx", 1e-3)),
            ],
        ),
        ("rolling_radius.png", "rolling radius", vec![("R_e [mm]", wheel_series("Re", 1e3))]),
        (
            "slip.png",
            "slip",
            vec![
                ("κ [-]", wheel_series("kappa", 1.0)),
                ("α [deg]", wheel_series("alpha", 180.0 / std::f64::consts::PI)),
            ],
        ),
    ]
}

/// The panels' data of one chart: (y label, [(series label, values on the s grid)]).
type Series<'a> = Vec<(&'a str, Vec<(String, Vec<f64>)>)>;

fn write_csv(path: &Path, r: &Run) -> Result<()> {
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?,
    );
    let head: Vec<String> =
        std::iter::once("time [s]".to_string()).chain(r.columns.iter().map(|(c, u)| format!("{c} [{u}]"))).collect();
    writeln!(f, "{}", head.join(","))?;
    for row in &r.rows {
        let t: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        writeln!(f, "{}", t.join(","))?;
    }
    f.flush()?;
    Ok(())
}

fn write_run(dir: &Path, plan: &Plan, r: &Run) -> Result<Vec<PathBuf>> {
    let csv = dir.join("track.csv");
    write_csv(&csv, r)?;
    let mut written = vec![csv];
    let s = r.column("Car.road.s").unwrap_or_default();
    let end = s.iter().copied().fold(0.0_f64, f64::max).min(plan.length());
    let grid: Vec<f64> = (0..=end.floor() as usize).map(|k| k as f64).collect();
    for (file, title, panels) in charts() {
        let data: Series<'_> = panels
            .iter()
            .map(|(label, series)| {
                let v = series
                    .iter()
                    .map(|(name, col, k)| {
                        let c: Vec<f64> = r.column(col).unwrap_or_default().iter().map(|x| x * k).collect();
                        (name.clone(), resample(&s, &c, &grid))
                    })
                    .collect();
                (*label, v)
            })
            .collect();
        let panels: Vec<Panel<'_>> =
            data.iter().map(|(l, v)| (*l, v.iter().map(|(n, x)| (n.as_str(), x.clone())).collect())).collect();
        let path = dir.join(file);
        over_s_png(
            &path,
            &format!("{} on {}: {title} over s", case_label(&r.settings), plan.name),
            plan,
            &grid,
            &panels,
        )?;
        written.push(path);
    }
    Ok(written)
}

fn case_label(s: &Settings) -> String {
    match s.surface {
        Surface::Smooth => format!("smooth, μ_s {}", s.mu_scale),
        Surface::Uneven { unevenness, path_const } => {
            format!("uneven {} %, {} mm, μ_s {}", unevenness * 100.0, path_const * 1e3, s.mu_scale)
        }
        Surface::Iso(c) => format!("ISO class {c:?}, μ_s {}", s.mu_scale),
    }
}

fn compare_cmd(a: &RunArgs) -> Result<()> {
    let base = settings(a)?;
    let plan = load_plan(&base.track, None).with_context(|| format!("--track {}", base.track))?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let cases = track_system::compare_cases(&base);
    let done: Vec<AtomicU64> = cases.iter().map(|_| AtomicU64::new(0)).collect();
    let b = bar(plan.length() * cases.len() as f64, a.json, "driven (6 cases)");
    let t0 = std::time::Instant::now();
    let until_end = a.stop.is_none();
    let runs: Vec<Result<Run, String>> = cases
        .par_iter()
        .enumerate()
        .map(|(k, (name, s))| {
            track_system::run(s, until_end, &|x| {
                done[k].store(x.max(0.0) as u64, Ordering::Relaxed);
                progress::set(&b, done.iter().map(|d| d.load(Ordering::Relaxed)).sum());
            })
            .map_err(|e| format!("case {name}: {e}"))
        })
        .collect();
    progress::clear(b);
    let wall = t0.elapsed().as_secs_f64();
    let runs: Vec<Run> = runs.into_iter().collect::<Result<_, String>>().map_err(anyhow::Error::msg)?;
    let mut written = Vec::new();
    if let Some(dir) = &a.out {
        written = write_compare(dir, &plan, &cases, &runs)?;
    }
    if a.json {
        let rows: Vec<serde_json::Value> = cases
            .iter()
            .zip(&runs)
            .map(|((name, _), r)| {
                let mut v = run_json(r)?;
                if let Some(o) = v.as_object_mut() {
                    o.insert("case".into(), serde_json::Value::String(name.to_string()));
                }
                Ok(v)
            })
            .collect::<Result<_>>()?;
        println!("{}", serde_json::to_string_pretty(&serde_json::json!({ "cases": rows, "wall_s": wall }))?);
    } else {
        println!(
            "track {}: the grip source's cases, driver a_y,max {} m/s², preview {} s, gear {GEAR} ({:.1} s wall on {} threads)",
            base.track,
            base.ay_max,
            base.preview_time,
            wall,
            rayon::current_num_threads()
        );
        println!(
            "{:<16}{:>9}{:>8}{:>9}{:>9}{:>9}{:>6}{:>8}{:>7}{:>7}{:>8}{:>8}{:>9}{:>8}{:>8}{:>8}{:>9}{:>9}",
            "case",
            "dist m",
            "t s",
            "vmax",
            "vmean",
            "n max m",
            "out",
            "ay m/s²",
            "ax min",
            "ax max",
            "r rad/s",
            "p rad/s",
            "vy m/s",
            "vz std",
            "|κ|max",
            "|α|max",
            "Re std mm",
            "Fz std N"
        );
        for ((name, _), r) in cases.iter().zip(&runs) {
            let m = &r.summary;
            println!(
                "{:<16}{:>9.1}{:>8.2}{:>9.2}{:>9.2}{:>9.3}{:>6}{:>8.2}{:>7.2}{:>7.2}{:>8.4}{:>8.4}{:>9.4}{:>8.4}{:>8.4}{:>8.4}{:>9.3}{:>9.1}",
                name,
                m.distance_m,
                m.time_s,
                m.speed_max_kmh,
                m.speed_mean_kmh,
                m.lateral_offset_max_m,
                if m.left_lane { "yes" } else { "no" },
                m.ay_max_ms2,
                m.ax_min_ms2,
                m.ax_max_ms2,
                m.yaw_rate_max_rads,
                m.roll_rate_max_rads,
                m.vy_max_ms,
                m.vz_std_ms,
                m.kappa_abs_max,
                m.alpha_abs_max_rad,
                m.re_std_m * 1e3,
                m.fz_std_N
            );
        }
        println!(
            "(speeds in km/h; uneven cases path_const {} mm, seed {})",
            track_system::COMPARE_PATH_CONST * 1e3,
            base.seed
        );
        for p in &written {
            println!("wrote {}", p.display());
        }
    }
    Ok(())
}

fn write_compare(dir: &Path, plan: &Plan, cases: &[(&'static str, Settings)], runs: &[Run]) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for ((name, _), r) in cases.iter().zip(runs) {
        let slug: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
        let p = dir.join(format!("track_{slug}.csv"));
        write_csv(&p, r)?;
        written.push(p);
    }
    let grid: Vec<f64> = (0..=plan.length().floor() as usize).map(|k| k as f64).collect();
    let ss: Vec<Vec<f64>> = runs.iter().map(|r| r.column("Car.road.s").unwrap_or_default()).collect();
    for (file, title, panels) in charts() {
        // Overlaid: one series per case; a per-wheel quantity of the front-left wheel, the planned speed left out.
        let data: Series<'_> = panels
            .iter()
            .map(|(label, series)| {
                let (_, col, k) = &series[0];
                let v = cases
                    .iter()
                    .zip(runs)
                    .zip(&ss)
                    .map(|(((name, _), r), s)| {
                        let c: Vec<f64> = r.column(col).unwrap_or_default().iter().map(|x| x * k).collect();
                        (name.to_string(), resample(s, &c, &grid))
                    })
                    .collect();
                (*label, v)
            })
            .collect();
        let panels: Vec<Panel<'_>> =
            data.iter().map(|(l, v)| (*l, v.iter().map(|(n, x)| (n.as_str(), x.clone())).collect())).collect();
        let wheel =
            if ["wheel", "rolling", "slip"].iter().any(|p| file.starts_with(p)) { " (front-left wheel)" } else { "" };
        let path = dir.join(format!("compare_{file}"));
        over_s_png(&path, &format!("{}: {title} over s, the six cases{wheel}", plan.name), plan, &grid, &panels)?;
        written.push(path);
    }
    Ok(written)
}

fn plan_cmd(a: &PlanArgs) -> Result<()> {
    if !(a.ds > 0.0 && a.ds.is_finite()) {
        anyhow::bail!("--ds = {} m must be > 0", a.ds);
    }
    let plan = load_plan(&a.track, None).with_context(|| format!("--track {}", a.track))?;
    if a.ds > plan.length() {
        anyhow::bail!("--ds = {} m is longer than the plan ({} m)", a.ds, plan.length());
    }
    std::fs::create_dir_all(&a.out).with_context(|| format!("cannot create {}", a.out.display()))?;
    let st = plan.sample(a.ds);
    let csv = a.out.join("plan.csv");
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(&csv).with_context(|| format!("cannot write {}", csv.display()))?,
    );
    writeln!(f, "s_m,x_m,y_m,heading_rad,curvature_1pm,cross_slope_pct,left_edge_x_m,left_edge_y_m,right_edge_x_m,right_edge_y_m")?;
    let half = 0.5 * plan.lane_width;
    for p in &st {
        let (lx, ly) = p.offset(plan.lane_offset + half);
        let (rx, ry) = p.offset(plan.lane_offset - half);
        writeln!(f, "{},{},{},{},{},{},{},{},{},{}", p.s, p.x, p.y, p.psi, p.kappa, p.q * 100.0, lx, ly, rx, ry)?;
    }
    f.flush()?;
    let view = a.out.join("plan_view.png");
    plan_view_png(&plan, &view)?;
    let curv = a.out.join("curvature.png");
    let s: Vec<f64> = st.iter().map(|p| p.s).collect();
    let q: Vec<f64> = st.iter().map(|p| p.q * 100.0).collect();
    let bank: Vec<f64> = st.iter().map(|p| p.bank().to_degrees()).collect();
    over_s_png(
        &curv,
        &format!("Road plan {}: curvature and superelevation over s", plan.name),
        &plan,
        &s,
        &[("cross slope [%] / bank [deg]", vec![("cross slope q (+ falls left)", q), ("bank angle", bank)])],
    )?;
    let end = plan.at(plan.length());
    println!(
        "track {}: {:.1} m, {} segments, lane {} m (centre {} m from the reference line), limit {:.0} km/h",
        plan.name,
        plan.length(),
        plan.segments.len(),
        plan.lane_width,
        plan.lane_offset,
        plan.speed_limit * 3.6
    );
    println!(
        "  end at x = {:.1} m, y = {:.1} m, heading {:.1} deg; min radius {:.1} m",
        end.x,
        end.y,
        end.psi.to_degrees(),
        plan.min_radius()
    );
    println!("  bends:");
    for b in plan.bends() {
        println!(
            "    s {:7.1} – {:7.1} m: {:5} R_min {:6.1} m, cross slope {:+.1} %, v(a_y 7 m/s2) {:.0} km/h",
            b.s0,
            b.s1,
            if b.left { "left" } else { "right" },
            b.min_radius,
            b.q * 100.0,
            (7.0 * b.min_radius).sqrt() * 3.6
        );
    }
    println!("wrote {}, {}, {}", csv.display(), view.display(), curv.display());
    Ok(())
}
