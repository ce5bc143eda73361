//! The first door: what an importer is pointed at. `check_archive` feeds
//! bytes to `master::archive` (which also parses the modelDescription.xml it
//! finds, with `master::md`); `check_md` feeds bytes to `master::md` directly.
//! Both only return; every violated property is a panic (the fuzzer's crash,
//! the property test's failure).

use std::fs;
use std::path::Path;

use wheelroad::master::archive::{ArchiveLimits, Fmu};
use wheelroad::master::md::{self, ModelDescription, ParseError};

/// Limits small enough that one input stays fast; the code paths are the
/// same as with the defaults.
pub const LIMITS: ArchiveLimits = ArchiveLimits { max_total_bytes: 4 << 20, max_entries: 64 };

/// Opens `data` as an .fmu inside `scratch` (a directory of this process
/// only): `Fmu::open_in` must return Ok or Err without panicking; an opened
/// FMU must be usable (its model description walked, its library path a
/// file inside the unpack directory); afterwards (the `Fmu` dropped, or the
/// error returned) `scratch` must hold exactly the input file and the empty
/// unpack parent: nothing written outside it (zip-slip), nothing left behind.
pub fn check_archive(data: &[u8], scratch: &Path) {
    let input = scratch.join("input.fmu");
    let parent = scratch.join("unpack");
    fs::write(&input, data).expect("write the input file");
    fs::create_dir_all(&parent).expect("create the unpack parent");
    match Fmu::open_in(&input, LIMITS, Some(&parent)) {
        Ok(fmu) => {
            assert!(fmu.root().starts_with(&parent), "unpacked outside the given parent: {}", fmu.root().display());
            let lib = fmu.library_path();
            assert!(lib.is_file(), "open_in returned Ok without the binary {}", lib.display());
            assert!(
                !fs::symlink_metadata(&lib).expect("lib metadata").file_type().is_symlink(),
                "the binary is a symlink"
            );
            let (real_lib, real_root) = (fs::canonicalize(&lib), fs::canonicalize(fmu.root()));
            if let (Ok(l), Ok(r)) = (real_lib, real_root) {
                assert!(
                    l.starts_with(&r),
                    "the library {} lies outside the FMU directory {}",
                    l.display(),
                    r.display()
                );
            }
            assert!(fmu.resource_uri().starts_with("file:///"));
            exercise(fmu.model_description());
            // The library is never loaded: a mutated .so must not be run.
        }
        Err(e) => {
            let text = e.to_string();
            assert!(!text.is_empty());
        }
    }
    let left: Vec<String> =
        fs::read_dir(&parent).expect("read the unpack parent").map(|e| format!("{:?}", e.map(|e| e.path()))).collect();
    assert!(left.is_empty(), "the unpack directory was not removed: {left:?}");
    let mut top: Vec<String> = fs::read_dir(scratch)
        .expect("read the scratch directory")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect();
    top.sort();
    assert_eq!(top, ["input.fmu", "unpack"], "a file was written outside the unpack directory");
}

/// Parses `data` (lossily decoded as UTF-8, as a mutated file would be) as a
/// modelDescription.xml: Ok or Err, never a panic; an error's position lies
/// inside the text; a parsed description can be walked.
pub fn check_md(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    check_md_text(&text);
}

/// [`check_md`] on text.
pub fn check_md_text(text: &str) {
    match md::parse(text) {
        Ok(m) => exercise(&m),
        Err(e) => {
            if let Some(pos) = error_pos(&e) {
                assert!(pos.byte <= text.len(), "error position {pos} beyond the text ({} bytes): {e}", text.len());
                assert!(pos.line >= 1 && pos.column >= 1, "error position {pos} not 1-based: {e}");
            }
            assert!(!e.to_string().is_empty());
        }
    }
}

fn error_pos(e: &ParseError) -> Option<md::Pos> {
    match e {
        ParseError::Xml { pos, .. }
        | ParseError::MissingAttribute { pos, .. }
        | ParseError::BadAttribute { pos, .. }
        | ParseError::BadVariable { pos, .. }
        | ParseError::Invalid { pos, .. } => Some(*pos),
        _ => None,
    }
}

/// Every accessor an importer uses, on every variable and unknown.
fn exercise(m: &ModelDescription) {
    for v in &m.model_variables {
        let found = m.variable_by_name(&v.name).expect("a variable is found by its own name");
        assert_eq!(found.name, v.name);
        let _ = m.effective_unit(v);
        let _ = m.enumeration_items(v);
        let _ = format!("{:?}", v.start);
    }
    let s = &m.model_structure;
    for u in s.outputs.iter().chain(&s.derivatives).chain(&s.initial_unknowns) {
        let _ = m.variable_by_index(u.index);
        for d in u.dependencies.iter().flatten() {
            let _ = m.variable_by_index(*d);
        }
    }
    let _ = m.outputs().count();
    let _ = format!("{m:?}");
}
