//! The in-process master: runs a scenario straight from its file, with every component an
//! in-process instance of its registered model ([`fmu_core::host`]: the same FMI functions
//! the FMU's library exports, without building, zipping or loading one), and computes the
//! harness's metrics ([`crate::metrics`]).
//!
//! The coupling is the harness master's (`python/excavator_fmu/master.py`), call for call:
//!
//! 1. every component in `coupling_order`: instantiate, `fmi2SetupExperiment(start, stop)`,
//!    its parameters (then the overrides); then `fmi2EnterInitializationMode` for all;
//! 2. one pass over `coupling_order` setting each component's connected inputs from its
//!    sources' current outputs (one `fmi2SetReal` per component, in the order of the
//!    connections); then `fmi2ExitInitializationMode` for all;
//! 3. the recorded signals at t0;
//! 4. macro step k, t = start + k h: for each component in `coupling_order`, its inputs from
//!    the latest outputs of their sources, then `fmi2DoStep(t, h)`; after all, the signals at
//!    t + h (Gauss-Seidel).
//!
//! [`Setup`] changes a run without touching the file: overrides, extra recorded signals
//! (any Real or Integer variable), a shorter stop time, the models' events in the run's log,
//! and Jacobi coupling instead (every component steps on the outputs of the previous
//! communication point, as libcosim does, with the scenario's `jacobi_parameters`).
//!
//! `tests/conformance/test_third_master.py` holds its metrics equal to the harness's on every
//! scenario; `fmu-pack/tests/closed_loops.rs` and `digests.rs` are the controllers' Rust
//! closed-loop tests on it.

use crate::metrics::{axis_metrics, Signals};
use crate::registry::{self, Entry};
use crate::scenario::{Bound, Param, Scenario};
use crate::{Error, Result};
use fmu_core::ffi::{fmi2Status, fmi2Warning};
use fmu_core::host::Component;
use fmu_core::{Causality, Kind, Var};
use std::collections::BTreeMap;
use std::path::Path;

/// How to run: overrides, extra signals, coupling, logging.
#[derive(Debug, Clone, Default)]
pub struct Setup {
    /// (component, variable, value) applied after the scenario's parameters.
    pub overrides: Vec<(String, String, Param)>,
    /// Signals (`component.variable`, Real or Integer) recorded besides the axes'.
    pub extra: Vec<String>,
    /// Jacobi coupling (every component steps on the outputs of the previous communication
    /// point, as libcosim), with the scenario's `jacobi_parameters` applied before the
    /// overrides; otherwise the harness's Gauss-Seidel order.
    pub jacobi: bool,
    /// Debug logging on in every instance, so that the run's log holds the models' events.
    pub log_events: bool,
    /// A stop time before the scenario's (s), for a shorter run.
    pub stop_time: Option<f64>,
    /// A communication step other than the scenario's (s), for as many steps: the run ends at
    /// `start + n step` (the experiment's stop time moves with it). A step perturbed in its
    /// last bits shows how far a loop amplifies a master's time arithmetic.
    pub step: Option<f64>,
}

impl Setup {
    /// Overrides given as (component, variable, value).
    pub fn with(mut self, component: &str, variable: &str, value: Param) -> Setup {
        self.overrides
            .push((component.to_owned(), variable.to_owned(), value));
        self
    }
    /// Runs to `stop` (s) instead of the scenario's stop time.
    pub fn until(mut self, stop: f64) -> Setup {
        self.stop_time = Some(stop);
        self
    }
    /// Extra recorded signals.
    pub fn record(mut self, signals: &[&str]) -> Setup {
        self.extra.extend(signals.iter().map(|s| s.to_string()));
        self
    }
}

/// A recorded run.
#[derive(Debug, Clone)]
pub struct Run {
    /// The scenario's id.
    pub scenario: String,
    /// The communication points, t0 included (s).
    pub time: Vec<f64>,
    /// Each recorded signal (`component.variable`), one value per communication point.
    pub signals: BTreeMap<String, Vec<f64>>,
    /// What the instances logged, as (component, record), in order.
    pub log: Vec<(String, fmu_core::host::LogRecord)>,
}

impl Signals for Run {
    fn time(&self) -> &[f64] {
        &self.time
    }
    fn signal(&self, name: &str) -> Option<&[f64]> {
        self.signals.get(name).map(|s| s.as_slice())
    }
}

