//! Data-driven flattening tests.
//!
//! `tests/flatten/ok/*.mo` flatten without errors and are balanced; their flat text is
//! compared with a reviewed snapshot (`tests/snapshots/`). `tests/flatten/bad/*.mo` start
//! with `// expect: CODE LINE:COL` and must fail with that code at that location.

use std::path::{Path, PathBuf};

use oleo::driver::{flatten_request, ModelRequest};
use oleo::flatten::check_balance;

fn corpus(dir: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/flatten")
        .join(dir);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", root.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mo"))
        .collect();
    files.sort();
    files
}

fn request(path: &Path) -> ModelRequest {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let mut libs = Vec::new();
    for line in text.lines().take(5) {
        if let Some(l) = line.trim().strip_prefix("// lib:") {
            libs.push(path.parent().unwrap().parent().unwrap().join(l.trim()));
        }
    }
    ModelRequest {
        file: path.to_path_buf(),
        libs,
        ignore_env: true,
        ..Default::default()
    }
}

#[test]
fn valid_models_flatten_to_their_snapshots() {
    let files = corpus("ok");
    assert!(files.len() >= 10, "corpus too small");
    for path in files {
        let (lib, flat) = flatten_request(&request(&path));
        let flat = match flat {
            Ok(f) => f,
            Err(errs) => {
                let msgs: Vec<String> = errs.iter().map(|e| e.render_plain(&lib.sources)).collect();
                panic!("{} failed to flatten:\n{}", path.display(), msgs.join("\n"));
            }
        };
        if let Err(errs) = check_balance(&flat) {
            let msgs: Vec<String> = errs.iter().map(|e| e.render_plain(&lib.sources)).collect();
            panic!(
                "{} is not balanced:\n{}\n{flat}",
                path.display(),
                msgs.join("\n")
            );
        }
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        insta::assert_snapshot!(name, flat.to_string());
    }
}

#[test]
fn broken_models_report_the_expected_code_and_location() {
    let files = corpus("bad");
    assert!(files.len() >= 20, "corpus too small");
    let mut failures = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let header = text.lines().next().unwrap_or("");
        let spec = header
            .strip_prefix("// expect:")
            .unwrap_or_else(|| panic!("{}: no `// expect:` header", path.display()));
        let mut it = spec.split_whitespace();
        let code = it.next().unwrap().to_string();
        let loc = it.next().unwrap().to_string();
        let (lib, flat) = flatten_request(&request(&path));
        let errs = match flat {
            Err(e) => e,
            Ok(f) => match check_balance(&f) {
                Err(e) => e,
                Ok(_) => {
                    failures.push(format!(
                        "{}: no error, expected {code} at {loc}",
                        path.display()
                    ));
                    continue;
                }
            },
        };
        let want = format!("{}:{loc}", path.display());
        let hit = errs.iter().any(|e| {
            e.code.as_str() == code && e.span.map(|s| lib.sources.location(s)) == Some(want.clone())
        });
        if !hit {
            let got: Vec<String> = errs
                .iter()
                .map(|e| {
                    format!(
                        "{} at {}: {}",
                        e.code,
                        e.span.map(|s| lib.sources.location(s)).unwrap_or_default(),
                        e.message
                    )
                })
                .collect();
            failures.push(format!(
                "{}: expected {code} at {loc}, got:\n    {}",
                path.display(),
                got.join("\n    ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// `Variable::spans` points at the text that set each attribute: the innermost modifier
/// that won, or the `--param` override, not the declaration.
#[test]
fn attribute_spans_point_at_the_text_that_set_them() {
    let dir = std::env::temp_dir().join(format!("oleo-attr-spans-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("Spans.mo");
    let text = "package Spans\n  model Part\n    parameter Real J(min = 0) = 1;\n    Real x(start = 2, fixed = true);\n  equation\n    der(x) = -x/J;\n  end Part;\n  model Top\n    Part p(J = 3, x(start = 5));\n  end Top;\nend Spans;\n";
    std::fs::write(&path, text).unwrap();
    let req = ModelRequest {
        file: path.clone(),
        model: Some("Spans.Top".into()),
        params: vec!["p.J=4".into()],
        ignore_env: true,
        ..Default::default()
    };
    let (lib, flat) = flatten_request(&req);
    let flat = flat.expect("flattens");
    let var = |n: &str| &flat.variables[flat.var_id(n).expect(n)];
    let snip =
        |s: Option<oleo::diagnostics::Span>| lib.sources.snippet(s.expect("a span")).to_string();
    let at = |s: Option<oleo::diagnostics::Span>| lib.sources.location(s.expect("a span"));
    assert_eq!(snip(var("p.J").spans.binding), "4");
    assert!(
        at(var("p.J").spans.binding).contains("--param"),
        "{}",
        at(var("p.J").spans.binding)
    );
    assert_eq!(snip(var("p.J").spans.min), "0");
    assert_eq!(snip(var("p.x").spans.start), "5");
    assert!(
        at(var("p.x").spans.start).ends_with("Spans.mo:9:29"),
        "{}",
        at(var("p.x").spans.start)
    );
    assert_eq!(snip(var("p.x").spans.fixed), "true");
    let _ = std::fs::remove_dir_all(&dir);
}
