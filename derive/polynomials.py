"""Stability tests of polynomials with a margin and an error bound per condition:
the Liénard–Chipart conditions (roots in the open left half-plane) and the
normalized Schur–Cohn recursion (roots in the open unit disk). Each condition is
decided only where its value lies outside its own error bound; otherwise the
verdict is undecided (``None``). Knows no model.

The Schur–Cohn recursion is written once, generically over the arithmetic
(:class:`Ops`): on floats for the run-time deciders, on numpy arrays for charts and
on SymPy expressions for the generated verdict functions
(:func:`derive.symbolic.criteria.schur_cohn_conditions`).
"""
from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

UNIT_ROUNDOFF = 2.0**-53
"""u of IEEE double: every operation is exact to a relative u."""
SAFETY = 2.0
"""Factor on the first-order error bounds, for the neglected higher-order terms."""


def coefficient(coeffs, k):
    """a_k of [a0, …, an], 0 outside the range (the Hurwitz matrix's convention)."""
    return coeffs[k] if 0 <= k < len(coeffs) else 0


def hurwitz_minors_numeric(coeffs) -> np.ndarray:
    """Δ1 … Δn for numeric coefficients [a0, …, an]."""
    h = _hurwitz(coeffs)
    return np.array([_expansion(h[:k, :k])[0] for k in range(1, h.shape[0] + 1)])


def _hurwitz(coeffs) -> np.ndarray:
    coeffs = [float(c) for c in coeffs]
    n = len(coeffs) - 1
    return np.array([[coefficient(coeffs, 2 * j - i) for j in range(1, n + 1)] for i in range(1, n + 1)])


@functools.cache
def _permutations(k: int) -> tuple[np.ndarray, np.ndarray]:
    perms = np.array(list(itertools.permutations(range(k))), dtype=int).reshape(-1, k)
    signs = np.array([_sign(p) for p in perms], dtype=float)
    return perms, signs


def _sign(perm) -> int:
    perm, sign = list(perm), 1
    for i in range(len(perm)):
        while perm[i] != i:
            j = perm[i]
            perm[i], perm[j] = perm[j], perm[i]
            sign = -sign
    return sign


def _expansion(h: np.ndarray) -> tuple[float, float]:
    """det h by the permutation expansion, and the permanent of |h| (the sum of the
    moduli of its terms: the scale of its rounding and perturbation errors)."""
    k = h.shape[0]
    perms, signs = _permutations(k)
    terms = np.prod(h[np.arange(k)[None, :], perms], axis=1)
    return float(np.dot(signs, terms)), float(np.abs(terms).sum())


def lienard_chipart_minors(degree: int) -> list[int]:
    """Indices k of the minors Δk that the Liénard–Chipart criterion needs besides
    positive coefficients: Δ_{n−1}, Δ_{n−3}, … (k ≥ 1)."""
    return list(range(degree - 1, 0, -2))


def trimmed(coeffs) -> list[float]:
    """Numeric coefficients [a0, …, an] as floats without leading zeros (a lower degree)."""
    coeffs = [float(c) for c in coeffs]
    while coeffs and coeffs[0] == 0.0:
        coeffs.pop(0)
    return coeffs


def verdict(conditions: dict[str, tuple[float, float]]) -> tuple[bool | None, str]:
    """Three-valued verdict from conditions name -> (value, bound) that must all be
    positive (necessary and sufficient together): one decided negative
    (value < −bound) makes it False; else one within its bound (|value| ≤ bound, or
    NaN) makes it undecided (None, with the reason of the first such); else True."""
    if any(value < -bound for value, bound in conditions.values()):
        return False, ""
    for name, (value, bound) in conditions.items():
        if not value > bound:
            return None, f"{name} = {value:.3g} lies within its error bound {bound:.3g}"
    return True, ""


