//! The robustness corpus `tests/bad/`: broken or ill-posed models and misuses of the
//! command line, each run through the built `oleo` binary.
//!
//! Every case is a file whose first lines are `// key: value` headers (format in
//! `tests/bad/README.md`):
//!
//! - `oleo:` the command line after `oleo` (required); `$FILE` is the case's model, `$OUT`
//!   a fresh scratch folder, `$DIR` the `tests/bad` folder;
//! - `exit:` 1 (user error) or 2 (numerical failure);
//! - `code:` the code of the *first* diagnostic on stderr (`E102`), or `none` (clap's own
//!   argument errors, which carry no oleo code);
//! - `at:` `LINE:COL` in `$FILE`, another literal location (`--param k:1:1`), or `none`;
//! - `message:` a text stderr must contain (repeatable);
//! - `csv:` and `csv-last:` the CSV a failed simulation keeps and the time of its last row;
//! - `generate:` a generator (below) that writes `$FILE` at run time, for inputs too big or
//!   too strange to commit (deep nesting, MB-size files, binary and empty files);
//! - `body:` in a `.case` file, the name under `$OUT` for the text after the `// ---` line;
//! - `warning:` `CODE [AT]` a warning stderr must show (repeatable), with `AT` a location
//!   inside that warning's report as for `at:`; `no-warning:` a code stderr must not show.
//!   A case whose point is a warning has `exit: 0` and `code: none`.
//!
//! For every case: the exit code, the first code, the location and the messages must be
//! as stated; stderr never shows a panic (`panicked`, `RUST_BACKTRACE`, oleo's own
//! "internal error" fallback); the process ends within a time limit.
//!
//! The reference is the corpus itself: each header was written from the language rules
//! and the error table (`docs/errors.md`), not from oleo's output.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A case taking longer than this is a failure (a hang or a runaway solver).
const TIME_LIMIT: Duration = Duration::from_secs(90);

#[derive(Debug, Default)]
struct Case {
    path: PathBuf,
    command: String,
    exit: i32,
    code: String,
    at: String,
    messages: Vec<String>,
    csv: Option<String>,
    csv_last: Option<f64>,
    generate: Option<String>,
    body_name: Option<String>,
    body: Option<String>,
    warnings: Vec<(String, Option<String>)>,
    no_warnings: Vec<String>,
}

fn bad_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad")
}

fn cases() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(bad_dir())
        .expect("tests/bad exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mo" || x == "case"))
        .collect();
    files.sort();
    files
}

fn parse_case(path: &Path) -> Result<Case, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("unreadable: {e}"))?;
    let mut case = Case {
        path: path.to_path_buf(),
        exit: -1,
        ..Case::default()
    };
    let mut lines = text.lines();
    let mut seen = BTreeMap::new();
    for line in lines.by_ref() {
        let Some(rest) = line.strip_prefix("// ") else {
            break;
        };
        if rest.trim() == "---" {
            break;
        }
        let Some((key, value)) = rest.split_once(':') else {
            break;
        };
        let value = value.trim().to_string();
        *seen.entry(key.to_string()).or_insert(0) += 1;
        match key {
            "oleo" => case.command = value,
            "exit" => case.exit = value.parse().map_err(|_| format!("bad exit `{value}`"))?,
            "code" => case.code = value,
            "at" => case.at = value,
            "message" => case.messages.push(value),
            "csv" => case.csv = Some(value),
            "csv-last" => {
                case.csv_last = Some(
                    value
                        .parse()
                        .map_err(|_| format!("bad csv-last `{value}`"))?,
                )
            }
            "generate" => case.generate = Some(value),
            "body" => case.body_name = Some(value),
            "warning" => {
                let (code, at) = match value.split_once(' ') {
                    Some((c, a)) => (c.to_string(), Some(a.trim().to_string())),
                    None => (value.clone(), None),
                };
                case.warnings.push((code, at));
            }
            "no-warning" => case.no_warnings.push(value),
            _ => {} // a plain comment line
        }
    }
    if case.body_name.is_some() {
        let body: Vec<&str> = text
            .lines()
            .skip_while(|l| l.trim() != "// ---")
            .skip(1)
            .collect();
        case.body = Some(body.join("\n") + "\n");
    }
    if case.command.is_empty() || case.code.is_empty() || case.at.is_empty() {
        return Err("needs `oleo:`, `code:` and `at:` headers".into());
    }
    let warning_case = case.exit == 0 && case.code == "none" && !case.warnings.is_empty();
    if !(case.exit == 1 || case.exit == 2 || warning_case) {
        return Err(format!(
            "`exit:` must be 1 or 2 (a failure), or 0 with `code: none` and a `warning:`, got {}",
            case.exit
        ));
    }
    if let Some((k, _)) = seen.iter().find(|(k, &n)| {
        n > 1 && !matches!(k.as_str(), "message" | "what" | "warning" | "no-warning")
    }) {
        return Err(format!("the header key `{k}` is repeated"));
    }
    Ok(case)
}

