//! The checks behind the fuzz targets, in plain Rust (no libFuzzer types), so
//! that the stable-toolchain property tests (`tests/fuzz_props.rs` of the main
//! crate) run exactly the same code on proptest-generated inputs:
//!
//! - [`reader`]: an .fmu archive (`master::archive`) and a modelDescription.xml
//!   (`master::md`) from arbitrary bytes: Ok or Err, never a panic, nothing
//!   written outside the private unpack directory, nothing left behind;
//! - [`abi`]: a random sequence of FMI 2.0 Co-Simulation calls on the exported
//!   `extern "C"` functions, checked against an independent model of the
//!   standard's state table (FMI 2.0, section 4.2.4).

pub mod abi;
pub mod reader;
