//! Solids inside the tank (`[[solid]]`): named shapes whose surface layer, to the kernel's
//! support, is wall particles on the tank's lattice (docs/method.md section 4). A solid answers
//! one question, how deep a point lies inside it (negative outside), which sorts the lattice
//! into its wall particles, the fluid around it and the particles that went where they should
//! not. The geometry is parry's (shapes, poses, triangle meshes, point projection); the
//! conversion from sphlab's coordinates to glam's happens here and nowhere else.

use parry2d_f64::math::{Pose as Pose2, Vector as Vec2};
use parry2d_f64::query::PointQuery as PointQuery2;
use parry2d_f64::shape::{Polyline, SharedShape as Shape2};
use parry3d_f64::math::{Pose as Pose3, Vector as Vec3};
use parry3d_f64::shape::{SharedShape as Shape3, TriMesh};

/// A named solid.
#[derive(Clone)]
pub struct Solid {
    /// Its name, which force and moment probes use.
    pub name: String,
    form: Form,
}

/// A solid's geometry, in the dimension of its case.
#[derive(Clone)]
enum Form {
    /// A 2D shape parry projects onto: a box or a circle.
    Plane { shape: Shape2, pose: Pose2 },
    /// A simple polygon (concave or not): its vertices for inside and its closed outline for
    /// the distance.
    Polygon {
        vertices: Vec<Vec2>,
        outline: Polyline,
    },
    /// A 3D shape parry projects onto: a box, a sphere, a cylinder or a closed triangle mesh
    /// (inside from its pseudo-normals).
    Space { shape: Shape3, pose: Pose3 },
}

impl std::fmt::Debug for Solid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (lo, hi) = self.bounds();
        f.debug_struct("Solid")
            .field("name", &self.name)
            .field("bounds", &(lo, hi))
            .finish()
    }
}

/// A rotation by `angle` [rad] about the point `about`, counter-clockwise in 2D and about the
/// unit `axis` (right-handed) in 3D.
#[derive(Clone, Debug, PartialEq)]
pub struct Turn {
    /// The point it turns about [m].
    pub about: Vec<f64>,
    /// The angle [rad].
    pub angle: f64,
    /// The axis (3D), a unit vector.
    pub axis: Option<[f64; 3]>,
}

impl Turn {
    fn pose2(&self) -> Pose2 {
        let a = Vec2::new(self.about[0], self.about[1]);
        Pose2::from_translation(a) * Pose2::rotation(self.angle) * Pose2::from_translation(-a)
    }

    fn pose3(&self) -> Pose3 {
        let a = Vec3::new(self.about[0], self.about[1], self.about[2]);
        let axis = Vec3::from(self.axis.unwrap_or([0.0, 0.0, 1.0]));
        Pose3::from_translation(a)
            * Pose3::rotation(axis * self.angle)
            * Pose3::from_translation(-a)
    }
}

impl Solid {
    /// A box from `min` to `max` (2D or 3D), turned by `turn`.
    pub fn cuboid(name: &str, min: &[f64], max: &[f64], turn: Option<&Turn>) -> Self {
        let half: Vec<f64> = (0..min.len()).map(|a| 0.5 * (max[a] - min[a])).collect();
        let centre: Vec<f64> = (0..min.len()).map(|a| 0.5 * (max[a] + min[a])).collect();
        let form = if min.len() == 2 {
            Form::Plane {
                shape: Shape2::cuboid(half[0], half[1]),
                pose: place2(&centre, turn),
            }
        } else {
            Form::Space {
                shape: Shape3::cuboid(half[0], half[1], half[2]),
                pose: place3(&centre, turn),
            }
        };
        Self::named(name, form)
    }

    /// A circle (2D) or a sphere (3D) of `radius` about `centre`.
    pub fn ball(name: &str, centre: &[f64], radius: f64) -> Self {
        let form = if centre.len() == 2 {
            Form::Plane {
                shape: Shape2::ball(radius),
                pose: place2(centre, None),
            }
        } else {
            Form::Space {
                shape: Shape3::ball(radius),
                pose: place3(centre, None),
            }
        };
        Self::named(name, form)
    }

