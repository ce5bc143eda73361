//! `wheelroad sweep --plot FILE`: one panel per statistic column, the statistic over one
//! parameter, one line per combination of the other parameters, markers at the mean over the
//! seeds with the 95 % confidence interval as an error bar ([`wheelroad::sweep::figure`]).

use std::path::Path;

use anyhow::{anyhow, bail, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use wheelroad::sweep::figure::Lines;

use super::COLORS;

const WIDTH: u32 = 1100;

/// A panel's height: at least 380 px, more when the legend needs it.
fn panel_height(lines: usize) -> u32 {
    (220 + 22 * lines as u32).max(380)
}

/// "name [unit]", or the name alone for a quantity without a unit.
fn described(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_owned()
    } else {
        format!("{name} [{unit}]")
    }
}

/// Draws `panels` (all over the same x column, `x_unit` its unit; `y_units[i]` the unit of
/// `panels[i]`) to `path` (.png or .svg) under `title`.
pub fn plot(panels: &[Lines], x_unit: &str, y_units: &[String], title: &str, path: &Path) -> Result<()> {
    super::init_font();
    if panels.is_empty() || y_units.len() != panels.len() {
        bail!("nothing to plot: no statistic columns");
    }
    let size = (WIDTH, panels.iter().map(|p| panel_height(p.lines.len())).sum());
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")) {
        draw(SVGBackend::new(path, size).into_drawing_area(), panels, x_unit, y_units, title)
    } else {
        draw(BitMapBackend::new(path, size).into_drawing_area(), panels, x_unit, y_units, title)
    }
}

/// The x position of value `i` of `p.xs`: the number itself, or its index for text.
fn x_of(p: &Lines, i: usize) -> f64 {
    if p.numeric {
        p.xs[i].as_f64().unwrap_or(f64::NAN)
    } else {
        i as f64
    }
}

/// `lo..hi` widened by 6 % of its span, or by 1 (and 5 % of the value) when it is one value.
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.06 * (hi - lo) } else { 0.05 * lo.abs().max(1.0) };
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    panels: &[Lines],
    x_unit: &str,
    y_units: &[String],
    title: &str,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("plot: {e}");
    root.fill(&WHITE).map_err(e)?;
    let areas = super::stack(&root, panels.iter().map(|p| panel_height(p.lines.len())));
    for (k, ((area, p), unit)) in areas.iter().zip(panels).zip(y_units).enumerate() {
        let xs: Vec<f64> = (0..p.xs.len()).map(|i| x_of(p, i)).collect();
        let (x0, x1) = if p.numeric {
            padded(
                xs.iter().copied().fold(f64::INFINITY, f64::min),
                xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        } else {
            (-0.5, p.xs.len() as f64 - 0.5)
        };
        let ends = p.lines.iter().flat_map(|l| l.points.iter()).map(|pt| {
            let h = if pt.y.half_width.is_finite() { pt.y.half_width } else { 0.0 };
            (pt.y.mean - h, pt.y.mean + h)
        });
        let (lo, hi) = ends.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (l, h)| (a.min(l), b.max(h)));
        let (y0, y1) = padded(lo, hi);
        // Room above the data for the legend in the upper right corner: its height over the
        // plot area's (the panel less caption, axis labels and margins, ≈ 110 px).
        let legend_px = 22.0 * p.lines.len() as f64 + 16.0;
        let plot_px = f64::from(panel_height(p.lines.len())) - 110.0;
        let y1 = y1 + (y1 - y0) * legend_px / (plot_px - legend_px).max(1.0);
        let mut chart = ChartBuilder::on(area)
            .caption(if k == 0 { title } else { "" }, ("sans-serif", 18))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(e)?;
        let text = !p.numeric;
        let n = p.xs.len();
        let label = |x: &f64| {
            if text {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < n {
                    p.xs[i as usize].to_string()
                } else {
                    String::new()
                }
            } else {
                super::tick(*x)
            }
        };
        let mut mesh = chart.configure_mesh();
        mesh.light_line_style(BLACK.mix(0.05))
            .x_desc(described(&p.x_name, x_unit))
            .y_desc(described(&p.y_name, unit))
            .x_label_formatter(&label)
            .y_label_formatter(&super::tick_ref)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16));
        if text {
            mesh.x_labels(n).disable_x_mesh();
        }
        mesh.draw().map_err(e)?;
        for (g, line) in p.lines.iter().enumerate() {
            let colour = COLORS[g % COLORS.len()];
            let pts: Vec<(f64, f64, f64)> = line
                .points
                .iter()
                .map(|pt| {
                    let h = if pt.y.half_width.is_finite() { pt.y.half_width } else { 0.0 };
                    (xs[pt.x], pt.y.mean, h)
                })
                .collect();
            let name = if line.label.is_empty() { "all runs".to_owned() } else { line.label.clone() };
            chart
                .draw_series(LineSeries::new(pts.iter().map(|&(x, y, _)| (x, y)), colour.stroke_width(2)))
                .map_err(e)?
                .label(name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2)));
            chart
                .draw_series(
                    pts.iter()
                        .filter(|p| p.2 > 0.0)
                        .map(|&(x, y, h)| ErrorBar::new_vertical(x, y - h, y, y + h, colour.stroke_width(1), 8)),
                )
                .map_err(e)?;
            chart.draw_series(pts.iter().map(|&(x, y, _)| Circle::new((x, y), 4, colour.filled()))).map_err(e)?;
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::UpperRight).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
