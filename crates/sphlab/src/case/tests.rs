//! Every class of bad input gives an error naming the file, the key and what is allowed, and
//! `--set` reaches any key.

use super::*;
use crate::integrate::Integrator;
use crate::kernel::Normalisation;
use crate::probe::ProbeKind;
use crate::wall::WallModel;

/// A still tank 0.5 m deep in a 1.0 x 0.7 m tank, dp = 0.02 m: the base the tests alter.
pub(crate) const BASE: &str = r#"
name = "t"
dim = 2
[fluid]
rho0 = 1000.0
[kernel]
name = "wendland_c2"
[resolution]
dp = 0.02
[time]
end = 1.0
[tank]
size = [1.0, 0.7]
walls = ["left", "right", "bottom"]
[[fluid_block]]
min = [0.0, 0.0]
max = [1.0, 0.5]
[[probe]]
name = "A"
kind = "pressure"
at = [0.095, 0.02]
"#;

fn parse(text: &str, sets: &[&str]) -> Result<Case, CaseError> {
    let overrides: Vec<Override> = sets
        .iter()
        .map(|s| Override::parse(s))
        .collect::<Result<_, _>>()?;
    Case::parse(text, "case.toml", "t", &overrides)
}

/// The error of `sets` on the base case, as the user reads it.
fn error(sets: &[&str]) -> String {
    let e = parse(BASE, sets).expect_err("the input is bad");
    e.to_string()
}

fn assert_mentions(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(
            message.contains(part),
            "`{message}` does not mention `{part}`"
        );
    }
}

#[test]
fn base_case_is_valid_and_defaults_are_filled() {
    let case = parse(BASE, &[]).unwrap();
    assert_eq!(case.dim, 2);
    assert_eq!(case.h_over_dp, 1.3);
    assert_eq!(
        case.tank.layers, 3,
        "ceil(2 * 1.3 - 0.5) layers fill the support"
    );
    assert_eq!(case.output_interval, 1.0 / 200.0);
    assert_eq!(case.probes[0].name, "A");
}

#[test]
fn syntax_error_names_line_and_column() {
    let text = BASE.replace("dp = 0.02", "dp = = 0.02");
    let e = parse(&text, &[]).unwrap_err().to_string();
    assert_mentions(&e, &["case.toml", "line 9", "column"]);
}

#[test]
fn unknown_key_lists_the_allowed_ones() {
    let e = error(&["kernel.kapa=4"]);
    assert_mentions(
        &e,
        &[
            "case.toml",
            "kernel",
            "kapa",
            "name",
            "kappa",
            "h_over_dp",
            "gradient_correction",
        ],
    );
}

#[test]
fn wrong_type_names_the_key() {
    let e = error(&["resolution.dp=\"fine\""]);
    assert_mentions(
        &e,
        &["case.toml", "resolution.dp", "invalid type", "expected f64"],
    );
}

#[test]
fn unknown_kernel_lists_the_kernels() {
    let e = error(&["kernel.name=spline"]);
    assert_mentions(
        &e,
        &[
            "kernel.name",
            "rational",
            "gaussian",
            "cubic_spline",
            "quintic_spline",
            "wendland_c2",
            "wendland_c4",
        ],
    );
}

#[test]
fn non_positive_sizes_are_refused() {
    for (set, key) in [
        ("resolution.dp=0", "resolution.dp"),
        ("resolution.dp=-0.01", "resolution.dp"),
        ("kernel.h_over_dp=0", "kernel.h_over_dp"),
        ("time.end=-1", "time.end"),
        ("time.end=0", "time.end"),
    ] {
        let e = error(&[set]);
        assert_mentions(&e, &["case.toml", &format!("key `{key}`"), "> 0"]);
    }
}

#[test]
fn kappa_must_be_positive_and_only_for_the_rational_kernel() {
    let e = error(&["kernel.name=rational", "kernel.kappa=0"]);
    assert_mentions(&e, &["key `kernel.kappa`", "> 0"]);
    let e = error(&["kernel.name=rational", "kernel.kappa=-2"]);
    assert_mentions(&e, &["key `kernel.kappa`", "> 0"]);
    let e = error(&["kernel.name=rational"]);
    assert_mentions(&e, &["key `kernel.kappa`", "required"]);
    let e = error(&["kernel.kappa=4"]);
    assert_mentions(&e, &["key `kernel.kappa`", "rational"]);
    let e = error(&[
        "kernel.name=rational",
        "kernel.kappa=4",
        "kernel.normalisation=paper",
        "dim=3",
        "tank.size=[1,1,1]",
        "fluid_block.0.min=[0,0,0]",
        "fluid_block.0.max=[1,1,0.5]",
        "probe.0.at=[0.1,0.1,0.1]",
    ]);
    assert_mentions(&e, &["key `kernel.normalisation`", "dim = 2"]);
}

