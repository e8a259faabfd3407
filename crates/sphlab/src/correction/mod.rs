//! Kernel gradient correction (METHOD.md section 2).

pub mod bonet_lok1999;
