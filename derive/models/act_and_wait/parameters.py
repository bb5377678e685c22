"""The parameters of the paper: the dimensionless groups of (15)-(16), the controller's
gain, period and delay, and the physical quantities; the scaling that links them."""
from __future__ import annotations

from ...symbolic.declarations import ModelSpec, Parameter, Scaling

MODEL = ModelSpec(
    name="act_and_wait",
    paper="insperger-kovacs-galambos-stepan-act-and-wait.txt",
    title="Digital force control with the act-and-wait concept (Insperger, Kovács, Galambos, Stépán)",
    parameters=(
        Parameter("alpha", "frequency ratio f_n/f_s = f_n dt (16)"),
        Parameter("zeta", "damping ratio b/(2 m_b omega_n)"),
        Parameter("P", "proportional force feedback gain", domain="real"),
        Parameter("K", "period parameter of the switching g(j) (6); 1 = continuous controller",
                  domain="positive_integer"),
        Parameter("R", "feedback delay in sampling steps", domain="positive_integer", default=1),
        Parameter("mb", "modal mass of robot and environment", "kg", typical=(0.1, 1e3)),
        Parameter("k", "equivalent stiffness", "N/m", typical=(1e2, 1e8)),
        Parameter("b", "equivalent viscous damping", "N s/m", typical=(0.0, 1e5)),
        Parameter("dt", "sampling time", "s", typical=(1e-5, 0.1)),
    ),
)

SCALING = Scaling("dimensionless", (("dt", "alpha"),))
"""The physical mb, k, b, dt reach every method through the generated (15)-(16)."""