#[test]
fn fluid_block_outside_the_tank_or_in_a_wall_is_refused() {
    let e = error(&["fluid_block.0.max=[1.2, 0.5]"]);
    assert_mentions(
        &e,
        &["key `fluid_block[0].max`", "overlaps a wall", "0 to 1"],
    );
    let e = error(&["fluid_block.0.max=[1.0, 0.8]"]);
    assert_mentions(
        &e,
        &["key `fluid_block[0].max`", "outside the tank", "0 to 0.7"],
    );
    let e = error(&["fluid_block.0.min=[-0.1, 0.0]"]);
    assert_mentions(&e, &["key `fluid_block[0].min`", "overlaps a wall"]);
}

#[test]
fn overlapping_blocks_are_refused() {
    let text = format!("{BASE}\n[[fluid_block]]\nmin = [0.5, 0.4]\nmax = [0.9, 0.6]\n");
    let e = parse(&text, &[]).unwrap_err().to_string();
    assert_mentions(&e, &["key `fluid_block[1]`", "overlaps fluid_block[0]"]);
}

#[test]
fn probe_outside_the_domain_is_refused() {
    let e = error(&["probe.0.at=[1.5, 0.02]"]);
    assert_mentions(&e, &["key `probe[0].at`", "outside the domain", "0 to 1"]);
    let e = error(&["probe.0.at=[0.5]"]);
    assert_mentions(&e, &["key `probe[0].at`", "2 coordinates"]);
    let velocity = |at: &str, axis: &str| {
        error(&[&format!(
            "probe=[{{name = \"u\", kind = \"velocity\", at = {at}, axis = \"{axis}\"}}]"
        )])
    };
    let e = velocity("[0.5, 0.8]", "x");
    assert_mentions(&e, &["key `probe[0].at`", "outside the domain", "0 to 0.7"]);
    let e = velocity("[0.5, 0.3]", "z");
    assert_mentions(&e, &["key `probe[0].axis`", "x or y in 2D"]);
    let e = error(&["probe=[{name = \"f\", kind = \"front\", direction = \"up\"}]"]);
    assert_mentions(&e, &["probe", "direction", "positive", "negative"]);
}

#[test]
fn an_override_made_from_a_value_is_the_one_parsed_from_its_text() {
    let made = Override::new("probe.0.at", toml::Value::try_from([0.25, 0.05]).unwrap()).unwrap();
    let parsed = Override::parse("probe.0.at=[0.25, 0.05]").unwrap();
    assert_eq!(made.key(), parsed.key());
    let with = |o: Override| Case::parse(BASE, "case.toml", "t", &[o]);
    assert_eq!(
        with(made).unwrap().resolved_text(),
        with(parsed).unwrap().resolved_text()
    );
    let e = Override::new("kernel..kappa", 4.into())
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["kernel..kappa=4", "dotted key"]);
}

#[test]
fn bad_set_is_refused_with_what_was_expected() {
    let e = Override::parse("kernel.kappa").unwrap_err().to_string();
    assert_mentions(&e, &["--set kernel.kappa", "KEY=VALUE"]);
    let e = Override::parse("kernel..kappa=4").unwrap_err().to_string();
    assert_mentions(&e, &["--set kernel..kappa=4", "dotted key"]);
    let e = Override::parse("kernel.kappa=").unwrap_err().to_string();
    assert_mentions(&e, &["no value"]);
    let e = error(&["probe.3.at=[0.1, 0.1]"]);
    assert_mentions(&e, &["--set probe.3.at", "index out of range", "1 entries"]);
    let e = error(&["dim.x=2"]);
    assert_mentions(&e, &["--set dim.x=2", "not a table"]);
}

#[test]
fn set_overrides_reach_every_level() {
    let case = parse(
        BASE,
        &[
            "kernel.name=rational",
            "kernel.kappa=6",
            "resolution.dp=0.01",
            "kernel.gradient_correction=true",
            "probe.0.at=[0.2, 0.1]",
            "physics.wall=dbc",
        ],
    )
    .unwrap();
    assert_eq!(
        case.kernel,
        KernelSpec::Rational {
            kappa: 6.0,
            normalisation: Normalisation::Exact
        }
    );
    assert_eq!(case.dp, 0.01);
    assert!(case.gradient_correction);
    assert_eq!(case.physics.wall, WallModel::Dbc);
    match &case.probes[0].kind {
        ProbeKind::Pressure { at } => assert_eq!(at, &vec![0.2, 0.1]),
        other => panic!("probe kind changed: {other:?}"),
    }
    let resolved = case.resolved_text();
    let again = Case::parse(&resolved, "case.toml", "t", &[]).unwrap();
    assert_eq!(
        again.kernel, case.kernel,
        "the resolved case.toml repeats the run"
    );
    assert_eq!(again.dp, 0.01);
}

