//! The picture keys and references: checked with errors naming the file and the key, and
//! written back resolved.

use super::*;
use sphlab::case::Override;

/// A still tank 0.5 m deep in a 1.0 x 0.7 m tank, dp = 0.02 m: the base the tests alter.
const BASE: &str = r#"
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

/// The case of `text` with `sets`, and its presentation.
fn parse(text: &str, sets: &[&str]) -> Result<(Case, Presentation), CaseError> {
    let overrides: Vec<Override> = sets
        .iter()
        .map(|s| Override::parse(s))
        .collect::<Result<_, _>>()?;
    let mut case = Case::parse(text, "case.toml", "t", &overrides)?;
    let presentation = Presentation::resolve(&mut case)?;
    Ok((case, presentation))
}

/// The error of `sets` on the base case, as the user reads it.
fn error(sets: &[&str]) -> String {
    parse(BASE, sets).expect_err("the input is bad").to_string()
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
fn picture_settings_are_checked_and_defaulted() {
    let (case, look) = parse(BASE, &[]).unwrap();
    assert_eq!(look.pictures.image_size, (1200, 600));
    assert!(!look.pictures.animation && look.pictures.plots);
    let top = 1000.0 * 9.81 * 0.5;
    assert_eq!(
        look.pictures.pressure_range,
        (0.0, top),
        "rho0 g H of the block"
    );
    // Without gravity: +-1 % of rho0 c0^2, here +-1000 Pa.
    let (_, weightless) = parse(BASE, &["fluid.gravity=0", "fluid.c0=10"]).unwrap();
    assert_eq!(weightless.pictures.pressure_range, (-1000.0, 1000.0));
    assert_eq!(
        case.file.output.pictures.get("image_size"),
        Some(&toml::Value::Array(vec![1200.into(), 600.into()])),
        "the resolved file holds the defaults"
    );
    assert_mentions(
        &error(&["output.animaton=true"]),
        &[
            "case.toml",
            "output",
            "animaton",
            "animation",
            "image_size",
            "frame_interval",
        ],
    );
    assert_mentions(
        &error(&["output.image_size=[10, 600]"]),
        &["output.image_size", "200 to 8000"],
    );
    assert_mentions(
        &error(&["output.pressure_range=[5.0, 1.0]"]),
        &["output.pressure_range", "low < high"],
    );
    assert_mentions(
        &error(&["output.view.plane=\"xy\""]),
        &["output.view", "3D runs only"],
    );
    assert_mentions(
        &error(&["output.view.plane=\"zz\""]),
        &["output.view.plane", "xz", "yz", "xy"],
    );
}

#[test]
fn a_3d_view_is_a_plane_with_an_optional_slice() {
    let text = BASE
        .replace("dim = 2", "dim = 3")
        .replace("size = [1.0, 0.7]", "size = [1.0, 0.2, 0.7]")
        .replace("min = [0.0, 0.0]", "min = [0.0, 0.0, 0.0]")
        .replace("max = [1.0, 0.5]", "max = [1.0, 0.2, 0.5]")
        .replace("at = [0.095, 0.02]", "at = [0.095, 0.1, 0.02]");
    let plane = |sets: &[&str]| match parse(&text, sets).unwrap().1.pictures.view {
        View::Plane(p) => p,
        View::Camera(c) => panic!("a plane was asked for, not {c:?}"),
    };
    let p = plane(&[]);
    assert_eq!(p.axes, (0, 2), "x across, z up");
    assert_eq!(p.slice, None);
    let p = plane(&["output.view.plane=\"yz\"", "output.view.at=0.3"]);
    assert_eq!(p.axes, (1, 2));
    assert_eq!(p.slice, Some((0, 0.3)));
    // A camera, with its defaults, and refused beside a plane or with a bad angle.
    let (_, look) = parse(&text, &["output.view.camera={azimuth = -40.0}"]).unwrap();
    assert_eq!(
        look.pictures.view,
        View::Camera(Camera {
            azimuth: -40.0,
            elevation: 25.0
        })
    );
    let camera_error = |sets: &[&str]| parse(&text, sets).unwrap_err().to_string();
    let e = camera_error(&["output.view.camera={}", "output.view.plane=\"xy\""]);
    assert_mentions(&e, &["output.view.camera", "without output.view.plane"]);
    let e = camera_error(&["output.view.camera={elevation = 95.0}"]);
    assert_mentions(&e, &["output.view.camera", "-90 to 90"]);
    let e = camera_error(&["output.view.camera={zoom = 2.0}"]);
    assert_mentions(&e, &["output.view.camera", "zoom"]);
    let e = error(&["output.view.camera={}"]);
    assert_mentions(&e, &["output.view", "3D runs only"]);
}

/// BASE with a reference to `file` (written with `csv`) and extra reference keys.
fn with_reference(csv: &str, keys: &str) -> (String, std::path::PathBuf) {
    let file = std::env::temp_dir().join(format!(
        "sphlab-ref-{}-{}.csv",
        std::process::id(),
        keys.len()
    ));
    std::fs::write(&file, csv).unwrap();
    let text = format!(
        "{BASE}\n[[reference]]\nprobe = \"A\"\nlabel = \"data\"\nfile = \"{}\"\n{keys}\n",
        file.display()
    );
    (text, file)
}

#[test]
fn references_are_read_and_checked() {
    let csv = "# provenance\nT,P,other\n0.5,1.0,9\n1.0,2.0,9\n";
    let (text, file) = with_reference(
        csv,
        "columns = [\"T\", \"P\"]\ntime_scale = 2.0\nvalue_scale = 0.001",
    );
    let (case, look) = parse(&text, &[]).unwrap();
    let r = &look.references[0];
    assert_eq!(r.probe, 0);
    assert_eq!(r.in_run_units(), vec![(0.25, 1000.0), (0.5, 2000.0)]);
    let resolved = case.file.reference[0]["file"].as_str().unwrap();
    assert!(std::path::Path::new(resolved).is_absolute(), "{resolved}");
    std::fs::remove_file(&file).unwrap();

    let (text, file) = with_reference(csv, "columns = [\"T\", \"Q\"]");
    assert_mentions(
        &parse(&text, &[]).unwrap_err().to_string(),
        &["reference[0].columns", "`Q`", "\"T\", \"P\", \"other\""],
    );
    std::fs::remove_file(&file).unwrap();
    let (text, file) = with_reference(csv, "");
    assert_mentions(
        &parse(&text, &[]).unwrap_err().to_string(),
        &["reference[0].columns", "is required"],
    );
    std::fs::remove_file(&file).unwrap();

    let missing = format!(
        "{BASE}\n[[reference]]\nprobe = \"A\"\nlabel = \"x\"\nfile = \"no/such.csv\"\ncolumns = [\"T\", \"P\"]\n"
    );
    assert_mentions(
        &parse(&missing, &[]).unwrap_err().to_string(),
        &["reference[0].file", "no/such.csv", "cannot be read"],
    );
    let wrong_probe = format!("{BASE}\n[[reference]]\nprobe = \"B\"\nlabel = \"x\"\nvalue = 1.0\n");
    assert_mentions(
        &parse(&wrong_probe, &[]).unwrap_err().to_string(),
        &["reference[0].probe", "`B`", "[\"A\"]"],
    );
    let both = format!("{BASE}\n[[reference]]\nprobe = \"A\"\nlabel = \"x\"\n");
    assert_mentions(
        &parse(&both, &[]).unwrap_err().to_string(),
        &["reference[0]", "exactly one of `value`", "`file`"],
    );
    let constant = format!("{BASE}\n[[reference]]\nprobe = \"A\"\nlabel = \"x\"\nvalue = 4708.8\n");
    let (_, look) = parse(&constant, &[]).unwrap();
    assert_eq!(look.references[0].data, ReferenceData::Constant(4708.8));
    let typo = format!("{BASE}\n[[reference]]\nprobe = \"A\"\nlabel = \"x\"\nvalu = 1.0\n");
    assert_mentions(
        &parse(&typo, &[]).unwrap_err().to_string(),
        &["reference[0]", "valu"],
    );
}
