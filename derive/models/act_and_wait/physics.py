"""The physics of the paper: the sampled, one-step-delayed proportional force control
(14) of a damped oscillator, its variational system (15) and that scaled to the sampling
time (17)–(18), and the steady state of (11) with Coulomb friction, the force error (12)."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import parameter_symbol
from ...symbolic.zero import is_zero
from .parameters import MODEL

X, X_PREV = sp.symbols("x x_{j-1}", real=True)
"""The deviation x = q − q_d and its sample x(t_(j−1)) fed back."""
XDOT, XDDOT = sp.symbols("xdot xddot", real=True)
"""dx/dt and d²x/dt² in the time t of (14)–(15)."""
X1, X2 = sp.symbols("x' x''", real=True)
"""dx/dt~ and d²x/dt~² in the scaled time t~ = t/dt of (17)."""
OMEGA_N = sp.Symbol("omega_n", positive=True)
"""The natural angular frequency omega_n = sqrt(k/m_b) of (15)."""


def variational_system(zeta, P):
    """(14) -> (15): (14) with q = q_d + x, friction neglected, divided by m_b (monic in the
    acceleration), with k = m_b omega_n^2 and b = 2 zeta m_b omega_n (the definitions of
    omega_n and zeta after (15)); the left side minus the right side."""
    mb, k, b = MODEL.symbols("mb", "k", "b")
    qd = sp.Symbol("q_d", real=True)
    q, q_prev = qd + X, qd + X_PREV
    eq14 = mb * XDDOT + b * XDOT + k * q - (k * qd - P * (k * q_prev - k * qd))
    monic = sp.expand(eq14 / eq14.coeff(XDDOT))
    eq15 = sp.expand(monic.subs({k: mb * OMEGA_N**2, b: 2 * zeta * mb * OMEGA_N}))
    if eq15.free_symbols & {mb, k, b, qd}:
        raise ValueError("(15) is not free of m_b, k, b and q_d")
    return eq15


def equation_of_motion(alpha, zeta, P):
    """(14) -> (15) -> (17): the variational system of the sampled loop around q_d in the
    time t (15), then scaled to the sampling time (17); returns (Ahat, Bhat, Dhat) of (18),
    (17), the dimensionless groups (15)-(16) and (15)."""
    mb, k, b, dt = MODEL.symbols("mb", "k", "b", "dt")
    eq15 = variational_system(zeta, P)
    # t = dt * t~: d/dt = (1/dt) d/dt~, times dt^2; (16): omega_n = 2 pi f_n = 2 pi alpha / dt.
    scaled = sp.expand(eq15.subs({XDOT: X1 / dt, XDDOT: X2 / dt**2}) * dt**2)
    eq17 = sp.expand(scaled.subs(OMEGA_N, 2 * sp.pi * alpha / dt))
    coeff = {v: eq17.coeff(v) for v in (X, X1, X2, X_PREV)}
    if not is_zero(coeff[X2] - 1) or eq17.has(dt):
        raise ValueError("(17) is not monic in x'' or not free of dt")
    a_hat = sp.Matrix([[0, 1], [-coeff[X], -coeff[X1]]])
    b_hat = sp.Matrix([0, -sp.cancel(coeff[X_PREV] / P)])
    d_hat = sp.Matrix([[P, 0]])
    omega_n = sp.sqrt(k / mb)
    dimensionless = {alpha: sp.simplify(omega_n * dt / (2 * sp.pi)), zeta: sp.simplify(b / (2 * mb * omega_n))}
    return a_hat, b_hat, d_hat, eq17, dimensionless, eq15


def switched(alpha, zeta, P, g):
    """(20) -> (22) -> (23): the act-and-wait force (20) is the digital force (13) with the gain
    P switched by g(j); the same chain (14) -> (15) -> (17) gives the variational system (22)
    (left side minus right side), and (22) solved for x'' gives the state-space right side (23)
    on the state (x, x')."""
    eq22 = equation_of_motion(alpha, zeta, g * P)[3]
    rhs23 = sp.Matrix([X1, sp.expand(X2 - eq22)])
    return eq22, rhs23


def force_error():
    """(11) in the steady state (all derivatives zero, F_m = k q) with the dry friction at its
    bound C: the force error k q − F_d; maximal when the friction force is C."""
    k, P = parameter_symbol("k"), parameter_symbol("P", "real")
    q, fd, c = sp.symbols("q F_d C", real=True)
    friction = sp.Symbol("f_c", real=True)  # static friction force, |f_c| <= C
    static = sp.Eq(k * q, fd - P * (k * q - fd) + friction)
    error = sp.simplify((k * q - fd).subs(q, sp.solve(static, q)[0]))
    return error.subs(friction, c), c


def desired_force_feed(alpha, zeta, P):
    """(13), (20) with the desired force F_d → F_d + w (held at the sample, entering the
    feedforward and the force error alike): the chain (14) -> (15) -> (17) of
    :func:`equation_of_motion` with w beside x(t_{j-1}); returns e such that w enters
    the state-space form (18) as Bhat e (w / k), the desired position change w / k as the
    input: e = −(1 + P) for the gain ``P`` (a symbol, or the switched g P of (20); g = 0
    leaves −1, the feedforward alone)."""
    return _feed(alpha, zeta, P, disturbance=False)


def disturbance_feed(alpha, zeta, P):
    """(14) with a disturbance force d on the mass beside the control force (continuous in
    time, not sampled: a constant d is the same at every instant of a sample), through the
    chain (14) -> (15) -> (17) of :func:`equation_of_motion`; returns e_d such that d enters
    (18) as Bhat e_d (d / k) (no dependence on the gain: the controller does not see d
    until it moves x)."""
    return _feed(alpha, zeta, P, disturbance=True)


def _feed(alpha, zeta, P, disturbance: bool):
    """The factor e of Bhat of an input v (a length: w / k or d / k) in (17): the desired
    force F_d = k (q_d + v) (``disturbance`` False) or a force k v on the mass (True)."""
    mb, k, b, dt = MODEL.symbols("mb", "k", "b", "dt")
    v = sp.Symbol("v", real=True)  # the desired position change w / k, or the disturbance d / k
    qd = sp.Symbol("q_d", real=True)
    fd = k * qd if disturbance else k * (qd + v)
    q, q_prev = qd + X, qd + X_PREV
    eq14 = mb * XDDOT + b * XDOT + k * q - (fd - P * (k * q_prev - fd)) - (k * v if disturbance else 0)
    monic = sp.expand(eq14 / eq14.coeff(XDDOT))
    eq15 = sp.expand(monic.subs({k: mb * OMEGA_N**2, b: 2 * zeta * mb * OMEGA_N}))
    scaled = sp.expand(eq15.subs({XDOT: X1 / dt, XDDOT: X2 / dt**2}) * dt**2)
    eq17 = sp.expand(scaled.subs(OMEGA_N, 2 * sp.pi * alpha / dt))
    if eq17.has(qd) or eq17.has(dt):
        raise ValueError("the forced (17) is not free of q_d and dt")
    bhat = -sp.cancel(eq17.coeff(X_PREV) / P)
    feed = sp.cancel(-eq17.coeff(v) / bhat)
    if feed.free_symbols - P.free_symbols:
        raise ValueError(f"the input does not enter through Bhat alone: {feed}")
    return feed
