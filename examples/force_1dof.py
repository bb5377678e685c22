"""A 1-DOF force controller with a delay, from energies (the papers' front door).

A tool of mass m presses on an environment of stiffness k and damping c; the force
sensor measures the contact force F = k x; the actuator force is the P control
u(t) = kp (F_d − F(t − T)) with the loop delay T (sensing, computation, actuation).
Lagrange's equations give m x'' + c x' + k x = u + d (d a disturbance force on the mass);
the deviation from the equilibrium closes the loop as m x'' + c x' + k x + kp k x(t − T) = d,
so the contact force answers a disturbance by F = k d / (m s² + c s + k + kp k e^{−sT})
(``disturbance=``: the numerator k; ``forcestab simulate force_1dof ... --disturbance 2``).

Generate it anywhere:  forcestab generate --model examples/force_1dof.py --out build/force_1dof
"""
import sympy as sp

from derive.modeling import (
    TIME,
    ModelSpec,
    Parameter,
    Printed,
    TestPoints,
    characteristic_matrix,
    coordinates,
    delay_model,
    delayed,
    lagrange_equations,
)

MODEL = ModelSpec(
    name="force_1dof",
    paper="examples/force_1dof.py",
    title="1-DOF force control with delay, from energies",
    parameters=(
        Parameter("m", "mass of tool and actuator", "kg", default=2.0, typical=(0.1, 100.0)),
        Parameter("c", "damping of the contact", "N s/m", default=40.0, typical=(0.1, 1e4)),
        Parameter("k", "stiffness of the contact (environment and sensor)", "N/m", default=1e5, typical=(1e3, 1e8)),
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("T", "delay of the force loop", "s", domain="nonnegative", typical=(0.0, 0.1)),
    ),
)

# A formula as a paper (or your notes) prints it: data to compare with the derived one, never used to
# compute; the errata (generated errata.json, REPORT.md) say whether they agree.
PRINTED = (
    Printed("characteristic", "(1)", "characteristic function of the closed loop",
            "m*lam**2 + c*lam + k + kp*k*exp(-lam*T)", "characteristic"),
)

TEST_POINTS = TestPoints(values=dict(kp=0.5, T=0.002), ranges=dict(kp=(0.0, 5.0), T=(1e-4, 0.01)))
"""A valid point and sampling ranges for tests of the generated functions."""


def derive():
    m, c, k, kp, T = MODEL.symbols("m", "c", "k", "kp", "T")
    t = TIME
    x = coordinates("x")
    u, d = sp.symbols("u d", real=True)
    kinetic = m * x.diff(t)**2 / 2
    potential = k * x**2 / 2
    rayleigh = c * x.diff(t)**2 / 2
    (eom,) = lagrange_equations(kinetic, [x], potential, rayleigh, forces=[u + d])
    # u = kp (F_d - F(t - T)) with F = k x; the deviation from the equilibrium drops F_d.
    closed = eom.subs(u, -kp * k * delayed(x, T))
    quasi = characteristic_matrix([closed.subs(d, 0)], [x]).det()
    # closed is quasi(d/dt) x - d, so x = d / quasi and the contact force F = k x has the numerator k of d
    return delay_model(MODEL, quasi, "kp", "T", equation="(1)", printed=PRINTED, disturbance=-k * closed.coeff(d))
