//! Fuzzing the physics with proptest: valid cases within the documented bounds (2D and 3D,
//! every kernel and switch, from 3 to 40 particles per axis of the tank, fluid blocks of any
//! shape inside it, open or closed faces), each run for about 30 time steps. Whatever the
//! case, the run never panics or hangs and writes no NaN: it ends `ok` with finite samples, or
//! `blew_up` with the particle, the quantity and the time that went wrong. Failing cases are
//! kept by proptest in `tests/fuzz_physics.proptest-regressions` and replayed first.
//!
//! CI runs 48 cases; a longer search: `PROPTEST_CASES=5000 cargo test --release --test
//! fuzz_physics`.

#[allow(dead_code)] // each test binary uses part of the helpers
mod common;
use proptest::prelude::*;
use sphlab::case::{Case, Override};
use sphlab::kernel::KernelSpec;
use sphlab::run::{run, Status};
use std::sync::atomic::AtomicBool;

/// A case's choices, written out as a case file by [`Fuzzed::text`].
#[derive(Clone, Debug)]
struct Fuzzed {
    dim: usize,
    kernel: &'static str,
    kappa: f64,
    h_over_dp: f64,
    correction: bool,
    density: &'static str,
    diffusion: &'static str,
    riemann: bool,
    eos: &'static str,
    /// Tait exponent.
    gamma: f64,
    wall: &'static str,
    wall_answer: &'static str,
    shifting: &'static str,
    integrator: &'static str,
    artificial: f64,
    laminar: bool,
    sps: bool,
    /// Particle spacing [m].
    dp: f64,
    /// Lattice cells of the tank per axis.
    cells: Vec<usize>,
    /// The block's corners as fractions of the tank, per axis.
    block: Vec<(f64, f64)>,
    top_closed: bool,
}

impl Fuzzed {
    fn text(&self) -> String {
        let dp = self.dp;
        let up = self.dim - 1;
        let size: Vec<f64> = self.cells.iter().map(|&n| n as f64 * dp).collect();
        // The block on whole cells of the tank's lattice, at least one per axis.
        let (lo, hi): (Vec<f64>, Vec<f64>) = (0..self.dim)
            .map(|a| {
                let cells = self.cells[a] as f64;
                let first = (self.block[a].0 * cells).floor().min(cells - 1.0);
                let last = (self.block[a].1 * cells).ceil().clamp(first + 1.0, cells);
                (first * dp, last * dp)
            })
            .unzip();
        let column = hi[up];
        // About 30 steps of dt = cfl h / c0, c0 = 10 sqrt(g H).
        let c0 = 10.0 * (9.81 * column).sqrt();
        let end = 30.0 * 0.2 * self.h_over_dp * dp / c0;
        let list = |v: &[f64]| {
            let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
            format!("[{}]", items.join(", "))
        };
        let mut walls = vec!["left", "right", "bottom"];
        if self.dim == 3 {
            walls.extend(["front", "back"]);
        }
        if self.top_closed {
            walls.push("top");
        }
        let walls: Vec<String> = walls.iter().map(|w| format!("\"{w}\"")).collect();
        let kappa = if self.kernel == "rational" {
            format!("kappa = {:?}\n", self.kappa)
        } else {
            String::new()
        };
        format!(
            r#"dim = {dim}
[kernel]
name = "{kernel}"
{kappa}h_over_dp = {h:?}
gradient_correction = {correction}
[resolution]
dp = {dp:?}
[physics]
density = "{density}"
diffusion = "{diffusion}"
scheme = "{scheme}"
eos = "{eos}"
gamma = {gamma:?}
wall = "{wall}"
wall_answer = "{answer}"
shifting = "{shifting}"
integrator = "{integrator}"
[physics.viscosity]
artificial = {artificial:?}
laminar = {laminar}
sps = {sps}
[time]
end = {end:?}
[tank]
size = {size}
walls = [{walls}]
[[fluid_block]]
min = {lo}
max = {hi}
[[probe]]
name = "p"
kind = "pressure"
at = {probe}
[[probe]]
name = "front"
kind = "front"
"#,
            dim = self.dim,
            kernel = self.kernel,
            h = self.h_over_dp,
            correction = self.correction,
            density = self.density,
            diffusion = self.diffusion,
            scheme = if self.riemann { "riemann" } else { "standard" },
            eos = self.eos,
            gamma = self.gamma,
            wall = self.wall,
            answer = self.wall_answer,
            shifting = self.shifting,
            integrator = self.integrator,
            artificial = self.artificial,
            laminar = self.laminar,
            sps = self.sps,
            size = list(&size),
            walls = walls.join(", "),
            lo = list(&lo),
            hi = list(&hi),
            probe = list(&vec![dp; self.dim]),
        )
    }
}

