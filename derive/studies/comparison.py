"""Numeric comparison of stability boundaries obtained by different treatments of
a delay (lag, Padé [m/n], exact): the upper edge of the stable gain interval that
starts at small gains, by each method, and where an approximation leaves a
tolerance. Works on numeric callables; knows no model."""
from __future__ import annotations

import math
from collections.abc import Callable

from .. import polynomials, search


def hurwitz_stable(coefficients: Callable[..., list]) -> Callable[..., bool]:
    """Stability verdict from a callable returning polynomial coefficients
    [a0, …, an] (Liénard–Chipart); the verdict takes the callable's arguments."""
    def stable(*args) -> bool:
        return polynomials.lienard_chipart([float(c) for c in coefficients(*args)])[0]
    return stable


EDGE_POLICY = search.Policy(scan=64, rtol=1e-10, limit=1e12)
"""Edges of the report's comparisons: doubling up to 1e12, a 64-point scan, 1e-10 relative."""


def gain_edge(stable: Callable[[float], bool], start: float) -> float:
    """Upper edge of the stable interval of a gain that contains ``start`` (small and
    stable), by :data:`EDGE_POLICY`: the middle of the final bracket; +inf if stable up
    to the limit; NaN if ``start`` itself is unstable."""
    edge = search.first_edge(stable, start, start, EDGE_POLICY)
    if edge.start_unstable:
        return math.nan
    return 0.5 * (edge.stable + edge.unstable) if edge.found else math.inf


def hurwitz_gain_edge(coefficients: Callable[[float], list], start: float) -> float:
    """:func:`gain_edge` of :func:`hurwitz_stable` on ``coefficients(gain)``, the same number to the bit
    with fewer scalar tests: the doubling probes and the scan's probes are decided together
    (:func:`polynomials.lienard_chipart_known`), each verdict that batch cannot vouch for (and every
    bisection probe) by :func:`polynomials.lienard_chipart` itself, each probe once."""
    single = hurwitz_stable(coefficients)
    verdicts: dict[float, bool | None] = {}

    def prefetch(gains) -> None:
        gains = [g for g in gains if g not in verdicts]
        if not gains:
            return
        rows = [[float(c) for c in coefficients(g)] for g in gains]
        if len({len(row) for row in rows}) != 1:
            return
        known, stable = polynomials.lienard_chipart_known(rows)
        verdicts.update((g, bool(s)) for g, k, s in zip(gains, known, stable) if k)

    def stable(gain: float) -> bool | None:
        if gain not in verdicts:
            verdicts[gain] = single(gain)
        return verdicts[gain]

    prefetch([start, *(start + start * 2.0**k for k in range(DOUBLINGS))])
    edge = search.first_edge(stable, start, start, EDGE_POLICY, prefetch=prefetch)
    if edge.start_unstable:
        return math.nan
    return 0.5 * (edge.stable + edge.unstable) if edge.found else math.inf


DOUBLINGS = 32
"""Doubling probes of :func:`hurwitz_gain_edge` decided in one batch (from 1e-6, up to about 2e3: the report's
edges; probes beyond are tested one by one)."""


def relative_error(approximate, exact) -> float:
    """(approximate − exact)/exact; NaN where the exact value is not finite."""
    if not (math.isfinite(exact) and math.isfinite(approximate)) or exact == 0:
        return math.nan
    return (approximate - exact) / exact


THRESHOLD_POLICY = search.Policy(rtol=1e-12)
"""Where an approximation leaves its tolerance: bisected to 1e-12 relative."""


def threshold(error: Callable[[float], float], grid, limit: float = 0.05) -> float:
    """Smallest x on the increasing ``grid`` beyond which |error(x)| > ``limit``
    first, refined by bisection between grid points (:data:`THRESHOLD_POLICY`); +inf if never."""
    grid = list(grid)
    within = lambda x: abs(error(x)) <= limit  # noqa: E731
    if not within(grid[0]):
        return grid[0]
    for previous, x in zip(grid[:-1], grid[1:]):
        if not within(x):
            return search.bisect(within, previous, x, THRESHOLD_POLICY)[1]
    return math.inf



def exceedances(error: Callable[[float], float], grid, limit: float = 0.05) -> list[tuple[float, float]]:
    """The intervals of the increasing ``grid``'s range where |error(x)| > ``limit``, each end
    refined by bisection (:data:`THRESHOLD_POLICY`). Between two grid points outside the limit
    with errors of opposite sign the error passes through zero, so it comes back within the
    limit there: that window is found too (bisection on the sign, then on each side); a sign
    change by a jump (no point within the limit at the change) is no window. A claim
    "off by more than 5 % for x > a" holds only if the result is [(a, grid[-1])]."""
    grid = list(grid)
    within = lambda x: abs(error(x)) <= limit  # noqa: E731
    positive = lambda x: error(x) > 0  # noqa: E731
    edges = []   # (x, True where |error| enters the limit there, False where it leaves it)
    for a, b in zip(grid[:-1], grid[1:]):
        wa, wb = within(a), within(b)
        if wa != wb:
            edges.append((search.bisect(within, a, b, THRESHOLD_POLICY)[1], wb))
        elif not wa and positive(a) != positive(b):
            left, right = search.bisect(positive, a, b, THRESHOLD_POLICY)
            zero = next((x for x in (left, right) if within(x)), None)
            if zero is None:   # the sign changes by a jump (a lobe of the exact curve), not through zero
                continue
            edges += [(search.bisect(within, a, zero, THRESHOLD_POLICY)[1], True),
                      (search.bisect(within, zero, b, THRESHOLD_POLICY)[1], False)]
    intervals, start = [], None if within(grid[0]) else grid[0]
    for x, entering in edges:
        if entering:
            intervals.append((start, x))
            start = None
        else:
            start = x
    if start is not None:
        intervals.append((start, grid[-1]))
    return intervals
