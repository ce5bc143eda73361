//! PNG plots of the CLI (plotters, bitmap backend). Text is rendered with
//! ab_glyph from DejaVu Sans embedded in the executable
//! (assets/fonts/DejaVuSans.ttf, licence beside it), so no system font
//! packages or libraries are needed.

use std::path::{Path, PathBuf};
use std::sync::Once;

use anyhow::{anyhow, Result};
use plotters::prelude::*;
use wheelroad::road::iso8608::{RoadClass, ISO_N_MAX, ISO_N_MIN};
use wheelroad::road::stats::{histogram, Correlation, IsoFit};
use wheelroad::road::{Profile, Psd, Stats, Track};
use wheelroad::study::pavement::ClassResult;
use wheelroad::vehicle::tatra815::TYRES;

pub mod convergence;
pub mod seeds;
pub mod series;
pub mod sweep;
pub mod track;

/// Per-track results of `road stats`.
pub struct TrackReport {
    pub name: &'static str,
    pub stats: Stats,
    pub psd: Psd,
    pub fit: IsoFit,
}

/// A number as an axis label: `v` rounded to 12 significant digits, in Rust's shortest form
/// (`160000`, `0.3`, `-0.02`, `0.0001`): neither the steps' floating-point noise
/// (0.30000000000000004) nor a whole number's ".0" shows, and small values keep their digits.
pub fn tick(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let r: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    // -0 reads as 0.
    format!("{}", if r == 0.0 { 0.0 } else { r })
}

/// [`tick`] as a plotters label formatter.
pub fn tick_ref(v: &f64) -> String {
    tick(*v)
}

static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
static INIT: Once = Once::new();

/// `root` cut into panels of `heights` px, top to bottom (the last takes what is left).
pub fn stack<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    heights: impl IntoIterator<Item = u32>,
) -> Vec<DrawingArea<DB, plotters::coord::Shift>> {
    let mut y = 0;
    let mut breaks: Vec<u32> = heights
        .into_iter()
        .map(|h| {
            y += h;
            y
        })
        .collect();
    breaks.pop();
    root.split_by_breakpoints([] as [u32; 0], &breaks)
}

/// The legend box of every figure with several lines: 14 px text on white, 85 % opaque, a
/// black border, at `position`.
pub fn draw_legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .position(position)
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
}

