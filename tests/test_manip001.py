"""Seed 001 (the two-joint manipulator: C1 PI, C2 prescribed performance + RBF, C3 C2 +
actor-critic): the `manip001_sine` (noise-free) and `manip001_sine_noise` (the sensor noise of Sec. 5)
families in both masters, every check as recorded with its declaration (the family files); C2's and C3's
prescribed band q_d +/- k_a1(t) at every sample; the JAX trainer against C3's own update laws.
``pytest -k 001`` runs only these."""
from __future__ import annotations

import functools
import json
from pathlib import Path

import numpy as np
import pytest

from excavator_fmu.family import FamilyRun, load_family, run_family

FAMILIES = ("manip001_sine", "manip001_sine_noise")


@functools.cache
def _run(dist: Path, which: str, family: str) -> FamilyRun:
    """One run of ``family`` in master ``which``, shared by the tests below."""
    path = dist / f"{family}.family.json"
    if not path.exists():
        pytest.fail(f"{path} is missing (dist/ exists but the packager did not write it)")
    return run_family(load_family(path), which)


@pytest.mark.fmu
@pytest.mark.parametrize("family,which", [
    ("manip001_sine", "fmpy"), ("manip001_sine", "libcosim"), ("manip001_sine_noise", "fmpy"),
    ("manip001_dist", "fmpy"),
])
def test_001_family_checks(dist: Path, which: str, family: str) -> None:
    """Bands, orderings and ratios of the family: each holds or misses exactly as recorded for
    the master (side and figure)."""
    run = _run(dist, which, family)
    assert run.failures == []


# With the rig's sensor noise and libcosim's extra step of loop delay (a Jacobi master) C2 and
# C3 leave their bounds at the start and diverge; each alone they hold (manip001_sine in
# libcosim, manip001_sine_noise in the harness master). The PI holds. The comparison checks mean
# nothing on a diverged loop, so the divergence itself is asserted.
DIVERGED_DEG = 5.0  # mean |e| above this (deg) on either joint: measured 13 / 36 deg


@pytest.mark.fmu
def test_001_rig_in_libcosim_c2_and_c3_diverge_and_the_pi_holds(dist: Path) -> None:
    run = _run(dist, "libcosim", "manip001_sine_noise")
    deg = np.degrees(1.0)
    for c in ("ppc", "ac", "ac_frozen"):
        m = run.metrics[f"manip001_rig_{c}"]
        assert max(m[q]["mean_abs_error"] for q in ("q1", "q2")) * deg > DIVERGED_DEG, c
        assert sum(m[q]["barrier_violations"] for q in ("q1", "q2")) > 0, c
    pi = [v for v in run.verdicts if v.check.key.startswith("manip001_rig_pi:")]
    assert pi and all(v.check.holds for v in pi), [v.text for v in pi if not v.check.holds]


@pytest.mark.fmu
@pytest.mark.parametrize("family", FAMILIES)
def test_001_ppc_stays_inside_its_band_and_pi_has_none(dist: Path, family: str) -> None:
    """C2's sampled errors lie strictly inside +/- k_a1(t), which starts at 1.6 deg and decays to
    0.8 deg, noise-free and with the rig's sensor noise; the band's edges are recorded signals,
    and C1 declares none."""
    run = _run(dist, "fmpy", family)
    ids = {sc.id.rsplit("_", 1)[-1]: sc.id for sc in run.family.scenarios}
    res = run.results[ids["ppc"]]
    for q in ("q1", "q2"):
        ref, meas = res[f"controller.{q}_ref"], res[f"controller.{q}_meas"]
        lo, hi = res[f"controller.{q}_lower"], res[f"controller.{q}_upper"]
        assert np.all(lo < meas) and np.all(meas < hi), q
        half = hi - ref
        assert abs(half[1] - np.radians(1.6)) < np.radians(0.01)
        assert abs(half[-1] - np.radians(0.8)) < np.radians(0.001)
    assert "controller.q1_lower" not in run.results[ids["pi"]]


