//! `planner plan …` and `planner compare …`; run with `--help` for the options.

use planner::compare::compare;
use planner::plan::{csv_comments, csv_text, plan, problem_json, summary, Optimizer};
use planner::problem::{Config, Problem};
use planner::sparrow::{CauchyTau, Issa, OppositionBounds, Settings, TentRange};
use planner::study;
use std::process::ExitCode;
use std::time::Instant;

const HELP: &str = "\
planner: seed-000 trench trajectory (quintic B-spline through Table 2, intervals by SSA/ISSA)

USAGE
  planner plan --optimizer issa|ssa|uniform [--seed N] [--out-csv PATH] [--out-json PATH] [--dt S] [OPTIONS]
  planner compare [--seeds N] [--first-seed N] [--out-json PATH] [--out-md PATH] [OPTIONS]

OPTIONS (defaults: the paper's Sec. V-A settings and this crate's limits and weights)
  --population N      200        --iterations N     50
  --discoverers F     0.2        --alerters F       0.2
  --mutation F        0.35       --safety F         0.8 (ST)
  --adaptive-k F      0.1 (ISSA adaptive discoverer fraction)
  --cauchy-tau single|per-coordinate      single (ISSA eq. (12): one tau per candidate)
  --tent-range box|population             box (ISSA eq. (10): d_min, d_max)
  --opposition-bounds clamp|reflect|resample   clamp (ISSA eq. (7) outside the box)
  --issa-components all|none|LIST         all (LIST of chaotic,opposition,mutation,adaptive)
  --vmax B,S,K        0.40,0.35,0.50 rad/s     (boom, stick, bucket)
  --amax B,S,K        0.8,1.0,1.5 rad/s2
  --jmax B,S,K        4,5,7.5 rad/s3
  --weights W1,W2,W3  0.6,0.2,0.2 (time, energy, smoothness; normalised by the uniform spline)
  --penalty R         1000 (per unit of relative limit violation)
  --h-min S           0.1        --h-max S          4.0 (search box of each interval, s)
  plan:    --seed 1, --dt 0.001 (CSV sample step, s)
  compare: --seeds 30, --first-seed 1

STUDIES (default weighting and time-dominant (1,0,0); defaults limits, penalty, box)
  planner reference   [--starts 60] [--start-seed 1]                   reference_optima.{json,md}
  planner convergence [--seeds 30]                                     convergence*.{json,md,csv}
  planner sweep       [--seeds 30] [--populations 10,25,50,100,200] [--iterations-list 10,25,50]
                                                                       sweep.{json,md}, sweep_runs.csv
  planner readings    [--seeds 30] [--budgets 200x50,40x15]            readings.{json,md}
  planner ablation    [--seeds 30] [--budgets 200x50,40x15]            ablation.{json,md}
  common: --out-dir planner/data, --reference planner/data/reference_optima.json, --threads 2
";

const STUDIES: [&str; 5] = ["reference", "convergence", "sweep", "readings", "ablation"];

fn usizes(v: &str, what: &str) -> Result<Vec<usize>, String> {
    v.split(',').map(|x| num(x, what)).collect()
}

