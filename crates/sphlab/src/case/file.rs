//! The case file as written in TOML: serde types with every default filled in, so that a
//! deserialised file serialises back as the fully resolved case (`DIR/case.toml`).
//! Meaning and checks live in [`super::Case`]; the engine never sees these types.

use serde::{Deserialize, Serialize};

/// A whole case file.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Case name (default: the file's stem); names the output folder `out/<name>/`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// 2 or 3.
    pub dim: usize,
    /// Fluid properties.
    #[serde(default)]
    pub fluid: FluidFile,
    /// Smoothing kernel.
    pub kernel: KernelFile,
    /// Particle spacing.
    pub resolution: ResolutionFile,
    /// Physics switches.
    #[serde(default)]
    pub physics: PhysicsFile,
    /// End time and output interval.
    pub time: TimeFile,
    /// The tank: inner size, closed faces, wall layers.
    pub tank: TankFile,
    /// Blocks of fluid, `[[fluid_block]]`.
    #[serde(default)]
    pub fluid_block: Vec<BlockFile>,
    /// Probes, `[[probe]]`, in the order of the series.csv columns.
    #[serde(default)]
    pub probe: Vec<ProbeFile>,
    /// Particle files, pictures and plots.
    #[serde(default)]
    pub output: OutputFile,
    /// Reference data to plot over probes, `[[reference]]`.
    #[serde(default)]
    pub reference: Vec<ReferenceFile>,
}

/// `[fluid]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct FluidFile {
    /// Reference density rho0 [kg/m^3].
    pub rho0: f64,
    /// c0 = coef_sound sqrt(g H), H the highest fluid column.
    pub coef_sound: f64,
    /// Kinematic viscosity nu [m^2/s] of the laminar term.
    pub nu: f64,
    /// Magnitude of gravity [m/s^2], along -y (2D) or -z (3D).
    pub gravity: f64,
}

impl Default for FluidFile {
    fn default() -> Self {
        Self {
            rho0: 1000.0,
            coef_sound: 10.0,
            nu: 1e-6,
            gravity: 9.81,
        }
    }
}

/// `kernel.name`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum KernelName {
    Rational,
    Gaussian,
    CubicSpline,
    QuinticSpline,
    WendlandC2,
    WendlandC4,
}

/// `kernel.normalisation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum NormalisationName {
    #[default]
    Exact,
    Paper,
}

/// `[kernel]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct KernelFile {
    /// Which kernel.
    pub name: KernelName,
    /// Sharpness of the rational kernel (required for it, refused for the others).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kappa: Option<f64>,
    /// h / dp.
    #[serde(default = "default_h_over_dp")]
    pub h_over_dp: f64,
    /// Bonet & Lok kernel gradient correction.
    #[serde(default)]
    pub gradient_correction: bool,
    /// Exact or the paper's printed constant (rational kernel, 2D).
    #[serde(default)]
    pub normalisation: NormalisationName,
}

fn default_h_over_dp() -> f64 {
    1.3
}

/// `[resolution]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ResolutionFile {
    /// Initial particle spacing [m].
    pub dp: f64,
}

/// `physics.density`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum DensityName {
    #[default]
    Continuity,
    Summation,
}

/// `physics.eos`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum EosName {
    #[default]
    Tait,
    Linear,
}

/// `physics.diffusion`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum DiffusionName {
    None,
    MolteniColagrossi,
    Fourtakas,
}

/// `physics.wall`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum WallName {
    #[default]
    Adami,
    Dbc,
}

/// `physics.integrator`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum IntegratorName {
    #[default]
    Symplectic,
    Verlet,
}

/// `[physics]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct PhysicsFile {
    /// Continuity (default) or summation density.
    pub density: DensityName,
    /// Tait (default) or linear equation of state.
    pub eos: EosName,
    /// Tait exponent.
    pub gamma: f64,
    /// Density diffusion (default: fourtakas with continuity, none with summation).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diffusion: Option<DiffusionName>,
    /// Delta-SPH coefficient.
    pub delta: f64,
    /// Monaghan's artificial viscosity alpha (0 switches it off).
    pub artificial_viscosity: f64,
    /// Lo & Shao laminar viscosity with `fluid.nu`.
    pub laminar_viscosity: bool,
    /// Wall model.
    pub wall: WallName,
    /// Courant number of the adaptive time step.
    pub cfl: f64,
    /// Time integrator: symplectic (default, two force evaluations a step) or verlet (one).
    pub integrator: IntegratorName,
    /// Verlet only: every this many steps (default 10), one first-order step re-couples the
    /// leapfrog's two interleaved sequences (DualSPHysics's VerletSteps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub verlet_steps: Option<u32>,
}

impl Default for PhysicsFile {
    fn default() -> Self {
        Self {
            density: DensityName::Continuity,
            eos: EosName::Tait,
            gamma: 7.0,
            diffusion: None,
            delta: 0.1,
            artificial_viscosity: 0.01,
            laminar_viscosity: false,
            wall: WallName::Adami,
            cfl: 0.2,
            integrator: IntegratorName::Symplectic,
            verlet_steps: None,
        }
    }
}

