"""The parameters of the paper: the dimensionless groups of (17), the table's quantities
of 3.2 for equal manipulators, the unequal parameters of (6); the scaling (16) that
links them."""
from __future__ import annotations

from ...symbolic.declarations import ModelSpec, Parameter, Scaling

MODEL = ModelSpec(
    name="cooperating",
    paper="zeidis-schneider-cooperating-manipulators.txt",
    title="Cooperating manipulators with hybrid position/force control and time delay (Zeidis, Schneider)",
    parameters=(
        Parameter("alpha", "motor damping, d2/sqrt(M k) = C2/(rho sqrt(J k))"),
        Parameter("beta", "sensor damping, b/sqrt(M k) = b rho/sqrt(J k)", domain="nonnegative"),
        Parameter("mu", "load mass ratio, M0/M = M0 rho^2/J (M0 -> 0 is a singular limit)"),
        Parameter("f", "force feedback gain, kF d1 = kF C1/rho", domain="nonnegative"),
        Parameter("v", "velocity feedback gain, kV d1/sqrt(M k) = kV C1/sqrt(J k)", domain="nonnegative"),
        Parameter("tau", "delay, T rho sqrt(k/J)", domain="nonnegative"),
        Parameter("s", "position feedback gain, kp d1/k = kp C1/(rho k) (s = 0 leaves the common "
                       "translation free: a root at 0)"),
        Parameter("omega", "dimensionless frequency of a root i omega on the imaginary axis"),
        Parameter("C1", "motor torque per volt, Mn/Un", "N m/V", typical=(1e-4, 1.0)),
        Parameter("C2", "motor damping, (Mp - Mn)/phi_n", "N m s", typical=(1e-7, 0.1)),
        Parameter("rho", "pinion radius over gear reduction, r/j", "m", typical=(1e-5, 0.1)),
        Parameter("J", "reduced moment of inertia of arm and rotor, M rho^2", "kg m^2", typical=(1e-9, 1e-2)),
        Parameter("k", "stiffness of each force sensor", "N/m", typical=(1e2, 1e8)),
        Parameter("M0", "mass of the load", "kg", typical=(0.0, 1e3)),
        Parameter("b", "damping of each force sensor", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("kV", "velocity feedback gain", "V s/m", domain="nonnegative", typical=(0.0, 1e7)),
        Parameter("kF", "force feedback gain", "V/N", domain="nonnegative", typical=(0.0, 1e3)),
        Parameter("kp", "position feedback gain", "V/m", typical=(0.0, 1e9)),
        Parameter("T", "time delay in the control loop", "s", domain="nonnegative", typical=(0.0, 0.5)),
        Parameter("M1", "reduced mass of manipulator 1, m1 + JG1/rho1^2", "kg", typical=(0.1, 1e4)),
        Parameter("M2", "reduced mass of manipulator 2, m2 + JG2/rho2^2", "kg", typical=(0.1, 1e4)),
        Parameter("k1", "stiffness of force sensor 1", "N/m", typical=(1e2, 1e8)),
        Parameter("k2", "stiffness of force sensor 2", "N/m", typical=(1e2, 1e8)),
        Parameter("b1", "damping of force sensor 1", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("b2", "damping of force sensor 2", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("d11", "motor force per volt of manipulator 1, C11/rho1", "N/V", typical=(0.1, 1e4)),
        Parameter("d12", "motor force per volt of manipulator 2, C12/rho2", "N/V", typical=(0.1, 1e4)),
        Parameter("d21", "motor damping of manipulator 1, C21/rho1^2", "N s/m", typical=(1.0, 1e6)),
        Parameter("d22", "motor damping of manipulator 2, C22/rho2^2", "N s/m", typical=(1.0, 1e6)),
        Parameter("kp1", "position feedback gain of manipulator 1", "V/m", domain="nonnegative", typical=(0.0, 1e9)),
        Parameter("kp2", "position feedback gain of manipulator 2", "V/m", domain="nonnegative", typical=(0.0, 1e9)),
        Parameter("kV1", "velocity feedback gain of manipulator 1", "V s/m", domain="nonnegative", typical=(0.0, 1e7)),
        Parameter("kV2", "velocity feedback gain of manipulator 2", "V s/m", domain="nonnegative", typical=(0.0, 1e7)),
        Parameter("kF1", "force feedback gain of manipulator 1", "V/N", domain="nonnegative", typical=(0.0, 1e3)),
        Parameter("kF2", "force feedback gain of manipulator 2", "V/N", domain="nonnegative", typical=(0.0, 1e3)),
        Parameter("T1", "time delay in the loop of manipulator 1", "s", domain="nonnegative", typical=(0.0, 0.5)),
        Parameter("T2", "time delay in the loop of manipulator 2", "s", domain="nonnegative", typical=(0.0, 0.5)),
    ),
)


DIMENSIONLESS = ("alpha", "beta", "mu", "f", "v", "tau", "s")
SYMMETRIC = ("C1", "C2", "rho", "J", "k", "M0", "b", "kV", "kF", "kp", "T")
UNEQUAL = ("M0", "M1", "M2", "k1", "k2", "b1", "b2", "d11", "d12", "d21", "d22",
           "kp1", "kp2", "kV1", "kV2", "kF1", "kF2", "T1", "T2")

SCALING = Scaling("dimensionless", (("C2", "alpha"), ("b", "beta"), ("M0", "mu"), ("kF", "f"), ("kV", "v"),
                                    ("T", "tau"), ("kp", "s")), time=("T", "tau"))
"""The dimensional parameters of 3.2 reach the methods through (16): every group is linear in one of them."""
