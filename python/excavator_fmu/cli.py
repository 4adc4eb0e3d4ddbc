"""The ``excavator-fmu`` command: one subcommand per harness command line.

    excavator-fmu run dist/servo_sine_pid.json [--set plant.p_s=2.0e7 ...]
    excavator-fmu family dist/servo_sine.family.json
    excavator-fmu study servo_sine --draws 16
    excavator-fmu report --quick

``excavator-fmu <subcommand> --help`` describes each one and its exit codes. Each subcommand's
module is imported only when it runs, so ``run`` needs fmpy and numpy only.
"""

from __future__ import annotations

import importlib
import sys

# subcommand -> (module, one-line summary)
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "run": ("run", "run one scenario: metrics table, band checks, results files"),
    "family": ("family", "run the scenario families of paper comparisons"),
    "study": ("studies.robustness", "Monte Carlo robustness study on Dask ([studies])"),
    "report": ("studies.report", "the engineering report, Markdown and HTML ([studies])"),
    "conditions": ("conditions", "docs/results.md from the committed results/conditions"),
    "seed000": ("seed000", "docs/seed000.md's tables from results/seed000"),
    "attribution": ("attribution", "which drawn quantity decides a rig family"),
    "swap": ("studies.swap", "the controller swap matrix ([studies])"),
    "bench": ("studies.bench", "real-time factors and the Dask speed-up ([studies])"),
}


def usage() -> str:
    width = max(map(len, SUBCOMMANDS))
    lines = ["usage: excavator-fmu <subcommand> [options]", "", "subcommands:"]
    lines += [f"  {name:<{width}}  {summary}" for name, (_, summary) in SUBCOMMANDS.items()]
    lines += ["", "excavator-fmu <subcommand> --help: its options and exit codes"]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else list(argv)
    if not args or args[0] in ("-h", "--help"):
        print(usage(), file=sys.stdout if args else sys.stderr)
        return 0 if args else 2
    name, rest = args[0], args[1:]
    if name not in SUBCOMMANDS:
        print(f"error: unknown subcommand {name!r} (one of {', '.join(SUBCOMMANDS)})",
              file=sys.stderr)
        return 2
    module = importlib.import_module(f"{__package__}.{SUBCOMMANDS[name][0]}")
    return int(module.main(rest) or 0)


if __name__ == "__main__":
    sys.exit(main())
