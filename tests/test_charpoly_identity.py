"""charpoly.is_characteristic_polynomial: an exact identity test of c0 det(λI − A) against given
coefficients, on matrices whose characteristic polynomial is known by hand."""
from __future__ import annotations

import sympy as sp

from derive.symbolic import charpoly

k, c, m, s = sp.symbols("k c m s", positive=True)


def test_mass_spring_damper():
    a = sp.Matrix([[0, 1], [-k / m, -c / m]])   # det(λI − A) = λ² + (c/m) λ + k/m
    assert charpoly.is_characteristic_polynomial(a, [m, c, k])
    assert charpoly.is_characteristic_polynomial(a, [2 * m * s, 2 * c * s, 2 * k * s])
    assert not charpoly.is_characteristic_polynomial(a, [m, c, k + 1])
    assert not charpoly.is_characteristic_polynomial(a, [m, c])


def test_companion_matrix():
    a0, a1, a2 = sp.symbols("a0 a1 a2")
    a = sp.Matrix([[0, 1, 0], [0, 0, 1], [-a0, -a1, -a2]])
    assert charpoly.is_characteristic_polynomial(a, [1, a2, a1, a0])
    assert not charpoly.is_characteristic_polynomial(a, [1, a1, a2, a0])


def test_expanded_determinant_is_the_expanded_berkowitz_determinant():
    """Same value and same form as sp.expand(det(method="berkowitz")): odd and even sizes,
    exponentials of delays (each its own generator), rational numbers, entries with
    monomial denominators (Laurent polynomials: the field of fractions), a non-polynomial
    entry (Berkowitz on expressions then), the empty matrix."""
    lam, tau, T = sp.symbols("lambda tau T", positive=True)
    e = sp.exp(-lam * tau)
    cases = [sp.Matrix([[m * lam**2 + c * lam + k, -k * e], [-k, m * lam**2 + k * e**2]]),
             sp.Matrix([[lam, 1, 0], [0, lam, 1], [k / 3, c * e, lam + s * sp.exp(-lam * T)]]),
             sp.Matrix([[lam + c / m, -k / (2 * m**2) * e, 0], [k / m, lam, s / c], [0, -e / m, lam + k / (m * c)]]),
             sp.Matrix([[1 / (1 + lam * T), k], [c, lam]]), sp.Matrix([[k]])]
    for a in cases:
        expected = sp.expand(a.det(method="berkowitz"))
        got = charpoly.expanded_determinant(a)
        assert got == expected and sp.srepr(got) == sp.srepr(expected), a
    assert charpoly.expanded_determinant(sp.zeros(0, 0)) == 1


def test_determinant_polynomial_is_the_poly_of_the_expanded_determinant():
    """The same Poly (domain, coefficients, srepr) as sp.Poly(expanded_determinant(M), gen):
    integer and rational coefficients, the generator absent or alone, an exponential (the
    expression's route, in another generator), the empty matrix."""
    lam, tau = sp.symbols("lambda tau")
    e = sp.exp(-lam * tau)
    matrices = [sp.Matrix([[lam + k, -c], [m * lam**2, lam - s]]),
                sp.Matrix([[lam / 2, 1, 0], [0, lam + sp.Rational(3, 4), k], [m, 0, lam * c]]),
                sp.Matrix([[k, c], [m, s]]), sp.Matrix([[lam, 0], [0, lam]]), sp.Matrix([[1, 2], [3, 4]]),
                sp.zeros(0, 0)]
    for a in matrices:
        assert sp.srepr(charpoly.determinant_polynomial(a, lam)) == sp.srepr(sp.Poly(charpoly.expanded_determinant(a), lam))
    delayed = sp.Matrix([[lam + k * e, 1], [c, lam]])
    assert sp.srepr(charpoly.determinant_polynomial(delayed, k)) == sp.srepr(sp.Poly(charpoly.expanded_determinant(delayed), k))
