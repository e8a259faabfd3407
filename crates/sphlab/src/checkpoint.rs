//! Checkpoints: the complete state of a run at the end of a step, so that a resumed run
//! continues bit for bit (`output.checkpoint_interval`, `sphlab run --resume`).
//!
//! The file is little-endian binary: the magic `SPHLCKPT`, the format number, the total length,
//! the engine that wrote it ([`ENGINE`]), the resolved case file, the simulation's arrays and
//! counters, the run loop's tallies, and an FNV-1a 64 checksum of everything before it. A
//! checkpoint is read back only by the engine that wrote it: another version or source could
//! not promise the same bits.

use crate::penetration::Penetration;
use crate::ENGINE;
use thiserror::Error;

/// The layout this engine writes and reads.
pub const FORMAT: u32 = 4;

const MAGIC: &[u8; 8] = b"SPHLCKPT";

/// Everything of a simulation that a step reads; vectors flattened, `dim` values each.
#[derive(Clone, Debug, PartialEq)]
pub struct SimState {
    /// 2 or 3.
    pub dim: usize,
    /// Fluid particles (they come first).
    pub n_fluid: usize,
    /// Simulated time [s].
    pub time: f64,
    /// Time at the start of the last step [s].
    pub step_start: f64,
    /// Steps taken.
    pub steps: u64,
    /// The first step's dt, the floor of the time-step check.
    pub first_dt: Option<f64>,
    /// Furthest wall penetration so far.
    pub penetration: Option<Penetration>,
    /// Positions.
    pub pos: Vec<f64>,
    /// Velocities.
    pub vel: Vec<f64>,
    /// Densities.
    pub rho: Vec<f64>,
    /// Pressures.
    pub p: Vec<f64>,
    /// Masses.
    pub mass: Vec<f64>,
    /// Ids.
    pub id: Vec<u32>,
    /// Fluid particles that have left through open faces.
    pub outflow_particles: u64,
    /// Their mass [kg].
    pub outflow_mass: f64,
    /// The integrator's kept state: positions, velocities, densities.
    pub saved: [Vec<f64>; 3],
    /// Fluid positions when the neighbour lists were built (they are rebuilt from these).
    pub listed_at: Vec<f64>,
}

/// Where the run loop stands: its running tallies. Its output ticks follow from the time alone
/// (the output keys may change on resume), so they are not kept.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopState {
    /// The tallies over the samples so far.
    pub tally: Tally,
    /// Wall-clock seconds of the time loop so far.
    pub wall_seconds: f64,
}

/// A run's running tallies over its samples, for summary.json.
#[derive(Clone, Debug, PartialEq)]
pub struct Tally {
    /// Per probe, dry samples so far.
    pub dry: Vec<u64>,
    /// Fluid mass of the first sample.
    pub mass0: Option<f64>,
    /// Largest relative mass error so far.
    pub max_mass_error: f64,
}

/// A run's state at the end of a step.
#[derive(Clone, Debug, PartialEq)]
pub struct Checkpoint {
    /// The engine that wrote it.
    pub engine: String,
    /// The resolved case file (TOML).
    pub case: String,
    /// The simulation.
    pub sim: SimState,
    /// The run loop.
    pub run: LoopState,
}

/// Why a checkpoint cannot be read.
#[derive(Debug, Error, PartialEq)]
pub enum CheckpointError {
    /// Not a checkpoint at all.
    #[error("not a sphlab checkpoint (no SPHLCKPT header)")]
    NotACheckpoint,
    /// Another layout.
    #[error("checkpoint format {0}; this sphlab reads format {FORMAT}")]
    Format(u32),
    /// Shorter than it says it is.
    #[error("truncated: {found} of {expected} bytes")]
    Truncated {
        /// Bytes present.
        found: usize,
        /// Bytes the header announces.
        expected: usize,
    },
    /// The checksum does not match.
    #[error("damaged: its checksum does not match its content")]
    Damaged,
    /// Written by another engine.
    #[error("written by engine {found}, this is {ENGINE}; a resumed run is bit-identical only on the engine that wrote it")]
    Engine {
        /// The writer.
        found: String,
    },
    /// Inconsistent content behind a valid checksum.
    #[error("malformed: {0}")]
    Malformed(String),
}

/// FNV-1a, 64 bits.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

struct Writer(Vec<u8>);

impl Writer {
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn opt_f64(&mut self, v: Option<f64>) {
        self.u64(u64::from(v.is_some()));
        self.f64(v.unwrap_or(0.0));
    }
    fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.0.extend_from_slice(b);
    }
    fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.f64(x));
    }
    fn u64s(&mut self, v: &[u64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.u64(x));
    }
}

struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], CheckpointError> {
        if self.0.len() < n {
            return Err(CheckpointError::Malformed(
                "a field runs past the end".into(),
            ));
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Ok(head)
    }
    fn u64(&mut self) -> Result<u64, CheckpointError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, CheckpointError> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn opt_f64(&mut self) -> Result<Option<f64>, CheckpointError> {
        let some = self.u64()? != 0;
        let v = self.f64()?;
        Ok(some.then_some(v))
    }
    fn len(&mut self, size: usize) -> Result<usize, CheckpointError> {
        let n = self.u64()? as usize;
        if n.checked_mul(size).is_none_or(|b| b > self.0.len()) {
            return Err(CheckpointError::Malformed(
                "an array runs past the end".into(),
            ));
        }
        Ok(n)
    }
    fn string(&mut self) -> Result<String, CheckpointError> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec())
            .map_err(|_| CheckpointError::Malformed("text is not UTF-8".into()))
    }
    fn f64s(&mut self) -> Result<Vec<f64>, CheckpointError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    fn u64s(&mut self) -> Result<Vec<u64>, CheckpointError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.u64()).collect()
    }
}

impl Checkpoint {
    /// The file's bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer(MAGIC.to_vec());
        w.0.extend_from_slice(&FORMAT.to_le_bytes());
        w.u64(0); // the total length, filled in below
        w.bytes(self.engine.as_bytes());
        w.bytes(self.case.as_bytes());
        let s = &self.sim;
        w.u64(s.dim as u64);
        w.u64(s.n_fluid as u64);
        w.f64(s.time);
        w.f64(s.step_start);
        w.u64(s.steps);
        w.opt_f64(s.first_dt);
        match &s.penetration {
            None => w.u64(0),
            Some(p) => {
                w.u64(1);
                w.f64(p.depth);
                w.u64(u64::from(p.particle));
                w.bytes(p.wall.as_bytes());
                w.bytes(p.face.as_deref().unwrap_or("").as_bytes());
                w.f64(p.time);
                w.f64s(&p.position);
            }
        }
        for v in [&s.pos, &s.vel, &s.rho, &s.p, &s.mass] {
            w.f64s(v);
        }
        w.u64s(&s.id.iter().map(|&i| u64::from(i)).collect::<Vec<_>>());
        w.u64(s.outflow_particles);
        w.f64(s.outflow_mass);
        for v in &s.saved {
            w.f64s(v);
        }
        w.f64s(&s.listed_at);
        let r = &self.run;
        w.u64s(&r.tally.dry);
        w.opt_f64(r.tally.mass0);
        w.f64(r.tally.max_mass_error);
        w.f64(r.wall_seconds);
        let total = (w.0.len() + 8) as u64;
        w.0[12..20].copy_from_slice(&total.to_le_bytes());
        let sum = fnv1a(&w.0);
        w.u64(sum);
        w.0
    }

    /// Reads a checkpoint, refusing anything damaged, cut short or from another engine.
    pub fn decode(bytes: &[u8]) -> Result<Self, CheckpointError> {
        if bytes.len() < 20 || &bytes[..8] != MAGIC {
            return Err(CheckpointError::NotACheckpoint);
        }
        let format = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if format != FORMAT {
            return Err(CheckpointError::Format(format));
        }
        let expected = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes")) as usize;
        if bytes.len() < expected {
            return Err(CheckpointError::Truncated {
                found: bytes.len(),
                expected,
            });
        }
        if bytes.len() != expected || expected < 28 {
            return Err(CheckpointError::Damaged);
        }
        let (body, sum) = bytes.split_at(expected - 8);
        if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(CheckpointError::Damaged);
        }
        let mut r = Reader(&body[20..]);
        let engine = r.string()?;
        if engine != ENGINE {
            return Err(CheckpointError::Engine { found: engine });
        }
        let case = r.string()?;
        let dim = r.u64()? as usize;
        let n_fluid = r.u64()? as usize;
        let time = r.f64()?;
        let step_start = r.f64()?;
        let steps = r.u64()?;
        let first_dt = r.opt_f64()?;
        let penetration = match r.u64()? {
            0 => None,
            1 => Some(Penetration {
                depth: r.f64()?,
                particle: u32::try_from(r.u64()?)
                    .map_err(|_| CheckpointError::Malformed("an id beyond 2^32".into()))?,
                wall: r.string()?,
                face: Some(r.string()?).filter(|f| !f.is_empty()),
                time: r.f64()?,
                position: r.f64s()?,
            }),
            _ => {
                return Err(CheckpointError::Malformed(
                    "a penetration flag not 0 or 1".into(),
                ))
            }
        };
        let (pos, vel, rho, p, mass) = (r.f64s()?, r.f64s()?, r.f64s()?, r.f64s()?, r.f64s()?);
        let id = r
            .u64s()?
            .into_iter()
            .map(u32::try_from)
            .collect::<Result<Vec<u32>, _>>()
            .map_err(|_| CheckpointError::Malformed("an id beyond 2^32".into()))?;
        let (outflow_particles, outflow_mass) = (r.u64()?, r.f64()?);
        let saved = [r.f64s()?, r.f64s()?, r.f64s()?];
        let listed_at = r.f64s()?;
        let run = LoopState {
            tally: Tally {
                dry: r.u64s()?,
                mass0: r.opt_f64()?,
                max_mass_error: r.f64()?,
            },
            wall_seconds: r.f64()?,
        };
        let n = rho.len();
        let consistent = (dim == 2 || dim == 3)
            && n_fluid <= n
            && [pos.len(), vel.len()].iter().all(|&l| l == n * dim)
            && p.len() == n
            && mass.len() == n
            && id.len() == n
            && id.windows(2).all(|w| w[0] < w[1])
            // The fluid's positions, or every particle's where walls move.
            && (listed_at.len() == n_fluid * dim || listed_at.len() == n * dim);
        if !consistent {
            return Err(CheckpointError::Malformed(
                "its arrays do not fit its particle count".into(),
            ));
        }
        Ok(Self {
            engine,
            case,
            sim: SimState {
                dim,
                n_fluid,
                time,
                step_start,
                steps,
                first_dt,
                penetration,
                pos,
                vel,
                rho,
                p,
                mass,
                id,
                outflow_particles,
                outflow_mass,
                saved,
                listed_at,
            },
            run,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        Checkpoint {
            engine: ENGINE.to_string(),
            case: "name = \"t\"\n".into(),
            sim: SimState {
                dim: 2,
                n_fluid: 1,
                time: 0.125,
                step_start: 0.12,
                steps: 42,
                first_dt: Some(1e-4),
                penetration: Some(Penetration {
                    depth: -0.001,
                    particle: 3,
                    wall: "box".into(),
                    face: Some("top".into()),
                    time: 0.0625,
                    position: vec![0.001, 0.2],
                }),
                pos: vec![0.1, 0.2, 0.3, -0.01],
                vel: vec![1.0, -2.0, 0.0, 0.0],
                rho: vec![1000.5, 1000.0],
                p: vec![12.5, f64::MIN_POSITIVE],
                mass: vec![0.1, 0.1],
                id: vec![1, 3],
                outflow_particles: 1,
                outflow_mass: 0.1,
                saved: [vec![0.1, 0.2], vec![1.0, -2.0], vec![1000.4, 1000.0]],
                listed_at: vec![0.1, 0.19],
            },
            run: LoopState {
                tally: Tally {
                    dry: vec![0, 2],
                    mass0: Some(0.1),
                    max_mass_error: 1e-16,
                },
                wall_seconds: 1.5,
            },
        }
    }

    #[test]
    fn a_checkpoint_reads_back_exactly() {
        let mut cp = sample();
        assert_eq!(Checkpoint::decode(&cp.encode()), Ok(cp.clone()));
        // A tank face's record has no face of a solid; a run without walls has no record.
        cp.sim.penetration.as_mut().expect("the sample's").face = None;
        assert_eq!(Checkpoint::decode(&cp.encode()), Ok(cp.clone()));
        cp.sim.penetration = None;
        assert_eq!(Checkpoint::decode(&cp.encode()), Ok(cp));
    }

    #[test]
    fn damaged_truncated_foreign_and_other_files_are_refused() {
        let bytes = sample().encode();
        let mut flipped = bytes.clone();
        flipped[100] ^= 1;
        assert_eq!(Checkpoint::decode(&flipped), Err(CheckpointError::Damaged));
        let cut = &bytes[..bytes.len() - 9];
        assert_eq!(
            Checkpoint::decode(cut),
            Err(CheckpointError::Truncated {
                found: bytes.len() - 9,
                expected: bytes.len()
            })
        );
        let mut foreign = sample();
        foreign.engine = "0.0.1+0000000000000000".into();
        assert!(matches!(
            Checkpoint::decode(&foreign.encode()),
            Err(CheckpointError::Engine { .. })
        ));
        let mut unordered = sample();
        unordered.sim.id = vec![3, 1];
        assert!(matches!(
            Checkpoint::decode(&unordered.encode()),
            Err(CheckpointError::Malformed(_))
        ));
        let mut format = bytes.clone();
        format[8] = 9;
        assert_eq!(Checkpoint::decode(&format), Err(CheckpointError::Format(9)));
        assert_eq!(
            Checkpoint::decode(b"t,A\n0,1\n"),
            Err(CheckpointError::NotACheckpoint)
        );
    }
}
