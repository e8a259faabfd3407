//! Cases: a TOML file (with `--set` overrides) deserialised and checked into a [`Case`] whose
//! types admit only meaningful runs. Every error names the file, the key and what is allowed.
//!
//! The file's sections map onto the engine's types in one place each: [`physics`] the kernel
//! and the physics, [`geometry`] the tank and the fluid blocks, [`probes`] the probes and
//! [`output_plan`] what a run writes. The engine reads no picture setting and no reference:
//! those keys travel in [`CaseFile`] for the pictures to read.

mod check;
mod file;
mod geometry;
mod motion;
mod output_plan;
mod overrides;
mod physics;
mod probes;
mod solids;

pub use file::*;
pub use geometry::{Block, Face, InitialFlow, Tank, WallSite};
pub use motion::{RotationSpec, Sweep, WallMotion, MAX_SWEEP};
pub use output_plan::OutputPlan;
pub use overrides::Override;
pub use physics::{Physics, SoundSpeed};
pub use solids::{Held, PlacedSolid};

use crate::kernel::KernelSpec;
use crate::probe::Probe;
use check::Checker;
use std::fmt;
use std::path::{Path, PathBuf};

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
    /// An error in `file` at `key` (none when empty).
    pub fn new(file: &str, key: impl Into<String>, message: impl Into<String>) -> Self {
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
#[derive(Clone, Debug, PartialEq)]
pub struct Fluid {
    /// Reference density rho0 [kg/m^3].
    pub rho0: f64,
    /// How the sound speed c0 is set.
    pub sound: SoundSpeed,
    /// Kinematic viscosity [m^2/s].
    pub nu: f64,
    /// Gravity's downward component [m/s^2] (>= 0); a vector's horizontal part is in
    /// `body_force`.
    pub gravity: f64,
    /// The body force per unit mass on top of gravity [m/s^2], one entry per axis.
    pub body_force: Vec<f64>,
}

/// The largest h / dp a case may ask for: beyond it a kernel holds thousands of neighbours.
pub const MAX_H_OVER_DP: f64 = 10.0;

/// The least c0 / U a case with Taylor-Green vortices of speed U may run at: a Mach number of
/// at most 1/3 (the Tait law at gamma = 7 then holds their lowest pressure -rho0 U^2 / 2 at
/// -0.39 B).
pub const MIN_VORTEX_MACH_INVERSE: f64 = 3.0;

/// The most fluid particles a case may hold (neighbour lists index particles with 32 bits,
/// walls included).
pub const MAX_FLUID_PARTICLES: f64 = 1e9;

/// The damping rate of `time.settle` when `time.settle_damping` is not given [1/s]: twice the
/// angular frequency of the lowest seiche of a tank about 1 m long, 2 sqrt(g k tanh(k H)) with
/// k = pi / L, which is 10.6 /s for the 1 m x 0.5 m still tank. It scales as L^-1/2.
pub const DEFAULT_SETTLE_DAMPING: f64 = 10.0;

/// The full rate of a `[[damping]]` zone when the case does not give one [1/s], as
/// DualSPHysics's default reduction (redumax = 10).
pub const DEFAULT_DAMPING_RATE: f64 = 10.0;

/// A `[[damping]]` zone ([`crate::damping::DampingZone`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Damping {
    /// Where it starts [m].
    pub from: Vec<f64>,
    /// Where it is full [m].
    pub to: Vec<f64>,
    /// The full rate [1/s].
    pub rate: f64,
}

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
    /// Solids inside the tank, with their wall sites.
    pub solids: Vec<PlacedSolid>,
    /// Moving tank faces.
    pub motions: Vec<WallMotion>,
    /// Damping zones.
    pub damping: Vec<Damping>,
    /// Probes, in column order.
    pub probes: Vec<Probe>,
    /// What the run writes and when.
    pub output: OutputPlan,
    /// The resolved case file (every default the engine knows filled in, overrides applied).
    pub file: CaseFile,
    /// Where the file came from: its name in messages, and the folder its relative paths
    /// start from.
    pub source: Source,
}