    /// A cylinder of `radius` (3D) whose axis runs from `from` to `to`, flat at both ends.
    pub fn cylinder(name: &str, from: &[f64], to: &[f64], radius: f64) -> Self {
        let (a, b) = (Vec3::from_slice(from), Vec3::from_slice(to));
        let rotation = parry3d_f64::math::Rotation::from_rotation_arc(Vec3::Y, (b - a).normalize());
        Self::named(
            name,
            Form::Space {
                shape: Shape3::cylinder(0.5 * (b - a).length(), radius),
                pose: Pose3::from_parts(0.5 * (a + b), rotation),
            },
        )
    }

    /// The simple polygon (2D) with these vertices in order, either way round, turned by
    /// `turn`.
    pub fn polygon(name: &str, points: &[[f64; 2]], turn: Option<&Turn>) -> Self {
        let pose = turn.map_or(Pose2::IDENTITY, Turn::pose2);
        let vertices: Vec<Vec2> = points
            .iter()
            .map(|p| pose.transform_point(Vec2::new(p[0], p[1])))
            .collect();
        let n = vertices.len() as u32;
        let edges = (0..n).map(|k| [k, (k + 1) % n]).collect();
        let outline = Polyline::new(vertices.clone(), Some(edges));
        Self::named(name, Form::Polygon { vertices, outline })
    }

    /// The closed, outward-oriented triangle mesh (3D) with these vertices and triangles,
    /// turned by `turn`, then moved by `shift`.
    pub fn mesh(
        name: &str,
        vertices: &[[f64; 3]],
        triangles: &[[u32; 3]],
        turn: Option<&Turn>,
        shift: &[f64],
    ) -> Result<Self, String> {
        let pose = Pose3::from_translation(Vec3::from_slice(shift))
            * turn.map_or(Pose3::IDENTITY, Turn::pose3);
        let vertices = vertices
            .iter()
            .map(|v| pose.transform_point(Vec3::from(*v)))
            .collect();
        let flags = parry3d_f64::shape::TriMeshFlags::ORIENTED;
        let mesh = TriMesh::with_flags(vertices, triangles.to_vec(), flags)
            .map_err(|e| format!("parry refuses the mesh: {e}"))?;
        Ok(Self::named(
            name,
            Form::Space {
                shape: Shape3::new(mesh),
                pose: Pose3::IDENTITY,
            },
        ))
    }

    fn named(name: &str, form: Form) -> Self {
        Self {
            name: name.to_string(),
            form,
        }
    }

    /// How deep `x` lies inside the solid [m]: the distance to its surface, positive inside
    /// and negative outside.
    pub fn depth(&self, x: &[f64]) -> f64 {
        match &self.form {
            Form::Plane { shape, pose } => {
                -shape.distance_to_point(pose, Vec2::new(x[0], x[1]), false)
            }
            Form::Polygon { vertices, outline } => {
                let p = Vec2::new(x[0], x[1]);
                let distance = outline.distance_to_point(&Pose2::IDENTITY, p, false);
                if parry2d_f64::utils::point_in_poly2d(p, vertices) {
                    distance
                } else {
                    -distance
                }
            }
            Form::Space { shape, pose } => {
                -shape.distance_to_point(pose, Vec3::new(x[0], x[1], x[2]), false)
            }
        }
    }

