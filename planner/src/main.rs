//! `planner plan …` and `planner compare …`; run with `--help` for the options.

use planner::compare::compare;
use planner::plan::{csv_comments, csv_text, plan, problem_json, summary, Optimizer};
use planner::problem::{Config, Problem};
use planner::sparrow::{CauchyTau, Issa, OppositionBounds, Settings, TentRange};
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
";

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
