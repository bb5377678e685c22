"""Certified verdicts of retarded delay systems x' = A0 x + Σ_i A_i x(t − τ_i) in ball
arithmetic (Arb through python-flint), where the double engine of :mod:`derive.spectral`
leaves the exact-delay verdict undecided, and of their Padé approximations. Knows no
model.

The data are the matrices of the generated function evaluated in balls
(:mod:`derive.balls`: every entry encloses the exact value of the model's expression at
the double inputs) and the delays, exact as the doubles they are. With
f(λ) = det Δ(λ), Δ(λ) = λI − A0 − Σ A_i e^{−λτ_i} (real A_i: f(λ̄) = f(λ)‾):

- **Unstable**: a root in the open right half-plane, proven by the Krawczyk test on a
  box X around a root the engine refined (first improved by Newton at the working
  precision): K = z − y f(z) + (1 − y f'(X))(X − z) ⊂ interior(X), y ≈ 1/f'(z), proves
  exactly one zero of f in X (Krawczyk's operator for an analytic scalar function: f'
  over the convex box X encloses every difference quotient of f in X), and X lies
  right of the axis. Or the certified count below is positive.
- **Stable**: no root in the closed right half-plane, proven by the argument principle
  on the boundary of the half-disk {Re λ ≥ 0, |λ| ≤ R} (:func:`root_radius`: no root
  with Re λ ≥ 0 has |λ| ≥ R). By the symmetry f(λ̄) = f(λ)‾ the count N of roots inside
  is the change of arg f along its upper half divided by π, i.e. Stépán's formula
  N = n/2 + (Arg g(iR) − Δ_[0,R] arg f(iω))/π, g(λ) = f(λ)/λⁿ (on the arc g lies in the
  open right half-plane, so its change there is the principal-argument difference; g(R)
  is real positive). The segment [0, R] is split into pieces [a, b] on each of which an
  enclosure of f over the whole box i[a, b] (the ball image, else the mean-value form
  f(iω_m) + f'(i[a, b])·(i[a, b] − iω_m)) excludes 0: then f(iω) stays in that convex
  set, an open half-plane through 0 holds it, f has no zero on the piece and its arg
  changes there by Arg(f(ib)/f(ia)) exactly. Pieces whose enclosure contains 0 are halved
  (adaptively); the sum is a ball, and N is the one integer in it.

Each decision escalates in precision (:data:`PRECISIONS`), the generated function
re-evaluated each time, with at most :data:`MAX_PIECES` box evaluations per precision.
A piece no wider than :func:`axis_width` (relative: 16 units of the working precision, so
each escalation narrows it) whose image still contains 0 means a root on, or within about
that width of, the imaginary axis: the verdict is undecided at that precision and says so.
A root next to the axis (a real root at −4e-14 where a small gain leaves the free
translation nearly free) is thus decided once the pieces around it are narrower than its
distance: the box image of f over such a piece excludes 0. python-flint is imported only
here, and only when a decision escalates.
"""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import certify, pade, spectral
from .certify import Certified

PRECISIONS = (53, 106, 212, 424)
"""Bits of the ball arithmetic, tried in turn until the verdict is decided."""
MAX_PIECES = 40_000
"""Box evaluations of det Δ along the imaginary axis per precision at most; a contour
that needs more (a long delay times a large root bound) leaves the verdict undecided."""
AXIS_ULPS = 16.0
"""A piece of the axis no wider than this many units 2^-bits of the working precision times
max(1, ω) (:func:`axis_width`) whose image still contains 0 is not split further: a root
lies on or within about that width of the axis (or the precision cannot tell)."""
ARC = 0.8
"""R = R0 / (ARC · sin(π/2n)): on the arc the eigenvalues of M(λ)/λ stay below ARC · sin(π/2n)."""
TOO_LONG = "the certified contour needs more than"
"""How the reason of a contour that exceeds :data:`MAX_PIECES` begins (from its first pieces, or
having used them up); the escalation stops there."""
KRAWCZYK_CANDIDATES = 4
"""The rightmost engine roots right of the axis tried by the Krawczyk test."""


