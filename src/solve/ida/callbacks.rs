//! The `extern "C"` trampolines IDA calls, and the state they share with [`Ida`](super::Ida).
//!
//! Every trampoline follows the same discipline:
//! - it recovers `&mut Shared<S>` from the `user_data` pointer (a [`Pinned`](super::owners::Pinned)
//!   allocation that outlives the IDA memory);
//! - it runs user code inside `catch_unwind`, so a panic becomes a fatal return code with
//!   the panic text recorded, never an unwind across the C frames (and the glue around it
//!   is guarded too, by [`trampoline`]);
//! - it maps `ResidualError::Recoverable` to `1` (IDA retries with a smaller step) and
//!   `Fatal` (or a panic) to `-1` (IDA stops), and keeps the message for the `IdaError`.

use std::any::Any;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use sundials_sys as sys;

use super::jacobian::{CompiledPattern, JacobianSink};
use super::owners::{slice_of, slice_of_mut};
use super::{DaeSystem, ResidualError};

/// Distinct warnings kept per solver; later new ones are counted but dropped.
const MAX_WARNINGS: usize = 50;

/// One distinct SUNDIALS warning: its first text and how often it (or the same text with
/// other numbers, such as another time) was issued.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Warning {
    key: String,
    pub(crate) text: String,
    pub(crate) count: usize,
}

/// The text with every number replaced by `#`: messages that differ only in the time or
/// a value are the same warning.
fn warning_key(text: &str) -> String {
    let mut key = String::with_capacity(text.len());
    let mut in_number = false;
    for c in text.chars() {
        let numeric = c.is_ascii_digit() || (in_number && matches!(c, '.' | 'e' | 'E' | '-' | '+'));
        if numeric {
            if !in_number {
                key.push('#');
            }
            in_number = true;
        } else {
            in_number = false;
            key.push(c);
        }
    }
    key
}

/// Record a warning: counted with an earlier one of the same kind, else kept (up to
/// [`MAX_WARNINGS`] distinct ones) or counted as dropped.
pub(crate) fn add_warning(warnings: &mut Vec<Warning>, dropped: &mut usize, text: String) {
    let key = warning_key(&text);
    if let Some(w) = warnings.iter_mut().find(|w| w.key == key) {
        w.count += 1;
    } else if warnings.len() < MAX_WARNINGS {
        warnings.push(Warning {
            key,
            text,
            count: 1,
        });
    } else {
        *dropped += 1;
    }
}

/// Which matrix the Jacobian trampoline fills.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MatrixKind {
    Dense,
    Sparse,
}

/// State reachable from C callbacks: the user system plus what the callbacks report back.
pub(crate) struct Shared<S> {
    pub(crate) system: S,
    pub(crate) n: usize,
    pub(crate) n_roots: usize,
    pub(crate) matrix: MatrixKind,
    pub(crate) pattern: Option<CompiledPattern>,
    /// The most recent message from a model callback (`ResidualError`, panic, bad Jacobian
    /// entry), prefixed with the callback's name and time.
    pub(crate) last_callback_error: Option<String>,
    /// The most recent error message SUNDIALS itself produced.
    pub(crate) last_sundials_error: Option<String>,
    pub(crate) warnings: Vec<Warning>,
    pub(crate) dropped_warnings: usize,
}

impl<S> Shared<S> {
    fn record(&mut self, what: &str, t: f64, message: String) {
        self.last_callback_error = Some(format!("{what} at t = {t}: {message}"));
    }

    /// Turn the outcome of a guarded callback into IDA's return-code convention.
    fn return_code(&mut self, what: &str, t: f64, outcome: Outcome) -> c_int {
        match outcome {
            Outcome::Ok => 0,
            Outcome::Recoverable(m) => {
                self.record(what, t, format!("recoverable: {m}"));
                1
            }
            Outcome::Fatal(m) => {
                self.record(what, t, m);
                -1
            }
        }
    }
}

enum Outcome {
    Ok,
    Recoverable(String),
    Fatal(String),
}

