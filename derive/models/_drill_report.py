"""Tables and charts of the drill model for REPORT.md: the critical gain f* by the
paper's lag (25), by Padé [1/1] and [2/2] and exact (D-subdivision), over τ and over
T in the dimensional parameters of section 3.2, and the experiment of section 4.
Numbers only; the physics is in :mod:`derive.models.drill`."""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .. import comparison, dsubdivision, spectral
from ..charpoly import LAMBDA
from ..figures import Figure
from ..model import Table

TAUS = (1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0)
T_MS = (1, 2, 5, 10, 20, 50, 100)
STIFFNESS = (1e3, 5e3, 1e4)
EXPERIMENT = {"k": 5e3, "kF": 0.8, "b": 0.0, "T_ms": (0, 10, 20, 50)}
# Frequency grid on which the D-subdivision crossings are located.
OMEGAS = np.geomspace(1e-3, 1e5, 24001)


@dataclass
class Charts:
    tables: list
    figures: list


class Numerics:
    """Numeric callables of the derived expressions."""

    def __init__(self, s, fstar, pade, dde, curves, speed, dimensional, d1, design):
        a, b, m, f, t, w = (s[k] for k in ("alpha", "beta", "mu", "f", "tau", "omega"))
        self.lag = sp.lambdify((a, b, m, t), fstar, "math")
        self.pade = {mn: sp.lambdify((a, b, m, f, t), coeffs, "math") for mn, coeffs in pade.items()}
        self.dde = sp.lambdify((a, b, m, f), list(dde), "numpy")
        self.gain = sp.lambdify((a, b, m, w), curves.gain, "numpy")
        self.theta = sp.lambdify((a, b, m, w), curves.theta, "numpy")
        lam, tau_ = sp.Dummy("lam"), sp.Dummy("tau")
        speed = speed.subs({LAMBDA: lam, t: tau_})
        self.speed = sp.lambdify((a, b, m, lam, tau_), speed, "numpy")
        names = tuple(design)
        self.groups = {g.name: sp.lambdify([design[n] for n in names], e, "math") for g, e in dimensional.items()}
        self.d1 = sp.lambdify([design[n] for n in names], d1, "math")
        self.names = names

    def fstar_pade(self, mn, alpha, beta, mu, tau) -> float:
        coeffs = self.pade[mn]
        return comparison.gain_edge(comparison.hurwitz_stable(lambda f: coeffs(alpha, beta, mu, f, tau)), 1e-6)

    def fstar_exact(self, alpha, beta, mu, taus) -> np.ndarray:
        return dsubdivision.first_crossing(lambda w: self.gain(alpha, beta, mu, w),
                                           lambda w: self.theta(alpha, beta, mu, w), taus, OMEGAS)

    @functools.lru_cache(maxsize=None)
    def methods(self, alpha, beta, mu, tau) -> dict:
        return {"lag": float(self.lag(alpha, beta, mu, tau)),
                **{f"pade{m}{n}": self.fstar_pade((m, n), alpha, beta, mu, tau) for m, n in self.pade},
                "exact": float(self.fstar_exact(alpha, beta, mu, [tau])[0])}

    def dimensionless(self, values: dict) -> dict:
        args = [values[n] for n in self.names]
        return {g: fn(*args) for g, fn in self.groups.items()} | {"d1": self.d1(*args)}

    def exact_abscissa(self, alpha, beta, mu, f, tau) -> float:
        a0, a1 = (np.array(x, dtype=float) for x in self.dde(alpha, beta, mu, f))
        if tau == 0:
            return float(np.linalg.eigvals(a0 + a1).real.max())
        return spectral.rightmost(a0, [(a1, tau)], count=4).abscissa


