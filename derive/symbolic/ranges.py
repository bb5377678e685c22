"""The accurate ranges of :mod:`derive.domains` as SymPy relations on a parameter's symbol
(build time: the generated domain checks and the manifest's conditions)."""
from __future__ import annotations

import functools
import math
from fractions import Fraction

import sympy as sp

from ..domains import Range, number


@functools.cache
def relation(bounds: Range, symbol):
    """The condition ``bounds`` puts on the SymPy ``symbol`` (ends as exact decimals), built once
    per range and symbol (every backend and the manifest ask for the same)."""
    parts = []
    if math.isfinite(bounds.lo):
        parts.append(_compared(symbol, ">=", Fraction(number(bounds.lo))))
    if math.isfinite(bounds.hi):
        parts.append(_compared(symbol, "<=", Fraction(number(bounds.hi))))
    return parts[0] if len(parts) == 1 else parts[0] & parts[1]


def _compared(symbol, op: str, bound):
    """``symbol >= bound`` or ``symbol <= bound`` (``op``) as SymPy evaluates it, for the symbol of a
    parameter (real, with a domain's assumptions; any other symbol goes to SymPy): decided where the
    domain decides it (a positive or nonnegative x is >= every bound <= 0, <= no bound < 0, a positive
    x <= no bound 0), else the relation itself, which no assumption decides there (none bounds x above,
    or below by more than 0). SymPy gives the same through assumption queries on x - bound, 1-5 ms
    each (tests/test_domains.py compares the two)."""
    bound = sp.Rational(bound.numerator, bound.denominator)
    kind = next((k for k, extra in _ASSUMED.items() if symbol == sp.Symbol(symbol.name, real=True, **extra)), None)
    if kind is None:
        return symbol >= bound if op == ">=" else symbol <= bound
    if kind != "real" and op == ">=" and bound <= 0:
        return sp.true
    if op == "<=" and ((kind != "real" and bound < 0) or (kind == "positive" and bound == 0)):
        return sp.false
    return (sp.GreaterThan if op == ">=" else sp.LessThan)(symbol, bound, evaluate=False)


_ASSUMED = {"real": {}, "positive": {"positive": True}, "nonnegative": {"nonnegative": True}}
"""The assumptions of a parameter's symbol besides ``real`` that :func:`_compared` decides by."""
