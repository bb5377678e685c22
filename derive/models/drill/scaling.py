"""The scaling (14) and the dimensionless system (15): the groups, the characteristic
matrix K(lambda) of (16) and its determinant, the quasi-polynomial."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly
from .parameters import DIMENSIONLESS, MODEL
from .physics import Physics


@dataclass(frozen=True)
class Scaled:
    """The dimensionless system (15)-(16)."""

    groups: dict         # group symbol -> its expression in M1, d1, d2, rho and the data
    k_mat: sp.Matrix     # K(lambda) of (16)
    quasi: sp.Expr       # det K(lambda), expanded


def scaled(ph: Physics) -> Scaled:
    """(14) -> (15), (16): scaling and dimensionless groups (with J = M1 rho^2)."""
    alpha, beta, mu, f, tau = MODEL.symbols(*DIMENSIONLESS)
    M2, Un, k, b, T, kF = MODEL.symbols("M2", "Un", "k", "b", "T", "kF")
    rho, d1, d2, M1, J = ph.derived[:5]
    time_scale = (rho * sp.sqrt(k / J)).subs(J, M1 * rho**2)
    groups = {alpha: d2 / sp.sqrt(M1 * k), beta: b * rho / sp.sqrt(J * k), mu: M2 * rho**2 / J,
              f: kF * d1, tau: T * rho * sp.sqrt(k / J)}
    groups = {g: sp.simplify(d.subs(J, M1 * rho**2)) for g, d in groups.items()}
    eliminate = {alpha: d2, beta: b, mu: M2, f: kF, tau: T}
    k_mat = charpoly.nondimensional_matrix(ph.k_dim, time_scale, [d1 * Un / k, d1 * Un / k, Un], groups, eliminate)
    return Scaled(groups=groups, k_mat=k_mat, quasi=sp.expand(k_mat.det()))
