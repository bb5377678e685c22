"""Exact delay spectra over a grid of parameter points by continuation: the
rightmost characteristic roots of x' = A0 x + Σ A_i x(t − τ_i) at each point are
tracked from the neighbouring point by Newton's method (a whole row of the grid at
once) and verified at every point by the argument principle on a line between the
reported roots and the rest (:func:`derive.spectral.counts_right_of`); only where
tracking fails — Newton diverges, two tracks merge, or the count differs because a
root came from the left or crossed unseen — the point is re-discretized by
:func:`derive.spectral.rightmost`. Knows no model.

Every point thus carries the guarantee of :func:`derive.spectral.rightmost`: every
root right of the verifying line (never right of the imaginary axis) is known to
the tolerance, so the abscissa and the number of unstable roots are exact; a point
whose re-discretization does not converge is undecided.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import spectral

TRACKED = 6
"""Roots asked for at a re-discretization and tracked from there: the rightmost ones
(every unstable one besides), the lower ones serving as spares between which the
verifying line of the next point is drawn."""
TOL = 1e-10
"""Relative Newton tolerance of every root, as :func:`derive.spectral.rightmost`'s default."""


@dataclass(frozen=True)
class Spectra:
    """Per grid point (arrays of the grid's shape): ``abscissa`` (largest real part
    of a root; NaN where undecided), ``unstable`` (roots with Re λ ≥ 0; −1 where
    undecided), ``decided`` (verified), ``accuracy`` (largest last Newton step or
    relative residual of the reported roots) and ``refreshed`` (re-discretized
    rather than tracked)."""

    abscissa: np.ndarray
    unstable: np.ndarray
    decided: np.ndarray
    accuracy: np.ndarray
    refreshed: np.ndarray


def track(a0, mats, taus) -> Spectra:
    """Spectra of the systems on a grid: ``a0`` and each of ``mats`` of shape
    (rows, columns, n, n), each of ``taus`` broadcastable to (rows, columns). Row 0
    is followed along its columns from a re-discretization at its first point, every
    further row from the row before it."""
    a0 = np.asarray(a0, dtype=float)
    rows, cols = a0.shape[:2]
    mats = [np.broadcast_to(np.asarray(a, dtype=float), a0.shape) for a in mats]
    taus = [np.broadcast_to(np.asarray(t, dtype=float), (rows, cols)) for t in taus]
    out = Spectra(np.full((rows, cols), np.nan), np.full((rows, cols), -1), np.zeros((rows, cols), bool),
                  np.full((rows, cols), np.nan), np.zeros((rows, cols), bool))
    with spectral.BLAS.limit(limits=1, user_api="blas"):
        first = [_step(a0[0, :1], [a[0, :1] for a in mats], [t[0, :1] for t in taus], None, out, 0, slice(0, 1))]
        for j in range(1, cols):
            part = slice(j, j + 1)
            first.append(_step(a0[0, part], [a[0, part] for a in mats], [t[0, part] for t in taus], first[-1],
                               out, 0, part))
        tracked = _pad([f[0] for f in first])
        for i in range(1, rows):
            tracked = _step(a0[i], [a[i] for a in mats], [t[i] for t in taus], tracked, out, i, slice(None))
    return out


def _pad(sets) -> np.ndarray:
    """Root sets of unequal sizes as rows of one array, NaN-padded."""
    width = max(1, max(len(s) for s in sets))
    table = np.full((len(sets), width), np.nan, dtype=complex)
    for row, s in zip(table, sets):
        row[:len(s)] = s
    return table


def _step(a0, mats, taus, guesses, out: Spectra, row: int, part: slice) -> np.ndarray:
    """The points ``a0[b]`` … of one stretch of a row, from the tracked roots
    ``guesses[b]`` of their neighbours (None: re-discretize all); writes their
    results into ``out`` at (``row``, ``part``) and returns their tracked roots."""
    count = a0.shape[0]
    sets: list = [None] * count
    lines = np.full(count, np.nan)
    reported = np.zeros(count, int)
    last = np.zeros(count)
    if guesses is not None:
        point, slot = np.nonzero(np.isfinite(guesses))
        found, steps = spectral.newton(a0[point], [a[point] for a in mats], [t[point] for t in taus],
                                       guesses[point, slot], TOL)
        good = np.isfinite(found) & (steps <= TOL * np.maximum(1.0, np.abs(found)))
        for b in range(count):
            mine = np.flatnonzero(good & (point == b))
            order = _distinct(found[mine])
            roots = found[mine][order]
            split = spectral.verifying_line(roots, 1, 0.0, None)
            if split is not None:
                sets[b], (reported[b], lines[b]) = roots, split
                last[b] = steps[mine][order][:split[0]].max()
        ready = np.flatnonzero(np.isfinite(lines))
        if ready.size:
            counted = spectral.counts_right_of(a0[ready], [a[ready] for a in mats], [t[ready] for t in taus],
                                               lines[ready])
            for b in ready[counted != reported[ready]]:
                sets[b] = None
    tracked = [b for b in range(count) if sets[b] is not None]
    if tracked:
        _record_tracked(a0, mats, taus, sets, reported, last, tracked, out, row, part)
    for b in range(count):
        if sets[b] is None:
            sets[b] = _refresh(a0[b], [a[b] for a in mats], [t[b] for t in taus], out, row, part, b)
    return _pad(sets)


def _distinct(roots: np.ndarray) -> np.ndarray:
    """Indices of ``roots`` by decreasing real part, each root once (within 1e-7 relative)."""
    kept = []
    for i in np.argsort(-roots.real, kind="stable"):
        if all(abs(roots[i] - roots[k]) > 1e-7 * max(1.0, abs(roots[i])) for k in kept):
            kept.append(i)
    return np.array(kept, dtype=int)


def _record_tracked(a0, mats, taus, sets, reported, last, tracked, out: Spectra, row, part) -> None:
    """Results of the verified tracked points: the abscissa, the unstable roots and
    the accuracy (largest relative residual or last Newton step ``last``) of the
    reported roots."""
    point = np.concatenate([np.full(reported[b], b) for b in tracked])
    roots = np.concatenate([sets[b][:reported[b]] for b in tracked])
    res = spectral.residual(a0[point], [a[point] for a in mats], [t[point] for t in taus], roots)
    columns = np.arange(out.abscissa.shape[1])[part]
    for b in tracked:
        mine = point == b
        j = columns[b]
        out.abscissa[row, j] = roots[mine].real.max()
        out.unstable[row, j] = int(np.count_nonzero(roots[mine].real >= 0))
        out.accuracy[row, j] = max(float(res[mine].max()), float(last[b]))
        out.decided[row, j] = True


def _refresh(a0, mats, taus, out: Spectra, row, part, b) -> np.ndarray:
    """Re-discretize one point; returns its roots to track (empty if not converged)."""
    j = np.arange(out.abscissa.shape[1])[part][b]
    found = spectral.rightmost(a0, list(zip(mats, taus)), count=TRACKED, right_of=0.0, tol=TOL)
    out.refreshed[row, j] = True
    if not (found.converged and found.complete):  # an incomplete result does not count the unstable roots
        return np.zeros(0, complex)
    out.abscissa[row, j] = found.abscissa
    out.unstable[row, j] = found.unstable()
    out.accuracy[row, j] = found.accuracy
    out.decided[row, j] = True
    return found.roots
