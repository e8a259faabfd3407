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
    fn hydrostatic_density_gives_rho0_g_depth() {
        let eos = Eos::new(EosKind::Tait { gamma: 7.0 }, 1000.0, 22.1);
        let rho = eos.hydrostatic_density(9.81, 0.48);
        assert!((eos.pressure(rho) - 4708.8).abs() < 1e-9);
    }
}
