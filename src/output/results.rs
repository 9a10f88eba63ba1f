//! The results CSV: a streaming writer and a reader back into columns.

use super::OutputError;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write as _};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// When [`CsvWriter`] pushes buffered rows to the file.
///
/// Whatever the policy, the writer only ever holds whole rows back: a row is either in the
/// file or still in memory. `finish`, an explicit `flush` and dropping the writer (an error
/// path unwinding through the solver) all flush.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlushPolicy {
    /// After every row: a crash (even SIGKILL) loses nothing.
    EveryRow,
    /// When this much wall time has passed since the last flush (checked at each row), so a
    /// crash loses at most that much wall time of rows.
    Interval(Duration),
    /// Only at `flush`, `finish` or drop (and when the 64 KiB buffer fills). For benchmarks.
    Never,
}

impl Default for FlushPolicy {
    /// Every 100 ms of wall time. Measured on 1e5 rows x 20 columns (41.5 MB, release
    /// build, ext4, best of 5; `tests/output_flush_cost.rs`): never flushing 230 ms
    /// (2.3 us a row, almost all of it number formatting), every 100 ms or 10 ms within
    /// noise of that (+4..7 %), every row +31 % (one `write` system call a row, about
    /// 0.7 us). So 100 ms costs nothing measurable and a hard kill loses at most the rows of
    /// the last 0.1 s of wall time; error paths lose nothing (dropping the writer flushes).
    fn default() -> FlushPolicy {
        FlushPolicy::Interval(Duration::from_millis(100))
    }
}

const BUFFER_CAPACITY: usize = 64 * 1024;

/// Streams `time,<name>,...` rows to a CSV file as the solver produces them.
///
/// The header is written (and flushed) by [`CsvWriter::create`], so even a run that fails
/// at once leaves a valid CSV with no rows. Names are quoted only when CSV needs it (the
/// csv crate decides). Numbers are written by [`format_f64`]: the shortest text that parses
/// back to the same `f64`; they never need quoting, so rows are formatted here, one whole
/// line at a time, and a flush never splits a row.
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    columns: usize,
    policy: FlushPolicy,
    last_flush: Instant,
    rows: u64,
    line: String,
}

impl CsvWriter {
    /// Create (truncate) `path` and write the header `time,<names...>` with the default
    /// [`FlushPolicy`].
    pub fn create(path: impl AsRef<Path>, names: &[String]) -> Result<CsvWriter, OutputError> {
        CsvWriter::create_with(path, names, FlushPolicy::default())
    }

    /// As [`CsvWriter::create`], with an explicit flush policy.
    pub fn create_with(
        path: impl AsRef<Path>,
        names: &[String],
        policy: FlushPolicy,
    ) -> Result<CsvWriter, OutputError> {
        CsvWriter::create_full(path, names, None, policy)
    }

    /// As [`CsvWriter::create`], with a second header row holding each column's unit
    /// (`s` for `time`, then one per name; empty where there is none). Readers that take
    /// the first row as names find the same columns; [`read_csv`] recognises the row.
    pub fn create_with_units(
        path: impl AsRef<Path>,
        names: &[String],
        units: &[String],
    ) -> Result<CsvWriter, OutputError> {
        CsvWriter::create_full(path, names, Some(units), FlushPolicy::default())
    }

    fn create_full(
        path: impl AsRef<Path>,
        names: &[String],
        units: Option<&[String]>,
        policy: FlushPolicy,
    ) -> Result<CsvWriter, OutputError> {
        let path = path.as_ref();
        let mut seen = std::collections::HashSet::new();
        for n in names {
            if n == "time" {
                return Err(OutputError::new(
                    path,
                    "a variable is named `time`, which is the CSV's first column",
                ));
            }
            if n.is_empty() {
                return Err(OutputError::new(path, "a column name is empty"));
            }
            if !seen.insert(n.as_str()) {
                return Err(OutputError::new(
                    path,
                    format!("column `{n}` appears twice"),
                ));
            }
        }
        let mut header = ::csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(Vec::new());
        header
            .write_record(std::iter::once("time").chain(names.iter().map(String::as_str)))
            .map_err(|e| OutputError::io(path, "cannot format the header", e))?;
        if let Some(units) = units {
            if units.len() != names.len() {
                return Err(OutputError::new(
                    path,
                    format!("{} units for {} columns", units.len(), names.len()),
                ));
            }
            header
                .write_record(std::iter::once("s").chain(units.iter().map(String::as_str)))
                .map_err(|e| OutputError::io(path, "cannot format the units row", e))?;
        }
        let header = header
            .into_inner()
            .map_err(|e| OutputError::io(path, "cannot format the header", e.error()))?;
        let file = File::create(path).map_err(|e| OutputError::io(path, "cannot create", e))?;
        let mut out = BufWriter::with_capacity(BUFFER_CAPACITY, file);
        out.write_all(&header)
            .and_then(|_| out.flush())
            .map_err(|e| OutputError::io(path, "cannot write", e))?;
        Ok(CsvWriter {
            path: path.to_path_buf(),
            out,
            columns: names.len(),
            policy,
            last_flush: Instant::now(),
            rows: 0,
            line: String::with_capacity(24 * (names.len() + 1)),
        })
    }

