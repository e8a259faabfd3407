//! `[[solid]]`: named solids inside the tank, each checked to lie inside it, apart from the
//! others and thick enough to hold a wall particle, with its wall sites on the tank's lattice.

use super::check::Checker;
use super::{Block, CaseError, SolidFile, Source, Tank, TurnFile};
use crate::solid::{Solid, Turn};

/// A solid of a case and its wall particles' start positions.
#[derive(Clone, Debug)]
pub struct PlacedSolid {
    /// Its geometry and name.
    pub solid: Solid,
    /// Its wall sites: the tank's lattice sites inside it less than the wall layers deep.
    pub walls: Vec<Vec<f64>>,
    /// For a box whose faces lie along the axes, the solid its wall particles hold the fluid
    /// out of. None for other shapes, whose staircase of cells holds their surface on average.
    pub held: Option<Held>,
}

/// The solid the wall particles of a box along the axes hold the fluid out of: every point
/// within half a lattice spacing of the box their sites span. A site stands for its lattice
/// cell, which reaches half a spacing towards the fluid, so a face that lies between lattice
/// rows is held where its first row's cells end, up to half a spacing inside or outside it;
/// where two faces meet, the water wraps round the edge's row of sites, and the held solid is
/// rounded there to the same half spacing.
#[derive(Clone, Debug, PartialEq)]
pub struct Held {
    /// The corners of the box the wall sites span, [min, max].
    pub sites: [Vec<f64>; 2],
    /// Half the smallest lattice spacing [m].
    pub reach: f64,
}

impl Held {
    /// How deep `x` lies in the held solid [m] (negative outside), and the face, (axis, upper),
    /// it is nearest inside the sites' box or furthest beyond outside it.
    pub fn depth(&self, x: &[f64]) -> (f64, (usize, bool)) {
        let [lo, hi] = &self.sites;
        let mut nearest = (f64::INFINITY, (0, false));
        let mut beyond2 = 0.0;
        for a in 0..x.len() {
            for (d, upper) in [(x[a] - lo[a], false), (hi[a] - x[a], true)] {
                if d < nearest.0 {
                    nearest = (d, (a, upper));
                }
                if d < 0.0 {
                    beyond2 += d * d;
                }
            }
        }
        let depth = if nearest.0 >= 0.0 {
            self.reach + nearest.0
        } else {
            self.reach - f64::sqrt(beyond2)
        };
        (depth, nearest.1)
    }
}

/// How far outside every solid a fluid particle starts, in dp: half a spacing, as from a tank
/// face, less a margin for rounding.
const CLEARANCE: f64 = 0.5 * (1.0 - 1e-6);

impl PlacedSolid {
    /// Whether the lattice site `x` is clear of the solid: at least dp/2 outside it.
    pub fn clears(&self, x: &[f64], dp: f64) -> bool {
        self.solid.depth(x) <= -CLEARANCE * dp
    }
}

/// The place among `solids` of the one named `name`; refused at `key` when none is.
pub(super) fn named(
    solids: &[PlacedSolid],
    name: &str,
    key: &str,
    c: &Checker,
) -> Result<usize, CaseError> {
    if let Some(k) = solids.iter().position(|s| s.solid.name == name) {
        return Ok(k);
    }
    let names: Vec<&str> = solids.iter().map(|s| s.solid.name.as_str()).collect();
    Err(c.err(
        key,
        if names.is_empty() {
            format!("names solid `{name}`, but the case has no [[solid]]")
        } else {
            format!(
                "names solid `{name}`; the case's solids: {}",
                names.join(", ")
            )
        },
    ))
}

/// Whether some site of `block`'s lattice at spacing `dp` is clear of every solid.
pub(super) fn holds_fluid(block: &Block, solids: &[PlacedSolid], dp: f64) -> bool {
    block
        .sites(dp)
        .any(|x| solids.iter().all(|s| s.clears(&x, dp)))
}

/// The name of the `k`th of the `table` tables `files`, each named by `name`: refused when it
/// could not name a probe's target, or names one twice.
pub(super) fn name_of<'a, T>(
    files: &'a [T],
    k: usize,
    name: impl Fn(&'a T) -> &'a str,
    table: &str,
    c: &Checker,
) -> Result<&'a str, CaseError> {
    let this = name(&files[k]);
    if this.is_empty()
        || !this
            .chars()
            .all(|ch| ch.is_ascii_alphanumeric() || "_-.".contains(ch))
    {
        return Err(c.err(
            format!("{table}[{k}].name"),
            format!("`{this}` must be non-empty and use only letters, digits, `_`, `-`, `.`"),
        ));
    }
    if files[..k].iter().any(|f| name(f) == this) {
        return Err(c.err(
            format!("{table}[{k}].name"),
            format!("{table} name `{this}` is used twice"),
        ));
    }
    Ok(this)
}

