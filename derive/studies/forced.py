"""The forced response of a model's closed loop for the reports: a step of the desired
force (or of the disturbance force, where the method declares ``bd``) at a stable and at
an unstable gain, the contact force from the method's declared
``forcing`` (its input and output columns, derived in the model's physics), by the exact
machinery of :mod:`derive.responses` (the method of steps for a delay, the map with the
exact flow inside the samples for a sampled loop), with the rightmost root (or log ρ per
sample) beside the rate fitted from the response. Knows no model: the study names the
method, the points and the force unit."""
from __future__ import annotations

import math

import numpy as np
import sympy as sp

from .. import responses, spectral
from ..symbolic.declarations import Derivation
from .tables import Figure


def _evaluate(fn, values: dict, evaluated: dict | None = None) -> dict:
    """The outputs of a declared function at ``values`` (by name), its definitions first (SymPy, 30 digits).
    ``evaluated`` (expression and the values of its free symbols → value) keeps the definitions already
    evaluated for the calls that share it: a definition met again with the same values is not evaluated
    again (the functions of one method and the points of one figure share most of theirs)."""
    evaluated = {} if evaluated is None else evaluated
    known = {s: values[s.name] for s in _symbols(fn) if s.name in values}
    for symbol, expr in fn.definitions:
        expr = sp.sympify(expr)
        key = (expr, frozenset((s, known[s]) for s in expr.free_symbols if s in known))
        if key not in evaluated:
            evaluated[key] = sp.N(expr.xreplace(known), 30)
        known[symbol] = evaluated[key]
    out = {}
    for o in fn.outputs:
        value = sp.N(sp.sympify(o.expr).xreplace(known), 30)
        out[o.name] = np.array(value.tolist() if hasattr(value, "tolist") else value, dtype=float)
    return out


def _symbols(fn) -> set:
    found = set()
    for o in fn.outputs:
        found |= sp.sympify(o.expr).free_symbols
    for _, expr in fn.definitions:
        found |= sp.sympify(expr).free_symbols
    return found


def _response(derivation: Derivation, method, values: dict, level: float, duration: float, inside: int,
              disturbance: bool = False, evaluated: dict | None = None):
    """(t, force, root rate, fitted rate) of a step ``level`` (in the method's force unit) of the
    desired force, or of the disturbance force with ``disturbance``; ``evaluated``: the definitions
    evaluated so far (:func:`_evaluate`)."""
    evaluated = {} if evaluated is None else evaluated
    mats = list(_evaluate(derivation.function(method.function), values, evaluated).values())
    io = _evaluate(derivation.function(method.forcing), values, evaluated)
    n = mats[0].shape[0]
    zero = np.zeros(n)
    if method.discrete:
        period = int(values.get(method.period, 1)) if method.period else 1
        phi = mats[0]
        if disturbance and "flow_act" in io:
            raise ValueError(f"{method.name}: a disturbance step over a period of samples is not drawn")
        g0 = (responses.disturbance_step(io["flow"], io["bd"].ravel()) if disturbance else io["bF"].ravel()) * level
        samples = int(duration / period)
        z = responses.map_response(phi, zero, samples, (g0, zero))
        p0 = np.linalg.solve(np.eye(n) - phi, g0)
        root = math.log(max(abs(np.linalg.eigvals(phi)))) / period
        fitted = responses.fitted_rate(period * np.arange(z.shape[0], dtype=float), z - p0)
        if "flow_act" in io:
            t, y = responses.period_inside((io["flow"], io["flow_act"]), (io["g"].ravel(), io["g_act"].ravel()),
                                           io["entry"], int(round(float(io["act"]))), period, z, level, inside)
        else:
            t, y = responses.inside_response(io["flow"], io.get("bd", zero), level if disturbance else 0.0, z, inside)
        return t, y @ io["cF"].ravel(), root, fitted
    taus = [float(values[d]) for d in method.delays]
    b_f = io["bd"].ravel() * level if disturbance else io.get("bF", zero).ravel() * level
    late = zero if disturbance else io.get("bFT", zero).ravel() * level
    t, x, _ = responses.delay_response(mats[0], mats[1:], taus, zero, duration, 16, (b_f, zero),
                                       (late, zero, taus[0]) if "bFT" in io and not disturbance else None,
                                       estimate=False)
    p0 = np.linalg.solve(sum(mats), -(b_f + late))
    root = spectral.rightmost(mats[0], list(zip(mats[1:], taus))).abscissa
    return t, x @ io["cF"].ravel(), root, responses.fitted_rate(t, x - p0)


def step_figure(derivation: Derivation, method_name: str, points: dict, *, level: float, unit: float,
                duration: float, time: tuple[float, str], what: str, inside: int = 8,
                disturbance: bool = False) -> Figure:
    """The figure ``step_response`` of ``method_name``: a step of ``level`` (method units;
    ``unit`` N each) of the desired force (of the disturbance force ``bd`` with
    ``disturbance``) at each of ``points`` (label → parameter values), the contact force
    in N over the time in ``time`` = (scale to the unit shown, its name); ``what``: the
    caption's first sentence (the model, the point, the gains)."""
    method = next(m for m in derivation.stability if m.name == method_name)
    curves, evaluated = [], {}
    for label, values in points.items():
        t, force, root, fitted = _response(derivation, method, values, level, duration, inside, disturbance,
                                           evaluated)
        scale = time[0]
        curves.append((label, t * scale, force * unit, root / scale, fitted / scale))
    rates = "; ".join(f"{label}: rightmost {root:.4g}, fitted {fit:.4g} 1/{time[1]}"
                      for label, _, _, root, fit in curves)
    which = "the disturbance force" if disturbance else "the desired force"
    return Figure("step_response", f"A step of {which} ({method_name})",
                  f"{what} The contact force after a step of {level * unit:.4g} N of {which} at t = 0 "
                  f"from rest (method {method_name}, its declared input and output, the exact response). The rate "
                  f"read from the response (the slope of log max |x - equilibrium| over the last half) stands beside "
                  f"the rightmost root's real part (log of the spectral radius per time unit for a map): {rates}. "
                  "The axis shows the first (stable) response in full; a growing one leaves it.",
                  draw_steps, {"curves": curves, "level": level * unit, "time": time[1],
                               "line": "disturbance" if disturbance else "desired force"})


DRAWN = 4000
"""At most about this many points of a response are drawn (every k-th and the last; the rates
are fitted on all of them): a long response at a short delay would make an SVG of megabytes."""


def draw_steps(fig, data) -> None:
    ax = fig.add_subplot()
    for label, t, force, root, fitted in data["curves"]:
        every = max(1, len(t) // DRAWN)
        ax.plot(np.append(t[::every], t[-1]), np.append(force[::every], force[-1]), "-", linewidth=0.9,
                label=f"{label}: root {root:.3g}, fitted {fitted:.3g} 1/{data['time']}")
    ax.axhline(data["level"], linestyle="--", linewidth=0.7, color="0.4", label=data.get("line", "desired force"))
    first = data["curves"][0][2]
    lo, hi = min(float(first.min()), 0.0), max(float(first.max()), data["level"])
    ax.set_ylim(lo - 1.5 * (hi - lo), hi + 1.5 * (hi - lo))
    ax.set_xlabel(f"t [{data['time']}]")
    ax.set_ylabel("contact force [N]")
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, linewidth=0.3)
    fig.tight_layout()
