"""One search policy for every edge of a stable set in one parameter (a gain or a
delay): bracketing from a stable start, an optional scan of the bracket, bisection.
Scalar and vectorized forms share the policy, and the generated C and Python
searches (:class:`derive.build.model.Search`) are rendered from it. Knows no model.

The policy (:class:`Policy`): from ``lower`` (which must be stable) the probe grows
as lower + step·2^k, k = 0, 1, … (at most ``expansions`` probes, none beyond
``limit``); the first unstable probe closes the bracket. With ``scan`` > 0 the range
[lower, bracket] is then probed at ``scan`` equidistant points and the first unstable
one closes a tighter bracket, so that an unstable gap wider than 1/scan of the range
is not jumped over. At most ``iterations`` bisection steps then narrow the bracket,
stopping at adjacent doubles or once hi − lo ≤ rtol·max(|lo|, |hi|).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

EXPANSIONS = 64
ITERATIONS = 64


@dataclass(frozen=True)
class Policy:
    """How far and how finely a search probes; see the module docstring."""

    expansions: int = EXPANSIONS
    iterations: int = ITERATIONS
    rtol: float = 0.0
    scan: int = 0
    limit: float = math.inf

    def with_(self, **changes) -> "Policy":
        return replace(self, **changes)


GENERATED = Policy()
"""The policy of the generated C and Python searches: no scan, adjacent doubles."""


@dataclass(frozen=True)
class Edge:
    """The last stable probe ``stable`` and the first unstable one ``unstable``
    (both ±inf when the search never left the stable set); ``start_unstable`` when
    the start itself is unstable (then both are NaN)."""

    stable: float
    unstable: float
    start_unstable: bool = False

    @property
    def found(self) -> bool:
        return math.isfinite(self.unstable)


def _done(lo: float, hi: float, rtol: float) -> bool:
    mid = lo + 0.5 * (hi - lo)
    return not (min(lo, hi) < mid < max(lo, hi)) or abs(hi - lo) <= rtol * max(abs(lo), abs(hi))


def bisect(verdict: Callable[[float], bool], inside: float, outside: float, policy: Policy = GENERATED) -> tuple[float, float]:
    """Narrow [inside, outside] (either order), where ``verdict`` differs at the two
    ends, by at most ``policy.iterations`` halvings; returns the narrowed pair
    (inside, outside) with the verdicts of the original ends."""
    side = verdict(inside)
    for _ in range(policy.iterations):
        if _done(inside, outside, policy.rtol):
            break
        mid = inside + 0.5 * (outside - inside)
        if verdict(mid) == side:
            inside = mid
        else:
            outside = mid
    return inside, outside


def first_edge(stable: Callable[[float], bool], lower: float, step: float, policy: Policy = GENERATED) -> Edge:
    """The edge of the stable set that contains ``lower``, in the direction of the
    sign of ``step`` (see the module docstring)."""
    if not stable(lower):
        return Edge(math.nan, math.nan, True)
    lo, hi = lower, None
    for k in range(policy.expansions):
        probe = lower + step * 2.0**k
        if abs(probe - lower) > policy.limit:
            break
        if not stable(probe):
            hi = probe
            break
        lo = probe
    if hi is None:
        edge = math.copysign(math.inf, step)
        return Edge(edge, edge)
    if policy.scan:
        previous = lower
        for j in range(1, policy.scan + 1):
            probe = lower + (hi - lower) * j / policy.scan
            if not stable(probe):
                lo, hi = previous, probe
                break
            previous = probe
    lo, hi = bisect(stable, lo, hi, policy)
    return Edge(lo, hi)


def edges(verdict: Callable[[float], bool], grid, policy: Policy = GENERATED) -> tuple[list[bool], list[float]]:
    """Every change of ``verdict`` on the increasing ``grid``, bisected: the verdicts
    on the grid and the change points (the midpoint of each narrowed bracket)."""
    grid = [float(g) for g in grid]
    verdicts = [verdict(g) for g in grid]
    found = []
    for a, b, va, vb in zip(grid[:-1], grid[1:], verdicts[:-1], verdicts[1:]):
        if va != vb:
            lo, hi = bisect(verdict, a, b, policy)
            found.append(0.5 * (lo + hi))
    return verdicts, found


def first_edge_vectorized(stable: Callable[[np.ndarray], np.ndarray], lower, step, shape,
                          policy: Policy = GENERATED) -> tuple[np.ndarray, np.ndarray]:
    """:func:`first_edge` for a batch of problems at once: ``stable(gains)`` takes an
    array of ``shape`` (one gain per problem) and returns a boolean array of that
    shape. Returns the last stable and the first unstable probes (NaN where the start
    is unstable, ±inf where the search never left the stable set)."""
    lower = np.broadcast_to(np.asarray(lower, dtype=float), shape).copy()
    step = np.broadcast_to(np.asarray(step, dtype=float), shape)
    start = stable(lower)
    lo, hi = lower.copy(), np.full(shape, np.nan)
    open_ = start.copy()
    for k in range(policy.expansions):
        probe = lower + step * 2.0**k
        open_ &= np.abs(probe - lower) <= policy.limit
        if not open_.any():
            break
        ok = stable(probe)
        lo = np.where(open_ & ok, probe, lo)
        hi = np.where(open_ & ~ok, probe, hi)
        open_ &= ok
    never = start & np.isnan(hi)
    bracketed = start & ~never
    if policy.scan:
        previous, searching = lower.copy(), bracketed.copy()
        width = np.where(bracketed, hi - lower, 0.0)
        for j in range(1, policy.scan + 1):
            probe = lower + width * j / policy.scan
            bad = searching & ~stable(probe)
            lo, hi = np.where(bad, previous, lo), np.where(bad, probe, hi)
            searching &= ~bad
            previous = probe
    for _ in range(policy.iterations):
        safe_hi = np.where(bracketed, hi, lo)
        mid = lo + 0.5 * (safe_hi - lo)
        active = bracketed & (np.minimum(lo, safe_hi) < mid) & (mid < np.maximum(lo, safe_hi)) & \
            (np.abs(safe_hi - lo) > policy.rtol * np.maximum(np.abs(lo), np.abs(safe_hi)))
        if not active.any():
            break
        ok = stable(np.where(active, mid, lo))
        lo = np.where(active & ok, mid, lo)
        hi = np.where(active & ~ok, mid, hi)
    edge = np.copysign(np.inf, step)
    lo = np.where(never, edge, np.where(start, lo, np.nan))
    hi = np.where(never, edge, hi)
    return lo, hi
