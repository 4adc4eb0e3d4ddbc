//! Offline training of seed 001's C3 compensator (`scripts/train-001`; see
//! `fmu_controller::manip001_train`). Usage: `train-001 [--seed N] [--quick] [--out FILE]`.
//! Writes the weights file (format `manip001_ac/1`) and prints the mean |e| per iteration.

use fmu_controller::manip001_train::{train, Options};

fn main() {
    if let Err(e) = run() {
        eprintln!("train-001: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut seed = 1u64;
    let mut quick = false;
    let mut out = String::from("fmu-controller/resources/manip001_ac/weights.json");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--seed" => {
                seed = args
                    .next()
                    .and_then(|s| s.parse().ok())
                    .ok_or("--seed takes an integer")?
            }
            "--quick" => quick = true,
            "--out" => out = args.next().ok_or("--out takes a file")?,
            _ => return Err(format!("unknown argument '{a}'")),
        }
    }
    let o = if quick {
        Options::quick(seed)
    } else {
        Options::full(seed)
    };
    let dir = std::env::temp_dir().join(format!("train-001-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let result = train(&o, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    let (mut w, history) = result?;
    for (i, m) in history.iter().enumerate() {
        println!(
            "iteration {:2}: mean |e| boom {:.5} arm {:.5} deg",
            i + 1,
            m[0],
            m[1]
        );
    }
    let last = history.last().copied().unwrap_or([f64::NAN; 2]);
    w.comment = format!(
        "Written by: scripts/train-001 --seed {seed}{} (cargo run --release -p fmu-controller \
         --bin train-001). C3 with online adaptation on the manip001 plant, excitation \
         trajectory and irregular disturbance of manip001_train.rs, {} iterations of {} s \
         (cap {}, threshold {} deg mean |e|); last iteration's mean |e| boom {:.5} arm {:.5} deg.",
        if quick { " --quick" } else { "" },
        history.len(),
        o.length,
        o.iterations,
        o.threshold,
        last[0],
        last[1]
    );
    let text = serde_json::to_string(&w).map_err(|e| e.to_string())?;
    std::fs::write(&out, text + "\n").map_err(|e| format!("cannot write {out}: {e}"))?;
    println!("wrote {out}");
    Ok(())
}