def axis_width(bits: int) -> float:
    """The relative width below which a piece of the axis whose image contains 0 is not
    split at ``bits`` of precision: :data:`AXIS_ULPS` · 2^-bits (1.8e-15 at 53 bits,
    2.7e-127 at 424). Narrower than the distance of a root from the axis, the ball image
    of det Δ over the piece excludes 0 as soon as the balls are tight enough, which the
    escalation of precision provides; the floor only bounds the work (about ``bits``
    halvings of the piece next to a root on the axis)."""
    return AXIS_ULPS * 2.0 ** -bits


def _flint():
    import flint  # noqa: PLC0415 -- only when escalating (the fast path stays light)
    return flint


def _up(x: float) -> float:
    return math.nextafter(x, math.inf)


def _folded(flint, matrices: list, taus: list[float]) -> tuple[list, list, list[float]]:
    """A0 with every zero-delay term folded in (x(t − 0) = x(t)), as in the double engine,
    and the delayed terms (ball matrices as lists of rows of arb)."""
    a0 = [list(row) for row in matrices[0]]
    mats, delays = [], []
    for a, tau in zip(matrices[1:], taus):
        if tau == 0.0:
            a0 = [[x + y for x, y in zip(r, s)] for r, s in zip(a0, a)]
        else:
            mats.append(a)
            delays.append(float(tau))
    return a0, mats, delays


def folded(evaluate, taus):
    """``evaluate`` (the ball matrices A0, A1, … at a precision) with every delay 0: the
    single matrix A0 + Σ A_i of the delay-free system, as the first output."""
    def evaluate_folded(bits):
        outputs = evaluate(bits)
        a0, _, _ = _folded(_flint(), outputs, [0.0] * len(taus))
        return [a0]
    return evaluate_folded


def root_radius(flint, a0, mats) -> float:
    """A double R such that det Δ(λ) ≠ 0 for Re λ ≥ 0, |λ| ≥ R, and g(λ) = f(λ)/λⁿ has
    Re g > 0 there.

    Proof: with M(λ) = A0 + Σ A_i e^{−λτ_i}, Δ(λ) = λ(I − M(λ)/λ). For Re λ ≥ 0,
    |e^{−λτ_i}| = e^{−τ_i Re λ} ≤ 1, so for any positive diagonal S
    ‖S⁻¹M(λ)S‖∞ ≤ R0 = ‖S⁻¹A0S‖∞ + Σ ‖S⁻¹A_iS‖∞ (S from :func:`spectral.balancing`,
    the norms computed as upper bounds in balls). Every eigenvalue μ of M(λ)/λ then has
    |μ| ≤ ρ = R0/|λ| ≤ ARC·sin(π/2n) < sin(π/2n) for |λ| ≥ R = R0/(ARC·sin(π/2n)); so
    I − M/λ is invertible (no root), and each eigenvalue 1 − μ of it has
    |arg(1 − μ)| ≤ arcsin ρ < π/2n, whence |arg g| < n·π/2n = π/2."""
    n = len(a0)
    total = np.abs(np.array([[float(x.mid()) for x in row] for row in a0]))
    for a in mats:
        total = total + np.abs(np.array([[float(x.mid()) for x in row] for row in a]))
    scale = [flint.arb(float(s)) if np.isfinite(s) and s > 0 else flint.arb(1) for s in spectral.balancing(total)]

    r0 = _norm(flint, a0, scale)
    for a in mats:
        r0 += _norm(flint, a, scale)
    radius = r0 / (ARC * flint.arb(math.pi / (2 * n)).sin())
    upper = float(radius.upper())
    return _up(max(upper, 1e-300)) if math.isfinite(upper) else math.inf


def _norm(flint, a, scale):
    """An upper bound (an exact arb) of ‖S⁻¹AS‖∞ for the ball matrix ``a`` (rows of arb or
    acb), S = diag(``scale``): the largest upper end of the row sums (exact balls compare
    exactly; the largest of overlapping balls would not be proven)."""
    n = len(a)
    return max(sum((abs(a[i][j]) * scale[j] / scale[i] for j in range(n)), flint.arb(0)).upper() for i in range(n))


