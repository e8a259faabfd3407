//! Every metric docs/cases.md names, for every run, judged against the docs/cases.md bars, and the
//! finding of each case in one paragraph of numbers.

use super::convergence::{self, Convergence};
use super::matrix::{CaseName, Flow, Variant, PROFILE_TIMES};
use super::metrics;
use super::metrics::{
    deviation_at, first_above, max_over, mean_over, rms_against, share_inside, std_over, Deviation,
    Series,
};
use super::vortex::DecayRow;
use serde::Serialize;
use sphlab::analytic::{couette, poiseuille, poiseuille_peak, TaylorGreen};
use sphlab::case::Case;
use sphlab::kernel::{catalogue, properties, KernelSpec, Normalisation};
use sphlab::probe::ProbeKind;
use sphlab_viz::settings::ReferenceData;
use sphlab_viz::table::Table;
use sphlab_viz::Presentation;
use std::collections::BTreeMap;

/// An acceptance bar: the value must lie in [min, max].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Bar {
    /// Lower limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Upper limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// The bar in words, e.g. "within 3 % of 1".
    pub says: String,
}

impl Bar {
    /// |value / target - 1| <= tolerance.
    pub fn within(target: f64, tolerance: f64) -> Self {
        let (a, b) = (target * (1.0 - tolerance), target * (1.0 + tolerance));
        Self {
            min: Some(a.min(b)),
            max: Some(a.max(b)),
            says: format!("within {} % of {}", 100.0 * tolerance, short(target)),
        }
    }

    /// |value - target| <= tolerance.
    pub fn around(target: f64, tolerance: f64) -> Self {
        Self {
            min: Some(target - tolerance),
            max: Some(target + tolerance),
            says: format!("within {tolerance} of {}", short(target)),
        }
    }

    /// target - below <= value <= target + above.
    pub fn between(target: f64, below: f64, above: f64) -> Self {
        Self {
            min: Some(target - below),
            max: Some(target + above),
            says: format!("from -{below} to +{above} of {}", short(target)),
        }
    }

    /// value <= limit.
    pub fn at_most(limit: f64) -> Self {
        Self {
            min: None,
            max: Some(limit),
            says: format!("at most {limit:e}"),
        }
    }

    fn holds(&self, v: f64) -> bool {
        v.is_finite() && self.min.is_none_or(|m| v >= m) && self.max.is_none_or(|m| v <= m)
    }
}

/// A number for prose: 4 significant digits.
pub fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    if v.abs() < 1e-3 {
        format!("{v:.3e}")
    } else {
        format!("{v:.digits$}")
    }
}

/// One measured number, with its bar if docs/cases.md sets one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metric {
    /// The value; `None` when it could not be measured (e.g. the front never arrived).
    pub value: Option<f64>,
    /// Its unit ("-" for a ratio).
    pub unit: &'static str,
    /// The bar.
    pub bar: Option<Bar>,
    /// Whether the bar holds; `None` without a bar.
    pub pass: Option<bool>,
}

impl Metric {
    fn new(value: Option<f64>, unit: &'static str, bar: Option<Bar>) -> Self {
        let pass = bar.as_ref().map(|b| value.is_some_and(|v| b.holds(v)));
        Self {
            value,
            unit,
            bar,
            pass,
        }
    }
}

/// The metrics of one variant, by name.
pub type Metrics = BTreeMap<String, Metric>;

/// A finished run, as the judge reads it.
pub struct RunData {
    /// What it is.
    pub variant: Variant,
    /// The resolved case.
    pub case: Case,
    /// Its references and picture settings.
    pub look: Presentation,
    /// summary.json.
    pub summary: serde_json::Value,
    /// series.csv.
    pub series: Table,
    /// The run's output folder.
    pub dir: std::path::PathBuf,
    /// The velocity profiles of a channel flow: (t, (y, u) per row of particles).
    pub profiles: Vec<(f64, Vec<(f64, f64)>)>,
    /// The decay of Taylor-Green vortices, one row per frame.
    pub decay: Vec<DecayRow>,
}

impl RunData {
    /// Probe `name` against t.
    pub fn column(&self, name: &str) -> Option<Series> {
        let t = self.series.column("t")?;
        let y = self.series.column(name)?;
        (!t.is_empty()).then(|| Series::new(t, y))
    }

    fn number(&self, key: &str) -> Option<f64> {
        self.summary.get(key)?.as_f64()
    }

    fn completed(&self) -> bool {
        self.summary.get("status").and_then(|s| s.as_str()) == Some("ok")
    }
}

/// A judged case: per variant (in matrix order) its label and metrics, and the finding.
pub struct Judged {
    /// The case.
    pub case: CaseName,
    /// (slug, label with its resolution, metrics) per variant.
    pub rows: Vec<(String, String, Metrics)>,
    /// One paragraph stating what the numbers at the shown resolution say.
    pub finding: String,
    /// The metrics across the case's ladder of spacings, per kernel measured at two or more.
    pub convergence: Vec<Convergence>,
}

fn insert(m: &mut Metrics, key: &str, value: Option<f64>, unit: &'static str, bar: Option<Bar>) {
    m.insert(key.to_string(), Metric::new(value, unit, bar));
}

fn completed_metric(m: &mut Metrics, run: &RunData) {
    insert(
        m,
        "completed",
        Some(if run.completed() { 1.0 } else { 0.0 }),
        "-",
        Some(Bar {
            min: Some(1.0),
            max: None,
            says: "the run reaches its end time".into(),
        }),
    );
    // A case without walls has nothing to penetrate.
    if run.case.wall_particles() > 0 {
        let deepest = run.summary.get("wall_penetration");
        let field = |key: &str| deepest.and_then(|d| d.get(key));
        let beyond = run.number("max_wall_penetration").is_some_and(|d| d > 0.0);
        let whom = match (field("particle"), field("wall"), field("time")) {
            (Some(particle), Some(wall), Some(t)) if beyond => format!(
                "; deepest: particle {particle}, {}{}, t = {:.4} s, at {}",
                wall.as_str().unwrap_or("?"),
                field("face")
                    .and_then(|f| f.as_str())
                    .map_or(String::new(), |f| format!(" ({f} face)")),
                t.as_f64().unwrap_or(f64::NAN),
                field("position").map_or(String::new(), |p| p.to_string())
            ),
            _ => String::new(),
        };
        insert(
            m,
            "max_wall_penetration",
            run.number("max_wall_penetration"),
            "m",
            Some(Bar {
                min: None,
                max: Some(0.0),
                says: format!("no fluid particle beyond a wall face{whom}"),
            }),
        );
    }
}

/// The mass error over the run, with the bar that it is exact to rounding.
fn exact_mass_metric(m: &mut Metrics, run: &RunData) {
    insert(
        m,
        "max_mass_error",
        run.number("max_mass_error"),
        "-",
        Some(Bar::at_most(1e-12)),
    );
}

/// The theory value of a constant reference of `probe`.
pub fn constant_reference(run: &RunData, probe: &str) -> Option<f64> {
    run.look.constant(&run.case, probe)
}

/// A probe's reference file: where it is, its normalisation and its points.
pub struct TableRef {
    /// The CSV.
    pub file: std::path::PathBuf,
    /// Data time per run second.
    pub time_scale: f64,
    /// Data value per probe unit.
    pub value_scale: f64,
    /// (T, Y) points in the data's normalisation.
    pub points: Vec<(f64, f64)>,
}