#[test]
fn every_seed_case_loads() {
    for name in ["hydrostatic", "dam_break_pressure", "dam_break_front"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../cases/{name}.toml"));
        let case = Case::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(case.name, name);
    }
}

#[test]
fn output_plan_is_checked_and_defaulted() {
    let case = parse(BASE, &[]).unwrap();
    assert_eq!(case.output.frame_interval, 0.01, "end / 100");
    let case = parse(
        BASE,
        &["output.snapshots=[0.5, 0.25, 2.0, 0.5]", "output.vtk=false"],
    )
    .unwrap();
    assert_eq!(case.output.snapshots, vec![0.25, 0.5], "sorted, once each");
    assert_eq!(case.output.late_snapshots, vec![2.0]);
    assert!(!case.output.vtk);
    assert_mentions(
        &error(&["output.snapshots=[-1.0]"]),
        &["case.toml", "output.snapshots[0]", ">= 0"],
    );
    assert_mentions(
        &error(&["output.frame_interval=2.0"]),
        &["output.frame_interval", "time.end"],
    );
    assert_mentions(
        &error(&["output.vtk=3"]),
        &["case.toml", "output.vtk", "invalid type"],
    );
}

#[test]
fn picture_keys_and_references_travel_unread_in_the_resolved_file() {
    let text = format!(
        "{BASE}\n[output]\nanimation = true\nimage_size = [800, 600]\n[[reference]]\nprobe = \"A\"\nlabel = \"x\"\nvalue = 1.0\n"
    );
    let case = parse(&text, &[]).unwrap();
    assert_eq!(
        case.file.output.pictures.get("animation"),
        Some(&toml::Value::Boolean(true))
    );
    assert_eq!(case.file.reference.len(), 1);
    let again = parse(&case.resolved_text(), &[]).unwrap();
    assert_eq!(again.file.output.pictures, case.file.output.pictures);
    assert_eq!(again.file.reference, case.file.reference);
}

#[test]
fn integrator_defaults_to_symplectic_and_verlet_records_its_euler_steps() {
    assert_eq!(
        parse(BASE, &[]).unwrap().physics.integrator,
        Integrator::Symplectic
    );
    let case = parse(BASE, &["physics.integrator=verlet"]).unwrap();
    assert_eq!(
        case.physics.integrator,
        Integrator::Verlet { euler_every: 10 }
    );
    assert_eq!(
        case.file.physics.verlet_steps,
        Some(10),
        "the resolved file says 10"
    );
    let e = error(&["physics.integrator=leapfrog"]);
    assert_mentions(&e, &["physics.integrator", "symplectic", "verlet"]);
    let e = error(&["physics.verlet_steps=10"]);
    assert_mentions(&e, &["key `physics.verlet_steps`", "applies only to"]);
    let e = error(&["physics.integrator=verlet", "physics.verlet_steps=0"]);
    assert_mentions(&e, &["key `physics.verlet_steps`", "at least 1"]);
}

#[test]
fn settling_is_off_by_default_and_its_damping_is_resolved() {
    assert_eq!(parse(BASE, &[]).unwrap().settle, None);
    let case = parse(BASE, &["time.settle=2"]).unwrap();
    assert_eq!(
        case.settle,
        Some(Settle {
            duration: 2.0,
            damping: DEFAULT_SETTLE_DAMPING
        })
    );
    assert_eq!(
        case.file.time.settle_damping,
        Some(DEFAULT_SETTLE_DAMPING),
        "the resolved file says the damping"
    );
    let case = parse(BASE, &["time.settle=0.5", "time.settle_damping=4"]).unwrap();
    assert_eq!(case.settle.map(|s| s.damping), Some(4.0));
    let e = error(&["time.settle=-1"]);
    assert_mentions(&e, &["key `time.settle`", "> 0"]);
    let e = error(&["time.settle=1", "time.settle_damping=0"]);
    assert_mentions(&e, &["key `time.settle_damping`", "> 0"]);
    let e = error(&["time.settle_damping=10"]);
    assert_mentions(&e, &["key `time.settle_damping`", "needs time.settle"]);
}

#[test]
fn sizes_that_would_exhaust_memory_are_refused() {
    // Found by the fuzzer: h / dp = 1e300 asked for usize::MAX wall layers.
    let e = error(&["kernel.h_over_dp=1e300"]);
    assert_mentions(&e, &["key `kernel.h_over_dp`", "at most 10"]);
    let e = error(&["tank.wall_layers=1000000"]);
    assert_mentions(&e, &["key `tank.wall_layers`", "at most 32"]);
    let e = error(&["resolution.dp=1e-7"]);
    assert_mentions(&e, &["key `resolution.dp`", "particles", "at most 1e9"]);
}

