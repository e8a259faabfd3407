//! Adami, Hu & Adams 2012 dummy particles: wall pressure extrapolated from the fluid with the
//! hydrostatic correction, and a no-slip velocity for the viscous terms.

use crate::particles::Vector;

/// Sums over the fluid neighbours f of a wall particle w.
#[derive(Clone, Copy, Debug)]
pub struct Sums<const D: usize> {
    /// sum_f W_wf.
    pub w: f64,
    /// sum_f p_f W_wf.
    pub pw: f64,
    /// sum_f rho_f r_wf W_wf, r_wf = r_w - r_f.
    pub rho_r_w: Vector<D>,
    /// sum_f v_f W_wf.
    pub vw: Vector<D>,
}

impl<const D: usize> Default for Sums<D> {
    fn default() -> Self {
        Self {
            w: 0.0,
            pw: 0.0,
            rho_r_w: Vector::zeros(),
            vw: Vector::zeros(),
        }
    }
}

impl<const D: usize> Sums<D> {
    /// Adds fluid particle f at r_wf with weight W_wf.
    #[inline]
    pub fn add(&mut self, w: f64, p_f: f64, rho_f: f64, r_wf: &Vector<D>, v_f: &Vector<D>) {
        self.w += w;
        self.pw += p_f * w;
        self.rho_r_w += r_wf * (rho_f * w);
        self.vw += v_f * w;
    }

    /// p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf and the no-slip
    /// v_w = 2 u_w - sum_f v_f W_wf / sum_f W_wf, for a wall at rest (a_w = u_w = 0); `None`
    /// when no fluid is near (the wall keeps p = 0, rho = rho0).
    ///
    /// p_w is clamped at 0: a wall pushes and never pulls. Unclamped, the film a dam break
    /// leaves on the wall it ran from, in tension, is drawn into that wall (2 mm past the face
    /// at dp = 0.01 m in the coarse Lobovsky case).
    pub fn extrapolate(&self, gravity: &Vector<D>) -> Option<(f64, Vector<D>)> {
        (self.w > 0.0).then(|| {
            (
                ((self.pw + gravity.dot(&self.rho_r_w)) / self.w).max(0.0),
                -self.vw / self.w,
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn extrapolation_continues_a_hydrostatic_field_into_the_floor() {
        // Fluid above a floor at y = 0 with p = rho g (H - y); the wall particle at y = -dp/2
        // must read the same linear law.
        let (rho, g, depth) = (1000.0, 9.81, 0.5);
        let gravity = Vector2::new(0.0, -g);
        let wall = Vector2::new(0.0, -0.005);
        let mut sums = Sums::default();
        for (x, y, w) in [(0.0, 0.005, 1.0), (0.01, 0.005, 0.5), (0.0, 0.015, 0.3)] {
            let f = Vector2::new(x, y);
            sums.add(
                w,
                rho * g * (depth - y),
                rho,
                &(wall - f),
                &Vector2::new(0.2, 0.0),
            );
        }
        let (p, v) = sums.extrapolate(&gravity).expect("fluid is near");
        assert!((p - rho * g * (depth + 0.005)).abs() < 1e-9, "p_w = {p}");
        assert!((v - Vector2::new(-0.2, 0.0)).norm() < 1e-12);
        assert!(Sums::<2>::default().extrapolate(&gravity).is_none());
    }
}
