"""Study of force control with actuator dynamics under sampling with zero-order
hold for REPORT.md: the stability chart of Fig. 3, regions labelled by the Schur–Cohn
recursion of ``map_stable`` (:mod:`derive.polynomials` on arrays) on the coefficients
of ``map_charpoly``, with elementwise arithmetic only (so that the figure does not
depend on the LAPACK build; the tests check the labels against the spectral radius of
the map). The physics is in :mod:`derive.models.two_dof_sampled`."""
from __future__ import annotations

import numpy as np
import sympy as sp

from .. import polynomials
from ..models import _two_dof as two_dof
from ..symbolic.declarations import Derivation
from .forced import step_figure
from .tables import Figure, Study

TAU_MAX, P_RANGE = 0.12, (-0.5, 2.5)
COLUMNS, ROWS = 480, 360


def study(derivation: Derivation) -> Study:
    """The chart of Fig. 3 at the parameters (15)."""
    chart = Chart(derivation)
    taus = (np.arange(COLUMNS) + 0.5) * TAU_MAX / COLUMNS
    gains = P_RANGE[0] + (np.arange(ROWS) + 0.5) * (P_RANGE[1] - P_RANGE[0]) / ROWS
    data = {"taus": taus, "gains": gains, "stable": chart.stable(taus[None, :], gains[:, None])}
    return Study(figures=(Figure(
        "chart", "Stability chart, sampling with zero-order hold (Fig. 3)",
        "Shaded: stable (every multiplier of A inside the unit circle, by the Schur-Cohn recursion "
        f"of map_stable on a {COLUMNS} x {ROWS} grid; undecided cells unshaded). Solid: the boundary of the stable "
        f"grid cells; dashed: the "
        "closed-form boundaries P = 0 (multiplier 1, q(1) = 4 (1 - c1)(1 - c2) P) and P = 1 (all "
        "multipliers on the unit circle). Parameters (15).", draw_chart, data), _step(derivation)))


def _step(derivation: Derivation) -> Figure:
    """A 10 N step of the desired force at the parameters (15) sampled every tau = 20 ms,
    inside the stable region (P = 0.5) and above it (P = 1.2), with the motion inside the samples."""
    tau = 0.02
    base = {p.name: p.default for p in two_dof.PHYSICAL} | {"tau": tau}
    return step_figure(derivation, "map", {"P = 0.5": {**base, "P": 0.5}, "P = 1.2": {**base, "P": 1.2}},
                       level=10.0, unit=1.0, duration=300, time=(tau, "s"),
                       what="The actuator and workpiece of (15) sampled with a zero-order hold every tau = 20 ms, "
                       "the sensor force k_s (q2 - q1); the step enters the held controller output (22) at the "
                       "first sample, the force moves inside the samples by the exact flow. At rest the contact "
                       "force equals the desired force.")


class Chart:
    """The verdict of Fig. 3 at the parameters (15): the Schur–Cohn recursion of
    ``map_stable`` on the coefficients of ``map_charpoly``, with its accuracy."""

    def __init__(self, derivation: Derivation):
        spec = derivation.spec
        fn = derivation.function("map_charpoly")
        values = {spec.parameter(p.name).symbol: p.default for p in two_dof.PHYSICAL}
        self.rtol = fn.accuracy.rtol
        self.coefficients = sp.lambdify(spec.symbols("tau", "P"), [o.expr.subs(values) for o in fn.outputs],
                                        "numpy", cse=True)

    def stable(self, taus, gains) -> np.ndarray:
        """True where every multiplier of A is decided inside the unit circle (broadcast arrays)."""
        taus, gains = np.broadcast_arrays(np.asarray(taus, float), np.asarray(gains, float))
        coeffs = [np.broadcast_to(c, taus.shape) for c in self.coefficients(taus, gains)]
        steps = polynomials.schur_cohn_steps(coeffs, self.rtol, polynomials.ARRAYS)
        return polynomials.schur_cohn_verdict(steps, polynomials.ARRAYS) == 1


def draw_chart(fig, data) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    taus, gains, stable = data["taus"], data["gains"], data["stable"]
    ax = fig.add_subplot()
    ax.imshow(stable, origin="lower", aspect="auto", interpolation="nearest",
              extent=(0, TAU_MAX, *P_RANGE), cmap="Greens", vmin=0, vmax=1.6, alpha=0.9)
    ax.contour(taus, gains, stable.astype(float), levels=[0.5], colors="black", linewidths=0.6)
    for level in (0.0, 1.0):
        ax.axhline(level, color="black", lw=0.8, ls="--")
    ax.set_xlim(0, TAU_MAX)
    ax.set_ylim(*P_RANGE)
    ax.set_xlabel(r"sampling period $\tau$ [s]")
    ax.set_ylabel(r"control gain $P$ [1]")
    from matplotlib import colormaps
    ax.legend(handles=[Patch(facecolor=colormaps["Greens"](1 / 1.6), label="stable (Schur-Cohn)"),
                       Line2D([], [], color="black", lw=0.6, label="boundary of the stable cells"),
                       Line2D([], [], color="black", lw=0.8, ls="--", label="P = 0 and P = 1")],
              fontsize=7, loc="upper right", framealpha=0.9)
