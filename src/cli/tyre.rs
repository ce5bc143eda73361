//! `wheelroad tyre eval|curves|check`: the steady-state Magic Formula (MF 5.2 / PAC2002) of a `.tir`
//! property file or of a built-in tyre, from the command line (docs/tyre.md).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context as _, Result};
use plotters::prelude::*;
use wheelroad::tyre::friction::lambda_mu;
use wheelroad::tyre::mf::{self, peak_mu, slip_stiffness, steady_state, Curves, SlipInput, TyreParams};
use wheelroad::tyre::tir::TirReport;

use crate::cli::friction::FrictionLawArgs;
use crate::cli::plot::{init_font, COLORS};

#[derive(Debug, clap::Args)]
pub struct TyreArgs {
    #[command(subcommand)]
    pub cmd: TyreCmd,
}

#[derive(Debug, clap::Subcommand)]
pub enum TyreCmd {
    /// Steady-state forces and moments at one operating point (combined slip, MF 5.2 / PAC2002)
    Eval(EvalArgs),
    /// Characteristic curves (F_x–κ, F_y–α, M_z–α, combined slip, R_e–F_z) as CSV and PNG
    Curves(CurvesArgs),
    /// Read a .tir file and print the parse report and key figures
    Check(CheckArgs),
}

/// Which tyre: a property file, or a built-in one (default: the truck tyre).
#[derive(Debug, clap::Args)]
pub struct TyreSource {
    /// The .tir property file (MF 5.2 / PAC2002); default: the built-in truck tyre 315/80 R22.5
    #[arg(long, value_name = "FILE", conflicts_with = "builtin")]
    pub tir: Option<PathBuf>,
    /// A built-in tyre instead of a file: truck (315/80 R22.5) or car (245/40 R18)
    #[arg(long, value_name = "NAME")]
    pub builtin: Option<String>,
}

impl TyreSource {
    /// The tyre and its report; the report's warnings (unknown keys, ...) go to stderr.
    fn load(&self) -> Result<(TyreParams, TirReport)> {
        let (p, r) = match (&self.tir, &self.builtin) {
            (Some(path), _) => TyreParams::from_file(path)?,
            (None, Some(name)) => TyreParams::builtin(name)
                .ok_or_else(|| anyhow!("--builtin {name}: unknown built-in tyre (known: truck, car)"))?,
            (None, None) => TyreParams::builtin("truck").ok_or_else(|| anyhow!("the built-in truck tyre"))?,
        };
        for w in r.warning_lines() {
            eprintln!("warning: {w}");
        }
        Ok((p, r))
    }
}

#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    #[command(flatten)]
    pub tyre: TyreSource,
    /// Vertical load F_z [N] (≥ 0; limited to the file's [FZMIN, FZMAX] inside the formula)
    #[arg(long, allow_negative_numbers = true)]
    pub fz: f64,
    /// Longitudinal slip κ [1]
    #[arg(long, allow_negative_numbers = true)]
    pub kappa: f64,
    /// Slip angle α [rad]
    #[arg(long, allow_negative_numbers = true)]
    pub alpha: f64,
    /// Camber γ [rad]
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub gamma: f64,
    /// Forward speed V_x [m/s] (rolling resistance; default: the file's LONGVL)
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    #[command(flatten)]
    pub grip: GripArgs,
    /// Print only JSON on stdout: {"Fz","kappa","alpha","gamma","Fx","Fy","Mz","My","Mx","Re"} (SI)
    #[arg(long)]
    pub json: bool,
}

/// The road's grip: what multiplies the file's LMUX / LMUY (λ_μx, λ_μy of the formula): the road's
/// friction scale μ_s and a friction law, λ_μ = μ_s · μ_law(V) / μ_file (docs/friction.md).
#[derive(Debug, clap::Args)]
pub struct GripArgs {
    /// Road friction scale μ_s: multiplies the grip (1 = the file as measured, or the law as it is) [1]
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub mu_scale: f64,
    #[command(flatten)]
    pub friction: FrictionLawArgs,
}

