//! The `wheelroad` command line: thin, it calls the library's layers.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Context as _, Result};
use clap::{Parser, Subcommand};

mod cli;
mod cli_obstacle;
mod cli_road;
mod plot;

#[derive(Parser)]
#[command(
    name = "wheelroad",
    version,
    about = "Vehicle–road interaction models as FMI 2.0 co-simulation FMUs, and a co-simulation master that runs them"
)]
struct Args {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Package every model as an FMI 2.0 Co-Simulation .fmu
    Fmu {
        /// Output folder for the .fmu archives
        #[arg(long, default_value = "fmu")]
        out: PathBuf,
        /// The shared library to package (default: built from the source
        /// tree, or found next to this executable)
        #[arg(long)]
        lib: Option<PathBuf>,
        /// Also write each modelDescription.xml into this folder (the
        /// repository keeps them in modelDescription/)
        #[arg(long)]
        xml_dir: Option<PathBuf>,
    },
    /// Natural frequencies and mode shapes of a model (undamped, linear)
    Modal {
        /// The model: tatra815
        model: String,
        /// Print JSON instead of a table
        #[arg(long)]
        json: bool,
    },
    /// Run an SSP system of coupled FMUs (SystemStructure.ssd + .fmu files) with a fixed step
    Cosim {
        /// The .ssp archive
        ssp: PathBuf,
        /// Communication step [s] (required: an SSD has no step size)
        #[arg(long)]
        step: f64,
        /// Stop time [s] (default: the SSD's DefaultExperiment)
        #[arg(long)]
        stop: Option<f64>,
        /// Coupling: jacobi (all step from the same inputs) or gauss-seidel (in connection order)
        #[arg(long, default_value = "jacobi")]
        algorithm: String,
        /// Save all states before each step; on fmi2Discard restore them and redo the step in halves
        #[arg(long)]
        rollback: bool,
        /// Result CSV (default: printed to stdout)
        #[arg(long)]
        output: Option<PathBuf>,
        /// Columns to record, Component.variable,... (default: every connector)
        #[arg(long, value_delimiter = ',')]
        record: Vec<String>,
        /// Plot the recorded columns, one panel per unit (FILE.png or FILE.svg)
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// Build the FMUs and drive the Tatra815 FMU over a bump through the bundled master
    Demo {
        /// Output folder for the .fmu archives and the result CSV
        #[arg(long, default_value = "fmu")]
        out: PathBuf,
        /// Bump height [m] (negative: a dip)
        #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
        height: f64,
        /// Speed [km/h]
        #[arg(long, default_value_t = 36.0, allow_negative_numbers = true)]
        speed: f64,
    },
    /// Run an FMI 2.0 Co-Simulation FMU through the bundled master
    Simulate(cli::simulate::SimulateArgs),
    /// Road profiles: generate ISO 8608 roads, statistics of a profile file
    Road(cli_road::RoadArgs),
    /// The Tatra 815 pavement-load study over ISO 8608 classes (MODELS.md §3)
    PavementLoad(cli_road::PavementArgs),
    /// MIS-2 over an obstacle (MODELS.md §2, Mišún's runs); --compare runs the source's set side by side
    Obstacle(cli_obstacle::ObstacleArgs),
    /// Tyre–road friction laws μ(V) (Lamm–Herring, Stribeck, texture); --compare: the grip source's Fig. 27; --fit: the inverted Stribeck fit
    Friction(cli::friction::FrictionArgs),
}

/// Restores the default SIGPIPE action (the Rust runtime ignores it, so
/// `wheelroad … | head` would panic on the first write after `head` exits):
/// like every Unix filter, the command then ends quietly when its reader does.
#[cfg(unix)]
fn default_sigpipe() {
    extern "C" {
        fn signal(signum: i32, handler: usize) -> usize;
    }
    const SIGPIPE: i32 = 13; // Linux, macOS and the BSDs
    const SIG_DFL: usize = 0;
    // SAFETY: signal(2) with the default action is async-signal-safe and
    // called once, before any other thread exists.
    unsafe {
        signal(SIGPIPE, SIG_DFL);
    }
}

fn main() -> ExitCode {
    #[cfg(unix)]
    default_sigpipe();
    let args = Args::parse();
    match run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Args) -> Result<()> {
    match args.command {
        Cmd::Fmu { out, lib, xml_dir } => cli::fmu(&out, lib.as_deref(), xml_dir.as_deref()),
        Cmd::Modal { model, json } => cli::modal(&model, json),
        Cmd::Cosim { ssp, step, stop, algorithm, rollback, output, record, plot } => {
            cli::cosim(&ssp, step, stop, &algorithm, rollback, output.as_deref(), record, plot.as_deref())
        }
        Cmd::Demo { out, height, speed } => {
            if !(height.is_finite() && height.abs() <= 0.5) {
                bail!("--height {height} m is out of range: give a bump height between -0.5 and 0.5 m");
            }
            if !(speed.is_finite() && speed > 0.0 && speed <= 360.0) {
                bail!("--speed {speed} km/h is out of range: give a speed in (0, 360] km/h");
            }
            cli::demo(&out, height, speed).context("demo failed")
        }
        Cmd::Simulate(a) => cli::simulate::simulate(&a),
        Cmd::Road(r) => match r.cmd {
            cli_road::RoadCmd::Generate(a) => cli_road::generate_cmd(&a),
            cli_road::RoadCmd::Stats(a) => cli_road::stats_cmd(&a),
        },
        Cmd::PavementLoad(a) => cli_road::pavement_cmd(&a),
        Cmd::Obstacle(a) => cli_obstacle::obstacle_cmd(&a),
        Cmd::Friction(a) => cli::friction::friction_cmd(&a),
    }
}
