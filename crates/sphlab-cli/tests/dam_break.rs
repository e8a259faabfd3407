//! The coarse Martin & Moyce front (docs/cases.md section 3) against Table 2, run by the
//! built-in case's name from a folder without the repository around it, with both
//! integrators.

use sphlab_viz::table::{interpolate, Table};
use std::path::{Path, PathBuf};
use std::process::Command;

const A: f64 = 0.05715;
const G: f64 = 9.81;

/// A fresh scratch folder for one test, outside the repository.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphlab-front-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the built-in `dam_break_front` at dp = a / 20 with `extra` overrides inside `dir`
/// (without its animation); returns its series and summary.
fn run_front(dir: &Path, extra: &[&str]) -> (Table, serde_json::Value) {
    let mut args = vec![
        "run",
        "dam_break_front",
        "--quiet",
        "--set",
        "resolution.dp=0.0028575",
        "--set",
        "output.animation=false",
    ];
    args.extend(extra);
    let out = Command::new(env!("CARGO_BIN_EXE_sphlab"))
        .args(&args)
        .current_dir(dir)
        .output()
        .expect("sphlab starts");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = dir.join("out/dam_break_front");
    let summary = std::fs::read_to_string(run.join("summary.json")).unwrap();
    (
        Table::read(&run.join("series.csv")).unwrap(),
        serde_json::from_str(&summary).unwrap(),
    )
}

/// Z(T) of a run: the front over a against T = t sqrt(2 g / a).
fn front_z(series: &Table) -> (Vec<f64>, Vec<f64>) {
    let scale = (2.0 * G / A).sqrt();
    let t = series
        .column("t")
        .unwrap()
        .iter()
        .map(|t| t * scale)
        .collect();
    let z = series
        .column("front")
        .unwrap()
        .iter()
        .map(|x| x / A)
        .collect();
    (t, z)
}

/// RMS and mean of Z - Z_exp at Table 2's times, from the table the run wrote out with its
/// inputs.
fn against_table(dir: &Path, series: &Table) -> (f64, f64) {
    let (big_t, z) = front_z(series);
    let table = Table::read(&dir.join(
        "out/dam_break_front/inputs/data/martin_moyce_1952_n2-2_a2.25in_front_table2_ocellaris.csv",
    ))
    .unwrap();
    let (t_exp, z_exp) = (table.column("T").unwrap(), table.column("Z").unwrap());
    let gaps: Vec<f64> = t_exp
        .iter()
        .zip(&z_exp)
        .map(|(&te, &ze)| interpolate(&big_t, &z, te) - ze)
        .collect();
    let n = gaps.len() as f64;
    let rms = (gaps.iter().map(|g| g * g).sum::<f64>() / n).sqrt();
    (rms, gaps.iter().sum::<f64>() / n)
}

/// Released at once, with no gate, the front leads Table 2 (by 0.19 a on average at this dp)
/// and stays within RMS 0.25 of it; `sphlab validate` judges it at the release delay that fits
/// it best. The column must have collapsed to under 0.6 of its height by T = 3.5.
#[test]
fn coarse_front_follows_martin_moyce_from_any_directory() {
    let dir = scratch("symplectic");
    let (series, summary) = run_front(&dir, &[]);
    assert_eq!(summary["fluid_particles"], 20 * 40, "dp = a / 20");
    let (rms, lead) = against_table(&dir, &series);
    assert!(
        rms < 0.25 && lead > 0.0,
        "RMS |Z - Z_exp| = {rms}, mean {lead}"
    );
    let heights = series.column("height").unwrap();
    assert!(
        heights.last().unwrap() < &(0.6 * heights[0]),
        "the column collapses"
    );
    assert!(
        summary["max_wall_penetration"].as_f64().unwrap() <= 0.0,
        "a fluid particle got beyond a wall face: {}",
        summary["max_wall_penetration"]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The one-evaluation Verlet scheme gives the symplectic front at this dp (0.022 a apart in RMS
/// over the run, against a lead of 0.19 a on the table) in as many steps, each half the work.
#[test]
fn verlet_front_follows_the_symplectic_one() {
    let dir = scratch("verlet");
    let (symplectic, _) = run_front(&dir, &[]);
    let (series, summary) = run_front(&dir, &["--set", "physics.integrator=verlet"]);
    assert_eq!(summary["integrator"], "verlet");
    let ((t_s, z_s), (t_v, z_v)) = (front_z(&symplectic), front_z(&series));
    let squares: f64 = t_s
        .iter()
        .zip(&z_s)
        .map(|(&t, &z)| (interpolate(&t_v, &z_v, t) - z).powi(2))
        .sum();
    let apart = (squares / t_s.len() as f64).sqrt();
    assert!(apart < 0.05, "RMS Z_verlet - Z_symplectic = {apart}");
    assert!(summary["max_wall_penetration"].as_f64().unwrap() <= 0.0);
    assert!(summary["max_mass_error"].as_f64().unwrap() < 1e-12);
    std::fs::remove_dir_all(&dir).unwrap();
}
