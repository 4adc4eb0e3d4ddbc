"""The controller swap matrix: every controller on every plant condition whose interface it
fits, as one table of metrics per pairing.

    excavator-fmu swap [--dist dist] [--results results]
        [--workers 2 | --scheduler ADDRESS | --serial] [--conditions servo_sine ...]

Pairings: within a plant family they are the family's own scenarios (``dist/<family>.family
.json``); across families they are the generated ``dist/swap_<controller>_on_<condition>.json``
(through the pressure adapter, ``scenarios/00{2,4}/swap_*.toml``). A controller with no
scenario on a condition gets the reason from the model descriptions: the measurements it needs
that the plant does not give. Writes ``<results>/swap_matrix.md`` and ``swap_matrix.json``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import fmpy

from ..family import load_family
from ..scenario import Scenario, load_scenario
from . import montecarlo

CONDITIONS = ("servo_sine", "servo_multisine", "cyl004_sine_30c", "cyl004_poly_30c",
              "boom003_sine")
REFERENCE_INPUTS = ("x_d", "x_d_dot", "x_d_ddot", "x_d_dddot", "theta_d", "theta_d_dot",
                    "theta_d_ddot", "temperature")
ADAPTED = {"p_load", "p1", "p2"}  # what pressure_adapter converts


@dataclass(frozen=True)
class Pairing:
    controller: str  # row label: the controller identifier (+ " retrained" for other weights)
    condition: str
    scenario: Scenario
    swapped: bool  # across families, through the adapter


def row_label(sc: Scenario, variant: bool) -> str:
    """The controller identifier; when a family has several scenarios of one controller
    (``variant``: other weights, a feature switched off) its parameters are added."""
    ident = sc.components[sc.controller]
    params = sc.parameters.get(sc.controller, {}) if variant else {}
    if not params:
        return ident
    return f"{ident} ({', '.join(f'{k}={v}' for k, v in sorted(params.items()))})"


def pairings(dist: Path, conditions: Sequence[str] = CONDITIONS) -> list[Pairing]:
    out: list[Pairing] = []
    for cond in conditions:
        fam = dist / f"{cond}.family.json"
        if fam.exists():
            scs = load_family(fam).scenarios
            idents = [sc.components[sc.controller] for sc in scs]
            out += [Pairing(row_label(sc, idents.count(i) > 1), cond, sc, False)
                    for sc, i in zip(scs, idents)]
        for p in sorted(dist.glob(f"swap_*_on_{cond}.json")):
            sc = load_scenario(p)
            out.append(Pairing(row_label(sc, False), cond, sc, True))
    return out


def _inputs(fmu: Path, causality: str) -> set[str]:
    md = fmpy.read_model_description(str(fmu))
    return {v.name for v in md.modelVariables if v.causality == causality}


def missing_measurements(controller_fmu: Path, plant_fmu: Path) -> list[str]:
    """The controller's measurement inputs (not the reference or temperature) that the plant
    has no output of the same name for."""
    need = _inputs(controller_fmu, "input") - set(REFERENCE_INPUTS)
    return sorted(need - _inputs(plant_fmu, "output"))


def condition_plant(pairs: Sequence[Pairing], cond: str) -> str:
    native = next(p for p in pairs if p.condition == cond and not p.swapped)
    return native.scenario.components[native.scenario.plant]


def scale_of(sc: Scenario) -> tuple[str, float]:
    unit = sc.axes[0].unit
    return ("mm", 1e3) if unit == "m" else ("deg", 180 / math.pi) if unit == "rad" else (unit, 1)


def markdown(pairs: Sequence[Pairing], rows: Sequence[montecarlo.Row], dist: Path) -> str:
    by_id = {r["scenario"]: r for r in rows}
    conds = list(dict.fromkeys(p.condition for p in pairs))
    labels = list(dict.fromkeys(p.controller for p in pairs))
    cell = {(p.controller, p.condition): p for p in pairs}
    plants = {c: condition_plant(pairs, c) for c in conds}
    head = " | ".join(f"{c} ({plants[c]})" for c in conds)
    lines = ["# Controller swap matrix", "",
             "RMSE / max |e| of the tracking error per pairing (mm, or deg for the boom angle), "
             "harness master. Plain: the family's own scenario (bands: the paper's, pass or "
             "FAIL); ⇄: swapped across families through `pressure_adapter`, no bands; —: the "
             "interface does not fit (the measurements the plant does not give). Every cell "
             "names its scenario id.", "",
             f"| controller | {head} |", "|---|" + "---|" * len(conds)]
    for lab in labels:
        cells = []
        ident = lab.split(" ")[0]
        for c in conds:
            p = cell.get((lab, c))
            if p is None:
                missing = missing_measurements(dist / f"{ident}.fmu", dist / f"{plants[c]}.fmu")
                if not missing:
                    cells.append("— fits, no scenario generated")
                elif set(missing) <= ADAPTED:
                    cells.append("— fits through the adapter, no scenario generated")
                else:
                    cells.append("— needs " + ", ".join(missing))
                continue
            r = by_id[p.scenario.id]
            if r["status"] != "ok":
                cells.append(f"failed (`{p.scenario.id}`)")
                continue
            unit, k = scale_of(p.scenario)
            axis = p.scenario.axes[0].name
            txt = f"{r[f'{axis}.rmse'] * k:.3g} / {r[f'{axis}.max_abs_error'] * k:.3g}"
            if p.swapped:
                txt = "⇄ " + txt
            elif r["bands_total"]:
                ok = r["bands_held"] == r["bands_total"]
                txt += " pass" if ok else f" **FAIL {r['bands_total'] - r['bands_held']}**"
            cells.append(f"{txt} (`{p.scenario.id}`)")
        lines.append(f"| {lab} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def matrix(dist: Path, out: Path, conditions: Sequence[str] = CONDITIONS,
           scheduler: str | None = None, workers: int = 2, serial: bool = False,
           progress: bool = False) -> tuple[str, list[Path]]:
    """Run every pairing of ``conditions``; write swap_matrix.md and .json into ``out``."""
    pairs = pairings(dist, conditions)
    if not pairs:
        raise ValueError(f"no scenario for {list(conditions)} in {dist}")
    tasks = [montecarlo.Task(str(p.scenario.path), p.scenario.id, 0, {}) for p in pairs]
    rows = montecarlo.run_serial(tasks, progress) if serial else \
        montecarlo.run_dask(tasks, scheduler, workers, progress)
    md = markdown(pairs, rows, dist)
    out.mkdir(parents=True, exist_ok=True)
    md_path, js_path = out / "swap_matrix.md", out / "swap_matrix.json"
    md_path.write_text(md, encoding="utf-8")
    payload = [{"controller": p.controller, "condition": p.condition, "swapped": p.swapped,
                **{k: v for k, v in r.items() if k not in montecarlo.PLACEMENT}}
               for p, r in zip(pairs, rows)]
    js_path.write_text(json.dumps(payload, indent=1) + "\n", encoding="utf-8")
    return md, [md_path, js_path]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu swap", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dist", type=Path, default=Path("dist"))
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--conditions", nargs="+", default=list(CONDITIONS))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler")
    ap.add_argument("--serial", action="store_true")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    try:
        md, files = matrix(args.dist, args.results, args.conditions, args.scheduler,
                           args.workers, args.serial, not args.no_progress)
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(md)
    print("wrote " + ", ".join(str(f) for f in files))
    return 0


if __name__ == "__main__":
    sys.exit(main())
