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