@pytest.mark.fmu
@pytest.mark.parametrize("family", ["manip001_sine", "manip001_dist"])
def test_001_ac_stays_inside_its_band_online_and_frozen(dist: Path, family: str) -> None:
    """C3 (online adaptation and the frozen ablation), noise-free, with and without the
    disturbance: its errors lie inside +/- k_a1(t) at every sample. (With the Sec. 5 sensor
    noise it leaves the band: recorded in manip001_sine_noise and manip001_dist_rig.)"""
    run = _run(dist, "fmpy", family)
    c3 = [s.id for s in run.family.scenarios if s.id.endswith(("_ac", "_ac_frozen"))]
    assert len(c3) == 2
    for sc in c3:
        res = run.results[sc]
        for q in ("q1", "q2"):
            meas = res[f"controller.{q}_meas"]
            lo, hi = res[f"controller.{q}_lower"], res[f"controller.{q}_upper"]
            assert np.all(lo < meas) and np.all(meas < hi), (sc, q)


# C3 against C2 on the disturbed loop (manip001_dist, the harness master): the least reduction
# of mean |e| per joint this test asks for (below the paper's smallest, 7.5 % on the arm, so that
# a compensator that helps but less than the paper's still passes, and no change fails), and the
# least spread of F_D over the run as a fraction of fd_max (a constant bias fails it).
C3_MARGIN = 0.05
FD_SPREAD = 0.25


@pytest.mark.fmu
def test_001_c3_beats_c2_on_the_disturbed_loop(dist: Path) -> None:
    """With its trained weights C3 cuts C2's mean |e| on both joints by C3_MARGIN at least, online
    and frozen, and its compensation F_D varies over the run (std above FD_SPREAD x fd_max on each
    joint): it compensates, it is not a bias."""
    run = _run(dist, "fmpy", "manip001_dist")
    c2 = run.metrics["manip001_dist_ppc"]
    for sc in ("manip001_dist_ac", "manip001_dist_ac_frozen"):
        for q in ("q1", "q2"):
            ratio = run.metrics[sc][q]["mean_abs_error"] / c2[q]["mean_abs_error"]
            assert ratio <= 1.0 - C3_MARGIN, (sc, q, ratio)
    fd_max = 0.02
    res = run.results["manip001_dist_ac"]
    for name in ("controller.fd1", "controller.fd2"):
        fd = res[name]
        assert np.max(np.abs(fd)) <= fd_max + 1e-12
        assert float(np.std(fd)) > FD_SPREAD * fd_max, (name, float(np.std(fd)))


@pytest.fixture(scope="module")
def training_loop(dist: Path):  # type: ignore[no-untyped-def]
    from tests.training.train_001 import Loop

    loop = Loop(dist)
    yield loop
    loop.close()


# The learning steps of the law comparison: C3's default 1e-7 moves the weights too little over
# 3 s for a mismatch of the laws to show; at 1e-4 C2 holds its barrier for the first 5 s of the
# training loop (docs/controllers.md).
LAW_STEP = 1e-4


@pytest.mark.fmu
def test_001_trainer_runs_the_laws_of_c3(training_loop) -> None:  # type: ignore[no-untyped-def]
    """The JAX per-sample laws (C2 FMU + compensator learning by jax.grad) and C3's online
    adaptation (the FMU's hand-written backpropagation), from the shipped weights over 3 s of
    the excitation: the same F_D, Q, commands and errors to rounding. The episode must learn
    (the weights move and F_D is not zero), and laws with another actor step h_a must not
    match, so the comparison can fail."""
    import dataclasses

    import jax

    from tests.training.train_001 import DEFAULT_OUT, Compensator, from_json

    w = json.loads(DEFAULT_OUT.read_text())
    actor, critic = from_json(w["actor"]), from_json(w["critic"])
    steps = {"h_c": LAW_STEP, "h_a": LAW_STEP}
    law = dataclasses.replace(training_loop.law, **steps)
    fmu = training_loop.episode(3.0, 1, c3_weights=DEFAULT_OUT, c3_params=steps)
    comp = Compensator(actor, critic, law)
    lib = training_loop.episode(3.0, 1, comp=comp)
    assert np.max(np.abs(lib.fd)) > 1e-3
    moved = jax.tree_util.tree_map(lambda a, b: float(np.max(np.abs(a - b))), comp.actor, actor)
    assert max(jax.tree_util.tree_leaves(moved)) > 1e-6
    for name, tol in (("fd", 1e-12), ("q", 1e-10), ("delta", 1e-10), ("u", 1e-9),
                      ("e_deg", 1e-9)):
        diff = float(np.max(np.abs(getattr(fmu, name) - getattr(lib, name))))
        assert diff < tol, (name, diff)
    other = dataclasses.replace(law, h_a=2.0 * law.h_a)
    off = training_loop.episode(3.0, 1, comp=Compensator(actor, critic, other))
    assert float(np.max(np.abs(off.fd - fmu.fd))) > 1e-9


