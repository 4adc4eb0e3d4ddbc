"""Offline training of seed 001's C3 actor-critic compensator (Sec. 5), with JAX.

    scripts/train-001 [--seed N] [--quick] [--out FILE] [--dist DIR]

Sec. 5 trains the compensator before deploying it: the manipulator model with the irregular
disturbance of Fig. 6, the excitation trajectory of Fig. 7 tracked by the prescribed-performance
controller (C2) with the compensator added, 30 iterations (Fig. 8), stopped once the tracking
error is small enough. Here:

- *The loop* is this project's FMUs, run through fmpy: the plant ``manip001`` and C2
  (``manip001_ppc``), whose ``u1_comp``, ``u2_comp`` inputs take F_D as eq. (30) adds it. C3
  (``manip001_ac``) is C2 plus the same compensator inside the FMU; its model description gives
  the compensator's constants (h_c, h_a, lambda, the stage-cost weights, fd_max, fd_ramp), so the
  trained networks are the ones C3 runs.
- *The networks and their learning* are JAX: actor F_D(x_a) and critic Q(x_c), two tanh hidden
  layers of 64 and a linear output each, in float64. Per sample, eqs. (42)-(45) (temporal
  difference of the critic, the target lambda Q(k) held) and (47)-(49) (the actor descends
  Q^2/2 through the critic) with ``jax.grad``: the same laws as C3's online adaptation, derived
  by automatic differentiation instead of C3's hand-written backpropagation.
  ``tests/test_manip001.py`` runs both on one episode and requires the same F_D, Q and commands,
  which checks each implementation against the other. The actor's angles are C2's observed
  ones (``Observer``, the same filter as C2's ``tau_q`` observer, its constant read from C2's
  model description).
- *Excitation trajectory* (Fig. 7; its shape is not printed): two sines per joint about the
  scenarios' working range, at rest at t = 0: boom 20 + 8 (1 - cos 0.3 t) + 2 (1 - cos 0.7 t)
  deg, arm -75 + 12 (1 - cos 0.25 t) + 4 (1 - cos 0.6 t) deg; the plant starts on its t = 0 pose.
- *Irregular disturbance* (Fig. 6): the plant's own (a seeded sum of four sines, ``dist_seed`` =
  the training seed), peaks DIST_AMP N m, with the plant's 20 kg payload.
- *Iterations*: each restarts the plant and C2 (a new episode) and carries only the actor and
  critic over; up to 30 (Fig. 8's boom training) of 31.4 s (one period of the slowest sine),
  stopped once the mean |e| over both joints is below 0.002 deg.
- *Initial weights*: uniform +/- 1/sqrt(fan-in) from ``jax.random`` with the seed, biases 0,
  the actor's output layer scaled by 0.01 so that F_D starts near zero.

Deterministic for a seed: the initial weights are the only random numbers, and the FMUs and the
float64 arithmetic are deterministic. Writes ``fmu-controller/resources/manip001_ac/weights.json``
(format ``manip001_ac/1``, which C3 reads and checks) unless ``--out`` is given, with the
command, the library versions and the mean |e| of every iteration. ``--quick``: 2 iterations of
2 s, for tests; it writes only with ``--out``.
"""

from __future__ import annotations

import argparse
import json
import math
import shlex
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_DIST = ROOT / "dist"
DEFAULT_OUT = ROOT / "fmu-controller" / "resources" / "manip001_ac" / "weights.json"
FORMAT = "manip001_ac/1"

