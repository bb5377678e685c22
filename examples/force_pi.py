"""A PI force controller with a loop delay, from a plant and a controller: the loop most
force-control engineers run.

Plant: actuator force u to contact force F = k x of m x'' + c x' + k x = u,
P(s) = k / (m s^2 + c s + k). Controller: C(s) = kp (1 + 1/(Ti s)) = kp (Ti s + 1)/(Ti s),
with the swept gain kp an overall factor and the integral time Ti fixed. The loop delay T closes
u = -C e^{-sT} F. At kp = 0 the integrator is a root at s = 0; for small kp it moves to
s = -kp/Ti (into the left half-plane), then the usual crossings bound the
stable interval 0 < kp < kp_star. A disturbance force d at the plant input (``feedback_model``'s
default) is rejected at rest: the integrator holds F = F_d.

Generate it anywhere:  forcestab generate --model examples/force_pi.py --out build/force_pi
"""
from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, tf

MODEL = ModelSpec(
    name="force_pi",
    paper="examples/force_pi.py",
    title="1-DOF PI force control with delay",
    parameters=(
        Parameter("m", "mass of tool and actuator", "kg", default=2.0, typical=(0.1, 100.0)),
        Parameter("c", "damping of the contact", "N s/m", default=40.0, typical=(0.1, 1e4)),
        Parameter("k", "stiffness of the contact (environment and sensor)", "N/m", default=1e5, typical=(1e3, 1e8)),
        Parameter("Ti", "integral time of the PI controller (ki = kp / Ti)", "s", default=0.02,
                  typical=(1e-4, 10.0)),
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("T", "delay of the force loop", "s", domain="nonnegative", typical=(0.0, 0.1)),
    ),
)

TEST_POINTS = TestPoints(values=dict(kp=0.3, T=0.002), ranges=dict(kp=(0.01, 2.0), T=(1e-4, 0.01)))


def derive():
    m, c, k, Ti, kp, T = MODEL.symbols("m", "c", "k", "Ti", "kp", "T")
    plant = tf([k], [m, c, k])
    controller = tf([kp * Ti, kp], [Ti, 0])
    return feedback_model(MODEL, plant, controller, "kp", "T", equation="(1)")
