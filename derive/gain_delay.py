"""Exact crossings of a gain–delay quasi-polynomial on the imaginary axis: the
nearest crossing gains at a given delay, every crossing gain up to a level, and the
crossing delays (delay margin) at a given gain. Knows no model.

Q(λ) = D(λ) + e^{−λτ} (R(λ) + g N(λ)), D, R and N real polynomials with deg R, deg N < deg D
(retarded; R = 0 is the form D + g e^{−λτ} N), has a root λ = iω (ω > 0) iff
z(ω) = W(iω) conj(N(iω)), W = D e^{iωτ} + R, is real; then g = −z/|N(iω)|², so
|g| = |W(iω)|/|N(iω)|, g > 0 where Re z < 0 and g < 0 where Re z > 0 (the D-subdivision
curves of :mod:`derive.symbolic.dsubdivision`). A real root λ = 0 needs g = −(D(0) + R(0))/N(0)
at every delay (the static crossing). Where D and R share the factor λ^m (e.g. a free
translation, D(0) = R(0) = 0), the searches take D̃ = D/λ^m, R̃ = R/λ^m: then
z = (iω)^m W̃ conj(N), W̃ = D̃ e^{iωτ} + R̃, whose phase is that of i^m W̃ conj(N), and
|g| = ω^m |W̃|/|N|; g = 0 is then a static crossing (the reference itself, not reported).

**The gain window** (derived, not guessed). With x = ω², p(x) = |D(iω)|²,
ρ(x) = |R(iω)|² and q(x) = |N(iω)|² (coefficients derived symbolically), a crossing with
|g| ≤ G has |D| = |R + gN| ≤ |R| + G|N|, so it needs r(x) ≤ 0 with r = p − G² q if R = 0 and
r = p − 2ρ − 2G² q otherwise ((a + b)² ≤ 2a² + 2b²); deg ρ, deg q < deg p and the leading
coefficient of p is positive, so r has p's leading coefficient and every such x lies below
Kioustelidis' bound on the positive roots of r,
2 max_{r_i < 0} (−r_i/r_n)^{1/(n−i)}, and, when r(0) > 0, above the reciprocal of the
same bound for the reversed polynomial (:func:`_window`, the enumeration's window). The search for
the nearest gains scans the level set {x : r(x) ≤ 0} itself, not its hull: the intervals between
the positive roots of r (isolated as for the delay margin, the last step on |D| − G|N| or
|D| − √2 hypot(|R|, G|N|) from D, R, N themselves; an edge whose rounding could move it by
:data:`LEVEL_MARGIN`, or a root that cannot be isolated, takes the window's hull instead), each new
level scanning only what its set adds to the last. The
level G starts at |D/N|(π/τ) and is lowered (×¼) while its set would hold more than
:data:`LEVEL_CELLS` cells of the delay's turn (τ times the width over PHASE), then raised by
G ← G (1 + s) up to the nearest crossing found, s cut to a quarter (down to :data:`LEVEL_STEP`)
while a raise would add more than LEVEL_CELLS such cells and grown ×4 (up to :data:`LEVEL_GROWTH`)
after one that scanned no more than LEVEL_CELLS: long delays and sharp resonances, where |D/N| is
near its minimum on a narrow set, scan that set and not the window around it. The search ends once
the nearest crossing of each sign lies below G/(1 + LEVEL_MARGIN) (:data:`EXPANSIONS` levels at
most, else status LIMIT): every crossing with a smaller gain is inside the scanned set, so no
branch τ_k(ω) = (θ(ω) + 2πk)/ω is missed and lobes are handled.

**The scan** (general case). On a cell [a, b] of width h the phase u = arg z turns at most
S h, S = τ (1 + U_R/L_W) + (D̂′(b) + R̂′(b))/L_W + N̂′(b)/L_N, where D̂′(ω) = Σ k |d_k| ω^{k−1}
bounds |D′(iω)| on [0, b] (likewise R, N), U_R = |R(ia)| + h R̂′(b) bounds |R|, and
L_W = |W(ia)| − h (D̂′(b) + R̂′(b) + τ U_D) > 0 bounds |W| from below (the τ term only where
R ≠ 0: with R = 0, |W| = |D|), L_N likewise |N|: from dW/dω = i((D′ + τD) e^{iωτ} + R′) and
τ D e^{iωτ}/W = τ (1 − R/W). With R = 0 this is S = τ + D̂′/L_D + N̂′/L_N.
Cells are chosen with S (b − a) ≤ :data:`PHASE`: a sign change of Im z brackets a
crossing (refined by the Illinois method); without one, a crossing can hide in the
cell only if u can reach a multiple of π within its range [ū − S h/2, ū + S h/2] (ū
the mid-cell phase), and then the cell is halved, down to :data:`RESOLUTION` times
the frequency, where its lower bound ω^m L_W/U_N of |g| is a doubt: the search refuses (status
LIMIT) unless the nearest crossing lies below it (an enumeration lists it as a crossing,
conservative: a gain never above the true one); a cell on which |W| cannot be bounded from
below at that or |N| at that resolution, or a scan whose first cell turns the phase τ ω
by more than PHASE at that resolution, ends the search with status LIMIT. Cells whose lower bound of |g|
cannot beat the best crossing of either sign are skipped before any phase bound, the next cell
twice as wide (so a zero of N on the axis, whose gains are large, is passed once a crossing is
known). Where
D(iω) conj(N(iω)) is real for every ω (the real case, e.g. an undamped structure), the
crossings are exactly ω = kπ/τ,
g = −(−1)^k D N̄/|N|², enumerated over the window.

**The delay margin**. At a gain g the crossing frequencies are the positive roots x
of p(x) − g² q(x) (isolated between the roots of the derivatives, each found by
bisection to adjacent doubles), each with the delays τ_k = (θ + 2πk)/ω, θ ∈ [0, 2π)
the phase of e^{−iωτ} = −D/(gN); a root moves right as τ grows there iff the
derivative of p − g² q at x is positive (Cooke & van den Driessche). The margin is the
smallest crossing delay if D + gN is Hurwitz (Routh), i.e. the loop is stable at τ = 0.

**Stability next to g = 0** (affine forms, where no certificate gives it). The number of
roots of D̃ + e^{−λτ} R̃ in the right half-plane at the delay τ is the number at τ = 0
(Routh's array on D̃ + R̃, counting sign changes; undecided on a zero pivot) plus 2 for
every crossing delay τ0 + 2πk/ω < τ of a destabilizing frequency and −2 of a stabilizing
one (the positive roots x = ω² of |D̃|² − |R̃|², the same isolation and direction rule as the
delay margin; retarded, so no root comes from infinity). With m = 1 the root at λ = 0 of
g = 0 moves to λ ≈ −g N(0)/(D̃(0) + R̃(0)), into the left half-plane for g → 0+ iff
N(0)/(D̃(0) + R̃(0)) > 0. The loop is stable for g → 0+ iff that total is 0; undecided where
τ is within rounding of a crossing delay, at a tangency, or for m > 1.

The functions whose names start with ``_`` use nothing but :mod:`math`: the
generated standalone Python modules embed them verbatim (:data:`GENERATED`), and the
C templates render the same steps; constants are rendered by value.
"""
from __future__ import annotations

import math

from . import search

EXPANSIONS = search.EXPANSIONS
"""Doublings of the gain level at most (the window of the last one bounds the search)."""
RETRIES = 16
"""Smaller raises of one gain level tried at most (each a quarter of the last) before the smallest is taken."""
LEVEL_CELLS = 1 << 12
"""Cells one raise of the gain level may add, predicted as τ times the new width over PHASE (the turn of
e^{iωτ}): a raise that would add more is cut to a quarter, down to :data:`LEVEL_STEP`."""
LEVEL_STEP = 2.0**-20
"""The smallest relative raise of the gain level."""
LEVEL_GROWTH = 64.0
"""The largest relative raise of the gain level (×65); a raise grows ×4 after one that scanned at most
:data:`LEVEL_CELLS` cells."""
LEVEL_MARGIN = 2.0**-20
"""Relative margin of the level sets: the search ends once the nearest crossings lie below the level over
1 + LEVEL_MARGIN, and an edge of a level set whose rounding could move it by that much is refused."""
ITERATIONS = search.ITERATIONS
"""Refinement steps of one crossing (Illinois) or one root (bisection) at most."""
CELLS = 1 << 18
"""Evaluations of the characteristic function per search at most (then status LIMIT)."""
PHASE = 1.0
"""Largest turn of the phase arg z over one scan cell, in radians (below π/2)."""
RESOLUTION = 2.0**-48
"""Smallest scan cell relative to its frequency: 16 machine epsilons (the compensated evaluation of D, R and N,
:func:`_axis`, resolves the phase on that scale; a resonance 1e-10 wide turns it by π over about 1e5 of them)."""
ACCURACY = 1e-9
"""Stated relative accuracy of a crossing gain or delay (tested against 50-digit references)."""
ACCURACY_FLOAT = 1e-4
"""Relative accuracy of the float build of the generated C against the truth at unrounded inputs
(its search computes in double with the checks of ACCURACY; the float result is the double one at
the float-rounded inputs rounded once to float, within two float ulps: tests/test_crossings_float.py)."""
BISECTIONS = 2 * ITERATIONS
"""Bisection steps of one root at most: geometric while the bracket spans more than a factor 2
(about 11 over the whole double range), then arithmetic to adjacent doubles (53)."""
PI_LOW = 1.2246467991473532e-16
"""π − fl(π): π = math.pi + PI_LOW to about 1e-32 (:func:`_multiple`)."""
TINY = 2.2250738585072014e-308
"""The smallest positive normal double: the left end of a bracket that starts at 0."""
SPLIT = 134217729.0
"""Veltkamp's splitting constant 2^27 + 1 of double (:func:`_two_product`)."""
SPLIT_LIMIT = 2.0**995
"""The largest factor (and product) :func:`_two_product` splits: SPLIT times it stays finite."""
POLISH = 2
"""Newton steps of the final polish of a crossing delay on its crossing pair (:func:`_polish_delay`)."""
POLISH_BELOW = 1.0
"""The phase θ = ωτ0 below which a crossing delay is polished: there |D + g N| = |g N| |1 − e^{−iθ}| < |g N|
cancels and |D| − |g||N| loses digits that the crossing pair in C = D + g N keeps; above it the polish's
residual, rounded to ε |g N|, is no better than the phase of C/(g N)."""
CONDITION = 4.0
"""The checked accurate domain: a result whose error bound CONDITION ε K exceeds
:data:`ACCURACY` is refused (status LIMIT), K its relative condition in units of the machine
epsilon ε (:func:`_crossing_gain`, :func:`_crossing_delay`): the rounding of the
coefficients, of Horner's scheme and of ωτ (a few ε each) amplified by the cancellation
Σ|c_k| ω^k / |c(iω)| of D, R, N (large at a sharp resonance of D, where Im D cancels) and by the
motion of the result with the crossing frequency. For a crossing gain the values of D, R, N are
compensated (:func:`_axis`) and the coefficients' rounding enters through its structured effect
(:func:`_structured`: it moves a resonance rather than deepening it), so K stays of the order 1e2
next to resonances 1e-9 wide."""

