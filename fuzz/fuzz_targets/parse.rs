//! The parser on arbitrary text: diagnostics, never a panic (and never a stack overflow:
//! nesting is bounded by the token pre-scan). Non-UTF-8 input is checked as the loader
//! sees it (lossy), since `oleo` reports such files as E006 before parsing.
#![no_main]

use libfuzzer_sys::fuzz_target;
use oleo::diagnostics::SourceMap;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let mut sources = SourceMap::new();
    let file = sources.add("fuzz.mo".to_string(), text.to_string());
    let (def, diags) = oleo::syntax::parse(file, &text);
    // Rendering touches every span: they must lie inside the text.
    for d in &diags {
        let _ = d.render_plain(&sources);
    }
    drop(def);
    // The same text as a `--param` value / expression.
    if let Err(diags) = oleo::syntax::parse_expression(file, &text) {
        for d in &diags {
            let _ = d.render_plain(&sources);
        }
    }
});
