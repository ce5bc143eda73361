//! `wheelroad road generate | stats`: argument parsing, checking and output;
//! the work is in the library (`wheelroad::road`).

use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use clap::{ArgGroup, Args, Subcommand};
use wheelroad::road::iso8608::{gd_from_s0, generate, s0_from_gd, RoadClass, RoadSpec};
use wheelroad::road::stats::{autocorrelation, cross_correlation, fit_iso, periodogram, welch};
use wheelroad::road::surface::Uneven;
use wheelroad::road::{read_csv, Profile, Stats, Surface, SurfaceKind, Track};

use crate::cli::plot::{self, TrackReport};

/// `wheelroad road …`
#[derive(Args)]
pub struct RoadArgs {
    #[command(subcommand)]
    pub cmd: RoadCmd,
}

/// `wheelroad road generate | stats`.
pub fn run(a: &RoadArgs) -> Result<()> {
    match &a.cmd {
        RoadCmd::Generate(a) => generate_cmd(a),
        RoadCmd::Stats(a) => stats_cmd(a),
    }
}

#[derive(Subcommand)]
pub enum RoadCmd {
    /// Generate an ISO 8608 random profile, or with --uneven a stochastic-uneven road (CSV x,z or x,z_left,z_right in metres)
    Generate(GenerateArgs),
    /// Statistics, PSD fit and correlations of a profile CSV
    Stats(StatsArgs),
}

