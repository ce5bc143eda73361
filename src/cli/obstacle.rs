//! `wheelroad obstacle` and `wheelroad obstacle --compare`: argument
//! checking and output; the runs are in the library
//! (`wheelroad::study::obstacle`, the MIS-2 model code).

use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use clap::Args;
use wheelroad::study::obstacle::{self, Config, Gear, Obstacle, Run};

use crate::cli::plot;
use crate::cli::progress;

/// `wheelroad obstacle …`
#[derive(Args)]
pub struct ObstacleArgs {
    /// The obstacle: ramp-up, ramp-down, step, plank, pot-hole, roof, sine
    #[arg(long)]
    pub surface: Option<String>,
    /// Peak height [m] (pot-hole: its depth, positive). Defaults: step 0.05; ramp 0.2; plank, pot-hole, roof 0.05; sine 0.02 (amplitude)
    #[arg(long, allow_negative_numbers = true)]
    pub height: Option<f64>,
    /// Length [m]: ramp run (default 2, i.e. 10 % for 0.2 m), plank 0.3, pot-hole 0.5, roof 0.5, sine wave length 2 (3 waves)
    #[arg(long, allow_negative_numbers = true)]
    pub length: Option<f64>,
    /// Initial speed [km/h]
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Gear: 3 (i = 20.5) or 5 (i = 5.5)
    #[arg(long, conflicts_with = "ratio")]
    pub gear: Option<u32>,
    /// Overall gear ratio i (instead of --gear)
    #[arg(long, allow_negative_numbers = true)]
    pub ratio: Option<f64>,
    /// Sprung mass M0 [kg] (default 5000)
    #[arg(long, allow_negative_numbers = true)]
    pub mass: Option<f64>,
    /// Constant engine torque [N·m] (default 0; M_ref = 1000 N·m is only the reference of drive stress)
    #[arg(long, allow_negative_numbers = true)]
    pub torque: Option<f64>,
    /// Run the source's set side by side: ramp-up (3rd, 10 km/h), step (3rd, 10), step (3rd, 20), step (5th, 10), ramp-down (3rd, 5)
    #[arg(long)]
    pub compare: bool,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write each run's time histories (CSV) and the source's two figure panels (PNG) into this folder
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn config(a: &ObstacleArgs) -> Result<Config> {
    let Some(s) = &a.surface else {
        bail!("give --surface ramp-up|ramp-down|step|plank|pot-hole|roof|sine (or --compare for the source's set)");
    };
    let obstacle = Obstacle::parse(s).map_err(|e| anyhow::anyhow!("--surface: {e}"))?;
    let gear = match (a.gear, a.ratio) {
        (Some(3) | None, None) => Gear::Third,
        (Some(5), None) => Gear::Fifth,
        (Some(g), None) => {
            bail!("--gear {g} is not a gear of the model: give 3 (i = 20.5) or 5 (i = 5.5), or --ratio I")
        }
        (None, Some(i)) => Gear::Ratio(i),
        (Some(_), Some(_)) => bail!("give either --gear or --ratio, not both"),
    };
    let cfg = Config {
        obstacle,
        height: a.height,
        length: a.length,
        speed_kmh: a.speed.unwrap_or(10.0),
        gear,
        mass: a.mass,
        torque: a.torque.unwrap_or(0.0),
    };
    if obstacle == Obstacle::Step && a.length.is_some() {
        bail!("--length has no meaning for a step (its height is --height)");
    }
    cfg.validate().map_err(|e| anyhow::anyhow!("{e}"))?;
    Ok(cfg)
}

/// `wheelroad obstacle`.
pub fn run(a: &ObstacleArgs) -> Result<()> {
    let configs = if a.compare {
        let given: Vec<&str> = [
            ("--surface", a.surface.is_some()),
            ("--height", a.height.is_some()),
            ("--length", a.length.is_some()),
            ("--speed", a.speed.is_some()),
            ("--gear", a.gear.is_some()),
            ("--ratio", a.ratio.is_some()),
            ("--mass", a.mass.is_some()),
            ("--torque", a.torque.is_some()),
        ]
        .iter()
        .filter(|(_, g)| *g)
        .map(|(n, _)| *n)
        .collect();
        if !given.is_empty() {
            bail!("--compare runs the source's fixed set and takes only --json and --out; remove {}", given.join(", "));
        }
        obstacle::compare_set()
    } else {
        vec![config(a)?]
    };
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let mut runs = Vec::new();
    for cfg in &configs {
        let bar = progress::bar(1000, "{msg} [{bar:40}] {percent}% of the distance", true)
            .inspect(|b| b.set_message(cfg.label()));
        let r = obstacle::run(cfg, &mut |x, end| progress::set(&bar, (1000.0 * (x / end).clamp(0.0, 1.0)) as u64))
            .map_err(|e| anyhow::anyhow!("{}: {e}", cfg.label()))?;
        progress::clear(bar);
        if let Some(dir) = &a.out {
            write_csv(&r, &dir.join(format!("obstacle_{}.csv", r.config.label())))?;
            plot::obstacle_pngs(&r, dir)?;
        }
        runs.push(r);
    }
    if a.json {
        let v: Vec<serde_json::Value> = runs.iter().map(obstacle::to_json).collect();
        let out = if a.compare { serde_json::json!({ "runs": v }) } else { v[0].clone() };
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        print_table(&runs);
        if let Some(dir) = &a.out {
            println!(
                "time histories and plots: {}/obstacle_<run>.csv, obstacle_<run>_a.png, obstacle_<run>_b.png",
                dir.display()
            );
        }
    }
    Ok(())
}

fn write_csv(r: &Run, path: &Path) -> Result<()> {
    let f = std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let err = || format!("cannot write {}", path.display());
    write!(w, "{}", r.history.columns.join(",")).with_context(err)?;
    for row in &r.history.rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        write!(w, "\n{}", cells.join(",")).with_context(err)?;
    }
    w.flush().with_context(err)?;
    Ok(())
}

