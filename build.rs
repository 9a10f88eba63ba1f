//! Embeds the bundled component library (`components/`) in the binary, so an installed
//! `oleo` (`cargo install --path .`) or a moved checkout still finds it. The generated
//! table lists every `.mo` and `package.order` file by its path relative to
//! `components/`, and a digest of them; `src/bundled.rs` writes them out on first use.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("components");
    // A directory here makes cargo rerun this script when any file below it changes.
    println!("cargo:rerun-if-changed=components");
    let mut files = Vec::new();
    collect(&root, &mut files);
    files.sort();
    // FNV-1a over paths and contents: names the extracted copy, so two versions of the
    // library never share a folder.
    let mut digest: u64 = 0xcbf2_9ce4_8422_2325;
    let mut table = String::from("pub static FILES: &[(&str, &str)] = &[\n");
    for f in &files {
        let rel = f
            .strip_prefix(&root)
            .unwrap_or(f)
            .to_string_lossy()
            .replace('\\', "/");
        let text = std::fs::read(f).unwrap_or_default();
        for b in rel.bytes().chain([0]).chain(text).chain([0]) {
            digest = (digest ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        let _ = writeln!(
            table,
            "    ({rel:?}, include_str!({:?})),",
            f.display().to_string()
        );
    }
    table.push_str("];\n");
    let _ = writeln!(table, "pub const DIGEST: &str = \"{digest:016x}\";");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap_or_default()).join("bundled.rs");
    if let Err(e) = std::fs::write(&out, table) {
        panic!("cannot write {}: {e}", out.display());
    }
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            collect(&p, out);
        } else if p.extension().is_some_and(|x| x == "mo")
            || p.file_name().is_some_and(|n| n == "package.order")
        {
            out.push(p);
        }
    }
}
