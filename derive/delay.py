"""Rational approximations of the delay factor e^{−s} (s = λτ). Knows no model."""
from __future__ import annotations

from math import factorial

import sympy as sp


def pade(m: int, n: int):
    """The [m/n] Padé approximant of e^{−s} as a function of s; [0/1] is the paper's
    lag 1/(1 + s) (drill paper, text after (16))."""
    if m < 0 or n < 0 or m + n == 0:
        raise ValueError("Padé orders must be non-negative and not both zero")

    def approximant(s):
        num = sum(sp.Rational(factorial(m + n - k) * factorial(m), factorial(m + n) * factorial(k) * factorial(m - k)) * (-s) ** k
                  for k in range(m + 1))
        den = sum(sp.Rational(factorial(m + n - k) * factorial(n), factorial(m + n) * factorial(k) * factorial(n - k)) * s ** k
                  for k in range(n + 1))
        return num / den

    return approximant


LAG = pade(0, 1)


def pade_order(name: str) -> tuple[int, int] | None:
    """(m, n) of a method name ``padeMN`` (one digit each), else None."""
    if len(name) == 6 and name.startswith("pade") and name[4:].isdigit():
        return int(name[4]), int(name[5])
    return None
