"""Exact crossings of a gain–delay quasi-polynomial on the imaginary axis: the
nearest crossing gains at a given delay, every crossing gain up to a level, and the
crossing delays (delay margin) at a given gain. Knows no model.

Q(λ) = D(λ) + g e^{−λτ} N(λ), D and N real polynomials with deg N < deg D (retarded),
has a root λ = iω (ω > 0) iff z(ω) = D(iω) conj(N(iω)) e^{iωτ} is real; then
g = −z/|N(iω)|², so |g| = |D(iω)|/|N(iω)|, g > 0 where Re z < 0 and g < 0 where
Re z > 0 (the D-subdivision curves of :mod:`derive.build.dsubdivision`). A real root
λ = 0 needs g = −D(0)/N(0) at every delay (the static crossing).

**The gain window** (derived, not guessed). With x = ω², p(x) = |D(iω)|² and
q(x) = |N(iω)|² (coefficients derived symbolically), a crossing with |g| ≤ G needs
r(x) = p(x) − G² q(x) ≤ 0; deg q < deg p and the leading coefficient of p is positive,
so every such x lies below Kioustelidis' bound on the positive roots of r,
2 max_{r_i < 0} (−r_i/r_n)^{1/(n−i)}, and, when r(0) > 0, above the reciprocal of the
same bound for the reversed polynomial. The search for the nearest gains scans the
window of a level G and doubles G until the best crossing of each sign lies below it
(:data:`EXPANSIONS` levels at most): every crossing with a smaller gain is inside the
scanned window, so no branch τ_k(ω) = (θ(ω) + 2πk)/ω is missed and lobes are handled.

**The scan** (general case). On a cell [a, b] the phase u = arg z turns at most
S (b − a), S = τ + D̂′(b)/L_D + N̂′(b)/L_N, where D̂′(ω) = Σ k |d_k| ω^{k−1} bounds |D′(iω)|
on [0, b] and L_D = |D(ia)| − (b − a) D̂′(b) > 0 bounds |D| from below (likewise N).
Cells are chosen with S (b − a) ≤ :data:`PHASE`: a sign change of Im z brackets a
crossing (refined by the Illinois method); without one, a crossing can hide in the
cell only if u can reach a multiple of π within its range [ū − S h/2, ū + S h/2] (ū
the mid-cell phase), and then the cell is halved, down to :data:`RESOLUTION` times
the frequency, where its lower bound of |g| counts as a crossing (conservative: a
gain never above the true one; a cell on which |D| or |N| cannot be bounded from below
at that resolution ends the search with status LIMIT). Cells whose lower bound of |g| cannot beat the best
crossing of their sign are skipped. This needs D without roots on the imaginary
axis (the model's certificate). Where D(iω) conj(N(iω)) is real for every ω (the
real case, e.g. an undamped structure), the crossings are exactly ω = kπ/τ,
g = −(−1)^k D N̄/|N|², enumerated over the window.

**The delay margin**. At a gain g the crossing frequencies are the positive roots x
of p(x) − g² q(x) (isolated between the roots of the derivatives, each found by
bisection to adjacent doubles), each with the delays τ_k = (θ + 2πk)/ω, θ ∈ [0, 2π)
the phase of e^{−iωτ} = −D/(gN); a root moves right as τ grows there iff the
derivative of p − g² q at x is positive (Cooke & van den Driessche). The margin is the
smallest crossing delay if D + gN is Hurwitz (Routh), i.e. the loop is stable at τ = 0.

The functions whose names start with ``_`` use nothing but :mod:`math`: the
generated standalone Python modules embed them verbatim (:data:`GENERATED`), and the
C templates render the same steps; constants are rendered by value.
"""
from __future__ import annotations

import math

from . import search

