//! The .fmu archives and their golden modelDescription.xml copies.

mod common;

use std::io::Read;

use wheelroad::fmu::package;
use wheelroad::registry::MODELS;

#[test]
fn golden_model_descriptions_are_up_to_date() {
    let tree = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    assert!(!MODELS.is_empty());
    for m in MODELS {
        let path = package::golden_path(&tree, m.fmi.identifier);
        let kept = std::fs::read_to_string(&path).unwrap_or_default();
        let now = (m.model_description)();
        assert!(
            kept == now,
            "{} is stale or missing: the variable table changed. Regenerate with\n    cargo run -- fmu --xml-dir modelDescription\nand review the diff (it is the naming contract).",
            path.display()
        );
    }
}

#[test]
fn guid_is_stable_and_in_the_xml() {
    for m in MODELS {
        let g1 = (m.fmi.guid)();
        assert_eq!(g1, (m.fmi.guid)());
        assert!((m.model_description)().contains(&format!("guid=\"{g1}\"")));
    }
}

#[test]
fn archive_layout() {
    for m in MODELS {
        let path = common::fmu_path(m.fmi.identifier);
        let f = std::fs::File::open(&path).unwrap();
        let mut z = zip::ZipArchive::new(f).unwrap();
        let names: Vec<String> = (0..z.len()).map(|i| z.by_index(i).unwrap().name().unwrap().to_string()).collect();
        for want in [
            "modelDescription.xml".to_string(),
            format!("binaries/linux64/{}.so", m.fmi.identifier),
            "documentation/index.html".to_string(),
            "resources/".to_string(),
        ] {
            assert!(names.contains(&want), "{} lacks {want}: {names:?}", path.display());
        }
        assert!(names.iter().all(|n| !n.contains('\\') && !n.starts_with('/')));
        let mut xml = String::new();
        z.by_name("modelDescription.xml").unwrap().read_to_string(&mut xml).unwrap();
        assert_eq!(xml, (m.model_description)());
        let mut html = String::new();
        z.by_name("documentation/index.html").unwrap().read_to_string(&mut html).unwrap();
        assert!(html.contains(m.fmi.identifier) && html.contains("<table>"));
        // Every variable of the table is documented.
        let mut n = 0;
        for sv in xml.split("<ScalarVariable").skip(1) {
            let name = sv.split("name=\"").nth(1).and_then(|s| s.split('"').next()).unwrap();
            assert!(html.contains(&format!("<code>{name}</code>")), "{name} missing from the documentation");
            n += 1;
        }
        // Tatra815 has its full table; the oscillator test models have 4–5 variables.
        let least = if m.fmi.identifier == "Tatra815" { 50 } else { 4 };
        assert!(n >= least, "{}: {n} variables", m.fmi.identifier);
        let mut so = Vec::new();
        z.by_name(&format!("binaries/linux64/{}.so", m.fmi.identifier)).unwrap().read_to_end(&mut so).unwrap();
        assert_eq!(so, std::fs::read(common::library()).unwrap());
    }
}

#[test]
fn the_library_exports_all_34_functions_and_reports_its_glibc() {
    let lib = common::library();
    package::check_library(&lib).unwrap();
    let v = package::newest_glibc_version(&lib).unwrap().expect("a glibc version need");
    println!("{} needs glibc >= {}.{}.{}", lib.display(), v.0, v.1, v.2);
    assert!(v.0 == 2 && v.1 >= 2, "unexpected glibc version {v:?}");
}

/// The names of an ELF64 little-endian file's sections (from its section header table).
fn elf_section_names(bytes: &[u8]) -> Vec<String> {
    let u16_at = |o: usize| u16::from_le_bytes([bytes[o], bytes[o + 1]]) as usize;
    let u64_at = |o: usize| u64::from_le_bytes(bytes[o..o + 8].try_into().unwrap()) as usize;
    assert_eq!(&bytes[..5], b"\x7fELF\x02", "an ELF64 file");
    let (shoff, shentsize, shnum, shstrndx) = (u64_at(0x28), u16_at(0x3a), u16_at(0x3c), u16_at(0x3e));
    let names_at = u64_at(shoff + shstrndx * shentsize + 0x18);
    (0..shnum)
        .map(|i| {
            let start = names_at + u32::from_le_bytes(bytes[shoff + i * shentsize..][..4].try_into().unwrap()) as usize;
            let end = start + bytes[start..].iter().position(|&b| b == 0).unwrap();
            String::from_utf8_lossy(&bytes[start..end]).into_owned()
        })
        .collect()
}