#[test]
fn the_riemann_scheme_replaces_the_artificial_viscosity_and_the_diffusion() {
    use crate::density::{DensityModel, Diffusion};
    use crate::scheme::SchemeName;
    let riemann = ["physics.scheme=riemann", "physics.viscosity.artificial=0"];
    let case = parse(BASE, &riemann).unwrap();
    assert_eq!(case.physics.scheme, SchemeName::Riemann);
    assert_eq!(
        case.physics.density,
        DensityModel::Continuity(Diffusion::None)
    );
    assert_eq!(case.file.physics.diffusion.as_deref(), Some("none"));
    let e = error(&["physics.scheme=riemann"]);
    assert_mentions(&e, &["key `physics.viscosity.artificial`", "set it to 0"]);
    let e = error(&[riemann[0], riemann[1], "physics.diffusion=fourtakas"]);
    assert_mentions(&e, &["key `physics.diffusion`", "\"none\""]);
    let e = error(&[riemann[0], riemann[1], "physics.density=summation"]);
    assert_mentions(&e, &["key `physics.scheme`", "continuity"]);
    let e = error(&["physics.scheme=godunov"]);
    assert_mentions(&e, &["physics.scheme", "standard", "riemann"]);
    use crate::wall::WallAnswer;
    assert_eq!(
        parse(BASE, &[]).unwrap().physics.wall_answer,
        WallAnswer::Acoustic
    );
    let quiet = parse(BASE, &["physics.wall_answer=none"]).unwrap();
    assert_eq!(quiet.physics.wall_answer, WallAnswer::None);
    let e = error(&["physics.wall_answer=soft"]);
    assert_mentions(&e, &["physics.wall_answer", "acoustic", "none"]);
    use crate::shifting::ShiftingName;
    assert_eq!(
        parse(BASE, &[]).unwrap().physics.shifting,
        ShiftingName::None
    );
    let shifted = parse(BASE, &["physics.shifting=sun2017"]).unwrap();
    assert_eq!(shifted.physics.shifting, ShiftingName::Sun2017);
    let e = error(&["physics.shifting=lind"]);
    assert_mentions(&e, &["physics.shifting", "none", "sun2017"]);
    assert_eq!(
        parse(BASE, &[]).unwrap().physics.scheme,
        SchemeName::Standard
    );
}

#[test]
fn gravity_may_be_zero_when_the_sound_speed_is_given() {
    let e = error(&["fluid.gravity=-1"]);
    assert_mentions(&e, &["key `fluid.gravity`", ">= 0"]);
    let e = error(&["fluid.gravity=0"]);
    assert_mentions(&e, &["key `fluid.c0`", "required with fluid.gravity = 0"]);
    let e = error(&["fluid.gravity=0", "fluid.coef_sound=10"]);
    assert_mentions(&e, &["key `fluid.coef_sound`", "give fluid.c0"]);
    // A vector: its vertical part stands the water still, the rest is a body force.
    let tilted = parse(
        BASE,
        &["fluid.gravity=[1.5, -9.7]", "fluid.body_force=[0.5, 0.0]"],
    )
    .unwrap();
    assert_eq!(tilted.fluid.gravity, 9.7);
    assert_eq!(tilted.fluid.body_force, [2.0, 0.0]);
    let e = error(&["fluid.gravity=[0.0, 9.81]"]);
    assert_mentions(&e, &["key `fluid.gravity`", "points up"]);
    let e = error(&["fluid.gravity=[0.0, 0.0, -9.81]"]);
    assert_mentions(&e, &["key `fluid.gravity`", "2 coordinates"]);
    let e = error(&["fluid.gravity=\"down\""]);
    assert_mentions(
        &e,
        &["key `fluid.gravity`", "a magnitude in m/s^2", "a vector"],
    );
    let case = parse(BASE, &["fluid.gravity=0", "fluid.c0=5"]).unwrap();
    assert_eq!(case.fluid.gravity, 0.0);
    assert_eq!(case.fluid.sound, SoundSpeed::Given(5.0));
}

#[test]
fn a_body_force_has_one_entry_per_axis() {
    let case = parse(BASE, &["fluid.body_force=[0.5, 0]"]).unwrap();
    assert_eq!(case.fluid.body_force, vec![0.5, 0.0]);
    assert_eq!(parse(BASE, &[]).unwrap().fluid.body_force, vec![0.0, 0.0]);
    let e = error(&["fluid.body_force=[1, 0, 0]"]);
    assert_mentions(&e, &["key `fluid.body_force`", "2 coordinates"]);
}

