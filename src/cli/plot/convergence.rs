//! `wheelroad cosim --convergence`'s figure: the largest coupling error against the
//! communication step on log–log axes, one panel per unit, one line per (variable, algorithm)
//! (Jacobi solid, Gauss–Seidel dashed, one colour per variable) and a slope-1 guide line.

use std::path::Path;

use anyhow::{anyhow, bail, Result};
use plotters::coord::combinators::BindKeyPoints as _;
use plotters::coord::Shift;
use plotters::prelude::*;
use wheelroad::master::convergence::{algorithm_name, Convergence};
use wheelroad::master::cosim::Algorithm;

use super::COLORS;

const WIDTH: u32 = 1100;

/// One line of a panel: the variable's index, the algorithm, the (step, error) points.
type Line = (usize, Algorithm, Vec<(f64, f64)>);

/// A panel's height: at least 420 px, more when the legend needs it.
fn panel_height(lines: usize) -> u32 {
    (200 + 22 * lines as u32).max(420)
}

/// Draws `c` to `path` (.png or .svg); `units[i]` is the unit of `c.variables[i]`.
pub fn plot(c: &Convergence, units: &[String], system: &str, path: &Path) -> Result<()> {
    super::init_font();
    let mut groups: Vec<(&str, Vec<usize>)> = Vec::new();
    for (i, u) in units.iter().enumerate() {
        match groups.iter_mut().find(|(g, _)| *g == u.as_str()) {
            Some((_, v)) => v.push(i),
            None => groups.push((u.as_str(), vec![i])),
        }
    }
    if groups.is_empty() {
        bail!("nothing to plot: no variables compared");
    }
    let size = (WIDTH, groups.iter().map(|(_, v)| panel_height(2 * v.len() + 1)).sum());
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")) {
        draw(SVGBackend::new(path, size).into_drawing_area(), c, &groups, system)
    } else {
        draw(BitMapBackend::new(path, size).into_drawing_area(), c, &groups, system)
    }
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    c: &Convergence,
    groups: &[(&str, Vec<usize>)],
    system: &str,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("plot: {e}");
    root.fill(&WHITE).map_err(e)?;
    let areas = super::stack(&root, groups.iter().map(|(_, v)| panel_height(2 * v.len() + 1)));
    let (hmin, hmax) = (c.steps[0], c.steps[c.steps.len() - 1]);
    let (x0, x1) = (hmin / 1.5, hmax * 1.5);
    for (k, (area, (unit, vars))) in areas.iter().zip(groups).enumerate() {
        let series: Vec<Line> = vars
            .iter()
            .flat_map(|&v| [Algorithm::Jacobi, Algorithm::GaussSeidel].map(|a| (v, a)))
            .map(|(v, a)| {
                let pts = c
                    .rows
                    .iter()
                    .filter(|r| r.algorithm == a && r.variable == c.variables[v] && r.max > 0.0 && r.max.is_finite())
                    .map(|r| (r.step, r.max))
                    .collect();
                (v, a, pts)
            })
            .collect();
        let all: Vec<(f64, f64)> = series.iter().flat_map(|(_, _, p)| p.iter().copied()).collect();
        let (lo, hi) = all.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &(_, y)| (a.min(y), b.max(y)));
        let (lo, hi) = if all.is_empty() { (1e-12, 1.0) } else { (lo / 3.0, hi * 3.0) };
        let caption = if k == 0 {
            format!(
                "{system}: coupling error vs communication step (reference: Gauss–Seidel at {} s, t = {} … {} s)",
                super::tick(c.reference_step),
                c.start,
                c.stop
            )
        } else {
            String::new()
        };
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 18))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(85)
            .build_cartesian_2d((x0..x1).log_scale().with_key_points(c.steps.clone()), (lo..hi).log_scale())
            .map_err(e)?;
        let u = if unit.is_empty() { "1" } else { unit };
        chart
            .configure_mesh()
            .light_line_style(BLACK.mix(0.05))
            .x_desc("communication step H [s]")
            .y_desc(format!("largest |y_H − y_ref| [{u}]"))
            .x_label_formatter(&super::tick_ref)
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        for (v, a, pts) in &series {
            let colour = COLORS[vars.iter().position(|x| x == v).unwrap_or(0) % COLORS.len()];
            let order = c
                .orders
                .iter()
                .find(|o| o.algorithm == *a && o.variable == c.variables[*v])
                .map_or(f64::NAN, |o| o.of_max);
            let label = format!("{} – {} (order {:.2})", c.variables[*v], algorithm_name(*a), order);
            let style = colour.stroke_width(2);
            let drawn = match a {
                Algorithm::Jacobi => chart.draw_series(LineSeries::new(pts.clone(), style)),
                Algorithm::GaussSeidel => chart.draw_series(DashedLineSeries::new(pts.clone(), 10, 6, style)),
            };
            let dashed = *a == Algorithm::GaussSeidel;
            drawn.map_err(e)?.label(label).legend(move |(x, y)| {
                let w = if dashed { 8 } else { 22 };
                PathElement::new(vec![(x, y), (x + w, y)], colour.stroke_width(2))
            });
            let filled = *a == Algorithm::Jacobi;
            chart
                .draw_series(pts.iter().map(|&p| {
                    let s = if filled { colour.filled() } else { colour.stroke_width(2) };
                    Circle::new(p, 4, s)
                }))
                .map_err(e)?;
        }
        // The slope-1 guide through the geometric mean of the panel's points, a factor 2 below.
        if !all.is_empty() {
            let lc = all.iter().map(|(h, y)| (y / h).ln()).sum::<f64>() / all.len() as f64;
            let k = lc.exp() / 2.0;
            let guide = [hmin, hmax].map(|h| (h, k * h));
            chart
                .draw_series(DashedLineSeries::new(guide, 4, 4, BLACK.mix(0.6).stroke_width(1)))
                .map_err(e)?
                .label("slope 1 (first order)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], BLACK.mix(0.6)));
        }
        super::draw_legend(&mut chart, SeriesLabelPosition::LowerRight).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
