//! Fingerprints the engine's sources (FNV-1a over every file under src/, in path order) as
//! SPHLAB_ENGINE_HASH, so that summary.json says which engine made a run and a validation
//! never reuses a run made by different physics.

use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("src/ is readable")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            files(&path, out);
        } else {
            out.push(path);
        }
    }
}

fn main() {
    println!("cargo:rerun-if-changed=src");
    let mut all = Vec::new();
    files(Path::new("src"), &mut all);
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for path in all {
        let name = path.to_string_lossy().replace('\\', "/");
        let bytes = std::fs::read(&path).expect("a source file is readable");
        for b in name.as_bytes().iter().chain([0u8].iter()).chain(&bytes) {
            hash ^= u64::from(*b);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    println!("cargo:rustc-env=SPHLAB_ENGINE_HASH={hash:016x}");
}
