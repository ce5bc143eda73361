//! Result plots with plotters: one panel per unit, stacked vertically.
//! Text is drawn with the bundled DejaVu Sans (assets/fonts, via plotters'
//! ab_glyph feature), so no system fonts or font libraries are needed.

use std::path::Path;

use anyhow::{anyhow, bail, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use wheelroad::master::SimResult;

const WIDTH: u32 = 1200;
/// Right of each panel: room for the legend.
const LEGEND_WIDTH: u32 = 240;
const LEGEND_ROW: u32 = 20;

/// A panel's height: at least 300 px, more when the legend needs it.
fn panel_height(series: usize) -> u32 {
    (60 + LEGEND_ROW * series as u32).max(300)
}
use super::COLORS as COLOURS;

/// `--plot` must end in .png or .svg.
pub fn check_extension(path: &Path) -> Result<()> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("png" | "svg") => Ok(()),
        _ => bail!("--plot {}: the file name must end in .png or .svg", path.display()),
    }
}

/// Plots every column of `r` but time; `units[i]` is the unit of column i + 1.
pub fn plot(r: &SimResult, units: &[String], path: &Path) -> Result<()> {
    super::init_font();
    let mut groups: Vec<(&str, Vec<usize>)> = Vec::new();
    for (i, u) in units.iter().enumerate() {
        match groups.iter_mut().find(|(g, _)| *g == u.as_str()) {
            Some((_, cols)) => cols.push(i + 1),
            None => groups.push((u.as_str(), vec![i + 1])),
        }
    }
    if groups.is_empty() {
        bail!("nothing to plot: no variables recorded");
    }
    let size = (WIDTH, groups.iter().map(|(_, c)| panel_height(c.len())).sum());
    let svg = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    if svg {
        draw(SVGBackend::new(path, size).into_drawing_area(), r, &groups)
    } else {
        draw(BitMapBackend::new(path, size).into_drawing_area(), r, &groups)
    }
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, r: &SimResult, groups: &[(&str, Vec<usize>)]) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("plot: {e}");
    root.fill(&WHITE).map_err(e)?;
    let time: Vec<f64> = r.rows.iter().map(|row| row[0]).collect();
    let (t0, t1) = (time.first().copied().unwrap_or(0.0), time.last().copied().unwrap_or(1.0));
    let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
    let areas = super::stack(&root, groups.iter().map(|(_, c)| panel_height(c.len())));
    for (panel, (unit, cols)) in areas.iter().zip(groups) {
        let (area, legend) = panel.split_horizontally(WIDTH - LEGEND_WIDTH);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for row in &r.rows {
            for &c in cols {
                if row[c].is_finite() {
                    lo = lo.min(row[c]);
                    hi = hi.max(row[c]);
                }
            }
        }
        if lo > hi {
            // no finite value at all
            (lo, hi) = (0.0, 1.0);
        }
        let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
        let mut chart = ChartBuilder::on(&area)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
            .map_err(e)?;
        let y_desc = if unit.is_empty() { "value".to_owned() } else { format!("[{unit}]") };
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(y_desc)
            .x_label_formatter(&super::tick_ref)
            .y_label_formatter(&super::tick_ref)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        // the legend beside the panel: a line sample and the name per series
        for (k, &c) in cols.iter().enumerate() {
            let style = COLOURS[k % COLOURS.len()].stroke_width(2);
            let data = time.iter().zip(r.rows.iter().map(|row| row[c])).map(|(t, y)| (*t, y));
            chart.draw_series(LineSeries::new(data, style)).map_err(e)?;
            let y = 16 + (LEGEND_ROW * k as u32) as i32;
            legend.draw(&PathElement::new(vec![(4, y), (28, y)], style)).map_err(e)?;
            let font = ("sans-serif", 15).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
            legend.draw(&Text::new(r.columns[c].as_str(), (34, y), font)).map_err(e)?;
        }
    }
    root.present().map_err(e)?;
    Ok(())
}
