//! The coarse dam breaks: no fluid particle through a wall, and a blow-up that keeps the
//! state before it. (The fronts against Martin & Moyce are the CLI's tests, which read the
//! data.)

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;
use common::run_case;

const G: f64 = 9.81;

/// At the shipped artificial viscosity. (At 0.01 the walls hold only by a margin within
/// round-off, docs/schemes.md: summed in another order, a particle of a thin sheet landing on
/// the floor ends 0.48 mm beyond it. That is not a property to assert.)
#[test]
fn coarse_impact_keeps_every_particle_inside_the_tank() {
    coarse_impact_holds("physics.viscosity.artificial=0.1");
}

fn coarse_impact_holds(alpha: &str) {
    let run = run_case("dam_break_pressure", &["resolution.dp=0.01", alpha]);
    assert!(
        run.report.max_wall_penetration <= 0.0,
        "{alpha}: a fluid particle got {} m beyond a wall face",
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
