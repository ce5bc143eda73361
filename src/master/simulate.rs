//! placeholder
pub struct InputTable;
pub struct SimOptions;
pub struct SimResult;
pub fn simulate() {}
