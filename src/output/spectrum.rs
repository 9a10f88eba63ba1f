//! Single-sided amplitude spectra of uniformly sampled signals (`oleo spectrum`).
//!
//! The signal over the chosen window has its mean subtracted and is multiplied by a
//! periodic Hann window `w[n] = 0.5 (1 - cos(2 pi n / N))`, then transformed with a real
//! FFT (realfft). The amplitude of bin k is
//!
//! ```text
//!   A_k = c_k |X_k| / sum(w),   c_k = 2 for 0 < k < N/2, 1 at k = 0 and at N/2 (N even)
//! ```
//!
//! Dividing by `sum(w)` (= N/2, the Hann window's coherent gain 0.5 times N) instead of N
//! undoes the window's attenuation, and the factor 2 folds the negative frequencies in, so
//! a sine of amplitude A whose frequency falls on bin k reads exactly A there.
//!
//! The dominant peak is refined by a parabola through the log amplitudes of the largest bin
//! and its two neighbours (exact for a Gaussian, within about 0.02 bin for Hann's main
//! lobe); its amplitude is corrected by the Hann main-lobe shape at that offset
//! `d` from the bin, `|W(d)| / |W(0)| = sinc(d) / (1 - d^2)`, so a sine between two bins
//! reads its true amplitude instead of up to 15 % (1.42 dB, the scalloping loss) less.

use realfft::RealFftPlanner;

/// Largest relative deviation of a time step from the mean step accepted as uniform.
pub const UNIFORM_TOLERANCE: f64 = 1e-6;

/// Why no spectrum could be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum SpectrumError {
    /// Fewer samples in the window than a spectrum needs.
    TooShort { samples: usize },
    /// A time step differs from the mean step by more than [`UNIFORM_TOLERANCE`].
    NonUniform {
        index: usize,
        time: f64,
        step: f64,
        mean_step: f64,
    },
    /// A time or value is NaN or infinite.
    NotFinite { index: usize },
    /// `time` and `values` differ in length.
    Length { time: usize, values: usize },
}

impl std::fmt::Display for SpectrumError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SpectrumError::TooShort { samples } => {
                write!(
                    f,
                    "{samples} samples in the window; a spectrum needs at least 4"
                )
            }
            SpectrumError::NonUniform {
                index,
                time,
                step,
                mean_step,
            } => write!(
                f,
                "the time grid is not uniform: the step after row {index} (t = {time}) is {step}, \
                 the mean step {mean_step} (relative difference {:.2e} > {UNIFORM_TOLERANCE:e})",
                (step - mean_step).abs() / mean_step
            ),
            SpectrumError::NotFinite { index } => {
                write!(f, "row {index} holds a NaN or infinite time or value")
            }
            SpectrumError::Length { time, values } => {
                write!(f, "{time} times but {values} values")
            }
        }
    }
}

impl std::error::Error for SpectrumError {}

/// A single-sided amplitude spectrum: `amplitude[k]` at `frequency_hz[k] = k df`.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    pub frequency_hz: Vec<f64>,
    pub amplitude: Vec<f64>,
    /// Bin spacing 1 / (N dt) [Hz].
    pub df: f64,
}

/// A spectral peak, interpolated between bins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub frequency_hz: f64,
    pub amplitude: f64,
}

/// The rows with `from <= t <= to` (either bound optional), as index range.
pub fn window_range(time: &[f64], from: Option<f64>, to: Option<f64>) -> std::ops::Range<usize> {
    let lo = from.map_or(0, |t0| time.partition_point(|t| *t < t0));
    let hi = to.map_or(time.len(), |t1| time.partition_point(|t| *t <= t1));
    lo..hi.max(lo)
}

/// Check that `time` is uniformly spaced and return the mean step.
pub fn uniform_step(time: &[f64]) -> Result<f64, SpectrumError> {
    if time.len() < 4 {
        return Err(SpectrumError::TooShort {
            samples: time.len(),
        });
    }
    if let Some(index) = time.iter().position(|t| !t.is_finite()) {
        return Err(SpectrumError::NotFinite { index });
    }
    let mean_step = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
    for (index, w) in time.windows(2).enumerate() {
        let step = w[1] - w[0];
        if mean_step.is_nan()
            || mean_step <= 0.0
            || (step - mean_step).abs() > UNIFORM_TOLERANCE * mean_step
        {
            return Err(SpectrumError::NonUniform {
                index,
                time: w[0],
                step,
                mean_step,
            });
        }
    }
    Ok(mean_step)
}

