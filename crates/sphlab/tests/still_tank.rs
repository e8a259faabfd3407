//! The still tank (CASES.md section 1) at coarse resolution: pressure against rho g h, the
//! rational kernel's bias against its lattice prediction 1/c, stillness and mass.

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;
use common::run_case;

const RHO_G_048: f64 = 1000.0 * 9.81 * 0.48;
const COARSE: [&str; 2] = ["resolution.dp=0.02", "time.end=1.5"];

fn coarse(extra: &[&'static str]) -> common::Run {
    let sets: Vec<&str> = COARSE.iter().chain(extra).copied().collect();
    run_case("hydrostatic", &sets)
}

#[test]
fn corrected_wendland_reads_rho_g_h_and_conserves_mass() {
    let run = coarse(&["kernel.gradient_correction=true"]);
    let ratio = run.mean("A", 1.0, 1.5) / RHO_G_048;
    assert!((ratio - 1.0).abs() < 0.01, "p_A / rho g 0.48 = {ratio}");
    assert!(
        run.report.max_mass_error < 1e-12,
        "mass error {}",
        run.report.max_mass_error
    );
    assert_eq!(run.report.dry_samples["A"], 0);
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

#[test]
#[ignore = "open (issue 2): reads 0.94 rho g h with gradient correction, 1.02-1.03 without, for every kernel"]
fn coarse_3d_tank_reads_rho_g_h_at_depth() {
    let run = run_case(
        "hydrostatic",
        &[
            "dim=3",
            "resolution.dp=0.025",
            "time.end=1.0",
            "kernel.gradient_correction=true",
            "tank.size=[0.4, 0.2, 0.35]",
            r#"tank.walls=["left", "right", "front", "back", "bottom"]"#,
            "fluid_block.0.min=[0.0, 0.0, 0.0]",
            "fluid_block.0.max=[0.4, 0.2, 0.25]",
            "probe.0.at=[0.2, 0.1, 0.05]",
        ],
    );
    let expected = 1000.0 * 9.81 * 0.2;
    let ratio = run.mean("A", 0.6, 1.0) / expected;
    assert!((ratio - 1.0).abs() < 0.02, "3D p / rho g h = {ratio}");
    assert!(run.report.max_mass_error < 1e-12);
}

#[test]
#[ignore = "open (issue 2): the square lattice at h = 1.3 dp shears after ~0.5 s; 0.08 m/s at 1.5 s"]
fn still_tank_stays_still() {
    let run = coarse(&["kernel.gradient_correction=true"]);
    let bar = 0.01 * (9.81_f64 * 0.5).sqrt();
    assert!(
        run.report.max_speed < bar,
        "fastest fluid particle {} m/s, bar 1 % of sqrt(g H) = {bar} m/s",
        run.report.max_speed
    );
}
