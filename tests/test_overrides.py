"""``--set comp.var=value`` on the harness command lines (issue 18 item 3): a good override
changes the run and is recorded in its result files; a bad one is refused before anything runs
with one line on stderr and exit code 3 (2 stays "bad input or a failed run", 1 "a band is not
as recorded")."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from excavator_fmu import family, run
from excavator_fmu import overrides as ov
from excavator_fmu.studies import robustness
from tests.conftest import SCENARIO, require

KP = "controller.kp=1000"  # the scenario's kp is 2000 V/m (2 V/mm)


def _run(dist: Path, out: Path, *extra: str) -> dict:
    rc = run.main([str(require(dist / f"{SCENARIO}.json")), "--results", str(out), *extra])
    assert rc == 0
    return json.loads((out / f"{SCENARIO}.json").read_text())


@pytest.fixture(scope="module")
def runs(dist: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, dict]:
    base = tmp_path_factory.mktemp("overrides")
    return {"plain": _run(dist, base / "plain"),
            "kp": _run(dist, base / "kp", "--set", KP),
            "two": _run(dist, base / "two", "--set", KP, "--set", "plant.m=400")}


def test_a_good_override_changes_the_run_and_is_recorded(runs: dict[str, dict]) -> None:
    plain, kp = runs["plain"]["metrics"]["y"], runs["kp"]["metrics"]["y"]
    # Half the proportional gain: a larger tracking error, not merely a different one.
    assert kp["mean_abs_error"] > 1.2 * plain["mean_abs_error"]
    assert any("controller.kp = 1000.0" in n for n in runs["kp"]["notes"])
    assert not any("--set" in n for n in runs["plain"]["notes"])


def test_overrides_combine(runs: dict[str, dict]) -> None:
    two = runs["two"]
    assert two["metrics"]["y"] != runs["kp"]["metrics"]["y"]
    note = next(n for n in two["notes"] if "--set" in n)
    assert "controller.kp = 1000.0" in note and "plant.m = 400.0" in note


def test_family_applies_the_override_to_its_scenarios(dist: Path, tmp_path: Path,
                                                     runs: dict[str, dict]) -> None:
    rc = family.main([str(require(dist / "servo_sine.family.json")), "--no-plot",
                      "--results", str(tmp_path), "--set", "plant.m=400"])
    assert rc == 0
    fam = json.loads((tmp_path / "servo_sine.json").read_text())
    assert fam["set"] == {"plant.m": 400.0}
    plain = runs["plain"]["metrics"]["y"]["mean_abs_error"]
    assert fam["metrics"][SCENARIO]["y"]["mean_abs_error"] != plain
    assert "plant.m = 400.0" in (tmp_path / "servo_sine.md").read_text()


def test_study_fixes_the_override_in_every_draw(dist: Path, tmp_path: Path) -> None:
    sc = [robustness.load_scenario(dist / f"{SCENARIO}.json")]
    drawn = {p.target for p in robustness.study_plan(sc)}
    assert "controller.kp" not in drawn
    common = dict(names=[SCENARIO], dist=dist, draws=2, seed=11, serial=True, plot=False)
    plain = robustness.study(out=tmp_path / "plain", **common)  # type: ignore[arg-type]
    fixed = robustness.study(out=tmp_path / "kp", settings=[ov.parse(KP)],
                             **common)  # type: ignore[arg-type]
    assert [r["draw"] for r in fixed.rows] == [0, 1]
    for a, b in zip(plain.rows, fixed.rows):
        assert b["y.mean_abs_error"] > 1.2 * a["y.mean_abs_error"]
    js = json.loads((tmp_path / "kp" / f"study_{SCENARIO}.json").read_text())
    assert js["set"] == {"controller.kp": 1000.0}
    assert "set" not in json.loads((tmp_path / "plain" / f"study_{SCENARIO}.json").read_text())


# (case, --set text, words the one-line message must hold)
BAD = [
    ("unknown component", "pump.kp=1", ("no component 'pump'", "controller", "plant")),
    ("unknown variable", "controller.kq=1", ("controller has no variable 'kq'",)),
    ("an output", "plant.y=0.1", ("plant.y is output", "only parameters and inputs")),
    ("a local", "plant.u_valve=0.1", ("plant.u_valve is local",)),
    ("a connected input", "plant.u=1", ("connected from controller.u",)),
    ("above max", "plant.m=2e6", ("out of range", "<= 1e+06")),
    ("below min", "controller.kp=-1", ("out of range", ">= 0")),
    ("not a number", "controller.kp=fast", ("'fast' is not a number", "Real")),
    ("not finite", "controller.kp=nan", ("finite",)),
    ("no value", "controller.kp=", ("component.variable=value",)),
    ("no component", "kp=1", ("component.variable=value",)),
    ("set twice", "controller.kp=1", ("set twice",)),
]


@pytest.mark.parametrize("case,spec,words", BAD, ids=[c[0] for c in BAD])
def test_a_bad_override_is_one_line_and_exit_3(dist: Path, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str], case: str,
                                               spec: str, words: tuple[str, ...]) -> None:
    sets = ["--set", spec] * (2 if case == "set twice" else 1)
    rc = run.main([str(require(dist / f"{SCENARIO}.json")), "--results", str(tmp_path),
                   *sets])
    err = capsys.readouterr().err
    assert rc == ov.EXIT_BAD_OVERRIDE, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not list(tmp_path.iterdir()), "nothing runs on a bad override"


def test_the_other_commands_refuse_a_bad_override(dist: Path, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    rc = family.main([str(require(dist / "servo_sine.family.json")), "--no-plot",
                      "--results", str(tmp_path), "--set", "controller.kp=1"])
    err = capsys.readouterr().err.strip().splitlines()
    # servo_sine_ac's controller has no kp: the family names the scenario.
    assert rc == 3 and len(err) == 1 and "servo_sine_ac" in err[0] and "kp" in err[0]
    rc = robustness.main([SCENARIO, "--dist", str(dist), "--results", str(tmp_path),
                          "--serial", "--set", "plant.m=400"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 3 and len(err) == 1 and "plant.m is drawn by the study" in err[0]
    rc = run.main([str(dist / f"{SCENARIO}.json"), "--master", "libcosim", "--set", KP,
                   "--results", str(tmp_path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 3 and len(err) == 1 and "fmpy master" in err[0]
    assert not list(tmp_path.iterdir())
