//! Prescribed wall motion (`[[motion]]`): the walls are where their motion puts them at every
//! step, to the last bit; the fixed walls continue under the room a piston sweeps, so the water
//! that follows it never leaves the tank; a restart with moving walls continues bit for bit;
//! and an accelerating tank's water weighs rho (g + a).

use sphlab::case::{Case, Override};
use sphlab::kernel::WendlandC2;
use sphlab::particles::Vector;
use sphlab::simulation::Simulation;

/// A flume 1 m long with water 0.15 m deep at dp = 0.02 m whose `[[motion]]` tables are
/// `motion`, and the overrides `extra`.
fn flume(motion: &str, walls: &str, extra: &[&str]) -> Case {
    let text = format!(
        r#"
dim = 2
[kernel]
name = "wendland_c2"
[resolution]
dp = 0.02
[time]
end = 1.0
[tank]
size = [1.0, 0.4]
walls = {walls}
[[fluid_block]]
min = [0.0, 0.0]
max = [1.0, 0.16]
{motion}
"#
    );
    let overrides: Vec<Override> = extra
        .iter()
        .map(|s| Override::parse(s).expect("a valid override"))
        .collect();
    Case::parse(&text, "flume.toml", "flume", &overrides).expect("a valid case")
}

const PISTON: &str = r#"
[[motion]]
walls = ["left"]
translation.x = { sinusoid = { amplitude = 0.04, period = 1.0 } }
"#;

fn run_to(sim: &mut Simulation<2, WendlandC2>, until: f64) {
    while sim.time() < until {
        sim.step(until).expect("the run stays sound");
    }
}

