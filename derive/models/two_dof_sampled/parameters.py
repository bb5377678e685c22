"""The parameters of 3.3: the sampling period and those shared with section 2."""
from __future__ import annotations

from ...symbolic.declarations import ModelSpec, Parameter
from .. import _two_dof as two_dof

MODEL = ModelSpec(
    name="two_dof_sampled",
    paper=two_dof.PAPER,
    title="Force control with actuator dynamics, sampling with zero-order hold (Tóth, Stépán)",
    parameters=(Parameter("tau", "sampling period 1/f_s", "s", typical=(1e-5, 0.1)), two_dof.GAIN, *two_dof.PHYSICAL),
)
