//! The import side: loads and runs any FMI 2.0 Co-Simulation FMU.
//!
//! - [`archive`]: open an .fmu (zip, unpacked safely into a private
//!   temporary directory) or an extracted directory;
//! - [`md`]: modelDescription.xml into typed structures;
//! - [`library`]: bind the shared library, all 34 functions up front;
//! - [`logger`]: the Rust side of the C logger shim (logger_shim.c);
//! - [`instance`]: one FMU instance, RAII, every status checked;
//! - [`cosim`]: coupled FMUs of an SSP system (Jacobi, Gauss–Seidel, rollback);
//! - [`convergence`]: the coupling error against the communication step (Jacobi and
//!   Gauss–Seidel against a fine-step reference, the fitted order);
//! - [`simulate`]: a single-FMU run with fmpy 0.3.32's `simulateCS` semantics;
//! - [`csv`]: the result rows as CSV (shortest round-trip reals, one buffer).

pub mod archive;
pub mod convergence;
pub mod cosim;
pub mod csv;
pub mod error;
pub mod instance;
pub mod library;
pub mod logger;
pub mod md;
pub mod simulate;

#[cfg(test)]
mod tests;

pub use archive::{open_fmu, ArchiveLimits, Fmu};
pub use cosim::{cosimulate, open_ssp, Algorithm, CosimOptions, SspSystem};
pub use error::MasterError;
pub use instance::{FmuState, Instance, InstanceOptions, StepStatus};
pub use library::{Binding, Fmi2Functions};
pub use logger::{LogRecord, LogSink};
pub use md::{ModelDescription, ScalarVariable, Value};
pub use simulate::{simulate, InputTable, SimOptions, SimResult};
