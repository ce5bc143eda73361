//! Fixed-step integrators.
