//! `wheelroad track …`: the road plan and (at the join with the car) the driving experiment on it.
//! For now one subcommand, `plan`: summary, sampled CSV and the plan-view and curvature PNGs of a
//! plan (docs/track.md). The work is in `wheelroad::road::track`.

use std::io::Write as _;
use std::path::PathBuf;

use anyhow::{Context as _, Result};
use clap::{Args, Subcommand};
use wheelroad::road::track::load_plan;

use crate::cli::plot::track::{over_s_png, plan_view_png};

/// `wheelroad track …`
#[derive(Args)]
pub struct TrackArgs {
    #[command(subcommand)]
    pub cmd: TrackCmd,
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

/// `wheelroad track plan`.
pub fn run(a: &TrackArgs) -> Result<()> {
    match &a.cmd {
        TrackCmd::Plan(p) => plan_cmd(p),
    }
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
