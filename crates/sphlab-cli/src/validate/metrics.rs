//! What a validation measures on a series (docs/cases.md): deviations from data at the data's
//! times, the first crossing of a threshold, means, spreads and RMS differences over a window,
//! and the share of a window inside a band.

use sphlab_viz::table::interpolate;

/// A sampled function y(t), t increasing.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Times, increasing.
    pub t: Vec<f64>,
    /// Values.
    pub y: Vec<f64>,
}

/// RMS, mean and largest absolute deviation over a set of points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deviation {
    /// mean (run - data): positive when the run is ahead or above.
    pub bias: f64,
    /// sqrt(mean (run - data)^2).
    pub rms: f64,
    /// max |run - data|.
    pub max: f64,
    /// Number of points compared.
    pub points: usize,
}

impl Series {
    /// The series of `t` and `y`; panics unless they have the same, non-zero length.
    pub fn new(t: Vec<f64>, y: Vec<f64>) -> Self {
        assert_eq!(t.len(), y.len(), "a series needs as many times as values");
        assert!(!t.is_empty(), "a series needs at least one sample");
        Self { t, y }
    }

    /// The value at `t`, linearly interpolated (clamped at the ends).
    pub fn at(&self, t: f64) -> f64 {
        interpolate(&self.t, &self.y, t)
    }

    /// The series in another normalisation: (t * time_scale, y * value_scale).
    pub fn scaled(&self, time_scale: f64, value_scale: f64) -> Self {
        Self {
            t: self.t.iter().map(|t| t * time_scale).collect(),
            y: self.y.iter().map(|y| y * value_scale).collect(),
        }
    }

    /// The series with `dt` added to every time.
    pub fn shifted(&self, dt: f64) -> Self {
        Self {
            t: self.t.iter().map(|t| t + dt).collect(),
            y: self.y.clone(),
        }
    }

    /// The samples with t in [lo, hi].
    fn window(&self, lo: f64, hi: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.t
            .iter()
            .zip(&self.y)
            .map(|(&t, &y)| (t, y))
            .filter(move |&(t, _)| t >= lo && t <= hi)
    }

    /// The last time.
    pub fn end(&self) -> f64 {
        self.t[self.t.len() - 1]
    }
}

