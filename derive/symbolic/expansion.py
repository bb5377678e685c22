"""Series expansions of derived expressions at a point, faster than ``sp.series``
where SymPy's direct expansion is already complete. Knows no model."""
from __future__ import annotations

import sympy as sp


def terms_below(expr, x, n):
    """The terms of the expansion of ``expr`` at x = 0+ of order below x**n, as
    ``sp.series(expr, x, 0, n).removeO()`` gives them. ``nseries`` first, which expands
    once without ``series``' repeated attempts at more terms: its order term O(x**k),
    k >= n, says that every term below x**n is there; otherwise ``series``."""
    expanded = sp.sympify(expr).nseries(x, 0, n)
    order = expanded.getO()
    if order is not None and order in sp.Order(x**n):
        return expanded.removeO()
    return sp.series(expr, x, 0, n).removeO()


def root_terms_below(a, b, radicand, x, n):
    """The terms of order below x**n of a + b √radicand at x = 0+, expanded: ``a`` and ``b``
    Laurent polynomials in x (b's lowest power x**k), ``radicand`` a polynomial in x whose
    constant term r0 is positive. √radicand = √r0 Σ_j binomial(1/2, j) u^j with
    u = (radicand − r0)/r0 (the binomial series; u has no constant term, so the terms below
    x**(n − k) come from j < n − k), each power of u truncated in the polynomial ring: the
    Laurent expansion is unique, so these are the terms of :func:`terms_below`, without
    ``nseries``' expansion of the root. Other forms go to :func:`terms_below`."""
    r = sp.Poly(radicand, x)
    r0 = r.coeff_monomial(1)
    low, lowest_a = _lowest_power(b, x), _lowest_power(a, x)
    if low is None or lowest_a is None or not r0.is_positive:
        return terms_below(a + b * sp.sqrt(radicand), x, n)
    m = n - low
    u = sp.Poly((r - r0).as_expr() / r0, x)
    root, power = sp.Integer(0), sp.Poly(1, x, domain=u.domain)
    for j in range(max(m, 0)):
        root += sp.binomial(sp.Rational(1, 2), j) * power.as_expr()
        kept = {k: c for k, c in (power * u).as_dict().items() if k[0] < m}
        power = sp.Poly.from_dict(kept or {(0,): 0}, x, domain=u.domain)
    expanded = sp.expand(a + b * sp.sqrt(r0) * root)
    return sp.Add(*[t for t in sp.Add.make_args(expanded) if t.as_coeff_exponent(x)[1] < n])


def _lowest_power(expr, x):
    """The lowest power of x in the Laurent polynomial ``expr`` (0 for 0), or None where a term
    is not a coefficient free of x times an integer power of x."""
    powers = []
    for t in sp.Add.make_args(sp.expand(expr)):
        c, k = t.as_coeff_exponent(x)
        if c.has(x) or not k.is_Integer:
            return None
        powers.append(int(k))
    return min(powers, default=0)
