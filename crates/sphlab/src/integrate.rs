//! Symplectic position-Verlet time stepping with an adaptive step (METHOD.md section 5), as in
//! DualSPHysics: predictor to t + dt/2, a force evaluation there, corrector to t + dt.

use crate::particles::Vector;
use rayon::prelude::*;

/// dt = CFL min(dt_f, dt_cv), dt_f = min_i sqrt(h / |a_i|), dt_cv = min_i h / (c0 + mu_max_i);
/// returns dt and the fluid particle that limits it.
pub fn time_step<const D: usize>(
    cfl: f64,
    h: f64,
    c0: f64,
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
    (cfl * dt, i)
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