/// Where a case file came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    /// The file's name in messages (its path, or a label such as `--set` text).
    pub label: String,
    /// The folder relative paths in the file start from.
    pub base: PathBuf,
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
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        Self::parse_in(&text, Source { label, base }, &stem, overrides)
    }

    /// Parses case text; `label` names it in errors and `default_name` names the case when the
    /// file does not. Relative paths in it start from the working directory.
    pub fn parse(
        text: &str,
        label: &str,
        default_name: &str,
        overrides: &[Override],
    ) -> Result<Self, CaseError> {
        let source = Source {
            label: label.to_string(),
            base: PathBuf::new(),
        };
        Self::parse_in(text, source, default_name, overrides)
    }

    /// [`Case::parse`] with the source given.
    pub fn parse_in(
        text: &str,
        source: Source,
        default_name: &str,
        overrides: &[Override],
    ) -> Result<Self, CaseError> {
        let label = source.label.as_str();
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
            overrides::drop_replaced(&mut root, overrides);
            serde_path_to_error::deserialize::<_, CaseFile>(root)
                .map_err(|e| deserialise_error(label, e, Some(overrides)))?
        };
        if file.name.is_none() {
            file.name = Some(default_name.to_string());
        }
        validate(file, source)
    }

    /// The resolved case file as TOML text: what `DIR/case.toml` holds and a checkpoint keeps.
    pub fn resolved_text(&self) -> String {
        toml::to_string(&self.file).expect("a case file serialises to TOML")
    }

    /// The fluid particles of its blocks' and regions' lattices, before the solids take out
    /// theirs.
    pub fn fluid_particles(&self) -> f64 {
        self.blocks.iter().map(|b| b.particles(self.dp)).sum()
    }

    /// The wall particles of its tank and its solids.
    pub fn wall_particles(&self) -> usize {
        self.tank.wall_particles(self.dp) + self.solids.iter().map(|s| s.walls.len()).sum::<usize>()
    }

    /// The top of the highest fluid block or region [m].
    pub fn column_height(&self) -> f64 {
        let up = self.dim - 1;
        self.blocks.iter().map(|b| b.max[up]).fold(0.0, f64::max)
    }

    /// Whether the case starts from still water: its fluid is at rest and its top row of
    /// particles spans the tank's whole horizontal extent (to a spacing per axis) at one level,
    /// so that the start is in hydrostatic equilibrium (a dam break's column is not), or it
    /// settles before t = 0.
    pub fn starts_still(&self) -> bool {
        let at_rest = self.blocks.iter().all(|b| b.flow.at_rest());
        let up = self.dim - 1;
        let level = self.column_height();
        let eps = 1e-9 * self.tank.size.iter().fold(0.0, |a: f64, &b| a.max(b));
        let surface: f64 = self
            .blocks
            .iter()
            .filter(|b| (b.max[up] - level).abs() <= eps)
            .map(|b| b.top_row_area(self.dp))
            .sum();
        let spanned: f64 = (0..up).map(|a| self.tank.size[a] - self.dp).product();
        self.settle.is_some() || (at_rest && surface >= spanned * (1.0 - 1e-9))
    }
}

