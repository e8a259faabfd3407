//! The cost of a case before it is paid (`sphlab run --dry-run`, summary.json's `estimate`):
//! its particles, the process's peak resident memory and the time steps, from the resolved
//! case alone, and the memory the system has for it.

use crate::case::Case;
use crate::shifting::ShiftingName;
use crate::simulation::SKIN;
use crate::viscosity::LoShao2002;
use serde::Serialize;

/// What a case will cost.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Estimate {
    /// Fluid particles.
    pub fluid_particles: usize,
    /// Wall particles.
    pub wall_particles: usize,
    /// Peak resident memory of the process [bytes]: what it holds before the run, the run's
    /// arrays with its neighbour lists (twice, while they are rebuilt), the copy of the
    /// particles a frame or snapshot takes, and what the outputs hold.
    pub memory_bytes: u64,
    /// Time steps at the acoustic limit, (end - start) c0 / (cfl h), or at the viscous one,
    /// 0.125 h^2 / nu, where that is shorter; the force limit only adds steps.
    pub steps: u64,
}

impl Estimate {
    /// The cost of `case` in a process now holding `resident` bytes, with outputs that hold
    /// `held` bytes more (pictures: [`crate::run::Observer::held_bytes`]).
    pub fn of(case: &Case, resident: u64, held: u64) -> Self {
        let d = case.dim;
        let nf = case.fluid_particles() as usize;
        let nw = case.wall_particles();
        let n = nf + nw;
        let df = d as f64;
        // The list radius in dp: the kernel support plus the lists' skin.
        let reach = (case.kernel.support() + SKIN) * case.h_over_dp;
        let layers = case.tank.layers;
        let neighbours = nf as f64 * lattice_neighbours(reach, d, None)
            + nw as f64 * lattice_neighbours(reach, d, Some(layers));
        let physics = &case.physics;
        let square = (df * df) * 8.0;
        // Positions, velocities, densities, pressures, masses; the integrator's start-of-step
        // copy; d rho / dt and the pair terms (4 values); the cell list's two indices.
        let every = (2.0 * df + 3.0) * 8.0 + (2.0 * df + 1.0) * 8.0 + 8.0 + 32.0 + 8.0;
        // Accelerations, the time-step gauge, L^-1, the surface gauge, the listed positions,
        // and the shifts and SPS stresses where the case has them.
        let fluid = df * 8.0
            + 8.0
            + square
            + 8.0
            + df * 8.0
            + if physics.shifting == ShiftingName::None {
                0.0
            } else {
                df * 8.0
            }
            + if physics.viscosity.sps { square } else { 0.0 };
        // Each list holds its neighbours as u32 beside an offset; a rebuild holds two.
        let lists = 2.0 * 8.0;
        let frames = if case.output.vtk || !case.output.snapshots.is_empty() {
            2.0 * (2.0 * df + 3.0) * 8.0
        } else {
            0.0
        };
        let arrays =
            n as f64 * (every + lists + frames) + nf as f64 * fluid + 2.0 * 4.0 * neighbours;
        let h = case.h_over_dp * case.dp;
        let c0 = case
            .fluid
            .sound
            .c0(case.fluid.gravity, case.column_height());
        let time = case.end_time + case.settle.map_or(0.0, |s| s.duration);
        // The acoustic step, or the viscous one where it is shorter (it is, a little more,
        // the laminar term's nu over its lattice sum, which is below 1).
        let acoustic = physics.cfl * h / c0;
        let viscous = if physics.viscosity.laminar {
            LoShao2002::new(case.fluid.nu, 1.0).time_step(h)
        } else {
            f64::INFINITY
        };
        Self {
            fluid_particles: nf,
            wall_particles: nw,
            memory_bytes: resident + held + arrays as u64,
            steps: (time / acoustic.min(viscous)).ceil() as u64,
        }
    }
}

/// The neighbours within `reach` (in dp) of a particle on the square (cubic) lattice: in the
/// bulk, or with `layers`, on average over a wall that many layers thick with nothing on
/// either side (the fluid beside a wall is listed from the fluid's side).
fn lattice_neighbours(reach: f64, dim: usize, layers: Option<usize>) -> f64 {
    let k = reach.floor() as i64;
    let r2 = reach * reach;
    let depths = layers.map_or(1, |l| l as i64);
    let mut count = 0usize;
    for depth in 0..depths {
        for a in -k..=k {
            for b in -k..=k {
                for c in if dim == 3 { -k..=k } else { 0..=0 } {
                    let dist2 = (a * a + b * b + c * c) as f64;
                    let inside = layers.is_none() || (0..depths).contains(&(depth + a));
                    if dist2 > 0.0 && dist2 <= r2 && inside {
                        count += 1;
                    }
                }
            }
        }
    }
    count as f64 / depths as f64
}

