//! `dist/<identifier>.fmu`: the zip an FMI 2.0 importer unpacks, and
//! `dist/fmi3/<identifier>.fmu`, the FMI 3.0 one.
//!
//! Entries (forward slashes only): `modelDescription.xml`, `binaries/linux64/<identifier>.so`
//! (FMI 3.0: `binaries/x86_64-linux/<identifier>.so`; from `<lib-dir>/lib<identifier>.so`),
//! `resources/...` (the model's resource folder, or an empty `resources/` directory entry),
//! `documentation/index.html`. The archive is reproducible: entries in a fixed order with a
//! fixed timestamp.
//!
//! Both FMUs hold the same library, which exports the FMI 2.0 and the FMI 3.0 functions (their
//! names differ). They are two archives because an FMU has exactly one `modelDescription.xml`
//! at its root, and the two standards' descriptions differ.

use crate::registry::Entry;
use crate::{write_atomic, Context, Error, Result};
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The platform folder of the binary.
pub const PLATFORM: &str = "linux64";
/// The FMI 3.0 platform tuple folder of the binary.
pub const PLATFORM3: &str = "x86_64-linux";
/// The folder of the FMI 3.0 FMUs inside `dist/`.
pub const FMI3_DIST: &str = "fmi3";

/// An in-memory zip with fixed timestamps.
pub struct ZipOut {
    zip: ZipWriter<Cursor<Vec<u8>>>,
}

impl Default for ZipOut {
    fn default() -> Self {
        Self::new()
    }
}

impl ZipOut {
    pub fn new() -> ZipOut {
        ZipOut {
            zip: ZipWriter::new(Cursor::new(Vec::new())),
        }
    }
    fn options(mode: u32) -> SimpleFileOptions {
        SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(mode)
    }
    /// Adds a file; `executable` sets mode 755 (shared libraries), otherwise 644.
    pub fn file(&mut self, name: &str, bytes: &[u8], executable: bool) -> Result<()> {
        check_entry_name(name)?;
        let mode = if executable { 0o755 } else { 0o644 };
        self.zip
            .start_file(name, Self::options(mode))
            .map_err(|e| Error(format!("zip entry {name}: {e}")))?;
        self.zip
            .write_all(bytes)
            .map_err(|e| Error(format!("zip entry {name}: {e}")))
    }
    /// Adds a directory entry (`name` ends with `/`).
    pub fn dir(&mut self, name: &str) -> Result<()> {
        check_entry_name(name)?;
        self.zip
            .add_directory(name, Self::options(0o755))
            .map_err(|e| Error(format!("zip entry {name}: {e}")))
    }
    pub fn finish(self) -> Result<Vec<u8>> {
        self.zip
            .finish()
            .map(Cursor::into_inner)
            .map_err(|e| Error(format!("zip: {e}")))
    }
}

fn check_entry_name(name: &str) -> Result<()> {
    if name.is_empty()
        || name.contains('\\')
        || name.starts_with('/')
        || name.split('/').any(|part| part == "..")
    {
        return Err(Error(format!("bad zip entry name {name:?}")));
    }
    Ok(())
}

/// The path of a model's shared library in `lib_dir`.
pub fn library_path(lib_dir: &Path, identifier: &str) -> PathBuf {
    lib_dir.join(format!("lib{identifier}.so"))
}

