//! The overlay normalisation on a synthetic case: a reference given as T = t * 2 and
//! Y = value * 10 must land on the run's curve in both the run's units and the data's.

use super::*;
use sphlab::case::Case;

fn case_with_reference(csv: &std::path::Path) -> (Case, Presentation) {
    let text = format!(
        r#"
dim = 2
[kernel]
name = "wendland_c2"
[resolution]
dp = 0.1
[time]
end = 1.0
output_interval = 0.25
[tank]
size = [2.0, 1.0]
walls = ["left", "right", "bottom"]
[[fluid_block]]
min = [0.0, 0.0]
max = [1.0, 0.5]
[[probe]]
name = "front"
kind = "front"
[[probe]]
name = "height"
kind = "height"
[[reference]]
probe = "front"
label = "synthetic data"
file = "{}"
columns = ["T", "Z"]
time_scale = 2.0
value_scale = 10.0
axes = ["T = 2 t", "Z = 10 x"]
[[reference]]
probe = "height"
label = "theory"
value = 0.5
"#,
        csv.display()
    );
    let mut case = Case::parse(&text, "synthetic.toml", "synthetic", &[]).unwrap();
    let look = Presentation::resolve(&mut case).unwrap();
    (case, look)
}

#[test]
fn references_are_drawn_in_the_run_units_and_the_run_in_the_data_units() {
    let csv = std::env::temp_dir().join(format!("sphlab-synthetic-{}.csv", std::process::id()));
    // The run below is x(t) = 1 + t, so the data Z = 10 (1 + T / 2) lies on it; T = 3 is
    // past the run's end (t = 1.5 > 1) and is left out.
    std::fs::write(
        &csv,
        "# synthetic\nT,Z\n0.5,12.5\n1.0,15.0\n2.0,20.0\n3.0,25.0\n",
    )
    .unwrap();
    let (case, look) = case_with_reference(&csv);
    let series = Table::parse(
        "t,front,height,mass,kinetic_energy,potential_energy,compression_energy\n\
         0,1.0,0.5,1,0,0,0\n0.25,1.25,0.45,1,0,0,0\n0.5,1.5,0.4,1,0,0,0\n0.75,1.75,0.35,1,0,0,0\n1,2.0,0.3,1,0,0,0\n",
    )
    .unwrap();
    let plots = series_plots(&case, &look, &series);
    let stems: Vec<&str> = plots.iter().map(|(s, _)| s.as_str()).collect();
    assert_eq!(stems, ["front_height", "front_vs_synthetic_data"]);

    let run_units = &plots[0].1;
    assert_eq!(run_units.y_label, "length [m]");
    let labels: Vec<&str> = run_units.curves.iter().map(|c| c.label.as_str()).collect();
    assert_eq!(labels, ["front", "synthetic data", "height", "theory"]);
    let data = &run_units.curves[1];
    assert_eq!(data.stroke, Stroke::Markers);
    assert_eq!(
        data.colour, run_units.curves[0].colour,
        "data share the probe's colour"
    );
    assert_eq!(data.points.len(), 3);
    for &(t, x) in &data.points {
        assert!(
            (x - (1.0 + t)).abs() < 1e-12,
            "({t}, {x}) is off the run's x = 1 + t"
        );
    }
    assert_eq!(run_units.curves[3].points, vec![(0.0, 0.5), (1.0, 0.5)]);
    assert_eq!(run_units.curves[3].stroke, Stroke::Dashed);

    let normalised = &plots[1].1;
    assert_eq!(normalised.x_label, "T = 2 t");
    assert_eq!(normalised.y_label, "Z = 10 x");
    let run = &normalised.curves[0];
    assert_eq!(
        run.points[4],
        (2.0, 20.0),
        "t = 1, x = 2 becomes T = 2, Z = 20"
    );
    assert_eq!(
        normalised.curves[1].points,
        vec![(0.5, 12.5), (1.0, 15.0), (2.0, 20.0)]
    );
    std::fs::remove_file(&csv).unwrap();
}

#[test]
fn slugs_name_files_safely() {
    assert_eq!(
        slug("Martin & Moyce 1952, Table 2"),
        "martin_moyce_1952_table_2"
    );
    assert_eq!(slug("  rho0 g h = 4708.8 Pa "), "rho0_g_h_4708_8_pa");
}
