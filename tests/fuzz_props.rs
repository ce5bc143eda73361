//! The fuzz targets' properties (fuzz/, cargo-fuzz, nightly) on the stable
//! toolchain, bounded, in the normal test suite: the same check functions
//! (fuzz/src/reader.rs, fuzz/src/abi.rs, included below) on
//! proptest-generated inputs, and on every input kept in fuzz/corpus/ and
//! fuzz/artifacts/ (so a crash the fuzzer found stays a plain test).
//!
//! - arbitrary bytes and mutated FMUs → the archive reader returns Ok or Err,
//!   never panics, writes nothing outside its directory, leaves nothing behind;
//! - mutated modelDescription.xml → the parser never panics;
//! - random FMI 2.0 call sequences → the state-table oracle holds.

#[path = "../fuzz/src/abi.rs"]
mod abi;
#[path = "../fuzz/src/reader.rs"]
mod reader;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use proptest::prelude::*;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A private scratch directory per test thread (proptest runs the cases of
/// one test sequentially; tests run in parallel).
fn scratch() -> tempfile::TempDir {
    tempfile::Builder::new().prefix("wheelroad-props-").tempdir().expect("a scratch directory")
}

/// Our own FMUs, packaged by the real packager around a stand-in library
/// (an ELF header and the 34 exported names: what the packager checks), so
/// that they are small enough to mutate; the layout is the shipped one.
fn own_fmus() -> &'static [Vec<u8>] {
    static F: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    F.get_or_init(|| {
        let dir = scratch();
        let mut lib = b"\x7fELF".to_vec();
        for n in wheelroad::fmi2::types::CS_FUNCTION_NAMES {
            lib.extend_from_slice(n.as_bytes());
            lib.push(0);
        }
        let lib_path = dir.path().join("stand-in.so");
        std::fs::write(&lib_path, &lib).expect("write the stand-in library");
        wheelroad::registry::MODELS
            .iter()
            .map(|m| {
                let p = wheelroad::fmu::package::write_fmu(m, &lib_path, dir.path()).expect("package");
                std::fs::read(p).expect("read the FMU")
            })
            .collect()
    })
}

/// The golden modelDescription.xml files.
fn own_xml() -> &'static [String] {
    static X: OnceLock<Vec<String>> = OnceLock::new();
    X.get_or_init(|| {
        let mut v: Vec<PathBuf> = std::fs::read_dir(repo().join("modelDescription"))
            .expect("modelDescription/")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "xml"))
            .collect();
        v.sort();
        v.iter().map(|p| std::fs::read_to_string(p).expect("read golden XML")).collect()
    })
}

/// Tokens a mutation may insert: XML syntax, FMI names, awkward values.
const DICT: &[&str] = &[
    "<",
    ">",
    "/>",
    "</",
    "\"",
    "'",
    "=",
    "&amp;",
    "&#0;",
    "&#x10FFFF;",
    "&bogus;",
    "<![CDATA[",
    "<!--",
    "<?xml version=\"1.0\"?>",
    "<!DOCTYPE x [<!ENTITY e \"ee\">]>",
    "../",
    "/",
    "\\",
    "NaN",
    "INF",
    "-INF",
    "1e309",
    "-1",
    "0",
    "4294967296",
    "2147483648",
    "true",
    "yes",
    "<ScalarVariable name=\"v\" valueReference=\"1\"><Real/></ScalarVariable>",
    "<Unknown index=\"0\"/>",
    "<Unknown index=\"4294967295\" dependencies=\"0 1 99999\"/>",
    "<Real declaredType=\"nope\"/>",
    "causality=\"input\"",
    "variability=\"constant\"",
    "initial=\"exact\"",
    "fmiVersion=\"3.0\"",
    "modelIdentifier=\"\"",
    "\u{e9}",
    "\u{feff}",
];

/// One mutation: (kind, position, byte, length), applied in turn.
type Mutation = (u8, usize, u8, usize);

fn mutate(base: &[u8], muts: &[Mutation]) -> Vec<u8> {
    let mut b = base.to_vec();
    for &(kind, pos, byte, len) in muts {
        let at = if b.is_empty() { 0 } else { pos % (b.len() + 1) };
        match kind % 7 {
            0 if at < b.len() => b[at] ^= 1 << (byte % 8),
            1 if at < b.len() => b[at] = byte,
            2 => {
                let end = (at + len % 64).min(b.len());
                b.drain(at..end);
            }
            3 => {
                let tok = DICT[byte as usize % DICT.len()].as_bytes();
                b.splice(at..at, tok.iter().copied());
            }
            4 => {
                let end = (at + len % 256).min(b.len());
                let piece = b[at..end].to_vec();
                b.splice(at..at, piece);
            }
            5 => b.truncate(at),
            _ => b.insert(at, byte),
        }
    }
    b
}

