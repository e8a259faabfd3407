//! Time stepping with an adaptive step (docs/method.md section 5), both schemes of DualSPHysics:
//! symplectic position-Verlet (predictor to t + dt/2, a force evaluation there, corrector to
//! t + dt) and the one-evaluation leapfrog Verlet of Monaghan 1989 (Crespo et al. 2015,
//! section 2.6).

use crate::particles::Vector;
use rayon::prelude::*;

/// Verlet steps between first-order steps when a case does not say. DualSPHysics uses 40, but
/// the leapfrog amplifies the parasitic mode that a diffusion term (the delta-SPH density
/// diffusion) feeds; re-coupling every 10 steps keeps the dam breaks stable where 40 does not
/// (CHANGELOG.md).
pub const DEFAULT_VERLET_STEPS: u32 = 10;

/// How a step advances the state (`physics.integrator`, `physics.verlet_steps`).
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
    /// The names `physics.integrator` takes.
    pub const NAMES: [&'static str; 2] = ["symplectic", "verlet"];

    /// The name `physics.integrator` gives it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Symplectic => Self::NAMES[0],
            Self::Verlet { .. } => Self::NAMES[1],
        }
    }

    /// The integrator called `name`, the Verlet one with [`DEFAULT_VERLET_STEPS`].
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "symplectic" => Some(Self::Symplectic),
            "verlet" => Some(Self::Verlet {
                euler_every: DEFAULT_VERLET_STEPS,
            }),
            _ => None,
        }
    }
}

/// dt = min(CFL min(dt_f, dt_cv), dt_nu), dt_f = min_i sqrt(h / |a_i|),
/// dt_cv = min_i h / (c0 + mu_max_i) and `viscous` the viscous limit dt_nu (infinite without
/// a laminar term); returns dt and the fluid particle that limits the CFL part.
pub fn time_step<const D: usize>(
    cfl: f64,
    h: f64,
    c0: f64,
    viscous: f64,
    acc: &[Vector<D>],
    mu_max: &[f64],
) -> (f64, usize) {
    let (dt, i) = acc
        .par_iter()
        .zip(mu_max)
        .enumerate()
        .map(|(i, (a, &mu))| {
            let dt_f = (h / a.norm()).sqrt();
            let dt_cv = h / (c0 + mu);
            (dt_f.min(dt_cv), i)
        })
        .reduce(
            || (f64::INFINITY, usize::MAX),
            |a, b| {
                if b.0 < a.0 || (b.0 == a.0 && b.1 < a.1) {
                    b
                } else {
                    a
                }
            },
        );
    let dt = cfl * dt;
    // A NaN step stays NaN, so that the blow-up check sees it.
    (if viscous < dt { viscous } else { dt }, i)
}

/// Predictor: r' = r + dt/2 v, v' = v + dt/2 a.
pub fn predict_motion<const D: usize>(
    pos: &mut [Vector<D>],
    vel: &mut [Vector<D>],
    acc: &[Vector<D>],
    dt: f64,
) {
    pos.par_iter_mut()
        .zip(vel.par_iter_mut())
        .zip(acc)
        .for_each(|((x, v), a)| {
            *x += *v * (0.5 * dt);
            *v += a * (0.5 * dt);
        });
}

/// Predictor for density: rho' = rho + dt/2 drho.
pub fn predict_density(rho: &mut [f64], drho: &[f64], dt: f64) {
    rho.par_iter_mut()
        .zip(drho)
        .for_each(|(r, d)| *r += 0.5 * dt * d);
}