EXPANSIONS = search.EXPANSIONS
"""Doublings of the gain level at most (the window of the last one bounds the search)."""
ITERATIONS = search.ITERATIONS
"""Refinement steps of one crossing (Illinois) or one root (bisection) at most."""
CELLS = 1 << 18
"""Evaluations of the characteristic function per search at most (then status LIMIT)."""
PHASE = 1.0
"""Largest turn of the phase arg z over one scan cell, in radians (below π/2)."""
RESOLUTION = 2.0**-44
"""Smallest scan cell relative to its frequency."""
ACCURACY = 1e-9
"""Stated relative accuracy of a crossing gain or delay (tested against the exact engine)."""

OK, LIMIT, UNSTABLE = 0, 1, 2
"""Statuses of a search: done; budget of :data:`CELLS` evaluations exhausted (or a
value overflowed); unstable at zero delay (delay margin only)."""

_EXPANSIONS, _ITERATIONS, _CELLS, _PHASE, _RESOLUTION = EXPANSIONS, ITERATIONS, CELLS, PHASE, RESOLUTION
_OK, _LIMIT, _UNSTABLE = OK, LIMIT, UNSTABLE


def _axis(c, w):
    """c(iω) and c′(iω) for the real coefficients c (ascending powers of λ):
    (re c, im c, re c′, im c′), by Horner's scheme in real arithmetic."""
    re = im = dre = dim = 0.0
    for k in range(len(c) - 1, -1, -1):
        dre, dim = re - dim * w, im + dre * w
        re, im = c[k] - im * w, re * w
    return re, im, dre, dim


def _slope(c, w):
    """Σ k |c_k| w^(k−1): a bound of |c′(iω)| for 0 <= ω <= w."""
    s = 0.0
    for k in range(len(c) - 1, 0, -1):
        s = s * w + k * abs(c[k])
    return s


def _degree(c):
    """The index of the last nonzero coefficient (−1 for the zero polynomial)."""
    m = len(c) - 1
    while m >= 0 and c[m] == 0.0:
        m -= 1
    return m


def _root_bound(r, m, reverse):
    """Kioustelidis' bound on the positive roots of r of degree m (r[m] > 0), or of
    its reversal x^m r(1/x) (r[0] > 0) when ``reverse``: 0 if no coefficient is
    negative (no positive root)."""
    lead = r[0] if reverse else r[m]
    bound = 0.0
    for i in range(m):
        c = r[m - i] if reverse else r[i]
        if c < 0.0:
            bound = max(bound, (-c / lead) ** (1.0 / (m - i)))
    return 2.0 * bound


def _window(p, q, level):
    """[ω_lo, ω_hi] holding every ω > 0 with |D(iω)| <= level |N(iω)|, from
    r(x) = p(x) − level² q(x); None if there is none."""
    g2 = level * level
    r = [p[i] - g2 * (q[i] if i < len(q) else 0.0) for i in range(len(p))]
    m = _degree(r)
    if m < 1 or r[m] <= 0.0:
        return None
    hi = _root_bound(r, m, False)
    if hi <= 0.0:
        return None
    lo = 0.0
    if r[0] > 0.0:
        y = _root_bound(r, m, True)
        if y <= 0.0:
            return None
        lo = 1.0 / y
    return math.sqrt(lo), math.sqrt(hi)


def _point(d, n, tau, w):
    """At ω = w: z = D conj(N) e^{iωτ} (re, im), |D|, |N| and the phase speed
    du/dω = τ + Re(D′/D) − Re(N′/N)."""
    dr, di, ddr, ddi = _axis(d, w)
    nr, ni, dnr, dni = _axis(n, w)
    ad2, an2 = dr * dr + di * di, nr * nr + ni * ni
    ar, ai = dr * nr + di * ni, di * nr - dr * ni
    c, s = math.cos(w * tau), math.sin(w * tau)
    speed = tau
    if ad2 > 0.0:
        speed += (ddr * dr + ddi * di) / ad2
    if an2 > 0.0:
        speed -= (dnr * nr + dni * ni) / an2
    return ar * c - ai * s, ar * s + ai * c, math.sqrt(ad2), math.sqrt(an2), speed