OK, LIMIT, UNSTABLE = 0, 1, 2
"""Statuses of a search: done; refused (budget of :data:`CELLS` evaluations exhausted, a
value overflowed, or the result is ill-conditioned beyond :data:`CONDITION`); unstable at
zero delay (delay margin only)."""

_EXPANSIONS, _ITERATIONS, _CELLS, _PHASE, _RESOLUTION = EXPANSIONS, ITERATIONS, CELLS, PHASE, RESOLUTION
_RETRIES, _LEVEL_CELLS, _LEVEL_STEP, _LEVEL_GROWTH, _LEVEL_MARGIN = RETRIES, LEVEL_CELLS, LEVEL_STEP, LEVEL_GROWTH, \
    LEVEL_MARGIN
_BISECTIONS, _TINY, _CONDITION, _ACCURACY, _EPSILON = BISECTIONS, TINY, CONDITION, ACCURACY, 2.0**-52
_SPLIT, _SPLIT_LIMIT = SPLIT, SPLIT_LIMIT
_POLISH, _POLISH_BELOW, _PI, _PI_LOW = POLISH, POLISH_BELOW, math.pi, PI_LOW
_OK, _LIMIT, _UNSTABLE = OK, LIMIT, UNSTABLE


def _two_sum(a, b):
    """(s, e) with s = fl(a + b) and a + b = s + e exactly (Knuth's TwoSum)."""
    s = a + b
    t = s - a
    return s, (a - (s - t)) + (b - t)


def _two_product(a, b):
    """(p, e) with p = fl(a b) and a b = p + e exactly (Dekker's TwoProduct by Veltkamp's splitting, no
    fused multiply-add); e = 0 where a factor or the product is beyond :data:`SPLIT_LIMIT` (the splitting
    would overflow) and exact only up to the underflow of e."""
    p = a * b
    if not (abs(a) < _SPLIT_LIMIT and abs(b) < _SPLIT_LIMIT and abs(p) < _SPLIT_LIMIT):
        return p, 0.0
    t = _SPLIT * a
    ah = t - (t - a)
    al = a - ah
    t = _SPLIT * b
    bh = t - (t - b)
    bl = b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _axis(c, w):
    """c(iω) and c′(iω) for the real coefficients c (ascending powers of λ):
    (re c, im c, re c′, im c′), by Horner's scheme in real arithmetic; c(iω) compensated (the
    rounding of every product and sum kept by :func:`_two_product`, :func:`_two_sum` and carried
    along, Graillat's compensated Horner): its error is about ε |c(iω)| + (2 len c)² ε² Σ|c_k| ω^k
    instead of len c · ε Σ|c_k| ω^k, so Im D, which cancels at a resonance of D, keeps its digits.
    The two error-free steps are written out here (the same operations in the same order, w split
    once, |x| < SPLIT_LIMIT as −SPLIT_LIMIT < x < SPLIT_LIMIT): this is the innermost loop of every scan."""
    re = im = rel = iml = dre = dim = 0.0
    top = _SPLIT_LIMIT
    split = -top < w < top
    if split:
        t = _SPLIT * w
        wh = t - (t - w)
        wl = w - wh
    for k in range(len(c) - 1, -1, -1):
        dre, dim = re - dim * w, im + dre * w
        ph, qh = im * w, re * w
        pl = ql = 0.0
        if split and -top < im < top and -top < ph < top:
            t = _SPLIT * im
            ah = t - (t - im)
            al = im - ah
            pl = ((ah * wh - ph) + ah * wl + al * wh) + al * wl
        if split and -top < re < top and -top < qh < top:
            t = _SPLIT * re
            ah = t - (t - re)
            al = re - ah
            ql = ((ah * wh - qh) + ah * wl + al * wh) + al * wl
        a, b = c[k], -ph
        sh = a + b
        t = sh - a
        sl = (a - (sh - t)) + (b - t)
        re, rel, im, iml = sh, sl - (pl + iml * w), qh, ql + rel * w
    return re + rel, im + iml, dre, dim


def _axis_sum(d, n, g, w):
    """:func:`_axis` of C = D + g N with its coefficients exact to ε² (g n_k by :func:`_two_product`, the sum
    by :func:`_two_sum`, the parts' value added): next to a root of C on the axis, C(iω) keeps the digits
    that D(iω) + g N(iω) or rounded coefficients d_k + g n_k lose. Returns (coefficients, re, im, re′, im′)."""
    hi, lo = [], []
    for k in range(len(d)):
        p, pe = _two_product(g, n[k]) if k < len(n) else (0.0, 0.0)
        h, he = _two_sum(d[k], p)
        hi.append(h)
        lo.append(he + pe)
    re, im, dre, dim = _axis(hi, w)
    lre, lim, _, _ = _axis(lo, w)
    return hi, re + lre, im + lim, dre, dim



def _dd_normal(s, e):
    """The pair (h, l) with h = fl(s + e) and s + e = h + l (for |e| ≲ ulp(s): Dekker's FastTwoSum)."""
    h = s + e
    return h, e - (h - s)


def _dd_add(a, b):
    """a + b of double-double pairs (hi, lo), to about 4 ε² relative where no sum cancels."""
    s, e = _two_sum(a[0], b[0])
    return _dd_normal(s, e + (a[1] + b[1]))


def _dd_sub(a, b):
    """a − b of double-double pairs."""
    return _dd_add(a, (-b[0], -b[1]))


def _dd_mul(a, b):
    """a b of double-double pairs, to about 4 ε² relative."""
    p, e = _two_product(a[0], b[0])
    return _dd_normal(p, e + (a[0] * b[1] + a[1] * b[0]))


def _dd_div(a, b):
    """a / b of double-double pairs, to about 8 ε² relative (one correction of the quotient by its exact
    remainder); NaN where b = 0."""
    if b[0] == 0.0:
        return math.nan, math.nan
    q = a[0] / b[0]
    p, e = _two_product(q, b[0])
    return _dd_normal(q, (((a[0] - p) - e) + (a[1] - q * b[1])) / b[0])


def _dd_sqrt(a):
    """√a of a double-double pair a >= 0, to about 8 ε² relative (one Newton correction by the exact
    remainder); NaN for a < 0."""
    if not a[0] > 0.0:
        return (0.0, 0.0) if a[0] == 0.0 else (math.nan, math.nan)
    s = math.sqrt(a[0])
    p, e = _two_product(s, s)
    return _dd_normal(s, (((a[0] - p) - e) + a[1]) / (2.0 * s))


def _dd_low(a, h):
    """The low part l of a double-double value a relative to a double h close to it (a = h + l to ε²): the
    coefficient h the search computed in double, and l its rounding."""
    return (a[0] - h) + a[1]




def _dd_or(a, fallback):
    """The double-double value a rounded to double (its high part), ``fallback`` where that is not finite."""
    return a[0] if abs(a[0]) < math.inf else fallback