H = 0.01  # s: the controllers' 10 ms sample and the communication step
DEG = math.pi / 180.0
U_MAX = 10.0  # V: the valve commands' limit
HIDDEN = 64  # units per hidden layer (Sec. 3.4: 2 x 64)
ACTOR_IN, CRITIC_IN = 10, 12
# Peaks of the training disturbance torques (N m), boom and arm: of the order of the 20 kg
# payload's moment at the teeth (about 2 m x 196 N).
DIST_AMP = (400.0, 200.0)
# Excitation (start deg, ((amplitude deg, omega rad/s), ...)) per joint: q = start + sum a (1 -
# cos w t), at rest at t = 0 (a start with a rate beyond k_a2(0) = 2.9 deg/s breaks C2's rate
# barrier at once).
EXCITATION = ((20.0, ((8.0, 0.3), (2.0, 0.7))), (-75.0, ((12.0, 0.25), (4.0, 0.6))))

PLANT_OUT = ("q1", "q2", "q1_dot", "q2_dot", "p11", "p12", "p21", "p22")
REF_IN = ("q1_d", "q1_d_dot", "q1_d_ddot", "q2_d", "q2_d_dot", "q2_d_ddot")


@dataclass(frozen=True)
class Schedule:
    """How long and how often: iterations of ``length`` s until the mean |e| < threshold (deg)."""

    iterations: int
    length: float
    threshold: float


FULL = Schedule(iterations=30, length=31.4, threshold=0.002)
QUICK = Schedule(iterations=2, length=2.0, threshold=0.0)


def excitation(t: float) -> list[tuple[float, float, float]]:
    """The excitation trajectory (q, q_dot, q_ddot) per joint (rad) at ``t``."""
    out = []
    for start, sines in EXCITATION:
        q, qd, qdd = start * DEG, 0.0, 0.0
        for a, w in sines:
            s, c = math.sin(w * t), math.cos(w * t)
            q += a * DEG * (1.0 - c)
            qd += a * DEG * w * s
            qdd += a * DEG * w * w * c
        out.append((q, qd, qdd))
    return out


@dataclass(frozen=True)
class Law:
    """C3's compensator constants, read from its model description (start values)."""

    h_c: float
    h_a: float
    lam: float
    m: tuple[float, float, float]
    p_u: float
    fd_max: float
    fd_ramp: float

    @staticmethod
    def of(start: Callable[[str], float]) -> Law:
        return Law(h_c=start("h_c"), h_a=start("h_a"), lam=start("lambda"),
                   m=(start("m_z1"), start("m_z2"), start("m_z3")), p_u=start("p_u"),
                   fd_max=start("fd_max"), fd_ramp=start("fd_ramp"))

    def ramp(self, t: float) -> float:
        """The fade-in 1 - exp(-t / fd_ramp) of F_D (1 without one)."""
        return -math.expm1(-max(t, 0.0) / self.fd_ramp) if self.fd_ramp > 0.0 else 1.0

    def stage_cost(self, e1_deg: np.ndarray, z2: np.ndarray, z3: np.ndarray,
                   u: np.ndarray) -> float:
        """Eq. (31) summed over the joints: z1 in deg, z2 in rad/s -> deg/s, z3 in N -> kN."""
        d = 0.0
        for i in range(2):
            z = (e1_deg[i], z2[i] / DEG, z3[i] / 1e3)
            d += self.m[0] * z[0] * z[0] + self.m[1] * z[1] * z[1] + self.m[2] * z[2] * z[2]
            d += self.p_u * u[i] * u[i]
        return d


class Observer:
    """C2's angle observer (``manip001_ppc.rs``, ``observed_angles``), which C3's features see:
    q predicted with the trapezoid of the measured rates and corrected by 1 - exp(-dt / tau_q)
    of its distance to the measured angle; the measured angle at the first sample or with
    tau_q = 0. The same arithmetic in the same order, so the features agree to rounding."""

    def __init__(self, tau_q: float) -> None:
        self.tau_q = tau_q
        self.last: tuple[np.ndarray, np.ndarray, float] | None = None

    def __call__(self, q: np.ndarray, qd: np.ndarray, t: float) -> np.ndarray:
        if self.last is not None and self.tau_q > 0.0 and t - self.last[2] > 0.0:
            q_prev, qd_prev, t_prev = self.last
            dt = t - t_prev
            gain = -math.expm1(-dt / self.tau_q)
            pred = q_prev + 0.5 * dt * (qd_prev + qd)
            q = pred + gain * (q - pred)
        self.last = (q, qd, t)
        return q