class _System:
    """det Δ and its derivative in balls at a precision."""

    def __init__(self, flint, a0, mats, taus):
        self.flint = flint
        self.n = len(a0)
        self.a0 = flint.acb_mat([[flint.acb(x) for x in row] for row in a0])
        self.mats = [flint.acb_mat([[flint.acb(x) for x in row] for row in a]) for a in mats]
        self.taus = [flint.arb(t) for t in taus]
        self.eye = flint.acb_mat([[flint.acb(int(i == j)) for j in range(self.n)] for i in range(self.n)])

    def delta(self, lam):
        d = self.eye * lam - self.a0
        for a, tau in zip(self.mats, self.taus):
            d = d - a * (-lam * tau).exp()
        return d

    def value(self, lam):
        return self.delta(lam).det()

    def slope(self, lam):
        """f'(λ) = Σ_j det(Δ with column j replaced by column j of Δ'), Δ' = I + Σ τ_i A_i e^{−λτ_i}."""
        d = self.delta(lam).tolist()
        dd = self.eye
        for a, tau in zip(self.mats, self.taus):
            dd = dd + a * (tau * (-lam * tau).exp())
        dd = dd.tolist()
        total = self.flint.acb(0)
        for j in range(self.n):
            rows = [[dd[i][k] if k == j else d[i][k] for k in range(self.n)] for i in range(self.n)]
            total += self.flint.acb_mat(rows).det()
        return total


def _krawczyk(system: _System, guess: complex):
    """The enclosure (a box right of the axis) of a root of f near ``guess`` proven by
    the Krawczyk test, or None."""
    flint = system.flint
    z = flint.acb(guess.real, guess.imag)
    for _ in range(8):  # Newton at the working precision, on the midpoints
        step = system.value(z) / system.slope(z)
        if not step.is_finite():
            return None
        z = flint.acb(z.mid() - step.mid())
    z = z.mid()
    size = max(1.0, abs(complex(float(z.real), float(z.imag))))
    radius = min(0.5 * float(z.real), 1e-6 * size)
    if not radius > 0:
        return None
    for _ in range(12):
        box = flint.acb(flint.arb(z.real, radius), flint.arb(z.imag, radius))
        inner = flint.acb(flint.arb(z.real, 0.9 * radius), flint.arb(z.imag, 0.9 * radius))
        fz, dz = system.value(z), system.slope(z)
        if fz.is_finite() and dz.is_finite() and not dz.contains(0):
            y = 1 / dz.mid()  # any fixed y: K = z − y f(z) + (1 − y f'(X))(X − z)
            k = z - y * fz + (1 - y * system.slope(box)) * (box - z)
            if inner.contains(k) and box.real > 0:
                return k
        radius *= 0.25
        if radius < 1e-3 * 2.0 ** -system.flint.ctx.prec * size:
            return None
    return None


def _rank_bound(mats) -> int:
    """An upper bound of rank(Σ A_i z_i) for all z_i: the rows, or the columns, that are
    not exactly 0 in some A_i (exact zeros of the balls), whichever are fewer."""
    if not mats:
        return 0
    n = len(mats[0])
    rows = sum(1 for i in range(n) if any(not a[i][j].is_zero() for a in mats for j in range(n)))
    cols = sum(1 for j in range(n) if any(not a[i][j].is_zero() for a in mats for i in range(n)))
    return min(rows, cols)


