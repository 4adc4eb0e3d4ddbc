//! `fmu-pack`: writes the model descriptions, the FMUs and the scenario SSPs.
//!
//! ```text
//! fmu-pack descriptions --out modelDescription     write <identifier>.xml and fmi3/<identifier>.xml
//! fmu-pack descriptions --check modelDescription   exit 1 listing missing/stale files
//! fmu-pack libraries --write [--root .]            <crate>/fmus/<identifier>.rs, [[example]]s
//! fmu-pack libraries --check [--root .]            exit 1 listing missing/stale files
//! fmu-pack build --lib-dir target/release/examples --dist dist [--root .]
//!                                                  dist/<identifier>.fmu, then the scenarios
//! fmu-pack scenarios --dist dist                   dist/<scenario>.ssp and .json
//! fmu-pack scenario FILE.toml --dist dist          one scenario file, checked, to dist/
//! fmu-pack functions                               the scenario files' named functions
//! fmu-pack run [SCENARIO ...]                      in-process runs, metrics as JSON
//! fmu-pack list                                    models and scenarios
//! ```

use fmu_pack::{
    descriptions, families, fmu, libraries, registry, scenario_file, scenarios, ssp, Error,
};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "\
usage:
  fmu-pack descriptions (--out DIR | --check DIR)
  fmu-pack libraries (--write | --check) [--root DIR]
  fmu-pack build --lib-dir DIR --dist DIR [--root DIR]
  fmu-pack scenarios --dist DIR
  fmu-pack scenario FILE.toml --dist DIR
  fmu-pack functions
  fmu-pack run [SCENARIO ...] [--set comp.var=value ...] [--jacobi] [--step H]
  fmu-pack list

  descriptions --out    writes DIR/<identifier>.xml and DIR/fmi3/<identifier>.xml (FMI 2.0, 3.0)
  descriptions --check  exits 1 listing missing, stale or unregistered files in DIR
  libraries --write     writes each model's FMU library target from the registry:
                        <crate>/fmus/<identifier>.rs and its [[example]] in <crate>/Cargo.toml
  libraries --check     exits 1 listing missing, stale or unregistered library targets
  build                 zips DIR/lib<identifier>.so with its description, resources and
                        documentation into dist/<identifier>.fmu and dist/fmi3/<identifier>.fmu
                        (FMI 3.0), then writes the scenarios
  scenarios             writes dist/<scenario>.ssp and dist/<scenario>.json from the FMUs in dist
  scenario              checks one scenario file (any path; format: docs/scenarios.md) against
                        the model declarations and writes its .ssp and .json next to the FMUs
                        in DIR, which must hold every FMU it names
  functions             prints the named functions a scenario file may use (Markdown)
  run                   runs each SCENARIO (an id, or a scenario file's path; default: every
                        scenario) in the in-process master, with --set overrides, and prints
                        one JSON line {id: {'steps': n, 'metrics': {axis: {metric: value}}}}
                        (non-finite values as the strings NaN, Infinity, -Infinity);
                        a scenario that fails is reported on stderr as `fmu-pack run: ID: why`;
                        --jacobi couples as libcosim and ecos do (every component on the
                        previous point's outputs), --step H runs as many steps of H seconds
  --root                the workspace root holding fmu-plant/resources etc. (default: the
                        source tree fmu-pack was built from)";

/// Why a command failed: bad usage (exit 2) or a failure (exit 1).
enum CliError {
    Usage(String),
    Failed(Error),
}

impl From<Error> for CliError {
    fn from(e: Error) -> Self {
        CliError::Failed(e)
    }
}

type Result<T> = std::result::Result<T, CliError>;

fn usage<T>(message: String) -> Result<T> {
    Err(CliError::Usage(message))
}

/// Parsed `--name value` options; every option must be known and given once.
struct Options {
    values: Vec<(String, String)>,
}

impl Options {
    fn parse(args: &[String], known: &[&str]) -> Result<Options> {
        let mut values: Vec<(String, String)> = Vec::new();
        let mut it = args.iter();
        while let Some(arg) = it.next() {
            let Some(name) = arg.strip_prefix("--").filter(|n| known.contains(n)) else {
                return usage(format!("unexpected argument {arg:?}"));
            };
            let Some(value) = it.next() else {
                return usage(format!("--{name} needs a value"));
            };
            if values.iter().any(|(n, _)| n == name) {
                return usage(format!("--{name} given twice"));
            }
            values.push((name.to_owned(), value.clone()));
        }
        Ok(Options { values })
    }
    fn get(&self, name: &str) -> Option<PathBuf> {
        self.values
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| PathBuf::from(v))
    }
    fn require(&self, name: &str) -> Result<PathBuf> {
        self.get(name)
            .ok_or_else(|| CliError::Usage(format!("--{name} is required")))
    }
}