def _pair_gain(d, r, n, m, tau, lows, w):
    """(|g|, δ) of the crossing of D + e^{−λτ}(R + g N) next to ω = w from the pair coefficients d + dl,
    r + rl, n + nl (``lows`` = (dl, rl, nl, τl), τ + τl the delay to ε²): D, R, N at iω compensated
    (:func:`_axis` of the high and of the low parts), ωτ as an exact pair plus ω τl (:func:`_turn`), the crossing
    ω + δ of the linear model of z = (iω)^m W̃ conj N as in :func:`_crossing_gain`, and |g| = ω^m |W̃|/|N| there;
    (inf, inf) where W̃ or N vanish."""
    dl, rl, nl, taul = lows
    dr, di, ddr, ddi = _axis(d, w)
    rr, ri, drr, dri = _axis(r, w)
    nr, ni, dnr, dni = _axis(n, w)
    er, ei, _, _ = _axis(dl, w)
    dr, di = dr + er, di + ei
    er, ei, _, _ = _axis(rl, w)
    rr, ri = rr + er, ri + ei
    er, ei, _, _ = _axis(nl, w)
    nr, ni = nr + er, ni + ei
    ph, pl = _two_product(w, tau)
    pl += w * taul
    c, s = math.cos(ph), math.sin(ph)
    c, s = c - pl * s, s + pl * c
    wr, wi = dr * c - di * s + rr, dr * s + di * c + ri
    vr, vi = ddr + tau * dr, ddi + tau * di
    dwr, dwi = vr * c - vi * s + drr, vr * s + vi * c + dri
    zi = wi * nr - wr * ni
    z1r = dwr * nr + dwi * ni - (wr * dnr + wi * dni)
    z1i = dwi * nr - dwr * ni - (wi * dnr - wr * dni)
    z1r, z1i = -z1i, z1r
    zr = wr * nr + wi * ni
    for _ in range(m % 4):
        zr, zi = -zi, zr
        z1r, z1i = -z1i, z1r
    delta = -zi / z1i if z1i != 0.0 else math.inf
    xr, xi, yr, yi = wr - delta * dwi, wi + delta * dwr, nr - delta * dni, ni + delta * dnr
    an = math.sqrt(yr * yr + yi * yi)
    if not (an > 0.0 and abs(delta) <= 0.5 * w):
        return math.inf, math.inf
    return _power(w, m) * (1.0 + m * delta / w) * math.sqrt(xr * xr + xi * xi) / an, delta


def _polish_gain(factor, lows, tau, g, w):
    """(|g|, ω) of the crossing found at (g, ω = w) polished on the pair coefficients (:func:`_pair_gain`): two
    steps, the second from ω + δ rounded; (inf, w) where a step fails or the polish moves |g| by more than
    :data:`ACCURACY` (another crossing, or coefficients beyond the pairs' range)."""
    d, r, n, m = factor[:4]
    gain, delta = _pair_gain(d, r, n, m, tau, lows, w)
    if not abs(delta) < math.inf:
        return math.inf, w
    w1 = w + delta
    gain, delta = _pair_gain(d, r, n, m, tau, lows, w1)
    if not (abs(gain - abs(g)) <= _ACCURACY * abs(g)):
        return math.inf, w
    return gain, w1 + delta


def _polish_factors(factors, lows, tau, found):
    """The result ``found`` = (g-, ω-, g+, ω+, status) of :func:`_nearest_factors` with each side's crossing
    polished on the coefficients of D, R, N and the delay exact to ε² (``lows``, per factor (dl, rl, nl, τl)):
    the search's coefficients are rounded to double, which at a sharp resonance of D (Im D cancels) moves a
    crossing gain by up to 100 ulps; the polish of the factor that moves it least is taken, the search's
    crossing where none succeeds (:func:`_polish_gain`) or a low part is not finite."""
    out = list(found)
    if out[4] != _OK or not all(_finite(c) for low in lows for c in low[:3]) or not all(
            abs(low[3]) < math.inf for low in lows):
        return found
    for k in (0, 2):
        g, w = out[k], out[k + 1]
        if not (0.0 < abs(g) < math.inf and 0.0 < w < math.inf):
            continue
        best = (math.inf, w)
        for factor, low in zip(factors, lows):
            polished = _polish_gain(factor, low, tau, g, w)
            if abs(polished[0] - abs(g)) < abs(best[0] - abs(g)):
                best = polished
        if best[0] < math.inf:
            out[k], out[k + 1] = math.copysign(best[0], g), best[1]
    return tuple(out)

def _rounding(c, w, size):
    """The error of :func:`_axis`'s value of c(iω), |c(iω)| = ``size``, in units of ε: 2 |c(iω)| +
    4 (len c)² ε Σ|c_k| ω^k (the compensated scheme's bound, doubled for the complex steps)."""
    return 2.0 * size + 4.0 * len(c) * len(c) * _EPSILON * _magnitude(c, w)


def _slope_terms(c):
    """k |c_k| for k = len c − 1 down to 1: the coefficients of :func:`_slope`'s Horner scheme."""
    return [k * abs(c[k]) for k in range(len(c) - 1, 0, -1)]


def _slope(terms, w):
    """Σ k |c_k| w^(k−1) (``terms`` from :func:`_slope_terms`): a bound of |c′(iω)| for 0 <= ω <= w."""
    s = 0.0
    for t in terms:
        s = s * w + t
    return s


def _magnitude(c, w):
    """Σ |c_k| w^k: the scale against which Horner's scheme at ω = w (and the rounding of the
    coefficients) errs by a few machine epsilons."""
    s = 0.0
    for k in range(len(c) - 1, -1, -1):
        s = s * w + abs(c[k])
    return s


def _power(w, m):
    """w^m for an integer m >= 0 by m products in order (``w**m`` is libm's pow, not an IEEE basic
    operation, and rounds differently): the same steps as the C's."""
    v = 1.0
    for _ in range(m):
        v *= w
    return v


def _hypot(x, y):
    """√(x² + y²) as a √(1 + (b/a)²), a >= b the magnitudes of x and y (no overflow or underflow of the
    squares): inf where either is infinite, NaN where either is NaN (otherwise), 0 for two zeros. IEEE basic
    operations in the order of the C's (``math.hypot`` and libm's ``hypot`` round differently from each
    other)."""
    a, b = abs(x), abs(y)
    if a >= math.inf or b >= math.inf:
        return math.inf
    if b > a:
        a, b = b, a
    if not a > 0.0:
        return a + b
    t = b / a
    return a * math.sqrt(1.0 + t * t)


def _finite(c):
    """Whether every coefficient of c is finite (an overflowed input is refused, not searched)."""
    for v in c:
        if not math.isfinite(v):
            return False
    return True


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


def _level_poly(p, q, rho, level):
    """r(x) = p(x) − level² q(x) (R = 0) or p(x) − 2 ρ(x) − 2 level² q(x) (affine): every ω > 0 with
    |D(iω)| <= |R(iω)| + level |N(iω)| has r(ω²) <= 0 (the module docstring)."""
    affine = _degree(rho) >= 0
    g2 = 2.0 * level * level if affine else level * level
    return [p[i] - g2 * (q[i] if i < len(q) else 0.0) - (2.0 * rho[i] if affine and i < len(rho) else 0.0)
            for i in range(len(p))]


def _window(p, q, level, rho=(0.0,)):
    """[ω_lo, ω_hi] holding every ω > 0 with |D(iω)| <= |R(iω)| + level |N(iω)|, from Kioustelidis'
    bounds on the positive roots of :func:`_level_poly`; None if there is none."""
    r = _level_poly(p, q, rho, level)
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


def _point(d, r, n, m, tau, w):
    """At ω = w: the phase carrier i^m W̃ conj(N) (re, im), |W̃|, |N|, the phase speed
    du/dω = Re(W̃′/W̃) − Re(N′/N) with W̃′ = (D̃′ + τ D̃) e^{iωτ} + R̃′, and |D̃|, |R̃|."""
    dr, di, ddr, ddi = _axis(d, w)
    rr, ri, drr, dri = _axis(r, w)
    nr, ni, dnr, dni = _axis(n, w)
    c, s = math.cos(w * tau), math.sin(w * tau)
    wr, wi = dr * c - di * s + rr, dr * s + di * c + ri
    vr, vi = ddr + tau * dr, ddi + tau * di
    dwr, dwi = vr * c - vi * s + drr, vr * s + vi * c + dri
    aw2, an2 = wr * wr + wi * wi, nr * nr + ni * ni
    zr, zi = wr * nr + wi * ni, wi * nr - wr * ni
    for _ in range(m % 4):
        zr, zi = -zi, zr
    speed = 0.0
    if aw2 > 0.0:
        speed = (dwr * wr + dwi * wi) / aw2
    if an2 > 0.0:
        speed -= (dnr * nr + dni * ni) / an2
    return zr, zi, math.sqrt(aw2), math.sqrt(an2), speed, math.sqrt(dr * dr + di * di), math.sqrt(rr * rr + ri * ri)


def _record(best, found, side, gain, w):
    """Note a crossing of |gain| on ``side`` (0: g < 0, 1: g > 0) at ω = w: into the
    list ``found`` (as (signed gain, ω)), else into ``best`` if it is nearer."""
    if found is not None:
        found.append((gain if side == 1 else -gain, w))
    elif gain < best[2 * side]:
        best[2 * side] = gain
        best[2 * side + 1] = w


def _unresolved(best, found, side, glb, w):
    """A cell not resolved at RESOLUTION, where a crossing of |g| >= glb may hide: listed as
    a crossing of ``glb`` (``found``: conservative enumeration), else the doubt of its side
    (best[4 + side]): the search refuses if it is not above the nearest crossing."""
    if found is not None:
        _record(best, found, side, glb, w)
    elif glb < best[4 + side]:
        best[4 + side] = glb


