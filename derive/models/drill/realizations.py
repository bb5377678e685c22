"""The other forms of (15): a state-space realization with the lag as a first-order
state, the exact delay system x' = A0 x + A1 x(t - tau), and the characteristic
polynomials with Padé approximants of the delay."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, statespace
from ...symbolic.delay import pade
from .parameters import MODEL
from .scaling import Scaled

PADE_ORDERS = ((1, 1), (2, 2))
"""The Padé approximants [m/n] of e^(-lambda tau) that get a stability method."""
STATES = ["x1", "x2", "U"]


@dataclass(frozen=True)
class Realizations:
    """The state-space and Padé forms of (15)."""

    lag_full: object     # the lag realization of (15)
    realization: object  # the same, structural zeros removed
    removed: int         # its structural zero eigenvalues removed
    exact_full: object   # the exact delay realization of (15)
    exact: object        # the same, the cyclic coordinate quotiented out
    removed_exact: int   # its common kernel vectors removed
    a_0: sp.Matrix       # the undelayed matrix
    a_1: sp.Matrix       # the matrix of the states delayed by tau
    dde_factor: sp.Expr  # det K / (lambda^removed_exact det(lambda I - A0 - A1 e^(-lambda tau)))
    pade_polys: dict     # (m, n) -> (coefficients, structural roots)


def realizations(sc: Scaled) -> Realizations:
    """(15) with the lag as a first-order state; with the exact delay; with Padé [m/n] of the delay."""
    lam, tau = charpoly.LAMBDA, MODEL.parameter("tau").symbol
    # State-space realization of (15) with the lag as a first-order state.
    lag_full = statespace.lag_realization(sc.k_mat, STATES)
    realization, removed = statespace.remove_structural_zeros(lag_full)

    # The exact delay: (15) as x' = A0 x + A1 x(t - tau), the cyclic coordinate quotiented out.
    exact_full = statespace.delay_realization(sc.k_mat, STATES)
    exact, removed_exact = statespace.remove_structural_zeros(exact_full)
    a_0, (a_1, _) = exact.matrix, exact.delayed[0]
    size = a_0.shape[0]
    dde_det = (lam * sp.eye(size) - a_0 - a_1 * sp.exp(-lam * tau)).det()
    quotient = sc.quasi / (lam**removed_exact * dde_det)
    # Cancelled first: a number or a lone symbol is what simplify gives (no equal form is
    # shorter, and each of its steps keeps it); simplify only otherwise.
    cancelled = sp.cancel(quotient)
    dde_factor = cancelled if cancelled.is_Symbol or cancelled.is_Number else sp.simplify(quotient)

    # Padé [m/n] in place of the lag: P_mn(lambda) and their Liénard–Chipart methods.
    pade_polys = {}
    for m_, n_ in PADE_ORDERS:
        poly, zeros_, _ = charpoly.characteristic_polynomial(charpoly.replace_delays(sc.quasi, pade(m_, n_)))
        pade_polys[(m_, n_)] = ([sp.expand(c) for c in poly.all_coeffs()], zeros_)
    return Realizations(lag_full=lag_full, realization=realization, removed=removed, exact_full=exact_full,
                        exact=exact, removed_exact=removed_exact,
                        a_0=a_0, a_1=a_1, dde_factor=dde_factor, pade_polys=pade_polys)
