"""Study of the cooperating manipulators for REPORT.md: the table of 3.2 as printed and
as read, k_p*(T) of Figs. 2 and 3 by the paper's first-order delay model (9) beside
the exact delay, the small-delay bounds (21)–(22), the limits of 3.2, how the stable
region moves with M0, k and kF, and the first-order model against the exact delay over
the dimensionless delay. Numbers from the derived expressions only; the physics is in
:mod:`derive.models.cooperating`."""
from __future__ import annotations

import functools
import math

import numpy as np
import sympy as sp

from .. import gain_delay
from ..models.cooperating import PRINTED, READING, TABLE
from ..symbolic import errata
from ..symbolic.declarations import Derivation
from . import comparison, compiled
from .forced import step_figure
from .tables import Figure, Study, Table

# Exact edges beyond CAP times the first-order S* (or beyond CAP itself) count as +inf; the
# exact delay is evaluated up to TAU_EXACT.
CAP = 1e2
TAU_EXACT = 20.0
FIG2_T = (0.01, 0.02, 0.03, 0.05, 0.07, 0.1)
FIG3_T = (0.01, 0.1, 0.3, 0.6, 1.0, 3.0, 10.0, 100.0)
LOADS = (1.0, 10.0, 100.0)
# A velocity gain for which the exact delay leaves a stable range at the paper's delays.
SOFT_KV = 50.0
# The dimensionless point of the lag-versus-exact comparison (elastic sensors, beta = 0).
POINT = dict(alpha=0.5, beta=0.0, mu=0.5, f=0.5, v=0.5)
TAUS = (0.003, 0.01, 0.03, 0.1, 0.2, 0.3, 0.5)


def _function(derivation: Derivation, name: str, module: str = "math"):
    """A generated function of the derivation as a callable of its inputs (keywords)
    returning a dict of its outputs (with ``module`` "numpy": of arrays, elementwise)."""
    fn = derivation.function(name)
    compiled = sp.lambdify(derivation.spec.symbols(*fn.inputs), [o.expr for o in fn.outputs], module)

    def call(**values):
        return dict(zip((o.name for o in fn.outputs), compiled(*[values[n] for n in fn.inputs])))

    call.inputs = fn.inputs
    return call


class Numerics:
    """Numeric callables of the derived expressions: S* and k_p* of the first-order
    model, the exact critical gain from the exact crossings of both factors (the
    algorithm of the generated sstar_exact), the dimensionless groups and the printed
    formulas."""

    def __init__(self, derivation: Derivation):
        self.sstar = _function(derivation, "sstar")
        self.kp_star = _function(derivation, "kp_star")
        self.kp_star_grid = _function(derivation, "kp_star", "numpy")
        self.groups = _function(derivation, "dimensionless")
        self.small = _function(derivation, "kp_star_small_T")
        self.limits = _function(derivation, "kp_star_limits")
        self.forms = []
        for form in derivation.factors():
            symbols = derivation.spec.symbols(*form.parameters)
            arrays = [sp.lambdify(symbols, list(c), "math") for c in (form.D, form.R, form.N, form.p, form.rho, form.q)]
            self.forms.append((form.parameters, form.zeros, form.real, arrays))
        printed = {p.key: errata.parse(p.text, derivation.notation) for p in PRINTED}
        notation = derivation.notation
        self.printed = {}
        for key in ("small_T", "large_kV", "Sstar_kF0"):
            expr = printed[key].subs(notation["D0"], printed["D_kF0"])
            names = sorted((s.name for s in expr.free_symbols), key=str)
            self.printed[key] = (names, sp.lambdify([notation[n] for n in names], expr, "math"))

    def printed_value(self, key: str, **values) -> float:
        names, fn = self.printed[key]
        return float(fn(*[values[n] for n in names]))

    def exact_s(self, point: dict, tau: float, cap: float) -> float:
        """Upper edge of the exact stable interval of s from s = 0+ at delay ``tau``: the
        nearest crossing gain s > 0 of either factor of the model's gain–delay form, after
        the stability next to s = 0+ (:func:`derive.gain_delay._nearest_factors`, the
        algorithm of the generated ``sstar_exact``); NaN if s = 0+ is unstable; +inf if the
        edge lies beyond ``cap``; None beyond TAU_EXACT (not computed) or where the search
        did not resolve."""
        if tau > TAU_EXACT:
            return None
        rows = []
        for names, zeros, real, arrays in self.forms:
            d, r, n, p, rho, q = (tuple(float(x) for x in a(*[point[k] for k in names])) for a in arrays)
            rows.append((d, r, n, zeros, p, rho, q, real))
        _, _, edge, _, status = compiled.nearest_factors(tuple(rows), tau, 2, True)
        if status != gain_delay.OK:
            return None
        if edge == 0.0:
            return math.nan
        return math.inf if edge > cap else edge

    def dimensionless(self, values: dict, T: float, kp: float = 1.0) -> dict:
        return self.groups(**{**values, "b": 0.0, "kp": kp, "T": T})

    @functools.cache
    def kp(self, items: tuple, T: float) -> tuple[float, float]:
        """k_p* [V/m] by the first-order model (20) and by the exact delay (NaN: no stable
        k_p) at the table values ``items`` and delay T."""
        values = dict(items)
        lag = self.kp_star(**values, T=T)["kp_star"]
        g = self.dimensionless(values, T)
        point = {n: g[n] for n in ("alpha", "beta", "mu", "f", "v")}
        sstar = lag * g["s"] if math.isfinite(lag) else 1.0
        exact = self.exact_s(point, g["tau"], CAP * max(1.0, sstar))
        return lag, None if exact is None else exact / g["s"]


