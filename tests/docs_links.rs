//! The documentation stands on its own (docs/tests.md, "The documentation test"):
//!
//! - every relative link in README.md and docs/**/*.md resolves to a file of
//!   the repository, and an `#anchor` to a heading of the target (GitHub's
//!   slug rules, duplicates numbered `-1`, `-2`, …);
//! - no link leaves the repository (absolute paths, `file:` URLs, `..` above
//!   the root), and no file of the documented tree names the design notes
//!   that are not part of the repository;
//! - README.md has at most 250 lines and opens with the two commands;
//! - every subcommand that `wheelroad --help` lists (and every nested one,
//!   e.g. `road generate`) has a section in some docs page: a heading with a
//!   code span `wheelroad <subcommand>`. The list is read from the binary, so
//!   a new subcommand fails here until it is documented.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Component, Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// README.md and every .md file under docs/ (recursively), sorted.
fn doc_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = fs::read_dir(dir) else { return };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "md") {
                out.push(p);
            }
        }
    }
    let mut v = vec![root().join("README.md")];
    walk(&root().join("docs"), &mut v);
    v.sort();
    v
}

fn rel(p: &Path) -> String {
    p.strip_prefix(root()).unwrap_or(p).display().to_string()
}

/// A Markdown file as lines that are prose (outside fenced code blocks and
/// HTML comments), with their 1-based line numbers.
fn prose_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fence: Option<String> = None;
    let mut in_comment = false;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if let Some(f) = &fence {
            if t.starts_with(f.as_str()) && t.trim_start_matches(f.chars().next().unwrap_or('`')).trim().is_empty() {
                fence = None;
            }
            continue;
        }
        if !in_comment && line.len() - t.len() < 4 && (t.starts_with("```") || t.starts_with("~~~")) {
            let ch = t.chars().next().unwrap_or('`');
            fence = Some(t.chars().take_while(|&c| c == ch).collect());
            continue;
        }
        // Strip HTML comments (possibly spanning lines).
        let mut kept = String::new();
        let mut rest = line;
        loop {
            if in_comment {
                match rest.find("-->") {
                    Some(k) => {
                        rest = &rest[k + 3..];
                        in_comment = false;
                    }
                    None => break,
                }
            } else {
                match rest.find("<!--") {
                    Some(k) => {
                        kept.push_str(&rest[..k]);
                        rest = &rest[k + 4..];
                        in_comment = true;
                    }
                    None => {
                        kept.push_str(rest);
                        break;
                    }
                }
            }
        }
        out.push((i + 1, kept));
    }
    out
}

/// Splits a line into (is_code_span, text) pieces (CommonMark: a run of n
/// backticks opens a span closed by the next run of exactly n).
fn code_spans(line: &str) -> Vec<(bool, String)> {
    let b: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut text = String::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == '`' {
            let n = b[i..].iter().take_while(|&&c| c == '`').count();
            // Find the closing run of exactly n backticks.
            let mut j = i + n;
            let mut close = None;
            while j < b.len() {
                if b[j] == '`' {
                    let m = b[j..].iter().take_while(|&&c| c == '`').count();
                    if m == n {
                        close = Some(j);
                        break;
                    }
                    j += m;
                } else {
                    j += 1;
                }
            }
            if let Some(j) = close {
                if !text.is_empty() {
                    out.push((false, std::mem::take(&mut text)));
                }
                let inner: String = b[i + n..j].iter().collect();
                let inner = if inner.starts_with(' ') && inner.ends_with(' ') && inner.trim() != "" {
                    inner[1..inner.len() - 1].to_string()
                } else {
                    inner
                };
                out.push((true, inner));
                i = j + n;
                continue;
            }
            text.extend(std::iter::repeat_n('`', n));
            i += n;
            continue;
        }
        text.push(b[i]);
        i += 1;
    }
    if !text.is_empty() {
        out.push((false, text));
    }
    out
}

