"""A certificate that a whole interval of a gain is stable, in ball arithmetic (Arb through
python-flint): the generated function evaluated with the gain as a wide ball [g1, g2]
(:func:`derive.balls.evaluator`), the certified criteria of :mod:`derive.certify` decided on
those balls, and the interval subdivided where they do not decide. Knows no model.

Where every deciding quantity is proven positive over a ball [g1, g2], every polynomial
(matrix) that the model's expressions define at a gain in [g1, g2] is stable: the balls
enclose the exact values of the expressions for every gain in the ball (a case of a
piecewise expression that the ball straddles refuses, :class:`derive.balls.Ambiguous`, and
the piece is halved). The criteria, per stability kind:

- ``hurwitz``: Liénard–Chipart on the ball coefficients (:func:`derive.certify.hurwitz_conditions`);
- ``schur``: the Schur–Cohn margins (:func:`derive.certify.schur_conditions`);
- ``eigenvalues`` and ``map``: the same criteria on the characteristic polynomial of the ball
  matrix (``arb_mat.charpoly``: its coefficients enclose those of every matrix in the ball;
  the enclosures of eigenvalues need isolated clusters, which a wide ball does not give);
- ``pade``: Liénard–Chipart on the characteristic polynomial of the Padé realization built in
  balls (:func:`derive.certify_delay.pade_exact`'s realization; its extra roots lie in the open
  left half-plane for m ≤ n ≤ m + 2).

A piece [a, b] is accepted where every condition is positive, or (``hurwitz``, ``eigenvalues``)
where the Routh column in slope form in the gain is (:func:`_routh_column`: the coefficients,
or the characteristic polynomial's by :func:`_charpoly_slopes`, at the midpoint and their
derivative over the piece, ``slopes`` of :func:`cover`); else, while every piece below
it was accepted and the verdict at ``lo`` is proven stable in balls, where no root reaches the
boundary for any gain of the piece (:func:`polynomial_crosses_not`, :func:`matrix_crosses_not`,
:func:`delay_crosses_not`: the boundary function — p(iω), det(iωI − A), det Δ(iω), or on the
unit circle — proven nonzero on pieces of the boundary up to a root bound, and the degree
constant; the roots move continuously with the gain and none comes from infinity, so the piece
stays stable from its stable lower end; for a delay method also by the slope forms of det Δ in
ω and the gain, :func:`_centred_on_axis`). This route also covers the exact delay methods (kind
``delay``), which have no criterion. The cover fails at once where a condition is proven
negative (no gain of the piece is stable: an unstable window, found); otherwise a piece is
halved. Near the edge the margin goes to 0 linearly, so the accepted pieces shrink
geometrically towards it: the depth of halving (:data:`MAX_DEPTH`), the ball evaluations
(:data:`MAX_PIECES`) and the boundary pieces (:data:`AXIS_BUDGET`, :data:`BOUNDARY_BUDGET`) are
capped, and a cover that reaches a cap says so.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from . import certify

KINDS = ("hurwitz", "schur", "eigenvalues", "map", "pade", "delay")
"""The stability kinds whose intervals this module certifies."""
BITS = 106
"""The precision of the ball arithmetic (the width of a piece, not the rounding, limits it)."""
MAX_PIECES = 4_000
"""Ball evaluations of the generated function per interval at most."""
MAX_DEPTH = 64
"""Halvings of the interval at most (a piece 2^-64 of it wide)."""
AXIS_BUDGET = 128
"""Pieces of the boundary (the imaginary axis, the unit circle) per piece of the gain at most."""
BOUNDARY_BUDGET = 100_000
"""Pieces of the boundary per interval at most (then only the criterion accepts pieces)."""
FINEST = 1e-3
"""The narrowest piece of the boundary, relative to its length, per relative width of the gain's piece."""