def _record(best, found, side, gain, w):
    """Note a crossing of |gain| on ``side`` (0: g < 0, 1: g > 0) at ω = w: into the
    list ``found`` (as (signed gain, ω)), else into ``best`` if it is nearer."""
    if found is not None:
        found.append((gain if side == 1 else -gain, w))
    elif gain < best[2 * side]:
        best[2 * side] = gain
        best[2 * side + 1] = w


def _refine(d, n, tau, a, fa, b, fb):
    """A root of sin u = Im z/|z| in [a, b] (fa, fb of opposite signs), Illinois method."""
    for _ in range(_ITERATIONS):
        c = b - fb * (b - a) / (fb - fa)
        if not (min(a, b) < c < max(a, b)):
            c = a + 0.5 * (b - a)
        zr, zi, ad, an, _ = _point(d, n, tau, c)
        fc = zi / (ad * an)
        if fc == 0.0:
            return c
        if (fc > 0.0) == (fb > 0.0):
            fa *= 0.5
        else:
            a, fa = b, fb
        b, fb = c, fc
        if abs(b - a) <= 4.0 * 2.0**-52 * abs(b):
            break
    return b


def _step(zr, zi, speed, hmin):
    """The next cell width: the phase turn PHASE at the local speed, or a little past
    the next multiple of π in the direction of motion if that is nearer."""
    if speed == 0.0:
        return math.inf
    u = math.atan2(zi, zr)
    if speed > 0.0:
        dist = math.pi * (math.floor(u / math.pi) + 1.0) - u
    else:
        dist = u - math.pi * (math.ceil(u / math.pi) - 1.0)
    turn = min(_PHASE, 1.25 * dist)
    return max(turn / abs(speed), hmin)


def _scan(d, n, tau, a, b, best, used, found):
    """Every crossing in [a, b] that can be nearer than ``best`` (|g-|, ω-, |g+|, ω+),
    or, with a list ``found``, every crossing with |g| below the entries of ``best``,
    by the cells of the module docstring. Returns the evaluations used so far, −1
    once more than CELLS."""
    w = a
    zr, zi, ad, an, speed = _point(d, n, tau, w)
    h = _step(zr, zi, speed, _RESOLUTION * max(w, _RESOLUTION * b))
    while w < b:
        used += 1
        if used > _CELLS:
            return -1
        hmin = _RESOLUTION * max(w, _RESOLUTION * b)
        x = min(w + h, b)
        h = x - w
        sd, sn = _slope(d, x), _slope(n, x)
        ld, ln = ad - h * sd, an - h * sn
        glb = max(ld, 0.0) / (an + h * sn)
        bound = tau + sd / ld + sn / ln if ld > 0.0 and ln > 0.0 else math.inf
        if bound * h > _PHASE:
            if h > hmin:
                h *= 0.5
                continue
            if ld <= 0.0 or ln <= 0.0:
                return -1
            _record(best, found, 0, glb, w)
            _record(best, found, 1, glb, w)
        elif glb < max(best[0], best[2]):
            side = 1 if zr < 0.0 else 0
            zr2, zi2, ad2, an2, speed2 = _point(d, n, tau, x)
            if zi2 == 0.0:
                _record(best, found, 1 if zr2 < 0.0 else 0, ad2 / an2, x)
            elif zi != 0.0 and (zi > 0.0) != (zi2 > 0.0):
                if glb < best[2 * side]:
                    c = _refine(d, n, tau, w, zi / (ad * an), x, zi2 / (ad2 * an2))
                    _, _, adc, anc, _ = _point(d, n, tau, c)
                    _record(best, found, side, adc / anc, c)
            elif zi != 0.0 and glb < best[2 * side]:
                u = math.atan2(zi, zr)
                turn = math.atan2(zi2, zr2) - u
                turn -= 2.0 * math.pi * math.floor((turn + math.pi) / (2.0 * math.pi))
                mid, half = u + 0.5 * turn, 0.5 * bound * h
                if math.ceil((mid - half) / math.pi) <= math.floor((mid + half) / math.pi):
                    if h > hmin:
                        h *= 0.5
                        continue
                    _record(best, found, side, glb, w)
            zr, zi, ad, an, speed = zr2, zi2, ad2, an2, speed2
            w = x
            h = _step(zr, zi, speed, hmin)
            continue
        w = x
        zr, zi, ad, an, speed = _point(d, n, tau, w)
        h = _step(zr, zi, speed, hmin)
    return used