fn mutations(max: usize) -> impl Strategy<Value = Vec<Mutation>> {
    prop::collection::vec((any::<u8>(), any::<usize>(), any::<u8>(), any::<usize>()), 1..max)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn archive_reader_on_arbitrary_bytes(data in prop::collection::vec(any::<u8>(), 0..2048)) {
        let dir = scratch();
        reader::check_archive(&data, dir.path());
    }

    #[test]
    fn archive_reader_on_mutated_fmus(which in 0usize..16, muts in mutations(6)) {
        let fmus = own_fmus();
        let data = mutate(&fmus[which % fmus.len()], &muts);
        let dir = scratch();
        reader::check_archive(&data, dir.path());
    }

    #[test]
    fn md_parser_on_arbitrary_bytes(data in prop::collection::vec(any::<u8>(), 0..2048)) {
        reader::check_md(&data);
    }

    #[test]
    fn md_parser_on_mutated_xml(which in 0usize..16, muts in mutations(8)) {
        let xml = own_xml();
        let data = mutate(xml[which % xml.len()].as_bytes(), &muts);
        reader::check_md(&data);
    }

    #[test]
    fn abi_call_sequences_follow_the_state_table(data in prop::collection::vec(any::<u8>(), 0..1200)) {
        if let Err(v) = abi::run(&data) {
            prop_assert!(false, "{}", v);
        }
    }
}

/// Unmutated, our own FMUs open and their XML parses (the mutation tests
/// start from valid inputs, not from something already refused).
#[test]
fn the_seeds_are_valid() {
    for data in own_fmus() {
        let dir = scratch();
        let input = dir.path().join("x.fmu");
        std::fs::write(&input, data).expect("write");
        let fmu = wheelroad::master::archive::Fmu::open_in(&input, reader::LIMITS, Some(dir.path()));
        assert!(fmu.is_ok(), "{:?}", fmu.err());
    }
    for xml in own_xml() {
        assert!(wheelroad::master::md::parse(xml).is_ok());
    }
}

/// Every input the fuzzer kept (corpus) or crashed on (artifacts, after the
/// fix) passes the same checks.
#[test]
fn fuzz_corpus_and_artifacts_pass() {
    let files = |kind: &str, target: &str| -> Vec<PathBuf> {
        let dir = repo().join("fuzz").join(kind).join(target);
        let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map(|r| r.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.is_file()).collect())
            .unwrap_or_default();
        v.sort();
        v
    };
    let read = |p: &Path| std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let mut n = 0;
    for kind in ["corpus", "artifacts"] {
        for p in files(kind, "md") {
            reader::check_md(&read(&p));
            n += 1;
        }
        for p in files(kind, "archive") {
            let dir = scratch();
            reader::check_archive(&read(&p), dir.path());
            n += 1;
        }
        for p in files(kind, "abi") {
            if let Err(v) = abi::run(&read(&p)) {
                panic!("{}: {v}", p.display());
            }
            n += 1;
        }
    }
    assert!(n > 0, "no corpus under fuzz/corpus/");
}

/// Replays every file of the directory `$WHEELROAD_FUZZ_REPLAY` through the
/// ABI check, naming each before it runs (for inputs that crash or hang the
/// process, which proptest cannot report): `WHEELROAD_FUZZ_REPLAY=dir cargo
/// test --release --test fuzz_props replay -- --ignored --nocapture`.
#[test]
#[ignore = "a tool: needs WHEELROAD_FUZZ_REPLAY"]
fn replay() {
    use std::io::Write;
    let Some(dir) = std::env::var_os("WHEELROAD_FUZZ_REPLAY") else { return };
    let mut files: Vec<PathBuf> =
        std::fs::read_dir(dir).expect("replay dir").filter_map(|e| e.ok().map(|e| e.path())).collect();
    files.sort();
    for p in files {
        eprint!("{} ... ", p.display());
        std::io::stderr().flush().ok();
        let t = std::time::Instant::now();
        let r = abi::run(&std::fs::read(&p).expect("read"));
        eprintln!(
            "{:?} {:.1} ms",
            r.as_ref().map(|_| "ok").map_err(|v| v.to_string()),
            t.elapsed().as_secs_f64() * 1e3
        );
    }
}