@dataclass(frozen=True)
class IntervalProof:
    """Whether every gain of [``lo``, ``hi``] is proven stable (``proven``), by ``pieces`` ball
    evaluations at most ``depth`` halvings deep; otherwise ``reason`` says why not, with
    ``unstable`` a piece [a, b] on which no gain is stable (an unstable window) or ``undecided``
    the first piece that the balls left undecided at a cap."""

    proven: bool
    lo: float
    hi: float
    pieces: int = 0
    depth: int = 0
    reason: str = ""
    unstable: tuple[float, float] | None = None
    undecided: tuple[float, float] | None = None

    def text(self) -> str:
        """One line: "proven: stable on [lo, hi] …" or "not proven: why"."""
        if self.proven:
            return (f"proven: stable on [{self.lo!r}, {self.hi!r}] (the generated function in balls with the gain "
                    f"as an interval, {self.pieces} pieces, {self.depth} halvings deep)")
        return f"not proven: {self.reason}"

    def to_dict(self) -> dict:
        return {"proven": self.proven, "lo": self.lo, "hi": self.hi, "pieces": self.pieces, "depth": self.depth,
                "text": self.text(), **({"unstable": list(self.unstable)} if self.unstable else {}),
                **({"undecided": list(self.undecided)} if self.undecided else {})}


def not_proven(lo: float, hi: float, reason: str) -> IntervalProof:
    """A certificate not attempted, with the reason."""
    return IntervalProof(False, lo, hi, reason=reason)


def _flint():
    import flint  # noqa: PLC0415 -- only when a certificate is asked for (the fast path stays light)
    return flint


def _leading(coeffs: list) -> list:
    """The ball coefficients without leading ones that are exactly 0 for every gain."""
    start = next((i for i, c in enumerate(coeffs) if not c.is_zero()), len(coeffs))
    return coeffs[start:]


def _charpoly(matrix) -> list:
    """The coefficients (highest power first) of the characteristic polynomial of an arb_mat."""
    poly = matrix.charpoly()
    return [poly[k] for k in range(poly.degree(), -1, -1)]


def coefficients(flint, kind: str, outputs: list, pade: tuple | None = None) -> list:
    """The ball coefficients (highest power first) of the characteristic polynomial that decides
    ``kind`` on the ball outputs of its generated function. ``pade``: (m, n, delays) of a Padé
    method."""
    if kind in ("hurwitz", "schur"):
        return _leading(certify._flat(outputs))
    if kind in ("eigenvalues", "map"):
        return _charpoly(flint.arb_mat(outputs[0]))
    from . import certify_delay
    m, n, taus = pade
    a0, mats, delays = certify_delay._folded(flint, outputs, list(taus))
    return _charpoly(certify_delay._realization(flint, a0, mats, delays, m, n) if mats else flint.arb_mat(a0))


def conditions(flint, kind: str, coeffs: list) -> list[tuple[str, object]] | str:
    """The deciding quantities (name, ball) of ``kind`` on the ball ``coeffs``, all of which
    must be positive; or why there are none (a leading coefficient not proven nonzero)."""
    if len(coeffs) < 2:
        return "the polynomial has degree < 1 in balls"
    lead = certify._sign(coeffs[0])
    if lead is None:
        return "its leading coefficient is not proven nonzero"
    if kind in ("schur", "map"):
        found = certify.schur_conditions(flint, coeffs)
    else:
        found = certify.hurwitz_conditions(flint, coeffs if lead > 0 else [-c for c in coeffs])
    return [(name, ball) for name, ball, _ in found]


def piece_verdict(flint, kind: str, coeffs: list) -> tuple[bool | None, str]:
    """(True, "") where every deciding quantity is proven positive over the piece, (False, which)
    where one is proven negative, (None, why) otherwise."""
    found = conditions(flint, kind, coeffs)
    if isinstance(found, str):
        return None, found
    signs = [certify._sign(ball) for _, ball in found]
    if -1 in signs:
        name, ball = found[signs.index(-1)]
        return False, f"{name} = {ball.str(5)} < 0"
    if None in signs:
        name, ball = found[signs.index(None)]
        return None, f"{name} = {ball.str(5)} is not proven positive"
    return True, ""


CENTRED = ("hurwitz", "eigenvalues")
"""The kinds whose pieces are also decided in slope form in the gain (:func:`_routh_column`)."""


def _duals(values) -> list:
    """The duals of nested outputs in order (:func:`derive.certify._flat` of duals)."""
    return [d for v in values for d in (_duals(v) if isinstance(v, list) else [v])]


