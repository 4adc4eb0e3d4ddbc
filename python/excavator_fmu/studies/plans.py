"""The stated distributions of the robustness study, per plant FMU, and their check against the
scenario: every target must be a component of the scenario, a variable its model description
declares (a parameter, or an input no connection drives), and the distribution's support must
lie inside the variable's declared [min, max].

Quantities (only those the plant declares; ``boom003`` has no disturbance input, ``servo002``
no oil temperature):

- bulk modulus: normal, nominal value, sd 10 %, within ±30 %
- payload: the moving mass (servo002 ``m``, cyl004 ``m``) or the boom payload ``m_payload``
- supply pressure: normal, sd 5 %, within ±15 % (boom003: the load-sensing margin)
- friction: viscous (and boom003 Coulomb) coefficient, uniform 0.5-2 × nominal
- oil temperature (seed 004): the ``oil`` source's value, uniform 20-40 °C
- disturbance amplitude: a constant external force on the unconnected input (servo002
  ``f_ext``, cyl004 ``f_d``), uniform within about 8 % of the actuator's stall force A·p_s
"""

from __future__ import annotations

from collections.abc import Sequence

import fmpy

from ..scenario import Scenario, split_var
from ..ssp import SystemStructure
from .distributions import ParamSpec, TruncNormal, Uniform

PLANS: dict[str, list[ParamSpec]] = {
    "servo002": [
        ParamSpec("plant.beta_e", TruncNormal(7e8, 7e7, 4.9e8, 9.1e8), "Pa", "bulk modulus"),
        ParamSpec("plant.m", Uniform(150.0, 300.0), "kg", "moving mass (payload)"),
        ParamSpec("plant.p_s", TruncNormal(21e6, 1.05e6, 17.85e6, 24.15e6), "Pa",
                  "supply pressure"),
        ParamSpec("plant.b_visc", Uniform(500.0, 2000.0), "N.s/m", "viscous friction"),
        ParamSpec("plant.f_ext", Uniform(-500.0, 500.0), "N", "disturbance force"),
    ],
    "cyl004": [
        ParamSpec("plant.beta", TruncNormal(1e9, 1e8, 7e8, 1.3e9), "Pa", "bulk modulus"),
        ParamSpec("plant.m", Uniform(10.0, 30.0), "kg", "moving mass (payload)"),
        ParamSpec("plant.p_s", TruncNormal(5e6, 2.5e5, 4.25e6, 5.75e6), "Pa",
                  "supply pressure"),
        ParamSpec("plant.b_visc", Uniform(1800.0, 7200.0), "N.s/m", "viscous friction"),
        ParamSpec("oil.value", Uniform(293.15, 313.15), "K", "oil temperature"),
        ParamSpec("plant.f_d", Uniform(-200.0, 200.0), "N", "disturbance force"),
    ],
    "boom003": [
        ParamSpec("plant.beta_e", TruncNormal(7e8, 7e7, 4.9e8, 9.1e8), "Pa", "bulk modulus"),
        ParamSpec("plant.m_payload", Uniform(0.0, 800.0), "kg", "payload"),
        ParamSpec("plant.margin", TruncNormal(2e6, 1e5, 1.7e6, 2.3e6), "Pa",
                  "load-sensing margin (supply pressure above the load)"),
        ParamSpec("plant.b_joint", Uniform(250.0, 1000.0), "N.m.s/rad", "viscous friction"),
        ParamSpec("plant.t_coulomb", Uniform(250.0, 1000.0), "N.m", "Coulomb friction"),
    ],
}


class PlanError(ValueError):
    pass


def _support(spec: ParamSpec) -> tuple[float, float]:
    return spec.dist.lo, spec.dist.hi


def plan_for(sc: Scenario, system: SystemStructure) -> list[ParamSpec]:
    """The plan of the scenario's plant, keeping the targets whose component the scenario has
    (``oil`` only in seed-004 scenarios); raises PlanError when a target does not fit."""
    plant_id = sc.components[sc.plant]
    if plant_id not in PLANS:
        raise PlanError(f"{sc.id}: no robustness plan for plant {plant_id!r} "
                        f"(have {sorted(PLANS)})")
    driven = {b for _, b in sc.connections}
    out: list[ParamSpec] = []
    for spec in PLANS[plant_id]:
        comp, var = split_var(spec.target)
        if comp not in system.components:
            continue
        md = fmpy.read_model_description(str(system.components[comp].fmu_path))
        v = next((x for x in md.modelVariables if x.name == var), None)
        if v is None:
            raise PlanError(f"{sc.id}: {spec.target} is not declared by {md.modelName}")
        if v.causality == "input":
            if spec.target in driven:
                raise PlanError(f"{sc.id}: {spec.target} is driven by a connection")
        elif v.causality != "parameter":
            raise PlanError(f"{sc.id}: {spec.target} has causality {v.causality}")
        if v.type != "Real":
            raise PlanError(f"{sc.id}: {spec.target} is {v.type}, not Real")
        lo, hi = _support(spec)
        vmin = float(v.min) if v.min is not None else float("-inf")
        vmax = float(v.max) if v.max is not None else float("inf")
        if lo < vmin or hi > vmax:
            raise PlanError(f"{sc.id}: {spec.target} drawn in [{lo:g}, {hi:g}], declared "
                            f"[{vmin:g}, {vmax:g}]")
        out.append(spec)
    return out


def common_plan(plans: Sequence[list[ParamSpec]]) -> list[ParamSpec]:
    """The plan shared by every scenario of a study (one draw table for all controllers)."""
    first = plans[0]
    for p in plans[1:]:
        if [s.target for s in p] != [s.target for s in first]:
            raise PlanError("the scenarios of one study need the same plant and components")
    return first