/// Every piston particle sits at x0 + (S / 2) sin(2 pi t / T) after every step, bit for bit,
/// with the law's velocity and acceleration; every other wall particle stays where it started;
/// the floor reaches 2 rows (0.04 m) further under the piston's outward stroke, and no water
/// gets through the piston or the floor over its full stroke.
#[test]
fn a_piston_follows_its_stroke_exactly_and_holds_the_water() {
    let case = flume(PISTON, r#"["left", "right", "bottom"]"#, &[]);
    let motion = case.motions[0].motion::<2>();
    let mut sim = Simulation::<2, WendlandC2>::new(&case, WendlandC2::for_dim(2));
    let start = sim.particles().clone();
    let nf = start.n_fluid;
    let layers = case.tank.layers as f64;
    let (dp, thick) = (0.02, layers * 0.02);
    let piston: Vec<usize> = (nf..start.len())
        .filter(|&i| start.pos[i][0] < 0.0 && start.pos[i][1] > 0.0)
        .collect();
    assert_eq!(
        piston.len(),
        case.tank.layers * 20,
        "the piston is its face's layers"
    );
    // The floor under the stroke: layers + 2 rows beyond x = 0.
    let deepest = (nf..start.len())
        .map(|i| start.pos[i][0])
        .fold(f64::INFINITY, f64::min);
    assert!(
        (deepest + thick + 2.0 * dp - 0.5 * dp).abs() < 1e-12,
        "{deepest}"
    );
    let mut steps = 0;
    while sim.time() < 1.0 {
        sim.step(1.0).expect("the flume runs");
        steps += 1;
        let (t, pt) = (sim.time(), sim.particles());
        for i in nf..pt.len() {
            if piston.contains(&i) {
                let placed = motion.place(&start.pos[i], t);
                assert_eq!(pt.pos[i], placed.pos, "particle {i} at t = {t}");
                assert_eq!(pt.wall_vel[i - nf], placed.vel);
                assert_eq!(pt.wall_acc[i - nf], placed.acc);
                let stroke = 0.04 * (2.0 * std::f64::consts::PI * t).sin();
                assert!((pt.pos[i][0] - start.pos[i][0] - stroke).abs() < 1e-15);
            } else {
                assert_eq!(pt.pos[i], start.pos[i], "fixed particle {i} moved");
                assert_eq!(pt.wall_vel[i - nf], Vector::<2>::zeros());
            }
        }
    }
    assert!(steps > 100, "{steps}");
    let pt = sim.particles();
    // The water has followed the piston out and back; it never went through a face.
    assert!(
        sim.max_wall_penetration() < 0.0,
        "{}",
        sim.max_wall_penetration()
    );
    assert!((0..nf).all(|i| pt.pos[i][1] > 0.0));
}

/// A run restored from a checkpoint taken with the walls in mid-motion (a piston on a table
/// law, a rotating tank) continues to the same bits as the run that went straight through,
/// with both integrators.
#[test]
fn a_restart_with_moving_walls_continues_bit_identically() {
    let table = std::env::temp_dir().join(format!("sphlab-moving-{}.csv", std::process::id()));
    let rows: String = (0..=40)
        .map(|k| {
            let t = k as f64 * 0.025;
            format!("{t},{}\n", 0.03 * (5.0 * t).sin() * t)
        })
        .collect();
    std::fs::write(&table, format!("time,x\n{rows}")).unwrap();
    let piston = format!(
        "[[motion]]\nwalls = [\"left\"]\ntranslation.x = {{ table = \"{}\" }}\n",
        table.display()
    );
    let rocking = r#"
[[motion]]
walls = ["left", "right", "bottom"]
rotation = { about = [0.5, 0.1], angle = { sinusoid = { amplitude = 0.05, period = 0.8 } } }
"#;
    for (motion, integrator) in [
        (piston.as_str(), "symplectic"),
        (rocking, "verlet"),
        (rocking, "symplectic"),
    ] {
        let set = format!("physics.integrator={integrator}");
        let case = flume(motion, r#"["left", "right", "bottom"]"#, &[&set]);
        let mut straight = Simulation::<2, WendlandC2>::new(&case, WendlandC2::for_dim(2));
        run_to(&mut straight, 0.2);
        let state = straight.state();
        run_to(&mut straight, 0.35);
        let mut resumed = Simulation::<2, WendlandC2>::new(&case, WendlandC2::for_dim(2));
        resumed.restore(&state).expect("the state is this case's");
        run_to(&mut resumed, 0.35);
        let (a, b) = (straight.particles(), resumed.particles());
        assert_eq!(straight.steps(), resumed.steps(), "{integrator}");
        assert_eq!(a.pos, b.pos, "{integrator}: positions");
        assert_eq!(a.vel, b.vel, "{integrator}: velocities");
        assert_eq!(a.rho, b.rho, "{integrator}: densities");
        assert_eq!(a.wall_vel, b.wall_vel, "{integrator}: wall velocities");
    }
    std::fs::remove_file(&table).ok();
}

/// The mean pressure of a tank's fluid and of its floor's wall particles when it rises at
/// a = g / 2 (its walls and floor on d = a t^2 / 2), against the same tank at rest, over
/// t = 0.15 to 0.3 s: still water in a frame accelerating at a holds rho (g + a) depth, 1.5
/// times its weight at rest, with Adami and DBC walls; the Adami floor extrapolates the same
/// law with g - a_w (with g alone it reads 4 % short of it; the DBC floor's deeper rows keep
/// their start density and carry no such law). Density diffusion is off: Fourtakas's subtracts the
/// hydrostatic density of g, not of g + a, and diffuses the rest (with it the fluid reads
/// 1.49 and the floor 1.47).
#[test]
fn water_in_a_rising_tank_weighs_g_plus_a() {
    let lift = r#"
[[motion]]
walls = ["left", "right", "bottom"]
translation.y = { polynomial = [0.0, 0.0, 2.4525] }
"#;
    let walls = r#"["left", "right", "bottom"]"#;
    let mean_pressures = |motion: &str, wall: &str| {
        let wall = format!("physics.wall=\"{wall}\"");
        let sets = [
            "tank.size=[0.4, 0.4]",
            "fluid_block.0.max=[0.4, 0.16]",
            "time.end=0.3",
            "physics.diffusion=\"none\"",
            &wall,
        ];
        let case = flume(motion, walls, &sets);
        let mut sim = Simulation::<2, WendlandC2>::new(&case, WendlandC2::for_dim(2));
        let floor: Vec<usize> = {
            let pt = sim.particles();
            (pt.n_fluid..pt.len())
                .filter(|&i| pt.pos[i][1] < 0.0 && pt.pos[i][0] > 0.0 && pt.pos[i][0] < 0.4)
                .collect()
        };
        run_to(&mut sim, 0.15);
        let (mut fluid, mut wall, mut samples) = (0.0, 0.0, 0.0);
        while sim.time() < 0.3 {
            sim.step(0.3).expect("the tank runs");
            let pt = sim.particles();
            fluid += pt.p[..pt.n_fluid].iter().sum::<f64>() / pt.n_fluid as f64;
            wall += floor.iter().map(|&i| pt.p[i]).sum::<f64>() / floor.len() as f64;
            samples += 1.0;
        }
        (fluid / samples, wall / samples)
    };
    for wall in ["adami", "dbc"] {
        let (rising, resting) = (mean_pressures(lift, wall), mean_pressures("", wall));
        let fluid = rising.0 / resting.0;
        let floor = rising.1 / resting.1;
        assert!(
            (fluid - 1.5).abs() < 0.015,
            "{wall} fluid: p(a) / p(0) = {fluid}"
        );
        if wall == "adami" {
            assert!(
                (floor - 1.5).abs() < 0.015,
                "{wall} floor: p(a) / p(0) = {floor}"
            );
        }
    }
}

/// A damping zone scales each fluid velocity after the step by exp(-rate xi^2 dt) at the
/// particle, and nothing else: one step of a sloshing flume with a zone over its right half
/// against the same step without it, bit for bit.
#[test]
fn a_damping_zone_relaxes_velocities_by_its_factor_alone() {
    let zone = "[[damping]]\nfrom = [0.5, 0.0]\nto = [1.0, 0.0]\nrate = 40.0\n";
    let moving_block = ["fluid_block.0.velocity=[0.3, 0.0]"];
    let damped_case = flume(zone, r#"["left", "right", "bottom"]"#, &moving_block);
    let plain_case = flume("", r#"["left", "right", "bottom"]"#, &moving_block);
    let mut damped = Simulation::<2, WendlandC2>::new(&damped_case, WendlandC2::for_dim(2));
    let mut plain = Simulation::<2, WendlandC2>::new(&plain_case, WendlandC2::for_dim(2));
    damped.step(1.0).unwrap();
    plain.step(1.0).unwrap();
    let dt = damped.time();
    assert_eq!(dt, plain.time());
    let (d, p) = (damped.particles(), plain.particles());
    let (mut inside, mut before) = (0, 0);
    for i in 0..d.n_fluid {
        assert_eq!(d.pos[i], p.pos[i], "positions are the step's own");
        let xi = ((d.pos[i][0] - 0.5) / 0.5).clamp(0.0, 1.0);
        if xi == 0.0 {
            assert_eq!(d.vel[i], p.vel[i]);
            before += 1;
        } else {
            let factor = (-40.0 * xi * xi * dt).exp();
            assert_eq!(d.vel[i], p.vel[i] * factor, "particle {i} at xi = {xi}");
            inside += 1;
        }
    }
    assert!(inside > 100 && before > 100, "{inside} {before}");
}

/// A cylinder towed along the flume from rest at a steady acceleration of 1 m/s^2
/// (x = 0.3 + t^2 / 2).
const TOWED: &str = r#"
[[solid]]
name = "post"
shape = "circle"
centre = [0.3, 0.08]
radius = 0.04
[[motion]]
solids = ["post"]
translation.x = { polynomial = [0.0, 0.0, 0.5] }
[[probe]]
name = "Fx"
kind = "force"
solid = "post"
axis = "x"
"#;

/// A solid moved by a `[[motion]]` carries its wall particles with it, each where the motion
/// puts its start at every step, with the law's velocity; the water it is towed through pushes
/// back against the motion; no fluid particle gets inside it, measured in its own frame.
#[test]
fn a_towed_solid_follows_its_motion_and_the_water_holds_it_back() {
    let case = flume(TOWED, r#"["left", "right", "bottom"]"#, &["time.end=0.5"]);
    let motion = case.motions[0].motion::<2>();
    let mut sim = Simulation::<2, WendlandC2>::new(&case, WendlandC2::for_dim(2));
    let start = sim.particles().clone();
    let nf = start.n_fluid;
    let post: Vec<usize> = (nf..start.len())
        .filter(|&i| (start.pos[i] - Vector::<2>::new(0.3, 0.08)).norm() < 0.041)
        .map(|i| i - nf)
        .collect();
    assert!(post.len() > 10, "{} wall particles in the post", post.len());
    let mut drag = Vec::new();
    while sim.time() < case.end_time {
        sim.step(case.end_time).expect("the run stays sound");
        let (t, pt) = (sim.time(), sim.particles());
        for &w in &post {
            let placed = motion.place(&start.pos[nf + w], t);
            assert_eq!(pt.pos[pt.n_fluid + w], placed.pos, "wall {w} at t = {t}");
            assert_eq!(pt.wall_vel[w], placed.vel);
        }
        if t > 0.2 {
            drag.push(sim.sample().values[0]);
        }
    }
    let mean = drag.iter().sum::<f64>() / drag.len() as f64;
    assert!(mean < 0.0, "the water pushes against the tow: {mean} N/m");
    assert!(
        sim.max_wall_penetration() <= 0.0,
        "{}",
        sim.max_wall_penetration()
    );
}
