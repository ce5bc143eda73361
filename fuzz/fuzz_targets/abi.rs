//! Random sequences of the FMI 2.0 Co-Simulation calls on the exported
//! functions, checked against the standard's state table; see
//! `wheelroad_fuzz::abi`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = wheelroad_fuzz::abi::run(data) {
        panic!("{violation}");
    }
});
