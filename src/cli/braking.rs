//! `wheelroad braking` and `wheelroad braking --compare`: argument checking and output; the runs are
//! in the library (`wheelroad::study::braking`, the Mis2 model code with the Magic Formula tyre).

use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use clap::Args;
use wheelroad::study::braking::{self, CompareRow, Config, RoadKind, Run, TABLE_SPEEDS};
use wheelroad::tyre::friction::lamm_herring;

use crate::cli::plot;
use crate::cli::progress;
use crate::cli::surface_args::SurfaceArgs;

/// `wheelroad braking …`
#[derive(Args)]
pub struct BrakingArgs {
    /// Initial speed [km/h]
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub speed: f64,
    /// Road: flat, uneven (stochastic-uneven: pot-holes and bumps) or iso (an ISO 8608 class)
    #[arg(long, default_value = "flat")]
    pub surface: String,
    // --unevenness, --path-const and --class (src/cli/surface_args.rs)
    #[command(flatten)]
    pub road: SurfaceArgs,
    /// Seed of the road
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Road friction scale μ_s (multiplies the tyre's grip)
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub mu_scale: f64,
    /// Friction law μ(V): constant, lamm-herring, stribeck-simplified (μ0 0.7, V_s 80 km/h)
    #[arg(long, default_value = "constant")]
    pub friction: String,
    /// Brake torque level [N·m] (default: 1.5 × the torque that locks the wheel on a flat road at that μ)
    #[arg(long, allow_negative_numbers = true)]
    pub brake_torque: Option<f64>,
    /// Ramp time of the brake torque from 0 to its level [s]
    #[arg(long, default_value_t = 0.2, allow_negative_numbers = true)]
    pub brake_rise: f64,
    /// Hold the slip at the tyre's peak κ with a slip controller instead of the fixed torque
    #[arg(long)]
    pub abs: bool,
    /// Tyre property file (.tir); default: the built-in truck tyre
    #[arg(long)]
    pub tir: Option<PathBuf>,
    /// The source's matrix: flat and 5/10/20 % unevenness × μ_s 1.0/0.8 × three friction laws, and the inverted Stribeck study
    #[arg(long)]
    pub compare: bool,
    /// Seeds per uneven case of --compare
    #[arg(long, default_value_t = 5)]
    pub seeds: usize,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write the time histories (CSV) and plots (PNG) into this folder
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn config(a: &BrakingArgs) -> Result<Config> {
    let class = a.road.road_class()?;
    let road = match a.surface.as_str() {
        "flat" => RoadKind::Flat,
        "uneven" => RoadKind::Uneven { unevenness: a.road.unevenness, path_const: a.road.path_const },
        "iso" => RoadKind::Iso(class),
        s => bail!("--surface '{s}': give flat, uneven or iso"),
    };
    a.road.check_uneven()?;
    if let Some(t) = &a.tir {
        if !t.is_file() {
            bail!("--tir {}: no such file", t.display());
        }
    }
    let friction = braking::law_of_name(&a.friction).map_err(anyhow::Error::msg)?;
    let c = Config {
        speed_kmh: a.speed,
        road,
        seed: a.seed,
        mu_scale: a.mu_scale,
        friction,
        brake_torque: a.brake_torque,
        brake_rise: a.brake_rise,
        abs: a.abs,
        tir: a.tir.as_ref().map(|p| std::fs::canonicalize(p).unwrap_or_else(|_| p.clone())),
        hold: 0.0,
    };
    c.validate().map_err(|e| anyhow::anyhow!("{e}"))?;
    Ok(c)
}

/// `wheelroad braking`.
pub fn run(a: &BrakingArgs) -> Result<()> {
    let c = config(a)?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    if a.compare {
        return compare(a, &c);
    }
    let r = braking::run(&c).map_err(|e| anyhow::anyhow!("braking run: {e}"))?;
    if a.json {
        let mut v = serde_json::to_value(r.summary)?;
        let o = v.as_object_mut().context("summary is an object")?;
        for (k, val) in settings(a, &c) {
            o.insert(k.into(), val);
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print_run(&r, a);
    }
    if let Some(dir) = &a.out {
        for f in write_run(&r, dir)? {
            if !a.json {
                println!("wrote {}", f.display());
            }
        }
    }
    Ok(())
}

fn settings(a: &BrakingArgs, c: &Config) -> Vec<(&'static str, serde_json::Value)> {
    use serde_json::json;
    vec![
        ("speed_kmh", json!(c.speed_kmh)),
        ("surface", json!(c.road.name())),
        ("unevenness", json!(if matches!(c.road, RoadKind::Uneven { .. }) { a.road.unevenness } else { 0.0 })),
        ("path_const_m", json!(a.road.path_const)),
        ("class", json!(if matches!(c.road, RoadKind::Iso(_)) { Some(a.road.class.clone()) } else { None })),
        ("seed", json!(c.seed)),
        ("mu_scale", json!(c.mu_scale)),
        ("friction", json!(a.friction)),
        ("abs", json!(c.abs)),
    ]
}

fn print_run(r: &Run, a: &BrakingArgs) {
    let s = &r.summary;
    println!(
        "braking from {} km/h on {} (μ_s {}, friction {}{}), Mis2 with the Magic Formula tyre, engine declutched",
        a.speed,
        r.config.road.name(),
        a.mu_scale,
        a.friction,
        if a.abs { ", ABS at the peak slip" } else { "" }
    );
    println!(
        "tyre at the static load {:.0} N: peak grip {:.3} at κ = {:.3}, sliding grip (κ = −1) {:.3}",
        s.fz_static_n, r.slide_peak.1, r.slide_peak.2, r.slide_peak.0
    );
    if !s.stopped {
        println!("note: no standstill within {} s", braking::MAX_TIME);
    }
    let rows: [(&str, String); 14] = [
        ("brake torque [N·m]", format!("{:.0}", s.brake_torque_nm)),
        ("stopping distance [m]", format!("{:.2}", s.stopping_distance_m)),
        ("stopping time [s]", format!("{:.3}", s.stopping_time_s)),
        ("mean deceleration [m/s²]", format!("{:.3}", s.mean_decel_ms2)),
        ("grip |F_x|/F_z mean [-]", format!("{:.4}", s.grip_mean)),
        ("grip |F_x|/F_z max [-]", format!("{:.4}", s.grip_max)),
        ("slip κ min [-]", format!("{:.4}", s.kappa_min)),
        ("wheel locked", format!("{}", s.wheel_locked)),
        ("R_e min / max [m]", format!("{:.4} / {:.4}", s.re_min_m, s.re_max_m)),
        ("R_e std [mm]", format!("{:.3}", s.re_std_m * 1e3)),
        ("F_z static [N]", format!("{:.0}", s.fz_static_n)),
        ("F_z min / max [N]", format!("{:.0} / {:.0}", s.fz_min_n, s.fz_max_n)),
        ("F_z std [N]", format!("{:.0}", s.fz_std_n)),
        ("lift-off share [-]", format!("{:.4}", s.lift_off_share)),
    ];
    for (k, v) in rows {
        println!("  {k:<28}{v:>20}");
    }
}

/// The CSV of a run and its plots over the distance.
fn write_run(r: &Run, dir: &Path) -> Result<Vec<PathBuf>> {
    let label = match r.config.road {
        RoadKind::Flat => "flat".to_string(),
        RoadKind::Uneven { unevenness, .. } => format!("uneven{:.0}_seed{}", unevenness * 100.0, r.config.seed),
        RoadKind::Iso(c) => format!("iso{c:?}_seed{}", r.config.seed),
    };
    let csv = dir.join(format!("braking_{label}.csv"));
    let f = std::fs::File::create(&csv).with_context(|| format!("cannot write {}", csv.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let err = || format!("cannot write {}", csv.display());
    writeln!(w, "{}", braking::COLUMNS.join(",")).with_context(err)?;
    for s in &r.samples {
        let v = s.values().map(|x| x.to_string());
        writeln!(w, "{}", v.join(",")).with_context(err)?;
    }
    w.flush().with_context(err)?;
    let col = |f: fn(&braking::Sample) -> f64| -> Vec<f64> { r.samples.iter().map(f).collect() };
    let x = col(|s| s.x);
    let png = dir.join(format!("braking_{label}.png"));
    plot::stacked_png(
        &png,
        &format!("braking on {label}: speed, grip, slip, rolling radius, load over the distance [m]"),
        &x,
        &[
            ("v [km/h]", vec![("v", col(|s| s.v * 3.6))]),
            ("grip [-]", vec![("|F_x|/F_z", col(|s| s.grip)), ("μ(V) of the law", col(|s| s.mu_law))]),
            ("κ [-]", vec![("κ", col(|s| s.kappa))]),
            ("R_e [mm]", vec![("R_e", col(|s| s.re * 1e3))]),
            ("F_z [kN]", vec![("F_z", col(|s| s.fz / 1e3))]),
        ],
    )?;
    Ok(vec![csv, png])
}

/// `wheelroad braking --compare`.
fn compare(a: &BrakingArgs, c: &Config) -> Result<()> {
    let total_runs = 6 + 18 * a.seeds.max(1);
    let bar = progress::bar(total_runs as u64, "{bar:40} {pos}/{len} braking runs, {elapsed} (eta {eta})", !a.json);
    let rows = braking::compare(c, a.seeds, &|d, _| progress::set(&bar, d as u64))
        .map_err(|e| anyhow::anyhow!("braking --compare: {e}"))?;
    progress::clear(bar);
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "runs": rows, "table_speeds_kmh": TABLE_SPEEDS }))?
        );
    } else {
        println!(
            "braking from {} km/h{}; uneven cases: path_const 30 mm, mean ± spread over {} seeds",
            c.speed_kmh,
            if c.abs { " with ABS" } else { "" },
            a.seeds
        );
        println!(
            "{:<8}{:>6}{:>6} {:<20}{:>18}{:>16}{:>10}{:>12}{:>10}",
            "surface", "i", "μ_s", "friction", "distance [m]", "grip mean", "decel", "F_z std [N]", "μ0 inv"
        );
        for r in &rows {
            println!(
                "{:<8}{:>6.2}{:>6.2} {:<20}{:>10.2} ± {:<5.2}{:>8.4} ± {:<5.3}{:>8.3}{:>12.0}{:>10.4}",
                r.surface,
                r.unevenness,
                r.mu_scale,
                r.friction,
                r.stopping_distance_m,
                r.stopping_distance_spread_m,
                r.grip_mean,
                r.grip_mean_spread,
                r.mean_decel_ms2,
                r.fz_std_n,
                r.inverted_mu0
            );
        }
        println!(
            "\ninverted Stribeck μ = μ0·exp(−V/80 km/h) per condition at V [km/h] (+: above Lamm–Herring, −: below)"
        );
        print!("{:<42}", "condition");
        for v in TABLE_SPEEDS {
            print!("{v:>10.0}");
        }
        println!();
        print!("{:<42}", "Lamm–Herring");
        for v in TABLE_SPEEDS {
            print!("{:>10.3}", lamm_herring(v));
        }
        println!();
        for r in &rows {
            print!("{:<42}", label(r));
            for (k, mu) in r.inverted_mu.iter().enumerate() {
                let sign = if *mu >= r.lamm_herring[k] { '+' } else { '-' };
                print!("{:>9.3}{sign}", mu);
            }
            println!();
        }
    }
    if let Some(dir) = &a.out {
        let files = write_compare(&rows, dir)?;
        if !a.json {
            for f in files {
                println!("wrote {}", f.display());
            }
        }
    }
    Ok(())
}

