"""Physical units of parameters, symbolically: a unit text such as ``N m/V`` or
``kg m^2`` as a product of powers of the SI base units kilogram, metre, second and ampere
(positive symbols), and the check that an expression of parameters is dimensionless in
their units. Knows no model."""
from __future__ import annotations

import sympy as sp

BASE = list(sp.symbols("kilogram meter second ampere", positive=True))
_KG, _M, _S, _A = BASE
SYMBOLS = {"N": _KG * _M / _S**2, "m": _M, "s": _S, "kg": _KG, "V": _KG * _M**2 / (_S**3 * _A), "A": _A,
           "rad": sp.Integer(1), "1": sp.Integer(1)}
"""The unit names of parameter texts in the base units (newton kg m/s², volt kg m²/(s³ A))."""


def quantity(text: str) -> sp.Expr:
    """The unit ``text`` (factors separated by spaces, one ``/``, powers as ``^n``)."""
    numerator, _, denominator = text.partition("/")

    def product(part: str) -> sp.Expr:
        result = sp.Integer(1)
        for factor in part.split():
            name, _, power = factor.partition("^")
            if name not in SYMBOLS:
                raise ValueError(f"unknown unit {name!r} in {text!r}; known: {', '.join(SYMBOLS)}")
            result *= SYMBOLS[name] ** sp.Integer(power or 1)
        return result

    return product(numerator) / product(denominator)


def in_base_units(expr, units: dict) -> sp.Expr:
    """``expr`` with every symbol replaced by its unit (``units``: symbol -> unit text),
    in kilogram, metre, second and ampere."""
    return sp.simplify(expr.subs({sym: quantity(text) for sym, text in units.items()}))


def dimensionless(expr, units: dict) -> tuple[bool, str]:
    """Whether ``expr`` is a pure number in the ``units`` of its symbols, and its unit."""
    unit = in_base_units(expr, units)
    return not unit.has(*BASE), str(unit)