/// Refuses the box `lo` to `hi` of `what` (at `key`) where it reaches outside the tank's inner
/// extent, beyond rounding.
pub(super) fn inside_tank(
    lo: &[f64],
    hi: &[f64],
    tank: &Tank,
    what: &str,
    key: &str,
    c: &Checker,
) -> Result<(), CaseError> {
    let tol = 1e-9 * tank.size.iter().fold(0.0, |a: f64, &b| a.max(b));
    match (0..lo.len()).find(|&a| lo[a] < -tol || hi[a] > tank.size[a] + tol) {
        Some(a) => Err(c.err(
            key,
            format!(
                "{what} is outside the domain: along axis {a} it spans {:.6} to {:.6} m, not within the tank's inner extent 0 to {} m",
                lo[a], hi[a], tank.size[a]
            ),
        )),
        None => Ok(()),
    }
}

/// Refuses the box `lo` to `hi` of `what` (at `key`) where a lattice of `spacing` per axis
/// (`dp`, or the tank's lattice near it) spans more sites over it than sphlab takes, before
/// any site is made.
pub(super) fn within_particle_cap(
    lo: &[f64],
    hi: &[f64],
    spacing: &[f64],
    dp: f64,
    what: &str,
    key: &str,
    c: &Checker,
) -> Result<(), CaseError> {
    let sites: f64 = (0..lo.len())
        .map(|a| ((hi[a] - lo[a]) / spacing[a]).floor() + 1.0)
        .product();
    if sites > super::MAX_FLUID_PARTICLES {
        return Err(c.err(
            key,
            format!(
                "{what} spans {sites:.3e} lattice sites at dp = {dp}; sphlab takes at most {:e}",
                super::MAX_FLUID_PARTICLES
            ),
        ));
    }
    Ok(())
}

/// The `[[solid]]` tables of a `dim`-dimensional case with `tank`, at spacing `dp`.
pub(super) fn solids(
    files: &[SolidFile],
    tank: &Tank,
    dim: usize,
    dp: f64,
    source: &Source,
    c: &Checker,
) -> Result<Vec<PlacedSolid>, CaseError> {
    let cells: Vec<usize> = (0..dim).map(|a| tank.cells(a, dp)).collect();
    let spacing: Vec<f64> = (0..dim).map(|a| tank.size[a] / cells[a] as f64).collect();
    let thickness = tank.layers as f64 * dp;
    let mut placed: Vec<PlacedSolid> = Vec::new();
    for (k, file) in files.iter().enumerate() {
        let key = |field: &str| format!("solid[{k}].{field}");
        let name = name_of(files, k, SolidFile::name, "solid", c)?;
        let solid = shape(file, name, dim, source, &key, c)?;
        let (lo, hi) = solid.bounds();
        inside_tank(&lo, &hi, tank, &format!("solid `{name}`"), &key("shape"), c)?;
        within_particle_cap(
            &lo,
            &hi,
            &spacing,
            dp,
            &format!("solid `{name}`"),
            &key("shape"),
            c,
        )?;
        let walls = solid.wall_sites(&spacing, &cells, thickness);
        if walls.is_empty() {
            return Err(c.err(
                key("shape"),
                format!("solid `{name}` holds no lattice site at dp = {dp} m, so it would have no wall particle: make it larger, or dp smaller"),
            ));
        }
        if let Some(other) = placed
            .iter()
            .find(|p| walls.iter().any(|x| p.solid.depth(x) >= 0.0))
        {
            return Err(c.err(
                key("shape"),
                format!(
                    "solid `{name}` overlaps solid `{}`: solids may touch but not share space (join them into one polygon or mesh)",
                    other.solid.name
                ),
            ));
        }
        let held = solid.is_aligned_box().then(|| {
            let span = |a: usize, pick: fn(f64, f64) -> f64, from: f64| {
                walls.iter().map(|x| x[a]).fold(from, pick)
            };
            Held {
                sites: [
                    (0..dim).map(|a| span(a, f64::min, f64::INFINITY)).collect(),
                    (0..dim)
                        .map(|a| span(a, f64::max, f64::NEG_INFINITY))
                        .collect(),
                ],
                reach: 0.5 * spacing.iter().copied().fold(f64::INFINITY, f64::min),
            }
        });
        placed.push(PlacedSolid { solid, walls, held });
    }
    Ok(placed)
}