/// Corrector: v = v0 + dt a', r = r0 + dt (v0 + v) / 2, from the start-of-step state (r0, v0)
/// and the acceleration a' at the predicted state.
pub fn correct_motion<const D: usize>(
    pos: &mut [Vector<D>],
    vel: &mut [Vector<D>],
    pos0: &[Vector<D>],
    vel0: &[Vector<D>],
    acc: &[Vector<D>],
    dt: f64,
) {
    pos.par_iter_mut()
        .zip(vel.par_iter_mut())
        .zip(pos0.par_iter().zip(vel0))
        .zip(acc)
        .for_each(|(((x, v), (x0, v0)), a)| {
            let v_new = v0 + a * dt;
            *x = x0 + (v0 + v_new) * (0.5 * dt);
            *v = v_new;
        });
}

/// Corrector for density: rho = rho0 (2 - e) / (2 + e), e = -(drho' / rho') dt, with rho' the
/// predicted density and drho' its rate.
pub fn correct_density(rho: &mut [f64], rho0: &[f64], drho: &[f64], dt: f64) {
    rho.par_iter_mut()
        .zip(rho0)
        .zip(drho)
        .for_each(|((r, &r0), &d)| {
            let e = -(d / *r) * dt;
            *r = r0 * (2.0 - e) / (2.0 + e);
        });
}

/// Which of the Verlet scheme's two updates a step takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VerletKind {
    /// f^{n+1} = f^{n-1} + 2 dt f'^n: second order, the two interleaved sequences drift apart.
    Leapfrog,
    /// f^{n+1} = f^n + dt f'^n: first order, re-couples the sequences (every N steps).
    Euler,
}

impl VerletKind {
    /// The value the step starts from (f^{n-1} or f^n) and the step's multiple of dt.
    fn base<T: Copy>(self, now: T, previous: T) -> (T, f64) {
        match self {
            Self::Leapfrog => (previous, 2.0),
            Self::Euler => (now, 1.0),
        }
    }
}

/// Verlet motion: r^{n+1} = r^n + dt v^n + dt^2/2 a^n; v^{n+1} from [`VerletKind`];
/// `vel_prev` becomes v^n.
pub fn verlet_motion<const D: usize>(
    pos: &mut [Vector<D>],
    vel: &mut [Vector<D>],
    vel_prev: &mut [Vector<D>],
    acc: &[Vector<D>],
    dt: f64,
    kind: VerletKind,
) {
    pos.par_iter_mut()
        .zip(vel.par_iter_mut())
        .zip(vel_prev.par_iter_mut())
        .zip(acc)
        .for_each(|(((x, v), v_prev), a)| {
            *x += *v * dt + a * (0.5 * dt * dt);
            let (base, k) = kind.base(*v, *v_prev);
            *v_prev = *v;
            *v = base + a * (k * dt);
        });
}