impl Run {
    /// {axis: {metric: value}} for every axis of `sc`, as the harness computes them.
    pub fn metrics(&self, sc: &Scenario) -> Result<BTreeMap<String, BTreeMap<String, f64>>> {
        sc.axes
            .iter()
            .map(|a| Ok((a.name.clone(), axis_metrics(self, a).map_err(Error)?)))
            .collect()
    }
    /// One recorded signal.
    pub fn signal(&self, name: &str) -> &[f64] {
        self.signals
            .get(name)
            .unwrap_or_else(|| panic!("{name} was not recorded"))
    }
}

/// The number of macro steps: the horizon must be a whole number of steps (as the harness).
pub fn n_steps(sc: &Scenario) -> Result<usize> {
    let span = sc.stop_time - sc.start_time;
    let n = (span / sc.step).round();
    if n <= 0.0 || (n * sc.step - span).abs() > 1e-9 * sc.stop_time.abs().max(1.0) {
        return Err(Error(format!(
            "{}: stop_time - start_time = {span} is not a positive whole number of steps of {}",
            sc.id, sc.step
        )));
    }
    Ok(n as usize)
}

/// The axes' signals (reference, measured, bounds that are signals, plotted, commands), then
/// `extra`, without duplicates, in order (the harness's `recorded_signals`).
pub fn recorded_signals(sc: &Scenario, extra: &[String]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    let mut add = |n: &String| {
        if !names.contains(n) {
            names.push(n.clone());
        }
    };
    for a in &sc.axes {
        add(&a.reference);
        add(&a.measured);
        for b in [&a.lower, &a.upper].into_iter().flatten() {
            if let Bound::Signal(s) = b {
                add(s);
            }
        }
        a.plot.iter().chain(&a.commands).for_each(&mut add);
    }
    extra.iter().for_each(add);
    names
}

struct Instance {
    name: String,
    c: Box<dyn Component>,
}

impl Instance {
    fn var(&self, var: &str) -> Result<(u32, &'static Var)> {
        self.c
            .decls()
            .iter()
            .enumerate()
            .find(|(_, d)| d.name == var)
            .map(|(vr, d)| (vr as u32, d))
            .ok_or_else(|| {
                Error(format!(
                    "{}: {} has no variable {var:?}",
                    self.name,
                    self.c.identifier()
                ))
            })
    }
    /// An error unless `status` is OK or a warning, with the instance's latest messages.
    fn ok(&mut self, status: fmi2Status, what: &str) -> Result<()> {
        if status <= fmi2Warning {
            return Ok(());
        }
        let log: Vec<String> = self
            .c
            .take_log()
            .into_iter()
            .filter(|r| r.status > fmi2Warning)
            .map(|r| r.message)
            .collect();
        Err(Error(format!(
            "{}: {what} returned status {status}; log: {}",
            self.name,
            log.join(" | ")
        )))
    }
    fn set(&mut self, var: &str, value: &Param) -> Result<()> {
        let (vr, d) = self.var(var)?;
        if !matches!(d.causality, Causality::Parameter | Causality::Input) {
            return Err(Error(format!(
                "{}.{var}: causality {:?} cannot be set",
                self.name, d.causality
            )));
        }
        let status = match (value, d.kind) {
            (Param::Real(x), Kind::Real) => self.c.set_real(&[vr], &[*x]),
            (Param::Integer(x), Kind::Integer) => self.c.set_integer(&[vr], &[*x]),
            (Param::Integer(x), Kind::Real) => self.c.set_real(&[vr], &[f64::from(*x)]),
            (Param::Boolean(x), Kind::Boolean) => self.c.set_boolean(&[vr], &[*x]),
            (Param::String(x), Kind::String) => self.c.set_string(&[vr], &[x.as_str()]),
            (v, k) => {
                return Err(Error(format!(
                    "{}.{var}: a {:?} value for a {k:?} variable",
                    self.name,
                    v.kind()
                )))
            }
        };
        self.ok(status, &format!("setting {var}"))
    }
}

/// Reads a list of Real variables, each (instance, value reference), with one `fmi2GetReal`
/// per instance (in the order the instances first appear), into `values` in list order.
struct Gather {
    groups: Vec<Group>,
    values: Vec<f64>,
}

