"""Edges as values: an edge of a stable interval, found by the search as a bracket
(decided stable below, decided unstable above), is computed by solving its crossing
condition and returned with an enclosure that decided verdicts prove. Knows no model.

The value: the generated exact crossing function's edge where the caller has one, else
the zero of the stability margin of the rightmost root (−max Re λ, or 1 − max|μ|)
between the bracket's ends, by Brent's method to the last digits. The enclosure: the
verdicts (certified where the double path is undecided, :mod:`derive.certify`) at
value·(1 ∓ δ), δ growing from :data:`FIRST` by factors of 2 on each side separately,
until the lower is decided stable and the upper decided unstable; the edge (a change of
decided verdict) lies between. Where the crossing is simple and the verdicts are
certified, the relative width is about 1e-13 (within the declared accuracy of the
data); a ``value`` that the verdicts do not confirm within :data:`LAST` is dropped for
the bracket's own midpoint.

A proven enclosure (an exact-delay edge proven on its crossing condition,
:mod:`derive.edge_proof`) is confirmed the same way (:func:`confirm`): the verdicts at its
stable end·(1 − δ) and its unstable end·(1 + δ), δ from :data:`CONFIRM_FIRST` doubling up
to :data:`CONFIRM_LAST`, so that the confirmed bracket is about 1e-12 relative wide; a
verdict on the wrong side means that another root is involved."""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

FIRST = 2.5e-14
"""The first relative distance from the value at which the verdicts are asked."""
LAST = 1e-4
"""No confirmation beyond this relative distance: the value is not the edge."""
CONFIRM_FIRST = 2.5e-13
"""The first relative distance from a proven enclosure's ends at which the verdicts confirm
it (both sides at it: a confirmed bracket about 5e-13 relative wider than the enclosure)."""
CONFIRM_LAST = 2e-12
"""No confirmation of a proven enclosure beyond this relative distance (four tries a side)."""


@dataclass(frozen=True)
class Confirmed:
    """The verdicts beside a proven enclosure (:func:`confirm`): decided stable at
    ``stable_at`` and decided unstable at ``unstable_at`` (None where no verdict within
    :data:`CONFIRM_LAST` was), and per side (stable, unstable) whether a verdict there, nearer
    than the confirming one, was decided the other way (another root is involved)."""

    stable_at: float | None
    unstable_at: float | None
    contradicted: tuple[bool, bool]
    by: tuple[str, str] = ("", "")
    """How each side's verdict was decided (the caller's words, e.g. the engine and precision)."""


@dataclass(frozen=True)
class Edge:
    """An edge ``value`` and its enclosure [``lo``, ``hi``]: decided stable at ``lo``
    and decided unstable at ``hi`` (or the reverse for an upper edge), or, for an edge
    proven on its crossing condition, the proven enclosure with the verdicts beside it
    (``confirmed``)."""

    value: float
    lo: float
    hi: float
    confirmed: Confirmed | None = None

    @property
    def width(self) -> float:
        """The relative width of the enclosure."""
        return (self.hi - self.lo) / abs(self.value) if self.value else math.inf


def margin_of(roots: np.ndarray, discrete: bool) -> float:
    """The stability margin of the rightmost root: −max Re λ, or 1 − max|μ|."""
    roots = np.asarray(roots, dtype=complex)
    if not roots.size:
        return math.nan
    return float(1.0 - np.abs(roots).max()) if discrete else float(-roots.real.max())


def zero(margin: Callable[[float], float], a: float, b: float) -> float | None:
    """The zero of ``margin`` between a and b (Brent's method to a few ulps), None if
    it has no sign change there."""
    import scipy.optimize
    fa, fb = margin(a), margin(b)
    if not (math.isfinite(fa) and math.isfinite(fb)) or fa * fb > 0:
        return None
    if fa == 0:
        return a
    if fb == 0:
        return b
    try:
        return float(scipy.optimize.brentq(margin, a, b, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=200))
    except (ValueError, RuntimeError):
        return None


def _side(verdict: Callable[[float], object], value: float, sign: float, want: bool,
          limit: float, first: float = FIRST, last: float = LAST) -> tuple[float | None, bool]:
    """The nearest of value·(1 ± δ) on the side of ``sign`` (sign·δ at 0), δ = ``first``·2^k up to ``last``
    and ``limit`` (absolute distance), at which the verdict is ``want`` (None if none), and
    whether every verdict asked before it was undecided (none contradicted the value)."""
    delta, clear = first, True
    while delta <= last:
        g = value * (1.0 + sign * math.copysign(delta, value)) if value else sign * delta
        if abs(g - value) > limit:
            return None, clear
        found = verdict(g)
        if found is want:
            return g, clear
        clear = clear and found is None
        delta *= 2.0
    return None, clear


def refine(verdict: Callable[[float], object], margin: Callable[[float], float] | None, stable: float,
           unstable: float, value: float | None = None) -> Edge | None:
    """The edge between a decided-``stable`` and a decided-``unstable`` parameter value
    (either order): ``value`` if given and confirmed, else the zero of ``margin``;
    the enclosure by :func:`_side`, or the bracket's own end on a side where the verdicts
    between it and a value inside the bracket stay undecided (the edge itself: a root
    within the engine's band of the axis), where both ends lie within :data:`LAST` of the
    value. None if neither is confirmed (the caller keeps the bracket)."""
    limit = abs(unstable - stable)
    up = 1.0 if unstable > stable else -1.0

    def confirmed(v: float | None) -> Edge | None:
        if v is None or not math.isfinite(v):
            return None
        inside = (min(stable, unstable) <= v <= max(stable, unstable)  # then the bracket's ends enclose it,
                  and max(abs(v - stable), abs(v - unstable)) <= LAST * abs(v))  # if they are near enough
        lo, clear = _side(verdict, v, -up, True, limit)
        lo = stable if lo is None and inside and clear else lo
        hi, clear = _side(verdict, v, up, False, limit) if lo is not None else (None, False)
        hi = unstable if hi is None and inside and clear else hi
        return Edge(v, min(lo, hi), max(lo, hi)) if lo is not None and hi is not None else None

    found = confirmed(value)
    if found is None and margin is not None:
        found = confirmed(zero(margin, min(stable, unstable), max(stable, unstable)))
    return found


def confirm(verdict: Callable[[float], object], lo: float, hi: float, up: float) -> Confirmed:
    """The verdicts beside the proven enclosure [``lo``, ``hi``] of an edge that is stable
    below and unstable above it for ``up`` > 0 (the reverse for ``up`` < 0): the nearest
    decided-stable value past its stable end and decided-unstable value past its unstable
    end (:func:`_side`, δ from :data:`CONFIRM_FIRST` to :data:`CONFIRM_LAST`)."""
    stable_end, unstable_end = (lo, hi) if up > 0 else (hi, lo)
    stable_at, stable_clear = _side(verdict, stable_end, -up, True, math.inf, CONFIRM_FIRST, CONFIRM_LAST)
    unstable_at, unstable_clear = _side(verdict, unstable_end, up, False, math.inf, CONFIRM_FIRST, CONFIRM_LAST)
    return Confirmed(stable_at, unstable_at, (not stable_clear, not unstable_clear))
