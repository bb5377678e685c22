"""Interior extrema of a univariate expression A(x) + B(x)·√C(x) with rational A, B
and C and exact (rational) coefficients: the real zeros of its derivative, by
rationalizing the equation (squaring it) and keeping the candidates that solve the
unsquared one. Knows no model."""
from __future__ import annotations

import sympy as sp


def critical_points(expr, x: sp.Symbol, low=0, digits: int = 30) -> list[float]:
    """Real x > ``low`` at which d expr/dx = 0, sorted.

    With expr = A + B √C, the derivative is P + Q √C + S/√C (P = A′, Q = B′,
    S = B C′/2); times √C it vanishes where P √C = −(Q C + S), hence where
    P² C = (Q C + S)². The real roots of the numerator of P² C − (Q C + S)² (every
    root to ``digits`` digits, the real ones kept) are the candidates; each is kept if
    it solves the unsquared equation to ``digits`` − 5 digits. ValueError for more than
    one square root of an expression in x."""
    expr = sp.expand(expr)
    radicals = {p for p in expr.atoms(sp.Pow) if p.exp == sp.Rational(1, 2) and p.base.has(x)}
    if len(radicals) > 1:
        raise ValueError(f"expected at most one square root in {x}, found {len(radicals)}")
    if radicals:
        (root,) = radicals
        c, b = root.base, sp.cancel(expr.coeff(root))
        a = sp.cancel(expr - b * root)
    else:
        c, b, a = sp.Integer(1), sp.Integer(0), sp.cancel(expr)
    p, q, s = sp.diff(a, x), sp.diff(b, x), b * sp.diff(c, x) / 2
    squared = sp.numer(sp.together(p**2 * c - (q * c + s) ** 2))
    if not squared.has(x):
        return []
    unsquared = p * sp.sqrt(c) + q * c + s
    scale = sp.Abs(p) * sp.sqrt(sp.Abs(c)) + sp.Abs(q * c) + sp.Abs(s)
    found = []
    for r in sp.Poly(sp.expand(squared), x).nroots(n=digits, maxsteps=500):
        if abs(sp.im(r)) > 10 ** (5 - digits) * max(1, abs(r)):
            continue
        value = sp.re(r)
        if value > low and abs(sp.N(unsquared.subs(x, value), digits)) <= 10 ** (5 - digits) * sp.N(
                scale.subs(x, value), digits):
            found.append(float(value))
    return sorted(set(found))
