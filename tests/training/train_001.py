"""Offline training of seed 001's C3 actor-critic compensator (Sec. 5), with JAX.

    scripts/train-001 [--seed N] [--quick] [--out FILE] [--dist DIR]

Sec. 5 trains the compensator before deploying it: the manipulator model with the irregular
disturbance of Fig. 6, the excitation trajectory of Fig. 7 tracked by the prescribed-performance
controller (C2) with the compensator added, 30 iterations (Fig. 8). Eqs. (36)-(40) are policy
iteration: Q_(i+1) is the value of the policy F_D^i (policy evaluation), F_D^(i+1) minimises
Q_(i+1) (improvement). Here one iteration is:

1. *An episode* of ``length`` s through this project's FMUs (fmpy): the plant ``manip001`` with
   the disturbance (seeded per iteration; the Sec. 5 sensor noise only with ``NOISE``), and C2
   (``manip001_ppc``), whose ``u1_comp``, ``u2_comp`` inputs take F_D as eq. (30) adds it. F_D is
   the actor's plus an exploration term, a Gaussian of ``SIGMA`` V held for ``HOLD`` samples:
   without it u is a function of the state, and the critic's dQ/du, the one thing the actor
   learns from, is not determined by the data (docs/controllers.md). The episode ends at C2's
   first angle-barrier violation, after which C2's law is no longer the loop it was.
2. *Policy evaluation*, eqs. (42)-(45): the critic is fitted to the targets
   delta(k) + lambda Q(k+1) of the last ``REPLAY`` episodes' samples, Q(k+1) with the target
   network of the sweep and the current actor's F_D at k+1, by minimising E_c (43), ``SWEEPS``
   sweeps of Adam on minibatches (the target held during a sweep).
3. *Policy improvement*, eqs. (47)-(49): the actor descends E_a = Q^2 / 2 through the critic over
   the same samples, plus ``BETA`` times the mean square change of F_D / fd_max from the episode's
   actor: a trust region, so that the new actor stays where the critic has data.
4. *Validation*: the actor without exploration on the excitation, with ``VALIDATIONS``
   disturbance and noise seeds no training episode uses; an actor that makes C2 violate its
   angle barrier in one of them is not kept. The best validated actor is kept; training stops after
   ``patience`` iterations without a better one, or at the cap (30, Fig. 8).

C3 (``manip001_ac``) is C2 plus the same compensator inside the FMU. Its model description gives
the compensator's constants (h_c, h_a, lambda, the stage-cost weights, e_ref, fd_max, fd_ramp),
so the trained networks see what C3 computes. The per-sample laws that C3 runs online, (42)-(49)
with h_c, h_a, are ``Compensator`` here, by ``jax.grad``; ``tests/test_manip001.py`` runs both on
one episode and requires the same F_D, Q and commands.

- *Networks*: actor F_D(x_a) and critic Q(x_c), two tanh hidden layers of 64 and a linear output
  each, float64. x_a per joint [q (rad), 10 q_dot (rad/s), x3 / 10 kN, e1 / e_ref, q_d (rad)] with
  C2's observed angles (``Observer``), x_c = [x_a, (u - F_D) / 10 V, F_D / fd_max]: u as C2's part
  and the compensator's.
- *Excitation trajectory* (Fig. 7; its shape is not printed): two sines per joint about the
  scenarios' working range, at rest at t = 0: boom 20 + 8 (1 - cos 0.3 t) + 2 (1 - cos 0.7 t)
  deg, arm -75 + 12 (1 - cos 0.25 t) + 4 (1 - cos 0.6 t) deg; not the test references (Sec. 5's
  sines).
- *Irregular disturbance* (Fig. 6): the plant's own (a seeded sum of four sines), peaks DIST_AMP
  N m, built up over DIST_RAMP s, with the plant's 20 kg payload.
- *Initial weights*: uniform +/- 1/sqrt(fan-in) from ``jax.random`` with the seed, biases 0,
  the actor's output layer scaled by 0.01 so that F_D starts near zero.

Deterministic for a seed: the initial weights, the exploration and the minibatches are seeded,
and the FMUs and the float64 arithmetic are deterministic. Writes
``fmu-controller/resources/manip001_ac/weights.json`` (format ``manip001_ac/2``, which C3 reads
and checks) unless ``--out`` is given, with the command, the library versions and each
iteration's figures. ``--quick``: 2 iterations of 4 s with short fits, for tests; it writes only
with ``--out``.
"""