def _log_slopes(c, w):
    """d log|c(iω)|/dω, d arg c(iω)/dω and the cancellation ratio Σ|c_k| ω^k / |c(iω)| at ω = w
    (inf where c(iω) = 0): from d c(iω)/dω = i c′(iω)."""
    re, im, dre, dim = _axis(c, w)
    a2 = re * re + im * im
    if not a2 > 0.0:
        return 0.0, 0.0, math.inf
    return (dre * im - dim * re) / a2, (dre * re + dim * im) / a2, _magnitude(c, w) / math.sqrt(a2)


def _structured(c, w, tr, ti, rho):
    """Σ_k |c_k| ω^k |Re(i^k t) − ρ Im(i^k t)|, t = tr + i ti: the first-order move of a crossing
    gain (relative, in units of ε) under relative perturbations of ε of each coefficient c_k of
    a polynomial whose value enters z as c(iω) t, the crossing frequency moving with the phase
    (ρ = d log g/dω over du/dω). Near a resonance of D the terms of D(iω) are large against D(iω),
    but a perturbation of a coefficient moves the resonance rather than deepening it: these
    sums stay small where the cancellation ratio Σ|c_k| ω^k/|c(iω)| is large."""
    total, power = 0.0, 1.0
    for k in range(len(c)):
        turn = k % 4
        a, b = (tr, ti) if turn == 0 else (-ti, tr) if turn == 1 else (-tr, -ti) if turn == 2 else (ti, -tr)
        total += abs(c[k]) * power * abs(a - rho * b)
        power *= w
    return total


def _turn(w, tau):
    """(cos ωτ, sin ωτ) with ωτ taken exactly as the pair of :func:`_two_product` (ph + pl): the cosine and sine
    of ph corrected to first order in pl, so that the phase of e^{iωτ} errs by about ε and not by ε ωτ (the
    rounding of the product, 3e-14 rad at ωτ = 1e3, which moves a crossing gain next to a resonance by as much
    relative); beyond SPLIT_LIMIT the rounded product's."""
    ph, pl = _two_product(w, tau)
    c, s = math.cos(ph), math.sin(ph)
    return c - pl * s, s + pl * c


def _crossing_gain(d, r, n, m, tau, w):
    """(|g|, K) of the crossing refined to ω = w: |g| = ω^m |W̃|/|N| at the
    crossing itself, a fraction δ of an ulp from w (solved on the linear model of W̃ and N there: at a sharp
    resonance the phase turns by up to 1e-4 over one ulp and g with it), and its relative condition K in
    units of the machine epsilon: the rounding of the coefficients of D̃, R̃, N (:func:`_structured`) and of
    τ (a scaled input; the product ωτ itself is exact, :func:`_turn`), the compensated evaluation's error
    (:func:`_rounding`) through magnitude and phase (1 + |ρ|, ρ = d log g/dω over du/dω), the error of δ, and
    the linear model's, δ² |W̃″|/|W̃| (|W̃″| bounded by
    (len/ω + τ)² Σ|c_k| ω^k). K = inf where W̃, N or the phase's speed vanish."""
    dr, di, ddr, ddi = _axis(d, w)
    rr, ri, drr, dri = _axis(r, w)
    nr, ni, dnr, dni = _axis(n, w)
    c, s = _turn(w, tau)
    wr, wi = dr * c - di * s + rr, dr * s + di * c + ri
    vr, vi = ddr + tau * dr, ddi + tau * di
    dwr, dwi = vr * c - vi * s + drr, vr * s + vi * c + dri
    aw2, an2 = wr * wr + wi * wi, nr * nr + ni * ni
    if not (aw2 > 0.0 and an2 > 0.0 and w > 0.0):
        return math.inf, math.inf
    zr, zi = wr * nr + wi * ni, wi * nr - wr * ni
    for _ in range(m % 4):
        zr, zi = -zi, zr
    slope = m / w + (dwr * wi - dwi * wr) / aw2 - (dnr * ni - dni * nr) / an2
    speed = (dwr * wr + dwi * wi) / aw2 - (dnr * nr + dni * ni) / an2
    if speed == 0.0:
        return math.inf, math.inf
    rho = slope / speed
    # The crossing itself lies a fraction of an ulp from w, where the phase may turn by 1e-4 (a resonance of
    # width 1e-9): W̃ and N are linear in ω there, W̃(ω + δ) = W̃ + iδ W̃′ (likewise N), and Im z = 0 of that
    # model, Im(W̃ N̄) + δ Re(W̃′ N̄ − W̃ N̄′) = 0 (up to i^m), fixes δ; the gain is taken at ω + δ.
    z1r, z1i = dwr * nr + dwi * ni - (wr * dnr + wi * dni), dwi * nr - dwr * ni - (wi * dnr - wr * dni)
    z1r, z1i = -z1i, z1r
    for _ in range(m % 4):
        z1r, z1i = -z1i, z1r
    delta = -zi / z1i if z1i != 0.0 else 0.0
    xr, xi, yr, yi = wr - delta * dwi, wi + delta * dwr, nr - delta * dni, ni + delta * dnr
    aw, an = math.sqrt(xr * xr + xi * xi), math.sqrt(yr * yr + yi * yi)
    ad, ar = math.sqrt(dr * dr + di * di), math.sqrt(rr * rr + ri * ri)
    if not (aw > 0.0 and an > 0.0 and abs(delta) <= 0.5 * w):
        return math.inf, math.inf
    gain = _power(w, m) * aw / an
    # e^{iωτ}/W̃, 1/W̃, 1/N: the factors of D̃(iω), R̃(iω), N(iω) in z (up to i^m conj).
    er, ei = (c * wr + s * wi) / aw2, (s * wr - c * wi) / aw2
    qr, qi = (dr * er - di * ei), (dr * ei + di * er)
    spread_w, spread_n = len(d) / w + tau, len(n) / w
    curvature = spread_w * spread_w * (_magnitude(d, w) + _magnitude(r, w)) / aw + spread_n * spread_n * \
        _magnitude(n, w) / an
    condition = (_structured(d, w, er, ei, rho) + _structured(r, w, wr / aw2, -wi / aw2, rho)
                 + _structured(n, w, nr / an2, -ni / an2, rho) + abs(qi + rho * qr) * w * tau
                 + (1.0 + abs(rho)) * ((_rounding(d, w, ad) + _rounding(r, w, ar) + 2.0 * ad) / aw
                                       + _rounding(n, w, an) / an)
                 + 4.0 + 16.0 * (len(d) + len(n)) * abs(slope * delta) + delta * delta * curvature / _EPSILON)
    return gain, condition


def _checked(best, side, gain, condition):
    """A refined crossing of |gain| on ``side``, relative condition ``condition``: one whose error
    bound CONDITION ε condition exceeds ACCURACY lowers the doubt of its side (best[4 + side]) to
    the least gain it could truly have (the search refuses if that is not above the nearest)."""
    bound = _CONDITION * _EPSILON * condition
    if bound > _ACCURACY and gain * max(0.0, 1.0 - bound) < best[4 + side]:
        best[4 + side] = gain * max(0.0, 1.0 - bound)


def _refine(d, r, n, m, tau, a, fa, b, fb):
    """A root of sin u = Im z/|z| in [a, b] (fa, fb of opposite signs), Illinois method: of the last
    bracket (4 ε wide), the end where |sin u| is smaller."""
    ta = fa
    for _ in range(_ITERATIONS):
        c = b - fb * (b - a) / (fb - fa)
        if not (min(a, b) < c < max(a, b)):
            c = a + 0.5 * (b - a)
        zr, zi, aw, an, _, _, _ = _point(d, r, n, m, tau, c)
        fc = zi / (aw * an)
        if fc == 0.0:
            return c
        if (fc > 0.0) == (fb > 0.0):
            fa *= 0.5
        else:
            a, fa, ta = b, fb, fb
        b, fb = c, fc
        if abs(b - a) <= 4.0 * 2.0**-52 * abs(b):
            break
    return b if abs(fb) <= abs(ta) else a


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


