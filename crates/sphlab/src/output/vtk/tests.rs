//! Round trip: the `.vtp` bytes are parsed back by a reader written from the format
//! description, and every array is compared with the frame it came from.

use super::*;
use std::collections::BTreeMap;

/// One appended array as read back: type name, components and raw bytes.
struct ReadArray {
    ty: String,
    components: usize,
    bytes: Vec<u8>,
}

fn attribute(tag: &str, name: &str) -> Option<String> {
    let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    let len = tag[start..].find('"')?;
    Some(tag[start..start + len].to_string())
}

/// Parses a `.vtp` written with appended raw data and UInt64 headers.
fn read_vtp(bytes: &[u8]) -> (usize, BTreeMap<String, ReadArray>) {
    let marker = b"<AppendedData encoding=\"raw\">\n_";
    let at = bytes
        .windows(marker.len())
        .position(|w| w == marker)
        .expect("appended data section");
    let xml = std::str::from_utf8(&bytes[..at]).expect("the XML part is text");
    assert!(xml.contains(r#"header_type="UInt64""#));
    assert!(xml.contains(r#"byte_order="LittleEndian""#));
    let blob = &bytes[at + marker.len()..];
    let n: usize = attribute(xml, "NumberOfPoints").unwrap().parse().unwrap();
    let mut arrays = BTreeMap::new();
    for tag in xml.split("<DataArray").skip(1) {
        let tag = &tag[..tag.find("/>").unwrap()];
        let offset: usize = attribute(tag, "offset").unwrap().parse().unwrap();
        let len = u64::from_le_bytes(blob[offset..offset + 8].try_into().unwrap()) as usize;
        arrays.insert(
            attribute(tag, "Name").unwrap(),
            ReadArray {
                ty: attribute(tag, "type").unwrap(),
                components: attribute(tag, "NumberOfComponents")
                    .unwrap()
                    .parse()
                    .unwrap(),
                bytes: blob[offset + 8..offset + 8 + len].to_vec(),
            },
        );
    }
    assert!(bytes.ends_with(b"\n</AppendedData>\n</VTKFile>\n"));
    (n, arrays)
}

fn f32s(a: &ReadArray) -> Vec<f32> {
    assert_eq!(a.ty, "Float32");
    a.bytes
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

fn frame() -> Frame {
    Frame {
        t: 0.125,
        dim: 2,
        n_fluid: 3,
        pos: vec![
            [0.1, 0.2, 0.0],
            [0.3, 0.4, 0.0],
            [0.5, 0.6, 0.0],
            [-0.01, 0.0, 0.0],
        ],
        vel: vec![
            [1.0, -2.0, 0.0],
            [0.5, 0.25, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
        ],
        p: vec![100.0, 4708.8, -3.5, 2000.25],
        rho: vec![1000.1, 1000.5, 999.9, 1001.0],
        // As after fluid particles 1, 3 and 4 left through an open face.
        id: vec![0, 2, 5, 7],
    }
}

#[test]
fn every_array_reads_back() {
    let f = frame();
    let (n, arrays) = read_vtp(&vtp_bytes(&f));
    assert_eq!(n, 4);
    let as_f32 = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<_>>();
    let flat = |v: &[[f64; 3]]| v.iter().flatten().map(|&x| x as f32).collect::<Vec<_>>();
    assert_eq!(f32s(&arrays["pressure"]), as_f32(&f.p));
    assert_eq!(f32s(&arrays["density"]), as_f32(&f.rho));
    assert_eq!(arrays["velocity"].components, 3);
    assert_eq!(f32s(&arrays["velocity"]), flat(&f.vel));
    assert_eq!(arrays["Points"].components, 3);
    assert_eq!(f32s(&arrays["Points"]), flat(&f.pos));
    assert_eq!(arrays["kind"].ty, "UInt8");
    assert_eq!(arrays["kind"].bytes, vec![0, 0, 0, 1]);
    assert_eq!(arrays["id"].ty, "UInt32");
    let ids: Vec<u32> = arrays["id"]
        .bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(ids, vec![0, 2, 5, 7]);
    let ints = |name: &str| -> Vec<i32> {
        assert_eq!(arrays[name].ty, "Int32");
        arrays[name]
            .bytes
            .chunks_exact(4)
            .map(|c| i32::from_le_bytes(c.try_into().unwrap()))
            .collect()
    };
    assert_eq!(ints("connectivity"), vec![0, 1, 2, 3]);
    assert_eq!(ints("offsets"), vec![1, 2, 3, 4]);
    assert_eq!(f32s(&arrays["TimeValue"]), vec![0.125]);
}

#[test]
fn the_collection_lists_every_frame_with_its_time() {
    let dir = std::env::temp_dir().join(format!("sphlab-vtk-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut w = VtkWriter::new(dir.clone()).unwrap();
    let mut f = frame();
    for t in [0.0, 0.5, 1.0] {
        f.t = t;
        let role = FrameRole {
            sequence: true,
            snapshot: false,
        };
        w.frame(&f, role).unwrap();
    }
    w.frame(
        &f,
        FrameRole {
            sequence: false,
            snapshot: true,
        },
    )
    .unwrap();
    let pvd = std::fs::read_to_string(dir.join("particles.pvd")).unwrap();
    let sets: Vec<(String, String)> = pvd
        .split("<DataSet")
        .skip(1)
        .map(|tag| {
            (
                attribute(tag, "timestep").unwrap(),
                attribute(tag, "file").unwrap(),
            )
        })
        .collect();
    assert_eq!(
        sets,
        vec![
            ("0".into(), "particles/particles_00000.vtp".into()),
            ("0.5".into(), "particles/particles_00001.vtp".into()),
            ("1".into(), "particles/particles_00002.vtp".into()),
        ]
    );
    for (_, file) in &sets {
        let (n, _) = read_vtp(&std::fs::read(dir.join(file)).unwrap());
        assert_eq!(n, 4);
    }
    let files = std::fs::read_dir(dir.join(FRAMES_DIR)).unwrap().count();
    assert_eq!(
        files, 3,
        "a snapshot-only frame is not part of the sequence"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
