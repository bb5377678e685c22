"""Symbolic stability criteria for polynomials: Hurwitz matrix and minors, Liénard–Chipart
conditions, the normalized Schur–Cohn conditions with their error bounds (the run-time
recursion of :mod:`derive.polynomials` on SymPy expressions), quadratic boundaries and
positivity certificates. Knows no model."""
from __future__ import annotations

import itertools

import sympy as sp

from ..polynomials import SAFETY, UNIT_ROUNDOFF, Ops, coefficient, schur_cohn_steps, schur_cohn_verdict
from .charpoly import expanded_determinant
from .scalar import real_constant


class _Named:
    """Intermediate values of a recursion as symbols ``<prefix>0``, ``<prefix>1``, …
    with their definitions in order (so that the expressions stay small)."""

    def __init__(self, prefix: str):
        self.prefix, self.definitions = prefix, []

    def __call__(self, value):
        if not isinstance(value, sp.Expr) or value.is_Atom:
            return value
        symbol = sp.Symbol(f"{self.prefix}{len(self.definitions)}", real=True)
        self.definitions.append((symbol, value))
        return symbol


def _sympy_ops(name: _Named) -> Ops:
    """The Schur–Cohn recursion's arithmetic on SymPy expressions, every intermediate named."""
    return Ops(sp.Abs, sp.Max, lambda c, a, b: sp.Piecewise((a, c), (b, True)), sp.And, sp.nan, name)


def hurwitz_matrix(coeffs) -> sp.Matrix:
    """Hurwitz matrix of a0 λ^n + a1 λ^{n−1} + … + an (``coeffs`` = [a0, …, an]):
    entry (i, j) (1-based) is a_{2j−i}."""
    n = len(coeffs) - 1
    return sp.Matrix(n, n, lambda i, j: coefficient(coeffs, 2 * (j + 1) - (i + 1)))


def hurwitz_minors(coeffs) -> list:
    """Leading principal minors Δ1 … Δn of the Hurwitz matrix, expanded."""
    return leading_principal_minors(hurwitz_matrix(coeffs))


def stable_edge_of_quadratic(a, b, c, disc=None):
    """Upper edge of the interval [0, g*) on which a g² + b g + c < 0, given c < 0:
    the smallest positive root, +∞ where none exists. Each branch is free of
    cancellation: for b > 0 it is g* = −2c/(b + √(b² − 4ac)) (any sign of a; no root if
    b² < 4ac), for b ≤ 0 and a > 0 it is g* = (−b + √(b² − 4ac))/(2a) (the two roots
    have opposite signs), and for b ≤ 0, a ≤ 0 no root is positive. ``disc`` may give
    b² − 4ac in a form without cancellation (e.g. expanded, its leading terms cancelled
    symbolically)."""
    disc = b**2 - 4 * a * c if disc is None else disc
    return sp.Piecewise((-2 * c / (b + sp.sqrt(disc)), sp.And(b > 0, disc >= 0)),
                        ((-b + sp.sqrt(disc)) / (2 * a), a > 0), (sp.oo, True))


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
    return [expanded_determinant(matrix[:k, :k]) for k in range(1, n + 1)]