/// The table reference of `probe`.
pub fn table_reference(run: &RunData, probe: &str) -> Option<TableRef> {
    match &run.look.table(&run.case, probe)?.data {
        ReferenceData::Table {
            file,
            t,
            y,
            time_scale,
            value_scale,
            ..
        } => Some(TableRef {
            file: file.clone(),
            time_scale: *time_scale,
            value_scale: *value_scale,
            points: t.iter().copied().zip(y.iter().copied()).collect(),
        }),
        ReferenceData::Constant(_) => None,
    }
}

/// The probe of the still tank.
pub const HYDROSTATIC_PROBE: &str = "A";

/// Still tank: p_A over the last third of the run against rho g h and against the lattice
/// prediction rho g h / c.
pub fn hydrostatic(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    let mut uncorrected = Vec::new();
    let mut corrected = Vec::new();
    // (label, fastest particle at the end) of the runs whose lattice holds, and of the rest.
    let mut holds: Vec<(String, f64)> = Vec::new();
    let mut slides: Vec<(String, f64)> = Vec::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        let theory = constant_reference(run, HYDROSTATIC_PROBE).unwrap_or(f64::NAN);
        let end = run.number("simulated_time").unwrap_or(0.0);
        let window = (end * 2.0 / 3.0, end);
        let p = run.column(HYDROSTATIC_PROBE).filter(|_| run.completed());
        let mean = p.as_ref().and_then(|p| mean_over(p, window.0, window.1));
        let ratio = mean.map(|m| m / theory);
        let c = run.number("lattice_c");
        let v = &run.variant;
        let ratio_bar = if v.corrected {
            Some(Bar::within(1.0, 0.01))
        } else if !matches!(v.kernel, KernelSpec::Rational { .. }) {
            Some(Bar::within(1.0, 0.03))
        } else {
            None
        };
        insert(&mut m, "p_A_mean", mean, "Pa", None);
        insert(&mut m, "p_A_ratio", ratio, "-", ratio_bar);
        insert(&mut m, "predicted_ratio", c.map(|c| 1.0 / c), "-", None);
        if !v.corrected {
            let vs = ratio.zip(c).map(|(r, c)| r * c);
            insert(
                &mut m,
                "ratio_over_prediction",
                vs,
                "-",
                Some(Bar::within(1.0, 0.03)),
            );
            if let (Some(r), Some(c)) = (ratio, c) {
                uncorrected.push((v.label.clone(), r, 1.0 / c, v.kernel));
            }
        } else if let Some(r) = ratio {
            corrected.push((v.label.clone(), r));
        }
        insert(
            &mut m,
            "p_A_std",
            p.as_ref().and_then(|p| std_over(p, window.0, window.1)),
            "Pa",
            None,
        );
        let lambda = run.number("lattice_lambda");
        let speed = run.number("max_speed");
        insert(&mut m, "lattice_lambda", lambda, "-", None);
        insert(&mut m, "max_speed", speed, "m/s", None);
        if let (Some(_), Some(speed), true) = (lambda, speed, run.completed()) {
            if run.number("shear_growth_rate").is_none() {
                &mut holds
            } else {
                &mut slides
            }
            .push((v.label.clone(), speed));
        }
        exact_mass_metric(&mut m, run);
        rows.push((v.slug.clone(), v.label.clone(), m));
    }
    let is_paper = |k: &KernelSpec| {
        matches!(
            k,
            KernelSpec::Rational {
                normalisation: Normalisation::Paper,
                ..
            }
        )
    };
    let exact: Vec<_> = uncorrected.iter().filter(|u| !is_paper(&u.3)).collect();
    let mut finding = String::new();
    if let (Some(lo), Some(hi)) = (
        exact.iter().min_by(|a, b| a.1.total_cmp(&b.1)),
        exact.iter().max_by(|a, b| a.1.total_cmp(&b.1)),
    ) {
        let worst = exact
            .iter()
            .map(|u| (u, (u.1 / u.2 - 1.0).abs()))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("at least one exactly normalised run");
        finding.push_str(&format!(
            "Without gradient correction the exactly normalised kernels read p_A / rho g h from {} ({}) to {} ({}). The lattice prediction 1/c accounts for this to within {} % (largest gap: {}). ",
            short(lo.1), lo.0, short(hi.1), hi.0, short(100.0 * worst.1), worst.0.0
        ));
    }
    let paper: Vec<_> = uncorrected.iter().filter(|u| is_paper(&u.3)).collect();
    if !paper.is_empty() {
        let listed: Vec<String> = paper
            .iter()
            .map(|u| format!("{} reads {} (1/c = {})", u.0, short(u.1), short(u.2)))
            .collect();
        finding.push_str(&format!(
            "With the paper's printed normalisation constant the kernel integrates to less than 1 and the pressure rises with it: {}. ",
            listed.join(", ")
        ));
    }
    let exact_corrected: Vec<_> = corrected
        .iter()
        .filter(|c| !c.0.contains("paper"))
        .collect();
    if let Some(worst) = exact_corrected
        .iter()
        .max_by(|a, b| (a.1 - 1.0).abs().total_cmp(&(b.1 - 1.0).abs()))
    {
        finding.push_str(&format!(
            "With the Bonet-Lok correction the exactly normalised kernels read rho g h within {} % (worst: {}).",
            short(100.0 * (worst.1 - 1.0).abs()),
            worst.0
        ));
    }
    let range = |v: &[(String, f64)]| {
        let lo = v.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
        let hi = v.iter().map(|x| x.1).fold(0.0, f64::max);
        format!("{} to {} m/s", short(lo), short(hi))
    };
    if !holds.is_empty() && !slides.is_empty() {
        let names: Vec<&str> = holds.iter().map(|x| x.0.as_str()).collect();
        finding.push_str(&format!(
            " The square start lattice holds under pressure (lambda >= 0, `sphlab kernels`) in {} of the {} runs ({}), which end with the fastest particle at {}; in the other {} alternate rows slide past each other from the floor up and reorder the lattice, and they end at {}.",
            holds.len(),
            holds.len() + slides.len(),
            names.join(", "),
            range(&holds),
            slides.len(),
            range(&slides),
        ));
    }
    Judged {
        case: CaseName::Hydrostatic,
        rows,
        finding,
        convergence: Vec::new(),
    }
}

/// The wall sensor judged against the repeated-run statistics.
pub const PRESSURE_SENSOR: &str = "S2_15mm";

/// The experimental median and band of the 15 mm sensor in (T, P).
pub struct Experiment {
    /// Median over the repeats.
    pub median: Series,
    /// 2.5 % percentile.
    pub lower: Series,
    /// 97.5 % percentile.
    pub upper: Series,
}

/// Reads the sensor's percentile file named by the case's reference.
pub fn pressure_experiment(run: &RunData) -> Option<Experiment> {
    let table = Table::read(&table_reference(run, PRESSURE_SENSOR)?.file).ok()?;
    let t = table.column("T")?;
    let series = |name: &str| table.column(name).map(|y| Series::new(t.clone(), y));
    Some(Experiment {
        median: series("median")?,
        lower: series("p2_5")?,
        upper: series("p97_5")?,
    })
}

