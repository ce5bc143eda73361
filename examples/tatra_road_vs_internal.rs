//! The figure of docs/powertrain.md, "Jacobi and the road": two tyre forces of `tatra_road.ssp`
//! (Road.fmu + Tatra815, Jacobi at 1 ms, as shipped) over those of Tatra815 alone on its
//! internal road (the same `road.iso.*` bindings, `road.source = iso8608`), and their difference.
//!
//!     cargo run --release --example tatra_road_vs_internal -- docs/img/tatra_road_vs_internal.png [STOP]
//!
//! STOP [s] defaults to 3. It packages the integer-switch FMUs the shipped system embeds from the
//! library cargo builds (as `wheelroad fmu` does), runs both in the bundled master and prints the
//! RMS difference of each force in % of its dynamic RMS (the test
//! `road_fmu_and_tatra815_reproduce_the_internal_road_better_with_a_smaller_step` bounds it).

use std::path::{Path, PathBuf};

use plotters::prelude::*;
use wheelroad::fmu::ssp::System;
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions};
use wheelroad::master::SimResult;
use wheelroad::powertrain::systems::{self, FmuDir};
use wheelroad::road::stats::std_of;

const FONT: &[u8] = include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/fonts/DejaVuSans.ttf"));
const TYRES: [(&str, &str); 2] = [("frontRight", "front right"), ("rearLeft2", "rear left 2")];

fn run(sys: &System, dir: &Path, file: &str, stop: f64, record: &[String]) -> SimResult {
    let path = dir.join(file);
    sys.write(&path).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
    let ssp = open_ssp(&path).unwrap_or_else(|e| panic!("cannot open {}: {e}", path.display()));
    let o = CosimOptions {
        step: systems::STEP,
        stop: Some(stop),
        algorithm: Algorithm::Jacobi,
        record: record.to_vec(),
        ..Default::default()
    };
    cosimulate(&ssp, &o).unwrap_or_else(|e| panic!("{file}: {e}"))
}

fn main() {
    let usage = "usage: tatra_road_vs_internal OUT.png [STOP]";
    let out = PathBuf::from(std::env::args().nth(1).expect(usage));
    let stop: f64 = std::env::args().nth(2).map(|s| s.parse().expect(usage)).unwrap_or(3.0);
    let tree = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = wheelroad::fmu::package::build_library(tree, true, None).expect("the library builds");
    let tmp = tempfile::tempdir().expect("a temporary folder");
    for id in ["Road", "Tatra815"] {
        let m = wheelroad::registry::by_identifier(id).expect("a registered model");
        wheelroad::fmu::package::write_fmu_as(m, &lib, tmp.path(), true).expect("the FMU packages");
    }
    let coupled = systems::tatra_road(&FmuDir(tmp.path().to_owned()));
    let alone = systems::tatra_alone(&coupled);
    let record: Vec<String> = TYRES.iter().map(|(t, _)| format!("Tatra815.tyre.{t}.Fz")).collect();
    let a = run(&coupled, tmp.path(), "coupled.ssp", stop, &record);
    let b = run(&alone, tmp.path(), "alone.ssp", stop, &record);
    let t: Vec<f64> = a.rows.iter().map(|r| r[0]).collect();
    let kn = |r: &SimResult, c: &str| -> Vec<f64> {
        r.column(c).unwrap_or_else(|| panic!("no column {c}")).into_iter().map(|x| 1e-3 * x).collect()
    };
    let series: Vec<(Vec<f64>, Vec<f64>)> = record.iter().map(|c| (kn(&a, c), kn(&b, c))).collect();
    for ((_, name), (fa, fb)) in TYRES.iter().zip(&series) {
        let dyn_rms = std_of(fb);
        let diff = (fa.iter().zip(fb).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / fb.len() as f64).sqrt();
        println!(
            "{name} tyre: RMS difference {:.3} kN = {:.2} % of the internal road's dynamic RMS {:.2} kN",
            diff,
            100.0 * diff / dyn_rms,
            dyn_rms
        );
    }
    plot(&out, &t, &series).unwrap_or_else(|e| panic!("cannot plot {}: {e}", out.display()));
    println!("wrote {}", out.display());
}

fn plot(out: &Path, t: &[f64], series: &[(Vec<f64>, Vec<f64>)]) -> Result<(), Box<dyn std::error::Error>> {
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).map_err(|_| "the bundled font")?;
    let root = BitMapBackend::new(out, (1200, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((3, 1));
    let t1 = *t.last().unwrap_or(&1.0);
    let colours = [RGBColor(31, 119, 180), RGBColor(255, 127, 14)];
    let range = |v: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(x), h.max(x)));
        let pad = 0.05 * (hi - lo).max(1e-9);
        (lo - pad)..(hi + pad)
    };
    for (k, ((_, name), (fa, fb))) in TYRES.iter().zip(series).enumerate() {
        let y = range(&mut fa.iter().chain(fb).copied());
        let mut c = ChartBuilder::on(&panels[k])
            .caption(format!("{name} tyre force"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, y)?;
        c.configure_mesh().x_desc("time [s]").y_desc("Fz [kN]").draw()?;
        c.draw_series(LineSeries::new(t.iter().copied().zip(fb.iter().copied()), BLACK.stroke_width(3)))?
            .label("Tatra815 on its internal road")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(3)));
        c.draw_series(LineSeries::new(t.iter().copied().zip(fa.iter().copied()), colours[k].stroke_width(1)))?
            .label("Road.fmu + Tatra815 (tatra_road.ssp, Jacobi, 1 ms)")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colours[k]));
        c.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    }
    let diffs: Vec<Vec<f64>> = series.iter().map(|(a, b)| a.iter().zip(b).map(|(x, y)| x - y).collect()).collect();
    let y = range(&mut diffs.iter().flatten().copied());
    let mut c = ChartBuilder::on(&panels[2])
        .caption("coupled − internal", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t1, y)?;
    c.configure_mesh().x_desc("time [s]").y_desc("ΔFz [kN]").draw()?;
    for (k, ((_, name), d)) in TYRES.iter().zip(&diffs).enumerate() {
        c.draw_series(LineSeries::new(t.iter().copied().zip(d.iter().copied()), colours[k]))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colours[k]));
    }
    c.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    root.present()?;
    Ok(())
}