/// Finding 1 (property test `abi_call_sequences_follow_the_state_table`, input
/// kept as fuzz/artifacts/abi/crash-deserialized-fatal-state): a serialized
/// FMU state whose lifecycle field was rewritten to stepInProgress or fatal
/// was accepted, and fmi2SetFMUstate then left the instance in a state where
/// it could neither be used nor freed. Only the states in which an FMU state
/// can be taken are accepted now.
#[test]
fn a_forged_lifecycle_state_in_a_serialized_fmu_state_is_refused() {
    use std::ffi::CString;
    use std::ptr::{null, null_mut};
    use wheelroad::fmi2::exports::*;
    use wheelroad::fmi2::types::*;

    let reg = wheelroad::registry::by_identifier("OscillatorPosition").expect("registered");
    let md = wheelroad::master::md::parse(&(reg.model_description)()).expect("our XML");
    let guid = CString::new(md.guid).expect("GUID");
    let name = CString::new("forged").expect("name");
    let cb = fmi2CallbackFunctions::none();
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null(), &cb, fmi2False, fmi2False);
        assert!(!c.is_null());
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), fmi2OK);
        let mut buf = vec![0u8; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size), fmi2OK);
        let at = abi::state_field(&buf).expect("the lifecycle field");
        // instantiated, stepComplete, error: accepted; stepInProgress, fatal, no state: refused.
        for (code, accepted) in
            [(1u64, true), (1 << 2, true), (1 << 7, true), (1 << 3, false), (1 << 8, false), (1 << 9, false)]
        {
            let mut forged = buf.clone();
            forged[at..at + 8].copy_from_slice(&code.to_le_bytes());
            let mut s2: fmi2FMUstate = null_mut();
            let st = fmi2DeSerializeFMUstate(c, forged.as_ptr() as *const fmi2Byte, forged.len(), &mut s2);
            if accepted {
                assert_eq!(st, fmi2OK, "state code {code}");
                assert_eq!(fmi2FreeFMUstate(c, &mut s2), fmi2OK);
            } else {
                assert_eq!(st, fmi2Error, "state code {code} must be refused");
                assert!(s2.is_null());
                assert_eq!(fmi2Reset(c), fmi2OK);
            }
        }
        assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
        fmi2FreeInstance(c);
    }
}

/// Finding 2 (md target: executions slowed to tens per second on 40 KB
/// inputs; a 1.4 MB document did not finish in two minutes): the position of
/// every element was found by scanning from the start of the text, so
/// reading a document took time quadratic in its size. Positions are now
/// tracked in one pass; this document of 200 000 elements (which used to
/// take minutes) is read, and positions stay exact.
#[test]
fn a_large_model_description_is_read_in_one_pass_with_exact_positions() {
    let n = 200_000;
    let doc = format!("<fmiModelDescription fmiVersion=\"2.0\">\n{}\n<x a=1/></fmiModelDescription>", "<a/>".repeat(n));
    match wheelroad::master::md::parse(&doc) {
        Err(wheelroad::master::md::ParseError::Xml { pos, .. }) => {
            // The malformed <x a=1/> on line 3 (quick-xml points into the tag).
            assert_eq!(pos.line, 3, "{pos}");
            assert!(pos.byte > 4 * n && pos.byte <= doc.len(), "{pos}");
        }
        other => panic!("expected an XML error on line 3, got {other:?}"),
    }
    let doc = format!(
        "<fmiModelDescription fmiVersion=\"2.0\">\n{}\n<CoSimulation/></fmiModelDescription>",
        "<a/>\n".repeat(n)
    );
    match wheelroad::master::md::parse(&doc) {
        Err(wheelroad::master::md::ParseError::MissingAttribute { pos, element, .. }) => {
            assert_eq!(element, "fmiModelDescription");
            assert_eq!((pos.line, pos.column, pos.byte), (1, 1, 0));
        }
        other => panic!("expected a missing attribute of the root, got {other:?}"),
    }
}

/// Finding 3 (found with finding 2): the element tree is dropped
/// recursively, so 200 000 nested elements overflowed the stack (a crash, not
/// an error). Nesting deeper than 256 levels is refused.
#[test]
fn deeply_nested_elements_are_refused_not_a_stack_overflow() {
    let n = 200_000;
    let doc = format!(
        "<fmiModelDescription fmiVersion=\"2.0\">{}{}</fmiModelDescription>",
        "<a>".repeat(n),
        "</a>".repeat(n)
    );
    let e = wheelroad::master::md::parse(&doc).expect_err("refused");
    assert!(e.to_string().contains("nested deeper than 256"), "{e}");
    let ok_depth = format!(
        "<fmiModelDescription fmiVersion=\"2.0\">{}{}</fmiModelDescription>",
        "<a>".repeat(200),
        "</a>".repeat(200)
    );
    let e = wheelroad::master::md::parse(&ok_depth).expect_err("no CoSimulation");
    assert!(matches!(e, wheelroad::master::md::ParseError::NoCoSimulation), "{e}");
}
