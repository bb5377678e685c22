"""Study of the drill model for REPORT.md: the critical gain f* by the paper's lag
(25), by Padé [1/1] and [2/2] and exact (the crossing search of :mod:`derive.gain_delay`
on the derived D-subdivision form), over τ and over T in the dimensional parameters of
section 3.2, at other robots (m1, k, T), and the experiment of section 4. Numbers
from the derived expressions only; the physics is in :mod:`derive.models.drill`."""
from __future__ import annotations

import functools
import math

import numpy as np
import sympy as sp
from scipy.linalg import expm

from .. import crossings, gain_delay, responses, spectral
from ..models.drill import TABLE
from ..models.drill.printed import PRINTED
from ..symbolic import dsubdivision
from ..symbolic.charpoly import LAMBDA
from ..symbolic.declarations import Derivation
from . import comparison, compiled
from .forced import step_figure
from .tables import Figure, Study, Table, adaptive

TAUS = (1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0)
T_MS = (1, 2, 5, 10, 20, 50, 100)
PIXEL = 1e-3
"""The exact curves' sampling floor as a fraction of the x axis (about half a pixel of a figure's
600 px plot): neighbouring samples differ by at most 2 % (:func:`tables.adaptive`) or lie closer."""
STIFFNESS = (1e3, 5e3, 1e4)
EXPERIMENT = {"k": 5e3, "kF": 0.8, "b": 0.0, "T_ms": (0, 10, 20, 50)}
# Robots (m1 [kg], k [N/m], T [ms]) beside the paper's: the drive and tool of section 3.2, b = 0.
ROBOTS = ((1.0, 5e3, 2.0), (1.0, 5e3, 10.0), (1.0, 5e3, 20.0), (2.0, 8e3, 15.0), (0.5, 1e3, 50.0),
          (5.0, 2e4, 5.0), (10.0, 1e4, 20.0), (2.0, 5e4, 1.0))


def _outputs(derivation: Derivation, name: str) -> tuple[tuple[sp.Symbol, ...], list]:
    """The input symbols and output expressions of a generated function."""
    fn = derivation.function(name)
    return derivation.spec.symbols(*fn.inputs), [o.expr for o in fn.outputs]


def _split(inputs, coefficients, gain: sp.Symbol):
    """The characteristic polynomial with ``coefficients`` (of λ^n first) affine in ``gain``, as a callable
    of the other ``inputs`` returning (D, N), each ascending in λ: the polynomial is D(λ) + gain N(λ).
    ValueError where a coefficient is not affine in the gain."""
    if any(sp.diff(c, gain, 2) != 0 for c in coefficients):
        raise ValueError(f"the characteristic polynomial is not affine in {gain}")
    d = [c.subs(gain, 0) for c in reversed(coefficients)]
    n = [sp.diff(c, gain) for c in reversed(coefficients)]
    return sp.lambdify([s for s in inputs if s != gain], [d, n], "math")


