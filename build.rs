//! Builds the small C shim that receives the FMI logger's variadic call
//! (`fmi2CallbackLogger` is `void (*)(..., fmi2String message, ...)`): Rust
//! cannot define a C-variadic function on stable, so the master's logger is a
//! few lines of C that format the message with `vsnprintf` and hand the
//! finished string to a Rust callback.
fn main() {
    println!("cargo:rerun-if-changed=src/master/logger_shim.c");
    cc::Build::new().file("src/master/logger_shim.c").warnings(true).compile("wheelroad_logger_shim");
}
