"""Study of force control with actuator dynamics under a continuous delay for
REPORT.md: the stability chart of Fig. 2 (exact boundaries from (19)–(20), regions
labelled by counting the unstable roots) and the band rule of 3.2 checked band by
band. Numbers from the derived expressions; the physics is in
:mod:`derive.models.two_dof_delay`."""
from __future__ import annotations

import numpy as np
import sympy as sp

from .. import quasipolynomial
from ..models import _two_dof as two_dof
from ..symbolic import dsubdivision
from ..symbolic.charpoly import LAMBDA
from ..symbolic.declarations import Derivation
from .forced import step_figure
from .tables import Figure, Study, Table

# The chart of Fig. 2: delay range, gain range, raster resolution; the band table's ranges.
TAU_MAX, P_RANGE = 0.12, (-0.5, 2.5)
COLUMNS, ROWS = 480, 360
BAND_TAU, BAND_P = 0.23, (-1.0, 5.0)


def study(derivation: Derivation) -> Study:
    """The band table and the chart of Fig. 2 at the parameters (15)."""
    chart = Chart(derivation)
    data = {"raster": chart.raster(), "curves": chart.curves(), "omega_n": chart.omega_n}
    figure = Figure("chart", "Stability chart, continuous delay (Fig. 2)",
                    "Shaded: stable (no characteristic root with Re >= 0), counted per region by the argument "
                    "principle between the exact boundaries. Curves: D-subdivision (19)-(20) for n = 1, 2, ...; "
                    "dashed: the static boundary P = 0 and the line P = 1; dotted: n pi/omega_n1. Parameters (15).",
                    draw_chart, data)
    return Study((chart.band_table(),), (figure, _step(derivation)))


def _step(derivation: Derivation) -> Figure:
    """A 10 N step of the desired force at the parameters (15) with tau = 5 ms, inside the
    stable band (P = 0.5) and above it (P = 1.2)."""
    base = {p.name: p.default for p in two_dof.PHYSICAL} | {"tau": 0.005}
    return step_figure(derivation, "exact", {"P = 0.5": {**base, "P": 0.5}, "P = 1.2": {**base, "P": 1.2}},
                       level=10.0, unit=1.0, duration=5.0, time=(1.0, "s"),
                       what="The actuator and workpiece of (15) under the continuous delay tau = 5 ms, the "
                       "sensor force k_s (q2 - q1); the desired force enters the law (2) undelayed. At rest the "
                       "contact force equals the desired force (the actuator has no spring to ground).")


