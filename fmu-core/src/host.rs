//! An in-process host of a model's FMI 2.0 functions: the same functions a master reaches
//! through the shared library ([`crate::instance`]: state machine, value checks, clamping,
//! feedthrough, initialisation), called directly on a model type, with no library to load and
//! no FMU to unpack. The messages the instance would send to a host's logger are recorded.
//!
//! [`Hosted`] is one instance; [`Component`] is its object-safe face, so that a master can hold
//! instances of different models side by side (`fmu-pack`'s in-process master does).

#![allow(non_upper_case_globals)]

use crate::describe::LOG_CATEGORIES;
use crate::ffi::*;
use crate::instance::{self, new_instance, Api, LogSink, Logger};
use crate::model::Model;
use crate::vars::{Var, VariableSet};
use std::ffi::CString;
use std::marker::PhantomData;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// One message of an instance: what it would have passed to the host's logger.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogRecord {
    /// `fmi2OK` .. `fmi2Fatal`.
    pub status: fmi2Status,
    /// The log category (`logStatusError`, `logEvents`, ...).
    pub category: String,
    /// The message text.
    pub message: String,
}

/// An FMI 2.0 co-simulation instance as a master sees it, whatever its model. Each call
/// returns the FMI status of the function it stands for.
pub trait Component {
    /// The model's `modelIdentifier`.
    fn identifier(&self) -> &'static str;
    /// The model's declarations, in value-reference order.
    fn decls(&self) -> &'static [Var];
    /// `fmi2SetupExperiment` without a tolerance; `stop` is the stop time, if defined.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> fmi2Status;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> fmi2Status;
    /// `fmi2SetReal`; `vrs` and `values` must be of one length (else `fmi2Error`, no call).
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status;
    /// `fmi2GetReal`.
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status;
    /// `fmi2SetInteger`.
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status;
    /// `fmi2GetInteger`.
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    /// `fmi2SetBoolean`.
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> fmi2Status;
    /// `fmi2SetString`.
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> fmi2Status;
    /// `fmi2DoStep(t, h)`.
    fn do_step(&mut self, t: f64, h: f64) -> fmi2Status;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> fmi2Status;
    /// The messages logged since the last call, oldest first.
    fn take_log(&mut self) -> Vec<LogRecord>;
}

/// An instance of model `M`, freed on drop.
pub struct Hosted<M: Model> {
    /// The instance, made by [`new_instance`] and freed only in `drop`.
    c: fmi2Component,
    log: LogSink,
    model: PhantomData<M>,
}

impl<M: Model> Hosted<M> {
    /// `fmi2Instantiate` of a co-simulation instance named `name`, with its resource folder
    /// (if any) and the categories of debug logging all on or all off. The error is the
    /// instantiation's log.
    pub fn instantiate(
        name: &str,
        resources: Option<&Path>,
        logging_on: bool,
    ) -> Result<Hosted<M>, String> {
        let sink: LogSink = Arc::new(Mutex::new(Vec::new()));
        let log = Logger {
            func: None,
            func3: None,
            env: std::ptr::null_mut(),
            name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            enabled: vec![logging_on; LOG_CATEGORIES.len()],
            sink: Some(sink.clone()),
        };
        let guid = crate::vars::guid(M::INFO.identifier, <M::Var as VariableSet>::DECLS);
        let resources = resources.map(|p| Ok(p.to_path_buf()));
        let made = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            new_instance::<M>(
                Api::Fmi2,
                log,
                name,
                fmi2CoSimulation,
                Some(&guid),
                resources,
            )
        }));
        match made {
            Ok(Some(inst)) => Ok(Hosted {
                c: Box::into_raw(inst).cast(),
                log: sink,
                model: PhantomData,
            }),
            Ok(None) => Err(messages(&sink)),
            Err(_) => Err(format!("{}: fmi2Instantiate panicked", M::INFO.identifier)),
        }
    }
}