def _tail_change(system: _System, a: float, b: float, at, free):
    """The change of arg f(iω) over [a, b] proven by the comparison with p0(λ) = det(λI − A0)
    (no oscillation of e^{−iωτ} to resolve), or None.

    Proof: let X = i[a, b] (a box) and R(λ) = (λI − A0)⁻¹. If R(X) is finite in balls, λI − A0
    is invertible for every λ in X, so p0 ≠ 0 there and f = p0 · q with
    q(λ) = det(I − E), E = R(λ) Σ A_i e^{−λτ_i}. E has rank ≤ r (:func:`_rank_bound`), so at
    most r eigenvalues ε_k ≠ 0, each |ε_k| ≤ ‖S⁻¹ES‖∞ ≤ κ = Σ_i ‖S⁻¹R(X)A_iS‖∞ (|e^{−iωτ_i}| = 1,
    S any positive diagonal): |q − 1| = |Π(1 − ε_k) − 1| ≤ Π(1 + |ε_k|) − 1 ≤ (1 + κ)^r − 1.
    Where that is < 1, q stays in the open disk |q − 1| < 1 ⊂ {Re q > 0} on the piece: f has
    no zero there and arg q changes by Arg q(ib) − Arg q(ia) exactly. And
    d/dω arg p0(iω) = Im(i tr R(iω)) = Re tr R(iω), so |Δ arg p0| ≤ (b − a)·|Re tr R(X)|; where
    that is < π, Δ arg p0 = Arg(p0(ib)/p0(ia)) (both lie in (−π, π] and differ by a multiple
    of 2π). Then Δ arg f = Arg(p0(ib)/p0(ia)) + Arg q(ib) − Arg q(ia)."""
    flint = system.flint
    resolvent = compared(system, a, b, free)
    if resolvent is None:
        return None
    speed = (flint.arb(b) - flint.arb(a)) * abs(resolvent.trace().real)
    if not speed < flint.arb.pi():
        return None
    (fa, pa), (fb, pb) = at(a), at(b)
    change = (pb / pa).arg() + (fb / pb).arg() - (fa / pa).arg()
    return change if change.is_finite() and change.rad() < 0.1 else None


def compared(system: _System, a: float, b: float, free: int):
    """The resolvent (λI − A0)⁻¹ over the box X = i[a, b] where the comparison with
    p0(λ) = det(λI − A0) proves f = p0·q with |q − 1| < 1 on X, (1 + κ)^r − 1 < 1
    (:func:`_tail_change`: f has no zero on X), else None."""
    flint = system.flint
    if free == 0:
        return None
    box = flint.acb(0, flint.arb(a).union(flint.arb(b)))
    try:
        resolvent = (system.eye * box - system.a0).inv()
    except ZeroDivisionError:
        return None
    parts = [resolvent * m for m in system.mats]
    n = system.n
    total = np.zeros((n, n))
    for k in parts:
        total = total + np.abs(np.array([[complex(float(k[i, j].real.mid()), float(k[i, j].imag.mid()))
                                          for j in range(n)] for i in range(n)]))
    scale = [flint.arb(float(s)) if np.isfinite(s) and s > 0 else flint.arb(1) for s in spectral.balancing(total)]
    kappa = flint.arb(0)
    for k in parts:
        kappa += _norm(flint, k.tolist(), scale)
    return resolvent if (1 + kappa) ** free - 1 < 1 else None


