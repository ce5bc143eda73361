//! The subcommands' bodies.

use std::path::Path;

use anyhow::{bail, Context as _, Result};
use wheelroad::fmu::package;
use wheelroad::registry;

pub mod friction;
mod plot;
pub mod simulate;

/// `wheelroad fmu`: one .fmu per registered model.
pub fn fmu(out: &Path, lib: Option<&Path>, xml_dir: Option<&Path>) -> Result<()> {
    if registry::MODELS.is_empty() {
        bail!("this build registers no models");
    }
    let lib = package::find_library(lib)?;
    for m in registry::MODELS {
        let path = package::write_fmu(m, &lib, out)?;
        let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        println!("wrote {} ({:.1} KiB) — {}", path.display(), size as f64 / 1024.0, m.description);
        if let Some(dir) = xml_dir {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
            let p = dir.join(format!("{}.xml", m.fmi.identifier));
            std::fs::write(&p, (m.model_description)()).with_context(|| format!("cannot write {}", p.display()))?;
            println!("wrote {}", p.display());
        }
    }
    println!("library: {}", lib.display());
    Ok(())
}

/// `wheelroad modal MODEL`.
pub fn modal(model: &str, json: bool) -> Result<()> {
    match model.to_ascii_lowercase().as_str() {
        "tatra815" => {}
        _ => bail!("unknown model \"{model}\" for modal analysis; known: tatra815"),
    }
    let m = wheelroad::vehicle::tatra815::Tatra815::default();
    let modal = m.modal().map_err(anyhow::Error::msg)?;
    let dofs = wheelroad::vehicle::tatra815::Tatra815::dof_names();
    if json {
        let v = serde_json::json!({
            "model": "Tatra815",
            "frequencies_hz": modal.frequencies_hz,
            "dofs": dofs.iter().map(|(n, u)| serde_json::json!({"name": n, "unit": u})).collect::<Vec<_>>(),
            "modes": modal.modes,
            "normalisation": "M-orthonormal (phi^T M phi = 1), largest-magnitude component positive",
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!("Tatra815 — undamped natural frequencies and mode shapes (M-orthonormal; units per DOF)");
    print!("{:<22}", "DOF [unit]");
    for k in 0..modal.frequencies_hz.len() {
        print!("{:>11}", format!("mode {}", k + 1));
    }
    println!();
    print!("{:<22}", "frequency [Hz]");
    for f in &modal.frequencies_hz {
        print!("{f:>11.4}");
    }
    println!();
    for (i, (n, u)) in dofs.iter().enumerate() {
        print!("{:<22}", format!("{n} [{u}]"));
        for mode in &modal.modes {
            // Components below 1e-12 of the mode's largest are round-off: print 0.
            let big = mode.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let v = if mode[i].abs() < 1e-12 * big { 0.0 } else { mode[i] };
            if v == 0.0 {
                print!("{:>11}", "0");
            } else {
                print!("{v:>11.3e}");
            }
        }
        println!();
    }
    Ok(())
}

/// `wheelroad demo`: packages the FMUs, then drives Tatra815.fmu through
/// the bundled master (the same path any importer takes: zip, XML, dlopen,
/// fmi2 calls) over a cosine bump under both tracks at 10 m from the start,
/// and prints each tyre's load.
pub fn demo(out: &Path, height: f64, speed_kmh: f64) -> Result<()> {
    use wheelroad::master::simulate::{simulate, InputTable, SimOptions};
    use wheelroad::vehicle::tatra815::{Tatra815, TYRES};

    fmu(out, None, None)?;
    let path = out.join("Tatra815.fmu");
    let fmu = wheelroad::master::open_fmu(&path).with_context(|| format!("cannot open {}", path.display()))?;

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

/// `wheelroad cosim SYSTEM.ssp`: an SSP system of coupled FMUs.
pub fn cosim(
    ssp: &Path,
    step: f64,
    stop: Option<f64>,
    algorithm: &str,
    rollback: bool,
    output: Option<&Path>,
    record: Vec<String>,
    plot_path: Option<&Path>,
) -> Result<()> {
    use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions};
    if let Some(p) = plot_path {
        plot::check_extension(p)?;
    }
    let algorithm = match algorithm {
        "jacobi" => Algorithm::Jacobi,
        "gauss-seidel" | "gauss_seidel" | "gaussseidel" => Algorithm::GaussSeidel,
        other => bail!("unknown --algorithm {other:?}: give jacobi or gauss-seidel"),
    };
    let sys = open_ssp(ssp).with_context(|| format!("cannot open {}", ssp.display()))?;
    let opts = CosimOptions { step, stop, algorithm, rollback, record, ..Default::default() };
    let r = cosimulate(&sys, &opts).with_context(|| format!("co-simulation of {} failed", ssp.display()))?;
    match output {
        Some(p) => {
            r.to_csv(p)?;
            eprintln!("wrote {} ({} rows, {} columns)", p.display(), r.rows.len(), r.columns.len());
        }
        None if plot_path.is_none() => print!("{}", r.to_csv_string()),
        None => {}
    }
    if let Some(p) = plot_path {
        // Column "Component.variable": the unit from that component's modelDescription.
        let units: Vec<String> = r.columns[1..]
            .iter()
            .map(|c| {
                let (comp, var) = c.split_once('.').unwrap_or(("", c.as_str()));
                sys.ssd
                    .components
                    .iter()
                    .position(|k| k.name == comp)
                    .map(|i| simulate::unit_of(sys.fmus[i].model_description(), var))
                    .unwrap_or_default()
            })
            .collect();
        simulate::write_atomically(p, |tmp| plot::plot(&r, &units, tmp))?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}