/// The pressure probes other than [`PRESSURE_SENSOR`] that have a table reference (Lobovsky's
/// sensors 1, 3 and 4 against one experimental event), with that reference.
pub fn event_sensors(run: &RunData) -> Vec<(String, TableRef)> {
    run.case
        .probes
        .iter()
        .filter(|p| matches!(p.kind, ProbeKind::Pressure { .. }) && p.name != PRESSURE_SENSOR)
        .filter_map(|p| Some((p.name.clone(), table_reference(run, &p.name)?)))
        .collect()
}

/// The arrival (first T with P > 0.1) and the mean P over T in [3, 6] of P(T).
fn arrival_and_plateau(p: &Series) -> (Option<f64>, Option<f64>) {
    (first_above(p, 0.1), mean_over(p, 3.0, 6.0))
}

/// [`arrival_and_plateau`] of a reference's points.
pub fn event_numbers(reference: &TableRef) -> (Option<f64>, Option<f64>) {
    let (t, y) = reference.points.iter().copied().unzip();
    arrival_and_plateau(&Series::new(t, y))
}

/// The 15 mm sensor's bars at a resolution of H / dp particles over the column height
/// (docs/cases.md section 2): the coarse-test floor below H / 50, tighter from there.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ImpactBars {
    /// How early the arrival may be, in T.
    early: f64,
    /// How late.
    late: f64,
    /// The relative tolerance of the mean P over T in [3, 6].
    mean: f64,
}

impl ImpactBars {
    fn at(h_over_dp: f64) -> Self {
        // Rounded: dp = 0.006 m is H / 50 within round-off.
        match h_over_dp.round() {
            r if r >= 100.0 => Self {
                early: 0.2,
                late: 0.1,
                mean: 0.10,
            },
            r if r >= 50.0 => Self {
                early: 0.2,
                late: 0.15,
                mean: 0.15,
            },
            _ => Self {
                early: 0.3,
                late: 0.3,
                mean: 0.25,
            },
        }
    }
}

/// Dam-break pressure: arrival, peak, mean over T in [3, 6], RMS and band share over [2, 7] at
/// the 15 mm sensor, in P = p / (rho0 g H) against T = t sqrt(g / H).
pub fn dam_break_pressure(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    let mut summary = Vec::new();
    let mut exp_numbers = None;
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        let exp = pressure_experiment(run);
        let scales = table_reference(run, PRESSURE_SENSOR).map(|r| (r.time_scale, r.value_scale));
        let p = run
            .column(PRESSURE_SENSOR)
            .zip(scales)
            .map(|(s, (ts, vs))| s.scaled(ts, vs));
        let (exp_arrival, exp_mean) = exp
            .as_ref()
            .map(|e| arrival_and_plateau(&e.median))
            .unwrap_or((None, None));
        exp_numbers = Some((exp_arrival, exp_mean));
        let (arrival, mean) = p.as_ref().map_or((None, None), arrival_and_plateau);
        let bars = ImpactBars::at(run.case.column_height() / run.case.dp);
        insert(
            &mut m,
            "arrival_T",
            arrival,
            "-",
            exp_arrival.map(|a| Bar::between(a, bars.early, bars.late)),
        );
        insert(
            &mut m,
            "peak_P",
            p.as_ref()
                .map(|p| p.y.iter().copied().fold(f64::NEG_INFINITY, f64::max)),
            "-",
            None,
        );
        insert(&mut m, "mean_P_3_6", mean, "-", None);
        // Judged against the lattice prediction, as the still tank: an uncorrected gradient
        // sums to c times the true one, so any pressure that holds the water back is p / c.
        let c = if run.variant.corrected {
            Some(1.0)
        } else {
            run.number("lattice_c")
        };
        let plateau = mean.zip(c).map(|(mean, c)| mean * c);
        insert(
            &mut m,
            "mean_P_3_6_c",
            plateau,
            "-",
            exp_mean.map(|e| Bar::within(e, bars.mean)),
        );
        let (rms, share) = match (&p, &exp) {
            (Some(p), Some(e)) => (
                rms_against(p, &e.median, 2.0, 7.0),
                share_inside(p, &e.lower, &e.upper, 2.0, 7.0),
            ),
            _ => (None, None),
        };
        insert(&mut m, "rms_P_2_7", rms, "-", None);
        insert(&mut m, "band_share_2_7", share, "-", None);
        for (probe, reference) in event_sensors(run) {
            let (arrival, mean) = run
                .column(&probe)
                .map(|s| {
                    arrival_and_plateau(&s.scaled(reference.time_scale, reference.value_scale))
                })
                .unwrap_or((None, None));
            insert(&mut m, &format!("{probe}_arrival_T"), arrival, "-", None);
            insert(
                &mut m,
                &format!("{probe}_mean_P_3_6_c"),
                mean.zip(c).map(|(mean, c)| mean * c),
                "-",
                None,
            );
        }
        if run.variant.shown() {
            summary.push((run.variant.label.clone(), arrival, plateau));
        }
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    let mut finding = String::new();
    if let Some((Some(a), Some(e))) = exp_numbers {
        finding.push_str(&format!(
            "At the 15 mm sensor the experimental median first exceeds P = 0.1 at T = {} and averages P = {} over T in [3, 6]. ",
            short(a),
            short(e)
        ));
        let best_arrival = summary
            .iter()
            .filter_map(|(l, arr, _)| arr.map(|x| (l, x - a)))
            .min_by(|x, y| x.1.abs().total_cmp(&y.1.abs()));
        let best_mean = summary
            .iter()
            .filter_map(|(l, _, m)| m.map(|x| (l, x / e - 1.0)))
            .min_by(|x, y| x.1.abs().total_cmp(&y.1.abs()));
        if let Some((l, d)) = best_arrival {
            finding.push_str(&format!("The closest arrival is {l}'s ({:+.3} in T); ", d));
        }
        if let Some((l, d)) = best_mean {
            finding.push_str(&format!(
                "the closest mean pressure, times the lattice sum c, is {l}'s ({:+.1} %).",
                100.0 * d
            ));
        }
    }
    let (exp_arrival, exp_mean) = exp_numbers.unwrap_or((None, None));
    let mut targets = vec![
        ("arrival_T".to_string(), exp_arrival),
        ("mean_P_3_6_c".into(), exp_mean),
        ("peak_P".into(), None),
        ("rms_P_2_7".into(), Some(0.0)),
        ("band_share_2_7".into(), Some(1.0)),
    ];
    if let Some(first) = runs.first() {
        for (probe, reference) in event_sensors(first) {
            let (arrival, mean) = event_numbers(&reference);
            targets.push((format!("{probe}_arrival_T"), arrival));
            targets.push((format!("{probe}_mean_P_3_6_c"), mean));
        }
    }
    Judged {
        case: CaseName::DamBreakPressure,
        convergence: convergence::study(runs, &rows, &targets),
        rows,
        finding,
    }
}

/// The soak's floor sensors, at the quarter points of the floor.
pub const FLOOR_SENSORS: [&str; 3] = ["floor_quarter", "floor_middle", "floor_three_quarters"];

/// The span at the end of the soak over which the floor sensors are averaged [s].
const SETTLED_WINDOW: f64 = 1.0;