class Numerics:
    """Numeric callables of the derived expressions (the generated functions' and the
    D-subdivision form's)."""

    def __init__(self, derivation: Derivation):
        a, b, m, f, t = derivation.spec.symbols("alpha", "beta", "mu", "f", "tau")
        inputs, (fstar,) = _outputs(derivation, "fstar")
        self.lag = sp.lambdify(inputs, fstar, "math")
        self.pade_methods = [s.name for s in derivation.stability if s.kind == "hurwitz" and s.name.startswith("pade")]
        self.pade = {name: _split(*_outputs(derivation, f"charpoly_{name}"), f) for name in self.pade_methods}
        self.dde = sp.lambdify(*_outputs(derivation, "dde_matrices"), "numpy")
        self.state_matrix = sp.lambdify(*_outputs(derivation, "state_matrix"), "numpy")
        inputs, (gain, theta, _) = _outputs(derivation, "dsubdivision")
        self.gain = sp.lambdify(inputs, gain, "numpy")
        self.theta = sp.lambdify(inputs, theta, "numpy")
        form = derivation.gain_delay
        self.form = sp.lambdify(derivation.spec.symbols(*form.parameters), [form.D, form.N, form.p, form.q], "math")
        d, n = derivation.formula("dsub_form").expr
        lam, tau_ = sp.Dummy("lam"), sp.Dummy("tau")
        speed = dsubdivision.crossing_speed(dsubdivision.GainDelayForm(f, t, d, n, 1)).subs({LAMBDA: lam, t: tau_})
        self.speed = sp.lambdify((a, b, m, lam, tau_), speed, "numpy")
        groups = derivation.function("dimensionless")
        self.names = groups.inputs
        symbols = derivation.spec.symbols(*self.names)
        self.groups = {o.name: sp.lambdify(symbols, o.expr, "math") for o in groups.outputs
                       if o.name in ("alpha", "beta", "mu", "tau")}
        drive = derivation.function("derived_parameters")
        d1 = next(o.expr for o in drive.outputs if o.name == "d1")
        self.d1 = sp.lambdify(derivation.spec.symbols(*drive.inputs), d1, "math")
        self.drive = drive.inputs

    def fstar_pade(self, name, alpha, beta, mu, tau) -> float:
        """f* of the Padé loop ``name``: the nearest positive crossing gain of its characteristic polynomial
        D + f N (:func:`comparison.polynomial_gain_edge`)."""
        return comparison.polynomial_gain_edge(*self.pade[name](alpha, beta, mu, tau))

    def fstar_exact(self, alpha, beta, mu, taus) -> np.ndarray:
        """The exact f* at each delay: the nearest positive crossing gain of the form."""
        return np.array([self.method("exact", alpha, beta, mu, float(tau)) for tau in taus])

    @functools.cache
    def _form(self, alpha, beta, mu) -> compiled.Factors:
        """The gain–delay form at (alpha, beta, mu) as the one factor of the exact scan, built once."""
        d, n, p, q = self.form(alpha, beta, mu)
        return compiled.Factors(((d, (0.0,), n, 0, p, (0.0,), q, False),))

    @functools.cache
    def method(self, name, alpha, beta, mu, tau) -> float:
        """f* by one method at one point, computed once (the tables, the bisections of
        :func:`comparison.exceedances` and the adaptive curves meet the same points, and an
        error of one approximation needs only it and the exact value)."""
        if name == "lag":
            return float(self.lag(alpha, beta, mu, tau))
        if name == "exact":
            edge = self._form(alpha, beta, mu).nearest(tau, 3, False)
            if edge[4] != gain_delay.OK:
                raise ValueError(f"crossing search at tau = {tau!r}: not resolved within {gain_delay.CELLS} "
                                 "evaluations")
            return float(edge[2])
        return self.fstar_pade(name, alpha, beta, mu, tau)

    def methods(self, alpha, beta, mu, tau) -> dict:
        return {name: self.method(name, alpha, beta, mu, tau) for name in ["lag", *self.pade_methods, "exact"]}

    def dimensionless(self, values: dict) -> dict:
        args = [values[n] for n in self.names]
        return {g: fn(*args) for g, fn in self.groups.items()} | {"d1": self.d1(*[values[n] for n in self.drive])}

    def exact_abscissa(self, alpha, beta, mu, f, tau) -> float:
        a0, a1 = (np.array(x, dtype=float) for x in self.dde(alpha, beta, mu, f))
        if tau == 0:
            return float(np.linalg.eigvals(a0 + a1).real.max())
        return spectral.rightmost(a0, [(a1, tau)], count=4).abscissa