from __future__ import annotations

import argparse
import json
import math
import shlex
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_DIST = ROOT / "dist"
DEFAULT_OUT = ROOT / "fmu-controller" / "resources" / "manip001_ac" / "weights.json"
FORMAT = "manip001_ac/2"

H = 0.01  # s: the controllers' 10 ms sample and the communication step
DEG = math.pi / 180.0
U_MAX = 10.0  # V: the valve commands' limit
HIDDEN = 64  # units per hidden layer (Sec. 3.4: 2 x 64)
ACTOR_IN, CRITIC_IN = 10, 14
# Peaks of the training disturbance torques (N m), boom and arm: of the order of the 20 kg
# payload's moment at the teeth (about 2 m x 196 N); built up over DIST_RAMP s.
DIST_AMP = (400.0, 200.0)
DIST_RAMP = 2.0
# Excitation (start deg, ((amplitude deg, omega rad/s), ...)) per joint: q = start + sum a (1 -
# cos w t), at rest at t = 0 (a start with a rate beyond k_a2(0) = 2.9 deg/s breaks C2's rate
# barrier at once).
EXCITATION = ((20.0, ((8.0, 0.3), (2.0, 0.7))), (-75.0, ((12.0, 0.25), (4.0, 0.6))))
# Exploration: a Gaussian of SIGMA V on F_D, a new value every HOLD samples. 0.01 V makes C2
# leave its rate barrier in some episodes (measured, docs/controllers.md); 0.003 V does not.
SIGMA = 0.003
HOLD = 5
# The training loop is the model without sensor noise, as Sec. 5 trains on the model (eq. (6))
# with the disturbance: with the Sec. 5 noise C2's measured error is mostly the sensors' (a
# feedback on e1 gains at most 2 %, measured on this loop), and the first improved actor makes
# C2 leave its angle barrier in validation (docs/controllers.md).
NOISE = False
REPLAY = 3  # episodes the fits use: this iteration's and the two before
LR_CRITIC, LR_ACTOR = 1e-3, 3e-4  # Adam steps of the two fits
BETA = 10.0  # trust region of the actor's fit (see the module documentation)
# The validation episodes' disturbance and noise seeds: seed + VALIDATION + j, j < VALIDATIONS
# (no training episode's).
VALIDATION = 1000
VALIDATIONS = 2

PLANT_OUT = ("q1", "q2", "q1_dot", "q2_dot", "p11", "p12", "p21", "p22")
REF_IN = ("q1_d", "q1_d_dot", "q1_d_ddot", "q2_d", "q2_d_dot", "q2_d_ddot")


@dataclass(frozen=True)
class Schedule:
    """How long and how often: up to ``iterations`` of ``length`` s, stopping after
    ``patience`` without a better validation; ``sweeps`` x ``critic_steps`` Adam steps of the
    critic's fit and ``actor_steps`` of the actor's, minibatches of ``batch`` samples."""

    iterations: int
    length: float
    patience: int
    sweeps: int
    critic_steps: int
    actor_steps: int
    batch: int


FULL = Schedule(iterations=30, length=31.4, patience=3, sweeps=10, critic_steps=300,
                actor_steps=100, batch=256)
