//! `wheelroad friction`: a friction law's μ(V) over speeds, the grip
//! source's Fig. 27 comparison (`--compare`) and the inverted Stribeck fit
//! of (V, f) data (`--fit`). The laws are in the library
//! (`wheelroad::tyre::friction`); this file checks arguments and prints.
//! [`FrictionLawArgs`] is the law's flags, reusable by other commands
//! (`wheelroad tyre eval --friction LAW …`).

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context as _, Result};
use clap::Args;
use plotters::coord::Shift;
use plotters::prelude::*;
use wheelroad::tyre::friction::{
    fit_inverted_stribeck, lamm_herring, FrictionError, FrictionLaw, LawConstants, LawKind, StribeckFit, DEFAULT_MU0,
    DEFAULT_VS_KMH,
};

use crate::cli::plot::{init_font, COLORS};

/// The friction law's flags: `--friction LAW` (alias `--law`) and its
/// constants. Without `--friction` the law is `constant` (the tyre file as
/// it is).
#[derive(Args, Debug, Clone, Default)]
pub struct FrictionLawArgs {
    /// Friction law μ(V): constant (the tyre file as it is), lamm-herring, stribeck, stribeck-simplified, texture
    #[arg(long = "friction", visible_alias = "law", value_name = "LAW")]
    pub friction: Option<String>,
    /// Stribeck μ0, the grip at zero speed [-] (stribeck, stribeck-simplified, texture; default 0.7)
    #[arg(long, allow_negative_numbers = true, value_name = "X")]
    pub mu0: Option<f64>,
    /// Stribeck speed V_s [km/h] (stribeck, stribeck-simplified; default 80)
    #[arg(long = "vs-kmh", allow_negative_numbers = true, value_name = "X")]
    pub vs_kmh: Option<f64>,
    /// Exponent a [-]: of V/V_s (stribeck) or of MPD (texture); default 1
    #[arg(long = "a", allow_negative_numbers = true, value_name = "X")]
    pub a: Option<f64>,
    /// Stribeck linear coefficient γ [h/km] in μ0·exp(−(V/V_s)^a) + γ·V (stribeck; default 0;
    /// `wheelroad friction` also takes it as --gamma, `wheelroad tyre eval` only as --stribeck-gamma,
    /// where --gamma is the camber)
    #[arg(long = "stribeck-gamma", id = "stribeck_gamma", allow_negative_numbers = true, value_name = "X")]
    pub gamma: Option<f64>,
    /// Mean profile depth MPD [mm] (texture; required)
    #[arg(long = "mpd", allow_negative_numbers = true, value_name = "MM")]
    pub mpd: Option<f64>,
    /// Fixed braking slip κ = (V − Rω)/V, 0 < κ < 1 [-] (texture; required)
    #[arg(long, allow_negative_numbers = true, value_name = "K")]
    pub slip: Option<f64>,
}

/// The command-line flag of a law constant's key.
fn flag(key: &str) -> &'static str {
    match key {
        "mu0" => "--mu0",
        "vs_kmh" => "--vs-kmh",
        "a" => "--a",
        "gamma" => "--stribeck-gamma",
        "mpd_mm" => "--mpd",
        "slip" => "--slip",
        _ => "--friction",
    }
}

/// A library error with the flag it concerns in front.
fn flag_error(e: FrictionError) -> anyhow::Error {
    match &e {
        FrictionError::BadConstant { key, .. }
        | FrictionError::NotApplicable { key, .. }
        | FrictionError::Missing { key, .. } => anyhow!("{}: {e}", flag(key)),
        _ => anyhow!("{e}"),
    }
}

impl FrictionLawArgs {
    fn constants(&self) -> LawConstants {
        LawConstants {
            mu0: self.mu0,
            vs_kmh: self.vs_kmh,
            a: self.a,
            gamma: self.gamma,
            mpd_mm: self.mpd,
            slip: self.slip,
        }
    }

