//! The library's layers import one way (issue 24): each top-level module of
//! `src/` may name (`crate::X`) only modules of a lower layer, or of its own
//! layer without a cycle. The layers, lowest first:
//!
//! 0. leaves — `fmt`, `roots`, `stats`, `files`, `isolate`;
//! 1. the paper's two phases — `impact` (eqs. 1–3), `balance` (eqs. 4–5);
//! 2. `model` (the two joined);
//! 3. `window` (landing windows, Fig. 4);
//! 4. `body` (segment bodies);
//! 5. `flight` (take-off to touchdown);
//! 6. `problem` (reading problem files);
//! 7. `plan` (the planners);
//! 8. batch computation — `report`, `compare`, `reproduce`;
//! 9. rendering — `plot`, `charts`, `output`, `html`.
//!
//! The command line (`src/main.rs`, `src/cli/`) is above them all and uses
//! the library only through `landing::`. Imports are read from the source
//! text (code, not comments; a file's `#[cfg(test)] mod tests` excluded).
//! Only imports between top-level modules are checked: a cycle between two
//! files of one module (`plan/linear.rs` ↔ `plan/sampling.rs`) is not seen.
//!
//! [`KNOWN`] lists the imports against this order that the code still has
//! today: the redesign of issue 24 removes them one by one, and the test
//! fails both on an import against the order that is not listed and on a
//! listed one that is gone (so the list only shrinks).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Layer of each top-level module.
const LAYERS: &[(&str, usize)] = &[
    ("fmt", 0),
    ("roots", 0),
    ("stats", 0),
    ("files", 0),
    ("isolate", 0),
    ("impact", 1),
    ("balance", 1),
    ("model", 2),
    ("window", 3),
    ("body", 4),
    ("flight", 5),
    ("problem", 6),
    ("plan", 7),
    ("report", 8),
    ("compare", 8),
    ("reproduce", 8),
    ("plot", 9),
    ("charts", 9),
    ("output", 9),
    ("html", 9),
];

/// Imports against the layer order that the code still has (issue 24's
/// read: `problem` at the bottom as well as the top, rendering mixed into
/// batch computation and physics, three cycles).
const KNOWN: &[(&str, &str)] = &[
    ("files", "problem"),
    ("isolate", "plan"),
    ("isolate", "window"),
    ("model", "problem"),
    ("window", "problem"),
    ("body", "problem"),
    ("body", "plot"),
    ("flight", "problem"),
    ("compare", "charts"),
    ("compare", "output"),
    ("compare", "plot"),
    ("report", "html"),
    ("reproduce", "charts"),
    ("reproduce", "output"),
    ("reproduce", "plot"),
];

/// `src` without comments (line, block and doc comments; string literals
/// kept as they are: a `//` inside one is rare and only hides an import
/// from this check) and without a trailing `#[cfg(test)] mod tests`.
fn code_of(src: &str) -> String {
    let src = match src.find("#[cfg(test)]\nmod tests") {
        Some(i) => &src[..i],
        None => src,
    };
    let mut out = String::with_capacity(src.len());
    let mut rest = src;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("//") {
            rest = after.find('\n').map_or("", |i| &after[i..]);
        } else if let Some(after) = rest.strip_prefix("/*") {
            rest = after.find("*/").map_or("", |i| &after[i + 2..]);
        } else if rest.starts_with("'\"'") {
            // A char literal of a quote, not a string's start.
            out.push_str("' '");
            rest = &rest[3..];
        } else if let Some(after) = rest.strip_prefix("'\\") {
            // An escaped char literal ('\'', '\\', '\n', '\u{…}').
            out.push_str("' '");
            rest = after
                .get(1..)
                .and_then(|a| a.find('\'').map(|i| &a[i + 1..]))
                .unwrap_or("");
        } else if rest.starts_with('"') {
            // Skip a string literal whole (escapes included).
            let bytes = rest.as_bytes();
            let mut i = 1;
            while i < bytes.len() && bytes[i] != b'"' {
                i += if bytes[i] == b'\\' { 2 } else { 1 };
            }
            out.push_str("\"\"");
            rest = rest.get(i + 1..).unwrap_or("");
        } else {
            let c = rest.chars().next().expect("not empty");
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// The top-level modules named by `code`: every `crate::X`, and every
/// name directly inside `use crate::{…}`.
fn named_modules(code: &str) -> BTreeSet<String> {
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = BTreeSet::new();
    for (i, _) in code.match_indices("crate::") {
        let after = &code[i + "crate::".len()..];
        if let Some(group) = after.strip_prefix('{') {
            // Names at the group's top level: after `{` or a `,` at depth 0.
            let mut depth = 0usize;
            let mut start = true;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => start = true,
                    c if c.is_whitespace() => {}
                    _ if start && depth == 0 => {
                        out.insert(ident(&group[j..]));
                        start = false;
                    }
                    _ => {}
                }
            }
        } else {
            out.insert(ident(after));
        }
    }
    out.retain(|m| !m.is_empty());
    out
}

