"""Command line: run one scenario, print its metrics table, check its bands, write results.

    excavator-fmu run dist/servo_sine_pid.json [--master fmpy|libcosim] [--fmi 2|3]
        [--results results/] [--plot] [--check] [--set comp.var=value ...]

Writes ``<results>/<id>.md`` and ``<id>.json`` (``<id>-libcosim.*`` for libcosim,
``<id>-fmi3.*`` for --fmi 3) and, with ``--plot``, ``<id>_<axis>.png``. ``--fmi 3`` runs the
harness master (fmpy) with each component's FMI 3.0 FMU, dist/fmi3/<fmu> beside the SSP,
instead of the SSP's FMI 2.0 FMUs: the same coupling, parameters and metrics.
``--set plant.p_s=2.0e7`` (repeatable) overrides a parameter or input of a component for this
run (checked against its modelDescription.xml; recorded as a note in the result files). Each
band is held to its recorded expectation (checks.py): a band known to miss is printed with its
side, figure and reason.

Exit codes:
  0  the run completed (and, with --check, every band is as recorded)
  1  with --check: a band is not as recorded
  2  bad input (a missing or unreadable sidecar, invalid JSON, a missing or invalid field:
     non-finite or non-positive times and steps, start_time not before stop_time, a
     non-finite band limit, an unknown metric), reported in one line naming the file and the
     field; or the run itself failed; a --fmi other than 2 or 3, --fmi 3 with --master
     libcosim, or a component without its FMI 3.0 FMU in dist/fmi3 (one line)
  3  a bad --set: unknown component or variable, not a settable parameter or input, a value
     that does not parse as the variable's type or lies outside its min/max (one line)
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import checks, cosim, master, metrics, optional, report
from . import overrides as ov
from .result import SimResult
from .scenario import load_scenario
from .ssp import consistency_problems, extracted_ssp


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu run", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", type=Path, help="scenario sidecar JSON (dist/<id>.json)")
    ap.add_argument("--master", choices=("fmpy", "libcosim"), default="fmpy")
    ap.add_argument("--fmi", default="2", metavar="VERSION",
                    help="FMI version of the FMUs the fmpy master runs: 2 (the SSP's, default) "
                         "or 3 (dist/fmi3/)")
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--plot", action="store_true", help="write PNG plots")
    ap.add_argument("--check", action="store_true", help="exit 1 when a band fails")
    ap.add_argument("--settle-fraction", type=float, default=0.02,
                    help="settling band as a fraction of the reference range (default 0.02)")
    add_set_argument(ap)
    args = ap.parse_args(argv)

    fmi_version = parse_fmi_version(args.fmi)
    if fmi_version is None:
        print(f"error: --fmi {args.fmi}: the FMI version is 2 or 3", file=sys.stderr)
        return 2
    if fmi_version == 3 and args.master != "fmpy":
        print(f"error: --fmi 3: the {args.master} master runs the FMI 2.0 FMUs only; "
              f"use --master fmpy", file=sys.stderr)
        return 2
    try:
        plots = optional.plots() if args.plot else None
    except optional.MissingExtra as e:
        print(f"error: --plot: {e}", file=sys.stderr)
        return 2
    try:
        sc = load_scenario(args.scenario)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, ValueError) as e:
        text = str(e).splitlines()[0] if str(e) else type(e).__name__
        print(f"error: {args.scenario}: {text}", file=sys.stderr)
        return 2
    try:
        settings = ov.from_command_line(args.set, args.master)
    except ov.OverrideError as e:
        print(f"error: {e}", file=sys.stderr)
        return ov.EXIT_BAD_OVERRIDE
    try:
        with extracted_ssp(sc.ssp) as system:
            try:
                overrides = ov.check(settings, system)
            except ov.OverrideError as e:
                print(f"error: {sc.id}: {e}", file=sys.stderr)
                return ov.EXIT_BAD_OVERRIDE
            for p in consistency_problems(sc, system):
                print(f"warning: sidecar and SSD differ: {p}", file=sys.stderr)
            record = master.all_outputs(system)
            result: SimResult
            if args.master == "fmpy":
                result = master.run(sc, system, record, overrides=overrides, progress=True,
                                    fmi_version=fmi_version)
            else:
                result = cosim.run(sc, system, record)
            if overrides:
                result.notes.append(f"set on the command line (--set): "
                                    f"{ov.describe(overrides)}")
    except Exception as e:  # noqa: BLE001 - the CLI reports any failure of the run
        label = args.master if fmi_version == 2 else f"{args.master}, FMI 3.0"
        print(f"error: {sc.id} ({label}): {e}", file=sys.stderr)
        return 2
    m = metrics.compute_metrics(result, sc, args.settle_fraction)
    verdicts = checks.verdicts(checks.scenario_checks(sc, m), args.master)
    failures = checks.problems(verdicts)
    suffix = "" if args.master == "fmpy" else f"-{args.master}"
    if fmi_version == 3:
        suffix += "-fmi3"
    pngs = plots.plot_all(sc, result, args.results, suffix) if plots else []
    md, js = report.write_reports(sc, result, m, failures, args.results, suffix, pngs)
    print(f"## {sc.id} ({result.master}{', FMI 3.0' if fmi_version == 3 else ''})\n")
    print(report.markdown_table(sc, m, result.master))
    print()
    tot = report.totals_table(report.totals(sc, result))
    if tot:
        print(tot)
        print()
    expected = [v for v in verdicts if v.status == "expected failure"]
    if expected:
        print("expected failures (recorded with the scenario):")
        for v in expected:
            print(f"  - {v.text}")
    if failures:
        print("FAILED (not as recorded):")
        for f in failures:
            print(f"  - {f}")
    else:
        print(f"all {len(sc.bands)} bands as recorded ({len(sc.bands) - len(expected)} hold, "
              f"{len(expected)} expected failures)")
    for n in result.notes:
        print(f"note: {n}")
    print(f"wrote {md}, {js}" + "".join(f", {p}" for p in pngs))
    return 1 if failures and args.check else 0


def parse_fmi_version(text: str) -> int | None:
    """2 or 3 from the text of --fmi ("3", "3.0"); None for anything else."""
    versions = {"2": 2, "2.0": 2, "3": 3, "3.0": 3}
    return versions.get(text.strip())


def add_set_argument(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE",
                    help="override a parameter or input of a component (repeatable); checked "
                         "against its modelDescription.xml, exit 3 when it is not valid")


if __name__ == "__main__":
    sys.exit(main())
