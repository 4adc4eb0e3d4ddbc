//! Packs the registered models into FMI 2.0 Co-Simulation FMUs and the scenarios into SSP 1.0
//! files with a JSON sidecar for the test harness.
//!
//! - [`registry`]: the one list of models ([`registry::models`]).
//! - [`descriptions`]: the committed `modelDescription/<identifier>.xml` files and their check;
//!   [`libraries`]: the FMU libraries' build targets (`<crate>/fmus/<identifier>.rs`, the
//!   `[[example]]` entries), generated from the registry.
//! - [`fmu`] writes `dist/<identifier>.fmu`.
//! - [`scenario`]: what a scenario is, its validation against the model declarations, and its
//!   JSON sidecar; [`scenario_file`]: the scenario files `scenarios/<seed>/<id>.toml` and
//!   their named functions ([`functions`]); [`scenarios`]: loads them all.
//! - [`ssp`] writes `dist/<scenario>.ssp`.
//! - [`family`]: comparisons across scenarios (orderings, ratio bands, the paper's table);
//!   [`family_file`]: the family files `scenarios/<seed>/families/<id>.toml`; [`families`]:
//!   loads them all, written to `dist/<family>.family.json`.
//! - [`master`]: the in-process master, which runs a scenario with in-process instances of the
//!   registered models and computes the harness's [`metrics`].
//! - [`expect`]: what a check known to miss is expected to do (side, figure, reason).

pub mod descriptions;
pub mod expect;
pub mod families;
pub mod family;
pub mod family_file;
pub mod fmu;
pub mod functions;
pub mod libraries;
pub mod master;
pub mod metrics;
pub mod papers;
pub mod registry;
pub mod scenario;
pub mod scenario_file;
pub mod scenarios;
pub mod ssp;

#[cfg(test)]
pub(crate) mod testmodels;

use std::fmt;
use std::path::{Path, PathBuf};

/// An error with the context of what was being done.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error(pub String);

impl Error {
    pub fn new(message: impl Into<String>) -> Error {
        Error(message.into())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;

/// Adds the path to an I/O or zip error.
pub(crate) trait Context<T> {
    fn at(self, path: &Path) -> Result<T>;
}

impl<T, E: fmt::Display> Context<T> for std::result::Result<T, E> {
    fn at(self, path: &Path) -> Result<T> {
        self.map_err(|e| Error(format!("{}: {e}", path.display())))
    }
}

/// The workspace root this binary was built from: where `fmu-plant/resources/...` and
/// `modelDescription/` are.
pub fn default_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// Writes a file through a temporary sibling and a rename, so that a failed run never leaves a
/// half-written file under the final name.
pub(crate) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).at(dir)?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, bytes).at(&tmp)?;
    std::fs::rename(&tmp, path).at(path)
}