def _pairs(middle: list, slopes: list) -> list:
    """The coefficients in slope form (a(m), a'(G)), the sign made that of a positive leading one."""
    flip = -1 if certify._sign(middle[0]) < 0 else 1
    return [(flip * c, flip * d.slope) for c, d in zip(middle, slopes)]


def _slope_product(u, v, offset):
    """uv in slope form over G = m + ``offset``: (u(m)·v(m), U·s_v + v(m)·s_u), U = u(m) + s_u·(G − m)
    the range of u, for ``u``, ``v`` each (x(m), s_x)."""
    return u[0] * v[0], (u[0] + u[1] * offset) * v[1] + v[0] * u[1]


def _routh_column(pairs: list, offset) -> list | None:
    """The first column r0, r1, …, rn of the Routh array of the coefficients ``pairs`` (highest
    power first, r0 > 0), each an enclosure over every gain g of the piece G = m + ``offset``.
    Every quantity x is carried in slope form (x(m), s) with x(g) − x(m) ∈ s·(g − m) on G (the
    coefficients' s their derivative over G, :func:`_pairs`), by the rules
    uv: U·s_v + v(m)·s_u and u/w: (s_u − (u/w)(m)·s_w)/W (U, W the ranges x(m) + s·(G − m));
    the entries are these ranges. None where a divisor's range is not proven nonzero. All
    positive: every polynomial of the piece is Hurwitz stable (r_k = Δ_k/Δ_{k−1}). The Routh
    entries are of the coefficients' size, so the second-order term of their slope form is
    small where the Hurwitz minors cancel (cooperating ``lag``: Δ7 ≈ 1e6 beside a scale 1e17),
    and where the wide balls of the minors need pieces 1e-11 of the gain wide these take
    pieces of 1e-4 … 1e-2."""
    def span(pair):
        return pair[0] + pair[1] * offset

    def quotient(u, w, w_span):
        ratio = u[0] / w[0]
        return ratio, (u[1] - ratio * w[1]) / w_span

    upper, lower = pairs[0::2], pairs[1::2]
    column = [span(upper[0])]
    while lower:
        divisor = span(lower[0])
        if certify._sign(divisor) is None or certify._sign(lower[0][0]) is None:
            return None
        column.append(divisor)
        ratio = quotient(upper[0], lower[0], divisor)
        zero = (0 * lower[0][0], 0 * lower[0][1])
        following = []
        for j in range(1, len(upper)):
            term = _slope_product(ratio, lower[j] if j < len(lower) else zero, offset)
            following.append((upper[j][0] - term[0], upper[j][1] - term[1]))
        upper, lower = lower, following
    return column


def determinant_slope(rows: list, offset):
    """The slope s of det X over the piece, det X(g) − det X(m) ∈ s·(g − m) for every g of
    G = m + ``offset``: ``rows`` the square matrix in slope form, each entry (x(m), s_x) or
    None (exactly 0 for every g), balls real or complex. Division-free (Laplace along the
    rows over the column subsets, n·2^n products, no pivot to prove nonzero), with the slope
    rule of a product uv: U·s_v + v(m)·s_u, U = u(m) + s_u·(G − m) (each partial minor's
    range its own centred form)."""
    size = len(rows)
    previous = {0: (1, 0)}
    for i in range(size):
        current = {}
        for subset, (below, below_slope) in previous.items():
            for j in range(size):
                if subset >> j & 1 or rows[i][j] is None:
                    continue
                term = _slope_product(rows[i][j], (below, below_slope), offset)
                if bin(subset >> j).count("1") % 2:  # (-1)^(i + the position of j) = (-1)^(the columns above j)
                    term = (-term[0], -term[1])
                key = subset | 1 << j
                current[key] = (current[key][0] + term[0], current[key][1] + term[1]) if key in current else term
        previous = current
    return previous.get((1 << size) - 1, (0, 0))[1]


class Budget:
    """The boundary pieces a cover may still try (:data:`BOUNDARY_BUDGET`), at most
    :data:`AXIS_BUDGET` per piece of the gain."""

    def __init__(self, left: int):
        self.left = left


