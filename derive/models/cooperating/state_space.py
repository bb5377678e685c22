"""State-space forms: (17) with the first-order model (U1, U2 as states) and with the
exact delay x' = A0 x + A1 x(t - tau); (11)–(12) likewise for unequal manipulators; and
the checks that their determinants are the characteristic functions."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, statespace
from .algebra import proportional
from .deviation import Deviation
from .factors import NAMES, Factors
from .parameters import MODEL
from .scaling import Scaled


@dataclass(frozen=True)
class StateSpace:
    """The realizations of (17) and (11)-(12)."""

    realization: object  # (17), first-order model
    exact: object        # (17), exact delay
    realization_u: object  # (11)-(12), first-order model
    exact_u: object      # (11)-(12), exact delays T1, T2
    a0: sp.Matrix        # the undelayed matrix of (17)
    a1: sp.Matrix        # the matrix of the states delayed by tau
    eig_ok: bool         # det(lambda I - A) = F8/a0
    quasi: sp.Expr       # det K17_exact
    dde_factor: sp.Expr  # det K17_exact / det(lambda I - A0 - A1 e^(-lambda tau))
    dde_ok: bool         # the two are proportional


def state_space(dev: Deviation, sc: Scaled, fa: Factors) -> StateSpace:
    """(17) with the first-order model (U as states) and with the exact delay; (11)-(12)
    likewise for unequal manipulators."""
    lam = charpoly.LAMBDA
    tau = MODEL.parameter("tau").symbol
    realization = statespace.delay_realization(sc.k17, NAMES)
    exact = statespace.delay_realization(sc.k17_exact, NAMES)
    realization_u = statespace.delay_realization(dev.k_lag, NAMES)
    exact_u = statespace.delay_realization(dev.k_exact, NAMES)
    a0, (a1, _) = exact.matrix, exact.delayed[0]
    eig_ok = charpoly.is_characteristic_polynomial(realization.matrix, fa.f8c)
    quasi = charpoly.expanded_determinant(sc.k17_exact)
    dde_det = charpoly.expanded_determinant(lam * sp.eye(a0.shape[0]) - a0 - a1 * sp.exp(-lam * tau))
    dde_factor, dde_ok = proportional(quasi, dde_det, [lam, sp.exp(-lam * tau)])
    return StateSpace(realization=realization, exact=exact, realization_u=realization_u, exact_u=exact_u, a0=a0,
                      a1=a1, eig_ok=eig_ok, quasi=quasi, dde_factor=dde_factor, dde_ok=dde_ok)
