"""Study of act-and-wait digital force control for REPORT.md: Fig. 2 (vibration
frequencies, stability boundaries, force error over alpha) derived, the 200 x 200
verdict grid, Table I's predicted critical gains, the transition from secondary
Hopf to flip, and the measured cases of Fig. 6 in time (:mod:`.act_and_wait_experiment`).
Numbers from the derived expressions (:func:`controllers` of the model); the physics is
in :mod:`derive.models.act_and_wait`."""
from __future__ import annotations

import numpy as np

from .. import classify
from ..models.act_and_wait import (
    CONTROLLERS,
    DT_MS,
    FREQ_PRINTED,
    MEASURED,
    TESTS,
    controllers,
    predictions,
    transition,
)
from ..models.act_and_wait import ZETA as MEASURED_ZETA
from ..symbolic.declarations import Derivation
from .act_and_wait_experiment import cases
from .forced import step_figure
from .tables import Figure, Study, Table

# Fig. 2: the (alpha, P) chart, 200 x 200 grid; the finer boundary curves use FINE alpha values.
ALPHA_RANGE = (0.25 / 200, 0.25)
P_RANGE = (-5.0, 45.0)
GRID = 200
FINE = 500
STYLE = {"continuous": {"color": "0.6", "lw": 2.5, "label": "continuous (K = 1)"},
         "act_and_wait": {"color": "k", "lw": 1.0, "label": "act-and-wait (K = 2)"}}


def study(derivation: Derivation) -> Study:
    """Table I, the frequencies at test a, the transition and the two charts of Fig. 2."""
    ctrl = controllers({fn.name: fn for fn in derivation.functions})
    alpha_of = {t: float(derivation.formula(f"alpha_{t}").expr) for t in TESTS}
    grid_a = np.linspace(*ALPHA_RANGE, GRID)
    grid_p = np.linspace(*P_RANGE, GRID)
    aa, pp = np.meshgrid(grid_a, grid_p)
    fine = np.linspace(ALPHA_RANGE[0], ALPHA_RANGE[1], FINE)
    numeric = {"grid": (grid_a, grid_p), "grid_stable": {}, "fine": fine, "upper": {}, "lower": {}, "base": {},
               "transition": transition(ctrl), "table": predictions(ctrl, np.array(list(alpha_of.values())))}
    numeric["hopf_at_transition"] = float(ctrl.gains["hopf"](numeric["transition"]))
    for name, kk in CONTROLLERS:
        numeric["grid_stable"][name] = ctrl.verdicts[name](aa, pp)
        upper, upper_unstable = ctrl.edge(name, fine)
        numeric["upper"][name] = upper
        numeric["lower"][name] = ctrl.edge(name, fine, step=-1.0)[0]
        mu, _ = ctrl.critical(name, fine, upper_unstable)
        numeric["base"][name] = classify.base_frequency(mu, kk)
    numeric["frequencies_a"] = {name: numeric["table"][name][0]["frequencies"] for name, _ in CONTROLLERS}
    table, figure = cases(derivation, float(alpha_of["a"]),
                          {name: numeric["table"][name][0]["P"] for name, _ in CONTROLLERS})
    return Study((*_tables(numeric, alpha_of), table), (*_figures(numeric), figure, _step(derivation, alpha_of["a"])))


def _step(derivation: Derivation, alpha: float) -> Figure:
    """A 50 N step of the desired force, act-and-wait K = 2 at test a (k = 7144 N/m, dt = 10 ms)
    below (P = 20) and above (P = 33) the predicted critical gain."""
    k, dt = 7144.0, 0.01
    base = dict(alpha=alpha, zeta=MEASURED_ZETA, K=2, R=1)
    return step_figure(derivation, "eig", {"P = 20": {**base, "P": 20.0}, "P = 33": {**base, "P": 33.0}},
                       level=50.0 / k, unit=k, duration=240, time=(dt, "s"),
                       what="Act-and-wait (K = 2, R = 1) at test a (k = 7144 N/m, dt = 10 ms, zeta = 1.57), below "
                       "and above the predicted critical gain (about 30.8). Friction neglected; the force follows "
                       "the held samples with the motion inside them.")


