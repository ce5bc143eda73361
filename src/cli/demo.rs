//! `wheelroad demo`: packages the FMUs and drives Tatra815.fmu over a bump
//! through the bundled master.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use clap::Args;

#[derive(Args)]
pub struct DemoArgs {
    /// Output folder for the .fmu archives and the result CSV
    #[arg(long, default_value = "fmu")]
    pub out: PathBuf,
    /// Bump height [m] (negative: a dip)
    #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
    pub height: f64,
    /// Speed [km/h]
    #[arg(long, default_value_t = 36.0, allow_negative_numbers = true)]
    pub speed: f64,
}

/// `wheelroad demo`: checks the bump and the speed, then runs [`demo`].
pub fn run(a: &DemoArgs) -> Result<()> {
    let (height, speed) = (a.height, a.speed);
    if !(height.is_finite() && height.abs() <= 0.5) {
        bail!("--height {height} m is out of range: give a bump height between -0.5 and 0.5 m");
    }
    if !(speed.is_finite() && speed > 0.0 && speed <= 360.0) {
        bail!("--speed {speed} km/h is out of range: give a speed in (0, 360] km/h");
    }
    demo(&a.out, height, speed).context("demo failed")
}

/// `wheelroad demo`: packages the FMUs, then drives Tatra815.fmu through
/// the bundled master (the same path any importer takes: zip, XML, dlopen,
/// fmi2 calls) over a cosine bump under both tracks at 10 m from the start,
/// and prints each tyre's load.
fn demo(out: &Path, height: f64, speed_kmh: f64) -> Result<()> {
    use wheelroad::master::simulate::{simulate, InputTable, SimOptions};
    use wheelroad::vehicle::tatra815::{Tatra815, TYRES};

    super::fmu::package_all(out, None, None)?;
    let path = out.join("Tatra815.fmu");
    let fmu = wheelroad::master::open_fmu(&path).context("cannot open the FMU")?; // its error names the file

    // The road: a cosine bump of `height` over 0.5 m starting at x_b = 10 m.
    let (xb, len) = (10.0, 0.5);
    let bump = |x: f64| {
        if x > xb && x < xb + len {
            0.5 * height * (1.0 - (2.0 * std::f64::consts::PI * (x - xb) / len).cos())
        } else {
            0.0
        }
    };
    let v = speed_kmh / 3.6;
    let x_start = Tatra815::default().tyre_positions();
    let x_last = x_start.iter().cloned().fold(f64::INFINITY, f64::min);
    let stop = ((xb + len - x_last) / v + 2.0).max(1.0);
    let dt = 1e-3;
    let n = (stop / dt).round() as usize;
    let mut header = vec!["time".to_string()];
    header.extend(TYRES.iter().map(|t| format!("road.{t}.z")));
    header.push("vehicle.speed".into());
    let rows: Vec<Vec<f64>> = (0..=n)
        .map(|k| {
            let t = k as f64 * dt;
            let mut r = vec![t];
            r.extend(x_start.iter().map(|x0| bump(x0 + v * t)));
            r.push(v);
            r
        })
        .collect();
    let inputs = InputTable::new(header, rows)?;
    let mut record: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    record.extend(TYRES.iter().map(|t| format!("tyre.{t}.liftOff")));
    record.extend(["body.z", "body.az", "vehicle.x"].map(String::from));
    let opts = SimOptions { stop: Some(stop), step: Some(dt), inputs: Some(inputs), record, ..Default::default() };
    let r = simulate(&fmu, &opts)?;
    let csv = out.join("demo_tatra815.csv");
    r.to_csv(&csv)?;

    let fz0 = Tatra815::default().static_loads();
    println!();
    println!(
        "Tatra815.fmu through the bundled master: {height} m cosine bump ({len} m long) at x = {xb} m, {speed_kmh} km/h, {stop:.2} s in {dt} s steps"
    );
    println!(
        "{:<12} {:>12} {:>12} {:>12} {:>10} {:>14}",
        "tyre", "static [kN]", "min [kN]", "max [kN]", "max/static", "lift-off [s]"
    );
    for (j, t) in TYRES.iter().enumerate() {
        let f = r.column(&format!("tyre.{t}.Fz")).unwrap_or_default();
        let lift = r.column(&format!("tyre.{t}.liftOff")).unwrap_or_default();
        let (mn, mx) = f.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
        let airborne = lift.iter().filter(|x| **x != 0.0).count() as f64 * dt;
        println!(
            "{:<12} {:>12.2} {:>12.2} {:>12.2} {:>10.3} {:>14.3}",
            t,
            fz0[j] / 1e3,
            mn / 1e3,
            mx / 1e3,
            mx / fz0[j],
            airborne
        );
    }
    println!("time histories: {} ({} rows; forces in N, lift-off 0/1)", csv.display(), r.rows.len());
    Ok(())
}