def _scan_real(d, n, tau, a, b, best, used, found):
    """The real case: the crossings ω = kπ/τ in [a, b) with g = −(−1)^k D N̄/|N|²."""
    k0, k1 = max(1.0, math.ceil(a * tau / math.pi)), math.ceil(b * tau / math.pi) - 1.0
    if k1 - k0 + used > _CELLS:
        return -1
    k = k0
    while k <= k1:
        w = k * math.pi / tau
        dr, di, _, _ = _axis(d, w)
        nr, ni, _, _ = _axis(n, w)
        den = nr * nr + ni * ni
        if den > 0.0:
            g = (dr * nr + di * ni) / den
            g = g if k % 2.0 == 1.0 else -g
            if g != 0.0:
                _record(best, found, 1 if g > 0.0 else 0, abs(g), w)
        used += 1
        k += 1.0
    return used


def _first_level(d, n, tau):
    """A first gain level for the window: |D/N| at ω = π/τ (1 where that is not finite and positive)."""
    w = math.pi / tau if tau > 0.0 else 1.0
    dr, di, _, _ = _axis(d, w)
    nr, ni, _, _ = _axis(n, w)
    level = math.sqrt(dr * dr + di * di) / math.sqrt(nr * nr + ni * ni) if nr != 0.0 or ni != 0.0 else math.inf
    return level if 0.0 < level < math.inf else 1.0


def _nearest_gains(d, n, p, q, tau, real, sides):
    """(g-, ω-, g+, ω+, status): the largest negative and the smallest positive gain at
    which Q has a root on the imaginary axis at the delay tau >= 0 (the static
    crossing included, with ω = 0), ∓inf with ω = 0 where there is none within the
    last window (only at tau = 0: for tau > 0 both exist, and status LIMIT says that the
    search did not reach them, or that a cell could not be resolved at RESOLUTION).
    ``real``: D(iω) conj(N(iω)) is real for every ω (the real case). ``sides``: 1 for
    g- only, 2 for g+ only, 3 for both; a side not asked for is NaN."""
    best = [math.inf if sides & 1 else 0.0, 0.0, math.inf if sides & 2 else 0.0, 0.0]
    if n[0] != 0.0 and d[0] != 0.0:
        g0 = -d[0] / n[0]
        _record(best, None, 1 if g0 > 0.0 else 0, abs(g0), 0.0)
    level = _first_level(d, n, tau)
    lo = hi = -1.0
    used = 0
    for _ in range(_EXPANSIONS):
        window = _window(p, q, level)
        if window is not None:
            a, b = window
            if lo < 0.0:
                pieces = ((a, b),)
                lo, hi = a, b
            else:
                pieces = ((a, lo), (hi, b))
                lo, hi = min(lo, a), max(hi, b)
            for a_, b_ in pieces:
                if a_ < b_ and used >= 0:
                    if real:
                        used = _scan_real(d, n, tau, a_, b_, best, used, None)
                    else:
                        used = _scan(d, n, tau, a_, b_, best, used, None)
            if used < 0:
                return math.nan, math.nan, math.nan, math.nan, _LIMIT
        if best[0] <= level and best[2] <= level:
            break
        level = max(2.0 * level, best[0], best[2]) if best[0] < math.inf and best[2] < math.inf else 2.0 * level
        if not level < math.inf:
            return math.nan, math.nan, math.nan, math.nan, _LIMIT
    if tau > 0.0 and not (best[0] < math.inf and best[2] < math.inf):
        return math.nan, math.nan, math.nan, math.nan, _LIMIT
    if not sides & 1:
        best[0] = best[1] = math.nan
    if not sides & 2:
        best[2] = best[3] = math.nan
    return -best[0], best[1], best[2], best[3], _OK