def features(meas: np.ndarray, q: np.ndarray, ref: list[tuple[float, float, float]],
             areas: tuple[float, float, float, float]) -> np.ndarray:
    """x_a: per joint [q (rad), 10 q_dot (rad/s), x3 / 10 kN, e1 (deg), q_d (rad)], as C3's,
    with ``q`` the observed angles, x3 = A1 P1 - A2 P2 from the plant's nominal areas (C3's
    nominal model is the plant's geometry)."""
    qd, p = meas[2:4], meas[4:8]
    xa = []
    for i in range(2):
        x3 = areas[2 * i] * p[2 * i] - areas[2 * i + 1] * p[2 * i + 1]
        xa += [q[i], 10.0 * qd[i], x3 / 1e4, (q[i] - ref[i][0]) / DEG, ref[i][0]]
    return np.array(xa)


# ----- networks (JAX) ----------------------------------------------------------------------------
Params = list[tuple[Any, Any]]  # [(W (out, in), b (out,)), ...]


def jax_module() -> Any:
    """JAX in float64 (imported on use: the harness does not need it)."""
    import jax

    jax.config.update("jax_enable_x64", True)
    return jax


def initial_weights(seed: int) -> tuple[Params, Params]:
    """Seeded actor and critic: uniform +/- 1/sqrt(fan-in), biases 0, actor output x 0.01."""
    jax = jax_module()
    key = jax.random.PRNGKey(seed)

    def net(shape: list[int], out_scale: float) -> Params:
        nonlocal key
        layers = []
        for k in range(len(shape) - 1):
            key, sub = jax.random.split(key)
            s = 1.0 / math.sqrt(shape[k]) * (out_scale if k == len(shape) - 2 else 1.0)
            w = jax.random.uniform(sub, (shape[k + 1], shape[k]), minval=-s, maxval=s,
                                   dtype="float64")
            layers.append((w, jax.numpy.zeros(shape[k + 1])))
        return layers

    return net([ACTOR_IN, HIDDEN, HIDDEN, 2], 0.01), net([CRITIC_IN, HIDDEN, HIDDEN, 1], 1.0)


def to_json(net: Params) -> dict[str, Any]:
    return {"layers": [{"w": np.asarray(w).tolist(), "b": np.asarray(b).tolist()} for w, b in net]}


def from_json(doc: dict[str, Any]) -> Params:
    jnp = jax_module().numpy
    return [(jnp.array(l["w"], dtype="float64"), jnp.array(l["b"], dtype="float64"))
            for l in doc["layers"]]


