//! A dam break that blows up keeps the state before it. (Walls holding, the impact and the
//! front against experiment are the CLI's tests of `sphlab validate --quick`, which read the
//! data.)

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;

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