def principal_minors(matrix: sp.Matrix) -> list:
    """Every principal minor of a square matrix (rows = columns = a nonempty subset),
    expanded, by subset size and then lexicographically."""
    n = matrix.shape[0]
    return [expanded_determinant(matrix.extract(list(rows), list(rows)))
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


def rounding_bound(expr) -> sp.Expr:
    """A bound on the rounding error of a double evaluation of the polynomial ``expr``
    in nonnegative symbols (exact inputs): SAFETY·(terms + degree)·u times the sum of the
    moduli of its expanded terms (the standard bound γ_k Σ|terms| of a sum of products,
    with a margin for the evaluation order that common subexpressions give), u the unit
    roundoff of the scalar type the code computes in (FORCESTAB_UNIT_ROUNDOFF)."""
    expanded = sp.expand(expr)
    if expanded == 0:
        return sp.Integer(0)
    terms = sp.Add.make_args(expanded)
    degrees = [_monomial_degree(t.as_coeff_Mul()) for t in terms]
    if None in degrees:
        poly = sp.Poly(expanded, *sorted(expanded.free_symbols, key=sp.default_sort_key))
        terms = [abs(c) * sp.Mul(*[g**e for g, e in zip(poly.gens, m)]) for m, c in poly.terms()]
        degrees = [poly.total_degree()]
    else:
        # The expanded sum's own terms, each with its coefficient's modulus (the same
        # canonical products as Poly's terms rebuilt, without parsing the sum).
        terms = [t if t.as_coeff_Mul()[0] > 0 else -t for t in terms]
    # One Add of all the terms (the same canonical sum as adding them one by one, without
    # re-flattening the growing partial sums).
    count = len(terms) + max(degrees)
    return sp.Float(SAFETY * count, 3) * real_constant("FORCESTAB_UNIT_ROUNDOFF") * sp.Add(*terms)


def _monomial_degree(term) -> int | None:
    """The total degree of ``term`` = (coefficient, product) where the coefficient is a
    nonzero rational and the product one of positive integer powers of symbols; None
    otherwise."""
    coefficient, product = term
    if not coefficient.is_Rational or coefficient == 0:
        return None
    degree = 0
    for factor in sp.Mul.make_args(product):
        if factor == 1:
            continue
        base, exponent = factor.as_base_exp()
        if not (base.is_Symbol and exponent.is_Integer and exponent > 0):
            return None
        degree += int(exponent)
    return degree


def _nonnegative_terms(expr) -> bool:
    """Whether the expanded ``expr`` is nonnegative term by term: every term a positive
    number times a product of positive integer powers of nonnegative symbols."""
    return all(t.as_coeff_Mul()[0].is_positive and _monomial_degree(t.as_coeff_Mul()) is not None
               and all(s.is_nonnegative for s in t.free_symbols) for t in sp.Add.make_args(expr))


def takes_signs(expr, signs) -> bool:
    """Whether the polynomial ``expr`` in nonnegative symbols takes each sign of ``signs``
    (+1, -1) somewhere on their domain: its exact values at the point of ones and at the
    points with one symbol at 1000, the others at 1 (a sufficient test: False says
    nothing)."""
    symbols = sorted(expr.free_symbols, key=sp.default_sort_key)
    if not all(s.is_nonnegative for s in symbols):
        return False
    one, large = sp.Integer(1), sp.Integer(1000)
    points = [{s: one for s in symbols}] + [{s: large if s == x else one for s in symbols} for x in symbols]
    found = set()
    for point in points:
        value = expr.xreplace(point)
        if not (value.is_Number and value.is_real):
            continue
        found.add(1 if value > 0 else -1 if value < 0 else 0)
        if set(signs) <= found:
            return True
    return False


def _held(relation):
    """An unevaluated, undecided ``relation`` as Piecewise keeps a condition. Piecewise's
    evaluation replaces each relation by SymPy's ``piecewise._canonical_coeff`` of it (the
    canonical relation with the rational constant of its left side moved to the right and
    its rational coefficient divided out) and evaluates itself again until no condition
    changes: the same steps here, each relation built unevaluated (it is equivalent to
    ``relation``, so as undecided)."""
    for _ in range(16):
        rel = relation.canonical
        constant, rest = rel.lhs.as_coeff_Add(rational=True)
        factor, lhs = rest.as_coeff_Mul(rational=True)
        cls = rel.reversed.func if factor < 0 else rel.func
        held = cls(lhs, (rel.rhs - constant) / factor, evaluate=False)
        if held == relation:
            return held
        relation = held
    raise ValueError(f"no canonical form of {relation} reached")


def positive_conditions_verdict(conditions) -> sp.Expr:
    """The three-valued verdict of conditions that must all be positive (polynomials in
    nonnegative symbols, e.g. the Liénard–Chipart coefficients and minors): 0 where one
    is below minus its :func:`rounding_bound`, 1 where all exceed theirs, NaN
    (undecided) otherwise — :func:`derive.polynomials.verdict` as an expression.

    The Piecewise SymPy's evaluation gives, where possible without the assumption queries
    of that evaluation on the relations' large sides: c < −b is False where c ≥ 0 by its
    terms (every bound b is nonnegative). A bound is K u Σ|terms of c| with K > 0 and u the
    unit roundoff, a positive symbol free in c, so c > b is undecided where c > 0 somewhere
    (true there as u → 0, false as u → ∞), and c < −b where c takes both signs: SymPy's
    evaluation of an undecided relation returns it unevaluated, and the relations are built
    so, as Piecewise holds them (:func:`_held`)."""
    bounds = [rounding_bound(c) for c in conditions]
    decided_below = [_nonnegative_terms(c) for c in conditions]
    undecided = all(b != 0 and (low or takes_signs(c, (1, -1))) and takes_signs(c, (1,))
                    for c, b, low in zip(conditions, bounds, decided_below))
    if not undecided or all(decided_below):
        below = [sp.false if low else c < -b for c, b, low in zip(conditions, bounds, decided_below)]
        return sp.Piecewise((0, sp.Or(*below)), (1, sp.And(*[c > b for c, b in zip(conditions, bounds)])),
                            (sp.nan, True))
    below = [_held(sp.StrictLessThan(c, -b, evaluate=False)) for c, b, low in zip(conditions, bounds, decided_below)
             if not low]
    above = [_held(sp.StrictGreaterThan(c, b, evaluate=False)) for c, b in zip(conditions, bounds)]
    # Canonical relations, none repeating another or its negation, three different values:
    # Piecewise's evaluation would return these pieces as they are.
    return sp.Piecewise((0, sp.Or(*below)), (1, sp.And(*above)), (sp.nan, True), evaluate=False)


def schur_cohn_conditions(coeffs, rtol: float, prefix: str) -> tuple[sp.Expr, list, tuple]:
    """The normalized Schur–Cohn (Jury) test of c0 z^n + … + cn (``coeffs`` = [c0, …, cn],
    known to ``rtol`` relative to the largest) as expressions: the verdict, 1 (every
    root in the open unit disk), 0 (not) or NaN (a margin within its error bound:
    undecided), the margins 1 − k_i² as reported (NaN where not reached), and the
    definitions (symbol ``<prefix>i``, expression) of the intermediate values, in order.
    The recursion and its error bounds are :func:`derive.polynomials.schur_cohn_steps`,
    the same code that decides at run time; its coefficients stay of the size of the
    roots' symmetric functions (no growth like a fraction-free form).

    The bounds are in the unit roundoff u of the scalar type the code computes in (the
    symbol FORCESTAB_UNIT_ROUNDOFF: double or float in C), and so is the data error: the
    coefficients, known to ``rtol`` in double, are taken as known to rtol·u/2^−53 (an
    error proportional to u; tests/test_firmware.py measures it in float)."""
    name = _Named(prefix)
    ops = _sympy_ops(name)
    u = real_constant("FORCESTAB_UNIT_ROUNDOFF")
    steps = schur_cohn_steps(list(coeffs), sp.Float(rtol / UNIT_ROUNDOFF, 17) * u, ops, unit_roundoff=u)
    return schur_cohn_verdict(steps, ops), [step.reported for step in steps], tuple(name.definitions)
