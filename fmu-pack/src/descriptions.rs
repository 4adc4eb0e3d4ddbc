//! The committed `modelDescription/<identifier>.xml` (FMI 2.0) and
//! `modelDescription/fmi3/<identifier>.xml` (FMI 3.0) files: written from the registry, and
//! checked against it so that a change to a declaration cannot land without its descriptions.

use crate::registry::Entry;
use crate::{write_atomic, Context, Result};
use std::fmt;
use std::path::{Path, PathBuf};

/// What is wrong with a descriptions folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Problem {
    /// A registered model has no file.
    Missing(PathBuf),
    /// The file differs from what the declaration gives.
    Stale(PathBuf),
    /// An `.xml` file for no registered model.
    Unregistered(PathBuf),
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::Missing(p) => write!(f, "missing: {}", p.display()),
            Problem::Stale(p) => write!(f, "stale: {}", p.display()),
            Problem::Unregistered(p) => write!(f, "not a registered model: {}", p.display()),
        }
    }
}

/// `<dir>/<identifier>.xml`.
pub fn path_for(dir: &Path, entry: &Entry) -> PathBuf {
    dir.join(format!("{}.xml", entry.identifier()))
}

/// The folder of the FMI 3.0 descriptions inside a descriptions folder.
pub const FMI3_DIR: &str = "fmi3";

/// `<dir>/fmi3/<identifier>.xml`.
pub fn path_for3(dir: &Path, entry: &Entry) -> PathBuf {
    dir.join(FMI3_DIR)
        .join(format!("{}.xml", entry.identifier()))
}

/// Every file the folder must hold, with its text: the FMI 2.0 and the FMI 3.0 description of
/// each model.
fn expected(models: &[Entry], dir: &Path) -> Vec<(PathBuf, String)> {
    let fmi2 = models
        .iter()
        .map(|m| (path_for(dir, m), m.model_description()));
    let fmi3 = models
        .iter()
        .map(|m| (path_for3(dir, m), m.model_description3()));
    fmi2.chain(fmi3).collect()
}

/// `.xml` files in `dir` and `dir/fmi3` that belong to no registered model.
fn unregistered_both(models: &[Entry], dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = unregistered(models, dir)?;
    out.extend(unregistered(models, &dir.join(FMI3_DIR))?);
    Ok(out)
}

/// `.xml` files in `dir` that belong to no registered model.
fn unregistered(models: &[Entry], dir: &Path) -> Result<Vec<PathBuf>> {
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut out = Vec::new();
    for item in std::fs::read_dir(dir).at(dir)? {
        let path = item.at(dir)?.path();
        let is_xml = path.extension().is_some_and(|e| e == "xml");
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if is_xml && !models.iter().any(|m| m.identifier() == stem) {
            out.push(path);
        }
    }
    out.sort();
    Ok(out)
}

/// Compares the folder with the registry.
pub fn check(models: &[Entry], dir: &Path) -> Result<Vec<Problem>> {
    compare(&expected(models, dir), unregistered_both(models, dir)?)
}

/// Writes every description into `dir` (only files whose text changed) and removes `.xml`
/// files of models no longer registered. Returns the paths written and removed.
pub fn write(models: &[Entry], dir: &Path) -> Result<(Vec<PathBuf>, Vec<PathBuf>)> {
    crate::registry::check(models)?;
    std::fs::create_dir_all(dir).at(dir)?;
    apply(&expected(models, dir), unregistered_both(models, dir)?)
}

/// The problems of generated files: each of `expected` (path, text) missing or different,
/// then each of `extra` (files that should not exist).
pub(crate) fn compare(expected: &[(PathBuf, String)], extra: Vec<PathBuf>) -> Result<Vec<Problem>> {
    let mut problems = Vec::new();
    for (path, text) in expected {
        match std::fs::read_to_string(path) {
            Ok(have) if &have == text => {}
            Ok(_) => problems.push(Problem::Stale(path.clone())),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                problems.push(Problem::Missing(path.clone()))
            }
            Err(e) => return Err(crate::Error(format!("{}: {e}", path.display()))),
        }
    }
    problems.extend(extra.into_iter().map(Problem::Unregistered));
    Ok(problems)
}