/// `[time]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TimeFile {
    /// End time [s].
    pub end: f64,
    /// Interval between rows of series.csv [s] (default: end / 200).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub output_interval: Option<f64>,
    /// Damped settling before t = 0 [s] (default: none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub settle: Option<f64>,
    /// Damping rate of the settling [1/s] (default: [`super::DEFAULT_SETTLE_DAMPING`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub settle_damping: Option<f64>,
}

/// A tank face that can be closed by a wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum FaceName {
    Left,
    Right,
    Bottom,
    Top,
    Front,
    Back,
}

/// `[tank]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TankFile {
    /// Inner size [m], one entry per axis; the origin is the inner lower-left corner.
    pub size: Vec<f64>,
    /// The faces closed by walls.
    pub walls: Vec<FaceName>,
    /// Layers of wall particles (default: enough to fill the kernel support).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_layers: Option<usize>,
}

/// `[[fluid_block]]`: an axis-aligned box of fluid at rest.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BlockFile {
    /// Lower corner [m].
    pub min: Vec<f64>,
    /// Upper corner [m].
    pub max: Vec<f64>,
}

/// What a particle probe reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum QuantityName {
    #[default]
    Pressure,
    Density,
    Speed,
}

/// `[[probe]]`, by `kind`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ProbeFile {
    /// Shepard-interpolated pressure at a fixed point [Pa].
    Pressure {
        /// Column name in series.csv.
        name: String,
        /// The point [m].
        at: Vec<f64>,
    },
    /// A value carried by the fluid particle that starts nearest `start`.
    Particle {
        /// Column name in series.csv.
        name: String,
        /// Start position [m].
        start: Vec<f64>,
        /// What to read.
        #[serde(default)]
        quantity: QuantityName,
    },
    /// Surge front: largest x of fluid particles with at least 3 fluid neighbours [m].
    Front {
        /// Column name in series.csv.
        name: String,
    },
    /// Column height: largest height of fluid particles within dp of the left wall [m].
    Height {
        /// Column name in series.csv.
        name: String,
    },
}

/// A plane of the 3D view: the two axes drawn, horizontal first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum PlaneName {
    #[default]
    Xz,
    Yz,
    Xy,
}

/// `[output.view]`: how a 3D run is pictured.
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct ViewFile {
    /// The plane drawn (default `xz`: x across, z up).
    pub plane: PlaneName,
    /// With `at`, only particles within dp of this coordinate on the third axis are drawn (a
    /// slice); without it, all of them, nearest on top (a projection) [m].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub at: Option<f64>,
}

/// `[output]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputFile {
    /// Interval between particle frames (VTK files and animation frames) [s] (default:
    /// time.end / 100).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame_interval: Option<f64>,
    /// Write `particles.pvd` and a `.vtp` file per frame.
    pub vtk: bool,
    /// Times of PNG snapshots [s].
    pub snapshots: Vec<f64>,
    /// Write `animation.gif` of every frame.
    pub animation: bool,
    /// Snapshot size in pixels, [width, height].
    pub image_size: Vec<u32>,
    /// Colour-bar range of pressure [Pa] (default: 0 to rho0 g times the highest fluid column).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pressure_range: Option<Vec<f64>>,
    /// Plots of series.csv (PNG and SVG).
    pub plots: bool,
    /// The 3D view.
    pub view: ViewFile,
    /// Simulated time between checkpoints [s] (default: none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub checkpoint_interval: Option<f64>,
}

impl Default for OutputFile {
    fn default() -> Self {
        Self {
            frame_interval: None,
            vtk: true,
            snapshots: Vec::new(),
            animation: false,
            image_size: vec![1200, 600],
            pressure_range: None,
            plots: true,
            view: ViewFile::default(),
            checkpoint_interval: None,
        }
    }
}

/// How reference points are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum StyleName {
    #[default]
    Markers,
    Line,
}

/// `[[reference]]`: data to plot over a probe's series, either a constant `value` in the
/// probe's units or a CSV `file` whose columns hold the data in its own normalisation,
/// T = t * time_scale and Y = value * value_scale.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceFile {
    /// The probe (series column) it belongs to.
    pub probe: String,
    /// Legend text.
    pub label: String,
    /// A constant in the probe's units (a theory line).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
    /// A CSV with `#` header lines, relative to the case file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// The file's time column and value column.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub columns: Option<Vec<String>>,
    /// The data's time per second of the run, e.g. sqrt(2 g / a) [1/s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_scale: Option<f64>,
    /// The data's value per unit of the probe, e.g. 1 / a [1/m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value_scale: Option<f64>,
    /// The data's axis labels, e.g. ["T = t sqrt(2g/a)", "Z = x/a"].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axes: Option<Vec<String>>,
    /// Markers (default) or a line, for dense series.
    #[serde(default)]
    pub style: StyleName,
}
