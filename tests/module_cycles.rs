//! No two source files use each other, directly or round a longer loop.
//!
//! The module tree of each crate (the library from `src/lib.rs`, the command
//! line from `src/main.rs`) is read from its `mod NAME;` / `mod NAME { … }`
//! items with the 2018 file layout (`a/b.rs` or `a/b/mod.rs`); a file *uses*
//! another when one of its paths — in a `use` tree or in code — starts with
//! `crate::`, `super::`, `self::` or the name of a child module and names a
//! module the other file holds. Declaring a child (`mod tests;`) is not a use,
//! so `mis2.rs` + `mis2/tests.rs` (`use super::*`) is fine; a parent that calls
//! into a child which calls back into the parent is a cycle. Comments, string
//! and character literals are skipped; inline `mod x { … }` blocks stay in
//! their file.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    PathSep,
    Punct(char),
}

/// Rust source into identifiers and punctuation, without comments, string,
/// byte-string, raw-string and character literals, lifetimes and numbers.
fn lex(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let n = c.len();
    let mut out = Vec::new();
    let mut i = 0;
    let ident_start = |ch: char| ch.is_alphabetic() || ch == '_';
    let ident_cont = |ch: char| ch.is_alphanumeric() || ch == '_';
    // Skips a "…" literal whose opening quote is at `i`; returns the index after it.
    let skip_str = |mut i: usize| {
        i += 1;
        while i < n && c[i] != '"' {
            i += if c[i] == '\\' { 2 } else { 1 };
        }
        i + 1
    };
    // Skips r#…#"…"#…# whose `r` is at `i`, if it is a raw string; None otherwise.
    let skip_raw = |i: usize| {
        let mut j = i + 1;
        let mut hashes = 0;
        while j < n && c[j] == '#' {
            hashes += 1;
            j += 1;
        }
        if j >= n || c[j] != '"' {
            return None;
        }
        j += 1;
        loop {
            if j >= n {
                return Some(n);
            }
            if c[j] == '"' && (0..hashes).all(|k| j + 1 + k < n && c[j + 1 + k] == '#') {
                return Some(j + 1 + hashes);
            }
            j += 1;
        }
    };
    while i < n {
        let ch = c[i];
        if ch == '/' && i + 1 < n && c[i + 1] == '/' {
            while i < n && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && i + 1 < n && c[i + 1] == '*' {
            let mut depth = 1;
            i += 2;
            while i < n && depth > 0 {
                if c[i] == '/' && i + 1 < n && c[i + 1] == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && i + 1 < n && c[i + 1] == '/' {
                    depth -= 1;
                    i += 2;
                } else {
                    i += 1;
                }
            }
        } else if ch == '"' {
            i = skip_str(i);
        } else if ch == 'b' && i + 1 < n && c[i + 1] == '"' {
            i = skip_str(i + 1);
        } else if ch == 'b' && i + 1 < n && c[i + 1] == 'r' && skip_raw(i + 1).is_some() {
            i = skip_raw(i + 1).unwrap_or(n);
        } else if ch == 'r' && skip_raw(i).is_some() {
            i = skip_raw(i).unwrap_or(n);
        } else if ch == 'r' && i + 2 < n && c[i + 1] == '#' && ident_start(c[i + 2]) {
            // A raw identifier r#name.
            i += 2;
        } else if ch == '\'' || (ch == 'b' && i + 1 < n && c[i + 1] == '\'') {
            let q = if ch == 'b' { i + 1 } else { i };
            if q + 1 < n && c[q + 1] == '\\' {
                // '\n', '\'', '\u{…}'
                let mut j = q + 3;
                while j < n && c[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
            } else if q + 2 < n && c[q + 2] == '\'' {
                i = q + 3; // 'x'
            } else {
                // A lifetime or label: skip the quote, its name follows as an identifier.
                i = q + 1;
                while i < n && ident_cont(c[i]) {
                    i += 1;
                }
            }
        } else if ident_start(ch) {
            let s = i;
            while i < n && ident_cont(c[i]) {
                i += 1;
            }
            out.push(Tok::Ident(c[s..i].iter().collect()));
        } else if ch.is_ascii_digit() {
            while i < n && (c[i].is_alphanumeric() || c[i] == '_' || c[i] == '.') {
                i += 1;
            }
        } else if ch == ':' && i + 1 < n && c[i + 1] == ':' {
            out.push(Tok::PathSep);
            i += 2;
        } else {
            if !ch.is_whitespace() {
                out.push(Tok::Punct(ch));
            }
            i += 1;
        }
    }
    out
}

/// A module: where its file is and where its children's files go.
#[derive(Debug)]
struct Module {
    file: PathBuf,
    children: BTreeSet<String>,
}

/// A path as written, with the module it was written in.
#[derive(Debug)]
struct RawUse {
    file: PathBuf,
    module: Vec<String>,
    segments: Vec<String>,
    /// `pub use path [as name]`: the name it exports, if the item is public.
    exported_as: Option<String>,
}

#[derive(Default)]
struct Crate {
    modules: BTreeMap<Vec<String>, Module>,
    uses: Vec<RawUse>,
    /// (module, name) → the module that holds the item a `pub use` there re-exports.
    reexports: BTreeMap<(Vec<String>, String), Vec<String>>,
}

fn is_ident(t: Option<&Tok>) -> Option<&str> {
    match t {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// The leaves of a use tree starting at `toks[*i]`, each as a full path and
/// the name it binds (`a::{b, c::{self, d as e}}` → `a::b` b, `a::c` c,
/// `a::c::d` e; `*` ends a path and binds no one name).
fn use_tree(toks: &[Tok], i: &mut usize, prefix: &[String], out: &mut Vec<(Vec<String>, Option<String>)>) {
    let mut glob = false;
    let mut path = prefix.to_vec();
    loop {
        match toks.get(*i) {
            Some(Tok::Ident(s)) if s == "self" && !path.is_empty() => {
                *i += 1;
            }
            Some(Tok::Ident(s)) => {
                path.push(s.clone());
                *i += 1;
            }
            Some(Tok::Punct('*')) => {
                *i += 1;
                glob = true;
                break;
            }
            Some(Tok::Punct('{')) => {
                *i += 1;
                loop {
                    match toks.get(*i) {
                        Some(Tok::Punct('}')) => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Punct(',')) => *i += 1,
                        None => return,
                        _ => use_tree(toks, i, &path, out),
                    }
                }
            }
            _ => break,
        }
        match toks.get(*i) {
            Some(Tok::PathSep) => *i += 1,
            _ => break,
        }
    }
    let mut name = if glob { None } else { path.last().cloned() };
    // `as alias`
    if is_ident(toks.get(*i)) == Some("as") {
        name = is_ident(toks.get(*i + 1)).map(String::from);
        *i += 2;
    }
    out.push((path, name));
}

/// Whether the tokens before `toks[i]` are a visibility other than private:
/// `pub`, `pub(crate)`, `pub(super)`, `pub(in a::b)`.
fn is_pub_before(toks: &[Tok], i: usize) -> bool {
    match i.checked_sub(1).map(|k| &toks[k]) {
        Some(Tok::Ident(s)) => s == "pub",
        Some(Tok::Punct(')')) => {
            let open = toks[..i - 1].iter().rposition(|t| *t == Tok::Punct('('));
            open.and_then(|o| o.checked_sub(1)).is_some_and(|k| is_ident(toks.get(k)) == Some("pub"))
        }
        _ => false,
    }
}

/// Reads the file of module `module` (and, through `mod NAME;`, its children).
fn read_module(krate: &mut Crate, module: Vec<String>, file: &Path, child_dir: PathBuf) {
    let src = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
    let toks = lex(&src);
    krate.modules.insert(module.clone(), Module { file: file.to_path_buf(), children: BTreeSet::new() });
    // Inline modules open here: (module path, its children's folder, brace depth inside it).
    let mut stack: Vec<(Vec<String>, PathBuf, usize)> = vec![(module, child_dir, 0)];
    let mut depth = 0usize;
    let mut files = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        let (cur, dir, _) = stack.last().cloned().expect("the file's own module is never popped");
        match &toks[i] {
            Tok::Punct('#')
                if toks.get(i + 1) == Some(&Tok::Punct('[')) && is_ident(toks.get(i + 2)) == Some("path") =>
            {
                panic!("{}: #[path] is not understood by this test; give the module its default file", file.display());
            }
            Tok::Punct('{') => {
                depth += 1;
                i += 1;
            }
            Tok::Punct('}') => {
                if stack.len() > 1 && stack.last().map(|s| s.2) == Some(depth) {
                    stack.pop();
                }
                depth = depth.saturating_sub(1);
                i += 1;
            }
            Tok::Ident(kw) if kw == "mod" && is_ident(toks.get(i + 1)).is_some() => {
                let name = is_ident(toks.get(i + 1)).unwrap_or_default().to_string();
                let mut child = cur.clone();
                child.push(name.clone());
                if let Some(m) = krate.modules.get_mut(&cur) {
                    m.children.insert(name.clone());
                }
                match toks.get(i + 2) {
                    Some(Tok::Punct(';')) => {
                        let flat = dir.join(format!("{name}.rs"));
                        let nested = dir.join(&name).join("mod.rs");
                        let (f, d) = match (flat.is_file(), nested.is_file()) {
                            (true, false) => (flat, dir.join(&name)),
                            (false, true) => (nested, dir.join(&name)),
                            (true, true) => panic!("both {} and {} exist", flat.display(), nested.display()),
                            (false, false) => panic!("{}: no file for `mod {name};`", file.display()),
                        };
                        files.push((child, f, d));
                        i += 3;
                    }
                    Some(Tok::Punct('{')) => {
                        depth += 1;
                        krate
                            .modules
                            .insert(child.clone(), Module { file: file.to_path_buf(), children: BTreeSet::new() });
                        stack.push((child, dir.join(&name), depth));
                        i += 3;
                    }
                    _ => i += 1,
                }
            }
            Tok::Ident(kw) if kw == "use" => {
                let public = is_pub_before(&toks, i);
                i += 1;
                if toks.get(i) == Some(&Tok::PathSep) {
                    i += 1; // `use ::extern_crate` names no module of ours
                    continue;
                }
                let mut paths = Vec::new();
                use_tree(&toks, &mut i, &[], &mut paths);
                for (segments, name) in paths {
                    let exported_as = if public { name } else { None };
                    krate.uses.push(RawUse { file: file.to_path_buf(), module: cur.clone(), segments, exported_as });
                }
            }
            Tok::Ident(first)
                if toks.get(i + 1) == Some(&Tok::PathSep) && toks.get(i.wrapping_sub(1)) != Some(&Tok::PathSep) =>
            {
                // A path in code: a::b::c (turbofish and `<T as x::Y>` end it harmlessly).
                let mut segments = vec![first.clone()];
                let mut j = i + 1;
                while toks.get(j) == Some(&Tok::PathSep) {
                    match is_ident(toks.get(j + 1)) {
                        Some(s) => segments.push(s.to_string()),
                        None => break,
                    }
                    j += 2;
                }
                krate.uses.push(RawUse { file: file.to_path_buf(), module: cur.clone(), segments, exported_as: None });
                i = j;
            }
            _ => i += 1,
        }
    }
    for (child, f, d) in files {
        read_module(krate, child, &f, d);
    }
}

/// The module a path names, resolved from the module it was written in;
/// None for paths into other crates (std, dependencies, the library seen from
/// the binary).
fn resolve(krate: &Crate, u: &RawUse) -> Option<Vec<String>> {
    let mut segs = u.segments.iter().peekable();
    let mut base: Vec<String> = match segs.peek().map(|s| s.as_str()) {
        Some("crate") => {
            segs.next();
            Vec::new()
        }
        Some("self") | Some("super") => {
            let mut b = u.module.clone();
            while let Some(s) = segs.peek() {
                match s.as_str() {
                    "self" => {}
                    "super" => {
                        b.pop()?;
                    }
                    _ => break,
                }
                segs.next();
            }
            b
        }
        // Uniform paths: a child module of the current module, or something else (extern, item).
        Some(first) if krate.modules.get(&u.module).is_some_and(|m| m.children.contains(first)) => u.module.clone(),
        _ => return None,
    };
    // The longest prefix that is a module; an item re-exported there leads on to where it lives.
    for s in segs {
        let mut next = base.clone();
        next.push(s.clone());
        if krate.modules.contains_key(&next) {
            base = next;
        } else if let Some(home) = krate.reexports.get(&(base.clone(), s.clone())) {
            return Some(home.clone());
        } else {
            break;
        }
    }
    Some(base)
}

/// file → the files it uses (never itself).
fn use_graph(root: &Path) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
    let mut graph: BTreeMap<PathBuf, BTreeSet<PathBuf>> = BTreeMap::new();
    for krate_root in ["lib.rs", "main.rs"] {
        let file = root.join(krate_root);
        if !file.is_file() {
            continue;
        }
        let mut krate = Crate::default();
        read_module(&mut krate, Vec::new(), &file, root.to_path_buf());
        for m in krate.modules.values() {
            graph.entry(m.file.clone()).or_default();
        }
        // A module's `pub use` of its own descendants' items is its facade, like
        // `mod child;`: not a use of the child (whose `super::Item` is then no
        // cycle). Who names an item through the facade uses the child's file.
        let mut facade = vec![false; krate.uses.len()];
        for (k, u) in krate.uses.iter().enumerate() {
            let (Some(name), Some(home)) = (&u.exported_as, resolve(&krate, u)) else { continue };
            if home.len() > u.module.len() && home.starts_with(&u.module) {
                krate.reexports.insert((u.module.clone(), name.clone()), home);
                facade[k] = true;
            }
        }
        for (k, u) in krate.uses.iter().enumerate() {
            if facade[k] {
                continue;
            }
            if let Some(target) = resolve(&krate, u).and_then(|m| krate.modules.get(&m)) {
                if target.file != u.file {
                    graph.entry(u.file.clone()).or_default().insert(target.file.clone());
                }
            }
        }
    }
    graph
}

/// Every set of two or more files that use each other round a loop
/// (strongly connected components, Tarjan), as paths relative to `root`.
fn cycles(root: &Path) -> Vec<Vec<String>> {
    let graph = use_graph(root);
    let nodes: Vec<&PathBuf> = graph.keys().collect();
    let index_of: BTreeMap<&PathBuf, usize> = nodes.iter().enumerate().map(|(i, p)| (*p, i)).collect();
    let adj: Vec<Vec<usize>> =
        nodes.iter().map(|p| graph[*p].iter().filter_map(|q| index_of.get(q).copied()).collect()).collect();

    struct Tarjan<'a> {
        adj: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    impl Tarjan<'_> {
        fn visit(&mut self, v: usize) {
            self.index[v] = Some(self.next);
            self.low[v] = self.next;
            self.next += 1;
            self.stack.push(v);
            self.on_stack[v] = true;
            for k in 0..self.adj[v].len() {
                let w = self.adj[v][k];
                match self.index[w] {
                    None => {
                        self.visit(w);
                        self.low[v] = self.low[v].min(self.low[w]);
                    }
                    Some(iw) if self.on_stack[w] => self.low[v] = self.low[v].min(iw),
                    Some(_) => {}
                }
            }
            if Some(self.low[v]) == self.index[v] {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack[w] = false;
                    comp.push(w);
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    self.out.push(comp);
                }
            }
        }
    }
    let n = nodes.len();
    let mut t = Tarjan {
        adj: &adj,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if t.index[v].is_none() {
            t.visit(v);
        }
    }
    let rel = |p: &PathBuf| p.strip_prefix(root).unwrap_or(p).display().to_string();
    let mut out: Vec<Vec<String>> = t
        .out
        .into_iter()
        .map(|c| {
            let mut names: Vec<String> = c.into_iter().map(|i| rel(nodes[i])).collect();
            names.sort();
            names
        })
        .collect();
    out.sort();
    out
}