def study(derivation: Derivation) -> Study:
    """Tables of f* and kF* by method, the experiment of section 4, three figures."""
    num = Numerics(derivation)
    base = {k: float(v) for k, v in TABLE.items()}
    paper = num.dimensionless({**base, "k": EXPERIMENT["k"], "b": 0.0, "T": 0.01, "kF": 0.0})
    points = {"paper (k = 5e3 N/m, b = 0)": (paper["alpha"], 0.0, paper["mu"]), "damped (alpha = mu = 1, beta = 0.1)":
              (1.0, 0.1, 1.0)}
    method_names = ["lag"] + num.pade_methods + ["exact"]
    tables = []
    for label, (alpha, beta, mu) in points.items():
        rows = []
        for tau in TAUS:
            v = num.methods(alpha, beta, mu, tau)
            rows.append((tau, *[v[k] for k in method_names],
                         *[100 * comparison.relative_error(v[k], v["exact"]) for k in method_names[:-1]]))
        limits = {k: comparison.exceedances(
            lambda t, k=k: comparison.relative_error(num.method(k, alpha, beta, mu, t),
                                                     num.method("exact", alpha, beta, mu, t)),
            np.geomspace(1e-3, 3, 25)) for k in method_names[:-1]}
        note = "Checked on 25 log-spaced tau from 1e-3 to 3, edges bisected: " + "; ".join(
            f"{k} is off by more than 5 % {_ranges(x)}" for k, x in limits.items())
        tables.append(Table(
            f"fstar_{label.split()[0]}", f"Critical gain f* by each treatment of the delay, {label}: "
            f"alpha = {alpha:.6g}, beta = {beta:.6g}, mu = {mu:.6g}",
            ("tau", *[f"f* {k}" for k in method_names], *[f"error {k} [%]" for k in method_names[:-1]]),
            tuple(rows), note + " (the lag formula (25) is the paper's)."))
    dim_rows = []
    for k in STIFFNESS:
        for t_ms in T_MS:
            g = num.dimensionless({**base, "k": k, "b": 0.0, "T": t_ms * 1e-3, "kF": 0.0})
            v = num.methods(g["alpha"], 0.0, g["mu"], g["tau"])
            dim_rows.append((k, t_ms, g["tau"], *[v[m] / g["d1"] for m in method_names]))
    tables.append(Table("kF_star", "Critical force feedback factor kF* [V/N] over the delay T (section 3.2 data, "
                        "b = 0), as in Fig. 3", ("k [N/m]", "T [ms]", "tau", *[f"kF* {m}" for m in method_names]),
                        tuple(dim_rows)))
    tables.append(_robots(num, base, method_names))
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
        "The exact abscissa is the largest real part of the roots (spectral collocation + Newton; "
        "eigenvalues at T = 0)."))
    tables.append(_experiment_readings(num, base))
    figures = (_fstar_figure(num, points, method_names), _kf_figure(num, base), _chart(num, 1.0, 0.1, 1.0),
               _experiment_figure(num, base), _step(derivation, base))
    return Study(tuple(tables), figures)


def _step(derivation: Derivation, base: dict) -> Figure:
    """A step of the resisting force F_0 (the disturbance w_d of (5), (8)) at the damped point
    of the chart (alpha = mu = 1, beta = 0.1, tau = 1), below (f = 0.5) and above (f = 2) the
    exact critical gain; forces in N with the force unit d1 Un = Mn j / r of the section 3.2
    drive. A step of the desired force is not drawn: at rest it changes the feed speed, not
    the contact force (F = w_d)."""
    unit_fn = derivation.function("force_unit")
    symbols = derivation.spec.symbols(*unit_fn.inputs)
    unit = float(unit_fn.outputs[0].expr.subs({s: base[s.name] for s in symbols}))
    point = dict(alpha=1.0, beta=0.1, mu=1.0, tau=1.0)
    return step_figure(derivation, "exact", {"f = 0.5": {**point, "f": 0.5}, "f = 2": {**point, "f": 2.0}},
                       level=1.0, unit=unit, duration=40.0, time=(1.0, "1"), disturbance=True,
                       what="The drill at alpha = mu = 1, beta = 0.1, tau = 1 (dimensionless time (14)), a step "
                       "of the resisting force on the tool; at rest the contact force equals it (the feed speed "
                       "takes up the change). Forces in N for the drive of section 3.2 (d1 Un = Mn j / r).")


