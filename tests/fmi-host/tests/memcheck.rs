//! `fmi-cycles` (instantiate, initialise, step, get/set, FMU states get / serialise /
//! deserialise / set / free, a refused call, reset, terminate, free; every FMU in `dist/`)
//! under valgrind's memcheck: no invalid access, and zero bytes definitely or indirectly lost.
//!
//! Cycles per FMU: `FMI_HOST_MEMCHECK_CYCLES`; by default 10,000 life cycles are shared among
//! the FMUs of `dist/` (at least 300 each however many FMUs there are: about 400 each for the
//! 24 of `dist/`). A leak of one life cycle is a leak of every cycle, so a few hundred cycles
//! show it as plainly as thousands (the test wants zero bytes lost); the many-cycle run is
//! for an allocator's slow drift. The full 10,000 per FMU whatever their number:
//!
//! ```text
//! FMI_HOST_MEMCHECK_CYCLES=10000 cargo test -p fmi-host --test memcheck -- --nocapture
//! ```
//!
//! Without valgrind the test is skipped, unless `CI` or `FMU_REQUIRE_DIST` is set (then it
//! fails: `scripts/setup` installs valgrind).

#![forbid(unsafe_code)]

use fmi_host::dist::require_fmus;
use std::process::Command;
use std::time::Instant;

/// Life cycles shared among the FMUs by default, and the least per FMU.
const DEFAULT_TOTAL: usize = 10_000;
const MIN_PER_FMU: usize = 300;

fn cycles(fmus: usize) -> usize {
    std::env::var("FMI_HOST_MEMCHECK_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| (DEFAULT_TOTAL / fmus.max(1)).max(MIN_PER_FMU))
}

fn valgrind_available() -> bool {
    let found = Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        let msg = "valgrind is not installed (scripts/setup installs it)";
        assert!(!fmi_host::in_ci(), "{msg}; CI or FMU_REQUIRE_DIST is set");
        eprintln!("SKIPPED: {msg}");
    }
    found
}

/// Bytes of one `LEAK SUMMARY` line ("definitely lost: 1,234 bytes in 5 blocks").
fn lost_bytes(report: &str, kind: &str) -> Option<u64> {
    if report.contains("All heap blocks were freed -- no leaks are possible") {
        return Some(0);
    }
    let line = report
        .lines()
        .find(|l| l.contains(&format!("{kind} lost:")))?;
    let after = line.split(&format!("{kind} lost:")).nth(1)?;
    after
        .split_whitespace()
        .next()?
        .replace(',', "")
        .parse()
        .ok()
}

struct Report {
    exit: Option<i32>,
    stdout: String,
    stderr: String,
    definitely: Option<u64>,
    indirectly: Option<u64>,
    errors: Option<u64>,
}

/// Starts `fmi-cycles args` under memcheck.
fn spawn_memcheck(args: &[String]) -> std::process::Child {
    Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=1",
            env!("CARGO_BIN_EXE_fmi-cycles"),
        ])
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("running valgrind")
}

/// Waits for a run of [`spawn_memcheck`] and reads its report.
fn report(child: std::process::Child) -> Report {
    let out = child.wait_with_output().expect("waiting for valgrind");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let errors = stderr
        .lines()
        .find_map(|l| l.split("ERROR SUMMARY:").nth(1))
        .and_then(|s| s.split_whitespace().next())
        .and_then(|n| n.replace(',', "").parse().ok());
    Report {
        exit: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        definitely: lost_bytes(&stderr, "definitely"),
        indirectly: lost_bytes(&stderr, "indirectly"),
        errors,
        stderr,
    }
}

fn memcheck(args: &[String]) -> Report {
    report(spawn_memcheck(args))
}

/// Valgrind processes run side by side over the FMUs (one per core of the 2-core CI machine;
/// valgrind runs a process on one core).
const PROCESSES: usize = 2;

#[test]
fn every_fmu_cycled_under_memcheck_loses_no_byte() {
    let Some(fmus) = require_fmus() else { return };
    if !valgrind_available() {
        return;
    }
    let n = cycles(fmus.len());
    let start = Instant::now();
    let groups: Vec<_> = fmus.chunks(fmus.len().div_ceil(PROCESSES)).collect();
    let children: Vec<_> = groups
        .iter()
        .map(|group| {
            let mut args: Vec<String> = vec!["--cycles".into(), n.to_string()];
            args.extend(group.iter().map(|p| p.display().to_string()));
            spawn_memcheck(&args)
        })
        .collect();
    let reports: Vec<_> = children.into_iter().map(report).collect();
    let secs = start.elapsed().as_secs_f64();
    for (group, r) in groups.iter().zip(&reports) {
        check_clean(r, group.len(), n);
    }
    println!(
        "memcheck: {} FMUs x {n} cycles = {} life cycles in {secs:.1} s ({} valgrind \
         processes): 0 bytes definitely or indirectly lost, 0 errors",
        fmus.len(),
        fmus.len() * n,
        reports.len()
    );
    for r in &reports {
        println!("{}", r.stdout.trim_end());
    }
}

/// A run of `fmus` FMUs x `n` cycles that exited cleanly with no loss and no error.
fn check_clean(r: &Report, fmus: usize, n: usize) {
    let tail: String = r
        .stderr
        .lines()
        .rev()
        .take(20)
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(
        r.exit,
        Some(0),
        "valgrind or fmi-cycles failed:\n{}\n{tail}",
        r.stdout
    );
    assert_eq!(r.definitely, Some(0), "definitely lost:\n{tail}");
    assert_eq!(r.indirectly, Some(0), "indirectly lost:\n{tail}");
    assert_eq!(r.errors, Some(0), "memcheck errors:\n{tail}");
    let done = format!("done, {fmus} FMUs x {n} cycles");
    assert!(r.stdout.contains(&done), "{}", r.stdout);
}

/// The check above can fail: one 4 KiB block lost on purpose is seen as definitely lost.
#[test]
fn the_leak_check_sees_a_leak() {
    let Some(fmus) = require_fmus() else { return };
    if !valgrind_available() {
        return;
    }
    let args = vec![
        "--cycles".into(),
        "1".into(),
        "--leak-on-purpose".into(),
        fmus[0].display().to_string(),
    ];
    let r = memcheck(&args);
    assert_eq!(r.exit, Some(1), "valgrind must fail the run:\n{}", r.stderr);
    assert!(
        r.definitely.is_some_and(|b| b >= 4096),
        "the lost block was not reported:\n{}",
        r.stderr
    );
}