def _scan(d, r, n, m, tau, a, b, best, used, found):
    """Every crossing in [a, b] that can be nearer than ``best`` (|g-|, ω-, |g+|, ω+),
    or, with a list ``found``, every crossing with |g| below the entries of ``best``,
    by the cells of the module docstring. Returns the evaluations used so far, −1
    once more than CELLS."""
    affine = _degree(r) >= 0
    td, tr, tn = _slope_terms(d), _slope_terms(r), _slope_terms(n)
    if tau * _RESOLUTION * max(a, _RESOLUTION * b) > _PHASE:
        return -1
    w = a
    zr, zi, aw, an, speed, ad, ar = _point(d, r, n, m, tau, w)
    h = _step(zr, zi, speed, _RESOLUTION * max(w, _RESOLUTION * b))
    while w < b:
        used += 1
        if used > _CELLS:
            return -1
        hmin = _RESOLUTION * max(w, _RESOLUTION * b)
        x = min(w + h, b)
        h = x - w
        sd, sr, sn = _slope(td, x), _slope(tr, x), _slope(tn, x)
        ur = ar + h * sr
        lw = aw - h * (sd + sr + (tau * (ad + h * sd) if affine else 0.0))
        ln = an - h * sn
        glb = _power(w, m) * max(lw, 0.0) / (an + h * sn)
        if glb >= max(best[0], best[2]):
            w = x
            zr, zi, aw, an, speed, ad, ar = _point(d, r, n, m, tau, w)
            h = max(_step(zr, zi, speed, hmin), 2.0 * h)
            continue
        bound = tau * (1.0 + ur / lw) + (sd + sr) / lw + sn / ln if lw > 0.0 and ln > 0.0 else math.inf
        if bound * h > _PHASE:
            if h > hmin:
                h *= 0.5
                continue
            if lw <= 0.0 or ln <= 0.0:
                return -1
            _unresolved(best, found, 0, glb, w)
            _unresolved(best, found, 1, glb, w)
        else:
            side = 1 if zr < 0.0 else 0
            zr2, zi2, aw2, an2, speed2, ad2, ar2 = _point(d, r, n, m, tau, x)
            if zi2 == 0.0:
                gain, condition = _crossing_gain(d, r, n, m, tau, x)
                _record(best, found, 1 if zr2 < 0.0 else 0, gain, x)
                if found is None:
                    _checked(best, 1 if zr2 < 0.0 else 0, gain, condition)
            elif zi != 0.0 and (zi > 0.0) != (zi2 > 0.0):
                if glb < best[2 * side]:
                    c = _refine(d, r, n, m, tau, w, zi / (aw * an), x, zi2 / (aw2 * an2))
                    gain, condition = _crossing_gain(d, r, n, m, tau, c)
                    _record(best, found, side, gain, c)
                    if found is None:
                        _checked(best, side, gain, condition)
            elif zi != 0.0 and glb < best[2 * side]:
                u = math.atan2(zi, zr)
                turn = math.atan2(zi2, zr2) - u
                turn -= 2.0 * math.pi * math.floor((turn + math.pi) / (2.0 * math.pi))
                mid, half = u + 0.5 * turn, 0.5 * bound * h
                if math.ceil((mid - half) / math.pi) <= math.floor((mid + half) / math.pi):
                    if h > hmin:
                        h *= 0.5
                        continue
                    _unresolved(best, found, side, glb, w)
            zr, zi, aw, an, speed, ad, ar = zr2, zi2, aw2, an2, speed2, ad2, ar2
            w = x
            h = _step(zr, zi, speed, hmin)
            continue
        w = x
        zr, zi, aw, an, speed, ad, ar = _point(d, r, n, m, tau, w)
        h = _step(zr, zi, speed, hmin)
    return used


def _multiple(k, tau):
    """(w, δ): kπ/τ = w + δ to about ε² (π as the pair PI + PI_LOW, the products by :func:`_two_product`, the
    division's remainder exact), w the double kπ/τ of the scan."""
    p, pe = _two_product(k, _PI)
    w = p / tau
    t, te = _two_product(w, tau)
    return w, ((p - t) - te + (pe + k * _PI_LOW)) / tau


def _scan_real(d, n, tau, a, b, best, used, found):
    """The real case: the crossings ω = kπ/τ in [a, b) with g = −(−1)^k D N̄/|N|², D and N taken at kπ/τ
    itself, the fraction of an ulp :func:`_multiple` gives from the double ω on their linear models (next to a
    resonance of D the gain moves by ω D′/D times the rounding of ω)."""
    if not (tau > 0.0 and b * tau / math.pi < 2.0**52):  # also a delay so large that ceil would overflow
        return -1
    k0, k1 = max(1.0, math.ceil(a * tau / math.pi)), math.ceil(b * tau / math.pi) - 1.0
    if not (k1 - k0 + used <= _CELLS):
        return -1
    for i in range(max(int(k1 - k0) + 1, 0)):
        k = k0 + i
        w, move = _multiple(k, tau)
        dr, di, ddr, ddi = _axis(d, w)
        nr, ni, dnr, dni = _axis(n, w)
        dr, di, nr, ni = dr - move * ddi, di + move * ddr, nr - move * dni, ni + move * dnr
        den = nr * nr + ni * ni
        if den > 0.0:
            g = (dr * nr + di * ni) / den
            g = g if k % 2.0 == 1.0 else -g
            if g != 0.0:
                _record(best, found, 1 if g > 0.0 else 0, abs(g), w)
                if found is None:
                    _checked(best, 1 if g > 0.0 else 0, abs(g), _log_slopes(d, w)[2] + _log_slopes(n, w)[2])
        used += 1
    return used


def _first_level(d, n, m, tau):
    """A first gain level for the window: |D/N| = ω^m |D̃/N| at ω = π/τ (1 where that is not
    finite and positive)."""
    w = math.pi / tau if tau > 0.0 else 1.0
    dr, di, _, _ = _axis(d, w)
    nr, ni, _, _ = _axis(n, w)
    an = _hypot(nr, ni)
    level = _power(w, m) * _hypot(dr, di) / an if an > 0.0 else math.inf
    return level if 0.0 < level < math.inf else 1.0


def _still_bounds(d, r, n, m):
    """At τ = 0: (lo, hi) holding every ω > 0 at which i^m W̃(iω) conj N(iω), W̃ = D̃ + R̃, is real,
    i.e. every crossing of the polynomial D + R + g N (Fujiwara's bounds on the roots of
    its imaginary part, a polynomial in ω; lo > hi if it has no positive root); None where
    that part vanishes identically (every ω a crossing: not searched)."""
    size = max(len(d), len(r)) + len(n) - 1
    c = [0.0] * size
    for k in range(max(len(d), len(r))):
        wk = (d[k] if k < len(d) else 0.0) + (r[k] if k < len(r) else 0.0)
        for j in range(len(n)):
            turn = (m + k - j) % 4
            if turn % 2 == 1:
                c[k + j] += wk * n[j] if turn == 1 else -wk * n[j]
    top = _degree(c)
    if top < 0:
        return None
    low = 0
    while c[low] == 0.0:
        low += 1
    hi = lo = 0.0
    for i in range(low, top):
        hi = max(hi, abs(c[i] / c[top]) ** (1.0 / (top - i)))
    for i in range(low + 1, top + 1):
        lo = max(lo, abs(c[i] / c[low]) ** (1.0 / (i - low)))
    return (0.5 / lo, 2.0 * hi) if low < top else (1.0, 0.0)


def _level_set(d, r, n, m, p, rho, q, level, out):
    """The ω-intervals (ascending, disjoint, flat in ``out``: a0, b0, a1, b1, ...) where
    :func:`_level_poly` at ``level`` is <= 0: between its positive roots (:func:`_positive_roots`, the last
    level by :func:`_excess` from D̃, R̃, N), each segment's sign at its middle. Where a root could not be
    isolated or an edge's rounding (CONDITION ε times Σ|d̃_k|ω^{k+m} + √2 (Σ|r̃_k|ω^{k+m} + level Σ|n_k|ω^k))
    could exceed LEVEL_MARGIN |D(iω)|, the hull of :func:`_window` instead. Returns the number of intervals."""
    c = _level_poly(p, q, rho, level)
    roots = []
    sound = _finite(c) and _positive_roots(c, roots, (d, r, n, m, level)) >= 0
    for x in roots:
        w = math.sqrt(x)
        dr, di, _, _ = _axis(d, w)
        scale = _power(w, m)
        error = scale * _magnitude(d, w) + math.sqrt(2.0) * (scale * _magnitude(r, w) + level * _magnitude(n, w))
        sound = sound and _CONDITION * _EPSILON * error <= _LEVEL_MARGIN * scale * _hypot(dr, di)
    count, a, inside = 0, 0.0, False
    for i in range(len(roots) + 1 if sound else 0):
        b = roots[i] if i < len(roots) else math.inf
        x = (2.0 * a or 1.0) if b == math.inf else (0.5 * b if a == 0.0 else a + 0.5 * (b - a))
        if x > 0.0 and _excess(d, r, n, m, level, x) <= 0.0:
            if b == math.inf:
                sound = False
                break
            if inside:
                out[-1] = math.sqrt(b)
            else:
                out.extend((math.sqrt(a), math.sqrt(b)))
                count += 1
            inside = True
        else:
            inside = False
        a = b
    if sound:
        return count
    out.clear()
    window = _window(p, q, level, rho)
    if window is None:
        return 0
    out.extend(window)
    return 1


def _difference(new, old, out):
    """The intervals of ``new`` less those of ``old`` (both flat, ascending, disjoint), flat into ``out``;
    returns their total width."""
    width = 0.0
    for i in range(0, len(new), 2):
        cursor, b = new[i], new[i + 1]
        for j in range(0, len(old), 2):
            if old[j + 1] > cursor and old[j] < b:
                if old[j] > cursor:
                    out.extend((cursor, old[j]))
                    width += old[j] - cursor
                cursor = max(cursor, old[j + 1])
        if cursor < b:
            out.extend((cursor, b))
            width += b - cursor
    return width


