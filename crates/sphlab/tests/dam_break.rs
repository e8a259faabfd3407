//! A dam break that blows up keeps the state before it; particle shifting keeps a breaking
//! column's particles apart. (Walls holding, the impact and the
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

/// The closest pair of fluid particles over dp for the coarse front case (a/20) run to T = 2
/// with `sets`; asserts that no particle got beyond a wall face.
fn closest_pair(sets: &[&str]) -> f64 {
    use sphlab::kernel::WendlandC2;
    use sphlab::simulation::Simulation;
    let mut all = vec!["resolution.dp=0.0028575", "time.end=0.108"];
    all.extend(sets);
    let case = common::load_case("dam_break_front", &all);
    common::on_one_thread(|| {
        let mut sim = Simulation::<2, _>::new(&case, WendlandC2::for_dim(2));
        while sim.time() < case.end_time {
            sim.step(case.end_time).unwrap();
        }
        let pt = sim.particles();
        let fluid = &pt.pos[..pt.n_fluid];
        let closest = fluid
            .iter()
            .enumerate()
            .flat_map(|(i, a)| fluid[i + 1..].iter().map(move |b| (a - b).norm()))
            .fold(f64::INFINITY, f64::min);
        assert!(sim.max_wall_penetration() <= 0.0, "{sets:?}");
        closest / case.dp
    })
}

/// Particle shifting keeps the particles of a breaking column apart: at T = 2 the closest pair
/// of the coarse front is more than dp / 2 apart with it (0.87 dp) and closer without it
/// (0.20 dp), and no particle is beyond a wall.
#[test]
fn shifting_keeps_the_particles_apart_and_inside() {
    let plain = closest_pair(&[]);
    let shifted = closest_pair(&["physics.shifting=sun2017"]);
    assert!(
        shifted > 0.5 && plain < 0.5,
        "closest pair {shifted} dp shifted, {plain} dp plain"
    );
}
