//! A sweep's table as lines for a figure (`wheelroad sweep --plot`, docs/sweep.md): one
//! statistic column over one parameter column, one line for each combination of the other
//! parameters, and at each point the mean over the runs that differ only in the seed (or
//! repeat a case) with its 95 % confidence interval (Student t, [`estimate`]). Failed runs
//! and non-finite statistics are left out and counted.

use super::run::Table;
use super::spec::Param;
use crate::study::pavement_seeds::{estimate, Estimate};

/// One point of a line: the index of its x value in [`Lines::xs`], the estimate over its runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub x: usize,
    pub y: Estimate,
    pub runs: usize,
}

/// One line: the other parameters' values ("" when nothing else varies) and its points.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    pub label: String,
    pub points: Vec<Point>,
}

/// The lines of one statistic column over one parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Lines {
    /// The parameter column on the x axis and the statistic column on the y axis.
    pub x_name: String,
    pub y_name: String,
    /// The x values: ascending when every one is a number, else in the table's order.
    pub xs: Vec<Param>,
    pub numeric: bool,
    pub lines: Vec<Line>,
    /// Runs left out: failed, or a non-finite statistic.
    pub left_out: usize,
}

/// The distinct values of parameter column `c` among the rows, in first-seen order.
fn distinct(t: &Table, c: usize) -> Vec<Param> {
    let mut out: Vec<Param> = Vec::new();
    for r in &t.rows {
        if let Some(v) = &r.case.values[c] {
            if !out.contains(v) {
                out.push(v.clone());
            }
        }
    }
    out
}

/// The default x axis: the first parameter column other than the seed's that takes two or
/// more values, else the seed's; None when no column varies.
pub fn default_x(t: &Table, seed: Option<&str>) -> Option<String> {
    let varies = |c: usize| distinct(t, c).len() >= 2;
    let pick = |seedless: bool| {
        t.params
            .iter()
            .enumerate()
            .find(|(c, n)| (Some(n.as_str()) != seed) == seedless && varies(*c))
            .map(|(_, n)| n.clone())
    };
    pick(true).or_else(|| pick(false))
}