def _nonzero_on(proves: Callable[[float, float], bool], pieces: list[tuple[float, float]], finest: float,
                budget: Budget) -> bool:
    """Whether ``proves(a, b)`` holds on every piece of ``pieces`` or on the halves of one that it
    does not, down to pieces ``finest`` wide, with at most :data:`AXIS_BUDGET` tries (and what is
    left of ``budget``). A piece [0, b] is halved further where ``proves(0, 0)``: F(0) ≠ 0 for
    every gain, as the constant coefficient of a root that approaches the origin with the gain
    (cooperating as s → 0+: F(iω) ≈ c·s + i·k·ω − K·ω², so the pieces at 0 must be about
    √(c·s/K) wide, geometric halvings; above them |F| ≈ k·ω)."""
    stack, used, origin = list(pieces), 0, None
    while stack:
        a, b = stack.pop()
        used += 1
        budget.left -= 1
        if used > AXIS_BUDGET or budget.left < 0:
            return False
        if proves(a, b):
            continue
        mid = a + 0.5 * (b - a)
        if b - a <= finest and a == 0.0 and origin is None:
            origin = proves(0.0, 0.0)
        if (b - a <= finest and not (a == 0.0 and origin)) or not a < mid < b:
            return False
        stack.extend([(mid, b), (a, mid)])
    return True


def _horner(coeffs: list, z):
    total = 0 * z
    for c in coeffs:
        total = total * z + c
    return total


def _clear(flint, image, slope, top: float, finest: float, budget: Budget, also=None) -> bool:
    """Whether F(t) ≠ 0 for t in [0, ``top``] (:func:`_nonzero_on` from 16 pieces; each by the
    enclosures of :func:`derive.certify_delay.excludes_zero`, or ``also(a, b)``)."""
    from . import certify_delay
    if not math.isfinite(top):
        return False

    def proves(a, b):
        return certify_delay.excludes_zero(flint, image, slope, a, b) or bool(also and also(a, b))
    return _nonzero_on(proves, [(top * k / 16, top * (k + 1) / 16) for k in range(16)], finest * top, budget)


def _on_circle(flint, value, derivative):
    """(image, slope) of F(θ) = value(e^{iθ}), F' = derivative(e^{iθ})·i e^{iθ}."""
    def slope(t):
        z = flint.acb(0, t).exp()
        return derivative(z) * z * flint.acb(0, 1)
    return (lambda t: value(flint.acb(0, t).exp())), slope


def polynomial_crosses_not(flint, coeffs: list, discrete: bool, finest: float, budget: Budget) -> bool:
    """Whether no polynomial of the ball ``coeffs`` (highest power first) has a root on the
    imaginary axis (on the unit circle, ``discrete``), nor loses degree: the leading coefficient
    excludes 0 and p(iω) ≠ 0 for ω in [0, R] (R = 1 + max|c_k|/|c_0|, Cauchy's bound: no root
    beyond; real coefficients, so ω ≥ 0 suffices), or p(e^{iθ}) ≠ 0 for θ in [0, π]."""
    lead = abs(coeffs[0]).lower()
    if not lead > 0:
        return False
    slopes = [c * (len(coeffs) - 1 - k) for k, c in enumerate(coeffs[:-1])]
    if discrete:
        return _clear(flint, *_on_circle(flint, lambda z: _horner(coeffs, z), lambda z: _horner(slopes, z)),
                      math.pi, finest, budget)
    top = float((1 + max(abs(c).upper() for c in coeffs[1:]) / lead).upper())
    return _clear(flint, lambda t: _horner(coeffs, flint.acb(0, t)),
                  lambda t: _horner(slopes, flint.acb(0, t)) * flint.acb(0, 1), top, finest, budget)


def matrix_crosses_not(flint, rows: list, discrete: bool, finest: float, budget: Budget,
                       centred: tuple | None = None) -> bool:
    """Whether no matrix of the ball ``rows`` has an eigenvalue on the imaginary axis (on the
    unit circle, ``discrete``): det(λI − A) ≠ 0 for λ = iω, ω in [0, R] (R the bound of
    :func:`derive.certify_delay.root_radius`: no eigenvalue with Re λ ≥ 0 beyond), or
    λ = e^{iθ}, θ in [0, π] (real entries: the lower halves are the conjugates); ``centred``
    (as for :func:`_centred_on_axis`, a delay method whose delays are all 0): on the axis also
    by those slope forms."""
    from . import certify_delay
    system = certify_delay._System(flint, rows, [], [])
    if discrete:
        return _clear(flint, *_on_circle(flint, system.value, system.slope), math.pi, finest, budget)
    return _clear(flint, *certify_delay.on_axis(system), certify_delay.root_radius(flint, rows, []), finest, budget,
                  _centred_on_axis(flint, system, centred, []) if centred is not None else None)


