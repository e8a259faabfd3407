//! Viscous terms of the momentum equation. A run switches each on in `[physics.viscosity]`;
//! [`Settings`] is that table and [`Viscosity`] the terms it builds, which the pair loop of
//! [`crate::forces`] calls for every fluid pair.

pub mod dalrymple_rogers2006;
pub mod lo_shao2002;
pub mod monaghan1992;

use crate::particles::Vector;
pub use dalrymple_rogers2006::DalrympleRogers2006;
pub use lo_shao2002::LoShao2002;
pub use monaghan1992::Monaghan1992;
use serde::{Deserialize, Serialize};

/// `[physics.viscosity]`: which viscous terms a run has.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Monaghan 1992 artificial viscosity alpha; 0 switches it off.
    pub artificial: f64,
    /// Lo & Shao 2002 laminar viscosity with the fluid's nu.
    pub laminar: bool,
    /// Dalrymple & Rogers 2006 sub-particle-scale turbulence (an eddy viscosity on top of the
    /// laminar term, as DualSPHysics's "laminar+SPS").
    pub sps: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            artificial: 0.01,
            laminar: false,
            sps: false,
        }
    }
}

impl Settings {
    /// The first setting that is out of range: its key in the table and what is allowed.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if !(self.artificial.is_finite() && self.artificial >= 0.0) {
            return Err((
                "artificial",
                format!(
                    "must be a finite number >= 0 (got {}); 0 switches it off",
                    self.artificial
                ),
            ));
        }
        Ok(())
    }

    /// The terms of a run with sound speed `c0`, kinematic viscosity `nu`, particle spacing
    /// `dp` and the laminar term's lattice sum `laplacian`
    /// ([`crate::kernel::LatticeSums::laplacian`]).
    pub fn terms(&self, c0: f64, nu: f64, dp: f64, laplacian: f64) -> Viscosity {
        Viscosity {
            artificial: (self.artificial > 0.0).then(|| Monaghan1992::new(self.artificial, c0)),
            laminar: self.laminar.then(|| LoShao2002::new(nu, laplacian)),
            sps: self.sps.then(|| DalrympleRogers2006::new(dp)),
        }
    }
}

/// A run's viscous terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viscosity {
    /// Monaghan's artificial viscosity, a pressure-like term Pi_ij of approaching pairs.
    pub artificial: Option<Monaghan1992>,
    /// Lo & Shao's laminar term.
    pub laminar: Option<LoShao2002>,
    /// The SPS turbulence stress.
    pub sps: Option<DalrympleRogers2006>,
}

/// What a viscous pair term reads of fluid particle i and neighbour j.
#[derive(Clone, Copy, Debug)]
pub struct Pair<const D: usize> {
    /// r_ij = r_i - r_j.
    pub r_ij: Vector<D>,
    /// |r_ij|^2.
    pub r2: f64,
    /// eta^2 = 0.01 h^2.
    pub eta2: f64,
    /// v_ij (for a wall neighbour, against its no-slip velocity).
    pub v_ij: Vector<D>,
    /// rho_i.
    pub rho_i: f64,
    /// rho_j.
    pub rho_j: f64,
    /// m_j as the momentum sums see it.
    pub mass_j: f64,
    /// The uncorrected kernel gradient grad_i W_ij.
    pub grad: Vector<D>,
}

impl Viscosity {
    /// The pressure-like term added to p_i / rho_i^2 + p_j / rho_j^2, for a pair with
    /// mu_ij = h v_ij . r_ij / (r^2 + eta^2): zero without an artificial viscosity, and for
    /// pairs moving apart.
    #[inline]
    pub fn pi(&self, mu: f64, rho_i: f64, rho_j: f64) -> f64 {
        match &self.artificial {
            Some(av) => av.pi(mu, rho_i, rho_j),
            None => 0.0,
        }
    }
}
