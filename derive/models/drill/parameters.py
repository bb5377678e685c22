"""The parameters of the paper: the dimensionless groups of (15), the design data of 3.2
and the dimensional quantities; the scaling (14) that links them."""
from __future__ import annotations

from ...symbolic.declarations import ModelSpec, Parameter, Scaling

MODEL = ModelSpec(
    name="drill",
    paper="schneider-zeidis-zimmermann-manipulator-drill.txt",
    title="Manipulator–drill system with force control and time delay (Schneider, Zeidis, Zimmermann)",
    parameters=(
        Parameter("alpha", "motor damping, d2/sqrt(M1 k)"),
        Parameter("beta", "sensor damping, b rho/sqrt(J k)", domain="nonnegative"),
        Parameter("mu", "mass ratio, M2 rho^2/J"),
        Parameter("f", "force feedback gain, kF d1", domain="nonnegative"),
        Parameter("tau", "delay, T rho sqrt(k/J)", domain="nonnegative"),
        Parameter("omega", "dimensionless frequency of a root i omega on the imaginary axis"),
        Parameter("m1", "mass of the manipulator's bar", "kg", typical=(0.1, 100.0)),
        Parameter("M2", "mass of the tool", "kg", typical=(0.01, 50.0)),
        Parameter("JG", "moment of inertia of the motor rotor", "kg m^2", typical=(1e-8, 1e-2)),
        Parameter("r", "radius of the output gear wheel", "m", typical=(1e-3, 0.5)),
        Parameter("j", "gear reduction factor", typical=(1.0, 1e3)),
        Parameter("Mp", "starting moment of the motor", "N m", typical=(1e-4, 10.0)),
        Parameter("Mn", "nominal moment of the motor", "N m", typical=(1e-4, 10.0)),
        Parameter("phi_n", "nominal angular velocity of the rotor", "rad/s", typical=(10.0, 1e4)),
        Parameter("Un", "nominal voltage", "V", typical=(1.0, 1e3)),
        Parameter("k", "stiffness of the force sensor", "N/m", typical=(1e2, 1e8)),
        Parameter("b", "damping of the force sensor", "N s/m", domain="nonnegative", typical=(0.0, 1e4)),
        Parameter("T", "time delay in the control loop", "s", domain="nonnegative",
                  typical=(0.0, 0.5)),
        Parameter("kF", "force feedback factor", "V/N", domain="nonnegative", typical=(0.0, 10.0)),
    ),
)

DIMENSIONLESS = ("alpha", "beta", "mu", "f", "tau")
SCALING = Scaling("dimensionless", (("kF", "f"), ("T", "tau")), time=("T", "tau"))
"""Dimensional parameters reach every method through the generated (14)-(15)."""
DESIGN = ("m1", "JG", "r", "j", "Mp", "Mn", "phi_n", "Un")
