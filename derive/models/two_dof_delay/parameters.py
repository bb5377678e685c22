"""The parameters of 3.2: the delay, the index and frequency of the D-subdivision
curves, and those shared with section 2."""
from __future__ import annotations

from ...symbolic.declarations import ModelSpec, Parameter
from .. import _two_dof as two_dof

MODEL = ModelSpec(
    name="two_dof_delay",
    paper=two_dof.PAPER,
    title="Force control with actuator dynamics, continuous delay (Tóth, Stépán)",
    parameters=(Parameter("tau", "feedback delay", "s", domain="nonnegative", typical=(0.0, 0.5)), two_dof.GAIN,
                Parameter("n", "index of the D-subdivision curve (integer)", domain="nonnegative"),
                Parameter("omega", "angular frequency of the root iω on the boundary", "rad/s"),
                *two_dof.PHYSICAL),
)
