//! Result plots with plotters: one panel per unit, stacked vertically.
//! Text is drawn with the bundled DejaVu Sans (assets/fonts, via plotters'
//! ab_glyph feature), so no system fonts or font libraries are needed.

use std::path::Path;
use std::sync::Once;

use anyhow::{anyhow, bail, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use wheelroad::master::SimResult;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 300;
/// matplotlib's tab10: distinct and readable on white.
const COLOURS: [RGBColor; 10] = [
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

/// `--plot` must end in .png or .svg.
pub fn check_extension(path: &Path) -> Result<()> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("png" | "svg") => Ok(()),
        _ => bail!("--plot {}: the file name must end in .png or .svg", path.display()),
    }
}

fn register_font() -> Result<()> {
    static ONCE: Once = Once::new();
    let mut ok = true;
    ONCE.call_once(|| ok = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(anyhow!("the bundled font could not be loaded"))
    }
}

/// Plots every column of `r` but time; `units[i]` is the unit of column i + 1.
pub fn plot(r: &SimResult, units: &[String], path: &Path) -> Result<()> {
    register_font()?;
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
    let size = (WIDTH, PANEL_HEIGHT * groups.len() as u32);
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
    let mut colour = 0;
    for (area, (unit, cols)) in root.split_evenly((groups.len(), 1)).iter().zip(groups) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for row in &r.rows {
            for &c in cols {
                if row[c].is_finite() {
                    lo = lo.min(row[c]);
                    hi = hi.max(row[c]);
                }
            }
        }
        if !(lo <= hi) {
            (lo, hi) = (0.0, 1.0);
        }
        let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
        let mut chart = ChartBuilder::on(area)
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
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        for &c in cols {
            let style = COLOURS[colour % COLOURS.len()].stroke_width(2);
            colour += 1;
            let data = time.iter().zip(r.rows.iter().map(|row| row[c])).map(|(t, y)| (*t, y));
            chart
                .draw_series(LineSeries::new(data, style))
                .map_err(e)?
                .label(r.columns[c].as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