def _gain_spread(flint, middle: list, slopes: list, delays: list[float], offset):
    """``spread(box)``: an enclosure of det Δ(λ; g) − det Δ(λ; m) for λ in the complex ball
    ``box`` and every gain g of G = m + ``offset``: the slope of the determinant
    (:func:`determinant_slope`) of the entries Δ(λ; m) of the system ``middle`` at the midpoint
    (a :class:`derive.certify_delay._System`) with their slopes −A0'(G) − Σ A_k'(G) e^{−λτ_k}
    (``slopes``: the folded derivative matrices over G), times G − m. Where the ball Δ(λ; G)
    loses the dependency of the entries on the gain, this form shrinks quadratically with G."""
    derivative0, derivatives = slopes[0], slopes[1]
    size = len(derivative0)

    def spread(box):
        entries = middle.delta(box).tolist()
        rows = [[-flint.acb(x) for x in row] for row in derivative0]
        for a, tau in zip(derivatives, delays):
            decay = (-box * flint.arb(tau)).exp()
            rows = [[rows[i][j] - a[i][j] * decay for j in range(size)] for i in range(size)]
        pairs = [[(entries[i][j], rows[i][j]) for j in range(size)] for i in range(size)]
        return determinant_slope(pairs, offset) * offset
    return spread


def _on_axis_centred(flint, system, a: float, b: float):
    """An enclosure of det Δ(iω) for ω in [a, b]: det Δ(iω_m) + s·([a, b] − ω_m), ω_m the
    midpoint, s the slope of the determinant (:func:`determinant_slope`) of the entries
    Δ(iω_m) with their derivatives i(I + Σ τ_k A_k e^{−iωτ_k}) over [a, b]. Where the ball
    determinant of a box matrix overestimates (cooperating, 6 states: ±212 beside |det| = 16
    on a piece 0.1 wide), this one shrinks quadratically with the piece."""
    middle, box = 0.5 * (a + b), flint.arb(a).union(flint.arb(b))
    at, over = flint.acb(0, middle), flint.acb(0, box)
    entries = system.delta(at).tolist()
    rate = system.eye
    for matrix, tau in zip(system.mats, system.taus):
        rate = rate + matrix * (tau * (-over * tau).exp())
    rate = (rate * flint.acb(0, 1)).tolist()
    pairs = [[None if x.is_zero() and d.is_zero() else (x, d) for x, d in zip(row, rates)]
             for row, rates in zip(entries, rate)]
    return system.value(at) + determinant_slope(pairs, box - middle) * (box - middle)


def _centred_on_axis(flint, system, centred: tuple | None, taus: list) -> Callable[[float, float], bool]:
    """``proves(a, b)``: whether det Δ(iω) ≠ 0 for ω in [a, b] and every gain of the piece by the
    slope forms: :func:`_on_axis_centred` of the ball ``system``, or with ``centred`` (the outputs
    at the gain's midpoint m, their derivatives in the gain over G, G − m; ``taus`` their delays)
    that of the system at m plus the gain's spread (:func:`_gain_spread`)."""
    from . import certify_delay
    if centred is None:
        def proves(a, b):
            return _excludes(_on_axis_centred(flint, system, a, b))
        return proves
    middle, derivatives, offset = centred
    a0, mats, delays = certify_delay._folded(flint, middle, taus)
    d0, d_mats, _ = certify_delay._folded(flint, derivatives, taus)
    at_middle = certify_delay._System(flint, a0, mats, delays)
    spread = _gain_spread(flint, at_middle, (d0, d_mats), delays, offset)

    def proves(a, b):
        box = flint.acb(0, flint.arb(a).union(flint.arb(b)))
        return _excludes(_on_axis_centred(flint, at_middle, a, b) + spread(box))
    return proves


