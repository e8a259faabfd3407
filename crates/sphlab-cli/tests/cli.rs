//! `sphlab run` end to end: outputs, `--set`, exit codes and messages for bad input and
//! blow-ups.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn sphlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphlab"))
        .args(args)
        .output()
        .expect("sphlab starts")
}

fn case(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../cases/{name}.toml"))
        .display()
        .to_string()
}

/// A fresh scratch folder for one test.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphlab-cli-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const COARSE_FRONT: [&str; 4] = ["--set", "resolution.dp=0.0028575", "--set", "time.end=0.02"];

#[test]
fn run_writes_the_output_contract_and_applies_set() {
    let dir = scratch("contract");
    let out = dir.join("front");
    let mut args = vec!["run", &*case("dam_break_front")]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>();
    args.extend(COARSE_FRONT.iter().map(|s| s.to_string()));
    args.extend(
        [
            "--set",
            "kernel.h_over_dp=1.5",
            "--out",
            out.to_str().unwrap(),
            "--quiet",
            "--threads",
            "1",
        ]
        .map(String::from),
    );
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = sphlab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    let mut lines = series.lines();
    assert_eq!(
        lines.next(),
        Some("t,front,height,mass,kinetic_energy,potential_energy")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 21, "t = 0, 0.001, ..., 0.02");
    assert_eq!(
        rows[20][0], 0.02,
        "the last row lands on the end time exactly"
    );
    assert!(rows[20][1] > rows[0][1], "the front has started to run");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "case",
        "dim",
        "kernel",
        "fluid_particles",
        "wall_particles",
        "steps",
        "simulated_time",
        "wall_seconds",
        "particle_steps_per_second",
        "max_mass_error",
        "status",
    ] {
        assert!(summary.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(summary["status"], "ok");
    assert_eq!(summary["case"], "dam_break_front");
    assert_eq!(summary["fluid_particles"], 20 * 40);
    assert_eq!(summary["h_over_dp"], 1.5);
    let resolved = std::fs::read_to_string(out.join("case.toml")).unwrap();
    assert!(resolved.contains("h_over_dp = 1.5"), "{resolved}");
    let again = sphlab(&[
        "run",
        out.join("case.toml").to_str().unwrap(),
        "--out",
        dir.join("again").to_str().unwrap(),
        "--quiet",
        "--threads",
        "1",
    ]);
    assert!(
        again.status.success(),
        "the resolved case.toml runs: {}",
        stderr(&again)
    );
    let repeated = std::fs::read_to_string(dir.join("again/series.csv")).unwrap();
    assert_eq!(repeated, series, "the resolved case repeats the run");
}

fn assert_bad_input(args: &[&str], out: &Path, parts: &[&str]) {
    let o = sphlab(args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    for part in parts {
        assert!(e.contains(part), "`{e}` does not mention `{part}`");
    }
    assert!(!out.exists(), "nothing is written on bad input");
}

#[test]
fn bad_input_exits_2_naming_file_and_key_and_writes_nothing() {
    let dir = scratch("bad");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let front = case("dam_break_front");
    assert_bad_input(
        &["run", &front, "--out", o, "--set", "kernel.name=spline"],
        &out,
        &["dam_break_front.toml", "kernel.name", "wendland_c2"],
    );
    assert_bad_input(
        &["run", &front, "--out", o, "--set", "resolution.dp=-1"],
        &out,
        &["resolution.dp", "> 0"],
    );
    assert_bad_input(
        &["run", &front, "--out", o, "--set", "nonsense"],
        &out,
        &["--set nonsense", "KEY=VALUE"],
    );
    assert_bad_input(
        &["run", &front, "--out", o, "--set", "physics.colour=3"],
        &out,
        &["physics", "colour", "artificial_viscosity"],
    );
    let broken = dir.join("broken.toml");
    std::fs::write(
        &broken,
        "name = \"x\"\ndim = 2\n[kernel\nname = \"gaussian\"\n",
    )
    .unwrap();
    assert_bad_input(
        &["run", broken.to_str().unwrap(), "--out", o],
        &out,
        &["broken.toml", "line 3", "column"],
    );
    assert_bad_input(
        &[
            "run",
            dir.join("missing.toml").to_str().unwrap(),
            "--out",
            o,
        ],
        &out,
        &["missing.toml", "cannot read"],
    );
}

#[test]
fn blow_up_exits_3_and_reports_particle_quantity_and_time() {
    let dir = scratch("blowup");
    let out = dir.join("out");
    let o = sphlab(&[
        "run",
        &case("dam_break_front"),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--set",
        "resolution.dp=0.0028575",
        "--set",
        "fluid.coef_sound=0.01",
        "--set",
        "time.end=0.05",
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("blew up"), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "blew_up");
    let failure = &summary["failure"];
    assert!(failure["particle"].is_u64(), "{failure}");
    assert_eq!(failure["quantity"], "position");
    assert!(failure["time"].as_f64().unwrap() > 0.0);
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    assert!(
        series.lines().count() >= 2,
        "the series up to the blow-up is kept"
    );
}
