//! The still tank (CASES.md section 1) at coarse resolution: pressure against rho g h, the
//! rational kernel's bias against its lattice prediction 1/c, stillness and mass.

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;
use common::run_case;
use sphlab::kernel::QuinticSpline;
use sphlab::simulation::Simulation;

const RHO_G_048: f64 = 1000.0 * 9.81 * 0.48;
const COARSE: [&str; 2] = ["resolution.dp=0.02", "time.end=1.5"];

fn coarse(extra: &[&'static str]) -> common::Run {
    let sets: Vec<&str> = COARSE.iter().chain(extra).copied().collect();
    run_case("hydrostatic", &sets)
}

fn assert_reads_rho_g_h(run: &common::Run, within: f64) {
    let ratio = run.mean("A", 1.0, 1.5) / RHO_G_048;
    assert!(
        (ratio - 1.0).abs() < within,
        "p_A / rho g 0.48 = {ratio}, bar {within}"
    );
    assert!(
        run.report.max_mass_error < 1e-12,
        "mass error {}",
        run.report.max_mass_error
    );
    assert_eq!(run.report.dry_samples["A"], 0);
}

/// With the correction the column carries its full weight up to the top row: 1.3 to 3.6 %
/// low without the free-surface rule of the correction (`bonet_lok1999::SURFACE_GAUGE`).
/// Rational(4) has the least margin: its tank churns from the corner of the floor and the
/// left wall early on (0.46 m/s at 0.1 s, then decaying), and p_A over 1-1.5 s reads 0.9912
/// to 1.0026 across CFL 0.18 to 0.22 (1.0026 at the case's 0.2).
#[test]
fn corrected_kernels_read_rho_g_h_and_conserve_mass() {
    for kernel in [
        &["kernel.name=gaussian"][..],
        &["kernel.name=quintic_spline"],
        &["kernel.name=rational", "kernel.kappa=4"],
    ] {
        let sets: Vec<&'static str> = kernel
            .iter()
            .copied()
            .chain(["kernel.gradient_correction=true"])
            .collect();
        assert_reads_rho_g_h(&coarse(&sets), 0.01);
    }
}

/// Issue 2's bar for the corrected Wendland C2 run: p_A 1.0097. It read 1.0151 while an Adami
/// wall particle's volume was m / rho_w: the floor rows sank at the start and the row sliding
/// of `still_tank_stays_still` steepened the gradient near the floor.
#[test]
fn corrected_wendland_reads_rho_g_h_and_conserves_mass() {
    assert_reads_rho_g_h(&coarse(&["kernel.gradient_correction=true"]), 0.01);
}

/// Without correction a kernel whose lattice sums to c = 1 reads rho g h: 2 % high if the
/// start is not compressed (volumes m / rho short of the lattice cells by rho / rho0).
#[test]
fn uncorrected_gaussian_reads_rho_g_h_over_c() {
    let run = coarse(&["kernel.name=gaussian"]);
    let ratio = run.mean("A", 1.0, 1.5) / RHO_G_048 * run.report.lattice_c;
    assert!((ratio - 1.0).abs() < 0.01, "p_A c / rho g 0.48 = {ratio}");
}

#[test]
fn uncorrected_rational_reads_its_lattice_prediction() {
    let run = coarse(&["kernel.name=rational", "kernel.kappa=4"]);
    let c = run.report.lattice_c;
    assert!(
        (c - 0.784).abs() < 5e-4,
        "lattice c of rational(4) at h = 1.3 dp: {c}"
    );
    let ratio = run.mean("A", 1.0, 1.5) / RHO_G_048;
    let predicted = 1.0 / c;
    assert!(
        (ratio / predicted - 1.0).abs() < 0.03,
        "p_A / rho g 0.48 = {ratio}, lattice prediction 1/c = {predicted}"
    );
    assert!(
        run.report.max_mass_error < 1e-12,
        "mass error {}",
        run.report.max_mass_error
    );
}

/// With the paper's printed constant rational(4) integrates to 0.272 and its lattice sum is
/// c = 0.213: still water holds p = rho g h / c, 4.69 times rho g h. The run starts there, its
/// walls and diffusion take the same hydrostatic gradient, and its sound speed is
/// coef_sound sqrt(g H / c), so the water is compressed by 1 % as with any other kernel.
/// Started from rho g h with c0 = 10 sqrt(g H) instead, it read 0.80 of 1/c with the fastest
/// particle at 0.61 m/s; the Adami walls and the Fourtakas diffusion alone (start at rho g h / c,
/// c0 unchanged) gave 1.034 and 0.064 m/s.
#[test]
fn paper_normalised_rational_reads_its_lattice_prediction_and_settles() {
    let run = coarse(&[
        "kernel.name=rational",
        "kernel.kappa=4",
        "kernel.normalisation=paper",
    ]);
    let c = run.report.lattice_c;
    assert!(
        (c - 0.2133).abs() < 5e-4,
        "lattice c of rational(4, paper): {c}"
    );
    let c0 = 10.0 * (9.81 * 0.5 / c).sqrt();
    assert!(
        (run.report.c0 / c0 - 1.0).abs() < 1e-12,
        "c0 = {}, expected 10 sqrt(g H / c) = {c0}",
        run.report.c0
    );
    let ratio = run.mean("A", 1.0, 1.5) / RHO_G_048 * c;
    assert!((ratio - 1.0).abs() < 0.03, "p_A c / rho g 0.48 = {ratio}");
    assert!(
        run.report.max_speed < 0.05,
        "fastest fluid particle {} m/s, 0.61 when the start is rho g h",
        run.report.max_speed
    );
}

/// The 3D counterpart of the seed tank: water 0.5 m deep, as in 2D, in a 0.4 m x 0.2 m basin
/// walled on all four sides, with the correction; read 0.45 m under the surface, 2 layers
/// above the floor at dp = 0.025 m.
#[test]
fn coarse_3d_tank_reads_rho_g_h_at_depth() {
    let run = run_case(
        "hydrostatic",
        &[
            "dim=3",
            "resolution.dp=0.025",
            "time.end=1.0",
            "kernel.gradient_correction=true",
            "tank.size=[0.4, 0.2, 0.7]",
            r#"tank.walls=["left", "right", "front", "back", "bottom"]"#,
            "fluid_block.0.min=[0.0, 0.0, 0.0]",
            "fluid_block.0.max=[0.4, 0.2, 0.5]",
            "probe.0.at=[0.2, 0.1, 0.05]",
        ],
    );
    let expected = 1000.0 * 9.81 * 0.45;
    let ratio = run.mean("A", 0.6, 1.0) / expected;
    assert!((ratio - 1.0).abs() < 0.02, "3D p / rho g h = {ratio}");
    assert!(run.report.max_mass_error < 1e-12);
}

/// The fastest fluid particle at the end is below 1 % of sqrt(g H), H = 0.5 m.
fn assert_still(run: &common::Run) {
    let bar = 0.01 * (9.81_f64 * 0.5).sqrt();
    assert!(
        run.report.max_speed < bar,
        "fastest fluid particle {} m/s, bar 1 % of sqrt(g H) = {bar} m/s",
        run.report.max_speed
    );
}

/// The start is the equilibrium the walls hold: 0.01 s in, the fluid within two rows of the
/// floor moves at an rms speed of under 1 mm/s. An Adami wall particle fills a fixed cell of
/// volume m / rho0; taken as m / rho_w instead, the wall is short of the space it fills by
/// rho0 / rho_w and the floor rows sink, at 4.1 mm/s rms by 0.01 s (0.76 mm/s with the fixed
/// volume).
#[test]
fn the_floor_rows_start_at_rest() {
    let case = common::load_case(
        "hydrostatic",
        &[
            "resolution.dp=0.02",
            "time.end=0.01",
            "output.frame_interval=0.01",
            "output.snapshots=[]",
            "kernel.name=quintic_spline",
        ],
    );
    let mut sim = Simulation::<2, _>::new(&case, QuinticSpline);
    while sim.time() < case.end_time {
        sim.step(case.end_time).unwrap();
    }
    let pt = sim.particles();
    let floor: Vec<f64> = (0..pt.n_fluid)
        .filter(|&i| pt.pos[i][1] < 2.0 * case.dp)
        .map(|i| pt.vel[i].norm_squared())
        .collect();
    assert_eq!(floor.len(), 100);
    let rms = (floor.iter().sum::<f64>() / floor.len() as f64).sqrt();
    assert!(rms < 1e-3, "floor rows' rms speed {rms} m/s at 0.01 s");
}

/// Where the square lattice is stable (the quintic spline's support is 3.9 dp at h = 1.3 dp) the
/// tank stays still: the hydrostatic start, the walls and the diffusion add no motion.
#[test]
fn quintic_still_tank_stays_still() {
    assert_still(&coarse(&["kernel.name=quintic_spline"]));
}

/// Issue 2's bar for the corrected Wendland C2 run. Not met: at h = 1.3 dp (support 2.6 dp)
/// the square lattice under pressure is unstable to alternate rows sliding past each other,
/// from the floor up after about 0.4 s, whatever the time step (CFL 0.1 and 0.2 give the same
/// kinetic energy history), sound speed, wall model or correction. Wendland C4 and the cubic
/// spline do the same; h = 2 dp, or the R_c = 3 kernels, stay below the bar. The motion is
/// chaotic: a change of summation order in L moves the fastest particle at 1.5 s between 0.04
/// and 0.13 m/s. A difference-form pressure force, (p_j - p_i) L^-1 grad W, in the bulk where
/// p >= 0 (the tensile instability control of Sun et al. 2018), stops the sliding: 0.011 m/s
/// at 1.5 s and p_A 1.0004 with a 2 Pa standard deviation. It is not conservative, though,
/// and the potential energy creeps up until the tank churns: the corrected Gaussian from
/// about 6 s (kinetic energy 14.7 J at 10 s, p_A 0.93), Wendland C2 from about 17 s.
/// The sliding ends in a hexagonal packing: in the uncorrected Wendland C2 tank the mean
/// bond order of the six nearest neighbours, |<exp(6i theta)>|, goes from 0.01 to 0.85 by 1 s
/// and that of the four nearest from 1.00 to 0.50; the cubic spline pairs instead (nearest
/// neighbour at 0.50 dp by 1.5 s). It is the reordering that moves the water, so the fixed
/// wall volume, which stills the start, leaves it (0.10 m/s at 1.5 s). Nor is it a one-off
/// release of lattice energy that could be taken out first: after 1-2 s of damped settling
/// before the start (velocities relaxed with a time constant of 0.01-0.2 s) the water still
/// moves at 0.008-0.011 m/s, and at 0.05-0.11 m/s at 1.5 s after it. A hexagonal start (0.05
/// m/s, already by 0.05 s, from the mismatch with the square wall lattice) and Fickian
/// particle shifting (Skillen et al. 2013, A = 2 and 6: 0.11 and 0.13 m/s) do not still it
/// either; an artificial viscosity alpha = 0.2 instead of 0.01 gives 0.019 m/s, still rising.
#[test]
#[ignore = "open (issue 2): the square lattice reorders into a hexagonal one at h = 1.3 dp: 0.10 m/s at 1.5 s, bar 0.022"]
fn still_tank_stays_still() {
    assert_still(&coarse(&["kernel.gradient_correction=true"]));
}

/// Issue 6's long run: 20 s of the coarse corrected tank (10 min in release on one thread),
/// with the Gaussian, whose square lattice lasts longest. Not met: p_A creeps up, 1.0020 over
/// 1-1.5 s, 1.0060 over 5-6 s, 1.0088 over 10-11 s, 1.0122 over 19-20 s, while the potential
/// energy rises by about 0.5 %: the corrected continuity and momentum sums are not
/// conservative, and their residue does work. The fastest particle is 0.022 m/s at 20 s (bar
/// 0.0022); the mass stays exact. The lattice reorders here too, slowly: the six-neighbour
/// bond order of `still_tank_stays_still` is 0.65 at 10 s and 0.76 at 20 s. Bonet & Lok's
/// variational momentum (each side of a pair through its own L^-1, exactly conservative) was
/// tried and reverted: p_A 1.0050 over 19-20 s, but the bulk churned, 0.15 m/s at 20 s with
/// the kinetic energy still growing.
#[test]
#[ignore = "open (issue 6): p_A 1.012 rho g h over 19-20 s (bar 1 %), 0.022 m/s at 20 s (bar 0.0022)"]
fn corrected_tank_holds_for_20_s() {
    let run = run_case(
        "hydrostatic",
        &[
            "resolution.dp=0.02",
            "time.end=20",
            "kernel.name=gaussian",
            "kernel.gradient_correction=true",
        ],
    );
    let ratio = run.mean("A", 19.0, 20.0) / RHO_G_048;
    assert!((ratio - 1.0).abs() < 0.01, "p_A / rho g 0.48 = {ratio}");
    let bar = 1e-3 * (9.81_f64 * 0.5).sqrt();
    assert!(run.report.max_speed < bar, "{} m/s", run.report.max_speed);
    assert!(run.report.max_mass_error < 1e-12);
}