def _nearest_gains(d, r, n, m, p, rho, q, tau, real, sides):
    """(g-, ω-, g+, ω+, status): the largest negative and the smallest positive gain at
    which Q has a root on the imaginary axis at the delay tau >= 0 (the static
    crossing included, with ω = 0), ∓inf with ω = 0 where there is none (only at tau = 0,
    where every crossing is a real point of D + R + g N, all within :func:`_still_bounds`,
    scanned once; for tau > 0 both exist). Status LIMIT where the search did not reach them,
    a cell could not be resolved at RESOLUTION, an input is not finite, or a crossing that
    could be the nearest is ill-conditioned beyond the checked accurate domain (:data:`CONDITION`).
    d, r: the coefficients of D̃, R̃ (D, R over λ^m; r empty or zero for R = 0), n those of N;
    p, rho, q those of |D(iω)|², |R(iω)|², |N(iω)|² in ω² (of D and R themselves).
    ``real``: D(iω) conj(N(iω)) is real for every ω (the real case, R = 0). ``sides``: 1 for
    g- only, 2 for g+ only, 3 for both; a side not asked for is NaN."""
    best = [math.inf if sides & 1 else 0.0, 0.0, math.inf if sides & 2 else 0.0, 0.0, math.inf, math.inf]
    if not (0.0 <= tau < math.inf and _finite(d) and _finite(r) and _finite(n) and _finite(p) and _finite(rho)
            and _finite(q)):
        return math.nan, math.nan, math.nan, math.nan, _LIMIT
    w0 = d[0] + (r[0] if r else 0.0)
    if m == 0 and n[0] != 0.0 and w0 != 0.0:
        g0 = -w0 / n[0]
        _record(best, None, 1 if g0 > 0.0 else 0, abs(g0), 0.0)
    used = 0
    if tau == 0.0:
        bounds = None if real else _still_bounds(d, r, n, m)
        if bounds is None:
            return math.nan, math.nan, math.nan, math.nan, _LIMIT
        if bounds[0] <= bounds[1] and _scan(d, r, n, m, 0.0, bounds[0], bounds[1], best, 0, None) < 0:
            return math.nan, math.nan, math.nan, math.nan, _LIMIT
    level, step = _first_level(d, n, m, tau), 1.0
    scanned, done, complete = [], -1.0, tau == 0.0
    for _ in range(_EXPANSIONS if tau > 0.0 else 0):
        for attempt in range(_RETRIES):
            if not level < math.inf:
                return math.nan, math.nan, math.nan, math.nan, _LIMIT
            new, pieces = [], []
            _level_set(d, r, n, m, p, rho, q, level, new)
            if (tau * _difference(new, scanned, pieces) <= _LEVEL_CELLS * _PHASE or attempt == _RETRIES - 1
                    or (done >= 0.0 and step <= _LEVEL_STEP)):
                break
            step = max(0.25 * step, _LEVEL_STEP)
            level = min(level, done * (1.0 + step)) if done >= 0.0 else 0.25 * level
        before = used
        for i in range(0, len(pieces), 2):
            if used >= 0:
                if real:
                    used = _scan_real(d, n, tau, pieces[i], pieces[i + 1], best, used, None)
                else:
                    used = _scan(d, r, n, m, tau, pieces[i], pieces[i + 1], best, used, None)
        if used < 0:
            return math.nan, math.nan, math.nan, math.nan, _LIMIT
        scanned, done = new, level
        if best[0] * (1.0 + _LEVEL_MARGIN) <= level and best[2] * (1.0 + _LEVEL_MARGIN) <= level:
            complete = True
            break
        if used - before <= _LEVEL_CELLS:
            step = min(4.0 * step, _LEVEL_GROWTH)
        nearest = max(best[0], best[2])
        level = min(done * (1.0 + step), nearest * (1.0 + 2.0 * _LEVEL_MARGIN)) if nearest < math.inf else \
            done * (1.0 + step)
    if not complete or (tau > 0.0 and not (best[0] < math.inf and best[2] < math.inf)):
        return math.nan, math.nan, math.nan, math.nan, _LIMIT
    if (sides & 1 and best[4] < math.inf and best[4] <= best[0]) or (sides & 2 and best[5] < math.inf
                                                                       and best[5] <= best[2]):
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


def _excess(d, r, n, m, g, x):
    """At x = ω², by Horner's scheme on D̃, R̃ and N themselves (without the expanded |D|², whose
    coefficients cancel near a resonance of D): |D(iω)| − |g| |N(iω)| (R̃ empty or zero), the sign of
    p(x) − g² q(x); or |D(iω)| − √2 hypot(|R(iω)|, g |N(iω)|), the sign of p(x) − 2 ρ(x) − 2 g² q(x)
    (:func:`_level_poly`); D = λ^m D̃, R = λ^m R̃."""
    w = math.sqrt(x)
    dr, di, _, _ = _axis(d, w)
    nr, ni, _, _ = _axis(n, w)
    scale = _power(w, m)
    if _degree(r) >= 0:
        rr, ri, _, _ = _axis(r, w)
        return scale * _hypot(dr, di) - math.sqrt(2.0) * _hypot(scale * _hypot(rr, ri), g * _hypot(nr, ni))
    return scale * _hypot(dr, di) - abs(g) * _hypot(nr, ni)


def _value(c, m, level, x, direct):
    """The level-th derivative of c at x; at level 0 with ``direct`` = (d, r, n, m, g, sign) the
    sign-equal sign · :func:`_excess` instead."""
    if level == 0 and direct is not None:
        return direct[5] * _excess(direct[0], direct[1], direct[2], direct[3], direct[4], x)
    return _derivative(c, m, level, x)


def _bisect_monotone(c, m, level, a, fa, b, direct):
    """The root of :func:`_value` on [a, b], where it is monotone and changes sign (value fa at
    a), to adjacent doubles: halving geometrically while b > 2a (from TINY where a = 0, so that
    a root far below b is found to full precision), arithmetically then."""
    if a == 0.0:
        if not b > 2.0 * _TINY:
            return 0.5 * b
        ft = _value(c, m, level, _TINY, direct)
        if ft == 0.0 or (ft > 0.0) != (fa > 0.0):
            return _TINY
        a, fa = _TINY, ft
    for _ in range(_BISECTIONS):
        mid = math.sqrt(a) * math.sqrt(b) if b > 2.0 * a else a + 0.5 * (b - a)
        if not (a < mid < b):
            break
        fm = _value(c, m, level, mid, direct)
        if fm == 0.0:
            return mid
        if (fm > 0.0) == (fa > 0.0):
            a, fa = mid, fm
        else:
            b = mid
    return a + 0.5 * (b - a)


def _positive_roots(r, roots, direct=None):
    """The positive roots of the polynomial r (ascending coefficients), increasing,
    appended to ``roots``: each between consecutive roots of its derivative (where it
    is monotone), from the linear derivative up, in (0, Kioustelidis' bound]; the last
    level by :func:`_excess` where ``direct`` = (d, r, n, m, g) gives r from D̃, R̃ and N (r = |D|² − g² |N|²
    for an empty R̃). Returns the number of roots, −1 where a value could overflow on the bracket
    (Σ |r_i| hi^i times m^m not finite) or is not finite."""
    m = _degree(r)
    if m < 1:
        return 0
    sign = 1.0 if r[m] > 0.0 else -1.0
    top = [sign * r[i] for i in range(m + 1)]
    direct = (direct[0], direct[1], direct[2], direct[3], direct[4], sign) if direct is not None else None
    hi = _root_bound(top, m, False)
    if hi <= 0.0:
        return 0
    if not (_magnitude(top, max(1.0, hi)) * _power(float(m), m) < math.inf):
        return -1
    previous = []
    for level in range(m - 1, -1, -1):
        found = []
        for i in range(len(previous) + 1):
            a = previous[i - 1] if i > 0 else 0.0
            b = previous[i] if i < len(previous) else hi
            fa, fb = _value(top, m, level, a, direct), _value(top, m, level, b, direct)
            if not (math.isfinite(fa) and math.isfinite(fb)):
                return -1
            if fa == 0.0 and a > 0.0:
                found.append(a)
            elif fa != 0.0 and fb != 0.0 and (fa > 0.0) != (fb > 0.0):
                found.append(_bisect_monotone(top, m, level, a, fa, b, direct))
        previous = found
    roots.extend(previous)
    return len(previous)


