"""The measured cases of section IV in time (Fig. 6 of the paper: the contact force after
the controller is switched on, Δt = 10 ms, test a): the continuous controller at
P = 5, 10, 13 and the measured-unstable 13.5, act-and-wait (K = 2) at P = 13, 20, 27
and the measured-unstable 27.5. Simulated by the exact zero-order-hold loop (17)–(21)
with the motion inside every sample (:func:`derive.responses.hold_response`), beside the
paper's idealization (11) without the digital effects (the analogue P control, for which
the paper notes that no gain is unstable). From rest at zero contact force: x = −q_d,
ẋ = 0, the sample before the switch x(−1) = −q_d; the force is F/F_d = 1 + x/q_d. The
Coulomb friction of the experiment (C = 16.5 N) is left out, as in the stability analysis."""
from __future__ import annotations

import numpy as np
import sympy as sp
from scipy.linalg import expm

from .. import responses
from ..models.act_and_wait import MEASURED, ZETA
from ..symbolic.declarations import Derivation
from .tables import Figure, Table

CASES = {"continuous": (1, (5.0, 10.0, 13.0, 13.5)), "act_and_wait": (2, (13.0, 20.0, 27.0, 27.5))}
"""Fig. 6's gains per controller (K), with the gain measured unstable last."""
DT = 0.01
"""Sampling time of test a [s]."""
SAMPLES = 150
"""1.5 s after the switch, as Fig. 6 shows."""
INSIDE = 10
"""Points inside each sample (every second one drawn, to keep the figure small)."""


def _matrices(derivation: Derivation, alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """Ahat, Bhat of (18) at test a (zeta of the paper)."""
    found = []
    for key in ("Ahat", "Bhat"):
        expr = derivation.formula(key).expr
        values = {s: {"alpha": alpha, "zeta": ZETA}[s.name] for s in expr.free_symbols}
        found.append(np.array(sp.N(expr.subs(values)), dtype=float))
    return found[0], found[1].reshape(-1)


def _analogue(a: np.ndarray, b: np.ndarray, P: float, t: np.ndarray) -> np.ndarray:
    """x(t) of (11) without sampling and delay: x' = (Ahat + Bhat (P, 0)) x from (−1, 0)."""
    closed = a + np.outer(b, [P, 0.0])
    step = expm(closed * (t[1] - t[0]))
    return responses.map_response(step, np.array([-1.0, 0.0]), t.size - 1)[:, 0]


def cases(derivation: Derivation, alpha: float, critical: dict) -> tuple[Table, Figure]:
    """The table of the measured cases and the figure of their force histories; ``critical``:
    the predicted critical gain per controller at test a."""
    a, b = _matrices(derivation, alpha)
    panels, rows = {}, []
    for name, (period, gains) in CASES.items():
        stable, unstable = (float(v) for v in MEASURED[name])
        panels[name] = []
        for P in gains:
            t, x = responses.hold_response(a, b, np.array([[P, 0.0]]), [-1.0, 0.0], SAMPLES, period=period,
                                           inside=INSIDE)
            force = 1.0 + x[:, 0]
            ideal = 1.0 + _analogue(a, b, P, t)
            samples = x[::INSIDE * period]
            rate = responses.fitted_rate(t[::INSIDE * period] * DT, samples)
            observed = "unstable" if P >= unstable else "stable" + (" (at the edge)" if P == stable else "")
            rows.append((name.replace("_", "-"), P, observed, "stable" if P < critical[name] else "unstable",
                         float(rate), float(100 * (force.max() - 1.0)), float(100 * (ideal.max() - 1.0))))
            panels[name].append((P, t[::2] * DT, force[::2], ideal[::2]))
    table = Table("fig6_cases", "Fig. 6 and the measured gains of test a in time (dt = 10 ms, zeta = 1.57)",
                  ("controller", "P", "observed", "exact map", "decay rate [1/s]", "overshoot [%]",
                   "overshoot, analogue (11) [%]"), tuple(rows),
                  f"Predicted critical gains at test a: {critical['continuous']:.4g} (continuous), "
                  f"{critical['act_and_wait']:.4g} (act-and-wait). The decay rate is fitted from the simulated "
                  "samples (log of the spectral radius per second); the overshoot is that of F/F_d after the "
                  "switch-on from zero force, with the motion inside the samples (10 points each). The analogue "
                  "column is the paper's idealization (11), which is stable for every P.")
    figure = Figure("fig6_response", "Fig. 6 in time: the contact force after the controller is switched on",
                    "F/F_d of the exact sampled loop (solid, the motion inside every 10 ms sample by the exact "
                    "flow with the held force), the gains of Fig. 6 and the measured-unstable one (red); dotted: "
                    "the analogue P control (11) at the largest stable measured gain. As observed, the overshoot "
                    "grows with P and act-and-wait at P = 13 overshoots far less than the continuous controller; "
                    "unlike the experiment, the model still decays at the gains measured unstable (13.5, 27.5): "
                    "its critical gains lie about 12 % above the measured ones. Friction neglected.",
                    draw_cases, {"panels": panels}, size=(6.4, 5.6))
    return table, figure


def draw_cases(fig, data) -> None:
    axes = fig.subplots(2, 1, sharex=True)
    for ax, (name, panel) in zip(axes, data["panels"].items()):
        for i, (P, t, force, ideal) in enumerate(panel):
            last = i == len(panel) - 1
            ax.plot(t, force, "-", linewidth=0.9 if not last else 0.7, color="C3" if last else f"C{i}",
                    label=f"P = {P:g}" + (" (measured unstable)" if last else ""))
            if i == len(panel) - 2:
                ax.plot(t, ideal, ":", linewidth=0.9, color=f"C{i}", label=f"analogue (11), P = {P:g}")
        ax.set_ylabel(f"{name.replace('_', '-')}\n" + r"$F/F_d$", fontsize=8)
        ax.legend(fontsize=7, loc="lower right", ncol=2)
        ax.grid(True, linewidth=0.3)
    axes[-1].set_xlabel("time after the switch-on [s]")
    fig.tight_layout()
