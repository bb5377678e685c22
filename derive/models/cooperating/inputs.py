"""The programmed force as the input of the exact delay system (17) and the force of sensor
1 on the load as its output: the control law (7) with F_p → F_p + w_F (F_p1 = −F_p2, both
changed) delays the whole control output, the programmed force included, so w_F enters
under e^{−λτ}; derived from the equations of motion (6) and the exact law as the physics
states them, in deviations from the stationary regime of 2.2, for equal manipulators
(14)–(15), scaled by (16) (forces in C1 U0/rho) and realized on the states of (17):
x' = A0 x + A1 x(t − τ) + bFT w_F(t − τ) (w_F zero before t = 0), F1 = cF x."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, mechanics, statespace, zero
from .deviation import Equal, Stationary
from .factors import NAMES
from .parameters import MODEL
from .physics import Physics
from .scaling import Scaled


@dataclass(frozen=True)
class Inputs:
    """The delayed input column and the contact force row on the states of (17)."""

    b_delayed: sp.Matrix  # the column of w_F(t − τ), dimensionless (forces in C1 U0/rho)
    c: sp.Matrix          # the force of sensor 1 on the load on the states
    k_forced: sp.Matrix   # K(λ) of (17) with the column of w_F beside it
    force_unit: sp.Expr   # C1/rho: the force of one unit at U0 = 1 V, N


def inputs(ph: Physics, st: Stationary, eq: Equal, sc: Scaled) -> Inputs:
    """(6), (7) with F_p → F_p + w_F, exact delay: K(λ) q + G e^{−λτ} w_F = 0 in the
    deviations, scaled like (16)–(17); G realized as the column of the delayed input by
    linearity (w_F(t − τ) is a signal like the delayed states)."""
    lam = charpoly.LAMBDA
    T1, T2, tau = MODEL.symbols("T1", "T2", "tau")
    t = mechanics.TIME
    w = mechanics.coordinates("w_F")
    U1, U2 = ph.signals[3:]
    laws = [law.subs(ph.Fp, ph.Fp + w) for law in ph.laws]
    exact = [sp.expand(U - mechanics.delayed(law, T)) for U, T, law in zip((U1, U2), (T1, T2), laws)]
    forced = [e.subs(st.programmed) for e in ph.eom + exact]
    deviation = mechanics.deviation_equations(forced, {**st.at_rest, w: sp.Integer(0) * t})
    k_dim = charpoly.characteristic_matrix(deviation, [*ph.signals, w]).subs(eq.same)
    force = mechanics.deviation_equations([ph.forces[0].subs(st.programmed)], st.at_rest)
    row = charpoly.characteristic_matrix(force, list(ph.signals)).subs(eq.same)
    force_scale = sc.row_scales[0]
    k_forced = charpoly.nondimensional_matrix(k_dim, sc.time_scale, [*sc.scales, force_scale], sc.groups,
                                              sc.eliminate, row_scales=sc.row_scales)
    if not all(zero.is_zero(e) for e in k_forced[:, :5] - sc.k17_exact):
        raise ValueError("the forced characteristic matrix is not that of (17)")
    delay = sp.exp(-lam * tau)
    column = [sp.expand(g) for g in k_forced[:, 5]]
    under = sp.Matrix([g.coeff(delay) for g in column])
    if not all(zero.is_zero(g - u * delay) for g, u in zip(column, under)) or under.has(lam):
        raise ValueError("the programmed force does not enter (17) under e^(-lambda tau) alone")
    c_row = charpoly.nondimensional_matrix(row, sc.time_scale, sc.scales, sc.groups, sc.eliminate,
                                           row_scales=[force_scale])
    b_delayed = statespace.input_matrix(sc.k17_exact.row_join(under), NAMES)
    c = statespace.output_matrix(c_row, sc.k17_exact, NAMES)
    C1, rho = MODEL.symbols("C1", "rho")
    return Inputs(b_delayed=b_delayed, c=c, k_forced=k_forced, force_unit=C1 / rho)