/// Run user code, converting its error or panic into an [`Outcome`].
fn guarded(f: impl FnOnce() -> Result<(), ResidualError>) -> Outcome {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => Outcome::Ok,
        Ok(Err(ResidualError::Recoverable(m))) => Outcome::Recoverable(m),
        Ok(Err(ResidualError::Fatal(m))) => Outcome::Fatal(m),
        Err(payload) => Outcome::Fatal(format!("panic: {}", panic_text(payload.as_ref()))),
    }
}

fn panic_text(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}

/// Run a whole trampoline body; a panic outside the user code (in the glue itself) is a
/// fatal `-1`, never an unwind across C frames.
fn trampoline(f: impl FnOnce() -> c_int) -> c_int {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(-1)
}

/// # Safety
/// `user_data` must be the `Shared<S>` registered with `IDASetUserData`.
unsafe fn shared<'a, S>(user_data: *mut c_void) -> Option<&'a mut Shared<S>> {
    (user_data as *mut Shared<S>).as_mut()
}

/// `IDAResFn`: r = F(t, y, yp).
pub(crate) unsafe extern "C" fn residual<S: DaeSystem>(
    t: sys::sunrealtype,
    y: sys::N_Vector,
    yp: sys::N_Vector,
    r: sys::N_Vector,
    user_data: *mut c_void,
) -> c_int {
    // The whole body is guarded: nothing may unwind into IDA's C frames.
    trampoline(|| {
        let Some(sh) = shared::<S>(user_data) else {
            return -1;
        };
        let n = sh.n;
        let (Some(y), Some(yp), Some(r)) = (slice_of(y, n), slice_of(yp, n), slice_of_mut(r, n))
        else {
            return -1;
        };
        let system = &mut sh.system;
        let outcome = guarded(|| system.residual(t, y, yp, r));
        sh.return_code("residual", t, outcome)
    })
}

/// `IDALsJacFn`: fill the iteration matrix through a [`JacobianSink`].
pub(crate) unsafe extern "C" fn jacobian<S: DaeSystem>(
    t: sys::sunrealtype,
    cj: sys::sunrealtype,
    y: sys::N_Vector,
    yp: sys::N_Vector,
    _r: sys::N_Vector,
    jac: sys::SUNMatrix,
    user_data: *mut c_void,
    _tmp1: sys::N_Vector,
    _tmp2: sys::N_Vector,
    _tmp3: sys::N_Vector,
) -> c_int {
    // The whole body is guarded: nothing may unwind into IDA's C frames.
    trampoline(|| {
        let Some(sh) = shared::<S>(user_data) else {
            return -1;
        };
        let n = sh.n;
        let (Some(y), Some(yp)) = (slice_of(y, n), slice_of(yp, n)) else {
            return -1;
        };
        let Shared {
            system,
            pattern,
            matrix,
            ..
        } = &mut *sh;
        let outcome = match make_sink(*matrix, jac, n, pattern.as_mut()) {
            Err(m) => Outcome::Fatal(m),
            Ok(mut sink) => match guarded(|| system.jacobian(t, cj, y, yp, &mut sink)) {
                Outcome::Ok => sink.finish().map_or_else(Outcome::Fatal, |()| Outcome::Ok),
                other => other,
            },
        };
        sh.return_code("jacobian", t, outcome)
    })
}