def build(symbols, fstar, pade, dde, curves, speed, dimensional, d1, design, table) -> Charts:
    num = Numerics(symbols, fstar, pade, dde, curves, speed, dimensional, d1, design)
    base = {k: float(v) for k, v in table.items()}
    paper = num.dimensionless({**base, "k": EXPERIMENT["k"], "b": 0.0, "T": 0.01, "kF": 0.0})
    points = {"paper (k = 5e3 N/m, b = 0)": (paper["alpha"], 0.0, paper["mu"]), "damped (alpha = mu = 1, beta = 0.1)":
              (1.0, 0.1, 1.0)}
    method_names = ["lag"] + [f"pade{m}{n}" for m, n in pade] + ["exact"]
    tables, figures = [], []
    for label, (alpha, beta, mu) in points.items():
        rows = []
        for tau in TAUS:
            v = num.methods(alpha, beta, mu, tau)
            rows.append((tau, *[v[k] for k in method_names],
                         *[100 * comparison.relative_error(v[k], v["exact"]) for k in method_names[:-1]]))
        limits = {k: comparison.threshold(
            lambda t, k=k: comparison.relative_error(num.methods(alpha, beta, mu, t)[k],
                                                     num.methods(alpha, beta, mu, t)["exact"]),
            np.geomspace(1e-3, 3, 25)) for k in method_names[:-1]}
        note = "; ".join(f"{k} is off by more than 5 % for tau > {_fmt(x)}" for k, x in limits.items())
        tables.append(Table(
            f"fstar_{label.split()[0]}", f"Critical gain f* by each treatment of the delay, {label}: "
            f"alpha = {alpha:.6g}, beta = {beta:.6g}, mu = {mu:.6g}",
            ("tau", *[f"f* {k}" for k in method_names], *[f"error {k} [%]" for k in method_names[:-1]]),
            tuple(rows), note + " (the lag formula (25) is the paper's)."))
    figures.append(_fstar_figure(num, points, method_names))
    dim_rows = []
    for k in STIFFNESS:
        for t_ms in T_MS:
            g = num.dimensionless({**base, "k": k, "b": 0.0, "T": t_ms * 1e-3, "kF": 0.0})
            v = num.methods(g["alpha"], 0.0, g["mu"], g["tau"])
            dim_rows.append((k, t_ms, g["tau"], *[v[m] / g["d1"] for m in method_names]))
    tables.append(Table("kF_star", "Critical force feedback factor kF* [V/N] over the delay T (section 3.2 data, "
                        "b = 0), as in Fig. 3", ("k [N/m]", "T [ms]", "tau", *[f"kF* {m}" for m in method_names]),
                        tuple(dim_rows)))
    exp_rows = []
    for t_ms in EXPERIMENT["T_ms"]:
        g = num.dimensionless({**base, "k": EXPERIMENT["k"], "b": 0.0, "T": t_ms * 1e-3, "kF": EXPERIMENT["kF"]})
        f = EXPERIMENT["kF"] * g["d1"]
        if t_ms == 0:
            edges = {m: math.inf for m in method_names}
        else:
            edges = num.methods(g["alpha"], 0.0, g["mu"], g["tau"])
        abscissa = num.exact_abscissa(g["alpha"], 0.0, g["mu"], f, g["tau"])
        exp_rows.append((t_ms, g["alpha"], g["mu"], f, g["tau"],
                         *["stable" if f < edges[m] else "unstable" for m in method_names], abscissa))
    tables.append(Table(
        "experiment", f"The experiment of section 4 (k = {EXPERIMENT['k']:g} N/m, kF = {EXPERIMENT['kF']} V/N, b = 0): "
        "what each method predicts", ("T [ms]", "alpha", "mu", "f", "tau", *method_names, "exact abscissa"),
        tuple(exp_rows), "The paper reports decaying vibrations at T = 0, 10, 20 ms and growing ones at 50 ms. "
        "The exact abscissa is the largest real part of the roots (spectral collocation + Newton; eigenvalues at T = 0)."))
    figures.append(_kf_figure(num, base, method_names))
    figures.append(_chart(num, 1.0, 0.1, 1.0))
    return Charts(tables, figures)


def _fmt(x: float) -> str:
    return "never (up to 3)" if math.isinf(x) else f"{x:.3g}"


