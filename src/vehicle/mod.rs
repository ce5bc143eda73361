//! The vehicle models: plain Rust, no FFI, no I/O.

pub mod tatra815;