/// Every library source file under `dir`, with its top-level module.
fn sources(dir: &Path, top: Option<&str>, out: &mut Vec<(String, std::path::PathBuf)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("src is readable")
        .map(|e| e.expect("entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("UTF-8 names")
            .to_string();
        if path.is_dir() {
            let top = top.map_or(name.clone(), String::from);
            if top != "cli" {
                sources(&path, Some(&top), out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            match top {
                Some(t) => out.push((t.to_string(), path)),
                None if name != "lib" && name != "main" => out.push((name, path)),
                None => {}
            }
        }
    }
}

/// The import graph between top-level modules: `module → modules it names`.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    sources(Path::new("src"), None, &mut files);
    assert!(files.len() > 40, "read {} files", files.len());
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (top, path) in files {
        let text = std::fs::read_to_string(&path).expect("source");
        let named = named_modules(&code_of(&text));
        let entry = g.entry(top.clone()).or_default();
        entry.extend(named.into_iter().filter(|m| *m != top));
    }
    g
}

fn layer(m: &str) -> Option<usize> {
    LAYERS.iter().find(|(n, _)| *n == m).map(|(_, l)| *l)
}

/// Every module has a layer; every import goes down, or sideways without a
/// cycle, or is a listed one; every listed one is still there.
#[test]
fn the_library_imports_downward() {
    let g = graph();
    // Names that are not modules (`crate::Problem`, a re-export at the
    // root) are items of lib.rs: the layer of the module they come from.
    let reexports = [("Problem", "problem"), ("BalanceRule", "balance")];
    let resolve = |m: &str| -> String {
        reexports
            .iter()
            .find(|(n, _)| *n == m)
            .map_or(m.to_string(), |(_, to)| to.to_string())
    };
    for m in g.keys() {
        assert!(
            layer(m).is_some(),
            "module `{m}` has no layer: add it to LAYERS"
        );
    }
    let mut found = BTreeSet::new();
    let mut wrong = Vec::new();
    for (from, tos) in &g {
        for to in tos.iter().map(|t| resolve(t)) {
            if to == *from {
                continue;
            }
            let (lf, lt) = (layer(from), layer(&to));
            let Some(lt) = lt else {
                wrong.push(format!(
                    "{from} names crate::{to}, which is no module with a layer"
                ));
                continue;
            };
            let lf = lf.expect("checked above");
            let known = KNOWN.contains(&(from.as_str(), to.as_str()));
            if known {
                found.insert((from.clone(), to.clone()));
            } else if lt > lf {
                wrong.push(format!("{from} (layer {lf}) imports {to} (layer {lt})"));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports against the layer order:\n{}",
        wrong.join("\n")
    );
    let gone: Vec<_> = KNOWN
        .iter()
        .filter(|(a, b)| !found.contains(&(a.to_string(), b.to_string())))
        .collect();
    assert!(
        gone.is_empty(),
        "listed imports that are gone (remove them from KNOWN): {gone:?}"
    );

    // No cycle among same-layer imports that are not listed.
    let same: Vec<(String, String)> = g
        .iter()
        .flat_map(|(a, tos)| tos.iter().map(move |b| (a.clone(), resolve(b))))
        .filter(|(a, b)| layer(a) == layer(b) && a != b)
        .filter(|(a, b)| !KNOWN.contains(&(a.as_str(), b.as_str())))
        .collect();
    for (a, b) in &same {
        let back = same.iter().any(|(x, y)| x == b && y == a);
        assert!(!back, "a cycle within layer {:?}: {a} ↔ {b}", layer(a));
    }
}

/// The reader of imports on a made-up source: comments, strings and the
/// test module are not imports; a group's top-level names are.
#[test]
fn imports_are_read_from_code_only() {
    let src = "use crate::{fmt::num, window::{self, Interval}, roots};\n\
               // crate::html in a comment\n\
               fn q(c: char) -> bool { c == '\"' || c == '\\'' }\n\
               /// [`crate::plan`] in a doc comment\n\
               fn f() { let s = \"crate::output\"; crate::model::Touchdown::new(); }\n\
               #[cfg(test)]\nmod tests { use crate::report; }\n";
    let named = named_modules(&code_of(src));
    let expected: BTreeSet<String> = ["fmt", "window", "roots", "model"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(named, expected);
}