def _fstar_figure(num, points, method_names) -> Figure:
    taus = np.geomspace(1e-3, 3, 40)
    data = {}
    for label, (alpha, beta, mu) in points.items():
        data[label] = {m: [] for m in method_names}
        for tau in taus:
            for m, v in num.methods(alpha, beta, mu, tau).items():
                data[label][m].append(v)

    def draw(fig):
        axes = fig.subplots(1, len(points), sharey=False)
        for ax, (label, series) in zip(axes, data.items()):
            for m in method_names:
                ax.loglog(taus, series[m], "-" if m == "exact" else "--", label=m, lw=1.6 if m == "exact" else 1.0)
            ax.set_xlabel("tau")
            ax.set_title(label, fontsize=8)
        axes[0].set_ylabel("f*")
        axes[0].legend(fontsize=7)

    return Figure("fstar_methods", "f* by lag, Padé and exact delay",
                  "Upper edge of the stable gain interval over the dimensionless delay; "
                  "the lag curve is the paper's (25).", draw, size=(7.6, 3.6))


def _kf_figure(num, base, method_names) -> Figure:
    t_ms = np.geomspace(1, 100, 40)
    series = {}
    for k in STIFFNESS:
        for m in ("lag", "exact"):
            values = []
            for t in t_ms:
                g = num.dimensionless({**base, "k": k, "b": 0.0, "T": t * 1e-3, "kF": 0.0})
                v = num.lag(g["alpha"], 0.0, g["mu"], g["tau"]) if m == "lag" else \
                    num.fstar_exact(g["alpha"], 0.0, g["mu"], [g["tau"]])[0]
                values.append(v / g["d1"])
            series[(k, m)] = values

    def draw(fig):
        ax = fig.add_subplot()
        for i, k in enumerate(STIFFNESS):
            color = f"C{i}"
            ax.loglog(t_ms, series[(k, "exact")], "-", color=color, label=f"k = {k:g} N/m, exact")
            ax.loglog(t_ms, series[(k, "lag")], "--", color=color, label=f"k = {k:g} N/m, lag (25)")
        ax.plot(EXPERIMENT["T_ms"][1:], [EXPERIMENT["kF"]] * 3, "ks", label="experiment kF = 0.8")
        ax.set_xlabel("T [ms]")
        ax.set_ylabel("kF* [V/N]")
        ax.legend(fontsize=7)

    return Figure("kF_star", "kF*(T) for the section 3.2 data, as in Fig. 3",
                  "Stable below each curve (b = 0); squares: the experiment's points.", draw)


def _chart(num, alpha, beta, mu) -> Figure:
    taus = np.linspace(0.02, 3, 150)
    fs = np.linspace(0.05, 12, 150)
    omega = np.geomspace(1e-3, 1e3, 20001)
    gain_of = lambda w: num.gain(alpha, beta, mu, w)  # noqa: E731
    theta_of = lambda w: num.theta(alpha, beta, mu, w)  # noqa: E731
    speed_of = lambda w, tau: float(np.real(num.speed(alpha, beta, mu, 1j * w, tau)))  # noqa: E731
    counts = dsubdivision.unstable_counts(gain_of, theta_of, speed_of, taus, fs, omega)
    omega = np.geomspace(1e-2, 50, 4000)
    gain, theta = gain_of(omega), theta_of(omega)

    def draw(fig):
        ax = fig.add_subplot()
        mesh = ax.pcolormesh(taus, fs, counts, shading="nearest", cmap="Greys", vmin=0, vmax=max(4, counts.max()))
        fig.colorbar(mesh, ax=ax, label="roots in the right half-plane")
        for k in range(6):
            ax.plot((theta + 2 * np.pi * k) / omega, gain, color="C3", lw=1.0)
        ax.set_xlim(taus[0], taus[-1])
        ax.set_ylim(0, fs[-1])
        ax.set_xlabel("tau")
        ax.set_ylabel("f")
        ax.set_title(f"alpha = {alpha:g}, beta = {beta:g}, mu = {mu:g}", fontsize=8)

    return Figure("chart_tau_f", "Exact stability chart in the (tau, f) plane",
                  "Red: D-subdivision curves tau_k(omega), f(omega), k = 0..5; shading: number of "
                  "unstable roots counted along each tau from f = 0 by the crossing directions "
                  "(white = stable); the tests check the labels with the spectral root finder.", draw)
