"""Symbolic stability criteria for polynomials: Hurwitz matrix and minors, Liénard–Chipart
conditions, division-free Schur–Cohn conditions, quadratic boundaries and positivity
certificates. Knows no model; the numeric tests are in :mod:`derive.polynomials`."""
from __future__ import annotations

import sympy as sp

from ..polynomials import coefficient


def hurwitz_matrix(coeffs) -> sp.Matrix:
    """Hurwitz matrix of a0 λ^n + a1 λ^{n−1} + … + an (``coeffs`` = [a0, …, an]):
    entry (i, j) (1-based) is a_{2j−i}."""
    n = len(coeffs) - 1
    return sp.Matrix(n, n, lambda i, j: coefficient(coeffs, 2 * (j + 1) - (i + 1)))


def hurwitz_minors(coeffs) -> list:
    """Leading principal minors Δ1 … Δn of the Hurwitz matrix, expanded."""
    h = hurwitz_matrix(coeffs)
    return [sp.expand(h[:k, :k].det(method="berkowitz")) for k in range(1, h.shape[0] + 1)]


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


def positive_where_nonnegative(expr) -> tuple[bool, str]:
    """Certificate that a polynomial is positive where its symbols are positive or
    nonnegative (by their assumptions): after expansion every coefficient is positive
    and some term involves positive symbols only (it stays when the others vanish)."""
    expanded = sp.expand(expr)
    symbols = expanded.free_symbols
    if not all(s.is_nonnegative for s in symbols):
        return False, "not all symbols are known to be nonnegative"
    terms = sp.Add.make_args(expanded)
    bad = [t for t in terms if not t.as_coeff_Mul()[0].is_positive]
    if bad:
        return False, f"{len(bad)} of {len(terms)} terms have a non-positive coefficient"
    if not any(all(s.is_positive for s in t.free_symbols) for t in terms):
        return False, "every term vanishes where a nonnegative symbol is zero"
    return True, f"{len(terms)} terms after expansion, every coefficient positive, one in positive symbols only"


def schur_cohn_fraction_free_conditions(coeffs) -> list:
    """Schur–Cohn (Jury) conditions without a division, as expressions that must all be
    positive for every root of c0 z^n + … + cn (``coeffs`` = [c0, …, cn]) to lie in the
    open unit disk.

    Step: with leading p0 and constant pn, p ← (p0 p − pn p*)/z, p* the reversal; the
    condition of the step is p0² − pn² > 0, i.e. 1 − k² > 0 of the recursion in
    :func:`derive.polynomials.schur_cohn` times the positive p0², and each new polynomial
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
