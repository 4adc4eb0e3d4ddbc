//! A third co-simulation master, on the `fmi` crate (rust-fmi 0.8, import side): it reads a
//! scenario sidecar `dist/<id>.json`, loads the FMUs it names, applies the sidecar's
//! `parameters` (typed by the model descriptions), and runs the loop with exactly the coupling
//! of the harness master (`python/excavator_fmu/master.py`):
//!
//! 1. every component in `coupling_order`: instantiate, `fmi2SetupExperiment(start, stop)`,
//!    parameters; then `fmi2EnterInitializationMode` for all;
//! 2. one pass over `coupling_order` setting each component's connected inputs from its sources'
//!    current outputs; then `fmi2ExitInitializationMode` for all;
//! 3. record the axes at `t0`;
//! 4. macro step k (`t = start + k h`): for each component in `coupling_order`, set its inputs
//!    from the *latest* outputs of their sources, then `fmi2DoStep(t, h)`; after all stepped,
//!    record at `t + h` (Gauss-Seidel).
//!
//! The metrics are those of `python/excavator_fmu/metrics.py` over every recorded point, `t0`
//! included: `e = measured - reference`, max |e|, mean |e|, RMSE.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;
use serde_json::Value as Json;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// max |e|, mean |e| and RMSE of one axis.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AxisMetrics {
    pub max_abs_error: f64,
    pub mean_abs_error: f64,
    pub rmse: f64,
}

/// The result of one scenario run.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Run {
    pub scenario: String,
    pub steps: usize,
    pub metrics: BTreeMap<String, AxisMetrics>,
    /// The recorded (reference, measured) series per axis, t0 included.
    #[serde(skip)]
    pub series: BTreeMap<String, (Vec<f64>, Vec<f64>)>,
}

pub fn axis_metrics(reference: &[f64], measured: &[f64]) -> AxisMetrics {
    let e: Vec<f64> = measured.iter().zip(reference).map(|(y, r)| y - r).collect();
    let n = e.len() as f64;
    AxisMetrics {
        max_abs_error: e.iter().fold(0.0, |m, x| m.max(x.abs())),
        mean_abs_error: e.iter().map(|x| x.abs()).sum::<f64>() / n,
        rmse: (e.iter().map(|x| x * x).sum::<f64>() / n).sqrt(),
    }
}

struct Component {
    name: String,
    import: Fmi2Import,
}

fn split(q: &str) -> Result<(&str, &str), String> {
    q.split_once('.')
        .ok_or_else(|| format!("expected 'component.variable', got {q:?}"))
}

fn text<'a>(j: &'a Json, key: &str) -> Result<&'a str, String> {
    j[key]
        .as_str()
        .ok_or_else(|| format!("sidecar: '{key}' missing or not a string"))
}

fn number(j: &Json, key: &str) -> Result<f64, String> {
    j[key]
        .as_f64()
        .ok_or_else(|| format!("sidecar: '{key}' missing or not a number"))
}

impl Component {
    /// (value reference, element) of a variable.
    fn var(&self, name: &str) -> Result<(u32, &ScalarVariableElement, &Causality), String> {
        self.import
            .model_description()
            .get_model_variables()
            .find(|sv| sv.name == name)
            .map(|sv| (sv.value_reference, &sv.elem, &sv.causality))
            .ok_or_else(|| format!("{}: no variable {name:?}", self.name))
    }
}

fn err(what: &str, e: impl std::fmt::Debug) -> String {
    format!("{what}: {e:?}")
}

/// The FMU file of a component: the sidecar's `fmus` entry, else `<identifier>.fmu`, next to
/// the sidecar.
fn fmu_file(sidecar: &Path, j: &Json, name: &str, identifier: &str) -> PathBuf {
    let dir = sidecar.parent().unwrap_or(Path::new("."));
    match j["fmus"][name].as_str() {
        Some(f) => dir.join(f),
        None => dir.join(format!("{identifier}.fmu")),
    }
}