def _values(**changes) -> tuple:
    base = {n: float(v) for n, v in READING.items()}
    return tuple(sorted({**base, **changes}.items()))


def study(derivation: Derivation) -> Study:
    """The tables and the figures of the cooperating manipulators."""
    num = Numerics(derivation)
    tables = (_table_of_data(num), _fig2_table(num), _fig3_table(num), _minima_table(num), _region_table(num),
              _methods_table(num))
    figures = (_fig2_figure(num), _fig3_figure(num), _methods_figure(num), _step(derivation))
    return Study(tables, figures)


def _step(derivation: Derivation) -> Figure:
    """A step of the programmed force through the delayed law (7) at the model's test point
    (tau = 0.2), at a stable (s = 1) and an unstable (s = 10) position gain; forces in N with
    the table's C1/rho (U0 = 1 V)."""
    base = dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2)
    return step_figure(derivation, "exact", {"s = 1": {**base, "s": 1.0}, "s = 10": {**base, "s": 10.0}},
                       level=1.0, unit=float(TABLE["C1"]) / float(TABLE["rho"]), duration=30.0, time=(1.0, "1"),
                       what="Equal manipulators at alpha = 0.5, beta = 0.1, mu = 0.5, f = 0.5, v = 0.5, tau = 0.2 "
                       "(dimensionless time), the force F1 of sensor 1 on the load; nothing moves before the "
                       "programmed force arrives at t = tau. At s = 1 the response decays faster than the rightmost "
                       "root: the step (+w_F on manipulator 1, -w_F on 2) excites the rightmost mode only weakly, so "
                       "the fitted rate is that of the modes it does excite.")


def _table_of_data(num: Numerics) -> Table:
    printed = {n: float(v) for n, v in TABLE.items()}
    read = {n: float(v) for n, v in READING.items()}
    rows = [(n, printed[n], read[n]) for n in TABLE]
    rows += [(label, _derived(label, printed), _derived(label, read))
             for label in ("M = J/rho^2 [kg]", "d1 = C1/rho [N/V]", "d2 = C2/rho^2 [N s/m]")]
    for T in (0.01, 0.1):
        gp, gr = (num.dimensionless(v, T) for v in (printed, read))
        for g in ("alpha", "mu", "f", "v", "tau"):
            rows.append((f"{g} (T = {T:g} s)", gp[g], gr[g]))
    rows.append(("s per kp [m/V]", num.dimensionless(printed, 0.01)["s"], num.dimensionless(read, 0.01)["s"]))
    return Table("data", "The manipulator data of 3.2 as printed and as read (J = 6.96e-6 kg m^2), with the "
                 "derived drive quantities and dimensionless groups (16)", ("quantity", "printed", "read"),
                 tuple(rows), "Units as printed: C1 N m/V, C2 N m s, rho m, J kg m^2, k N/m, M0 kg, kV V s/m, "
                 "kF V/N; every group of (17) is dimensionless in them (certificate (16)). With J as printed the "
                 "reduced mass J/rho^2 is 8.1e13 kg and alpha, v, tau are 1e-6 of the values the paper's k_p* "
                 "levels need.")