/// The most the soak's total energy may rise above its running low, as a share of E(0).
pub const ENERGY_NOISE: f64 = 1e-3;

/// The weight per floor length of a soak's water, M g / L [Pa]: M from series.csv's mass at
/// t = 0, L the tank's inner length.
pub fn floor_weight(run: &RunData) -> Option<f64> {
    let mass = *run.column("mass")?.y.first()?;
    Some(mass * run.case.fluid.gravity / run.case.tank.size[0])
}

/// The series.csv columns whose sum is the fluid's total energy: kinetic, potential and
/// compression.
pub const TOTAL_ENERGY: [&str; 3] = ["kinetic_energy", "potential_energy", "compression_energy"];

/// The sum of the run's `columns` against t.
pub fn column_sum(run: &RunData, columns: &[&str]) -> Option<Series> {
    let mut sum = run.column(columns.first()?)?;
    for name in &columns[1..] {
        for (total, v) in sum.y.iter_mut().zip(run.column(name)?.y) {
            *total += v;
        }
    }
    Some(sum)
}

/// The largest rise of `e` above its running minimum.
fn largest_rise(e: &[f64]) -> f64 {
    let mut lowest = f64::INFINITY;
    let mut rise: f64 = 0.0;
    for &v in e {
        lowest = lowest.min(v);
        rise = rise.max(v - lowest);
    }
    rise
}

/// Soak: the dam break left to settle. No blow-up, no particle beyond a wall, mass exact, the
/// total energy E = kinetic + potential + compression ([`sphlab::probe::totals`]) never rising
/// above its running low by more than [`ENERGY_NOISE`] of E(0), and the floor of the still
/// water it settles into reading its weight M g / L (L the floor's length) within 2 %, as the
/// mean of the floor sensors over the run's last second.
pub fn dam_break_soak(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    let mut finding = String::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        exact_mass_metric(&mut m, run);
        let column = |name: &str| run.column(name).map(|s| s.y);
        let mechanical = column_sum(run, &TOTAL_ENERGY[..2]).map(|s| s.y);
        let energy = column_sum(run, &TOTAL_ENERGY).map(|s| s.y);
        let e0 = energy.as_ref().and_then(|e| e.first().copied());
        let share = |v: Option<f64>| v.zip(e0).map(|(v, e)| v / e);
        let rise = energy.as_deref().map(largest_rise);
        let bar = Some(Bar::at_most(ENERGY_NOISE));
        insert(&mut m, "energy_rise", share(rise), "-", bar);
        let mechanical_rise = mechanical.as_deref().map(largest_rise);
        insert(&mut m, "mechanical_rise", share(mechanical_rise), "-", None);
        let compression0 = column("compression_energy").and_then(|c| c.first().copied());
        insert(&mut m, "start_compression", share(compression0), "-", None);
        let kinetic_end = column("kinetic_energy").and_then(|k| k.last().copied());
        insert(&mut m, "kinetic_end_share", share(kinetic_end), "-", None);
        insert(&mut m, "max_speed", run.number("max_speed"), "m/s", None);
        let weight = floor_weight(run);
        let end = run.case.end_time;
        let settled: Vec<Option<f64>> = FLOOR_SENSORS
            .iter()
            .map(|&name| {
                let p = run.column(name).filter(|_| run.completed())?;
                Some(mean_over(&p, end - SETTLED_WINDOW, end)? / weight?)
            })
            .collect();
        for (name, ratio) in FLOOR_SENSORS.iter().zip(&settled) {
            insert(&mut m, &format!("{name}_ratio"), *ratio, "-", None);
        }
        let floor = settled
            .iter()
            .copied()
            .sum::<Option<f64>>()
            .map(|s| s / FLOOR_SENSORS.len() as f64);
        insert(
            &mut m,
            "floor_ratio",
            floor,
            "-",
            Some(Bar::within(1.0, 0.02)),
        );
        let last = energy.as_ref().and_then(|e| e.last().copied());
        if let (Some(rise), Some(e0), Some(last), Some(floor)) = (rise, e0, last, floor) {
            let each: Vec<String> = settled.iter().flatten().map(|r| short(*r)).collect();
            finding = format!(
                "Over {} s the total energy (kinetic + potential + compression) falls from {} J to {} J and rises above its lowest value so far by at most {} J, {} of E(0); kinetic + potential alone rises by at most {} of E(0), drawing on the compression the start column holds ({} of E(0)). \
                 In the last second the floor reads {} of its weight M g / L on average ({} at its quarter points); the fastest particle moves at {} m/s.",
                short(end),
                short(e0),
                short(last),
                short(rise),
                short(rise / e0),
                m["mechanical_rise"].value.map_or("-".into(), short),
                m["start_compression"].value.map_or("-".into(), short),
                short(floor),
                each.join(", "),
                short(run.number("max_speed").unwrap_or(f64::NAN)),
            );
        }
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    Judged {
        case: CaseName::DamBreakSoak,
        rows,
        finding,
        convergence: Vec::new(),
    }
}

/// The longest release the front's bar allows the experiment, in T = t sqrt(2 g / a): 13.5 ms
/// for a = 2.25 in (docs/cases.md section 3).
const MAX_RELEASE_DELAY: f64 = 0.25;

/// Dam-break front: RMS and largest deviation of Z(T) and H(tau) at the experimental times,
/// and the release delay that fits the front best; the bars are on the fit (delay at most
/// [`MAX_RELEASE_DELAY`], RMS at most 0.1).
pub fn dam_break_front(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    let mut ranking = Vec::new();
    let mut delays = Vec::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        for (probe, prefix) in [("front", "Z"), ("height", "H")] {
            let scaled = table_reference(run, probe).and_then(|r| {
                let s = run.column(probe)?.scaled(r.time_scale, r.value_scale);
                Some((s, r.points))
            });
            let deviation = scaled.as_ref().and_then(|(s, data)| deviation_at(s, data));
            insert(
                &mut m,
                &format!("{prefix}_rms"),
                deviation.map(|d| d.rms),
                "-",
                None,
            );
            insert(
                &mut m,
                &format!("{prefix}_max"),
                deviation.map(|d| d.max),
                "-",
                None,
            );
            insert(
                &mut m,
                &format!("{prefix}_bias"),
                deviation.map(|d| d.bias),
                "-",
                None,
            );
            if probe == "front" {
                if let Some(d) = deviation.filter(|_| run.variant.shown()) {
                    ranking.push((run.variant.label.clone(), d.rms, d.max, d.bias));
                }
                let delayed = scaled.as_ref().and_then(|(s, data)| release_delay(s, data));
                insert(
                    &mut m,
                    "Z_delay",
                    delayed.map(|d| d.0),
                    "-",
                    Some(Bar::at_most(MAX_RELEASE_DELAY)),
                );
                insert(
                    &mut m,
                    "Z_rms_delayed",
                    delayed.map(|d| d.1.rms),
                    "-",
                    Some(Bar::at_most(0.1)),
                );
                if let Some((delay, d)) = delayed.filter(|_| run.variant.shown()) {
                    delays.push((delay, d.rms));
                }
            }
        }
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    ranking.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut finding = match (ranking.first(), ranking.last()) {
        (Some(best), Some(worst)) => format!(
            "Against Martin & Moyce's Table 2 the front of {} comes closest (RMS |Z - Z_exp| = {}, largest {}), that of {} is furthest (RMS {}). ",
            best.0,
            short(best.1),
            short(best.2),
            worst.0,
            short(worst.1)
        ),
        _ => String::new(),
    };
    let (lo, hi) = span(ranking.iter().map(|r| r.3));
    if lo > 0.0 {
        finding.push_str(&format!(
            "Every kernel's front runs ahead of the measured one, by {} to {} a on average.",
            short(lo),
            short(hi)
        ));
    } else if hi < 0.0 {
        finding.push_str(&format!(
            "Every kernel's front lags the measured one, by {} to {} a on average.",
            short(-hi),
            short(-lo)
        ));
    } else if lo.is_finite() {
        finding.push_str(&format!(
            "The mean deviation Z - Z_exp ranges from {} to {} across the kernels.",
            short(lo),
            short(hi)
        ));
    }
    let (delay_lo, delay_hi) = span(delays.iter().map(|d| d.0));
    let (rms_lo, rms_hi) = span(delays.iter().map(|d| d.1));
    if delay_lo.is_finite() {
        finding.push_str(&format!(
            " Delayed by the shift in T that fits each best ({} to {}), as if the experiment's release had taken that long, the fronts come within RMS {} to {} of the table.",
            short(delay_lo),
            short(delay_hi),
            short(rms_lo),
            short(rms_hi)
        ));
    }
    let targets = [
        ("Z_rms", Some(0.0)),
        ("Z_rms_delayed", Some(0.0)),
        ("Z_delay", None),
        ("H_rms", Some(0.0)),
    ]
    .map(|(m, t)| (m.to_string(), t));
    Judged {
        case: CaseName::DamBreakFront,
        convergence: convergence::study(runs, &rows, &targets),
        rows,
        finding,
    }
}

