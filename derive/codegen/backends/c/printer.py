"""The C99 printer: small integer powers as products, exact rationals as quotients of
literals, every literal and libm call through the scalar type's macros. Knows no model."""
from __future__ import annotations

import re

import sympy as sp
from sympy.printing.c import C99CodePrinter

from ....symbolic.scalar import REAL_CONSTANTS
from ...printing import OrderedOnce, nested_choice

C_MATH = {"sqrt", "fabs", "exp", "log", "sin", "cos", "tan", "sinh", "cosh", "tanh", "asin", "acos", "atan", "atan2",
          "floor", "ceil", "fmax", "fmin", "fmod", "pow", "cbrt", "ldexp", "hypot", "expm1", "log1p"}
"""The libm functions the printed C may call, each through the macro FORCESTAB_<NAME>,
which the C source maps to the double or the float function (sqrt or sqrtf, ...)."""
PRODUCT_POWERS = 8
"""Integer powers up to this exponent are printed as products (half-integer ones as
products times a square root), never as pow."""


WORK_MACROS = re.compile(r"\bFORCESTAB_(R|NAN|INF|IS_ZERO|" + "|".join(sorted(n.upper() for n in C_MATH)) + "|"
                         + "|".join(sorted(n.removeprefix("FORCESTAB_") for n in REAL_CONSTANTS)) + r")\b")
"""The scalar type's macros in printed C, which :func:`work_code` moves to the work type."""


def work_code(code: str) -> str:
    """Printed C in the work type ``forcestab_work`` (always double; the exact crossing
    searches compute in it): every FORCESTAB_<X> of the scalar type as FORCESTAB_WORK_<X>."""
    return WORK_MACROS.sub(r"FORCESTAB_WORK_\1", code)


def _c_math(name: str) -> str:
    if name not in C_MATH:
        raise ValueError(f"the C printer has no macro for {name}")
    return f"FORCESTAB_{name.upper()}"


class CPrinter(OrderedOnce, C99CodePrinter):
    """C99 in the scalar type ``forcestab_real`` (double or float at compile time): every
    literal through FORCESTAB_R(x) (x or xF), every libm call through FORCESTAB_<NAME>
    (:data:`C_MATH`), NaN and infinity as FORCESTAB_NAN and FORCESTAB_INF; integer and
    half-integer powers as products (:data:`PRODUCT_POWERS`), (−1)^n of an integer n by
    its parity, exact rationals as quotients of literals, relations and their
    conjunctions as int (0 or 1), constants of the type as macros (:data:`REAL_CONSTANTS`)."""

    def _print_math_func(self, expr, nest=False, known=None):
        known = known or self.known_functions[expr.__class__.__name__]
        if not isinstance(known, str):
            known = next(name for test, name in known if test(*expr.args))
        macro = _c_math(known)
        if nest and len(expr.args) > 2:
            return f"{macro}({self._print(expr.args[0])}, {self._print(expr.func(*expr.args[1:]))})"
        return f"{macro}({', '.join(self._print(a) for a in expr.args)})"

    def _print_Max(self, expr):
        return self._print_math_func(expr, nest=True, known="fmax")

    def _print_Min(self, expr):
        return self._print_math_func(expr, nest=True, known="fmin")

    def _print_Pow(self, expr):
        base, exp = expr.args
        if base == -1 and not exp.is_number:
            n = self._print(exp)
            return f"(({n}) - 2*FORCESTAB_FLOOR(FORCESTAB_R(0.5)*({n})) < FORCESTAB_R(0.5) ? 1 : -1)"
        if exp.is_Float and float(2 * exp).is_integer():
            exp = sp.Rational(int(2 * exp), 2)
        if exp.is_Rational and exp.q in (1, 2) and abs(exp) <= PRODUCT_POWERS:
            whole = int(abs(exp) - sp.Rational(exp.q - 1, 2))
            factors = [self.parenthesize(base, 100)] * whole
            if exp.q == 2:
                factors.append(f"FORCESTAB_SQRT({self._print(base)})")
            product = "*".join(factors)
            product = product if len(factors) == 1 else f"({product})"
            return product if exp > 0 else f"(FORCESTAB_R(1.0)/{product})"
        if exp == sp.Rational(1, 3):
            return f"FORCESTAB_CBRT({self._print(base)})"
        return f"FORCESTAB_POW({self._print(base)}, {self._print(sp.Float(exp) if exp.is_Rational else exp)})"

    def _print_Float(self, flt):
        return f"FORCESTAB_R({super()._print_Float(flt)})"

    def _print_Rational(self, expr):
        if expr.q & (expr.q - 1) == 0 and abs(expr.p) < 2**24:
            return f"FORCESTAB_R({float(expr)!r})"
        return f"(FORCESTAB_R({expr.p}.0)/FORCESTAB_R({expr.q}.0))"

    def _print_Integer(self, expr):
        return str(int(expr)) if abs(int(expr)) < 2**24 else f"FORCESTAB_R({int(expr)}.0)"

    def _print_Symbol(self, expr):
        return expr.name if expr.name in REAL_CONSTANTS else super()._print_Symbol(expr)

    def _print_Infinity(self, expr):
        return "FORCESTAB_INF"

    def _print_NegativeInfinity(self, expr):
        return "(-FORCESTAB_INF)"

    def _print_NaN(self, expr):
        return "FORCESTAB_NAN"

    def _print_Pi(self, expr):
        return "FORCESTAB_R(3.14159265358979323846)"

    def _print_Exp1(self, expr):
        return "FORCESTAB_R(2.71828182845904523536)"

    def _print_BooleanTrue(self, expr):
        return "1"

    def _print_BooleanFalse(self, expr):
        return "0"

    def _print_Piecewise(self, expr):
        return nested_choice(self, expr, "(({c}) ? ({a}) : ({b}))")

    def _print_Guarded(self, expr):
        arg, condition, safe = (self._print(a) for a in expr.args)
        return f"(({condition}) ? ({arg}) : ({safe}))"

    def _print_And(self, expr):
        return " && ".join(f"({self._print(a)})" for a in expr.args)

    def _print_Or(self, expr):
        return " || ".join(f"({self._print(a)})" for a in expr.args)

    def _print_Not(self, expr):
        return f"!({self._print(expr.args[0])})"

    def _print_Equality(self, expr):
        """Exact equality without ``==`` (``-Wfloat-equal``): x integer (Mod(x, 1) = 0) as
        floor(x) >= x; otherwise a <= b and a >= b."""
        lhs, rhs = expr.args
        if rhs == 0 and isinstance(lhs, sp.Mod) and lhs.args[1] == 1:
            x = self._print(lhs.args[0])
            return f"(FORCESTAB_FLOOR({x}) >= {x})"
        a, b = self._print(lhs), self._print(rhs)
        return f"(({a} <= {b}) && ({a} >= {b}))"

    def _print_Unequality(self, expr):
        """a != b without ``!=`` (``-Wfloat-equal``): a < b or a > b."""
        a, b = (self._print(x) for x in expr.args)
        return f"(({a} < {b}) || ({a} > {b}))"


for _name in ("Abs", "Sqrt", "exp", "log", "sin", "cos", "tan", "sinh", "cosh", "tanh", "asin", "acos", "atan",
              "atan2", "floor", "ceiling", "Mod"):
    setattr(CPrinter, f"_print_{_name}", CPrinter._print_math_func)
CPrinter._print_Mod = lambda self, expr: self._print_math_func(expr, known="fmod")  # noqa: E731