#[derive(Args)]
#[command(group(ArgGroup::new("level").args(["class", "s0", "gd0"])))]
pub struct GenerateArgs {
    /// Stochastic-uneven road: share i (0–1) of the road covered by pot-holes
    /// and bumps (docs/roads.md, "Stochastic-uneven surface"); --class then
    /// gives an optional ISO base profile under the defects
    #[arg(long, allow_negative_numbers = true)]
    pub uneven: Option<f64>,
    /// Stochastic-uneven: path_const, the largest defect depth/height [m]
    #[arg(long, default_value_t = 0.03, allow_negative_numbers = true)]
    pub path_const: f64,
    /// ISO 8608 class A–H (its geometric-mean S(Ω0))
    #[arg(long)]
    pub class: Option<String>,
    /// S(Ω0) at Ω0 = 1 rad/m [m²/(rad/m)]
    #[arg(long, allow_negative_numbers = true)]
    pub s0: Option<f64>,
    /// ISO's Gd(n0) at n0 = 0.1 cycle/m [m³]
    #[arg(long, allow_negative_numbers = true)]
    pub gd0: Option<f64>,
    /// Waviness w
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    pub waviness: f64,
    /// Road length [m] (N = round(length/dx) samples)
    #[arg(long, allow_negative_numbers = true)]
    pub length: f64,
    /// Sample spacing Δx [m]
    #[arg(long, allow_negative_numbers = true)]
    pub dx: f64,
    /// Seed of the phase stream (ChaCha20)
    #[arg(long)]
    pub seed: u64,
    /// Number of tracks, 1 or 2
    #[arg(long, default_value_t = 2)]
    pub tracks: usize,
    /// Correlation R of the right track with the left, in [−1, 1]
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub correlation: f64,
    /// Wave-number dependent coherence instead of --correlation: γ(Ω) = exp(−Ω/Ω_c), Ω_c in rad/m
    #[arg(long, allow_negative_numbers = true)]
    pub coherence_wavenumber: Option<f64>,
    /// Output CSV file
    #[arg(long)]
    pub out: PathBuf,
    /// Also plot the profile into this PNG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Args)]
pub struct StatsArgs {
    /// Profile CSV (x,z or x,z_left,z_right; metres)
    pub file: PathBuf,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write plots (profile, PSD, histogram, correlations) into this folder
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// PSD estimate: `periodogram` (exact for a generated periodic road) or
    /// `welch` (Hann, 50 % overlap, 8 segments; for measured roads)
    #[arg(long, default_value = "periodogram")]
    pub psd: String,
}

fn class_of(s: &str) -> Result<RoadClass> {
    let mut ch = s.trim().chars();
    match (ch.next(), ch.next()) {
        (Some(c), None) => RoadClass::from_letter(c),
        _ => None,
    }
    .ok_or_else(|| anyhow::anyhow!("--class '{s}' is not an ISO 8608 road class: give one of A, B, C, D, E, F, G, H"))
}

fn class_name(c: Option<RoadClass>) -> String {
    c.map(|c| format!("{c:?}")).unwrap_or_else(|| "-".into())
}

/// `wheelroad road generate --uneven I`: the stochastic-uneven road sampled
/// on the grid.
fn generate_uneven(a: &GenerateArgs, i: f64) -> Result<()> {
    if a.s0.is_some() || a.gd0.is_some() {
        bail!("--uneven takes its base profile from --class only (not --s0 / --gd0)");
    }
    if !(i.is_finite() && (0.0..=1.0).contains(&i)) {
        bail!("--uneven {i} must be a share in [0, 1]");
    }
    if !(a.path_const.is_finite() && a.path_const >= 0.0) {
        bail!("--path-const {} m must be a non-negative depth", a.path_const);
    }
    if !(a.length.is_finite() && a.length >= 1.0 && a.length <= 1e6) {
        bail!("--length {} m must be in [1, 1e6] m", a.length);
    }
    if !(a.dx.is_finite() && a.dx > 0.0 && a.dx < a.length) {
        bail!("--dx {} m must be positive and smaller than --length {} m", a.dx, a.length);
    }
    if a.length / a.dx > wheelroad::road::iso8608::MAX_SAMPLES {
        bail!(
            "--length {} m / --dx {} m gives more than {:e} samples",
            a.length,
            a.dx,
            wheelroad::road::iso8608::MAX_SAMPLES
        );
    }
    if a.tracks != 1 && a.tracks != 2 {
        bail!("--tracks {} must be 1 or 2", a.tracks);
    }
    if !(a.correlation.is_finite() && (0.0..=1.0).contains(&a.correlation)) {
        bail!("--correlation {} must be in [0, 1] for a stochastic-uneven road", a.correlation);
    }
    let base = a.class.as_deref().map(class_of).transpose()?;
    let u =
        Uneven::new(i, a.path_const, a.seed, a.correlation, 0.0, a.length, base).context("cannot generate the road")?;
    let shares = [u.defect_share(Track::Left), u.defect_share(Track::Right)];
    let counts = [u.defects(Track::Left).len(), u.defects(Track::Right).len()];
    let surface = Surface::new(SurfaceKind::StochasticUneven(Box::new(u))).map_err(anyhow::Error::msg)?;
    let mut p = surface.sample(0.0, a.length, a.dx).map_err(anyhow::Error::msg)?;
    if a.tracks == 1 {
        p.right = None;
    } else if p.right.is_none() {
        p.right = Some(p.left.clone());
    }
    write_csv(&p, &a.out)?;
    println!(
        "wrote {}: {} samples × {} track(s), dx = {} m, length {} m (stochastic-uneven, not periodic)",
        a.out.display(),
        p.len(),
        a.tracks,
        a.dx,
        a.length
    );
    println!(
        "unevenness i = {i}, path_const = {} m, seed {} (ChaCha20), base {}; defects left {} (share {:.4}){}",
        a.path_const,
        a.seed,
        base.map(|c| format!("ISO class {c:?}")).unwrap_or_else(|| "flat".into()),
        counts[0],
        shares[0],
        if a.tracks == 2 {
            format!(", right {} (share {:.4}), correlation {}", counts[1], shares[1], a.correlation)
        } else {
            String::new()
        }
    );
    if let Some(png) = &a.plot {
        plot::profile_png(&p, png)?;
        println!("wrote {}", png.display());
    }
    Ok(())
}

/// `wheelroad road generate`.
fn generate_cmd(a: &GenerateArgs) -> Result<()> {
    if let Some(i) = a.uneven {
        return generate_uneven(a, i);
    }
    if !(a.waviness.is_finite() && a.waviness > 0.0) {
        bail!("--waviness {} must be a positive number", a.waviness);
    }
    let (s0, how) = match (&a.class, a.s0, a.gd0) {
        (Some(c), _, _) => {
            let c = class_of(c)?;
            (c.s0_mean(), format!("class {c:?} (geometric mean)"))
        }
        (_, Some(s), _) => (s, "--s0".to_string()),
        (_, _, Some(g)) => {
            if !(g.is_finite() && g >= 0.0) {
                bail!("--gd0 {g} m³ must be a non-negative number");
            }
            (s0_from_gd(g, a.waviness), format!("--gd0 {g} m³ at n0 = 0.1 cycle/m"))
        }
        _ => bail!("give one of --class, --s0, --gd0"),
    };
    if !(s0.is_finite() && s0 >= 0.0) {
        bail!("--s0 {s0} m²/(rad/m) must be a non-negative number");
    }
    if !(a.length.is_finite() && a.length > 0.0) {
        bail!("--length {} m must be positive", a.length);
    }
    if !(a.dx.is_finite() && a.dx > 0.0) {
        bail!("--dx {} m must be positive", a.dx);
    }
    if a.dx >= a.length {
        bail!("--dx {} m must be smaller than --length {} m", a.dx, a.length);
    }
    if a.tracks != 1 && a.tracks != 2 {
        bail!("--tracks {} must be 1 or 2", a.tracks);
    }
    if !(a.correlation.is_finite() && (-1.0..=1.0).contains(&a.correlation)) {
        bail!("--correlation {} must be in [-1, 1]", a.correlation);
    }
    if let Some(c) = a.coherence_wavenumber {
        if !(c.is_finite() && c > 0.0) || a.tracks != 2 {
            bail!("--coherence-wavenumber {c} rad/m must be positive, with two tracks");
        }
    }
    let mut spec = RoadSpec::new(s0, a.length, a.dx, a.seed);
    spec.waviness = a.waviness;
    if a.tracks == 2 {
        spec = spec.with_two_tracks(a.correlation);
        spec.coherence_wavenumber = a.coherence_wavenumber;
    }
    let p = generate(&spec).context("cannot generate the road")?;
    write_csv(&p, &a.out)?;
    println!(
        "wrote {}: {} samples × {} track(s), dx = {} m, length {} m (periodic)",
        a.out.display(),
        p.len(),
        a.tracks,
        a.dx,
        p.length()
    );
    println!(
        "PSD S(Ω) = S(Ω0)·(Ω/Ω0)^-w in the Ω convention: S(Ω0 = 1 rad/m) = {s0:e} m²/(rad/m) [{how}; class {}], \
         Gd(n0 = 0.1 cycle/m) = {:.6e} m³, w = {}",
        class_name(RoadClass::from_s0(s0)),
        gd_from_s0(s0, a.waviness),
        a.waviness
    );
    println!(
        "seed {} (ChaCha20), {}, variance Σ S(Ω_i)ΔΩ = {:e} m² per track",
        a.seed,
        if a.tracks == 2 { format!("correlation R = {}", a.correlation) } else { "one track".into() },
        spec.variance()
    );
    if let Some(png) = &a.plot {
        plot::profile_png(&p, png)?;
        println!("wrote {}", png.display());
    }
    Ok(())
}

fn write_csv(p: &Profile, path: &Path) -> Result<()> {
    let f = std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let err = || format!("cannot write {}", path.display());
    match &p.right {
        None => writeln!(w, "x,z").with_context(err)?,
        Some(_) => writeln!(w, "x,z_left,z_right").with_context(err)?,
    }
    for k in 0..p.len() {
        let x = p.x(k);
        match &p.right {
            None => writeln!(w, "{x},{}", p.left[k]),
            Some(r) => writeln!(w, "{x},{},{}", p.left[k], r[k]),
        }
        .with_context(err)?;
    }
    w.flush().with_context(err)?;
    Ok(())
}

/// `wheelroad road stats`.
fn stats_cmd(a: &StatsArgs) -> Result<()> {
    let m = read_csv(&a.file).map_err(anyhow::Error::msg)?;
    let n = m.x.len();
    if n < 8 {
        bail!("{}: {n} samples are too few for statistics and a PSD (at least 8)", a.file.display());
    }
    // A uniform grid as written by `road generate`; otherwise resample.
    let dx0 = m.x[1] - m.x[0];
    let uniform = m.x.windows(2).all(|w| ((w[1] - w[0]) - dx0).abs() <= 1e-6 * dx0);
    let p = if uniform {
        Profile::from_samples(m.x[0], dx0, m.left.clone(), m.right.clone()).map_err(anyhow::Error::msg)?
    } else {
        let dx = (m.x[n - 1] - m.x[0]) / (n - 1) as f64;
        eprintln!("note: {} is not on a uniform grid; resampled to dx = {dx} m", a.file.display());
        m.resample(dx).map_err(anyhow::Error::msg)?
    };
    let names: Vec<(&'static str, Track)> =
        if p.right.is_some() { vec![("left", Track::Left), ("right", Track::Right)] } else { vec![("z", Track::Left)] };
    let mut reports = Vec::new();
    for (name, t) in &names {
        let z = p.track(*t);
        let stats = Stats::of(z).map_err(anyhow::Error::msg)?;
        let psd = match a.psd.as_str() {
            "periodogram" => periodogram(z, p.dx),
            "welch" => welch(z, p.dx, (z.len() / 8).max(8)),
            other => bail!("--psd '{other}': give periodogram or welch"),
        }
        .map_err(anyhow::Error::msg)?;
        let fit = fit_iso(&psd).with_context(|| format!("PSD fit of track {name}"))?;
        reports.push(TrackReport { name, stats, psd, fit });
    }
    let cross = match &p.right {
        Some(r) => Some(cross_correlation(&p.left, r, true).map_err(anyhow::Error::msg)?),
        None => None,
    };
    if a.json {
        let mut obj = serde_json::Map::new();
        for r in &reports {
            let s = &r.stats;
            obj.insert(
                r.name.into(),
                serde_json::json!({
                    "mean": s.mean, "ra": s.ra, "rq": s.rq, "variance": s.variance, "rms": s.rms,
                    "skewness": s.skewness, "kurtosis": s.kurtosis, "min": s.min, "max": s.max,
                    "total_height": s.total_height,
                    "psd_fit": {"s0": r.fit.s0, "waviness": r.fit.waviness,
                                "class": r.fit.class.map(|c| format!("{c:?}"))},
                }),
            );
        }
        if let Some(c) = &cross {
            obj.insert("cross_correlation_zero_lag".into(), c.zero_lag.into());
            obj.insert("cross_correlation_max".into(), c.max.into());
        }
        println!("{}", serde_json::to_string_pretty(&serde_json::Value::Object(obj))?);
    } else {
        println!(
            "{}: {} samples, dx = {} m, length {} m; PSD: {} in the Ω convention, fit over the ISO band 0.011–2.83 cycle/m",
            a.file.display(),
            p.len(),
            p.dx,
            p.length(),
            a.psd
        );
        print!("{:<28}", "statistic [unit]");
        for r in &reports {
            print!("{:>16}", r.name);
        }
        println!();
        type Row = (&'static str, fn(&TrackReport) -> f64, &'static str);
        let rows: [Row; 14] = [
            ("mean [m]", |r| r.stats.mean, "e"),
            ("Ra [m]", |r| r.stats.ra, "e"),
            ("Rq [m]", |r| r.stats.rq, "e"),
            ("variance [m²]", |r| r.stats.variance, "e"),
            ("RMS [m]", |r| r.stats.rms, "e"),
            ("skewness Rsk [-]", |r| r.stats.skewness, "f"),
            ("kurtosis Rku [-]", |r| r.stats.kurtosis, "f"),
            ("min (greatest depth) [m]", |r| r.stats.min, "e"),
            ("max (largest height) [m]", |r| r.stats.max, "e"),
            ("total height [m]", |r| r.stats.total_height, "e"),
            ("S(Ω0=1 rad/m) [m²/(rad/m)]", |r| r.fit.s0, "e"),
            ("Gd(n0=0.1) [m³]", |r| gd_from_s0(r.fit.s0, r.fit.waviness), "e"),
            ("waviness w [-]", |r| r.fit.waviness, "f"),
            ("PSD points fitted", |r| r.fit.points as f64, "f"),
        ];
        for (label, get, fmt) in rows {
            print!("{label:<28}");
            for r in &reports {
                let v = get(r);
                if fmt == "e" {
                    print!("{v:>16.6e}");
                } else {
                    print!("{v:>16.4}");
                }
            }
            println!();
        }
        print!("{:<28}", "ISO 8608 class");
        for r in &reports {
            print!("{:>16}", class_name(r.fit.class));
        }
        println!();
        if let Some(c) = &cross {
            println!(
                "cross-correlation left/right: zero lag {:.6}, max {:.6} at lag {} samples ({} m)",
                c.zero_lag,
                c.max,
                c.max_lag,
                c.max_lag as f64 * p.dx
            );
        }
    }
    if let Some(dir) = &a.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let autos: Vec<_> = names
            .iter()
            .map(|(_, t)| autocorrelation(p.track(*t), true).map_err(anyhow::Error::msg))
            .collect::<Result<_>>()?;
        let files = plot::stats_pngs(&p, &reports, &autos, cross.as_ref(), dir)?;
        if !a.json {
            for f in files {
                println!("wrote {}", f.display());
            }
        }
    }
    Ok(())
}