class Chart:
    """Fig. 2 for the parameters (15): exact boundaries from (19)–(20), regions labelled
    by counting the unstable roots once per region of each delay column. Built from
    the derivation: the characteristic function (18) split as D0(λ) + (P − 1) N(λ) e^{−λτ},
    the curve gains (20) and the modal parameters (13)."""

    def __init__(self, derivation: Derivation):
        lam = LAMBDA
        spec = derivation.spec
        m, M, k, ks, P, n, omega = spec.symbols("m", "M", "k", "ks", "P", "n", "omega")
        values = {spec.parameter(p.name).symbol: p.default for p in two_dof.PHYSICAL}
        g = sp.Symbol("g")
        form = dsubdivision.gain_delay_form(derivation.formula("charfun_phys").expr.subs(P, g + 1), g)
        d0 = form.D.subs(values)
        self.d0 = sp.lambdify(lam, d0, "numpy")
        self.nn = sp.lambdify(lam, form.N.subs(values), "numpy")
        self.leading = float(sp.Poly(d0, lam).LC())
        self.degree = int(sp.degree(form.D, lam))
        modal = derivation.function("modal_parameters")
        w = [float(next(o.expr for o in modal.outputs if o.name == name).subs(values))
             for name in ("omega_n1", "omega_n2")]
        self.omega_n = tuple(w)
        self.asymptote = float(sp.sqrt(values[k] / values[m]))
        self.gain = sp.lambdify((n, omega), 1 + derivation.formula("P_n_phys").expr.subs(values), "numpy")
        # ω beyond which |(P − 1) N / D0| < 1/2 for every P in the chart: the phase has no further turn.
        self.omega_max = 4 * max(w)
        self.grid = np.linspace(0.0, self.omega_max, 4001)

    def boundaries(self, tau: float, p_range=P_RANGE) -> np.ndarray:
        """Gains of every boundary crossing the column at delay ``tau`` > 0 inside
        ``p_range``, sorted."""
        n = np.arange(1, int(self.omega_max * tau / np.pi) + 2)
        omega = n * np.pi / tau
        with np.errstate(divide="ignore", invalid="ignore"):
            p = self.gain(n, omega)
        p = np.concatenate([p[np.isfinite(p)], [0.0, 1.0]])
        return np.unique(p[(p > p_range[0]) & (p < p_range[1])])

    def intervals(self, taus, p_range=P_RANGE):
        """Per delay in ``taus``: the edges in P of the regions of the column and the
        number of unstable roots in each (counted once per region, at its middle)."""
        edges = [np.concatenate([[p_range[0]], self.boundaries(t, p_range), [p_range[1]]]) for t in taus]
        mids_t = np.concatenate([np.full(len(e) - 1, t) for t, e in zip(taus, edges)])
        mids_p = np.concatenate([0.5 * (e[1:] + e[:-1]) for e in edges])
        counts = self.unstable(mids_t, mids_p)
        return edges, np.split(counts, np.cumsum([len(e) - 1 for e in edges])[:-1])

    def unstable(self, tau, p) -> np.ndarray:
        """Number of characteristic roots with Re > 0 at the points (tau, p) (arrays)."""
        lam = 1j * self.grid
        return quasipolynomial.unstable_counts_gain_delay(self.d0(lam), self.nn(lam), tau, np.asarray(p, float) - 1,
                                                          self.grid, self.degree, self.leading)

    def raster(self) -> np.ndarray:
        """Stable (True) / unstable on a ROWS x COLUMNS raster, rows from P_RANGE[0] up."""
        taus = (np.arange(COLUMNS) + 0.5) * TAU_MAX / COLUMNS
        rows = P_RANGE[0] + (np.arange(ROWS) + 0.5) * (P_RANGE[1] - P_RANGE[0]) / ROWS
        image = np.empty((ROWS, COLUMNS), dtype=bool)
        for j, (e, c) in enumerate(zip(*self.intervals(taus))):
            image[:, j] = c[np.clip(np.searchsorted(e, rows) - 1, 0, len(c) - 1)] == 0
        return image

    def curves(self):
        """The D-subdivision curves (τ_n(ω), P_n(ω)) inside the chart, split at the asymptote."""
        result = []
        for n in range(1, int(4 * self.omega_max * TAU_MAX / np.pi) + 1):
            lo = n * np.pi / TAU_MAX
            for a, b in ((lo, self.asymptote), (max(lo, self.asymptote), 40 * self.omega_max)):
                if a >= b:
                    continue
                omega = np.geomspace(a, b, 1500)[1:-1]
                p = self.gain(n, omega)
                inside = (p > P_RANGE[0] - 1) & (p < P_RANGE[1] + 1)
                if inside.any():
                    result.append((n * np.pi / omega[inside], p[inside]))
        return result

    def band_table(self) -> Table:
        """The band rule of 3.2, band by band: rule's prediction against the counted regions."""
        w1, w2 = self.omega_n
        edges = sorted({j * np.pi / w for w in (w1, w2) for j in range(0, int(BAND_TAU * w / np.pi) + 1)})
        mids = [0.5 * (a + b) for a, b in zip(edges[:-1], edges[1:])]
        rows = []
        for a, b, tau, (e, c) in zip(edges[:-1], edges[1:], mids, zip(*self.intervals(mids, BAND_P))):
            s1, s2 = np.sign(np.sin(w1 * tau)), np.sign(np.sin(w2 * tau))
            predicted = "none" if s1 != s2 else ("0 < P < 1" if s1 > 0 else "P > 1")
            stable = [(lo, hi) for lo, hi, count in zip(e[:-1], e[1:], c) if count == 0]
            side = ("none" if not stable else "0 < P < 1" if all(hi <= 1 for _, hi in stable) else
                    "P > 1" if all(lo >= 1 for lo, _ in stable) else "both")
            text = ", ".join(f"({lo:.4g}, {hi:.4g})" for lo, hi in stable) or "—"
            rows.append((round(a, 6), round(b, 6), int(np.floor(w1 * tau / np.pi)), int(np.floor(w2 * tau / np.pi)),
                         predicted, side, text, predicted == side))
        return Table("bands", "Band rule of 3.2 against the exact stable gain intervals at mid-band",
                     ("tau from [s]", "tau to [s]", "n pi/omega_n1 crossed", "n pi/omega_n2 crossed",
                      "rule", "found", "stable P intervals", "agrees"), tuple(rows),
                     note=f"Stable intervals in P within {BAND_P}: exact edges from (19)-(20) and P = 0, 1; the "
                          "unstable roots counted once per interval (argument principle).")


def draw_chart(fig, data) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    ax = fig.add_subplot()
    ax.imshow(data["raster"], origin="lower", aspect="auto", interpolation="nearest",
              extent=(0, TAU_MAX, *P_RANGE), cmap="Greens", vmin=0, vmax=1.6, alpha=0.9)
    for t, p in data["curves"]:
        ax.plot(t, p, color="black", lw=0.6)
    for level in (0.0, 1.0):
        ax.axhline(level, color="black", lw=0.8, ls="--")
    for j in range(1, int(TAU_MAX * data["omega_n"][0] / np.pi) + 1):
        ax.axvline(j * np.pi / data["omega_n"][0], color="tab:blue", lw=0.8, ls=":")
    ax.set_xlim(0, TAU_MAX)
    ax.set_ylim(*P_RANGE)
    ax.set_xlabel(r"delay $\tau$ [s]")
    ax.set_ylabel(r"control gain $P$ [1]")
    ax.legend(handles=[Patch(facecolor=matplotlib_green(), label="stable (no root with Re >= 0)"),
                       Line2D([], [], color="black", lw=0.6, label="D-subdivision (19)-(20)"),
                       Line2D([], [], color="black", lw=0.8, ls="--", label="P = 0 and P = 1"),
                       Line2D([], [], color="tab:blue", lw=0.8, ls=":", label=r"$n\pi/\omega_{n1}$")],
              fontsize=7, loc="upper right", framealpha=0.9)


def matplotlib_green() -> str:
    """The colour of a stable cell (Greens at 1/1.6, alpha 0.9 over white)."""
    from matplotlib import colormaps
    return colormaps["Greens"](1 / 1.6)

