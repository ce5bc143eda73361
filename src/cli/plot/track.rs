//! Plots of the road plan (`wheelroad track plan`): the plan view (x–y with the lane edges) and
//! the charts over the station s with the curvature diagram on top (the grip source's Fig. 10,
//! "The influence of roughness, evenness and road geometry on wheel-road interaction"), which
//! every chart over s of a run on the plan can reuse ([`over_s_png`]).

use std::path::Path;

use anyhow::Result;
use plotters::prelude::*;
use wheelroad::road::track::Plan;

use super::{bounds, e, init_font, panel, COLORS};

/// One panel: y label and its named series.
pub type Panel<'a> = (&'a str, Vec<(&'a str, Vec<f64>)>);

/// Panels over the station s [m], the plan's curvature κ [1/km] on top.
pub fn over_s_png(path: &Path, title: &str, plan: &Plan, s: &[f64], panels: &[Panel<'_>]) -> Result<()> {
    init_font();
    let st = plan.sample(1.0);
    let ks: Vec<f64> = st.iter().map(|p| p.s).collect();
    let kv: Vec<f64> = st.iter().map(|p| p.kappa * 1e3).collect();
    let n = panels.len() + 1;
    let h = 260 * n as u32 + 40;
    let root = BitMapBackend::new(path, (1200, h)).into_drawing_area();
    root.fill(&WHITE).map_err(e(path))?;
    let root = root.titled(title, ("sans-serif", 24)).map_err(e(path))?;
    let areas = root.split_evenly((n, 1));
    let x0 = 0.0_f64.min(s.first().copied().unwrap_or(0.0));
    let x1 = plan.length().max(s.last().copied().unwrap_or(0.0));
    type Drawn<'b> = (&'b str, &'b [f64], Vec<(&'b str, &'b [f64])>);
    let mut all: Vec<Drawn<'_>> = vec![("curvature [1/km]", &ks, vec![("curvature (+ left)", &kv[..])])];
    for (label, series) in panels {
        all.push((label, s, series.iter().map(|(nm, v)| (*nm, &v[..])).collect()));
    }
    for (area, (ylabel, x, series)) in areas.iter().zip(all) {
        panel(area, (x0, x1), ("s [m]", ylabel), x, &series, path)?;
    }
    root.present().map_err(e(path))?;
    Ok(())
}

/// The plan view: the lane centre and both lane edges in the world x–y plane, equal scales, a
/// mark every 500 m of s.
pub fn plan_view_png(plan: &Plan, path: &Path) -> Result<()> {
    init_font();
    let st = plan.sample(1.0);
    let half = 0.5 * plan.lane_width;
    let c = plan.lane_offset;
    let pts = |n: f64| -> Vec<(f64, f64)> { st.iter().map(|p| p.offset(n)).collect() };
    let (centre, left, right) = (pts(c), pts(c + half), pts(c - half));
    let (xlo, xhi) = bounds(centre.iter().map(|p| p.0));
    let (ylo, yhi) = bounds(centre.iter().map(|p| p.1));
    // Equal scales: widen the shorter range.
    let span = (xhi - xlo).max(yhi - ylo);
    let (xm, ym) = (0.5 * (xlo + xhi), 0.5 * (ylo + yhi));
    let (xr, yr) = (xm - 0.5 * span..xm + 0.5 * span, ym - 0.5 * span..ym + 0.5 * span);
    let root = BitMapBackend::new(path, (1100, 1100)).into_drawing_area();
    root.fill(&WHITE).map_err(e(path))?;
    let mut ch = ChartBuilder::on(&root)
        .caption(
            format!("Road plan {}: {:.0} m, lane {} m (edges drawn)", plan.name, plan.length(), plan.lane_width),
            ("sans-serif", 24),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(xr, yr)
        .map_err(e(path))?;
    ch.configure_mesh()
        .x_label_formatter(&super::tick_ref)
        .y_label_formatter(&super::tick_ref)
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()
        .map_err(e(path))?;
    for (pts, name, col, wdt) in
        [(&left, "lane edges", COLORS[3], 1), (&right, "", COLORS[3], 1), (&centre, "lane centre", COLORS[0], 2)]
    {
        let s = ch.draw_series(LineSeries::new(pts.iter().copied(), col.stroke_width(wdt))).map_err(e(path))?;
        if !name.is_empty() {
            s.label(name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col));
        }
    }
    let marks: Vec<(f64, f64, String)> = st
        .iter()
        .filter(|p| (p.s.round() as i64) % 500 == 0 && (p.s - p.s.round()).abs() < 0.6)
        .map(|p| {
            let (x, y) = p.offset(c);
            (x, y, format!("s = {:.0} m", p.s))
        })
        .collect();
    ch.draw_series(marks.iter().map(|(x, y, _)| Circle::new((*x, *y), 5, BLACK.filled()))).map_err(e(path))?;
    ch.draw_series(marks.iter().map(|(x, y, t)| Text::new(t.clone(), (*x, *y), ("sans-serif", 18))))
        .map_err(e(path))?;
    ch.configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(e(path))?;
    root.present().map_err(e(path))?;
    Ok(())
}
