"""Series expansions of derived expressions at a point, faster than ``sp.series``
where SymPy's direct expansion is already complete. Knows no model."""
from __future__ import annotations

import sympy as sp


def terms_below(expr, x, n):
    """The terms of the expansion of ``expr`` at x = 0+ of order below x**n, as
    ``sp.series(expr, x, 0, n).removeO()`` gives them. ``nseries`` first, which expands
    once without ``series``' repeated attempts at more terms: its order term O(x**k),
    k >= n, says that every term below x**n is there; otherwise ``series``."""
    expanded = sp.sympify(expr).nseries(x, 0, n)
    order = expanded.getO()
    if order is not None and order in sp.Order(x**n):
        return expanded.removeO()
    return sp.series(expr, x, 0, n).removeO()