    /// Append one output instant: `t` then one value per name given to `create`.
    pub fn write_row(&mut self, t: f64, values: &[f64]) -> Result<(), OutputError> {
        if values.len() != self.columns {
            return Err(OutputError::new(
                &self.path,
                format!(
                    "row at time {t} has {} values for {} columns",
                    values.len(),
                    self.columns
                ),
            ));
        }
        self.line.clear();
        push_f64(&mut self.line, t);
        for &x in values {
            self.line.push(',');
            push_f64(&mut self.line, x);
        }
        self.line.push('\n');
        // BufWriter flushes what it holds (whole rows) before buffering a line that does
        // not fit, so the file only ever ends at a row boundary.
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| OutputError::io(&self.path, "cannot write", e))?;
        self.rows += 1;
        match self.policy {
            FlushPolicy::EveryRow => self.flush()?,
            FlushPolicy::Interval(d) => {
                if self.last_flush.elapsed() >= d {
                    self.flush()?;
                }
            }
            FlushPolicy::Never => {}
        }
        Ok(())
    }

    /// Flush if the policy's interval has passed since the last flush. Rows are only
    /// flushed when a row is written; a solver that can spend long between output instants
    /// (tiny steps near a failure) calls this from its step loop so that the rows before
    /// the stall reach the file. Cheap: one clock read.
    pub fn maybe_flush(&mut self) -> Result<(), OutputError> {
        match self.policy {
            FlushPolicy::Interval(d) if self.last_flush.elapsed() >= d => self.flush(),
            _ => Ok(()),
        }
    }

    /// Push every row written so far to the file.
    pub fn flush(&mut self) -> Result<(), OutputError> {
        self.last_flush = Instant::now();
        self.out
            .flush()
            .map_err(|e| OutputError::io(&self.path, "cannot write", e))
    }

    /// Rows written so far (not counting the header).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flush and close; returns the number of rows written.
    pub fn finish(mut self) -> Result<u64, OutputError> {
        self.flush()?;
        Ok(self.rows)
    }
}

impl std::fmt::Debug for CsvWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CsvWriter")
            .field("path", &self.path)
            .field("columns", &self.columns)
            .field("rows", &self.rows)
            .field("policy", &self.policy)
            .finish()
    }
}

impl Drop for CsvWriter {
    /// Dropping without `finish` (an error unwinding through the solver) still flushes, so
    /// the file holds every row written.
    fn drop(&mut self) {
        let _ = self.out.flush();
    }
}

/// The shortest decimal text that parses back (with Rust's, C's or Python's parser) to
/// exactly `x`: plain notation for 1e-4 <= |x| < 1e15 (`0.25`, `-3`, `123.456`), scientific
/// otherwise (`1.5e-7`, `2e20`); `NaN`, `inf`, `-inf`; `-0` keeps its sign.
pub fn format_f64(x: f64) -> String {
    let mut s = String::new();
    push_f64(&mut s, x);
    s
}

pub(crate) fn push_f64(out: &mut String, x: f64) {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() {
        let _ = write!(out, "{x}");
        return;
    }
    // Ryu finds the shortest round-trip digits several times faster than `{}` (wide
    // models write millions of numbers); they are laid out here exactly as `{}` / `{:e}`
    // would, which the tests check.
    let mut buf = ryu::Buffer::new();
    let mut digits = [0u8; 32];
    let (len, exp10) = shortest_digits(buf.format_finite(a).as_bytes(), &mut digits);
    let digits = std::str::from_utf8(&digits[..len]).unwrap_or("0");
    if x < 0.0 {
        out.push('-');
    }
    if (1e-4..1e15).contains(&a) {
        push_plain(out, digits, exp10);
    } else {
        push_scientific(out, digits, exp10);
    }
}

