"""Expressions printed in double-double: every operation on (hi, lo) pairs by the helpers of
:mod:`derive.gain_delay` (``_dd_add``, ``_dd_sub``, ``_dd_mul``, ``_dd_div``, ``_dd_sqrt``; in C
the same steps in gain_delay_scan.j2), so that a coefficient or an output scaling of a crossing
search keeps its digits to about ε² where the double expression rounds at every step. Knows no
model. The kinds printed: sums, products, quotients, integer and half-integer powers, integers and
exact doubles, rationals (a quotient of two integers), symbols (a double with low part 0); any other
kind raises :class:`Unsupported` and the caller keeps the double code."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

EXACT = 2**53
"""Integers below this magnitude are exact doubles."""


class Unsupported(ValueError):
    """An expression kind the double-double printer does not print."""


@dataclass(frozen=True)
class Spelling:
    """How one backend writes a pair: ``of`` a double as a pair, ``call`` of a helper (its name without
    the leading ``_dd_``), ``number`` a double literal, ``name`` a symbol; ``pairs``: the symbols that
    hold pairs already (the temporaries of a CSE in pairs)."""

    of: str
    call: str
    number: object
    name: object
    pairs: frozenset = frozenset()

    def pair(self, code: str) -> str:
        return self.of.format(code)

    def op(self, helper: str, *args: str) -> str:
        return self.call.format(helper) + "(" + ", ".join(args) + ")"


def python_spelling(printer) -> Spelling:
    """The generated Python module's pairs (tuples, the embedded ``_dd_*`` helpers)."""
    return Spelling("({}, 0.0)", "_dd_{}", lambda x: repr(float(x)), printer.doprint)


def c_spelling(printer, prefix: str) -> Spelling:
    """The generated C's pairs (the struct ``<prefix>dd`` of the scan helpers), in the work type."""
    return Spelling(prefix + "dd_of({})", prefix + "dd_{}", lambda x: f"FORCESTAB_WORK_R({float(x)!r})",
                    printer.doprint)


def _integer(n: int, spell: Spelling) -> str:
    if abs(n) >= EXACT:
        raise Unsupported(f"the integer {n} is not an exact double")
    return spell.pair(spell.number(n))


def _power(base: str, k: int, spell: Spelling) -> str:
    """base^k, k >= 1, by squaring."""
    result, square = None, base
    while k:
        if k & 1:
            result = square if result is None else spell.op("mul", result, square)
        k >>= 1
        if k:
            square = spell.op("mul", square, square)
    return result


def code(expr, spell: Spelling) -> str:
    """``expr`` printed as nested pair operations (:class:`Unsupported` for another kind)."""
    expr = sp.sympify(expr)
    if expr.is_Symbol:
        return spell.name(expr) if expr in spell.pairs else spell.pair(spell.name(expr))
    if expr.is_Integer:
        return _integer(int(expr), spell)
    if expr.is_Rational:
        return spell.op("div", _integer(int(expr.p), spell), _integer(int(expr.q), spell))
    if expr.is_Float:
        return spell.pair(spell.number(float(expr)))
    if expr.is_Add:
        terms = expr.as_ordered_terms()
        result = code(terms[0], spell)
        for term in terms[1:]:
            negative = term.could_extract_minus_sign()
            result = spell.op("sub" if negative else "add", result, code(-term if negative else term, spell))
        return result
    if expr.is_Mul:
        coefficient, factors = expr.as_coeff_mul()
        numerator, denominator = [], []
        for factor in factors:
            if factor.is_Pow and factor.exp.is_Rational and factor.exp.is_negative:
                denominator.append(factor.base ** -factor.exp)
            else:
                numerator.append(factor)
        if coefficient.is_Rational and coefficient.q != 1:
            denominator.append(sp.Integer(coefficient.q))
            coefficient = sp.Integer(coefficient.p)
        if coefficient != 1 and coefficient != -1 or not numerator:
            numerator.insert(0, abs(coefficient))
        result = code(numerator[0], spell)
        for factor in numerator[1:]:
            result = spell.op("mul", result, code(factor, spell))
        if denominator:
            below = code(denominator[0], spell)
            for factor in denominator[1:]:
                below = spell.op("mul", below, code(factor, spell))
            result = spell.op("div", result, below)
        return spell.op("sub", _integer(0, spell), result) if coefficient.is_negative else result
    if expr.is_Pow:
        base, exp = expr.args
        if not (exp.is_Rational and exp.q in (1, 2)) or exp == 0:
            raise Unsupported(f"the power {expr}")
        inner = code(base, spell)
        if exp.q == 2:
            inner = spell.op("sqrt", inner)
        top = _power(inner, abs(int(exp.p)), spell)
        return spell.op("div", _integer(1, spell), top) if exp.is_negative else top
    raise Unsupported(f"the expression kind {type(expr).__name__}")