OBSERVED = {10: "decays", 20: "decays", 50: "grows"}
"""What section 4 reports at each delay [ms] (Fig. 4 (b)-(d))."""


def _experiment_readings(num: Numerics, base: dict) -> Table:
    """Whether any reading of the experiment's gain reproduces what section 4 observed:
    kF = 0.8 in V/N (the unit of (11), U = −kF (F − Fp)) or its reciprocal (the unit
    printed, N/V), times d1 from (8) or the printed d1 = 3.38 N/V (which is Mp/(Un ρ), not
    the Mn/(Un ρ) of (8)). Each verdict is the sign of the exact abscissa (spectral
    collocation + Newton) and of the lag's Hurwitz edge; the note gives the range of f
    that would reproduce the observations, from the exact edges f* (the stable interval
    containing f = 0)."""
    printed_d1 = float(next(p.text for p in PRINTED if p.key == "d1"))
    kf = EXPERIMENT["kF"]
    groups = {t_ms: num.dimensionless({**base, "k": EXPERIMENT["k"], "b": 0.0, "T": t_ms * 1e-3, "kF": 0.0})
              for t_ms in OBSERVED}
    edges = {t_ms: num.methods(g["alpha"], 0.0, g["mu"], g["tau"]) for t_ms, g in groups.items()}
    rows = []
    for gain, gain_label in ((kf, f"{kf} V/N"), (1.0 / kf, f"1/{kf} V/N (the printed N/V)")):
        for d1_label in ("(8)", "printed"):
            verdicts = []
            for t_ms, g in groups.items():
                f = gain * (g["d1"] if d1_label == "(8)" else printed_d1)
                exact = num.exact_abscissa(g["alpha"], 0.0, g["mu"], f, g["tau"])
                verdicts += ["decays" if exact < 0 else "grows", "decays" if f < edges[t_ms]["lag"] else "grows"]
            rows.append((gain_label, d1_label, f, *verdicts))
    low = min(edges[t]["exact"] for t in OBSERVED if OBSERVED[t] == "decays")
    high = max(edges[t]["exact"] for t in OBSERVED if OBSERVED[t] == "grows")
    lag_low = min(edges[t]["lag"] for t in OBSERVED if OBSERVED[t] == "decays")
    lag_high = max(edges[t]["lag"] for t in OBSERVED if OBSERVED[t] == "grows")
    columns = [f"{what} {t} ms" for t in OBSERVED for what in ("exact", "lag")]
    return Table(
        "experiment_readings", "Which reading of the experiment's gain reproduces section 4 (k = "
        f"{EXPERIMENT['k']:g} N/m, b = 0; observed: " + ", ".join(f"{v} at {t} ms" for t, v in OBSERVED.items())
        + ")", ("kF", "d1", "f", *columns), tuple(rows),
        f"None does. The observations need f below the exact edge at 10 and 20 ms (f* = {edges[10]['exact']:.4g}, "
        f"{edges[20]['exact']:.4g}) and above it at 50 ms (f* = {edges[50]['exact']:.4g}): f < {low:.4g} and "
        f"f > {high:.4g} {'cannot hold together' if low <= high else 'hold for f in between'}; by the lag edges "
        f"f < {lag_low:.4g} and f > {lag_high:.4g} {'cannot either' if lag_low <= lag_high else 'hold in between'}. "
        "The paper places the 10 and 20 ms points below its curve and the 50 ms point above it, which needs an "
        f"edge that falls between 20 and 50 ms; at these alpha, mu both rise: the lag edge (25) from "
        f"{edges[20]['lag']:.4g} to {edges[50]['lag']:.4g}, the exact one (its lobes) from {edges[20]['exact']:.4g} "
        f"to {edges[50]['exact']:.4g}. The model with the paper's data does not explain its experiment, in any of "
        "these readings; the cutting process (not in the model) or other drive data may.")


