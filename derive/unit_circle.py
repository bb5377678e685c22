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
of clustered multipliers at short periods), in the shifted form zI − Φ0 = (z − 1)I − D0
with D0 = Φ0 − I given by the pencil and z − 1 = −2 sin²(θ/2) + i sin θ: at short periods
Φ0 ≈ I and the crossing z ≈ 1, so nothing of size 1 is subtracted (one rounding of an
entry of Φ0 near 1 would move the edge by some 1e-11 relative). The edge is the smallest crossing gain inside
the bracket [lo, top] of decided verdicts (widened by :data:`EDGE_SLACK` relative): the
bracket proves it is the edge.

The complex crossing is found near the multiplier of Φ at the bracket's midpoint closest to
the circle (the bracket is narrow, so that multiplier is the crossing one where the crossing
is simple): its angle θ0, rough from the characteristic polynomial (Faddeev–LeVerrier, roots
by at most :data:`EDGE_ROOT_STEPS` Durand–Kerner steps), is widened by factors 1 ± s,
s = :data:`EDGE_SPREAD` · 2ᵏ (k < :data:`EDGE_WIDENINGS`), to a sign change of Im w,
which at most :data:`EDGE_REFINE` Illinois (regula falsi) steps narrow to adjacent doubles.
That costs some 20 evaluations of w. Where it yields no crossing gain in the bracket (the
nearest multiplier real, or two crossings within the bracket), the full scan decides: the
sign changes of Im w on :data:`EDGE_CELLS` cells log-uniform in θ from π·:data:`EDGE_LOWEST`
to π, each narrowed alike (about 1100 evaluations); a crossing the scan misses (two within
one cell) leaves no candidate, which is reported, never replaced by a guess.
"""
from __future__ import annotations

import math

GENERATED = ("EDGE_CELLS", "EDGE_LOWEST", "EDGE_REFINE", "EDGE_SLACK", "EDGE_ROOT_STEPS", "EDGE_SPREAD",
             "EDGE_WIDENINGS", "_edge_z", "_edge_w", "_edge_gain", "_edge_refine", "_edge_roots", "_edge_near",
             "_unit_circle_edge")
"""What the generated Python modules copy, in this order."""

EDGE_CELLS = 1024
"""Cells of the scan of Im w over θ (log-uniform: each spans 1.6 % of its frequency)."""

EDGE_LOWEST = 1e-7
"""The lowest scanned θ/π: crossings at ω h < π·1e-7 are not searched (the bracket then has no candidate)."""

EDGE_REFINE = 100
"""Illinois steps on θ at most (adjacent doubles are reached well before)."""

EDGE_SLACK = 1e-10
"""Relative widening of the bracket of decided verdicts within which a crossing gain is accepted."""

EDGE_ROOT_STEPS = 64
"""Durand–Kerner steps at most for the multipliers at the bracket's midpoint (a guess of θ0 only)."""

EDGE_SPREAD = 1.0 / 64.0
"""The first relative half-width about θ0 searched for a sign change of Im w."""

EDGE_WIDENINGS = 8
"""Doublings of that half-width at most (to 4 relative) before the full scan decides."""


def _edge_z(theta):
    """z − 1 at z = e^{iθ} as (Re, Im): −2 sin²(θ/2) and sin θ, without subtracting 1."""
    half = math.sin(0.5 * theta)
    return -2.0 * half * half, math.sin(theta)