fn deserialise_error<E: fmt::Display>(
    label: &str,
    e: serde_path_to_error::Error<E>,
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

/// The kernel that the `[kernel]` table `k` of a `dim`-dimensional case file labelled `label`
/// names, checked as a case's is.
pub fn kernel_spec(k: &KernelFile, dim: usize, label: &str) -> Result<KernelSpec, CaseError> {
    physics::kernel(k, dim, &Checker { label })
}

fn validate(mut file: CaseFile, source: Source) -> Result<Case, CaseError> {
    let c = Checker {
        label: &source.label,
    };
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
    let fluid = physics::fluid(&mut file.fluid, dim, &c)?;
    let kernel = physics::kernel(&file.kernel, dim, &c)?;
    let h_over_dp = c.positive("kernel.h_over_dp", file.kernel.h_over_dp)?;
    if h_over_dp > MAX_H_OVER_DP {
        return Err(c.err(
            "kernel.h_over_dp",
            format!("must be at most {MAX_H_OVER_DP} (got {h_over_dp}); 1.2 to 2 is usual"),
        ));
    }
    let physics = physics::physics(&mut file.physics, &c)?;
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
    // As the run sizes its neighbour grid: the kernel's radius plus the skin.
    let h = h_over_dp * dp;
    let list_radius = crate::simulation::list_radius(kernel.support(), h);
    let tank = geometry::tank(&file.tank, dim, dp, support, list_radius, &c)?;
    if fluid.gravity > 0.0 && tank.periodic[dim - 1] {
        return Err(c.err(
            "tank.periodic",
            "the vertical axis cannot be periodic under gravity (the water would fall for ever); set fluid.gravity = 0 or drop it from tank.periodic",
        ));
    }
    let mut blocks = geometry::blocks(&file.fluid_block, &tank, dim, dp, &c)?;
    let regions = geometry::regions(&file.fluid_region, &blocks, &tank, dim, dp, &source, &c)?;
    blocks.extend(regions);
    // The table of the kth block: the [[fluid_block]]s come first, then the [[fluid_region]]s.
    let table = |k: usize| match k.checked_sub(file.fluid_block.len()) {
        None => format!("fluid_block[{k}]"),
        Some(r) => format!("fluid_region[{r}]"),
    };
    if blocks.is_empty() {
        return Err(c.err(
            "fluid_block",
            "the case needs at least one [[fluid_block]] or [[fluid_region]]",
        ));
    }
    if let (Some(_), Some(k)) = (settle, blocks.iter().position(|b| !b.flow.at_rest())) {
        let field = match blocks[k].flow {
            InitialFlow::Uniform(_) | InitialFlow::Unloaded(_) => "velocity",
            InitialFlow::TaylorGreen(_) => "taylor_green",
        };
        return Err(c.err(
            format!("{}.{field}", table(k)),
            "time.settle sets every velocity to zero at t = 0, so this one would be lost: remove one of the two",
        ));
    }
    if let Some((k, vortices)) = blocks
        .iter()
        .enumerate()
        .find_map(|(k, b)| Some((k, b.flow.vortices()?)))
    {
        if physics.density == crate::density::DensityModel::Summation {
            return Err(c.err(
                "physics.density",
                format!("summation sets the density from the lattice and would lose the pressure of fluid_block[{k}].taylor_green: use \"continuity\""),
            ));
        }
        // gravity = 0 needs c0 itself (checked with the fluid).
        if let SoundSpeed::Given(c0) = fluid.sound {
            if c0 < MIN_VORTEX_MACH_INVERSE * vortices.speed {
                return Err(c.err(
                    "fluid.c0",
                    format!("must be at least {MIN_VORTEX_MACH_INVERSE} times the vortices' speed {} m/s (got {c0}): weakly compressible SPH needs the flow well below the sound speed, and their lowest pressure, -rho0 U^2 / 2, within the equation of state", vortices.speed),
                ));
            }
        }
    }
    let fluid_particles: f64 = blocks.iter().map(|b| b.particles(dp)).sum();
    if fluid_particles > MAX_FLUID_PARTICLES {
        return Err(c.err(
            "resolution.dp",
            format!("the fluid blocks and regions would hold {fluid_particles:.3e} particles at dp = {dp}; sphlab takes at most {MAX_FLUID_PARTICLES:e}"),
        ));
    }
    let solids = solids::solids(&file.solid, &tank, dim, dp, &source, &c)?;
    if let Some(k) = blocks
        .iter()
        .position(|b| !solids::holds_fluid(b, &solids, dp))
    {
        return Err(c.err(
            table(k),
            "every lattice site of it lies in a solid or within dp/2 of one, so it holds no fluid particle",
        ));
    }
    let mut tank = tank;
    let motions = motion::motions(&mut file.motion, &tank, &solids, dim, end_time, &source, &c)?;
    motion::fit(&mut tank, &motions, &solids, dp, end_time, &c)?;
    let damping = damping_zones(&file.damping, &tank, dim, dp, &c)?;
    probes::check(&file.probe, &tank, &blocks, &solids, &motions, dim, &c)?;
    let output = output_plan::plan(&file.output, end_time, &c)?;
    file.output.frame_interval = Some(output.frame_interval);
    file.time.output_interval = Some(output_interval);
    file.time.settle_damping = settle.map(|s| s.damping);
    file.tank.wall_layers = Some(tank.layers);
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
        solids,
        motions,
        damping,
        probes: file.probe.clone(),
        output,
        file,
        source,
    })
}

/// The `[[damping]]` zones: two points inside the tank at least dp apart and a rate > 0 each.
fn damping_zones(
    files: &[DampingFile],
    tank: &Tank,
    dim: usize,
    dp: f64,
    c: &Checker,
) -> Result<Vec<Damping>, CaseError> {
    let mut out = Vec::new();
    for (k, d) in files.iter().enumerate() {
        let key = |field: &str| format!("damping[{k}].{field}");
        let from = c.point(&key("from"), &d.from, dim)?;
        let to = c.point(&key("to"), &d.to, dim)?;
        for (field, x) in [("from", &from), ("to", &to)] {
            if let Some(a) = (0..dim).find(|&a| x[a] < 0.0 || x[a] > tank.size[a]) {
                return Err(c.err(
                    key(field),
                    format!(
                        "the damping zone is outside the domain: axis {a} value {} is not within the tank's inner extent 0 to {}",
                        x[a], tank.size[a]
                    ),
                ));
            }
        }
        let length = from
            .iter()
            .zip(&to)
            .map(|(a, b)| (b - a) * (b - a))
            .sum::<f64>()
            .sqrt();
        if length < dp {
            return Err(c.err(
                key("to"),
                format!("must lie at least dp = {dp} m from `from` (got {length:e} m): the zone runs from one to the other"),
            ));
        }
        let rate = c.positive(&key("rate"), d.rate)?;
        out.push(Damping { from, to, rate });
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests;
