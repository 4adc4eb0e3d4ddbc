"""Benchmarks: the closed-loop real-time factor (simulated seconds per wall second) of each
scenario, measured side by side in one run, in

- the native Rust master (``tests/fmi-host``'s ``fmi-master``, on the ``fmi`` crate);
- the fmpy harness master;
- libcosim (when the ``[libcosim]`` extra is installed);
- the in-process master (``fmu-pack run``, the models called without FMUs), with the plants'
  fixed sub-steps and with their adaptive ones (``plant.adaptive=true``, docs/numerics.md);

and the Dask speed-up of a robustness study from one to two LocalCluster workers.

    excavator-fmu bench [scenario ids ...] [--dist dist] [--results results]
        [--master-bin target/release/fmi-master] [--pack-bin target/release/fmu-pack]
        [--draws 16] [--no-dask]

Every time is the wall time of the whole run: unpacking and loading the FMUs, instantiation,
initialisation and every macro step (the Rust masters as one process per scenario). The Dask
times are those of the tasks on a cluster already started, each worker's first task loading its
FMUs. Nothing here asserts a time: the numbers are for reading.
Writes ``<results>/bench.md`` and ``bench.json``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from .. import master
from ..scenario import Scenario, load_scenario
from ..ssp import extracted_ssp
from . import montecarlo
from .distributions import draw_table
from .robustness import resolve, study_plan


def time_rust(bin_path: Path, sc: Scenario) -> float:
    t0 = time.perf_counter()
    subprocess.run([str(bin_path), str(sc.path)], check=True, capture_output=True, timeout=900)
    return time.perf_counter() - t0


def time_pack(bin_path: Path, sc: Scenario, adaptive: bool) -> float:
    t0 = time.perf_counter()
    subprocess.run([str(bin_path), "run", sc.id, "--set",
                    f"plant.adaptive={'true' if adaptive else 'false'}"],
                   check=True, capture_output=True, timeout=900)
    return time.perf_counter() - t0


def time_libcosim(sc: Scenario) -> float | None:
    """None when libcosim is not installed."""
    try:
        from .. import cosim
    except ImportError:
        return None
    t0 = time.perf_counter()
    cosim.run_ssp_file(sc)
    return time.perf_counter() - t0


def time_fmpy(sc: Scenario) -> float:
    t0 = time.perf_counter()
    with extracted_ssp(sc.ssp) as system:
        master.run(sc, system)
    return time.perf_counter() - t0


def dask_speedup(names: list[str], dist: Path, draws: int) -> dict[str, Any]:
    from distributed import Client, wait

    scenarios = resolve(names, dist)
    tasks = montecarlo.make_tasks(scenarios, draw_table(study_plan(scenarios), draws, 11))
    out: dict[str, Any] = {"study": names, "runs": len(tasks)}
    t0 = time.perf_counter()
    montecarlo.run_serial(tasks)
    out["serial_s"] = time.perf_counter() - t0
    for n in (1, 2):
        with montecarlo.local_cluster(n) as cluster, Client(cluster) as client:
            client.wait_for_workers(n)
            t0 = time.perf_counter()
            wait(client.map(montecarlo.run_task, tasks, pure=False))
            out[f"workers_{n}_s"] = time.perf_counter() - t0
    out["speedup"] = out["workers_1_s"] / out["workers_2_s"]
    return out


def markdown(rows: list[dict[str, Any]], dask: dict[str, Any] | None) -> str:
    lines = ["# Benchmarks", "",
             "Closed-loop real-time factor (simulated s per wall s; whole run including FMU "
             "loading), side by side in one run: the Rust `fmi-master`, the fmpy harness "
             "master, libcosim, and the in-process master (`fmu-pack run`) with the plants' "
             "fixed and adaptive sub-steps.",
             "", "| scenario | simulated s | steps | Rust master | fmpy harness | libcosim | "
             "in-process, fixed | in-process, adaptive | adaptive / fixed |",
             "|---|---|---|---|---|---|---|---|---|"]

    def rtf(x: float | None) -> str:
        return "-" if x is None else f"{x:.1f}"

    for r in rows:
        lines.append(f"| `{r['scenario']}` | {r['sim_s']:g} | {r['steps']} | "
                     f"{rtf(r['rust_rtf'])} | {rtf(r['fmpy_rtf'])} | {rtf(r['libcosim_rtf'])} | "
                     f"{rtf(r['fixed_rtf'])} | {rtf(r['adaptive_rtf'])} | "
                     f"{r['adaptive_rtf'] / r['fixed_rtf']:.2f} |")
    if dask:
        lines += ["", f"Dask: study {' '.join(dask['study'])}, {dask['runs']} runs: serial "
                  f"{dask['serial_s']:.1f} s, LocalCluster 1 worker {dask['workers_1_s']:.1f} s, "
                  f"2 workers {dask['workers_2_s']:.1f} s: speed-up 1 -> 2 workers "
                  f"{dask['speedup']:.2f}."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu bench",
                                 description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenarios", nargs="*", help="scenario ids (default: every dist/*.json)")
    ap.add_argument("--dist", type=Path, default=Path("dist"))
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--master-bin", type=Path, default=Path("target/release/fmi-master"))
    ap.add_argument("--pack-bin", type=Path, default=Path("target/release/fmu-pack"))
    ap.add_argument("--draws", type=int, default=16)
    ap.add_argument("--dask-study", nargs="+", default=["servo_sine"])
    ap.add_argument("--no-dask", action="store_true")
    args = ap.parse_args(argv)
    paths = [args.dist / f"{s}.json" for s in args.scenarios] or \
        sorted(p for p in args.dist.glob("*.json") if not p.name.endswith(".family.json"))
    rows = []
    for p in paths:
        sc = load_scenario(p)
        rust, fmpy_s = time_rust(args.master_bin, sc), time_fmpy(sc)
        lc = time_libcosim(sc)
        fixed = time_pack(args.pack_bin, sc, adaptive=False)
        adaptive = time_pack(args.pack_bin, sc, adaptive=True)
        sim = sc.stop_time - sc.start_time
        rows.append({"scenario": sc.id, "sim_s": sim, "steps": sc.n_steps, "rust_s": rust,
                     "fmpy_s": fmpy_s, "libcosim_s": lc, "fixed_s": fixed,
                     "adaptive_s": adaptive, "rust_rtf": sim / rust, "fmpy_rtf": sim / fmpy_s,
                     "libcosim_rtf": None if lc is None else sim / lc,
                     "fixed_rtf": sim / fixed, "adaptive_rtf": sim / adaptive})
        print(f"{sc.id}: Rust {sim / rust:.1f}x, fmpy {sim / fmpy_s:.1f}x, in-process "
              f"{sim / fixed:.1f}x fixed, {sim / adaptive:.1f}x adaptive real time",
              flush=True)
    dask = None if args.no_dask else dask_speedup(args.dask_study, args.dist, args.draws)
    md = markdown(rows, dask)
    args.results.mkdir(parents=True, exist_ok=True)
    (args.results / "bench.md").write_text(md, encoding="utf-8")
    (args.results / "bench.json").write_text(json.dumps({"scenarios": rows, "dask": dask},
                                                        indent=1) + "\n", encoding="utf-8")
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
