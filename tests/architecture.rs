//! The library's modules depend on each other without cycles (issue 20, item 2):
//! reports depend on the core, never the reverse.
//!
//! Reads every `src/**/*.rs` of the library (not the binary: `src/main.rs`, `src/cli/`),
//! collects the paths it names (`crate::a::b`, `super::b`, `use crate::{a, b::c}`), and
//! builds the graph between modules: the top-level modules, and the submodules of
//! `aircraft`, `pss` and `branch` (so `aircraft::convert` and `aircraft::principal` are
//! two nodes). A file's own submodules belong to its node (`pss/solve/bracket.rs` is
//! `pss::solve`). Comments and `#[cfg(test)]` code are skipped (a test may use a module
//! the code under test does not).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Modules whose submodules are nodes of their own.
const SPLIT: &[&str] = &["aircraft", "pss", "branch"];

/// Edges left out, each with its reason (none: the importers' core, `aeromodel`, is
/// below the readers, and the format dispatch, `import`, above them).
const KNOWN: &[(&str, &str)] = &[];

type Graph = BTreeMap<String, BTreeSet<String>>;

fn rs_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rs_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a file below `src/` (`pss/solve/bracket.rs` -> [pss, solve, bracket];
/// `pss/mod.rs` -> [pss]; `lib.rs` -> []).
fn module_path(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().into_owned())
        .collect();
    if let Some(last) = parts.pop() {
        let stem = last.trim_end_matches(".rs");
        if stem != "mod" && stem != "lib" {
            parts.push(stem.to_string());
        }
    }
    parts
}

/// The graph node of a module path, or None for the crate root.
fn node_of(path: &[String], modules: &BTreeSet<String>) -> Option<String> {
    let top = path.first()?;
    if SPLIT.contains(&top.as_str()) {
        if let Some(sub) = path.get(1) {
            let n = format!("{top}::{sub}");
            if modules.contains(&n) {
                return Some(n);
            }
        }
    }
    Some(top.clone())
}

/// The text without `//` comments (line and doc) and `/* */` blocks.
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("/*") {
        out.push_str(&rest[..i]);
        rest = match rest[i..].find("*/") {
            Some(j) => &rest[i + j + 2..],
            None => "",
        };
    }
    out.push_str(rest);
    out.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The text without its `#[cfg(test)]` items (an inline `mod tests { .. }`, a function,
/// a `use`), and the names of the test-only submodules it declares (`#[cfg(test)] mod x;`).
fn strip_test_code(text: &str) -> (String, Vec<String>) {
    let mut out = String::with_capacity(text.len());
    let mut test_mods = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..i]);
        let after = &rest[i + "#[cfg(test)]".len()..];
        // The item ends at its first `;` at depth 0, or at the brace closing its body.
        let (mut depth, mut end) = (0usize, after.len());
        for (k, c) in after.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        end = k + 1;
                        break;
                    }
                }
                ';' if depth == 0 => {
                    end = k + 1;
                    break;
                }
                _ => {}
            }
        }
        let item = after[..end].trim();
        if let Some(name) = item
            .trim_start_matches("pub(crate) ")
            .strip_prefix("mod ")
            .and_then(|r| r.strip_suffix(';'))
        {
            test_mods.push(name.trim().to_string());
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    (out, test_mods)
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The paths that follow `prefix::` in `text`, each as its segments; a brace group
/// `prefix::{a, b::c}` gives [a] and [b, c] (one level of braces, enough for the
/// first segments the graph needs).
fn paths_after(text: &str, prefix: &str) -> Vec<Vec<String>> {
    let pat = format!("{prefix}::");
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(k) = text[from..].find(&pat) {
        let at = from + k;
        from = at + pat.len();
        if text[..at]
            .chars()
            .next_back()
            .is_some_and(|c| is_ident(c) || c == ':')
        {
            continue; // `my_crate::`, `xsuper::` or `a::name::`
        }
        let tail = &text[from..];
        if let Some(group) = tail.strip_prefix('{') {
            // Split at the group's own commas (depth 0), up to its closing brace.
            let (mut depth, mut start) = (0usize, 0usize);
            for (i, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        out.extend(
                            Some(segments(group[start..i].trim())).filter(|v| !v.is_empty()),
                        );
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        out.extend(
                            Some(segments(group[start..i].trim())).filter(|v| !v.is_empty()),
                        );
                        start = i + 1;
                    }
                    _ => {}
                }
            }
        } else {
            out.push(segments(tail));
        }
    }
    out
}

