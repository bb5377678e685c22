"""Numeric stability tests of polynomials: Hurwitz minors and the Liénard–Chipart
conditions (roots in the open left half-plane), the Schur–Cohn recursion (roots in
the open unit disk). Knows no model; the symbolic forms are in
:mod:`derive.build.criteria`."""
from __future__ import annotations

import numpy as np


def coefficient(coeffs, k):
    """a_k of [a0, …, an], 0 outside the range (the Hurwitz matrix's convention)."""
    return coeffs[k] if 0 <= k < len(coeffs) else 0


def hurwitz_minors_numeric(coeffs) -> np.ndarray:
    """Δ1 … Δn for numeric coefficients [a0, …, an]."""
    coeffs = [float(c) for c in coeffs]
    n = len(coeffs) - 1
    h = np.array([[coefficient(coeffs, 2 * j - i) for j in range(1, n + 1)] for i in range(1, n + 1)])
    return np.array([np.linalg.det(h[:k, :k]) for k in range(1, n + 1)])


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


def lienard_chipart(coeffs) -> tuple[bool, dict]:
    """Liénard–Chipart test of a numeric polynomial [a0, …, an], leading zeros dropped.

    Stable (all roots in the open left half-plane) iff every a_i > 0 and
    Δ_{n−1}, Δ_{n−3}, … > 0. Returns the verdict and the quantities that decided it.
    """
    coeffs = trimmed(coeffs)
    if len(coeffs) < 2:
        raise ValueError("polynomial of degree < 1")
    if coeffs[0] < 0:
        coeffs = [-c for c in coeffs]
    minors = hurwitz_minors_numeric(coeffs)
    needed = lienard_chipart_minors(len(coeffs) - 1)
    decided = {f"a{i}": c for i, c in enumerate(coeffs)}
    decided.update({f"Delta{k}": float(minors[k - 1]) for k in needed})
    return all(v > 0 for v in decided.values()), decided


def schur_cohn(coeffs) -> tuple[bool, dict]:
    """Schur–Cohn test of a numeric polynomial [c0, …, cn], leading zeros dropped.

    With p monic, p*(z) = z^n p(1/z) its reversal and the reflection coefficient
    k = p(0), the polynomial (p − k p*)/(z (1 − k²)) is monic of degree n − 1; every
    root lies strictly inside the unit circle iff every 1 − k_i² > 0
    (Schur–Cohn–Jury). Returns the verdict and the margins 1 − k_i²."""
    coeffs = trimmed(coeffs)
    if len(coeffs) < 2:
        raise ValueError("polynomial of degree < 1")
    margins = {}
    p = [c / coeffs[0] for c in coeffs]
    i = 0
    while len(p) > 1:
        i += 1
        k = p[-1]
        margins[f"1-k{i}^2"] = 1.0 - k * k
        if not margins[f"1-k{i}^2"] > 0:
            return False, margins
        p = [(a - k * b) / (1.0 - k * k) for a, b in zip(p, reversed(p))][:-1]
    return True, margins
