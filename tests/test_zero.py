"""derive.symbolic.zero.is_zero gives sp.simplify(expr) == 0's answer."""
from __future__ import annotations

import sympy as sp

from derive.symbolic.zero import is_zero


def test_is_zero_answers_as_simplify_does():
    x, y, w, h = sp.symbols("x y w h", positive=True)
    cases = [x / (x + 1) + 1 / (x + 1) - 1, x**2 - y**2 - (x - y) * (x + y), x / (x + y) - 1 + y / (x + y) + x * y,
             sp.sin(x)**2 + sp.cos(x)**2 - 1, sp.sin(x)**2 - sp.cos(x),
             (sp.cosh(w * h) + sp.sinh(w * h)).rewrite(sp.exp) - sp.exp(w * h), sp.exp(w * h) - sp.exp(h),
             sp.Float(0.5) * x - x / 2, sp.Integer(0), sp.sqrt(x) * sp.sqrt(y) - sp.sqrt(x * y)]
    for expr in cases:
        assert is_zero(expr) == (sp.simplify(expr) == 0), expr
