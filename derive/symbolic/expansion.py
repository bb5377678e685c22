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


def root_terms_below(expr, x, n):
    """The terms of order below x**n of the expansion at x = 0+ of ``expr`` = a + b √c, with
    a, b, c rational functions of x and the other symbols (one square root, x > 0): the value
    of :func:`terms_below`, each coefficient a fraction of the other symbols (so the same
    after ``cancel``). Exact, in the field of rational functions of the other symbols, as
    truncated Laurent series: a quotient from its lowest terms on, the root x^h g (c's lowest
    power x^{2h}) by the recursion of g² = c/x^{2h} from the square root of its lowest
    coefficient. None where ``expr`` is not of that form or that coefficient is not the
    square of a rational function (then ask :func:`terms_below`)."""
    parts = _root_parts(sp.sympify(expr), x)
    if parts is None:
        return None
    field, a, b, c = parts
    total = _quotient_series(*a, n, field)
    b_series = _quotient_series(*b, n, field)
    if b_series:
        root = _root_series(*c, n - min(b_series), field)
        if root is None:
            return None
        for i, bi in b_series.items():
            for j, rj in root.items():
                if i + j < n:
                    total[i + j] = total.get(i + j, field.zero) + bi * rj
    return sp.Add(*[coefficient.as_expr() * x**k for k, coefficient in sorted(total.items()) if coefficient])


def root_limit(expr, x, point):
    """``sp.limit(expr, x, point)`` (from the right at a finite point) of ``expr`` = a + b √c
    as in :func:`root_terms_below`, where it is finite: the constant term of the expansion at
    x = point+ (x = 1/t, t → 0+, at ∞) when no term of negative order is there. None
    otherwise (then ask ``sp.limit``)."""
    t = sp.Dummy("t", positive=True)
    series = root_terms_below(sp.sympify(expr).xreplace({x: 1 / t if point is sp.oo else point + t}), t, 1)
    return None if series is None or series.has(t) else series


def _root_parts(expr, x):
    """``expr`` = a + b √c as the field F of rational functions of its other symbols and the
    (numerator, denominator) of a, b and c, each a dict power of x -> coefficient in F; None
    where ``expr`` is not of that form."""
    from .zero import _fraction
    halves = {p for p in expr.atoms(sp.Pow) if p.exp == sp.Rational(1, 2)}
    radicands = {p.base for p in halves}
    if len(radicands) > 1 or expr.has(sp.Float) or expr.atoms(sp.Function) or any(r.has(*halves) for r in radicands):
        return None
    radicand = next(iter(radicands), sp.Integer(0))
    root = sp.Dummy("r")
    marked = expr.xreplace({p: root for p in halves})
    others = sorted((marked.free_symbols | radicand.free_symbols) - {x, root}, key=sp.default_sort_key)
    if not others:
        return None
    ring, *gens = sp.polys.rings.ring([x, root, *others], sp.QQ, sp.polys.orderings.lex)
    atoms = dict(zip([x, root, *others], gens))
    try:
        (num, den), (c_num, c_den) = (_fraction(e, atoms, ring) for e in (marked, radicand))
    except ValueError:
        return None
    if den.degree(1) > 0 or num.degree(1) > 1:
        return None
    field = sp.polys.fields.field(others, sp.QQ)[0]

    def by_power(p, r_power=0):
        """The terms of p with r^r_power: power of x -> coefficient in F."""
        grouped = {}
        for (k, e, *rest), coefficient in p.terms():
            if e == r_power:
                grouped.setdefault(k, {})[tuple(rest)] = coefficient
        return {k: field(field.ring.from_dict(terms)) for k, terms in grouped.items()}

    d = by_power(den)
    return field, (by_power(num), d), (by_power(num, 1), d), (by_power(c_num), by_power(c_den))


def _quotient_series(num: dict, den: dict, n: int, field) -> dict:
    """The Laurent series of num/den (dicts power -> coefficient in ``field``, den nonzero)
    to order below x**n: power -> coefficient, zeros left out."""
    if not num:
        return {}
    low_n, low_d = min(num), min(den)
    d0, q = den[low_d], []
    for k in range(max(n - (low_n - low_d), 0)):
        value = num.get(low_n + k, field.zero)
        for j in range(1, k + 1):
            value -= den.get(low_d + j, field.zero) * q[k - j]
        q.append(value / d0)
    return {low_n - low_d + k: c for k, c in enumerate(q) if c}


def _root_series(num: dict, den: dict, n: int, field):
    """√(num/den) at x = 0+ to order below x**n (power -> coefficient), or None where the
    lowest power of num/den is odd or its coefficient is not the square of an element of
    ``field`` (SymPy's root of it, factored, has a root left)."""
    if not num:
        return {}
    low = min(num) - min(den)
    if low % 2:
        return None
    count = n - low // 2
    if count <= 0:
        return {}
    series = _quotient_series(num, den, low + count, field)
    s = [series.get(low + k, field.zero) for k in range(count)]
    root = sp.sqrt(sp.factor(s[0].as_expr()))
    if any(not p.exp.is_Integer for p in root.atoms(sp.Pow)):
        return None
    g = [field.from_expr(root)]
    if g[0] ** 2 != s[0]:
        return None
    for k in range(1, count):
        value = s[k]
        for i in range(1, k):
            value -= g[i] * g[k - i]
        g.append(value / (2 * g[0]))
    return {low // 2 + k: c for k, c in enumerate(g) if c}
