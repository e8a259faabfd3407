//! Cases: a TOML file (with `--set` overrides) deserialised and checked into a [`Case`] whose
//! types admit only meaningful runs. Every error names the file, the key and what is allowed.

mod file;
mod output;
mod overrides;

pub use file::*;
pub use output::{Output, Plane, Reference, ReferenceData, Style, View};
pub use overrides::Override;

use crate::kernel::{KernelSpec, Normalisation};
use output::{validate_output, validate_references};
use std::fmt;
use std::path::Path;

/// A case that cannot be run as written.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct CaseError {
    /// The file, or `--set` for an override.
    pub file: String,
    /// The dotted key at fault, when one is.
    pub key: Option<String>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(key) => write!(f, "{}: key `{key}`: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl CaseError {
    fn new(file: &str, key: impl Into<String>, message: impl Into<String>) -> Self {
        let key = key.into();
        Self {
            file: file.to_string(),
            key: (!key.is_empty()).then_some(key),
            message: message.into(),
        }
    }

    pub(crate) fn set(text: &str, message: impl Into<String>) -> Self {
        Self {
            file: format!("--set {text}"),
            key: None,
            message: message.into(),
        }
    }
}

/// Fluid properties.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// Reference density rho0 [kg/m^3].
    pub rho0: f64,
    /// c0 / sqrt(g H).
    pub coef_sound: f64,
    /// Kinematic viscosity [m^2/s].
    pub nu: f64,
    /// Magnitude of gravity [m/s^2].
    pub gravity: f64,
}

/// Density diffusion (delta-SPH), a term of the continuity equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Diffusion {
    /// No diffusion.
    None,
    /// Molteni & Colagrossi 2009 with coefficient delta.
    MolteniColagrossi(f64),
    /// Fourtakas et al. 2019 with coefficient delta: diffusion of the dynamic density only.
    Fourtakas(f64),
}

/// How the density is obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DensityModel {
    /// Integrated from the continuity equation, with optional diffusion.
    Continuity(Diffusion),
    /// rho_i = sum_j m_j W_ij, with calibrated masses.
    Summation,
}

/// Equation of state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EosKind {
    /// p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma.
    Tait {
        /// The exponent gamma.
        gamma: f64,
    },
    /// p = c0^2 (rho - rho0).
    Linear,
}

/// Wall model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallModel {
    /// Dummy particles with Adami, Hu & Adams 2012 pressure extrapolation.
    Adami,
    /// Dynamic boundary particles, Crespo et al. 2007.
    Dbc,
}

/// Physics switches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Physics {
    /// Density model.
    pub density: DensityModel,
    /// Equation of state.
    pub eos: EosKind,
    /// Artificial viscosity alpha (0: off).
    pub artificial_viscosity: f64,
    /// Lo & Shao laminar viscosity on.
    pub laminar_viscosity: bool,
    /// Wall model.
    pub wall: WallModel,
    /// Courant number.
    pub cfl: f64,
    /// Time integrator.
    pub integrator: Integrator,
}

/// The largest h / dp a case may ask for: beyond it a kernel holds thousands of neighbours.
pub const MAX_H_OVER_DP: f64 = 10.0;

/// The most wall layers a case may ask for (the widest kernel support at the largest h / dp
/// needs 30).
pub const MAX_WALL_LAYERS: usize = 32;

/// The most fluid particles a case may hold (neighbour lists index particles with 32 bits,
/// walls included).
pub const MAX_FLUID_PARTICLES: f64 = 1e9;

/// Verlet steps between first-order steps when a case does not say. DualSPHysics uses 40;
/// with 40 the leapfrog's parasitic mode (the delta-SPH diffusion is a diffusion term, which a
/// leapfrog amplifies) blew up the 2D speed case at dp = 0.005 m (t = 0.008 s) and the coarse
/// Martin & Moyce case with Adami walls (t = 0.078 s); 10 and 20 run both through.
pub const DEFAULT_VERLET_STEPS: u32 = 10;

