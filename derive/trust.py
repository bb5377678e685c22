"""How far an approximate answer can be trusted, measured at the point asked: the
approximation's answer beside the exact one, their relative difference, and a
warning where it exceeds :data:`TOLERANCE` (or where the verdicts differ). Knows no
model; :mod:`derive.api` computes both answers."""
from __future__ import annotations

import math

TOLERANCE = 0.05
"""Relative error of an approximate edge beyond which the answer carries a warning."""


def relative_error(approximate: float, exact: float) -> float:
    """(approximate − exact)/exact; 0 where both are the same infinity, NaN where only one is."""
    if math.isinf(exact) or math.isinf(approximate):
        return 0.0 if approximate == exact else math.nan
    if exact == 0:
        return 0.0 if approximate == 0 else math.nan
    return (approximate - exact) / exact


def edge(approximate: float, exact: float) -> dict:
    """An approximate edge beside the exact one."""
    error = relative_error(approximate, exact)
    out = {"exact": exact, "error_vs_exact": error}
    if not abs(error) <= TOLERANCE:
        out["warning"] = (f"the approximation is off by {100 * error:+.1f} % from the exact edge {exact:.6g} here"
                          if math.isfinite(error) else f"the approximation gives {approximate}, the exact edge is "
                                                       f"{exact}")
    return out


def verdict(approximate: dict, exact: dict) -> dict:
    """An approximate stability verdict beside the exact one (and the exact abscissa)."""
    out = {"exact": {"method": exact["method"], "stable": exact["stable"], "abscissa": exact.get("abscissa"),
                     **({"converged": exact["converged"]} if "converged" in exact else {})},
           "agrees_with_exact": approximate["stable"] == exact["stable"]}
    if not out["agrees_with_exact"]:
        out["warning"] = (f"the approximation says {'stable' if approximate['stable'] else 'unstable'}, "
                          f"the exact method {exact['method']} says {'stable' if exact['stable'] else 'unstable'}")
    return out


def intervals(approximate: list, lo: float, exact: tuple[bool, float] | None) -> dict:
    """Approximate stable intervals beside the exact stability at ``lo`` and the upper edge
    of the exact stable interval from ``lo`` (``exact`` = (stable, edge), None if unknown)."""
    if exact is None:
        return {"exact": None, "note": "no fast exact reference for this parameter; run the exact method to compare"}
    stable, edge_ = exact
    says = bool(approximate) and approximate[0][0] == lo
    if not stable:
        out = {"exact": {"stable_at_lo": False}, "agrees_with_exact": not says}
        if says:
            out["warning"] = f"the approximation says stable at {lo}, the exact method says unstable"
        return out
    if not says:
        return {"exact": {"stable_at_lo": True, "edge": edge_}, "agrees_with_exact": False,
                "warning": f"the approximation says unstable at {lo}, the exact method says stable up to {edge_:.6g}"}
    return {"exact": {"stable_at_lo": True, "edge": edge_}, **edge(approximate[0][1], edge_)}


def unavailable(error: Exception) -> dict:
    """No exact answer to compare with here (e.g. outside the exact engine's range)."""
    return {"exact": None, "warning": f"the approximation could not be compared with the exact method here: {error}"}
