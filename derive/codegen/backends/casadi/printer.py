"""The CasADi printer: Python building CasADi SX expressions (module imported as
``ca``). Knows no model."""
from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ...printing import DoubleConstants, OrderedOnce, nested_choice


class CasadiPrinter(OrderedOnce, DoubleConstants, PythonCodePrinter):
    """Python building CasADi SX expressions (module imported as ``ca``): the math
    functions and constants of the Python printer become CasADi's."""

    def _module_format(self, fqn, register=True):
        if fqn.startswith("math."):
            return "ca." + fqn[len("math."):]
        return super()._module_format(fqn, register)

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"ca.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1/ca.sqrt({self._print(base)}))"
        return f"{self.parenthesize(base, 100)}**{self.parenthesize(exp, 100)}"

    def _print_Guarded(self, expr):
        arg, condition, safe = (self._print(a) for a in expr.args)
        return f"ca.if_else({condition}, {arg}, {safe})"

    def _print_Infinity(self, expr):
        return "ca.inf"

    def _print_Piecewise(self, expr):
        return nested_choice(self, expr, "ca.if_else({c}, {a}, {b})")

    def _print_And(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.logic_and({code}, {self._print(arg)})"
        return code

    def _print_Or(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.logic_or({code}, {self._print(arg)})"
        return code

    def _print_Not(self, expr):
        return f"ca.logic_not({self._print(expr.args[0])})"

    def _print_Min(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.fmin({code}, {self._print(arg)})"
        return code

    def _print_Max(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.fmax({code}, {self._print(arg)})"
        return code

    def _print_NaN(self, expr):
        return 'float("nan")'