fn fuzzed() -> impl Strategy<Value = Fuzzed> {
    let switches = (
        prop::sample::select(vec!["continuity", "summation"]),
        prop::sample::select(vec!["fourtakas", "molteni_colagrossi", "none"]),
        any::<bool>(),
        (
            prop::sample::select(vec!["tait", "linear"]),
            prop::sample::select(vec![1.0, 3.0, 7.0]),
        ),
        prop::sample::select(vec!["adami", "dbc"]),
        prop::sample::select(vec!["acoustic", "none"]),
        prop::sample::select(vec!["none", "sun2017"]),
        prop::sample::select(vec!["symplectic", "verlet"]),
        prop::sample::select(vec![0.0, 0.01, 0.1]),
        any::<bool>(),
        any::<bool>(),
    );
    let kernel = (
        prop::sample::select(KernelSpec::NAMES.to_vec()),
        3.0..10.0f64,
        1.0..2.0f64,
        any::<bool>(),
    );
    let shape = (
        prop_oneof![4 => Just(2usize), 1 => Just(3usize)],
        any::<bool>(),
    )
        .prop_flat_map(|(dim, top_closed)| {
            let most = if dim == 2 { 40usize } else { 12 };
            (
                Just(dim),
                0.005..0.05f64,
                prop::collection::vec(3..=most, dim),
                prop::collection::vec((0.0..0.6f64, 0.3..1.0f64), dim),
                Just(top_closed),
            )
        });
    (switches, kernel, shape).prop_map(
        |(
            (
                density,
                diffusion,
                riemann,
                (eos, gamma),
                wall,
                wall_answer,
                shifting,
                integrator,
                artificial,
                laminar,
                sps,
            ),
            (kernel, kappa, h_over_dp, correction),
            (dim, dp, cells, block, top_closed),
        )| {
            let up = dim - 1;
            let block = block
                .into_iter()
                .enumerate()
                .map(|(a, (lo, len))| {
                    // Horizontal extents anywhere in the tank; the column stands on the floor.
                    if a == up {
                        (0.0, len)
                    } else {
                        (lo, (lo + len).min(1.0))
                    }
                })
                .collect();
            Fuzzed {
                dim,
                kernel,
                kappa,
                h_over_dp,
                correction,
                // The Riemann scheme is a continuity scheme with its own dissipation.
                density: if riemann { "continuity" } else { density },
                // Diffusion is a term of the continuity equation.
                diffusion: if riemann || (density == "summation") {
                    "none"
                } else {
                    diffusion
                },
                riemann,
                eos,
                gamma,
                wall,
                wall_answer,
                shifting,
                integrator,
                artificial: if riemann { 0.0 } else { artificial },
                laminar,
                sps: laminar && sps,
                dp,
                cells,
                block,
                top_closed,
            }
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(48),
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_valid_case_runs_or_stops_with_a_diagnosis(f in fuzzed()) {
        let text = f.text();
        let case = match Case::parse(&text, "fuzzed.toml", "fuzzed", &[] as &[Override]) {
            Ok(case) => case,
            Err(e) => panic!("a case within the documented bounds is refused: {e}\n{text}"),
        };
        let mut keep = common::Keep::default();
        let report = common::on_one_thread(|| run(&case, &mut keep, &AtomicBool::new(false)));
        match report.status {
            Status::Ok => {
                for s in keep.samples() {
                    prop_assert!(s.values.iter().all(|v| v.is_finite()), "{:?}\n{text}", s);
                    let totals = [
                        s.mass,
                        s.kinetic_energy,
                        s.potential_energy,
                        s.compression_energy,
                    ];
                    prop_assert!(totals.iter().all(|v| v.is_finite()), "{:?}\n{text}", s);
                }
            }
            Status::BlewUp => {
                let failure = report.failure.as_ref().expect("a blow-up names its failure");
                prop_assert!(!failure.message.is_empty() && !failure.quantity.is_empty(), "{text}");
            }
            other => prop_assert!(false, "status {other:?}\n{text}"),
        }
    }
}