/// The shape one `[[solid]]` (or `[[fluid_region]]`) table describes, its fields checked.
pub(super) fn shape(
    file: &SolidFile,
    name: &str,
    dim: usize,
    source: &Source,
    key: &dyn Fn(&str) -> String,
    c: &Checker,
) -> Result<Solid, CaseError> {
    let kind = match file {
        SolidFile::Box { .. } => "box",
        SolidFile::Circle { .. } => "circle",
        SolidFile::Polygon { .. } => "polygon",
        SolidFile::Sphere { .. } => "sphere",
        SolidFile::Cylinder { .. } => "cylinder",
        SolidFile::Mesh { .. } => "mesh",
    };
    let allowed = if dim == 2 {
        ["box", "circle", "polygon"].as_slice()
    } else {
        ["box", "sphere", "cylinder", "mesh"].as_slice()
    };
    if !allowed.contains(&kind) {
        return Err(c.err(
            key("shape"),
            format!(
                "`{kind}` is not a {dim}D shape; allowed in {dim}D: {}",
                allowed.join(", ")
            ),
        ));
    }
    Ok(match file {
        SolidFile::Box {
            min, max, rotation, ..
        } => {
            let min = c.point(&key("min"), min, dim)?;
            let max = c.point(&key("max"), max, dim)?;
            if let Some(a) = (0..dim).find(|&a| max[a] <= min[a]) {
                return Err(c.err(
                    key("max"),
                    format!(
                        "must exceed min on every axis (axis {a}: {} <= {})",
                        max[a], min[a]
                    ),
                ));
            }
            let turn = turn(rotation.as_ref(), dim, &key("rotation"), c)?;
            Solid::cuboid(name, &min, &max, turn.as_ref())
        }
        SolidFile::Circle { centre, radius, .. } | SolidFile::Sphere { centre, radius, .. } => {
            let centre = c.point(&key("centre"), centre, dim)?;
            Solid::ball(name, &centre, c.positive(&key("radius"), *radius)?)
        }
        SolidFile::Polygon {
            points, rotation, ..
        } => {
            let points = polygon(points, &key("points"), c)?;
            let turn = turn(rotation.as_ref(), dim, &key("rotation"), c)?;
            Solid::polygon(name, &points, turn.as_ref())
        }
        SolidFile::Cylinder {
            from, to, radius, ..
        } => {
            let from = c.point(&key("from"), from, dim)?;
            let to = c.point(&key("to"), to, dim)?;
            let radius = c.positive(&key("radius"), *radius)?;
            let length = (0..3)
                .map(|a| (to[a] - from[a]).powi(2))
                .sum::<f64>()
                .sqrt();
            if length <= 0.0 {
                return Err(c.err(
                    key("to"),
                    "must differ from `from`: the axis runs from one to the other",
                ));
            }
            Solid::cylinder(name, &from, &to, radius)
        }
        SolidFile::Mesh {
            file,
            scale,
            rotation,
            translate,
            ..
        } => {
            let scale = c.positive(&key("scale"), *scale)?;
            let turn = turn(rotation.as_ref(), dim, &key("rotation"), c)?;
            let shift = match translate {
                Some(t) => c.point(&key("translate"), t, dim)?,
                None => vec![0.0; 3],
            };
            let path = source.base.join(file);
            let (vertices, triangles) = read_stl(&path)
                .map_err(|m| c.err(key("file"), format!("{}: {m}", path.display())))?;
            let vertices: Vec<[f64; 3]> = vertices
                .iter()
                .map(|v| std::array::from_fn(|a| v[a] * scale))
                .collect();
            Solid::mesh(name, &vertices, &triangles, turn.as_ref(), &shift)
                .map_err(|m| c.err(key("file"), format!("{}: {m}", path.display())))?
        }
    })
}