def _derivative(c, m, level, x):
    """The level-th derivative at x of the polynomial c of degree m (ascending)."""
    s = 0.0
    for i in range(m, level - 1, -1):
        factor = 1.0
        for j in range(i - level + 1, i + 1):
            factor *= j
        s = s * x + factor * c[i]
    return s


def _bisect_monotone(c, m, level, a, fa, b):
    """The root of the level-th derivative of c on [a, b], where it is monotone and
    changes sign (value fa at a), to adjacent doubles."""
    for _ in range(_ITERATIONS):
        mid = a + 0.5 * (b - a)
        if not (a < mid < b):
            break
        fm = _derivative(c, m, level, mid)
        if fm == 0.0:
            return mid
        if (fm > 0.0) == (fa > 0.0):
            a, fa = mid, fm
        else:
            b = mid
    return a + 0.5 * (b - a)


def _positive_roots(r, roots):
    """The positive roots of the polynomial r (ascending coefficients), increasing,
    appended to ``roots``: each between consecutive roots of its derivative (where it
    is monotone), from the linear derivative up, in (0, Kioustelidis' bound]. Returns
    the number of roots."""
    m = _degree(r)
    if m < 1:
        return 0
    sign = 1.0 if r[m] > 0.0 else -1.0
    top = [sign * r[i] for i in range(m + 1)]
    hi = _root_bound(top, m, False)
    if hi <= 0.0:
        return 0
    previous = []
    for level in range(m - 1, -1, -1):
        found = []
        for i in range(len(previous) + 1):
            a = previous[i - 1] if i > 0 else 0.0
            b = previous[i] if i < len(previous) else hi
            fa, fb = _derivative(top, m, level, a), _derivative(top, m, level, b)
            if fa == 0.0 and a > 0.0:
                found.append(a)
            elif fa != 0.0 and fb != 0.0 and (fa > 0.0) != (fb > 0.0):
                found.append(_bisect_monotone(top, m, level, a, fa, b))
        previous = found
    roots.extend(previous)
    return len(previous)


