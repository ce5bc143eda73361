//! An .fmu from arbitrary (mostly mutated) bytes: `Fmu::open_in` returns Ok
//! or Err, never panics, writes nothing outside its private directory and
//! leaves nothing behind; see `wheelroad_fuzz::reader::check_archive`.
#![no_main]
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

fn scratch() -> &'static tempfile::TempDir {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    // /dev/shm keeps the per-input file writes off the disk when it exists.
    DIR.get_or_init(|| {
        let shm = std::path::Path::new("/dev/shm");
        let b = tempfile::Builder::new().prefix("wheelroad-fuzz-").tempdir_in(if shm.is_dir() {
            shm.to_path_buf()
        } else {
            std::env::temp_dir()
        });
        b.expect("a scratch directory")
    })
}

fuzz_target!(|data: &[u8]| {
    wheelroad_fuzz::reader::check_archive(data, scratch().path());
});
