//! The pavement-load study as a measurement (`wheelroad pavement-load
//! --seeds N`, `--profiles DIR`; docs/road-commands.md): N independent road
//! seeds per class (or the sections of a directory of measured profiles),
//! each run as [`pavement::run_class`] does, all runs on all cores (rayon),
//! and per tyre every force statistic as mean ± the half-width of its 95 %
//! confidence interval over the seeds, plus the fourth-power damage sum.
//!
//! - Confidence interval (Student t, the runs independent, each statistic
//!   normal about its mean over roads): x̄ ± t_{0.975, N−1}·s/√N with
//!   s² = Σ(x_i − x̄)²/(N − 1); the half-width shrinks as 1/√N (times the
//!   ratio of the t quantiles);
//! - fourth-power damage sum of tyre j over the whole evaluated road
//!   (the "fourth-power law" of pavement damage, each road point loaded once
//!   by the tyre as it passes; "Dynamic load on pavement — numerical
//!   analysis"): D_j = Σ_runs Σ_k (F_jk / F_static,j)⁴ · Δx_k [m], Δx_k the
//!   road length the tyre covers in step k, i.e. the length of road the static
//!   load would damage as much; D_j / L (L the evaluated length) is the mean
//!   road-stress factor, 1 on a perfectly even road.
//!
//! Measured profiles: each CSV file of the directory (`x, z` or
//! `x, z_left, z_right`, read by [`crate::road::file`]) is one section,
//! taken by the model itself (`road.source = file`); the vehicle starts
//! settled on the section with its rearmost tyre at the first point and
//! drives at the speed until its front axle reaches the last; every step
//! counts (no lead-in: the section is not periodic). [`Config::contact_length`] filters
//! the sections as it filters the generated roads (`road.file.contactLength`, the exact
//! moving average of [`crate::road::file::Averaged`]).

use rayon::prelude::*;

use super::pavement::{self, Config, TyreStats};
use crate::model::Model;
use crate::road::iso8608::RoadClass;
use crate::vehicle::tatra815::{Tatra815, TYRES};

/// t_{0.975, ν} for ν = 1 … 30 (two-sided 95 %).
const T975: [f64; 30] = [
    12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139, 2.200985,
    2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963, 2.079614, 2.073873,
    2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272,
];

/// The 97.5 % quantile of Student's t with `dof` degrees of freedom: the
/// table for ν ≤ 30, above it the Cornish–Fisher expansion about
/// z = 1.959964 (Abramowitz & Stegun 26.7.5; error < 1e-5 for ν > 30).
pub fn t975(dof: usize) -> f64 {
    if dof == 0 {
        return f64::NAN;
    }
    if dof <= 30 {
        return T975[dof - 1];
    }
    let z: f64 = 1.959_963_984_540_054;
    let n = dof as f64;
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * n)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n.powi(3))
}

/// A mean over runs with its 95 % confidence interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    pub mean: f64,
    /// t_{0.975, N−1}·s/√N (NaN for one run).
    pub half_width: f64,
}

/// The estimate of the mean of `x` (see the module documentation).
pub fn estimate(x: &[f64]) -> Estimate {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    if x.len() < 2 {
        return Estimate { mean, half_width: f64::NAN };
    }
    let s = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    Estimate { mean, half_width: t975(x.len() - 1) * s / n.sqrt() }
}

/// One tyre over the runs of a class.
#[derive(Debug, Clone, PartialEq)]
pub struct TyreEstimate {
    pub name: &'static str,
    pub static_load: f64,
    pub min: Estimate,
    pub max: Estimate,
    pub rms_dyn: Estimate,
    pub p95: Estimate,
    pub dlc: Estimate,
    pub road_stress_factor: Estimate,
    pub lift_off_share: Estimate,
    /// Fourth-power damage sum D [m] over all runs.
    pub damage: f64,
}

