//! Prescribed rigid motion of walls (`[[motion]]`): a translation, one law per axis, and a
//! rotation by an angle law about an axis through a point. A wall particle that starts at x0
//! is at
//!
//! x(t) = c + R(theta(t) - theta(0)) (x0 - c) + d(t) - d(0),
//!
//! so the walls start where the tank puts them, with velocity and acceleration
//!
//! u = d' + omega x r,   a = d'' + alpha x r + omega x (omega x r),
//!
//! r = x - d + d(0) - c, omega = theta' n and alpha = theta'' n for the unit axis n. Before
//! t = 0 (while a case settles) the walls hold their start, at rest.

pub mod law;
pub mod spline;

pub use law::{Kinematics, Law};
pub use spline::CubicSpline;

use crate::particles::{Particles, Vector};
use nalgebra::{Rotation3, Unit, Vector3};

/// A rotation by `angle` about the axis `axis` through the point `about`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rotation<const D: usize> {
    /// The fixed point c [m].
    pub about: Vector<D>,
    /// The unit axis n (the z axis in 2D).
    pub axis: Unit<Vector3<f64>>,
    /// The angle law theta(t) [rad], counter-clockwise about n.
    pub angle: Law,
}

/// A rigid motion of a group of walls.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion<const D: usize> {
    /// Per axis, the law of the translation d(t) along it, if it moves.
    pub translation: [Option<Law>; D],
    /// The rotation, if any.
    pub rotation: Option<Rotation<D>>,
}

/// The wall particles one motion moves, and where each started.
#[derive(Clone, Debug, PartialEq)]
pub struct MovingWalls<const D: usize> {
    /// The motion.
    pub motion: Motion<D>,
    /// The particles, by their place among the walls (index - n_fluid), which fluid
    /// leaving through an open face does not change.
    pub walls: Vec<usize>,
    /// Their start positions.
    pub start: Vec<Vector<D>>,
}

impl<const D: usize> MovingWalls<D> {
    /// The walls of `particles` (indices into `pt`) under `motion`, starting where they are.
    pub fn new(motion: Motion<D>, particles: Vec<usize>, pt: &Particles<D>) -> Self {
        let start = particles.iter().map(|&i| pt.pos[i]).collect();
        let walls = particles.iter().map(|&i| i - pt.n_fluid).collect();
        Self {
            motion,
            walls,
            start,
        }
    }

    /// Puts the walls where the motion has them at time `t`, with their velocity and
    /// acceleration; positions wrapped into one period of each periodic axis.
    pub fn apply(&self, pt: &mut Particles<D>, t: f64) {
        let (nf, space) = (pt.n_fluid, pt.space);
        let frame = self.motion.frame(t);
        for (&w, x0) in self.walls.iter().zip(&self.start) {
            let placed = frame.place(x0);
            pt.pos[nf + w] = space.wrap(&placed.pos);
            pt.wall_vel[w] = placed.vel;
            pt.wall_acc[w] = placed.acc;
        }
    }
}

/// Where a wall particle is, how fast it moves and accelerates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed<const D: usize> {
    /// Position [m].
    pub pos: Vector<D>,
    /// Velocity u_w [m/s].
    pub vel: Vector<D>,
    /// Acceleration a_w [m/s^2].
    pub acc: Vector<D>,
}

fn to3<const D: usize>(x: &Vector<D>) -> Vector3<f64> {
    Vector3::from_fn(|a, _| if a < D { x[a] } else { 0.0 })
}

fn from3<const D: usize>(x: &Vector3<f64>) -> Vector<D> {
    Vector::from_fn(|a, _| x[a])
}

/// The state of a whole motion at one time: d(t) - d(0), d', d'' and, for a rotation, the
/// rotation since the start with theta' and theta''.
pub struct Frame<'a, const D: usize> {
    rotation: Option<&'a Rotation<D>>,
    shift: Vector<D>,
    vel: Vector<D>,
    acc: Vector<D>,
    turn: Option<(Rotation3<f64>, Kinematics)>,
}

impl<const D: usize> Frame<'_, D> {
    /// The particle that started at `x0`.
    pub fn place(&self, x0: &Vector<D>) -> Placed<D> {
        let mut placed = Placed {
            pos: x0 + self.shift,
            vel: self.vel,
            acc: self.acc,
        };
        if let (Some(rot), Some((turn, k))) = (self.rotation, &self.turn) {
            let r = turn * to3(&(x0 - rot.about));
            let n = rot.axis.into_inner();
            let (omega, alpha) = (n * k.rate, n * k.accel);
            placed.pos = rot.about + from3::<D>(&r) + self.shift;
            placed.vel += from3::<D>(&omega.cross(&r));
            placed.acc += from3::<D>(&(alpha.cross(&r) + omega.cross(&omega.cross(&r))));
        }
        placed
    }

    /// Where a point `x` sat at the start in the frame that moves with the walls: the inverse
    /// of [`Frame::place`]'s position.
    pub fn to_start(&self, x: &Vector<D>) -> Vector<D> {
        let moved_back = x - self.shift;
        match (self.rotation, &self.turn) {
            (Some(rot), Some((turn, _))) => {
                rot.about + from3::<D>(&(turn.inverse() * to3(&(moved_back - rot.about))))
            }
            _ => moved_back,
        }
    }
}

