//! Solids in still water: the force of the water on a submerged box is its buoyancy, and the
//! pressure on its side is rho0 g depth (Archimedes, in 2D and 3D); and a dam break over a
//! wedge, which loads it and never enters it.

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;
use common::run_case;

const RHO_G: f64 = 1000.0 * 9.81;

/// The 2D box, 0.2 m x 0.1 m, 0.2 m under the surface at dp = 0.02 m: its force along y is
/// rho0 g V = 196.2 N/m within 2 %, along x zero to 1e-3 of that, its top face, 0.2 m deep,
/// reads rho0 g 0.2 and its left face, 0.25 m deep, rho0 g 0.25, each within 2 %; no fluid
/// particle starts in it or enters it.
#[test]
fn a_submerged_box_feels_its_buoyancy_in_2d() {
    let run = run_case(
        "submerged_box",
        &["resolution.dp=0.02", "time.end=1.5", "output.snapshots=[]"],
    );
    let buoyancy = RHO_G * 0.2 * 0.1;
    let fy = run.mean("Fy", 1.0, 1.5) / buoyancy;
    assert!((fy - 1.0).abs() < 0.02, "F_y / rho0 g V = {fy}");
    let fx = run.mean("Fx", 1.0, 1.5) / buoyancy;
    assert!(fx.abs() < 1e-3, "F_x / rho0 g V = {fx}");
    // About the middle of its left face the buoyancy acts 0.1 m away, at the box's centre.
    let mz = run.mean("Mz", 1.0, 1.5);
    assert!(
        (mz / (0.1 * buoyancy) - 1.0).abs() < 0.02,
        "M_z / 0.1 rho0 g V = {}",
        mz / (0.1 * buoyancy)
    );
    let arm = mz / run.mean("Fy", 1.0, 1.5);
    assert!((arm - 0.1).abs() < 1e-4, "lever arm {arm} m, against 0.1 m");
    let side = run.mean("side", 1.0, 1.5) / (RHO_G * 0.25);
    assert!((side - 1.0).abs() < 0.02, "left face p / rho0 g d = {side}");
    let top = run.mean("top", 1.0, 1.5) / (RHO_G * 0.2);
    assert!((top - 1.0).abs() < 0.02, "top face p / rho0 g d = {top}");
    assert!(
        run.report.max_wall_penetration < 0.0,
        "a fluid particle reached {} m into a wall or the box",
        run.report.max_wall_penetration
    );
    assert!(run.report.max_mass_error < 1e-12);
}

/// The 3D counterpart: a 0.2 m x 0.2 m x 0.1 m box (8 x 8 x 4 dp), its top 0.2 m under the
/// surface of a 0.4 m x 0.4 m basin at dp = 0.025 m: its force along z is rho0 g V = 39.24 N
/// within 2 %, and its side face reads rho0 g 0.25 within 2 %. With Wendland C2, whose support
/// holds a third of the quintic spline's pairs in 3D (the quintic run takes 3.6 times as long).
#[test]
fn a_submerged_box_feels_its_buoyancy_in_3d() {
    let run = run_case(
        "submerged_box",
        &[
            "dim=3",
            r#"kernel.name="wendland_c2""#,
            "resolution.dp=0.025",
            "time.end=1.0",
            "tank.size=[0.4, 0.4, 0.6]",
            r#"tank.walls=["left", "right", "front", "back", "bottom"]"#,
            "fluid_block.0.min=[0.0, 0.0, 0.0]",
            "fluid_block.0.max=[0.4, 0.4, 0.5]",
            "solid.0.min=[0.1, 0.1, 0.2]",
            "solid.0.max=[0.3, 0.3, 0.3]",
            r#"probe=[{name = "Fz", kind = "force", solid = "box", axis = "z"}, {name = "side", kind = "pressure", at = [0.1, 0.2, 0.25]}, {name = "My", kind = "moment", solid = "box", about = [0.1, 0.2, 0.25], axis = "y"}]"#,
            "output.snapshots=[]",
        ],
    );
    let fz = run.mean("Fz", 0.6, 1.0) / (RHO_G * 4e-3);
    assert!((fz - 1.0).abs() < 0.02, "F_z / rho0 g V = {fz}");
    let side = run.mean("side", 0.6, 1.0) / (RHO_G * 0.25);
    assert!((side - 1.0).abs() < 0.02, "side face p / rho0 g d = {side}");
    // About the middle of its x = 0.1 m face the upward buoyancy, 0.1 m along +x, turns the
    // box about -y: M_y = -0.1 F_z.
    let arm = -run.mean("My", 0.6, 1.0) / run.mean("Fz", 0.6, 1.0);
    assert!((arm - 0.1).abs() < 1e-4, "lever arm {arm} m, against 0.1 m");
    assert!(run.report.max_wall_penetration < 0.0);
}