/// SplitMix64, for reproducible generated inputs.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// The generated inputs. Each states where its error is, so the header's `at:` can be
/// written by hand from the generator's description.
fn generate(spec: &str) -> Result<Vec<u8>, String> {
    let mut it = spec.split_whitespace();
    let kind = it.next().unwrap_or("");
    let n: usize = it.next().and_then(|s| s.parse().ok()).unwrap_or(0);
    let text = match kind {
        "empty" => String::new(),
        "whitespace" => " \n\t\n".repeat(n.max(1)),
        // n random bytes (not UTF-8 with overwhelming probability; a 0xff makes it sure).
        "binary" => {
            let mut rng = Rng(0x0bad_5eed);
            let mut bytes: Vec<u8> = (0..n).map(|_| (rng.next() & 0xff) as u8).collect();
            if let Some(b) = bytes.get_mut(0) {
                *b = 0xff;
            }
            return Ok(bytes);
        }
        // Valid UTF-8 with NUL bytes inside a model (line 3, column 8).
        "nul" => "model M\n  Real x;\n  Real \0y;\nequation\n  x = 1;\nend M;\n".into(),
        // `x = ((((...(1)...))));` with n parentheses, on line 4.
        "deep-parens" => format!(
            "model M\n  Real x;\nequation\n  x = {}1{};\nend M;\n",
            "(".repeat(n),
            ")".repeat(n)
        ),
        // `x = -(-(-( ... )))` style nesting of unary minus and calls: sin(sin(...)).
        "deep-calls" => format!(
            "model M\n  Real x;\nequation\n  x = {}1{};\nend M;\n",
            "sin(".repeat(n),
            ")".repeat(n)
        ),
        // n nested `if` expressions.
        "deep-if" => format!(
            "model M\n  Real x;\nequation\n  x = {}0;\nend M;\n",
            "if time > 1 then 1 else ".repeat(n)
        ),
        // n nested packages around the model.
        "deep-packages" => {
            let mut s = String::new();
            for i in 0..n {
                s.push_str(&format!("package P{i}\n"));
            }
            s.push_str("model M\n  Real x;\nequation\n  x = 1;\nend M;\n");
            for i in (0..n).rev() {
                s.push_str(&format!("end P{i};\n"));
            }
            s
        }
        // `x = 1 + 1 + ... + 1` (n terms) on line 4, then `+ zz;` on line 5: E102 at 5:5.
        "long-sum" => format!(
            "model M\n  Real x;\nequation\n  x = {}\n  + zz;\nend M;\n",
            vec!["1"; n.max(1)].join(" + ")
        ),
        // n variables with n equations (lines 2..n+1 and n+3..2n+2), then a use of the
        // undeclared `zz` on line 2n+3, column 9.
        "many-equations" => {
            let mut s = String::from("model M\n");
            for i in 0..n {
                s.push_str(&format!("  Real x{i};\n"));
            }
            s.push_str("equation\n");
            for i in 0..n {
                s.push_str(&format!("  x{i} = {i}.5 * time;\n"));
            }
            s.push_str("  x0 = zz;\nend M;\n");
            s
        }
        // n lines of comment (a large file), then a model missing a semicolon: the
        // `equation` keyword on line n+3, column 1, is unexpected.
        "big-comment" => {
            let mut s = String::new();
            for i in 0..n {
                s.push_str(&format!(
                    "// line {i}: padding padding padding padding padding\n"
                ));
            }
            s.push_str("model M\n  Real x\nequation\n  x = 1;\nend M;\n");
            s
        }
        // One line of n characters in a description string, then an unknown class on
        // line 2, column 3.
        "long-line" => format!("model M \"{}\"\n  Nosuch x;\nend M;\n", "a".repeat(n)),
        other => return Err(format!("unknown generator `{other}`")),
    };
    Ok(text.into_bytes())
}