/// An open face is neither walled nor on a periodic axis, and exists in the case's dimension.
#[test]
fn an_open_face_is_checked() {
    let case = parse(
        BASE,
        &["tank.walls=[\"left\", \"bottom\"]", "tank.open=[\"right\"]"],
    )
    .unwrap();
    assert_eq!(case.tank.open, vec![(false, true), (false, false)]);
    assert_eq!(parse(BASE, &[]).unwrap().tank.open, vec![(false, false); 2]);
    let e = error(&["tank.open=[\"right\"]"]);
    assert_mentions(
        &e,
        &["key `tank.open`", "Right", "closed by a wall", "tank.walls"],
    );
    let e = error(&[
        "tank.walls=[\"left\", \"bottom\"]",
        "tank.open=[\"top\", \"top\"]",
    ]);
    assert_mentions(&e, &["key `tank.open`", "named twice"]);
    let e = error(&["tank.open=[\"front\"]"]);
    assert_mentions(&e, &["key `tank.open`", "2D", "left, right, bottom, top"]);
    let e = channel(&["tank.open=[\"right\"]"]).unwrap_err().to_string();
    assert_mentions(&e, &["key `tank.open`", "periodic axis X"]);
}

/// A periodic channel 1.0 m long, 0.5 m wide between a floor and a lid, dp = 0.02 m (50 dp:
/// the Wendland C2 lists at h = 1.3 dp reach 2.86 dp, so 3 radii are 8.58 dp).
const CHANNEL: &[&str] = &[
    "tank.walls=[\"bottom\", \"top\"]",
    "tank.periodic=[\"x\"]",
    "tank.size=[1.0, 0.5]",
    "probe=[]",
];

fn channel(extra: &[&str]) -> Result<Case, CaseError> {
    let sets: Vec<&str> = CHANNEL.iter().chain(extra).copied().collect();
    parse(BASE, &sets)
}

#[test]
fn a_periodic_axis_is_checked() {
    let case = channel(&[]).unwrap();
    assert_eq!(case.tank.periodic, vec![true, false]);
    assert_eq!(case.tank.closed, vec![(false, false), (true, true)]);
    // A periodic tank without walls, as for a vortex in a fully periodic box.
    let open = parse(
        BASE,
        &[
            "tank.walls=[]",
            "tank.periodic=[\"x\", \"y\"]",
            "fluid.gravity=0",
            "fluid.c0=10",
            "fluid_block.0.max=[1.0, 0.7]",
            "probe=[]",
        ],
    )
    .unwrap();
    assert_eq!(open.tank.periodic, vec![true, true]);
    let e = error(&["tank.walls=[]"]);
    assert_mentions(&e, &["key `tank.walls`", "tank.periodic"]);
    let e = channel(&["tank.walls=[\"left\", \"bottom\"]"])
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `tank.walls`", "Left", "periodic axis X"]);
    let e = channel(&["tank.periodic=[\"x\", \"x\"]"])
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `tank.periodic`", "named twice"]);
    let e = channel(&["tank.periodic=[\"z\"]"]).unwrap_err().to_string();
    assert_mentions(&e, &["key `tank.periodic`", "2D", "x, y"]);
    let e = channel(&["tank.size=[1.01, 0.5]"]).unwrap_err().to_string();
    assert_mentions(&e, &["key `tank.size[0]`", "whole number", "50.5"]);
    let e = channel(&["tank.size=[0.16, 0.5]", "fluid_block.0.max=[0.16, 0.5]"])
        .unwrap_err()
        .to_string();
    assert_mentions(
        &e,
        &["key `tank.size[0]`", "3 neighbour-search radii", "8.58 dp"],
    );
    let e = channel(&["tank.periodic=[\"y\"]", "tank.walls=[\"left\", \"right\"]"])
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `tank.periodic`", "fall for ever"]);
    let e = channel(&["probe=[{name = \"F\", kind = \"front\"}]"])
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `probe[0].axis`", "periodic"]);
    let e = channel(&[
        "probe=[{name = \"F\", kind = \"front\", axis = \"y\", direction = \"negative\"}]",
    ]);
    assert!(
        e.is_ok(),
        "a front across the periodic axis is measured: {e:?}"
    );
    // Within the lattice's 1e-6 dp of a whole number of dp, and beyond it.
    assert!(channel(&["tank.size=[1.00000001, 0.5]"]).is_ok());
    let e = channel(&["tank.size=[1.000001, 0.5]"])
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `tank.size[0]`", "whole number"]);
}

#[test]
fn a_block_may_start_moving() {
    let case = parse(BASE, &["fluid_block.0.velocity=[0.5, 0]"]).unwrap();
    assert_eq!(case.blocks[0].flow, InitialFlow::Uniform(vec![0.5, 0.0]));
    assert!(!case.starts_still());
    assert!(parse(BASE, &[]).unwrap().starts_still());
    let e = error(&["fluid_block.0.velocity=[0.5]"]);
    assert_mentions(&e, &["key `fluid_block[0].velocity`", "2 coordinates"]);
    let e = error(&["fluid_block.0.velocity=[0.5, 0]", "time.settle=0.5"]);
    assert_mentions(&e, &["key `fluid_block[0].velocity`", "time.settle"]);
}

const TAYLOR_GREEN: &str = include_str!("../../../../cases/taylor_green.toml");