/// `a::b::c ...` -> [a, b, c] (identifiers joined by `::`).
fn segments(s: &str) -> Vec<String> {
    let mut segs = Vec::new();
    let mut rest = s;
    loop {
        let n = rest.find(|c: char| !is_ident(c)).unwrap_or(rest.len());
        if n == 0 {
            break;
        }
        segs.push(rest[..n].to_string());
        match rest[n..].strip_prefix("::") {
            Some(r) => rest = r,
            None => break,
        }
    }
    segs
}

/// Names the crate root re-exports (`pub use error::{Error, Result};`) -> their module.
fn root_reexports(lib: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for line in strip_comments(lib).lines() {
        let Some(rest) = line.trim().strip_prefix("pub use ") else {
            continue;
        };
        let rest = rest.trim_end_matches(';');
        let Some((module, names)) = rest.split_once("::") else {
            continue;
        };
        for n in names.trim_matches(|c| c == '{' || c == '}').split(',') {
            let n = n.trim();
            if !n.is_empty() {
                out.insert(n.to_string(), module.to_string());
            }
        }
    }
    out
}

/// The module graph of the library in `src`.
fn library_graph(src: &Path) -> Graph {
    let mut files = Vec::new();
    rs_files(src, &mut files);
    let files: Vec<(Vec<String>, PathBuf)> = files
        .into_iter()
        .filter_map(|p| {
            let rel = p.strip_prefix(src).ok()?.to_path_buf();
            let first = rel.iter().next()?.to_string_lossy().into_owned();
            (first != "main.rs" && first != "cli").then(|| (module_path(&rel), p))
        })
        .collect();
    // Every module path that exists, as "a" and "a::b".
    let mut modules = BTreeSet::new();
    for (path, _) in &files {
        if let Some(top) = path.first() {
            modules.insert(top.clone());
            if let Some(sub) = path.get(1) {
                modules.insert(format!("{top}::{sub}"));
            }
        }
    }
    // Test-only modules (`#[cfg(test)] mod tests;` and the files below them) are left out:
    // a test may load an aircraft in `model` without the library depending on it.
    let mut test_only: Vec<Vec<String>> = Vec::new();
    for (path, file) in &files {
        let text = strip_comments(&std::fs::read_to_string(file).expect("source file"));
        for name in strip_test_code(&text).1 {
            let mut child = path.clone();
            child.push(name);
            test_only.push(child);
        }
    }
    let lib = std::fs::read_to_string(src.join("lib.rs")).expect("src/lib.rs");
    let reexports = root_reexports(&lib);
    let mut graph = Graph::new();
    for (path, file) in &files {
        if test_only.iter().any(|t| path.starts_with(t)) {
            continue;
        }
        let Some(me) = node_of(path, &modules) else {
            continue;
        };
        let text = strip_comments(&std::fs::read_to_string(file).expect("source file"));
        let text = strip_test_code(&text).0;
        let mut targets: Vec<Vec<String>> = paths_after(&text, "crate");
        // `super::x` from a file's module: the parent of its path (a `mod.rs` file's
        // module is its folder; a `#[cfg(test)] mod tests { use super::* }` inside a
        // file names the file's own module, which is the same node or its parent).
        for mut segs in paths_after(&text, "super") {
            let mut base = path.clone();
            base.pop();
            while segs.first().is_some_and(|s| s == "super") {
                segs.remove(0);
                base.pop();
            }
            base.extend(segs);
            targets.push(base);
        }
        // A split module's own file naming its submodules (`pub use critical::Jump;`,
        // `solve::find_all(..)`): the paths relative to it.
        if path.len() == 1 && SPLIT.contains(&path[0].as_str()) {
            let top = &path[0];
            for m in modules.iter() {
                if let Some(sub) = m.strip_prefix(&format!("{top}::")) {
                    if !paths_after(&text, sub).is_empty() {
                        targets.push(vec![top.clone(), sub.to_string()]);
                    }
                }
            }
        }
        let entry = graph.entry(me.clone()).or_default();
        for mut t in targets {
            let Some(first) = t.first() else { continue };
            if !modules.contains(first) {
                match reexports.get(first) {
                    Some(m) => t = vec![m.clone()],
                    None => continue, // an item of the crate root itself
                }
            }
            if let Some(n) = node_of(&t, &modules) {
                // `pss` and `pss::solve` are one family: a submodule naming its parent's
                // re-exports (`super::Pss`) is not an edge to itself.
                let known = KNOWN.contains(&(me.as_str(), n.as_str()));
                if n != me && !me.starts_with(&format!("{n}::")) && !known {
                    entry.insert(n);
                }
            }
        }
    }
    graph
}

