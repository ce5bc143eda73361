//! `wheelroad pavement-load`: argument parsing, checking and output; the work
//! is in the library (`wheelroad::study::pavement`).

use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use clap::Args;
use wheelroad::study::pavement::{self, ClassResult, Config};
use wheelroad::vehicle::tatra815::INTEGRATOR;

use crate::cli::plot;
use crate::cli::progress;
use crate::cli::simulate::{check_output_file, write_atomically};

#[derive(Args)]
pub struct PavementArgs {
    /// Road classes: a range `A-E`, a list `A,C,E`, or one class
    #[arg(long, default_value = "A-E")]
    pub classes: String,
    /// Speed [km/h]
    #[arg(long, default_value_t = 36.0, allow_negative_numbers = true)]
    pub speed: f64,
    /// Seed of the road phases (the same for every class)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Linear (bilateral) tyre law: tyres may pull, no lift-off
    #[arg(long)]
    pub bilateral: bool,
    /// Tyre contact-length filter [m]: the road (generated, or the --profiles sections) averaged over this length (0 = point contact)
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub contact_length: f64,
    /// Sample spacing of the road [m]
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub dx: f64,
    /// Samples per track N (the profile length is N·dx)
    #[arg(long, default_value_t = 10_240)]
    pub samples: usize,
    /// The model's integration method: rk4, or newmark (average acceleration: implicit, unconditionally stable, second order)
    #[arg(long, default_value = "rk4")]
    pub integrator: String,
    /// The model's internal step [s]
    #[arg(long, default_value_t = 5e-4, allow_negative_numbers = true)]
    pub solver_step: f64,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write per-class CSV time histories and force plots into this folder
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Independent road seeds per class (--seed, --seed + 1, …): each statistic as mean ± 95 % CI (Student t) over the seeds, and the fourth-power damage sum; on all cores
    #[arg(long, default_value_t = 1)]
    pub seeds: usize,
    /// A folder of measured profile sections (CSV x,z or x,z_left,z_right), one run each, instead of the ISO 8608 classes
    #[arg(long, conflicts_with = "seeds")]
    pub profiles: Option<PathBuf>,
    /// With --seeds or --profiles: plot each tyre's DLC and road stress factor, mean and 95 % confidence interval, one marker per class (.png or .svg)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// `wheelroad pavement-load`.
pub fn run(a: &PavementArgs) -> Result<()> {
    let classes = pavement::parse_classes(&a.classes).map_err(|e| anyhow::anyhow!("--classes: {e}"))?;
    if !(a.speed.is_finite() && a.speed > 0.0 && a.speed <= 300.0) {
        bail!("--speed {} km/h is out of range: give a speed in (0, 300] km/h", a.speed);
    }
    let cfg = Config {
        classes,
        speed_kmh: a.speed,
        seed: a.seed,
        bilateral: a.bilateral,
        record: a.out.is_some(),
        contact_length: a.contact_length,
        dx: a.dx,
        samples: a.samples,
        integrator: a.integrator.clone(),
        solver_step: a.solver_step,
    };
    let methods: Vec<&str> = INTEGRATOR.items.iter().map(|(n, _)| *n).collect();
    if !methods.contains(&a.integrator.as_str()) {
        bail!("--integrator {}: give {}", a.integrator, methods.join(" or "));
    }
    if let Some(p) = &a.plot {
        if a.seeds < 2 && a.profiles.is_none() {
            bail!("--plot draws the study over several roads: give --seeds N (N ≥ 2) or --profiles DIR (--out plots one run's forces)");
        }
        plot::series::check_extension(p)?;
        check_output_file("--plot", p)?;
    }
    if a.seeds != 1 || a.profiles.is_some() {
        if a.out.is_some() {
            bail!("--out writes the time histories of one run: not with --seeds or --profiles");
        }
        return run_seeds(a, &cfg);
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let mut results = Vec::new();
    for &c in &cfg.classes {
        let bar = progress::bar(2 * cfg.samples as u64, "class {msg} [{bar:40}] {pos}/{len} steps", true)
            .inspect(|b| b.set_message(format!("{c:?}")));
        let r = pavement::run_class(&cfg, c, &mut |done, _| progress::set(&bar, done)).map_err(anyhow::Error::msg)?;
        progress::clear(bar);
        if let Some(dir) = &a.out {
            write_history(&r, dir)?;
            plot::forces_png(&r, &dir.join(format!("pavement_{:?}.png", r.class)))?;
        }
        results.push(r);
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&pavement::to_json(&results))?);
    } else {
        print_tables(&cfg, &results);
        if let Some(dir) = &a.out {
            println!("time histories and plots: {}/pavement_<class>.csv, .png", dir.display());
        }
    }
    Ok(())
}

