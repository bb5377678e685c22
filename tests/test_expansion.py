"""derive.symbolic.expansion.terms_below gives sp.series(expr, x, 0, n).removeO()."""
from __future__ import annotations

import sympy as sp

from derive.symbolic.expansion import terms_below


def test_terms_below_as_series_gives_them():
    x, a, b = sp.symbols("x a b", positive=True)
    root = -2 * (a + x) / (b * x + sp.sqrt(b**2 * x**2 + 4 * a * x**3 + 1))
    cases = [(root, 1), (root / x, 1), (sp.sqrt(1 + a * x) / x**2, 1), (sp.exp(x) * sp.sin(x) / x, 3),
             (sp.log(1 + x) / x**3, 0), (a + b, 1)]
    for expr, n in cases:
        assert terms_below(expr, x, n) == sp.series(expr, x, 0, n).removeO(), (expr, n)