QUICK = Schedule(iterations=2, length=4.0, patience=2, sweeps=2, critic_steps=100,
                 actor_steps=30, batch=128)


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
    e_ref: float
    fd_max: float
    fd_ramp: float

    @staticmethod
    def of(start: Callable[[str], float]) -> Law:
        return Law(h_c=start("h_c"), h_a=start("h_a"), lam=start("lambda"),
                   m=(start("m_z1"), start("m_z2"), start("m_z3")), p_u=start("p_u"),
                   e_ref=start("e_ref"), fd_max=start("fd_max"), fd_ramp=start("fd_ramp"))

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

    def critic_input(self, xa: Any, u: Any, fd: Any, np_: Any = np) -> Any:
        """x_c = [x_a, (u - F_D) / 10 V, F_D / fd_max] (``np_``: numpy or jax.numpy)."""
        return np_.concatenate([xa, (u - fd) / U_MAX, fd / self.fd_max], axis=-1)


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
             areas: tuple[float, float, float, float], e_ref: float) -> np.ndarray:
    """x_a: per joint [q (rad), 10 q_dot (rad/s), x3 / 10 kN, e1 (deg) / e_ref, q_d (rad)], as
    C3's, with ``q`` the observed angles, x3 = A1 P1 - A2 P2 from the plant's nominal areas
    (C3's nominal model is the plant's geometry)."""
    qd, p = meas[2:4], meas[4:8]
    xa = []
    for i in range(2):
        x3 = areas[2 * i] * p[2 * i] - areas[2 * i + 1] * p[2 * i + 1]
        xa += [q[i], 10.0 * qd[i], x3 / 1e4, (q[i] - ref[i][0]) / DEG / e_ref, ref[i][0]]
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


def mlp(net: Params, x: Any) -> Any:
    """Eqs. (41), (46): tanh hidden layers, a linear output."""
    jnp = jax_module().numpy
    for w, b in net[:-1]:
        x = jnp.tanh(w @ x + b)
    w, b = net[-1]
    return w @ x + b


def actor_output(law: Law, actor: Params, xa: Any, ramp: Any) -> Any:
    """Eq. (46), kept inside +/- fd_max and faded in (C3's sample)."""
    jnp = jax_module().numpy
    return ramp * law.fd_max * jnp.tanh(mlp(actor, xa) / law.fd_max)


class Compensator:
    """The per-sample laws of C3's online adaptation in JAX: F_D of a sample, then (42)-(49)."""

    def __init__(self, actor: Params, critic: Params, law: Law) -> None:
        jax = jax_module()
        jnp = jax.numpy
        self.actor, self.critic, self.law = actor, critic, law
        self.prev: tuple[Any, float] | None = None

        def learn(actor: Params, critic: Params, xa: Any, u: Any, ramp: Any, prev_xc: Any,
                  prev_delta: Any, has_prev: Any) -> tuple[Params, Params, Any, Any]:
            fd = actor_output(law, actor, xa, ramp)
            xc = law.critic_input(xa, u, fd, jnp)
            q = mlp(critic, xc)[0]
            # Eqs. (42)-(45): e_c = delta(k-1) + lambda Q(k) - Q(k-1), E_c = e_c^2 / 2 in the
            # weights of Q(k-1), the target held; no update at the first sample.
            target = prev_delta + law.lam * jax.lax.stop_gradient(q)

            def e_c(c: Params) -> Any:
                return 0.5 * (target - mlp(c, prev_xc)[0]) ** 2

            g_c = jax.grad(e_c)(critic)
            new_critic = jax.tree_util.tree_map(lambda w, g: w - law.h_c * has_prev * g,
                                                critic, g_c)
            # Eqs. (47)-(49): E_a = Q^2 / 2 through this sample's critic, C2's part u - F_D
            # held, none where the valve saturates.
            free = (jnp.abs(u) < U_MAX).astype(u.dtype)
            u_c2 = u - fd

            def e_a(a: Params) -> Any:
                f = fd + free * (actor_output(law, a, xa, ramp) - fd)
                return 0.5 * mlp(critic, law.critic_input(xa, u_c2 + f, f, jnp))[0] ** 2

            g_a = jax.grad(e_a)(actor)
            new_actor = jax.tree_util.tree_map(lambda w, g: w - law.h_a * g, actor, g_a)
            return new_actor, new_critic, q, xc

        self._fd = jax.jit(lambda a, xa, ramp: actor_output(law, a, xa, ramp))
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
@dataclass(frozen=True)
class Exploration:
    """F_D's exploration: a Gaussian of ``sigma`` V per joint, redrawn every ``hold`` samples
    from ``rng``."""

    sigma: float
    hold: int
    rng: np.random.Generator


