//! Flows with exact solutions: the start-up of plane Poiseuille flow in a periodic channel
//! (Morris, Fox & Zhu 1997) against its series solution.

use sphlab::case::{Case, Override};
use sphlab::kernel::WendlandC2;
use sphlab::simulation::Simulation;
use std::f64::consts::PI;
use std::path::Path;

/// The channel of cases/poiseuille.toml: width, viscosity, body force, u_max = F L^2 / (8 nu).
const L: f64 = 1e-3;
const NU: f64 = 1e-6;
const F: f64 = 1e-4;
const U_MAX: f64 = F * L * L / (8.0 * NU);

/// u(y, t) = F y (L - y) / (2 nu) - sum_n 4 F L^2 / (nu pi^3 m^3) sin(m pi y / L)
/// exp(-m^2 pi^2 nu t / L^2), m = 2n + 1, for t > 0 (the terms fall below 1e-16 of the first
/// long before n = 200 at the times used here).
fn poiseuille(y: f64, t: f64) -> f64 {
    let steady = F / (2.0 * NU) * y * (L - y);
    let transient: f64 = (0..200)
        .map(|n| {
            let m = (2 * n + 1) as f64;
            4.0 * F * L * L / (NU * PI.powi(3) * m.powi(3))
                * (m * PI * y / L).sin()
                * (-m * m * PI * PI * NU * t / (L * L)).exp()
        })
        .sum();
    steady - transient
}

#[test]
fn the_series_solution_starts_at_rest_and_ends_parabolic() {
    // Centre-line values of the series (200 terms) at the three times of the comparison.
    for (t, centre) in [(0.0225, 0.1786), (0.045, 0.3388), (0.1125, 0.6600)] {
        let u = poiseuille(0.5 * L, t) / U_MAX;
        assert!((u - centre).abs() < 1e-4, "t = {t}: {u}");
    }
    // At t -> 0 the sine series of the parabola cancels it (to its truncation, 1e-6 u_max).
    assert!(poiseuille(0.3 * L, 1e-9).abs() < 1e-5 * U_MAX);
    assert!((poiseuille(0.5 * L, 5.0) / U_MAX - 1.0).abs() < 1e-15);
}

/// The mean x-velocity and height of each row of fluid particles (the flow is a pure shear,
/// so the rows of the start lattice stay rows).
fn rows(sim: &Simulation<2, WendlandC2>, across: usize) -> Vec<(f64, f64)> {
    let pt = sim.particles();
    let dp = L / across as f64;
    let mut sums = vec![(0.0, 0.0, 0usize); across];
    for i in 0..pt.n_fluid {
        let k = ((pt.pos[i][1] / dp) as usize).min(across - 1);
        sums[k].0 += pt.pos[i][1];
        sums[k].1 += pt.vel[i][0];
        sums[k].2 += 1;
    }
    sums.iter()
        .map(|&(y, u, n)| (y / n as f64, u / n as f64))
        .collect()
}

/// At 20 particles across (the coarse end of the convergence study) the profile follows the
/// series solution within 1 % of u_max at the three transient times and at steady state
/// (t = 1 s, where the slowest transient mode is 5e-5 of u_max). Without dividing the laminar
/// term by its lattice sum the steady profile is 1 / 0.963 too fast: 4 % high.
#[test]
fn poiseuille_flow_follows_the_series_solution() {
    let across = 20;
    let set = Override::parse(&format!("resolution.dp={}", L / across as f64)).unwrap();
    let case = Case::load(Path::new("../../cases/poiseuille.toml"), &[set]).unwrap();
    let mut sim = Simulation::<2, WendlandC2>::new(&case, WendlandC2::for_dim(2));
    for t in [0.0225, 0.045, 0.1125, 1.0] {
        while sim.time() < t {
            sim.step(t).expect("the channel runs");
        }
        let worst = rows(&sim, across)
            .iter()
            .map(|&(y, u)| (u - poiseuille(y, t)).abs() / U_MAX)
            .fold(0.0, f64::max);
        assert!(
            worst < 0.01,
            "t = {t}: |u - exact| reaches {worst:.4} u_max"
        );
    }
}