fn print_table(runs: &[Run]) {
    println!(
        "MIS-2 obstacle runs (the model code driven directly): wheel centre from x = 0 in static equilibrium, obstacle at x = 1 m, \
         run to 3 m after it (or 30 s), 1 ms steps, RK4 0.1 ms"
    );
    println!(
        "{:<24} {:>6} {:>7} {:>7} {:>7} {:>9} {:>7} {:>9} {:>9} {:>9} {:>8}",
        "run", "gear", "v0", "v_end", "v_min", "|M_S|max", "at x", "F_RX min", "F_RY max", "|M_C|max", "lift-off"
    );
    println!(
        "{:<24} {:>6} {:>7} {:>7} {:>7} {:>9} {:>7} {:>9} {:>9} {:>9} {:>8}",
        "", "", "km/h", "km/h", "km/h", "N·m", "m", "kN", "kN", "N·m", ""
    );
    for r in runs {
        let (h, l) = r.config.geometry();
        let s = &r.summary;
        let name = match r.config.obstacle {
            Obstacle::Step => format!("{} {h} m", r.config.obstacle.name()),
            _ => format!("{} {h} x {l} m", r.config.obstacle.name()),
        };
        println!(
            "{:<24} {:>6} {:>7.2} {:>7.2} {:>7.2} {:>9.1} {:>7.3} {:>9.2} {:>9.2} {:>9.1} {:>8}",
            name,
            r.config.gear.label(),
            s.speed_start_kmh,
            s.speed_end_kmh,
            s.speed_min_kmh,
            s.clutch_torque_max_nm,
            s.clutch_torque_max_x_m,
            s.fx_min_n / 1e3,
            s.fy_max_n / 1e3,
            s.contact_moment_max_nm,
            if s.lift_off { "yes" } else { "no" }
        );
    }
    println!("M_S: clutch-shaft torque (M_ref = 1000 N·m); F_RX, F_RY: force of the road on the wheel; M_C = R·F_T: contact moment");
}