@dataclass
class Episode:
    """Recorded samples of one episode: commands u (V), F_D (V, as applied), Q, stage cost,
    errors (deg), the actor's inputs x_a and the fade-in; ``violated_at``: the first sample of
    C2's angle-barrier violation (the episode's samples end there), or None."""

    u: np.ndarray
    fd: np.ndarray
    q: np.ndarray
    delta: np.ndarray
    e_deg: np.ndarray
    xa: np.ndarray
    ramp: np.ndarray
    violated_at: int | None = None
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
                c3_weights: Path | None = None, actor: Params | None = None,
                explore: Exploration | None = None, stop_at_violation: bool = False,
                c3_params: dict[str, float] | None = None, noise: bool = NOISE) -> Episode:
        """``length`` s of the excitation with the disturbance and the sensor noise of ``seed``:
        C2 with ``comp`` (the JAX per-sample laws, learning) or with ``actor`` (fixed, plus
        ``explore``), or C3 with online adaptation from ``c3_weights`` (the FMU's own laws).
        With ``stop_at_violation`` the episode ends at C2's first angle-barrier violation;
        ``c3_params`` are C3's parameters to set (its learning steps, for example); ``noise``
        switches the Sec. 5 sensor noise on."""
        from excavator_fmu.fmu import Instance

        t0 = time.monotonic()
        c3 = comp is None and actor is None
        ident = "manip001_ac" if c3 else "manip001_ppc"
        plant = Instance(self.fmus["manip001"], "plant")
        ctrl = Instance(self.fmus[ident], "controller")
        n = round(length / H)
        rec = {k: np.zeros((n, w)) for k, w in (("u", 2), ("fd", 2), ("q", 1), ("delta", 1),
                                                 ("e", 2), ("xa", ACTOR_IN), ("ramp", 1))}
        fd_of = None
        if actor is not None:
            fd_of = jax_module().jit(lambda xa, ramp: actor_output(self.law, actor, xa, ramp))
        eps = np.zeros(2)
        violated_at = None
        try:
            r0 = excitation(0.0)
            plant.instantiate()
            plant.setup(0.0, n * H)
            for name, value in (("q1_start", r0[0][0]), ("q2_start", r0[1][0]),
                                ("dist_amp1", DIST_AMP[0]), ("dist_amp2", DIST_AMP[1]),
                                ("dist_ramp", DIST_RAMP), ("dist_seed", seed % 2_147_483_647),
                                ("noise_on", noise), ("noise_seed", seed % 2_147_483_647)):
                plant.set(name, value)
            plant.enter_init()
            plant.exit_init()
            ctrl.instantiate()
            ctrl.setup(0.0, n * H)
            if c3:
                ctrl.set("weights_file", str(c3_weights))
                ctrl.set("adapt_online", True)
                for name, value in (c3_params or {}).items():
                    ctrl.set(name, value)
            ctrl.enter_init()
            vr = lambda inst, names: [inst.vr(x) for x in names]
            vr_meas, vr_u = vr(plant, PLANT_OUT), vr(plant, ("u1", "u2"))
            vr_in = vr(ctrl, REF_IN + PLANT_OUT)
            vr_comp = vr(ctrl, ("u1_comp", "u2_comp"))
            vr_out = vr(ctrl, ("u1", "u2", "z2_1", "z2_2", "z3_1", "z3_2"))
            vr_viol = vr(ctrl, ("violations",))
            vr_c3 = vr(ctrl, ("fd1", "fd2", "q_hat", "stage_cost")) if c3 else []
            observer = Observer(self.tau_q)
            for k in range(n):
                t = k * H
                ref = excitation(t)
                meas = np.array(plant.slave.getReal(vr_meas))
                ctrl.slave.setReal(vr_in, [x for r in ref for x in r] + meas.tolist())
                xa = features(meas, observer(meas[0:2], meas[2:4], t), ref, self.areas,
                              self.law.e_ref)
                ramp = self.law.ramp(t)
                if comp is not None:
                    fd = comp.command(xa, t)
                elif fd_of is not None:
                    fd = np.asarray(fd_of(xa, ramp))
                    if explore is not None:
                        if k % explore.hold == 0:
                            eps = explore.sigma * explore.rng.standard_normal(2)
                        fd = fd + ramp * eps
                if not c3:
                    ctrl.slave.setReal(vr_comp, fd.tolist())
                if k == 0:
                    ctrl.exit_init()
                ctrl.do_step(t, H)
                out = np.array(ctrl.slave.getReal(vr_out))
                u = out[0:2]
                if c3:
                    fd1, fd2, q, delta = ctrl.slave.getReal(vr_c3)
                    fd = np.array([fd1, fd2])
                else:
                    # z1 as C2 computes it: from the observed angles.
                    delta = self.law.stage_cost(xa[[3, 8]] * self.law.e_ref, out[2:4],
                                                out[4:6], u)
                    q = comp.learn(xa, u, t, delta) if comp is not None else 0.0
                if stop_at_violation and ctrl.slave.getInteger(vr_viol)[0] > 0:
                    violated_at = k
                    break
                rec["u"][k], rec["fd"][k], rec["q"][k], rec["delta"][k] = u, fd, q, delta
                rec["e"][k] = [(meas[i] - ref[i][0]) / DEG for i in range(2)]
                rec["xa"][k], rec["ramp"][k] = xa, ramp
                plant.slave.setReal(vr_u, u.tolist())
                plant.do_step(t, H)
        finally:
            ctrl.free()
            plant.free()
        m = n if violated_at is None else violated_at
        return Episode(u=rec["u"][:m], fd=rec["fd"][:m], q=rec["q"][:m, 0],
                       delta=rec["delta"][:m, 0], e_deg=rec["e"][:m], xa=rec["xa"][:m],
                       ramp=rec["ramp"][:m, 0], violated_at=violated_at,
                       seconds=time.monotonic() - t0)


