"""Section 2: the energies of the workpiece (m, k), the force sensor (k_s) and the
actuator (M) give the equations of motion (1) by Lagrange's equations; the P control (2)
closes the loop; the equilibrium (3)–(4) and the deviation equations (5)–(12) keep the
measured states x_m, y_m apart, so that every signal-processing case shares (12)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import mechanics
from ...symbolic.declarations import parameter_symbol
from .parameters import GAIN, PHYSICAL


@dataclass(frozen=True)
class Loop:
    """(1)-(12) in the symbols of :data:`PHYSICAL`."""

    Fd: sp.Symbol        # the desired force F_d
    measured: tuple      # x_m, y_m
    eom: list            # the equations of motion (1), actuator force Q
    mass: sp.Matrix      # M of (7)
    stiffness: sp.Matrix  # K of (7)
    equilibrium: list    # q10, q20 of (3)-(4)
    fm: sp.Expr          # the measured force (9) in the deviations
    feedback_pm1: sp.Matrix  # (P - 1) B
    feedback: sp.Matrix  # B of (11), (12)
    rest: sp.Matrix      # the deviation equations minus M x'' + K x + (P - 1) B x_m
    at_rest: sp.Matrix   # (3): K (q10, q20) - (0, Q at the equilibrium)
    open_loop: sp.Matrix  # (6): (1) in the deviations x, y, left side minus right side, actuator force Q
    fm_raw: sp.Expr      # (8): the measured force at q10 + x_m, q20 + y_m before (4) is substituted
    q_star: sp.Matrix    # (10): the right side of (6) with Q = (2) and F_m = (9)
    closed: sp.Matrix    # (12): the deviation equations of the closed loop
    names: dict          # the symbols of (3)-(12) by the paper's names: x, y, Q, q10, q20, t


def loop() -> Loop:
    """(1)-(12): the equations of motion from the energies, the control law (2), the
    equilibrium and the deviation equations with the measured states kept apart."""
    m, M, k, ks = (p.symbol for p in PHYSICAL)
    P = GAIN.symbol
    Fd = parameter_symbol("Fd")
    t = mechanics.TIME
    q1, q2, x, y, x_m, y_m = mechanics.coordinates("q1 q2 x y x_m y_m")
    Q = sp.Symbol("Q", real=True)

    # (1): workpiece mass m on spring k, sensor spring k_s between workpiece and actuator M;
    # the actuator force Q acts on q2.
    kinetic = sp.Rational(1, 2) * (m * q1.diff(t)**2 + M * q2.diff(t)**2)
    potential = sp.Rational(1, 2) * (k * q1**2 + ks * (q2 - q1)**2)
    dq1, dq2 = sp.symbols("delta_q1 delta_q2")
    forces = mechanics.generalized_forces(Q * dq2, [dq1, dq2])
    eom = mechanics.lagrange_equations(kinetic, [q1, q2], potential, forces=forces)
    accelerations = [q1.diff(t, 2), q2.diff(t, 2)]
    mass = mechanics.coefficient_matrix(eom, accelerations)
    stiffness = mechanics.coefficient_matrix(eom, [q1, q2])

    # (2), (8): the sensor force k_s (q2 − q1) as measured, Q = −P (F_m − F_d) + F_m.
    def sensor(a, b):
        return ks * (b - a)

    control = lambda fm: -P * (fm - Fd) + fm  # noqa: E731
    closed = [e.subs(Q, control(sensor(q1, q2))) for e in eom]

    # (3)–(4): the equilibrium with measured = actual states.
    q10, q20 = sp.symbols("q10 q20")
    equilibrium = mechanics.stationary_motion(closed, {q1: q10 + 0 * t, q2: q20 + 0 * t}, [q10, q20])
    q0 = {q1: equilibrium[q10], q2: equilibrium[q20]}
    # (3): (1) at rest, with the actuator force that (2) gives at the equilibrium.
    # A rational function of the parameters: cancel reduces it (to F_d, simplify's answer).
    q_rest = sp.cancel(control(sensor(q1, q2)).subs(q0))
    at_rest = stiffness * sp.Matrix([q10, q20]) - sp.Matrix([0, q_rest])

    # (5)–(12): deviations x, y and the measured deviations x_m, y_m kept apart.
    fm = sensor(q0[q1] + x_m, q0[q2] + y_m)
    deviation = [sp.expand(e.subs(Q, control(fm)).subs({q1: q0[q1] + x, q2: q0[q2] + y}).doit()) for e in eom]
    # (6): (1) in the deviations with the actuator force Q still open; (10): its right side closed by (2), (9).
    open_loop = sp.Matrix([sp.expand(e.subs({q1: q0[q1] + x, q2: q0[q2] + y}).doit()) for e in eom])
    right = mass * sp.Matrix([x.diff(t, 2), y.diff(t, 2)]) + stiffness * sp.Matrix([x, y]) - open_loop
    q_star = right.subs(Q, control(fm)).applyfunc(sp.expand)
    feedback_pm1 = mechanics.coefficient_matrix(deviation, [x_m, y_m])
    feedback = (feedback_pm1 / (P - 1)).applyfunc(sp.cancel)
    rest = sp.Matrix(deviation) - mass * sp.Matrix([x.diff(t, 2), y.diff(t, 2)]) \
        - stiffness.subs(q0) * sp.Matrix([x, y]) - feedback_pm1 * sp.Matrix([x_m, y_m])
    rest = rest.applyfunc(sp.expand)
    return Loop(Fd=Fd, measured=(x_m, y_m), eom=eom, mass=mass, stiffness=stiffness,
                equilibrium=[equilibrium[q10], equilibrium[q20]], fm=fm, feedback_pm1=feedback_pm1,
                feedback=feedback, rest=rest, at_rest=at_rest, open_loop=open_loop,
                fm_raw=sensor(q10 + x_m, q20 + y_m), q_star=q_star, closed=sp.Matrix(deviation),
                names={"x": x, "y": y, "Q": Q, "q10": q10, "q20": q20, "t": t})


def loop_inputs(lp: Loop) -> tuple[sp.Matrix, sp.Matrix]:
    """The generalized forces on (q1, q2) of a unit change w_F of the desired force in (2)
    and of a unit disturbance force w_d on the workpiece (virtual work w_d δq1), from (1)
    closed by (2): M q'' + … = f_F w_F + f_d w_d (the columns of the 2 × 2 result); and the
    sensor force k_s (q2 − q1) of (8) as a row on (q1, q2)."""
    m, M, k, ks = (p.symbol for p in PHYSICAL)
    P = GAIN.symbol
    t = mechanics.TIME
    q1, q2 = mechanics.coordinates("q1 q2")
    w_f, w_d, Q = sp.symbols("w_F w_d Q", real=True)
    dq1, dq2 = sp.symbols("delta_q1 delta_q2")
    kinetic = sp.Rational(1, 2) * (m * q1.diff(t)**2 + M * q2.diff(t)**2)
    potential = sp.Rational(1, 2) * (k * q1**2 + ks * (q2 - q1)**2)
    forces = mechanics.generalized_forces(Q * dq2 + w_d * dq1, [dq1, dq2])
    eom = mechanics.lagrange_equations(kinetic, [q1, q2], potential, forces=forces)
    sensor = ks * (q2 - q1)
    closed = [sp.expand(e.subs(Q, -P * (sensor - (lp.Fd + w_f)) + sensor)) for e in eom]
    columns = sp.Matrix([[-sp.diff(e, w) for w in (w_f, w_d)] for e in closed])
    return columns, sp.Matrix([[sp.diff(sensor, q) for q in (q1, q2)]])