impl GripArgs {
    /// (λ_μx, λ_μy) for tyre `p` at wheel speed `vx` [m/s]: μ_s with the `constant` law, else
    /// μ_s · μ_law(V) / (PDX1·LMUX) and μ_s · μ_law(V) / (PDY1·LMUY), V = |vx| in km/h.
    fn lambdas(&self, p: &TyreParams, vx: f64) -> Result<(f64, f64)> {
        let s = self.mu_scale;
        if !(s.is_finite() && s >= 0.0) {
            bail!("--mu-scale {s}: must be a finite number ≥ 0 (1 = the file's friction)");
        }
        let law = self.friction.law()?;
        let v_kmh = vx.abs() * 3.6;
        Ok((lambda_mu(&law, s, v_kmh, p.mu_file_x()), lambda_mu(&law, s, v_kmh, p.mu_file_y())))
    }
}

#[derive(Debug, clap::Args)]
pub struct CurvesArgs {
    #[command(flatten)]
    pub tyre: TyreSource,
    /// Loads F_z [N], comma separated (default: 0.5, 1, 1.5, 2 × FNOMIN)
    #[arg(long, value_delimiter = ',', value_name = "N,...", allow_negative_numbers = true)]
    pub fz: Vec<f64>,
    /// Output folder for the CSV and PNG files
    #[arg(long, default_value = "tyre_curves")]
    pub out: PathBuf,
    /// Points per curve
    #[arg(long, default_value_t = 1000)]
    pub points: usize,
}

#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// The .tir property file
    pub file: PathBuf,
}

/// Dispatches `wheelroad tyre …`.
pub fn run(a: &TyreArgs) -> Result<()> {
    match &a.cmd {
        TyreCmd::Eval(e) => eval(e),
        TyreCmd::Curves(c) => curves(c),
        TyreCmd::Check(c) => check(c),
    }
}

fn finite(name: &str, v: f64, unit: &str) -> Result<()> {
    if !v.is_finite() {
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        bail!("{name} {v}{unit}: not a finite number");
    }
    Ok(())
}

/// The eval JSON: exactly these keys in this order, SI values.
pub fn eval_json(s: &SlipInput, f: &mf::TyreForces, re: f64) -> String {
    let kv = [
        ("Fz", s.fz),
        ("kappa", s.kappa),
        ("alpha", s.alpha),
        ("gamma", s.gamma),
        ("Fx", f.fx),
        ("Fy", f.fy),
        ("Mz", f.mz),
        ("My", f.my),
        ("Mx", f.mx),
        ("Re", re),
    ];
    let body: Vec<String> = kv.iter().map(|(k, v)| format!("\"{k}\": {}", serde_json::Value::from(*v))).collect();
    format!("{{{}}}", body.join(", "))
}