fn vortices(sets: &[&str]) -> Result<Case, CaseError> {
    parse(TAYLOR_GREEN, sets)
}

#[test]
fn taylor_green_vortices_fill_a_periodic_square() {
    let case = vortices(&[]).unwrap();
    let expected = crate::analytic::TaylorGreen {
        side: 1.0,
        speed: 1.0,
    };
    assert_eq!(case.blocks[0].flow, InitialFlow::TaylorGreen(expected));
    assert!(!case.starts_still());
    assert_eq!(case.wall_particles(), 0);
    let wide = vortices(&[
        "tank.size=[2.0, 2.0]",
        "fluid_block.0.max=[2.0, 2.0]",
        "fluid_block.0.taylor_green=0.5",
    ])
    .unwrap();
    let InitialFlow::TaylorGreen(wide) = wide.blocks[0].flow else {
        panic!("vortices")
    };
    assert_eq!((wide.side, wide.speed), (2.0, 0.5));
    let fails = |sets: &[&str], parts: &[&str]| {
        let e = vortices(sets).expect_err("bad vortices").to_string();
        assert_mentions(&e, parts);
    };
    let key = "key `fluid_block[0].taylor_green`";
    fails(&["fluid_block.0.taylor_green=0"], &[key, "> 0"]);
    fails(&["fluid_block.0.velocity=[1, 0]"], &[key, "not both"]);
    fails(
        &["tank.size=[1.0, 0.5]", "fluid_block.0.max=[1.0, 0.5]"],
        &[key, "square"],
    );
    fails(&["fluid_block.0.max=[1.0, 0.5]"], &[key, "span 0 to 1"]);
    fails(
        &["tank.periodic=[\"x\"]", "tank.walls=[\"bottom\", \"top\"]"],
        &[key, "tank.periodic = [\"x\", \"y\"]"],
    );
    fails(
        &[
            "dim=3",
            "tank.size=[1.0, 1.0, 1.0]",
            "tank.periodic=[\"x\", \"y\", \"z\"]",
            "fluid_block.0.min=[0, 0, 0]",
            "fluid_block.0.max=[1.0, 1.0, 1.0]",
            "resolution.dp=0.05",
        ],
        &[key, "2D"],
    );
    fails(&["time.settle=0.5"], &[key, "time.settle"]);
    fails(
        &["physics.density=\"summation\""],
        &["key `physics.density`", "taylor_green", "continuity"],
    );
    fails(
        &["fluid.c0=2.9"],
        &["key `fluid.c0`", "at least 3 times", "1 m/s"],
    );
    assert!(vortices(&["fluid.c0=3"]).is_ok());
}

/// The base case with the `[[motion]]` tables `motion` appended.
fn moving(motion: &str) -> Result<Case, CaseError> {
    parse(&format!("{BASE}\n{motion}"), &[])
}

const PISTON: &str = r#"
[[motion]]
walls = ["left"]
translation.x = { sinusoid = { amplitude = 0.04, period = 1.0 } }
"#;

#[test]
fn a_motion_moves_closed_faces_and_the_fixed_walls_reach_under_its_stroke() {
    let case = moving(PISTON).unwrap();
    assert_eq!(case.motions.len(), 1);
    assert_eq!(case.motions[0].faces, vec![(0, false)]);
    assert_eq!(case.tank.moved_by, vec![(Some(0), None), (None, None)]);
    // The stroke reaches 0.04 m = 2 dp outwards: the floor continues 2 rows under it.
    assert_eq!(case.tank.extension, vec![(2, 0), (0, 0)]);
    let swept = case.tank.swept.clone().expect("a face moves");
    let (lo, hi) = (swept.lower, swept.upper);
    // The piston's top speed, S pi / T.
    assert!(
        (swept.speed - 0.04 * 2.0 * std::f64::consts::PI).abs() < 1e-12,
        "{}",
        swept.speed
    );
    let thick = case.tank.layers as f64 * 0.02;
    assert!((lo[0] - (-thick + 0.01 - 0.04)).abs() < 1e-6, "{lo:?}");
    assert!((hi[0] - (-0.01 + 0.04)).abs() < 1e-6, "{hi:?}");
    assert_eq!(case.wall_particles(), case.tank.wall_sites(0.02).len());
    // 2 rows more under the floor's layers, beyond the left face.
    let fixed = parse(BASE, &[]).unwrap().wall_particles();
    assert_eq!(case.wall_particles(), fixed + 2 * case.tank.layers);
    let moved = case.tank.wall_sites(0.02);
    assert_eq!(
        moved.iter().filter(|s| s.moved_by == Some(0)).count(),
        case.tank.layers * 35,
        "the piston is the left face's layers up the tank's 0.7 m"
    );
}

