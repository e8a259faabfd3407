//! Viscous terms of the momentum equation (METHOD.md section 2).

pub mod lo_shao2002;
pub mod monaghan1992;