/// How a step advances the state (METHOD.md section 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integrator {
    /// Symplectic position-Verlet: predictor, corrector, two force evaluations a step.
    Symplectic,
    /// Leapfrog Verlet (Monaghan 1989, as DualSPHysics): one force evaluation a step,
    /// with a first-order step every `euler_every` steps.
    Verlet {
        /// Steps between the first-order steps.
        euler_every: u32,
    },
}

impl Integrator {
    /// The name `physics.integrator` gives it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Symplectic => "symplectic",
            Self::Verlet { .. } => "verlet",
        }
    }
}

/// The tank: an inner box [0, size] with some faces closed by walls.
#[derive(Clone, Debug, PartialEq)]
pub struct Tank {
    /// Inner size per axis [m].
    pub size: Vec<f64>,
    /// Per axis: (lower face closed, upper face closed).
    pub closed: Vec<(bool, bool)>,
    /// Layers of wall particles.
    pub layers: usize,
}

/// An axis-aligned box of fluid at rest.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// Lower corner [m].
    pub min: Vec<f64>,
    /// Upper corner [m].
    pub max: Vec<f64>,
}

/// What a particle probe reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Pressure [Pa].
    Pressure,
    /// Density [kg/m^3].
    Density,
    /// Speed [m/s].
    Speed,
}

/// A probe's kind and where it looks.
#[derive(Clone, Debug, PartialEq)]
pub enum ProbeKind {
    /// Shepard-interpolated fluid pressure at a fixed point.
    Pressure {
        /// The point [m].
        at: Vec<f64>,
    },
    /// A value carried by the fluid particle starting nearest `start`.
    Particle {
        /// Start position [m].
        start: Vec<f64>,
        /// What it reads.
        quantity: Quantity,
    },
    /// Surge front x [m].
    Front,
    /// Column height at the left wall [m].
    Height,
}

/// A named probe: one column of series.csv.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    /// Column name.
    pub name: String,
    /// What it measures.
    pub kind: ProbeKind,
}

/// The damping rate of `time.settle` when `time.settle_damping` is not given [1/s]: twice the
/// angular frequency of the lowest seiche of a tank about 1 m long, 2 sqrt(g k tanh(k H)) with
/// k = pi / L, which is 10.6 /s for the 1 m x 0.5 m still tank. It scales as L^-1/2.
pub const DEFAULT_SETTLE_DAMPING: f64 = 10.0;

/// Damped settling before t = 0 (`time.settle`): the run starts at t = -duration with
/// dv/dt = a - damping v, then sets every velocity to zero at t = 0. It lets a still fluid
/// find the equilibrium of the discrete equations, which the continuum's hydrostatic start
/// misses near a free surface (the top rows' truncated supports), so that no seiche is
/// started. Where the start lattice is unstable ([`crate::kernel::lattice_stability`]) no
/// equilibrium is near and settling cannot help.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settle {
    /// Length of the settling [s].
    pub duration: f64,
    /// Damping rate [1/s].
    pub damping: f64,
}

/// A validated case: everything the engine needs, in SI units, with the origin at the tank's
/// inner lower-left corner.
#[derive(Clone, Debug)]
pub struct Case {
    /// Case name.
    pub name: String,
    /// Spatial dimension, 2 or 3.
    pub dim: usize,
    /// Initial particle spacing [m].
    pub dp: f64,
    /// Fluid properties.
    pub fluid: Fluid,
    /// The kernel.
    pub kernel: KernelSpec,
    /// h / dp.
    pub h_over_dp: f64,
    /// Kernel gradient correction on.
    pub gradient_correction: bool,
    /// Physics switches.
    pub physics: Physics,
    /// End time [s].
    pub end_time: f64,
    /// Interval between series rows [s].
    pub output_interval: f64,
    /// Damped settling before t = 0, when asked for.
    pub settle: Option<Settle>,
    /// The tank.
    pub tank: Tank,
    /// Fluid blocks.
    pub blocks: Vec<Block>,
    /// Probes, in column order.
    pub probes: Vec<Probe>,
    /// Frames, pictures and plots.
    pub output: Output,
    /// Reference data for the plots.
    pub references: Vec<Reference>,
    /// The resolved case file (every default filled in, overrides applied).
    pub file: CaseFile,
}