def _edge_w(d0, col, row, re, im):
    """w(z) = rᵀ ((z − 1)I − D0)⁻¹ c at z − 1 = re + i im, D0 = Φ0 − I, as (Re w, Im w, ok); ok is
    False at a zero or non-finite pivot (z a multiplier of Φ0 to machine precision)."""
    n = len(col)
    a = [[complex(re if i == j else 0.0, im if i == j else 0.0) - d0[i][j] for j in range(n)] + [complex(col[i])]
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


def _edge_refine(d0, col, row, a, fa, b, fb):
    """Narrow a sign change of Im w on [a, b] (fa, fb the values of :func:`_edge_w` there) by
    Illinois steps (regula falsi, the retained end's value halved when it is kept twice) to
    adjacent doubles: Re w at the end on the side of a."""
    ya, yb, kept = fa[1], fb[1], 0
    for _ in range(EDGE_REFINE):
        mid = a + 0.5 * (b - a)
        if not a < mid < b:
            break
        m = b - yb * (b - a) / (yb - ya)
        if not a < m < b:
            m = mid
        fm = _edge_w(d0, col, row, *_edge_z(m))
        if not fm[2]:
            break
        if (fm[1] < 0.0) == (fa[1] < 0.0):
            a, fa, ya = m, fm, fm[1]
            yb = 0.5 * yb if kept == 1 else yb
            kept = 1
        else:
            b, yb = m, fm[1]
            ya = 0.5 * ya if kept == -1 else ya
            kept = -1
    return fa[0]


def _edge_roots(d0, col, row, gain):
    """The multipliers of I + D0 + gain c rᵀ, rough (a guess of θ0): the characteristic polynomial by
    Faddeev–LeVerrier, its roots by Durand–Kerner from the Cauchy bound."""
    n = len(col)
    a = [[(1.0 if i == j else 0.0) + d0[i][j] + gain * col[i] * row[j] for j in range(n)] for i in range(n)]
    coef, m = [0.0] * n + [1.0], [[0.0] * n for _ in range(n)]
    for k in range(1, n + 1):
        m = [[sum(a[i][t] * m[t][j] for t in range(n)) + (coef[n - k + 1] if i == j else 0.0) for j in range(n)]
             for i in range(n)]
        coef[n - k] = -sum(a[i][t] * m[t][i] for i in range(n) for t in range(n)) / k
    bound = 1.0 + max(abs(c) for c in coef[:n])
    z = [bound * complex(0.4, 0.9) ** i for i in range(n)]
    for _ in range(EDGE_ROOT_STEPS):
        step = 0.0
        for i in range(n):
            p, q = 0j, 1 + 0j
            for c in reversed(coef):
                p = p * z[i] + c
            for j in range(n):
                if j != i:
                    q *= z[i] - z[j]
            if q == 0:
                continue
            z[i] -= p / q
            step = max(step, abs(p / q) / max(abs(z[i]), 1e-300))
        if not step > 1e-15:
            break
    return z


def _edge_near(d0, col, row, lo, top):
    """The complex crossing gain near the multiplier of Φ at the bracket's midpoint closest to the
    unit circle, as (gain, real): gain is inf where that multiplier is real (then real is True)
    or no crossing gain near it lies in the widened bracket."""
    z = min(_edge_roots(d0, col, row, lo + 0.5 * (top - lo)), key=lambda v: abs(abs(v) - 1.0))
    if not abs(z.imag) > 1e-9 * abs(z):
        return math.inf, True
    theta = math.atan2(abs(z.imag), z.real)
    f0 = _edge_w(d0, col, row, *_edge_z(theta))
    if not f0[2]:
        return math.inf, False
    for k in range(EDGE_WIDENINGS):
        s = EDGE_SPREAD * 2.0**k
        for end in (theta / (1.0 + s), min(math.pi, theta * (1.0 + s))):
            fe = _edge_w(d0, col, row, *_edge_z(end))
            if fe[2] and (fe[1] < 0.0) != (f0[1] < 0.0):
                left, fl, right, fr = (end, fe, theta, f0) if end < theta else (theta, f0, end, fe)
                return _edge_gain(_edge_refine(d0, col, row, left, fl, right, fr), True, lo, top, math.inf), False
    return math.inf, False


def _unit_circle_edge(d0, col, row, lo, top):
    """The smallest gain in [lo, top] (widened by EDGE_SLACK) at which a multiplier of Φ0 + g c rᵀ
    (D0 = Φ0 − I) lies on the unit circle, as (gain, found); found is False where no crossing was
    found there."""
    best = math.inf
    for shift in (0.0, -2.0):
        re, _, ok = _edge_w(d0, col, row, shift, 0.0)
        best = _edge_gain(re, ok, lo, top, best)
    near, real = _edge_near(d0, col, row, lo, top)
    if near < math.inf or (real and best < math.inf):
        return min(best, near), True
    a = math.pi * EDGE_LOWEST
    fa = _edge_w(d0, col, row, *_edge_z(a))
    for i in range(1, EDGE_CELLS + 1):
        b = math.pi * EDGE_LOWEST ** (1.0 - i / EDGE_CELLS)
        fb = _edge_w(d0, col, row, *_edge_z(b))
        if fa[2] and fb[2] and (fa[1] < 0.0) != (fb[1] < 0.0):
            best = _edge_gain(_edge_refine(d0, col, row, a, fa, b, fb), True, lo, top, best)
        a, fa = b, fb
    return best, best < math.inf