fn apply_parameter(
    comp: &Component,
    inst: &mut InstanceCS,
    var: &str,
    value: &Json,
) -> Result<(), String> {
    let (vr, elem, causality) = comp.var(var)?;
    if !matches!(causality, Causality::Parameter | Causality::Input) {
        return Err(format!(
            "{}.{var}: causality {causality:?} cannot be set",
            comp.name
        ));
    }
    let what = format!("{}.{var} = {value}", comp.name);
    match elem {
        ScalarVariableElement::Real(_) => {
            let x = value
                .as_f64()
                .ok_or_else(|| format!("{what}: not a number"))?;
            Common::set_real(inst, &[vr], &[x]).map_err(|e| err(&what, e))?;
        }
        ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
            let x = value
                .as_i64()
                .and_then(|x| i32::try_from(x).ok())
                .ok_or_else(|| format!("{what}: not an integer"))?;
            Common::set_integer(inst, &[vr], &[x]).map_err(|e| err(&what, e))?;
        }
        ScalarVariableElement::Boolean(_) => {
            let x = value
                .as_bool()
                .ok_or_else(|| format!("{what}: not a boolean"))?;
            Common::set_boolean(inst, &[vr], &[i32::from(x)]).map_err(|e| err(&what, e))?;
        }
        ScalarVariableElement::String => {
            let s = value
                .as_str()
                .ok_or_else(|| format!("{what}: not a string"))?;
            let c = std::ffi::CString::new(s).map_err(|e| err(&what, e))?;
            Common::set_string(inst, &[vr], &[c]).map_err(|e| err(&what, e))?;
        }
    }
    Ok(())
}

/// One connection, by component index: source (component, vr) -> target vr.
struct Link {
    source: usize,
    source_vr: u32,
    target_vr: u32,
}

fn transfer(insts: &mut [InstanceCS], target: usize, links: &[Link]) -> Result<(), String> {
    for link in links {
        let mut v = [0.0];
        Common::get_real(&mut insts[link.source], &[link.source_vr], &mut v)
            .map_err(|e| err("fmi2GetReal (connection source)", e))?;
        Common::set_real(&mut insts[target], &[link.target_vr], &v)
            .map_err(|e| err("fmi2SetReal (connection target)", e))?;
    }
    Ok(())
}