fn eval(a: &EvalArgs) -> Result<()> {
    finite("--fz", a.fz, "N")?;
    if a.fz < 0.0 {
        bail!("--fz {} N: the vertical load must be ≥ 0 N", a.fz);
    }
    finite("--kappa", a.kappa, "")?;
    finite("--alpha", a.alpha, "rad")?;
    finite("--gamma", a.gamma, "rad")?;
    let half_pi = std::f64::consts::FRAC_PI_2;
    if a.alpha.abs() > half_pi {
        bail!("--alpha {} rad: the slip angle must lie in [-π/2, π/2] rad", a.alpha);
    }
    if a.gamma.abs() > half_pi {
        bail!("--gamma {} rad: the camber must lie in [-π/2, π/2] rad", a.gamma);
    }
    let (p, r) = a.tyre.load()?;
    let vx = a.speed.unwrap_or(p.longvl);
    finite("--speed", vx, "m/s")?;
    let (lx, ly) = a.grip.lambdas(&p, vx)?;
    let s =
        SlipInput { fz: a.fz, kappa: a.kappa, alpha: a.alpha, gamma: a.gamma, vx, lambda_mu_x: lx, lambda_mu_y: ly };
    let f = steady_state(&p, &s);
    let re = p.effective_rolling_radius(a.fz);
    if f.fz_limited {
        eprintln!(
            "warning: F_z = {} N is outside the file's [FZMIN, FZMAX] = [{}, {}] N: the formula used the limit{}",
            a.fz,
            p.fzmin,
            p.fzmax,
            if a.fz < p.fzmin { " and scaled the forces by F_z/FZMIN" } else { "" }
        );
    }
    if a.json {
        println!("{}", eval_json(&s, &f, re));
        return Ok(());
    }
    println!("tyre: {} — {}", r.file, r.version);
    println!(
        "input: Fz = {} N, kappa = {}, alpha = {} rad ({:.3}°), gamma = {} rad, Vx = {} m/s, λμx = {lx}, λμy = {ly}",
        a.fz,
        a.kappa,
        a.alpha,
        a.alpha.to_degrees(),
        a.gamma,
        vx
    );
    for (name, unit, v) in [
        ("Fx", "N", f.fx),
        ("Fy", "N", f.fy),
        ("Mz", "N·m", f.mz),
        ("My", "N·m", f.my),
        ("Mx", "N·m", f.mx),
        ("Re", "m", re),
    ] {
        println!("{:<4} [{:<3}] {:>14.6}", name, unit, v);
    }
    if f.fz_limited {
        println!("(F_z limited to [{}, {}] N inside the formula)", p.fzmin, p.fzmax);
    }
    Ok(())
}

/// The key figures of a tyre at FNOMIN: (K_x [N], K_y [N/rad], μ_x, μ_y, R_e [m], σ_κ [m], σ_α [m]).
pub fn key_figures(p: &TyreParams) -> (f64, f64, f64, f64, f64, f64, f64) {
    let (kx, ky) = slip_stiffness(p, p.fnomin);
    let (mx, my) = peak_mu(p, p.fnomin);
    let (sk, sa) = p.relaxation_lengths(p.fnomin);
    (kx, ky, mx, my, p.effective_rolling_radius(p.fnomin), sk, sa)
}

fn check(a: &CheckArgs) -> Result<()> {
    let (p, r) = TyreParams::from_file(&a.file)?;
    print!("{r}");
    for w in r.warning_lines() {
        println!("warning: {w}");
    }
    let fzmax = if p.fzmax.is_finite() { format!("{} N", p.fzmax) } else { "none (no upper limit)".into() };
    println!(
        "side: {:?}   FNOMIN {} N   R0 {} m   C_z {} N/m   LONGVL {} m/s",
        p.side, p.fnomin, p.unloaded_radius, p.vertical_stiffness, p.longvl
    );
    println!("load range of the formula: FZMIN {} N, FZMAX {fzmax}", p.fzmin);
    let (kx, ky, mx, my, re, sk, sa) = key_figures(&p);
    let fz = p.fnomin;
    println!("at FNOMIN = {fz} N (no camber, the file's friction):");
    println!("  K_x   = {:>12.1} N     (K_x/F_z = {:.3})", kx, kx / fz);
    println!("  K_y   = {:>12.1} N/rad (K_y/F_z = {:.3} /rad)", ky, ky / fz);
    println!("  μ_x   = {mx:.4}  (peak F_x / F_z = D_x / F_z)");
    println!("  μ_y   = {my:.4}  (peak F_y / F_z = D_y / F_z)");
    println!("  R_e   = {re:.5} m  (R0 − R_e = {:.2} mm)", (p.unloaded_radius - re) * 1e3);
    println!("  σ_κ   = {sk:.4} m,  σ_α = {sa:.4} m  (relaxation lengths)");
    Ok(())
}

