//! The models this library serves. fmi2Instantiate picks one by GUID; the
//! packager writes one .fmu per entry. Adding a model is one line here.

use crate::fmi2::erased::ModelEntry;

/// Every model exported by the library (immutable; no global mutable state).
pub static MODELS: &[ModelEntry] = &[];