#[test]
fn no_two_source_files_use_each_other() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = use_graph(&src);
    // The walk found the tree (both crates, nested folders), not just the roots.
    for f in ["lib.rs", "main.rs", "vehicle/mis2/tests.rs", "master/tests.rs", "fmi2/instance.rs"] {
        assert!(graph.contains_key(&src.join(f)), "{f} not reached from lib.rs/main.rs; files: {:?}", graph.keys());
    }
    let found = cycles(&src);
    assert!(
        found.is_empty(),
        "source files that use each other (move the shared item to where it belongs, or to a small third module):\n{}",
        found.iter().map(|c| format!("  {}", c.join(" <-> "))).collect::<Vec<_>>().join("\n")
    );
}

/// Writes `files` (path, text) under a fresh folder and returns the cycles found there.
fn cycles_in(files: &[(&str, &str)]) -> Vec<Vec<String>> {
    let dir = tempfile::tempdir().expect("temporary folder");
    for (path, text) in files {
        let p = dir.path().join(path);
        std::fs::create_dir_all(p.parent().expect("a file has a folder")).expect("create folder");
        std::fs::write(&p, text).expect("write file");
    }
    cycles(dir.path())
}

#[test]
fn the_old_cli_cycle_is_found() {
    // The shape before the command line moved into src/cli/: plot.rs imported a
    // type from cli_road.rs, which imported plot.
    let found = cycles_in(&[
        ("main.rs", "mod cli_road;\nmod plot;\nfn main() { cli_road::stats_cmd(); }\n"),
        ("cli_road.rs", "use crate::plot;\npub struct TrackReport;\npub fn stats_cmd() { plot::stats(&[]); }\n"),
        ("plot.rs", "use crate::cli_road::TrackReport;\npub fn stats(_: &[TrackReport]) {}\n"),
    ]);
    assert_eq!(found, vec![vec!["cli_road.rs".to_string(), "plot.rs".to_string()]]);
}

