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


def vanishes_by_pythagoras(expr) -> bool:
    """A cheap exact proof that ``expr`` is identically 0 where it is defined: with the
    angle sums expanded (``expand_trig``), the numerator of the rational function of the
    sines and cosines of its remaining angles reduces to 0 modulo sin² + cos² = 1 of each
    angle (those relations, in distinct variables, are a Gröbner basis, so the remainder
    is the normal form). True proves 0; False says nothing (angles related otherwise, or
    other functions left): ask :func:`sympy.simplify` then."""
    expr = sp.expand(sp.expand_trig(sp.sympify(expr)))
    angles = sorted({a.args[0] for a in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    sines, cosines = [sp.Dummy(f"s{i}") for i in range(len(angles))], [sp.Dummy(f"c{i}") for i in range(len(angles))]
    marks = {**{sp.sin(a): x for a, x in zip(angles, sines)}, **{sp.cos(a): x for a, x in zip(angles, cosines)}}
    numerator = sp.expand(sp.numer(sp.together(expr.xreplace(marks))))
    if numerator == 0:
        return True
    if not angles or not numerator.is_polynomial(*sines, *cosines) or numerator.has(sp.Function):
        return False
    _, remainder = sp.reduced(numerator, [s**2 + c**2 - 1 for s, c in zip(sines, cosines)], *sines, *cosines)
    return remainder == 0