def _robots(num: Numerics, base: dict, method_names) -> Table:
    """kF* by every method at other robots (arm mass m1, sensor stiffness k, delay T)."""
    rows = []
    for m1, k, t_ms in ROBOTS:
        g = num.dimensionless({**base, "m1": m1, "k": k, "b": 0.0, "T": t_ms * 1e-3, "kF": 0.0})
        v = num.methods(g["alpha"], 0.0, g["mu"], g["tau"])
        rows.append((m1, k, t_ms, g["tau"], *[v[m] / g["d1"] for m in method_names],
                     *[100 * comparison.relative_error(v[m], v["exact"]) for m in method_names[:-1]]))
    return Table("robots", "Critical force feedback factor kF* [V/N] by each treatment of the delay at other robots "
                 "(the motor, gear and tool of section 3.2, b = 0; m1 = 1, k = 5e3 is the paper's)",
                 ("m1 [kg]", "k [N/m]", "T [ms]", "tau", *[f"kF* {m}" for m in method_names],
                  *[f"error {m} [%]" for m in method_names[:-1]]), tuple(rows),
                 "Exact: the generated kF_star_exact (D-subdivision, no eigenvalue solver); the lag column is the "
                 "paper's (25), the generated kF_star. Above the exact kF* the loop is unstable.")


def _ranges(intervals) -> str:
    """Where an error exceeds its limit, as text: 'nowhere up to tau = 3', 'for tau in (a, b), ...'."""
    if not intervals:
        return "nowhere up to tau = 3"
    return "for tau in " + " and ".join(f"({a:.3g}, {b:.3g})" for a, b in intervals)


def _fstar_figure(num, points, method_names) -> Figure:
    taus = np.geomspace(1e-3, 3, 40)
    series, exact = {}, {}
    for label, (alpha, beta, mu) in points.items():
        series[label] = {m: [] for m in method_names}
        for tau in taus:
            for m, v in num.methods(alpha, beta, mu, tau).items():
                series[label][m].append(v)
        exact[label] = adaptive(lambda ts, a=alpha, b=beta, u=mu: num.fstar_exact(a, b, u, ts), taus, pixel=PIXEL)
    return Figure("fstar_methods", "f* by lag, Padé and exact delay",
                  "Upper edge of the stable gain interval over the dimensionless delay; "
                  "the lag curve is the paper's (25); the exact curve is sampled adaptively (neighbouring samples "
                  "differ by at most 2 % or lie under a pixel apart), so its lobes are drawn, not zigzags.", draw_fstar,
                  {"taus": taus, "series": series, "exact": exact, "methods": method_names}, size=(7.6, 3.6))


def draw_fstar(fig, data) -> None:
    axes = fig.subplots(1, len(data["series"]), sharey=False)
    for ax, (label, series) in zip(axes, data["series"].items()):
        for m in data["methods"]:
            if m == "exact":
                ax.loglog(*data["exact"][label], "-", color="k", label="exact delay", lw=1.6)
            else:
                ax.loglog(data["taus"], series[m], "--", label="lag (25)" if m == "lag" else m, lw=1.0)
        ax.set_xlabel(r"dimensionless delay $\tau$")
        ax.set_title(label, fontsize=8)
    axes[0].set_ylabel(r"critical gain $f^*$ (dimensionless)")
    axes[0].legend(fontsize=7, loc="best")
    fig.tight_layout()