/// The smallest and largest of `values`; (inf, -inf) when there are none.
pub fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// The release delay that best explains a front running ahead of the data: the shift dT in
/// [0, 1] (steps of 0.01, in the data's time) minimising the RMS of run(T - dT) - data(T), the
/// run held at its start before dT, with the deviation at that shift.
fn release_delay(run: &Series, data: &[(f64, f64)]) -> Option<(f64, Deviation)> {
    (0..=100)
        .filter_map(|k| {
            let delay = f64::from(k) * 0.01;
            let shifted: Vec<(f64, f64)> = data
                .iter()
                .map(|&(t, y)| ((t - delay).max(run.t[0]), y))
                .collect();
            deviation_at(run, &shifted).map(|d| (delay, d))
        })
        .min_by(|a, b| a.1.rms.total_cmp(&b.1.rms))
}

/// The kernel table: integrals of W (bar: 1 within 1e-6 for the exact normalisations) and the
/// lattice sums at `h_over_dp` in 2D.
pub fn kernels(h_over_dp: f64) -> Judged {
    let mut rows = Vec::new();
    let mut worst: f64 = 0.0;
    for spec in catalogue() {
        let p = properties(&spec, 2, h_over_dp);
        let exact = !matches!(
            spec,
            KernelSpec::Rational {
                normalisation: Normalisation::Paper,
                ..
            }
        );
        let mut m = Metrics::new();
        for (d, integral) in p.integrals.iter().enumerate() {
            if exact {
                if let Some(v) = integral {
                    worst = worst.max((v - 1.0).abs());
                }
            }
            insert(
                &mut m,
                &format!("integral_{}d", d + 1),
                *integral,
                "-",
                exact.then(|| Bar::around(1.0, 1e-6)),
            );
        }
        insert(&mut m, "lattice_s0", Some(p.lattice.s0), "-", None);
        insert(&mut m, "lattice_c", Some(p.lattice.c), "-", None);
        insert(
            &mut m,
            "predicted_ratio",
            Some(1.0 / p.lattice.c),
            "-",
            None,
        );
        rows.push((spec.slug(), spec.label(), m));
    }
    let finding = format!(
        "Every exactly normalised kernel integrates to 1 within {worst:.1e} in 1D, 2D and 3D. On the square lattice at h = {h_over_dp} dp the rational kernel's gradient sum c falls from {} at kappa = 1 to {} at kappa = 10, so an uncorrected still tank reads 1/c times rho g h: that is the kappa-dependence of the seed's pressures.",
        short(properties(&catalogue()[0], 2, h_over_dp).lattice.c),
        short(properties(&catalogue()[5], 2, h_over_dp).lattice.c),
    );
    Judged {
        case: CaseName::Kernels,
        rows,
        finding,
        convergence: Vec::new(),
    }
}

/// The largest error of a channel profile a run may have at 20 particles across and finer,
/// over u_max (Poiseuille) or U (Couette) (docs/cases.md section 6).
pub const PROFILE_BAR: f64 = 0.01;

/// The metric of the profile's largest error at time `t`.
pub fn profile_metric(t: f64) -> String {
    format!("u_error_t{t:?}")
}

/// The exact solution of a channel flow of the analytic case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Channel {
    /// Which flow.
    pub flow: Flow,
    /// Its width L [m].
    pub width: f64,
    /// nu [m^2/s].
    pub nu: f64,
    /// What drives it: the body force F [m/s^2] (Poiseuille) or the upper plate's speed U
    /// [m/s] (Couette).
    pub drive: f64,
}

impl Channel {
    /// The channel of a run of `flow` made from `case`.
    pub fn of(flow: Flow, case: &Case) -> Self {
        let drive = match flow {
            Flow::Poiseuille => case.fluid.body_force[0],
            Flow::Couette => case
                .motions
                .first()
                .and_then(|m| m.translation[0].as_ref())
                .map_or(0.0, |law| law.at(case.end_time).rate),
        };
        Self {
            flow,
            width: case.tank.size[1],
            nu: case.fluid.nu,
            drive,
        }
    }

    /// The exact u at height `y` and time `t`.
    pub fn u(&self, y: f64, t: f64) -> f64 {
        match self.flow {
            Flow::Poiseuille => poiseuille(y, t, self.width, self.nu, self.drive),
            Flow::Couette => couette(y, t, self.width, self.nu, self.drive),
        }
    }

    /// The speed errors are measured in: u_max (Poiseuille) or U (Couette).
    pub fn scale(&self) -> f64 {
        match self.flow {
            Flow::Poiseuille => poiseuille_peak(self.width, self.nu, self.drive),
            Flow::Couette => self.drive,
        }
    }

    /// The scale's name.
    pub fn scale_name(&self) -> &'static str {
        match self.flow {
            Flow::Poiseuille => "u_max",
            Flow::Couette => "U",
        }
    }
}

