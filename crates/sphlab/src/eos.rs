//! Equations of state of weakly compressible SPH (METHOD.md section 2).

use crate::case::EosKind;

/// Pressure as a function of density, and its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Eos {
    /// Tait (Batchelor 1967; Monaghan 1994): p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma.
    Tait {
        /// Reference density.
        rho0: f64,
        /// B = c0^2 rho0 / gamma.
        b: f64,
        /// The exponent gamma.
        gamma: f64,
    },
    /// Linear: p = c0^2 (rho - rho0).
    Linear {
        /// Reference density.
        rho0: f64,
        /// c0^2.
        c2: f64,
    },
}

impl Eos {
    /// The equation of state of `kind` with sound speed `c0` and reference density `rho0`.
    pub fn new(kind: EosKind, rho0: f64, c0: f64) -> Self {
        match kind {
            EosKind::Tait { gamma } => Self::Tait {
                rho0,
                b: c0 * c0 * rho0 / gamma,
                gamma,
            },
            EosKind::Linear => Self::Linear { rho0, c2: c0 * c0 },
        }
    }

    /// Reference density rho0.
    pub fn rho0(&self) -> f64 {
        match *self {
            Self::Tait { rho0, .. } | Self::Linear { rho0, .. } => rho0,
        }
    }

    /// p(rho).
    #[inline]
    pub fn pressure(&self, rho: f64) -> f64 {
        match *self {
            Self::Tait { rho0, b, gamma } => b * ((rho / rho0).powf(gamma) - 1.0),
            Self::Linear { rho0, c2 } => c2 * (rho - rho0),
        }
    }

    /// rho(p), the inverse of [`Eos::pressure`].
    #[inline]
    pub fn density(&self, p: f64) -> f64 {
        match *self {
            Self::Tait { rho0, b, gamma } => rho0 * (1.0 + p / b).powf(1.0 / gamma),
            Self::Linear { rho0, c2 } => rho0 + p / c2,
        }
    }

    /// rho_H at `depth` below the free surface: the density whose pressure is rho0 g depth
    /// (METHOD.md sections 2 and 4).
    #[inline]
    pub fn hydrostatic_density(&self, gravity: f64, depth: f64) -> f64 {
        self.density(self.rho0() * gravity * depth)
    }

    /// The height that water of mass-depth `depth` (mass per area / rho0) occupies at rest,
    /// compressed by its own weight: the integral of rho0 / rho_H(s) over s from 0 to `depth`.
    /// With a = rho0 g / B and q = 1 - 1/gamma it is ((1 + a d)^q - 1) / (a q) for Tait and
    /// (c0^2 / g) ln(1 + g d / c0^2) for the linear law. A lattice of particles of mass
    /// rho0 dp^d carries the density rho_H only where its rows sit this close (METHOD.md
    /// section 4).
    pub fn compressed_height(&self, gravity: f64, depth: f64) -> f64 {
        if gravity * depth == 0.0 {
            return depth;
        }
        match *self {
            Self::Tait { rho0, b, gamma } => {
                let (a, q) = (rho0 * gravity / b, 1.0 - 1.0 / gamma);
                ((a * depth).ln_1p() * q).exp_m1() / (a * q)
            }
            Self::Linear { c2, .. } => c2 / gravity * (gravity * depth / c2).ln_1p(),
        }
    }

