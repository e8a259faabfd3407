//! The judge on synthetic runs with known answers: the metrics come out as constructed and the
//! bars hold or fail where they should.

use super::*;
use crate::validate::matrix::variants;
use approx::assert_relative_eq;
use sphlab::case::Override;
use std::path::Path;

fn seed_case(name: &str, sets: &[String]) -> (Case, Presentation) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"));
    let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    let mut case = Case::load(&path, &overrides).unwrap();
    let look = Presentation::resolve(&mut case).unwrap();
    (case, look)
}

/// A run of `variant` whose series holds the given columns, sampled at `t`.
fn run(
    variant: &Variant,
    columns: &[(&str, Vec<f64>)],
    t: Vec<f64>,
    summary: serde_json::Value,
) -> RunData {
    let (case, look) = seed_case(variant.file(), &variant.sets);
    let mut text = String::from("t");
    for (name, _) in columns {
        text.push(',');
        text.push_str(name);
    }
    text.push('\n');
    for (k, t) in t.iter().enumerate() {
        text.push_str(&t.to_string());
        for (_, values) in columns {
            text.push_str(&format!(",{}", values[k]));
        }
        text.push('\n');
    }
    RunData {
        variant: variant.clone(),
        case,
        look,
        summary,
        series: Table::parse(&text).unwrap(),
        dir: std::path::PathBuf::new(),
        profiles: Vec::new(),
        decay: Vec::new(),
    }
}

fn times(end: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|k| end * k as f64 / n as f64).collect()
}

fn find<'a>(variants: &'a [Variant], slug: &str) -> &'a Variant {
    variants.iter().find(|v| v.slug == slug).unwrap()
}

#[test]
fn the_still_tank_is_judged_against_rho_g_h_and_the_lattice_prediction() {
    let vs = variants(CaseName::Hydrostatic, true);
    let t = times(1.5, 150);
    // p_A = 1.02 rho g h after t = 1 (the judged window), something else before.
    let p: Vec<f64> = t
        .iter()
        .map(|&t| if t >= 1.0 { 1.02 * 4708.8 } else { 0.0 })
        .collect();
    // The rational tank's fastest particle got 1 mm beyond a wall face.
    let summary = |c: f64| {
        let beyond = if c < 0.95 { 1e-3 } else { -5e-3 };
        serde_json::json!({"status": "ok", "simulated_time": 1.5, "lattice_c": c,
                           "max_speed": 0.01, "max_mass_error": 0.0,
                           "max_wall_penetration": beyond,
                           "wall_penetration": {"depth": beyond, "particle": 7,
                                                "wall": "left", "time": 0.25,
                                                "position": [-0.001, 0.3]}})
    };
    let runs = [
        run(
            find(&vs, "wendland_c2"),
            &[("A", p.clone())],
            t.clone(),
            summary(0.98),
        ),
        run(
            find(&vs, "wendland_c2_kgc"),
            &[("A", p.clone())],
            t.clone(),
            summary(0.98),
        ),
        run(
            find(&vs, "rational_k4"),
            &[("A", p.clone())],
            t.clone(),
            summary(0.9),
        ),
    ];
    let j = hydrostatic(&runs);
    let m = |row: usize, key: &str| j.rows[row].2[key].clone();
    assert!((m(0, "p_A_ratio").value.unwrap() - 1.02).abs() < 1e-12);
    assert_eq!(
        m(0, "p_A_ratio").pass,
        Some(true),
        "uncorrected standard kernel: 3 %"
    );
    assert!((m(0, "ratio_over_prediction").value.unwrap() - 1.02 * 0.98).abs() < 1e-12);
    assert!(
        m(0, "p_A_std").value.unwrap() < 1e-9,
        "a constant has no spread"
    );
    assert_eq!(m(1, "p_A_ratio").pass, Some(false), "corrected: 1 %");
    assert!(!j.rows[1].2.contains_key("ratio_over_prediction"));
    assert_eq!(
        m(2, "p_A_ratio").pass,
        None,
        "no bar on the rational kernel's raw ratio"
    );
    assert_eq!(
        m(2, "ratio_over_prediction").pass,
        Some(false),
        "1.02 * 0.9 is 8 % off"
    );
    assert_eq!(m(0, "completed").pass, Some(true));
    assert_eq!(m(0, "max_wall_penetration").pass, Some(true));
    assert_eq!(
        m(2, "max_wall_penetration").pass,
        Some(false),
        "1 mm through"
    );
    // The failing bar names the particle, the wall, the time and the place; the holding one,
    // whose record is the closest approach, does not.
    let says = |row: usize| m(row, "max_wall_penetration").bar.unwrap().says;
    assert!(
        says(2).ends_with("; deepest: particle 7, left, t = 0.2500 s, at [-0.001,0.3]"),
        "{}",
        says(2)
    );
    assert_eq!(says(0), "no fluid particle beyond a wall face");
    assert!(j.finding.contains("from 1.020"), "{}", j.finding);
    let fails = failures(&[j]);
    assert_eq!(fails.len(), 3, "{fails:?}");
}

