"""Physical units of parameters, symbolically: a unit text such as ``N m/V`` or
``kg m^2`` as a SymPy quantity, and the check that an expression of parameters is
dimensionless in their units. Knows no model."""
from __future__ import annotations

import sympy as sp
from sympy.physics import units as u

SYMBOLS = {"N": u.newton, "m": u.meter, "s": u.second, "kg": u.kilogram, "V": u.volt, "A": u.ampere,
           "rad": sp.Integer(1), "1": sp.Integer(1)}
BASE = [u.kilogram, u.meter, u.second, u.ampere]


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
    return sp.simplify(u.convert_to(expr.subs({sym: quantity(text) for sym, text in units.items()}), BASE))


def dimensionless(expr, units: dict) -> tuple[bool, str]:
    """Whether ``expr`` is a pure number in the ``units`` of its symbols, and its unit."""
    unit = in_base_units(expr, units)
    return not unit.has(*BASE), str(unit)