/// build.rs links the FMU library without its symbol table (the .so in every .fmu is
/// ≈ 18 % smaller) unless WHEELROAD_FMU_SYMBOLS asks to keep it; the dynamic symbol table,
/// where importers look up the fmi2 functions, is there either way.
#[test]
fn the_library_has_no_symbol_table_unless_asked() {
    let names = elf_section_names(&std::fs::read(common::library()).unwrap());
    assert!(names.iter().any(|n| n == ".dynsym"), "no .dynsym in {names:?}");
    assert!(names.iter().any(|n| n == ".text"), "no .text in {names:?}");
    let keep = std::env::var_os("WHEELROAD_FMU_SYMBOLS").is_some_and(|v| !v.is_empty() && v != "0");
    assert_eq!(names.iter().any(|n| n == ".symtab"), keep, "sections: {names:?}");
}

#[test]
fn packaging_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let m = &MODELS[0];
    // Not a library.
    let fake = dir.path().join("fake.so");
    std::fs::write(&fake, b"not an ELF file").unwrap();
    let e = package::write_fmu(m, &fake, dir.path()).unwrap_err().to_string();
    assert!(e.contains("not an ELF"), "{e}");
    // A missing library.
    let e = package::find_library(Some(&dir.path().join("nope.so"))).unwrap_err().to_string();
    assert!(e.contains("does not exist"), "{e}");
    // An output folder that cannot be created (a file is in the way).
    let blocker = dir.path().join("file");
    std::fs::write(&blocker, b"x").unwrap();
    let e = package::write_fmu(m, &common::library(), &blocker.join("sub")).unwrap_err().to_string();
    assert!(e.contains("cannot create the output folder"), "{e}");
    // Nothing half-written is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

/// The test processes' FMU folders: a folder left by a process that is no longer running (a
/// pid above Linux's largest, 2²²) is removed when the next process asks for its own, and
/// that one is named after this process.
#[test]
fn a_dead_test_process_folder_is_removed() {
    let stale = common::profile_dir().join("test-prune-4294967294");
    std::fs::create_dir_all(stale.join("inner")).unwrap();
    std::fs::write(stale.join("inner/Tatra815.fmu"), b"left over").unwrap();
    let mine = common::process_dir("test-prune");
    assert!(!stale.exists(), "{} is still there", stale.display());
    assert_eq!(mine, common::profile_dir().join(format!("test-prune-{}", std::process::id())));
}

/// ... and a process's own folder is removed when it exits: this test runs the test binary
/// again with only [`writes_into_its_process_folder`], which writes a file there.
#[test]
fn a_test_process_folder_is_removed_at_exit() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "writes_into_its_process_folder", "--nocapture", "--test-threads", "1"])
        .env("WHEELROAD_TEST_CHILD", "1")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find_map(|l| l.split_once("process folder: ").map(|(_, p)| p))
        .expect("the child names its folder");
    let dir = std::path::PathBuf::from(line);
    assert!(
        dir.starts_with(common::profile_dir()) && dir.file_name().unwrap().to_string_lossy().starts_with("test-exit-")
    );
    assert!(!dir.exists(), "{} outlived its process", dir.display());
}

#[test]
fn writes_into_its_process_folder() {
    if std::env::var_os("WHEELROAD_TEST_CHILD").is_none() {
        return; // run only as the child of the test above
    }
    let dir = common::process_dir("test-exit");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("x.fmu"), b"x").unwrap();
    println!("process folder: {}", dir.display());
}
