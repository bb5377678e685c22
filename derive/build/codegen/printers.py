"""The printers of the three backends: C99 (small integer powers as products, exact
rationals as double quotients), standalone Python on ``math`` (the same products;
quotients, square roots, powers and exponentials through helpers that give IEEE
results, ±inf or NaN, as the C does, instead of raising) and Python building CasADi
SX expressions. Knows no model."""
from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter


class Guarded(sp.Function):
    """``arg`` where ``condition`` holds, ``safe`` elsewhere: the argument of a function in
    a branch of a Piecewise, made harmless where the branch is not chosen
    (:func:`derive.build.codegen.guarded`). A function of its own so that SymPy does not
    move it outside the function it guards (as it does a Piecewise under a power)."""

    nargs = 3

    @classmethod
    def eval(cls, arg, condition, safe):
        if condition == sp.true:
            return arg
        if condition == sp.false:
            return safe
        return None

    def _eval_is_real(self):
        return self.args[0].is_real and self.args[2].is_real


def _nested_choice(printer, expr: sp.Piecewise, pattern: str) -> str:
    """A Piecewise as nested choices ``pattern.format(c=condition, a=value, b=otherwise)``."""
    *cases, (last, cond) = expr.args
    if cond != sp.true:
        raise ValueError("Piecewise needs a final True branch")
    code = printer._print(last)
    for value, condition in reversed(cases):
        code = pattern.format(c=printer._print(condition), a=printer._print(value), b=code)
    return code


REAL_CONSTANTS = {
    "FORCESTAB_UNIT_ROUNDOFF": (2.0**-53, 2.0**-24, "the unit roundoff of the scalar type"),
    "FORCESTAB_EPSILON": (2.0**-52, 2.0**-23, "the machine epsilon of the scalar type (twice the unit roundoff)"),
    "FORCESTAB_CUBIC_RANGE": (80.0, 8.0, "x with products of seven factors e^x (and the gain's powers) finite"),
    "FORCESTAB_EXP_RANGE": (350.0, 40.0, "x with e^(+-2x) and products of two such factors normal"),
}
"""Constants of the scalar type, as SymPy symbols (:func:`real_constant`): name -> (value
in double, value in float, meaning). The C source defines each as a macro for the type
it is compiled with (``FORCESTAB_REAL``); Python and CasADi compute in double and print
the double value."""


def real_constant(name: str) -> sp.Symbol:
    """The symbol of a constant of the scalar type (:data:`REAL_CONSTANTS`)."""
    if name not in REAL_CONSTANTS:
        raise KeyError(f"{name} is not in REAL_CONSTANTS")
    return sp.Symbol(name, positive=True)


def real_values(expr, real: str = "double"):
    """``expr`` with every constant of the scalar type at its value in ``real`` (double
    or float; for numeric references and samplers that evaluate the printed expressions)."""
    column = ("double", "float").index(real)
    return expr.subs({sp.Symbol(n, positive=True): sp.Float(v[column], 17) for n, v in REAL_CONSTANTS.items()})


def double_values(expr):
    """:func:`real_values` in double."""
    return real_values(expr, "double")


def real_text(name: str) -> str:
    """A constant of the scalar type as written in texts: ``350 (float: 40)``."""
    from ...domains import number
    double, single, _ = REAL_CONSTANTS[name]
    return f"{number(double)} (float: {number(single)})"


C_MATH = {"sqrt", "fabs", "exp", "log", "sin", "cos", "tan", "sinh", "cosh", "tanh", "asin", "acos", "atan", "atan2",
          "floor", "ceil", "fmax", "fmin", "fmod", "pow", "cbrt", "ldexp", "hypot", "expm1", "log1p"}
"""The libm functions the printed C may call, each through the macro FORCESTAB_<NAME>,
which the C source maps to the double or the float function (sqrt or sqrtf, ...)."""
PRODUCT_POWERS = 8
"""Integer powers up to this exponent are printed as products (half-integer ones as
products times a square root), never as pow."""


def _c_math(name: str) -> str:
    if name not in C_MATH:
        raise ValueError(f"the C printer has no macro for {name}")
    return f"FORCESTAB_{name.upper()}"


class CPrinter(C99CodePrinter):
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
        return _nested_choice(self, expr, "(({c}) ? ({a}) : ({b}))")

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


def _positive_power(base, exp):
    """base**exp unevaluated, or base itself for exp = 1."""
    return base if exp == 1 else sp.Pow(base, exp, evaluate=False)


PYTHON_HELPERS = ("_sqrt", "_div", "_pow", "_exp", "_sinh", "_cosh")
"""The helpers of the generated Python module that printed code may call."""


class _DoubleConstants:
    """Constants of the scalar type (:data:`REAL_CONSTANTS`) at their double values, and
    :class:`Guarded` as a conditional expression."""

    def _print_Guarded(self, expr):
        arg, condition, safe = (self._print(a) for a in expr.args)
        return f"({arg} if {condition} else {safe})"

    def _print_Symbol(self, expr):
        if expr.name in REAL_CONSTANTS:
            return repr(REAL_CONSTANTS[expr.name][0])
        return super()._print_Symbol(expr)


class PyPrinter(_DoubleConstants, PythonCodePrinter):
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


class CasadiPrinter(_DoubleConstants, PythonCodePrinter):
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
