//! modelDescription.xml from arbitrary (mostly mutated) bytes: the parser
//! returns Ok or Err, never panics; see `wheelroad_fuzz::reader::check_md`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    wheelroad_fuzz::reader::check_md(data);
});
