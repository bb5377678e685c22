"""derive.symbolic.expansion.terms_below gives sp.series(expr, x, 0, n).removeO()."""
from __future__ import annotations

import sympy as sp

from derive.symbolic.expansion import root_limit, root_terms_below, terms_below


def test_terms_below_as_series_gives_them():
    x, a, b = sp.symbols("x a b", positive=True)
    root = -2 * (a + x) / (b * x + sp.sqrt(b**2 * x**2 + 4 * a * x**3 + 1))
    cases = [(root, 1), (root / x, 1), (sp.sqrt(1 + a * x) / x**2, 1), (sp.exp(x) * sp.sin(x) / x, 3),
             (sp.log(1 + x) / x**3, 0), (a + b, 1)]
    for expr, n in cases:
        assert terms_below(expr, x, n) == sp.series(expr, x, 0, n).removeO(), (expr, n)


def test_root_terms_below_and_root_limit_give_series_and_limit_values():
    """The exact Laurent expansions of a + b√c: the same value as SymPy's series and limit
    (the same expanded fraction after cancel), None where the form does not apply."""
    x, a, b = sp.symbols("x a b", positive=True)
    cases = [((a + x) / x - sp.sqrt(a**2 / x**2 + b / x + 1) / 2, 1),
             (x / (1 + a * x) + b * sp.sqrt((a + b * x) ** 2 * (1 + x)) / x, 2),
             (sp.sqrt(x**2 * (a + b * x) ** 2 + x**3) - a * x, 3), ((1 + x) / (a * x**2 + b * x**3), 0), (a / b, 1)]
    for expr, n in cases:
        exact = root_terms_below(expr, x, n)
        assert exact is not None, expr
        assert sp.expand(sp.cancel(exact - sp.series(expr, x, 0, n).removeO())) == 0, (expr, n)
    assert root_terms_below(sp.sqrt(a * x + b), x, 1) is None   # √b is not rational in b
    assert root_terms_below(sp.sqrt(x) + a, x, 1) is None       # odd lowest power
    assert root_terms_below(sp.exp(x) + a, x, 1) is None
    limits = [(a * x - sp.sqrt(a**2 * x**2 + b * x), x, sp.oo), ((a + x) / (1 + x) + sp.sqrt(b**2 + x), x, 0),
              ((b * x + 2) / x - sp.sqrt(b**2 + 4 / x**2 + a / x), x, 0)]
    for expr, var, point in limits:
        assert sp.cancel(root_limit(expr, var, point) - sp.limit(expr, var, point)) == 0, expr
    assert root_limit(sp.sqrt(x**2 + a) - a * x, x, sp.oo) is None   # infinite


def test_root_terms_below_of_drill_shaped_roots_gives_the_series():
    """a + b √r with a, b Laurent polynomials and r a polynomial in x, as drill's (26) at β = 0:
    the expanded terms of the series (a Laurent polynomial's expanded form is unique)."""
    x, a, b = sp.symbols("x a b", positive=True)
    cases = [(-b / x + a, 1 / (2 * x), a**2 + x + 3 * x**2, 1), (x, x**-2, 4 + a * x - x**3, 2),
             (1 / x, a / x**2, b**2 + b * x**2, 0)]
    for a_, b_, r, n in cases:
        series = sp.expand(sp.series(a_ + b_ * sp.sqrt(r), x, 0, n).removeO())
        assert sp.expand(root_terms_below(a_ + b_ * sp.sqrt(r), x, n)) == series, (a_, b_, r, n)
