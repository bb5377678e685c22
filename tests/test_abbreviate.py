"""The report's form of long derived formulas (derive.pipeline.abbreviate): the named parts
put back give the formula exactly, and no line of a broken sum is much longer than LINE."""
from __future__ import annotations

import pytest
import sympy as sp

from derive import models
from derive.pipeline import abbreviate, outputs


def _restore(expr, definitions):
    for symbol, value in reversed(definitions):
        expr = expr.xreplace({symbol: value})
    return expr


@pytest.mark.build
def test_named_parts_put_back_give_every_long_formula():
    checked = 0
    for model in ("drill", "cooperating", "two_dof_sampled", "act_and_wait"):
        for formula in models.derivation(model).formulas:
            if len(outputs._latex(formula.expr)) <= outputs.LONG_FORMULA:
                continue
            namer = abbreviate._Namer(abbreviate.LINE)
            parts = list(formula.expr) if isinstance(formula.expr, (list, tuple)) else [formula.expr]
            for part in parts:
                restored = _restore(namer.visit(part, top=True), namer.definitions)
                assert restored == part, (model, formula.key)
            checked += 1
    assert checked >= 4


def test_a_long_sum_is_broken_into_lines_of_about_line_characters():
    x, y = sp.symbols("x y")
    expr = sum(sp.Rational(k, 7) * x**k * y**(40 - k) for k in range(1, 40))
    structure, whole = abbreviate.aligned(expr, "E", line=120)
    rows = whole.split("\n")[1:-1]
    assert len(rows) > 5 and max(len(r) for r in rows) <= 120 + 40
    assert structure == whole  # a sum alone is broken, not named


def test_latex_prints_what_sympy_prints_without_asking_about_constant_exponents():
    m, c, h, k, a = sp.symbols("m c h k a", positive=True)
    x, n = sp.Symbol("x"), sp.Symbol("n", integer=True)
    root = sp.sqrt(4 * k * m - c**2)
    exprs = [sp.exp(-c * h / (2 * m)) * sp.sin(h * root / (2 * m)) / root, x**(-a) * sp.exp(-h) / (m + k),
             sp.Piecewise((h * sp.exp(-c * h / m), c**2 - 4 * k * m < 0), (sp.exp(-h) / m**n, True)),
             sp.Matrix([[sp.exp(-a * x), 1 / sp.sqrt(m)], [sp.Rational(-3, 2) * k**-a, x]]), sp.Integer(3)]
    for expr in exprs:
        assert abbreviate.latex(expr) == sp.latex(expr)
    clash = sp.Symbol("m") * sp.exp(-m)  # two symbols named m: printed as they are
    assert abbreviate.latex(clash) == sp.latex(clash)


def test_latex_of_max_min_relations_and_bound_symbols_is_sympys():
    """The plain rebuild builds Max, Min and relations unevaluated and every subexpression once
    (abbreviate._plain, the printer's memo); a bound symbol (an integral's variable) goes the
    xreplace way. Every text equals sp.latex, for the whole and for each subexpression."""
    m, c, h, k = sp.symbols("m c h k", positive=True)
    t = sp.Symbol("t", positive=True)
    inner = sp.Max(c * h / m - 1, sp.sqrt(k / m)) + sp.Min(h, 1 / c)
    exprs = [inner, sp.Piecewise((inner**2, c * h > m), (sp.exp(-h / m), True)), sp.Lt(inner, k * h),
             sp.Integral(sp.exp(-c * t / m), (t, 0, h)) + t, sp.ImmutableMatrix([[inner, h], [1 / k, m]])]
    for expr in exprs:
        assert abbreviate.latex(expr) == sp.latex(expr)
        for sub in sp.preorder_traversal(expr):
            assert abbreviate.latex(sub) == sp.latex(sub)