/// Ryu's text `d.ddde±x` / `ddd.ddd` as significant digits (no leading or trailing zeros,
/// written to `digits`, their count returned) and the power of ten of the last digit:
/// value = digits × 10^exp10. No allocation: this runs once per number written.
fn shortest_digits(text: &[u8], digits: &mut [u8; 32]) -> (usize, i32) {
    let (mut n, mut frac, mut exp, mut after_dot) = (0usize, 0i32, 0i32, false);
    for (i, &c) in text.iter().enumerate() {
        match c {
            b'.' => after_dot = true,
            b'e' => {
                let e = std::str::from_utf8(&text[i + 1..]).unwrap_or("0");
                exp = e.parse().unwrap_or(0);
                break;
            }
            d if n < digits.len() => {
                digits[n] = d;
                n += 1;
                frac += i32::from(after_dot);
            }
            _ => {}
        }
    }
    let mut exp10 = exp - frac;
    while n > 1 && digits[n - 1] == b'0' {
        n -= 1;
        exp10 += 1;
    }
    let lead = digits[..n.saturating_sub(1)]
        .iter()
        .take_while(|&&d| d == b'0')
        .count();
    digits.copy_within(lead..n, 0);
    (n - lead, exp10)
}

/// `123.45`, `0.00012`, `1500` from digits × 10^exp10.
fn push_plain(out: &mut String, digits: &str, exp10: i32) {
    let n = digits.len() as i32;
    if exp10 >= 0 {
        out.push_str(digits);
        out.extend(std::iter::repeat_n('0', exp10 as usize));
    } else if n + exp10 > 0 {
        let (int, frac) = digits.split_at((n + exp10) as usize);
        out.push_str(int);
        out.push('.');
        out.push_str(frac);
    } else {
        out.push_str("0.");
        out.extend(std::iter::repeat_n('0', (-(n + exp10)) as usize));
        out.push_str(digits);
    }
}

/// `1.5e-7`, `2e20` from digits × 10^exp10.
fn push_scientific(out: &mut String, digits: &str, exp10: i32) {
    let (first, rest) = digits.split_at(1);
    out.push_str(first);
    if !rest.is_empty() {
        out.push('.');
        out.push_str(rest);
    }
    let _ = write!(out, "e{}", exp10 + rest.len() as i32);
}

/// A results CSV read back: `names[0]` is normally `time`; `columns[i]` holds the values of
/// `names[i]`, one per row.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultTable {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
    /// The units row under the names (`simulate --units-row`), one per column; empty if
    /// the file has none.
    pub units: Vec<String>,
    /// Columns of text (a sweep's `error` codes): every non-empty field is not a number.
    /// Their values read as NaN.
    pub text: Vec<bool>,
}

impl ResultTable {
    /// Whether the column called `name` holds text, not numbers.
    pub fn is_text(&self, name: &str) -> bool {
        self.index(name)
            .is_some_and(|i| self.text.get(i).copied().unwrap_or(false))
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.index(name).map(|i| self.columns[i].as_slice())
    }

    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The `time` column.
    pub fn time(&self) -> Option<&[f64]> {
        self.column("time")
    }

    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Names of the columns other than `time`.
    pub fn variables(&self) -> impl Iterator<Item = &str> {
        self.names
            .iter()
            .map(String::as_str)
            .filter(|n| *n != "time")
    }
}

