//! The Gaussian kernel truncated at R = 3 and renormalised for the truncation.

use super::{Normalised, Shape};
use std::f64::consts::PI;

/// Support radius of the truncated Gaussian.
const CUT: f64 = 3.0;

/// f(R) = exp(-R^2) on 0 <= R <= 3.
#[derive(Clone, Copy, Debug)]
pub struct Gaussian;

impl Shape for Gaussian {
    fn support(&self) -> f64 {
        CUT
    }

    #[inline]
    fn f(&self, r: f64) -> f64 {
        (-r * r).exp()
    }

    #[inline]
    fn df(&self, r: f64) -> f64 {
        -2.0 * r * (-r * r).exp()
    }

    /// N_1 = sqrt(pi) erf(3); N_2 = pi (1 - e^-9); N_3 = pi^(3/2) erf(3) - 6 pi e^-9.
    fn integral(&self, dim: usize) -> f64 {
        let tail = (-CUT * CUT).exp();
        match dim {
            1 => PI.sqrt() * erf(CUT),
            2 => PI * (1.0 - tail),
            _ => PI.powf(1.5) * erf(CUT) - 2.0 * PI * CUT * tail,
        }
    }
}

impl Normalised for Gaussian {}

/// erf(x) = 2/sqrt(pi) e^(-x^2) sum_n 2^n x^(2n+1) / (1 3 5 ... (2n+1)) (Abramowitz & Stegun
/// 7.1.6): a series of positive terms, so it keeps full precision for the moderate x used here.
fn erf(x: f64) -> f64 {
    let mut term = x;
    let mut sum = x;
    let mut n = 0.0;
    while term > sum * 1e-17 {
        n += 1.0;
        term *= 2.0 * x * x / (2.0 * n + 1.0);
        sum += term;
    }
    2.0 / PI.sqrt() * (-x * x).exp() * sum
}
