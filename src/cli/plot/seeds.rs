//! `wheelroad pavement-load --seeds N --plot FILE` (and `--profiles DIR --plot FILE`): the
//! dynamic load coefficient DLC = σ(F)/F_static and the road stress factor mean((F/F_static)⁴)
//! of each tyre, one marker per road class (or per set of sections) at the mean over the runs
//! with its 95 % confidence interval as an error bar, so overlapping classes are seen at once.

use std::path::Path;

use anyhow::{anyhow, bail, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use wheelroad::study::pavement_seeds::{Estimate, SeedsResult, TyreEstimate};

use super::COLORS;

const WIDTH: u32 = 1100;
const PANEL: u32 = 430;

/// The two panels: what is plotted, its axis text and its estimate of a tyre.
type Panel = (&'static str, fn(&TyreEstimate) -> Estimate);

const PANELS: [Panel; 2] =
    [("DLC = σ(F)/F_static [1]", |t| t.dlc), ("road stress factor mean((F/F_static)⁴) [1]", |t| t.road_stress_factor)];

/// Draws `results` to `path` (.png or .svg); `title` heads the figure, `legend[i]` names
/// `results[i]`.
pub fn plot(results: &[SeedsResult], title: &str, legend: &[String], path: &Path) -> Result<()> {
    super::init_font();
    let Some(first) = results.first() else { bail!("nothing to plot: no results") };
    if first.tyres.is_empty() || legend.len() != results.len() {
        bail!("nothing to plot: no tyres, or not one legend entry per result");
    }
    let size = (WIDTH, PANEL * PANELS.len() as u32);
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")) {
        draw(SVGBackend::new(path, size).into_drawing_area(), results, title, legend)
    } else {
        draw(BitMapBackend::new(path, size).into_drawing_area(), results, title, legend)
    }
}

/// The lowest and highest end of the error bars of a panel, widened by 8 % of their span
/// (and to a span of at least 0.01, for a single class of equal values), never below 0: DLC
/// and the stress factor are not negative, so a bar reaching below is cut at the axis.
fn range(results: &[SeedsResult], of: fn(&TyreEstimate) -> Estimate) -> (f64, f64) {
    let ends = results.iter().flat_map(|r| r.tyres.iter()).map(of).filter(|e| e.mean.is_finite()).map(|e| {
        let h = if e.half_width.is_finite() { e.half_width } else { 0.0 };
        (e.mean - h, e.mean + h)
    });
    let (lo, hi) = ends.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (l, h)| (a.min(l), b.max(h)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(0.005);
    ((lo - pad).max(0.0), hi + pad)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    results: &[SeedsResult],
    title: &str,
    legend: &[String],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("plot: {e}");
    root.fill(&WHITE).map_err(e)?;
    let names: Vec<&str> = results[0].tyres.iter().map(|t| t.name).collect();
    let n = names.len();
    let areas = root.split_evenly((PANELS.len(), 1));
    for (k, (area, (desc, of))) in areas.iter().zip(PANELS).enumerate() {
        let (lo, hi) = range(results, of);
        let mut chart = ChartBuilder::on(area)
            .caption(if k == 0 { title } else { "" }, ("sans-serif", 18))
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.5..n as f64 - 0.5, lo..hi)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .light_line_style(BLACK.mix(0.05))
            .x_labels(n)
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < n {
                    names[i as usize].to_string()
                } else {
                    String::new()
                }
            })
            .y_desc(desc)
            .y_label_formatter(&super::tick_ref)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        // The groups side by side around each tyre's position, 0.6 wide in all.
        let step = 0.6 / results.len() as f64;
        for (g, r) in results.iter().enumerate() {
            let colour = COLORS[g % COLORS.len()];
            let dx = (g as f64 + 0.5) * step - 0.3;
            let points: Vec<(f64, Estimate)> = r
                .tyres
                .iter()
                .enumerate()
                .map(|(i, t)| (i as f64 + dx, of(t)))
                .filter(|(_, v)| v.mean.is_finite())
                .collect();
            chart
                .draw_series(points.iter().map(|&(x, v)| {
                    let h = if v.half_width.is_finite() { v.half_width } else { 0.0 };
                    ErrorBar::new_vertical(x, v.mean - h, v.mean, v.mean + h, colour.stroke_width(2), 8)
                }))
                .map_err(e)?
                .label(&legend[g])
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, colour.filled()));
            chart.draw_series(points.iter().map(|&(x, v)| Circle::new((x, v.mean), 4, colour.filled()))).map_err(e)?;
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
