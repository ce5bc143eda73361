//! Writes .fmu archives (docs/fmu.md, "Archive layout"):
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/<modelIdentifier>.so
//! documentation/index.html
//! resources/
//! ```
//!
//! and finds (or builds) the shared library they carry. Only linux64 can be
//! built on our machines (one Rust toolchain, no cross targets).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use thiserror::Error;
use zip::write::SimpleFileOptions;

use crate::registry::Registered;

/// The platform folder of the binaries (FMI 2.0 names it `linux64`).
pub const PLATFORM: &str = "linux64";
/// The file name cargo gives the cdylib.
pub const LIB_FILE: &str = "libwheelroad.so";

#[derive(Debug, Error)]
pub enum PackageError {
    #[error("the FMU library {0} does not exist")]
    LibraryMissing(PathBuf),
    #[error("{path} is not an FMU library of wheelroad: {why}")]
    NotOurLibrary { path: PathBuf, why: String },
    #[error(
        "cannot find {LIB_FILE} next to {exe} and this program was not started from the wheelroad source tree; \
build it with `cargo build --release` in the source tree, or give its path with --lib PATH"
    )]
    LibraryNotFound { exe: PathBuf },
    #[error("building the FMU library with `{command}` failed: {why}")]
    BuildFailed { command: String, why: String },
    // The causes are in the messages, not also `source()`s (anyhow's `{:#}` would print them twice).
    #[error("cannot create the output folder {path}: {error}")]
    OutputDir { path: PathBuf, error: std::io::Error },
    #[error("cannot write {path}: {error}")]
    Write { path: PathBuf, error: std::io::Error },
    #[error("cannot write the archive {path}: {error}")]
    Zip { path: PathBuf, error: zip::result::ZipError },
}

/// The profile folder ("debug" or "release") this program was built with.
fn own_profile() -> &'static str {
    if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    }
}

/// The source tree this binary was built from, if it is still there.
pub fn source_tree() -> Option<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    dir.join("Cargo.toml").is_file().then_some(dir).filter(|d| d.join("src/lib.rs").is_file())
}

/// Builds the cdylib with cargo (`cargo build --lib`, release or debug) in
/// `target_dir` (default: CARGO_TARGET_DIR or the tree's `target`) and
/// returns its path. A no-op when it is up to date.
pub fn build_library(tree: &Path, release: bool, target_dir: Option<&Path>) -> Result<PathBuf, PackageError> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.arg("build").arg("--lib").arg("--manifest-path").arg(tree.join("Cargo.toml"));
    if let Some(t) = target_dir {
        cmd.arg("--target-dir").arg(t);
    }
    if release {
        cmd.arg("--release");
    }
    let text = format!(
        "{} build --lib{} --manifest-path {}",
        Path::new(&cargo).display(),
        if release { " --release" } else { "" },
        tree.join("Cargo.toml").display()
    );
    let out = cmd.output().map_err(|e| PackageError::BuildFailed { command: text.clone(), why: e.to_string() })?;
    if !out.status.success() {
        return Err(PackageError::BuildFailed {
            command: text,
            why: String::from_utf8_lossy(&out.stderr)
                .lines()
                .rev()
                .take(15)
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect::<Vec<_>>()
                .join("\n"),
        });
    }
    let target = target_dir
        .map(Path::to_path_buf)
        .or_else(|| std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from))
        .unwrap_or_else(|| tree.join("target"));
    let lib = target.join(if release { "release" } else { "debug" }).join(LIB_FILE);
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(PackageError::LibraryMissing(lib))
    }
}

/// Finds the library to package: `explicit` if given; else, when this
/// program runs from the source tree, the library cargo builds for it (built
/// now, a no-op when up to date); else the library next to the executable.
pub fn find_library(explicit: Option<&Path>) -> Result<PathBuf, PackageError> {
    if let Some(p) = explicit {
        return if p.is_file() { Ok(p.to_path_buf()) } else { Err(PackageError::LibraryMissing(p.to_path_buf())) };
    }
    let exe = std::env::current_exe().unwrap_or_else(|_| PathBuf::from("wheelroad"));
    if let Some(tree) = source_tree() {
        if exe.starts_with(tree.join("target"))
            || std::env::var_os("CARGO_TARGET_DIR").is_some_and(|t| exe.starts_with(t))
        {
            // target/<profile>/wheelroad: build the library in the same target folder.
            let target = exe.parent().and_then(Path::parent);
            return build_library(&tree, own_profile() == "release", target);
        }
    }
    if let Some(dir) = exe.parent() {
        let lib = dir.join(LIB_FILE);
        if lib.is_file() {
            return Ok(lib);
        }
    }
    Err(PackageError::LibraryNotFound { exe })
}

