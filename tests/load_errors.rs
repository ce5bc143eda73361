//! Why a library does not load: the master's error carries the system's
//! own reason (dlerror), the library's path and a hint for the known
//! causes, through `open_fmu(..).binding()` and through `wheelroad
//! simulate`. The broken libraries are built with gcc in a temporary folder
//! (the test is skipped, saying so, where gcc is missing) and packed into
//! .fmu archives with a valid modelDescription.xml (OscillatorPosition's).

#![cfg(target_os = "linux")]

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use wheelroad::master::library::load_hint;
use wheelroad::master::open_fmu;

const ID: &str = "OscillatorPosition";

fn have_gcc() -> bool {
    Command::new("gcc").arg("--version").output().is_ok_and(|o| o.status.success())
}

/// Compiles `source` into a shared library `dir/name` with the extra
/// arguments; false when gcc refuses (e.g. no 32-bit runtime).
fn gcc(dir: &Path, name: &str, source: &str, extra: &[&str]) -> bool {
    let c = dir.join(format!("{name}.c"));
    std::fs::write(&c, source).unwrap();
    let out = Command::new("gcc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(dir.join(name))
        .arg(&c)
        .args(extra)
        .current_dir(dir)
        .output()
        .expect("run gcc");
    if !out.status.success() {
        eprintln!("gcc {name}: {}", String::from_utf8_lossy(&out.stderr));
    }
    out.status.success()
}

/// An .fmu with a valid modelDescription.xml and `library` as its linux64 binary.
fn pack(dir: &Path, name: &str, library: &[u8]) -> PathBuf {
    let reg = wheelroad::registry::by_identifier(ID).unwrap();
    let path = dir.join(format!("{name}.fmu"));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let opt = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", opt).unwrap();
    z.write_all((reg.model_description)().as_bytes()).unwrap();
    z.start_file(format!("binaries/linux64/{ID}.so"), opt).unwrap();
    z.write_all(library).unwrap();
    z.finish().unwrap();
    path
}

/// The master's load error for `fmu` (opening works; loading must not).
fn load_error(fmu: &Path) -> String {
    let f = open_fmu(fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    match f.binding() {
        Ok(_) => panic!("{}: the broken library loaded", fmu.display()),
        Err(e) => e.to_string(),
    }
}

/// `wheelroad simulate fmu`'s stderr (it must fail).
fn cli_error(fmu: &Path) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .arg("simulate")
        .arg(fmu)
        .args(["--stop", "0.01"])
        .output()
        .expect("run wheelroad");
    assert!(!out.status.success(), "{}: simulate succeeded", fmu.display());
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn assert_all(what: &str, text: &str, needles: &[&str]) {
    for n in needles {
        assert!(text.contains(n), "{what}: {n:?} missing from:\n{text}");
    }
}

/// Checks the message from the master and from the CLI.
fn check(dir: &Path, name: &str, library: &[u8], needles: &[&str]) {
    let fmu = pack(dir, name, library);
    let lib_path = format!("binaries/linux64/{ID}.so");
    let mut all: Vec<&str> = vec!["cannot load", &lib_path, "hint:"];
    all.extend_from_slice(needles);
    assert_all(&format!("{name}: master"), &load_error(&fmu), &all);
    assert_all(&format!("{name}: wheelroad simulate"), &cli_error(&fmu), &all);
}

#[test]
fn a_library_that_needs_the_python_library() {
    if !have_gcc() {
        eprintln!("skipping: no gcc");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    // What a PythonFMU 0.7 binary does: it uses libpython's data without
    // linking libpython (the host process is expected to provide it).
    let src = "extern int _Py_NoneStruct;\nint *fmi2GetVersion(void) { return &_Py_NoneStruct; }\n";
    assert!(gcc(dir.path(), "py.so", src, &["-Wl,--unresolved-symbols=ignore-all"]));
    let lib = std::fs::read(dir.path().join("py.so")).unwrap();
    check(dir.path(), "python", &lib, &["undefined symbol: _Py_NoneStruct", "Python", "LD_PRELOAD", "libpython"]);
}

/// An undefined *function* is reported at load too (the library is bound
/// with RTLD_NOW; lazy binding would load it and abort the process at the
/// first call).
#[test]
fn an_undefined_function_is_found_at_load() {
    if !have_gcc() {
        eprintln!("skipping: no gcc");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let src = "extern void wr_missing_helper(void);\nvoid fmi2GetVersion(void) { wr_missing_helper(); }\n";
    assert!(gcc(dir.path(), "fn.so", src, &["-Wl,--unresolved-symbols=ignore-all"]));
    let lib = std::fs::read(dir.path().join("fn.so")).unwrap();
    check(dir.path(), "function", &lib, &["undefined symbol: wr_missing_helper", "neither it nor the libraries"]);
}

#[test]
fn a_library_with_a_missing_dependency() {
    if !have_gcc() {
        eprintln!("skipping: no gcc");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    assert!(gcc(dir.path(), "libnotthere.so", "int wr_helper(void) { return 1; }\n", &[]));
    let src = "extern int wr_helper(void);\nint fmi2GetVersion(void) { return wr_helper(); }\n";
    assert!(gcc(dir.path(), "needs.so", src, &["-L.", "-lnotthere"]));
    std::fs::remove_file(dir.path().join("libnotthere.so")).unwrap();
    let lib = std::fs::read(dir.path().join("needs.so")).unwrap();
    let ldd = Command::new("ldd").arg("--version").output().is_ok_and(|o| o.status.success());
    let mut needles = vec!["libnotthere.so: cannot open shared object file", "LD_LIBRARY_PATH"];
    if ldd {
        needles.push("ldd lists libnotthere.so as not found");
    }
    check(dir.path(), "dependency", &lib, &needles);
}

#[test]
fn a_text_file_named_so() {
    let dir = tempfile::tempdir().unwrap();
    let text = b"This is not a library: it is a text file that happens to be named .so, long enough for a header.\n";
    check(dir.path(), "text", text, &["invalid ELF header", "not an ELF shared library"]);
}

#[test]
fn a_32_bit_library() {
    if !have_gcc() {
        eprintln!("skipping: no gcc");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    if !gcc(dir.path(), "m32.so", "int fmi2GetVersion(void) { return 0; }\n", &["-m32"]) {
        eprintln!("skipping: gcc -m32 cannot build here (no 32-bit runtime)");
        return;
    }
    let lib = std::fs::read(dir.path().join("m32.so")).unwrap();
    check(dir.path(), "m32", &lib, &["wrong ELF class: ELFCLASS32", "32-bit"]);
}

/// The hints from the loader's messages alone (a glibc newer than the
/// machine's cannot be built here).
#[test]
fn hints_from_the_loaders_messages() {
    let p = Path::new("/x/binaries/linux64/M.so");
    let h =
        load_hint("/lib/x86_64-linux-gnu/libc.so.6: version `GLIBC_2.99' not found (required by /x/M.so)", p).unwrap();
    assert!(h.contains("glibc 2.99") && h.contains("newer than this machine"), "{h}");
    let h = load_hint("/x/M.so: wrong ELF class: ELFCLASS32", p).unwrap();
    assert!(h.contains("32-bit") && h.contains("linux64"), "{h}");
    let h = load_hint("/x/M.so: undefined symbol: PyExc_TypeError", p).unwrap();
    assert!(h.contains("LD_PRELOAD") && h.contains("PyExc_TypeError"), "{h}");
    let h = load_hint("/x/M.so: undefined symbol: _ZN3foo3barEv", p).unwrap();
    assert!(h.contains("_ZN3foo3barEv") && !h.contains("Python"), "{h}");
    let h = load_hint("/x/M.so: invalid ELF header", p).unwrap();
    assert!(h.contains("not an ELF"), "{h}");
    assert_eq!(load_hint("/x/M.so: some reason nobody knows", p), None);
}