/// Runs the scenario of the sidecar `path`.
pub fn run_scenario(path: &Path) -> Result<Run, String> {
    let text_in = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let j: Json = serde_json::from_str(&text_in).map_err(|e| format!("{}: {e}", path.display()))?;
    let id = text(&j, "id")?.to_owned();
    let (start, stop, h) = (
        number(&j, "start_time")?,
        number(&j, "stop_time")?,
        number(&j, "step")?,
    );
    let n = ((stop - start) / h).round() as usize;
    if n == 0 || (n as f64 * h - (stop - start)).abs() > 1e-9 * stop.abs().max(1.0) {
        return Err(format!("{id}: the horizon is not a whole number of steps"));
    }
    let order: Vec<String> = j["coupling_order"]
        .as_array()
        .ok_or("sidecar: no coupling_order")?
        .iter()
        .map(|v| {
            v.as_str()
                .map(str::to_owned)
                .ok_or("coupling_order: not a string")
        })
        .collect::<Result<_, _>>()?;

    let mut comps = Vec::new();
    for name in &order {
        let identifier = j["components"][name.as_str()]
            .as_str()
            .ok_or_else(|| format!("coupling_order names {name:?}, not a component"))?;
        let file = fmu_file(path, &j, name, identifier);
        let import =
            fmi::import::from_path(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        comps.push(Component {
            name: name.clone(),
            import,
        });
    }
    let index = |name: &str| {
        order
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| format!("unknown component {name:?}"))
    };

    let mut insts = Vec::new();
    for comp in &comps {
        let mut inst = comp
            .import
            .instantiate_cs(&comp.name, false, true)
            .map_err(|e| err(&format!("{}: fmi2Instantiate", comp.name), e))?;
        Common::setup_experiment(&mut inst, None, start, Some(stop))
            .map_err(|e| err(&format!("{}: fmi2SetupExperiment", comp.name), e))?;
        if let Some(params) = j["parameters"][comp.name.as_str()].as_object() {
            for (var, value) in params {
                apply_parameter(comp, &mut inst, var, value)?;
            }
        }
        insts.push(inst);
    }

    let mut links: Vec<Vec<Link>> = (0..comps.len()).map(|_| Vec::new()).collect();
    for c in j["connections"]
        .as_array()
        .ok_or("sidecar: no connections")?
    {
        let (from, to) = (
            c[0].as_str().ok_or("connection: not a string")?,
            c[1].as_str().ok_or("connection: not a string")?,
        );
        let ((sc, sv), (tc, tv)) = (split(from)?, split(to)?);
        let (si, ti) = (index(sc)?, index(tc)?);
        let (svr, selem, scaus) = comps[si].var(sv)?;
        let (tvr, telem, tcaus) = comps[ti].var(tv)?;
        if !matches!(scaus, Causality::Output) || !matches!(tcaus, Causality::Input) {
            return Err(format!(
                "connection {from} -> {to}: expected output -> input"
            ));
        }
        if !matches!(selem, ScalarVariableElement::Real(_))
            || !matches!(telem, ScalarVariableElement::Real(_))
        {
            return Err(format!("connection {from} -> {to}: only Real is supported"));
        }
        links[ti].push(Link {
            source: si,
            source_vr: svr,
            target_vr: tvr,
        });
    }

    for inst in insts.iter_mut() {
        Common::enter_initialization_mode(inst)
            .map_err(|e| err("fmi2EnterInitializationMode", e))?;
    }
    for (i, l) in links.iter().enumerate() {
        transfer(&mut insts, i, l)?;
    }
    for inst in insts.iter_mut() {
        Common::exit_initialization_mode(inst).map_err(|e| err("fmi2ExitInitializationMode", e))?;
    }

    // The axes: (name, (component, vr) of reference and measured), and their time windows.
    let mut axes = Vec::new();
    let mut windows: BTreeMap<String, (f64, f64)> = BTreeMap::new();
    for ax in j["axes"].as_array().ok_or("sidecar: no axes")? {
        let name = text(ax, "name")?.to_owned();
        if let Some(w) = ax.get("window") {
            let pair = w
                .as_array()
                .and_then(|w| Some((w.first()?.as_f64()?, w.get(1)?.as_f64()?)))
                .ok_or_else(|| format!("sidecar: axis {name}: window is not [from, to]"))?;
            windows.insert(name.clone(), pair);
        }
        let mut ends = Vec::new();
        for key in ["reference", "measured"] {
            let (c, v) = split(text(ax, key)?)?;
            let ci = index(c)?;
            ends.push((ci, comps[ci].var(v)?.0));
        }
        axes.push((name, ends[0], ends[1]));
    }
    let mut series: BTreeMap<String, (Vec<f64>, Vec<f64>)> = axes
        .iter()
        .map(|(name, ..)| {
            (
                name.clone(),
                (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1)),
            )
        })
        .collect();
    let mut sample = |insts: &mut [InstanceCS]| -> Result<(), String> {
        for (name, (rc, rvr), (mc, mvr)) in &axes {
            let (mut r, mut y) = ([0.0], [0.0]);
            Common::get_real(&mut insts[*rc], &[*rvr], &mut r).map_err(|e| err("record", e))?;
            Common::get_real(&mut insts[*mc], &[*mvr], &mut y).map_err(|e| err("record", e))?;
            let s = series.get_mut(name).expect("every axis has a series");
            s.0.push(r[0]);
            s.1.push(y[0]);
        }
        Ok(())
    };

    sample(&mut insts)?;
    for k in 0..n {
        // As numpy's `start + h * arange(n + 1)` in the harness master.
        let t = start + h * k as f64;
        for i in 0..insts.len() {
            transfer(&mut insts, i, &links[i])?;
            insts[i]
                .do_step(t, h, true)
                .map_err(|e| err(&format!("{}: fmi2DoStep({t}, {h})", order[i]), e))?;
        }
        sample(&mut insts)?;
    }
    for inst in insts.iter_mut() {
        let _ = Common::terminate(inst);
    }
    drop(insts);

    // A windowed axis: the samples at `start + h k` inside `[from, to]` (inclusive, to the
    // harness's tolerance).
    let tol = 1e-9 * start.abs().max((start + h * n as f64).abs()).max(1.0);
    let metrics = series
        .iter()
        .map(|(name, (r, y))| {
            let keep: Vec<usize> = (0..r.len())
                .filter(|&k| {
                    windows.get(name).is_none_or(|&(from, to)| {
                        let t = start + h * k as f64;
                        t >= from - tol && t <= to + tol
                    })
                })
                .collect();
            let r: Vec<f64> = keep.iter().map(|&k| r[k]).collect();
            let y: Vec<f64> = keep.iter().map(|&k| y[k]).collect();
            (name.clone(), axis_metrics(&r, &y))
        })
        .collect();
    Ok(Run {
        scenario: id,
        steps: n,
        metrics,
        series,
    })
}