    /// The flags given, by name (for "has no meaning here" errors).
    pub fn given(&self) -> Vec<&'static str> {
        let mut v = Vec::new();
        if self.friction.is_some() {
            v.push("--friction/--law");
        }
        for (name, g) in [
            ("--mu0", self.mu0.is_some()),
            ("--vs-kmh", self.vs_kmh.is_some()),
            ("--a", self.a.is_some()),
            ("--stribeck-gamma", self.gamma.is_some()),
            ("--mpd", self.mpd.is_some()),
            ("--slip", self.slip.is_some()),
        ] {
            if g {
                v.push(name);
            }
        }
        v
    }

    /// The law these flags describe, validated (no law named: `constant`,
    /// and then no constant may be given). Errors name the flag, its value
    /// and unit; an unknown law name gets the closest known one suggested.
    pub fn law(&self) -> Result<FrictionLaw> {
        let kind = match &self.friction {
            Some(name) => name.parse::<LawKind>()?,
            None => LawKind::Constant,
        };
        FrictionLaw::from_constants(kind, &self.constants()).map_err(flag_error)
    }
}

/// `wheelroad friction …`
#[derive(Args, Debug)]
pub struct FrictionArgs {
    #[command(flatten)]
    pub law: FrictionLawArgs,
    /// Stribeck linear coefficient γ [h/km] (the same as --stribeck-gamma)
    #[arg(
        long = "gamma",
        id = "gamma_short",
        conflicts_with = "stribeck_gamma",
        allow_negative_numbers = true,
        value_name = "X"
    )]
    pub gamma_short: Option<f64>,
    /// Speeds [km/h]: A:STEP:B (B included when it lies on the grid) or a comma-separated list
    #[arg(long, allow_hyphen_values = true, value_name = "A:STEP:B|LIST")]
    pub speeds: Option<String>,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Plot μ over V into FILE.png or FILE.svg
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Lamm–Herring against the simplified Stribeck law (μ0 = 0.7, V_s = 80 km/h) over 0–150 km/h, the grip source's Fig. 27; always plots (--plot FILE, or friction_compare.png in --out or the current folder)
    #[arg(long, conflicts_with = "fit")]
    pub compare: bool,
    /// The inverted Stribeck fit of a CSV file with columns speed_kmh,f: μ0 and V_s, or μ0 alone with --vs-kmh X (V_s fixed)
    #[arg(long, value_name = "FILE.csv")]
    pub fit: Option<PathBuf>,
    /// Folder for --compare's plot when --plot is not given
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Speeds [km/h] from `A:STEP:B` (A, A + STEP, …, B included when it lies
/// on the grid within round-off; each point computed as A + k·STEP, not
/// accumulated) or a comma-separated list. Every speed finite and ≥ 0.
pub fn parse_speeds(s: &str) -> Result<Vec<f64>> {
    const MAX_POINTS: usize = 1_000_000;
    let num = |part: &str, what: &str| -> Result<f64> {
        let t = part.trim();
        let v: f64 = t.parse().map_err(|_| anyhow!("--speeds {s:?}: {what} {t:?} is not a number [km/h]"))?;
        if !v.is_finite() {
            bail!("--speeds {s:?}: {what} {t} is not a finite speed [km/h]");
        }
        Ok(v)
    };
    let check = |v: f64| -> Result<f64> {
        if v < 0.0 {
            bail!("--speeds {s:?}: the speed {v} km/h is negative: give speeds ≥ 0 km/h (the laws use |V|)");
        }
        Ok(v)
    };
    if s.contains(':') {
        let parts: Vec<&str> = s.split(':').collect();
        let [a, step, b] = parts[..] else {
            bail!("--speeds {s:?}: a range is A:STEP:B (three numbers, km/h), e.g. 0:10:150");
        };
        let (a, step, b) = (check(num(a, "start")?)?, num(step, "step")?, check(num(b, "end")?)?);
        if step <= 0.0 {
            bail!("--speeds {s:?}: the step {step} km/h must be positive");
        }
        if b < a {
            bail!("--speeds {s:?}: the end {b} km/h is below the start {a} km/h");
        }
        let q = (b - a) / step;
        // B lands on the grid when q is an integer within round-off.
        let tol = 1e-9 * q.max(1.0);
        let n = (q + tol).floor();
        if n + 1.0 > MAX_POINTS as f64 {
            bail!("--speeds {s:?}: {} points is too many (at most {MAX_POINTS})", n + 1.0);
        }
        let n = n as usize;
        let mut v: Vec<f64> = (0..=n).map(|k| a + k as f64 * step).collect();
        if (q - n as f64).abs() <= tol {
            v[n] = b;
        }
        return Ok(v);
    }
    let mut v = Vec::new();
    for part in s.split(',') {
        if part.trim().is_empty() {
            bail!("--speeds {s:?}: an empty entry in the list (give numbers in km/h separated by commas)");
        }
        v.push(check(num(part, "the entry")?)?);
    }
    if v.len() > MAX_POINTS {
        bail!("--speeds: {} points is too many (at most {MAX_POINTS})", v.len());
    }
    Ok(v)
}

/// `--plot` must end in .png or .svg.
fn check_plot(path: &Path) -> Result<()> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("png" | "svg") => Ok(()),
        _ => bail!("--plot {}: the file name must end in .png or .svg", path.display()),
    }
}