/// The default loads: 0.5, 1, 1.5, 2 × FNOMIN.
fn loads(a: &CurvesArgs, p: &TyreParams) -> Result<Vec<f64>> {
    if a.fz.is_empty() {
        return Ok([0.5, 1.0, 1.5, 2.0].iter().map(|f| f * p.fnomin).collect());
    }
    for &f in &a.fz {
        if !(f.is_finite() && f > 0.0) {
            bail!("--fz {f} N: every load must be a finite number > 0 N");
        }
        if f < p.fzmin || f > p.fzmax {
            eprintln!(
                "warning: --fz {f} N is outside the file's [FZMIN, FZMAX] = [{}, {}] N: limited",
                p.fzmin, p.fzmax
            );
        }
    }
    Ok(a.fz.clone())
}

fn curves(a: &CurvesArgs) -> Result<()> {
    if !(2..=1_000_000).contains(&a.points) {
        bail!("--points {}: give 2 to 1000000 points per curve", a.points);
    }
    let (p, r) = a.tyre.load()?;
    let loads = loads(a, &p)?;
    let c = mf::curves(&p, &loads, a.points);
    std::fs::create_dir_all(&a.out).with_context(|| format!("cannot create {}", a.out.display()))?;
    let mut files = write_csvs(&c, &a.out)?;
    files.extend(write_pngs(&c, &a.out, &r.file)?);
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(())
}

fn kn(v: f64) -> String {
    format!("{:.0}", v)
}

fn write(path: PathBuf, text: &str) -> Result<PathBuf> {
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(path)
}

/// fx_kappa.csv, fy_alpha.csv (F_y and M_z), ellipse.csv (long format), re_fz.csv.
fn write_csvs(c: &Curves, dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut s = String::from("kappa");
    for &l in &c.loads {
        let _ = write!(s, ",Fx_N@Fz={}N", kn(l));
    }
    s.push('\n');
    for (i, k) in c.kappa.iter().enumerate() {
        let _ = write!(s, "{k}");
        for f in &c.fx {
            let _ = write!(s, ",{}", f[i]);
        }
        s.push('\n');
    }
    out.push(write(dir.join("fx_kappa.csv"), &s)?);

    let mut s = String::from("alpha_rad");
    for &l in &c.loads {
        let _ = write!(s, ",Fy_N@Fz={}N", kn(l));
    }
    for &l in &c.loads {
        let _ = write!(s, ",Mz_Nm@Fz={}N", kn(l));
    }
    s.push('\n');
    for (i, al) in c.alpha.iter().enumerate() {
        let _ = write!(s, "{al}");
        for f in c.fy.iter().chain(&c.mz) {
            let _ = write!(s, ",{}", f[i]);
        }
        s.push('\n');
    }
    out.push(write(dir.join("fy_alpha.csv"), &s)?);

    let mut s = String::from("Fz_N,alpha_rad,kappa,Fx_N,Fy_N\n");
    for (l, per) in c.loads.iter().zip(&c.ellipse) {
        for (al, (fx, fy)) in c.ellipse_alpha.iter().zip(per) {
            for i in 0..c.kappa.len() {
                let _ = writeln!(s, "{l},{al},{},{},{}", c.kappa[i], fx[i], fy[i]);
            }
        }
    }
    out.push(write(dir.join("ellipse.csv"), &s)?);

    let mut s = String::from("Fz_N,Re_m\n");
    for (f, re) in c.re_fz.iter().zip(&c.re) {
        let _ = writeln!(s, "{f},{re}");
    }
    out.push(write(dir.join("re_fz.csv"), &s)?);
    Ok(out)
}

fn e<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> anyhow::Error + '_ {
    move |err| anyhow!("cannot plot {}: {err}", path.display())
}

/// One line series: (legend, colour index, x, y).
type Series = (String, usize, Vec<f64>, Vec<f64>);

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    (lo - pad, hi + pad)
}

