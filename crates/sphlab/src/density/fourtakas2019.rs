//! Fourtakas, Dominguez, Vacondio & Rogers 2019 delta-SPH: diffusion acts on the dynamic part
//! of the density only, so that a still tank stays still.

use crate::eos::Eos;

/// rho_H(y_j) - rho_H(y_i) with the free surface at y_i (it cancels): the density whose
/// pressure is rho0 g (y_i - y_j), less rho0.
#[inline]
pub fn hydrostatic_part(eos: &Eos, gravity: f64, y_i: f64, y_j: f64) -> f64 {
    eos.hydrostatic_excess(gravity, y_i - y_j)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::EosKind;

    #[test]
    fn hydrostatic_part_matches_rho_h_difference_in_a_column() {
        let eos = Eos::new(EosKind::Tait { gamma: 7.0 }, 1000.0, 22.1);
        let (g, y_i, y_j) = (9.81, 0.30, 0.28);
        let part = hydrostatic_part(&eos, g, y_i, y_j);
        // Tait: rho_H = rho0 (1 + rho0 g dy / B)^(1/7), B = c0^2 rho0 / 7.
        let b = 22.1 * 22.1 * 1000.0 / 7.0;
        let exact = 1000.0 * ((1.0 + 1000.0 * g * 0.02 / b).powf(1.0 / 7.0) - 1.0);
        assert!((part - exact).abs() < 1e-12, "{part} vs {exact}");
        // Linearised, rho0 g dy / c0^2, to first order in p / B = 2.8e-3: the second-order
        // term is (gamma - 1) / (2 gamma) p / B = 1.2e-3 relative.
        let linear = 1000.0 * g * 0.02 / (22.1 * 22.1);
        assert!((part / linear - 1.0).abs() < 1.5e-3, "{part} vs {linear}");
        assert!(hydrostatic_part(&eos, g, y_i, y_i).abs() < 1e-12);
    }
}