/// `wheelroad friction`.
pub fn run(a: &FrictionArgs) -> Result<()> {
    let mut law = a.law.clone();
    if a.gamma_short.is_some() {
        law.gamma = a.gamma_short;
    }
    if let Some(p) = &a.plot {
        check_plot(p)?;
    }
    if a.out.is_some() && !a.compare {
        bail!("--out is the folder of --compare's plot; use --plot FILE otherwise");
    }
    if a.compare {
        let given = law.given();
        if !given.is_empty() {
            bail!("--compare shows the source's fixed pair of laws; remove {}", given.join(", "));
        }
        return compare_cmd(a);
    }
    if let Some(csv) = &a.fit {
        let mut given = law.given();
        given.retain(|g| *g != "--vs-kmh");
        if !given.is_empty() {
            bail!("--fit takes only --vs-kmh (to fix V_s) of the law's flags; remove {}", given.join(", "));
        }
        if a.speeds.is_some() {
            bail!("--fit evaluates at the data's speeds; remove --speeds");
        }
        return fit_cmd(csv, law.vs_kmh, a.json, a.plot.as_deref());
    }
    if law.friction.is_none() {
        bail!(
            "give --law constant|lamm-herring|stribeck|stribeck-simplified|texture with --speeds, or --compare, or --fit FILE.csv"
        );
    }
    let law = law.law()?;
    let Some(speeds) = &a.speeds else {
        bail!("give --speeds A:STEP:B or a list (km/h), e.g. --speeds 0:10:150");
    };
    let speeds = parse_speeds(speeds)?;
    law_cmd(&law, &speeds, a.json, a.plot.as_deref())
}

fn constants_json(law: &FrictionLaw) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for c in law.constants() {
        m.insert(c.key.to_string(), serde_json::json!(c.value));
    }
    if let (FrictionLaw::Texture { .. }, Some(vs)) = (law, law.vs_kmh()) {
        m.insert("vs_kmh".into(), serde_json::json!(vs));
    }
    serde_json::Value::Object(m)
}

