//! The vehicle models: plain Rust, no FFI, no I/O.