def _excludes(ball) -> bool:
    return bool(ball.is_finite() and not ball.contains(0))


def delay_crosses_not(flint, outputs: list, taus, finest: float, budget: Budget, centred: tuple | None = None) -> bool:
    """Whether no delay system of the ball matrices ``outputs`` (A0, A1, … with ``taus``) has a
    root on the imaginary axis: det Δ(iω) ≠ 0 for ω in [0, R], R the root bound of
    :func:`derive.certify_delay.root_radius` over the balls (no root with Re λ ≥ 0 beyond it),
    each piece by the enclosures of :func:`derive.certify_delay.excludes_zero` or the comparison
    with det(λI − A0) (:func:`derive.certify_delay.compared`), from the pieces of
    :func:`derive.certify_delay.axis_pieces` (the phase of the delays resolved); ``centred``:
    (the ball matrices at the piece's midpoint m, their derivatives in the gain over it, G − m),
    then also det Δ(iω; m) + the gain's spread (:func:`_gain_spread`)."""
    from . import certify_delay
    a0, mats, delays = certify_delay._folded(flint, outputs, list(taus))
    if not mats:
        if centred is not None:  # every delay 0: the folded A0 at m and its derivative
            middle, derivatives, offset = centred
            centred = ([certify_delay._folded(flint, middle, list(taus))[0]],
                       [certify_delay._folded(flint, derivatives, list(taus))[0]], offset)
        return matrix_crosses_not(flint, a0, False, finest, budget, centred)
    system = certify_delay._System(flint, a0, mats, delays)
    radius = certify_delay.root_radius(flint, a0, mats)
    if not math.isfinite(radius):
        return False
    free = certify_delay._rank_bound(mats)
    step = math.pi / (4.0 * sum(delays) * max(free, 1))
    pieces = certify_delay.axis_pieces(radius, step, geometric=bool(free))
    if len(pieces) > min(AXIS_BUDGET, budget.left):
        return False
    image, slope = certify_delay.on_axis(system)
    centred_form = _centred_on_axis(flint, system, centred, list(taus))

    def proves(a, b):
        return (certify_delay.excludes_zero(flint, image, slope, a, b)
                or certify_delay.compared(system, a, b, free) is not None or centred_form(a, b))
    return _nonzero_on(proves, pieces, finest * radius, budget)


def _start_stable(flint, evaluate, kind: str, lo: float, pade: tuple | None, taus) -> bool:
    """Whether the verdict at ``lo`` itself is proven stable in balls: the criterion on the point
    ball, or for an exact delay method the certified count of :func:`derive.certify_delay.exact_delay`."""
    at = flint.arb(lo)
    if kind != "delay":
        return piece_verdict(flint, kind, coefficients(flint, kind, evaluate(at, BITS), pade))[0] is True
    import numpy as np

    from . import certify_delay
    outputs = evaluate(at, BITS)
    delayed = [np.array([[float(x.mid()) for x in row] for row in a]) for a, tau in zip(outputs[1:], taus) if tau]
    rank = int(np.linalg.matrix_rank(np.vstack(delayed))) if delayed else 0
    found = certify_delay.exact_delay(lambda bits: evaluate(at, bits), list(taus), [], rank)
    return found is not None and found.stable is True


def _crosses_not(flint, kind: str, outputs: list, pade: tuple | None, taus, finest: float, budget: Budget,
                 centred: Callable[[], tuple] | None = None) -> bool:
    """Whether no root reaches the boundary of the stable region for any gain of the piece (not for a
    Padé method: the boundary of its realization, 12–20 states for [1/2] … [2/2] of a 4-state system,
    costs about 0.5 s per piece in balls; its criterion alone decides)."""
    if kind == "delay":
        return delay_crosses_not(flint, outputs, taus, finest, budget, centred() if centred else None)
    if kind in ("eigenvalues", "map"):  # the slope forms of a state matrix's det (8 states: 2^8 subsets) cost too much
        return matrix_crosses_not(flint, outputs[0], kind == "map", finest, budget)
    return polynomial_crosses_not(flint, coefficients(flint, kind, outputs, pade), kind == "schur", finest, budget)