/// The analytic channels: at each comparison time the largest |u - u_exact| over the rows of
/// particles, over the flow's speed scale, with its bar from 20 particles across; the observed
/// order of each across the ladder.
pub fn analytic(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        exact_mass_metric(&mut m, run);
        let channel = Channel::of(run.variant.flow.unwrap_or(Flow::Poiseuille), &run.case);
        let peak = channel.scale();
        let across = run.variant.resolution.map_or(0, |r| r.n);
        for &t in &PROFILE_TIMES {
            let error = run
                .profiles
                .iter()
                .find(|(at, _)| *at == t)
                .map(|(_, profile)| {
                    profile
                        .iter()
                        .map(|&(y, u)| (u - channel.u(y, t)).abs() / peak)
                        .fold(0.0, f64::max)
                });
            let bar = (across >= 20).then(|| Bar::at_most(PROFILE_BAR));
            insert(&mut m, &profile_metric(t), error, "-", bar);
        }
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    let metrics: Vec<(String, Option<f64>)> = PROFILE_TIMES
        .iter()
        .map(|&t| (profile_metric(t), Some(0.0)))
        .collect();
    let convergence = convergence::study(runs, &rows, &metrics);
    let findings: Vec<String> = Flow::ALL
        .into_iter()
        .filter_map(|flow| {
            let (run, (_, _, m)) = runs
                .iter()
                .zip(&rows)
                .find(|(run, _)| run.variant.shown() && run.variant.flow == Some(flow))?;
            let channel = Channel::of(flow, &run.case);
            let errors: Vec<String> = PROFILE_TIMES
                .iter()
                .map(|&t| {
                    let e = m[&profile_metric(t)].value;
                    format!(
                        "{} % at t = {t} s",
                        e.map_or("-".into(), |e| short(100.0 * e))
                    )
                })
                .collect();
            let steady = profile_metric(PROFILE_TIMES[PROFILE_TIMES.len() - 1]);
            let order = convergence::order_of(&convergence, &steady, &run.variant.label).map_or(String::new(), |p| {
                    format!(
                        " Over the ladder the steady error falls with the observed order {}.",
                        short(p)
                    )
                });
            Some(format!(
                "{}: at {} the profile's largest error is {} of {} = {} m/s (bar: {} % from 20 particles across).{order}",
                flow.label(),
                run.variant.resolution.map_or("-".into(), |r| r.label()),
                errors.join(", "),
                channel.scale_name(),
                short(channel.scale()),
                100.0 * PROFILE_BAR,
            ))
        })
        .collect();
    Judged {
        case: CaseName::Analytic,
        rows,
        finding: findings.join(" "),
        convergence,
    }
}

/// The wave periods a wavemaker run is measured over, the 6th to the 10th: the waves have
/// reached the gauges and settled, and the damping zone has kept the far end from answering.
pub const WAVE_PERIODS: (f64, f64) = (5.0, 10.0);

/// Where the wave height is judged, x from the piston's mean position [m].
pub const JUDGED_GAUGE_X: f64 = 2.0;

/// Linear wavemaker theory for a wavemaker case: its piston's stroke S and period T, the
/// still-water depth, and the wavelength and wave height they make.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveTheory {
    /// T [s].
    pub period: f64,
    /// S [m].
    pub stroke: f64,
    /// d [m].
    pub depth: f64,
    /// 2 pi / k [m].
    pub wavelength: f64,
    /// H [m].
    pub height: f64,
}

impl WaveTheory {
    /// The theory of `case`, whose first motion moves its left face, the piston, by a
    /// sinusoid along x alone, under gravity; `None` for any other case.
    pub fn of(case: &Case) -> Option<Self> {
        let motion = case.motions.first()?;
        let piston = motion.moves(0, false)
            && motion.rotation.is_none()
            && motion.translation[1..].iter().all(Option::is_none)
            && case.fluid.gravity > 0.0;
        if !piston {
            return None;
        }
        let law = motion.translation.first()?.as_ref()?;
        let sphlab::motion::Law::Sinusoid {
            amplitude, period, ..
        } = law
        else {
            return None;
        };
        let depth = case.column_height();
        let omega = 2.0 * std::f64::consts::PI / period;
        let k = sphlab::analytic::wave_number(omega, depth, case.fluid.gravity);
        let stroke = 2.0 * amplitude.abs();
        Some(Self {
            period: *period,
            stroke,
            depth,
            wavelength: 2.0 * std::f64::consts::PI / k,
            height: sphlab::analytic::piston_wave_height(stroke, k, depth),
        })
    }
}

/// The wave gauges of a case: (probe name, x), from the piston, the left face, outwards (by
/// x).
pub fn gauges(case: &Case) -> Vec<(String, f64)> {
    let mut gauges: Vec<(String, f64)> = case
        .probes
        .iter()
        .filter_map(|p| match &p.kind {
            ProbeKind::Gauge { at } => Some((p.name.clone(), at[0])),
            _ => None,
        })
        .collect();
    gauges.sort_by(|a, b| a.1.total_cmp(&b.1));
    gauges
}

/// The wavemaker: the mean crest-to-trough height at each gauge over [`WAVE_PERIODS`], the one
/// at [`JUDGED_GAUGE_X`] over linear theory's (bar: within 10 % at d/30 and finer), and the
/// wavelength T dx / lag from the time waves take between the first and the last gauge, dx
/// apart (bar: within 5 %); the observed order of both over the ladder.
pub fn wavemaker(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        exact_mass_metric(&mut m, run);
        let theory = WaveTheory::of(&run.case);
        let gauges = gauges(&run.case);
        let fine = run.variant.resolution.is_some_and(|r| r.n >= 30);
        // Periods 6 to 10, or to the run's end.
        let window = |t: WaveTheory| {
            let end = run.case.end_time.min(WAVE_PERIODS.1 * t.period);
            (WAVE_PERIODS.0 * t.period, end)
        };
        let height = |name: &str| {
            let t = theory?;
            let (lo, hi) = window(t);
            metrics::wave_height(&run.column(name)?, lo, hi, t.period)
        };
        for (name, _) in &gauges {
            insert(&mut m, &format!("height_{name}"), height(name), "m", None);
        }
        let judged = gauges.iter().min_by(|a, b| {
            (a.1 - JUDGED_GAUGE_X)
                .abs()
                .total_cmp(&(b.1 - JUDGED_GAUGE_X).abs())
        });
        let ratio = judged
            .and_then(|(name, _)| height(name))
            .zip(theory)
            .map(|(h, t)| h / t.height);
        let bar = |tolerance| fine.then(|| Bar::within(1.0, tolerance));
        insert(&mut m, "height_ratio", ratio, "-", bar(0.10));
        let wavelength = match (gauges.first(), gauges.last(), theory) {
            (Some(a), Some(b), Some(t)) if b.1 > a.1 => {
                let (lo, hi) = window(t);
                let dx = b.1 - a.1;
                run.column(&a.0)
                    .zip(run.column(&b.0))
                    .and_then(|(sa, sb)| metrics::crossing_lag(&sa, &sb, lo, hi, t.period))
                    .map(|lag| {
                        // The lag is known modulo T: the whole periods theory's travel time
                        // holds are added back (none when dx is under a wavelength).
                        let travel = dx / (t.wavelength / t.period);
                        lag + t.period * ((travel - lag) / t.period).round()
                    })
                    .map(|lag| t.period * dx / lag)
            }
            _ => None,
        };
        insert(&mut m, "wavelength", wavelength, "m", None);
        let ratio = wavelength.zip(theory).map(|(l, t)| l / t.wavelength);
        insert(&mut m, "wavelength_ratio", ratio, "-", bar(0.05));
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    let metrics = vec![
        ("height_ratio".to_string(), Some(1.0)),
        ("wavelength_ratio".to_string(), Some(1.0)),
    ];
    let convergence = convergence::study(runs, &rows, &metrics);
    let findings: Vec<String> = runs
        .iter()
        .zip(&rows)
        .filter(|(run, _)| run.variant.shown())
        .filter_map(|(run, (_, _, m))| {
            let t = WaveTheory::of(&run.case)?;
            let value = |key: &str| m.get(key).and_then(|v| v.value);
            let heights: Vec<String> = gauges(&run.case)
                .iter()
                .map(|(name, x)| {
                    format!(
                        "{} m at x = {x} m",
                        value(&format!("height_{name}")).map_or("-".into(), short)
                    )
                })
                .collect();
            Some(format!(
                "{}: at {} (dp = {} m) over periods {:.0} to {:.0} the waves are {} high, against linear theory's {} m: at x = {JUDGED_GAUGE_X} m {} of it (bar: within 10 % at d/30). \
                 Their wavelength from the travel time between the first and last gauge is {} m, {} of theory's {} m (bar: within 5 %).",
                run.variant.label,
                run.variant.resolution.map_or("-".into(), |r| r.label()),
                short(run.case.dp),
                WAVE_PERIODS.0 + 1.0,
                WAVE_PERIODS.1,
                heights.join(", "),
                short(t.height),
                value("height_ratio").map_or("-".into(), short),
                value("wavelength").map_or("-".into(), short),
                value("wavelength_ratio").map_or("-".into(), short),
                short(t.wavelength),
            ))
        })
        .collect();
    Judged {
        case: CaseName::Wavemaker,
        rows,
        finding: findings.join(" "),
        convergence,
    }
}

