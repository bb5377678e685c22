"""Certified verdicts by ball arithmetic with precision escalation (Arb through
python-flint), where the double-precision deciders of :mod:`derive.decide` leave a
verdict undecided. Knows no model.

The data are the outputs of a generated function, known to its declared accuracy
``rtol`` (:class:`derive.manifest.Accuracy`: per output, relative to its largest
entry). Each datum becomes a ball: its double value (exact as a binary rational) with
radius ``rtol`` times that size (a polynomial's coefficients are outputs of their
own; a matrix is one output), so that every enclosure below holds for every output
the declared accuracy allows. The same decision is then redone in balls
at :data:`PRECISIONS` bits until every deciding quantity has a sign; at ``rtol`` = 0
the polynomial criteria are decided exactly in rationals (``fmpq``). A quantity whose
ball still contains zero at the last precision is *on the boundary*: it lies within
the declared accuracy (or, at ``rtol`` = 0, within :data:`BOUNDARY` of its scale) of
zero, and the verdict is undecided with that enclosure.

- Hurwitz (Liénard–Chipart) and Schur–Cohn: the deciding quantities exactly on the
  double coefficients (rationals, ``fmpq``), each with a first-order data bound from
  its exact gradient with respect to the coefficients (no escalation needed: ``bits``
  0). The minors Δ_{n−1}, Δ_{n−3}, … of the Hurwitz matrix; the margins 1 − k_i² of
  the normalized recursion q = (p − k p*)/(z(1 − k²)).
- Eigenvalues and maps: rigorous enclosures of the spectrum of the ball matrix
  (``acb_mat.eig``, clusters with ``multiple=True``): every enclosure strictly left of
  the imaginary axis (inside the unit circle) is stable, one strictly right (outside)
  unstable.

Balls escalate in precision (eigenvalues); the polynomial criteria are exact.

Where the data are the model itself (``*_exact``: the generated function evaluated in
balls by :mod:`derive.balls`, every output entry enclosing the exact value of the
model's expression at the double inputs), the same criteria (Liénard–Chipart,
Schur–Cohn, spectrum enclosures) are decided on those balls, each at
:data:`PRECISIONS` bits with the function re-evaluated at that precision, until every
deciding quantity has a sign or one is proven within :data:`BOUNDARY_RELATIVE` of its
scale of zero (on the boundary: undecided, with the enclosure). The deciders of
:mod:`derive.decide` try these first and keep the declared-accuracy balls above as the
fallback (a function that is not straight-line, a case the balls cannot decide).

python-flint is imported only here and in :mod:`derive.balls`, and only when a decision
escalates: the fast path (and ``import derive.api``) stays without it.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

PRECISIONS = (106, 212, 424, 848)
"""Bits of the ball arithmetic, tried in turn until the verdict is decided."""
BOUNDARY = 1e-14
"""At ``rtol`` = 0 (exact data), a quantity whose enclosure contains zero and is no
wider than this fraction of its scale is on the boundary."""


@dataclass(frozen=True)
class Certified:
    """A certified verdict: True stable, False unstable, None on the boundary (or not
    decidable at the last precision), with the enclosures of the deciding quantities
    (name -> (midpoint, radius)), the precision that decided and why it is undecided;
    ``boundary`` where exact data prove a deciding quantity within
    :data:`BOUNDARY_RELATIVE` of its scale of zero (no other path can do better);
    ``roots`` the enclosures of the roots (eigenvalues, multipliers) the balls decided on,
    as (midpoint, radius) with a complex midpoint and a radius bounding |z − midpoint|, or
    None where the balls enclosed no roots."""

    stable: bool | None
    enclosures: dict
    bits: int
    reason: str = ""
    boundary: bool = False
    roots: tuple | None = None


def _flint():
    import flint  # noqa: PLC0415 -- only when escalating (the fast path stays light)
    return flint


def _ball(flint, value: float, radius: float):
    return flint.arb(float(value), float(radius)) if radius > 0 else flint.arb(float(value))


def _sign(ball) -> int | None:
    """+1, −1, or None if the ball contains zero (or is not finite)."""
    if not ball.is_finite():
        return None
    if ball > 0:
        return 1
    if ball < 0:
        return -1
    return None


def _enclosure(ball) -> tuple[float, float]:
    return float(ball.mid()), float(ball.rad())


def _root_enclosures(values) -> tuple:
    """(midpoint, radius) of acb enclosures: the box's midpoint rounded to a complex double and a
    radius bounding the distance of every point of the box from that double (rounded up)."""
    out = []
    for z in values:
        re, im = float(z.real.mid()), float(z.imag.mid())
        far = (abs(z.real - re).upper() ** 2 + abs(z.imag - im).upper() ** 2).sqrt().upper()
        out.append((complex(re, im), float(far) * (1 + 2**-50)))
    return tuple(out)


def _polynomial_roots(flint, coeffs: list, bits: int) -> tuple | None:
    """Enclosures of the roots of the ball polynomial coeffs (highest power first) at ``bits``
    (:func:`_root_enclosures`), each refined to a width of about 2^(−bits/2) of its scale; None where
    the roots cannot be isolated (a multiple root, or coefficients too wide)."""
    try:
        values = flint.acb_poly([flint.acb(c) for c in reversed(coeffs)]).roots(
            tol=flint.arb(2) ** (-(bits // 2)), maxprec=2 * bits)
    except (ValueError, ZeroDivisionError):
        return None
    return _root_enclosures(values)


def _verdict(conditions: list[tuple[str, object]], bits: int, why: str) -> Certified:
    """All conditions must be positive: one negative ball decides unstable; one that
    contains zero leaves the verdict undecided; all positive decide stable."""
    enclosures = {name: _enclosure(ball) for name, ball in conditions}
    signs = [_sign(ball) for _, ball in conditions]
    if -1 in signs:
        return Certified(False, enclosures, bits)
    if None in signs:
        name = next(n for (n, _), s in zip(conditions, signs) if s is None)
        mid, rad = enclosures[name]
        return Certified(None, enclosures, bits, f"{name} = {mid:.6g} +/- {rad:.3g} {why}")
    return Certified(True, enclosures, bits)


def _escalate(decide_at, rtol: float) -> Certified:
    """``decide_at(bits)`` at each of :data:`PRECISIONS` until decided; the last
    undecided result says that the quantity lies on the boundary."""
    why = (f"contains 0 within the declared accuracy rtol = {rtol:.3g}" if rtol > 0
           else "contains 0 (on the boundary)")
    from . import balls
    flint = _flint()
    for bits in PRECISIONS:
        with balls.precision(bits):
            result = decide_at(flint, bits, why)
        if result.stable is not None:
            return result
    return result


def _radius(values, rtol: float) -> float:
    finite = [abs(float(v)) for v in values]
    return rtol * max(finite, default=0.0)


def hurwitz(coeffs, rtol: float = 0.0) -> Certified:
    """Liénard–Chipart on [a0, …, an] (a0 ≠ 0, leading sign normalized): every a_i > 0
    and Δ_{n−1}, Δ_{n−3}, … > 0, decided exactly on the double coefficients (rationals).
    Each coefficient is known to rtol·|a_i| (its own output); a minor is then known to
    Σ_m |∂Δ/∂a_m|·rtol·|a_m| (the gradient exact, by the cofactors) plus the higher-order
    rest ((1 + rtol)^k − 1 − k·rtol)·perm|H_k|, times :data:`polynomials.SAFETY`; a
    condition within that bound is on the boundary. ``bits`` is 0 (exact)."""
    from . import polynomials
    flint = _flint()
    coeffs = [float(c) for c in coeffs]
    if coeffs[0] < 0:
        coeffs = [-c for c in coeffs]
    exact = [flint.fmpq(*c.as_integer_ratio()) for c in coeffs]
    conditions = [(f"a{i}", _ball(flint, 0.0, rtol * abs(c)) + flint.arb(a))
                  for i, (c, a) in enumerate(zip(coeffs, exact))]
    h = polynomials._hurwitz(coeffs)
    for k in polynomials.lienard_chipart_minors(len(coeffs) - 1):
        index = [[2 * j - i for j in range(1, k + 1)] for i in range(1, k + 1)]
        rows = flint.fmpq_mat([[exact[m] if 0 <= m < len(exact) else flint.fmpq(0) for m in row] for row in index])
        det = rows.det()
        bound = 0.0
        if rtol > 0:
            _, scale = polynomials._expansion(h[:k, :k])
            if det != 0:
                inverse = rows.inv()
                gradient = [flint.fmpq(0)] * len(exact)
                for r in range(k):
                    for c in range(k):
                        if 0 <= index[r][c] < len(exact):
                            gradient[index[r][c]] += det * inverse[c, r]
                first = sum(abs(float(g)) * abs(a) for g, a in zip(gradient, coeffs))
            else:
                first = k * scale
            rest = ((1.0 + rtol) ** k - 1.0 - k * rtol) * scale
            bound = polynomials.SAFETY * (rtol * first + rest)
        conditions.append((f"Delta{k}", _ball(flint, 0.0, bound) + flint.arb(det)))
    why = (f"lies within its error bound from the declared accuracy rtol = {rtol:.3g}" if rtol > 0
           else "is 0 (on the boundary)")
    return _verdict(conditions, 0, why)


def schur(coeffs, rtol: float = 0.0) -> Certified:
    """Schur–Cohn on c0 z^n + … + cn (c0 ≠ 0): the margins 1 − k_i² of the normalized
    recursion q = (p − k p*)/(z(1 − k²)), decided exactly on the double coefficients
    (rationals). Each coefficient is known to rtol·|c_i| (its own output); a margin is
    then known to Σ_i |∂(1 − k²)/∂c_i|·rtol·|c_i| (the gradient carried exactly through
    the recursion, first order) times :data:`polynomials.SAFETY`. The recursion stops
    at the first margin that is not decided positive. ``bits`` is 0 (exact)."""
    from . import polynomials
    flint = _flint()
    coeffs = [float(c) for c in coeffs]
    count = len(coeffs)
    c = [flint.fmpq(*x.as_integer_ratio()) for x in coeffs]
    zero = flint.fmpq(0)
    p = [x / c[0] for x in c]
    # d p_j / d c_i for p_j = c_j / c_0
    grad = [[(1 / c[0] if i == j else zero) - (c[j] / (c[0] * c[0]) if i == 0 else zero) for i in range(count)]
            for j in range(count)]
    conditions = []
    while len(p) > 1:
        n = len(p) - 1
        k, dk = p[n], grad[n]
        margin = 1 - k * k
        dmargin = [-2 * k * d for d in dk]
        bound = polynomials.SAFETY * rtol * sum(abs(float(d)) * abs(x) for d, x in zip(dmargin, coeffs))
        conditions.append((f"1-k{len(conditions) + 1}^2", _ball(flint, 0.0, bound) + flint.arb(margin)))
        if _sign(conditions[-1][1]) != 1:
            break
        q = [p[0]] + [(p[j] - k * p[n - j]) / margin for j in range(1, n)]
        grad = [[zero] * count] + [[(grad[j][i] - dk[i] * p[n - j] - k * grad[n - j][i]) / margin
                                     - q[j] * dmargin[i] / margin for i in range(count)] for j in range(1, n)]
        p = q
    why = (f"lies within its error bound from the declared accuracy rtol = {rtol:.3g}" if rtol > 0
           else "is 0 (on the boundary)")
    return _verdict(conditions, 0, why)


def spectrum(matrix: np.ndarray, rtol: float, discrete: bool) -> Certified:
    """Enclosures of the eigenvalues of the ball matrix (entries ± rtol·max|A|):
    the margins 1 − |μ| (discrete) or −Re λ (continuous) of every enclosure."""
    matrix = np.asarray(matrix, dtype=float)
    radius = _radius(matrix.ravel(), rtol)
    what = "1 - |mu|" if discrete else "-Re lambda"

    def decide_at(flint, bits, why):
        balls = flint.acb_mat([[flint.acb(_ball(flint, a, radius)) for a in row] for row in matrix])
        try:
            values = balls.eig()
        except ValueError:
            try:
                values = balls.eig(multiple=True)
            except ValueError:
                spread = f" (entries +/- {radius:.3g}, the declared accuracy rtol = {rtol:.3g})" if radius else ""
                return Certified(None, {}, bits, f"the eigenvalues of the matrix{spread} could not be enclosed "
                                                 f"apart at {bits} bits")
        conditions = [(f"{what} of eigenvalue {i + 1} at {complex(float(z.real.mid()), float(z.imag.mid())):.6g}",
                       1 - abs(z) if discrete else -z.real) for i, z in enumerate(values)]
        return replace(_verdict(conditions, bits, why), roots=_root_enclosures(values))

    return _escalate(decide_at, rtol)



BOUNDARY_RELATIVE = 1e-12
"""Exact data (the generated function evaluated in balls, :mod:`derive.balls`): a deciding
quantity whose enclosure contains zero and is no wider than this fraction of its scale
is on the boundary; the escalation stops there and the verdict is undecided."""


def _flat(values) -> list:
    """The balls of nested outputs in order (a polynomial's coefficients)."""
    return [b for v in values for b in (_flat(v) if isinstance(v, list) else [v])]


def _ball_verdict(conditions: list[tuple[str, object, object]], bits: int) -> tuple[Certified, bool]:
    """The verdict of conditions (name, ball, scale) that must all be positive, and
    whether it is final: decided, or every undecided quantity is on the boundary (its
    enclosure contains zero and is at most :data:`BOUNDARY_RELATIVE` of its scale)."""
    result = _verdict([(name, ball) for name, ball, _ in conditions], bits,
                      f"contains 0 with the generated function evaluated exactly in balls at {bits} bits")
    if result.stable is not None:
        return result, True
    open_ = [(name, ball, scale) for name, ball, scale in conditions if _sign(ball) is None]
    on_boundary = all(ball.is_finite() and scale.is_finite() and ball.rad() <= BOUNDARY_RELATIVE * scale
                      for _, ball, scale in open_)
    if on_boundary:
        name, ball, _ = open_[0]
        mid, rad = _enclosure(ball)
        reason = (f"{name} = {mid:.6g} +/- {rad:.3g} is within {BOUNDARY_RELATIVE:g} of its scale of 0 "
                  f"(on the boundary; the generated function evaluated exactly in balls at {bits} bits)")
        return Certified(None, result.enclosures, bits, reason, boundary=True), True
    return result, False


def _escalate_exact(evaluate, decide_at, precisions=PRECISIONS) -> Certified | None:
    """``decide_at(flint, outputs, bits)`` → (verdict, final) on the balls ``evaluate(bits)``
    of the generated function at each of ``precisions`` (:data:`PRECISIONS`; the working
    precision set to ``bits``) until it is final (:func:`_ball_verdict`); the last verdict,
    or None where no precision gave an answer (a case of the function the balls do not
    decide) or the function is not straight-line code."""
    from . import balls
    flint = _flint()
    result = None
    for bits in precisions:
        try:
            outputs = evaluate(bits)
        except balls.Ambiguous:
            continue
        except balls.NotStraightLine:
            return None
        with balls.precision(bits):
            result, final = decide_at(flint, outputs, bits)
        if final:
            return result
    return result


def _scale(flint, values) -> object:
    """The largest magnitude of the balls (an upper bound)."""
    return max((abs(v).upper() for v in values), default=flint.arb(0))


def _trimmed(flint, coeffs: list, degree: int) -> list | None:
    """The ball coefficients without the leading ones the double path dropped (each of
    them exactly 0 in balls, else None: the degree is not the double's)."""
    lead = len(coeffs) - degree - 1
    if lead < 0 or any(not (c == 0) for c in coeffs[:lead]):
        return None
    return coeffs[lead:]


def _with_roots(flint, verdict: tuple[Certified, bool], coeffs: list, bits: int) -> tuple[Certified, bool]:
    """A final ball verdict with the enclosures of the roots of its polynomial (highest power first)."""
    result, final = verdict
    return (replace(result, roots=_polynomial_roots(flint, coeffs, bits)) if final else result), final


def hurwitz_exact(evaluate, degree: int) -> Certified | None:
    """Liénard–Chipart on the generated coefficients in balls (``evaluate`` from
    :func:`derive.balls.evaluator`, ``degree`` the double path's): every a_i > 0 (scale
    max |a_j|) and Δ_{n−1}, Δ_{n−3}, … > 0 (scale the Hadamard bound of the minor),
    escalating in precision. None where the balls give no answer."""

    def decide_at(flint, outputs, bits):
        coeffs = _trimmed(flint, _flat(outputs), degree)
        if coeffs is None:
            return Certified(None, {}, bits, "the balls do not confirm the degree"), True
        if _sign(coeffs[0]) is None:
            return _ball_verdict([("a0", coeffs[0], _scale(flint, coeffs))], bits)
        if coeffs[0] < 0:
            coeffs = [-c for c in coeffs]
        return _with_roots(flint, _ball_verdict(hurwitz_conditions(flint, coeffs), bits), coeffs, bits)

    return _escalate_exact(evaluate, decide_at)


def hurwitz_conditions(flint, coeffs: list) -> list[tuple[str, object, object]]:
    """The Liénard–Chipart conditions (name, ball, scale) on the ball coefficients
    a0 > 0, a1, …, an (highest power first): every a_i (scale max |a_j|) and the minors
    Δ_{n−1}, Δ_{n−3}, … of the Hurwitz matrix (scale the Hadamard bound of the minor). All
    positive: every polynomial the balls hold has its roots in the open left half-plane;
    one negative: none has."""
    from . import polynomials
    size = _scale(flint, coeffs)
    conditions = [(f"a{i}", c, size) for i, c in enumerate(coeffs)]
    zero = flint.arb(0)
    for k in polynomials.lienard_chipart_minors(len(coeffs) - 1):
        rows = [[coeffs[2 * j - i] if 0 <= 2 * j - i < len(coeffs) else zero for j in range(1, k + 1)]
                for i in range(1, k + 1)]
        hadamard = flint.arb(1)
        for row in rows:
            hadamard *= sum((abs(x) * abs(x) for x in row), zero).sqrt()
        conditions.append((f"Delta{k}", flint.arb_mat(rows).det(), hadamard.upper()))
    return conditions


def schur_exact(evaluate, degree: int) -> Certified | None:
    """Schur–Cohn on the generated coefficients c0 z^n + … + cn in balls: the margins
    1 − k_i² (scale 1) of the normalized recursion q = (p − k p*)/(z(1 − k²)), stopping
    at the first margin not decided positive, escalating in precision."""

    def decide_at(flint, outputs, bits):
        coeffs = _trimmed(flint, _flat(outputs), degree)
        if coeffs is None:
            return Certified(None, {}, bits, "the balls do not confirm the degree"), True
        if _sign(coeffs[0]) is None:
            return _ball_verdict([("c0", coeffs[0], _scale(flint, coeffs))], bits)
        return _with_roots(flint, _ball_verdict(schur_conditions(flint, coeffs), bits), coeffs, bits)

    return _escalate_exact(evaluate, decide_at)


def schur_conditions(flint, coeffs: list) -> list[tuple[str, object, object]]:
    """The Schur–Cohn conditions (name, ball, scale 1) on the ball coefficients
    c0 ≠ 0, c1, …, cn (highest power first): the margins 1 − k_i² of the normalized
    recursion q = (p − k p*)/(z(1 − k²)), up to the first one not proven positive. All
    positive: every polynomial the balls hold has its roots in the open unit disk; one
    negative: none has."""
    p = [c / coeffs[0] for c in coeffs]
    conditions = []
    one = flint.arb(1)
    while len(p) > 1:
        n = len(p) - 1
        k = p[n]
        margin = 1 - k * k
        conditions.append((f"1-k{len(conditions) + 1}^2", margin, one))
        if _sign(margin) != 1:
            break
        p = [p[0]] + [(p[j] - k * p[n - j]) / margin for j in range(1, n)]
    return conditions


def spectrum_exact(evaluate, discrete: bool) -> Certified | None:
    """Enclosures of the eigenvalues of the generated matrix (the first output) in
    balls: the margins 1 − |μ| (scale 1) or −Re λ (scale |λ|; where the enclosure of
    λ contains 0, the largest entry of the matrix at the last precision) of every
    enclosure, escalating in precision. None where the balls give no answer."""
    what = "1 - |mu|" if discrete else "-Re lambda"

    def decide_at(flint, outputs, bits):
        matrix = flint.acb_mat([[flint.acb(a) for a in row] for row in outputs[0]])
        values = None
        for multiple in (False, True):
            try:
                values = matrix.eig(multiple=multiple)
                break
            except ValueError:
                continue
        if values is None:
            return Certified(None, {}, bits, f"the eigenvalues could not be enclosed apart at {bits} bits"), False
        # an eigenvalue whose enclosure contains 0 escalates to the last precision (a tiny one separates from 0)
        size = _scale(flint, [a for row in outputs[0] for a in row]) if bits == PRECISIONS[-1] else flint.arb(0)
        conditions = [(f"{what} of eigenvalue {i + 1} at {complex(float(z.real.mid()), float(z.imag.mid())):.6g}",
                       1 - abs(z) if discrete else -z.real,
                       flint.arb(1) if discrete else abs(z).upper() if abs(z) > 0 else size)
                      for i, z in enumerate(values)]
        result, final = _ball_verdict(conditions, bits)
        return replace(result, roots=_root_enclosures(values)), final

    return _escalate_exact(evaluate, decide_at)