def _derived(label: str, values: dict) -> float:
    rho = values["rho"]
    return {"M": values["J"] / rho**2, "d1": values["C1"] / rho, "d2": values["C2"] / rho**2}[label.split()[0]]


def _fig2_table(num: Numerics) -> Table:
    rows = []
    base = dict(_values())
    for T in FIG2_T:
        lag, exact = num.kp(_values(), T)
        small = num.small(**{n: base[n] for n in num.small.inputs if n != "T"}, T=T)
        rows.append((T, _none(lag), small["kp_small_T"], num.printed_value("small_T", **base, T=T),
                     small["kp_large_kV"], _none(exact)))
    return Table("fig2", "Fig. 2: k_p* [V/m] over the delay T at the table's data (kF = 1 V/N, b = 0)",
                 ("T [s]", "kp* (20)", "(21) derived", "(21) printed", "(22)", "kp* exact delay"), tuple(rows),
                 "(20), (21), (22) are the first-order delay model (9); (21) derived keeps the O(1) term "
                 "C2 (C2 + rho C1 kV)/(rho C1 J) that the printed (21) drops (it is 4.3e5 V/m here, larger than "
                 "k kF). 'none': with the true delay U(t) = law(t - T) no k_p > 0 is stable: the delayed velocity "
                 "feedback (v tau = 56 at T = 10 ms) is unstable by itself.")


def _none(x):
    """An edge for the tables: 'none' where no gain from 0 is stable (NaN or a negative
    S*), 'not computed' for None."""
    if x is None:
        return "not computed"
    return "none" if math.isnan(x) or x < 0 else x


def _fig3_table(num: Numerics) -> Table:
    rows = []
    base = dict(_values(kF=0.0))
    for T in FIG3_T:
        lag, exact = num.kp(_values(kF=0.0), T)
        g = num.dimensionless(base, T)
        printed = num.printed_value("Sstar_kF0", alpha=g["alpha"], mu=g["mu"], v=g["v"], tau=g["tau"]) / g["s"]
        rows.append((T, _none(lag), printed, num.limits(**{n: base[n] for n in num.limits.inputs if n != "T"}, T=T)[
            "asymptote"], _none(exact)))
    return Table("fig3", "Fig. 3: k_p* [V/m] over T for kF -> 0 (M0 = 10 kg)",
                 ("T [s]", "kp* (23) derived", "kp* (23) printed", "asymptote", "kp* exact delay"), tuple(rows),
                 "At M0 = 10 kg the derived curve decreases monotonically to its asymptote 4.065e5 V/m (no interior "
                 "critical point: certificate 3.2), so it has no minimum at T = 0.6 s; heavier loads do have interior "
                 "minima (table 'minima'). The printed (23) (alpha (2/mu + 1) without the factor tau) turns negative "
                 "near T = 0.6 s.")


MINIMA_LOADS = (1.0, 10.0, 20.0, 50.0, 100.0)
MINIMA_T = np.geomspace(1e-3, 1e3, 2401)


def _minima_table(num: Numerics) -> Table:
    """Interior minima of the first-order k_p*(T) (kF -> 0) over the load M0: the local minima
    on a log grid of T (1e-3 to 1e3 s, 2401 points), refined by golden-section search."""
    rows = []
    for m0 in MINIMA_LOADS:
        values = dict(_values(kF=0.0, M0=m0))
        kp = lambda T, v=values: num.kp_star(**v, T=float(T))["kp_star"]  # noqa: E731
        with np.errstate(all="ignore"):   # numpy evaluates every branch of the Piecewise, the unused ones too
            ys = np.broadcast_to(num.kp_star_grid(**values, T=MINIMA_T)["kp_star"], MINIMA_T.shape)
        found = [i for i in range(1, len(ys) - 1) if ys[i] < ys[i - 1] and ys[i] <= ys[i + 1]]
        asymptote = num.limits(**{n: values[n] for n in num.limits.inputs if n != "T"}, T=1.0)["asymptote"]
        if not found:
            rows.append((m0, "none", "—", asymptote))
        for i in found:
            t = _golden(kp, float(MINIMA_T[i - 1]), float(MINIMA_T[i + 1]))
            rows.append((m0, t, kp(t), asymptote))
    return Table("minima", "Interior minima of k_p*(T) for kF -> 0 over the load M0 (others as read)",
                 ("M0 [kg]", "T at the minimum [s]", "kp* there [V/m]", "asymptote T -> oo [V/m]"), tuple(rows),
                 f"Local minima of the first-order (23) on {len(MINIMA_T)} log-spaced T from 1e-3 to 1e3 s, refined "
                 "by golden-section search; 'none': it decreases over the whole grid. No load gives the printed "
                 "(0.6 s, 3.94e5 V/m).")


