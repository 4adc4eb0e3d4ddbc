//! Builds `cfmu/minimal_fmu.c` into a shared library for `benches/call_cycle.rs` (the floor the
//! export layer's per-call cost is compared with). Its path reaches the bench as the
//! compile-time variable `MINIMAL_FMU`.

use std::path::PathBuf;

fn main() {
    let source = "cfmu/minimal_fmu.c";
    println!("cargo:rerun-if-changed={source}");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let library = out.join(format!(
        "{}minimal_fmu{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    // The C compiler cc-rs picks for this target (CC, then the platform's default), at -O2.
    let compiler = cc::Build::new().opt_level(2).get_compiler();
    let status = compiler
        .to_command()
        .args(["-shared", "-fPIC", "-o"])
        .arg(&library)
        .arg(source)
        .status();
    match status {
        Ok(s) if s.success() => {}
        // Only the bench needs it: without a C compiler it says so when it runs.
        other => println!("cargo:warning=minimal_fmu.c not built ({other:?}); benches/call_cycle skips the C floor"),
    }
    println!("cargo:rustc-env=MINIMAL_FMU={}", library.display());
}