/// Build the sink over IDA's (already zeroed) matrix.
///
/// IDA calls `SUNMatZero` before every Jacobian evaluation, and for a sparse matrix that
/// also zeroes the CSC structure, so the compiled structure is copied back in each time
/// (two `memcpy`s of the pattern size).
///
/// # Safety
/// `jac` must be IDA's live Jacobian matrix of the kind and size set up in `Ida::new`.
unsafe fn make_sink<'a>(
    kind: MatrixKind,
    jac: sys::SUNMatrix,
    n: usize,
    pattern: Option<&'a mut CompiledPattern>,
) -> Result<JacobianSink<'a>, String> {
    if jac.is_null() {
        return Err("IDA passed no Jacobian matrix".into());
    }
    match (kind, pattern) {
        (MatrixKind::Dense, pattern) => {
            let data = sys::SUNDenseMatrix_Data(jac);
            if data.is_null() {
                return Err("dense Jacobian has no data".into());
            }
            let data = std::slice::from_raw_parts_mut(data, n * n);
            Ok(JacobianSink::dense(data, n, pattern))
        }
        (MatrixKind::Sparse, Some(pattern)) => {
            let nnz = pattern.nnz();
            let stored = usize::try_from(sys::SUNSparseMatrix_NNZ(jac)).unwrap_or(0);
            let (data, ptrs, vals) = (
                sys::SUNSparseMatrix_Data(jac),
                sys::SUNSparseMatrix_IndexPointers(jac),
                sys::SUNSparseMatrix_IndexValues(jac),
            );
            if stored < nnz || data.is_null() || ptrs.is_null() || vals.is_null() {
                return Err("sparse Jacobian storage does not match the pattern".into());
            }
            std::slice::from_raw_parts_mut(ptrs, n + 1).copy_from_slice(&pattern.colptrs);
            std::slice::from_raw_parts_mut(vals, nnz).copy_from_slice(&pattern.rowvals);
            let data = std::slice::from_raw_parts_mut(data, nnz);
            Ok(JacobianSink::sparse(data, pattern))
        }
        (MatrixKind::Sparse, None) => Err("sparse Jacobian without a pattern".into()),
    }
}

/// `IDARootFn`: g = roots(t, y, yp). Any error stops the run (IDA has no recoverable
/// root-function failure).
pub(crate) unsafe extern "C" fn roots<S: DaeSystem>(
    t: sys::sunrealtype,
    y: sys::N_Vector,
    yp: sys::N_Vector,
    gout: *mut sys::sunrealtype,
    user_data: *mut c_void,
) -> c_int {
    // The whole body is guarded: nothing may unwind into IDA's C frames.
    trampoline(|| {
        let Some(sh) = shared::<S>(user_data) else {
            return -1;
        };
        let (n, m) = (sh.n, sh.n_roots);
        let (Some(y), Some(yp)) = (slice_of(y, n), slice_of(yp, n)) else {
            return -1;
        };
        if gout.is_null() {
            return -1;
        }
        let g = std::slice::from_raw_parts_mut(gout, m);
        let system = &mut sh.system;
        let outcome = match guarded(|| system.roots(t, y, yp, g)) {
            Outcome::Recoverable(m) => Outcome::Fatal(m),
            other => other,
        };
        sh.return_code("root function", t, outcome)
    })
}

/// `IDAErrHandlerFn` (SUNDIALS 6): keep IDA's messages instead of printing them to stderr.
pub(crate) unsafe extern "C" fn error_handler<S>(
    error_code: c_int,
    module: *const c_char,
    function: *const c_char,
    msg: *mut c_char,
    eh_data: *mut c_void,
) {
    // Nothing here should panic, but never let it unwind into C.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(sh) = shared::<S>(eh_data) else {
            return;
        };
        let text = format!("[{}] {}: {}", c_text(module), c_text(function), c_text(msg));
        if error_code == sys::IDA_WARNING {
            add_warning(&mut sh.warnings, &mut sh.dropped_warnings, text);
        } else {
            sh.last_sundials_error = Some(text);
        }
    }));
}

/// # Safety
/// `p` must be NULL or a NUL-terminated string.
unsafe fn c_text(p: *const c_char) -> String {
    if p.is_null() {
        String::from("?")
    } else {
        CStr::from_ptr(p).to_string_lossy().trim().to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same message at other times is one warning with a count; another message is
    /// another warning.
    #[test]
    fn warnings_are_counted_by_kind() {
        let (mut w, mut dropped) = (Vec::new(), 0);
        for t in ["0.5", "1.25e-3", "7"] {
            add_warning(
                &mut w,
                &mut dropped,
                format!("At t = {t}, too much accuracy requested."),
            );
        }
        add_warning(
            &mut w,
            &mut dropped,
            "some root functions identically 0".into(),
        );
        add_warning(
            &mut w,
            &mut dropped,
            "some root functions identically 0".into(),
        );
        assert_eq!(w.len(), 2);
        assert_eq!(
            (w[0].text.as_str(), w[0].count),
            ("At t = 0.5, too much accuracy requested.", 3)
        );
        assert_eq!(w[1].count, 2);
        assert_eq!(dropped, 0);
    }
}