    /// The corners of the box that holds it [m].
    pub fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        match &self.form {
            Form::Plane { shape, pose } => {
                let b = shape.compute_aabb(pose);
                (b.mins.to_array().to_vec(), b.maxs.to_array().to_vec())
            }
            Form::Polygon { vertices, .. } => {
                let fold = |f: fn(f64, f64) -> f64, init: f64| {
                    (0..2)
                        .map(|a| vertices.iter().map(|v| v[a]).fold(init, f))
                        .collect::<Vec<f64>>()
                };
                (
                    fold(f64::min, f64::INFINITY),
                    fold(f64::max, f64::NEG_INFINITY),
                )
            }
            Form::Space { shape, pose } => {
                let b = shape.compute_aabb(pose);
                (b.mins.to_array().to_vec(), b.maxs.to_array().to_vec())
            }
        }
    }

    /// Whether it is a box whose faces lie along the axes (unturned or turned by quarter turns):
    /// a cuboid whose bounding box is itself.
    pub fn is_aligned_box(&self) -> bool {
        let (lo, hi) = self.bounds();
        let bounding: f64 = (0..lo.len()).map(|a| hi[a] - lo[a]).product();
        let volume = match &self.form {
            Form::Plane { shape, .. } => shape
                .as_cuboid()
                .map(|c| 4.0 * c.half_extents.x * c.half_extents.y),
            Form::Space { shape, .. } => shape
                .as_cuboid()
                .map(|c| 8.0 * c.half_extents.x * c.half_extents.y * c.half_extents.z),
            Form::Polygon { .. } => None,
        };
        volume.is_some_and(|v| (bounding - v).abs() <= 1e-9 * v)
    }

    /// Its wall sites on the lattice whose per-axis coordinates are `spacing[a] (k + 1/2)`,
    /// k = 0 .. `cells[a]`: every site inside it (the surface included) less than `thickness`
    /// deep, first axis fastest.
    pub fn wall_sites(&self, spacing: &[f64], cells: &[usize], thickness: f64) -> Vec<Vec<f64>> {
        let (lo, hi) = self.bounds();
        let axes: Vec<Vec<f64>> = (0..spacing.len())
            .map(|a| {
                let first = ((lo[a] / spacing[a] - 0.5).ceil().max(0.0)) as usize;
                let last = ((hi[a] / spacing[a] - 0.5).floor() as i64).min(cells[a] as i64 - 1);
                (first as i64..=last)
                    .map(|k| spacing[a] * (k as f64 + 0.5))
                    .collect()
            })
            .collect();
        lattice(axes)
            .filter(|x| {
                let d = self.depth(x);
                d >= 0.0 && d < thickness
            })
            .collect()
    }
}

/// Every point whose coordinates are one of `axes[a]` on each axis a, the first axis fastest.
pub fn lattice(axes: Vec<Vec<f64>>) -> impl Iterator<Item = Vec<f64>> {
    let total: usize = axes.iter().map(Vec::len).product();
    (0..total).map(move |mut flat| {
        axes.iter()
            .map(|coords| {
                let k = flat % coords.len();
                flat /= coords.len();
                coords[k]
            })
            .collect()
    })
}

fn place2(centre: &[f64], turn: Option<&Turn>) -> Pose2 {
    let at = Pose2::from_translation(Vec2::new(centre[0], centre[1]));
    turn.map_or(at, |t| t.pose2() * at)
}