def _piece(flint, kind: str, outputs: list, pade, evaluate, slopes, box, at: float) -> tuple[bool | None, str]:
    """:func:`piece_verdict` on the ball ``outputs`` over the piece ``box``, and where it does not
    decide and ``slopes`` is given, the Routh column in slope form about ``at``
    (:func:`_routh_column` of the coefficients, or of the characteristic polynomial of the
    matrix, :func:`_charpoly_slopes`: all positive, the piece is stable; it never rejects one)."""
    coeffs = coefficients(flint, kind, outputs, pade)
    verdict, why = piece_verdict(flint, kind, coeffs)
    if verdict is not None or slopes is None or kind not in CENTRED or len(coeffs) < 2:
        return verdict, why
    found = _slopes_or_none(slopes, box)
    if found is None:
        return verdict, why
    offset = box - at
    if kind == "eigenvalues":
        middle = evaluate(flint.arb(at), BITS)[0]
        pairs = _charpoly_slopes([[(x, d.slope) for x, d in zip(row, rates)] for row, rates in zip(middle, found[0])],
                                 offset)
    else:
        middle = certify._flat(evaluate(flint.arb(at), BITS))[-len(coeffs):]
        if certify._sign(middle[0]) is None:
            return verdict, why
        pairs = _pairs(middle, _duals(found)[-len(coeffs):])
    column = _routh_column(pairs, offset)
    if column is not None and all(certify._sign(r) == 1 for r in column):
        return True, ""
    return verdict, why


def _charpoly_slopes(rows: list, offset) -> list:
    """The coefficients 1, c1, …, cn of det(λI − A) (highest power first) in slope form, ``rows``
    the matrix A in slope form (a(m), s_a) as for :func:`_routh_column`: Faddeev–LeVerrier,
    M_k = A·M_{k−1} + c_{k−1}·I, c_k = −tr(A·M_k)/k (products by :func:`_slope_product`, n³ a
    step). The characteristic polynomial of the ball matrix loses the dependency of the entries
    on the gain; this form keeps it to first order."""
    size = len(rows)

    def times(left, right):
        result = []
        for i in range(size):
            row = []
            for j in range(size):
                total = (0 * offset, 0 * offset)
                for k in range(size):
                    term = _slope_product(left[i][k], right[k][j], offset)
                    total = (total[0] + term[0], total[1] + term[1])
                row.append(total)
            result.append(row)
        return result

    zero = (0 * offset, 0 * offset)
    found, applied = [(0 * offset + 1, zero[1])], [[zero] * size for _ in range(size)]  # A·M_0 = 0
    for k in range(1, size + 1):
        c = found[-1]
        current = [[(x[0] + c[0], x[1] + c[1]) if i == j else x for j, x in enumerate(row)]
                   for i, row in enumerate(applied)]  # M_k = A·M_{k−1} + c_{k−1}·I
        applied = times(rows, current)
        diagonal = [row[i] for i, row in enumerate(applied)]
        total = (sum((x[0] for x in diagonal), zero[0]), sum((x[1] for x in diagonal), zero[1]))
        found.append((-total[0] / k, -total[1] / k))
    return found


def _centred(flint, evaluate, slopes, box, at: float) -> Callable[[], tuple | None]:
    """(the outputs at ``at``, their derivatives in the gain over ``box``, ``box`` − ``at``),
    evaluated when asked for."""
    def made() -> tuple | None:
        found = _slopes_or_none(slopes, box)
        if found is None:
            return None
        derivatives = [[[x.slope for x in row] for row in matrix] for matrix in found]
        return evaluate(flint.arb(at), BITS), derivatives, box - at
    return made


def _slopes_or_none(slopes, box) -> list | None:
    """``slopes(box)``, or None where the duals cannot evaluate the function (the plain balls still decide)."""
    from . import balls
    try:
        return slopes(box, BITS)
    except balls.NotStraightLine:
        return None


