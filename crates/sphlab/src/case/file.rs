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
