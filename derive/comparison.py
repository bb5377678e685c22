"""Numeric comparison of stability boundaries obtained by different treatments of
a delay (lag, Padé [m/n], exact): the upper edge of the stable gain interval that
starts at small gains, by each method, and where an approximation leaves a
tolerance. Works on numeric callables; knows no model."""
from __future__ import annotations

import math
from typing import Callable

from . import criteria


def hurwitz_stable(coefficients: Callable[..., list]) -> Callable[..., bool]:
    """Stability verdict from a callable returning polynomial coefficients
    [a0, …, an] (Liénard–Chipart); the verdict takes the callable's arguments."""
    def stable(*args) -> bool:
        return criteria.lienard_chipart([float(c) for c in coefficients(*args)])[0]
    return stable


def gain_edge(stable: Callable[[float], bool], start: float, limit: float = 1e12, rel: float = 1e-10) -> float:
    """Upper edge of the stable interval of a gain that contains ``start`` (small and
    stable): the gain is doubled until unstable, then bisected to ``rel``; +inf if
    stable up to ``limit``; NaN if ``start`` itself is unstable."""
    if not stable(start):
        return math.nan
    lo, hi = start, 2 * start
    while stable(hi):
        lo, hi = hi, 2 * hi
        if hi > limit:
            return math.inf
    step = (hi - lo) / 64
    grid = [lo + step * i for i in range(65)]
    for a, b in zip(grid[:-1], grid[1:]):
        if not stable(b):
            lo, hi = a, b
            break
    while hi - lo > rel * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return 0.5 * (lo + hi)


def relative_error(approximate, exact) -> float:
    """(approximate − exact)/exact; NaN where the exact value is not finite."""
    if not (math.isfinite(exact) and math.isfinite(approximate)) or exact == 0:
        return math.nan
    return (approximate - exact) / exact


def threshold(error: Callable[[float], float], grid, limit: float = 0.05) -> float:
    """Smallest x on the increasing ``grid`` beyond which |error(x)| > ``limit``
    first, refined by bisection between grid points; +inf if never."""
    grid = list(grid)
    previous = grid[0]
    if abs(error(previous)) > limit:
        return previous
    for x in grid[1:]:
        if not abs(error(x)) <= limit:
            lo, hi = previous, x
            for _ in range(50):
                mid = math.sqrt(lo * hi) if lo > 0 else 0.5 * (lo + hi)
                lo, hi = (mid, hi) if abs(error(mid)) <= limit else (lo, mid)
            return hi
        previous = x
    return math.inf

