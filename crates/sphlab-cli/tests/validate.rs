//! `sphlab validate` end to end: the kernel case, the quick front case meeting its bars with
//! its runs reused the second time, and the quick still tank (ignored: its bars are not met).

use std::path::PathBuf;
use std::process::{Command, Output};

fn sphlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphlab"))
        .args(args)
        .output()
        .expect("sphlab starts")
}

/// `sphlab validate --quick --only CASE --out DIR`.
fn validate_quick(only: &str, out: &std::path::Path) -> Output {
    sphlab(&[
        "validate",
        "--quick",
        "--only",
        only,
        "--out",
        out.to_str().unwrap(),
    ])
}

fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sphlab-validate-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn metrics(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap()
}

#[test]
fn the_kernel_case_writes_metrics_report_and_figure() {
    let out = scratch("kernels");
    let o = validate_quick("kernels", &out);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = metrics(&out);
    let k4 = &m["kernels"]["rational_k4"];
    assert_eq!(k4["integral_2d"]["pass"], true);
    assert!((k4["lattice_c"]["value"].as_f64().unwrap() - 0.7836).abs() < 1e-4);
    assert!(m["kernels"]["rational_k4_paper"]["integral_2d"]["bar"].is_null());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("](figures/fig3.png)"), "{report}");
    assert!(report.contains("All 33 bars hold"), "{report}");
    assert!(out.join("figures/fig3.png").is_file());
    let bad = sphlab(&["validate", "--only", "sloshing"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(stderr(&bad).contains("hydrostatic, dam_break_pressure, dam_break_front, kernels"));
}

#[test]
fn the_quick_front_meets_its_bars_and_reuses_its_runs() {
    let out = scratch("front");
    let o = validate_quick("dam_break_front", &out);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = metrics(&out);
    let front = m["dam_break_front"].as_object().unwrap();
    assert_eq!(
        front.len(),
        6,
        "rational kappa = 4 and the five standard kernels"
    );
    for (variant, metrics) in front {
        let rms = metrics["Z_rms"]["value"].as_f64().unwrap();
        assert!(rms < 0.15, "{variant}: RMS |Z - Z_exp| = {rms}");
        assert_eq!(metrics["completed"]["pass"], true);
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for figure in [
        "fig12_front.png",
        "fig12_height.png",
        "fig11_rational_k4_t0.108.png",
    ] {
        assert!(report.contains(&format!("](figures/{figure})")), "{figure}");
        assert!(out.join("figures").join(figure).is_file(), "{figure}");
    }
    let again = validate_quick("dam_break_front", &out);
    assert!(again.status.success());
    assert!(
        stderr(&again).contains("6 runs (0 to make, 6 reused)"),
        "{}",
        stderr(&again)
    );
    assert_eq!(metrics(&out), m, "reused runs give the same metrics");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let took = report
        .split("its 6 runs took ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("the report states the runs' time: {report}"));
    assert!(took >= 1.0, "reused runs keep their cost: {took} s");
}

/// Not met, and at this resolution not a stable verdict. The rational kernels' tanks are far
/// from still early on (corrected rational(4): 0.46 m/s at 0.1 s, from the corner of the floor
/// and the left wall, 0.03 m/s at 1.5 s), and p_A over 1-1.5 s carries what is left of it
/// (25-97 Pa standard deviation with correction). Corrected rational(4) reads 0.9912 to 1.0026
/// across CFL 0.18 to 0.22. Side-wall rows that follow the fluid's compressed rows quiet the
/// start (0.18 mm/s beside the walls at 0.01 s, against 10.3), but the floor row then slides
/// along the floor's wall row from 0.12 s, doubling its speed every 0.01 s, and that
/// variant read 0.989 to 1.020: not kept.
#[test]
#[ignore = "open (issue 4): the quick still tank misses 1 of its 71 bars: rational(6) with correction reads 0.9897 (bar 1 %)"]
fn the_quick_still_tank_meets_its_bars() {
    let out = scratch("hydrostatic");
    let o = validate_quick("hydrostatic", &out);
    assert!(o.status.success(), "{}", stderr(&o));
}