/// Read a CSV whose first row names the columns and whose other rows are numbers. A second
/// row whose first field is not a number is the units row (`simulate --units-row`). An
/// empty field is NaN (a sweep's failed point); a column whose every non-empty field is
/// text (a sweep's `error` codes) is a text column, read as NaN.
///
/// A run killed while writing can leave a last line cut short (no final newline, too few
/// fields or a cut number): that line alone is dropped. Anything else that does not parse is
/// an error naming the line.
pub fn read_csv(path: impl AsRef<Path>) -> Result<ResultTable, OutputError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| OutputError::io(path, "cannot read", e))?;
    let ends_cleanly = bytes.last().is_none_or(|&b| b == b'\n');
    let mut rdr = ::csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(true)
        .from_reader(bytes.as_slice());
    let names: Vec<String> = rdr
        .headers()
        .map_err(|e| OutputError::io(path, "cannot read the header", e))?
        .iter()
        .map(str::to_string)
        .collect();
    if names.is_empty() || names.iter().all(String::is_empty) {
        return Err(OutputError::new(path, "no header row"));
    }
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut records: Vec<_> = rdr.records().collect();
    let mut units = Vec::new();
    let is_units_row = |r: &::csv::StringRecord| {
        r.len() == names.len() && r.get(0).is_some_and(|t| t.trim().parse::<f64>().is_err())
    };
    if records
        .first()
        .is_some_and(|r| r.as_ref().is_ok_and(is_units_row))
    {
        if let Ok(first) = records.remove(0) {
            units = first.iter().map(str::to_string).collect();
        }
    }
    // Text columns: no non-empty field parses as a number, and at least one is there.
    let number = |f: &str| f.trim().parse::<f64>().is_ok();
    let mut text = vec![true; names.len()];
    let mut filled = vec![false; names.len()];
    for rec in records.iter().flatten() {
        for (c, f) in rec.iter().enumerate().take(names.len()) {
            if !f.trim().is_empty() {
                filled[c] = true;
                text[c] &= !number(f);
            }
        }
    }
    for (t, f) in text.iter_mut().zip(&filled) {
        *t &= *f;
    }
    let last = records.len().saturating_sub(1);
    for (i, rec) in records.into_iter().enumerate() {
        let truncated_tail = i == last && !ends_cleanly;
        let rec = match rec {
            Ok(r) => r,
            Err(_) if truncated_tail => break,
            Err(e) => return Err(OutputError::io(path, "cannot read", e)),
        };
        let line = rec.position().map_or(i as u64 + 2, |p| p.line());
        let parsed: Result<Vec<f64>, String> = if rec.len() != names.len() {
            Err(format!(
                "line {line} has {} fields, the header {}",
                rec.len(),
                names.len()
            ))
        } else {
            rec.iter()
                .zip(&names)
                .zip(&text)
                .map(|((f, n), &is_text)| {
                    let f = f.trim();
                    if is_text || f.is_empty() {
                        return Ok(f64::NAN);
                    }
                    f.parse::<f64>()
                        .map_err(|_| format!("line {line}: `{f}` in column `{n}` is not a number"))
                })
                .collect()
        };
        match parsed {
            Ok(row) => {
                for (c, x) in columns.iter_mut().zip(row) {
                    c.push(x);
                }
            }
            Err(_) if truncated_tail => break,
            Err(reason) => return Err(OutputError::new(path, reason)),
        }
    }
    Ok(ResultTable {
        names,
        columns,
        units,
        text,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast path (ryu digits laid out here) against std's own `{}` / `{:e}`, which
    /// print shortest round-trip digits too: a million values spread over every
    /// exponent, plus the boundaries of the plain range and subnormals.
    #[test]
    fn ryu_layout_matches_std_formatting() {
        let reference = |x: f64| {
            let a = x.abs();
            if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) {
                format!("{x}")
            } else {
                format!("{x:e}")
            }
        };
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut values = vec![
            1e-4,
            1e15,
            9.999999999999999e14,
            0.00009999999999999999,
            5e-324,
            1e300,
            100.0,
            1e14,
        ];
        for _ in 0..1_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            values.push(f64::from_bits(state));
            // Short decimals too (integers, a few digits), which the raw bits rarely give.
            values.push(((state >> 40) as f64) * 10f64.powi((state % 40) as i32 - 20));
        }
        let (mut differ, total) = (0, values.len());
        for x in values {
            let (ours, std) = (format_f64(x), reference(x));
            if ours != std {
                // Where two shortest texts round-trip, ryu and std may pick different
                // last digits: then both must parse back exactly and be as short.
                differ += 1;
                assert_eq!(ours.len(), std.len(), "{ours} vs {std}");
                assert_eq!(
                    ours.parse::<f64>().map(f64::to_bits),
                    Ok(x.to_bits()),
                    "{ours} vs {std}"
                );
            }
        }
        // Measured: 261 of 2 million (ties in the 17th digit).
        assert!(
            differ * 1000 < total,
            "{differ} of {total} values print differently from std"
        );
    }

    #[test]
    fn shortest_round_trip_text() {
        for (x, s) in [
            (0.0, "0"),
            (-0.0, "-0"),
            (1.0, "1"),
            (0.1, "0.1"),
            (-2.5, "-2.5"),
            (1e-4, "0.0001"),
            (1.5e-7, "1.5e-7"),
            (1e15, "1e15"),
            (123456.789, "123456.789"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "NaN"),
            (f64::MIN_POSITIVE, "2.2250738585072014e-308"),
        ] {
            assert_eq!(format_f64(x), s);
        }
        for x in [
            0.1 + 0.2,
            1.0 / 3.0,
            -1e-300,
            6.02214076e23,
            f64::MAX,
            5e-324,
        ] {
            assert_eq!(format_f64(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }
}