class Compensator:
    """The actor-critic of Sec. 3.4 in JAX: F_D of a sample, then its updates (42)-(49)."""

    def __init__(self, actor: Params, critic: Params, law: Law) -> None:
        jax = jax_module()
        jnp = jax.numpy
        self.actor, self.critic, self.law = actor, critic, law
        self.prev: tuple[Any, float] | None = None

        def mlp(net: Params, x: Any) -> Any:
            for w, b in net[:-1]:
                x = jnp.tanh(w @ x + b)
            w, b = net[-1]
            return w @ x + b

        def fd(actor: Params, xa: Any, ramp: Any) -> Any:
            # Eq. (46), kept inside +/- fd_max and faded in (C3's sample).
            return ramp * law.fd_max * jnp.tanh(mlp(actor, xa) / law.fd_max)

        def learn(actor: Params, critic: Params, xa: Any, u: Any, ramp: Any, prev_xc: Any,
                  prev_delta: Any, has_prev: Any) -> tuple[Params, Params, Any, Any]:
            xc = jnp.concatenate([xa, u / U_MAX])
            q = mlp(critic, xc)[0]
            # Eqs. (42)-(45): e_c = delta(k-1) + lambda Q(k) - Q(k-1), E_c = e_c^2 / 2 in the
            # weights of Q(k-1), the target held; no update at the first sample.
            target = prev_delta + law.lam * jax.lax.stop_gradient(q)

            def e_c(c: Params) -> Any:
                return 0.5 * (target - mlp(c, prev_xc)[0]) ** 2

            g_c = jax.grad(e_c)(critic)
            new_critic = jax.tree_util.tree_map(lambda w, g: w - law.h_c * has_prev * g,
                                                critic, g_c)
            # Eqs. (47)-(49): E_a = Q^2 / 2 through this sample's critic; u = C2's command +
            # F_D below saturation (du/dF_D = 0 on the limit).
            free = (jnp.abs(u) < U_MAX).astype(u.dtype)
            u_c2 = u - free * fd(actor, xa, ramp)

            def e_a(a: Params) -> Any:
                uu = u_c2 + free * fd(a, xa, ramp)
                return 0.5 * mlp(critic, jnp.concatenate([xa, uu / U_MAX]))[0] ** 2

            g_a = jax.grad(e_a)(actor)
            new_actor = jax.tree_util.tree_map(lambda w, g: w - law.h_a * g, actor, g_a)
            return new_actor, new_critic, q, xc

        self._fd = jax.jit(fd)
        self._learn = jax.jit(learn)
        self._zero_xc = jnp.zeros(CRITIC_IN)

    def command(self, xa: np.ndarray, t: float) -> np.ndarray:
        """F_D (V) of the sample at ``t``."""
        return np.asarray(self._fd(self.actor, xa, self.law.ramp(t)))

    def learn(self, xa: np.ndarray, u: np.ndarray, t: float, delta: float) -> float:
        """The updates of the sample whose command was ``u`` and stage cost ``delta``;
        returns its Q."""
        prev_xc, prev_delta = self.prev if self.prev is not None else (self._zero_xc, 0.0)
        self.actor, self.critic, q, xc = self._learn(
            self.actor, self.critic, xa, u, self.law.ramp(t), prev_xc, prev_delta,
            1.0 if self.prev is not None else 0.0)
        self.prev = (xc, delta)
        return float(q)


# ----- one episode through the FMUs ----------------------------------------------------------------
@dataclass
class Episode:
    """Recorded samples of one episode: commands, F_D, Q, stage cost, errors (deg)."""

    u: np.ndarray
    fd: np.ndarray
    q: np.ndarray
    delta: np.ndarray
    e_deg: np.ndarray
    seconds: float = 0.0

    @property
    def mean_abs_error(self) -> tuple[float, float]:
        m = np.mean(np.abs(self.e_deg), axis=0)
        return float(m[0]), float(m[1])