/// A cycle of the graph as its nodes (first = last), if there is one.
fn find_cycle(g: &Graph) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        g: &Graph,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            match state.get(m.as_str()).copied().unwrap_or(0) {
                1 => {
                    let i = stack.iter().position(|x| x == m).unwrap_or(0);
                    let mut cycle = stack[i..].to_vec();
                    cycle.push(m.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(m, g, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in g.keys() {
        if state.get(n.as_str()).copied().unwrap_or(0) == 0 {
            let mut stack = Vec::new();
            if let Some(c) = visit(n, g, &mut state, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

/// The groups of modules that reach each other (the strongly connected components with
/// more than one node), for the failure message.
fn tangles(g: &Graph) -> Vec<Vec<String>> {
    let reach = |from: &str| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.to_string()];
        while let Some(n) = todo.pop() {
            for m in g.get(&n).into_iter().flatten() {
                if seen.insert(m.clone()) {
                    todo.push(m.clone());
                }
            }
        }
        seen
    };
    let all: BTreeMap<&String, BTreeSet<String>> = g.keys().map(|n| (n, reach(n))).collect();
    let mut out: Vec<Vec<String>> = Vec::new();
    for (n, r) in &all {
        if !r.contains(*n) || out.iter().any(|c| c.contains(n)) {
            continue;
        }
        let group: Vec<String> = r
            .iter()
            .filter(|m| all.get(m).is_some_and(|rm| rm.contains(*n)))
            .cloned()
            .collect();
        out.push(group);
    }
    out
}

#[test]
fn the_library_modules_have_no_import_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let g = library_graph(&src);
    // The graph is read at all: the known edges are there.
    for (a, b) in [
        ("report", "branch"),
        ("branch::critical", "pss"),
        ("aircraft::principal", "aircraft::coef"),
        ("cases", "branch"),
    ] {
        assert!(
            g.get(a).is_some_and(|s| s.contains(b)),
            "edge {a} -> {b} not found; graph: {g:#?}"
        );
    }
    if let Some(c) = find_cycle(&g) {
        panic!(
            "import cycle between modules: {} (all modules that reach each other: {:?})",
            c.join(" -> "),
            tangles(&g)
        );
    }
}

#[test]
fn the_cycle_finder_finds_a_cycle_and_the_reader_sees_super_and_braces() {
    let mut g = Graph::new();
    for (a, b) in [("a", "b"), ("b", "c"), ("c", "d"), ("d", "b"), ("a", "d")] {
        g.entry(a.into()).or_default().insert(b.into());
    }
    assert_eq!(
        find_cycle(&g).map(|c| c.join(" -> ")),
        Some("b -> c -> d -> b".to_string())
    );
    g.get_mut("d").unwrap().clear();
    assert_eq!(find_cycle(&g), None);

    let text = strip_comments(
        "use crate::{model::{A, B}, pss};\n// crate::report::X\nuse super::convert::Coef;\n\
         let x = crate::branch::sweep(); /* crate::wasm */ my_crate::x::y;",
    );
    let names = |v: &[&[&str]]| -> Vec<Vec<String>> {
        v.iter()
            .map(|p| p.iter().map(|x| x.to_string()).collect())
            .collect()
    };
    assert_eq!(
        paths_after(&text, "crate"),
        names(&[&["model"], &["pss"], &["branch", "sweep"]])
    );
    assert_eq!(paths_after(&text, "super"), names(&[&["convert", "Coef"]]));
}
