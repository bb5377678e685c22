"""Symmetric and antisymmetric coordinates of a characteristic matrix that is
invariant under exchanging pairs of unknowns (two equal subsystems): the block
form that splits its determinant into two factors. Knows no model."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Blocks:
    """K(λ) in the coordinates q = T (y₊, y₋): T⁻¹ K T = diag(K₊, K₋), so that
    det K = det K₊ · det K₋. ``symmetric`` and ``antisymmetric`` name the
    coordinates of each block (e.g. ``x1 + x2``, ``x1 - x2``)."""

    plus: sp.Matrix
    minus: sp.Matrix
    transform: sp.Matrix
    symmetric: tuple[str, ...]
    antisymmetric: tuple[str, ...]


def exchange(size: int, pairs) -> sp.Matrix:
    """The permutation matrix P that swaps the unknowns of each pair (i, j)."""
    perm = list(range(size))
    for i, j in pairs:
        perm[i], perm[j] = j, i
    return sp.Matrix(size, size, lambda r, c: 1 if perm[r] == c else 0)


def invariant(matrix: sp.Matrix, pairs) -> bool:
    """Whether P K P = K for the exchange P of ``pairs`` (the subsystems are equal)."""
    p = exchange(matrix.shape[0], pairs)
    return (p * matrix * p - matrix).applyfunc(sp.expand) == sp.zeros(*matrix.shape)


def blocks(matrix: sp.Matrix, pairs, names) -> Blocks:
    """Block form of a characteristic matrix invariant under the exchange of ``pairs``:
    the eigenvectors of the exchange P for +1 (e_i + e_j per pair, e_m for every
    unknown m in no pair) and −1 (e_i − e_j) span the symmetric and antisymmetric
    coordinates; since P K = K P, each eigenspace is invariant under K and
    T⁻¹ K T is block diagonal. ValueError if K is not invariant."""
    n = matrix.shape[0]
    if not invariant(matrix, pairs):
        raise ValueError("the characteristic matrix is not invariant under the exchange of the pairs")
    paired = {i for pair in pairs for i in pair}
    unit = sp.eye(n)
    plus = [unit[:, m] for m in range(n) if m not in paired] + [unit[:, i] + unit[:, j] for i, j in pairs]
    minus = [unit[:, i] - unit[:, j] for i, j in pairs]
    plus_names = tuple(names[m] for m in range(n) if m not in paired) + tuple(f"{names[i]} + {names[j]}"
                                                                             for i, j in pairs)
    minus_names = tuple(f"{names[i]} - {names[j]}" for i, j in pairs)
    transform = sp.Matrix.hstack(*plus, *minus)
    reduced = (transform.inv() * matrix * transform).applyfunc(sp.expand)
    k = len(plus)
    if reduced[:k, k:] != sp.zeros(k, n - k) or reduced[k:, :k] != sp.zeros(n - k, k):
        raise ValueError("the exchange-invariant coordinates do not block-diagonalize the matrix")
    return Blocks(reduced[:k, :k], reduced[k:, k:], transform, plus_names, minus_names)


def primitive(expr, lam) -> tuple[sp.Expr, sp.Poly]:
    """A polynomial in λ as its content (gcd of the coefficients, with the sign of the
    leading coefficient) and the primitive part: the normalization in which a factor
    of a characteristic polynomial is defined up to a constant."""
    poly = sp.Poly(sp.expand(expr), lam)
    content, prim = poly.primitive()
    coeffs = prim.all_coeffs()
    if sp.expand(coeffs[0]).could_extract_minus_sign():
        content, prim = -content, -prim
    return content, prim