# ----- policy iteration ----------------------------------------------------------------------------
@dataclass
class Samples:
    """Transitions k -> k + 1 of episodes: x_c(k), delta(k), and at k + 1 x_a, C2's part of u
    and the fade-in (the target's F_D at k + 1 is the actor's being evaluated)."""

    xc: np.ndarray
    delta: np.ndarray
    xa: np.ndarray
    u_c2: np.ndarray
    ramp: np.ndarray
    xa1: np.ndarray
    u_c2_1: np.ndarray
    ramp1: np.ndarray

    @staticmethod
    def of(law: Law, episodes: list[Episode]) -> Samples:
        parts: dict[str, list[np.ndarray]] = {k: [] for k in Samples.__dataclass_fields__}
        for ep in episodes:
            xc = np.array([law.critic_input(ep.xa[k], ep.u[k], ep.fd[k])
                           for k in range(len(ep.u))])
            u_c2 = ep.u - ep.fd
            for name, arr in (("xc", xc[:-1]), ("delta", ep.delta[:-1]), ("xa", ep.xa[:-1]),
                              ("u_c2", u_c2[:-1]), ("ramp", ep.ramp[:-1]),
                              ("xa1", ep.xa[1:]), ("u_c2_1", u_c2[1:]),
                              ("ramp1", ep.ramp[1:])):
                parts[name].append(arr)
        return Samples(**{k: np.concatenate(v) for k, v in parts.items()})

    def __len__(self) -> int:
        return len(self.delta)