fn label(r: &CompareRow) -> String {
    format!("{} i={:.2} μ_s={:.1} {}", r.surface, r.unevenness, r.mu_scale, r.friction)
}

/// The inverted Stribeck curves of every condition against Lamm–Herring over 0–120 km/h (one PNG
/// per friction law and μ_s, as the source's Figs 28–31) and the table as CSV.
fn write_compare(rows: &[CompareRow], dir: &Path) -> Result<Vec<PathBuf>> {
    let csv = dir.join("braking_compare.csv");
    let mut w = std::io::BufWriter::new(
        std::fs::File::create(&csv).with_context(|| format!("cannot write {}", csv.display()))?,
    );
    let err = || format!("cannot write {}", csv.display());
    write!(w, "surface,unevenness,mu_scale,friction,seeds,stopping_distance_m,stopping_distance_spread_m,grip_mean,grip_mean_spread,mean_decel_ms2,fz_std_N,inverted_mu0").with_context(err)?;
    for v in TABLE_SPEEDS {
        write!(w, ",mu_{v:.0}kmh").with_context(err)?;
    }
    writeln!(w).with_context(err)?;
    for r in rows {
        write!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            r.surface,
            r.unevenness,
            r.mu_scale,
            r.friction,
            r.seeds,
            r.stopping_distance_m,
            r.stopping_distance_spread_m,
            r.grip_mean,
            r.grip_mean_spread,
            r.mean_decel_ms2,
            r.fz_std_n,
            r.inverted_mu0
        )
        .with_context(err)?;
        for mu in &r.inverted_mu {
            write!(w, ",{mu}").with_context(err)?;
        }
        writeln!(w).with_context(err)?;
    }
    w.flush().with_context(err)?;
    let mut files = vec![csv];
    let v: Vec<f64> = (0..=120).map(f64::from).collect();
    let mut groups: Vec<(f64, String)> = Vec::new();
    for r in rows {
        if !groups.iter().any(|(m, f)| *m == r.mu_scale && *f == r.friction) {
            groups.push((r.mu_scale, r.friction.clone()));
        }
    }
    for (mu, fr) in groups {
        let labels: Vec<String> = rows
            .iter()
            .filter(|r| r.mu_scale == mu && r.friction == fr)
            .map(|r| format!("{} i={:.2}", r.surface, r.unevenness))
            .collect();
        let mut series: Vec<(&str, Vec<f64>)> = vec![("Lamm–Herring", v.iter().map(|&x| lamm_herring(x)).collect())];
        for (r, l) in rows.iter().filter(|r| r.mu_scale == mu && r.friction == fr).zip(&labels) {
            series.push((l.as_str(), v.iter().map(|&x| r.inverted_mu0 * (-x / braking::VS_KMH).exp()).collect()));
        }
        let png = dir.join(format!("braking_inverted_stribeck_mu{:.0}_{fr}.png", mu * 10.0));
        plot::stacked_png(
            &png,
            &format!("inverted Stribeck μ0·exp(−V/80 km/h) vs Lamm–Herring, μ_s {mu}, law {fr}; V [km/h]"),
            &v,
            &[("μ [-]", series)],
        )?;
        files.push(png);
    }
    Ok(files)
}