def _kf_figure(num, base) -> Figure:
    """kF*(T) of the lag (25) on a fixed grid (smooth) and of the exact delay sampled
    adaptively (:func:`tables.adaptive`: refined where it bends or jumps between
    lobes until neighbouring samples differ by at most 2 % or lie under a pixel apart,
    :data:`PIXEL`), so that the exact curves are drawn smooth up to 100 ms, not as zigzags."""
    t_ms = np.geomspace(1, 100, 40)
    series = {}
    for k in STIFFNESS:
        def groups(t):
            return num.dimensionless({**base, "k": k, "b": 0.0, "T": t * 1e-3, "kF": 0.0})

        def lag(ts):
            return np.array([num.lag(g["alpha"], 0.0, g["mu"], g["tau"]) / g["d1"] for g in map(groups, ts)])

        def exact(ts):
            return np.array([num.fstar_exact(g["alpha"], 0.0, g["mu"], [g["tau"]])[0] / g["d1"]
                             for g in map(groups, ts)])
        series[(k, "lag")] = (t_ms, lag(t_ms))
        series[(k, "exact")] = adaptive(exact, t_ms, pixel=PIXEL)
    return Figure("kF_star", "kF*(T) for the section 3.2 data, as in Fig. 3",
                  "Stable below each curve (b = 0); squares: the experiment's points. The exact curves are "
                  "sampled adaptively (neighbouring samples differ by at most 2 % or lie under a pixel apart).",
                  draw_kf,
                  {"series": series, "stiffness": STIFFNESS, "experiment": EXPERIMENT}, size=(6.4, 5.0))


def draw_kf(fig, data) -> None:
    ax = fig.add_subplot()
    for i, k in enumerate(data["stiffness"]):
        color = f"C{i}"
        ax.loglog(*data["series"][(k, "exact")], "-", color=color, label=f"k = {k:g} N/m, exact")
        ax.loglog(*data["series"][(k, "lag")], "--", color=color, label=f"k = {k:g} N/m, lag (25)")
    experiment = data["experiment"]
    ax.plot(experiment["T_ms"][1:], [experiment["kF"]] * 3, "ks", label=r"experiment, $k_F$ = 0.8 V/N")
    ax.set_xlabel(r"delay $T$ [ms]")
    ax.set_ylabel(r"critical force feedback factor $k_F^*$ [V/N]")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
    fig.tight_layout()


def _experiment_figure(num, base, seconds: float = 8.0) -> Figure:
    """The experiment of section 4 in time: the sensor deformation (−x1 + x2) after a unit
    offset of the arm's velocity, exact delay (method of steps, :mod:`derive.responses`)
    beside the paper's lag (matrix exponential), with the growth rates fitted from them."""
    panels = []
    for t_ms in EXPERIMENT["T_ms"][1:]:
        g = num.dimensionless({**base, "k": EXPERIMENT["k"], "b": 0.0, "T": t_ms * 1e-3, "kF": EXPERIMENT["kF"]})
        f, rate = EXPERIMENT["kF"] * g["d1"], g["tau"] / (t_ms * 1e-3)
        a0, a1 = (np.array(x, dtype=float) for x in num.dde(g["alpha"], 0.0, g["mu"], f))
        t, x, _ = responses.delay_response(a0, [a1], [g["tau"]], np.array([1.0, 0.0, 0.0]), seconds * rate,
                                           estimate=False)
        lag = np.array(num.state_matrix(g["alpha"], 0.0, g["mu"], f, g["tau"])[0], dtype=float)
        tl = np.linspace(0.0, seconds * rate, 2001)
        zl = responses.map_response(expm(lag * (tl[1] - tl[0])), np.array([1.0, 0.0, 0.0, 0.0]), tl.size - 1)
        panels.append((t_ms, *_peaks(t / rate, x[:, 1]), responses.fitted_rate(t, x) * rate,
                       *_peaks(tl / rate, zl[:, 1]), responses.fitted_rate(tl, zl) * rate))
    return Figure("experiment_response", f"The experiment of section 4 in time (kF = {EXPERIMENT['kF']} V/N)",
                  "Amplitude (the peaks of |sensor deformation|) after a unit offset of the arm's velocity at T = 10, "
                  "20, 50 ms: exact delay "
                  "(method of steps) beside the paper's lag; the rates are fitted from the responses (1/s). The "
                  "paper observed decay at 10 and 20 ms and growth at 50 ms; with the declared parameters the exact "
                  "loop grows at 10 and 20 ms and decays at 50 ms, the lag grows at all three.",
                  draw_experiment, {"panels": panels}, size=(6.4, 6.4))