def _count(system: _System, taus: list[float], radius: float, ranks: int, free: int | None = None):
    """The certified count of roots in the closed right half-disk of radius ``radius``:
    (N, "") with N an integer, or (None, why). ``free`` bounds the rank of the delayed terms
    (:func:`_rank_bound`; None: no comparison with p0).

    The segment [0, R] starts as the pieces [R/2, R], [R/4, R/2], … down to the phase step
    π/(4 Σ τ · ranks), then [0, that]. A piece is accepted whole where its arg change is
    proven, by the ball image of f over the box (narrow pieces first) or by the comparison
    with p0 (:func:`_tail_change`, wide pieces first: the stretch where the delayed terms are
    small next to λI − A0, e.g. up to a stiff mode of A0 at 1e9, becomes a few pieces);
    otherwise it is halved."""
    flint = system.flint
    n = system.n
    rate = max(sum(t for t in taus) * max(ranks, 1), 1e-300)
    step = math.pi / (4.0 * rate)
    if not math.isfinite(radius):
        return None, f"{TOO_LONG} {MAX_PIECES} pieces (root bound {radius:.3g} times the delays)"
    reach = radius if free is None else _comparison_reach(system, radius, free)
    if max(8, math.ceil(reach / step)) > MAX_PIECES:
        return None, (f"{TOO_LONG} {MAX_PIECES} pieces (root bound {radius:.3g}, the comparison with "
                      f"det(lambda I - A0) failing up to about {reach:.3g}, times the delays)")
    points: dict[float, object] = {}
    factors: dict[float, tuple] = {}

    def value(omega: float):
        if omega not in points:
            points[omega] = system.value(flint.acb(0, omega))
        return points[omega]

    def split(omega: float):
        """f(iω) and p0(iω)."""
        if omega not in factors:
            factors[omega] = (value(omega), (system.eye * flint.acb(0, omega) - system.a0).det())
        return factors[omega]

    stack = axis_pieces(radius, step, geometric=free is not None)  # popped from the top of the segment down
    total = flint.arb(0)
    used = 0
    while stack:
        a, b = stack.pop()
        used += 1
        if used > MAX_PIECES:
            return None, (f"{TOO_LONG} {MAX_PIECES} box evaluations at {flint.ctx.prec} bits (no precision shortens "
                          "it: the verdict stays undecided)")
        change = None
        narrow = b - a <= 4 * step
        if narrow:
            change = _box_change(system, a, b, value)
        if change is None and free:
            change = _tail_change(system, a, b, split, free)
        if change is None and not narrow:
            change = _box_change(system, a, b, value)
        if change is not None:
            total += change
            continue
        mid = 0.5 * (a + b)
        if b - a <= axis_width(flint.ctx.prec) * max(1.0, b) or not a < mid < b:
            return None, (f"a root lies on or within {b - a:.3g} of the imaginary axis near {mid:.6g}j "
                          f"(det Delta(i omega) is not separated from 0 there at {flint.ctx.prec} bits)")
        stack.extend([(mid, b), (a, mid)])
    end = flint.acb(0, radius)
    g = value(radius) / end ** n
    if not (g.real > 0):
        return None, f"det Delta(i R)/(i R)^n is not proven right of 0 at R = {radius:.6g}"
    count = flint.arb(n) / 2 + (g.arg() - total) / flint.arb.pi()
    found = count.unique_fmpz() if count.rad() < 0.25 else None
    if found is None:
        return None, f"the winding count {count.str(5)} holds no unique integer at {flint.ctx.prec} bits"
    return int(found), ""


def axis_pieces(radius: float, step: float, geometric: bool = True) -> list[tuple[float, float]]:
    """The first pieces (a, b) of the segment [0, ``radius``] from 0 upwards: [R/2, R],
    [R/4, R/2], … down to 8 phase steps ``step`` (``geometric``), then pieces of about one step
    down to 0; without ``geometric`` uniform pieces of about one step (at least 8)."""
    ends = [radius]
    while ends[-1] / 2 > 8 * step and len(ends) < 2000:
        ends.append(ends[-1] / 2)
    if not geometric:
        first = max(8, math.ceil(radius / step))
        ends = [radius * k / first for k in range(first, 0, -1)]
    else:
        first = max(8, math.ceil(ends[-1] / step))
        ends += [ends[-1] * k / first for k in range(first - 1, 0, -1)]
    ends.append(0.0)
    return list(zip(ends[1:], ends[:-1]))[::-1]


def _comparison_reach(system: _System, radius: float, free: int, points: int = 64) -> float:
    """An estimate in double (not a proof: it only decides when to give up early) of the ω
    below which :func:`_tail_change` fails: the largest of ``points`` geometric samples in
    [1e-9 R, R] where (1 + κ)^r − 1 ≥ 1 with κ from the double resolvent (unbalanced ∞-norms
    times 0.5, so that it errs towards trying)."""
    n = system.n
    a0 = np.array([[complex(float(x.real.mid()), float(x.imag.mid())) for x in row] for row in system.a0.tolist()])
    mats = [np.array([[complex(float(x.real.mid()), float(x.imag.mid())) for x in row] for row in m.tolist()])
            for m in system.mats]
    omega = np.geomspace(radius, 1e-9 * radius, points)
    with np.errstate(all="ignore"):
        try:
            resolvent = np.linalg.inv(1j * omega[:, None, None] * np.eye(n) - a0)
        except np.linalg.LinAlgError:
            return radius
        kappa = 0.5 * sum(np.abs(resolvent @ m).sum(axis=-1).max(axis=-1) for m in mats)
    failing = ~((1 + kappa) ** free - 1 < 1)
    return float(omega[np.argmax(failing)]) if failing.any() else 0.0