fn cmd_descriptions(args: &[String]) -> Result<bool> {
    let opts = Options::parse(args, &["out", "check"])?;
    let models = registry::models();
    match (opts.get("out"), opts.get("check")) {
        (Some(dir), None) => {
            let (written, removed) = descriptions::write(&models, &dir)?;
            for p in &written {
                println!("wrote {}", p.display());
            }
            for p in &removed {
                println!("removed {}", p.display());
            }
            println!(
                "{} descriptions in {} ({} written, {} removed)",
                models.len(),
                dir.display(),
                written.len(),
                removed.len()
            );
            Ok(true)
        }
        (None, Some(dir)) => {
            let problems = descriptions::check(&models, &dir)?;
            if problems.is_empty() {
                println!(
                    "{} descriptions in {} are current",
                    models.len(),
                    dir.display()
                );
                Ok(true)
            } else {
                for p in &problems {
                    eprintln!("{p}");
                }
                eprintln!(
                    "{} of {} out of date; run `cargo run -p fmu-pack -- descriptions --out {}`",
                    problems.len(),
                    dir.display(),
                    dir.display()
                );
                Ok(false)
            }
        }
        _ => usage("descriptions needs exactly one of --out DIR, --check DIR".to_owned()),
    }
}

fn cmd_libraries(args: &[String]) -> Result<bool> {
    let (mode, rest) = match args.split_first() {
        Some((m, rest)) if m == "--write" || m == "--check" => (m.as_str(), rest),
        _ => return usage("libraries needs --write or --check first".to_owned()),
    };
    let opts = Options::parse(rest, &["root"])?;
    let root = opts.get("root").unwrap_or_else(fmu_pack::default_root);
    let models = registry::models();
    if mode == "--write" {
        let (written, removed) = libraries::write(&models, &root)?;
        for p in &written {
            println!("wrote {}", p.display());
        }
        for p in &removed {
            println!("removed {}", p.display());
        }
        println!(
            "{} FMU library targets under {} ({} files written, {} removed)",
            models.len(),
            root.display(),
            written.len(),
            removed.len()
        );
        return Ok(true);
    }
    let problems = libraries::check(&models, &root)?;
    for p in &problems {
        eprintln!("{p}");
    }
    if problems.is_empty() {
        println!("{} FMU library targets are current", models.len());
    } else {
        eprintln!(
            "{} out of date; run `cargo run -p fmu-pack -- libraries --write`",
            problems.len()
        );
    }
    Ok(problems.is_empty())
}

/// Validates every scenario; all problems in one error.
fn validate_scenarios(
    models: &[registry::Entry],
) -> fmu_pack::Result<Vec<fmu_pack::scenario::Scenario>> {
    let all = scenarios::load(models)?;
    let errors: Vec<String> = all
        .iter()
        .filter_map(|s| s.validate(models).err())
        .map(|e| e.0)
        .collect();
    if errors.is_empty() {
        Ok(all)
    } else {
        Err(Error(errors.join("\n")))
    }
}

fn write_scenarios(models: &[registry::Entry], dist: &Path) -> fmu_pack::Result<()> {
    let all = validate_scenarios(models)?;
    let families = families::load(&all)?;
    // Fail on a broken family before writing anything.
    for f in &families {
        f.validate(&all)?;
    }
    for s in &all {
        ssp::write_scenario(s, models, dist)?;
        println!(
            "wrote {} and {}.json",
            dist.join(s.ssp_file()).display(),
            s.id
        );
    }
    for f in &families {
        println!("wrote {}", f.write(&all, dist)?.display());
    }
    Ok(())
}

