//! Builds the small C shim that receives the FMI logger's variadic call
//! (`fmi2CallbackLogger` is `void (*)(..., fmi2String message, ...)`): Rust
//! cannot define a C-variadic function on stable, so the master's logger is a
//! few lines of C that format the message with `vsnprintf` and hand the
//! finished string to a Rust callback.
fn main() {
    // The target triple, for the benches' and tests' run-time C builds
    // (`benches/c/mod.rs`: the C reference loop is compiled only there).
    println!("cargo:rustc-env=WHEELROAD_BUILD_TARGET={}", std::env::var("TARGET").unwrap_or_default());
    println!("cargo:rerun-if-changed=src/master/logger_shim.c");
    cc::Build::new().file("src/master/logger_shim.c").warnings(true).compile("wheelroad_logger_shim");
}
