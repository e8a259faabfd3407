//! ParaView files: a VTK XML PolyData file (`.vtp`, appended raw binary, little endian, UInt64
//! block headers) per frame, and `particles.pvd`, the collection that lists them with their
//! simulated times so ParaView opens a run as one time series.
//! Format: "VTK File Formats", VTK User's Guide, section "XML File Formats".

use super::{create_dir, write_atomic, OutputError};
use crate::frame::{Frame, FrameRole};
use crate::particles::Kind;
use crate::run::Observer;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Folder of the `.vtp` files, inside the output folder.
pub const FRAMES_DIR: &str = "particles";

/// The collection that lists the frames, inside the output folder.
const PVD_FILE: &str = "particles.pvd";

/// The values of one data array.
enum Values {
    F32(Vec<f32>),
    I32(Vec<i32>),
    U32(Vec<u32>),
    U8(Vec<u8>),
}

impl Values {
    fn type_name(&self) -> &'static str {
        match self {
            Values::F32(_) => "Float32",
            Values::I32(_) => "Int32",
            Values::U32(_) => "UInt32",
            Values::U8(_) => "UInt8",
        }
    }

    fn bytes(&self) -> Vec<u8> {
        match self {
            Values::F32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::I32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::U32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::U8(v) => v.clone(),
        }
    }
}

/// A named array with its number of components per point.
struct Array {
    name: &'static str,
    components: usize,
    values: Values,
}

/// The `.vtp` bytes of `frame`: points with point data `pressure` [Pa], `density` [kg/m^3],
/// `velocity` [m/s] (3 components), `kind` (0 fluid, 1 wall) and `id`, one vertex cell per
/// point, and the time as field data `TimeValue`.
pub fn vtp_bytes(frame: &Frame) -> Vec<u8> {
    let n = frame.len();
    let f32s = |v: &[f64]| Values::F32(v.iter().map(|&x| x as f32).collect());
    let vec3 = |v: &[[f64; 3]]| Values::F32(v.iter().flatten().map(|&x| x as f32).collect());
    let kind = (0..n)
        .map(|i| u8::from(frame.kind(i) == Kind::Wall))
        .collect();
    let point_data = [
        Array {
            name: "pressure",
            components: 1,
            values: f32s(&frame.p),
        },
        Array {
            name: "density",
            components: 1,
            values: f32s(&frame.rho),
        },
        Array {
            name: "velocity",
            components: 3,
            values: vec3(&frame.vel),
        },
        Array {
            name: "kind",
            components: 1,
            values: Values::U8(kind),
        },
        Array {
            name: "id",
            components: 1,
            values: Values::U32(frame.id.clone()),
        },
    ];
    let points = Array {
        name: "Points",
        components: 3,
        values: vec3(&frame.pos),
    };
    let connectivity = Array {
        name: "connectivity",
        components: 1,
        values: Values::I32((0..n as i32).collect()),
    };
    let offsets = Array {
        name: "offsets",
        components: 1,
        values: Values::I32((1..=n as i32).collect()),
    };
    let time = Array {
        name: "TimeValue",
        components: 1,
        values: Values::F32(vec![frame.t as f32]),
    };

    let mut xml = String::new();
    let mut blob: Vec<u8> = Vec::new();
    let mut array = |xml: &mut String, a: &Array, extra: &str| {
        let bytes = a.values.bytes();
        writeln!(
            xml,
            r#"<DataArray type="{}" Name="{}" NumberOfComponents="{}"{extra} format="appended" offset="{}"/>"#,
            a.values.type_name(),
            a.name,
            a.components,
            blob.len()
        )
        .expect("writing to a String");
        blob.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
        blob.extend_from_slice(&bytes);
    };
    xml.push_str("<?xml version=\"1.0\"?>\n");
    xml.push_str(
        r#"<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">"#,
    );
    xml.push_str("\n<PolyData>\n<FieldData>\n");
    array(&mut xml, &time, r#" NumberOfTuples="1""#);
    writeln!(
        xml,
        "</FieldData>\n<Piece NumberOfPoints=\"{n}\" NumberOfVerts=\"{n}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">"
    )
    .expect("writing to a String");
    xml.push_str("<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n");
    for a in &point_data {
        array(&mut xml, a, "");
    }
    xml.push_str("</PointData>\n<Points>\n");
    array(&mut xml, &points, "");
    xml.push_str("</Points>\n<Verts>\n");
    array(&mut xml, &connectivity, "");
    array(&mut xml, &offsets, "");
    xml.push_str("</Verts>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_");
    let mut out = xml.into_bytes();
    out.extend_from_slice(&blob);
    out.extend_from_slice(b"\n</AppendedData>\n</VTKFile>\n");
    out
}

/// The `.pvd` text listing `(time, relative file)` pairs.
pub fn pvd_text(entries: &[(f64, String)]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n<Collection>\n",
    );
    for (t, file) in entries {
        writeln!(
            s,
            r#"<DataSet timestep="{t}" group="" part="0" file="{file}"/>"#
        )
        .expect("writing to a String");
    }
    s.push_str("</Collection>\n</VTKFile>\n");
    s
}

/// Writes the n-th frame of the sequence as `particles/particles_NNNNN.vtp` (n from 0) and keeps
/// `particles.pvd` listing all written so far.
pub struct VtkWriter {
    dir: PathBuf,
    entries: Vec<(f64, String)>,
}

impl VtkWriter {
    /// A writer into the output folder `dir` (creates `dir/particles/`).
    pub fn new(dir: PathBuf) -> Result<Self, OutputError> {
        create_dir(&dir.join(FRAMES_DIR))?;
        Ok(Self {
            dir,
            entries: Vec::new(),
        })
    }

    /// A writer that continues the collection in `dir/particles.pvd` from a checkpoint at time
    /// `until`, keeping the frames listed up to it.
    pub fn resume(dir: PathBuf, until: f64) -> Result<Self, OutputError> {
        let mut writer = Self::new(dir)?;
        let path = writer.dir.join(PVD_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
            Err(source) => return Err(OutputError { path, source }),
        };
        let field = |line: &str, name: &str| -> Option<String> {
            let start = line.find(&format!("{name}=\""))? + name.len() + 2;
            let len = line[start..].find('"')?;
            Some(line[start..start + len].to_string())
        };
        writer.entries = text
            .lines()
            .filter_map(|l| {
                let t: f64 = field(l, "timestep")?.parse().ok()?;
                Some((t, field(l, "file")?))
            })
            .filter(|&(t, _)| t <= until)
            .collect();
        Ok(writer)
    }
}

impl Observer for VtkWriter {
    fn frame(&mut self, frame: &Frame, role: FrameRole) -> std::io::Result<()> {
        if !role.sequence {
            return Ok(());
        }
        // Numbered by their place in the collection, so that a resumed run whose frame
        // interval changed neither skips a number nor overwrites a frame it keeps.
        let file = format!("{FRAMES_DIR}/particles_{:05}.vtp", self.entries.len());
        write_atomic(&self.dir.join(&file), &vtp_bytes(frame))?;
        self.entries.push((frame.t, file));
        write_atomic(&self.dir.join(PVD_FILE), pvd_text(&self.entries).as_bytes())?;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
