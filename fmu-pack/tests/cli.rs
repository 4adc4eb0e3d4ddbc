//! The `fmu-pack` binary: exit codes and messages.

use std::path::PathBuf;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-pack"))
        .args(args)
        .output()
        .expect("fmu-pack runs")
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fmu-pack-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn descriptions_out_then_check() {
    let dir = temp("md");
    let d = dir.to_str().unwrap();
    let out = run(&["descriptions", "--check", d]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing: "));
    let out = run(&["descriptions", "--out", d]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = run(&["descriptions", "--check", d]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let first = std::fs::read_dir(&dir)
        .unwrap()
        .next()
        .unwrap()
        .unwrap()
        .path();
    std::fs::write(&first, "<old/>").unwrap();
    let out = run(&["descriptions", "--check", d]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!("stale: {}", first.display())),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn build_reports_a_missing_library() {
    let dir = temp("build");
    let libs = dir.join("no-libs");
    let dist = dir.join("dist");
    let out = run(&[
        "build",
        "--lib-dir",
        libs.to_str().unwrap(),
        "--dist",
        dist.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("is missing; build it with"), "{stderr}");
    assert!(!dist.join("servo_sine_pid.ssp").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_usage_exits_2() {
    for args in [
        &["frobnicate"][..],
        &["build", "--dist"],
        &["descriptions"],
        &["scenarios", "--bogus", "x"],
        &[],
    ] {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("usage:"),
            "{args:?}"
        );
    }
    assert!(run(&["--help"]).status.success());
    let out = run(&["list"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("servo_sine_pid"));
}

/// A user's scenario: a copy of a shipped file with a new id, reference and gain, written next to
/// the FMUs in a dist folder; a misspelt variable is one error naming the file and its line.
#[test]
fn one_scenario_file_is_checked_and_written() {
    let dir = temp("scenario");
    let dist = dir.join("dist");
    std::fs::create_dir_all(&dist).unwrap();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let shipped = std::fs::read_to_string(root.join("scenarios/002/servo_sine_pid.toml")).unwrap();
    let mine = shipped
        .replace("id = \"servo_sine_pid\"", "id = \"my_servo_sine\"")
        .replace("amplitude1 = 0.06", "amplitude1 = 0.04")
        .replace(
            "model = \"servo002_pid\"\n",
            "model = \"servo002_pid\"\n[component.parameters]\nkp = 1500.0\n",
        );
    assert_ne!(mine, shipped);
    let file = dir.join("my.toml");
    std::fs::write(&file, &mine).unwrap();
    let (f, d) = (file.to_str().unwrap(), dist.to_str().unwrap());

    // The FMUs are not in dist yet: nothing is written.
    let out = run(&["scenario", f, "--dist", d]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("is missing"), "{stderr}");
    assert!(!dist.join("my_servo_sine.json").exists());

    for id in ["reference", "servo002_pid", "servo002"] {
        std::fs::write(dist.join(format!("{id}.fmu")), b"stand-in").unwrap();
    }
    let out = run(&["scenario", f, "--dist", d]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dist.join("my_servo_sine.ssp").is_file());
    let sidecar = std::fs::read_to_string(dist.join("my_servo_sine.json")).unwrap();
    assert!(sidecar.contains("\"my_servo_sine\""), "{sidecar}");
    assert!(sidecar.contains("1500"), "{sidecar}");
    assert!(sidecar.contains("0.04"), "{sidecar}");

    let line = mine.lines().position(|l| l.starts_with("kp =")).unwrap() + 1;
    std::fs::write(&file, mine.replace("kp = 1500.0", "k_p = 1500.0")).unwrap();
    let out = run(&["scenario", f, "--dist", d]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains(&format!("my.toml:{line}:")), "{stderr}");
    assert!(stderr.contains("k_p"), "{stderr}");

    let out = run(&["scenario", "--dist", d]);
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `run --step` needs a positive step (exit 2, one line); `--jacobi` and `--step` run.
#[test]
fn run_takes_a_coupling_and_a_step() {
    for bad in [
        &["run", "servo_sine_pid", "--step"][..],
        &["run", "servo_sine_pid", "--step", "0"],
        &["run", "servo_sine_pid", "--step", "x"],
    ] {
        let out = run(bad);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("--step needs a step"));
    }
    let out = run(&[
        "run",
        "servo_sine_pid",
        "--jacobi",
        "--step",
        "0.0010000001",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("\"steps\":2000"), "{text}");
}