@dataclass
class Fit:
    """One iteration's figures."""

    critic_loss: tuple[float, float] = (0.0, 0.0)  # E_c over the samples before, after the fit
    actor_loss: tuple[float, float] = (0.0, 0.0)  # the actor's objective before, after
    samples: int = 0
    violated_at: float | None = None  # s, the training episode's end at a violation
    validation: tuple[float, float] = (0.0, 0.0)  # mean |e| (deg) boom, arm
    validation_violated: bool = False
    extra: dict[str, Any] = field(default_factory=dict)


def adam(params: Any, loss: Callable[..., Any], batches: Callable[[int], tuple[Any, ...]],
         steps: int, lr: float) -> tuple[Any, list[float]]:
    """``steps`` Adam steps (beta 0.9, 0.999) of ``loss(params, *batch)`` on ``batches(i)``."""
    jax = jax_module()
    jnp = jax.numpy
    tm = jax.tree_util.tree_map

    @jax.jit
    def update(p: Any, m: Any, v: Any, i: Any, *batch: Any) -> tuple[Any, Any, Any, Any]:
        value, g = jax.value_and_grad(loss)(p, *batch)
        m = tm(lambda a, b: 0.9 * a + 0.1 * b, m, g)
        v = tm(lambda a, b: 0.999 * a + 0.001 * b * b, v, g)
        p = tm(lambda w, a, b: w - lr * (a / (1.0 - 0.9 ** i))
               / (jnp.sqrt(b / (1.0 - 0.999 ** i)) + 1e-8), p, m, v)
        return p, m, v, value

    m = tm(jnp.zeros_like, params)
    v = tm(jnp.zeros_like, params)
    losses = []
    for i in range(1, steps + 1):
        params, m, v, value = update(params, m, v, float(i), *batches(i))
        losses.append(float(value))
    return params, losses


def evaluate_policy(law: Law, critic: Params, actor: Params, s: Samples, rng: np.random.Generator,
                    schedule: Schedule) -> tuple[Params, tuple[float, float]]:
    """Eqs. (40), (42)-(45) on the samples: the critic fitted to delta + lambda Q(k + 1).
    Returns it and E_c (43) over all the samples before the fit (the first sweep's targets)
    and after it (the last sweep's)."""
    jax = jax_module()
    jnp = jax.numpy
    next_fd = jax.jit(jax.vmap(lambda xa, r: actor_output(law, actor, xa, r)))(s.xa1, s.ramp1)
    xc1 = law.critic_input(s.xa1, s.u_c2_1 + np.asarray(next_fd), np.asarray(next_fd))
    q_of = jax.jit(jax.vmap(lambda c, x: mlp(c, x)[0], in_axes=(None, 0)))

    def e_c(c: Params, x: Any, y: Any) -> Any:
        return 0.5 * jnp.mean((jax.vmap(lambda xi: mlp(c, xi)[0])(x) - y) ** 2)

    before = after = 0.0
    for sweep in range(schedule.sweeps):
        y = s.delta + law.lam * np.asarray(q_of(critic, xc1))
        if sweep == 0:
            before = float(e_c(critic, s.xc, y))
        idx = [rng.integers(0, len(s), schedule.batch) for _ in range(schedule.critic_steps)]
        critic, _ = adam(critic, e_c, lambda i, idx=idx, y=y: (s.xc[idx[i - 1]], y[idx[i - 1]]),
                         schedule.critic_steps, LR_CRITIC)
        after = float(e_c(critic, s.xc, y))
    return critic, (before, after)


