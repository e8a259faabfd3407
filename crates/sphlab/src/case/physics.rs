//! `[fluid]`, `[kernel]` and `[physics]` mapped onto the engine's types: the kernel spec, the
//! density model, the equation of state, the viscous terms, the wall model and the
//! integrator.

use super::check::Checker;
use super::{CaseError, Fluid, FluidFile, GravityFile, KernelFile, PhysicsFile};
use crate::density::{DensityModel, Diffusion};
use crate::eos::EosLaw;
use crate::integrate::Integrator;
use crate::kernel::{KernelSpec, Normalisation};
use crate::scheme::SchemeName;
use crate::shifting::ShiftingName;
use crate::viscosity;
use crate::wall::{WallAnswer, WallModel};

/// `fluid.coef_sound` when neither it nor `fluid.c0` is given.
pub const DEFAULT_COEF_SOUND: f64 = 10.0;

/// How a case sets the reference sound speed c0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SoundSpeed {
    /// c0 = coefficient sqrt(g H / c), H the highest fluid column and c the kernel's lattice
    /// gradient sum without gradient correction (1 with it): the speed of a wave in water as
    /// deep as the column, times the coefficient (`fluid.coef_sound`).
    Coefficient(f64),
    /// c0 itself [m/s] (`fluid.c0`), as DualSPHysics users give it.
    Given(f64),
}

impl SoundSpeed {
    /// c0 for a column `height` m high under the gravity `hydrostatic_g` that still water
    /// balances.
    pub fn c0(self, hydrostatic_g: f64, height: f64) -> f64 {
        match self {
            Self::Coefficient(k) => k * (hydrostatic_g * height).sqrt(),
            Self::Given(c0) => c0,
        }
    }
}

/// Physics switches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Physics {
    /// Density model, with its diffusion.
    pub density: DensityModel,
    /// Equation of state.
    pub eos: EosLaw,
    /// Tait exponent gamma (unused by the linear law).
    pub gamma: f64,
    /// How pairs exchange momentum and mass.
    pub scheme: SchemeName,
    /// The viscous terms.
    pub viscosity: viscosity::Settings,
    /// Wall model.
    pub wall: WallModel,
    /// How a wall answers a particle moving across it.
    pub wall_answer: WallAnswer,
    /// Particle shifting.
    pub shifting: ShiftingName,
    /// Courant number.
    pub cfl: f64,
    /// Time integrator.
    pub integrator: Integrator,
}

/// `[fluid]`; fills in `coef_sound` when the file sets neither it nor `c0`.
pub(super) fn fluid(f: &mut FluidFile, dim: usize, c: &Checker) -> Result<Fluid, CaseError> {
    // A vector's vertical part is the gravity the water stands still under (the hydrostatic
    // start, the sound speed); its horizontal part acts as a body force.
    let (gravity, sideways) = match &f.gravity {
        GravityFile::Down(g) => (c.non_negative("fluid.gravity", *g)?, vec![0.0; dim]),
        GravityFile::Vector(v) => {
            let mut v = c.point("fluid.gravity", v, dim)?;
            let down = -v[dim - 1];
            if down < 0.0 {
                return Err(c.err(
                    "fluid.gravity",
                    format!(
                        "points up: its vertical (last) entry must be 0 or negative (got {})",
                        v[dim - 1]
                    ),
                ));
            }
            v[dim - 1] = 0.0;
            (down, v)
        }
    };
    let sound = match (f.coef_sound, f.c0) {
        (Some(_), Some(_)) => {
            return Err(c.err(
                "fluid.c0",
                "sets the sound speed that fluid.coef_sound would set; give one of the two",
            ))
        }
        (_, Some(c0)) => SoundSpeed::Given(c.positive("fluid.c0", c0)?),
        (Some(_), None) if gravity == 0.0 => {
            return Err(c.err(
                "fluid.coef_sound",
                "scales the sound speed by the speed of a wave under gravity, and fluid.gravity is 0: give fluid.c0 instead (about 10 times the fastest flow speed)",
            ))
        }
        (None, None) if gravity == 0.0 => {
            return Err(c.err(
                "fluid.c0",
                "is required with fluid.gravity = 0 (the default sound speed scales with gravity): about 10 times the fastest flow speed",
            ))
        }
        (k, None) => {
            let k = k.unwrap_or(DEFAULT_COEF_SOUND);
            f.coef_sound = Some(k);
            SoundSpeed::Coefficient(c.positive("fluid.coef_sound", k)?)
        }
    };
    Ok(Fluid {
        rho0: c.positive("fluid.rho0", f.rho0)?,
        sound,
        nu: c.non_negative("fluid.nu", f.nu)?,
        gravity,
        body_force: match &f.body_force {
            Some(b) => c.point("fluid.body_force", b, dim)?,
            None => vec![0.0; dim],
        }
        .iter()
        .zip(&sideways)
        .map(|(b, g)| b + g)
        .collect(),
    })
}

