"""One-point verdicts at run time: the roots (or multipliers) of a stability method at
one parameter point, decided stable, unstable or undecided by :mod:`derive.decide`, in
1/s for a dimensional call, and an approximation's verdict beside the exact one
(:mod:`derive.trust`)."""
from __future__ import annotations

import math

import numpy as np

from . import balls, decide, runtime, trust, units
from .arguments import _call, _checked, _inputs, _method_spec
from .decide import Undecided
from .errors import _phrased
from .lookup import _function, _method
from .manifest import Method


def _root_rate(call: units.Call, otherwise: float | None = 1.0) -> float | None:
    """The factor from a method's roots to roots in 1/s: the time scale of a dimensional
    call that has one, else ``otherwise``."""
    return call.rate if call.dimensional is not None and call.rate is not None else otherwise


def _scaled_roots(result: dict, rate: float) -> dict:
    """Roots and abscissa of a continuous-time result in 1/s (times the time scale)."""
    radii = {"root_radii": [r * rate for r in result["root_radii"]]} if result.get("root_radii") is not None else {}
    return {**result, "abscissa": result["abscissa"] * rate,
            "roots": [[re * rate, im * rate] for re, im in result["roots"]], **radii, "root_unit": "1/s"}


SWEPT_IN_DOUBLE = ("delay", "pade")
"""Kinds whose verdicts a sweep takes from the double engine alone (``in_sweep``): their
certification in balls (an argument-principle contour, :mod:`derive.certify_delay`) costs
up to a second at a point next to an edge, where a sweep asks dozens of verdicts; the edge
itself is solved as a value (:mod:`derive.edges`), and an exact-delay edge proven on its crossing
condition is confirmed by two certified verdicts beside it (:func:`derive.sweeps._confirmation`)."""


def _roots(model: str, method: Method, values: dict, in_sweep: bool = False) -> tuple[np.ndarray, dict]:
    """Roots (or multipliers) of ``method`` at ``values`` and the details of the
    decision, ``stable`` (True, False or None) and ``reason`` among them. A point
    outside the accurate domain of the method's function is undecided. ``in_sweep``:
    the kinds of :data:`SWEPT_IN_DOUBLE` are decided without balls."""
    spec = _function(model, method.function)
    names = set(spec.input_names)
    inputs = {k: v for k, v in values.items() if k in names}
    try:
        _inputs(model, spec, inputs)
    except runtime.OutsideAccuracy as error:
        return np.zeros(0, complex), {"stable": None, "reason": str(error)}
    out = runtime.call(model, spec, "python", inputs, flatten=False)
    rtol = spec.accuracy.rtol if spec.accuracy else 0.0
    try:
        enclose = None if in_sweep and method.kind in SWEPT_IN_DOUBLE else balls.evaluator(model, spec, inputs)
        found = decide.decide(method, [out[o.name] for o in spec.outputs], values, rtol, enclose)
    except decide.DelayOutOfReach:
        raise
    except (ArithmeticError, np.linalg.LinAlgError, ValueError) as error:
        return np.zeros(0, complex), {"stable": None, "reason": f"the decider failed: {error}"}
    return found.roots, {"stable": found.stable, **found.details, **({"reason": found.reason} if found.reason else {})}


@_phrased
def stability(model: str, /, *, method: str | None = None, **params) -> dict:
    """The verdict of :func:`derive.api.stability` as a dict (the keys of
    :class:`derive.results.Stability`), phrased for the call."""
    m = _method(model, method)
    spec = _method_spec(model, m)
    call = _call(model, spec, params)
    values = _checked(model, spec, call.values())
    result = _decided(model, m, values)
    scale = _root_rate(call, None) if not m.discrete else None
    if m.approximates:
        try:
            exact = _decided(model, _method(model, m.approximates), values)
        except (ValueError, Undecided) as error:
            result.update(trust.unavailable(error))
        else:
            if scale is not None:
                exact = _scaled_roots(exact, scale)
            result.update(trust.verdict(result, exact))
    if call.dimensional is not None:
        result["dimensionless"] = values
    return _scaled_roots(result, scale) if scale is not None else result


def _decided(model: str, m: Method, values: dict) -> dict:
    """The stability result of the method ``m`` at the method's own ``values``."""
    roots, result = _roots(model, m, values)
    discrete = m.discrete
    key = (lambda i: (-abs(roots[i]), -roots[i].imag)) if discrete else (lambda i: (-roots[i].real, -roots[i].imag))
    ranks = sorted(range(len(roots)), key=key)
    order = [roots[i] for i in ranks]
    if result.get("root_radii") is not None:
        result["root_radii"] = [result["root_radii"][i] for i in ranks]
    measure = ({"spectral_radius": float(np.abs(roots).max()) if roots.size else math.nan} if discrete else
               {"abscissa": float(max(r.real for r in roots)) if roots.size and result.get("converged", True)
                else math.nan})  # an unconverged engine's rightmost root is not the abscissa
    stable = result.pop("stable")
    reason = result.pop("reason", "")
    return {"model": model, "method": m.name, "stable": stable, **({"reason": reason} if stable is None else {}),
            **measure, "roots": [[float(z.real), float(z.imag)] for z in order],
            "excluded_roots_at_origin": m.excluded_roots, **result}
