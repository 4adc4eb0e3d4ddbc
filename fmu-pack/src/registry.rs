//! The one list of models that become FMUs.
//!
//! An [`Entry`] is everything the packer needs from a model type, built by the generic
//! [`entry`]; [`models`] lists them all. Adding a model to the project is one line there: its
//! FMU library (`<crate>/fmus/<identifier>.rs` and the crate's `[[example]]`) is generated from
//! that line ([`crate::libraries`]).

use crate::{Error, Result};
use fmu_core::describe;
use fmu_core::host::Component;
use fmu_core::{Causality, Kind, Model, ModelInfo, Var, VariableSet};
use std::path::{Path, PathBuf};

/// A registered model: its static facts, its declarations and its writers.
#[derive(Clone)]
pub struct Entry {
    pub info: ModelInfo,
    /// The model type's path, `<crate>::<module>::<Type>` (for the generated FMU library).
    pub type_path: &'static str,
    /// The declarations in value-reference order.
    pub decls: &'static [Var],
    /// The folder (relative to the workspace root) whose files become the FMU's `resources/`,
    /// used only when it exists.
    pub resources: PathBuf,
    description: fn(Option<&Path>) -> String,
    description3: fn(Option<&Path>) -> String,
    documentation: fn() -> String,
    host: HostFn,
    check: fn() -> std::result::Result<(), String>,
}

impl std::fmt::Debug for Entry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Entry")
            .field("identifier", &self.info.identifier)
            .field("resources", &self.resources)
            .finish_non_exhaustive()
    }
}

/// Makes an in-process instance of the model ([`fmu_core::host`]): instance name, resource
/// folder, debug logging on.
pub type HostFn = fn(&str, Option<&Path>, bool) -> std::result::Result<Box<dyn Component>, String>;

/// The registry entry of model `M`, whose resource files (if any) are in
/// `<crate>/resources/<identifier>/` of the crate that defines it (`fmu-plant` or
/// `fmu-controller`).
pub fn entry<M: Model + 'static>() -> Entry {
    let type_path = std::any::type_name::<M>();
    let crate_dir = crate_dir(type_path);
    entry_with_resources::<M>(&format!("{crate_dir}/resources"))
}

/// The workspace folder of the crate that defines the type at `type_path`: its first path
/// segment with `-` for `_` (`fmu_plant::servo002::Servo002` is in `fmu-plant`).
pub fn crate_dir(type_path: &str) -> String {
    type_path
        .split("::")
        .next()
        .unwrap_or(type_path)
        .replace('_', "-")
}

/// The registry entry of model `M`, whose resource files (if any) are in
/// `<resources_dir>/<identifier>/` (relative to the workspace root).
pub fn entry_with_resources<M: Model + 'static>(resources_dir: &str) -> Entry {
    Entry {
        info: M::INFO,
        type_path: std::any::type_name::<M>(),
        decls: <M::Var as VariableSet>::DECLS,
        resources: Path::new(resources_dir).join(M::INFO.identifier),
        description: describe::model_description_with::<M>,
        description3: describe::fmi3::model_description_with::<M>,
        documentation: describe::documentation_html::<M>,
        host: fmu_core::host::host::<M>,
        check: describe::check_declarations::<M>,
    }
}