/// Verlet density: rho^{n+1} from [`VerletKind`]; `rho_prev` becomes rho^n.
pub fn verlet_density(
    rho: &mut [f64],
    rho_prev: &mut [f64],
    drho: &[f64],
    dt: f64,
    kind: VerletKind,
) {
    rho.par_iter_mut()
        .zip(rho_prev.par_iter_mut())
        .zip(drho)
        .for_each(|((r, r_prev), &d)| {
            let (base, k) = kind.base(*r, *r_prev);
            *r_prev = *r;
            *r = base + k * dt * d;
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    /// The scheme on a harmonic oscillator a = -x: second order, and energy bounded.
    fn oscillate(dt: f64, t_end: f64) -> (f64, f64) {
        let (mut x, mut v) = (vec![Vector1::new(1.0)], vec![Vector1::new(0.0)]);
        let steps = (t_end / dt).round() as usize;
        let mut worst_energy: f64 = 0.0;
        for _ in 0..steps {
            let (x0, v0) = (x.clone(), v.clone());
            let a: Vec<_> = x.iter().map(|p| -p).collect();
            predict_motion(&mut x, &mut v, &a, dt);
            let a: Vec<_> = x.iter().map(|p| -p).collect();
            correct_motion(&mut x, &mut v, &x0, &v0, &a, dt);
            let energy = 0.5 * (x[0][0].powi(2) + v[0][0].powi(2));
            worst_energy = worst_energy.max((energy - 0.5).abs());
        }
        ((x[0][0] - t_end.cos()).abs(), worst_energy)
    }

    #[test]
    fn verlet_is_second_order_with_bounded_energy() {
        let (coarse, energy) = oscillate(0.01, 10.0);
        let (fine, _) = oscillate(0.005, 10.0);
        let order = (coarse / fine).log2();
        assert!((order - 2.0).abs() < 0.1, "observed order {order}");
        assert!(energy < 1e-4, "energy drift {energy}");
    }

    /// The Verlet scheme on a = -x, starting with a first-order step and re-coupling every
    /// `every` steps: (error at t_end, worst energy error).
    fn leapfrog(dt: f64, t_end: f64, every: usize) -> (f64, f64) {
        let (mut x, mut v) = (vec![Vector1::new(1.0)], vec![Vector1::new(0.0)]);
        let mut v_prev = v.clone();
        let steps = (t_end / dt).round() as usize;
        let mut worst_energy: f64 = 0.0;
        for n in 0..steps {
            let a: Vec<_> = x.iter().map(|p| -p).collect();
            let kind = if n % every == 0 {
                VerletKind::Euler
            } else {
                VerletKind::Leapfrog
            };
            verlet_motion(&mut x, &mut v, &mut v_prev, &a, dt, kind);
            let energy = 0.5 * (x[0][0].powi(2) + v[0][0].powi(2));
            worst_energy = worst_energy.max((energy - 0.5).abs());
        }
        ((x[0][0] - t_end.cos()).abs(), worst_energy)
    }

    #[test]
    fn verlet_without_euler_steps_is_second_order() {
        let (coarse, energy) = leapfrog(0.01, 10.0, usize::MAX);
        let (fine, _) = leapfrog(0.005, 10.0, usize::MAX);
        let order = (coarse / fine).log2();
        assert!((order - 2.0).abs() < 0.1, "observed order {order}");
        assert!(energy < 2e-6, "energy error {energy}");
    }

    #[test]
    fn verlet_with_euler_steps_every_40_stays_accurate() {
        // Each first-order step errs by O(dt^2); one every 40 steps keeps the error within
        // twice the leapfrog's alone (9e-5 here), where first-order steps throughout give 2e-2.
        let (error, energy) = leapfrog(0.01, 10.0, 40);
        let (alone, _) = leapfrog(0.01, 10.0, usize::MAX);
        assert!(error < 2.0 * alone, "error {error}, leapfrog alone {alone}");
        assert!(energy < 1e-4, "energy error {energy}");
    }

    #[test]
    fn verlet_density_takes_the_leapfrog_and_the_euler_update() {
        let (mut rho, mut prev) = (vec![1000.0], vec![999.0]);
        verlet_density(&mut rho, &mut prev, &[10.0], 0.1, VerletKind::Leapfrog);
        assert_eq!((rho[0], prev[0]), (999.0 + 2.0, 1000.0));
        verlet_density(&mut rho, &mut prev, &[10.0], 0.1, VerletKind::Euler);
        assert_eq!((rho[0], prev[0]), (1001.0 + 1.0, 1001.0));
    }

    #[test]
    fn density_corrector_integrates_exponential_decay_to_second_order() {
        // d rho / dt = -k rho has rho = exp(-k t); one step of the scheme.
        let k = 3.0;
        let error = |dt: f64| {
            let mut rho = vec![1.0];
            let rho0 = rho.clone();
            predict_density(&mut rho, &[-k], dt);
            let d = [-k * rho[0]];
            correct_density(&mut rho, &rho0, &d, dt);
            (rho[0] - (-k * dt).exp()).abs()
        };
        let order = (error(0.01) / error(0.005)).log2();
        assert!(
            order > 2.8,
            "local error order {order} (3 expected for a second-order scheme)"
        );
    }
}
