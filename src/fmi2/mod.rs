//! The FMI 2.0 Co-Simulation export side: C types, the instance state
//! machine and the 34 exported functions. Generic over [`crate::model::Model`]:
//! nothing here names a vehicle.

pub mod erased;
pub mod exports;
pub mod instance;
pub mod state;
pub mod types;
