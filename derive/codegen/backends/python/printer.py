"""The standalone Python printer on ``math``: the C printer's products; quotients,
square roots, powers and exponentials through helpers that give IEEE results, ±inf or
NaN, as the C does, instead of raising. Knows no model."""
from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ...printing import DoubleConstants, OrderedOnce, ordered_factors, positive_power

PYTHON_HELPERS = ("_sqrt", "_div", "_pow", "_exp", "_sinh", "_cosh")
"""The helpers of the generated Python module that printed code may call."""


class PyPrinter(OrderedOnce, DoubleConstants, PythonCodePrinter):
    """Python using only ``math``, with the C printer's arithmetic: integer powers 2 … 4
    as products; square roots through the module's ``_sqrt`` (NaN for negative
    arguments), quotients with a symbolic denominator through ``_div`` (IEEE ±inf/NaN
    for a zero denominator), other powers through ``_pow`` and exp, sinh, cosh through
    ``_exp``, ``_sinh``, ``_cosh`` (±inf on overflow, where ``math`` raises), so that no
    finite input raises and a branch not taken cannot either (:data:`PYTHON_HELPERS`)."""

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"_sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"_div(1, _sqrt({self._print(base)}))"
        if exp.is_Rational and exp.is_negative and not base.is_number:
            return f"_div(1, {self._print(positive_power(base, -exp))})"
        if exp.is_Integer and 2 <= int(exp) <= 4:
            return "(" + "*".join([self.parenthesize(base, 100)] * int(exp)) + ")"
        if base.is_number and exp.is_number:
            return super()._print_Pow(expr, rational=rational)
        power = sp.Float(exp) if exp.is_Rational and not exp.is_Integer else exp
        return f"_pow({self._print(base)}, {self._print(power)})"

    def _print_exp(self, expr):
        return f"_exp({self._print(expr.args[0])})"

    def _print_sinh(self, expr):
        return f"_sinh({self._print(expr.args[0])})"

    def _print_cosh(self, expr):
        return f"_cosh({self._print(expr.args[0])})"

    def _print_Mul(self, expr):
        numerator, denominator = [], []
        for factor in ordered_factors(expr):
            if factor.is_Pow and factor.exp.is_Rational and factor.exp.is_negative and not factor.base.is_number:
                denominator.append(positive_power(factor.base, -factor.exp))
            else:
                numerator.append(factor)
        if not denominator:
            return super()._print_Mul(expr)
        num = self._print(sp.Mul(*numerator, evaluate=False)) if numerator else "1"
        return f"_div({num}, {self._print(sp.Mul(*denominator, evaluate=False))})"
