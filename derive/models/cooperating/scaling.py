"""The scaling (16) of equal manipulators and the dimensionless system (17): the groups
are read off the scaled characteristic matrix, and each is checked dimensionless."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, units
from ...symbolic.declarations import parameter_symbol
from .deviation import Equal
from .parameters import DIMENSIONLESS, MODEL, SYMMETRIC


@dataclass(frozen=True)
class Scaled:
    """The dimensionless system (17)."""

    time_scale: sp.Expr  # t' = time_scale t
    groups: dict         # group symbol -> its expression in the table's quantities
    k17: sp.Matrix       # characteristic matrix of (17), first-order model
    k17_exact: sp.Matrix  # the same with the exact delay
    dimension_checks: dict  # group name -> (dimensionless, unit found)
    scales: list         # the scale of each signal (x, x1, x2, U1, U2)
    row_scales: list     # the scale of the terms of each equation
    eliminate: dict      # group -> the dimensional symbol it replaces


def scaled(eq: Equal) -> Scaled:
    """(16): t' = rho sqrt(k/J) t, x' = k rho/(C1 U0) x, U' = U/U0; every equation over its
    own scale (forces k x0 = C1 U0/rho, voltages U0). The groups of (17) are read off the
    scaled matrix."""
    lam = charpoly.LAMBDA
    C1, C2, rho, J, k, M0, b, kV, kF, kp, T = MODEL.symbols(*SYMMETRIC)
    U0 = parameter_symbol("U0")
    time_scale = rho * sp.sqrt(k / J)
    scales = [C1 * U0 / (k * rho)] * 3 + [U0] * 2
    row_scales = [C1 * U0 / rho] * 3 + [U0] * 2
    scaled = sp.Matrix(5, 5, lambda i, j: sp.expand(eq.k14[i, j].subs(lam, time_scale * lam) * scales[j]
                                                    / row_scales[i]))
    alpha, beta, mu, f, v, tau, s = MODEL.symbols(*DIMENSIONLESS)

    def coeff(entry, power):
        return sp.expand(entry).coeff(lam, power)

    beta_of, f_of = -coeff(scaled[0, 1], 1), -coeff(scaled[3, 0], 0)
    groups = {alpha: coeff(scaled[1, 1], 1) - beta_of, beta: beta_of, mu: coeff(scaled[0, 0], 2), f: f_of,
              v: coeff(scaled[3, 1], 1) - beta_of * f_of, tau: coeff(scaled[3, 3], 1),
              s: coeff(scaled[3, 1], 0) - f_of}
    groups = {g: sp.simplify(e) for g, e in groups.items()}
    eliminate = {alpha: C2, beta: b, mu: M0, f: kF, v: kV, tau: T, s: kp}
    k17 = charpoly.nondimensional_matrix(eq.k14, time_scale, scales, groups, eliminate, row_scales=row_scales)
    k17_exact = charpoly.nondimensional_matrix(eq.k14_exact, time_scale, scales, groups, eliminate,
                                               row_scales=row_scales)
    unit_of = {p.symbol: p.unit for p in MODEL.parameters}
    dimension_checks = {g.name: units.dimensionless(e, unit_of) for g, e in groups.items()}
    return Scaled(time_scale=time_scale, groups=groups, k17=k17, k17_exact=k17_exact,
                  dimension_checks=dimension_checks, scales=scales, row_scales=row_scales, eliminate=eliminate)