#[test]
fn bad_motions_are_refused_with_the_key() {
    let motion = |walls: &str, law: &str| {
        let text = format!("[[motion]]\nwalls = {walls}\n{law}\n");
        moving(&text).unwrap_err().to_string()
    };
    let slide = "translation.x = { polynomial = [0.0, 0.1] }";
    let e = motion(r#"["top"]"#, slide);
    assert_mentions(&e, &["key `motion[0].walls`", "Top", "tank.walls"]);
    let e = motion(r#"["front"]"#, slide);
    assert_mentions(
        &e,
        &["key `motion[0].walls`", "2D", "left, right, bottom, top"],
    );
    let e = motion(r#"[]"#, slide);
    assert_mentions(&e, &["key `motion[0].walls`", "name the faces"]);
    let solid =
        "[[solid]]\nname = \"post\"\nshape = \"circle\"\ncentre = [0.5, 0.3]\nradius = 0.05\n";
    let towing = |names: &str| {
        let text = format!("{solid}[[motion]]\nsolids = {names}\n{slide}\n");
        moving(&text).unwrap_err().to_string()
    };
    let e = towing(r#"["pole"]"#);
    assert_mentions(&e, &["key `motion[0].solids`", "`pole`", "post"]);
    let e = towing(r#"["post", "post"]"#);
    assert_mentions(&e, &["key `motion[0].solids`", "named twice"]);
    let twice = format!("{solid}[[motion]]\nsolids = [\"post\"]\n{slide}\n[[motion]]\nsolids = [\"post\"]\n{slide}\n");
    let e = moving(&twice).unwrap_err().to_string();
    assert_mentions(&e, &["key `motion[1].solids`", "motion[0] already"]);
    let e = motion(r#"["left", "left"]"#, slide);
    assert_mentions(&e, &["key `motion[0].walls`", "named twice"]);
    let e = motion(r#"["left"]"#, "");
    assert_mentions(&e, &["key `motion[0]`", "moves nothing"]);
    let e = motion(
        r#"["left"]"#,
        "translation.x = { sinusoid = { amplitude = 0.01, period = 0.0 } }",
    );
    assert_mentions(
        &e,
        &["key `motion[0].translation.x.sinusoid.period`", "> 0"],
    );
    let e = motion(r#"["left"]"#, "translation.z = { polynomial = [0.0] }");
    assert_mentions(&e, &["key `motion[0].translation.z`", "2D"]);
    let e = motion(r#"["left"]"#, "translation.x = { polynomial = [] }");
    assert_mentions(&e, &["key `motion[0].translation.x.polynomial`"]);
    let e = motion(
        r#"["left"]"#,
        "rotation = { about = [0.0, 0.0], axis = [0.0, 0.0, 1.0], angle = { polynomial = [0.0, 0.1] } }",
    );
    assert_mentions(&e, &["key `motion[0].rotation.axis`", "2D"]);
    let e = motion(r#"["left"]"#, "translation.x = { spiral = 1.0 }");
    assert_mentions(&e, &["motion", "sinusoid", "polynomial", "table"]);
    let two = format!(
        "{PISTON}\n[[motion]]\nwalls = [\"bottom\"]\n{slide}\n[[motion]]\nwalls = [\"left\"]\n{slide}\n"
    );
    let e = moving(&two).unwrap_err().to_string();
    assert_mentions(&e, &["key `motion[1].walls`", "corner", "motion[0]"]);
    let e = motion(
        r#"["left"]"#,
        "translation.x = { polynomial = [0.0, 1e300, 1e300] }",
    );
    assert_mentions(&e, &["key `motion[0]`", "beyond 10 tank sizes", "axis 0"]);
    // 10 tank sizes beyond the lower face on either side, not 11.
    let e = motion(
        r#"["left"]"#,
        "translation.x = { polynomial = [0.0, -10.5] }",
    );
    assert_mentions(&e, &["key `motion[0]`", "beyond 10 tank sizes"]);
    assert!(
        moving("[[motion]]\nwalls = [\"left\"]\ntranslation.x = { polynomial = [0.0, -9.9] }")
            .is_ok()
    );
    // A shake at 500 Hz over the whole second: every sample instant would fall on sin = 0
    // if the walls were followed at 2000 evenly spaced instants only.
    let fast = moving(
        "[[motion]]\nwalls = [\"left\"]\ntranslation.x = { sinusoid = { amplitude = 0.04, period = 0.002 } }",
    )
    .unwrap();
    assert_eq!(fast.tank.extension[0], (2, 0), "the stroke is seen");
    let again = format!("{PISTON}\n[[motion]]\nwalls = [\"left\"]\n{slide}\n");
    let e = moving(&again).unwrap_err().to_string();
    assert_mentions(&e, &["key `motion[1].walls`", "motion[0] already"]);
    // A lid sliding along a periodic channel is a Couette plate; a turning one is refused.
    let sets: Vec<&str> = CHANNEL.to_vec();
    let slide_lid = format!("{BASE}\n[[motion]]\nwalls = [\"top\"]\n{slide}\n");
    assert!(parse(&slide_lid, &sets).is_ok());
    let turn = "rotation = { about = [0.5, 0.25], angle = { polynomial = [0.0, 0.1] } }";
    let turning = format!("{BASE}\n[[motion]]\nwalls = [\"top\"]\n{turn}\n");
    let e = parse(&turning, &sets).unwrap_err().to_string();
    assert_mentions(&e, &["key `motion[0].rotation`", "periodic"]);
    let e = moving(&format!(
        "{PISTON}\n[[probe]]\nname = \"h\"\nkind = \"height\"\n"
    ))
    .unwrap_err()
    .to_string();
    assert_mentions(&e, &["key `probe[1].kind`", "left face"]);
    // A pressure sensor on the moving face would not follow it.
    let probe = "[[probe]]\nname = \"B\"\nkind = \"pressure\"\nat = [0.0, 0.1]\n";
    let e = moving(&format!("{PISTON}\n{probe}"))
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `probe[1].at`", "[[motion]] moves"]);
}

#[test]
fn a_motion_table_must_exist_increase_and_cover_the_run() {
    let dir = std::env::temp_dir().join(format!("sphlab-tables-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let table = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let law = format!(
            "[[motion]]\nwalls = [\"left\"]\ntranslation.x = {{ table = \"{}\" }}\n",
            path.display()
        );
        moving(&law)
    };
    let good = table("good.csv", "# stroke\ntime,x\n0,0\n0.5,0.01\n1.0,0\n").unwrap();
    assert_eq!(
        good.motions[0].translation[0]
            .as_ref()
            .map(|l| l.at(0.5).value),
        Some(0.01)
    );
    let key = "key `motion[0].translation.x.table`";
    let e = table("flat.csv", "0,0\n0.5,0.01\n0.5,0.02\n1.0,0\n")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &[key, "flat.csv", "times must increase", "row 3"]);
    let e = table("short.csv", "0,0\n0.8,0.01\n")
        .unwrap_err()
        .to_string();
    assert_mentions(
        &e,
        &[key, "short.csv", "0 to 0.8 s", "does not cover", "0 to 1 s"],
    );
    let e = table("late.csv", "0.1,0\n1.0,0.01\n")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &[key, "does not cover"]);
    let e = table("junk.csv", "time,x\n0,0\n0.5,oops\n1,0\n")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &[key, "junk.csv line 3", "two numbers", "oops"]);
    let e = table("one.csv", "0,0\n").unwrap_err().to_string();
    assert_mentions(&e, &[key, "at least 2"]);
    let missing = dir.join("nowhere.csv");
    let law = format!(
        "[[motion]]\nwalls = [\"left\"]\ntranslation.x = {{ table = \"{}\" }}\n",
        missing.display()
    );
    let e = moving(&law).unwrap_err().to_string();
    assert_mentions(
        &e,
        &["case.toml", key, "cannot read the table", "nowhere.csv"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn damping_zones_and_gauges_are_checked() {
    let zone = |text: &str| moving(&format!("[[damping]]\n{text}\n"));
    let good = zone("from = [0.6, 0.0]\nto = [1.0, 0.0]").unwrap();
    let expected = Damping {
        from: vec![0.6, 0.0],
        to: vec![1.0, 0.0],
        rate: DEFAULT_DAMPING_RATE,
    };
    assert_eq!(good.damping, vec![expected]);
    let e = zone("from = [0.6, 0.0]\nto = [1.5, 0.0]")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `damping[0].to`", "outside the domain", "0 to 1"]);
    let e = zone("from = [0.6, 0.0]\nto = [0.6, 0.0]")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `damping[0].to`", "at least dp"]);
    let e = zone("from = [0.0, 0.0]\nto = [1e-200, 0.0]")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `damping[0].to`", "at least dp"]);
    let e = zone("from = [0.6, 0.0]\nto = [1.0, 0.0]\nrate = 0.0")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `damping[0].rate`", "> 0"]);
    let e = zone("from = [0.6]\nto = [1.0, 0.0]")
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["key `damping[0].from`", "2 coordinates"]);
    let gauge = |at: &str| {
        let text = format!("[[probe]]\nname = \"g\"\nkind = \"gauge\"\nat = {at}\n");
        moving(&text)
    };
    let ok = gauge("[0.5]").unwrap();
    assert_eq!(ok.probes[1].kind, ProbeKind::Gauge { at: vec![0.5] });
    let e = gauge("[0.5, 0.1]").unwrap_err().to_string();
    assert_mentions(
        &e,
        &[
            "key `probe[1].at`",
            "horizontal",
            "1 finite number (x) in 2D",
        ],
    );
    let e = gauge("[1.2]").unwrap_err().to_string();
    assert_mentions(&e, &["key `probe[1].at`", "outside the tank", "0 to 1"]);
}
