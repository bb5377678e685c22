"""The exact stability edge of a sampled loop from a bracket of decided verdicts: the gain
at which a multiplier of the map Φ(g) = Φ0 + g c rᵀ (rank-one in the gain, the form of
:func:`derive.symbolic.sampled.sampled_model`) reaches the unit circle. Knows no model;
the generated searches of sampled loops copy these helpers verbatim (Python) and step
for step (C, ``templates/c/unit_circle.j2``).

For |z| = 1 off the spectrum of Φ0, det(zI − Φ(g)) = det(zI − Φ0) (1 − g w(z)) with
w(z) = rᵀ (zI − Φ0)⁻¹ c (the matrix determinant lemma), so z is a multiplier of Φ(g)
iff g = 1/w(z): a real map crosses the circle at z = 1 (g = 1/w(1)), at z = −1
(g = 1/w(−1)) or with a complex pair z = e^{±iθ}, 0 < θ < π, where Im w(e^{iθ}) = 0 and
g = 1/Re w. w is evaluated by a complex Gaussian elimination with partial pivoting on the
matrix itself (not on the characteristic polynomial, whose coefficients lose the digits
of clustered multipliers at short periods). The crossings with Im w = 0 are found as the
sign changes of Im w on :data:`EDGE_CELLS` cells log-uniform in θ from π·:data:`EDGE_LOWEST`
to π, each bisected to adjacent doubles. The edge is the smallest crossing gain inside
the bracket [lo, top] of decided verdicts (widened by :data:`EDGE_SLACK` relative): the
bracket proves it is the edge, and a crossing the scan misses (two within one cell)
leaves no candidate, which is reported, never replaced by a guess.
"""
from __future__ import annotations

import math

GENERATED = ("EDGE_CELLS", "EDGE_LOWEST", "EDGE_BISECTIONS", "EDGE_SLACK", "_edge_w", "_edge_gain",
             "_unit_circle_edge")
"""What the generated Python modules copy, in this order."""

EDGE_CELLS = 1024
"""Cells of the scan of Im w over θ (log-uniform: each spans 1.6 % of its frequency)."""

EDGE_LOWEST = 1e-7
"""The lowest scanned θ/π: crossings at ω h < π·1e-7 are not searched (the bracket then has no candidate)."""

EDGE_BISECTIONS = 100
"""Bisection steps on θ at most (adjacent doubles are reached well before)."""

EDGE_SLACK = 1e-10
"""Relative widening of the bracket of decided verdicts within which a crossing gain is accepted."""


def _edge_w(phi0, col, row, re, im):
    """w(z) = rᵀ (zI − Φ0)⁻¹ c at z = re + i im, as (Re w, Im w, ok); ok is False at a zero or
    non-finite pivot (z a multiplier of Φ0 to machine precision)."""
    n = len(col)
    a = [[complex(re if i == j else 0.0, im if i == j else 0.0) - phi0[i][j] for j in range(n)] + [complex(col[i])]
         for i in range(n)]
    for k in range(n):
        p = max(range(k, n), key=lambda i: abs(a[i][k]))
        if not abs(a[p][k]) > 0.0 or not math.isfinite(abs(a[p][k])):
            return 0.0, 0.0, False
        a[k], a[p] = a[p], a[k]
        for i in range(k + 1, n):
            f = a[i][k] / a[k][k]
            for j in range(k, n + 1):
                a[i][j] -= f * a[k][j]
    x = [0j] * n
    for i in range(n - 1, -1, -1):
        s = a[i][n]
        for j in range(i + 1, n):
            s -= a[i][j] * x[j]
        x[i] = s / a[i][i]
    w = sum(row[i] * x[i] for i in range(n))
    if not (math.isfinite(w.real) and math.isfinite(w.imag)):
        return 0.0, 0.0, False
    return w.real, w.imag, True


def _edge_gain(re, ok, lo, top, best):
    """The smaller of ``best`` and the crossing gain 1/re where it lies in the widened bracket."""
    if not ok or re == 0.0:
        return best
    g = 1.0 / re
    if lo - EDGE_SLACK * top <= g <= top + EDGE_SLACK * top and g < best:
        return g
    return best


def _unit_circle_edge(phi0, col, row, lo, top):
    """The smallest gain in [lo, top] (widened by EDGE_SLACK) at which a multiplier of Φ0 + g c rᵀ
    lies on the unit circle, as (gain, found); found is False where no crossing was found there."""
    best = math.inf
    for z in (1.0, -1.0):
        re, _, ok = _edge_w(phi0, col, row, z, 0.0)
        best = _edge_gain(re, ok, lo, top, best)
    a = math.pi * EDGE_LOWEST
    fa = _edge_w(phi0, col, row, math.cos(a), math.sin(a))
    for i in range(1, EDGE_CELLS + 1):
        b = math.pi * EDGE_LOWEST ** (1.0 - i / EDGE_CELLS)
        fb = _edge_w(phi0, col, row, math.cos(b), math.sin(b))
        if fa[2] and fb[2] and (fa[1] < 0.0) != (fb[1] < 0.0):
            left, right, fl = a, b, fa
            for _ in range(EDGE_BISECTIONS):
                mid = left + 0.5 * (right - left)
                if not left < mid < right:
                    break
                fm = _edge_w(phi0, col, row, math.cos(mid), math.sin(mid))
                if not fm[2]:
                    break
                if (fm[1] < 0.0) == (fl[1] < 0.0):
                    left, fl = mid, fm
                else:
                    right = mid
            best = _edge_gain(fl[0], fl[2], lo, top, best)
        a, fa = b, fb
    return best, best < math.inf
