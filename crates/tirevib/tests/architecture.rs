//! The module rules of ARCHITECTURE.md, checked on the sources: models never import each other
//! or the aggregation layer (`tyre`, `output`, `error`), the leaves import nothing, and the
//! graph of `crate::<module>` references between top-level modules has no cycle. Test code
//! (`#[cfg(test)]` items and `tests` files) may use anything and is skipped.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const MODELS: [&str; 4] = ["ring", "shell", "belt", "rolling"];
const LEAVES: [&str; 4] = ["input", "labels", "grid", "progress"];
const AGGREGATION: [&str; 3] = ["tyre", "output", "error"];

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            if p.file_name().unwrap() != "tests" {
                sources(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") && p.file_stem().unwrap() != "tests" {
            out.push(p);
        }
    }
}

/// The text without comments and without `#[cfg(test)]` items (brace-matched).
fn production_code(text: &str) -> String {
    let no_comments: String = text
        .lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n");
    let mut out = String::new();
    let mut rest = no_comments.as_str();
    while let Some(i) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..i]);
        let item = &rest[i..];
        // The item ends at `;` before any `{`, or at the brace matching its first `{`.
        let open = item.find('{');
        let semi = item.find(';');
        let end = match (open, semi) {
            (Some(o), Some(s)) if s < o => s + 1,
            (Some(o), _) => {
                let mut depth = 0usize;
                let mut end = item.len();
                for (k, c) in item[o..].char_indices() {
                    match c {
                        '{' => depth += 1,
                        '}' => {
                            depth -= 1;
                            if depth == 0 {
                                end = o + k + 1;
                                break;
                            }
                        }
                        _ => {}
                    }
                }
                end
            }
            (None, Some(s)) => s + 1,
            (None, None) => item.len(),
        };
        rest = &item[end..];
    }
    out.push_str(rest);
    out
}

/// Top-level modules referenced as `crate::m` or inside `crate::{a, b::c}`.
fn references(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let close = group.find('}').unwrap_or(group.len());
            for part in group[..close].split(',') {
                let name: String = part
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        } else {
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            if !name.is_empty() {
                out.insert(name);
            }
        }
    }
    out
}

/// Edges module → referenced top-level modules (crate-root items such as `Error`/`Result`
/// belong to `error`, macros of `input` to `input`).
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .into_owned();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "main" {
            continue;
        }
        let code = production_code(&std::fs::read_to_string(&f).unwrap());
        let entry = g.entry(module.clone()).or_default();
        for r in references(&code) {
            let r = match r.as_str() {
                "Error" | "Result" => "error".to_string(),
                _ => r,
            };
            if r != module {
                entry.insert(r);
            }
        }
    }
    g
}

#[test]
fn models_import_only_leaves_and_numerics() {
    let g = graph();
    for m in MODELS {
        let deps = &g[m];
        for d in deps {
            assert!(
                LEAVES.contains(&d.as_str()) || d == "numerics",
                "model `{m}` imports `crate::{d}`; models may use only {LEAVES:?} and numerics"
            );
        }
        assert!(!deps
            .iter()
            .any(|d| MODELS.contains(&d.as_str()) || AGGREGATION.contains(&d.as_str())));
    }
    for d in &g["numerics"] {
        assert!(LEAVES.contains(&d.as_str()), "numerics imports crate::{d}");
    }
}

#[test]
fn leaves_import_nothing() {
    let g = graph();
    for l in LEAVES {
        let deps: Vec<&String> = g[l].iter().filter(|d| *d != "input").collect();
        assert!(deps.is_empty(), "leaf `{l}` imports {deps:?}");
    }
    assert!(g["input"].is_empty(), "input imports {:?}", g["input"]);
}

#[test]
fn module_graph_has_no_cycle() {
    let g = graph();
    // Depth-first search with colours; report the first cycle found.
    fn visit<'a>(
        g: &'a BTreeMap<String, BTreeSet<String>>,
        m: &'a str,
        state: &mut BTreeMap<&'a str, u8>,
        path: &mut Vec<&'a str>,
    ) {
        match state.get(m) {
            Some(2) => return,
            Some(1) => {
                let start = path.iter().position(|x| *x == m).unwrap();
                panic!("import cycle: {} -> {m}", path[start..].join(" -> "));
            }
            _ => {}
        }
        state.insert(m, 1);
        path.push(m);
        if let Some(ds) = g.get(m) {
            for d in ds {
                if g.contains_key(d) {
                    visit(g, d, state, path);
                }
            }
        }
        path.pop();
        state.insert(m, 2);
    }
    let mut state = BTreeMap::new();
    for m in g.keys() {
        visit(&g, m, &mut state, &mut Vec::new());
    }
}

#[test]
fn the_checker_sees_imports_and_skips_test_code() {
    let code = production_code(
        "use crate::{input::InputError, numerics};\n// crate::tyre in a comment\n\
         fn f() { crate::labels::Direction::Forward; }\n\
         #[cfg(test)]\nmod tests {\n    use crate::tyre;\n    fn g() { if true { crate::output::emit(); } }\n}\n\
         #[cfg(test)]\npub(crate) fn input_i() -> u8 { crate::error::x() }\nfn h() {}\n",
    );
    let r = references(&code);
    assert_eq!(r.into_iter().collect::<Vec<_>>(), ["input", "labels", "numerics"]);
}

/// The integration tests of the library and of the command line are one binary per crate
/// (`tests/main.rs`, `autotests = false`): a test file that main.rs does not declare would
/// never be compiled or run, so every `tests/*.rs` must be a `mod` of it.
#[test]
fn every_integration_test_file_is_a_module_of_main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for krate in ["tirevib", "tirevib-cli"] {
        let dir = root.join(krate).join("tests");
        let main = std::fs::read_to_string(dir.join("main.rs")).unwrap();
        let declared: BTreeSet<String> = main
            .lines()
            .filter_map(|l| l.trim().strip_prefix("mod ")?.strip_suffix(';').map(str::to_string))
            .collect();
        let files: BTreeSet<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "rs"))
            .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
            .filter(|s| s != "main")
            .collect();
        assert_eq!(
            files, declared,
            "{krate}/tests: the .rs files and the `mod` lines of main.rs differ"
        );
    }
}