# The quick training's least reduction of each fit's loss over all its samples: the critic's
# E_c (43), and the actor's objective (47) plus its trust region, whose Q^2 / 2 is mostly the
# cost of the states, which no F_D removes (measured with seed 3: E_c by 90 % and 88 %, the
# actor's by 1.0 % and 5.8 %).
CRITIC_REDUCTION = 0.5
ACTOR_REDUCTION = 0.005


@pytest.mark.fmu
def test_001_training_is_deterministic_and_its_losses_fall(
        dist: Path, tmp_path: Path, training_loop) -> None:  # type: ignore[no-untyped-def]
    """scripts/train-001 --quick twice with one seed writes identical weights files, of the
    shapes C3 loads (2 x 64 tanh hidden layers; actor 10 -> 2, critic 14 -> 1), with the
    command, JAX's version and each iteration's figures; in every iteration the critic's fit
    cuts E_c by CRITIC_REDUCTION and the actor's fit its objective by ACTOR_REDUCTION at least;
    C3 runs on the file; another seed gives other weights."""
    import subprocess

    root = Path(__file__).resolve().parents[1]

    def train(seed: int, path: Path) -> dict:  # type: ignore[type-arg]
        subprocess.run([str(root / "scripts" / "train-001"), "--quick", "--seed", str(seed),
                        "--out", str(path), "--dist", str(dist)],
                       check=True, cwd=root, timeout=900)
        return json.loads(path.read_text())

    def learned(w: dict) -> tuple:  # type: ignore[type-arg]
        return w["actor"], w["critic"], w["training"]["iterations"]

    out = [train(3, tmp_path / f"w{k}.json") for k in range(2)]
    assert learned(out[0]) == learned(out[1])
    w = out[0]
    assert w["format"] == "manip001_ac/2"
    assert [len(l["b"]) for l in w["actor"]["layers"]] == [64, 64, 2]
    assert [len(l["w"][0]) for l in w["critic"]["layers"]] == [14, 64, 64]
    meta = w["training"]
    assert meta["command"].startswith("scripts/train-001 --quick --seed 3")
    assert meta["libraries"]["jax"] and meta["quick"] is True
    its = meta["iterations"]
    assert len(its) == 2
    for it in its:
        assert all(0.0 < e < 1.0 for e in it["validation_mean_abs_error_deg"])
        c0, c1 = it["critic_loss"]
        a0, a1 = it["actor_loss"]
        assert c1 <= (1.0 - CRITIC_REDUCTION) * c0, it
        assert a1 <= (1.0 - ACTOR_REDUCTION) * a0, it
    ep = training_loop.episode(0.5, 3, c3_weights=tmp_path / "w0.json")
    assert np.all(np.isfinite(ep.u)) and np.max(np.abs(ep.fd)) > 0.0
    assert learned(train(4, tmp_path / "seed4.json")) != learned(out[0])


@pytest.mark.fmu
def test_001_plots_show_the_papers_figures(dist: Path, tmp_path: Path) -> None:
    """Beside each joint's tracking (Figs. 9, 10) the plots show the valve command, C3's
    compensation F_D (Fig. 11) and C2's network estimate (Fig. 12), each recorded and each
    only where the controller has it; the family figure is written."""
    from excavator_fmu.plots import plot_family, plotted_signals

    run = _run(dist, "fmpy", "manip001_sine_noise")
    scs = {sc.id: sc for sc in run.family.scenarios}
    want = {
        "manip001_rig_pi": ["controller.u1"],
        "manip001_rig_ppc": ["controller.u1", "controller.f1_hat_1"],
        "manip001_rig_ac": ["controller.u1", "controller.fd1", "controller.f1_hat_1"],
    }
    for sid, signals in want.items():
        sc = scs[sid]
        assert plotted_signals(sc, run.results[sid], sc.axis("q1")) == signals
    fd = run.results["manip001_rig_ac"]["controller.fd1"]
    assert np.max(np.abs(fd)) <= 0.02 + 1e-12 and np.max(np.abs(fd)) > 0.0
    paths = plot_family("manip001_sine_noise", run.family.scenarios, run.results,
                        [sc.id for sc in run.family.scenarios], tmp_path)
    assert [p.name for p in paths] == ["manip001_sine_noise_q1.png", "manip001_sine_noise_q2.png"]
    assert all(p.stat().st_size > 10_000 for p in paths)
