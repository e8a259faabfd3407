//! Fourtakas, Dominguez, Vacondio & Rogers 2019 delta-SPH: diffusion acts on the dynamic part
//! of the density only, so that a still tank stays still.

use crate::eos::Eos;

/// rho_H(y_j) - rho_H(y_i) with the free surface at y_i (it cancels): the density whose
/// pressure is rho0 g (y_i - y_j), less rho0.
#[inline]
pub fn hydrostatic_part(eos: &Eos, gravity: f64, y_i: f64, y_j: f64) -> f64 {
    eos.hydrostatic_density(gravity, y_i - y_j) - eos.rho0()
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
        // Linearised: rho0^2 g (y_i - y_j) / (gamma B) = rho0 g dy / c0^2.
        let linear = 1000.0 * g * 0.02 / (22.1 * 22.1);
        assert!((part / linear - 1.0).abs() < 1e-3, "{part} vs {linear}");
        assert!(hydrostatic_part(&eos, g, y_i, y_i).abs() < 1e-12);
    }
}