/// Mean, RMS and largest |run(t_k) - y_k| over the data points (t_k, y_k) within the run's time span;
/// `None` when no point is.
pub fn deviation_at(run: &Series, data: &[(f64, f64)]) -> Option<Deviation> {
    let (t0, t1) = (run.t[0], run.end());
    let errors: Vec<f64> = data
        .iter()
        .filter(|&&(t, _)| t >= t0 && t <= t1)
        .map(|&(t, y)| run.at(t) - y)
        .collect();
    if errors.is_empty() {
        return None;
    }
    let n = errors.len() as f64;
    Some(Deviation {
        bias: errors.iter().sum::<f64>() / n,
        rms: (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
        max: errors.iter().map(|e| e.abs()).fold(0.0, f64::max),
        points: errors.len(),
    })
}

/// The first time the series exceeds `threshold`, linearly interpolated between the samples
/// either side; `None` if it never does.
pub fn first_above(s: &Series, threshold: f64) -> Option<f64> {
    let k = s.y.iter().position(|&y| y > threshold)?;
    if k == 0 {
        return Some(s.t[0]);
    }
    let (t0, y0, t1, y1) = (s.t[k - 1], s.y[k - 1], s.t[k], s.y[k]);
    Some(t0 + (threshold - y0) / (y1 - y0) * (t1 - t0))
}

/// The largest sample with t in [lo, hi]; `None` if none is.
pub fn max_over(s: &Series, lo: f64, hi: f64) -> Option<f64> {
    s.window(lo, hi).map(|(_, y)| y).reduce(f64::max)
}

/// The mean of the samples with t in [lo, hi] (uniform sampling: the time mean).
pub fn mean_over(s: &Series, lo: f64, hi: f64) -> Option<f64> {
    let (n, sum) = s
        .window(lo, hi)
        .fold((0usize, 0.0), |(n, sum), (_, y)| (n + 1, sum + y));
    (n > 0).then(|| sum / n as f64)
}

/// The standard deviation of the samples with t in [lo, hi].
pub fn std_over(s: &Series, lo: f64, hi: f64) -> Option<f64> {
    let mean = mean_over(s, lo, hi)?;
    let (n, sum) = s.window(lo, hi).fold((0usize, 0.0), |(n, sum), (_, y)| {
        (n + 1, sum + (y - mean) * (y - mean))
    });
    Some((sum / n as f64).sqrt())
}

/// sqrt(mean (run - reference)^2) over the run's samples with t in [lo, hi], the reference
/// interpolated at the run's times.
pub fn rms_against(run: &Series, reference: &Series, lo: f64, hi: f64) -> Option<f64> {
    let (n, sum) = run.window(lo, hi).fold((0usize, 0.0), |(n, sum), (t, y)| {
        let d = y - reference.at(t);
        (n + 1, sum + d * d)
    });
    (n > 0).then(|| (sum / n as f64).sqrt())
}

/// The mean crest-to-trough height of a wave record: over each whole period [lo + k period,
/// lo + (k + 1) period] inside [lo, hi] and the record, the largest sample less the smallest,
/// averaged; `None` when no whole period with 3 samples or more fits.
pub fn wave_height(s: &Series, lo: f64, hi: f64, period: f64) -> Option<f64> {
    let hi = hi.min(s.end());
    let periods = ((hi - lo) / period + 1e-9).floor().max(0.0) as usize;
    let heights: Vec<f64> = (0..periods)
        .filter_map(|k| {
            let start = lo + k as f64 * period;
            let (n, min, max) = s.window(start, start + period).fold(
                (0usize, f64::INFINITY, f64::NEG_INFINITY),
                |(n, a, b), (_, y)| (n + 1, a.min(y), b.max(y)),
            );
            (n >= 3).then_some(max - min)
        })
        .collect();
    (!heights.is_empty()).then(|| heights.iter().sum::<f64>() / heights.len() as f64)
}

/// The share of a record's half range, (max - min) / 2, that it must fall below its mean
/// before an up-crossing counts again: jitter about the mean makes no extra crossings.
pub const CROSSING_HYSTERESIS: f64 = 0.1;

/// The times in [lo, hi] at which the series crosses its mean over [lo, hi] upwards, each
/// interpolated linearly between the samples either side; after one, the next counts only
/// once the series has fallen [`CROSSING_HYSTERESIS`] of its half range below the mean.
pub fn up_crossings(s: &Series, lo: f64, hi: f64) -> Vec<f64> {
    let Some(mean) = mean_over(s, lo, hi) else {
        return Vec::new();
    };
    let samples: Vec<(f64, f64)> = s.window(lo, hi).collect();
    let (min, max) = samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &(_, y)| {
            (a.min(y), b.max(y))
        });
    let low = mean - CROSSING_HYSTERESIS * 0.5 * (max - min);
    // Armed only from below the band: a record starting just under the mean on a fall would
    // otherwise count a jitter back above it as a crossing.
    let mut armed = samples.first().is_some_and(|&(_, y)| y < low);
    let mut out = Vec::new();
    for w in samples.windows(2) {
        let ((t0, y0), (t1, y1)) = (w[0], w[1]);
        if y0 < low {
            armed = true;
        }
        if armed && y0 < mean && y1 >= mean {
            out.push(t0 + (mean - y0) / (y1 - y0) * (t1 - t0));
            armed = false;
        }
    }
    out
}

/// The mean delay from each up-crossing of `a` to the next up-crossing of `b` within one
/// `period` (the time a wave takes from gauge a to gauge b), over [lo, hi].
pub fn crossing_lag(a: &Series, b: &Series, lo: f64, hi: f64, period: f64) -> Option<f64> {
    let later = up_crossings(b, lo, hi);
    let lags: Vec<f64> = up_crossings(a, lo, hi)
        .into_iter()
        .filter_map(|ta| later.iter().find(|&&tb| tb > ta).map(|tb| tb - ta))
        .filter(|&lag| lag < period)
        .collect();
    (!lags.is_empty()).then(|| lags.iter().sum::<f64>() / lags.len() as f64)
}

