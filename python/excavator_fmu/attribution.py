"""Which uncertainty decides a rig comparison: each uncertain quantity of a rig family alone at
the ends of its range (every other quantity at the scenario's nominal value), every controller,
one metric.

    excavator-fmu attribution dist/servo_sine_rig.family.json
        [--metric y.mean_abs_error] [--results results/conditions]

Writes ``<results>/<family>_attribution.md`` and ``.json``. Seeds (e.g. of sensor noise) are
left at the scenario's value. Exit code 0; 2 when the family is not a rig family or a run
cannot start.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from . import metrics, rig
from .family import Family, load_family
from .scenario import split_var
from .studies import montecarlo
from .studies.loop import Overrides, cached_loop


def attribution(fam: Family, metric: str) -> dict[str, Any]:
    """{"nominal": {scenario: value}, "alone": [{target, end, value: {scenario: value}}]}."""
    axis, name = metric.split(".", 1)
    specs = [s for s in rig.uncertainty(fam) if s.support is not None]

    def run(sc_json: str, overrides: Overrides) -> float:
        loop = cached_loop(sc_json)
        try:
            res = loop.run(overrides)
        except Exception:  # noqa: BLE001 - a run that fails is the worst result
            return math.inf
        return metrics.compute_metrics(res, loop.sc)[axis][name]

    fixed = montecarlo.overrides_of(rig.fixed_values(fam))

    def with_fixed(comp: str, var: str, value: float) -> Overrides:
        out = {c: dict(vs) for c, vs in fixed.items()}
        out.setdefault(comp, {})[var] = value
        return out

    nominal = {sc.id: run(str(sc.path), fixed) for sc in fam.scenarios}
    alone = []
    for s in specs:
        comp, var = split_var(s.target)
        sup = s.support
        assert sup is not None
        for end, value in (("lo", sup[0]), ("hi", sup[1])):
            alone.append({"target": s.target, "end": end, "at": value,
                          "value": {sc.id: run(str(sc.path), with_fixed(comp, var, value))
                                    for sc in fam.scenarios}})
    return {"family": fam.id, "metric": metric, "nominal": nominal, "alone": alone}


def markdown(fam: Family, a: dict[str, Any], unit_scale: tuple[str, float]) -> str:
    unit, k = unit_scale
    ids = [sc.id for sc in fam.scenarios]
    lines = [f"# Which uncertainty decides `{fam.id}`", "",
             f"`{a['metric']}` ({unit}) with each uncertain quantity alone at an end of its "
             f"range, every other at its nominal value (`excavator-fmu attribution "
             f"dist/{fam.id}.family.json --metric {a['metric']}`).", "",
             "| quantity | at | " + " | ".join(f"`{i}`" for i in ids) + " |",
             "|---|---|" + "---|" * len(ids),
             "| nominal | | " + " | ".join(f"{a['nominal'][i] * k:.4g}" for i in ids) + " |"]
    for row in a["alone"]:
        lines.append(f"| `{row['target']}` | {row['at']:g} | "
                     + " | ".join(f"{row['value'][i] * k:.4g}" for i in ids) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu attribution", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("family", type=Path)
    ap.add_argument("--metric", default=None, help="axis.metric (default: first axis, mean |e|)")
    ap.add_argument("--results", type=Path, default=Path("results/conditions"))
    args = ap.parse_args(argv)
    try:
        fam = load_family(args.family)
        if fam.condition != "rig":
            raise ValueError(f"{fam.id} is not a rig family")
        ax = fam.scenarios[0].axes[0]
        metric = args.metric or f"{ax.name}.mean_abs_error"
        a = attribution(fam, metric)
    except (OSError, ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    unit = next(x.unit for x in fam.scenarios[0].axes if x.name == metric.split(".")[0])
    from .conditions import display_scale

    scale = display_scale(unit)
    args.results.mkdir(parents=True, exist_ok=True)
    md = markdown(fam, a, scale)
    (args.results / f"{fam.id}_attribution.md").write_text(md)
    (args.results / f"{fam.id}_attribution.json").write_text(json.dumps(a, indent=1) + "\n")
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
