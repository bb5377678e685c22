"""The accurate-domain relations (derive.symbolic.ranges._compared) as SymPy evaluates them, for every
assumption set of a parameter's symbol and bounds of each sign."""
from fractions import Fraction

import pytest
import sympy as sp

from derive.symbolic import ranges

BOUNDS = ("-700", "-1", "-0.001", "0", "1e-06", "0.001", "1", "700", "1000000")


@pytest.mark.parametrize("extra", [{}, {"positive": True}, {"nonnegative": True}, {"integer": True}])
@pytest.mark.parametrize("op", [">=", "<="])
def test_compared_as_sympy(extra, op):
    x = sp.Symbol("x", real=True, **extra)
    for text in BOUNDS:
        bound = Fraction(text)
        expected = x >= bound if op == ">=" else x <= bound
        found = ranges._compared(x, op, bound)
        assert found == expected and sp.srepr(found) == sp.srepr(expected), (extra, op, text)
