"""The damped two-mass force loop of force_2mass.py under PI control,
C(s) = kp (1 + 1/(Ti s)) = kp (Ti s + 1)/(Ti s),
with the loop delay T: the integrator's root at s = 0 for kp = 0 moves into the left
half-plane for small kp (the report's certificates), the crossings bound 0 < kp < kp_star.

Generate it anywhere:  forcestab generate --model examples/force_2mass_pi.py --out build/force_2mass_pi
"""
from force_2mass import PARAMETERS, plant  # the plant file beside this one (its folder is importable)

from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, tf

MODEL = ModelSpec(
    name="force_2mass_pi",
    paper="examples/force_2mass_pi.py",
    title="Damped two-mass force loop under PI control with delay",
    parameters=PARAMETERS + (
        Parameter("Ti", "integral time of the PI controller (ki = kp / Ti)", "s", default=0.02,
                  typical=(1e-4, 10.0)),
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("T", "delay of the force loop", "s", domain="nonnegative", typical=(0.0, 0.1)),
    ),
)

TEST_POINTS = TestPoints(values=dict(kp=0.1, T=0.0005), ranges=dict(kp=(0.01, 0.5), T=(1e-4, 0.002)))


def derive():
    kp, Ti = MODEL.symbols("kp", "Ti")
    return feedback_model(MODEL, plant(MODEL), tf([kp * Ti, kp], [Ti, 0]), "kp", "T", equation="(1)")