def lienard_chipart(coeffs, rtol: float = 0.0) -> tuple[bool | None, dict]:
    """Liénard–Chipart test of a numeric polynomial [a0, …, an], leading zeros dropped.

    Stable (all roots in the open left half-plane) iff every a_i > 0 and
    Δ_{n−1}, Δ_{n−3}, … > 0. Each coefficient is taken as exact to ``rtol`` relative
    (the accuracy of the function that computed it); a minor Δk, evaluated by the
    permutation expansion, is then known to (k·rtol + (k + 2)·u)·perm|H_k| (first
    order, times :data:`SAFETY`). Returns the verdict of :func:`verdict` and the
    conditions (value, bound) that decided it.
    """
    coeffs = trimmed(coeffs)
    if len(coeffs) < 2:
        raise ValueError("polynomial of degree < 1")
    if coeffs[0] < 0:
        coeffs = [-c for c in coeffs]
    h = _hurwitz(coeffs)
    conditions = {f"a{i}": (c, SAFETY * rtol * abs(c)) for i, c in enumerate(coeffs)}
    for k in lienard_chipart_minors(len(coeffs) - 1):
        det, scale = _expansion(h[:k, :k])
        conditions[f"Delta{k}"] = (det, SAFETY * (k * rtol + (k + 2) * UNIT_ROUNDOFF) * scale)
    stable, reason = verdict(conditions)
    return stable, {"conditions": {k: v for k, (v, _) in conditions.items()},
                    "bounds": {k: b for k, (_, b) in conditions.items()}, **({"reason": reason} if reason else {})}


@dataclass(frozen=True)
class Ops:
    """The arithmetic the Schur–Cohn recursion runs on: modulus, maximum, a choice
    ``where(condition, a, b)``, a conjunction, the value NaN, and ``name`` applied to
    every intermediate value (the identity for numbers; a new symbol and its
    definition for expressions)."""

    abs: Callable
    max: Callable
    where: Callable
    both: Callable
    nan: object
    name: Callable = lambda value: value


FLOATS = Ops(abs, max, lambda c, a, b: a if c else b, lambda a, b: a and b, math.nan)
ARRAYS = Ops(np.abs, np.maximum, np.where, np.logical_and, np.nan)


@dataclass(frozen=True)
class Step:
    """One step of the Schur–Cohn recursion: the reflection coefficient ``k``, the
    margin 1 − k² (must be > 0), its error ``bound``, and the margin as reported
    (NaN once an earlier margin is not decided positive: the step is not reached)."""

    k: object
    margin: object
    bound: object
    reported: object


def schur_cohn_steps(coeffs, rtol, ops: Ops = FLOATS, unit_roundoff=UNIT_ROUNDOFF) -> list[Step]:
    """The normalized Schur–Cohn (Jury) recursion on c0 z^n + … + cn with an error
    bound per step (c0 ≠ 0; ``coeffs`` are known to ``rtol`` relative to their largest).

    With p monic, k = p(0) and p*(z) = z^n p(1/z), the polynomial
    q = (p − k p*)/(z (1 − k²)) is monic of degree n − 1; every root lies in the open
    unit disk iff every margin 1 − k_i² > 0. The coefficients stay of the size of the
    roots' elementary symmetric functions (no growth like the fraction-free form).

    Two errors are bounded. The data error: the recursion carries the derivatives
    J_j = ∂p_j/∂c of its coefficients with respect to the input coefficients
    (∂q_j = [∂p_j − p_{n−j}∂k − k ∂p_{n−j}]/(1 − k²) + 2k q_j ∂k/(1 − k²)), so that an
    input error of rtol·max|c| moves k by at most σ = Σ_i |∂k/∂c_i|·rtol·max|c| (first
    order, without the overestimate of bounding every step). The rounding error: each
    coefficient carries e_j (initially u|p_j|), with
    e(q_j) ≤ [e_j + |k|e_{n−j} + |p_{n−j}|e_n + 2u(|p_j| + |k p_{n−j}|) + |q_j|(2|k|e_n + u)]/(1 − k²) + u|q_j|.
    A margin is known to 2|k|(σ + e_n) + (σ + e_n)² + 2u, times :data:`SAFETY`. Where a
    margin is not decided positive the recursion goes on with the denominator 1 (its later
    steps are then not reached, reported NaN), so that it never divides by zero.
    ``unit_roundoff`` is u of the arithmetic that runs the recursion (a symbol of the
    scalar type in generated code)."""
    lead = coeffs[0]
    count = len(coeffs)
    p = [ops.name(c / lead) for c in coeffs]
    size = ops.name(rtol * _largest(coeffs, ops))
    # ∂p_j/∂c_i for p_j = c_j/c_0: 1/c0 on the diagonal, −c_j/c0² in the first column.
    jac = [[0] * count] + [[ops.name(-c / (lead * lead)) if i == 0 else (ops.name(1 / lead) if i == j else 0)
                            for i in range(count)] for j, c in enumerate(coeffs) if j > 0]
    errors = [0] + [ops.name(unit_roundoff * ops.abs(c)) for c in p[1:]]
    steps, reached = [], None
    while len(p) > 1:
        n = len(p) - 1
        k, e_k, d_k = p[n], errors[n], jac[n]
        sigma = _total(d_k, ops)
        known = e_k if isinstance(sigma, int) else ops.name(sigma * size + e_k)
        margin = ops.name(1 - k * k)
        bound = ops.name(SAFETY * (2 * ops.abs(k) * known + known * known + 2 * unit_roundoff))
        reported = margin if reached is None else ops.name(ops.where(reached, margin, ops.nan))
        steps.append(Step(k, margin, bound, reported))
        positive = margin > bound
        reached = positive if reached is None else ops.both(reached, positive)
        denominator = ops.name(ops.where(positive, margin, 1))
        q, e_q, j_q = [1], [0], [[0] * count]
        for j in range(1, n):
            q.append(ops.name((p[j] - k * p[n - j]) / denominator))
            e_q.append(ops.name((errors[j] + ops.abs(k) * errors[n - j] + ops.abs(p[n - j]) * e_k
                                 + 2 * unit_roundoff * (ops.abs(p[j]) + ops.abs(k * p[n - j]))
                                 + ops.abs(q[j]) * (2 * ops.abs(k) * e_k + unit_roundoff)) / denominator
                                + unit_roundoff * ops.abs(q[j])))
            j_q.append([_derivative(jac[j][i], jac[n - j][i], d_k[i], p[n - j], k, q[j], denominator, ops)
                        for i in range(count)])
        p, errors, jac = q, e_q, j_q
    return steps