/// Writes each of `expected` whose text differs (creating its folder) and removes `extra`;
/// returns the paths written and removed.
pub(crate) fn apply(
    expected: &[(PathBuf, String)],
    extra: Vec<PathBuf>,
) -> Result<(Vec<PathBuf>, Vec<PathBuf>)> {
    let mut written = Vec::new();
    for (path, text) in expected {
        if std::fs::read_to_string(path).ok().as_deref() != Some(text.as_str()) {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).at(dir)?;
            }
            write_atomic(path, text.as_bytes())?;
            written.push(path.clone());
        }
    }
    for path in &extra {
        std::fs::remove_file(path).at(path)?;
    }
    Ok((written, extra))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testmodels;

    #[test]
    fn write_then_check_then_detect_changes() {
        let dir = std::env::temp_dir().join(format!("fmu-pack-md-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let models = testmodels::models();
        let missing = check(&models, &dir).unwrap();
        assert_eq!(missing.len(), 6);
        assert!(matches!(missing[0], Problem::Missing(_)));
        assert_eq!(missing[3], Problem::Missing(dir.join("fmi3/toy_plant.xml")));
        let (written, removed) = write(&models, &dir).unwrap();
        assert_eq!((written.len(), removed.len()), (6, 0));
        let fmi3 = std::fs::read_to_string(dir.join("fmi3/toy_plant.xml")).unwrap();
        assert!(fmi3.contains("fmiVersion=\"3.0\""), "{fmi3}");
        assert_eq!(check(&models, &dir).unwrap(), []);
        // Unchanged files are not rewritten.
        assert_eq!(write(&models, &dir).unwrap().0.len(), 0);
        std::fs::write(dir.join("toy_ctrl.xml"), "old").unwrap();
        std::fs::write(dir.join("gone.xml"), "old").unwrap();
        let problems = check(&models, &dir).unwrap();
        assert_eq!(
            problems,
            [
                Problem::Stale(dir.join("toy_ctrl.xml")),
                Problem::Unregistered(dir.join("gone.xml"))
            ]
        );
        assert_eq!(
            problems[0].to_string(),
            format!("stale: {}", dir.join("toy_ctrl.xml").display())
        );
        let (written, removed) = write(&models, &dir).unwrap();
        assert_eq!(written, [dir.join("toy_ctrl.xml")]);
        assert_eq!(removed, [dir.join("gone.xml")]);
        assert_eq!(check(&models, &dir).unwrap(), []);
        // The FMI 3.0 files are checked the same way.
        std::fs::write(dir.join("fmi3/toy_ctrl.xml"), "old").unwrap();
        std::fs::write(dir.join("fmi3/gone.xml"), "old").unwrap();
        assert_eq!(
            check(&models, &dir).unwrap(),
            [
                Problem::Stale(dir.join("fmi3/toy_ctrl.xml")),
                Problem::Unregistered(dir.join("fmi3/gone.xml"))
            ]
        );
        write(&models, &dir).unwrap();
        assert_eq!(check(&models, &dir).unwrap(), []);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The committed `modelDescription/*.xml` and `modelDescription/fmi3/*.xml` must be what
    /// the declarations give: run
    /// `cargo run -p fmu-pack -- descriptions --out modelDescription` after changing a model.
    #[test]
    fn committed_descriptions_are_current() {
        let dir = crate::default_root().join("modelDescription");
        let problems = check(&crate::registry::models(), &dir).unwrap();
        assert!(
            problems.is_empty(),
            "modelDescription/ is out of date (run `cargo run -p fmu-pack -- descriptions --out modelDescription`):\n{}",
            problems.iter().map(|p| format!("  {p}")).collect::<Vec<_>>().join("\n")
        );
    }
}
