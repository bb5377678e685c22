"""The constants of the generated code's scalar type (double or float in C) as SymPy
symbols: criteria write their rounding bounds in them, the printers print them (a
macro in C, the double value in Python and CasADi), references substitute their
values. Knows no model."""
from __future__ import annotations

import sympy as sp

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
    from ..domains import number
    double, single, _ = REAL_CONSTANTS[name]
    return f"{number(double)} (float: {number(single)})"
