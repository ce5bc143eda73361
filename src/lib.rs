//! wheelroad: vehicle–road interaction models exported as FMI 2.0
//! Co-Simulation FMUs, and a co-simulation master that runs them.
//!
//! Layers (data flows down): [`vehicle`] (the models, plain Rust) →
//! [`model`] (the variable table and trait every model implements) →
//! [`fmi2`] (the exported C ABI, generic over models) → [`fmu`] (packaging:
//! XML, docs, zip) → [`master`] (the import side: loads any FMI 2.0 CS FMU).

pub mod fmi2;
pub mod fmu;
pub mod master;
pub mod model;
pub mod powertrain;
pub mod registry;
pub mod road;
pub mod solver;
pub mod study;
pub mod sweep;
pub mod tyre;
pub mod vehicle;