def _golden(f, a: float, b: float, iterations: int = 80) -> float:
    """The minimiser of a unimodal ``f`` on [a, b] by golden-section search (in log T)."""
    lo, hi = math.log(a), math.log(b)
    g = (math.sqrt(5) - 1) / 2
    for _ in range(iterations):
        x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
        if f(math.exp(x1)) <= f(math.exp(x2)):
            hi = x2
        else:
            lo = x1
    return math.exp(0.5 * (lo + hi))


def _region_table(num: Numerics) -> Table:
    rows = []
    T = 0.05
    for name, grid in (("M0", LOADS), ("k", (1e4, 1e5, 1e6)), ("kF", (0.0, 0.01, 0.1, 1.0))):
        for value in grid:
            base = {"kF": 0.0, name: value}
            lag, exact = num.kp(_values(**base), T)
            soft_lag, soft_exact = num.kp(_values(**base, kV=SOFT_KV), T)
            rows.append((name, value, _none(lag), _none(exact), _none(soft_lag), _none(soft_exact)))
    return Table("regions", f"How the stable range 0 < kp < kp* moves with M0, k and kF (T = {T:g} s, kF = 0 unless "
                 "varied, others as read; kp* in V/m)", ("parameter", "value", "kp* (20)", "exact",
                                                         f"kp* (20), kV = {SOFT_KV:g}", f"exact, kV = {SOFT_KV:g}"),
                 tuple(rows), "'none': no kp > 0 is stable. The first-order model narrows the range with growing k "
                 "and kF; with the true delay there is no stable kp at the printed kV = 5e4 V s/m.")


def _methods_table(num: Numerics) -> Table:
    rows = []
    for tau in TAUS:
        lag = num.sstar(**{n: POINT[n] for n in ("alpha", "mu", "f", "v")}, tau=tau)["sstar"]
        exact = num.exact_s(POINT, tau, CAP * max(1.0, lag))
        error = 100 * comparison.relative_error(lag, exact) if isinstance(_none(exact), float) else "—"
        rows.append((tau, _none(lag), _none(exact), error))
    point = ", ".join(f"{k} = {v:g}" for k, v in POINT.items())
    return Table("methods", f"S* by the first-order model (20) and exact, over tau ({point})",
                 ("tau", "S* (20)", "S* exact", "error of (20) [%]"), tuple(rows),
                 "'none': s = 0+ is already unstable with the exact delay.")


def _curves(pairs) -> dict:
    """(first-order, exact) edges as plot arrays: NaN where there is no stable gain or
    none was computed."""
    def plotted(x):
        return math.nan if x is None or not x > 0 else x
    return {"lag": np.array([plotted(a) for a, _ in pairs]), "exact": np.array([plotted(b) for _, b in pairs])}


def _fig2_figure(num: Numerics) -> Figure:
    ts = np.geomspace(1e-5, 0.1, 31)
    base = dict(_values())
    small = [num.small(**{n: base[n] for n in num.small.inputs if n != "T"}, T=float(T)) for T in ts]
    data = {"T": ts, "series": _curves([num.kp(_values(), float(T)) for T in ts]),
            "small": [s["kp_small_T"] for s in small], "large": [s["kp_large_kV"] for s in small],
            "range": (0.01, 0.1)}
    return Figure("fig2", "k_p*(T), kF = 1 V/N (Fig. 2) beside the exact delay",
                  "Stable below each curve. Solid: first-order model (20) (curve 1 of the paper); dotted: the "
                  "small-T bounds (21) derived and (22) (curve 2); dashed: exact delay, ending where no k_p > 0 is "
                  "stable. Shaded: the delays of Fig. 2.", draw_kp, data)