fn xy_png(path: &Path, title: &str, xdesc: &str, ydesc: &str, series: &[Series]) -> Result<()> {
    init_font();
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(e(path))?;
    let (x0, x1) = range(series.iter().flat_map(|s| s.2.iter().copied()));
    let (y0, y1) = range(series.iter().flat_map(|s| s.3.iter().copied()));
    let mut ch = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e(path))?;
    ch.configure_mesh()
        .x_label_formatter(&crate::cli::plot::tick_ref)
        .y_label_formatter(&crate::cli::plot::tick_ref)
        .x_desc(xdesc)
        .y_desc(ydesc)
        .draw()
        .map_err(e(path))?;
    let mut labelled = std::collections::HashSet::new();
    for (name, ci, x, y) in series {
        let c = COLORS[ci % COLORS.len()];
        let s = ch
            .draw_series(LineSeries::new(x.iter().copied().zip(y.iter().copied()), c.stroke_width(2)))
            .map_err(e(path))?;
        if labelled.insert(name.clone()) {
            s.label(name.clone()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
    }
    ch.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw().map_err(e(path))?;
    root.present().map_err(e(path))?;
    Ok(())
}

/// fx_kappa.png, fy_alpha.png, mz_alpha.png, ellipse.png, re_fz.png.
fn write_pngs(c: &Curves, dir: &Path, name: &str) -> Result<Vec<PathBuf>> {
    let label = |l: f64| format!("F_z = {:.2} kN", l / 1e3);
    let deg: Vec<f64> = c.alpha.iter().map(|a| a.to_degrees()).collect();
    let per_load = |v: &[Vec<f64>], x: &[f64], scale: f64| -> Vec<Series> {
        c.loads
            .iter()
            .zip(v)
            .enumerate()
            .map(|(i, (&l, y))| (label(l), i, x.to_vec(), y.iter().map(|v| v * scale).collect()))
            .collect()
    };
    let mut out = Vec::new();
    let p = dir.join("fx_kappa.png");
    xy_png(&p, &format!("{name}: longitudinal force, α = 0"), "κ [1]", "F_x [kN]", &per_load(&c.fx, &c.kappa, 1e-3))?;
    out.push(p);
    let p = dir.join("fy_alpha.png");
    xy_png(&p, &format!("{name}: lateral force, κ = 0"), "α [deg]", "F_y [kN]", &per_load(&c.fy, &deg, 1e-3))?;
    out.push(p);
    let p = dir.join("mz_alpha.png");
    xy_png(&p, &format!("{name}: aligning moment, κ = 0"), "α [deg]", "M_z [N·m]", &per_load(&c.mz, &deg, 1.0))?;
    out.push(p);
    let mut ell = Vec::new();
    for (i, (&l, per)) in c.loads.iter().zip(&c.ellipse).enumerate() {
        for (fx, fy) in per {
            ell.push((label(l), i, fx.iter().map(|v| v / 1e3).collect(), fy.iter().map(|v| v / 1e3).collect()));
        }
    }
    let al: Vec<String> = mf::ELLIPSE_ALPHA_DEG.iter().map(|d| format!("{d}")).collect();
    let p = dir.join("ellipse.png");
    xy_png(
        &p,
        &format!("{name}: combined slip, κ from −1 to 1 at α = {}°", al.join(", ")),
        "F_x [kN]",
        "F_y [kN]",
        &ell,
    )?;
    out.push(p);
    let p = dir.join("re_fz.png");
    let fz: Vec<f64> = c.re_fz.iter().map(|f| f / 1e3).collect();
    let re: Vec<f64> = c.re.iter().map(|r| r * 1e3).collect();
    xy_png(
        &p,
        &format!("{name}: effective rolling radius"),
        "F_z [kN]",
        "R_e [mm]",
        &[("R_e".to_string(), 0, fz, re)],
    )?;
    out.push(p);
    Ok(out)
}