/// The least-squares slope of y over x of `points` (x, y); `None` with fewer than two
/// points or when all x are equal.
pub fn slope(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let (mx, my) = (
        points.iter().map(|p| p.0).sum::<f64>() / n,
        points.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The least-squares slope of ln y over t of `points` (t, y), leaving out y <= 0: the rate
/// of an exponential.
pub fn log_slope(points: impl Iterator<Item = (f64, f64)>) -> Option<f64> {
    let logs: Vec<(f64, f64)> = points
        .filter(|&(_, y)| y > 0.0)
        .map(|(t, y)| (t, y.ln()))
        .collect();
    slope(&logs)
}

/// The share of the run's samples with t in [lo, hi] that lie within [lower(t), upper(t)].
pub fn share_inside(run: &Series, lower: &Series, upper: &Series, lo: f64, hi: f64) -> Option<f64> {
    let (n, inside) = run
        .window(lo, hi)
        .fold((0usize, 0usize), |(n, inside), (t, y)| {
            let within = y >= lower.at(t) && y <= upper.at(t);
            (n + 1, inside + usize::from(within))
        });
    (n > 0).then(|| inside as f64 / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sampled(f: impl Fn(f64) -> f64, t1: f64, n: usize) -> Series {
        let t: Vec<f64> = (0..=n).map(|k| t1 * k as f64 / n as f64).collect();
        let y = t.iter().map(|&t| f(t)).collect();
        Series::new(t, y)
    }

    /// A line's slope exactly, scattered points' sxy / sxx; one point or one x has none.
    #[test]
    fn slope_is_least_squares() {
        let line: Vec<(f64, f64)> = (0..5).map(|k| (k as f64, 3.0 - 0.5 * k as f64)).collect();
        assert!((slope(&line).unwrap() + 0.5).abs() < 1e-15);
        let scattered = [(0.0, 1.0), (1.0, 0.0), (2.0, 3.0), (3.0, 2.0)];
        // x and y means 1.5: sxy = 3, sxx = 5.
        assert!((slope(&scattered).unwrap() - 0.6).abs() < 1e-15);
        assert_eq!(slope(&[(1.0, 2.0)]), None);
        assert_eq!(slope(&[(1.0, 2.0), (1.0, 3.0)]), None);
        // An exponential's rate, its zero samples left out.
        let decay = (0..5).map(|k| {
            (
                f64::from(k),
                if k == 2 {
                    0.0
                } else {
                    (-0.7 * f64::from(k)).exp()
                },
            )
        });
        assert!((log_slope(decay).unwrap() + 0.7).abs() < 1e-14);
    }

    #[test]
    fn deviation_at_data_times_uses_only_points_in_the_run() {
        let run = sampled(|t| 2.0 * t, 1.0, 10);
        // run - data = -0.1, +0.2 and -0.2; the point at t = 2 lies past the run and is not
        // compared.
        let data = [(0.25, 0.6), (0.5, 0.8), (0.75, 1.7), (2.0, 0.0)];
        let d = deviation_at(&run, &data).unwrap();
        assert_eq!(d.points, 3);
        assert!((d.rms - ((0.01 + 0.04 + 0.04) / 3.0f64).sqrt()).abs() < 1e-12);
        assert!((d.max - 0.2).abs() < 1e-12);
        assert!((d.bias - (-0.1 + 0.2 - 0.2) / 3.0).abs() < 1e-12);
        assert_eq!(deviation_at(&run, &[(5.0, 1.0)]), None);
    }

    #[test]
    fn arrival_is_the_interpolated_first_crossing() {
        let s = Series::new(vec![0.0, 1.0, 2.0, 3.0], vec![0.0, 0.0, 1.0, 0.0]);
        assert!((first_above(&s, 0.1).unwrap() - 1.1).abs() < 1e-12);
        assert_eq!(first_above(&s, 5.0), None);
        let ramp = sampled(|t| t * t, 2.0, 2000);
        assert!((first_above(&ramp, 1.0).unwrap() - 1.0).abs() < 1e-6);
    }

    /// A sampled wave 0.3 + (H / 2) sin(2 pi (t - x / c) / T) at two gauges: its height, its
    /// up-crossings and the lag x / c come back to the sampling's interpolation error.
    #[test]
    fn a_wave_record_gives_its_height_and_its_travel_time() {
        let (height, period, celerity) = (0.05, 1.0, 1.373);
        let gauge = |x: f64| {
            let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
            let y = t
                .iter()
                .map(|&t| {
                    0.3 + 0.5
                        * height
                        * (2.0 * std::f64::consts::PI * (t - x / celerity) / period).sin()
                })
                .collect();
            Series::new(t, y)
        };
        let (near, far) = (gauge(1.5), gauge(2.5));
        let h = wave_height(&near, 5.0, 10.0, period).unwrap();
        // 100 samples a period find the crests to 1 - cos(pi / 100) of H / 2.
        assert!((h / height - 1.0).abs() < 5e-4, "{h}");
        // The crossings are of the window's sample mean, which the extra end sample of 501
        // moves by up to (H / 2) / 501, 3e-4 s of the wave's rise.
        let ups = up_crossings(&near, 5.0, 10.0);
        assert_eq!(ups.len(), 5);
        let phase = 1.5 / celerity;
        for (k, t) in ups.iter().enumerate() {
            let exact = 5.0 + (phase - 5.0).rem_euclid(1.0) + k as f64;
            assert!((t - exact).abs() < 5e-4, "{t} vs {exact}");
        }
        let lag = crossing_lag(&near, &far, 5.0, 10.0, period).unwrap();
        assert!((lag - 1.0 / celerity).abs() < 5e-4, "{lag}");
        // Jitter of 6 % of H at 25 Hz, steeper than the wave where it crosses the mean,
        // crosses it many times on every rise; the hysteresis keeps one crossing a period.
        let jittery = Series::new(
            near.t.clone(),
            near.t
                .iter()
                .zip(&near.y)
                .map(|(&t, &y)| y + 0.06 * height * (2.0 * std::f64::consts::PI * 25.0 * t).sin())
                .collect(),
        );
        let mean = mean_over(&jittery, 5.0, 10.0).unwrap();
        let samples: Vec<(f64, f64)> = jittery.window(5.0, 10.0).collect();
        let naive = samples
            .windows(2)
            .filter(|w| w[0].1 < mean && w[1].1 >= mean)
            .count();
        assert!(naive > 5, "the jitter crosses the mean more often: {naive}");
        assert_eq!(up_crossings(&jittery, 5.0, 10.0).len(), 5);
        // A window opening at the down-crossing near t = 5.59 s, inside the band: the jitter
        // back above the mean there is no crossing (the first rise is at 6.08 s).
        let late = up_crossings(&jittery, 5.59, 10.0);
        assert_eq!(late.len(), 4, "{late:?}");
        assert!(late[0] > 6.0, "{late:?}");
        assert!(wave_height(&near, 5.0, 5.5, period).is_none());
        // A window past the record's end has no whole period in it.
        assert!(wave_height(&near, 9.5, 12.0, period).is_none());
    }

    #[test]
    fn mean_and_spread_over_a_window() {
        let s = sampled(
            |t| (2.0 * std::f64::consts::PI * t).sin() + 3.0,
            10.0,
            10_000,
        );
        assert!((mean_over(&s, 2.0, 3.0).unwrap() - 3.0).abs() < 1e-3);
        let sd = std_over(&s, 2.0, 3.0).unwrap();
        assert!(
            (sd - 0.5f64.sqrt()).abs() < 1e-3,
            "a sine's RMS is 1/sqrt(2): {sd}"
        );
        assert_eq!(mean_over(&s, 20.0, 30.0), None);
    }

    #[test]
    fn rms_against_and_share_inside_a_band() {
        let reference = sampled(|t| t, 10.0, 10);
        let run = sampled(|t| t + if t < 5.0 { 0.5 } else { -2.0 }, 10.0, 1000);
        let rms = rms_against(&run, &reference, 2.0, 8.0).unwrap();
        // 300 samples in [2, 5) off by 0.5, 301 in [5, 8] off by 2.
        let expected = ((300.0 * 0.25 + 301.0 * 4.0) / 601.0f64).sqrt();
        assert!((rms - expected).abs() < 1e-12, "{rms} vs {expected}");
        let lower = sampled(|t| t - 1.0, 10.0, 10);
        let upper = sampled(|t| t + 1.0, 10.0, 10);
        let share = share_inside(&run, &lower, &upper, 2.0, 8.0).unwrap();
        assert!((share - 300.0 / 601.0).abs() < 1e-12, "{share}");
    }

    #[test]
    fn scaling_maps_into_the_data_normalisation() {
        let s = Series::new(vec![0.0, 0.5], vec![1.0, 2.0]).scaled(2.0, 10.0);
        assert_eq!(s, Series::new(vec![0.0, 1.0], vec![10.0, 20.0]));
    }
}