def _hurwitz(c):
    """Whether every root of the polynomial c (ascending coefficients) has Re < 0: the
    first column of Routh's array nonzero and of one sign (a zero pivot counts as not)."""
    m = _degree(c)
    if m < 0:
        return False
    row0 = [c[m - 2 * i] for i in range(m // 2 + 1)]
    row1 = [c[m - 1 - 2 * i] for i in range((m + 1) // 2)] or [0.0]
    sign = c[m] > 0.0
    for _ in range(m):
        if row1[0] == 0.0 or (row1[0] > 0.0) != sign:
            return False
        nxt = [row0[i + 1] - row0[0] * (row1[i + 1] if i + 1 < len(row1) else 0.0) / row1[0]
               for i in range(len(row0) - 1)] or [0.0]
        row0, row1 = row1, nxt
    return True


def _crossing_frequency(d, n, g, x):
    """At x = ω² (a root of p − g² q): ω and the smallest delay θ/ω >= 0 of the crossing."""
    w = math.sqrt(x)
    dr, di, _, _ = _axis(d, w)
    nr, ni, _, _ = _axis(n, w)
    # e^{-iωτ} = −D conj(N)/(g |N|²); θ = −arg of it, in [0, 2π).
    theta = -math.atan2(-(di * nr - dr * ni) / g, -(dr * nr + di * ni) / g)
    if theta < 0.0:
        theta += 2.0 * math.pi
    return w, abs(theta) / w


def _delay_margin(d, n, p, q, g):
    """(τ_m, ω_m, status): the loop is stable for 0 <= τ < τ_m at the gain g, where a
    root crosses at iω_m; (inf, 0) if no root ever reaches the axis; status UNSTABLE
    (NaN, NaN) if D + g N is not Hurwitz (unstable or marginal at τ = 0)."""
    c = [d[i] + g * (n[i] if i < len(n) else 0.0) for i in range(len(d))]
    if not _hurwitz(c):
        return math.nan, math.nan, _UNSTABLE
    r = [p[i] - g * g * (q[i] if i < len(q) else 0.0) for i in range(len(p))]
    roots = []
    _positive_roots(r, roots)
    margin, omega = math.inf, 0.0
    for x in roots:
        w, tau0 = _crossing_frequency(d, n, g, x)
        if tau0 < margin:
            margin, omega = tau0, w
    return margin, omega, _OK


GENERATED = ("_EXPANSIONS", "_ITERATIONS", "_CELLS", "_PHASE", "_RESOLUTION", "_OK", "_LIMIT", "_UNSTABLE",
             "_axis", "_slope", "_degree", "_root_bound", "_window", "_point", "_record", "_refine",
             "_step", "_scan", "_scan_real", "_first_level", "_nearest_gains", "_derivative", "_bisect_monotone",
             "_positive_roots", "_hurwitz", "_crossing_frequency", "_delay_margin")
"""The constants and helpers a generated standalone Python module embeds (by value, by source)."""


# ---------------------------------------------------------------- run-time interface

def _floats(c) -> list[float]:
    return [float(v) for v in c]


def nearest_gains(d, n, p, q, tau: float, real: bool = False) -> tuple[float, float, float, float]:
    """(g-, ω-, g+, ω+): the nearest crossing gains on both sides of g = 0 at the delay
    ``tau`` (see the module docstring). ValueError if the search runs out of budget."""
    g_minus, w_minus, g_plus, w_plus, status = _nearest_gains(_floats(d), _floats(n), _floats(p), _floats(q),
                                                              float(tau), real, 3)
    if status != OK:
        raise ValueError(f"crossing search at tau = {tau!r}: not resolved within {CELLS} evaluations")
    return g_minus, w_minus, g_plus, w_plus


def crossing_gains(d, n, p, q, tau: float, level: float, real: bool = False) -> list[tuple[float, float]]:
    """Every crossing (g, ω) with |g| <= ``level`` at the delay ``tau`` (the static
    crossing with ω = 0), sorted by g. ValueError if the search runs out of budget."""
    d, n, p, q = _floats(d), _floats(n), _floats(p), _floats(q)
    found = []
    if n[0] != 0.0 and d[0] != 0.0 and abs(d[0] / n[0]) <= level:
        found.append((-d[0] / n[0], 0.0))
    window = _window(p, q, level)
    if window is not None:
        best = [level, math.nan, level, math.nan]
        scan = _scan_real if real else _scan
        if scan(d, n, float(tau), window[0], window[1], best, 0, found) < 0:
            raise ValueError(f"crossing search at tau = {tau!r}: not resolved within {CELLS} evaluations")
    return sorted((g, w) for g, w in found if 0.0 < abs(g) <= level)


def crossing_frequencies(d, n, p, q, gain: float) -> list[tuple[float, float, int]]:
    """At the gain ``gain`` ≠ 0: (ω, τ0, direction) for every crossing frequency ω > 0,
    τ0 ∈ [0, 2π/ω) its smallest delay (the others are τ0 + 2πk/ω), direction +1 where a
    root moves into the right half-plane as τ grows, −1 out of it, 0 at a tangency."""
    d, n, p, q = _floats(d), _floats(n), _floats(p), _floats(q)
    g = float(gain)
    r = [p[i] - g * g * (q[i] if i < len(q) else 0.0) for i in range(len(p))]
    roots = []
    _positive_roots(r, roots)
    result = []
    for x in roots:
        w, tau0 = _crossing_frequency(d, n, g, x)
        s = _derivative(r, _degree(r), 1, x)
        result.append((w, tau0, (s > 0) - (s < 0)))
    return result


def hurwitz(c) -> bool:
    """Whether the polynomial with ascending coefficients ``c`` is Hurwitz (Routh)."""
    return _hurwitz(_floats(c))