/// One instance's share of a [`Gather`].
struct Group {
    inst: usize,
    vrs: Vec<u32>,
    /// Where each value goes in the gather's `values`.
    positions: Vec<usize>,
    buf: Vec<f64>,
}

impl Gather {
    fn new(items: &[(usize, u32)]) -> Gather {
        let mut groups: Vec<Group> = Vec::new();
        for (pos, &(inst, vr)) in items.iter().enumerate() {
            match groups.iter_mut().find(|g| g.inst == inst) {
                Some(g) => {
                    g.vrs.push(vr);
                    g.positions.push(pos);
                    g.buf.push(0.0);
                }
                None => groups.push(Group {
                    inst,
                    vrs: vec![vr],
                    positions: vec![pos],
                    buf: vec![0.0],
                }),
            }
        }
        Gather {
            groups,
            values: vec![0.0; items.len()],
        }
    }

    fn read(&mut self, insts: &mut [Instance]) -> Result<()> {
        for g in &mut self.groups {
            let status = insts[g.inst].c.get_real(&g.vrs, &mut g.buf);
            insts[g.inst].ok(status, "fmi2GetReal")?;
            for (&p, &x) in g.positions.iter().zip(&g.buf) {
                self.values[p] = x;
            }
        }
        Ok(())
    }
}

/// The connected inputs of one component: its sources' outputs, read in one call per source,
/// and its value references in the order of the connections.
struct Transfer {
    sources: Gather,
    target_vrs: Vec<u32>,
}

fn split(q: &str) -> Result<(&str, &str)> {
    q.split_once('.')
        .ok_or_else(|| Error(format!("expected 'component.variable', got {q:?}")))
}

/// Runs `sc` in-process and records its axes' signals plus `extra` at every communication
/// point. `overrides` (component, variable, value) are applied after the scenario's
/// parameters. Resource folders are found under `root` (the workspace).
pub fn run(
    sc: &Scenario,
    models: &[Entry],
    root: &Path,
    overrides: &[(String, String, Param)],
    extra: &[String],
) -> Result<Run> {
    let setup = Setup {
        overrides: overrides.to_vec(),
        extra: extra.to_vec(),
        ..Setup::default()
    };
    run_with(sc, models, root, &setup)
}

