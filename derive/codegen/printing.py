"""What the printers of every backend (:mod:`derive.codegen.backends`) share: the
guarded argument of a Piecewise branch, nested choices, and the constants of the
scalar type (:mod:`derive.symbolic.scalar`) printed at their double values. Knows no
model."""
from __future__ import annotations

import functools

import sympy as sp
from sympy.core.mul import _keep_coeff
from sympy.printing.precedence import PRECEDENCE, precedence

from ..symbolic.scalar import REAL_CONSTANTS


class Guarded(sp.Function):
    """``arg`` where ``condition`` holds, ``safe`` elsewhere: the argument of a function in
    a branch of a Piecewise, made harmless where the branch is not chosen
    (:func:`derive.codegen.guarded`). A function of its own so that SymPy does not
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


def nested_choice(printer, expr: sp.Piecewise, pattern: str) -> str:
    """A Piecewise as nested choices ``pattern.format(c=condition, a=value, b=otherwise)``."""
    *cases, (last, cond) = expr.args
    if cond != sp.true:
        raise ValueError("Piecewise needs a final True branch")
    code = printer._print(last)
    for value, condition in reversed(cases):
        code = pattern.format(c=printer._print(condition), a=printer._print(value), b=code)
    return code


def positive_power(base, exp):
    """base**exp unevaluated, or base itself for exp = 1."""
    return base if exp == 1 else sp.Pow(base, exp, evaluate=False)


@functools.lru_cache(maxsize=1 << 16)
def _ordered_terms(expr, order) -> tuple:
    return tuple(expr.as_ordered_terms(order=order))


@functools.lru_cache(maxsize=1 << 16)
def ordered_factors(expr) -> tuple:
    """The factors of a product in SymPy's printing order (``as_ordered_factors``), found once per
    product for every printer."""
    return tuple(expr.as_ordered_factors())


@functools.lru_cache(maxsize=1 << 16, typed=True)
def _precedence(expr) -> int:
    return precedence(expr)


def precedence_of(item) -> int:
    """SymPy's ``precedence`` of ``item``, remembered per expression for every printer (a
    product's asks whether its negative is itself, building that negative)."""
    return _precedence(item) if isinstance(item, sp.Basic) else precedence(item)


@functools.lru_cache(maxsize=1 << 16, typed=True)
def _product(expr) -> tuple:
    """What SymPy's code printer (``CodePrinter._print_Mul``) reads of a product before it prints
    the factors, found once per product for every printer: the sign, the factors of the numerator
    and of the denominator in printing order, and which denominators it parenthesizes."""
    coeff, rest = expr.as_coeff_Mul()
    sign = ""
    if coeff < 0:
        expr, sign = _keep_coeff(-coeff, rest), "-"
    numerator, denominator, parenthesized = [], [], []
    for item in ordered_factors(expr):
        if item.is_commutative and item.is_Pow and item.exp.is_Rational and item.exp.is_negative:
            if item.exp != -1:
                denominator.append(sp.Pow(item.base, -item.exp, evaluate=False))
            else:
                if len(item.args[0].args) != 1 and isinstance(item.base, sp.Mul):
                    parenthesized.append(item)
                denominator.append(sp.Pow(item.base, -item.exp))
        else:
            numerator.append(item)
    wrapped = tuple(denominator.index(item.base) for item in parenthesized if item.base in denominator)
    return sign, tuple(numerator or [sp.S.One]), tuple(denominator), wrapped


@functools.lru_cache(maxsize=1 << 16)
def _holds_re(expr) -> bool:
    """Whether ``expr`` holds a ``re(...)`` (remembered per subexpression and shared by every printer)."""
    return isinstance(expr, sp.re) or any(_holds_re(a) for a in expr.args if not a.is_Atom)


@functools.lru_cache(maxsize=1 << 16)
def _printed(printer, expr) -> str:
    return super(OrderedOnce, printer).doprint(expr)


class OrderedOnce:
    """The terms of a sum in SymPy's printing order, found once per sum and order and shared by
    every printer (each backend prints the same temporaries; ordering is most of printing's cost),
    and so the parts of a product (:func:`_product`) and every precedence (:func:`precedence_of`);
    an expression printed once per printer (the same conditions recur in every function of a
    model, the same expressions in the searches' and crossings' views). Sums, products and
    parentheses are printed as SymPy's code printers print them (``StrPrinter._print_Add``,
    ``parenthesize``, ``CodePrinter._print_Mul`` in the default order), from those parts."""

    def parenthesize(self, item, level, strict=False):
        prec = precedence_of(item)
        if prec < level or (not strict and prec <= level):
            return f"({self._print(item)})"
        return self._print(item)

    def _print_Add(self, expr, order=None):
        prec = precedence_of(expr)
        parts = []
        for term in self._as_ordered_terms(expr, order=order):
            text = self._print(term)
            if text.startswith("-") and not term.is_Add:
                sign, text = "-", text[1:]
            else:
                sign = "+"
            parts.extend([sign, f"({text})" if precedence_of(term) < prec or term.is_Add else text])
        sign = parts.pop(0)
        return ("" if sign == "+" else sign) + " ".join(parts)

    def _print_Mul(self, expr):
        if expr in getattr(self, "math_macros", {}):  # the C printer's named constants (M_PI_2, ...)
            return super()._print_Mul(expr)
        prec = precedence_of(expr)
        sign, numerator, denominator, wrapped = _product(expr)
        if len(numerator) == 1 and sign == "-":
            top = [self.parenthesize(numerator[0], 0.5 * (PRECEDENCE["Pow"] + PRECEDENCE["Mul"]))]
        else:
            top = [self.parenthesize(x, prec) for x in numerator]
        bottom = [self.parenthesize(x, prec) for x in denominator]
        for index in wrapped:
            bottom[index] = f"({bottom[index]})"
        if not denominator:
            return sign + "*".join(top)
        if len(denominator) == 1:
            return sign + "*".join(top) + "/" + bottom[0]
        return sign + "*".join(top) + "/(" + "*".join(bottom) + ")"

    def _as_ordered_terms(self, expr, order=None):
        order = order or self.order
        if order in ("old", "none"):
            return super()._as_ordered_terms(expr, order)
        return list(_ordered_terms(expr, order))

    def doprint(self, expr, assign_to=None):
        if assign_to is None and isinstance(expr, sp.Basic):
            try:
                return _printed(self, expr)
            except TypeError:  # unhashable (a mutable matrix)
                pass
        return super().doprint(expr, assign_to)

    def _handle_UnevaluatedExpr(self, expr):
        """SymPy's removal of ``re`` around UnevaluatedExpr, skipped where there is no ``re``
        (its ``replace`` walks the whole tree and gives it back unchanged there)."""
        try:
            if not _holds_re(expr):
                return expr
        except TypeError:  # unhashable (a mutable matrix)
            pass
        return super()._handle_UnevaluatedExpr(expr)


class DoubleConstants:
    """Constants of the scalar type (:data:`REAL_CONSTANTS`) at their double values, and
    :class:`Guarded` as a conditional expression."""

    def _print_Guarded(self, expr):
        arg, condition, safe = (self._print(a) for a in expr.args)
        return f"({arg} if {condition} else {safe})"

    def _print_Symbol(self, expr):
        if expr.name in REAL_CONSTANTS:
            return repr(REAL_CONSTANTS[expr.name][0])
        return super()._print_Symbol(expr)
