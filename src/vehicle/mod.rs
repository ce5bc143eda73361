//! The vehicle models: plain Rust, no FFI, no I/O (and the split
//! oscillator, the co-simulation master's test system).

pub mod car;
pub mod driver;
pub mod mis2;
pub mod oscillator;
pub mod tatra815;
pub mod track_driver_fmu;
pub mod track_system;
pub mod tyre_fmu;
mod tyre_state;