    /// rho_H(depth) - rho0 without a power function for the small depths of a kernel support,
    /// where it is called per particle pair: for Tait, rho0 [(1 + x)^(1/gamma) - 1] with
    /// x = rho0 g depth / B, by the binomial series to x^5 when |x| < 0.01 (truncation below
    /// 2e-11 relative), the power function otherwise.
    #[inline]
    pub fn hydrostatic_excess(&self, gravity: f64, depth: f64) -> f64 {
        match *self {
            Self::Tait { rho0, b, gamma } => {
                let x = rho0 * gravity * depth / b;
                if x.abs() >= 0.01 {
                    return rho0 * ((1.0 + x).powf(1.0 / gamma) - 1.0);
                }
                let s = 1.0 / gamma;
                let series = 1.0
                    + (s - 1.0) / 2.0
                        * x
                        * (1.0
                            + (s - 2.0) / 3.0
                                * x
                                * (1.0 + (s - 3.0) / 4.0 * x * (1.0 + (s - 4.0) / 5.0 * x)));
                rho0 * s * x * series
            }
            Self::Linear { rho0, c2 } => rho0 * gravity * depth / c2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn density_inverts_pressure_for_both_laws() {
        for kind in [EosKind::Tait { gamma: 7.0 }, EosKind::Linear] {
            let eos = Eos::new(kind, 1000.0, 22.1);
            for rho in [990.0, 1000.0, 1003.7, 1020.0] {
                let back = eos.density(eos.pressure(rho));
                assert!((back - rho).abs() < 1e-9, "{kind:?}: {rho} -> {back}");
            }
            assert_eq!(eos.pressure(1000.0), 0.0);
        }
    }

    #[test]
    fn tait_stiffness_is_c0_squared_at_rest() {
        // dp/drho at rho0 is c0^2 for both laws: B gamma / rho0 = c0^2.
        let c0 = 22.1;
        for kind in [EosKind::Tait { gamma: 7.0 }, EosKind::Linear] {
            let eos = Eos::new(kind, 1000.0, c0);
            let d = 1e-4;
            let slope = (eos.pressure(1000.0 + d) - eos.pressure(1000.0 - d)) / (2.0 * d);
            assert!((slope / (c0 * c0) - 1.0).abs() < 1e-8, "{kind:?}: {slope}");
        }
    }

    #[test]
    fn the_hydrostatic_excess_series_matches_the_power_function() {
        for kind in [EosKind::Tait { gamma: 7.0 }, EosKind::Linear] {
            for c0 in [5.0, 22.1, 44.3] {
                let eos = Eos::new(kind, 1000.0, c0);
                for depth in [-0.05, -0.03, -1e-3, 0.0, 2e-4, 0.013, 0.026, 0.3, 1.5] {
                    let exact = eos.hydrostatic_density(9.81, depth) - 1000.0;
                    let fast = eos.hydrostatic_excess(9.81, depth);
                    let scale = exact.abs().max(1e-300);
                    assert!(
                        (fast - exact).abs() <= 1e-10 * scale + 1e-12,
                        "{kind:?} c0 = {c0}, depth {depth}: {fast} vs {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn compressed_height_integrates_rho0_over_rho_h() {
        // Midpoint quadrature of rho0 / rho_H(s) over [0, depth], 20,000 intervals.
        for kind in [EosKind::Tait { gamma: 7.0 }, EosKind::Linear] {
            for c0 in [5.0, 22.1] {
                let eos = Eos::new(kind, 1000.0, c0);
                for depth in [0.0, 0.01, 0.48, 2.0] {
                    let n = 20_000;
                    let ds = depth / n as f64;
                    let quadrature: f64 = (0..n)
                        .map(|k| 1000.0 / eos.hydrostatic_density(9.81, (k as f64 + 0.5) * ds) * ds)
                        .sum();
                    let closed = eos.compressed_height(9.81, depth);
                    assert!(
                        (closed - quadrature).abs() <= 1e-12 + 1e-9 * depth,
                        "{kind:?} c0 = {c0}, depth {depth}: {closed} vs {quadrature}"
                    );
                    assert!(closed <= depth);
                }
            }
        }
        // Tait at c0 = 10 sqrt(g H), H = 0.5 m: the column stands lower by about its mean
        // compression, rho0 g H^2 / (2 gamma B) = 2.50 mm to first order in rho0 g H / B.
        let c0 = 10.0 * (9.81f64 * 0.5).sqrt();
        let eos = Eos::new(EosKind::Tait { gamma: 7.0 }, 1000.0, c0);
        let drop = 0.5 - eos.compressed_height(9.81, 0.5);
        let first_order = 1000.0 * 9.81 * 0.25 / (2.0 * c0 * c0 * 1000.0);
        assert!(
            (drop / first_order - 1.0).abs() < 0.03,
            "{drop} vs {first_order}"
        );
    }

    #[test]
    fn hydrostatic_density_gives_rho0_g_depth() {
        let eos = Eos::new(EosKind::Tait { gamma: 7.0 }, 1000.0, 22.1);
        let rho = eos.hydrostatic_density(9.81, 0.48);
        assert!((eos.pressure(rho) - 4708.8).abs() < 1e-9);
    }
}