#[test]
fn the_front_is_judged_at_the_tables_times() {
    let vs = variants(CaseName::DamBreakFront, true);
    let a = 0.05715;
    let t = times(0.188899, 2000);
    // Z(T) through Table 2 exactly, then shifted by 0.4 a; H held at 1.
    let seed = run(&vs[0], &[], vec![0.0], serde_json::json!({}));
    let r = table_reference(&seed, "front").unwrap();
    let (ts, points) = (r.time_scale, r.points);
    let exact_front = |t: f64| {
        let big_t = t * ts;
        let (ta, za) = (
            points.iter().map(|p| p.0).collect::<Vec<_>>(),
            points.iter().map(|p| p.1).collect::<Vec<_>>(),
        );
        sphlab_viz::table::interpolate(&[vec![0.0], ta].concat(), &[vec![1.0], za].concat(), big_t)
            * a
    };
    let front: Vec<f64> = t.iter().map(|&t| exact_front(t)).collect();
    let ahead: Vec<f64> = front.iter().map(|x| x + 0.4 * a).collect();
    // Released 0.15 in T earlier than the experiment.
    let early: Vec<f64> = t.iter().map(|&t| exact_front(t + 0.15 / ts)).collect();
    // Released 0.4 earlier: more than the bar lets the experiment's release explain.
    let too_early: Vec<f64> = t.iter().map(|&t| exact_front(t + 0.4 / ts)).collect();
    let height = vec![2.0 * a; t.len()];
    let ok = serde_json::json!({"status": "ok", "max_wall_penetration": -1e-3});
    let runs = [
        run(
            &vs[0],
            &[("front", front), ("height", height.clone())],
            t.clone(),
            ok.clone(),
        ),
        run(
            &vs[1],
            &[("front", ahead), ("height", height.clone())],
            t.clone(),
            ok.clone(),
        ),
        run(
            &vs[2],
            &[("front", early), ("height", height.clone())],
            t.clone(),
            ok.clone(),
        ),
        run(&vs[3], &[("front", too_early), ("height", height)], t, ok),
    ];
    let j = dam_break_front(&runs);
    let m = |row: usize, key: &str| j.rows[row].2[key].clone();
    assert!(m(0, "Z_rms").value.unwrap() < 1e-3, "{:?}", m(0, "Z_rms"));
    assert_eq!(
        m(0, "Z_rms").pass,
        None,
        "reported; the bars are on the fit"
    );
    assert_eq!(m(0, "Z_delay").value, Some(0.0));
    assert_eq!(m(0, "Z_delay").pass, Some(true));
    assert_eq!(m(0, "Z_rms_delayed").pass, Some(true));
    assert!((m(1, "Z_rms").value.unwrap() - 0.4).abs() < 4e-3);
    assert!((m(1, "Z_bias").value.unwrap() - 0.4).abs() < 4e-3);
    assert!(
        m(1, "Z_rms_delayed").value.unwrap() > 0.1,
        "no delay explains a front 0.4 a ahead all along: {:?}",
        m(1, "Z_rms_delayed")
    );
    assert_eq!(m(1, "Z_rms_delayed").pass, Some(false));
    assert!(m(2, "Z_rms").value.unwrap() > 0.05, "{:?}", m(2, "Z_rms"));
    assert!((m(2, "Z_delay").value.unwrap() - 0.15).abs() < 1e-9);
    assert!(m(2, "Z_rms_delayed").value.unwrap() < 1e-3);
    assert_eq!(m(2, "Z_delay").pass, Some(true));
    assert_eq!(m(2, "Z_rms_delayed").pass, Some(true));
    assert!((m(3, "Z_delay").value.unwrap() - 0.4).abs() < 1e-9);
    assert_eq!(m(3, "Z_delay").pass, Some(false), "0.4 > 0.25");
    assert_eq!(m(3, "Z_rms_delayed").pass, Some(true));
    assert!(j.finding.contains("best (0 to 0.4000)"), "{}", j.finding);
    assert!(
        m(0, "H_max").value.unwrap() > 0.0,
        "H = 1 against a falling table"
    );
    assert!(j.finding.contains(&vs[0].label), "{}", j.finding);
}

