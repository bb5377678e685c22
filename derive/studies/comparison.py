"""Numeric comparison of stability boundaries obtained by different treatments of
a delay (lag, Padé [m/n], exact): the upper edge of the stable gain interval that
starts at small gains, by each method, and where an approximation leaves a
tolerance. Works on numeric callables; knows no model."""
from __future__ import annotations

import math
from collections.abc import Callable

from .. import gain_delay, search
from . import compiled

EDGE_LIMIT = 1e12
"""Edges of the report's comparisons beyond this gain count as +inf."""


def polynomial_gain_edge(d, n) -> float:
    """Upper edge of the stable interval of the gain g that starts at g = 0+, for the polynomial
    family D(λ) + g N(λ) (real coefficients ascending in λ, deg N < deg D): the nearest positive
    crossing gain, solved on its crossing condition (Im D(iω) conj N(iω) = 0, g = −D/N there; the
    static root g = −D(0)/N(0)) by the exact crossing scan of :mod:`derive.gain_delay` at zero delay
    (:func:`compiled.nearest_factors`; at τ = 0 it scans every crossing frequency inside Fujiwara's
    bounds once, each crossing frequency refined by the Illinois method to a bracket 4 ε wide), after the
    stability next to g = 0 (Routh's array of D). NaN where g → 0+ is unstable, +inf where no crossing
    lies at or below :data:`EDGE_LIMIT`; ValueError where the scan does not resolve (a root of D on the
    imaginary axis, an unresolved cell). The bisection of a Liénard–Chipart verdict it replaces gave the
    same edges within its tolerance (1e-10 relative)."""
    d, n = tuple(float(c) for c in d), tuple(float(c) for c in n)
    factor = (d, (0.0,), n, 0, squared_magnitude(d), (0.0,), squared_magnitude(n), False)
    _, _, edge, _, status = compiled.nearest_factors((factor,), 0.0, 2, True)
    if status != gain_delay.OK:
        raise ValueError(f"crossing search of D + g N, D = {d!r}, N = {n!r}: not resolved")
    if edge == 0.0:
        return math.nan
    return edge if edge <= EDGE_LIMIT else math.inf


def squared_magnitude(c) -> tuple[float, ...]:
    """The coefficients (ascending in x = ω²) of |c(iω)|² for real coefficients ``c`` (ascending in λ):
    the coefficient of x^k is Σ_{i+j=2k} (−1)^((i−j)/2) c_i c_j."""
    c = [float(v) for v in c]
    return tuple(math.fsum((-1.0 if (i - (2 * k - i)) % 4 else 1.0) * c[i] * c[2 * k - i]
                           for i in range(max(0, 2 * k - len(c) + 1), min(len(c), 2 * k + 1)))
                 for k in range(len(c)))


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