fn cmd_build(args: &[String]) -> Result<bool> {
    let opts = Options::parse(args, &["lib-dir", "dist", "root"])?;
    let lib_dir = opts.require("lib-dir")?;
    let dist = opts.require("dist")?;
    let root = opts.get("root").unwrap_or_else(fmu_pack::default_root);
    let models = registry::models();
    registry::check(&models)?;
    // Fail on a broken scenario before spending time on the FMUs.
    validate_scenarios(&models)?;
    let mut failed = Vec::new();
    for m in &models {
        match fmu::build_fmu(m, &lib_dir, &root, &dist) {
            Ok(path) => println!("wrote {}", path.display()),
            Err(e) => failed.push(e.0),
        }
        match fmu::build_fmu3(m, &lib_dir, &root, &dist) {
            Ok(path) => println!("wrote {}", path.display()),
            Err(e) => failed.push(e.0),
        }
    }
    if !failed.is_empty() {
        return Err(Error(failed.join("\n")).into());
    }
    write_scenarios(&models, &dist)?;
    Ok(true)
}

fn cmd_scenarios(args: &[String]) -> Result<bool> {
    let opts = Options::parse(args, &["dist"])?;
    let dist = opts.require("dist")?;
    let models = registry::models();
    registry::check(&models)?;
    write_scenarios(&models, &dist)?;
    Ok(true)
}

fn cmd_scenario(args: &[String]) -> Result<bool> {
    let Some((file, rest)) = args.split_first().filter(|(f, _)| !f.starts_with("--")) else {
        return usage("scenario needs a FILE.toml".to_owned());
    };
    let opts = Options::parse(rest, &["dist"])?;
    let dist = opts.require("dist")?;
    let models = registry::models();
    let s = scenario_file::load(Path::new(file), &models)?;
    s.validate(&models)?;
    ssp::write_scenario(&s, &models, &dist)?;
    println!(
        "wrote {} and {}",
        dist.join(s.ssp_file()).display(),
        dist.join(format!("{}.json", s.id)).display()
    );
    Ok(true)
}

/// A metric value in JSON: a number, or the name of a non-finite one.
fn metric_json(x: f64) -> serde_json::Value {
    if x.is_finite() {
        serde_json::Value::from(x)
    } else if x.is_nan() {
        "NaN".into()
    } else if x > 0.0 {
        "Infinity".into()
    } else {
        "-Infinity".into()
    }
}

/// `comp.var=value`, typed by the component's model declaration.
fn parse_set(
    spec: &str,
    s: &fmu_pack::scenario::Scenario,
    models: &[registry::Entry],
) -> fmu_pack::Result<(String, String, fmu_pack::scenario::Param)> {
    use fmu_pack::scenario::Param;
    let bad = |why: String| Error(format!("--set {spec}: {why}"));
    let (var, value) = spec
        .split_once('=')
        .ok_or_else(|| bad("expected comp.var=value".into()))?;
    let (comp, name) = var
        .split_once('.')
        .ok_or_else(|| bad("expected comp.var=value".into()))?;
    let model = s
        .components
        .iter()
        .find(|c| c.name == comp)
        .map(|c| c.model.as_str())
        .ok_or_else(|| bad(format!("{} has no component {comp:?}", s.id)))?;
    let decl = registry::find(models, model)
        .and_then(|e| e.var(name))
        .ok_or_else(|| bad(format!("{model} has no variable {name:?}")))?;
    let parsed = match decl.kind {
        fmu_core::Kind::Real => value.parse().ok().map(Param::Real),
        fmu_core::Kind::Integer => value.parse().ok().map(Param::Integer),
        fmu_core::Kind::Boolean => match value {
            "true" | "1" => Some(Param::Boolean(true)),
            "false" | "0" => Some(Param::Boolean(false)),
            _ => None,
        },
        fmu_core::Kind::String => Some(Param::String(value.to_owned())),
    };
    let parsed = parsed.ok_or_else(|| bad(format!("{value:?} is not a {:?} value", decl.kind)))?;
    Ok((comp.to_owned(), name.to_owned(), parsed))
}