def excludes_zero(flint, image, slope, a: float, b: float, point=None) -> bool:
    """Whether an enclosure of F(t) over t in [a, b] excludes 0 (:func:`_box_change`): the ball
    image ``image(box)``, or the mean-value form F(t_m) + F'([a, b])·([a, b] − t_m), ``slope(box)``
    an enclosure of F' (next to a zero the ball image of a determinant overestimates by a factor
    of about a hundred, the mean-value form by little); ``point(t)``: F at a double t (a cache),
    else ``image``."""
    box = flint.arb(a).union(flint.arb(b))
    found = image(box)
    if found.is_finite() and not found.contains(0):
        return True
    middle = 0.5 * (a + b)
    if not a < middle < b:
        return False
    found = (point(middle) if point else image(flint.arb(middle))) + slope(box) * (box - middle)
    return bool(found.is_finite() and not found.contains(0))


def on_axis(system: _System):
    """(image, slope) of f(iω) for :func:`excludes_zero`: f over i·t and d/dω f(iω) = i f'(iω)."""
    flint = system.flint
    return (lambda t: system.value(flint.acb(0, t)),
            lambda t: system.slope(flint.acb(0, t)) * flint.acb(0, 1))


def _box_change(system: _System, a: float, b: float, value):
    """The change of arg f(iω) over [a, b] where an enclosure of f over the whole box X = i[a, b]
    excludes 0 (f then stays in that convex set, an open half-plane through 0 holds it, and its
    arg changes by Arg(f(ib)/f(ia)) exactly), else None. The enclosure: the ball image f(X), or
    where that holds 0 the mean-value form f(iω_m) + f'(X)(X − iω_m) (ω_m the middle; f(z) −
    f(iω_m) = (z − iω_m) times the mean of f' on the segment, which lies in the convex box
    f'(X)): next to a root on the axis the ball image of the determinant overestimates by a
    factor of about a hundred, the mean-value form by little, so that far fewer pieces around
    the root are halved."""
    if not excludes_zero(system.flint, *on_axis(system), a, b, value):
        return None
    change = (value(b) / value(a)).arg()
    return change if change.is_finite() and change.rad() < 0.1 else None


def exact_delay(evaluate, taus, roots, ranks: int) -> Certified | None:
    """The certified verdict of the delay system whose matrices A0, A1, … are the outputs
    of ``evaluate`` (:func:`derive.balls.evaluator`) with delays ``taus`` (one per
    delayed matrix): unstable by a Krawczyk-proven root right of the axis (candidates the
    engine's ``roots``) or a positive certified count, stable by a certified count of 0 in
    the closed right half-disk beyond which no root lies (:func:`root_radius`), escalating
    in precision; ``ranks`` (the joint rank of the A_i in double) sizes the first pieces.
    None where the generated function cannot be evaluated in balls."""
    candidates = sorted((complex(z) for z in np.asarray(roots).ravel() if z.real > 0 and np.isfinite(z)),
                        key=lambda z: -z.real)[:KRAWCZYK_CANDIDATES]

    def decide_at(flint, outputs, bits):
        a0, mats, delays = _folded(flint, outputs, list(taus))
        system = _System(flint, a0, mats, delays)
        for z in candidates:
            box = _krawczyk(system, z)
            if box is not None:
                return Certified(False, {"Re of the root (Krawczyk)": certify._enclosure(box.real),
                                         "Im of the root (Krawczyk)": certify._enclosure(box.imag)}, bits), True
        radius = root_radius(flint, a0, mats)
        found, why = _count(system, delays, radius, ranks, _rank_bound(mats))
        if found is not None:
            return Certified(found == 0, {"roots in the closed right half-disk": (found, 0.0),
                                          "root bound R": (radius, 0.0)}, bits), True
        # the first pieces alone exceed the budget: no precision shortens the contour
        return (Certified(None, {"root bound R": (radius, 0.0)}, bits, why, boundary=why.startswith("a root lies on")),
                why.startswith(TOO_LONG))

    return certify._escalate_exact(evaluate, decide_at, PRECISIONS)