/// A class (or a directory of sections) over its runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedsResult {
    /// "A"…"H", or "files".
    pub label: String,
    /// The runs: seeds, or section file names.
    pub runs: Vec<String>,
    /// Evaluated road length L over all runs [m] (per tyre it is the same).
    pub length: f64,
    pub tyres: Vec<TyreEstimate>,
    /// The single runs' statistics (run order).
    pub per_run: Vec<Vec<TyreStats>>,
}

fn combine(label: String, runs: Vec<String>, per_run: Vec<(Vec<TyreStats>, f64)>) -> SeedsResult {
    let length: f64 = per_run.iter().map(|(_, l)| l).sum();
    let tyres = (0..TYRES.len())
        .map(|j| {
            let e =
                |f: &dyn Fn(&TyreStats) -> f64| estimate(&per_run.iter().map(|(t, _)| f(&t[j])).collect::<Vec<_>>());
            TyreEstimate {
                name: TYRES[j],
                static_load: per_run[0].0[j].static_load,
                min: e(&|t| t.min),
                max: e(&|t| t.max),
                rms_dyn: e(&|t| t.rms_dyn),
                p95: e(&|t| t.p95),
                dlc: e(&|t| t.dlc),
                road_stress_factor: e(&|t| t.road_stress_factor),
                lift_off_share: e(&|t| t.lift_off_share),
                damage: per_run.iter().map(|(t, l)| t[j].road_stress_factor * l).sum(),
            }
        })
        .collect();
    SeedsResult { label, runs, length, tyres, per_run: per_run.into_iter().map(|(t, _)| t).collect() }
}

/// Every class of `cfg` over the seeds `cfg.seed`, …, `cfg.seed + n − 1`
/// (all runs on the rayon pool); `progress(done, total)` after each run.
pub fn run_seeds(cfg: &Config, n: usize, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<Vec<SeedsResult>, String> {
    if n == 0 {
        return Err("--seeds 0: give at least 1 seed".into());
    }
    cfg.seed.checked_add(n as u64 - 1).filter(|&s| s <= i32::MAX as u64).ok_or_else(|| {
        format!("seeds {} … {} + {n} − 1: the model's road.iso.seed is at most {}", cfg.seed, cfg.seed, i32::MAX)
    })?;
    let jobs: Vec<(RoadClass, u64)> =
        cfg.classes.iter().flat_map(|&c| (0..n as u64).map(move |k| (c, cfg.seed + k))).collect();
    let total = jobs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let length = cfg.samples as f64 * cfg.dx;
    let results: Vec<Result<Vec<TyreStats>, String>> = jobs
        .par_iter()
        .with_max_len(1)
        .map(|&(class, seed)| {
            let c = Config { seed, record: false, ..cfg.clone() };
            let r = pavement::run_class(&c, class, &mut |_, _| {}).map(|r| r.tyres);
            progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, total);
            r.map_err(|e| format!("seed {seed}: {e}"))
        })
        .collect();
    let mut out = Vec::new();
    let mut it = results.into_iter();
    for &class in &cfg.classes {
        let per: Vec<(Vec<TyreStats>, f64)> =
            it.by_ref().take(n).map(|r| r.map(|t| (t, length))).collect::<Result<_, _>>()?;
        let runs = (0..n as u64).map(|k| (cfg.seed + k).to_string()).collect();
        out.push(combine(format!("{class:?}"), runs, per));
    }
    Ok(out)
}

