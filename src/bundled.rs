//! Where the bundled component library (`components/`: `Oleo`, the `Modelica` stand-in)
//! is found. A binary run from its own source tree uses that tree's `components/`, so an
//! edit there takes effect without a rebuild; an installed or moved binary uses a folder
//! beside it, or else the copy embedded in it at build time (`build.rs`), written once
//! into a cache folder named by its digest.

use std::path::{Path, PathBuf};

mod embedded {
    include!(concat!(env!("OUT_DIR"), "/bundled.rs"));
}

/// How the library folder was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// `OLEO_COMPONENTS` names it.
    Environment,
    /// The source tree the running binary was built in (a development build).
    SourceTree,
    /// `components/` or `../share/oleo/components` beside the binary (an install layout).
    BesideBinary,
    /// The copy embedded in the binary, written to a cache folder.
    Embedded,
}

impl Origin {
    pub fn describe(self) -> &'static str {
        match self {
            Origin::Environment => "from OLEO_COMPONENTS",
            Origin::SourceTree => "the source tree of this build",
            Origin::BesideBinary => "installed beside the binary",
            Origin::Embedded => "the copy embedded in the binary",
        }
    }
}

/// The bundled library's folder and how it was found.
#[derive(Debug, Clone)]
pub struct Located {
    pub path: PathBuf,
    pub origin: Origin,
}

/// Find the bundled library; `Err` says why not even the embedded copy could be written.
pub fn locate() -> Result<Located, String> {
    if let Some(p) = std::env::var_os("OLEO_COMPONENTS") {
        return Ok(Located {
            path: PathBuf::from(p),
            origin: Origin::Environment,
        });
    }
    let exe = std::env::current_exe().ok();
    let tree = Path::new(env!("CARGO_MANIFEST_DIR"));
    let in_tree = exe.as_deref().is_some_and(|e| e.starts_with(tree));
    if in_tree && tree.join("components").is_dir() {
        return Ok(Located {
            path: tree.join("components"),
            origin: Origin::SourceTree,
        });
    }
    if let Some(dir) = exe.as_deref().and_then(Path::parent) {
        for beside in [dir.join("components"), dir.join("../share/oleo/components")] {
            if beside.join("Oleo").join("package.mo").is_file() {
                return Ok(Located {
                    path: beside,
                    origin: Origin::BesideBinary,
                });
            }
        }
    }
    extract().map(|path| Located {
        path,
        origin: Origin::Embedded,
    })
}

/// The folder for the embedded copy: `$XDG_CACHE_HOME/oleo`, `~/.cache/oleo`, else the
/// system's temporary folder.
fn cache_root() -> PathBuf {
    let xdg = std::env::var_os("XDG_CACHE_HOME").filter(|p| !p.is_empty());
    let home = std::env::var_os("HOME").filter(|p| !p.is_empty());
    match (xdg, home) {
        (Some(x), _) => PathBuf::from(x).join("oleo"),
        (None, Some(h)) => PathBuf::from(h).join(".cache").join("oleo"),
        (None, None) => std::env::temp_dir().join("oleo"),
    }
}

/// Write the embedded files once into `<cache>/components-<version>-<digest>`: into a
/// private folder first, renamed into place when complete, so a concurrent or
/// interrupted run never sees half a library.
fn extract() -> Result<PathBuf, String> {
    let name = format!(
        "components-{}-{}",
        env!("CARGO_PKG_VERSION"),
        embedded::DIGEST
    );
    let mut last_error = String::new();
    for root in [cache_root(), std::env::temp_dir().join("oleo")] {
        let target = root.join(&name);
        if target.join("Oleo").join("package.mo").is_file() {
            return Ok(target);
        }
        let staging = root.join(format!("{name}.partial-{}", std::process::id()));
        match write_files(&staging).and_then(|()| {
            std::fs::rename(&staging, &target).or_else(|e| {
                // Another run finished first: its copy is the same.
                if target.join("Oleo").join("package.mo").is_file() {
                    Ok(())
                } else {
                    Err(e)
                }
            })
        }) {
            Ok(()) => {
                let _ = std::fs::remove_dir_all(&staging);
                return Ok(target);
            }
            Err(e) => {
                let _ = std::fs::remove_dir_all(&staging);
                last_error = format!(
                    "cannot write the bundled library to {}: {e}",
                    root.display()
                );
            }
        }
    }
    Err(last_error)
}

fn write_files(dir: &Path) -> std::io::Result<()> {
    for (rel, text) in embedded::FILES {
        let path = dir.join(rel);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(&path, text)?;
    }
    Ok(())
}

/// The number of embedded files (for `oleo --version`).
pub fn embedded_files() -> usize {
    embedded::FILES.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_copy_holds_the_whole_library() {
        let names: Vec<&str> = embedded::FILES.iter().map(|(n, _)| *n).collect();
        assert!(names.contains(&"Oleo/package.mo"), "{names:?}");
        assert!(names.contains(&"Modelica/package.mo"), "{names:?}");
        let on_disk = walk(&Path::new(env!("CARGO_MANIFEST_DIR")).join("components"));
        assert_eq!(
            names.len(),
            on_disk,
            "embedded files vs files in components/"
        );
        for (rel, text) in embedded::FILES {
            let disk = std::fs::read_to_string(
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("components")
                    .join(rel),
            )
            .unwrap_or_default();
            assert_eq!(*text, disk, "{rel} differs from components/{rel}");
        }
    }

    fn walk(dir: &Path) -> usize {
        std::fs::read_dir(dir)
            .map(|rd| {
                rd.flatten()
                    .map(|e| {
                        let p = e.path();
                        if p.is_dir() {
                            walk(&p)
                        } else {
                            usize::from(
                                p.extension().is_some_and(|x| x == "mo")
                                    || p.file_name().is_some_and(|n| n == "package.order"),
                            )
                        }
                    })
                    .sum()
            })
            .unwrap_or(0)
    }

    #[test]
    fn extraction_writes_a_complete_library_once() {
        let dir = std::env::temp_dir().join(format!("oleo-bundled-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        write_files(&dir).expect("writes");
        for (rel, text) in embedded::FILES {
            assert_eq!(
                std::fs::read_to_string(dir.join(rel)).ok().as_deref(),
                Some(*text)
            );
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