def _routh_count(c):
    """The number of roots of the polynomial c (ascending coefficients) with Re > 0: the
    sign changes of the first column of Routh's array; −1 on a zero pivot (a root on the
    imaginary axis or a singular array: not decided here) or for the zero polynomial."""
    m = _degree(c)
    if m < 0:
        return -1
    row0 = [c[m - 2 * i] for i in range(m // 2 + 1)]
    row1 = [c[m - 1 - 2 * i] for i in range((m + 1) // 2)] or [0.0]
    sign = c[m] > 0.0
    changes = 0
    for _ in range(m):
        if row1[0] == 0.0:
            return -1
        if (row1[0] > 0.0) != sign:
            changes += 1
            sign = not sign
        nxt = [row0[i + 1] - row0[0] * (row1[i + 1] if i + 1 < len(row1) else 0.0) / row1[0]
               for i in range(len(row0) - 1)] or [0.0]
        row0, row1 = row1, nxt
    return changes


def _hurwitz(c):
    """Whether every root of the polynomial c (ascending coefficients) has Re < 0 (Routh;
    a zero pivot counts as not)."""
    return _routh_count(c) == 0


def _lower_stable(d, r, n, m, p, rho, tau):
    """Whether D + e^{−λτ} (R + g N) is stable for g → 0+ at the delay tau (module docstring):
    1 stable, 0 unstable, −1 undecided (a crossing delay within rounding of tau, a tangency,
    a zero pivot, or m > 1). d, r, n: D̃, R̃, N; p, rho: |D|², |R|² in ω² (of D, R)."""
    if m > 1:
        return -1
    c = [d[i] + (r[i] if i < len(r) else 0.0) for i in range(len(d))]
    count = _routh_count(c)
    if count < 0:
        return -1
    if m == 1:
        if c[0] == 0.0 or n[0] == 0.0:
            return -1
        if (n[0] > 0.0) != (c[0] > 0.0):
            count += 1
    e = [p[i + m] - (rho[i + m] if i + m < len(rho) else 0.0) for i in range(len(p) - m)]
    roots = []
    if _positive_roots(e, roots, (d, (), r, 0, 1.0)) < 0:
        return -1
    for x in roots:
        slope = _derivative(e, _degree(e), 1, x)
        if slope == 0.0:
            return -1
        w, tau0 = _crossing_frequency(d, r, 1.0, x)
        turns = (tau - tau0) * w / (2.0 * math.pi)
        if not abs(turns) < 2.0**52 or abs(turns - math.floor(turns + 0.5)) <= 1e-9 * max(1.0, abs(turns)):
            return -1
        if turns > 0.0:
            count += (2 if slope > 0.0 else -2) * int(math.floor(turns) + 1.0)
    if count < 0:
        return -1
    return 1 if count == 0 else 0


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


def _polish_delay(c, n, g, delta, theta):
    """Newton's method (POLISH steps) on the crossing pair of a delay, G(δ, θ) = C(i(ω + δ)) + g N(i(ω + δ))
    (e^{−iθ} − 1) = 0 with C = D + g N, from (δ, θ): C and N on their linear models at the double ω, c = (re,
    im, re′, im′, ω) of C there (compensated, :func:`_axis_sum`), n = (re, im, re′, im′) of N, and e^{−iθ} − 1
    = −2 sin²(θ/2) − i sin θ without cancellation. Next to a root of C on the axis (θ small) the residual is a
    sum of small terms, while |D| − |g||N|, which fixed δ, cancels: each step takes ω from G itself. Returns
    (δ, θ) after the steps (stopped at a singular Jacobian or a step that is not finite), or the start where
    that leaves θ ∈ [0, 2π) or |δ| <= ω/2."""
    cr, ci, dcr, dci, _ = c
    nr, ni, dnr, dni = n
    start = (delta, theta)
    for _ in range(_POLISH):
        vr, vi, yr, yi = cr - delta * dci, ci + delta * dcr, nr - delta * dni, ni + delta * dnr
        half = math.sin(0.5 * theta)
        co, si = math.cos(theta), math.sin(theta)
        er, ei = -2.0 * half * half, -si
        gr, gi = vr + g * (yr * er - yi * ei), vi + g * (yr * ei + yi * er)
        ar, ai = dcr + g * (dnr * er - dni * ei), dci + g * (dnr * ei + dni * er)
        j11, j21 = -ai, ar
        j12, j22 = g * (yi * co - yr * si), -g * (yr * co + yi * si)
        det = j11 * j22 - j12 * j21
        if not (det != 0.0 and math.isfinite(det)):
            break
        step_d, step_t = -(gr * j22 - j12 * gi) / det, -(j11 * gi - gr * j21) / det
        if not (math.isfinite(step_d) and math.isfinite(step_t)):
            break
        delta, theta = delta + step_d, theta + step_t
    return (delta, theta) if 0.0 <= theta < 2.0 * math.pi and abs(delta) <= 0.5 * c[4] else start


def _polish_margin(d, n, lows, g, found):
    """The result ``found`` = (τ_m, ω_m, status) of :func:`_delay_margin` with its crossing polished on the
    coefficients of D, N and the gain exact to ε² (``lows`` = (dl, nl, gl)): C = D + g N with coefficients
    d_k + g n_k exact as in :func:`_axis_sum` plus dl_k + g nl_k + gl n_k, C and N = n + nl at iω_m compensated,
    then the Newton steps of :func:`_polish_delay` from θ = ω_m τ_m; the search's crossing where a low part is
    not finite or the polish moves τ_m by more than :data:`ACCURACY`."""
    tau, w, status = found
    dl, nl, gl = lows
    if status != _OK or not (0.0 < tau < math.inf and 0.0 < w < math.inf and abs(gl) < math.inf
                             and _finite(dl) and _finite(nl)):
        return found
    hi, lo = [], []
    for k in range(len(d)):
        p, pe = _two_product(g, n[k]) if k < len(n) else (0.0, 0.0)
        h, he = _two_sum(d[k], p)
        hi.append(h)
        lo.append(he + pe + dl[k] + (g * nl[k] + gl * n[k] if k < len(n) else 0.0))
    cr, ci, dcr, dci = _axis(hi, w)
    lr, li, _, _ = _axis(lo, w)
    nr, ni, dnr, dni = _axis(n, w)
    mr, mi, _, _ = _axis(nl, w)
    delta, theta = _polish_delay((cr + lr, ci + li, dcr, dci, w), (nr + mr, ni + mi, dnr, dni), g, 0.0, w * tau)
    at, low = _two_sum(w, delta)
    polished = theta / at
    polished -= polished * low / at
    if not abs(polished - tau) <= _ACCURACY * tau:
        return found
    return polished, w + delta, status

def _crossing_delay(d, n, g, x):
    """(ω, τ0, K) of the crossing at x = ω² (a root of p − g² q located to adjacent doubles): ω and the
    smallest delay τ0 = θ/ω >= 0 taken at the crossing itself, a fraction δ of an ulp from √x (solved on the
    linear model of D and N there, |D + iδD′| = |g| |N + iδN′|: next to a sharp resonance θ turns fast), and
    the relative condition K of τ0 in units of ε, from δ log τ0 = −(Im η_D − Im η_N)/θ − σ (Re η_D − Re η_N)
    for relative perturbations η of D(iω), N(iω), σ = (ω θ′/θ − 1)/s and s = ω d log(|D|/|g N|)/dω the
    slope that fixes ω (small at a tangency): the coefficients' rounding by its structured effect
    (:func:`_structured`), the compensated evaluation's error (:func:`_rounding`), the phase's (from
    q = (D + g N)/(g N) = 1 − e^{−iθ}, relative to θ ≈ |q|), the error of δ and the linear model's.
    K = inf at θ = 0, s = 0 or g = 0."""
    w = math.sqrt(x)
    dr, di, ddr, ddi = _axis(d, w)
    nr, ni, dnr, dni = _axis(n, w)
    c, cr, ci, dcr, dci = _axis_sum(d, n, g, w)
    ad2, an2 = dr * dr + di * di, nr * nr + ni * ni
    if not (ad2 > 0.0 and an2 > 0.0 and g != 0.0 and w > 0.0):
        return w, 0.0, math.inf
    ld, ln = (ddr * di - ddi * dr) / ad2, (dnr * ni - dni * nr) / an2
    slope = ld - ln
    level = (math.sqrt(ad2) - abs(g) * math.sqrt(an2)) / (abs(g) * math.sqrt(an2))  # log(|D|/|gN|) to O(ε²) at a root
    delta = -level / slope if slope != 0.0 else 0.0
    if not abs(delta) <= 0.5 * w:
        return w, 0.0, math.inf
    vr, vi, yr, yi = cr - delta * dci, ci + delta * dcr, nr - delta * dni, ni + delta * dnr
    base = w
    w += delta
    # e^{-iωτ} = −D/(g N) = 1 − q, q = (D + g N)/(g N) from C = D + g N itself: θ = atan2(Im q, 1 − Re q) in
    # [0, 2π) keeps its digits where θ is small (D + g N has a root next to iω), where −D/(g N) is next to 1.
    ay2 = yr * yr + yi * yi
    qr, qi = (vr * yr + vi * yi) / (g * ay2), (vi * yr - vr * yi) / (g * ay2)
    theta = math.atan2(qi, 1.0 - qr)
    if theta < 0.0:
        theta += 2.0 * math.pi
    move = delta
    if theta < _POLISH_BELOW:
        move, theta = _polish_delay((cr, ci, dcr, dci, base), (nr, ni, dnr, dni), g, delta, theta)
    at, low = _two_sum(base, move)
    tau0 = theta / at
    tau0 -= tau0 * low / at
    s = w * slope
    if not (theta > 0.0 and s != 0.0):
        return base + move, tau0, math.inf
    turn = -w * ((ddr * dr + ddi * di) / ad2 - (dnr * nr + dni * ni) / an2)
    sigma = (turn / theta - 1.0) / s
    ad, an, ac = math.sqrt(ad2), math.sqrt(an2), math.sqrt(cr * cr + ci * ci)
    # Re(η (σ − i/θ)) = σ Re η + Im η/θ for η = c_k (iω)^k t, t = 1/D, 1/N.
    tr, ti = dr / ad2, -di / ad2
    ur, ui = nr / an2, -ni / an2
    spread_d, spread_n = len(d) / w, len(n) / w
    spread = spread_d * spread_d * _magnitude(d, w) / ad + spread_n * spread_n * _magnitude(n, w) / an
    phase = (_rounding(c, w, ac) / ac if ac > 0.0 else 2.0) + _rounding(n, w, an) / an + 4.0 + delta * delta * (
        spread + spread_d * spread_d * _magnitude(c, w) / max(ac, _TINY)) / _EPSILON
    condition = (_structured(d, w, sigma * tr + ti / theta, sigma * ti - tr / theta, 0.0)
                 + _structured(n, w, sigma * ur + ui / theta, sigma * ui - ur / theta, 0.0)
                 + abs(sigma) * (_rounding(d, w, ad) / ad + _rounding(n, w, an) / an
                                 + delta * delta * spread / _EPSILON)
                 + phase * math.sqrt(qr * qr + qi * qi) / theta
                 + 4.0 + 16.0 * (len(d) + len(n)) * abs(s * sigma * delta) / w)
    return base + move, tau0, condition


def _delay_margin(d, n, p, q, g):
    """(τ_m, ω_m, status): the loop is stable for 0 <= τ < τ_m at the gain g, where a
    root crosses at iω_m; (inf, 0) if no root ever reaches the axis; status UNSTABLE
    (NaN, NaN) if D + g N is not Hurwitz (unstable or marginal at τ = 0); status LIMIT
    where an input is not finite, a value could overflow, or a crossing delay that could be
    the smallest is ill-conditioned beyond the checked accurate domain (:data:`CONDITION`)."""
    if not (math.isfinite(g) and _finite(d) and _finite(n) and _finite(p) and _finite(q)):
        return math.nan, math.nan, _LIMIT
    c = [d[i] + g * (n[i] if i < len(n) else 0.0) for i in range(len(d))]
    if not _hurwitz(c):
        return math.nan, math.nan, _UNSTABLE
    r = [p[i] - g * g * (q[i] if i < len(q) else 0.0) for i in range(len(p))]
    roots = []
    if not _finite(r) or _positive_roots(r, roots, (d, (), n, 0, g)) < 0:
        return math.nan, math.nan, _LIMIT
    margin, omega, doubt = math.inf, 0.0, math.inf
    for x in roots:
        w, tau0, condition = _crossing_delay(d, n, g, x)
        if tau0 < margin:
            margin, omega = tau0, w
        bound = _CONDITION * _EPSILON * condition
        if bound > _ACCURACY:
            doubt = min(doubt, tau0 * max(0.0, 1.0 - bound))
    if doubt < math.inf and doubt <= margin:
        return math.nan, math.nan, _LIMIT
    return margin, omega, _OK


def _nearest_factors(factors, tau, sides, lower):
    """(g-, ω-, g+, ω+, status) of a product of forms, each factor (d, r, n, m, p, rho, q,
    real) as :func:`_nearest_gains` takes it: the nearest crossing of any factor on each
    side (the product has a root on the axis iff a factor has). With ``lower``, first every
    factor's stability for g → 0+ (:func:`_lower_stable`): if one is unstable there, no
    stable interval starts at 0+ and the edges are 0 (ω = 0); if one is undecided, status
    LIMIT. A side not asked for is NaN."""
    if lower:
        for d, r, n, m, p, rho, q, real in factors:
            verdict = _lower_stable(d, r, n, m, p, rho, tau)
            if verdict < 0:
                return math.nan, math.nan, math.nan, math.nan, _LIMIT
            if verdict == 0:
                return (0.0 if sides & 1 else math.nan), (0.0 if sides & 1 else math.nan), \
                    (0.0 if sides & 2 else math.nan), (0.0 if sides & 2 else math.nan), _OK
    best = [-math.inf, 0.0, math.inf, 0.0]
    for d, r, n, m, p, rho, q, real in factors:
        g_minus, w_minus, g_plus, w_plus, status = _nearest_gains(d, r, n, m, p, rho, q, tau, real, sides)
        if status != _OK:
            return math.nan, math.nan, math.nan, math.nan, status
        if sides & 1 and g_minus > best[0]:
            best[0], best[1] = g_minus, w_minus
        if sides & 2 and g_plus < best[2]:
            best[2], best[3] = g_plus, w_plus
    if not sides & 1:
        best[0] = best[1] = math.nan
    if not sides & 2:
        best[2] = best[3] = math.nan
    return best[0], best[1], best[2], best[3], _OK


GENERATED = ("_EXPANSIONS", "_ITERATIONS", "_CELLS", "_PHASE", "_RESOLUTION", "_OK", "_LIMIT", "_UNSTABLE", "_axis",
             "_slope_terms", "_slope", "_degree", "_root_bound", "_window", "_point", "_record", "_refine", "_step",
             "_scan", "_scan_real", "_first_level", "_nearest_gains", "_derivative", "_bisect_monotone", "_BISECTIONS",
             "_TINY", "_CONDITION", "_ACCURACY", "_EPSILON", "_magnitude", "_finite", "_log_slopes", "_crossing_gain",
             "_structured", "_rounding", "_two_sum", "_two_product", "_SPLIT", "_SPLIT_LIMIT", "_checked", "_turn",
             "_polish_delay", "_POLISH", "_POLISH_BELOW", "_multiple", "_PI", "_PI_LOW", "_unresolved", "_still_bounds",
             "_excess", "_value", "_crossing_delay", "_axis_sum", "_positive_roots", "_routh_count", "_hurwitz",
             "_crossing_frequency", "_delay_margin", "_lower_stable", "_nearest_factors", "_RETRIES", "_LEVEL_CELLS",
             "_LEVEL_STEP", "_LEVEL_GROWTH", "_LEVEL_MARGIN", "_level_poly", "_level_set", "_difference", "_dd_normal",
             "_dd_add", "_dd_sub", "_dd_mul", "_dd_div", "_dd_sqrt", "_dd_low", "_dd_or", "_pair_gain", "_polish_gain",
             "_polish_margin", "_polish_factors", "_power", "_hypot")
"""The constants and helpers a generated standalone Python module embeds (by value, by source)."""


# ---------------------------------------------------------------- run-time interface

def _floats(c) -> list[float]:
    return [float(v) for v in c]


def nearest_gains(d, n, p, q, tau: float, real: bool = False, *, r=(0.0,), rho=(0.0,),
                  m: int = 0) -> tuple[float, float, float, float]:
    """(g-, ω-, g+, ω+): the nearest crossing gains on both sides of g = 0 at the delay
    ``tau`` (see the module docstring; ``r``, ``rho``, ``m`` for an affine form, ``d`` then
    holds D̃). ValueError if the search runs out of budget."""
    g_minus, w_minus, g_plus, w_plus, status = _nearest_gains(_floats(d), _floats(r), _floats(n), int(m), _floats(p),
                                                              _floats(rho), _floats(q), float(tau), real, 3)
    if status != OK:
        raise ValueError(f"crossing search at tau = {tau!r}: not resolved within {CELLS} evaluations")
    return g_minus, w_minus, g_plus, w_plus


def nearest_factors(factors, tau: float, lower: bool = False) -> tuple[float, float, float, float]:
    """:func:`_nearest_factors` on both sides for factors given as dicts (d, r, n, m, p,
    rho, q, real) or :class:`derive.boundaries.Form`-like objects. ValueError if the search
    runs out of budget or the stability next to g = 0 is undecided."""
    rows = tuple((_floats(f.d), _floats(f.r), _floats(f.n), int(f.m), _floats(f.p), _floats(f.rho), _floats(f.q),
                  bool(f.real)) for f in factors)
    g_minus, w_minus, g_plus, w_plus, status = _nearest_factors(rows, float(tau), 3, lower)
    if status != OK:
        raise ValueError(f"crossing search at tau = {tau!r}: not resolved within {CELLS} evaluations, or the "
                         "stability next to g = 0 undecided")
    return g_minus, w_minus, g_plus, w_plus


def crossing_gains(d, n, p, q, tau: float, level: float, real: bool = False, *, r=(0.0,), rho=(0.0,),
                   m: int = 0) -> list[tuple[float, float]]:
    """Every crossing (g, ω) with |g| <= ``level`` at the delay ``tau`` (the static crossing
    with ω = 0), sorted by g. ValueError if the search runs out of budget."""
    d, r, n, p, rho, q = _floats(d), _floats(r), _floats(n), _floats(p), _floats(rho), _floats(q)
    found = []
    w0 = d[0] + (r[0] if r else 0.0)
    if m == 0 and n[0] != 0.0 and w0 != 0.0 and abs(w0 / n[0]) <= level:
        found.append((-w0 / n[0], 0.0))
    window = _window(p, q, level, rho)
    if window is not None:
        best = [level, math.nan, level, math.nan]
        if real:
            used = _scan_real(d, n, float(tau), window[0], window[1], best, 0, found)
        else:
            used = _scan(d, r, n, int(m), float(tau), window[0], window[1], best, 0, found)
        if used < 0:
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
    if _positive_roots(r, roots, (d, (), n, 0, g)) < 0:
        raise ValueError(f"crossing frequencies at the gain {gain!r}: a value overflows")
    result = []
    for x in roots:
        w, tau0 = _crossing_frequency(d, n, g, x)
        s = _derivative(r, _degree(r), 1, x)
        result.append((w, tau0, (s > 0) - (s < 0)))
    return result


def hurwitz(c) -> bool:
    """Whether the polynomial with ascending coefficients ``c`` is Hurwitz (Routh)."""
    return _hurwitz(_floats(c))