/// The amplitude spectrum of `values` sampled at `time` (uniform; see the module docs for
/// the mean removal, the Hann window and the amplitude correction).
pub fn amplitude_spectrum(time: &[f64], values: &[f64]) -> Result<Spectrum, SpectrumError> {
    if time.len() != values.len() {
        return Err(SpectrumError::Length {
            time: time.len(),
            values: values.len(),
        });
    }
    let dt = uniform_step(time)?;
    if let Some(index) = values.iter().position(|v| !v.is_finite()) {
        return Err(SpectrumError::NotFinite { index });
    }
    let n = values.len();
    let mean = values.iter().sum::<f64>() / n as f64;
    let hann: Vec<f64> = (0..n)
        .map(|k| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos()))
        .collect();
    let gain: f64 = hann.iter().sum();
    let mut input: Vec<f64> = values
        .iter()
        .zip(&hann)
        .map(|(v, w)| (v - mean) * w)
        .collect();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut output = fft.make_output_vec();
    // Lengths come from the plan itself, so the transform cannot fail.
    if fft.process(&mut input, &mut output).is_err() {
        return Err(SpectrumError::TooShort { samples: n });
    }
    let df = 1.0 / (n as f64 * dt);
    let amplitude = output
        .iter()
        .enumerate()
        .map(|(k, x)| {
            let single = k == 0 || (n.is_multiple_of(2) && k == n / 2);
            let fold = if single { 1.0 } else { 2.0 };
            fold * x.norm() / gain
        })
        .collect::<Vec<f64>>();
    let frequency_hz = (0..amplitude.len()).map(|k| k as f64 * df).collect();
    Ok(Spectrum {
        frequency_hz,
        amplitude,
        df,
    })
}

impl Spectrum {
    /// Keep the bins at or below `max_hz`.
    pub fn truncate(&mut self, max_hz: f64) {
        let keep = self.frequency_hz.partition_point(|f| *f <= max_hz);
        self.frequency_hz.truncate(keep);
        self.amplitude.truncate(keep);
    }

    /// The largest peak above 0 Hz (the mean is removed, so bin 0 holds only leakage).
    pub fn dominant(&self) -> Option<Peak> {
        self.peaks(1).into_iter().next()
    }

    /// Up to `count` local maxima above 0 Hz, largest first, each interpolated.
    pub fn peaks(&self, count: usize) -> Vec<Peak> {
        let a = &self.amplitude;
        let mut local: Vec<usize> = (1..a.len())
            .filter(|&k| a[k] > 0.0 && a[k] >= a[k - 1] && (k + 1 == a.len() || a[k] > a[k + 1]))
            .collect();
        local.sort_by(|&i, &j| a[j].total_cmp(&a[i]));
        local
            .into_iter()
            .take(count)
            .map(|k| self.interpolate(k))
            .collect()
    }

    /// Refine bin `k` with a parabola through the log amplitudes of k-1, k, k+1 and
    /// correct the amplitude by the Hann main lobe at the found offset.
    fn interpolate(&self, k: usize) -> Peak {
        let a = &self.amplitude;
        let at_bin = Peak {
            frequency_hz: self.frequency_hz[k],
            amplitude: a[k],
        };
        if k == 0 || k + 1 >= a.len() || a[k - 1] <= 0.0 || a[k + 1] <= 0.0 {
            return at_bin;
        }
        let (l, c, r) = (a[k - 1].ln(), a[k].ln(), a[k + 1].ln());
        let denom = l - 2.0 * c + r;
        if denom >= 0.0 {
            return at_bin;
        }
        let d = (0.5 * (l - r) / denom).clamp(-0.5, 0.5);
        Peak {
            frequency_hz: (k as f64 + d) * self.df,
            amplitude: a[k] / hann_lobe(d),
        }
    }
}

/// The Hann window's normalised main lobe |W(d)| / |W(0)| at `d` bins from its centre:
/// sinc(d) / (1 - d^2), with sinc(d) = sin(pi d) / (pi d).
fn hann_lobe(d: f64) -> f64 {
    if d.abs() < 1e-12 {
        return 1.0;
    }
    let x = std::f64::consts::PI * d;
    (x.sin() / x) / (1.0 - d * d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hann_lobe_shape() {
        // Half a bin off: sinc(0.5) / 0.75 = (2 / pi) / 0.75 (the 1.42 dB scalloping loss).
        let expected = (2.0 / std::f64::consts::PI) / 0.75;
        assert!((hann_lobe(0.5) - expected).abs() < 1e-15);
        assert!((20.0 * hann_lobe(0.5).log10() + 1.4236).abs() < 1e-3);
        assert_eq!(hann_lobe(0.0), 1.0);
    }

    #[test]
    fn window_bounds_are_inclusive() {
        let t = [0.0, 0.1, 0.2, 0.3, 0.4];
        assert_eq!(window_range(&t, Some(0.1), Some(0.3)), 1..4);
        assert_eq!(window_range(&t, None, None), 0..5);
        assert_eq!(window_range(&t, Some(0.5), Some(0.1)), 5..5);
    }
}
