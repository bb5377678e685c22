"""The physics of the paper: the sampled, one-step-delayed proportional force control
(14) of a damped oscillator, scaled to the sampling time (15)–(18), and the steady state
of (11) with Coulomb friction, the force error (12)."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import parameter_symbol
from .parameters import MODEL


def equation_of_motion(alpha, zeta, P):
    """(14) -> (15) -> (17): the variational system of the sampled loop around q_d, scaled
    to the sampling time; returns (Ahat, Bhat, Dhat) of (18) and the scaled equation."""
    mb, k, b, dt = MODEL.symbols("mb", "k", "b", "dt")
    qd = sp.Symbol("q_d", real=True)
    y0, y1, y2, yd = sp.symbols("x x' x'' x_{j-1}", real=True)
    # (14) with q = q_d + x and time t = dt * t~: d/dt = (1/dt) d/dt~; friction neglected.
    q, dq, ddq, q_prev = qd + y0, y1 / dt, y2 / dt**2, qd + yd
    eq14 = mb * ddq + b * dq + k * q - (k * qd - P * (k * q_prev - k * qd))
    omega_n = sp.sqrt(k / mb)
    scaled = sp.expand(eq14 * dt**2 / mb)
    # (15)-(16): omega_n = 2 pi alpha / dt, zeta = b / (2 m_b omega_n).
    groups = {b: 2 * zeta * mb * omega_n, k: mb * (2 * sp.pi * alpha / dt)**2}
    eq17 = sp.expand(scaled.subs(groups))
    coeff = {v: eq17.coeff(v) for v in (y0, y1, y2, yd)}
    if sp.simplify(coeff[y2] - 1) != 0:
        raise ValueError("(17) is not monic in x''")
    a_hat = sp.Matrix([[0, 1], [-coeff[y0], -coeff[y1]]])
    b_hat = sp.Matrix([0, -sp.cancel(coeff[yd] / P)])
    d_hat = sp.Matrix([[P, 0]])
    dimensionless = {alpha: sp.simplify(omega_n * dt / (2 * sp.pi)), zeta: sp.simplify(b / (2 * mb * omega_n))}
    return a_hat, b_hat, d_hat, eq17, dimensionless


def force_error():
    """(11) in the steady state (all derivatives zero, F_m = k q) with the dry friction at its
    bound C: the force error k q − F_d; maximal when the friction force is C."""
    k, P = parameter_symbol("k"), parameter_symbol("P", "real")
    q, fd, c = sp.symbols("q F_d C", real=True)
    friction = sp.Symbol("f_c", real=True)  # static friction force, |f_c| <= C
    static = sp.Eq(k * q, fd - P * (k * q - fd) + friction)
    error = sp.simplify((k * q - fd).subs(q, sp.solve(static, q)[0]))
    return error.subs(friction, c), c