impl Case {
    /// Reads, overrides and validates the case file at `path`.
    pub fn load(path: &Path, overrides: &[Override]) -> Result<Self, CaseError> {
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| CaseError::new(&label, "", format!("cannot read the case file: {e}")))?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "case".into());
        let base = path.parent().unwrap_or(Path::new(""));
        Self::parse_in(&text, &label, &stem, overrides, base)
    }

    /// Parses case text; `label` names it in errors and `default_name` names the case when the
    /// file does not. Reference files are found from the working directory.
    pub fn parse(
        text: &str,
        label: &str,
        default_name: &str,
        overrides: &[Override],
    ) -> Result<Self, CaseError> {
        Self::parse_in(text, label, default_name, overrides, Path::new(""))
    }

    /// [`Case::parse`] with reference files found from `base`.
    fn parse_in(
        text: &str,
        label: &str,
        default_name: &str,
        overrides: &[Override],
        base: &Path,
    ) -> Result<Self, CaseError> {
        let mut file = if overrides.is_empty() {
            let de = toml::Deserializer::new(text);
            serde_path_to_error::deserialize::<_, CaseFile>(de)
                .map_err(|e| deserialise_error(label, e, None))?
        } else {
            let table: toml::Table = text
                .parse()
                .map_err(|e: toml::de::Error| CaseError::new(label, "", e.to_string()))?;
            let mut root = toml::Value::Table(table);
            for o in overrides {
                o.apply(&mut root)?;
            }
            serde_path_to_error::deserialize::<_, CaseFile>(root)
                .map_err(|e| deserialise_error(label, e, Some(overrides)))?
        };
        if file.name.is_none() {
            file.name = Some(default_name.to_string());
        }
        validate(file, label, base)
    }
}

fn deserialise_error(
    label: &str,
    e: serde_path_to_error::Error<toml::de::Error>,
    overrides: Option<&[Override]>,
) -> CaseError {
    let key = e.path().to_string();
    let key = if key == "." { String::new() } else { key };
    let mut message = e.inner().to_string().trim_end().to_string();
    if let Some(overrides) = overrides {
        let set: Vec<&str> = overrides.iter().map(Override::text).collect();
        message.push_str(&format!(" (with --set {})", set.join(", --set ")));
    }
    CaseError::new(label, key, message)
}

/// Face name -> (axis, upper side), for a dimension.
fn face_axis(face: FaceName, dim: usize) -> Option<(usize, bool)> {
    let up = dim - 1;
    match (face, dim) {
        (FaceName::Left, _) => Some((0, false)),
        (FaceName::Right, _) => Some((0, true)),
        (FaceName::Bottom, _) => Some((up, false)),
        (FaceName::Top, _) => Some((up, true)),
        (FaceName::Front, 3) => Some((1, false)),
        (FaceName::Back, 3) => Some((1, true)),
        _ => None,
    }
}

fn face_names(dim: usize) -> &'static str {
    if dim == 2 {
        "left, right, bottom, top"
    } else {
        "left, right, front, back, bottom, top"
    }
}

struct Checker<'a> {
    label: &'a str,
}