#[test]
fn loops_through_nested_paths_code_paths_and_use_groups_are_found() {
    let found = cycles_in(&[
        ("lib.rs", "pub mod a;\npub mod b;\n"),
        ("a/mod.rs", "pub mod inner;\n"),
        // `use super::{x::{self, Y}}` and a path in code, three files round a loop.
        ("a/inner.rs", "use super::super::{b::{self, Thing as T}};\npub fn f() -> T { b::make() }\n"),
        ("b.rs", "pub struct Thing;\npub fn make() -> Thing { crate::c::g(); Thing }\n"),
    ]);
    // a/inner -> b -> lib.rs (crate::c is no module: an item of the root) and lib.rs only declares.
    assert!(found.is_empty(), "{found:?}");
    let found = cycles_in(&[
        ("lib.rs", "pub mod a;\npub mod b;\npub mod c;\n"),
        ("a.rs", "pub fn f() { crate::b::g() }\n"),
        ("b.rs", "use crate::{c::{self}};\npub fn g() { c::h() }\n"),
        ("c.rs", "pub fn h() { let _ = \"crate::b::g()\"; /* crate::b */ super::a::f() }\n"),
    ]);
    assert_eq!(found, vec![vec!["a.rs".to_string(), "b.rs".to_string(), "c.rs".to_string()]]);
}

