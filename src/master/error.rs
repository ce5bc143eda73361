//! The master's error type: every failure names what is wrong and where.

use std::path::PathBuf;

use super::logger::LogRecord;
pub use crate::fmi2::types::status_name;

/// Everything that can go wrong while reading, loading or running an FMU.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    // The cause is in the message, not also a `source()`: `{:#}` (anyhow's chain) would print it twice.
    #[error("{path}: {error}")]
    Io { path: PathBuf, error: std::io::Error },
    #[error("{path}: the file is empty (0 bytes), not an FMU")]
    EmptyFile { path: PathBuf },
    #[error("{path}: not a zip archive (an .fmu or .ssp is a zip file): {reason}")]
    NotZip { path: PathBuf, reason: String },
    #[error("{path}: unsafe archive entry {entry:?}: {reason}")]
    UnsafeEntry { path: PathBuf, entry: String, reason: &'static str },
    #[error("{path}: archive too large: {reason}")]
    ArchiveTooLarge { path: PathBuf, reason: String },
    #[error("{path}: no modelDescription.xml at the top level of the FMU")]
    MissingModelDescription { path: PathBuf },
    // Converted by the `From` impl below, not `#[from]`, which would make it the `source()` too.
    #[error("modelDescription.xml: {0}")]
    ModelDescription(super::md::ParseError),
    #[error("{path}: the FMU has no binary for this platform: {expected} is missing")]
    MissingBinary { path: PathBuf, expected: String },
    #[error("cannot load {path}: {reason}")]
    Load { path: PathBuf, reason: String },
    #[error("{path}: the library does not export {symbol}")]
    MissingSymbol { path: PathBuf, symbol: &'static str },
    #[error("fmi2Instantiate returned NULL for instance {instance:?}{}", fmt_log(.log))]
    Instantiate { instance: String, log: Vec<LogRecord> },
    #[error("{function} returned {}{}", status_name(*.status), fmt_log(.log))]
    Call { function: &'static str, status: i32, log: Vec<LogRecord> },
    #[error("no variable named {0:?} in the model description")]
    UnknownVariable(String),
    #[error("variable {name:?}: {reason}")]
    BadValue { name: String, reason: String },
    #[error("input table: {0}")]
    Input(String),
    #[error("simulation: {0}")]
    Simulation(String),
    #[error("{path}: {message}")]
    Ssp { path: PathBuf, message: String },
    #[error("invalid argument: {0}")]
    Argument(String),
}

impl From<super::md::ParseError> for MasterError {
    fn from(e: super::md::ParseError) -> Self {
        MasterError::ModelDescription(e)
    }
}

fn fmt_log(log: &[LogRecord]) -> String {
    if log.is_empty() {
        return String::new();
    }
    let mut s = String::from("; the FMU logged:");
    for r in log {
        s.push_str("\n  ");
        s.push_str(&r.to_string());
    }
    s
}