/// The Taylor-Green vortices of a run, if its case starts with them.
pub fn vortices(case: &Case) -> Option<TaylorGreen> {
    case.blocks.iter().find_map(|b| b.flow.vortices())
}

/// The Taylor-Green vortices: the decay rate of the largest speed, the least-squares slope of
/// its logarithm against t over the whole run, over the exact b = -2 nu k^2 (bar: within 5 %
/// from 100 particles a side, 10 % at 50); that of the kinetic energy over 2b, a mean over
/// every particle where the largest speed is one particle's; and the velocity field's L1
/// error over the exact peak at the end; the observed order of each over the ladder.
pub fn taylor_green(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        exact_mass_metric(&mut m, run);
        let side = run.variant.resolution.map_or(0, |r| r.n);
        let exact = vortices(&run.case).map(|v| v.decay_rate(run.case.fluid.nu));
        let rate = metrics::log_slope(run.decay.iter().map(|r| (r.t, r.max_speed)));
        let ratio = rate.zip(exact).map(|(r, b)| r / b);
        let bar = match side {
            n if n >= 100 => Some(Bar::within(1.0, 0.05)),
            n if n >= 50 => Some(Bar::within(1.0, 0.10)),
            _ => None,
        };
        insert(&mut m, "decay_rate", rate, "1/s", None);
        insert(&mut m, "decay_ratio", ratio, "-", bar);
        let energy = run
            .column("kinetic_energy")
            .and_then(|s| metrics::log_slope(s.t.into_iter().zip(s.y)));
        let energy_ratio = energy.zip(exact).map(|(r, b)| r / (2.0 * b));
        insert(&mut m, "energy_decay_ratio", energy_ratio, "-", None);
        let l1 = run.decay.last().map(|r| r.l1_error);
        insert(&mut m, "l1_error_end", l1, "-", None);
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    let metrics = vec![
        ("decay_ratio".to_string(), Some(1.0)),
        ("energy_decay_ratio".to_string(), Some(1.0)),
        ("l1_error_end".to_string(), Some(0.0)),
    ];
    let convergence = convergence::study(runs, &rows, &metrics);
    let findings: Vec<String> = runs
        .iter()
        .zip(&rows)
        .filter(|(run, _)| run.variant.shown())
        .filter_map(|(run, (_, _, m))| {
            let v = vortices(&run.case)?;
            let b = v.decay_rate(run.case.fluid.nu);
            let value = |key: &str| m.get(key).and_then(|v| v.value).map_or("-".into(), short);
            let order = convergence::order_of(&convergence, "l1_error_end", &run.variant.label)
                .map_or(String::new(), |p| {
                    format!(" Over the ladder the L1 error falls with the observed order {}.", short(p))
                });
            Some(format!(
                "{}: at {} (h = {} dp, Re = {}) the largest speed decays at {} /s against the exact {} /s, {} of it (bar: within 5 % at 100 a side, 10 % at 50), the kinetic energy at {} of 2b; at t = {} s the velocity field's L1 error is {} of the exact peak speed.{order}",
                run.variant.label,
                run.variant.resolution.map_or("-".into(), |r| r.label()),
                short(run.case.h_over_dp),
                short(v.speed * v.side / run.case.fluid.nu),
                value("decay_rate"),
                short(b),
                value("decay_ratio"),
                value("energy_decay_ratio"),
                short(run.case.end_time),
                value("l1_error_end"),
            ))
        })
        .collect();
    Judged {
        case: CaseName::TaylorGreen,
        rows,
        finding: findings.join(" "),
        convergence,
    }
}