def cover(evaluate: Callable[[object, int], list], kind: str, lo: float, hi: float, pade: tuple | None = None,
          taus=(), max_pieces: int = MAX_PIECES, max_depth: int = MAX_DEPTH,
          slopes: Callable[[object, int], list] | None = None) -> IntervalProof:
    """The certificate that every gain of [``lo``, ``hi``] is stable: ``evaluate(gain, bits)``
    returns the outputs of the generated function in balls with the gain the ball ``gain``
    (``taus``: the delays of a delay system, ``pade``: (m, n, delays) of a Padé method).
    The pieces are decided from ``lo`` upwards: by the criterion on the balls
    (:func:`piece_verdict`, not for an exact delay method), else, where the verdict at ``lo``
    is proven stable and every piece below was accepted, by proving that no root reaches the
    boundary for any gain of the piece (:func:`polynomial_crosses_not`,
    :func:`delay_crosses_not`: the roots move continuously with the gain and none comes from
    infinity, so the piece stays stable from its stable lower end); an undecided piece is halved.
    ``slopes(gain, bits)``: the same outputs as duals with their derivative in the gain over
    the ball ``gain`` (where given, an undecided piece is tried again with the mean-value
    form of its Routh column, :func:`_routh_column`).
    The cover stops at the first piece proven not stable (an unstable window, ``unstable``) or
    at the piece count cap; a piece still undecided at the depth cap (or at adjacent doubles:
    a verdict change inside) is kept as ``undecided`` and the cover goes on above it, so that
    a window beyond a change is still found."""
    from . import balls
    flint = _flint()
    stack, used, deepest, left, budget = [(lo, hi, 0)], 0, 0, None, Budget(BOUNDARY_BUDGET)
    with balls.precision(BITS):
        try:
            start = _start_stable(flint, evaluate, kind, lo, pade, taus)
        except balls.NotStraightLine as error:
            return not_proven(lo, hi, f"the generated function cannot be evaluated in balls ({error})")
        except balls.Ambiguous:
            start = False
        if kind == "delay" and not start:
            return not_proven(lo, hi, f"the verdict at {lo!r} is not proven stable in balls")
        while stack and used < max_pieces:
            a, b, depth = stack.pop()
            used += 1
            deepest = max(deepest, depth)
            try:
                box = flint.arb(a).union(flint.arb(b))
                outputs = evaluate(box, BITS)
                verdict, why = ((None, "det Delta(i omega) is not proven nonzero on the axis") if kind == "delay"
                                else _piece(flint, kind, outputs, pade, evaluate, slopes, box, a + 0.5 * (b - a)))
                if verdict is None and start and left is None and kind != "pade":
                    width = (b - a) / max(abs(a), abs(b))
                    if _crosses_not(flint, kind, outputs, pade, taus, max(2.0 ** -60, FINEST * width), budget,
                                    _centred(flint, evaluate, slopes, box, a + 0.5 * (b - a)) if slopes else None):
                        verdict = True
            except balls.Ambiguous as error:
                verdict, why = None, f"a case of the generated function is not decided ({error})"
            except balls.NotStraightLine as error:
                return not_proven(lo, hi, f"the generated function cannot be evaluated in balls ({error})")
            if verdict is True:
                continue
            if verdict is False:
                return IntervalProof(False, lo, hi, used, deepest,
                                     f"no gain in [{a!r}, {b!r}] is stable ({why}): an unstable window below the edge"
                                     + (f"; {left[1]}" if left else ""), unstable=(a, b),
                                     undecided=left[0] if left else None)
            mid = a + 0.5 * (b - a)
            if depth >= max_depth or not a < mid < b:
                # a verdict change (or a case) inside: not proven; the pieces above may still show a window
                cap = "the halving depth cap" if depth >= max_depth else "adjacent doubles"
                left = left or ((a, b), f"[{a!r}, {b!r}] is left undecided at {cap} ({why})")
                continue
            stack.extend([(mid, b, depth + 1), (a, mid, depth + 1)])
    if stack:
        a, b, _ = stack[-1]
        left = left or ((a, b), f"[{a!r}, {b!r}] is left undecided at the piece count cap"
                                + (" (the boundary budget spent)" if budget.left < 0 else ""))
    if left:
        return IntervalProof(False, lo, hi, used, deepest, f"{left[1]}; {used} pieces, {deepest} halvings deep",
                             undecided=left[0])
    return IntervalProof(True, lo, hi, used, deepest)
