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

    // The FMU library (the cdylib only, not the `wheelroad` executable) without its symbol
    // table: importers find the fmi2 functions in the dynamic symbol table, which stays; the
    // .so inside every .fmu is 18 % smaller (3.5 → 2.9 MB), and so faster to unpack, load and
    // delete. WHEELROAD_FMU_SYMBOLS=1 keeps the table (for profilers: callgrind, perf).
    println!("cargo:rerun-if-env-changed=WHEELROAD_FMU_SYMBOLS");
    let linux = std::env::var("CARGO_CFG_TARGET_OS").is_ok_and(|os| os == "linux");
    if linux && std::env::var_os("WHEELROAD_FMU_SYMBOLS").is_none_or(|v| v.is_empty() || v == "0") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
    }
}