fn scratch_root() -> PathBuf {
    let d = std::env::temp_dir().join(format!("oleo-bad-corpus-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

/// Split a command line on spaces, with single quotes for arguments containing spaces.
fn split_args(cmd: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut any = false;
    for c in cmd.chars() {
        match c {
            '\'' => {
                quoted = !quoted;
                any = true;
            }
            ' ' if !quoted => {
                if any {
                    out.push(std::mem::take(&mut cur));
                    any = false;
                }
            }
            _ => {
                cur.push(c);
                any = true;
            }
        }
    }
    if any {
        out.push(cur);
    }
    out
}

/// The first error code on stderr: a miette header line (`E102`) or `error[E902]`.
/// Warnings (`W` codes) are not errors and are skipped.
fn first_code(stderr: &str) -> Option<String> {
    let is_code =
        |s: &str| s.len() == 4 && s.starts_with('E') && s[1..].chars().all(|c| c.is_ascii_digit());
    for line in stderr.lines() {
        let t = line.trim();
        if is_code(t) {
            return Some(t.to_string());
        }
        // A plain `error[E902]: ...` line (not one quoted inside another's note).
        if let Some(c) = t.strip_prefix("error[") {
            if let Some(end) = c.find(']') {
                if is_code(&c[..end]) {
                    return Some(c[..end].to_string());
                }
            }
        }
    }
    None
}

/// Each diagnostic on stderr as (code, its text up to the next one): miette's header
/// line (`W201`, `E102`) or a plain `warning[W201]` / `error[E902]` line starts one.
fn reports_by_code(stderr: &str) -> Vec<(String, String)> {
    let is_code = |s: &str| {
        s.len() == 4
            && (s.starts_with('E') || s.starts_with('W'))
            && s[1..].chars().all(|c| c.is_ascii_digit())
    };
    let mut out: Vec<(String, String)> = Vec::new();
    for line in stderr.lines() {
        let t = line.trim();
        let plain = ["warning[", "error["].iter().find_map(|p| {
            let rest = t.strip_prefix(p)?;
            let end = rest.find(']')?;
            is_code(&rest[..end]).then(|| rest[..end].to_string())
        });
        let code = if is_code(t) {
            Some(t.to_string())
        } else {
            plain
        };
        match (code, out.last_mut()) {
            (Some(c), _) => out.push((c, line.to_string())),
            (None, Some((_, text))) => {
                text.push('\n');
                text.push_str(line);
            }
            (None, None) => {}
        }
    }
    out
}

/// The row count and the last row's first field: the time of a simulation's CSV, the
/// first axis of a sweep's map.
fn last_csv_time(path: &Path) -> Result<(usize, f64), String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("the CSV `{}` was not kept: {e}", path.display()))?;
    let mut lines = text.lines();
    let header = lines.next().unwrap_or("");
    let first = header.split(',').next().unwrap_or("");
    if first.is_empty() {
        return Err(format!("CSV header `{header}` has no first column"));
    }
    let rows: Vec<&str> = lines.filter(|l| !l.trim().is_empty()).collect();
    let last = rows.last().ok_or("the CSV has no rows")?;
    let t = last
        .split(',')
        .next()
        .and_then(|s| s.parse::<f64>().ok())
        .ok_or_else(|| format!("last CSV row `{last}` has no time"))?;
    Ok((rows.len(), t))
}

/// Run one case; `Err` describes every way it failed.
fn run_case(case: &Case, scratch: &Path) -> Result<Duration, String> {
    let stem = case
        .path
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let out = scratch.join(&stem);
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let file: PathBuf = if let Some(g) = &case.generate {
        let p = out.join("Generated.mo");
        std::fs::write(&p, generate(g)?).map_err(|e| e.to_string())?;
        p
    } else if let (Some(name), Some(body)) = (&case.body_name, &case.body) {
        let p = out.join(name);
        std::fs::write(&p, body).map_err(|e| e.to_string())?;
        p
    } else {
        case.path.clone()
    };
    let subst = |s: &str| {
        s.replace("$FILE", &file.to_string_lossy())
            .replace("$OUT", &out.to_string_lossy())
            .replace("$DIR", &bad_dir().to_string_lossy())
    };
    let args: Vec<String> = split_args(&case.command).iter().map(|a| subst(a)).collect();
    let started = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_oleo"))
        .args(&args)
        .current_dir(&out)
        .env("NO_COLOR", "1")
        .env_remove("OLEO_PATH")
        .env_remove("RUST_BACKTRACE")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start oleo: {e}"))?;
    // Drain stderr on a thread so a chatty child cannot block on a full pipe.
    let mut err_pipe = child.stderr.take().ok_or("no stderr pipe")?;
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut err_pipe, &mut s);
        s
    });
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if started.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!(
                "did not finish within {TIME_LIMIT:?}: oleo {args:?}"
            ));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let elapsed = started.elapsed();
    let stderr = reader.join().unwrap_or_default();

    let mut problems = Vec::new();
    for bad in [
        "panicked",
        "RUST_BACKTRACE",
        "internal error",
        "stopped unexpectedly",
    ] {
        if stderr.contains(bad) {
            problems.push(format!("stderr contains `{bad}`"));
        }
    }
    match status.code() {
        Some(c) if c == case.exit => {}
        Some(c) => problems.push(format!("exit code {c}, expected {}", case.exit)),
        None => problems.push(format!(
            "killed by a signal ({status:?}), expected exit {}",
            case.exit
        )),
    }
    let code = first_code(&stderr);
    match (case.code.as_str(), code.as_deref()) {
        ("none", None) => {}
        ("none", Some(c)) => problems.push(format!("first code {c}, expected none")),
        (want, Some(c)) if c == want => {}
        (want, got) => problems.push(format!("first code {got:?}, expected {want}")),
    }
    let location = |at: &str| {
        let is_line_col = at
            .split_once(':')
            .is_some_and(|(l, c)| l.parse::<u32>().is_ok() && c.parse::<u32>().is_ok());
        if is_line_col {
            format!("{}:{}", file.display(), at)
        } else {
            subst(at)
        }
    };
    if case.at != "none" {
        let want = location(&case.at);
        if !stderr.contains(&format!("[{want}]")) && !stderr.contains(&want) {
            problems.push(format!("location `{want}` not in the message"));
        }
    }
    let reports = reports_by_code(&stderr);
    for (code, at) in &case.warnings {
        let found: Vec<&String> = reports
            .iter()
            .filter(|(c, _)| c == code)
            .map(|(_, text)| text)
            .collect();
        if found.is_empty() {
            problems.push(format!("no warning {code}"));
        } else if let Some(at) = at {
            let want = location(at);
            if !found.iter().any(|t| t.contains(&want)) {
                problems.push(format!("no warning {code} at `{want}`"));
            }
        }
    }
    for code in &case.no_warnings {
        if reports.iter().any(|(c, _)| c == code) {
            problems.push(format!("warning {code} shown, expected none"));
        }
    }
    for m in &case.messages {
        if !stderr.contains(m.as_str()) {
            problems.push(format!("message does not contain `{m}`"));
        }
    }
    if let Some(csv) = &case.csv {
        let path = PathBuf::from(subst(csv));
        match last_csv_time(&path) {
            Ok((_, t)) => {
                if let Some(want) = case.csv_last {
                    if (t - want).abs() > 1e-9 * (1.0 + want.abs()) {
                        problems.push(format!("last CSV time {t}, expected {want}"));
                    }
                }
            }
            Err(e) => problems.push(e),
        }
    }
    if problems.is_empty() {
        Ok(elapsed)
    } else {
        Err(format!(
            "{}\n    oleo {}\n    stderr:\n{}",
            problems.join("; "),
            args.join(" "),
            stderr
                .lines()
                .take(40)
                .map(|l| format!("      | {l}"))
                .collect::<Vec<_>>()
                .join("\n")
        ))
    }
}