/// One measured section (see the module documentation): per-tyre statistics and the evaluated length [m].
pub fn run_section(cfg: &Config, path: &std::path::Path) -> Result<(Vec<TyreStats>, f64), String> {
    let measured = crate::road::file::read_csv(path).map_err(|e| e.to_string())?;
    let (x_first, x_last) = (measured.x[0], measured.x[measured.x.len() - 1]);
    let file = path.canonicalize().map_err(|e| format!("{}: {e}", path.display()))?;
    let table = Tatra815::table();
    let setup = |x0: f64| -> Result<Tatra815, String> {
        let mut m = Tatra815::default();
        let law = if cfg.bilateral { "bilateral" } else { "unilateral" };
        table.set_choice(&mut m, "tyre.contactLaw", law)?;
        table.set_real(&mut m, "solver.step", cfg.solver_step)?;
        table.set_choice(&mut m, "solver.integrator", &cfg.integrator)?;
        table.set_choice(&mut m, "road.source", "file")?;
        table.set_str(&mut m, "road.file", &file.display().to_string())?;
        table.set_real(&mut m, "road.file.contactLength", cfg.contact_length)?;
        table.set_real(&mut m, "vehicle.x0", x0)?;
        m.set_speed(cfg.speed_kmh / 3.6);
        m.initialize(0.0).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(m)
    };
    let probe = setup(x_first)?;
    let span = x_first - probe.tyre_positions().iter().copied().fold(f64::INFINITY, f64::min);
    let x0 = x_first + span;
    let steps = ((x_last - x0) / cfg.dx).floor();
    if steps.is_nan() || steps < 16.0 {
        return Err(format!(
            "{}: the section ({x_first} … {x_last} m) is shorter than the vehicle ({span:.2} m) plus 16 steps of {} m",
            path.display(),
            cfg.dx
        ));
    }
    let mut m = setup(x0)?;
    let fz0 = m.static_loads();
    let h = cfg.step();
    let n = steps as usize;
    let (mut force, mut lift) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for k in 0..n {
        m.do_step(k as f64 * h, h).map_err(|e| format!("{}, t = {} s: {e}", path.display(), k as f64 * h))?;
        force.push(m.tyre_forces());
        lift.push(m.lift_off());
    }
    let tyres = pavement::tyres_stats(&fz0, &force, &lift);
    Ok((tyres, n as f64 * cfg.dx))
}

/// Every `.csv` section of `dir` (in file-name order) on the rayon pool.
pub fn run_profiles(
    cfg: &Config,
    dir: &std::path::Path,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<SeedsResult, String> {
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("--profiles {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("csv")))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("--profiles {}: no .csv profile in the folder", dir.display()));
    }
    let total = files.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let per: Vec<(Vec<TyreStats>, f64)> = files
        .par_iter()
        .with_max_len(1)
        .map(|p| {
            let r = run_section(cfg, p);
            progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, total);
            r
        })
        .collect::<Result<_, _>>()?;
    let runs =
        files.iter().map(|p| p.file_name().map_or(String::new(), |f| f.to_string_lossy().into_owned())).collect();
    Ok(combine("files".into(), runs, per))
}

/// The documented JSON of `--seeds` / `--profiles` (forces in kN, lengths in m).
pub fn to_json(results: &[SeedsResult]) -> serde_json::Value {
    let est = |e: Estimate, k: f64| serde_json::json!({"mean": e.mean / k, "ci95": e.half_width / k});
    serde_json::json!({"classes": results.iter().map(|r| serde_json::json!({
        "class": r.label,
        "runs": r.runs,
        "length_m": r.length,
        "tyres": r.tyres.iter().map(|t| serde_json::json!({
            "name": t.name,
            "static_kN": t.static_load / 1e3,
            "min_kN": est(t.min, 1e3),
            "max_kN": est(t.max, 1e3),
            "rms_dyn_kN": est(t.rms_dyn, 1e3),
            "p95_kN": est(t.p95, 1e3),
            "dlc": est(t.dlc, 1.0),
            "road_stress_factor": est(t.road_stress_factor, 1.0),
            "lift_off_share": est(t.lift_off_share, 1.0),
            "damage_m": t.damage,
        })).collect::<Vec<_>>(),
    })).collect::<Vec<_>>()})
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles() {
        assert_eq!(t975(1), 12.706205);
        // the expansion joins the table: t(30) = 2.042272, t(60) = 2.000298, t(120) = 1.979930
        assert!((t975(31) - 2.039513).abs() < 2e-5, "{}", t975(31));
        assert!((t975(60) - 2.000298).abs() < 1e-5);
        assert!((t975(120) - 1.979930).abs() < 1e-5);
        let e = estimate(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.mean, 2.5);
        assert!((e.half_width - 3.182446 * (5.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-12);
    }
}