/// Every failed bar: "case/variant metric = value (bar)".
pub fn failures(judged: &[Judged]) -> Vec<String> {
    let mut out = Vec::new();
    for j in judged {
        for (slug, _, metrics) in &j.rows {
            for (name, m) in metrics {
                if m.pass == Some(false) {
                    out.push(format!(
                        "{}/{slug} {name} = {} ({})",
                        j.case,
                        m.value.map_or("not measured".into(), short),
                        m.bar.as_ref().map_or("", |b| b.says.as_str())
                    ));
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests;

/// SPHERIC test 2's column height, the scale of its water heights' RMS [m].
pub const SPHERIC_COLUMN: f64 = 0.55;
/// The pressure a sensor must pass to count as wetted by the front [Pa].
const SPHERIC_ARRIVAL: f64 = 1000.0;
/// How long after its arrival a sensor's first impact peak is looked for [s].
const SPHERIC_IMPACT: f64 = 0.1;
/// The window of the pressures' mean after the impact [s].
const SPHERIC_MEAN: (f64, f64) = (0.5, 1.0);
/// How far the reservoir gauge H4 falls from its start before the time origins are matched [m].
pub const SPHERIC_ALIGN_DROP: f64 = 0.05;
/// The sensor whose arrival the `--quick` run is held to, and the bar [s]. At the spacings a
/// test affords the front reaches the box one or two rows deep and 0.04-0.19 s late, by an
/// amount that jumps with the spacing (docs/cases.md section 9); P1, 0.021 m above the floor,
/// lies within 0.53 dp of it at W/25. The coarse run holds P3, 2.5 dp up, to the coarse
/// lattice's lag; P1 is held to 0.03 s at W/50.
const QUICK_ARRIVAL: (&str, f64) = ("P3", 0.1);
/// The pressure sensors whose arrival, peak and mean are judged.
const SPHERIC_JUDGED: [&str; 2] = ["P1", "P3"];
/// The water-height gauges.
pub const SPHERIC_GAUGES: [&str; 4] = ["H1", "H2", "H3", "H4"];

/// The experiment's series of `probe`, from the run's reference table, in run units.
pub fn experiment(run: &RunData, probe: &str) -> Option<Series> {
    let r = table_reference(run, probe)?;
    let (t, y) = r
        .points
        .iter()
        .map(|(t, y)| (t / r.time_scale, y / r.value_scale))
        .unzip();
    Some(Series::new(t, y))
}

/// The largest value of a pressure series within [`SPHERIC_IMPACT`] of its arrival.
fn impact_peak(s: &Series) -> Option<f64> {
    let arrival = first_above(s, SPHERIC_ARRIVAL)?;
    max_over(s, arrival, arrival + SPHERIC_IMPACT)
}

/// The first time `s` falls `drop` below its first sample.
fn first_drop(s: &Series, drop: f64) -> Option<f64> {
    let start = s.y[0];
    first_above(&s.scaled(1.0, -1.0), drop - start)
}

/// The shift added to a SPHERIC run's times to put them on the experiment's clock: the
/// experiment's water is released by a lifting gate, the run's at once, so the two clocks are
/// matched where the reservoir gauge H4, far behind the front, has fallen
/// [`SPHERIC_ALIGN_DROP`] below its start; the front's arrival at the box is not used, so that
/// it stays a measurement.
pub fn spheric_shift(run: &RunData) -> Option<f64> {
    let t_run = first_drop(&run.column("H4")?, SPHERIC_ALIGN_DROP)?;
    let t_exp = first_drop(&experiment(run, "H4")?, SPHERIC_ALIGN_DROP)?;
    Some(t_exp - t_run)
}

/// SPHERIC test 2: the time origins matched ([`spheric_shift`]), then for P1 and P3 the
/// arrival (first above 1 kPa), the peak of the first impact and the mean over 0.5-1 s, each
/// against the experiment's; the RMS of each water height against the experiment's over the
/// run's span, over the column height. Bars at W/50: P1 arrival within 0.03 s, peak within
/// 30 %, mean within 15 %, each H's RMS at most 10 %; with `--quick` (W/25 to 0.7 s) P3's
/// arrival within 0.1 s ([`QUICK_ARRIVAL`]) and H4 at most 15 %.
pub fn spheric_test2(runs: &[RunData]) -> Judged {
    let mut rows = Vec::new();
    let mut findings = Vec::new();
    for run in runs {
        let mut m = Metrics::new();
        completed_metric(&mut m, run);
        let full = run.variant.resolution.is_some_and(|r| r.n >= 50);
        let shift = spheric_shift(run);
        insert(&mut m, "time_shift", shift, "s", None);
        let end = run.number("simulated_time").unwrap_or(0.0) + shift.unwrap_or(0.0);
        // The experiment's series of the judged sensors, read once.
        let data: Vec<(&str, Series)> = SPHERIC_JUDGED
            .iter()
            .filter_map(|&probe| Some((probe, experiment(run, probe)?)))
            .collect();
        for (probe, e) in &data {
            let (probe, e) = (*probe, e);
            let Some(s) = run.column(probe) else {
                continue;
            };
            let aligned = s.shifted(shift.unwrap_or(0.0));
            let arrival_exp = first_above(e, SPHERIC_ARRIVAL);
            let arrival = first_above(&aligned, SPHERIC_ARRIVAL);
            let judged = probe == "P1";
            let tolerance = match full {
                true => judged.then_some(0.03),
                false => (probe == QUICK_ARRIVAL.0).then_some(QUICK_ARRIVAL.1),
            };
            insert(
                &mut m,
                &format!("{probe}_arrival"),
                arrival,
                "s",
                arrival_exp
                    .zip(tolerance)
                    .map(|(a, tolerance)| Bar::around(a, tolerance)),
            );
            insert(
                &mut m,
                &format!("{probe}_arrival_unaligned"),
                first_above(&s, SPHERIC_ARRIVAL),
                "s",
                None,
            );
            insert(
                &mut m,
                &format!("{probe}_peak"),
                impact_peak(&aligned),
                "Pa",
                impact_peak(e)
                    .filter(|_| judged && full)
                    .map(|p| Bar::within(p, 0.30)),
            );
            let mean = |x: &Series| mean_over(x, SPHERIC_MEAN.0, SPHERIC_MEAN.1);
            insert(
                &mut m,
                &format!("{probe}_mean"),
                mean(&aligned).filter(|_| end >= SPHERIC_MEAN.1),
                "Pa",
                mean(e)
                    .filter(|_| judged && full)
                    .map(|p| Bar::within(p, 0.15)),
            );
        }
        for gauge in SPHERIC_GAUGES {
            let rms = run
                .column(gauge)
                .zip(experiment(run, gauge))
                .and_then(|(s, e)| {
                    let aligned = s.shifted(shift.unwrap_or(0.0));
                    rms_against(&aligned, &e, 0.0, end)
                })
                .map(|r| r / SPHERIC_COLUMN);
            let bar = if full {
                Some(Bar::at_most(0.10))
            } else if gauge == "H4" {
                Some(Bar::at_most(0.15))
            } else {
                None
            };
            insert(&mut m, &format!("{gauge}_rms"), rms, "-", bar);
        }
        if run.variant.shown() {
            let value = |key: &str| m.get(key).and_then(|v| v.value).map_or("-".into(), short);
            let exp = |probe: &str, f: &dyn Fn(&Series) -> Option<f64>| {
                data.iter()
                    .find(|(p, _)| *p == probe)
                    .and_then(|(_, e)| f(e))
                    .map_or("-".into(), short)
            };
            findings.push(format!(
                "{} at {} (dp = {} m): the run's times are shifted by {} s onto the experiment's clock (matched where H4 has fallen {SPHERIC_ALIGN_DROP} m). \
                 P1 passes 1 kPa at {} s (unaligned {} s; experiment {} s), peaks at {} Pa (experiment {}) and averages {} Pa over 0.5-1 s (experiment {}); \
                 P3 arrives at {} s (experiment {}), peaks at {} Pa (experiment {}), averages {} Pa (experiment {}). \
                 The water heights' RMS against the experiment over the run, over the column height: H1 {}, H2 {}, H3 {}, H4 {}.",
                run.variant.label,
                run.variant.resolution.map_or("-".into(), |r| r.label()),
                short(run.case.dp),
                value("time_shift"),
                value("P1_arrival"),
                value("P1_arrival_unaligned"),
                exp("P1", &|e| first_above(e, SPHERIC_ARRIVAL)),
                value("P1_peak"),
                exp("P1", &impact_peak),
                value("P1_mean"),
                exp("P1", &|e| mean_over(e, SPHERIC_MEAN.0, SPHERIC_MEAN.1)),
                value("P3_arrival"),
                exp("P3", &|e| first_above(e, SPHERIC_ARRIVAL)),
                value("P3_peak"),
                exp("P3", &impact_peak),
                value("P3_mean"),
                exp("P3", &|e| mean_over(e, SPHERIC_MEAN.0, SPHERIC_MEAN.1)),
                value("H1_rms"),
                value("H2_rms"),
                value("H3_rms"),
                value("H4_rms"),
            ));
        }
        rows.push((run.variant.slug.clone(), run.variant.label_at(), m));
    }
    Judged {
        case: CaseName::SphericTest2,
        rows,
        finding: findings.join(" "),
        convergence: Vec::new(),
    }
}