def _tables(numeric, alpha_of) -> tuple[Table, ...]:
    rows = []
    for i, (t, ms) in enumerate(zip(TESTS, DT_MS)):
        c, w = numeric["table"]["continuous"][i], numeric["table"]["act_and_wait"][i]
        measured_c = "/".join(MEASURED["continuous"]) if i == 0 else None
        measured_w = "/".join(MEASURED["act_and_wait"]) if i == 0 else None
        rows.append((t, ms, 1000 / ms, float(alpha_of[t]), c["P"], c["type"], c["frequencies"][0], measured_c,
                     w["P"], w["type"], w["frequencies"][0], measured_w, w["P"] / c["P"],
                     1 / (1 + c["P"]), 1 / (1 + w["P"])))
    table1 = Table("table1", "Table I: predicted critical gains at the test points (zeta = 1.57, R = 1)",
                   ("test", "dt [ms]", "f_s [Hz]", "alpha", "P_crit continuous", "type", "lowest f_vib/f_s",
                    "measured stable/unstable", "P_crit act-and-wait (K = 2)", "type", "lowest f_vib/f_s",
                    "measured stable/unstable", "ratio", "F_e/C continuous", "F_e/C act-and-wait"),
                   tuple(rows),
                   "alpha = f_n dt with f_n from k and m_b of section IV; P_crit is the largest stable gain "
                   "(`forcestab critical act_and_wait P alpha=... zeta=1.57 K=1|2`); hopf = secondary Hopf "
                   "(complex pair), flip = multiplier -1. Measured values of section IV at test a only.")
    freq_rows = []
    for name, _ in CONTROLLERS:
        derived = numeric["frequencies_a"][name]
        printed = FREQ_PRINTED[name]
        for i, f in enumerate(derived):
            freq_rows.append((name.replace("_", "-"), 100 * f, printed[i] if i < len(printed) else None))
    table2 = Table("frequencies_a", "Vibration frequencies at the stability boundary, test a (f_s = 100 Hz)",
                   ("controller", "derived [Hz]", "printed [Hz]"), tuple(freq_rows),
                   "derived by (26) as derived, phi/(2 pi T) + h/T, below 2 f_s; T = 1 continuous, T = K = 2 "
                   "act-and-wait.")
    table3 = Table("transition", "Act-and-wait (K = 2): boundary types (zeta = 1.57)",
                   ("quantity", "value"),
                   (("alpha where secondary Hopf turns to flip", numeric["transition"]),
                    ("critical P at the transition", numeric["hopf_at_transition"]),
                    ("printed transition alpha", "0.14")))
    return table1, table2, table3


def _figures(numeric) -> tuple[Figure, ...]:
    return (Figure("chart", "Fig. 2 derived: vibration frequencies, stability boundaries, force error",
                   f"zeta = 1.57, R = 1; boundaries on {FINE} alpha values (bisection on the Schur–Cohn verdict), "
                   "frequencies by (26) as derived; dotted: the alpha where the act-and-wait boundary turns from "
                   "secondary Hopf to flip; red marks: gains measured stable/unstable at test a.", draw_chart,
                   numeric, size=(6.4, 7.0)),
            Figure("grid", "Stability charts on the 200 x 200 grid of Fig. 2",
                   "Shaded: stable by the Schur–Cohn verdict at every point of the 200 x 200 (alpha, P) grid; "
                   f"lines: the boundaries on {FINE} alpha values.", draw_grid, numeric, size=(6.4, 3.4)))


def draw_chart(fig, numeric) -> None:
    fine = numeric["fine"]
    top, mid, bottom = fig.subplots(3, 1, sharex=True, gridspec_kw={"height_ratios": [1, 1.4, 1]})
    for name, kk in CONTROLLERS:
        base = numeric["base"][name]
        for h in range(0, 2 * kk + 1):
            for sign in (1, -1):
                f = sign * base + h / kk
                top.plot(fine, np.where((f >= 0) & (f <= 1), f, np.nan), **{**STYLE[name], "label": None})
        mid.plot(fine, numeric["upper"][name], **STYLE[name])
        mid.plot(fine, numeric["lower"][name], **{**STYLE[name], "label": None})
        bottom.plot(fine, 1 / (1 + numeric["upper"][name]), **STYLE[name])
    mid.axvline(numeric["transition"], color="k", ls=":", lw=0.8)
    for name, marker in (("continuous", "x"), ("act_and_wait", "+")):
        for v in MEASURED[name]:
            mid.plot([0.02474], [float(v)], marker, color="C3", ms=5)
    top.set_ylabel(r"$f_\mathrm{vib}/f_s$")
    top.set_ylim(0, 1)
    mid.set_ylabel(r"gain $P$ [1]")
    mid.set_ylim(*P_RANGE)
    handles, labels = mid.get_legend_handles_labels()
    from matplotlib.lines import Line2D
    handles += [Line2D([], [], ls="", marker="x", color="C3", label="measured, continuous"),
                Line2D([], [], ls="", marker="+", color="C3", label="measured, act-and-wait"),
                Line2D([], [], color="k", ls=":", lw=0.8, label="Hopf turns to flip")]
    mid.legend(handles=handles, loc="upper right", fontsize=7)
    bottom.set_ylabel(r"$F_e^\mathrm{max}/C$")
    bottom.set_xlabel(r"frequency ratio $\alpha = f_n/f_s$")
    bottom.set_xlim(0, ALPHA_RANGE[1])
    fig.tight_layout()


def draw_grid(fig, numeric) -> None:
    fine = numeric["fine"]
    axes = fig.subplots(1, 2, sharey=True)
    grid_a, grid_p = numeric["grid"]
    for ax, (name, _kk) in zip(axes, CONTROLLERS):
        ax.contourf(grid_a, grid_p, numeric["grid_stable"][name].astype(float), levels=[0.5, 1.5],
                    colors=["0.85"])
        ax.plot(fine, numeric["upper"][name], "k", lw=0.8)
        ax.plot(fine, numeric["lower"][name], "k", lw=0.8)
        ax.set_title(STYLE[name]["label"], fontsize=9)
        ax.set_xlabel(r"frequency ratio $\alpha$")
        ax.set_xlim(0, ALPHA_RANGE[1])
        ax.set_ylim(*P_RANGE)
    axes[0].set_ylabel(r"gain $P$ [1]")
    from matplotlib.patches import Patch
    axes[1].legend(handles=[Patch(facecolor="0.85", label="stable grid points")], fontsize=7, loc="upper right")
    fig.tight_layout()
