"""Exact stability boundaries at run time from a model's gain–delay form (manifest
``gain_delay``): the stable intervals of the gain at a delay and the stable delay
intervals at a gain. The edges are the exact crossings of :mod:`derive.gain_delay`
(the number of unstable roots changes only there); each interval between them is
labelled by one verdict at its middle, from a caller's exact engine. Knows no model.
"""
from __future__ import annotations

import heapq
import math
from collections.abc import Callable
from dataclasses import dataclass

from . import gain_delay
from .decide import Undecided

EVENTS = 400
"""Crossing delays walked at most by :func:`delay_intervals` when no bound ends the walk."""
VERIFY = 8
"""Stable delay intervals confirmed by the exact engine (the first ones; the others rest on the count)."""


@dataclass(frozen=True)
class Form:
    """The numbers of a gain–delay form at one parameter point: coefficients of D, N
    (ascending in λ), of |D(iω)|², |N(iω)|² (ascending in ω²), whether D conj(N) is
    real on the axis, and the offset of the form's gain g = gain − offset."""

    d: tuple[float, ...]
    n: tuple[float, ...]
    p: tuple[float, ...]
    q: tuple[float, ...]
    real: bool
    offset: float = 0.0


def gain_intervals(form: Form, tau: float, lo: float, hi: float,
                   stable: Callable[[float], bool | None]) -> list[tuple[float, float]]:
    """The maximal stable sub-intervals of [lo, hi] of the gain at the delay ``tau``:
    every crossing gain in (lo, hi) and g = 0 split the range, ``stable(gain)`` labels
    each piece at its middle (True, False or None: undecided), adjacent stable pieces
    merge. :class:`~derive.decide.Undecided` (with the decided ``intervals`` and the
    ``undecided`` pieces in ``partial``) if a piece's label is undecided."""
    level = max(abs(lo - form.offset), abs(hi - form.offset))
    found = gain_delay.crossing_gains(form.d, form.n, form.p, form.q, tau, level, form.real)
    cuts = sorted({g + form.offset for g, _ in found} | {form.offset})
    points = [lo] + [c for c in cuts if lo < c < hi] + [hi]
    intervals, undecided = [], []
    for a, b in zip(points[:-1], points[1:]):
        label = stable(a + 0.5 * (b - a))
        if label is None:
            undecided.append((a, b))
        elif label:
            if intervals and intervals[-1][1] == a:
                intervals[-1] = (intervals[-1][0], b)
            else:
                intervals.append((a, b))
    if undecided:
        raise Undecided("the verdict between exact crossings is undecided for the gain in "
                        + ", ".join(f"[{a!r}, {b!r}]" for a, b in undecided),
                        {"intervals": intervals, "undecided": undecided})
    return intervals


@dataclass(frozen=True)
class DelayIntervals:
    """Stable delay intervals at a gain: ``intervals`` (open, in the delay's unit),
    ``verified`` (per interval: True if confirmed by the exact engine at its middle, None
    where it did not converge, False where not asked), ``frequencies`` (ω, first crossing delay,
    direction) of the crossings, and ``checked_up_to``: +inf when no stable interval
    can follow the last one, else the delay the walk stopped at."""

    intervals: list[tuple[float, float]]
    verified: list[bool | None]
    frequencies: list[tuple[float, float, int]]
    checked_up_to: float


def _events(frequencies):
    """(delay, change of the number of unstable roots) of every crossing τ0 + 2πk/ω,
    increasing; coincident crossings are summed."""
    heap = [(tau0, i, 0) for i, (_, tau0, _) in enumerate(frequencies)]
    heapq.heapify(heap)
    while heap:
        tau, i, k = heapq.heappop(heap)
        change = 2 * frequencies[i][2]
        w, tau0, _ = frequencies[i]
        heapq.heappush(heap, (tau0 + 2 * math.pi * (k + 1) / w, i, k + 1))
        while heap and heap[0][0] == tau:
            _, j, kj = heapq.heappop(heap)
            change += 2 * frequencies[j][2]
            wj, tau0j, _ = frequencies[j]
            heapq.heappush(heap, (tau0j + 2 * math.pi * (kj + 1) / wj, j, kj + 1))
        yield tau, change


def delay_intervals(form: Form, gain: float, unstable: Callable[[float], int | None],
                    horizon: float = math.inf) -> DelayIntervals:
    """The stable intervals of the delay τ > 0 at the gain. The crossing delays
    τ0 + 2πk/ω of every crossing frequency ω split (0, ∞); a pair of roots enters the
    right half-plane there as τ grows where the frequency is destabilizing and leaves
    it where it is stabilizing (:func:`derive.gain_delay.crossing_frequencies`), so the
    number of unstable roots follows from one count ``unstable(τ)`` (exact engine; None
    if it did not converge) in the first piece. The first :data:`VERIFY` stable pieces
    are confirmed by ``unstable`` at their middle (``verified`` False beyond). The walk ends
    once the count exceeds twice the number of crossing frequencies while the
    destabilizing ones cross at least as often as the others (each frequency crosses
    ⌊Δτ ω/2π⌋ to ⌈Δτ ω/2π⌉ times in Δτ, so the count cannot return to zero), else after
    :data:`EVENTS` crossing delays or at ``horizon``."""
    g = gain - form.offset
    frequencies = [] if g == 0.0 else gain_delay.crossing_frequencies(form.d, form.n, form.p, form.q, g)
    if not frequencies:
        probe = 1.0 if math.isinf(horizon) else 0.5 * horizon
        count = unstable(probe)
        if count is None:
            raise ValueError(f"the exact engine did not converge at the delay {probe}")
        return DelayIntervals([(0.0, horizon)] if count == 0 else [], [True] if count == 0 else [], [], math.inf)
    rate = sum(w for w, _, s in frequencies if s > 0) - sum(w for w, _, s in frequencies if s < 0)
    intervals, verified, start, count, checked = [], [], 0.0, None, horizon
    for number, (tau, change) in enumerate(_events(frequencies)):
        end = min(tau, horizon)
        if end > start:
            if count is None:
                count = unstable(start + 0.5 * (end - start))
                if count is None:
                    raise ValueError(f"the exact engine did not converge at the delay {start + 0.5 * (end - start)}")
            if count == 0:
                if intervals and intervals[-1][1] == start:
                    intervals[-1] = (intervals[-1][0], end)
                else:
                    intervals.append((start, end))
                    check = unstable(start + 0.5 * (end - start)) if len(intervals) <= VERIFY else None
                    if check is not None and check != 0:
                        raise ValueError(f"crossing directions and the exact engine disagree at the delay "
                                         f"{start + 0.5 * (end - start)} ({check} unstable roots)")
                    verified.append(check == 0 if check is not None else (None if len(intervals) <= VERIFY
                                                                          else False))
            elif rate >= 0 and count > 2 * len(frequencies):
                checked = math.inf
                break
            start = end
        if end >= horizon or number >= EVENTS:
            checked = end
            break
        if count is not None:
            count += change
    return DelayIntervals(intervals, verified, frequencies, checked)