/// Link targets of one prose line: inline `[text](target)` / `![alt](target)`
/// outside code spans, and a reference definition `[label]: target`.
fn link_targets(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let t = line.trim_start();
    if t.starts_with('[') {
        if let Some(k) = t.find("]:") {
            if !t[..k].contains("](") {
                if let Some(target) = t[k + 2..].split_whitespace().next() {
                    out.push(target.trim_matches(|c| c == '<' || c == '>').to_string());
                }
                return out;
            }
        }
    }
    for (code, piece) in code_spans(line) {
        if code {
            continue;
        }
        let mut rest = piece.as_str();
        while let Some(k) = rest.find("](") {
            let after = &rest[k + 2..];
            let mut depth = 0usize;
            let mut end = None;
            for (i, c) in after.char_indices() {
                match c {
                    '(' => depth += 1,
                    ')' if depth == 0 => {
                        end = Some(i);
                        break;
                    }
                    ')' => depth -= 1,
                    _ => {}
                }
            }
            let Some(e) = end else { break };
            let inner = after[..e].trim();
            // `(target "title")`: the target is the first word.
            let target = if let Some(s) = inner.strip_prefix('<') {
                s.split('>').next().unwrap_or("").to_string()
            } else {
                inner.split_whitespace().next().unwrap_or("").to_string()
            };
            out.push(target);
            rest = &after[e + 1..];
        }
    }
    out
}

/// The rendered text of a heading line (`#` markers, code-span backticks and
/// link syntax removed), or None when the line is not an ATX heading.
fn heading_text(line: &str) -> Option<String> {
    let indent = line.len() - line.trim_start_matches(' ').len();
    if indent > 3 {
        return None;
    }
    let t = &line[indent..];
    let hashes = t.chars().take_while(|&c| c == '#').count();
    if hashes == 0 || hashes > 6 {
        return None;
    }
    let body = &t[hashes..];
    if !(body.is_empty() || body.starts_with(' ') || body.starts_with('\t')) {
        return None;
    }
    let body = body.trim().trim_end_matches('#').trim_end();
    let mut s = String::new();
    for (code, piece) in code_spans(body) {
        if code {
            s.push_str(&piece);
        } else {
            // [text](url) → text
            let mut rest = piece.as_str();
            loop {
                match (rest.find('['), rest.find("](")) {
                    (Some(a), Some(b)) if a < b => {
                        s.push_str(&rest[..a]);
                        s.push_str(&rest[a + 1..b]);
                        let after = &rest[b + 2..];
                        rest = after.find(')').map(|e| &after[e + 1..]).unwrap_or("");
                    }
                    _ => {
                        s.push_str(rest);
                        break;
                    }
                }
            }
        }
    }
    Some(s)
}

/// GitHub's heading anchor: lower case, every character that is not a
/// letter, digit, space, `-` or `_` removed, spaces turned into `-`.
fn slug(text: &str) -> String {
    text.trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// Every heading of a Markdown file: (anchor, rendered text).
fn headings(text: &str) -> Vec<(String, String)> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    let mut out = Vec::new();
    for (_, line) in prose_lines(text) {
        if let Some(h) = heading_text(&line) {
            let base = slug(&h);
            let n = seen.entry(base.clone()).or_insert(0);
            let anchor = if *n == 0 { base.clone() } else { format!("{base}-{n}") };
            *n += 1;
            out.push((anchor, h));
        }
    }
    out
}

