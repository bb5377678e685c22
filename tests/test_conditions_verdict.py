"""derive.symbolic.criteria.positive_conditions_verdict builds, without evaluating its
relations, the Piecewise that SymPy's evaluation of them gives."""
from __future__ import annotations

import sympy as sp

from derive.symbolic import criteria


def _evaluated(conditions):
    """The verdict as SymPy's evaluation builds it: every relation and the Piecewise evaluated."""
    bounds = [criteria.rounding_bound(c) for c in conditions]
    return sp.Piecewise((0, sp.Or(*[c < -b for c, b in zip(conditions, bounds)])),
                        (1, sp.And(*[c > b for c, b in zip(conditions, bounds)])), (sp.nan, True))


def test_verdict_is_the_evaluated_piecewise():
    a, b = sp.symbols("a b", positive=True)
    t = sp.Symbol("t", nonnegative=True)
    cases = [[a + 1, a * b + t, 2 * a + 3 * b * t + 2],                 # every condition positive by its terms
             [a + 1, a * b - t + 1, 3 - 2 * a * t, a * t],              # some take both signs
             [2 * a * b - 4 * t + 6, a + b, -a - b + 3],                # constants and coefficients moved
             [a, a - b], [a**2 * t + t + 1, b], [3 * a * b * t, a * t - 2, -2 * a * b + 5 * t]]
    for conditions in cases:
        assert sp.srepr(criteria.positive_conditions_verdict(conditions)) == sp.srepr(_evaluated(conditions)), \
            conditions


def test_rounding_bound_is_the_sum_of_the_poly_terms_moduli():
    a, b = sp.symbols("a b", positive=True)
    t = sp.Symbol("t", nonnegative=True)
    for expr in [3 * a**2 * b - 2 * t + 5, -a * b * t, a + b * t**3 - sp.Rational(1, 3), (a - b) ** 3]:
        expanded = sp.expand(expr)
        poly = sp.Poly(expanded, *sorted(expanded.free_symbols, key=sp.default_sort_key))
        moduli = sp.Add(*[abs(c) * sp.Mul(*[g**e for g, e in zip(poly.gens, m)]) for m, c in poly.terms()])
        count = len(poly.terms()) + poly.total_degree()
        expected = sp.Float(criteria.SAFETY * count, 3) * criteria.real_constant("FORCESTAB_UNIT_ROUNDOFF") * moduli
        assert sp.srepr(criteria.rounding_bound(expr)) == sp.srepr(expected), expr
    assert criteria.rounding_bound(a - a) == 0