/// Checks that `lib` is an ELF shared library exporting every function of
/// the FMI 2.0 Co-Simulation interface (reads the file; does not load it).
pub fn check_library(lib: &Path) -> Result<(), PackageError> {
    let bytes = std::fs::read(lib).map_err(|e| PackageError::NotOurLibrary { path: lib.into(), why: e.to_string() })?;
    if bytes.len() < 4 || &bytes[..4] != b"\x7fELF" {
        return Err(PackageError::NotOurLibrary { path: lib.into(), why: "not an ELF shared library".into() });
    }
    for name in crate::fmi2::types::CS_FUNCTION_NAMES {
        let mut needle = name.as_bytes().to_vec();
        needle.push(0);
        if !bytes.windows(needle.len()).any(|w| w == needle.as_slice()) {
            return Err(PackageError::NotOurLibrary { path: lib.into(), why: format!("it does not export {name}") });
        }
    }
    Ok(())
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` for `model` carrying `lib`.
/// The archive is written to a temporary file and renamed into place, so a
/// failure never leaves a truncated .fmu behind.
pub fn write_fmu(model: &Registered, lib: &Path, out_dir: &Path) -> Result<PathBuf, PackageError> {
    write_fmu_as(model, lib, out_dir, false)
}

/// [`write_fmu`], with every Enumeration of the modelDescription.xml written as an Integer
/// when `integer_switches` ([`crate::fmu::xml::model_description_integer_switches`]).
pub fn write_fmu_as(
    model: &Registered,
    lib: &Path,
    out_dir: &Path,
    integer_switches: bool,
) -> Result<PathBuf, PackageError> {
    check_library(lib)?;
    std::fs::create_dir_all(out_dir).map_err(|e| PackageError::OutputDir { path: out_dir.into(), error: e })?;
    let id = model.fmi.identifier;
    let path = out_dir.join(format!("{id}.fmu"));
    let lib_bytes = std::fs::read(lib).map_err(|e| PackageError::Write { path: lib.into(), error: e })?;
    let tmp = tempfile::Builder::new()
        .prefix(&format!(".{id}"))
        .suffix(".fmu.part")
        .tempfile_in(out_dir)
        .map_err(|e| PackageError::OutputDir { path: out_dir.into(), error: e })?;
    let zerr = |e| PackageError::Zip { path: path.clone(), error: e };
    let werr = |e| PackageError::Write { path: path.clone(), error: e };
    {
        let mut z = zip::ZipWriter::new(tmp.as_file());
        let opt = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(0o644);
        z.start_file("modelDescription.xml", opt).map_err(zerr)?;
        let xml = if integer_switches { model.model_description_integer_switches } else { model.model_description };
        z.write_all(xml().as_bytes()).map_err(werr)?;
        z.add_directory("binaries/", opt).map_err(zerr)?;
        z.add_directory(format!("binaries/{PLATFORM}/"), opt).map_err(zerr)?;
        // The library is stored, not deflated: inflating its 3.4 MB was ≈ 45 M of the ≈ 55 M
        // instructions a `wheelroad simulate` of the .fmu spent before its first step
        // (docs/benchmarks.md, "Where the end-to-end time goes"); a stored entry is plain
        // zip (method 0), which every FMU reader takes (fmpy, libcosim: tests/fmpy_cross.rs,
        // tests/libcosim_cross.rs). The .fmu grows from ≈ 1.2 MB to ≈ 3.5 MB.
        let stored = opt.compression_method(zip::CompressionMethod::Stored).unix_permissions(0o755);
        z.start_file(format!("binaries/{PLATFORM}/{id}.so"), stored).map_err(zerr)?;
        z.write_all(&lib_bytes).map_err(werr)?;
        z.add_directory("documentation/", opt).map_err(zerr)?;
        z.start_file("documentation/index.html", opt).map_err(zerr)?;
        z.write_all((model.documentation)().as_bytes()).map_err(werr)?;
        z.add_directory("resources/", opt).map_err(zerr)?;
        z.finish().map_err(zerr)?;
    }
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o644))
            .map_err(|e| PackageError::Write { path: path.clone(), error: e })?;
    }
    tmp.persist(&path).map_err(|e| PackageError::Write { path: path.clone(), error: e.error })?;
    Ok(path)
}

/// The golden copy of a model's XML: `modelDescription/<id>.xml` in the source tree.
pub fn golden_path(tree: &Path, identifier: &str) -> PathBuf {
    tree.join("modelDescription").join(format!("{identifier}.xml"))
}

/// The newest glibc symbol version (`GLIBC_2.x[.y]`) that the library
/// references, found by scanning its bytes for version-need names: it tells
/// the oldest Linux distribution the .fmu runs on.
pub fn newest_glibc_version(lib: &Path) -> std::io::Result<Option<(u32, u32, u32)>> {
    let bytes = std::fs::read(lib)?;
    let pat = b"GLIBC_";
    let mut best: Option<(u32, u32, u32)> = None;
    let mut i = 0;
    while i + pat.len() < bytes.len() {
        if &bytes[i..i + pat.len()] == pat {
            let mut j = i + pat.len();
            let start = j;
            while j < bytes.len() && (bytes[j].is_ascii_digit() || bytes[j] == b'.') {
                j += 1;
            }
            if j < bytes.len() && bytes[j] == 0 {
                let text = std::str::from_utf8(&bytes[start..j]).unwrap_or("");
                let parts: Vec<u32> = text.split('.').filter_map(|p| p.parse().ok()).collect();
                if parts.len() >= 2 {
                    let v = (parts[0], parts[1], parts.get(2).copied().unwrap_or(0));
                    if best.is_none_or(|b| v > b) {
                        best = Some(v);
                    }
                }
            }
            i = j;
        } else {
            i += 1;
        }
    }
    Ok(best)
}