/// The recorded messages, one per line.
fn messages(sink: &LogSink) -> String {
    sink.lock()
        .map(|r| {
            r.iter()
                .map(|m| m.message.as_str())
                .collect::<Vec<_>>()
                .join("\n")
        })
        .unwrap_or_default()
}

impl<M: Model> Drop for Hosted<M> {
    fn drop(&mut self) {
        // SAFETY: `self.c` is the live component made in `instantiate` and is freed only here,
        // once.
        unsafe { instance::free_instance::<M>(self.c) }
    }
}

/// Calls one FMI function on the hosted instance if the two slices have one length.
macro_rules! paired {
    ($self:ident, $vrs:ident, $vals:ident, $f:path) => {{
        if $vrs.len() != $vals.len() {
            return fmi2Error;
        }
        // SAFETY: `$self.c` is a live component of model M (made in `instantiate`, freed only
        // on drop); both slices hold `$vrs.len()` elements and outlive the call; `&mut self`
        // makes the call the only one on the instance.
        unsafe { $f($self.c, $vrs.as_ptr(), $vrs.len(), $vals.as_ptr() as _) }
    }};
}

impl<M: Model> Component for Hosted<M> {
    fn identifier(&self) -> &'static str {
        M::INFO.identifier
    }
    fn decls(&self) -> &'static [Var] {
        <M::Var as VariableSet>::DECLS
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        let (defined, stop) = match stop {
            Some(s) => (fmi2True, s),
            None => (fmi2False, 0.0),
        };
        // SAFETY: `self.c` is a live component of model M (see `paired!`).
        unsafe { instance::setup_experiment::<M>(self.c, fmi2False, 0.0, start, defined, stop) }
    }
    fn enter_initialization_mode(&mut self) -> fmi2Status {
        // SAFETY: `self.c` is a live component of model M (see `paired!`).
        unsafe { instance::enter_initialization_mode::<M>(self.c) }
    }
    fn exit_initialization_mode(&mut self) -> fmi2Status {
        // SAFETY: `self.c` is a live component of model M (see `paired!`).
        unsafe { instance::exit_initialization_mode::<M>(self.c) }
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        paired!(self, vrs, values, instance::set_real::<M>)
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        if vrs.len() != out.len() {
            return fmi2Error;
        }
        // SAFETY: as in `paired!`; `out` is writable for its length.
        unsafe { instance::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        paired!(self, vrs, values, instance::set_integer::<M>)
    }
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        if vrs.len() != out.len() {
            return fmi2Error;
        }
        // SAFETY: as in `paired!`; `out` is writable for its length.
        unsafe { instance::get_integer::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> fmi2Status {
        let values: Vec<fmi2Boolean> = values
            .iter()
            .map(|&b| if b { fmi2True } else { fmi2False })
            .collect();
        paired!(self, vrs, values, instance::set_boolean::<M>)
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> fmi2Status {
        let Ok(texts) = values
            .iter()
            .map(|s| CString::new(*s))
            .collect::<Result<Vec<_>, _>>()
        else {
            return fmi2Error;
        };
        let ptrs: Vec<fmi2String> = texts.iter().map(|t| t.as_ptr()).collect();
        paired!(self, vrs, ptrs, instance::set_string::<M>)
    }
    fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: `self.c` is a live component of model M (see `paired!`).
        unsafe { instance::do_step::<M>(self.c, t, h, fmi2True) }
    }
    fn terminate(&mut self) -> fmi2Status {
        // SAFETY: `self.c` is a live component of model M (see `paired!`).
        unsafe { instance::terminate::<M>(self.c) }
    }
    fn take_log(&mut self) -> Vec<LogRecord> {
        self.log
            .lock()
            .map(|mut r| std::mem::take(&mut *r))
            .unwrap_or_default()
    }
}

/// A boxed [`Hosted`] instance of `M` (for tables of models).
pub fn host<M: Model + 'static>(
    name: &str,
    resources: Option<&Path>,
    logging_on: bool,
) -> Result<Box<dyn Component>, String> {
    Ok(Box::new(Hosted::<M>::instantiate(
        name, resources, logging_on,
    )?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Ctx, DefaultExperiment, ModelInfo, StepError};
    use crate::vars::Values;
    use serde::{Deserialize, Serialize};

    crate::variables! {
        /// An integrator: y' = k u.
        pub enum V {
            /// Gain.
            k = crate::Var::real(2.0).parameter().range(0.0, 10.0),
            /// Input.
            u = crate::Var::real(0.0).input().range(-1.0, 1.0),
            /// Output.
            y = crate::Var::REAL.output(),
        }
    }

    #[derive(Clone, Serialize, Deserialize)]
    struct Integrator;

    impl Model for Integrator {
        type Var = V;
        const INFO: ModelInfo = ModelInfo {
            identifier: "host_integrator",
            name: "",
            description: "",
            seed: "",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
                tolerance: 0.0,
            },
            state_version: 1,
            documentation: "",
        };
        fn instantiate(_: &Values<V>, _: &mut Ctx<'_>) -> Result<Self, String> {
            Ok(Integrator)
        }
        fn initialize(&mut self, v: &mut Values<V>, _: &mut Ctx<'_>) -> Result<(), String> {
            v.set_real(V::y, 0.0);
            Ok(())
        }
        fn step(
            &mut self,
            v: &mut Values<V>,
            _: f64,
            h: f64,
            _: &mut Ctx<'_>,
        ) -> Result<(), StepError> {
            v.set_real(V::y, v.real(V::y) + h * v.real(V::k) * v.real(V::u));
            Ok(())
        }
    }

    #[test]
    fn an_instance_runs_through_the_librarys_functions_and_logs_into_its_record() {
        let mut c = Hosted::<Integrator>::instantiate("i", None, false).unwrap();
        assert_eq!(c.identifier(), "host_integrator");
        // The state machine is the library's: a step before initialisation is refused.
        assert_eq!(c.do_step(0.0, 0.1), fmi2Error);
        let log = c.take_log();
        assert_eq!(log.len(), 1, "{log:?}");
        assert_eq!(log[0].status, fmi2Error);
        assert!(log[0].message.contains("illegal call sequence"), "{log:?}");
        assert_eq!(c.setup_experiment(0.0, Some(1.0)), fmi2OK);
        // A parameter outside its range is refused, as through the library.
        assert_eq!(c.set_real(&[0], &[20.0]), fmi2Error);
        assert_eq!(c.set_real(&[0], &[3.0]), fmi2OK);
        assert_eq!(c.enter_initialization_mode(), fmi2OK);
        assert_eq!(c.exit_initialization_mode(), fmi2OK);
        // An input past its range is clamped with one warning.
        assert_eq!(c.set_real(&[1], &[1.5]), fmi2Warning);
        assert_eq!(c.do_step(0.0, 0.5), fmi2OK);
        let mut y = [0.0];
        assert_eq!(c.get_real(&[2], &mut y), fmi2OK);
        assert_eq!(y[0], 0.5 * 3.0 * 1.0);
        // Mismatched slices are refused without a call.
        assert_eq!(c.set_real(&[0, 1], &[1.0]), fmi2Error);
        assert_eq!(c.get_real(&[0, 1], &mut y), fmi2Error);
        assert_eq!(c.terminate(), fmi2OK);
        let log = c.take_log();
        assert_eq!(
            log.iter().map(|r| r.status).collect::<Vec<_>>(),
            [fmi2Error, fmi2Warning],
            "{log:?}"
        );
        assert!(c.take_log().is_empty());
    }

    #[test]
    fn a_failed_instantiation_returns_its_log() {
        let e = Hosted::<Integrator>::instantiate("", None, false)
            .err()
            .unwrap();
        assert!(e.contains("instance name is NULL or empty"), "{e}");
    }
}
