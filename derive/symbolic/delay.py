"""Rational approximations of the delay factor e^{−s} (s = λτ), symbolically. Knows
no model; the coefficients come from :func:`derive.pade.coefficients`."""
from __future__ import annotations

import sympy as sp

from ..pade import coefficients


def pade(m: int, n: int):
    """The [m/n] Padé approximant of e^{−s} as a function of s; [0/1] is the paper's
    lag 1/(1 + s) (drill paper, text after (16))."""
    num, den = coefficients(m, n)

    def approximant(s):
        return (sum(sp.Rational(c.numerator, c.denominator) * s**k for k, c in enumerate(num))
                / sum(sp.Rational(c.numerator, c.denominator) * s**k for k, c in enumerate(den)))

    return approximant


LAG = pade(0, 1)
