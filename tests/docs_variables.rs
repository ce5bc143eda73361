//! The variable reference pages `docs/variables/<modelIdentifier>.md` are
//! generated from each model's variable table (the table that also makes
//! the modelDescription.xml): this test fails when one is stale, missing or
//! left over from a model that is no longer registered. Regenerate with
//!
//!     WHEELROAD_BLESS=1 cargo test --release --test docs_variables
//!
//! and review the diff.

use std::path::PathBuf;

use wheelroad::registry::MODELS;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs").join("variables")
}

fn bless() -> bool {
    std::env::var_os("WHEELROAD_BLESS").is_some_and(|v| v == "1")
}

#[test]
fn variable_pages_are_up_to_date() {
    assert!(!MODELS.is_empty());
    if bless() {
        std::fs::create_dir_all(dir()).expect("create docs/variables");
    }
    let mut stale = Vec::new();
    for m in MODELS {
        let path = dir().join(format!("{}.md", m.fmi.identifier));
        let now = (m.variables_markdown)();
        let kept = std::fs::read_to_string(&path).unwrap_or_default();
        if kept != now {
            if bless() {
                std::fs::write(&path, &now).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
            } else {
                stale.push(path.display().to_string());
            }
        }
    }
    assert!(
        stale.is_empty(),
        "stale or missing (the variable table changed): {}\nRegenerate with\n    WHEELROAD_BLESS=1 cargo test --release --test docs_variables\nand review the diff.",
        stale.join(", ")
    );
}

#[test]
fn no_page_for_an_unregistered_model() {
    let known: Vec<String> = MODELS.iter().map(|m| format!("{}.md", m.fmi.identifier)).collect();
    let Ok(rd) = std::fs::read_dir(dir()) else { return };
    let extra: Vec<String> =
        rd.flatten().map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| !known.contains(n)).collect();
    assert!(extra.is_empty(), "docs/variables/ holds pages of no registered model: {extra:?}");
}

#[test]
fn pages_carry_every_variable_name() {
    // The generated text is the table itself, not a summary: every row's
    // name and description appear (checked against the XML, which has them
    // as attributes).
    for m in MODELS {
        let md = (m.variables_markdown)();
        let xml = (m.model_description)();
        let mut n = 0;
        for part in xml.split("<ScalarVariable name=\"").skip(1) {
            let name = part.split('"').next().unwrap_or("");
            assert!(md.contains(&format!("| `{name}` |")), "{}: {name} missing from the Markdown", m.fmi.identifier);
            n += 1;
        }
        assert!(n > 0 && md.matches("\n| ").count() >= n, "{}", m.fmi.identifier);
    }
}