/// The lines of statistic column `y` over parameter column `x` (see the module
/// documentation); `seed` is the SPEC's seed column, whose runs are averaged; `unit(name)`
/// is a parameter's unit ("" for none), for the lines' labels ("speed = 36 km/h").
pub fn lines(t: &Table, x: &str, y: &str, seed: Option<&str>, unit: &dyn Fn(&str) -> String) -> Result<Lines, String> {
    let xc = t
        .params
        .iter()
        .position(|p| p == x)
        .ok_or_else(|| format!("{x:?} is not a parameter column of the sweep (they are: {})", list(&t.params)))?;
    let yc = t
        .stats
        .iter()
        .position(|s| s == y)
        .ok_or_else(|| format!("{y:?} is not a statistic column of the sweep (they are: {})", list(&t.stats)))?;
    let mut xs = distinct(t, xc);
    let numeric = xs.iter().all(|v| v.as_f64().is_some());
    if numeric {
        xs.sort_by(|a, b| a.as_f64().unwrap_or(0.0).total_cmp(&b.as_f64().unwrap_or(0.0)));
    }
    let others: Vec<usize> = (0..t.params.len()).filter(|&c| c != xc && Some(t.params[c].as_str()) != seed).collect();
    let label_of = |values: &[Option<Param>]| {
        others
            .iter()
            .filter_map(|&c| {
                values[c].as_ref().map(|v| {
                    let u = unit(&t.params[c]);
                    if u.is_empty() {
                        format!("{} = {v}", t.params[c])
                    } else {
                        format!("{} = {v} {u}", t.params[c])
                    }
                })
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    // (line label, x index) → the finite y values; the lines in the table's order (failed
    // runs count for the order too, so it does not depend on which runs failed).
    let mut groups: Vec<(String, Vec<Vec<f64>>)> = Vec::new();
    let mut left_out = 0;
    for r in &t.rows {
        let label = label_of(&r.case.values);
        let g = match groups.iter().position(|(l, _)| *l == label) {
            Some(g) => g,
            None => {
                groups.push((label, vec![Vec::new(); xs.len()]));
                groups.len() - 1
            }
        };
        let (Ok(stats), Some(xv)) = (&r.result, &r.case.values[xc]) else {
            left_out += 1;
            continue;
        };
        let v = stats[yc];
        if !v.is_finite() {
            left_out += 1;
            continue;
        }
        let xi = xs.iter().position(|p| p == xv).unwrap_or(0);
        groups[g].1[xi].push(v);
    }
    let lines = groups
        .into_iter()
        .filter(|(_, at)| at.iter().any(|v| !v.is_empty()))
        .map(|(label, at)| Line {
            label,
            points: at
                .iter()
                .enumerate()
                .filter(|(_, v)| !v.is_empty())
                .map(|(x, v)| Point { x, y: estimate(v), runs: v.len() })
                .collect(),
        })
        .collect();
    Ok(Lines { x_name: x.to_owned(), y_name: y.to_owned(), xs, numeric, lines, left_out })
}

fn list(names: &[String]) -> String {
    if names.is_empty() {
        "none".to_owned()
    } else {
        names.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::run::Row;
    use crate::sweep::spec::Case;

    fn none(_: &str) -> String {
        String::new()
    }

    /// A table over mass (3 values, given unsorted) × stiffness (2) × seed (2), with one failed
    /// run and one NaN statistic; y = mass + 10·stiffness + seed/10.
    fn table() -> Table {
        let mut rows = Vec::new();
        for (i, (m, k, s)) in [3.0, 1.0, 2.0]
            .iter()
            .flat_map(|&m| [5, 7].into_iter().flat_map(move |k| [1, 2].into_iter().map(move |s| (m, k, s))))
            .enumerate()
        {
            let y = m + 10.0 * k as f64 + s as f64 / 10.0;
            let result = match i {
                0 => Err("refused".to_owned()),
                1 => Ok(vec![f64::NAN, 0.0]),
                _ => Ok(vec![y, -y]),
            };
            let values = vec![Some(Param::Num(m)), Some(Param::Int(k)), Some(Param::Int(s))];
            rows.push(Row { case: Case { index: i, values }, result });
        }
        Table { params: vec!["m".into(), "k".into(), "seed".into()], stats: vec!["o.max".into(), "o.min".into()], rows }
    }

    #[test]
    fn lines_average_the_seeds_and_group_the_other_parameters() {
        let t = table();
        assert_eq!(default_x(&t, Some("seed")).as_deref(), Some("m"));
        let l = lines(&t, "m", "o.max", Some("seed"), &none).unwrap();
        assert!(l.numeric);
        assert_eq!(l.xs, [1.0, 2.0, 3.0].map(Param::Num));
        assert_eq!(l.left_out, 2, "the failed run and the NaN");
        let labels: Vec<&str> = l.lines.iter().map(|x| x.label.as_str()).collect();
        assert_eq!(labels, ["k = 5", "k = 7"]);
        // m = 3, k = 5 has no run left (one failed, one NaN): no point there
        let p = &l.lines[0].points;
        assert_eq!(p.iter().map(|p| (p.x, p.runs)).collect::<Vec<_>>(), [(0, 2), (1, 2)]);
        assert_eq!(l.lines[1].points.len(), 3);
        let at = |line: usize, x: usize| l.lines[line].points.iter().find(|p| p.x == x).unwrap().y;
        assert!((at(0, 0).mean - (1.0 + 50.0 + 0.15)).abs() < 1e-12);
        // two seeds 0.1 apart: s = 0.0707, t_1 = 12.706, half-width = 12.706·s/√2 = 0.635
        assert!((at(0, 0).half_width - 12.706_2 * (0.005f64).sqrt() / 2f64.sqrt()).abs() < 1e-3, "{:?}", at(0, 0));
        assert_eq!(l.lines[1].points[2].runs, 2);
    }

    #[test]
    fn the_x_axis_can_be_any_column_and_names_are_checked() {
        let t = table();
        let kg = |n: &str| if n == "m" { "kg".to_owned() } else { String::new() };
        let l = lines(&t, "seed", "o.min", None, &kg).unwrap();
        assert_eq!(l.xs, [Param::Int(1), Param::Int(2)]);
        assert_eq!(l.lines.len(), 6, "m × k");
        // m = 3, k = 5: seed 1 failed; seed 2's o.min (0) is finite, one run, no interval
        assert_eq!(l.lines[0].label, "m = 3.0 kg, k = 5");
        assert_eq!(l.lines[0].points.len(), 1);
        let p = &l.lines[0].points[0];
        assert_eq!((p.x, p.runs, p.y.mean), (1, 1, 0.0));
        assert!(p.y.half_width.is_nan());
        let e = lines(&t, "mass", "o.max", None, &none).unwrap_err();
        assert!(e.contains("\"mass\" is not a parameter column") && e.contains("m, k, seed"), "{e}");
        let e = lines(&t, "m", "o.p95", None, &none).unwrap_err();
        assert!(e.contains("\"o.p95\" is not a statistic column") && e.contains("o.max, o.min"), "{e}");
        // only the seed varies: it is the default x; nothing varies: none
        let mut one = table();
        one.rows.retain(|r| r.case.values[0] == Some(Param::Num(1.0)) && r.case.values[1] == Some(Param::Int(5)));
        assert_eq!(default_x(&one, Some("seed")).as_deref(), Some("seed"));
        one.rows.truncate(1);
        assert_eq!(default_x(&one, Some("seed")), None);
    }

    #[test]
    fn text_values_keep_the_table_order() {
        let mut t = table();
        for r in &mut t.rows {
            let m = r.case.values[0].as_ref().and_then(Param::as_f64).unwrap();
            r.case.values[0] = Some(Param::Text(["", "A", "B", "C"][m as usize].to_owned()));
        }
        let l = lines(&t, "m", "o.max", Some("seed"), &none).unwrap();
        assert!(!l.numeric);
        assert_eq!(l.xs, ["C", "A", "B"].map(|s| Param::Text(s.to_owned())));
    }
}