def _peaks(t, x):
    """The envelope of an oscillating response: its local maxima of |x| (the growth or
    decay the rates describe, drawable where the oscillation itself is not)."""
    a = np.abs(x)
    top = np.flatnonzero((a[1:-1] >= a[:-2]) & (a[1:-1] > a[2:])) + 1
    return t[top], a[top]


def draw_experiment(fig, data) -> None:
    axes = fig.subplots(len(data["panels"]), 1, sharex=True)
    for ax, (t_ms, t, x, rate, tl, xl, rate_lag) in zip(axes, data["panels"]):
        ax.semilogy(t, x, "-", linewidth=0.8, label=f"exact delay, rate {rate:.3g} 1/s")
        ax.semilogy(tl, xl, "--", linewidth=0.8, label=f"lag (paper), rate {rate_lag:.3g} 1/s")
        ax.set_ylabel(f"T = {t_ms} ms\namplitude", fontsize=8)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel("t [s]")


def _chart(num, alpha, beta, mu) -> Figure:
    taus = np.linspace(0.02, 3, 150)
    fs = np.linspace(0.05, 12, 150)
    omega = np.geomspace(1e-3, 1e3, 20001)
    gain_of = lambda w: num.gain(alpha, beta, mu, w)  # noqa: E731
    theta_of = lambda w: num.theta(alpha, beta, mu, w)  # noqa: E731
    speed_of = lambda w, tau: float(np.real(num.speed(alpha, beta, mu, 1j * w, tau)))  # noqa: E731
    counts = crossings.unstable_counts(gain_of, theta_of, speed_of, taus, fs, omega)
    omega = np.geomspace(1e-2, 50, 4000)
    return Figure("chart_tau_f", "Exact stability chart in the (tau, f) plane",
                  "Red: D-subdivision curves tau_k(omega), f(omega), k = 0..5; shading: number of "
                  "unstable roots counted along each tau from f = 0 by the crossing directions "
                  "(white = stable); the tests check the labels with the spectral root finder.", draw_chart,
                  {"taus": taus, "fs": fs, "counts": counts, "omega": omega, "gain": gain_of(omega),
                   "theta": theta_of(omega), "point": (alpha, beta, mu)})


def draw_chart(fig, data) -> None:
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    ax = fig.add_subplot()
    taus, fs, counts, omega = data["taus"], data["fs"], data["counts"], data["omega"]
    top = int(max(1, counts.max()))
    shades = ["white"] + [str(0.8 - 0.6 * (c - 1) / max(1, top - 1)) for c in range(1, top + 1)]
    ax.pcolormesh(taus, fs, counts, shading="nearest", cmap=ListedColormap(shades),
                  norm=BoundaryNorm(np.arange(-0.5, top + 1), top + 1), rasterized=True)
    for k in range(6):
        ax.plot((data["theta"] + 2 * np.pi * k) / omega, data["gain"], color="C3", lw=1.0)
    ax.set_xlim(taus[0], taus[-1])
    ax.set_ylim(0, fs[-1])
    ax.set_xlabel(r"dimensionless delay $\tau$")
    ax.set_ylabel(r"dimensionless gain $f$")
    handles = [Patch(facecolor=shades[c], edgecolor="0.5", label="stable" if c == 0 else
                     f"{c} root{'s' if c > 1 else ''} with Re > 0") for c in range(top + 1) if (counts == c).any()]
    handles.append(Line2D([], [], color="C3", lw=1.0, label=r"D-subdivision $\tau_k(\omega), f(\omega)$"))
    ax.legend(handles=handles, fontsize=7, loc="upper right", framealpha=0.9)
    alpha, beta, mu = data["point"]
    ax.set_title(rf"$\alpha$ = {alpha:g}, $\beta$ = {beta:g}, $\mu$ = {mu:g}", fontsize=8)