fn write_history(r: &ClassResult, dir: &Path) -> Result<()> {
    let Some(h) = &r.history else { return Ok(()) };
    let path = dir.join(format!("pavement_{:?}.csv", r.class));
    let f = std::fs::File::create(&path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let err = || format!("cannot write {}", path.display());
    let mut head = vec!["time".to_string(), "x".to_string()];
    head.extend(wheelroad::vehicle::tatra815::TYRES.iter().map(|t| format!("{t}.Fz")));
    head.extend(wheelroad::vehicle::tatra815::TYRES.iter().map(|t| format!("{t}.liftOff")));
    writeln!(w, "{}", head.join(",")).with_context(err)?;
    for i in 0..h.time.len() {
        let mut row = format!("{},{}", h.time[i], h.x[i]);
        for f in h.force[i] {
            row.push_str(&format!(",{f}"));
        }
        for l in h.lift[i] {
            row.push_str(if l { ",1" } else { ",0" });
        }
        writeln!(w, "{row}").with_context(err)?;
    }
    w.flush().with_context(err)?;
    Ok(())
}

fn print_tables(cfg: &Config, results: &[ClassResult]) {
    println!(
        "Tatra 815 pavement load (model code driven directly, not through the FMU): {} km/h, {} tyre law, \
         ISO 8608 w = 2, independent left/right tracks, N = {} × Δx = {} m (periodic), seed {} for every class, {}",
        cfg.speed_kmh,
        if cfg.bilateral { "bilateral (linear)" } else { "unilateral (lift-off)" },
        cfg.samples,
        cfg.dx,
        cfg.seed,
        if cfg.contact_length > 0.0 {
            format!("contact-length filter {} m", cfg.contact_length)
        } else {
            "point contact".to_string()
        }
    );
    println!(
        "communication step Δx/v = {} ms (the road inside the model, at every {}), {} internal step {} ms; \
         settled on the road at t = 0, one profile length of lead-in discarded, statistics over the next",
        cfg.step() * 1e3,
        if cfg.integrator == "newmark" { "Newmark step's end" } else { "RK4 stage" },
        if cfg.integrator == "newmark" { "Newmark" } else { "RK4" },
        cfg.solver_step * 1e3
    );
    for r in results {
        println!();
        println!(
            "class {:?}: S(Ω0) = {:e} m²/(rad/m) at 1 rad/m; track range Δu left {:.2} mm, right {:.2} mm",
            r.class,
            r.s0,
            r.track_range[0] * 1e3,
            r.track_range[1] * 1e3
        );
        println!(
            "{:<11} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7} {:>8} {:>9}",
            "tyre", "static kN", "min kN", "max kN", "range kN", "rms dyn", "p95 kN", "DLC", "stress4", "lift-off"
        );
        for t in &r.tyres {
            println!(
                "{:<11} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>9.3} {:>9.2} {:>7.4} {:>8.4} {:>9.4}",
                t.name,
                t.static_load / 1e3,
                t.min / 1e3,
                t.max / 1e3,
                t.range / 1e3,
                t.rms_dyn / 1e3,
                t.p95 / 1e3,
                t.dlc,
                t.road_stress_factor,
                t.lift_off_share
            );
        }
    }
    println!();
    let first = |tyres: &[usize]| {
        results
            .iter()
            .find(|r| tyres.iter().any(|&j| r.tyres[j].lift_off_share > 0.0))
            .map(|r| format!("class {:?}", r.class))
            .unwrap_or_else(|| "none of these classes".into())
    };
    println!("first lift-off: rear tyres at {}, front tyres at {}", first(&[2, 3, 4, 5]), first(&[0, 1]));
    println!("rms dyn: RMS of F − F_static [kN]; DLC = σ(F)/F_static; stress4 = mean((F/F_static)^4); lift-off: share of time (0–1)");
}

/// `--seeds N` / `--profiles DIR`.
fn run_seeds(a: &PavementArgs, cfg: &Config) -> Result<()> {
    use wheelroad::study::pavement_seeds::{self as seeds, Estimate};
    if a.seeds == 0 {
        bail!("--seeds 0: give at least 1 seed");
    }
    let bar = progress::bar(0, "{elapsed_precise} [{bar:40}] {pos}/{len} runs, ETA {eta}", true);
    let progress = |done: usize, total: usize| {
        if let Some(b) = &bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    };
    let results = match &a.profiles {
        Some(dir) => vec![seeds::run_profiles(cfg, dir, &progress).map_err(anyhow::Error::msg)?],
        None => seeds::run_seeds(cfg, a.seeds, &progress).map_err(anyhow::Error::msg)?,
    };
    progress::clear(bar);
    let over = match &a.profiles {
        Some(d) => format!("the measured sections of {}", d.display()),
        None => format!(
            "{} seeds per class ({} … {}), N = {} samples per track",
            a.seeds,
            cfg.seed,
            cfg.seed + a.seeds as u64 - 1,
            cfg.samples
        ),
    };
    if let Some(p) = &a.plot {
        let title = format!("Tatra 815 at {} km/h over {over}: mean and 95 % confidence interval", cfg.speed_kmh);
        let legend: Vec<String> = results
            .iter()
            .map(|r| match a.profiles {
                Some(_) => format!("{} measured sections", r.runs.len()),
                None => format!("class {} ({} seeds)", r.label, r.runs.len()),
            })
            .collect();
        write_atomically(p, |tmp| plot::seeds::plot(&results, &title, &legend, tmp))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&seeds::to_json(&results))?);
        if let Some(p) = &a.plot {
            eprintln!("plot: {}", p.display());
        }
        return Ok(());
    }
    println!(
        "Tatra 815 pavement load over {over}: {} km/h, {} tyre law, Δx = {} m, {}; mean ± 95 % confidence half-width \
         (Student t over the runs)",
        cfg.speed_kmh,
        if cfg.bilateral { "bilateral (linear)" } else { "unilateral (lift-off)" },
        cfg.dx,
        if cfg.contact_length > 0.0 {
            format!("contact-length filter {} m", cfg.contact_length)
        } else {
            "point contact".into()
        }
    );
    let pm = |e: Estimate, k: f64, d: usize| format!("{:.d$} ± {:.d$}", e.mean / k, e.half_width / k);
    for r in &results {
        println!();
        println!(
            "{} {}: {} runs, evaluated road length L = {:.1} m per tyre",
            if a.profiles.is_some() { "sections" } else { "class" },
            r.label,
            r.runs.len(),
            r.length
        );
        println!(
            "{:<11} {:>9} {:>17} {:>17} {:>17} {:>17} {:>17} {:>12}",
            "tyre", "static kN", "max kN", "rms dyn kN", "p95 kN", "DLC", "stress4", "damage D m"
        );
        for t in &r.tyres {
            println!(
                "{:<11} {:>9.2} {:>17} {:>17} {:>17} {:>17} {:>17} {:>12.1}",
                t.name,
                t.static_load / 1e3,
                pm(t.max, 1e3, 2),
                pm(t.rms_dyn, 1e3, 3),
                pm(t.p95, 1e3, 2),
                pm(t.dlc, 1.0, 4),
                pm(t.road_stress_factor, 1.0, 4),
                t.damage
            );
        }
    }
    println!();
    println!(
        "stress4 = mean((F/F_static)^4); damage D = Σ (F/F_static)^4·Δx over all runs: the road length the static load \
         would damage as much (D/L = mean stress4)"
    );
    if let Some(p) = &a.plot {
        println!("plot: {}", p.display());
    }
    Ok(())
}
