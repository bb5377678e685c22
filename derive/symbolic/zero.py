"""Zero tests of derived expressions that give ``sp.simplify(expr) == 0``'s answer without
its cost where an exact cheaper form decides. Knows no model."""
from __future__ import annotations

import sympy as sp


def is_zero(expr) -> bool:
    """Whether ``expr`` simplifies to 0, as ``sp.simplify(expr) == 0`` answers. The expanded
    and cancelled form first (exact: a sum of exponentials over a common denominator is 0
    where that form is); where it is not 0 and ``expr`` is a rational function of its symbols
    with exact coefficients, it is not 0 in the field of rational functions, so ``simplify``
    cannot make it 0; only other expressions go to ``simplify``."""
    expr = sp.sympify(expr)
    if sp.cancel(sp.expand(expr)) == 0:
        return True
    if expr.is_rational_function() and not expr.has(sp.Float):
        return False
    return sp.simplify(expr) == 0
