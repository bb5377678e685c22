"""Stability criteria for polynomials: Hurwitz matrix and minors, Liénard–Chipart
conditions, quadratic boundaries and positivity certificates. Knows no model."""
from __future__ import annotations

import numpy as np
import sympy as sp


def _coefficient(coeffs, k):
    return coeffs[k] if 0 <= k < len(coeffs) else 0


def hurwitz_matrix(coeffs) -> sp.Matrix:
    """Hurwitz matrix of a0 λ^n + a1 λ^{n−1} + … + an (``coeffs`` = [a0, …, an]):
    entry (i, j) (1-based) is a_{2j−i}."""
    n = len(coeffs) - 1
    return sp.Matrix(n, n, lambda i, j: _coefficient(coeffs, 2 * (j + 1) - (i + 1)))


def hurwitz_minors(coeffs) -> list:
    """Leading principal minors Δ1 … Δn of the Hurwitz matrix, expanded."""
    h = hurwitz_matrix(coeffs)
    return [sp.expand(h[:k, :k].det(method="berkowitz")) for k in range(1, h.shape[0] + 1)]


def hurwitz_minors_numeric(coeffs) -> np.ndarray:
    """Δ1 … Δn for numeric coefficients [a0, …, an]."""
    coeffs = [float(c) for c in coeffs]
    n = len(coeffs) - 1
    h = np.array([[_coefficient(coeffs, 2 * j - i) for j in range(1, n + 1)] for i in range(1, n + 1)])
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


def stable_edge_of_quadratic(a, b, c):
    """Upper edge of the interval [0, g*) on which a g² + b g + c < 0, given c < 0:
    the smallest positive root g* = −2c / (b + √(b² − 4ac)), written so that it is
    also right for a ≤ 0; +∞ where no positive root exists."""
    disc = b**2 - 4 * a * c
    root = -2 * c / (b + sp.sqrt(disc))
    return sp.Piecewise((root, sp.And(disc >= 0, b + sp.sqrt(disc) > 0)), (sp.oo, True))


def all_terms_positive(expr) -> tuple[bool, str]:
    """Certificate that a polynomial in positive symbols is positive: after expansion
    every term has a positive numeric coefficient."""
    expanded = sp.expand(expr)
    terms = sp.Add.make_args(expanded)
    symbols = expanded.free_symbols
    if not all(s.is_positive for s in symbols):
        return False, "not all symbols are known to be positive"
    bad = [t for t in terms if not t.as_coeff_Mul()[0].is_positive]
    if bad:
        return False, f"{len(bad)} of {len(terms)} terms have a non-positive coefficient"
    return True, f"{len(terms)} terms after expansion, every coefficient positive"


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


def schur_cohn_fraction_free_conditions(coeffs) -> list:
    """Schur–Cohn (Jury) conditions without a division, as expressions that must all be
    positive for every root of c0 z^n + … + cn (``coeffs`` = [c0, …, cn]) to lie in the
    open unit disk.

    Step: with leading p0 and constant pn, p ← (p0 p − pn p*)/z, p* the reversal; the
    condition of the step is p0² − pn² > 0, i.e. 1 − k² > 0 of the recursion in
    :func:`schur_cohn` times the positive p0², and each new polynomial
    is the monic one of that recursion times p0² (1 − k²) > 0 where the earlier
    conditions hold. Division-free, so it evaluates everywhere (also where a
    reflection coefficient is ±1); coefficients of step i have degree 2^i in the cj."""
    p = list(coeffs)
    conditions = []
    while len(p) > 1:
        lead, last = p[0], p[-1]
        conditions.append(lead**2 - last**2)
        p = [lead * a - last * b for a, b in zip(p, reversed(p))][:-1]
    return conditions