impl<const D: usize> Motion<D> {
    /// The motion's state at time `t`.
    pub fn frame(&self, t: f64) -> Frame<'_, D> {
        let mut frame = Frame {
            rotation: self.rotation.as_ref(),
            shift: Vector::zeros(),
            vel: Vector::zeros(),
            acc: Vector::zeros(),
            turn: None,
        };
        if t < 0.0 {
            return frame;
        }
        for (axis, law) in self.translation.iter().enumerate() {
            if let Some(law) = law {
                let k = law.at(t);
                frame.shift[axis] = k.value - law.at(0.0).value;
                frame.vel[axis] = k.rate;
                frame.acc[axis] = k.accel;
            }
        }
        if let Some(rot) = &self.rotation {
            let k = rot.angle.at(t);
            let theta = k.value - rot.angle.at(0.0).value;
            frame.turn = Some((Rotation3::from_axis_angle(&rot.axis, theta), k));
        }
        frame
    }

    /// The particle that started at `x0`, at time `t`.
    pub fn place(&self, x0: &Vector<D>, t: f64) -> Placed<D> {
        self.frame(t).place(x0)
    }

    /// Where a point `x` at time `t` sat at the start in the frame that moves with the walls.
    pub fn to_start(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        self.frame(t).to_start(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn sinusoid(amplitude: f64, period: f64) -> Law {
        Law::Sinusoid {
            amplitude,
            period,
            phase: 0.0,
        }
    }

    /// Velocity and acceleration are the time derivatives of the position (central
    /// differences), for a translation, a rotation and both at once, in 2D and 3D.
    #[test]
    fn velocity_and_acceleration_are_derivatives_of_the_position() {
        let rot2 = Rotation {
            about: Vector2::new(0.3, 0.1),
            axis: Vector3::z_axis(),
            angle: sinusoid(0.2, 1.3),
        };
        let both = Motion::<2> {
            translation: [
                Some(sinusoid(0.02, 1.0)),
                Some(Law::Polynomial(vec![0.1, 0.5, -0.3])),
            ],
            rotation: Some(rot2),
        };
        let rot3 = Motion::<3> {
            translation: [None, None, Some(sinusoid(0.05, 0.7))],
            rotation: Some(Rotation {
                about: Vector::<3>::new(0.5, 0.2, 0.0),
                axis: Unit::new_normalize(Vector3::new(1.0, 2.0, 0.5)),
                angle: Law::Polynomial(vec![0.0, 0.4, 0.2]),
            }),
        };
        let e = 1e-5;
        for t in [0.2, 0.9, 2.4] {
            let x0 = Vector2::new(0.0, 0.45);
            let (p, m, c) = (
                both.place(&x0, t + e),
                both.place(&x0, t - e),
                both.place(&x0, t),
            );
            assert!(((p.pos - m.pos) / (2.0 * e) - c.vel).norm() < 1e-8, "t={t}");
            assert!(((p.vel - m.vel) / (2.0 * e) - c.acc).norm() < 1e-6, "t={t}");
            assert!((both.to_start(&c.pos, t) - x0).norm() < 1e-14);
            let y0 = Vector::<3>::new(1.0, 0.0, 0.3);
            let (p, m, c) = (
                rot3.place(&y0, t + e),
                rot3.place(&y0, t - e),
                rot3.place(&y0, t),
            );
            assert!(((p.pos - m.pos) / (2.0 * e) - c.vel).norm() < 1e-8, "t={t}");
            assert!(((p.vel - m.vel) / (2.0 * e) - c.acc).norm() < 1e-6, "t={t}");
            assert!((rot3.to_start(&c.pos, t) - y0).norm() < 1e-14);
            // A rotation keeps the distance to its axis's point in the plane normal to it.
            let n = Vector3::new(1.0, 2.0, 0.5).normalize();
            let off = |x: &Vector<3>| {
                let r = to3(&(x - Vector::<3>::new(0.5, 0.2, 0.0)));
                (r - n * n.dot(&r)).norm()
            };
            let lifted = c.pos
                - Vector::<3>::new(
                    0.0,
                    0.0,
                    0.05 * (2.0 * std::f64::consts::PI * t / 0.7).sin(),
                );
            assert!((off(&lifted) - off(&y0)).abs() < 1e-14);
        }
    }

    /// A piston follows x_p = (S / 2) sin(2 pi t / T) exactly; before t = 0 it holds still,
    /// and a law that does not start at zero moves the walls by its change only.
    #[test]
    fn a_piston_follows_its_stroke_from_where_the_tank_put_it() {
        let piston = Motion::<2> {
            translation: [Some(sinusoid(0.02, 1.0)), None],
            rotation: None,
        };
        let x0 = Vector2::new(-0.005, 0.1);
        for t in [0.0, 0.1, 0.25, 0.6] {
            let placed = piston.place(&x0, t);
            let stroke = 0.02 * (2.0 * std::f64::consts::PI * t).sin();
            assert_eq!(placed.pos, x0 + Vector2::new(stroke, 0.0));
        }
        let start = piston.place(&x0, 0.0);
        assert_eq!(
            start.vel,
            Vector2::new(0.02 * 2.0 * std::f64::consts::PI, 0.0)
        );
        let early = piston.place(&x0, -0.5);
        assert_eq!(
            (early.pos, early.vel, early.acc),
            (x0, Vector2::zeros(), Vector2::zeros())
        );
        let offset = Motion::<2> {
            translation: [Some(Law::Polynomial(vec![3.0, 1.0])), None],
            rotation: None,
        };
        let placed = offset.place(&x0, 0.5);
        assert!((placed.pos - (x0 + Vector2::new(0.5, 0.0))).norm() < 1e-15);
        assert_eq!(placed.vel, Vector2::new(1.0, 0.0));
    }
}
