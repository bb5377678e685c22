"""The parameters shared by both signal-processing cases: the physical data of (15) and
the gain P of the control law (2)."""
from __future__ import annotations

from ...symbolic.declarations import Parameter

PAPER = "toth-stepan-actuator-dynamics-force-control.txt"

# (15): m = 5 kg, M = 100 kg, k = 500 kN/m, k_s = 1000 kN/m.
PHYSICAL = (
    Parameter("m", "modal mass of the workpiece", "kg", default=5.0, typical=(0.1, 1e3)),
    Parameter("M", "inertia of the actuator", "kg", default=100.0, typical=(0.1, 1e4)),
    Parameter("k", "modal stiffness of the workpiece", "N/m", default=5.0e5, typical=(1e2, 1e9)),
    Parameter("ks", "stiffness of the force sensor", "N/m", default=1.0e6, typical=(1e2, 1e9)),
)
GAIN = Parameter("P", "proportional control gain of (2)", domain="real")