impl Checker<'_> {
    fn err(&self, key: impl Into<String>, message: impl Into<String>) -> CaseError {
        CaseError::new(self.label, key, message)
    }

    fn positive(&self, key: &str, value: f64) -> Result<f64, CaseError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(self.err(key, format!("must be a finite number > 0 (got {value})")))
        }
    }

    /// An optional interval of simulated time: > 0 and at most the end time.
    pub(super) fn interval(
        &self,
        key: &str,
        value: Option<f64>,
        end_time: f64,
    ) -> Result<Option<f64>, CaseError> {
        let Some(dt) = value else { return Ok(None) };
        let dt = self.positive(key, dt)?;
        if dt > end_time {
            return Err(self.err(
                key,
                format!("must not exceed time.end = {end_time} (got {dt})"),
            ));
        }
        Ok(Some(dt))
    }

    fn non_negative(&self, key: &str, value: f64) -> Result<f64, CaseError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(self.err(key, format!("must be a finite number >= 0 (got {value})")))
        }
    }

    fn point(&self, key: &str, values: &[f64], dim: usize) -> Result<Vec<f64>, CaseError> {
        if values.len() != dim {
            return Err(self.err(
                key,
                format!(
                    "needs {dim} coordinates for dim = {dim} (got {})",
                    values.len()
                ),
            ));
        }
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(self.err(key, format!("coordinates must be finite (got {v})")));
        }
        Ok(values.to_vec())
    }
}

fn validate(file: CaseFile, label: &str, base: &Path) -> Result<Case, CaseError> {
    let c = Checker { label };
    let name = file.name.clone().unwrap_or_default();
    if name.is_empty()
        || !name
            .chars()
            .all(|ch| ch.is_ascii_alphanumeric() || "_-.".contains(ch))
    {
        return Err(c.err(
            "name",
            format!("`{name}` must be non-empty and use only letters, digits, `_`, `-`, `.` (it names the output folder)"),
        ));
    }
    let dim = file.dim;
    if dim != 2 && dim != 3 {
        return Err(c.err("dim", format!("must be 2 or 3 (got {dim})")));
    }
    let dp = c.positive("resolution.dp", file.resolution.dp)?;
    let fluid = Fluid {
        rho0: c.positive("fluid.rho0", file.fluid.rho0)?,
        coef_sound: c.positive("fluid.coef_sound", file.fluid.coef_sound)?,
        nu: c.non_negative("fluid.nu", file.fluid.nu)?,
        gravity: c.positive("fluid.gravity", file.fluid.gravity)?,
    };
    let kernel = validate_kernel(&file.kernel, dim, &c)?;
    let h_over_dp = c.positive("kernel.h_over_dp", file.kernel.h_over_dp)?;
    if h_over_dp > MAX_H_OVER_DP {
        return Err(c.err(
            "kernel.h_over_dp",
            format!("must be at most {MAX_H_OVER_DP} (got {h_over_dp}); 1.2 to 2 is usual"),
        ));
    }
    let physics = validate_physics(&file.physics, &c)?;
    let end_time = c.positive("time.end", file.time.end)?;
    let output_interval = c
        .interval("time.output_interval", file.time.output_interval, end_time)?
        .unwrap_or(end_time / 200.0);
    let settle =
        match (file.time.settle, file.time.settle_damping) {
            (Some(duration), damping) => Some(Settle {
                duration: c.positive("time.settle", duration)?,
                damping: c.positive(
                    "time.settle_damping",
                    damping.unwrap_or(DEFAULT_SETTLE_DAMPING),
                )?,
            }),
            (None, Some(_)) => return Err(c.err(
                "time.settle_damping",
                "damps the settling, so it needs time.settle (seconds of settling before t = 0)",
            )),
            (None, None) => None,
        };
    let support = kernel.support() * h_over_dp;
    let tank = validate_tank(&file.tank, dim, support, &c)?;
    let blocks = validate_blocks(&file.fluid_block, &tank, dim, dp, &c)?;
    let fluid_particles: f64 = blocks
        .iter()
        .map(|b| {
            b.min
                .iter()
                .zip(&b.max)
                .map(|(lo, hi)| ((hi - lo) / dp).round())
                .product::<f64>()
        })
        .sum();
    if fluid_particles > MAX_FLUID_PARTICLES {
        return Err(c.err(
            "resolution.dp",
            format!("the fluid blocks would hold {fluid_particles:.3e} particles at dp = {dp}; sphlab takes at most {MAX_FLUID_PARTICLES:e}"),
        ));
    }
    let probes = validate_probes(&file.probe, &tank, &blocks, dim, &c)?;
    let output = validate_output(
        &file.output,
        dim,
        end_time,
        fluid.rho0 * fluid.gravity,
        &blocks,
        &c,
    )?;
    let references = validate_references(&file.reference, &probes, base, &c)?;
    let mut file = file;
    let references = references
        .into_iter()
        .zip(&mut file.reference)
        .map(|((reference, resolved), r)| {
            if resolved.is_some() {
                r.file = resolved;
            }
            reference
        })
        .collect();
    file.output.frame_interval = output.frame_interval.or(file.output.frame_interval);
    file.time.output_interval = Some(output_interval);
    file.time.settle_damping = settle.map(|s| s.damping);
    if let Integrator::Verlet { euler_every } = physics.integrator {
        file.physics.verlet_steps = Some(euler_every);
    }
    file.tank.wall_layers = Some(tank.layers);
    if let DensityModel::Continuity(d) = physics.density {
        file.physics.diffusion = Some(match d {
            Diffusion::None => DiffusionName::None,
            Diffusion::MolteniColagrossi(_) => DiffusionName::MolteniColagrossi,
            Diffusion::Fourtakas(_) => DiffusionName::Fourtakas,
        });
    }
    Ok(Case {
        name,
        dim,
        dp,
        fluid,
        kernel,
        h_over_dp,
        gradient_correction: file.kernel.gradient_correction,
        physics,
        end_time,
        output_interval,
        settle,
        tank,
        blocks,
        probes,
        output,
        references,
        file,
    })
}

