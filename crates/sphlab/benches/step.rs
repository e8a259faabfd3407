//! The two costs of a step on the speed cases (BENCHMARKS.md): building the cell and neighbour
//! lists, and one force evaluation. `cargo bench -p sphlab`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use sphlab::case::{Case, Override};
use sphlab::kernel::WendlandC2;
use sphlab::neighbours::{CellList, NeighbourList};
use sphlab::setup::Domain;
use sphlab::simulation::Simulation;
use std::path::Path;

/// A bench case at spacing `dp`.
fn case(file: &str, dp: f64) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(file);
    let set = Override::parse(&format!("resolution.dp={dp:?}")).expect("a valid override");
    Case::load(&path, &[set]).expect("the bench case loads")
}

/// The 2D case at 20k and 80k fluid particles, the 3D case at 12.5k (dp = 0.02 m).
const CASES: [(&str, f64); 3] = [
    ("bench_dam_break_2d.toml", 0.01),
    ("bench_dam_break_2d.toml", 0.005),
    ("bench_dam_break_3d.toml", 0.02),
];

fn bench_dim<const D: usize>(c: &mut Criterion, file: &str, dp: f64) {
    let case = case(file, dp);
    let mut sim = Simulation::<D, _>::new(&case, WendlandC2::for_dim(D));
    let label = format!("{D}d, {} fluid", sim.particles().n_fluid);
    let pos = sim.particles().pos.clone();
    let domain = Domain::<D>::of(&case);
    // The engine's list radius: the support 2h and a skin of 0.2 h.
    let radius = 2.2 * sim.h();
    let mut cells = CellList::new(domain.lower, domain.upper, radius, domain.space);
    let mut list = NeighbourList::default();
    c.bench_with_input(
        BenchmarkId::new("neighbour lists", &label),
        &pos,
        |b, pos| {
            b.iter(|| {
                cells.build(pos).expect("every particle is in the grid");
                list.build(&cells, pos, radius);
                list.pair_count()
            })
        },
    );
    c.bench_function(&format!("force evaluation/{label}"), |b| {
        b.iter(|| sim.evaluate())
    });
}

fn benches(c: &mut Criterion) {
    for (file, dp) in CASES {
        if file.contains("3d") {
            bench_dim::<3>(c, file, dp);
        } else {
            bench_dim::<2>(c, file, dp);
        }
    }
}

criterion_group! {
    name = step;
    config = Criterion::default().sample_size(20);
    targets = benches
}
criterion_main!(step);