class Loop:
    """The unpacked FMUs of the training loop from ``dist`` (plant, C2, and C3 for its
    constants); ``close()`` removes the unpacked files."""

    def __init__(self, dist: Path) -> None:
        from excavator_fmu.fmu import UnpackedFmu

        self.fmus: dict[str, Any] = {}
        for ident in ("manip001", "manip001_ppc", "manip001_ac"):
            path = dist / f"{ident}.fmu"
            if not path.exists():
                self.close()
                raise SystemExit(f"train-001: {path} is missing (run scripts/build-fmus)")
            self.fmus[ident] = UnpackedFmu(path)
        ac = self.fmus["manip001_ac"]
        self.law = Law.of(lambda n: float(ac.var(n).start))
        self.tau_q = float(self.fmus["manip001_ppc"].var("tau_q").start)
        plant = self.fmus["manip001"]
        a11, a12, a21, a22 = (float(plant.var(n).start) for n in ("a11", "a12", "a21", "a22"))
        self.areas = (a11, a12, a21, a22)

    def close(self) -> None:
        for f in self.fmus.values():
            f.cleanup()

    def episode(self, length: float, seed: int, comp: Compensator | None = None,
                c3_weights: Path | None = None) -> Episode:
        """``length`` s of the excitation: C2 with ``comp`` (the JAX compensator, learning),
        or C3 with online adaptation from ``c3_weights`` (the FMU's own laws)."""
        from excavator_fmu.fmu import Instance

        t0 = time.monotonic()
        ident = "manip001_ppc" if comp is not None else "manip001_ac"
        plant = Instance(self.fmus["manip001"], "plant")
        ctrl = Instance(self.fmus[ident], "controller")
        n = int(round(length / H))
        rec = {k: np.zeros((n, w)) for k, w in (("u", 2), ("fd", 2), ("q", 1), ("delta", 1),
                                                 ("e", 2))}
        try:
            r0 = excitation(0.0)
            plant.instantiate()
            plant.setup(0.0, n * H)
            for name, value in (("q1_start", r0[0][0]), ("q2_start", r0[1][0]),
                                ("dist_amp1", DIST_AMP[0]), ("dist_amp2", DIST_AMP[1]),
                                ("dist_seed", seed % 2_147_483_647)):
                plant.set(name, value)
            plant.enter_init()
            plant.exit_init()
            ctrl.instantiate()
            ctrl.setup(0.0, n * H)
            if comp is None:
                ctrl.set("weights_file", str(c3_weights))
                ctrl.set("adapt_online", True)
            ctrl.enter_init()
            vr = lambda inst, names: [inst.vr(x) for x in names]  # noqa: E731
            vr_meas, vr_u = vr(plant, PLANT_OUT), vr(plant, ("u1", "u2"))
            vr_in = vr(ctrl, REF_IN + PLANT_OUT)
            vr_comp = vr(ctrl, ("u1_comp", "u2_comp"))
            vr_out = vr(ctrl, ("u1", "u2", "z2_1", "z2_2", "z3_1", "z3_2"))
            vr_c3 = vr(ctrl, ("fd1", "fd2", "q_hat", "stage_cost")) if comp is None else []
            observer = Observer(self.tau_q)
            for k in range(n):
                t = k * H
                ref = excitation(t)
                meas = np.array(plant.slave.getReal(vr_meas))
                ctrl.slave.setReal(vr_in, [x for r in ref for x in r] + meas.tolist())
                xa = features(meas, observer(meas[0:2], meas[2:4], t), ref, self.areas)
                if comp is not None:
                    fd = comp.command(xa, t)
                    ctrl.slave.setReal(vr_comp, fd.tolist())
                if k == 0:
                    ctrl.exit_init()
                ctrl.do_step(t, H)
                out = np.array(ctrl.slave.getReal(vr_out))
                u = out[0:2]
                if comp is not None:
                    # z1 as C2 computes it: from the observed angles.
                    delta = self.law.stage_cost(xa[[3, 8]], out[2:4], out[4:6], u)
                    q = comp.learn(xa, u, t, delta)
                else:
                    fd1, fd2, q, delta = ctrl.slave.getReal(vr_c3)
                    fd = np.array([fd1, fd2])
                rec["u"][k], rec["fd"][k], rec["q"][k], rec["delta"][k] = u, fd, q, delta
                rec["e"][k] = [(meas[i] - ref[i][0]) / DEG for i in range(2)]
                plant.slave.setReal(vr_u, u.tolist())
                plant.do_step(t, H)
        finally:
            ctrl.free()
            plant.free()
        return Episode(u=rec["u"], fd=rec["fd"], q=rec["q"][:, 0], delta=rec["delta"][:, 0],
                       e_deg=rec["e"], seconds=time.monotonic() - t0)


