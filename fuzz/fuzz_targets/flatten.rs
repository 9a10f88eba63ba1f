//! Load, flatten and balance-check the input as a model file, as `oleo check` does
//! (through `driver::flatten_request`, with the bundled components on the path), then
//! print the flat model and render every diagnostic.
#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::flatten::check_balance;

fn scratch() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("oleo-fuzz-flatten-{}", std::process::id()));
        std::fs::create_dir_all(&d).expect("scratch folder");
        d
    })
}

fuzz_target!(|data: &[u8]| {
    let file = scratch().join("Fuzz.mo");
    std::fs::write(&file, data).expect("write scratch file");
    let req = ModelRequest {
        file,
        ignore_env: true,
        ..Default::default()
    };
    let (lib, flat) = flatten_request(&req);
    let diags = match flat {
        Ok(f) => {
            let _ = f.to_string();
            match check_balance(&f) {
                Ok(_) => Vec::new(),
                Err(e) => e,
            }
        }
        Err(e) => e,
    };
    for d in &diags {
        let _ = d.render_plain(&lib.sources);
    }
});