/// Registers the embedded font with plotters (once per process); every plot
/// of the CLI calls it first.
pub fn init_font() {
    INIT.call_once(|| {
        // A broken embedded font is a build defect; plots then lack text.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

fn e<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> anyhow::Error + '_ {
    move |err| anyhow!("cannot plot {}: {err}", path.display())
}

/// At most ~2·`max` points of (x, y): min and max of each bucket, in order.
fn decimate(x: &[f64], y: &[f64], max: usize) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= 2 * max {
        return (0..n).map(|i| (x[i], y[i])).collect();
    }
    let per = n.div_ceil(max);
    let mut out = Vec::with_capacity(2 * max + 2);
    for s in (0..n).step_by(per) {
        let e = (s + per).min(n);
        let (mut lo, mut hi) = (s, s);
        for i in s..e {
            if y[i] < y[lo] {
                lo = i;
            }
            if y[i] > y[hi] {
                hi = i;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push((x[a], y[a]));
        if b != a {
            out.push((x[b], y[b]));
        }
    }
    out
}

fn bounds(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi > lo {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    } else {
        (lo - 1.0, hi + 1.0)
    }
}

fn tracks(p: &Profile) -> Vec<(&'static str, Track)> {
    if p.right.is_some() {
        vec![("left", Track::Left), ("right", Track::Right)]
    } else {
        vec![("z", Track::Left)]
    }
}

/// matplotlib's tab10: distinct and readable on white (every plot of the CLI uses it).
pub const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// One decimated line series of `y` over `x` with its legend entry.
fn line<DB: DrawingBackend>(
    ch: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    x: &[f64],
    y: &[f64],
    name: &str,
    c: RGBColor,
    width: u32,
    path: &Path,
) -> Result<()> {
    ch.draw_series(LineSeries::new(decimate(x, y, 3000), c.stroke_width(width)))
        .map_err(e(path))?
        .label(name)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
    Ok(())
}

/// The profile: height [mm] over x [m], each track.
pub fn profile_png(p: &Profile, path: &Path) -> Result<()> {
    init_font();
    let root = BitMapBackend::new(path, (1200, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(e(path))?;
    let xs: Vec<f64> = (0..p.len()).map(|k| p.x(k)).collect();
    let (ylo, yhi) = bounds(tracks(p).iter().flat_map(|(_, t)| p.track(*t).iter().map(|z| z * 1e3)));
    let mut ch = ChartBuilder::on(&root)
        .caption("Road profile", ("sans-serif", 24))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(xs[0]..xs[xs.len() - 1], ylo..yhi)
        .map_err(e(path))?;
    ch.configure_mesh()
        .x_label_formatter(&tick_ref)
        .y_label_formatter(&tick_ref)
        .x_desc("x [m]")
        .y_desc("z [mm]")
        .draw()
        .map_err(e(path))?;
    for (i, (name, t)) in tracks(p).iter().enumerate() {
        let z: Vec<f64> = p.track(*t).iter().map(|v| v * 1e3).collect();
        line(&mut ch, &xs, &z, name, COLORS[i], 1, path)?;
    }
    ch.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e(path))?;
    root.present().map_err(e(path))?;
    Ok(())
}

/// `road stats --plot DIR`: profile.png, psd.png, histogram.png, correlation.png.
pub fn stats_pngs(
    p: &Profile,
    reports: &[TrackReport],
    autos: &[Correlation],
    cross: Option<&Correlation>,
    dir: &Path,
) -> Result<Vec<PathBuf>> {
    init_font();
    let mut files = Vec::new();
    let path = dir.join("profile.png");
    profile_png(p, &path)?;
    files.push(path);

    // PSD on log–log axes with the ISO class boundaries and the fit.
    let path = dir.join("psd.png");
    {
        let root = BitMapBackend::new(&path, (1000, 750)).into_drawing_area();
        root.fill(&WHITE).map_err(e(&path))?;
        let wlo = reports.iter().map(|r| r.psd.omega[0]).fold(f64::INFINITY, f64::min);
        let whi = reports.iter().map(|r| *r.psd.omega.last().unwrap_or(&1.0)).fold(0.0, f64::max);
        let shi = reports.iter().flat_map(|r| r.psd.s.iter().copied()).fold(0.0f64, f64::max);
        // Bins 12 decades below the peak (e.g. an empty Nyquist bin) are not drawn.
        let floor = shi * 1e-12;
        let slo = reports.iter().flat_map(|r| r.psd.s.iter().copied()).filter(|s| *s > floor).fold(shi, f64::min);
        let (slo, shi) = (slo / 3.0, shi * 3.0);
        let mut ch = ChartBuilder::on(&root)
            .caption("PSD S(Ω) [m²/(rad/m)], ISO 8608 class boundaries (w = 2)", ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d((wlo..whi).log_scale(), (slo..shi).log_scale())
            .map_err(e(&path))?;
        ch.configure_mesh()
            .x_desc("Ω [rad/m]")
            .y_desc("S(Ω) [m²/(rad/m)]")
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .x_label_formatter(&|v| format!("{v:.2}"))
            .draw()
            .map_err(e(&path))?;
        for (i, r) in reports.iter().enumerate() {
            let c = COLORS[i].mix(0.6);
            let pts: Vec<(f64, f64)> =
                r.psd.omega.iter().zip(&r.psd.s).filter(|(_, s)| **s > floor).map(|(w, s)| (*w, *s)).collect();
            let pts = decimate(
                &pts.iter().map(|p| p.0).collect::<Vec<_>>(),
                &pts.iter().map(|p| p.1).collect::<Vec<_>>(),
                4000,
            );
            ch.draw_series(pts.iter().map(|&(w, s)| Circle::new((w, s), 1, c.filled())))
                .map_err(e(&path))?
                .label(format!("{} (dashed: fit S(1 rad/m) = {:.3e}, w = {:.2})", r.name, r.fit.s0, r.fit.waviness))
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
            let (s0, w) = (r.fit.s0, r.fit.waviness);
            ch.draw_series(DashedLineSeries::new(
                [wlo, whi].map(|o| (o, s0 * o.powf(-w))),
                10,
                6,
                COLORS[i].stroke_width(2),
            ))
            .map_err(e(&path))?;
        }
        // Class boundaries A/B … G/H: S(Ω) = lower(class)·Ω^-2.
        for c in &RoadClass::ALL[1..] {
            let s = c.s0_lower();
            ch.draw_series(LineSeries::new([wlo, whi].map(|o| (o, s * o.powi(-2))), BLACK.mix(0.35).stroke_width(1)))
                .map_err(e(&path))?;
            let x_label = (wlo * whi).sqrt().min(whi / 3.0);
            let y_mid = 1.4 * c.s0_mean() * x_label.powi(-2);
            if y_mid > slo && y_mid < shi {
                ch.draw_series(std::iter::once(Text::new(format!("{c:?}"), (x_label, y_mid), ("sans-serif", 16))))
                    .map_err(e(&path))?;
            }
        }
        // ISO band limits.
        for n in [ISO_N_MIN, ISO_N_MAX].map(|n| std::f64::consts::TAU * n) {
            if n > wlo && n < whi {
                ch.draw_series(DashedLineSeries::new([(n, slo), (n, shi)], 6, 4, BLACK.mix(0.5).stroke_width(1)))
                    .map_err(e(&path))?;
            }
        }
        ch.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e(&path))?;
        root.present().map_err(e(&path))?;
    }
    files.push(path);

    // Amplitude histograms.
    let path = dir.join("histogram.png");
    {
        let root = BitMapBackend::new(&path, (1000, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(e(&path))?;
        let hs: Vec<_> = reports
            .iter()
            .zip(tracks(p))
            .map(|(_, (_, t))| histogram(p.track(t), 60).map_err(|er| anyhow!("{er}")))
            .collect::<Result<_>>()?;
        let (xlo, xhi) = bounds(hs.iter().flat_map(|h| h.edges.iter().map(|v| v * 1e3)));
        let n = p.len() as f64;
        let dens = |h: &wheelroad::road::stats::Histogram, i: usize| {
            h.counts[i] as f64 / n / ((h.edges[i + 1] - h.edges[i]) * 1e3).max(1e-300)
        };
        let ymax = hs.iter().flat_map(|h| (0..h.counts.len()).map(move |i| dens(h, i))).fold(0.0, f64::max) * 1.1;
        let mut ch = ChartBuilder::on(&root)
            .caption("Amplitude histogram", ("sans-serif", 24))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(xlo..xhi, 0.0..ymax.max(1e-12))
            .map_err(e(&path))?;
        ch.configure_mesh()
            .x_label_formatter(&tick_ref)
            .y_label_formatter(&tick_ref)
            .x_desc("z [mm]")
            .y_desc("density [1/mm]")
            .draw()
            .map_err(e(&path))?;
        for (k, (h, (name, _))) in hs.iter().zip(tracks(p)).enumerate() {
            let c = COLORS[k];
            ch.draw_series((0..h.counts.len()).map(|i| {
                Rectangle::new([(h.edges[i] * 1e3, 0.0), (h.edges[i + 1] * 1e3, dens(h, i))], c.mix(0.35).filled())
            }))
            .map_err(e(&path))?
            .label(name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], c.mix(0.5).filled()));
        }
        ch.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e(&path))?;
        root.present().map_err(e(&path))?;
    }
    files.push(path);

    // Correlations over lags up to half the length (circular).
    let path = dir.join("correlation.png");
    {
        let root = BitMapBackend::new(&path, (1000, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(e(&path))?;
        let half = (p.len() / 2).max(1);
        let lag_m = half as f64 * p.dx;
        let mut ch = ChartBuilder::on(&root)
            .caption("Normalised correlation (circular)", ("sans-serif", 24))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..lag_m, -1.05..1.05)
            .map_err(e(&path))?;
        ch.configure_mesh()
            .x_label_formatter(&tick_ref)
            .y_label_formatter(&tick_ref)
            .x_desc("lag [m]")
            .y_desc("ρ [-]")
            .draw()
            .map_err(e(&path))?;
        let mut series: Vec<(String, &Correlation)> =
            tracks(p).iter().zip(autos).map(|((n, _), c)| (format!("auto {n}"), c)).collect();
        if let Some(c) = cross {
            series.push(("cross left/right".into(), c));
        }
        for (k, (name, c)) in series.into_iter().enumerate() {
            let col = COLORS[k];
            let xs: Vec<f64> = c.lags.iter().take(half).map(|l| *l as f64 * p.dx).collect();
            let ys: Vec<f64> = c.values.iter().take(half).copied().collect();
            // The tracks of a generated road share their amplitude spectrum, so
            // their circular auto-correlations coincide: the second is dashed.
            let pts = decimate(&xs, &ys, 3000);
            let drawn = if k == 1 && autos.len() == 2 {
                ch.draw_series(DashedLineSeries::new(pts, 8, 8, col.stroke_width(2)))
            } else {
                ch.draw_series(LineSeries::new(pts, col.stroke_width(2)))
            };
            drawn.map_err(e(&path))?.label(name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col));
        }
        ch.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e(&path))?;
        root.present().map_err(e(&path))?;
    }
    files.push(path);
    Ok(files)
}

/// Tyre forces per side over time, lift-off episodes marked (red ticks at 0).
pub fn forces_png(r: &ClassResult, path: &Path) -> Result<()> {
    init_font();
    let Some(h) = &r.history else { return Ok(()) };
    let root = BitMapBackend::new(path, (1200, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(e(path))?;
    let (top, bottom) = root.split_vertically(450);
    let (t0, t1) = (h.time[0], *h.time.last().unwrap_or(&1.0));
    let (flo, fhi) = bounds(h.force.iter().flat_map(|f| f.iter().map(|v| v / 1e3)));
    let flo = flo.min(-2.0);
    for (area, side, tyres) in [(&top, "right", [0usize, 2, 3]), (&bottom, "left", [1usize, 4, 5])] {
        let mut ch = ChartBuilder::on(area)
            .caption(format!("class {:?}: tyre loads, {side} side (lift-off marked red)", r.class), ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(t0..t1, flo..fhi)
            .map_err(e(path))?;
        ch.configure_mesh()
            .x_label_formatter(&tick_ref)
            .y_label_formatter(&tick_ref)
            .x_desc("time [s]")
            .y_desc("F [kN]")
            .draw()
            .map_err(e(path))?;
        for (k, &j) in tyres.iter().enumerate() {
            let f: Vec<f64> = h.force.iter().map(|f| f[j] / 1e3).collect();
            line(&mut ch, &h.time, &f, TYRES[j], COLORS[k], 1, path)?;
            let off: Vec<f64> = h.time.iter().zip(&h.lift).filter(|(_, l)| l[j]).map(|(t, _)| *t).collect();
            let y = -0.5 - k as f64 * 0.5;
            ch.draw_series(
                off.iter().step_by((off.len() / 3000).max(1)).map(|&t| Circle::new((t, y), 2, RED.filled())),
            )
            .map_err(e(path))?;
        }
        ch.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e(path))?;
    }
    root.present().map_err(e(path))?;
    Ok(())
}

/// One panel of stacked charts over a shared x: each chart is (y-axis
/// label, its series (name, values)).
pub type Chart<'a> = (&'a str, Vec<(&'a str, Vec<f64>)>);

pub fn stacked_png(path: &Path, title: &str, x: &[f64], charts: &[Chart<'_>]) -> Result<()> {
    init_font();
    let h = 300 * charts.len() as u32 + 40;
    let root = BitMapBackend::new(path, (1200, h)).into_drawing_area();
    root.fill(&WHITE).map_err(e(path))?;
    let root = root.titled(title, ("sans-serif", 24)).map_err(e(path))?;
    let areas = root.split_evenly((charts.len(), 1));
    let xr = (x.first().copied().unwrap_or(0.0), x.last().copied().unwrap_or(1.0));
    for (area, (ylabel, series)) in areas.iter().zip(charts) {
        let series: Vec<(&str, &[f64])> = series.iter().map(|(name, v)| (*name, &v[..])).collect();
        panel(area, xr, ("x [m]", ylabel), x, &series, path)?;
    }
    root.present().map_err(e(path))?;
    Ok(())
}

/// One chart of a stack: the named series over `x` in the x range `xr`, the axes described by
/// `desc` (x, y), the y range fitted to the values, a line each in [`COLORS`] order and a legend.
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    xr: (f64, f64),
    desc: (&str, &str),
    x: &[f64],
    series: &[(&str, &[f64])],
    path: &Path,
) -> Result<()> {
    let (lo, hi) = bounds(series.iter().flat_map(|(_, v)| v.iter().copied()));
    let mut ch = ChartBuilder::on(area)
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(xr.0..xr.1.max(xr.0 + 1e-9), lo..hi)
        .map_err(e(path))?;
    ch.configure_mesh()
        .x_label_formatter(&tick_ref)
        .y_label_formatter(&tick_ref)
        .x_desc(desc.0)
        .y_desc(desc.1)
        .draw()
        .map_err(e(path))?;
    for (k, (name, v)) in series.iter().enumerate() {
        line(&mut ch, x, v, name, COLORS[k % COLORS.len()], 2, path)?;
    }
    ch.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(e(path))?;
    Ok(())
}

/// The source's two figure panels of an obstacle run over the road
/// distance x (Mišún's figures): (a) y, y0, yK, t, v and (b) y, F_RX,
/// F_RY, M_S, M_C. Writes `obstacle_<run>_a.png` and `obstacle_<run>_b.png`.
pub fn obstacle_pngs(r: &wheelroad::study::obstacle::Run, dir: &Path) -> Result<Vec<PathBuf>> {
    let rows = &r.history.rows;
    let col = |c: usize| -> Vec<f64> { rows.iter().map(|row| row[c]).collect() };
    let from_start =
        |c: usize, scale: f64| -> Vec<f64> { rows.iter().map(|row| (row[c] - rows[0][c]) * scale).collect() };
    let x = col(1);
    let road: Vec<f64> = col(3).iter().map(|v| v * 1e3).collect();
    let label = r.config.label();
    let a = dir.join(format!("obstacle_{label}_a.png"));
    stacked_png(
        &a,
        &format!("{label} (a): road y, body y0, wheel yK, time t, speed v over x"),
        &x,
        &[
            (
                "y, y0, yK [mm]",
                vec![("road y", road.clone()), ("y0 - y0(0)", from_start(5, 1e3)), ("yK - yK(0)", from_start(6, 1e3))],
            ),
            ("t [s]", vec![("t", col(0))]),
            ("v [km/h]", vec![("v", col(2))]),
        ],
    )?;
    let b = dir.join(format!("obstacle_{label}_b.png"));
    let kn = |c: usize| -> Vec<f64> { col(c).iter().map(|v| v / 1e3).collect() };
    stacked_png(
        &b,
        &format!("{label} (b): road y, wheel-road forces F_RX, F_RY, torques M_S, M_C over x"),
        &x,
        &[
            ("y [mm]", vec![("road y", road)]),
            ("F [kN]", vec![("F_RX", kn(7)), ("F_RY", kn(8))]),
            ("M [N·m]", vec![("M_S (clutch shaft)", col(11)), ("M_C (contact)", col(12))]),
        ],
    )?;
    Ok(vec![a, b])
}

#[cfg(test)]
mod tests {
    use super::tick;

    #[test]
    fn ticks_are_short_and_keep_small_values() {
        for (v, want) in [
            (160000.0, "160000"),
            (0.0, "0"),
            (-0.0, "0"),
            (0.1 + 0.2, "0.3"),
            (-0.02, "-0.02"),
            (1e-4, "0.0001"),
            (2.5e-7, "0.00000025"),
            (1.0 / 3.0, "0.333333333333"),
            (33207.607304038, "33207.607304"),
        ] {
            assert_eq!(tick(v), want, "{v:?}");
        }
        assert_eq!(tick(f64::NAN), "NaN");
        assert_eq!(tick(f64::NEG_INFINITY), "-inf");
    }
}