fn law_cmd(law: &FrictionLaw, speeds: &[f64], json: bool, plot: Option<&Path>) -> Result<()> {
    if law.kind() == LawKind::Constant && plot.is_some() {
        bail!("--plot: the constant law has no μ(V) of its own (the tyre file's friction applies, λ_μ = μ_s)");
    }
    let mus: Vec<Option<f64>> = speeds.iter().map(|v| law.mu(*v)).collect();
    if json {
        let points: Vec<_> =
            speeds.iter().zip(&mus).map(|(v, m)| serde_json::json!({"speed_kmh": v, "mu": m})).collect();
        let mut out = serde_json::json!({
            "law": law.kind().name(),
            "description": law.kind().description(),
            "constants": constants_json(law),
            "points": points,
        });
        if law.kind() == LawKind::Constant {
            out["note"] = serde_json::json!("the tyre file's own friction applies (lambda_mu = mu_s): mu is null");
        }
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("friction law: {law}");
        println!("  {}", law.kind().description());
        if let FrictionLaw::Texture { .. } = law {
            if let Some(vs) = law.vs_kmh() {
                println!("  V_s = 117·MPD^a·κ^0.9 = {vs:.3} km/h");
            }
        }
        println!("{:>10} {:>10}", "V", "μ");
        println!("{:>10} {:>10}", "[km/h]", "[-]");
        for (v, m) in speeds.iter().zip(&mus) {
            match m {
                Some(m) => println!("{v:>10.2} {m:>10.5}"),
                None => println!("{v:>10.2} {:>10}", "file"),
            }
        }
        if law.kind() == LawKind::Constant {
            println!("constant: the tyre file's own peak friction applies (λ_μ = μ_s), whatever the speed");
        }
    }
    if let Some(p) = plot {
        let hi = speeds.iter().copied().fold(0.0f64, f64::max);
        let lo = speeds.iter().copied().fold(f64::INFINITY, f64::min);
        let (lo, hi) = if hi > lo { (lo, hi) } else { (0.0, hi.max(150.0)) };
        let curve = fine(lo, hi, |v| law.mu(v).unwrap_or(f64::NAN));
        let pts: Vec<(f64, f64)> = speeds.iter().zip(&mus).filter_map(|(v, m)| m.map(|m| (*v, m))).collect();
        let series = vec![
            Series { name: law.to_string(), points: curve, dots: false },
            Series { name: "--speeds".into(), points: pts, dots: true },
        ];
        plot_mu(p, &format!("Friction law {}", law.kind().name()), &series)?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}

/// 601 points of f over [lo, hi].
fn fine(lo: f64, hi: f64, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (0..=600)
        .map(|k| {
            let v = lo + (hi - lo) * k as f64 / 600.0;
            (v, f(v))
        })
        .collect()
}

fn compare_cmd(a: &FrictionArgs) -> Result<()> {
    let speeds = parse_speeds(a.speeds.as_deref().unwrap_or("0:10:150"))?;
    let st = FrictionLaw::StribeckSimplified { mu0: DEFAULT_MU0, vs_kmh: DEFAULT_VS_KMH };
    let lh = FrictionLaw::LammHerring;
    let mu = |law: &FrictionLaw, v: f64| law.mu(v).unwrap_or(f64::NAN);
    let plot = match (&a.plot, &a.out) {
        (Some(p), _) => p.clone(),
        (None, Some(dir)) => {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
            dir.join("friction_compare.png")
        }
        (None, None) => PathBuf::from("friction_compare.png"),
    };
    let series = vec![
        Series {
            name: "Lamm–Herring (wet road, medium tread)".into(),
            points: fine(0.0, 150.0, |v| mu(&lh, v)),
            dots: false,
        },
        Series {
            name: format!("simplified Stribeck, {}", constants_text(&st)),
            points: fine(0.0, 150.0, |v| mu(&st, v)),
            dots: false,
        },
    ];
    plot_mu(&plot, "Lamm–Herring vs simplified Stribeck (the grip source's Fig. 27)", &series)?;
    if a.json {
        let points: Vec<_> = speeds
            .iter()
            .map(|&v| {
                serde_json::json!({
                    "speed_kmh": v,
                    "lamm_herring": mu(&lh, v),
                    "stribeck_simplified": mu(&st, v),
                    "difference": mu(&st, v) - mu(&lh, v),
                })
            })
            .collect();
        let out = serde_json::json!({
            "law": "lamm-herring vs stribeck-simplified",
            "laws": [
                {"law": lh.kind().name(), "constants": constants_json(&lh)},
                {"law": st.kind().name(), "constants": constants_json(&st)},
            ],
            "points": points,
            "plot": plot.display().to_string(),
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
        eprintln!("wrote {}", plot.display());
    } else {
        println!(
            "Lamm–Herring (wet road, medium tread) against the simplified Stribeck law {} (the grip source's Fig. 27)",
            constants_text(&st)
        );
        println!("{:>10} {:>14} {:>14} {:>14} {:>10}", "V", "Lamm–Herring", "Stribeck", "Stribeck − LH", "ratio");
        println!("{:>10} {:>14} {:>14} {:>14} {:>10}", "[km/h]", "[-]", "[-]", "[-]", "[-]");
        for &v in &speeds {
            let (l, s) = (mu(&lh, v), mu(&st, v));
            println!("{v:>10.1} {l:>14.4} {s:>14.4} {:>+14.4} {:>10.3}", s - l, s / l);
        }
        let (l, s) = (mu(&lh, 100.0), mu(&st, 100.0));
        println!("at 100 km/h: Lamm–Herring {l:.4}, Stribeck {s:.4} ({:+.1} %); Lamm–Herring is held at {:.4} above 150 km/h", 100.0 * (s / l - 1.0), lamm_herring(150.0));
        println!("plot: {}", plot.display());
    }
    Ok(())
}

/// "μ0 = 0.7, V_s = 80 km/h".
fn constants_text(law: &FrictionLaw) -> String {
    let s = law.to_string();
    match s.find('(') {
        Some(i) => s[i + 1..s.len().saturating_sub(1)].to_string(),
        None => String::new(),
    }
}

/// (line number, V [km/h], f [-]) of a CSV with the columns speed_kmh and f
/// (any order, more columns allowed; `#` lines and blank lines skipped).
fn read_points(path: &Path) -> Result<Vec<(usize, f64, f64)>> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let mut lines =
        text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((hline, header)) = lines.next() else {
        bail!("{}: no data (expected a header speed_kmh,f and one row per point)", path.display());
    };
    let cols: Vec<&str> = header.split(',').map(|c| c.trim().trim_matches('"')).collect();
    let find = |name: &str| cols.iter().position(|c| c.eq_ignore_ascii_case(name));
    let (Some(iv), Some(jf)) = (find("speed_kmh"), find("f")) else {
        bail!("{} line {hline}: the header must name the columns speed_kmh and f (got {header:?})", path.display());
    };
    let mut out = Vec::new();
    for (ln, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let cell = |j: usize, name: &str| -> Result<f64> {
            let c = cells.get(j).ok_or_else(|| anyhow!("{} line {ln}: no {name} column ({line:?})", path.display()))?;
            c.parse::<f64>().map_err(|_| anyhow!("{} line {ln}: {name} {c:?} is not a number", path.display()))
        };
        out.push((ln, cell(iv, "speed_kmh")?, cell(jf, "f")?));
    }
    Ok(out)
}

fn fit_cmd(csv: &Path, vs_kmh: Option<f64>, json: bool, plot: Option<&Path>) -> Result<()> {
    let rows = read_points(csv)?;
    let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.1, r.2)).collect();
    let fit: StribeckFit = fit_inverted_stribeck(&pts, vs_kmh).map_err(|e| match e {
        FrictionError::BadPoint { index, reason, .. } => {
            let (ln, v, f) = rows[index - 1];
            anyhow!("{} line {ln} (speed_kmh = {v}, f = {f}): {reason}", csv.display())
        }
        FrictionError::BadConstant { .. } => anyhow!("--vs-kmh: {e}"),
        e => anyhow!("{}: {e}", csv.display()),
    })?;
    let law = fit.law();
    let mu = |v: f64| law.mu(v).unwrap_or(f64::NAN);
    let below = pts.iter().filter(|(v, _)| mu(*v) < lamm_herring(*v)).count();
    let mean_diff = pts.iter().map(|(v, _)| mu(*v) - lamm_herring(*v)).sum::<f64>() / pts.len() as f64;
    if json {
        let points: Vec<_> = pts
            .iter()
            .map(|&(v, f)| {
                serde_json::json!({"speed_kmh": v, "f": f, "mu": mu(v), "residual": f - mu(v), "lamm_herring": lamm_herring(v)})
            })
            .collect();
        let out = serde_json::json!({
            "law": law.kind().name(),
            "mu0": fit.mu0,
            "vs_kmh": fit.vs_kmh,
            "vs_fixed": fit.vs_fixed,
            "rms": fit.rms,
            "n": fit.n,
            "iterations": fit.iterations,
            "mu0_se": fit.mu0_se,
            "vs_se_kmh": fit.vs_se_kmh,
            "below_lamm_herring": below,
            "mean_difference_to_lamm_herring": mean_diff,
            "points": points,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("inverted Stribeck fit of {} ({} points): f = μ0·exp(−V/V_s), least squares", csv.display(), fit.n);
        let se = |s: Option<f64>| s.map(|s| format!(" ± {s:.4}")).unwrap_or_default();
        println!("  μ0  = {:.5}{} [-]", fit.mu0, se(fit.mu0_se));
        if fit.vs_fixed {
            println!("  V_s = {} km/h (fixed)", fit.vs_kmh);
        } else {
            println!(
                "  V_s = {:.3}{} km/h ({} Levenberg–Marquardt iterations from the log-linear start)",
                fit.vs_kmh,
                se(fit.vs_se_kmh),
                fit.iterations
            );
        }
        println!("  residual RMS = {:.3e} [-]", fit.rms);
        println!(
            "{:>10} {:>10} {:>10} {:>10} {:>14} {:>12}",
            "V", "f (data)", "fit", "residual", "Lamm–Herring", "fit − LH"
        );
        println!("{:>10} {:>10} {:>10} {:>10} {:>14} {:>12}", "[km/h]", "[-]", "[-]", "[-]", "[-]", "[-]");
        for &(v, f) in &pts {
            let (m, l) = (mu(v), lamm_herring(v));
            println!("{v:>10.2} {f:>10.4} {m:>10.4} {:>+10.4} {l:>14.4} {:>+12.4}", f - m, m - l);
        }
        println!(
            "the fitted law is below Lamm–Herring at {below} of {} data speeds; mean fit − LH = {mean_diff:+.4}",
            fit.n
        );
    }
    if let Some(p) = plot {
        let hi = pts.iter().map(|p| p.0).fold(150.0f64, f64::max);
        let series = vec![
            Series {
                name: format!("inverted Stribeck fit (μ0 = {:.4}, V_s = {:.2} km/h)", fit.mu0, fit.vs_kmh),
                points: fine(0.0, hi, mu),
                dots: false,
            },
            Series { name: "Lamm–Herring".into(), points: fine(0.0, hi, lamm_herring), dots: false },
            Series { name: format!("data ({})", csv.display()), points: pts.clone(), dots: true },
        ];
        plot_mu(p, "Inverted Stribeck fit against Lamm–Herring", &series)?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}

/// One series of a μ(V) plot: a line or dots.
struct Series {
    name: String,
    points: Vec<(f64, f64)>,
    dots: bool,
}

/// μ [-] over V [km/h], one colour per series (the CLI's tab10 palette),
/// PNG or SVG by the file's extension.
fn plot_mu(path: &Path, title: &str, series: &[Series]) -> Result<()> {
    check_plot(path)?;
    init_font();
    let size = (1000, 650);
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")) {
        draw(SVGBackend::new(path, size).into_drawing_area(), title, series)
    } else {
        draw(BitMapBackend::new(path, size).into_drawing_area(), title, series)
    }
    .with_context(|| format!("cannot plot {}", path.display()))
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, title: &str, series: &[Series]) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e}");
    root.fill(&WHITE).map_err(e)?;
    let finite = || series.iter().flat_map(|s| s.points.iter()).filter(|p| p.0.is_finite() && p.1.is_finite());
    let x1 = finite().map(|p| p.0).fold(0.0f64, f64::max);
    let x0 = finite().map(|p| p.0).fold(x1, f64::min).min(0.0);
    let y1 = finite().map(|p| p.1).fold(0.0f64, f64::max);
    let x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
    let y1 = if y1 > 0.0 { 1.08 * y1 } else { 1.0 };
    let mut ch = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(x0..x1, 0.0..y1)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("V [km/h]")
        .y_desc("μ [-]")
        .x_label_formatter(&crate::cli::plot::tick_ref)
        .y_label_formatter(&crate::cli::plot::tick_ref)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()
        .map_err(e)?;
    for (k, s) in series.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
        if s.dots {
            ch.draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))
                .map_err(e)?
                .label(s.name.as_str())
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
        } else {
            ch.draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(e)?
                .label(s.name.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
    }
    ch.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_the_end_on_the_grid() {
        assert_eq!(parse_speeds("0:10:150").unwrap().len(), 16);
        assert_eq!(*parse_speeds("0:10:150").unwrap().last().unwrap(), 150.0);
        // 0.1 does not sum to 1 exactly, but 1 lies on the grid.
        let v = parse_speeds("0:0.1:1").unwrap();
        assert_eq!(v.len(), 11);
        assert_eq!(v[10], 1.0);
        // Off the grid: the end is not included.
        assert_eq!(parse_speeds("0:7:20").unwrap(), vec![0.0, 7.0, 14.0]);
        assert_eq!(parse_speeds("5:1:5").unwrap(), vec![5.0]);
        assert_eq!(parse_speeds("0, 50,100").unwrap(), vec![0.0, 50.0, 100.0]);
    }

    #[test]
    fn bad_speeds_are_refused() {
        for s in ["1:0:5", "1:-1:5", "a,b", "-5", "0,-5", "5:1:1", "1:2", "1:2:3:4", "", "0,,5", "nan", "0:1:inf"] {
            assert!(parse_speeds(s).is_err(), "{s:?}");
        }
        let e = parse_speeds("0,-5").unwrap_err().to_string();
        assert!(e.contains("-5 km/h") && e.contains("negative"), "{e}");
        let e = parse_speeds("1:0:5").unwrap_err().to_string();
        assert!(e.contains("step"), "{e}");
    }

    #[test]
    fn law_flags_make_laws() {
        let a = FrictionLawArgs { friction: Some("stribeck-simplified".into()), mu0: Some(0.6), ..Default::default() };
        assert_eq!(a.law().unwrap(), FrictionLaw::StribeckSimplified { mu0: 0.6, vs_kmh: 80.0 });
        assert_eq!(FrictionLawArgs::default().law().unwrap(), FrictionLaw::Constant);
        let a = FrictionLawArgs { mu0: Some(0.6), ..Default::default() };
        let e = a.law().unwrap_err().to_string();
        assert!(e.starts_with("--mu0:"), "{e}");
        let a = FrictionLawArgs {
            friction: Some("texture".into()),
            mpd: Some(-1.0),
            slip: Some(0.2),
            ..Default::default()
        };
        let e = a.law().unwrap_err().to_string();
        assert!(e.starts_with("--mpd:") && e.contains("-1") && e.contains("mm"), "{e}");
    }
}
