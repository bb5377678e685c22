"""The physics of the paper: kinetic energy (2)–(3), potential (6), Rayleigh function (7),
the generalized forces (5), (8), the equations of motion (9), the force the sensor
measures, the control law (11) with its delay, the stationary mode (10) and the
characteristic matrix (13) of the deviations from it."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, mechanics
from ...symbolic.declarations import parameter_symbol
from .parameters import MODEL


@dataclass(frozen=True)
class Physics:
    """Section 2 in the dimensional quantities."""

    derived: tuple       # rho, d1, d2, M1, J, l0, Fp, F0: the symbols of (3), (8), (9) and the forces
    definitions: dict    # rho, d1, d2, M1 -> their definitions (3), (8), (9)
    eom: list            # the equations of motion (9) in M1
    motion: dict         # the stationary mode (10): v, s, u0, F0 -> values
    unknowns: tuple      # the symbols v, s, u0 of the stationary ansatz
    k_dim: sp.Matrix     # characteristic matrix (13) on (x1, x2, U)
    kinetic: sp.Expr     # the kinetic energy (4): (2) with (3) substituted
    law: sp.Expr         # the control voltage U(t) of (12): (11) with the sensor force substituted


def physics() -> Physics:
    """(2)-(13): energies, generalized forces, equations of motion, control law with delay,
    the stationary mode with F = Fp and the characteristic matrix of the deviations."""
    m1, M2, JG, r, j, Mp, Mn, phi_n, Un, k, b, T, kF = MODEL.symbols(
        "m1", "M2", "JG", "r", "j", "Mp", "Mn", "phi_n", "Un", "k", "b", "T", "kF")
    rho, d1, d2, M1, J, l0, Fp = (parameter_symbol(n) for n in ("rho", "d1", "d2", "M1", "J", "l0", "Fp"))
    F0 = parameter_symbol("F0", "real")
    t = mechanics.TIME
    x1, x2, phi1, U = mechanics.coordinates("x1 x2 phi1 U")
    dx1, dx2 = sp.symbols("delta_x1 delta_x2")

    # (3), (8), (9): gear radius over reduction, motor constants, reduced mass.
    definitions = {rho: r / j, d1: Mn / Un / rho, d2: (Mp - Mn) / phi_n / rho**2, M1: m1 + JG / rho**2}
    # (2) with (3): kinetic energy; (6) potential; (7) Rayleigh; (5), (8) virtual work of X1 = d1 U, X2 = -F0.
    kinetic = sp.Rational(1, 2) * (m1 * x1.diff(t)**2 + M2 * x2.diff(t)**2 + JG * phi1.diff(t)**2)
    kinetic = kinetic.subs(phi1, x1 / rho).doit()
    potential = sp.Rational(1, 2) * k * (x2 - x1 - l0)**2
    rayleigh = sp.Rational(1, 2) * (d2 * x1.diff(t)**2 + b * (x2.diff(t) - x1.diff(t))**2)
    forces = mechanics.generalized_forces(d1 * U * dx1 - F0 * dx2, [dx1, dx2])
    eom = mechanics.lagrange_equations(kinetic, [x1, x2], potential, rayleigh, forces)
    m1_of_M1 = sp.solve(M1 - definitions[M1], m1)[0]
    eom = [sp.expand(e.subs(m1, m1_of_M1)) for e in eom]
    # Force measured by the sensor: the force of the viscoelastic element on the tool.
    force = -(sp.diff(potential, x2) + sp.diff(rayleigh, x2.diff(t)))
    # (11): U(t) = -kF (F(t - T) - Fp).
    control = U + kF * (mechanics.delayed(force, T) - Fp)
    law = sp.expand(U - control)
    equations = eom + [sp.expand(control)]

    # (10): motion with constant speed and F = Fp.
    v, s, u0 = sp.symbols("v s u0")
    ansatz = {x1: v * t, x2: v * t + s, U: u0 + 0 * t}
    motion = mechanics.stationary_motion(equations + [force - Fp], ansatz, [v, s, u0, F0])
    stationary = {q: value.subs(motion) for q, value in ansatz.items()}
    deviation = mechanics.deviation_equations([e.subs(F0, motion[F0]) for e in equations], stationary)
    k_dim = charpoly.characteristic_matrix(deviation, [x1, x2, U])
    return Physics(derived=(rho, d1, d2, M1, J, l0, Fp, F0), definitions=definitions, eom=eom, motion=motion,
                   unknowns=(v, s, u0), k_dim=k_dim, kinetic=kinetic, law=law)