def improve_policy(law: Law, critic: Params, actor: Params, s: Samples, rng: np.random.Generator,
                   schedule: Schedule) -> tuple[Params, tuple[float, float]]:
    """Eqs. (47)-(49) on the samples: the actor descends Q^2 / 2 through the critic (C2's part
    of u held), within the trust region BETA * |F_D - F_D,old|^2 / fd_max^2. Returns it and that
    objective over all the samples before and after the fit."""
    jax = jax_module()
    jnp = jax.numpy
    old = np.asarray(jax.jit(jax.vmap(lambda xa, r: actor_output(law, actor, xa, r)))(
        s.xa, s.ramp))

    def e_a(a: Params, xa: Any, u_c2: Any, ramp: Any, fd_old: Any) -> Any:
        def one(x: Any, uc: Any, r: Any, f0: Any) -> Any:
            f = actor_output(law, a, x, r)
            q = mlp(critic, law.critic_input(x, uc + f, f, jnp))[0]
            return 0.5 * q * q + BETA * jnp.sum(((f - f0) / law.fd_max) ** 2)

        return jnp.mean(jax.vmap(one)(xa, u_c2, ramp, fd_old))

    before = float(e_a(actor, s.xa, s.u_c2, s.ramp, old))
    idx = [rng.integers(0, len(s), schedule.batch) for _ in range(schedule.actor_steps)]
    actor, _ = adam(actor, e_a, lambda i: (s.xa[idx[i - 1]], s.u_c2[idx[i - 1]],
                                           s.ramp[idx[i - 1]], old[idx[i - 1]]),
                    schedule.actor_steps, LR_ACTOR)
    return actor, (before, float(e_a(actor, s.xa, s.u_c2, s.ramp, old)))

def weights_doc(actor: Params, critic: Params, comment: str,
                training: dict[str, Any] | None = None) -> dict[str, Any]:
    """A weights file (format manip001_ac/2); ``training`` is extra metadata C3 ignores."""
    doc: dict[str, Any] = {"format": FORMAT, "comment": comment}
    if training is not None:
        doc["training"] = training
    doc["actor"], doc["critic"] = to_json(actor), to_json(critic)
    return doc


@dataclass
class Training:
    """The result: the best validated actor, the critic of its iteration, every iteration's
    figures, and the validation of the initial actor (C2 with F_D near zero)."""

    actor: Params
    critic: Params
    best: int  # the iteration the networks come from (0 = the initial ones)
    fits: list[Fit]
    initial_validation: tuple[float, float]