fn study(cmd: &str, args: &[String]) -> Result<(), String> {
    let command = format!(
        "cargo run -p planner --release -- {cmd} {}",
        args.iter().map(|a| quote(a)).collect::<Vec<_>>().join(" ")
    )
    .trim_end()
    .to_owned();
    let mut out_dir = "planner/data".to_owned();
    let mut reference = "planner/data/reference_optima.json".to_owned();
    let mut threads = 2usize;
    let mut seeds = 30usize;
    let mut starts = 60usize;
    let mut start_seed = 1u64;
    let mut pops = vec![10, 25, 50, 100, 200];
    let mut iters = vec![10, 25, 50];
    let mut budgets = vec![(200, 50), (40, 15)];
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let value = it
            .next()
            .ok_or_else(|| format!("{flag} needs a value"))?
            .as_str();
        match flag.as_str() {
            "--out-dir" => out_dir = value.to_owned(),
            "--reference" => reference = value.to_owned(),
            "--threads" => threads = num(value, flag)?,
            "--seeds" if cmd != "reference" => seeds = num(value, flag)?,
            "--starts" if cmd == "reference" => starts = num(value, flag)?,
            "--start-seed" if cmd == "reference" => start_seed = num(value, flag)?,
            "--populations" if cmd == "sweep" => pops = usizes(value, flag)?,
            "--iterations-list" if cmd == "sweep" => iters = usizes(value, flag)?,
            "--budgets" if cmd == "readings" || cmd == "ablation" => {
                budgets = value
                    .split(',')
                    .map(|b| {
                        let (n, i) = b
                            .split_once('x')
                            .ok_or_else(|| format!("{flag}: '{b}' is not NxI"))?;
                        Ok((num(n, flag)?, num(i, flag)?))
                    })
                    .collect::<Result<_, String>>()?
            }
            other => return Err(format!("unknown option '{other}' for '{cmd}'\n\n{HELP}")),
        }
    }
    if seeds < 2 || starts < 1 || pops.iter().chain(&iters).any(|&x| x < 1) {
        return Err(
            "--seeds needs at least 2, --starts, populations and iterations at least 1".into(),
        );
    }
    if pops
        .iter()
        .chain(budgets.iter().map(|b| &b.0))
        .any(|&n| n < 4)
    {
        return Err("populations must be at least 4".into());
    }
    let dir = std::path::Path::new(&out_dir);
    std::fs::create_dir_all(dir).map_err(|e| format!("{out_dir}: {e}"))?;
    let write = |name: &str, text: &str| -> Result<(), String> {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        eprintln!("wrote {}", p.display());
        Ok(())
    };
    let pretty = |v: &serde_json::Value| {
        serde_json::to_string_pretty(v)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string())
    };
    let start = Instant::now();
    if cmd == "reference" {
        let (v, md) = study::reference_study(starts, start_seed, threads, &command)?;
        write("reference_optima.json", &pretty(&v)?)?;
        write("reference_optima.md", &md)?;
    } else {
        let text = std::fs::read_to_string(&reference).map_err(|e| {
            format!(
                "cannot read the reference optima {reference}: {e} (run `planner reference` first)"
            )
        })?;
        let r: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| format!("{reference}: {e}"))?;
        match cmd {
            "convergence" => {
                let (v, csv_it, csv_ev, md) = study::convergence(&r, seeds, threads, &command)?;
                write("convergence.json", &pretty(&v)?)?;
                write("convergence_iterations.csv", &csv_it)?;
                write("convergence_evaluations.csv", &csv_ev)?;
                write("convergence.md", &md)?;
            }
            "sweep" => {
                let (v, csv, md) = study::sweep(&r, &pops, &iters, seeds, threads, &command)?;
                write("sweep.json", &pretty(&v)?)?;
                write("sweep_runs.csv", &csv)?;
                write("sweep.md", &md)?;
            }
            _ => {
                let (title, set) = if cmd == "readings" {
                    (
                        "ISSA operator readings, each alternative alone",
                        study::readings_set(),
                    )
                } else {
                    (
                        "ISSA ablation: each component alone on SSA",
                        study::ablation_set(),
                    )
                };
                let (v, md) =
                    study::variants_table(title, &set, &r, &budgets, seeds, threads, &command)?;
                write(&format!("{cmd}.json"), &pretty(&v)?)?;
                write(&format!("{cmd}.md"), &md)?;
            }
        }
    }
    eprintln!("{cmd}: {:.1} s", start.elapsed().as_secs_f64());
    Ok(())
}

fn list(v: &str, what: &str) -> Result<Vec<f64>, String> {
    v.split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| format!("{what}: '{x}' is not a number"))
        })
        .collect()
}

/// `all`, `none` or a comma list of `chaotic,opposition,mutation,adaptive`; readings kept.
fn components(v: &str, readings: Issa) -> Result<Issa, String> {
    let mut c = Issa {
        chaotic_init: false,
        opposition: false,
        mutation: false,
        adaptive_share: false,
        ..readings
    };
    if v == "none" {
        return Ok(c);
    }
    for part in v.split(',') {
        match part.trim() {
            "all" => {
                c.chaotic_init = true;
                c.opposition = true;
                c.mutation = true;
                c.adaptive_share = true;
            }
            "chaotic" => c.chaotic_init = true,
            "opposition" => c.opposition = true,
            "mutation" => c.mutation = true,
            "adaptive" => c.adaptive_share = true,
            o => {
                return Err(format!(
                    "--issa-components: '{o}' is not one of all, none, chaotic, opposition, mutation, adaptive"
                ))
            }
        }
    }
    Ok(c)
}

fn num<T: std::str::FromStr>(v: &str, what: &str) -> Result<T, String> {
    v.trim()
        .parse::<T>()
        .map_err(|_| format!("{what}: '{v}' is not a valid value"))
}