fn validate_kernel(k: &KernelFile, dim: usize, c: &Checker) -> Result<KernelSpec, CaseError> {
    if k.name != KernelName::Rational {
        if k.kappa.is_some() {
            return Err(c.err(
                "kernel.kappa",
                "applies only to kernel.name = \"rational\"; remove it or choose the rational kernel",
            ));
        }
        if k.normalisation != NormalisationName::Exact {
            return Err(c.err(
                "kernel.normalisation",
                "\"paper\" applies only to kernel.name = \"rational\"; allowed here: \"exact\"",
            ));
        }
    }
    Ok(match k.name {
        KernelName::Rational => {
            let kappa = k.kappa.ok_or_else(|| {
                c.err(
                    "kernel.kappa",
                    "is required for kernel.name = \"rational\" (a number > 0, e.g. 4)",
                )
            })?;
            let kappa = c.positive("kernel.kappa", kappa)?;
            let normalisation = match k.normalisation {
                NormalisationName::Exact => Normalisation::Exact,
                NormalisationName::Paper if dim == 2 => Normalisation::Paper,
                NormalisationName::Paper => {
                    return Err(c.err(
                        "kernel.normalisation",
                        "\"paper\" is the seed paper's 2D constant and needs dim = 2; allowed for dim = 3: \"exact\"",
                    ))
                }
            };
            KernelSpec::Rational {
                kappa,
                normalisation,
            }
        }
        KernelName::Gaussian => KernelSpec::Gaussian,
        KernelName::CubicSpline => KernelSpec::CubicSpline,
        KernelName::QuinticSpline => KernelSpec::QuinticSpline,
        KernelName::WendlandC2 => KernelSpec::WendlandC2,
        KernelName::WendlandC4 => KernelSpec::WendlandC4,
    })
}

