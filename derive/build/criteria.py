"""Symbolic stability criteria for polynomials: Hurwitz matrix and minors, Liénard–Chipart
conditions, division-free Schur–Cohn conditions, quadratic boundaries and positivity
certificates. Knows no model; the numeric tests are in :mod:`derive.polynomials`."""
from __future__ import annotations

import itertools

import sympy as sp

from ..polynomials import coefficient


def hurwitz_matrix(coeffs) -> sp.Matrix:
    """Hurwitz matrix of a0 λ^n + a1 λ^{n−1} + … + an (``coeffs`` = [a0, …, an]):
    entry (i, j) (1-based) is a_{2j−i}."""
    n = len(coeffs) - 1
    return sp.Matrix(n, n, lambda i, j: coefficient(coeffs, 2 * (j + 1) - (i + 1)))


def hurwitz_minors(coeffs) -> list:
    """Leading principal minors Δ1 … Δn of the Hurwitz matrix, expanded."""
    return leading_principal_minors(hurwitz_matrix(coeffs))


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


def leading_principal_minors(matrix: sp.Matrix) -> list:
    """The leading principal minors of a square matrix, expanded."""
    n = matrix.shape[0]
    return [sp.expand(matrix[:k, :k].det(method="berkowitz")) for k in range(1, n + 1)]


def principal_minors(matrix: sp.Matrix) -> list:
    """Every principal minor of a square matrix (rows = columns = a nonempty subset),
    expanded, by subset size and then lexicographically."""
    n = matrix.shape[0]
    return [sp.expand(matrix.extract(list(rows), list(rows)).det(method="berkowitz"))
            for size in range(1, n + 1) for rows in itertools.combinations(range(n), size)]


def all_terms_nonnegative(expr) -> tuple[bool, str]:
    """Certificate that a polynomial in nonnegative symbols is nonnegative: after
    expansion every term has a positive numeric coefficient (or the polynomial is 0)."""
    expanded = sp.expand(expr)
    if expanded == 0:
        return True, "identically zero"
    terms = sp.Add.make_args(expanded)
    if not all(s.is_nonnegative for s in expanded.free_symbols):
        return False, "not all symbols are known to be nonnegative"
    bad = [t for t in terms if not t.as_coeff_Mul()[0].is_positive]
    if bad:
        return False, f"{len(bad)} of {len(terms)} terms have a non-positive coefficient"
    return True, f"{len(terms)} terms after expansion, every coefficient positive"


def positive_by_am_gm(expr) -> tuple[bool, str]:
    """Certificate that a polynomial in nonnegative symbols is positive where some of
    its terms are negative: each negative term −c·m is dominated by two positive terms
    a·m1 + b·m2 with m1·m2 = m² and 4ab ≥ c² (a m1 + b m2 ≥ 2√(ab)·m by the
    arithmetic–geometric mean inequality), each positive term used once, and a positive
    term in positive symbols alone is left over. Greedy; False if it finds no pairing."""
    expanded = sp.expand(expr)
    symbols = sorted(expanded.free_symbols, key=sp.default_sort_key)
    if not all(s.is_nonnegative for s in symbols):
        return False, "not all symbols are known to be nonnegative"
    poly = sp.Poly(expanded, *symbols)
    positive = {m: c for m, c in poly.terms() if c > 0}
    negative = [(m, -c) for m, c in poly.terms() if c < 0]
    for m, c in negative:
        double = tuple(2 * e for e in m)
        pair = next(((m1, m2) for m1 in sorted(positive) for m2 in sorted(positive)
                     if m1 < m2 and tuple(a + b for a, b in zip(m1, m2)) == double
                     and 4 * positive[m1] * positive[m2] >= c**2), None)
        if pair is None:
            return False, f"no pair of positive terms dominates {-c}*{sp.Mul(*[s**e for s, e in zip(symbols, m)])}"
        for used in pair:
            del positive[used]
    strict = [m for m in positive if all(e == 0 or s.is_positive for s, e in zip(symbols, m))]
    if not strict:
        return False, "every remaining term may vanish"
    return True, (f"{len(negative)} negative term(s) of {len(poly.terms())}, each dominated by two positive terms "
                  f"(AM-GM); {len(positive)} positive terms left")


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