#[test]
fn a_child_declared_by_its_parent_is_not_a_use_but_a_call_back_is() {
    // mis2.rs + mis2/tests.rs: the parent only declares the child; an inline
    // `mod tests { use super::*; }` stays inside its file.
    let fine = cycles_in(&[
        ("lib.rs", "pub mod m;\n"),
        ("m.rs", "pub struct S;\n#[cfg(test)]\nmod tests;\nmod inline { use super::S; fn f(_: S) {} }\n"),
        ("m/tests.rs", "use super::*;\nfn g(_: S) { let c = '{'; let _ = c; }\n"),
    ]);
    assert!(fine.is_empty(), "{fine:?}");
    let bad = cycles_in(&[
        ("main.rs", "mod cli;\nfn main() {}\n"),
        ("cli/mod.rs", "mod road;\npub fn helper() {}\npub fn run() { road::run() }\n"),
        ("cli/road.rs", "pub fn run() { super::helper() }\n"),
    ]);
    assert_eq!(bad, vec![vec!["cli/mod.rs".to_string(), "cli/road.rs".to_string()]]);
}

#[test]
fn a_facade_reexport_is_not_a_use_but_code_through_it_is() {
    // road/mod.rs: `pub use file::read_csv;` and children use `super::Profile`.
    let facade = [
        ("lib.rs", "pub mod road;\npub mod user;\n"),
        ("road/mod.rs", "mod file;\npub(crate) use file::{read_csv as read};\npub struct Profile;\n"),
        ("road/file.rs", "use super::Profile;\npub fn read_csv() -> Profile { Profile }\n"),
        ("user.rs", "pub fn f() { crate::road::read(); }\n"),
    ];
    assert!(cycles_in(&facade).is_empty(), "{:?}", cycles_in(&facade));
    // The name through the facade leads to the file that defines it.
    let dir = tempfile::tempdir().expect("temporary folder");
    for (path, text) in facade {
        let p = dir.path().join(path);
        std::fs::create_dir_all(p.parent().expect("a file has a folder")).expect("create folder");
        std::fs::write(&p, text).expect("write file");
    }
    let g = use_graph(dir.path());
    assert_eq!(g[&dir.path().join("user.rs")], BTreeSet::from([dir.path().join("road/file.rs")]));
    assert!(g[&dir.path().join("road/mod.rs")].is_empty(), "{g:?}");
    let bad = cycles_in(&[
        ("lib.rs", "pub mod road;\n"),
        ("road/mod.rs", "mod file;\npub use file::read_csv;\npub struct Profile;\nfn g() { file::read_csv(); }\n"),
        ("road/file.rs", "use super::Profile;\npub fn read_csv() -> Profile { Profile }\n"),
    ]);
    assert_eq!(bad, vec![vec!["road/file.rs".to_string(), "road/mod.rs".to_string()]]);
}
