"""Small symbolic tools of this derivation: positivity certificates, proportionality of
two polynomials, square roots of perfect squares and limits with them taken."""
from __future__ import annotations

import sympy as sp

from ...symbolic import criteria, expansion


def positive(expr) -> tuple[bool, str]:
    """Certificate that a polynomial in the parameters is positive on their domains:
    every term nonnegative, and positive with the nonnegative parameters at 0."""
    expr = sp.expand(expr)
    nonnegative = sorted((p for p in expr.free_symbols if not p.is_positive), key=sp.default_sort_key)
    holds, evidence = criteria.all_terms_nonnegative(expr)
    if not holds:
        return criteria.positive_by_am_gm(expr)
    rest, rest_evidence = criteria.all_terms_positive(expr.subs({p: 0 for p in nonnegative}))
    at = ", ".join(p.name for p in nonnegative)
    return holds and rest, evidence + (f"; with {at} = 0: {rest_evidence}" if at else "")


def proportional(p, q, variables) -> tuple[sp.Expr, bool]:
    """The constant c with p = c q for two polynomials in ``variables`` (an exponential
    e^{-lambda tau} after lambda: later variables are replaced first), and whether
    p = c q holds (in the polynomial ring of the variables: p d = q n for c = n/d)."""
    marks = sp.symbols(f"z0:{len(variables)}")

    def marked(e):
        e = sp.expand(e)
        mapping = {}
        for var, mark in zip(variables, marks):
            if isinstance(var, sp.exp):
                # Every exponential a positive integer power k of var: mark**k, all at once
                # (what subs gives); otherwise subs, later variables first.
                powers = {a: sp.cancel(a.args[0] / var.args[0]) for a in e.atoms(sp.exp)}
                if not all(k.is_Integer and k > 0 for k in powers.values()):
                    for var_, mark_ in reversed(list(zip(variables, marks))):
                        e = e.subs(var_, mark_)
                    return sp.Poly(e, *marks)
                mapping.update({a: mark**k for a, k in powers.items()})
            else:
                mapping[var] = mark
        return sp.Poly(e.xreplace(mapping), *marks)

    p_, q_ = marked(p), marked(q)
    c = sp.cancel(p_.LC() / q_.LC())
    numerator, denominator = sp.fraction(c)
    return c, (p_ * denominator - q_ * numerator).is_zero


def square_roots(expr):
    """``expr`` with the square root of every perfect square taken (bases factored)."""
    return expr.replace(lambda e: e.is_Pow and e.exp == sp.Rational(1, 2), lambda e: sp.sqrt(sp.factor(e.base)))


def limit(expr, var, point):
    """A limit, square roots of perfect squares taken: exactly by ``expansion.root_limit``
    where it applies (a rational function after the roots are taken, so ``factor`` gives it the
    same form as SymPy's limit), by SymPy otherwise."""
    value = expansion.root_limit(expr, var, point)
    return sp.factor(square_roots(sp.limit(expr, var, point) if value is None else value))


def terms_below(expr, var, n):
    """The terms of the expansion at var = 0+ below var**n, square roots of perfect squares
    taken, cancelled and expanded: exactly by ``expansion.root_terms_below`` where it
    applies (the same value, so the same expanded fraction), by SymPy's series otherwise."""
    series = expansion.root_terms_below(expr, var, n)
    return sp.expand(sp.cancel(square_roots(expansion.terms_below(expr, var, n) if series is None else series)))