#[test]
fn every_bad_case_fails_cleanly_with_its_code_and_location() {
    let files = cases();
    assert!(files.len() >= 60, "corpus too small: {} cases", files.len());
    let scratch = scratch_root();
    let only = std::env::var("BAD_CASE").ok();
    let mut failures = Vec::new();
    let mut ran = 0;
    for path in &files {
        let name = path
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string();
        if only.as_ref().is_some_and(|o| !name.contains(o.as_str())) {
            continue;
        }
        ran += 1;
        let result = parse_case(path).and_then(|c| run_case(&c, &scratch));
        match result {
            Ok(t) if t > Duration::from_secs(10) => {
                eprintln!("note: {name} took {t:?}");
            }
            Ok(_) => {}
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(ran > 0, "no case matched BAD_CASE");
    assert!(
        failures.is_empty(),
        "{} of {ran} cases failed:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// The checker itself must be able to fail: a wrong code, location or exit code in a
/// header is caught.
#[test]
fn the_checker_rejects_wrong_expectations() {
    let scratch = scratch_root().join("self-test");
    std::fs::create_dir_all(&scratch).expect("scratch");
    let path = bad_dir().join("names_unknown_variable.mo");
    let good = parse_case(&path).expect("case parses");
    assert!(
        run_case(&good, &scratch).is_ok(),
        "the reference case passes"
    );
    type Change = fn(&mut Case);
    let variants: [(&str, Change); 4] = [
        ("code", |c| c.code = "E101".into()),
        ("location", |c| c.at = "1:1".into()),
        ("exit", |c| c.exit = 2),
        ("message", |c| c.messages.push("no such text".into())),
    ];
    for (what, change) in variants {
        let mut c = parse_case(&path).expect("case parses");
        change(&mut c);
        assert!(
            run_case(&c, &scratch).is_err(),
            "a wrong {what} is not caught"
        );
    }
    let _ = std::fs::remove_dir_all(&scratch);
}

/// Every code oleo can report has its row in `docs/errors.md` (the table users read).
#[test]
fn every_code_is_documented() {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/errors.md"))
        .expect("docs/errors.md");
    let missing: Vec<&str> = oleo::diagnostics::Code::all()
        .iter()
        .map(|c| c.as_str())
        .filter(|c| {
            !doc.lines()
                .any(|l| l.starts_with(&format!("| {c} ")) || l.contains(&format!("/ {c} |")))
        })
        .collect();
    assert!(
        missing.is_empty(),
        "codes without a row in docs/errors.md: {missing:?}"
    );
}
