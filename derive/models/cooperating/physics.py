"""The physics of the paper, in the unequal parameters of (6): kinetic energy (2)–(3),
force function (4), Rayleigh function (5), the generalized forces X_i = d_1i U_i, the
equations of motion by Lagrange's equations, the sensor forces, and the control law (7)
with its delay exact and as the first-order model (9)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import mechanics
from ...symbolic.declarations import parameter_symbol
from .parameters import MODEL, UNEQUAL


@dataclass(frozen=True)
class Physics:
    """The equations of 2.1–2.2 in the unequal parameters."""

    eom: list            # the equations of motion (6) of load x and manipulators x1, x2
    forces: list         # the forces F1, F2 of the sensors on the load
    laws: list           # right-hand sides law_i of the control laws (7)
    lagged: list         # U_i(t + T_i) = law_i(t) with the first-order model (9)
    exact: list          # U_i(t) = law_i(t - T_i), the exact delay
    signals: tuple       # x, x1, x2, U1, U2
    Fp: sp.Symbol        # the programmed force F_p = F_p1 = -F_p2
    xp: tuple            # the programmed positions x_p1, x_p2
    lengths: tuple       # l1, l2


def physics() -> Physics:
    """(2)-(7), (9): energies, generalized forces, sensor forces, control laws with the
    delay exact and as the first-order model; in the unequal parameters of (6)."""
    t = mechanics.TIME
    (M0, M1, M2, k1, k2, b1, b2, d11, d12, d21, d22, kp1, kp2, kV1, kV2, kF1, kF2, T1, T2) = MODEL.symbols(*UNEQUAL)
    m1, m2, JG1, JG2, rho1, rho2, a, l01, l02, l1, l2 = (parameter_symbol(n) for n in (
        "m1", "m2", "J_G1", "J_G2", "rho1", "rho2", "a", "l01", "l02", "l1", "l2"))
    Fp = parameter_symbol("F_p", "nonnegative")
    xp1, xp2 = (parameter_symbol(n, "real") for n in ("x_p1", "x_p2"))
    x, x1, x2, U1, U2, phi1, phi2 = mechanics.coordinates("x x1 x2 U1 U2 phi1 phi2")
    variations = list(sp.symbols("delta_x delta_x1 delta_x2"))
    # (2), then x_i = rho_i phi_i: (3).
    kinetic = sp.Rational(1, 2) * (m1 * x1.diff(t)**2 + m2 * x2.diff(t)**2 + M0 * x.diff(t)**2
                                   + JG1 * phi1.diff(t)**2 + JG2 * phi2.diff(t)**2)
    kinetic = kinetic.subs({phi1: x1 / rho1, phi2: x2 / rho2}).doit()
    # (4), (5): each sensor's elongation and relative velocity; U and R carry the paper's sign.
    sensors = ((k1, b1, (x - a) - (x1 + l01), x.diff(t) - x1.diff(t)),
               (k2, b2, (x2 - l02) - (x + a), x2.diff(t) - x.diff(t)))
    force_function = -sum(sp.Rational(1, 2) * k_ * e**2 for k_, _, e, _ in sensors)
    rayleigh = -sp.Rational(1, 2) * (d21 * x1.diff(t)**2 + d22 * x2.diff(t)**2
                                     + sum(b_ * r**2 for _, b_, _, r in sensors))
    # X_i = d_1i U_i along delta x_i.
    forces = mechanics.generalized_forces(d11 * U1 * variations[1] + d12 * U2 * variations[2], variations)
    reduced = {m1: M1 - JG1 / rho1**2, m2: M2 - JG2 / rho2**2, l01: l1 - a, l02: l2 - a}
    eom = mechanics.lagrange_equations(kinetic, [x, x1, x2], -force_function, -rayleigh, forces)
    eom = [sp.expand(e.subs(reduced)) for e in eom]
    # The force of each sensor on the load, from that sensor's potential and dissipation.
    sensor_forces = [sp.expand((-sp.diff(sp.Rational(1, 2) * k_ * e**2, x)
                                - sp.diff(sp.Rational(1, 2) * b_ * r**2, x.diff(t))).subs(reduced))
                     for k_, b_, e, r in sensors]
    # (7): U_i(t + T_i) = law_i(t) with F_p1 = -F_p2 = F_p.
    laws = [sp.expand(-kp * (q - xp) - kv * q.diff(t) - kf * (F - fp)) for kp, kv, kf, q, xp, F, fp in zip(
        (kp1, kp2), (kV1, kV2), (kF1, kF2), (x1, x2), (xp1, xp2), sensor_forces, (Fp, -Fp))]
    # (9): the first-order model U(t + T) = U + T U'; exact: U(t) = law(t - T).
    lagged = [sp.expand(mechanics.advanced(U, T, 1) - law) for U, T, law in zip((U1, U2), (T1, T2), laws)]
    exact = [sp.expand(U - mechanics.delayed(law, T)) for U, T, law in zip((U1, U2), (T1, T2), laws)]
    return Physics(eom=eom, forces=sensor_forces, laws=laws, lagged=lagged, exact=exact,
                   signals=(x, x1, x2, U1, U2), Fp=Fp, xp=(xp1, xp2), lengths=(l1, l2))