fn cmd_run(args: &[String]) -> Result<bool> {
    let (mut wanted, mut sets) = (Vec::new(), Vec::new());
    let mut setup = fmu_pack::master::Setup::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--set" {
            let Some(spec) = it.next() else {
                return usage("--set needs comp.var=value".to_owned());
            };
            sets.push(spec.clone());
        } else if a == "--jacobi" {
            setup.jacobi = true;
        } else if a == "--step" {
            let h = it.next().and_then(|x| x.parse::<f64>().ok());
            match h {
                Some(h) if h.is_finite() && h > 0.0 => setup.step = Some(h),
                _ => return usage("--step needs a step in seconds, > 0".to_owned()),
            }
        } else if a.starts_with("--") {
            return usage(format!("unexpected argument {a:?}"));
        } else {
            wanted.push(a.clone());
        }
    }
    let models = registry::models();
    let root = fmu_pack::default_root();
    let all = scenarios::load(&models)?;
    let mut chosen = Vec::new();
    if wanted.is_empty() {
        chosen = all;
    } else {
        for w in &wanted {
            if w.ends_with(".toml") {
                chosen.push(scenario_file::load(Path::new(w), &models)?);
            } else {
                let s = all.iter().find(|s| &s.id == w).ok_or_else(|| {
                    CliError::Failed(Error(format!("no scenario {w:?} (see `fmu-pack list`)")))
                })?;
                chosen.push(s.clone());
            }
        }
    }
    let mut out = serde_json::Map::new();
    let mut ok = true;
    for s in &chosen {
        let result = s.validate(&models).and_then(|()| {
            let overrides = sets
                .iter()
                .map(|spec| parse_set(spec, s, &models))
                .collect::<fmu_pack::Result<Vec<_>>>()?;
            let setup = fmu_pack::master::Setup {
                overrides,
                ..setup.clone()
            };
            let run = fmu_pack::master::run_with(s, &models, &root, &setup)?;
            let metrics = run.metrics(s)?;
            Ok((run.time.len() - 1, metrics))
        });
        match result {
            Ok((steps, metrics)) => {
                let metrics: serde_json::Map<String, serde_json::Value> = metrics
                    .into_iter()
                    .map(|(axis, m)| {
                        let m: serde_json::Map<String, serde_json::Value> =
                            m.into_iter().map(|(k, v)| (k, metric_json(v))).collect();
                        (axis, m.into())
                    })
                    .collect();
                out.insert(
                    s.id.clone(),
                    serde_json::json!({"steps": steps, "metrics": metrics}),
                );
            }
            Err(e) => {
                eprintln!("fmu-pack run: {}: {}", s.id, e.0.replace('\n', " "));
                ok = false;
            }
        }
    }
    println!("{}", serde_json::Value::from(out));
    Ok(ok)
}

fn cmd_list(args: &[String]) -> Result<bool> {
    Options::parse(args, &[])?;
    let models = registry::models();
    println!("models:");
    for m in &models {
        println!(
            "  {:<16} {} {}  {}",
            m.identifier(),
            m.guid(),
            m.info.seed,
            m.info.name
        );
    }
    println!("scenarios:");
    for s in scenarios::load(&models)? {
        let status = match s.validate(&models) {
            Ok(()) => "ok".to_owned(),
            Err(e) => format!("INVALID: {e}"),
        };
        println!("  {:<24} seed {}  {status}", s.id, s.seed);
    }
    Ok(true)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((command, rest)) = args.split_first() else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    let result = match command.as_str() {
        "descriptions" => cmd_descriptions(rest),
        "libraries" => cmd_libraries(rest),
        "build" => cmd_build(rest),
        "scenarios" => cmd_scenarios(rest),
        "scenario" => cmd_scenario(rest),
        "functions" => Options::parse(rest, &[]).map(|_| {
            print!("{}", fmu_pack::functions::markdown_table());
            true
        }),
        "list" => cmd_list(rest),
        "run" => cmd_run(rest),
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        other => usage(format!("unknown command {other:?}")),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(CliError::Usage(message)) => {
            eprintln!("fmu-pack {command}: {message}\n\n{USAGE}");
            ExitCode::from(2)
        }
        Err(CliError::Failed(e)) => {
            eprintln!("fmu-pack {command}: {e}");
            ExitCode::FAILURE
        }
    }
}