def _realization(flint, a0, mats, taus, m: int, n: int):
    """The state matrix (arb_mat) of the system with every delay replaced by its Padé
    [m/n] approximant R(λτ_i) = N/D, each delayed signal A_i x(t − τ_i) through n states
    per component of x (a controllable canonical realization of R(λτ_i)·I): its
    characteristic polynomial is det(λI − A0 − Σ A_i R(λτ_i)) · Π_i D̂(λτ_i)ⁿ (D̂ monic),
    i.e. that of :func:`derive.pade.pade_realization` times D̂(λτ_i)^{n − rank A_i}."""
    size = len(a0)
    num, den = pade.coefficients(m, n)
    num = num + [Fraction(0)] * (n - m)
    rows = size + n * size * len(mats)
    big = [[flint.arb(0) for _ in range(rows)] for _ in range(rows)]
    for i in range(size):
        for j in range(size):
            big[i][j] = a0[i][j]
    start = size
    for a, tau in zip(mats, taus):
        t = flint.arb(tau)
        den_l = [flint.arb(flint.fmpq(c.numerator, c.denominator)) * t ** k for k, c in enumerate(den)]
        num_l = [flint.arb(flint.fmpq(c.numerator, c.denominator)) * t ** k for k, c in enumerate(num)]
        alpha = [c / den_l[n] for c in den_l]
        beta = [c / den_l[n] for c in num_l]
        d = beta[n]
        c_out = [beta[k] - d * alpha[k] for k in range(n)]
        for i in range(size):
            for j in range(size):
                big[i][j] += d * a[i][j]
        for k in range(n):  # states z_k (each a copy of x's size): z_k' = z_{k+1}, z_{n-1}' = -Σ alpha z + x
            block = start + k * size
            for i in range(size):
                if k < n - 1:
                    big[block + i][block + size + i] = flint.arb(1)
                else:
                    big[block + i][i] = flint.arb(1)
                    for q in range(n):
                        big[block + i][start + q * size + i] = -alpha[q]
                for j in range(size):
                    big[i][block + j] += a[i][j] * c_out[k]
        start += n * size
    return flint.arb_mat(big)


def pade_exact(evaluate, taus, m: int, n: int, size: int) -> Certified | None:
    """The Padé verdict in balls from the realization :func:`_realization` (``size`` the
    states of x) built of the generated matrices in balls, escalating in precision:
    Liénard–Chipart on its characteristic polynomial (:func:`derive.certify.hurwitz_exact`),
    and where that does not decide, rigorous enclosures of its eigenvalues
    (:func:`derive.certify.spectrum_exact`). Its roots are those of the Padé
    characteristic function and the extra roots of D̂(λτ_i)^{n − rank A_i}, which all lie
    in the open left half-plane for m ≤ n ≤ m + 2 (the Padé approximants of e^{−s} are
    A-acceptable there, so D has no root with Re s ≥ 0: Wanner, Hairer & Nørsett, BIT 18
    (1978) 475): a root right of the axis is one of the Padé characteristic function, and
    all left prove it stable. None beyond (n > m + 2), or where the function cannot be
    evaluated in balls. Undecided results are never "on the boundary" here: the Hadamard
    scales of the minors at degree 20–50 are too loose to prove it."""
    if not 0 <= m <= n <= m + 2 or n < 1:
        return None
    flint = _flint()
    delayed = sum(1 for tau in taus if tau != 0.0)

    def realization(bits, then):
        from . import balls
        outputs = evaluate(bits)
        with balls.precision(bits):
            a0, mats, delays = _folded(flint, outputs, list(taus))
            return then(_realization(flint, a0, mats, delays, m, n) if mats else flint.arb_mat([list(r) for r in a0]))

    def coefficients(bits):
        poly = realization(bits, lambda matrix: matrix.charpoly())
        return [[poly[k] for k in range(poly.degree(), -1, -1)]]

    def entries(bits):
        return [realization(bits, lambda matrix: [[matrix[i, j] for j in range(matrix.ncols())]
                                                  for i in range(matrix.nrows())])]

    tried = None
    for result in (certify.hurwitz_exact(coefficients, size * (1 + n * delayed)),
                   certify.spectrum_exact(entries, discrete=False)):
        if result is not None and result.stable is not None:
            return result
        tried = result or tried
    return None if tried is None else Certified(None, tried.enclosures, tried.bits, tried.reason)