/// `[kernel]`'s name, kappa and normalisation.
pub(super) fn kernel(k: &KernelFile, dim: usize, c: &Checker) -> Result<KernelSpec, CaseError> {
    c.one_of("kernel.name", &k.name, &KernelSpec::NAMES)?;
    if let Some(spec) = KernelSpec::without_parameter(&k.name) {
        if k.kappa.is_some() {
            return Err(c.err(
                "kernel.kappa",
                "applies only to kernel.name = \"rational\"; remove it or choose the rational kernel",
            ));
        }
        if k.normalisation != Normalisation::Exact {
            return Err(c.err(
                "kernel.normalisation",
                "\"paper\" applies only to kernel.name = \"rational\"; allowed here: \"exact\"",
            ));
        }
        return Ok(spec);
    }
    let kappa = k.kappa.ok_or_else(|| {
        c.err(
            "kernel.kappa",
            "is required for kernel.name = \"rational\" (a number > 0, e.g. 4)",
        )
    })?;
    let kappa = c.positive("kernel.kappa", kappa)?;
    if k.normalisation == Normalisation::Paper && dim != 2 {
        return Err(c.err(
            "kernel.normalisation",
            "\"paper\" is the seed paper's 2D constant and needs dim = 2; allowed for dim = 3: \"exact\"",
        ));
    }
    Ok(KernelSpec::Rational {
        kappa,
        normalisation: k.normalisation,
    })
}

/// `[physics]`; fills in the diffusion a continuity run takes and the Verlet steps.
pub(super) fn physics(p: &mut PhysicsFile, c: &Checker) -> Result<Physics, CaseError> {
    let delta = c.non_negative("physics.delta", p.delta)?;
    c.one_of("physics.density", &p.density, &DensityModel::NAMES)?;
    if let Some(name) = &p.diffusion {
        c.one_of("physics.diffusion", name, &Diffusion::NAMES)?;
    }
    let riemann = p.scheme == SchemeName::Riemann;
    if riemann {
        if p.density != "continuity" {
            return Err(c.err(
                "physics.scheme",
                "\"riemann\" is a continuity scheme; it needs physics.density = \"continuity\" (allowed schemes with summation: \"standard\")",
            ));
        }
        if p.diffusion.as_deref().is_some_and(|d| d != "none") {
            return Err(c.err(
                "physics.diffusion",
                "the riemann scheme diffuses density through its solver; with physics.scheme = \"riemann\" the allowed value is \"none\"",
            ));
        }
        if p.viscosity.artificial != 0.0 {
            return Err(c.err(
                "physics.viscosity.artificial",
                "the riemann scheme's dissipation is its solver's; with physics.scheme = \"riemann\" set it to 0",
            ));
        }
    }
    let density = if p.density == DensityModel::Summation.name() {
        match p.diffusion.as_deref() {
            None | Some("none") => DensityModel::Summation,
            Some(_) => return Err(c.err(
                "physics.diffusion",
                "density diffusion is a term of the continuity equation; with physics.density = \"summation\" the allowed value is \"none\"",
            )),
        }
    } else {
        let name = p
            .diffusion
            .as_deref()
            .unwrap_or(if riemann { "none" } else { "fourtakas" });
        let diffusion = Diffusion::from_name(name, delta).expect("a checked name");
        p.diffusion = Some(diffusion.name().to_string());
        DensityModel::Continuity(diffusion)
    };
    let gamma = c.positive("physics.gamma", p.gamma)?;
    let cfl = c.positive("physics.cfl", p.cfl)?;
    if cfl > 1.0 {
        return Err(c.err(
            "physics.cfl",
            format!("must be in (0, 1] (got {cfl}); 0.2 is usual"),
        ));
    }
    p.viscosity
        .check()
        .map_err(|(key, message)| c.err(format!("physics.viscosity.{key}"), message))?;
    c.one_of("physics.integrator", &p.integrator, &Integrator::NAMES)?;
    let integrator = match (Integrator::from_name(&p.integrator), p.verlet_steps) {
        (Some(Integrator::Symplectic), Some(_)) => {
            return Err(c.err(
                "physics.verlet_steps",
                "applies only to physics.integrator = \"verlet\"; remove it or choose the verlet integrator",
            ))
        }
        (Some(Integrator::Verlet { euler_every }), steps) => match steps.unwrap_or(euler_every) {
            0 => {
                return Err(c.err(
                    "physics.verlet_steps",
                    format!("must be at least 1 ({euler_every} is the default)"),
                ))
            }
            n => {
                p.verlet_steps = Some(n);
                Integrator::Verlet { euler_every: n }
            }
        },
        (integrator, _) => integrator.expect("a checked name"),
    };
    Ok(Physics {
        density,
        eos: p.eos,
        gamma,
        scheme: p.scheme,
        viscosity: p.viscosity,
        wall: p.wall,
        wall_answer: p.wall_answer,
        shifting: p.shifting,
        cfl,
        integrator,
    })
}