impl Estimate {
    /// Why `case` should not start when the system has `available` bytes: its peak memory
    /// exceeds them (`None` when it fits, or when the system does not say). `force` names the
    /// way to run anyway.
    pub fn refusal(&self, case: &Case, available: Option<u64>, force: &str) -> Option<String> {
        let available = available.filter(|&a| self.memory_bytes > a)?;
        Some(format!(
            "{}: resolution.dp = {} m needs about {} for {} particles, and this machine has {} available; raise resolution.dp (memory grows as dp^-{}), or {force} to run anyway",
            case.source.label,
            case.dp,
            gib(self.memory_bytes),
            self.fluid_particles + self.wall_particles,
            gib(available),
            case.dim
        ))
    }
}

/// `bytes` in GiB, or MiB below one GiB.
pub fn gib(bytes: u64) -> String {
    let mib = bytes as f64 / (1024.0 * 1024.0);
    if mib < 1024.0 {
        format!("{mib:.0} MiB")
    } else {
        format!("{:.1} GiB", mib / 1024.0)
    }
}

/// A `/proc/self/status` or `/proc/meminfo` entry in bytes (they are given in kB).
fn proc_bytes(file: &str, key: &str) -> Option<u64> {
    let text = std::fs::read_to_string(file).ok()?;
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kib: u64 = line[key.len()..].split_whitespace().next()?.parse().ok()?;
    Some(kib * 1024)
}

/// This process's resident memory now (Linux's VmRSS; 0 where the system does not say).
pub fn resident_bytes() -> u64 {
    proc_bytes("/proc/self/status", "VmRSS:").unwrap_or(0)
}

/// This process's peak resident memory so far (Linux's VmHWM).
pub fn peak_resident_bytes() -> Option<u64> {
    proc_bytes("/proc/self/status", "VmHWM:")
}

/// The memory the system can give without swapping (Linux's MemAvailable).
pub fn available_bytes() -> Option<u64> {
    proc_bytes("/proc/meminfo", "MemAvailable:")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::tests::BASE;
    use crate::case::Override;

    fn case(sets: &[&str]) -> Case {
        let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
        Case::parse(BASE, "t.toml", "t", &overrides).unwrap()
    }

    /// Within 2.86 dp (Wendland C2 at h = 1.3 dp, with the skin), |offset|^2 <= 8.18.
    #[test]
    fn lattice_neighbours_count_the_points_in_the_ball() {
        // 2D: the 5 x 5 square of offsets up to 2 (|(2, 2)|^2 = 8) less the centre.
        assert_eq!(lattice_neighbours(2.86, 2, None), 24.0);
        // In a wall 3 layers thick each layer keeps 3 of the 5 rows: 15 less the centre.
        assert_eq!(lattice_neighbours(2.86, 2, Some(3)), 14.0);
        // 3D: the 5^3 cube less the centre, its 8 corners (12) and the 24 offsets with two 2s
        // and a 1 (9).
        assert_eq!(lattice_neighbours(2.86, 3, None), 125.0 - 1.0 - 8.0 - 24.0);
    }

    /// Halving dp in 2D makes four times the fluid particles, about twice the wall particles
    /// and twice the steps; memory grows with the particles.
    #[test]
    fn the_estimate_scales_with_the_spacing() {
        let coarse = Estimate::of(&case(&["resolution.dp=0.02"]), 0, 0);
        let fine = Estimate::of(&case(&["resolution.dp=0.01"]), 0, 0);
        assert_eq!(fine.fluid_particles, 4 * coarse.fluid_particles);
        let walls = fine.wall_particles as f64 / coarse.wall_particles as f64;
        assert!((walls - 2.0).abs() < 0.2, "{walls}");
        let steps = fine.steps as f64 / coarse.steps as f64;
        assert!((steps - 2.0).abs() < 0.01, "{steps}");
        let per =
            |e: &Estimate| e.memory_bytes as f64 / (e.fluid_particles + e.wall_particles) as f64;
        assert!((per(&fine) / per(&coarse) - 1.0).abs() < 0.05);
        let held = Estimate::of(&case(&["resolution.dp=0.02"]), 1000, 234);
        assert_eq!(held.memory_bytes, coarse.memory_bytes + 1234);
    }
}