def train(loop: Loop, seed: int, schedule: Schedule,
          progress: Callable[[int, Fit], None] | None = None) -> Training:
    """Policy iteration from ``initial_weights(seed)`` (see the module documentation)."""
    actor, critic = initial_weights(seed)
    rng = np.random.default_rng(seed)
    explore = Exploration(SIGMA, HOLD, rng)

    def validate(a: Params) -> tuple[tuple[float, float], bool]:
        eps = [loop.episode(schedule.length, seed + VALIDATION + j, actor=a,
                            stop_at_violation=True) for j in range(VALIDATIONS)]
        errors = np.mean([ep.mean_abs_error for ep in eps], axis=0)
        return (float(errors[0]), float(errors[1])), any(ep.violated_at is not None
                                                          for ep in eps)

    initial, _ = validate(actor)
    best = (sum(initial), actor, critic, 0)
    episodes: list[Episode] = []
    fits: list[Fit] = []
    for i in range(schedule.iterations):
        ep = loop.episode(schedule.length, seed + i, actor=actor, explore=explore,
                          stop_at_violation=True)
        episodes = (episodes + [ep])[-REPLAY:]
        s = Samples.of(loop.law, episodes)
        critic, c_loss = evaluate_policy(loop.law, critic, actor, s, rng, schedule)
        actor, a_loss = improve_policy(loop.law, critic, actor, s, rng, schedule)
        val, val_violated = validate(actor)
        fit = Fit(critic_loss=c_loss, actor_loss=a_loss, samples=len(s),
                  violated_at=None if ep.violated_at is None else ep.violated_at * H,
                  validation=val, validation_violated=val_violated)
        fits.append(fit)
        if progress is not None:
            progress(i, fit)
        if not val_violated and sum(val) < best[0]:
            best = (sum(val), actor, critic, i + 1)
        elif i + 1 - best[3] >= schedule.patience:
            break
    return Training(actor=best[1], critic=best[2], best=best[3], fits=fits,
                    initial_validation=initial)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/train-001", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=1,
                    help="initial weights, exploration, disturbance and noise seed")
    ap.add_argument("--quick", action="store_true", help="2 short iterations, for tests")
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
        def report(i: int, fit: Fit) -> None:
            b, a = fit.validation
            cut = "" if fit.violated_at is None else f", episode ended at {fit.violated_at:.2f} s"
            print(f"iteration {i + 1:2}: validation mean |e| boom {b:.5f} arm {a:.5f} deg"
                  f"{' (violated)' if fit.validation_violated else ''}; critic loss "
                  f"{fit.critic_loss[0]:.3g} -> {fit.critic_loss[1]:.3g}, actor "
                  f"{fit.actor_loss[0]:.3g} -> {fit.actor_loss[1]:.3g}{cut}", flush=True)

        result = train(loop, args.seed, schedule, report)
    finally:
        loop.close()
    cmd = "scripts/train-001" + "".join(f" {shlex.quote(a)}" for a in (
        argv if argv is not None else sys.argv[1:]))
    b0, a0 = result.initial_validation
    bb, ab = result.fits[result.best - 1].validation if result.best else (b0, a0)
    comment = (f"Written by: {cmd} (tests/training/train_001.py, JAX {jax.__version__}). "
               "Policy iteration of C2 (manip001_ppc) with the actor-critic compensator on the "
               f"manip001 plant: excitation trajectory, irregular disturbance (peaks "
               f"{DIST_AMP[0]:g}, {DIST_AMP[1]:g} N m), sensor noise {'on' if NOISE else 'off'}, "
               f"{len(result.fits)} "
               f"iterations of {schedule.length} s; networks of iteration {result.best}. "
               f"Validation mean |e|: C2 {b0:.5f} / {a0:.5f} deg (boom / arm), these networks "
               f"{bb:.5f} / {ab:.5f} deg.")
    training = {
        "command": cmd,
        "seed": args.seed,
        "quick": args.quick,
        "libraries": {"jax": jax.__version__, "jaxlib": jaxlib.__version__,
                      "numpy": np.__version__, "fmpy": fmpy.__version__},
        "law": {"h_c": loop.law.h_c, "h_a": loop.law.h_a, "lambda": loop.law.lam,
                "m": list(loop.law.m), "p_u": loop.law.p_u, "e_ref": loop.law.e_ref,
                "fd_max": loop.law.fd_max, "fd_ramp": loop.law.fd_ramp},
        "schedule": {k: getattr(schedule, k) for k in Schedule.__dataclass_fields__},
        "exploration": {"sigma_v": SIGMA, "hold_samples": HOLD},
        "fits": {"replay_episodes": REPLAY, "lr_critic": LR_CRITIC, "lr_actor": LR_ACTOR,
                 "beta": BETA},
        "disturbance": {"amp_n_m": list(DIST_AMP), "ramp_s": DIST_RAMP},
        "sensor_noise": NOISE,
        "initial_validation_mean_abs_error_deg": list(result.initial_validation),
        "best_iteration": result.best,
        "iterations": [{"validation_mean_abs_error_deg": list(f.validation),
                        "validation_violated": f.validation_violated,
                        "critic_loss": list(f.critic_loss), "actor_loss": list(f.actor_loss),
                        "samples": f.samples, "episode_violated_at_s": f.violated_at}
                       for f in result.fits],
    }
    text = json.dumps(weights_doc(result.actor, result.critic, comment, training)) + "\n"
    out = args.out if args.out is not None else (None if args.quick else DEFAULT_OUT)
    if out is not None:
        out.write_text(text)
        print(f"wrote {out} ({time.monotonic() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
