//! House rules kept as tests ("tidy", after rust-analyzer): every Rust file
//! in the workspace starts with a module doc (`//!`, or the crate doc pulled
//! from the README); no test is ignored or marked should-panic (a panic on
//! user input is a bug here; expected failures are typed errors); no
//! hand-written source file is over 800 lines; and no crate has an import
//! cycle between its modules (read by a small module-graph reader, below,
//! with tests of its own).

use std::path::{Path, PathBuf};

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the workspace root")
        .to_path_buf()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if name != "target" && name != ".git" && name != "out" {
                rust_files(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn all_rust_files() -> Vec<PathBuf> {
    let root = workspace_root();
    let mut files = Vec::new();
    for sub in ["crates", "xtask", "tests"] {
        rust_files(&root.join(sub), &mut files);
    }
    files.sort();
    assert!(
        files.len() > 50,
        "found only {} Rust files: is the walk broken?",
        files.len()
    );
    files
}

#[test]
fn every_rust_file_starts_with_a_module_doc() {
    let mut missing = Vec::new();
    for f in all_rust_files() {
        let text = std::fs::read_to_string(&f).expect("readable source");
        let first = text.lines().map(str::trim).find(|l| !l.is_empty());
        let ok =
            first.is_some_and(|l| l.starts_with("//!") || l.starts_with("#![doc = include_str!"));
        if !ok {
            missing.push(f.display().to_string());
        }
    }
    assert!(
        missing.is_empty(),
        "files without a leading `//!` doc: {missing:#?}"
    );
}

#[test]
fn no_ignored_or_should_panic_tests() {
    // Built from pieces so that this file does not match itself.
    let banned = [concat!("#[", "ignore"), concat!("#[", "should_panic")];
    let mut hits = Vec::new();
    for f in all_rust_files() {
        let text = std::fs::read_to_string(&f).expect("readable source");
        for (i, line) in text.lines().enumerate() {
            if banned.iter().any(|b| line.contains(b)) {
                hits.push(format!("{}:{}", f.display(), i + 1));
            }
        }
    }
    assert!(hits.is_empty(), "banned test attributes: {hits:#?}");
}

/// Every allocation test counts through the one per-thread counter
/// (`crates/alloc-count`, issue 21): a file that installs a global allocator
/// installs `alloc_count::CountingAllocator`, not a counter of its own (a
/// process-wide counter counts other test threads' allocations).
#[test]
fn every_counting_allocator_is_the_shared_per_thread_one() {
    // Built from pieces so that this file does not match itself.
    let attr = concat!("#[", "global_allocator]");
    let own = workspace_root().join("crates/alloc-count");
    // The no_std program's allocator is its heap, not a test's counter: there
    // is no `System` to wrap and no thread-local without std.
    let nostd = workspace_root().join("tests/nostd-consumer");
    let mut seen = 0;
    let mut copies = Vec::new();
    for f in all_rust_files() {
        let text = std::fs::read_to_string(&f).expect("readable source");
        if !text.contains(attr) || f.starts_with(&own) || f.starts_with(&nostd) {
            continue;
        }
        seen += 1;
        if !text.contains("CountingAllocator = CountingAllocator")
            || text.contains(concat!("impl ", "GlobalAlloc"))
        {
            copies.push(f.display().to_string());
        }
    }
    assert!(
        seen >= 4,
        "found {seen} allocation tests: is the walk broken?"
    );
    assert!(
        copies.is_empty(),
        "allocation tests with their own counter (use alloc_count::CountingAllocator): {copies:#?}"
    );
}

// ------------------------------------------------------------ file sizes --

/// Longest hand-written source file allowed, lines.
const MAX_LINES: usize = 800;

/// Generated source files, exempt from [`MAX_LINES`] (relative to the
/// workspace root).
const GENERATED: [&str; 1] = ["crates/control/src/log1p_poly.rs"];

/// The hand-written sources the size rule covers: every `.rs` file under
/// `crates/` and `xtask/`, except those under a `tests/` or `benches/`
/// folder (integration tests and benchmarks) and the workspace's `tests`
/// crate.
fn sized_sources() -> Vec<(String, usize)> {
    let root = workspace_root();
    let mut files = Vec::new();
    for sub in ["crates", "xtask"] {
        rust_files(&root.join(sub), &mut files);
    }
    files.sort();
    files
        .into_iter()
        .filter_map(|f| {
            let rel = f.strip_prefix(&root).expect("under the root");
            let skipped = rel
                .components()
                .any(|c| c.as_os_str() == "tests" || c.as_os_str() == "benches");
            if skipped {
                return None;
            }
            let text = std::fs::read_to_string(&f).expect("readable source");
            let rel = rel.to_string_lossy().replace('\\', "/");
            Some((rel, text.lines().count()))
        })
        .collect()
}

#[test]
fn no_hand_written_source_file_exceeds_800_lines() {
    let files = sized_sources();
    assert!(files.len() > 40, "found only {} sources", files.len());
    let too_long: Vec<String> = files
        .iter()
        .filter(|(f, n)| *n > MAX_LINES && !GENERATED.contains(&f.as_str()))
        .map(|(f, n)| format!("{f}: {n} lines"))
        .collect();
    assert!(
        too_long.is_empty(),
        "source files over {MAX_LINES} lines (split them): {too_long:#?}"
    );
    for g in GENERATED {
        assert!(
            files.iter().any(|(f, _)| f == g),
            "generated file {g} listed but missing"
        );
    }
}

// ---------------------------------------------------------- module graph --
//
// The module graph of one crate, read from its `src/` files.
//
// * **Modules.** `src/lib.rs` and `src/main.rs` are the crate root
//   (`crate`); `src/a.rs` and `src/a/mod.rs` are `crate::a`; `src/a/b.rs`
//   is `crate::a::b`. The graph is one of files: an inline `mod m { … }`
//   belongs to its file's module (paths in it resolve from `m`, e.g.
//   `super::`, but its edges are its file's, and a path into it is a path
//   into its file).
//   Files under `src/bin/` are other crates and are left out.
// * **Test code is skipped.** An item carrying `#[cfg(test)]` is not read
//   at all (the usual `#[cfg(test)] mod tests { … }`, a test helper), and a
//   module declared `#[cfg(test)] mod name;` is dropped with its file.
// * **Edges.** `A → B` when a non-test item of module `A` names a path
//   that resolves into module `B ≠ A`: a `use` declaration (every leaf of
//   its tree, `pub use` included) or a path in code or types whose first
//   segment is `crate`, `$crate`, `self`, `super`, a child module of `A`, or
//   a name `A` imports with `use`. A path is resolved to the longest prefix
//   that is a module; if the next segment is a name that module imports
//   (`use`/`pub use`), the path is followed through that import, so a child
//   naming an item its parent merely re-exports from a sibling depends on
//   the sibling, not on the parent. Paths into other crates (std, plotters,
//   `sim::…`) are not edges. Neither is a `mod` declaration nor a `pub use`
//   (`pub(…) use`) of a descendant's item: declaring and re-exporting its
//   children is a module's interface (the facade of `lib.rs` or a study's
//   `mod.rs`), not a use of them, so a child may use an item its parent
//   defines as long as the parent's own code does not use that child.
// * **A cycle** is a set of modules that reach each other along edges
//   (a strongly connected component of more than one module); the test
//   names one closed walk through it.
//
// Comments (doc comments included, so intra-doc links are not edges),
// string and character literals are removed before reading.

use std::collections::{BTreeMap, BTreeSet};

/// A token of Rust source, literals and comments removed.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Tok {
    /// An identifier or keyword (`r#` stripped).
    Ident(String),
    /// `::`.
    PathSep,
    /// Any other punctuation character.
    Punct(char),
    /// A string, character or number literal (content dropped).
    Lit,
}

/// Splits `src` into [`Tok`]s.
fn tokenize(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let n = c.len();
    let mut out = Vec::new();
    let mut i = 0;
    let is_id_start = |ch: char| ch == '_' || ch.is_alphabetic();
    let is_id = |ch: char| ch == '_' || ch.is_alphanumeric();
    while i < n {
        let ch = c[i];
        if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && c.get(i + 1) == Some(&'/') {
            while i < n && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && c.get(i + 1) == Some(&'*') {
            let mut depth = 0usize;
            while i < n {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if ch == '"' {
            i = skip_string(&c, i + 1);
            out.push(Tok::Lit);
        } else if let Some(end) = raw_or_byte_literal(&c, i) {
            i = end;
            out.push(Tok::Lit);
        } else if ch == '\'' {
            // A character literal or a lifetime / label.
            if c.get(i + 1) == Some(&'\\') {
                // Past the escaped character (`'\''` ends at the second quote).
                i += 3;
                while i < n && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
                out.push(Tok::Lit);
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push(Tok::Lit);
            } else {
                i += 1;
                while i < n && is_id(c[i]) {
                    i += 1;
                }
            }
        } else if ch.is_ascii_digit() {
            while i < n
                && (is_id(c[i]) || (c[i] == '.' && c.get(i + 1).is_some_and(char::is_ascii_digit)))
            {
                i += 1;
            }
            out.push(Tok::Lit);
        } else if is_id_start(ch) {
            let start = if ch == 'r' && c.get(i + 1) == Some(&'#') {
                i + 2
            } else {
                i
            };
            i = start;
            while i < n && is_id(c[i]) {
                i += 1;
            }
            out.push(Tok::Ident(c[start..i].iter().collect()));
        } else if ch == ':' && c.get(i + 1) == Some(&':') {
            out.push(Tok::PathSep);
            i += 2;
        } else {
            out.push(Tok::Punct(ch));
            i += 1;
        }
    }
    out
}

/// The index after the closing quote of a normal string whose body starts
/// at `i`.
fn skip_string(c: &[char], mut i: usize) -> usize {
    while i < c.len() {
        match c[i] {
            '\\' => i += 2,
            '"' => return i + 1,
            _ => i += 1,
        }
    }
    i
}

/// If a raw string (`r"…"`, `r#"…"#`), a byte or C string (`b"…"`,
/// `br#"…"#`, `c"…"`) or a byte literal (`b'x'`) starts at `i`, the index
/// after it.
fn raw_or_byte_literal(c: &[char], i: usize) -> Option<usize> {
    let mut j = i;
    if matches!(c[j], 'b' | 'c') {
        j += 1;
        if c.get(j) == Some(&'\'') {
            let mut k = j + 1;
            if c.get(k) == Some(&'\\') {
                k += 1;
            }
            k += 1;
            while k < c.len() && c[k] != '\'' {
                k += 1;
            }
            return Some(k + 1);
        }
    }
    let raw = c.get(j) == Some(&'r');
    if raw {
        j += 1;
    }
    let mut hashes = 0;
    while raw && c.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    if c.get(j) != Some(&'"') || (j == i) {
        return None;
    }
    if !raw {
        return Some(skip_string(c, j + 1));
    }
    let mut k = j + 1;
    while k < c.len() {
        if c[k] == '"' && (0..hashes).all(|h| c.get(k + 1 + h) == Some(&'#')) {
            return Some(k + 1 + hashes);
        }
        k += 1;
    }
    Some(k)
}

/// What one module's source says: its imports (local name → absolute path)
/// and the paths its non-test items name (absolute, unresolved).
#[derive(Debug, Default, Clone)]
struct ModuleSource {
    imports: BTreeMap<String, Vec<String>>,
    /// Relative paths naming a possible child or import first: kept with
    /// the module they were written in, resolved later.
    paths: Vec<Vec<String>>,
    /// The leaves of `pub use` declarations (no edge into a descendant).
    reexports: Vec<Vec<String>>,
    /// Children declared `#[cfg(test)] mod name;`.
    test_children: BTreeSet<String>,
}

/// The module path of `rel` (a path under `src/`, `/`-separated), `None`
/// for files that are no module of the library or binary crate root.
fn module_of(rel: &str) -> Option<Vec<String>> {
    if rel.starts_with("bin/") {
        return None;
    }
    let stem = rel.strip_suffix(".rs")?;
    let mut parts: Vec<String> = stem.split('/').map(str::to_owned).collect();
    if parts.len() == 1 && (parts[0] == "lib" || parts[0] == "main") {
        parts.clear();
    } else if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    let mut m = vec!["crate".to_owned()];
    m.extend(parts);
    Some(m)
}

/// Reads a file's tokens into `sources` (its module `module` and any inline
/// modules in it).
fn read_module(module: &[String], toks: &[Tok], sources: &mut BTreeMap<Vec<String>, ModuleSource>) {
    let mut stack: Vec<(Vec<String>, usize)> = vec![(module.to_vec(), usize::MAX)];
    let mut depth = 0usize;
    let mut i = 0;
    let mut test_item = false;
    while i < toks.len() {
        let cur = stack.last().expect("root").0.clone();
        match &toks[i] {
            Tok::Punct('#') => {
                let mut j = i + 1;
                if toks.get(j) == Some(&Tok::Punct('!')) {
                    j += 1;
                }
                if toks.get(j) == Some(&Tok::Punct('[')) {
                    let end = close_of(toks, j);
                    let attr = &toks[j + 1..end];
                    let cfg_test = attr.len() == 4
                        && attr[0] == Tok::Ident("cfg".into())
                        && attr[1] == Tok::Punct('(')
                        && attr[2] == Tok::Ident("test".into())
                        && attr[3] == Tok::Punct(')');
                    test_item |= cfg_test;
                    i = end + 1;
                    continue;
                }
                i += 1;
            }
            _ if test_item => {
                // `#[cfg(test)] mod name;` drops that child's file.
                let mut j = i;
                while j < toks.len()
                    && (matches!(&toks[j], Tok::Ident(k) if k == "pub")
                        || toks[j] == Tok::Punct('('))
                {
                    j = if toks[j] == Tok::Punct('(') {
                        close_of(toks, j) + 1
                    } else {
                        j + 1
                    };
                }
                if toks.get(j) == Some(&Tok::Ident("mod".into()))
                    && let (Some(Tok::Ident(name)), Some(Tok::Punct(';'))) =
                        (toks.get(j + 1), toks.get(j + 2))
                {
                    sources
                        .entry(cur.clone())
                        .or_default()
                        .test_children
                        .insert(name.clone());
                }
                i = item_end(toks, i);
                test_item = false;
            }
            Tok::Punct('{') => {
                depth += 1;
                i += 1;
            }
            Tok::Punct('}') => {
                depth = depth.saturating_sub(1);
                if stack.len() > 1 && stack.last().is_some_and(|(_, d)| *d == depth) {
                    stack.pop();
                }
                i += 1;
            }
            Tok::Ident(k) if k == "mod" => {
                if let (Some(Tok::Ident(name)), Some(Tok::Punct('{'))) =
                    (toks.get(i + 1), toks.get(i + 2))
                {
                    let mut m = cur.clone();
                    m.push(name.clone());
                    sources.entry(m.clone()).or_default();
                    stack.push((m, depth));
                    depth += 1;
                    i += 3;
                } else {
                    i += 2;
                }
            }
            Tok::Ident(k) if k == "use" => {
                let end = (i..toks.len())
                    .find(|&j| toks[j] == Tok::Punct(';'))
                    .unwrap_or(toks.len());
                let mut leaves = Vec::new();
                use_tree(&toks[i + 1..end], &[], &mut leaves);
                let public = is_pub(toks, i);
                let src = sources.entry(cur.clone()).or_default();
                for (path, name) in leaves {
                    if let Some(name) = name {
                        src.imports.insert(name, path.clone());
                    }
                    if public {
                        src.reexports.push(path);
                    } else {
                        src.paths.push(path);
                    }
                }
                i = end + 1;
            }
            Tok::Ident(first) if toks.get(i + 1) == Some(&Tok::PathSep) => {
                let preceded = i > 0 && toks[i - 1] == Tok::PathSep;
                let mut path = vec![first.clone()];
                let mut j = i + 1;
                while toks.get(j) == Some(&Tok::PathSep) {
                    match toks.get(j + 1) {
                        Some(Tok::Ident(s)) => path.push(s.clone()),
                        _ => break,
                    }
                    j += 2;
                }
                if !preceded {
                    sources.entry(cur.clone()).or_default().paths.push(path);
                }
                i = j;
            }
            _ => i += 1,
        }
    }
}

/// Whether the keyword at `i` is preceded by `pub` or `pub(…)`.
fn is_pub(toks: &[Tok], i: usize) -> bool {
    let mut k = i;
    if k > 0 && toks[k - 1] == Tok::Punct(')') {
        let mut depth = 0i64;
        while k > 0 {
            k -= 1;
            match toks[k] {
                Tok::Punct(')') => depth += 1,
                Tok::Punct('(') => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                _ => {}
            }
        }
    }
    k > 0 && toks[k - 1] == Tok::Ident("pub".into())
}

/// Index of the bracket closing the one at `open` (`(`, `[` or `{`).
fn close_of(toks: &[Tok], open: usize) -> usize {
    let mut depth = 0i64;
    for (k, t) in toks.iter().enumerate().skip(open) {
        match t {
            Tok::Punct('(' | '[' | '{') => depth += 1,
            Tok::Punct(')' | ']' | '}') => {
                depth -= 1;
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    toks.len().saturating_sub(1)
}

/// Index after the item starting at `i`: after its `;` at bracket depth 0,
/// or after the `{…}` block it opens at depth 0.
fn item_end(toks: &[Tok], i: usize) -> usize {
    let mut k = i;
    while k < toks.len() {
        match toks[k] {
            Tok::Punct(';') => return k + 1,
            Tok::Punct('{') => return close_of(toks, k) + 1,
            Tok::Punct('(' | '[') => k = close_of(toks, k) + 1,
            _ => k += 1,
        }
    }
    k
}

/// Expands a use tree (`a::b::{c, d as e, f::*, self}`) into
/// `(path, local name)` leaves, each path prefixed with `prefix`; a glob
/// has no local name, `_` neither.
fn use_tree(toks: &[Tok], prefix: &[String], out: &mut Vec<(Vec<String>, Option<String>)>) {
    for part in split_commas(toks) {
        use_leaf(part, prefix.to_vec(), out);
    }
}

/// One comma-separated part of a use tree (see [`use_tree`]).
fn use_leaf(toks: &[Tok], mut path: Vec<String>, out: &mut Vec<(Vec<String>, Option<String>)>) {
    let base = path.len();
    let mut self_leaf = false;
    let mut i = 0;
    while i < toks.len() {
        match &toks[i] {
            Tok::Ident(s) if s == "as" => {
                let alias = match toks.get(i + 1) {
                    Some(Tok::Ident(a)) if a != "_" => Some(a.clone()),
                    _ => None,
                };
                out.push((path, alias));
                return;
            }
            // `{self}`: the prefix module itself (a leading `self::` of a
            // path is a segment like any other).
            Tok::Ident(s) if s == "self" && i == 0 && base > 0 => self_leaf = true,
            Tok::Ident(s) => path.push(s.clone()),
            Tok::Punct('*') => {
                out.push((path, None));
                return;
            }
            Tok::Punct('{') => {
                let end = close_of(toks, i);
                use_tree(&toks[i + 1..end], &path, out);
                return;
            }
            _ => {}
        }
        i += 1;
    }
    if self_leaf || path.len() > base {
        let name = path.last().cloned();
        out.push((path, name));
    }
}

/// `toks` split at the commas of bracket depth 0.
fn split_commas(toks: &[Tok]) -> Vec<&[Tok]> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i64, 0);
    for (k, t) in toks.iter().enumerate() {
        match t {
            Tok::Punct('(' | '[' | '{') => depth += 1,
            Tok::Punct(')' | ']' | '}') => depth -= 1,
            Tok::Punct(',') if depth == 0 => {
                parts.push(&toks[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    parts.push(&toks[start..]);
    parts
}

/// The module graph of one crate: modules and `A → B` edges.
#[derive(Debug, Default)]
struct ModuleGraph {
    edges: BTreeMap<String, BTreeSet<String>>,
}

fn join(m: &[String]) -> String {
    m.join("::")
}

/// Builds the graph of a crate from its `src/` files, given as (path under
/// `src/` with `/` separators, text).
fn module_graph(files: &[(String, String)]) -> ModuleGraph {
    let mut sources: BTreeMap<Vec<String>, ModuleSource> = BTreeMap::new();
    for (rel, text) in files {
        if let Some(m) = module_of(rel) {
            sources.entry(m.clone()).or_default();
            read_module(&m, &tokenize(text), &mut sources);
        }
    }
    // Drop test-only modules and everything below them.
    let tests: Vec<Vec<String>> = sources
        .iter()
        .flat_map(|(m, s)| {
            s.test_children.iter().map(move |c| {
                let mut t = m.clone();
                t.push(c.clone());
                t
            })
        })
        .collect();
    sources.retain(|m, _| !tests.iter().any(|t| m.starts_with(t)));
    let modules: BTreeSet<Vec<String>> = sources.keys().cloned().collect();
    let file_modules: BTreeSet<Vec<String>> = files
        .iter()
        .filter_map(|(rel, _)| module_of(rel))
        .filter(|m| modules.contains(m))
        .collect();
    // The file module an (inline) module belongs to.
    let file_of = |m: &[String]| -> Vec<String> {
        (1..=m.len())
            .rev()
            .map(|k| m[..k].to_vec())
            .find(|p| file_modules.contains(p))
            .unwrap_or_else(|| m.to_vec())
    };
    let mut g = ModuleGraph::default();
    for (m, src) in &sources {
        let file = file_of(m);
        let from = join(&file);
        g.edges.entry(from.clone()).or_default();
        let paths = src.paths.iter().map(|p| (p, false));
        for (p, reexport) in paths.chain(src.reexports.iter().map(|p| (p, true))) {
            let Some(abs) = absolute(m, p, src, &modules) else {
                continue;
            };
            let Some(to) = resolve(&abs, &sources, &modules, 0) else {
                continue;
            };
            let facade = reexport && to.len() > m.len() && to.starts_with(m);
            let to = file_of(&to);
            if to != file && !facade {
                g.edges.entry(from.clone()).or_default().insert(join(&to));
            }
        }
    }
    g
}

/// `p`, written in module `m`, as an absolute path (`crate::…`); `None` for
/// a path into another crate.
fn absolute(
    m: &[String],
    p: &[String],
    src: &ModuleSource,
    modules: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let first = p.first()?;
    let mut rest = p;
    let mut base: Vec<String> = match first.as_str() {
        "crate" => {
            rest = &p[1..];
            vec!["crate".to_owned()]
        }
        "self" => {
            rest = &p[1..];
            m.to_vec()
        }
        "super" => {
            let mut b = m.to_vec();
            let mut k = 0;
            while p.get(k).is_some_and(|s| s == "super") {
                b.pop();
                k += 1;
            }
            rest = &p[k..];
            if b.is_empty() {
                return None;
            }
            b
        }
        _ => {
            let mut child = m.to_vec();
            child.push(first.clone());
            if modules.contains(&child) {
                m.to_vec()
            } else if let Some(imp) = src.imports.get(first) {
                rest = &p[1..];
                let mut a = absolute_import(m, imp, modules)?;
                a.extend(rest.iter().cloned());
                return Some(a);
            } else {
                return None;
            }
        }
    };
    base.extend(rest.iter().cloned());
    Some(base)
}

/// An import path (as written in a `use` of module `m`) made absolute;
/// `None` for another crate's.
fn absolute_import(
    m: &[String],
    imp: &[String],
    modules: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    absolute(m, imp, &ModuleSource::default(), modules)
}

/// The module an absolute path resolves into: its longest module prefix,
/// followed through that module's imports of the next segment.
fn resolve(
    abs: &[String],
    sources: &BTreeMap<Vec<String>, ModuleSource>,
    modules: &BTreeSet<Vec<String>>,
    hops: usize,
) -> Option<Vec<String>> {
    let k = (1..=abs.len())
        .rev()
        .find(|&k| modules.contains(&abs[..k]))?;
    let module = abs[..k].to_vec();
    if k == abs.len() || hops > 16 {
        return Some(module);
    }
    let next = &abs[k];
    match sources.get(&module).and_then(|s| s.imports.get(next)) {
        Some(imp) => match absolute_import(&module, imp, modules) {
            Some(mut target) => {
                if target == abs[..=k] {
                    return Some(module);
                }
                target.extend(abs[k + 1..].iter().cloned());
                resolve(&target, sources, modules, hops + 1)
            }
            // A re-export of another crate's item: no module of this crate.
            None => None,
        },
        None => Some(module),
    }
}

/// Every cycle of `g`: for each strongly connected component of more than
/// one module, one closed walk through all of it, starting and ending at
/// its first module (in name order).
fn cycles(g: &ModuleGraph) -> Vec<Vec<String>> {
    // Tarjan's algorithm, iteration order fixed by the BTreeMap.
    struct State<'a> {
        g: &'a ModuleGraph,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        sccs: Vec<Vec<&'a str>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        let i = s.index.len();
        s.index.insert(v, i);
        s.low.insert(v, i);
        s.stack.push(v);
        s.on_stack.insert(v);
        let g = s.g;
        for w in g.edges.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                let lv = s.low.get_mut(v).expect("visited");
                *lv = (*lv).min(lw);
            } else if s.on_stack.contains(w) {
                let iw = s.index[w];
                let lv = s.low.get_mut(v).expect("visited");
                *lv = (*lv).min(iw);
            }
        }
        if s.low[v] == s.index[v] {
            let mut scc = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                scc.push(w);
                if w == v {
                    break;
                }
            }
            s.sccs.push(scc);
        }
    }
    let mut s = State {
        g,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        sccs: Vec::new(),
    };
    for v in g.edges.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    let mut out = Vec::new();
    for scc in s.sccs.into_iter().filter(|c| c.len() > 1) {
        let members: BTreeSet<&str> = scc.iter().copied().collect();
        let start = *members.iter().next().expect("non-empty");
        out.push(walk_through(g, &members, start));
    }
    out.sort();
    out
}

/// A closed walk from `start` through every module of the component
/// `members`, along edges inside it: a shortest path from where it is to
/// the next module not yet on the walk (in name order), then back to
/// `start`.
fn walk_through(g: &ModuleGraph, members: &BTreeSet<&str>, start: &str) -> Vec<String> {
    // The modules after `from` on a shortest path to `to` (`to` included;
    // `to == from` gives a shortest cycle).
    let path = |from: &str, to: &str| -> Vec<String> {
        let mut prev: BTreeMap<&str, &str> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([from]);
        let mut seen = BTreeSet::from([from]);
        let mut last = None;
        'bfs: while let Some(v) = queue.pop_front() {
            for w in g.edges.get(v).into_iter().flatten() {
                let Some(&w) = members.get(w.as_str()) else {
                    continue;
                };
                if w == to {
                    last = Some(v);
                    break 'bfs;
                }
                if seen.insert(w) {
                    prev.insert(w, v);
                    queue.push_back(w);
                }
            }
        }
        let mut p = vec![to.to_owned()];
        let mut cur = last.expect("a strongly connected component");
        while cur != from {
            p.push(cur.to_owned());
            cur = prev[cur];
        }
        p.reverse();
        p
    };
    let mut walk = vec![start.to_owned()];
    let mut at = start.to_owned();
    while let Some(&next) = members.iter().find(|m| !walk.iter().any(|w| w == **m)) {
        walk.extend(path(&at, next));
        at = next.to_owned();
    }
    walk.extend(path(&at, start));
    walk
}

/// The `src/` files of one crate directory, as [`module_graph`] takes them.
fn crate_sources(dir: &Path) -> Vec<(String, String)> {
    let src = dir.join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    files
        .into_iter()
        .map(|f| {
            let rel = f.strip_prefix(&src).expect("under src");
            let text = std::fs::read_to_string(&f).expect("readable source");
            (rel.to_string_lossy().replace('\\', "/"), text)
        })
        .collect()
}

#[test]
fn no_import_cycle_between_the_modules_of_any_crate() {
    let root = workspace_root();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root.join("crates"))
        .expect("crates/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.join("src").is_dir())
        .collect();
    dirs.push(root.join("xtask"));
    dirs.sort();
    assert!(dirs.len() >= 9, "found only {} crates", dirs.len());
    let mut failures = Vec::new();
    for dir in &dirs {
        let rel = dir
            .strip_prefix(&root)
            .expect("under the root")
            .to_string_lossy()
            .replace('\\', "/");
        let g = module_graph(&crate_sources(dir));
        assert!(!g.edges.is_empty(), "{rel}: no modules read");
        for c in cycles(&g) {
            failures.push(format!("{rel}: {}", c.join(" → ")));
        }
    }
    assert!(
        failures.is_empty(),
        "import cycles between modules (move the shared items into a module both use): {failures:#?}"
    );
}

#[cfg(test)]
mod module_graph_tests {
    use super::*;

    fn graph(files: &[(&str, &str)]) -> ModuleGraph {
        let owned: Vec<(String, String)> = files
            .iter()
            .map(|(p, t)| ((*p).to_owned(), (*t).to_owned()))
            .collect();
        module_graph(&owned)
    }

    fn edges(g: &ModuleGraph, from: &str) -> Vec<String> {
        g.edges
            .get(from)
            .map(|s| s.iter().cloned().collect())
            .unwrap_or_default()
    }

    #[test]
    fn files_map_to_module_paths() {
        let m = |r: &str| module_of(r).map(|v| v.join("::"));
        assert_eq!(m("lib.rs").as_deref(), Some("crate"));
        assert_eq!(m("main.rs").as_deref(), Some("crate"));
        assert_eq!(m("a.rs").as_deref(), Some("crate::a"));
        assert_eq!(m("a/mod.rs").as_deref(), Some("crate::a"));
        assert_eq!(m("a/b.rs").as_deref(), Some("crate::a::b"));
        assert_eq!(m("bin/tool.rs"), None);
    }

    #[test]
    fn a_two_module_cycle_is_found_and_named() {
        let g = graph(&[
            ("lib.rs", "//! root\npub mod a;\npub mod b;\n"),
            (
                "a.rs",
                "//! a\nuse crate::b::Thing;\npub struct A(Thing);\n",
            ),
            (
                "b.rs",
                "//! b\npub struct Thing;\npub fn f() -> crate::a::A { todo() }\n",
            ),
        ]);
        assert_eq!(
            edges(&g, "crate"),
            Vec::<String>::new(),
            "mod declarations are no edges"
        );
        assert_eq!(edges(&g, "crate::a"), ["crate::b"]);
        assert_eq!(edges(&g, "crate::b"), ["crate::a"]);
        assert_eq!(cycles(&g), [vec!["crate::a", "crate::b", "crate::a"]]);
    }

    #[test]
    fn a_three_module_cycle_through_super_and_child_paths() {
        // p/mod.rs uses its child q by a bare path, q uses its sibling r
        // through `super::`, r uses the parent's own item: p → q → r → p.
        let g = graph(&[
            ("lib.rs", "pub mod p;"),
            (
                "p/mod.rs",
                "pub mod q; pub mod r; pub struct Own; fn g() { q::h(); }",
            ),
            ("p/q.rs", "pub fn h() { super::r::k(); }"),
            ("p/r.rs", "pub fn k() -> super::Own { super::Own }"),
        ]);
        assert_eq!(
            cycles(&g),
            [vec!["crate::p", "crate::p::q", "crate::p::r", "crate::p"]]
        );
    }

    #[test]
    fn a_dag_with_re_exports_passes() {
        // The root re-exports the children's items; the children use each
        // other only one way, and `b` names `crate::Thing`, which the root
        // re-exports from `a`: an edge to `a`, not to the root.
        let g = graph(&[
            (
                "lib.rs",
                "//! root\npub mod a;\npub mod b;\npub use a::Thing;\npub use b::{self as bee, run};\n",
            ),
            ("a.rs", "//! a\npub struct Thing;\nuse std::fmt::Debug;\n"),
            (
                "b.rs",
                "//! b\nuse crate::Thing;\npub fn run(t: crate::Thing) -> Thing { t }\n",
            ),
        ]);
        assert_eq!(
            edges(&g, "crate"),
            Vec::<String>::new(),
            "re-exports are no edges"
        );
        assert_eq!(edges(&g, "crate::b"), ["crate::a"]);
        assert_eq!(
            edges(&g, "crate::a"),
            Vec::<String>::new(),
            "std is no edge"
        );
        assert!(cycles(&g).is_empty());
    }

    #[test]
    fn a_facade_parent_may_define_what_its_children_use_until_its_code_uses_them() {
        let facade = [
            (
                "lib.rs",
                "pub mod a;\npub use a::f;\npub const N: usize = 4;\n",
            ),
            ("a.rs", "pub fn f() -> usize { crate::N }\n"),
        ];
        let g = graph(&facade);
        assert_eq!(edges(&g, "crate::a"), ["crate"]);
        assert!(cycles(&g).is_empty());
        // The root's own code now calls the child: a real circle.
        let g = graph(&[
            (
                "lib.rs",
                "pub mod a;\npub const N: usize = 4;\npub fn twice() -> usize { 2 * a::f() }\n",
            ),
            facade[1],
        ]);
        assert_eq!(cycles(&g), [vec!["crate", "crate::a", "crate"]]);
        // So does a private `use` of the child.
        let g = graph(&[
            ("lib.rs", "pub mod a;\nuse a::f;\npub const N: usize = 4;\n"),
            facade[1],
        ]);
        assert_eq!(cycles(&g), [vec!["crate", "crate::a", "crate"]]);
    }

    #[test]
    fn an_inline_module_belongs_to_its_file() {
        let g = graph(&[
            ("lib.rs", "pub mod a;\npub mod b;\n"),
            (
                "a.rs",
                "fn scale() {}\npub fn f() { fast::go() }\nmod fast {\n    pub fn go() { super::scale(); crate::b::h(); }\n}\n",
            ),
            ("b.rs", "pub fn h() {}\n"),
        ]);
        assert_eq!(edges(&g, "crate::a"), ["crate::b"]);
        assert!(!g.edges.contains_key("crate::a::fast"));
        assert!(cycles(&g).is_empty());
    }

    #[test]
    fn test_code_comments_and_strings_are_not_edges() {
        let g = graph(&[
            (
                "lib.rs",
                "pub mod a;\npub mod b;\n#[cfg(test)]\nmod tests;\n",
            ),
            (
                "a.rs",
                "//! See [`crate::b::f`].\npub fn g() { let _ = \"crate::b::f\"; let _c = 'x'; }\n\
                 /* crate::b::f() */\n#[cfg(test)]\nmod tests {\n    use crate::b::f;\n}\n",
            ),
            (
                "b.rs",
                "pub fn f<'a>(x: &'a str) -> &'a str { crate::a::g(); x }\n",
            ),
            ("tests.rs", "use crate::a::g;\nuse crate::b::f;\n"),
        ]);
        assert_eq!(edges(&g, "crate::a"), Vec::<String>::new());
        assert_eq!(edges(&g, "crate::b"), ["crate::a"]);
        assert!(
            !g.edges.contains_key("crate::tests"),
            "a test module is dropped"
        );
        assert!(cycles(&g).is_empty());
    }

    #[test]
    fn literals_and_nested_comments_hide_the_paths_in_them() {
        // Rust's lexical rules: a raw string ends only at `"` plus its
        // hashes, `\"` does not end a string, block comments nest, `'\''`,
        // `'"'` and `b'\''` are one literal each, `'a` is a lifetime.
        let src = r##"a r#"crate::x "quoted""# b "q\"crate::y" c
            /* /* crate::z */ crate::w */ d '\'','"' e b'\'' f br"crate::v" g
            c"crate::u" h &'a i 1.5e3 j::k"##;
        let id = |s: &str| Tok::Ident(s.to_owned());
        assert_eq!(
            tokenize(src),
            [
                id("a"),
                Tok::Lit,
                id("b"),
                Tok::Lit,
                id("c"),
                id("d"),
                Tok::Lit,
                Tok::Punct(','),
                Tok::Lit,
                id("e"),
                Tok::Lit,
                id("f"),
                Tok::Lit,
                id("g"),
                Tok::Lit,
                id("h"),
                Tok::Punct('&'),
                id("i"),
                Tok::Lit,
                id("j"),
                Tok::PathSep,
                id("k"),
            ]
        );
    }

    #[test]
    fn macro_paths_are_edges_and_restricted_re_exports_are_a_facade() {
        let g = graph(&[
            ("lib.rs", "pub mod a;\npub mod b;\npub(crate) use b::h;\n"),
            (
                "a.rs",
                "#[macro_export]\nmacro_rules! m { () => { $crate::b::h() }; }\n",
            ),
            ("b.rs", "pub fn h() {}\n"),
        ]);
        assert_eq!(edges(&g, "crate"), Vec::<String>::new());
        assert_eq!(edges(&g, "crate::a"), ["crate::b"]);
    }

    #[test]
    fn use_trees_expand_into_every_leaf() {
        let toks = tokenize("crate::a::{b, c::{d as e, *}, self, f::g}");
        let mut out = Vec::new();
        use_tree(&toks, &[], &mut out);
        let text: Vec<String> = out
            .iter()
            .map(|(p, n)| format!("{}={}", p.join("::"), n.clone().unwrap_or_default()))
            .collect();
        assert_eq!(
            text,
            [
                "crate::a::b=b",
                "crate::a::c::d=e",
                "crate::a::c=",
                "crate::a=a",
                "crate::a::f::g=g"
            ]
        );
    }
}