/// Resolves `target` (relative to the directory of `from`) lexically; None
/// when it climbs above the repository root.
fn resolve(from: &Path, target: &str) -> Option<PathBuf> {
    let base = from.parent()?.strip_prefix(root()).ok()?.to_path_buf();
    let mut parts: Vec<String> = base.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
    for c in Path::new(target).components() {
        match c {
            Component::Normal(s) => parts.push(s.to_string_lossy().into_owned()),
            Component::CurDir => {}
            Component::ParentDir => {
                parts.pop()?;
            }
            Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(parts.iter().fold(root(), |p, s| p.join(s)))
}

#[test]
fn slugs_follow_github() {
    assert_eq!(
        slug("Roads inside the FMUs (`road.source`)".replace('`', "").as_str()),
        "roads-inside-the-fmus-roadsource"
    );
    assert_eq!(slug("Tatra815 (cargo bench --bench tatra815)"), "tatra815-cargo-bench---bench-tatra815");
    assert_eq!(slug("The master's own overhead"), "the-masters-own-overhead");
    assert_eq!(slug("MIS-2 — Mišún"), "mis-2--mišún");
    assert_eq!(heading_text("## `wheelroad road stats`").as_deref(), Some("wheelroad road stats"));
    assert_eq!(heading_text("### See [the page](x.md#a) now").as_deref(), Some("See the page now"));
    assert_eq!(heading_text("    # indented code"), None);
    assert_eq!(heading_text("#hashtag"), None);
    let h = headings("# A\n```\n# not a heading\n```\n## A\n<!--\n# hidden\n-->\n");
    assert_eq!(h.iter().map(|(a, _)| a.as_str()).collect::<Vec<_>>(), ["a", "a-1"]);
    assert_eq!(
        link_targets("see [x](a.md#b), `[not](c.md)`, ![i](img.png \"t\") and [y](<d e.md>)"),
        ["a.md#b", "img.png", "d e.md"]
    );
    assert_eq!(link_targets("[ref]: ../x.md"), ["../x.md"]);
}

#[test]
fn every_relative_link_resolves_inside_the_repository() {
    let mut problems = Vec::new();
    let mut checked = 0;
    let mut heading_cache: BTreeMap<PathBuf, BTreeSet<String>> = BTreeMap::new();
    let mut anchors_of = |p: &Path| -> BTreeSet<String> {
        heading_cache
            .entry(p.to_path_buf())
            .or_insert_with(|| {
                fs::read_to_string(p).map(|t| headings(&t).into_iter().map(|(a, _)| a).collect()).unwrap_or_default()
            })
            .clone()
    };
    for file in doc_files() {
        let text = fs::read_to_string(&file).unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
        for (n, line) in prose_lines(&text) {
            for target in link_targets(&line) {
                let at = format!("{}:{n}: link \"{target}\"", rel(&file));
                let lower = target.to_ascii_lowercase();
                if lower.starts_with("http://") || lower.starts_with("https://") || lower.starts_with("mailto:") {
                    continue;
                }
                if target.is_empty() {
                    problems.push(format!("{at}: empty link target"));
                    continue;
                }
                if lower.starts_with("file:") || target.starts_with('/') || target.contains("://") {
                    problems.push(format!("{at}: points outside the repository"));
                    continue;
                }
                checked += 1;
                let (path, anchor) = match target.split_once('#') {
                    Some((p, a)) => (p, Some(a)),
                    None => (target.as_str(), None),
                };
                let dest = if path.is_empty() {
                    file.clone()
                } else {
                    match resolve(&file, path) {
                        Some(d) => d,
                        None => {
                            problems.push(format!("{at}: climbs above the repository root"));
                            continue;
                        }
                    }
                };
                if !dest.exists() {
                    problems.push(format!("{at}: {} does not exist", rel(&dest)));
                    continue;
                }
                if let Some(a) = anchor {
                    if dest.extension().is_some_and(|x| x == "md") {
                        let anchors = anchors_of(&dest);
                        if !anchors.contains(a) {
                            problems.push(format!(
                                "{at}: no heading with anchor #{a} in {} (anchors: {})",
                                rel(&dest),
                                anchors.iter().cloned().collect::<Vec<_>>().join(", ")
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(problems.is_empty(), "broken documentation links:\n{}", problems.join("\n"));
    assert!(checked > 20, "only {checked} relative links found: is the parser broken?");
}

/// The design notes the project was started from are not part of the
/// repository: nothing may cite them. (The names are assembled so that this
/// file does not match itself.)
#[test]
fn nothing_cites_the_design_notes_outside_the_repository() {
    let names: Vec<String> = ["MODELS", "FMU", "DESIGN"].iter().map(|n| format!("{n}.md")).collect();
    let outside = format!("..{}shared", '/');
    let me = root().join("tests").join("docs_links.rs");
    let mut problems = Vec::new();
    let mut files = Vec::new();
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = fs::read_dir(dir) else { return };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else {
                out.push(p);
            }
        }
    }
    files.push(root().join("README.md"));
    for d in ["docs", "src", "tests", "benches", "examples", "modelDescription"] {
        walk(&root().join(d), &mut files);
    }
    files.sort();
    let docs = root().join("docs");
    for f in &files {
        if *f == me {
            continue;
        }
        let Ok(text) = fs::read_to_string(f) else { continue }; // binary files
        let is_doc = f.starts_with(&docs) || *f == root().join("README.md");
        for (n, line) in text.lines().enumerate() {
            for name in &names {
                if line.contains(name.as_str()) {
                    problems.push(format!("{}:{}: cites {name}, which is not in the repository", rel(f), n + 1));
                }
            }
            // Test code reads third-party data from beside the repository;
            // the documentation must not send a reader there.
            if is_doc && line.contains(&outside) {
                problems.push(format!("{}:{}: refers to {outside}, outside the repository", rel(f), n + 1));
            }
        }
    }
    assert!(files.len() > 50, "only {} files scanned", files.len());
    assert!(problems.is_empty(), "references outside the repository:\n{}", problems.join("\n"));
}

#[test]
fn readme_is_short_and_opens_with_the_two_commands() {
    let text = fs::read_to_string(root().join("README.md")).expect("README.md");
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.len() <= 250, "README.md has {} lines; at most 250 (move reference material to docs/)", lines.len());
    let mut it = lines.iter().map(|l| l.trim_end()).filter(|l| !l.is_empty());
    let title = it.next().unwrap_or("");
    assert!(title.starts_with("# "), "README.md must start with its title, found {title:?}");
    let fence = it.next().unwrap_or("");
    assert!(fence.starts_with("```"), "README.md must open with the commands' code block, found {fence:?}");
    let first = it.next().unwrap_or("");
    let second = it.next().unwrap_or("");
    assert!(
        first.starts_with("cargo run --release -- demo"),
        "the first command must be `cargo run --release -- demo`, found {first:?}"
    );
    assert!(second.starts_with("scripts/test.sh"), "the second command must be `scripts/test.sh`, found {second:?}");
    assert!(it.next().unwrap_or("").starts_with("```"), "the opening code block holds exactly the two commands");
}

/// The subcommand names in the `Commands:` section of a clap help text
/// (`help` excluded).
fn subcommands(help: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in help.lines() {
        if line.trim_end() == "Commands:" {
            inside = true;
            continue;
        }
        if inside {
            if line.trim().is_empty() || !line.starts_with(' ') {
                break;
            }
            if let Some(name) = line.split_whitespace().next() {
                if name != "help" {
                    out.push(name.to_string());
                }
            }
        }
    }
    out
}

fn help_of(path: &[String]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(path)
        .arg("--help")
        .output()
        .unwrap_or_else(|e| panic!("cannot run wheelroad {} --help: {e}", path.join(" ")));
    assert!(
        out.status.success(),
        "wheelroad {} --help failed: {}",
        path.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn help_parser_reads_clap_output() {
    let help = "Usage: x <COMMAND>\n\nCommands:\n  fmu            Package\n  pavement-load  The study\n  help           Print\n\nOptions:\n  -h, --help  Print help\n";
    assert_eq!(subcommands(help), ["fmu", "pavement-load"]);
    assert!(subcommands("Usage: x [OPTIONS]\n\nOptions:\n  -h\n").is_empty());
}

#[test]
fn every_subcommand_has_a_docs_section() {
    // Every command path the binary offers, nested ones included.
    let mut paths: Vec<Vec<String>> = Vec::new();
    let mut children: BTreeMap<Vec<String>, Vec<String>> = BTreeMap::new();
    let mut todo: Vec<Vec<String>> = vec![vec![]];
    while let Some(p) = todo.pop() {
        assert!(p.len() <= 4, "command nesting deeper than expected: {p:?}");
        let subs = subcommands(&help_of(&p));
        for s in &subs {
            let mut q = p.clone();
            q.push(s.clone());
            paths.push(q.clone());
            todo.push(q);
        }
        children.insert(p, subs);
    }
    paths.sort();
    for must in [["fmu"].as_slice(), &["simulate"], &["cosim"], &["road", "generate"], &["road", "stats"]] {
        assert!(paths.iter().any(|p| p == must), "wheelroad --help does not list {must:?}: {paths:?}");
    }

    // Code spans in headings of docs/*.md.
    let mut documented: BTreeSet<Vec<String>> = BTreeSet::new();
    let docs: Vec<PathBuf> = doc_files().into_iter().filter(|p| p.starts_with(root().join("docs"))).collect();
    for file in &docs {
        let text = fs::read_to_string(file).expect("docs page");
        for (_, line) in prose_lines(&text) {
            if heading_text(&line).is_none() {
                continue;
            }
            for (code, span) in code_spans(&line) {
                let words: Vec<&str> = span.split_whitespace().collect();
                if !code || words.first() != Some(&"wheelroad") {
                    continue;
                }
                // The longest command path the span names: `wheelroad road
                // generate --class C` documents `road generate`, and
                // `wheelroad modal tatra815` documents `modal`.
                let mut p: Vec<String> = Vec::new();
                for w in &words[1..] {
                    let known = children.get(&p).is_some_and(|c| c.iter().any(|s| s == w));
                    if !known {
                        break;
                    }
                    p.push(w.to_string());
                }
                if !p.is_empty() {
                    documented.insert(p);
                }
            }
        }
    }
    let missing: Vec<String> =
        paths.iter().filter(|p| !documented.contains(*p)).map(|p| format!("`wheelroad {}`", p.join(" "))).collect();
    assert!(
        missing.is_empty(),
        "subcommands without a docs section (a heading in docs/*.md containing the code span): {}",
        missing.join(", ")
    );
}