def weights_doc(actor: Params, critic: Params, comment: str,
                training: dict[str, Any] | None = None) -> dict[str, Any]:
    """A weights file (format manip001_ac/1); ``training`` is extra metadata C3 ignores."""
    doc: dict[str, Any] = {"format": FORMAT, "comment": comment}
    if training is not None:
        doc["training"] = training
    doc["actor"], doc["critic"] = to_json(actor), to_json(critic)
    return doc


def train(loop: Loop, seed: int, schedule: Schedule,
          progress: Callable[[int, Episode], None] | None = None
          ) -> tuple[Params, Params, list[Episode]]:
    """Iterations from ``initial_weights(seed)``; returns the networks and every episode."""
    actor, critic = initial_weights(seed)
    history = []
    for i in range(schedule.iterations):
        comp = Compensator(actor, critic, loop.law)
        ep = loop.episode(schedule.length, seed, comp=comp)
        actor, critic = comp.actor, comp.critic
        history.append(ep)
        if progress is not None:
            progress(i, ep)
        if 0.5 * sum(ep.mean_abs_error) < schedule.threshold:
            break
    return actor, critic, history


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/train-001", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=1, help="initial weights and disturbance seed")
    ap.add_argument("--quick", action="store_true", help="2 iterations of 2 s, for tests")
    ap.add_argument("--out", type=Path, default=None,
                    help=f"weights file (default {DEFAULT_OUT.relative_to(ROOT)}; with --quick "
                         "nothing is written unless given)")
    ap.add_argument("--dist", type=Path, default=DEFAULT_DIST, help="folder of the built FMUs")
    args = ap.parse_args(argv)
    import fmpy
    import jax
    import jaxlib

    schedule = QUICK if args.quick else FULL
    loop = Loop(args.dist)
    t0 = time.monotonic()
    try:
        def report(i: int, ep: Episode) -> None:
            b, a = ep.mean_abs_error
            print(f"iteration {i + 1:2}: mean |e| boom {b:.5f} arm {a:.5f} deg "
                  f"({ep.seconds:.1f} s)", flush=True)

        actor, critic, history = train(loop, args.seed, schedule, report)
    finally:
        loop.close()
    cmd = "scripts/train-001" + "".join(f" {shlex.quote(a)}" for a in (
        argv if argv is not None else sys.argv[1:]))
    last = history[-1].mean_abs_error
    comment = (f"Written by: {cmd} (tests/training/train_001.py, JAX {jax.__version__}). C2 "
               f"(manip001_ppc) with the actor-critic compensator on the manip001 plant, "
               f"excitation trajectory and irregular disturbance (peaks {DIST_AMP[0]:g}, "
               f"{DIST_AMP[1]:g} N m, seed {args.seed}), {len(history)} iterations of "
               f"{schedule.length} s (cap {schedule.iterations}, threshold {schedule.threshold} "
               f"deg mean |e|); last iteration's mean |e| boom {last[0]:.5f} arm {last[1]:.5f} "
               "deg.")
    training = {
        "command": cmd,
        "seed": args.seed,
        "quick": args.quick,
        "libraries": {"jax": jax.__version__, "jaxlib": jaxlib.__version__,
                      "numpy": np.__version__, "fmpy": fmpy.__version__},
        "law": {"h_c": loop.law.h_c, "h_a": loop.law.h_a, "lambda": loop.law.lam,
                "m": list(loop.law.m), "p_u": loop.law.p_u, "fd_max": loop.law.fd_max,
                "fd_ramp": loop.law.fd_ramp},
        "schedule": {"iterations": schedule.iterations, "length_s": schedule.length,
                     "threshold_deg": schedule.threshold},
        "mean_abs_error_deg": [list(ep.mean_abs_error) for ep in history],
    }
    text = json.dumps(weights_doc(actor, critic, comment, training)) + "\n"
    out = args.out if args.out is not None else (None if args.quick else DEFAULT_OUT)
    if out is not None:
        out.write_text(text)
        print(f"wrote {out} ({time.monotonic() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
