//! The `wheelroad` command line: the clap [`Args`] and [`Cmd`], and [`run`],
//! which hands each subcommand to its own file. The files only parse, check
//! and print; the work is in the library (`wheelroad::…`).
//!
//! - `fmu.rs`, `modal.rs`, `demo.rs`, `cosim.rs`, `simulate.rs`, `road.rs`
//!   (`road generate | stats`), `pavement.rs` (`pavement-load`), `obstacle.rs`,
//!   `tyre.rs` (`tyre eval | curves | check`), `friction.rs`, `sweep.rs`, `track.rs` (`track plan`):
//!   one subcommand each, with its `…Args` and `pub fn run(&…Args)`;
//! - `surface_args.rs`: `--unevenness`, `--path-const` and `--class`, which `track` and `braking`
//!   flatten into their arguments and check the same way;
//! - `plot/`: the plots (`mod.rs`: road, pavement and obstacle PNGs and the
//!   embedded font; `series.rs`: simulate/cosim results, one panel per unit; `convergence.rs`:
//!   `cosim --convergence`'s error against the step, log–log; `track.rs`: the
//!   road plan's plan view and charts over s under its curvature diagram),
//!   drawn from the library's data types or the plot module's own.
//!
//! Adding a subcommand `wheelroad foo` takes one file, one enum variant and
//! one dispatch line:
//!
//! 1. `src/cli/foo.rs` with `#[derive(clap::Args)] pub struct FooArgs { … }`
//!    (each flag's doc comment is its help) and
//!    `pub fn run(a: &FooArgs) -> anyhow::Result<()>`;
//! 2. `pub mod foo;` below and a variant `Foo(foo::FooArgs)` of [`Cmd`], whose
//!    doc comment is the subcommand's one-line help;
//! 3. `Cmd::Foo(a) => foo::run(&a),` in [`run`].
//!
//! Nothing under `src/cli/` uses this file (it would be a cycle, see
//! `tests/module_cycles.rs`): a helper two subcommands share lives in one of
//! them or in a small module of its own.

use anyhow::Result;
use clap::{Parser, Subcommand};

pub mod braking;
pub mod cosim;
pub mod demo;
pub mod fmu;
pub mod friction;
pub mod modal;
pub mod obstacle;
pub mod pavement;
pub mod plot;
pub mod progress;
pub mod road;
pub mod simulate;
pub mod surface_args;
pub mod sweep;
pub mod track;
pub mod tyre;

#[derive(Parser)]
#[command(
    name = "wheelroad",
    version,
    about = "Vehicle–road interaction models as FMI 2.0 co-simulation FMUs, and a co-simulation master that runs them"
)]
pub struct Args {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
pub enum Cmd {
    /// Package every model as an FMI 2.0 Co-Simulation .fmu
    Fmu(fmu::FmuArgs),
    /// Natural frequencies and mode shapes of a model (undamped, linear)
    Modal(modal::ModalArgs),
    /// Run an SSP system of coupled FMUs (SystemStructure.ssd + .fmu files) with a fixed step
    Cosim(cosim::CosimArgs),
    /// Build the FMUs and drive the Tatra815 FMU over a bump through the bundled master
    Demo(demo::DemoArgs),
    /// Run an FMI 2.0 Co-Simulation FMU through the bundled master
    Simulate(simulate::SimulateArgs),
    /// Road profiles: generate ISO 8608 roads, statistics of a profile file
    Road(road::RoadArgs),
    /// The Tatra 815 pavement-load study over ISO 8608 classes (docs/road-commands.md)
    PavementLoad(pavement::PavementArgs),
    /// MIS-2 over an obstacle (Mišún 1990's runs, docs/obstacle.md); --compare runs Mišún's set side by side
    Obstacle(obstacle::ObstacleArgs),
    /// Tyre forces from a .tir file (Magic Formula MF 5.2 / PAC2002): eval, curves, check
    Tyre(tyre::TyreArgs),
    /// Braking on uneven roads: Mis2 with the Magic Formula tyre (docs/braking.md); --compare: the grip source's matrix and the inverted Stribeck study
    Braking(braking::BrakingArgs),
    /// Tyre–road friction laws μ(V) (Lamm–Herring, Stribeck, texture); --compare: the grip source's Fig. 27; --fit: the inverted Stribeck fit
    Friction(friction::FrictionArgs),
    /// Parameter sweep on all cores: an FMU or a study over a grid, cases and seeds, statistics per run (docs/sweep.md)
    Sweep(sweep::SweepArgs),
    /// The road plan (c1 or a plan CSV): `track plan` draws its plan view and curvature diagram
    Track(track::TrackArgs),
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    match args.command {
        Cmd::Fmu(a) => fmu::run(&a),
        Cmd::Modal(a) => modal::run(&a),
        Cmd::Cosim(a) => cosim::run(&a),
        Cmd::Demo(a) => demo::run(&a),
        Cmd::Simulate(a) => simulate::run(&a),
        Cmd::Road(a) => road::run(&a),
        Cmd::PavementLoad(a) => pavement::run(&a),
        Cmd::Obstacle(a) => obstacle::run(&a),
        Cmd::Tyre(a) => tyre::run(&a),
        Cmd::Friction(a) => friction::run(&a),
        Cmd::Sweep(a) => sweep::run(&a),
        Cmd::Track(a) => track::run(&a),
        Cmd::Braking(a) => braking::run(&a),
    }
}