/// Files under `dir`, recursively, as (archive-relative path with `/`, full path), sorted.
fn files_under(dir: &Path) -> Result<Vec<(String, PathBuf)>> {
    let mut out = Vec::new();
    let mut stack = vec![(String::new(), dir.to_path_buf())];
    while let Some((prefix, path)) = stack.pop() {
        for item in std::fs::read_dir(&path).at(&path)? {
            let item = item.at(&path)?;
            let name = item.file_name();
            let Some(name) = name.to_str() else {
                return Err(Error(format!(
                    "{}: resource file names must be UTF-8",
                    item.path().display()
                )));
            };
            let rel = if prefix.is_empty() {
                name.to_owned()
            } else {
                format!("{prefix}/{name}")
            };
            let full = item.path();
            if full.is_dir() {
                stack.push((rel, full));
            } else {
                out.push((rel, full));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// The `.fmu` bytes of a model.
pub fn fmu_bytes(entry: &Entry, lib_dir: &Path, root: &Path) -> Result<Vec<u8>> {
    archive(entry, lib_dir, root, &entry.model_description(), PLATFORM)
}

/// The FMI 3.0 `.fmu` bytes of a model: the same library and resources, the FMI 3.0
/// description and platform folder.
pub fn fmu3_bytes(entry: &Entry, lib_dir: &Path, root: &Path) -> Result<Vec<u8>> {
    archive(entry, lib_dir, root, &entry.model_description3(), PLATFORM3)
}

fn archive(
    entry: &Entry,
    lib_dir: &Path,
    root: &Path,
    description: &str,
    platform: &str,
) -> Result<Vec<u8>> {
    entry.check()?;
    let id = entry.identifier();
    let lib = library_path(lib_dir, id);
    if !lib.is_file() {
        return Err(Error(format!(
            "model {id}: shared library {} is missing; build it with \
             `scripts/build-fmus` (or `cargo build --release -p fmu-plant -p fmu-controller \
             --examples`; an example named lib{id} with crate-type cdylib)",
            lib.display()
        )));
    }
    let so = std::fs::read(&lib).at(&lib)?;
    if !so.starts_with(b"\x7fELF") {
        return Err(Error(format!(
            "model {id}: {} is not an ELF shared library",
            lib.display()
        )));
    }
    let mut zip = ZipOut::new();
    zip.file("modelDescription.xml", description.as_bytes(), false)?;
    zip.file(&format!("binaries/{platform}/{id}.so"), &so, true)?;
    let resources = match entry.resource_dir(root) {
        Some(dir) => files_under(&dir)?,
        None => Vec::new(),
    };
    if resources.is_empty() {
        zip.dir("resources/")?;
    }
    for (rel, full) in resources {
        let bytes = std::fs::read(&full).at(&full)?;
        zip.file(&format!("resources/{rel}"), &bytes, false)?;
    }
    zip.file(
        "documentation/index.html",
        entry.documentation().as_bytes(),
        false,
    )?;
    zip.finish()
}

/// Writes `dist/<identifier>.fmu` and returns its path.
pub fn build_fmu(entry: &Entry, lib_dir: &Path, root: &Path, dist: &Path) -> Result<PathBuf> {
    let bytes = fmu_bytes(entry, lib_dir, root)?;
    let out = dist.join(format!("{}.fmu", entry.identifier()));
    write_atomic(&out, &bytes)?;
    Ok(out)
}

/// Writes `dist/fmi3/<identifier>.fmu` and returns its path.
pub fn build_fmu3(entry: &Entry, lib_dir: &Path, root: &Path, dist: &Path) -> Result<PathBuf> {
    let bytes = fmu3_bytes(entry, lib_dir, root)?;
    let dir = dist.join(FMI3_DIST);
    std::fs::create_dir_all(&dir).at(&dir)?;
    let out = dir.join(format!("{}.fmu", entry.identifier()));
    write_atomic(&out, &bytes)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testmodels;

    fn temp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("fmu-pack-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn entries(path: &Path) -> Vec<String> {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
        let mut names: Vec<String> = zip.file_names().map(str::to_owned).collect();
        names.sort();
        // Every entry readable.
        for n in &names {
            zip.by_name(n).unwrap();
        }
        names
    }

    #[test]
    fn fmu_has_the_expected_entries() {
        let dir = temp("fmu");
        let (libs, root, dist) = (dir.join("libs"), dir.join("root"), dir.join("dist"));
        std::fs::create_dir_all(&libs).unwrap();
        let models = testmodels::models();
        let plant = &models[0];
        // Missing library: a clear error, no file written.
        let err = build_fmu(plant, &libs, &root, &dist).unwrap_err();
        assert!(err.0.contains("libtoy_plant.so is missing"), "{err}");
        assert!(!dist.join("toy_plant.fmu").exists());
        // Not an ELF file.
        std::fs::write(libs.join("libtoy_plant.so"), b"nope").unwrap();
        assert!(build_fmu(plant, &libs, &root, &dist)
            .unwrap_err()
            .0
            .contains("not an ELF"));
        std::fs::write(libs.join("libtoy_plant.so"), b"\x7fELF fake").unwrap();

        // Without resources: an empty resources/ directory entry.
        let out = build_fmu(plant, &libs, &root, &dist).unwrap();
        assert_eq!(out, dist.join("toy_plant.fmu"));
        assert_eq!(
            entries(&out),
            [
                "binaries/linux64/toy_plant.so",
                "documentation/index.html",
                "modelDescription.xml",
                "resources/"
            ]
        );
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let mut md = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut md)
            .unwrap();
        assert_eq!(md, plant.model_description());
        assert_eq!(
            zip.by_name("binaries/linux64/toy_plant.so")
                .unwrap()
                .unix_mode()
                .map(|m| m & 0o777),
            Some(0o755)
        );

        // With resources, nested.
        let res = root.join("fmu-pack/tests/resources/toy_plant");
        std::fs::create_dir_all(res.join("tables")).unwrap();
        std::fs::write(res.join("params.json"), b"{}").unwrap();
        std::fs::write(res.join("tables/valve.csv"), b"x,y\n").unwrap();
        let out = build_fmu(plant, &libs, &root, &dist).unwrap();
        assert_eq!(
            entries(&out),
            [
                "binaries/linux64/toy_plant.so",
                "documentation/index.html",
                "modelDescription.xml",
                "resources/params.json",
                "resources/tables/valve.csv",
            ]
        );
        // Reproducible bytes.
        let again = fmu_bytes(plant, &libs, &root).unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), again);

        // FMI 3.0: the same library and resources, the FMI 3.0 description and platform tuple.
        let out3 = build_fmu3(plant, &libs, &root, &dist).unwrap();
        assert_eq!(out3, dist.join("fmi3/toy_plant.fmu"));
        assert_eq!(
            entries(&out3),
            [
                "binaries/x86_64-linux/toy_plant.so",
                "documentation/index.html",
                "modelDescription.xml",
                "resources/params.json",
                "resources/tables/valve.csv",
            ]
        );
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&out3).unwrap()).unwrap();
        let mut md = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut md)
            .unwrap();
        assert_eq!(md, plant.model_description3());
        let mut so = Vec::new();
        std::io::Read::read_to_end(
            &mut zip.by_name("binaries/x86_64-linux/toy_plant.so").unwrap(),
            &mut so,
        )
        .unwrap();
        assert_eq!(so, b"\x7fELF fake");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn entry_names_are_checked() {
        let mut z = ZipOut::new();
        assert!(z.file("a\\b", b"", false).is_err());
        assert!(z.file("../x", b"", false).is_err());
        assert!(z.file("/x", b"", false).is_err());
        assert!(z.file("a/b", b"", false).is_ok());
    }
}