#[test]
fn the_impact_pressure_is_judged_against_the_median_and_its_band() {
    let vs = variants(CaseName::DamBreakPressure, true);
    let seed = run(&vs[0], &[], vec![0.0], serde_json::json!({}));
    let e = pressure_experiment(&seed).unwrap();
    let r = table_reference(&seed, PRESSURE_SENSOR).unwrap();
    let (ts, vs_scale) = (r.time_scale, r.value_scale);
    let t = times(seed.case.end_time, 4000);
    // The median itself in Pa; a second run 40 % higher and 0.5 later in T.
    let median: Vec<f64> = t.iter().map(|&t| e.median.at(t * ts) / vs_scale).collect();
    let late: Vec<f64> = t
        .iter()
        .map(|&t| 1.4 * e.median.at(t * ts - 0.5) / vs_scale)
        .collect();
    // At the reported H / 100, the median 0.12 late in T.
    let full = variants(CaseName::DamBreakPressure, false);
    let slightly_late: Vec<f64> = t
        .iter()
        .map(|&t| e.median.at(t * ts - 0.12) / vs_scale)
        .collect();
    // A kernel whose lattice sums the gradient to c = 0.63 of the true one holds the water back
    // with p / c: the median over 0.63.
    let biased: Vec<f64> = median.iter().map(|p| p / 0.63).collect();
    let ok = serde_json::json!({"status": "ok", "max_wall_penetration": -1e-3, "lattice_c": 1.0});
    let low_c =
        serde_json::json!({"status": "ok", "max_wall_penetration": -1e-3, "lattice_c": 0.63});
    // Sensor 1 reading its experimental event exactly.
    let s1 = table_reference(&seed, "S1_3mm").unwrap();
    let (s1_t, s1_p): (Vec<f64>, Vec<f64>) = s1.points.iter().copied().unzip();
    let s1_event = Series::new(s1_t, s1_p);
    let event: Vec<f64> = t
        .iter()
        .map(|&t| s1_event.at(t * s1.time_scale) / s1.value_scale)
        .collect();
    let runs = [
        run(
            &vs[0],
            &[(PRESSURE_SENSOR, median), ("S1_3mm", event)],
            t.clone(),
            ok.clone(),
        ),
        run(&vs[1], &[(PRESSURE_SENSOR, late)], t.clone(), ok.clone()),
        run(
            find(&full, "wendland_c2"),
            &[(PRESSURE_SENSOR, slightly_late)],
            t.clone(),
            ok,
        ),
        run(&vs[1], &[(PRESSURE_SENSOR, biased)], t, low_c),
    ];
    let j = dam_break_pressure(&runs);
    let m = |row: usize, key: &str| j.rows[row].2[key].clone();
    let exp_arrival = first_above(&e.median, 0.1).unwrap();
    assert!((m(0, "arrival_T").value.unwrap() - exp_arrival).abs() < 0.01);
    assert_eq!(m(0, "arrival_T").pass, Some(true));
    assert_eq!(m(0, "mean_P_3_6").pass, None, "reported; the bar is on P c");
    assert_eq!(m(0, "mean_P_3_6_c").pass, Some(true));
    assert!(m(0, "rms_P_2_7").value.unwrap() < 0.01);
    assert!(m(0, "band_share_2_7").value.unwrap() > 0.99);
    assert!((m(1, "arrival_T").value.unwrap() - exp_arrival - 0.5).abs() < 0.01);
    assert_eq!(m(1, "arrival_T").pass, Some(false), "0.5 late > 0.3");
    assert_eq!(m(1, "mean_P_3_6_c").pass, Some(false), "40 % high > 25 %");
    let at_h100 = m(2, "arrival_T");
    assert_eq!(at_h100.pass, Some(false), "0.12 late > 0.1 at H / 100");
    assert!(at_h100
        .bar
        .unwrap()
        .says
        .starts_with("from -0.2 to +0.1 of"));
    assert_eq!(
        m(2, "mean_P_3_6_c").pass,
        Some(true),
        "{:?}",
        m(2, "mean_P_3_6_c")
    );
    assert_eq!(
        m(2, "mean_P_3_6_c").bar.unwrap().says,
        format!(
            "within 10 % of {}",
            short(mean_over(&e.median, 3.0, 6.0).unwrap())
        )
    );
    let (event_arrival, event_mean) = event_numbers(&s1);
    let s1_arrival = m(0, "S1_3mm_arrival_T");
    assert!((s1_arrival.value.unwrap() - event_arrival.unwrap()).abs() < 0.01);
    assert_eq!(s1_arrival.pass, None, "reported without a bar");
    let s1_mean = m(0, "S1_3mm_mean_P_3_6_c").value.unwrap();
    assert!(
        (s1_mean / event_mean.unwrap() - 1.0).abs() < 0.01,
        "{s1_mean}"
    );
    assert_eq!(
        m(0, "S4_80mm_arrival_T").value,
        None,
        "no series, no number"
    );
    let median_mean = mean_over(&e.median, 3.0, 6.0).unwrap();
    assert!((m(3, "mean_P_3_6").value.unwrap() - median_mean / 0.63).abs() < 1e-3 * median_mean);
    assert_eq!(
        m(3, "mean_P_3_6_c").pass,
        Some(true),
        "{:?}",
        m(3, "mean_P_3_6_c")
    );
    assert!(
        j.finding.contains("closest arrival is gaussian"),
        "{}",
        j.finding
    );
}

