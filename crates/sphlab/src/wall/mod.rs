//! Wall particles (METHOD.md section 3): the values they show the fluid.

pub mod adami2012;
pub mod dbc_crespo2007;