/// The dam break over the wedge, coarse (dp = 0.02 m, to t = 0.8 s): the surge climbs the
/// ramp and pushes the wedge downstream and down, no fluid particle gets into the wedge or
/// through a wall, and the mass stays exact.
#[test]
fn a_dam_break_runs_over_a_wedge_without_entering_it() {
    let run = run_case(
        "dam_break_obstacle",
        &["resolution.dp=0.02", "time.end=0.8", "output.snapshots=[]"],
    );
    let peak = |name: &str| {
        run.series(name)
            .iter()
            .map(|&(_, v)| v)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let least = |name: &str| {
        run.series(name)
            .iter()
            .map(|&(_, v)| v)
            .fold(f64::INFINITY, f64::min)
    };
    // Before the surge arrives the wedge is dry: no load.
    assert_eq!(run.series("Fx_wedge")[0].1, 0.0);
    // The column's own thrust on a wall, rho0 g H^2 / 2 = 441 N/m, sets the scale.
    let thrust = 0.5 * RHO_G * 0.3 * 0.3;
    assert!(
        peak("Fx_wedge") > 0.1 * thrust,
        "the surge pushes the wedge downstream"
    );
    assert!(
        least("Fy_wedge") < -0.1 * thrust,
        "the water on the ramp presses the wedge down"
    );
    assert!(peak("ramp") > 0.0, "the ramp's sensor is wetted");
    assert!(
        run.report.max_wall_penetration < 0.0,
        "a fluid particle reached {} m into the wedge or a wall",
        run.report.max_wall_penetration
    );
    assert!(run.report.max_mass_error < 1e-12);
}

/// Puts 2D fluid particle `k` of `state` at `x`, where its neighbours are listed from.
fn place(state: &mut sphlab::checkpoint::SimState, k: usize, x: [f64; 2]) {
    for v in [&mut state.pos, &mut state.listed_at] {
        v[2 * k..2 * k + 2].copy_from_slice(&x);
    }
}

/// The penetration record names the particle, the wall and the time: a fluid particle put
/// 0.3 dp inside the box, and another 0.2 dp beyond the left face, give the box's, the
/// deeper; it holds to within the step's travel, and a checkpoint carries it.
#[test]
fn the_deepest_penetration_names_its_particle_wall_and_time() {
    use sphlab::kernel::WendlandC2;
    use sphlab::simulation::Simulation;
    let case = common::load_case(
        "submerged_box",
        &[r#"kernel.name="wendland_c2""#, "resolution.dp=0.05"],
    );
    let mut sim = Simulation::<2, _>::new(&case, WendlandC2::for_dim(2));
    let inside = sim.max_wall_penetration();
    assert!(inside < 0.0, "the start is clear of every wall: {inside}");
    let dp = 0.05;
    let mut state = sim.state();
    // The box spans [0.4, 0.6] x [0.2, 0.3]: 0.3 dp under its top face, mid-span.
    place(&mut state, 7, [0.5, 0.3 - 0.3 * dp]);
    place(&mut state, 8, [-0.2 * dp, 0.1]);
    sim.restore(&state).expect("the state fits the case");
    sim.step(1.0).expect("one step runs");
    let deepest = sim
        .penetration()
        .expect("a case with walls has a record")
        .clone();
    assert_eq!(deepest.wall, "box");
    assert_eq!(deepest.particle, state.id[7]);
    assert_eq!(deepest.time, sim.time());
    assert!(
        (deepest.depth - 0.3 * dp).abs() < 1e-3 * dp,
        "{} dp",
        deepest.depth / dp
    );
    assert_eq!(sim.max_wall_penetration(), deepest.depth);
    let mut again = Simulation::<2, _>::new(&case, WendlandC2::for_dim(2));
    again
        .restore(&sim.state())
        .expect("the state fits the case");
    assert_eq!(again.penetration(), Some(&deepest));
}

/// A face between lattice rows is held where its first row's cells end: at dp = 0.04 m the
/// SPHERIC tank's 3.22 m hold 81 lattice cells, so the box's back face, x = 0.6635 m, has its
/// first row at 17.5 x 3.22 / 81 = 0.69568 m and is held half a cell out, at 0.67580 m, 12.3
/// mm inside it, and its front face, 0.8245 m, at 21 x 3.22 / 81 = 0.83481 m, 10.3 mm outside;
/// at dp = 0.02 m (161 cells) at 0.66 and 0.82 m.
#[test]
fn a_face_between_lattice_rows_is_held_where_its_first_rows_cells_end() {
    let cell = 3.22 / 81.0;
    for (dp, back, front) in [(0.04, 17.0 * cell, 21.0 * cell), (0.02, 0.66, 0.82)] {
        let case = common::load_case("spheric_test2", &[&format!("resolution.dp={dp}")]);
        let held = case.solids[0]
            .held
            .clone()
            .expect("the box is along the axes");
        let x = |k: usize| held.sites[k][0] + [-1.0, 1.0][k] * held.reach;
        assert!(
            (x(0) - back).abs() < 1e-12,
            "dp = {dp}: back face held at {}",
            x(0)
        );
        assert!(
            (x(1) - front).abs() < 1e-12,
            "dp = {dp}: front face held at {}",
            x(1)
        );
        let smallest = if dp == 0.04 { cell } else { dp };
        assert!((held.reach - 0.5 * smallest).abs() < 1e-15);
    }
}

/// With its top face raised to y = 0.31 m, the box's first row stays at 0.275 m (dp = 0.05 m)
/// and holds the water at 0.30 m: a particle 5 mm inside the top face is 5 mm short of the
/// surface the walls hold, one 15 mm inside is 5 mm beyond it; one 5 mm through the left face,
/// which lies on the lattice, is 5 mm beyond it whatever the top face's offset; and one 4 mm
/// inside both held faces at their corner, 21 mm from the corner site on each axis, is
/// 0.025 - 0.021 sqrt 2 = -4.70 mm outside the corner the walls round.
#[test]
fn penetration_into_a_solid_is_measured_from_the_faces_its_walls_hold() {
    use sphlab::kernel::WendlandC2;
    use sphlab::simulation::Simulation;
    let text = std::fs::read_to_string(common::case_path("submerged_box"))
        .expect("the case file")
        .replace("max = [0.6, 0.3]", "max = [0.6, 0.31]");
    let sets = [r#"kernel.name="wendland_c2""#, "resolution.dp=0.05"]
        .map(|s| sphlab::case::Override::parse(s).expect("an override"));
    let case = sphlab::case::Case::parse(&text, "raised.toml", "raised", &sets).expect("a case");
    let held = case.solids[0].held.clone().expect("a box along the axes");
    let near = |a: &[f64], b: [f64; 2]| (0..2).all(|k| (a[k] - b[k]).abs() < 1e-12);
    assert!(
        near(&held.sites[0], [0.425, 0.225]) && near(&held.sites[1], [0.575, 0.275]),
        "{held:?}"
    );
    assert!((held.reach - 0.025).abs() < 1e-15);
    for (at, beyond, face) in [
        ([0.5, 0.31 - 0.005], -0.005, Some("top")),
        ([0.5, 0.31 - 0.015], 0.005, Some("top")),
        ([0.4 + 0.005, 0.25], 0.005, Some("left")),
        (
            [0.4 + 0.004, 0.30 - 0.004],
            0.025 - 0.021 * 2f64.sqrt(),
            None,
        ),
    ] {
        let mut sim = Simulation::<2, _>::new(&case, WendlandC2::for_dim(2));
        let mut state = sim.state();
        place(&mut state, 7, at);
        sim.restore(&state).expect("the state fits the case");
        sim.step(1.0).expect("one step runs");
        let deepest = sim.penetration().expect("a record");
        assert_eq!(
            (deepest.particle, deepest.wall.as_str()),
            (state.id[7], "box")
        );
        if let Some(face) = face {
            assert_eq!(deepest.face.as_deref(), Some(face));
        }
        // To within the step's travel, 1e-3 dp.
        assert!(
            (deepest.depth - beyond).abs() < 5e-5,
            "{at:?}: {}",
            deepest.depth
        );
    }
}