/// A polygon's vertices: at least three, finite, enclosing an area, no two edges crossing.
fn polygon(points: &[[f64; 2]], key: &str, c: &Checker) -> Result<Vec<[f64; 2]>, CaseError> {
    let n = points.len();
    if n < 3 {
        return Err(c.err(
            key,
            format!("a polygon needs at least 3 vertices (got {n})"),
        ));
    }
    if let Some(v) = points.iter().flatten().find(|v| !v.is_finite()) {
        return Err(c.err(key, format!("coordinates must be finite (got {v})")));
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    for i in 0..n {
        for j in i + 1..n {
            if j == i + 1 || (i == 0 && j == n - 1) {
                continue;
            }
            let (a, b) = (points[i], points[(i + 1) % n]);
            let (p, q) = (points[j], points[(j + 1) % n]);
            let d1 = cross(a, b, p);
            let d2 = cross(a, b, q);
            let d3 = cross(p, q, a);
            let d4 = cross(p, q, b);
            if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
                return Err(c.err(
                    key,
                    format!("edge {i} crosses edge {j}: a polygon must be simple (its edges meet only at their shared vertices)"),
                ));
            }
        }
    }
    let area: f64 = (0..n)
        .map(|k| {
            let (p, q) = (points[k], points[(k + 1) % n]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum::<f64>()
        / 2.0;
    if area.abs() < 1e-12 {
        return Err(c.err(
            key,
            "the polygon encloses no area: its vertices lie on a line",
        ));
    }
    Ok(points.to_vec())
}

/// A solid's rotation: about a point of the dimension, a finite angle and, in 3D, a non-zero
/// axis (made a unit vector; default z).
fn turn(
    file: Option<&TurnFile>,
    dim: usize,
    key: &str,
    c: &Checker,
) -> Result<Option<Turn>, CaseError> {
    let Some(t) = file else { return Ok(None) };
    let about = c.point(&format!("{key}.about"), &t.about, dim)?;
    if !t.angle.is_finite() {
        return Err(c.err(
            format!("{key}.angle"),
            format!("must be finite (got {})", t.angle),
        ));
    }
    let axis = match (&t.axis, dim) {
        (None, _) => None,
        (Some(_), 2) => {
            return Err(c.err(
                format!("{key}.axis"),
                "a 2D solid turns about z: remove the axis",
            ))
        }
        (Some(a), _) => {
            let a = c.point(&format!("{key}.axis"), a, 3)?;
            let norm = a.iter().map(|v| v * v).sum::<f64>().sqrt();
            if norm == 0.0 {
                return Err(c.err(format!("{key}.axis"), "must not be zero"));
            }
            Some([a[0] / norm, a[1] / norm, a[2] / norm])
        }
    };
    Ok(Some(Turn {
        about,
        angle: t.angle,
        axis,
    }))
}

/// A triangle mesh's vertices and its triangles' vertex indices.
type MeshData = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// The vertices and triangles of the STL file at `path`, refused when it cannot be read, is
/// not STL, has no triangle, is not closed (every edge shared by exactly two triangles, in
/// opposite directions) or is inside out (its signed volume negative).
fn read_stl(path: &std::path::Path) -> Result<MeshData, String> {
    let mut f = std::fs::File::open(path).map_err(|e| format!("cannot open the STL file: {e}"))?;
    let mesh = stl_io::read_stl(&mut f).map_err(|e| format!("not a readable STL file: {e}"))?;
    if mesh.faces.is_empty() {
        return Err("the STL file holds no triangle".into());
    }
    let vertices: Vec<[f64; 3]> = mesh
        .vertices
        .iter()
        .map(|v| [f64::from(v[0]), f64::from(v[1]), f64::from(v[2])])
        .collect();
    let triangles: Vec<[u32; 3]> = mesh
        .faces
        .iter()
        .map(|t| t.vertices.map(|v| v as u32))
        .collect();
    // Per undirected edge: how many triangles hold it, and its windings' sum (+1 run from the
    // lower vertex index, -1 the other way).
    let mut edges = std::collections::HashMap::<(u32, u32), (usize, i32)>::new();
    for t in &triangles {
        for e in 0..3 {
            let (a, b) = (t[e], t[(e + 1) % 3]);
            let edge = edges.entry((a.min(b), a.max(b))).or_default();
            edge.0 += 1;
            edge.1 += if a < b { 1 } else { -1 };
        }
    }
    if let Some((&(a, b), &(n, _))) = edges.iter().find(|(_, &(n, _))| n != 2) {
        return Err(format!(
            "the mesh is not closed: the edge from {:?} to {:?} belongs to {n} triangle{} (a closed surface has every edge in exactly two)",
            vertices[a as usize],
            vertices[b as usize],
            if n == 1 { "" } else { "s" }
        ));
    }
    if let Some((&(a, b), _)) = edges.iter().find(|(_, &(_, winding))| winding != 0) {
        return Err(format!(
            "the mesh's triangles are not consistently wound: the two triangles on the edge from {:?} to {:?} run it the same way",
            vertices[a as usize], vertices[b as usize]
        ));
    }
    let volume: f64 = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| vertices[v as usize]);
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum();
    if volume <= 0.0 {
        return Err(format!(
            "the mesh is inside out: its triangles wind clockwise seen from outside (signed volume {volume:e}); reverse their order"
        ));
    }
    Ok((vertices, triangles))
}

#[cfg(test)]
mod tests {
    use crate::case::tests::BASE;
    use crate::case::{Case, CaseError, Override, Source};
    use crate::eos::{Eos, EosLaw};
    use crate::setup::initial_particles;
    use std::path::Path;

    /// The base still tank with `solids` (TOML) appended and `sets` applied, its relative
    /// paths from `base`.
    fn with(solids: &str, sets: &[&str], base: &Path) -> Result<Case, CaseError> {
        let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
        let source = Source {
            label: "case.toml".into(),
            base: base.to_path_buf(),
        };
        Case::parse_in(&format!("{BASE}\n{solids}"), source, "t", &overrides)
    }

    fn error(solids: &str, sets: &[&str]) -> String {
        with(solids, sets, Path::new(""))
            .expect_err("the input is bad")
            .to_string()
    }

    const BOX: &str = r#"
[[solid]]
name = "box"
shape = "box"
min = [0.4, 0.2]
max = [0.6, 0.3]
"#;

    /// A box takes the fluid sites within dp/2 of it and no more; its wall particles follow
    /// the tank's, on the tank's lattice, `layers` rows deep, and none is left in the fluid.
    #[test]
    fn a_box_replaces_its_fluid_with_its_wall_layer() {
        let case = with(BOX, &[], Path::new("")).unwrap();
        let dp = case.dp;
        let eos = Eos::new(EosLaw::Tait, 7.0, 1000.0, 30.0);
        let pt = initial_particles::<2>(&case, &eos, 9.81, 0.4, false);
        // 50 x 25 fluid sites less the box's 10 x 5.
        assert_eq!(pt.n_fluid, 50 * 25 - 10 * 5);
        assert_eq!(pt.n_wall(), case.wall_particles());
        let layers = case.tank.layers;
        // The box is 5 rows tall and 10 wide: every one of its sites is within `layers` of a
        // face when layers >= 3.
        assert!(layers >= 3);
        assert_eq!(case.solids[0].walls.len(), 50);
        let solid = &case.solids[0].solid;
        for i in 0..pt.n_fluid {
            let depth = solid.depth(pt.pos[i].as_slice());
            assert!(
                depth < -0.4 * dp,
                "fluid particle {i} at {depth} m into the box"
            );
        }
        let first_solid_wall = pt.n_fluid + case.tank.wall_particles(dp);
        assert!((first_solid_wall..pt.len()).all(|w| solid.depth(pt.pos[w].as_slice()) > 0.0));
    }

    #[test]
    fn a_solid_outside_the_tank_is_refused() {
        let e = error(BOX, &["solid.0.max=[1.2, 0.3]"]);
        for part in [
            "case.toml",
            "solid[0].shape",
            "outside the domain",
            "axis 0",
            "0 to 1",
        ] {
            assert!(e.contains(part), "`{e}` lacks `{part}`");
        }
    }

    #[test]
    fn overlapping_solids_are_refused() {
        let two = format!(
            "{BOX}\n[[solid]]\nname = \"disc\"\nshape = \"circle\"\ncentre = [0.6, 0.3]\nradius = 0.05\n"
        );
        let e = error(&two, &[]);
        assert!(
            e.contains("solid[1].shape") && e.contains("overlaps solid `box`"),
            "{e}"
        );
    }

    #[test]
    fn a_shape_of_the_other_dimension_is_refused() {
        let e = error(
            "[[solid]]\nname = \"s\"\nshape = \"sphere\"\ncentre = [0.5, 0.3]\nradius = 0.05\n",
            &[],
        );
        assert!(
            e.contains("solid[0].shape") && e.contains("box, circle, polygon"),
            "{e}"
        );
    }

    #[test]
    fn a_crossed_polygon_is_refused() {
        let e = error(
            "[[solid]]\nname = \"bow\"\nshape = \"polygon\"\npoints = [[0.3, 0.1], [0.5, 0.3], [0.5, 0.1], [0.3, 0.3]]\n",
            &[],
        );
        assert!(
            e.contains("solid[0].points") && e.contains("crosses"),
            "{e}"
        );
    }

    #[test]
    fn a_block_inside_a_solid_is_refused() {
        let e = error(
            BOX,
            &[
                "fluid_block.0.min=[0.42, 0.22]",
                "fluid_block.0.max=[0.58, 0.28]",
            ],
        );
        assert!(
            e.contains("fluid_block[0]") && e.contains("no fluid particle"),
            "{e}"
        );
    }

    #[test]
    fn a_force_probe_names_a_solid() {
        let probe = "[[probe]]\nname = \"F\"\nkind = \"force\"\nsolid = \"lid\"\naxis = \"y\"\n";
        let e = error(&format!("{BOX}\n{probe}"), &[]);
        assert!(
            e.contains("probe[1].solid") && e.contains("the case's solids: box"),
            "{e}"
        );
        let e = error(probe, &[]);
        assert!(e.contains("has no [[solid]]"), "{e}");
        let moment = "[[probe]]\nname = \"M\"\nkind = \"moment\"\nsolid = \"box\"\nabout = [0.5, 0.25]\naxis = \"x\"\n";
        let e = error(&format!("{BOX}\n{moment}"), &[]);
        assert!(
            e.contains("probe[1].axis") && e.contains("must be z"),
            "{e}"
        );
    }

    const DROP: &str =
        "[[fluid_region]]\nname = \"drop\"\nshape = \"circle\"\ncentre = [0.5, 0.6]\nradius = 0.05\n";

    /// A triangle of water fills its inside on the lattice from its lower bounds: the 225 sites
    /// under its hypotenuse (0.09 m^2 / dp^2), each at the hydrostatic pressure under the
    /// region's top, as a block's are.
    #[test]
    fn a_polygon_region_fills_its_inside_on_the_lattice() {
        let region = "[[fluid_region]]\nname = \"ramp\"\nshape = \"polygon\"\n\
            points = [[0.4, 0.0], [1.0, 0.0], [0.4, 0.3]]\nvelocity = [0.5, 0.0]\n";
        let case = with(region, &["fluid_block.0.max=[0.4, 0.5]"], Path::new("")).unwrap();
        let dp = case.dp;
        assert_eq!(case.blocks[1].particles(dp), 225.0);
        assert_eq!(case.fluid_particles(), 500.0 + 225.0);
        let eos = Eos::new(EosLaw::Tait, 7.0, 1000.0, 30.0);
        let pt = initial_particles::<2>(&case, &eos, 9.81, 0.4, false);
        assert_eq!(pt.n_fluid, 20 * 25 + 225);
        let ramp: Vec<usize> = (500..pt.n_fluid).collect();
        for &i in &ramp {
            let [x, y] = [pt.pos[i][0], pt.pos[i][1]];
            assert!(
                y < 0.3 - 0.5 * (x - 0.4),
                "particle {i} at ({x}, {y}) above the ramp"
            );
            assert_eq!((pt.vel[i][0], pt.vel[i][1]), (0.5, 0.0));
        }
        // The column at x = 0.41 m: 15 rows from dp/2 over the floor, its top one under
        // 0.01 m of water.
        let mut column: Vec<(f64, f64)> = ramp
            .iter()
            .filter(|&&i| (pt.pos[i][0] - 0.41).abs() < 1e-9)
            .map(|&i| (pt.pos[i][1], pt.p[i]))
            .collect();
        column.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(column.len(), 15);
        assert!((column[0].0 - 0.01).abs() < 1e-12);
        assert!((column[14].1 - 1000.0 * 9.81 * 0.01).abs() < 1e-9);
    }

    /// A drop with `hydrostatic = false` starts on the plain lattice at the rest density and
    /// its velocity; the resolved case file reads back as the same case.
    #[test]
    fn a_falling_drop_starts_unloaded_and_reads_back() {
        let drop = format!("{DROP}velocity = [0.0, -1.0]\nhydrostatic = false\n");
        let case = with(&drop, &["fluid_block.0.max=[1.0, 0.3]"], Path::new("")).unwrap();
        let eos = Eos::new(EosLaw::Tait, 7.0, 1000.0, 30.0);
        let pt = initial_particles::<2>(&case, &eos, 9.81, 0.4, false);
        let drop_particles = case.blocks[1].particles(case.dp) as usize;
        // The sites of the 0.05 m circle: within 8 of its area over dp^2 (19.6).
        assert!(
            (drop_particles as f64 - 19.63).abs() < 8.0,
            "{drop_particles}"
        );
        for i in pt.n_fluid - drop_particles..pt.n_fluid {
            assert_eq!(pt.rho[i], 1000.0);
            assert_eq!((pt.vel[i][0], pt.vel[i][1]), (0.0, -1.0));
            let (x, y) = (pt.pos[i][0] - 0.45, pt.pos[i][1] - 0.55);
            for v in [x, y] {
                assert!(((v / 0.02 - 0.5).round() - (v / 0.02 - 0.5)).abs() < 1e-9);
            }
        }
        let again = with_text(&case.resolved_text());
        assert_eq!(again.fluid_particles(), case.fluid_particles());
        assert_eq!(again.blocks[1].flow, case.blocks[1].flow);
    }

    fn with_text(text: &str) -> Case {
        Case::parse(text, "case.toml", "t", &[] as &[Override]).unwrap()
    }

    /// A region outside the tank, over a block, inside a solid, with no lattice site, with a
    /// key no shape has, or named twice, is refused at its key.
    #[test]
    fn bad_regions_are_refused() {
        let on_block = error(&DROP.replace("0.5, 0.6", "0.5, 0.45"), &[]);
        assert!(
            on_block.contains("fluid_region[0]") && on_block.contains("overlaps fluid_block[0]"),
            "{on_block}"
        );
        let high = ["fluid_block.0.max=[1.0, 0.3]"];
        let cases = [
            (
                DROP.replace("0.5, 0.6", "0.97, 0.6"),
                "fluid_region[0].shape",
                "outside the domain",
            ),
            (
                DROP.replace("radius = 0.05", "radius = 0.005"),
                "fluid_region[0].shape",
                "holds no lattice site",
            ),
            (DROP.replace("radius", "radiu"), "fluid_region[0]", "radiu"),
            (
                format!("{DROP}{DROP}").replacen("0.5, 0.6", "0.2, 0.6", 1),
                "fluid_region[1].name",
                "is used twice",
            ),
            (
                format!(
                    "{DROP}{}",
                    BOX.replace("0.4, 0.2", "0.4, 0.5")
                        .replace("0.6, 0.3", "0.6, 0.7")
                ),
                "fluid_region[0]",
                "no fluid particle",
            ),
        ];
        for (text, key, part) in cases {
            let e = error(&text, &high);
            assert!(
                e.contains("case.toml") && e.contains(key) && e.contains(part),
                "`{e}` lacks `{key}` or `{part}`"
            );
        }
        let e = error(
            "",
            &[
                "fluid_block.0.hydrostatic=false",
                "fluid_block.0.taylor_green=1.0",
            ],
        );
        assert!(e.contains("fluid_block[0].hydrostatic"), "{e}");
    }

    /// The corners of a cube from `lo` to `hi` and its 12 triangles, wound counter-clockwise
    /// seen from outside.
    fn cube(lo: [f32; 3], hi: [f32; 3]) -> Vec<stl_io::Triangle> {
        let corner = |k: usize| {
            stl_io::Vertex::new([0, 1, 2].map(|a| if k >> a & 1 == 1 { hi[a] } else { lo[a] }))
        };
        // Each face as four corners counter-clockwise from outside.
        let faces = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        faces
            .iter()
            .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
            .map(|t| stl_io::Triangle {
                normal: stl_io::Normal::new([0.0; 3]),
                vertices: t.map(corner),
            })
            .collect()
    }

    const TANK_3D: [&str; 6] = [
        "dim=3",
        "resolution.dp=0.05",
        "tank.size=[1.0, 0.5, 0.7]",
        "fluid_block.0.min=[0.0, 0.0, 0.0]",
        "fluid_block.0.max=[1.0, 0.5, 0.5]",
        "probe.0.at=[0.1, 0.1, 0.05]",
    ];

    fn write_stl(dir: &Path, name: &str, triangles: &[stl_io::Triangle]) {
        let mut f = std::fs::File::create(dir.join(name)).unwrap();
        stl_io::write_stl(&mut f, triangles.iter()).unwrap();
    }

    /// An STL cube gives the same wall particles as the box solid, and the fluid around them.
    #[test]
    fn an_stl_cube_is_the_box_it_describes() {
        let dir = std::env::temp_dir().join(format!("sphlab-stl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        write_stl(&dir, "cube.stl", &cube([0.3, 0.1, 0.1], [0.6, 0.3, 0.3]));
        let mesh = "[[solid]]\nname = \"part\"\nshape = \"mesh\"\nfile = \"cube.stl\"\n";
        let boxed =
            "[[solid]]\nname = \"part\"\nshape = \"box\"\nmin = [0.3, 0.1, 0.1]\nmax = [0.6, 0.3, 0.3]\n";
        let from_stl = with(mesh, &TANK_3D, &dir).unwrap();
        let from_box = with(boxed, &TANK_3D, &dir).unwrap();
        let (a, b) = (&from_stl.solids[0].walls, &from_box.solids[0].walls);
        assert_eq!(a.len(), 6 * 4 * 4);
        assert_eq!(a, b);
        let eos = Eos::new(EosLaw::Tait, 7.0, 1000.0, 30.0);
        let fluid = |c: &Case| initial_particles::<3>(c, &eos, 9.81, 1.0, false).n_fluid;
        assert_eq!(fluid(&from_stl), fluid(&from_box));
        assert_eq!(fluid(&from_box), 20 * 10 * 10 - 6 * 4 * 4);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A region filling an STL cube holds the particles of the block it describes: the tank's
    /// block cut at x = 0.5 m and the cube making up the rest start as the whole block does.
    #[test]
    fn an_stl_cube_region_is_the_block_it_describes() {
        let dir = std::env::temp_dir().join(format!("sphlab-stl-region-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        write_stl(&dir, "water.stl", &cube([0.5, 0.0, 0.0], [1.0, 0.5, 0.5]));
        let region = "[[fluid_region]]\nname = \"water\"\nshape = \"mesh\"\nfile = \"water.stl\"\n";
        let mut cut = TANK_3D.to_vec();
        cut.push("fluid_block.0.max=[0.5, 0.5, 0.5]");
        let split = with(region, &cut, &dir).unwrap();
        let whole = with("", &TANK_3D, &dir).unwrap();
        let eos = Eos::new(EosLaw::Tait, 7.0, 1000.0, 30.0);
        let start = |c: &Case| {
            let pt = initial_particles::<3>(c, &eos, 9.81, 1.0, false);
            let mut fluid: Vec<[f64; 4]> = (0..pt.n_fluid)
                .map(|i| [pt.pos[i][0], pt.pos[i][1], pt.pos[i][2], pt.rho[i]])
                .collect();
            fluid.sort_by(|a, b| a.partial_cmp(b).unwrap());
            fluid
        };
        let (a, b) = (start(&split), start(&whole));
        assert_eq!((a.len(), b.len()), (20 * 10 * 10, 20 * 10 * 10));
        // The same sites, to the rounding of the block's and the region's lattice origins.
        if let Some((p, q)) = a
            .iter()
            .zip(&b)
            .find(|(p, q)| p.iter().zip(q.iter()).any(|(u, v)| (u - v).abs() > 1e-12))
        {
            panic!("{p:?} against {q:?}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A mesh's scale, rotation and translation place it as the box it becomes: a 0.3 m cube
    /// drawn in millimetres, turned a quarter about z through its centre and moved 0.1 m along
    /// x has the wall sites of the box moved there.
    #[test]
    fn an_stl_mesh_is_scaled_turned_and_moved() {
        let dir = std::env::temp_dir().join(format!("sphlab-stl-placed-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        write_stl(
            &dir,
            "mm.stl",
            &cube([300.0, 100.0, 100.0], [600.0, 300.0, 300.0]),
        );
        let mesh = "[[solid]]\nname = \"part\"\nshape = \"mesh\"\nfile = \"mm.stl\"\nscale = 0.001\n\
            rotation = { about = [0.45, 0.2, 0.2], angle = 1.5707963267948966, axis = [0.0, 0.0, 2.0] }\n\
            translate = [0.1, 0.0, 0.0]\n";
        // The quarter turn swaps the cube's x and y extents about (0.45, 0.2): x 0.35 to 0.55,
        // y 0.05 to 0.35; then 0.1 m along x.
        let boxed =
            "[[solid]]\nname = \"part\"\nshape = \"box\"\nmin = [0.45, 0.05, 0.1]\nmax = [0.65, 0.35, 0.3]\n";
        let placed = with(mesh, &TANK_3D, &dir).unwrap();
        let reference = with(boxed, &TANK_3D, &dir).unwrap();
        let sorted = |c: &Case| {
            let mut w = c.solids[0].walls.clone();
            w.sort_by(|a, b| a.partial_cmp(b).unwrap());
            w
        };
        assert_eq!(sorted(&placed).len(), sorted(&reference).len());
        for (a, b) in sorted(&placed).iter().zip(&sorted(&reference)) {
            assert!(
                a.iter().zip(b).all(|(p, q)| (p - q).abs() < 1e-12),
                "{a:?} {b:?}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A missing, garbled, open or inside-out STL file is refused with the file, the key and
    /// what is wrong.
    #[test]
    fn bad_stl_files_are_refused() {
        let dir = std::env::temp_dir().join(format!("sphlab-bad-stl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let closed = cube([0.3, 0.1, 0.1], [0.6, 0.3, 0.3]);
        write_stl(&dir, "open.stl", &closed[..11]);
        let flipped: Vec<stl_io::Triangle> = closed
            .iter()
            .map(|t| stl_io::Triangle {
                normal: t.normal,
                vertices: [t.vertices[0], t.vertices[2], t.vertices[1]],
            })
            .collect();
        write_stl(&dir, "flipped.stl", &flipped);
        std::fs::write(dir.join("garbage.stl"), [7u8; 40]).unwrap();
        let refusal = |file: &str| {
            let mesh = format!("[[solid]]\nname = \"part\"\nshape = \"mesh\"\nfile = \"{file}\"\n");
            with(&mesh, &TANK_3D, &dir)
                .expect_err("a bad mesh")
                .to_string()
        };
        for (file, says) in [
            ("missing.stl", "cannot open the STL file"),
            ("garbage.stl", "not a readable STL file"),
            ("open.stl", "not closed"),
            ("flipped.stl", "inside out"),
        ] {
            let e = refusal(file);
            assert!(
                e.contains("solid[0].file") && e.contains(file) && e.contains(says),
                "{file}: {e}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