def _fig3_figure(num: Numerics) -> Figure:
    ts = np.geomspace(1e-5, 100, 29)
    series = {}
    for m0 in LOADS:
        for label, values in ((f"M0 = {m0:g} kg", _values(kF=0.0, M0=m0)),
                              (f"M0 = {m0:g} kg, kV = {SOFT_KV:g}", _values(kF=0.0, M0=m0, kV=SOFT_KV))):
            pairs = [num.kp(values, float(T)) for T in ts]
            series[label] = _curves(pairs)
    base = dict(_values(kF=0.0))
    limits = [num.limits(**{n: base[n] for n in num.limits.inputs if n != "T"}, T=float(T)) for T in ts]
    data = {"T": ts, "series": series, "limits": {k: [v[k] for v in limits] for k in limits[0]},
            "loads": [f"M0 = {m:g} kg" for m in LOADS], "soft": f"kV = {SOFT_KV:g}"}
    return Figure("fig3", "k_p*(T) for kF -> 0 (Fig. 3) beside the exact delay",
                  "Left: the table's kV; right: kV = 50 V s/m. Solid: first-order model (23) for three loads; "
                  "dashed: exact delay (absent where no k_p > 0 is stable); dotted: the limits M0 -> 0, M0 -> oo "
                  "and the asymptote T -> oo at M0 = 10 kg.", draw_kp_load, data, size=(7.6, 3.8))


def _methods_figure(num: Numerics) -> Figure:
    taus = np.geomspace(1e-3, 2, 31)
    lag = [num.sstar(**{n: POINT[n] for n in ("alpha", "mu", "f", "v")}, tau=float(t))["sstar"] for t in taus]
    exact = _curves([(0, num.exact_s(POINT, float(t), CAP * max(1.0, g))) for t, g in zip(taus, lag)])["exact"]
    return Figure("methods", "S* by the first-order model and exact",
                  "Upper edge of the stable interval of s from 0 over the dimensionless delay, "
                  + ", ".join(f"{k} = {v:g}" for k, v in POINT.items()) + ".", draw_methods,
                  {"tau": taus, "lag": lag, "exact": exact})


def draw_kp(fig, data) -> None:
    ax = fig.add_subplot()
    series = data["series"]
    ax.loglog(data["T"], series["lag"], "-", color="C0", label="(20) first-order model")
    ax.loglog(data["T"], data["small"], ":", color="C2", label="(21) derived")
    ax.loglog(data["T"], data["large"], ":", color="C1", label="(22)")
    ax.loglog(data["T"], series["exact"], "--", color="C3", label="exact delay")
    ax.axvspan(*data["range"], color="0.9")
    ax.set_xlabel("T [s]")
    ax.set_ylabel("kp* [V/m]")
    ax.legend(fontsize=7)


def draw_kp_load(fig, data) -> None:
    axes = fig.subplots(1, 2, sharey=True)
    for i, label in enumerate(data["loads"]):
        for ax, key in ((axes[0], label), (axes[1], f"{label}, {data['soft']}")):
            series = data["series"][key]
            ax.loglog(data["T"], series["lag"], "-", color=f"C{i}", label=label)
            ax.loglog(data["T"], series["exact"], "--", color=f"C{i}")
    axes[0].set_title("table data", fontsize=8)
    limits = data["limits"]
    axes[0].loglog(data["T"], limits["M0_zero"], ":", color="k", lw=0.8, label="M0 -> 0")
    axes[0].loglog(data["T"], limits["M0_infinite"], ":", color="0.5", lw=0.8, label="M0 -> oo")
    axes[0].loglog(data["T"], limits["asymptote"], "-.", color="k", lw=0.8, label="T -> oo, M0 = 10 kg")
    for ax in axes:
        ax.set_xlabel("T [s]")
    axes[0].set_ylabel("kp* [V/m]")
    axes[0].legend(fontsize=6)
    axes[1].set_title(data["soft"], fontsize=8)


def draw_methods(fig, data) -> None:
    ax = fig.add_subplot()
    ax.loglog(data["tau"], data["lag"], "-", label="first-order model (20)")
    ax.loglog(data["tau"], data["exact"], "--", label="exact delay")
    ax.set_xlabel("tau")
    ax.set_ylabel("S*")
    ax.legend(fontsize=7)