fn quote(a: &str) -> String {
    if a.is_empty() || a.contains(|c: char| c.is_whitespace() || c == '\'' || c == '"') {
        format!("'{}'", a.replace('\'', "'\\''"))
    } else {
        a.to_owned()
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let Some(cmd) = args.first() else {
        return Err(format!("no command\n\n{HELP}"));
    };
    if cmd == "--help" || cmd == "-h" || cmd == "help" {
        print!("{HELP}");
        return Ok(());
    }
    if STUDIES.contains(&cmd.as_str()) {
        return study(cmd, &args[1..]);
    }
    if cmd != "plan" && cmd != "compare" {
        return Err(format!("unknown command '{cmd}'\n\n{HELP}"));
    }
    let command = format!(
        "cargo run -p planner --release -- {}",
        args.iter().map(|a| quote(a)).collect::<Vec<_>>().join(" ")
    );
    let mut config = Config::default();
    let mut settings = Settings::default();
    let mut optimizer = None;
    let mut seed: u64 = 1;
    let mut seeds: usize = 30;
    let mut first_seed: u64 = 1;
    let mut dt: f64 = 0.001;
    let (mut out_csv, mut out_json, mut out_md) = (None, None, None);
    let mut it = args[1..].iter();
    while let Some(flag) = it.next() {
        if flag == "--help" || flag == "-h" {
            print!("{HELP}");
            return Ok(());
        }
        let value = it
            .next()
            .ok_or_else(|| format!("{flag} needs a value"))?
            .as_str();
        match flag.as_str() {
            "--optimizer" if cmd == "plan" => optimizer = Some(Optimizer::parse(value)?),
            "--seed" if cmd == "plan" => seed = num(value, flag)?,
            "--dt" if cmd == "plan" => dt = num(value, flag)?,
            "--out-csv" if cmd == "plan" => out_csv = Some(value.to_owned()),
            "--seeds" if cmd == "compare" => seeds = num(value, flag)?,
            "--first-seed" if cmd == "compare" => first_seed = num(value, flag)?,
            "--out-md" if cmd == "compare" => out_md = Some(value.to_owned()),
            "--out-json" => out_json = Some(value.to_owned()),
            "--population" => settings.population = num(value, flag)?,
            "--iterations" => settings.iterations = num(value, flag)?,
            "--discoverers" => settings.discoverer_fraction = num(value, flag)?,
            "--alerters" => settings.alerter_fraction = num(value, flag)?,
            "--mutation" => settings.mutation_probability = num(value, flag)?,
            "--safety" => settings.safety_threshold = num(value, flag)?,
            "--adaptive-k" => settings.adaptive_k = num(value, flag)?,
            "--cauchy-tau" => settings.issa.cauchy_tau = CauchyTau::parse(value)?,
            "--tent-range" => settings.issa.tent_range = TentRange::parse(value)?,
            "--opposition-bounds" => {
                settings.issa.opposition_bounds = OppositionBounds::parse(value)?
            }
            "--issa-components" => settings.issa = components(value, settings.issa)?,
            "--vmax" => config.limits.velocity = list(value, flag)?,
            "--amax" => config.limits.acceleration = list(value, flag)?,
            "--jmax" => config.limits.jerk = list(value, flag)?,
            "--weights" => {
                let w = list(value, flag)?;
                if w.len() != 3 {
                    return Err("--weights needs three numbers".into());
                }
                config.weights.time = w[0];
                config.weights.energy = w[1];
                config.weights.smoothness = w[2];
            }
            "--penalty" => config.penalty = num(value, flag)?,
            "--h-min" => config.h_min = num(value, flag)?,
            "--h-max" => config.h_max = num(value, flag)?,
            other => return Err(format!("unknown option '{other}' for '{cmd}'\n\n{HELP}")),
        }
    }
    settings.validate()?;
    let problem = Problem::new(config)?;
    let write = |path: &str, text: &str| -> Result<(), String> {
        if let Some(dir) = std::path::Path::new(path).parent() {
            if !dir.as_os_str().is_empty() {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            }
        }
        std::fs::write(path, text).map_err(|e| format!("cannot write {path}: {e}"))
    };
    if cmd == "plan" {
        let optimizer = optimizer.ok_or("plan needs --optimizer issa|ssa|uniform")?;
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(format!("--dt must be positive, got {dt}"));
        }
        let start = Instant::now();
        let p = plan(&problem, optimizer, &settings, seed)?;
        let secs = start.elapsed().as_secs_f64();
        let mut csv_info = None;
        if let Some(path) = &out_csv {
            let (text, rows) = csv_text(&p.eval.traj, dt, &csv_comments(&p, &command));
            write(path, &text)?;
            csv_info = Some((path.as_str(), rows, dt));
        }
        let json = summary(&problem, &p, &command, csv_info);
        let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())? + "\n";
        match &out_json {
            Some(path) => write(path, &text)?,
            None if out_csv.is_none() => print!("{text}"),
            None => {}
        }
        eprintln!(
            "{}: T = {:.6} s, objective = {:.6}, {} evaluations, {:.2} s",
            optimizer.name(),
            p.eval.f1,
            problem.objective(&p.eval),
            p.evaluations,
            secs
        );
    } else {
        if seeds == 0 {
            return Err("--seeds must be at least 1".into());
        }
        let list: Vec<u64> = (0..seeds as u64).map(|k| first_seed + k).collect();
        let start = Instant::now();
        let c = compare(&problem, &settings, &list)?;
        let secs = start.elapsed().as_secs_f64();
        let md = c.to_markdown(&command);
        let json = c.to_json(&command, problem_json(&problem));
        let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())? + "\n";
        if let Some(path) = &out_json {
            write(path, &text)?;
        }
        if let Some(path) = &out_md {
            write(path, &md)?;
        }
        print!("{md}");
        eprintln!("compare: {seeds} seeds x 2 optimisers in {secs:.1} s");
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("planner: {e}");
            ExitCode::FAILURE
        }
    }
}