impl Entry {
    /// The `modelIdentifier`.
    pub fn identifier(&self) -> &'static str {
        self.info.identifier
    }
    /// The `modelDescription.xml` text. The model's initialisation is run with its resource
    /// files from the workspace this binary was built from, to find which inputs its initial
    /// unknowns read.
    pub fn model_description(&self) -> String {
        (self.description)(self.resource_dir(&crate::default_root()).as_deref())
    }
    /// The FMI 3.0 `modelDescription.xml` text (of `dist/fmi3/<identifier>.fmu`), from the
    /// same declaration and with the same dependencies as [`Entry::model_description`].
    pub fn model_description3(&self) -> String {
        (self.description3)(self.resource_dir(&crate::default_root()).as_deref())
    }
    /// The `documentation/index.html` text.
    pub fn documentation(&self) -> String {
        (self.documentation)()
    }
    pub fn guid(&self) -> String {
        fmu_core::vars::guid(self.info.identifier, self.decls)
    }
    /// What the FMI standard would reject in the declaration.
    pub fn check(&self) -> Result<()> {
        (self.check)().map_err(Error)
    }
    /// An in-process instance named `name`, with the model's resource folder under `root` and
    /// debug logging on or off.
    pub fn host(&self, name: &str, root: &Path, logging_on: bool) -> Result<Box<dyn Component>> {
        let resources = self.resource_dir(root);
        (self.host)(name, resources.as_deref(), logging_on).map_err(|e| {
            Error(format!(
                "{name} ({}): the instantiation failed: {e}",
                self.identifier()
            ))
        })
    }
    /// A variable by name.
    pub fn var(&self, name: &str) -> Option<&'static Var> {
        self.decls.iter().find(|d| d.name == name)
    }
    /// The resource folder under `root`, when it exists.
    pub fn resource_dir(&self, root: &Path) -> Option<PathBuf> {
        let dir = root.join(&self.resources);
        dir.is_dir().then_some(dir)
    }
    /// Names of the variables with the given causality, for error messages.
    pub fn names_with(&self, causality: Causality) -> Vec<&'static str> {
        self.decls
            .iter()
            .filter(|d| d.causality == causality)
            .map(|d| d.name)
            .collect()
    }
}

/// Lower-case FMI type name, as used in the JSON sidecar.
pub fn kind_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "real",
        Kind::Integer => "integer",
        Kind::Boolean => "boolean",
        Kind::String => "string",
    }
}

/// Every model that becomes an FMU.
pub fn models() -> Vec<Entry> {
    vec![
        entry::<fmu_plant::servo002::Servo002>(),
        entry::<fmu_controller::servo002_pid::Servo002Pid>(),
        entry::<fmu_controller::servo002_blbac::Servo002Blbac>(),
        entry::<fmu_controller::servo002_ac::Servo002Ac>(),
        entry::<fmu_controller::reference::Reference>(),
        entry::<fmu_plant::cyl004::Cyl004>(),
        entry::<fmu_plant::excavator000::Excavator000>(),
        entry::<fmu_plant::boom003::Boom003>(),
        entry::<fmu_controller::boom003_arc::Boom003Arc>(),
        entry::<fmu_controller::boom003_pid::Boom003Pid>(),
        entry::<fmu_plant::manip001::Manip001>(),
        entry::<fmu_controller::manip001_pi::Manip001Pi>(),
        entry::<fmu_controller::manip001_ppc::Manip001Ppc>(),
        entry::<fmu_controller::manip001_ac::Manip001Ac>(),
        entry::<fmu_controller::cyl004_fl::Cyl004Fl>(),
        entry::<fmu_controller::cyl004_fl::Cyl004FlNn>(),
        entry::<fmu_controller::cyl004_pid::Cyl004Pid>(),
        entry::<fmu_controller::cyl004_pid::Cyl004PidFf>(),
        entry::<fmu_controller::oil_temperature::OilTemperature>(),
        entry::<fmu_controller::excavator000_tsblf::Excavator000Tsblf>(),
        entry::<fmu_controller::excavator000_tsblf::Excavator000Tlblf>(),
        entry::<fmu_controller::excavator000_tsblf::Excavator000Smc>(),
        entry::<fmu_controller::joint_reference::JointReference>(),
        entry::<fmu_controller::pressure_adapter::PressureAdapter>(),
    ]
}

/// The entry with this identifier.
pub fn find<'a>(models: &'a [Entry], identifier: &str) -> Option<&'a Entry> {
    models.iter().find(|e| e.identifier() == identifier)
}

/// Checks the registry as a whole: unique identifiers, clean declarations.
pub fn check(models: &[Entry]) -> Result<()> {
    let mut problems = Vec::new();
    for (i, e) in models.iter().enumerate() {
        if models[..i].iter().any(|o| o.identifier() == e.identifier()) {
            problems.push(format!(
                "model identifier {:?} is registered twice",
                e.identifier()
            ));
        }
        if let Err(err) = e.check() {
            problems.push(err.0);
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error(problems.join("\n")))
    }
}
