//! Crespo, Gomez-Gesteira & Dalrymple 2007 dynamic boundary particles: walls carry a density
//! from the continuity equation over their fluid neighbours and a pressure from the same
//! equation of state, never below rest density.

/// The wall density clamped to at least rho0 (a DBC wall never pulls on the fluid).
#[inline]
pub fn clamp_density(rho: f64, rho0: f64) -> f64 {
    rho.max(rho0)
}
