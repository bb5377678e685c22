"""The inputs and the output of the closed loop (15): a change w_F of the desired force
F_p of the control law (11) and a change w_d of the resisting force F_0 on the tool (5),
(8), both in N, and the contact force the sensor measures (the force of the
viscoelastic element on the tool) as the output; all three derived from the equations
of motion (9) and (11) as the model's physics states them, then scaled by (14) with the
force unit d1 Un (the motor force at the nominal voltage, N) and realized on the states
of the exact delay system (15)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, mechanics, statespace
from .parameters import DIMENSIONLESS, MODEL
from .physics import Physics
from .realizations import STATES, Realizations
from .scaling import Scaled


@dataclass(frozen=True)
class Inputs:
    """x' = A0 x + A1 x(t − τ) + b_F w_F + b_d w_d, F = c x on the exact states (15)."""

    b_f: sp.Matrix       # the state input of a unit (dimensionless) change of the desired force
    b_d: sp.Matrix       # the state input of a unit change of the resisting force on the tool
    c: sp.Matrix         # the contact force (dimensionless, in d1 Un) on the states
    lag: tuple           # (b_F, b_d, c) on the states of the lag realization (the paper's approximation)
    k_forced: sp.Matrix  # K(λ) of (16) with the input columns (w_F, w_d) beside it
    force_unit: sp.Expr  # d1 Un in the data of 3.2, N


def inputs(ph: Physics, sc: Scaled, re: Realizations) -> Inputs:
    """(9), (11) with F_p → F_p + w_F(t) and F_0 → F_0 + w_d(t): the deviations from the
    stationary mode (10) give K(λ) q + G w = 0 with the input columns G; scaled like
    (14)–(16) (forces in d1 Un) and realized with the exact delay (15). The output is
    the sensor force on the tool, F = −∂V/∂x2 − ∂R/∂x2' of (6), (7), in deviations."""
    k, b, T, kF, Un, M2 = MODEL.symbols("k", "b", "T", "kF", "Un", "M2")
    alpha, beta, mu, f, tau = MODEL.symbols(*DIMENSIONLESS)
    rho, d1, d2, M1, J, l0, Fp, F0 = ph.derived
    t = mechanics.TIME
    x1, x2, U, w_f, w_d = mechanics.coordinates("x1 x2 U w_F w_d")
    v, s, u0 = ph.unknowns
    forced = [e.subs(F0, F0 + w_d) for e in ph.eom] + [U - ph.law.subs(Fp, Fp + w_f)]
    stationary = {x1: (v * t).subs(ph.motion), x2: (v * t + s).subs(ph.motion), U: u0.subs(ph.motion),
                  w_f: sp.Integer(0) * t, w_d: sp.Integer(0) * t}
    deviation = mechanics.deviation_equations([e.subs(F0, ph.motion[F0]) for e in forced], stationary)
    k_dim = charpoly.characteristic_matrix(deviation, [x1, x2, U, w_f, w_d])
    force = -(k * (x2 - x1) + b * (x2.diff(t) - x1.diff(t)))
    row = charpoly.characteristic_matrix([force], [x1, x2, U])
    time_scale = (rho * sp.sqrt(k / J)).subs(J, M1 * rho**2)
    scales = [d1 * Un / k, d1 * Un / k, Un, d1 * Un, d1 * Un]
    groups = {g: sc.groups[g] for g in (alpha, beta, mu, f, tau)}
    eliminate = {alpha: d2, beta: b, mu: M2, f: kF, tau: T}
    k_forced = charpoly.nondimensional_matrix(k_dim, time_scale, scales, groups, eliminate)
    c_row = charpoly.nondimensional_matrix(row, time_scale, scales[:3], groups, eliminate, row_scales=[d1 * Un])
    b_full = statespace.input_matrix(k_forced, STATES)
    c_full = statespace.output_matrix(c_row, sc.k_mat, STATES)
    b_red, c_red = statespace.reduce_inputs_outputs(re.exact_full, b_full, c_full)
    b_lag, c_lag = statespace.reduce_inputs_outputs(re.lag_full, *statespace.lag_input_output(k_forced, c_row, STATES))
    return Inputs(b_f=b_red[:, 0], b_d=b_red[:, 1], c=c_red, lag=(b_lag[:, 0], b_lag[:, 1], c_lag), k_forced=k_forced,
                  force_unit=(d1 * Un).subs(d1, ph.definitions[d1]).subs(rho, ph.definitions[rho]))
