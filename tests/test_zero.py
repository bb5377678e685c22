"""derive.symbolic.zero.is_zero gives sp.simplify(expr) == 0's answer."""
from __future__ import annotations

import sympy as sp

from derive.symbolic.zero import (
    is_zero,
    vanishes_at_roots,
    vanishes_by_pythagoras,
    vanishes_modulo_square_roots,
    vanishes_with_square_roots,
)


def test_is_zero_answers_as_simplify_does():
    x, y, w, h = sp.symbols("x y w h", positive=True)
    cases = [x / (x + 1) + 1 / (x + 1) - 1, x**2 - y**2 - (x - y) * (x + y), x / (x + y) - 1 + y / (x + y) + x * y,
             sp.sin(x)**2 + sp.cos(x)**2 - 1, sp.sin(x)**2 - sp.cos(x),
             (sp.cosh(w * h) + sp.sinh(w * h)).rewrite(sp.exp) - sp.exp(w * h), sp.exp(w * h) - sp.exp(h),
             sp.Float(0.5) * x - x / 2, sp.Integer(0), sp.sqrt(x) * sp.sqrt(y) - sp.sqrt(x * y)]
    for expr in cases:
        assert is_zero(expr) == (sp.simplify(expr) == 0), expr


def test_vanishes_by_pythagoras_proves_only_zeros():
    """True only for differences that are 0 (angle sums expanded, sin² + cos² = 1 used);
    False (undecided) for nonzero ones and for what it cannot reduce."""
    w, t, tau = sp.symbols("omega t tau", positive=True)
    zeros = [sp.sin(w * t) * sp.sin(w * t + w * tau) + sp.cos(w * t) * sp.cos(w * t + w * tau) - sp.cos(w * tau),
             sp.sin(w * t)**2 * sp.cos(w * t + w * tau) / sp.cos(w * t) - sp.sin(w * t) * sp.sin(w * t + w * tau)
             + sp.cos(w * tau) - sp.cos(w * t + w * tau) / sp.cos(w * t),
             sp.sin(2 * t) - 2 * sp.sin(t) * sp.cos(t), sp.Integer(0)]
    others = [sp.sin(t)**2 - sp.cos(t), sp.sin(t + tau) - sp.sin(t) * sp.cos(tau), sp.exp(t) * sp.sin(t)**2 - 1, t - 1]
    assert all(vanishes_by_pythagoras(e) and sp.simplify(e) == 0 for e in zeros)
    assert not any(vanishes_by_pythagoras(e) for e in others)


def test_vanishes_modulo_square_roots_proves_only_zeros():
    """True only for differences that are 0 with √b as a root r of r² = b (a root of a
    discriminant in a quotient, its odd powers, an exponential beside it); False for
    nonzero ones (a root of a product is not the product of the roots) and where it
    does not apply (nested roots, inexact numbers)."""
    x, y, lam, tau = sp.symbols("x y lambda tau")
    r = sp.sqrt(x**2 + 4 * y)
    root = (-x + r) / 2
    e = sp.exp(-lam * tau)
    zeros = [root**2 + x * root - y, (x + r) * (x - r) * e + 4 * y * e, 2 * y / (x + r) - root,
             1 / (x - r) + (x + r) / (4 * y), sp.Integer(0)]
    others = [root**2 - y, sp.sqrt(x * y) - sp.sqrt(x) * sp.sqrt(y), sp.sqrt(1 + sp.sqrt(x)) - x,
              sp.Float(0.5) * r - x, x - y]
    assert all(vanishes_modulo_square_roots(e) and vanishes_with_square_roots(e) for e in zeros)
    assert all(sp.simplify(e) == 0 for e in zeros)
    assert not any(vanishes_modulo_square_roots(e) for e in others)


def test_vanishes_at_roots_proves_only_zeros():
    """True only for expressions that are 0 at the common roots of the relations (the two
    roots W1, W2 of a w² + b w + c by Vieta, a square root √(1 + W/a) beside them, one-root
    and symmetric expressions); False for nonzero ones and where the leading monomials of
    the relations are not coprime (no Gröbner basis by the first criterion)."""
    a, b, c = sp.symbols("a b c", positive=True)
    w1, w2 = sp.symbols("W1 W2", positive=True)
    vieta = [a * (w1 + w2) + b, a * w2**2 + b * w2 + c]
    d = sp.sqrt(1 + w1 / a)
    zeros = [a * w1**2 + b * w1 + c, w1 * w2 - c / a, 1 / (w1 + w2) + a / b, d**2 * a - a - w1,
             (d * sp.sqrt(a) - sp.sqrt(a + w1)) * (a * w2**2 + b * w2 + c), sp.Integer(0)]
    others = [w1 - w2, a * w1**2 + c, d - 1, w1 * w2 + c / a]
    assert all(vanishes_at_roots(e, (w1, w2), vieta, (a, b, c)) for e in zeros)
    assert not any(vanishes_at_roots(e, (w1, w2), vieta, (a, b, c)) for e in others)
    assert not vanishes_at_roots(w1 * w2 - c / a, (w1, w2), [a * (w1 + w2) + b, a * w1 * w2 - c], (a, b, c))
