"""The printers of the three backends: C99 (small integer powers as products, exact
rationals as double quotients), standalone Python on ``math`` (the same products;
quotients, square roots, powers and exponentials through helpers that give IEEE
results, ±inf or NaN, as the C does, instead of raising) and Python building CasADi
SX expressions. Knows no model."""
from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter


def _nested_choice(printer, expr: sp.Piecewise, pattern: str) -> str:
    """A Piecewise as nested choices ``pattern.format(c=condition, a=value, b=otherwise)``."""
    *cases, (last, cond) = expr.args
    if cond != sp.true:
        raise ValueError("Piecewise needs a final True branch")
    code = printer._print(last)
    for value, condition in reversed(cases):
        code = pattern.format(c=printer._print(condition), a=printer._print(value), b=code)
    return code


class CPrinter(C99CodePrinter):
    """C99 with small integer powers as products and exact rationals as double quotients."""

    def _print_Pow(self, expr):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/sqrt({self._print(base)}))"
        if exp.is_Integer and 2 <= abs(int(exp)) <= 4:
            product = "*".join([self.parenthesize(base, 100)] * abs(int(exp)))
            return f"({product})" if exp > 0 else f"(1.0/({product}))"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, 100)})"
        return f"pow({self._print(base)}, {self._print(sp.Float(exp) if exp.is_Rational else exp)})"

    def _print_Rational(self, expr):
        return f"({expr.p}.0/{expr.q}.0)"

    def _print_Infinity(self, expr):
        return "INFINITY"

    def _print_Pi(self, expr):
        return "3.14159265358979323846"

    def _print_Piecewise(self, expr):
        return _nested_choice(self, expr, "(({c}) ? ({a}) : ({b}))")

    def _print_And(self, expr):
        return " && ".join(f"({self._print(a)})" for a in expr.args)

    def _print_Or(self, expr):
        return " || ".join(f"({self._print(a)})" for a in expr.args)


def _positive_power(base, exp):
    """base**exp unevaluated, or base itself for exp = 1."""
    return base if exp == 1 else sp.Pow(base, exp, evaluate=False)


PYTHON_HELPERS = ("_sqrt", "_div", "_pow", "_exp", "_sinh", "_cosh")
"""The helpers of the generated Python module that printed code may call."""


class PyPrinter(PythonCodePrinter):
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
            return f"_div(1, {self._print(_positive_power(base, -exp))})"
        if exp.is_Integer and 2 <= int(exp) <= 4:
            return "(" + "*".join([self.parenthesize(base, 100)] * int(exp)) + ")"
        if base.is_number and exp.is_number:
            return super()._print_Pow(expr, rational=rational)
        return f"_pow({self._print(base)}, {self._print(sp.Float(exp) if exp.is_Rational and not exp.is_Integer else exp)})"

    def _print_exp(self, expr):
        return f"_exp({self._print(expr.args[0])})"

    def _print_sinh(self, expr):
        return f"_sinh({self._print(expr.args[0])})"

    def _print_cosh(self, expr):
        return f"_cosh({self._print(expr.args[0])})"

    def _print_Mul(self, expr):
        numerator, denominator = [], []
        for factor in expr.as_ordered_factors():
            if factor.is_Pow and factor.exp.is_Rational and factor.exp.is_negative and not factor.base.is_number:
                denominator.append(_positive_power(factor.base, -factor.exp))
            else:
                numerator.append(factor)
        if not denominator:
            return super()._print_Mul(expr)
        num = self._print(sp.Mul(*numerator, evaluate=False)) if numerator else "1"
        return f"_div({num}, {self._print(sp.Mul(*denominator, evaluate=False))})"


class CasadiPrinter(PythonCodePrinter):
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

    def _print_Infinity(self, expr):
        return "ca.inf"

    def _print_Piecewise(self, expr):
        return _nested_choice(self, expr, "ca.if_else({c}, {a}, {b})")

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
