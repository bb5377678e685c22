"""One search policy for every edge of a stable set in one parameter (a gain or a
delay): bracketing from a stable start, an optional scan of the bracket, bisection.
Scalar and vectorized forms share the policy, and the generated C and Python
searches (:class:`derive.symbolic.declarations.Search`) are rendered from it. Knows no model.

A verdict is three-valued: True (stable), False (unstable) or None (undecided: the
deciding quantity within its error bound, an engine not converged, or the point
outside the accurate domain). No answer rests on an undecided verdict.

The policy (:class:`Policy`): from ``lower`` (which must be decided stable) the probe
grows as lower + step·2^k, k = 0, 1, … (at most ``expansions`` probes, none beyond
``limit``); the first probe not decided stable closes the bracket. With ``scan`` > 0
the range [lower, bracket] is then probed at ``scan`` equidistant points and the first
one not decided stable closes a tighter bracket, so that an unstable gap wider than
1/scan of the range is not jumped over. At most ``iterations`` bisection steps then
narrow the bracket to the last decided-stable probe and the first probe above it
that is not, stopping at adjacent doubles or once hi − lo ≤ rtol·max(|lo|, |hi|).
If that first probe is undecided, a second bisection (as many steps) finds the first
decided-unstable probe above it, from the smallest decided-unstable probe seen so
far or, if none was, from the expansion continued (probes lower + step·2^k with the
next k): the edge then lies in the reported gap, which holds the undecided gains.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

EXPANSIONS = 64
ITERATIONS = 64

Verdict = Callable[[float], "bool | None"]


@dataclass(frozen=True)
class Policy:
    """How far and how finely a search probes; see the module docstring."""

    expansions: int = EXPANSIONS
    iterations: int = ITERATIONS
    rtol: float = 0.0
    scan: int = 0
    limit: float = math.inf

    def with_(self, **changes) -> Policy:
        return replace(self, **changes)


GENERATED = Policy()
"""The policy of the generated C and Python searches: no scan, adjacent doubles."""


@dataclass(frozen=True)
class Edge:
    """The last decided-stable probe ``stable`` and the first decided-unstable one
    ``unstable`` above it (both ±inf when the search never left the stable set;
    ``unstable`` NaN when no decided-unstable probe was found). ``undecided`` is the
    first probe above ``stable`` that was undecided (NaN if none: the edge is decided
    to the bracket). ``start`` is the verdict at the lower end; if it is not True,
    ``stable`` and ``unstable`` are NaN."""

    stable: float
    unstable: float
    undecided: float = math.nan
    start: bool | None = True

    @property
    def start_unstable(self) -> bool:
        return self.start is False

    @property
    def found(self) -> bool:
        return math.isfinite(self.unstable)

    @property
    def decided(self) -> bool:
        """The edge is bracketed by a decided-stable and a decided-unstable probe with
        no undecided probe between them."""
        return self.start is True and math.isnan(self.undecided) and not math.isnan(self.unstable)


def _done(lo: float, hi: float, rtol: float) -> bool:
    mid = lo + 0.5 * (hi - lo)
    return not (min(lo, hi) < mid < max(lo, hi)) or abs(hi - lo) <= rtol * max(abs(lo), abs(hi))


def narrow(lo: float, hi: float, policy: Policy) -> bool:
    """Whether [lo, hi] is no wider than two brackets narrowed by ``policy`` (an
    undecided band this narrow is the rounding band of an edge)."""
    scale = max(abs(lo), abs(hi))
    return abs(hi - lo) <= 2 * policy.rtol * scale + 4 * math.ulp(scale)


def bisect(verdict: Callable[[float], object], inside: float, outside: float, policy: Policy = GENERATED,
           side: object = None) -> tuple[float, float]:
    """Narrow [inside, outside] (either order), where ``verdict(inside)`` is ``side``
    (default: evaluated) and ``verdict(outside)`` is not, by at most
    ``policy.iterations`` halvings; returns the narrowed pair (inside, outside)."""
    side = verdict(inside) if side is None else side
    for _ in range(policy.iterations):
        if _done(inside, outside, policy.rtol):
            break
        mid = inside + 0.5 * (outside - inside)
        if verdict(mid) == side:
            inside = mid
        else:
            outside = mid
    return inside, outside


def first_edge(verdict: Verdict, lower: float, step: float, policy: Policy = GENERATED,
               prefetch: Callable[[list[float]], None] | None = None) -> Edge:
    """The edge of the stable set that contains ``lower``, in the direction of the
    sign of ``step`` (see the module docstring). ``prefetch``, if given, is told the
    probes of the scan before they are asked for (a batch evaluator computes them at once)."""
    start = verdict(lower)
    if start is not True:
        return Edge(math.nan, math.nan, start=start)
    seen: dict[float, bool | None] = {}

    def probe(g: float) -> bool | None:
        seen[g] = verdict(g)
        return seen[g]

    lo, hi, k = lower, None, 0
    while k < policy.expansions:
        g = lower + step * 2.0**k
        if abs(g - lower) > policy.limit:
            break
        k += 1
        if probe(g) is not True:
            hi = g
            break
        lo = g
    if hi is None:
        edge = math.copysign(math.inf, step)
        return Edge(edge, edge)
    if policy.scan:
        previous = lower
        if prefetch is not None:
            prefetch([lower + (hi - lower) * j / policy.scan for j in range(1, policy.scan + 1)])
        for j in range(1, policy.scan + 1):
            g = lower + (hi - lower) * j / policy.scan
            if probe(g) is not True:
                lo, hi = previous, g
                break
            previous = g
    lo, hi = bisect(lambda g: probe(g) is True, lo, hi, policy, side=True)
    if seen[hi] is False:
        return Edge(lo, hi)
    beyond = [g for g, v in seen.items() if v is False and (g - hi) * step > 0]
    top = min(beyond, key=lambda g: abs(g - hi)) if beyond else None
    while top is None and k < policy.expansions:
        g = lower + step * 2.0**k
        k += 1
        if abs(g - lower) > policy.limit:
            break
        if probe(g) is False:
            top = g
    if top is None:
        return Edge(lo, math.nan, hi)
    _, top = bisect(lambda g: probe(g) is False, hi, top, policy, side=False)
    return Edge(lo, top, hi)


@dataclass(frozen=True)
class Segment:
    """A maximal run [start, stop] of one verdict (True, False or None) on a range;
    neighbouring runs meet at the middle of the narrowed bracket between them."""

    start: float
    stop: float
    verdict: bool | None


def segments(verdict: Verdict, grid, policy: Policy = GENERATED) -> list[Segment]:
    """The range of the increasing ``grid`` cut into runs of one verdict: the verdict is
    sampled on the grid, every change is bisected (:func:`bisect`, a third verdict met
    inside a bracket bisected in turn), and a run of undecided verdicts no wider than
    the bisection's tolerance is the rounding band of an edge: it is merged into the
    edge between its neighbours (:func:`narrow`)."""
    grid = [float(g) for g in grid]
    runs = [[grid[0], grid[0], verdict(grid[0])]]  # [first, last probe of the run, verdict]
    for b in grid[1:]:
        vb = verdict(b)
        while vb != runs[-1][2]:
            lo, hi = bisect(verdict, runs[-1][1], b, policy, side=runs[-1][2])
            runs[-1][1] = lo
            runs.append([hi, hi, vb if hi == b else verdict(hi)])
        runs[-1][1] = b
    kept = [run for i, run in enumerate(runs)
            if not (run[2] is None and 0 < i < len(runs) - 1 and narrow(runs[i - 1][1], runs[i + 1][0], policy))]
    joined = []
    for run in kept:
        if joined and joined[-1][2] == run[2]:
            joined[-1][1] = run[1]
        else:
            joined.append(run)
    edges = [0.5 * (a[1] + b[0]) for a, b in zip(joined[:-1], joined[1:])]
    bounds = [grid[0]] + edges + [grid[-1]]
    return [Segment(bounds[i], bounds[i + 1], run[2]) for i, run in enumerate(joined)]


def first_edge_vectorized(stable: Callable[[np.ndarray], np.ndarray], lower, step, shape,
                          policy: Policy = GENERATED) -> tuple[np.ndarray, np.ndarray]:
    """:func:`first_edge` for a batch of problems at once, on two-valued verdicts (the
    report's charts; an undecided point counts as not stable): ``stable(gains)`` takes an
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