def _derivative(dp, dp_mirror, dk, p_mirror, k, q, denominator, ops: Ops):
    """∂q_j of one input coefficient (see :func:`schur_cohn_steps`); 0 stays 0."""
    if all(isinstance(x, int) and x == 0 for x in (dp, dp_mirror, dk)):
        return 0
    return ops.name((dp - p_mirror * dk - k * dp_mirror + 2 * k * q * dk) / denominator)


def _total(values, ops: Ops):
    """Σ|v| over the values that are not structurally 0."""
    terms = [ops.abs(v) for v in values if not (isinstance(v, int) and v == 0)]
    if not terms:
        return 0
    total = terms[0]
    for t in terms[1:]:
        total = total + t
    return total


def _largest(values, ops: Ops):
    values = list(values)
    largest = ops.abs(values[0])
    for v in values[1:]:
        largest = ops.max(largest, ops.abs(v))
    return largest


def schur_cohn_verdict(steps: list[Step], ops: Ops = FLOATS):
    """1 (stable), 0 (unstable) or NaN (undecided) from the steps, in the arithmetic
    ``ops``: the first margin decided negative gives 0, the first within its bound NaN."""
    value = 1
    for step in reversed(steps):
        value = ops.where(step.margin < -step.bound, 0, ops.where(step.margin <= step.bound, ops.nan, value))
    return value


def schur_cohn(coeffs, rtol: float = 0.0) -> tuple[bool | None, dict]:
    """Schur–Cohn test of a numeric polynomial [c0, …, cn], leading zeros dropped,
    coefficients known to ``rtol`` (relative to the largest): the verdict of
    :func:`verdict` on the margins 1 − k_i² of :func:`schur_cohn_steps` and their bounds."""
    coeffs = trimmed(coeffs)
    if len(coeffs) < 2:
        raise ValueError("polynomial of degree < 1")
    conditions = {}
    for i, step in enumerate(schur_cohn_steps(coeffs, rtol), start=1):
        conditions[f"1-k{i}^2"] = (float(step.margin), float(step.bound))
        if not step.margin > step.bound:
            break
    stable, reason = verdict(conditions)
    return stable, {"conditions": {k: v for k, (v, _) in conditions.items()},
                    "bounds": {k: b for k, (_, b) in conditions.items()}, **({"reason": reason} if reason else {})}
