"""derive.symbolic.expansion.terms_below and root_terms_below give sp.series(expr, x, 0, n).removeO()."""
from __future__ import annotations

import sympy as sp

from derive.symbolic.expansion import root_terms_below, terms_below


def test_terms_below_as_series_gives_them():
    x, a, b = sp.symbols("x a b", positive=True)
    root = -2 * (a + x) / (b * x + sp.sqrt(b**2 * x**2 + 4 * a * x**3 + 1))
    cases = [(root, 1), (root / x, 1), (sp.sqrt(1 + a * x) / x**2, 1), (sp.exp(x) * sp.sin(x) / x, 3),
             (sp.log(1 + x) / x**3, 0), (a + b, 1)]
    for expr, n in cases:
        assert terms_below(expr, x, n) == sp.series(expr, x, 0, n).removeO(), (expr, n)


def test_root_terms_below_as_series_gives_them():
    """a + b sqrt(r) by the binomial series of the root: the terms of the series, expanded (a
    Laurent polynomial's expanded form is unique); forms it does not take (b not a Laurent
    polynomial, r(0) not positive) go to terms_below."""
    x, a, b = sp.symbols("x a b", positive=True)
    cases = [(-b / x + a, 1 / (2 * x), a**2 + x + 3 * x**2, 1), (x, x**-2, 4 + a * x - x**3, 2),
             (sp.Integer(0), sp.Integer(1), 1 + x, 3), (1 / x, a / x**2, b**2 + b * x**2, 0),
             (sp.Integer(1), 1 / (1 + x), 1 + x, 2), (sp.Integer(0), sp.Integer(1), x + x**2, 2)]
    for a_, b_, r, n in cases:
        series = sp.expand(sp.series(a_ + b_ * sp.sqrt(r), x, 0, n).removeO())
        assert sp.expand(root_terms_below(a_, b_, r, x, n)) == series, (a_, b_, r, n)