fn validate_physics(p: &PhysicsFile, c: &Checker) -> Result<Physics, CaseError> {
    let delta = c.non_negative("physics.delta", p.delta)?;
    let density = match (p.density, p.diffusion) {
        (DensityName::Continuity, None | Some(DiffusionName::Fourtakas)) => {
            DensityModel::Continuity(Diffusion::Fourtakas(delta))
        }
        (DensityName::Continuity, Some(DiffusionName::MolteniColagrossi)) => {
            DensityModel::Continuity(Diffusion::MolteniColagrossi(delta))
        }
        (DensityName::Continuity, Some(DiffusionName::None)) => {
            DensityModel::Continuity(Diffusion::None)
        }
        (DensityName::Summation, None | Some(DiffusionName::None)) => DensityModel::Summation,
        (DensityName::Summation, Some(_)) => {
            return Err(c.err(
                "physics.diffusion",
                "density diffusion is a term of the continuity equation; with physics.density = \"summation\" the allowed value is \"none\"",
            ))
        }
    };
    let eos = match p.eos {
        EosName::Tait => EosKind::Tait {
            gamma: c.positive("physics.gamma", p.gamma)?,
        },
        EosName::Linear => EosKind::Linear,
    };
    let cfl = c.positive("physics.cfl", p.cfl)?;
    if cfl > 1.0 {
        return Err(c.err(
            "physics.cfl",
            format!("must be in (0, 1] (got {cfl}); 0.2 is usual"),
        ));
    }
    Ok(Physics {
        density,
        eos,
        artificial_viscosity: c
            .non_negative("physics.artificial_viscosity", p.artificial_viscosity)?,
        laminar_viscosity: p.laminar_viscosity,
        wall: match p.wall {
            WallName::Adami => WallModel::Adami,
            WallName::Dbc => WallModel::Dbc,
        },
        cfl,
        integrator: match (p.integrator, p.verlet_steps) {
            (IntegratorName::Symplectic, None) => Integrator::Symplectic,
            (IntegratorName::Symplectic, Some(_)) => {
                return Err(c.err(
                    "physics.verlet_steps",
                    "applies only to physics.integrator = \"verlet\"; remove it or choose the verlet integrator",
                ))
            }
            (IntegratorName::Verlet, steps) => match steps.unwrap_or(DEFAULT_VERLET_STEPS) {
                0 => {
                    return Err(c.err(
                        "physics.verlet_steps",
                        "must be at least 1 (10 is the default)",
                    ))
                }
                n => Integrator::Verlet { euler_every: n },
            },
        },
    })
}

fn validate_tank(t: &TankFile, dim: usize, support: f64, c: &Checker) -> Result<Tank, CaseError> {
    let size = c.point("tank.size", &t.size, dim)?;
    for (axis, s) in size.iter().enumerate() {
        c.positive(&format!("tank.size[{axis}]"), *s)?;
    }
    if t.walls.is_empty() {
        return Err(c.err(
            "tank.walls",
            format!("name at least one closed face ({})", face_names(dim)),
        ));
    }
    let mut closed = vec![(false, false); dim];
    for face in &t.walls {
        let (axis, upper) = face_axis(*face, dim).ok_or_else(|| {
            c.err(
                "tank.walls",
                format!(
                    "face {face:?} does not exist in {dim}D; allowed: {}",
                    face_names(dim)
                ),
            )
        })?;
        let slot = if upper {
            &mut closed[axis].1
        } else {
            &mut closed[axis].0
        };
        if *slot {
            return Err(c.err("tank.walls", format!("face {face:?} is named twice")));
        }
        *slot = true;
    }
    let needed = ((support - 0.5).ceil() as usize).max(1);
    let layers = match t.wall_layers {
        Some(0) => {
            return Err(c.err(
                "tank.wall_layers",
                format!("must be at least 1 ({needed} fill this kernel's support)"),
            ))
        }
        Some(n) if n > MAX_WALL_LAYERS => {
            return Err(c.err(
                "tank.wall_layers",
                format!(
                "must be at most {MAX_WALL_LAYERS} (got {n}; {needed} fill this kernel's support)"
            ),
            ))
        }
        Some(n) => n,
        None => needed,
    };
    Ok(Tank {
        size,
        closed,
        layers,
    })
}