/// Wendland C2 on its ladder H/50, H/100, H/200 arriving 0.4, 0.2 and 0.1 in T after the
/// median: first order against the experiment and by self-convergence, each spacing under its
/// own bar; the other kernels, at two spacings, get no self-convergence order.
#[test]
fn the_ladder_gives_each_spacing_its_bar_and_the_observed_order() {
    let full = variants(CaseName::DamBreakPressure, false);
    let seed = run(&full[0], &[], vec![0.0], serde_json::json!({}));
    let e = pressure_experiment(&seed).unwrap();
    let r = table_reference(&seed, PRESSURE_SENSOR).unwrap();
    let t = times(seed.case.end_time, 8000);
    let late = |delay: f64| -> Vec<f64> {
        t.iter()
            .map(|&t| e.median.at(t * r.time_scale - delay) / r.value_scale)
            .collect()
    };
    let ok = serde_json::json!({"status": "ok", "max_wall_penetration": -1e-3, "lattice_c": 1.0});
    let runs: Vec<RunData> = [
        ("gaussian_h50", 0.1),
        ("gaussian", 0.05),
        ("wendland_c2_h50", 0.4),
        ("wendland_c2", 0.2),
        ("wendland_c2_h200", 0.1),
    ]
    .iter()
    .map(|&(slug, delay)| {
        run(
            find(&full, slug),
            &[(PRESSURE_SENSOR, late(delay))],
            t.clone(),
            ok.clone(),
        )
    })
    .collect();
    let j = dam_break_pressure(&runs);
    let arrival = |row: usize| j.rows[row].2["arrival_T"].clone();
    assert_eq!(j.rows[2].1, "wendland_c2, H/50");
    assert!(arrival(2)
        .bar
        .unwrap()
        .says
        .starts_with("from -0.2 to +0.15"));
    assert_eq!(arrival(2).pass, Some(false), "0.4 late at H/50");
    assert_eq!(arrival(3).pass, Some(false), "0.2 late at H/100");
    assert_eq!(arrival(4).pass, Some(true), "0.1 late at H/200");
    let study = |kernel: &str, metric: &str| {
        j.convergence
            .iter()
            .find(|c| c.kernel == kernel && c.metric == metric)
            .unwrap()
            .clone()
    };
    let w = study("wendland_c2", "arrival_T");
    assert_eq!(w.resolution, ["H/50", "H/100", "H/200"]);
    assert_eq!(w.target, first_above(&e.median, 0.1));
    assert!((w.order.unwrap() - 1.0).abs() < 0.05, "{w:?}");
    assert!((w.self_order.unwrap() - 1.0).abs() < 0.1, "{w:?}");
    let g = study("gaussian", "arrival_T");
    assert_eq!(g.dp, [0.006, 0.003]);
    assert!((g.order.unwrap() - 1.0).abs() < 0.1, "{g:?}");
    assert_eq!(g.self_order, None);
    assert!(
        j.finding.contains("closest arrival is gaussian's"),
        "the finding is of the shown spacing: {}",
        j.finding
    );
    // The report shows the study, its figures, and the sensor at every spacing.
    let out = std::env::temp_dir().join(format!("sphlab-ladder-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let groups = [(CaseName::DamBreakPressure, runs)];
    crate::validate::report::write(&crate::validate::report::Inputs {
        out: &out,
        quick: false,
        judged: &[j],
        groups: &groups,
        failures: &[],
        wall_seconds: 0.0,
        made: 0,
    })
    .unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("### Convergence"), "{md}");
    assert!(
        md.contains("dp = 0.003 m (H / 100) in the finding and the figures"),
        "the shown spacing, not the first run's: {md}"
    );
    assert!(
        md.contains("| wendland_c2 | arrival_T | H/50: 2.8"),
        "the Wendland C2 arrivals across the ladder: {md}"
    );
    assert!(
        md.contains("| wendland_c2, H/200 |"),
        "a row per spacing: {md}"
    );
    for figure in [
        "convergence_dam_break_pressure_arrival_T.png",
        "convergence_dam_break_pressure_mean_P_3_6_c.png",
        "fig9_S2_15mm_ladder.png",
        "fig9_S2_15mm.png",
    ] {
        assert!(md.contains(figure), "{figure} in the report");
        assert!(out.join("figures").join(figure).is_file(), "{figure}");
    }
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let study = metrics["convergence"]["dam_break_pressure"]
        .as_array()
        .unwrap();
    assert!(study.iter().any(|c| c["metric"] == "arrival_T"
        && c["kernel"] == "wendland_c2"
        && c["dp"].as_array().unwrap().len() == 3));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn the_kernel_table_passes_and_a_blown_up_run_fails_loudly() {
    let j = kernels(1.3);
    assert!(failures(&[j]).is_empty());
    let vs = variants(CaseName::DamBreakFront, true);
    let t = times(0.05, 10);
    let broken = run(
        &vs[0],
        &[("front", vec![0.06; 11]), ("height", vec![0.1; 11])],
        t,
        serde_json::json!({"status": "blew_up"}),
    );
    let j = dam_break_front(&[broken]);
    let fails = failures(&[j]);
    assert!(fails.iter().any(|f| f.contains("completed")), "{fails:?}");
}

/// A soak run of 20 s: the potential energy falls from 260 J to 100 J over 5 s; at t = 10 s
/// the kinetic energy jumps by `kinetic_jump` J while the compression energy drops by
/// `compression_drop` J; the floor sensors read `floor` times the water's weight per floor
/// length over the last 2 s.
fn soak_run(kinetic_jump: f64, compression_drop: f64, floor: f64) -> RunData {
    let vs = variants(CaseName::DamBreakSoak, false);
    let t = times(20.0, 200);
    let mass = 180.0;
    let weight = mass * 9.81 / 1.61;
    let at_10 = |t: f64, v: f64| if (t - 10.0).abs() < 1e-9 { v } else { 0.0 };
    let potential: Vec<f64> = t
        .iter()
        .map(|&t| 100.0 + 160.0 * (1.0 - t / 5.0).max(0.0))
        .collect();
    let kinetic: Vec<f64> = t.iter().map(|&t| 0.01 + at_10(t, kinetic_jump)).collect();
    let compression: Vec<f64> = t
        .iter()
        .map(|&t| 1.0 - at_10(t, compression_drop))
        .collect();
    let sensor: Vec<f64> = t
        .iter()
        .map(|&t| weight * if t >= 18.0 { floor } else { 1.5 })
        .collect();
    let mut columns = vec![
        ("mass", vec![mass; t.len()]),
        ("kinetic_energy", kinetic),
        ("potential_energy", potential),
        ("compression_energy", compression),
    ];
    for name in FLOOR_SENSORS {
        columns.push((name, sensor.clone()));
    }
    run(
        &vs[0],
        &columns,
        t,
        serde_json::json!({"status": "ok", "simulated_time": 20.0, "max_mass_error": 0.0,
            "max_wall_penetration": -0.002, "max_speed": 0.01}),
    )
}

#[test]
fn the_soak_is_judged_on_its_total_energy_and_its_settled_floor() {
    // Kinetic energy drawn from compression is no rise of the total.
    let j = dam_break_soak(&[soak_run(0.5, 0.5, 1.015)]);
    let m = &j.rows[0].2;
    assert!(failures(std::slice::from_ref(&j)).is_empty());
    let e0 = 0.01 + 260.0 + 1.0;
    assert_eq!(m["energy_rise"].value, Some(0.0));
    assert_relative_eq!(
        m["mechanical_rise"].value.unwrap(),
        0.5 / e0,
        max_relative = 1e-9
    );
    assert_relative_eq!(
        m["start_compression"].value.unwrap(),
        1.0 / e0,
        max_relative = 1e-9
    );
    assert_relative_eq!(m["floor_ratio"].value.unwrap(), 1.015, max_relative = 1e-9);
    assert!(j.finding.contains("1.015 of its weight"), "{}", j.finding);
    for (run, failed) in [
        (soak_run(0.5, 0.0, 1.015), "energy_rise"),
        (soak_run(0.0, 0.0, 1.025), "floor_ratio"),
        (soak_run(0.0, 0.0, 0.975), "floor_ratio"),
    ] {
        let fails = failures(&[dam_break_soak(&[run])]);
        assert!(
            fails.len() == 1 && fails[0].contains(failed),
            "{failed}: {fails:?}"
        );
    }
    // 0.2 J is 7.7e-4 of E(0), inside the noise bar.
    let small = dam_break_soak(&[soak_run(0.2, 0.0, 1.0)]);
    assert!(failures(&[small]).is_empty());
}

#[test]
fn the_soak_case_file_states_the_water_s_weight() {
    let (case, look) = seed_case("dam_break_soak", &[]);
    let water: f64 = case
        .blocks
        .iter()
        .map(|b| (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]))
        .sum();
    let weight = case.fluid.rho0 * water * case.fluid.gravity / case.tank.size[0];
    let stated = look.constant(&case, "floor_middle").unwrap();
    assert_relative_eq!(stated, weight, max_relative = 1e-5);
}

/// Profiles off the exact one by a known share of u_max: the error comes out as made, its
/// bar fails beyond 1 % from 20 particles across (not at 10), and the study finds the order
/// the errors were made with.
#[test]
fn the_poiseuille_profiles_are_judged_against_the_series() {
    let quick = variants(CaseName::Analytic, true);
    // 2 % of u_max off at 10 across and 0.5 % at 20: second order.
    let runs: Vec<RunData> = quick
        .iter()
        .zip([0.02, 0.005])
        .map(|(variant, off)| {
            let mut data = run(
                variant,
                &[],
                vec![0.0, 1.0],
                serde_json::json!({
                    "status": "ok",
                    "max_mass_error": 0.0,
                    "max_wall_penetration": -1e-5,
                }),
            );
            let channel = Channel::of(Flow::Poiseuille, &data.case);
            let (l, peak) = (channel.width, channel.scale());
            data.profiles = PROFILE_TIMES
                .iter()
                .map(|&t| {
                    let rows = (0..10)
                        .map(|k| {
                            let y = (k as f64 + 0.5) * l / 10.0;
                            let bump = if k == 3 { off * peak } else { 0.0 };
                            (y, channel.u(y, t) + bump)
                        })
                        .collect();
                    (t, rows)
                })
                .collect();
            data
        })
        .collect();
    let j = analytic(&runs);
    let steady = profile_metric(1.0);
    assert_eq!(steady, "u_error_t1.0");
    let coarse = &j.rows[0].2[&steady];
    assert_relative_eq!(coarse.value.unwrap(), 0.02, max_relative = 1e-9);
    assert_eq!(coarse.pass, None, "no bar at 10 across");
    let fine = &j.rows[1].2[&steady];
    assert_relative_eq!(fine.value.unwrap(), 0.005, max_relative = 1e-9);
    assert_eq!(fine.pass, Some(true));
    let study = j.convergence.iter().find(|c| c.metric == steady).unwrap();
    assert_relative_eq!(study.order.unwrap(), 2.0, max_relative = 1e-9);
    assert!(j.finding.contains("Poiseuille: at L/20"), "{}", j.finding);
    assert!(j.finding.contains("0.5000 % at t = 1 s"), "{}", j.finding);
    // The Couette runs against their own series, over U: 3 % off at 10 across and 0.3 % at
    // 20, order log2(10) = 3.32.
    let couette: Vec<RunData> = quick[2..]
        .iter()
        .zip([0.03, 0.003])
        .map(|(variant, off)| {
            let mut data = run(
                variant,
                &[],
                vec![0.0, 1.0],
                serde_json::json!({"status": "ok"}),
            );
            let channel = Channel::of(Flow::Couette, &data.case);
            assert_relative_eq!(channel.scale(), 1.25e-5, max_relative = 1e-12);
            data.profiles = PROFILE_TIMES
                .iter()
                .map(|&t| {
                    let rows = (0..10)
                        .map(|k| {
                            let y = (k as f64 + 0.5) * channel.width / 10.0;
                            let bump = if k == 7 { off * channel.scale() } else { 0.0 };
                            (y, channel.u(y, t) + bump)
                        })
                        .collect();
                    (t, rows)
                })
                .collect();
            data
        })
        .collect();
    let jc = analytic(&couette);
    assert_relative_eq!(
        jc.rows[1].2[&steady].value.unwrap(),
        0.003,
        max_relative = 1e-9
    );
    let couette_study = jc
        .convergence
        .iter()
        .find(|c| c.metric == steady && c.kernel.starts_with("Couette"))
        .unwrap();
    assert_relative_eq!(
        couette_study.order.unwrap(),
        10f64.log2(),
        max_relative = 1e-9
    );
    assert!(jc.finding.contains("Couette: at L/20"), "{}", jc.finding);
    assert!(
        jc.finding.contains("0.3000 % at t = 1 s of U"),
        "{}",
        jc.finding
    );
    // 1.5 % at 20 across fails.
    let mut worse = runs;
    for (_, rows) in &mut worse[1].profiles {
        rows[3].1 += 0.01 * 1.25e-5;
    }
    let fails = failures(&[analytic(&worse)]);
    assert_eq!(fails.len(), 4, "{fails:?}");
}

/// Gauge records of a linear wave made with a known height and celerity: the judge finds the
/// height over theory and the wavelength; the bars apply at d/30, where a wave 12 % low fails
/// and one 5 % low holds.
#[test]
fn the_wavemaker_is_judged_against_linear_theory() {
    let full = variants(CaseName::Wavemaker, false);
    let record = |variant: &Variant, height: f64, celerity: f64| {
        let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
        let gauge = |x: f64| -> Vec<f64> {
            t.iter()
                .map(|&t| {
                    let phase = 2.0 * std::f64::consts::PI * (t - x / celerity);
                    0.3 + 0.5 * height * phase.sin()
                })
                .collect()
        };
        run(
            variant,
            &[
                ("gauge_1.5", gauge(1.5)),
                ("gauge_2.0", gauge(2.0)),
                ("gauge_2.5", gauge(2.5)),
            ],
            t.clone(),
            serde_json::json!({"status": "ok", "max_mass_error": 0.0, "max_wall_penetration": -1e-3}),
        )
    };
    let theory = WaveTheory::of(&record(&full[1], 0.05, 1.0).case).unwrap();
    assert_relative_eq!(theory.height, 0.051956, max_relative = 2e-5);
    assert_relative_eq!(theory.wavelength, 1.37295, max_relative = 1e-5);
    let celerity = theory.wavelength / theory.period;
    let runs = vec![
        record(&full[0], 0.8 * theory.height, celerity),
        record(&full[1], 0.95 * theory.height, 1.02 * celerity),
    ];
    let j = wavemaker(&runs);
    let coarse = &j.rows[0].2;
    assert_relative_eq!(
        coarse["height_ratio"].value.unwrap(),
        0.8,
        max_relative = 1e-3
    );
    assert_eq!(coarse["height_ratio"].pass, None, "no bar at d/15");
    let fine = &j.rows[1].2;
    assert_relative_eq!(
        fine["height_ratio"].value.unwrap(),
        0.95,
        max_relative = 1e-3
    );
    assert_eq!(fine["height_ratio"].pass, Some(true));
    assert_relative_eq!(
        fine["wavelength_ratio"].value.unwrap(),
        1.02,
        max_relative = 1e-3
    );
    assert_eq!(fine["wavelength_ratio"].pass, Some(true));
    assert_relative_eq!(
        fine["height_gauge_1.5"].value.unwrap(),
        0.95 * theory.height,
        max_relative = 1e-3
    );
    assert!(
        j.finding.contains("wendland_c2 + KGC: at d/30"),
        "{}",
        j.finding
    );
    let low = wavemaker(&[record(&full[1], 0.88 * theory.height, 1.06 * celerity)]);
    let fails = failures(&[low]);
    assert_eq!(fails.len(), 2, "{fails:?}");
}

/// Taylor-Green runs whose largest speed decays at 1.03 b (50 a side) and 1.06 b (100), their
/// kinetic energy at 1.01 x 2b: the rates are the slopes of the logarithms, the speed's judged
/// within 10 % at 50 and 5 % at 100; the L1 error at the end is the last row's, halving over
/// the ladder (order 1).
#[test]
fn taylor_green_decay_is_the_slope_of_the_log_speed() {
    let full = variants(CaseName::TaylorGreen, false);
    assert_eq!(full.len(), 2);
    let runs: Vec<RunData> = full
        .iter()
        .zip([(1.03, 0.02), (1.06, 0.01)])
        .map(|(v, (factor, l1))| {
            let b = -8.0 * std::f64::consts::PI.powi(2) / 100.0;
            let t = times(2.0, 4);
            let energy = t
                .iter()
                .map(|&t| 250.0 * (1.01 * 2.0 * b * t).exp())
                .collect();
            let mut data = run(
                v,
                &[("kinetic_energy", energy)],
                t,
                serde_json::json!({"status": "ok", "max_mass_error": 0.0}),
            );
            let b = vortices(&data.case).unwrap().decay_rate(data.case.fluid.nu);
            data.decay = (0..=100)
                .map(|k| {
                    let t = 0.02 * f64::from(k);
                    // A wiggle that a least-squares line averages out.
                    let wiggle = 1e-3 * (-1f64).powi(k);
                    DecayRow {
                        t,
                        max_speed: (factor * b * t + wiggle).exp(),
                        l1_error: l1 * t / 2.0,
                    }
                })
                .collect();
            data
        })
        .collect();
    let j = taylor_green(&runs);
    let (coarse, fine) = (&j.rows[0].2, &j.rows[1].2);
    assert_eq!(j.rows[1].0, "wendland_c2");
    assert_relative_eq!(
        coarse["decay_ratio"].value.unwrap(),
        1.03,
        max_relative = 1e-4
    );
    assert_eq!(coarse["decay_ratio"].pass, Some(true), "within 10 % at 50");
    assert_relative_eq!(
        fine["decay_ratio"].value.unwrap(),
        1.06,
        max_relative = 1e-4
    );
    assert_eq!(
        fine["decay_ratio"].pass,
        Some(false),
        "not within 5 % at 100"
    );
    assert_relative_eq!(
        fine["decay_rate"].value.unwrap(),
        -1.06 * 8.0 * std::f64::consts::PI.powi(2) / 100.0,
        max_relative = 1e-4
    );
    assert_relative_eq!(
        fine["l1_error_end"].value.unwrap(),
        0.01,
        max_relative = 1e-12
    );
    assert!(!coarse.contains_key("max_wall_penetration"), "no walls");
    assert_relative_eq!(
        fine["energy_decay_ratio"].value.unwrap(),
        1.01,
        max_relative = 1e-12
    );
    assert_eq!(fine["energy_decay_ratio"].pass, None, "reported, no bar");
    let study = j
        .convergence
        .iter()
        .find(|c| c.metric == "l1_error_end")
        .unwrap();
    assert_relative_eq!(study.order.unwrap(), 1.0, max_relative = 1e-9);
    assert!(j.finding.contains("at L/100"), "{}", j.finding);
}

/// Gauges listed in any order are taken from the piston outwards, so the wavelength is
/// measured between the nearest and the farthest.
#[test]
fn gauges_are_taken_by_x() {
    let probes = "probe=[{name = \"far\", kind = \"gauge\", at = [2.5]}, {name = \"near\", kind = \"gauge\", at = [1.5]}, {name = \"mid\", kind = \"gauge\", at = [2.0]}]";
    let (case, _) = seed_case("wavemaker", &[probes.to_string()]);
    let names: Vec<String> = gauges(&case).into_iter().map(|g| g.0).collect();
    assert_eq!(names, ["near", "mid", "far"]);
}