fn place3(centre: &[f64], turn: Option<&Turn>) -> Pose3 {
    let at = Pose3::from_translation(Vec3::new(centre[0], centre[1], centre[2]));
    turn.map_or(at, |t| t.pose3() * at)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Depth is the signed distance to the surface, for each kind, against its geometry.
    #[test]
    fn depth_is_the_signed_distance_to_the_surface() {
        let b = Solid::cuboid("b", &[0.0, 0.0], &[2.0, 1.0], None);
        assert!((b.depth(&[1.0, 0.25]) - 0.25).abs() < 1e-12);
        assert!((b.depth(&[3.0, 0.5]) + 1.0).abs() < 1e-12);
        let c = Solid::ball("c", &[1.0, 1.0], 0.5);
        assert!((c.depth(&[1.0, 1.2]) - 0.3).abs() < 1e-12);
        assert!((c.depth(&[2.0, 1.0]) + 0.5).abs() < 1e-12);
        // A concave L: the notch's corner is outside.
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let poly = Solid::polygon("l", &l, None);
        assert!((poly.depth(&[0.5, 1.5]) - 0.5).abs() < 1e-12);
        assert!((poly.depth(&[1.5, 1.5]) + 0.5).abs() < 1e-12);
        let s = Solid::ball("s", &[0.0, 0.0, 0.0], 1.0);
        assert!((s.depth(&[0.0, 0.6, 0.0]) - 0.4).abs() < 1e-12);
        let cyl = Solid::cylinder("y", &[0.0, 0.0, 0.0], &[2.0, 0.0, 0.0], 0.5);
        assert!((cyl.depth(&[1.0, 0.0, 0.3]) - 0.2).abs() < 1e-12);
        assert!((cyl.depth(&[2.5, 0.0, 0.0]) + 0.5).abs() < 1e-12);
        assert!((cyl.depth(&[1.9, 0.0, 0.0]) - 0.1).abs() < 1e-12);
    }

    /// A turn about a point moves a box's corners as the rotation does.
    #[test]
    fn a_turned_box_has_its_corners_turned() {
        let turn = Turn {
            about: vec![0.0, 0.0],
            angle: 0.5 * PI,
            axis: None,
        };
        let b = Solid::cuboid("b", &[1.0, 0.0], &[3.0, 1.0], Some(&turn));
        // (2, 0.5) goes to (-0.5, 2); the box now spans x in [-1, 0] and y in [1, 3].
        assert!((b.depth(&[-0.5, 2.0]) - 0.5).abs() < 1e-12);
        let (lo, hi) = b.bounds();
        for (v, e) in lo.iter().chain(&hi).zip([-1.0, 1.0, 0.0, 3.0]) {
            assert!((v - e).abs() < 1e-12, "{lo:?} {hi:?}");
        }
        let p = Solid::polygon(
            "p",
            &[[1.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 1.0]],
            Some(&turn),
        );
        assert!((p.depth(&[-0.5, 2.0]) - 0.5).abs() < 1e-12);
    }

    /// Where a shape's centre sits on the lattice: eight offsets within a cell, a quasi-random
    /// (Halton) sequence.
    fn offsets(dim: usize) -> Vec<Vec<f64>> {
        let halton = |mut k: usize, base: usize| {
            let (mut f, mut r) = (1.0, 0.0);
            while k > 0 {
                f /= base as f64;
                r += f * (k % base) as f64;
                k /= base;
            }
            r
        };
        (1..=8)
            .map(|k| [2, 3, 5][..dim].iter().map(|&b| halton(k, b)).collect())
            .collect()
    }

    /// The mean over the centre's place in the cell of the wall sites' count times dp^D.
    fn mean_layer(make: impl Fn(&[f64]) -> Solid, dim: usize, dp: f64, cells: usize) -> f64 {
        let shifts = offsets(dim);
        let total: usize = shifts
            .iter()
            .map(|shift| {
                let s = make(&shift.iter().map(|o| o * dp).collect::<Vec<_>>());
                let sites = s.wall_sites(&vec![dp; dim], &vec![cells; dim], 3.0 * dp);
                assert!(sites.iter().all(|x| (0.0..3.0 * dp).contains(&s.depth(x))));
                sites.len()
            })
            .sum();
        total as f64 * dp.powi(dim as i32) / shifts.len() as f64
    }

    /// The wall layer of a circle of radius R, 3 layers at spacing dp deep, fills the annulus
    /// between R and R - 3 dp: the mean of its sites' area over the centre's place in the cell
    /// is the annulus's within 1 % (one placement alone is off by up to 3 % at R = 15 dp,
    /// the lattice's count of a curved boundary).
    #[test]
    fn a_circles_wall_layer_fills_its_annulus() {
        let dp = 0.01;
        let area = mean_layer(
            |o| Solid::ball("c", &[0.5 + o[0], 0.5 + o[1]], 0.15),
            2,
            dp,
            100,
        );
        let annulus = PI * (0.15f64.powi(2) - 0.12f64.powi(2));
        assert!(
            (area / annulus - 1.0).abs() < 0.01,
            "{area} against {annulus}"
        );
    }

    /// A sphere's shell and a capped cylinder's surface layer: the mean volume of their sites
    /// is the shell's within 1 %.
    #[test]
    fn a_spheres_and_a_cylinders_wall_layers_fill_their_shells() {
        let dp = 0.02;
        let centre = |o: &[f64]| [0.5 + o[0], 0.5 + o[1], 0.5 + o[2]];
        let shell = mean_layer(|o| Solid::ball("s", &centre(o), 0.3), 3, dp, 50);
        let exact = 4.0 / 3.0 * PI * (0.3f64.powi(3) - 0.24f64.powi(3));
        assert!(
            (shell / exact - 1.0).abs() < 0.01,
            "{shell} against {exact}"
        );
        let cylinder = |o: &[f64]| {
            let c = centre(o);
            Solid::cylinder(
                "y",
                &[c[0], c[1], c[2] - 0.3],
                &[c[0], c[1], c[2] + 0.3],
                0.25,
            )
        };
        let layer = mean_layer(cylinder, 3, dp, 50);
        let exact = PI * 0.25f64.powi(2) * 0.6 - PI * 0.19f64.powi(2) * 0.48;
        assert!(
            (layer / exact - 1.0).abs() < 0.01,
            "{layer} against {exact}"
        );
    }
}
