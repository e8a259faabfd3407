//! The coarse dam breaks (CASES.md sections 2 and 3): the surge front against Martin & Moyce
//! 1952 Table 2, and no fluid particle through a wall.

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;
use common::{data, run_case};
use sphlab::reference::{interpolate, Table};

const A: f64 = 0.05715;
const G: f64 = 9.81;

/// RMS of Z - Z_exp at Martin & Moyce's Table 2 times.
fn front_rms(run: &common::Run) -> f64 {
    let (t, x): (Vec<f64>, Vec<f64>) = run.series("front").into_iter().unzip();
    let scale = (2.0 * G / A).sqrt();
    let big_t: Vec<f64> = t.iter().map(|t| t * scale).collect();
    let z: Vec<f64> = x.iter().map(|x| x / A).collect();
    let table = Table::read(&data(
        "martin_moyce_1952_n2-2_a2.25in_front_table2_ocellaris.csv",
    ))
    .unwrap();
    let (t_exp, z_exp) = (table.column("T").unwrap(), table.column("Z").unwrap());
    let squares: f64 = t_exp
        .iter()
        .zip(&z_exp)
        .map(|(&te, &ze)| (interpolate(&big_t, &z, te) - ze).powi(2))
        .sum();
    (squares / t_exp.len() as f64).sqrt()
}

#[test]
fn coarse_front_follows_martin_moyce_and_stays_inside() {
    let run = run_case("dam_break_front", &["resolution.dp=0.0028575"]);
    assert_eq!(run.report.fluid_particles, 20 * 40, "dp = a / 20");
    let rms = front_rms(&run);
    assert!(rms < 0.15, "RMS |Z - Z_exp| = {rms}");
    let heights: Vec<f64> = run.series("height").into_iter().map(|(_, h)| h).collect();
    assert!(
        heights.last().unwrap() < &(0.6 * heights[0]),
        "the column collapses"
    );
    assert!(
        run.report.max_wall_penetration <= 0.0,
        "a fluid particle got {} m beyond a wall face",
        run.report.max_wall_penetration
    );
}

/// The one-evaluation Verlet scheme gives the symplectic front (RMS 0.087 against 0.0875 at
/// this dp) in as many steps, each half the work.
#[test]
fn verlet_front_follows_martin_moyce() {
    let run = run_case(
        "dam_break_front",
        &["resolution.dp=0.0028575", "physics.integrator=verlet"],
    );
    assert_eq!(run.report.integrator, "verlet");
    let rms = front_rms(&run);
    assert!(rms < 0.1, "RMS |Z - Z_exp| = {rms}");
    assert!(run.report.max_wall_penetration <= 0.0);
    assert!(run.report.max_mass_error < 1e-12);
}

#[test]
fn coarse_impact_keeps_every_particle_inside_the_tank() {
    let run = run_case("dam_break_pressure", &["resolution.dp=0.01"]);
    assert!(
        run.report.max_wall_penetration <= 0.0,
        "a fluid particle got {} m beyond a wall face",
        run.report.max_wall_penetration
    );
    assert!(run.report.max_mass_error < 1e-12);
    let peak = run
        .series("S2_15mm")
        .into_iter()
        .map(|(_, p)| p)
        .fold(0.0, f64::max);
    assert!(
        peak > 1000.0 * G * 0.3,
        "the surge hits the far wall (peak {peak} Pa)"
    );
}

/// A sound speed of 0.01 m/s makes the coarse front case fail, a particle pushed through the
/// floor by about 0.15 s: the state the run keeps for the snapshot is the one before the
/// failing step, finite and in the tank.
#[test]
fn a_blow_up_keeps_the_state_before_the_failing_step() {
    use sphlab::kernel::WendlandC2;
    use sphlab::simulation::Simulation;
    for integrator in ["symplectic", "verlet"] {
        let choice = format!("physics.integrator={integrator}");
        let case = common::load_case(
            "dam_break_front",
            &[
                "resolution.dp=0.0028575",
                "fluid.coef_sound=0.01",
                "time.end=0.2",
                &choice,
            ],
        );
        let mut sim = Simulation::<2, _>::new(&case, WendlandC2::for_dim(2));
        let failure = loop {
            match sim.step(case.end_time) {
                Ok(()) => assert!(sim.time() < case.end_time, "{integrator}: no blow-up"),
                Err(e) => break e,
            }
        };
        let (t, good) = sim.last_good();
        assert!(
            t < failure.time,
            "{integrator}: last good t = {t}, failure at {}",
            failure.time
        );
        let i = failure.particle;
        let x = good.pos[i];
        assert!(x.iter().all(|c| c.is_finite()), "{integrator}: {x:?}");
        assert!(
            x[0] > -0.01 && x[0] < 0.4572 + 0.01 && x[1] > -0.01,
            "{integrator}: {x:?} in the tank"
        );
        assert_ne!(
            x,
            sim.particles().pos[i],
            "{integrator}: the failing step moved it"
        );
        assert!(good.rho.iter().all(|r| r.is_finite() && *r > 0.0));
    }
}