/// Runs `sc` in-process as `setup` says (see [`run`] and [`Setup`]).
pub fn run_with(sc: &Scenario, models: &[Entry], root: &Path, setup: &Setup) -> Result<Run> {
    let (overrides, extra) = (&setup.overrides, &setup.extra);
    let shortened;
    let sc = match setup.stop_time {
        Some(stop) if stop < sc.stop_time => {
            shortened = {
                let mut s = sc.clone();
                s.stop_time = stop;
                s
            };
            &shortened
        }
        Some(stop) if stop > sc.stop_time => {
            return Err(Error(format!(
                "{}: a stop time of {stop} s is past the scenario's {} s",
                sc.id, sc.stop_time
            )))
        }
        _ => sc,
    };
    let n = n_steps(sc)?;
    let h = match setup.step {
        Some(h) if !(h.is_finite() && h > 0.0) => {
            return Err(Error(format!("{}: a step of {h} s is not > 0", sc.id)))
        }
        Some(h) => h,
        None => sc.step,
    };
    let stop_time = if setup.step.is_some() {
        sc.start_time + h * n as f64
    } else {
        sc.stop_time
    };
    let mut insts: Vec<Instance> = Vec::new();
    for name in &sc.coupling_order {
        let comp = sc
            .components
            .iter()
            .find(|c| &c.name == name)
            .ok_or_else(|| Error(format!("coupling_order names {name:?}, not a component")))?;
        let entry = registry::find(models, &comp.model)
            .ok_or_else(|| Error(format!("{name}: model {:?} is not registered", comp.model)))?;
        let mut inst = Instance {
            name: name.clone(),
            c: entry.host(name, root, setup.log_events)?,
        };
        let status = inst.c.setup_experiment(sc.start_time, Some(stop_time));
        inst.ok(status, "fmi2SetupExperiment")?;
        for (var, value) in &comp.parameters {
            inst.set(var, value)?;
        }
        if setup.jacobi {
            for (_, var, value) in sc.jacobi_parameters.iter().filter(|(c, _, _)| c == name) {
                inst.set(var, value)?;
            }
        }
        for (_, var, value) in overrides.iter().filter(|(c, _, _)| c == name) {
            inst.set(var, value)?;
        }
        insts.push(inst);
    }
    for (c, _, _) in overrides {
        if !sc.coupling_order.contains(c) {
            return Err(Error(format!("override of {c:?}: no such component")));
        }
    }
    let order: Vec<String> = insts.iter().map(|i| i.name.clone()).collect();
    let index = |name: &str| {
        order
            .iter()
            .position(|i| i == name)
            .ok_or_else(|| Error(format!("no component {name:?}")))
    };
    // Per target: its sources (instance, value reference) and its inputs, in connection order.
    let mut sources: Vec<Vec<(usize, u32)>> = vec![Vec::new(); insts.len()];
    let mut inputs: Vec<Vec<u32>> = vec![Vec::new(); insts.len()];
    for conn in &sc.connections {
        let ((sc_name, sv), (tc_name, tv)) = (split(&conn.from)?, split(&conn.to)?);
        let (si, ti) = (index(sc_name)?, index(tc_name)?);
        let (svr, sd) = insts[si].var(sv)?;
        let (tvr, td) = insts[ti].var(tv)?;
        if sd.causality != Causality::Output || td.causality != Causality::Input {
            return Err(Error(format!(
                "connection {} -> {}: expected output -> input",
                conn.from, conn.to
            )));
        }
        if sd.kind != Kind::Real || td.kind != Kind::Real {
            return Err(Error(format!(
                "connection {} -> {}: only Real is supported",
                conn.from, conn.to
            )));
        }
        sources[ti].push((si, svr));
        inputs[ti].push(tvr);
    }
    let mut transfers: Vec<Transfer> = sources
        .iter()
        .zip(inputs)
        .map(|(s, target_vrs)| Transfer {
            sources: Gather::new(s),
            target_vrs,
        })
        .collect();
    // Reads a component's connected inputs from its sources' current outputs.
    let read = |insts: &mut [Instance], t: &mut Transfer| t.sources.read(insts);
    // Sets them, in one fmi2SetReal.
    let write = |insts: &mut [Instance], t: &Transfer, target: usize| -> Result<()> {
        if t.target_vrs.is_empty() {
            return Ok(());
        }
        let status = insts[target].c.set_real(&t.target_vrs, &t.sources.values);
        insts[target].ok(status, "fmi2SetReal of its inputs")
    };
    for inst in insts.iter_mut() {
        let status = inst.c.enter_initialization_mode();
        inst.ok(status, "fmi2EnterInitializationMode")?;
    }
    for (i, t) in transfers.iter_mut().enumerate() {
        read(&mut insts, t)?;
        write(&mut insts, t, i)?;
    }
    for inst in insts.iter_mut() {
        let status = inst.c.exit_initialization_mode();
        inst.ok(status, "fmi2ExitInitializationMode")?;
    }
    let names = recorded_signals(sc, extra);
    let mut columns: Vec<(usize, u32, Kind)> = Vec::new();
    for q in &names {
        let (c, v) = split(q)?;
        let ci = index(c).map_err(|_| Error(format!("cannot record {q}: no component {c:?}")))?;
        let (vr, d) = insts[ci].var(v)?;
        if !matches!(d.kind, Kind::Real | Kind::Integer) {
            return Err(Error(format!(
                "cannot record {q}: only Real and Integer signals are recorded"
            )));
        }
        columns.push((ci, vr, d.kind));
    }
    let mut data: Vec<Vec<f64>> = vec![Vec::with_capacity(n + 1); names.len()];
    // The Real columns in one call per component; the (few) Integer ones one by one.
    let reals: Vec<usize> = (0..columns.len())
        .filter(|&i| columns[i].2 == Kind::Real)
        .collect();
    let mut gather = Gather::new(
        &reals
            .iter()
            .map(|&i| (columns[i].0, columns[i].1))
            .collect::<Vec<_>>(),
    );
    let mut log = Vec::new();
    let mut sample = |insts: &mut [Instance],
                      log: &mut Vec<(String, fmu_core::host::LogRecord)>|
     -> Result<()> {
        gather.read(insts)?;
        for (&col, &x) in reals.iter().zip(&gather.values) {
            data[col].push(x);
        }
        for (col, &(ci, vr, kind)) in columns.iter().enumerate() {
            if kind == Kind::Integer {
                let mut v = [0];
                let status = insts[ci].c.get_integer(&[vr], &mut v);
                insts[ci].ok(status, "fmi2GetInteger")?;
                data[col].push(f64::from(v[0]));
            }
        }
        for inst in insts.iter_mut() {
            log.extend(
                inst.c
                    .take_log()
                    .into_iter()
                    .map(|r| (inst.name.clone(), r)),
            );
        }
        Ok(())
    };
    sample(&mut insts, &mut log)?;
    let time: Vec<f64> = (0..=n).map(|k| sc.start_time + h * k as f64).collect();
    for &t in &time[..n] {
        if setup.jacobi {
            for t in transfers.iter_mut() {
                read(&mut insts, t)?;
            }
        }
        for (i, tr) in transfers.iter_mut().enumerate() {
            if !setup.jacobi {
                read(&mut insts, tr)?;
            }
            write(&mut insts, tr, i)?;
            let status = insts[i].c.do_step(t, h);
            insts[i].ok(status, &format!("fmi2DoStep at t = {t}"))?;
        }
        sample(&mut insts, &mut log)?;
    }
    for inst in insts.iter_mut() {
        let status = inst.c.terminate();
        inst.ok(status, "fmi2Terminate")?;
    }
    Ok(Run {
        scenario: sc.id.clone(),
        time,
        signals: names.into_iter().zip(data).collect(),
        log,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(id: &str) -> Scenario {
        let models = registry::models();
        crate::scenarios::load(&models)
            .unwrap()
            .into_iter()
            .find(|s| s.id == id)
            .unwrap()
    }

    #[test]
    fn a_scenario_runs_from_its_file_and_records_its_axes() {
        let models = registry::models();
        let sc = scenario("servo_sine_pid");
        let run = run(&sc, &models, &crate::default_root(), &[], &[]).unwrap();
        let n = n_steps(&sc).unwrap();
        assert_eq!(run.time.len(), n + 1);
        let names = recorded_signals(&sc, &[]);
        assert!(!names.is_empty());
        for q in &names {
            assert_eq!(run.signal(q).len(), n + 1, "{q}");
            assert!(run.signal(q).iter().all(|x| x.is_finite()), "{q}");
        }
        let m = run.metrics(&sc).unwrap();
        // The PID tracks the 60 mm sine: the error is small against the amplitude, not zero.
        let mu = m["y"]["mean_abs_error"];
        assert!(mu > 0.0 && mu < 0.006, "{m:?}");
    }

    #[test]
    fn an_override_changes_the_run_and_a_bad_one_is_refused() {
        let models = registry::models();
        let root = crate::default_root();
        let sc = scenario("servo_sine_pid");
        let base = run(&sc, &models, &root, &[], &[])
            .unwrap()
            .metrics(&sc)
            .unwrap();
        let kp = match registry::find(&models, "servo002_pid").and_then(|e| e.var("kp")) {
            Some(d) => match fmu_core::Value::initial(d) {
                fmu_core::Value::Real(x) => x,
                v => panic!("kp is {v:?}"),
            },
            None => panic!("servo002_pid has kp"),
        };
        let half = [("controller".into(), "kp".into(), Param::Real(kp / 2.0))];
        let soft = run(&sc, &models, &root, &half, &[])
            .unwrap()
            .metrics(&sc)
            .unwrap();
        assert!(
            soft["y"]["mean_abs_error"] > base["y"]["mean_abs_error"],
            "{soft:?} {base:?}"
        );
        let wrong = [("controller".into(), "no_such".into(), Param::Real(1.0))];
        let e = run(&sc, &models, &root, &wrong, &[]).unwrap_err().0;
        assert!(e.contains("no variable \"no_such\""), "{e}");
        let output = [("plant".into(), "y".into(), Param::Real(1.0))];
        let e = run(&sc, &models, &root, &output, &[]).unwrap_err().0;
        assert!(e.contains("cannot be set"), "{e}");
    }
}