fn validate_blocks(
    blocks: &[BlockFile],
    tank: &Tank,
    dim: usize,
    dp: f64,
    c: &Checker,
) -> Result<Vec<Block>, CaseError> {
    if blocks.is_empty() {
        return Err(c.err("fluid_block", "the case needs at least one [[fluid_block]]"));
    }
    let mut out: Vec<Block> = Vec::new();
    for (k, b) in blocks.iter().enumerate() {
        let key = |field: &str| format!("fluid_block[{k}].{field}");
        let min = c.point(&key("min"), &b.min, dim)?;
        let max = c.point(&key("max"), &b.max, dim)?;
        for axis in 0..dim {
            if max[axis] - min[axis] < dp * (1.0 - 1e-9) {
                return Err(c.err(
                    key("max"),
                    format!("must exceed min by at least one particle spacing dp = {dp} on every axis (axis {axis}: {} to {})", min[axis], max[axis]),
                ));
            }
            let (low_closed, high_closed) = tank.closed[axis];
            let eps = 1e-9 * tank.size[axis];
            for (field, value) in [("min", min[axis]), ("max", max[axis])] {
                let below = value < -eps;
                let above = value > tank.size[axis] + eps;
                if below || above {
                    let what = if (below && low_closed) || (above && high_closed) {
                        "overlaps a wall"
                    } else {
                        "lies outside the tank"
                    };
                    return Err(c.err(
                        key(field),
                        format!(
                            "the block {what}: axis {axis} value {value} is not within the tank's inner extent 0 to {}",
                            tank.size[axis]
                        ),
                    ));
                }
            }
        }
        let block = Block { min, max };
        if let Some(j) = out.iter().position(|other| overlaps(other, &block)) {
            return Err(c.err(
                format!("fluid_block[{k}]"),
                format!("overlaps fluid_block[{j}]: their particles would coincide"),
            ));
        }
        out.push(block);
    }
    Ok(out)
}

fn overlaps(a: &Block, b: &Block) -> bool {
    (0..a.min.len()).all(|axis| a.min[axis] < b.max[axis] && b.min[axis] < a.max[axis])
}

fn validate_probes(
    probes: &[ProbeFile],
    tank: &Tank,
    blocks: &[Block],
    dim: usize,
    c: &Checker,
) -> Result<Vec<Probe>, CaseError> {
    let mut out: Vec<Probe> = Vec::new();
    for (k, p) in probes.iter().enumerate() {
        let key = |field: &str| format!("probe[{k}].{field}");
        let (name, kind) = match p {
            ProbeFile::Pressure { name, at } => {
                let at = c.point(&key("at"), at, dim)?;
                if let Some(axis) = (0..dim).find(|&a| at[a] < 0.0 || at[a] > tank.size[a]) {
                    return Err(c.err(
                        key("at"),
                        format!(
                            "the point is outside the domain: axis {axis} value {} is not within the tank's inner extent 0 to {} (a wall sensor sits on the face)",
                            at[axis], tank.size[axis]
                        ),
                    ));
                }
                (name, ProbeKind::Pressure { at })
            }
            ProbeFile::Particle {
                name,
                start,
                quantity,
            } => {
                let start = c.point(&key("start"), start, dim)?;
                let inside = blocks
                    .iter()
                    .any(|b| (0..dim).all(|a| start[a] >= b.min[a] && start[a] <= b.max[a]));
                if !inside {
                    return Err(c.err(
                        key("start"),
                        "must lie inside a fluid block (it picks the fluid particle starting nearest)",
                    ));
                }
                let quantity = match quantity {
                    QuantityName::Pressure => Quantity::Pressure,
                    QuantityName::Density => Quantity::Density,
                    QuantityName::Speed => Quantity::Speed,
                };
                (name, ProbeKind::Particle { start, quantity })
            }
            ProbeFile::Front { name } => (name, ProbeKind::Front),
            ProbeFile::Height { name } => (name, ProbeKind::Height),
        };
        let reserved = ["t", "mass", "kinetic_energy", "potential_energy"];
        if name.is_empty() || name.contains([',', '"', '\n']) || reserved.contains(&name.as_str()) {
            return Err(c.err(
                key("name"),
                format!("`{name}` cannot name a series column: it must be non-empty, without commas or quotes, and not one of {reserved:?}"),
            ));
        }
        if out.iter().any(|q| &q.name == name) {
            return Err(c.err(key("name"), format!("probe name `{name}` is used twice")));
        }
        out.push(Probe {
            name: name.clone(),
            kind,
        });
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests;
