"""The PI force loop of force_pi.py written with its two gains, C(s) = kp + ki/s = (kp s + ki)/s,
for stability charts over kp and ki at once.

Plant: m x'' + c x' + k x = u, F = k x, P(s) = k / (m s^2 + c s + k); the loop delay T closes
u = -C e^{-sT} F. Neither gain is an overall factor of C: the characteristic function is
D(s) + e^{-sT} (R(s) + kp N(s)) with D = s (m s^2 + c s + k), R = ki k and N = k s, the
D-subdivision form with R (derive/gain_delay.py). The exact verdict of each point (the
stability method `exact`) needs no factor at all, so `forcestab chart force_pi_gains --x kp:...
--y ki:...` is a grid of exact verdicts; kp_star_exact is the edge in kp at a fixed ki.

Generate it anywhere:  forcestab generate --model examples/force_pi_gains.py --out build/force_pi_gains
"""
from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, tf

MODEL = ModelSpec(
    name="force_pi_gains",
    paper="examples/force_pi_gains.py",
    title="1-DOF PI force control with delay, in its two gains kp and ki",
    parameters=(
        Parameter("m", "mass of tool and actuator", "kg", default=2.0, typical=(0.1, 100.0)),
        Parameter("c", "damping of the contact", "N s/m", default=40.0, typical=(0.1, 1e4)),
        Parameter("k", "stiffness of the contact (environment and sensor)", "N/m", default=1e5, typical=(1e3, 1e8)),
        Parameter("ki", "integral force gain (actuator force per force error and second)", "1/s",
                  domain="positive", default=50.0, typical=(1e-2, 1e4)),
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("T", "delay of the force loop", "s", domain="nonnegative", typical=(0.0, 0.1)),
    ),
)

TEST_POINTS = TestPoints(values=dict(kp=0.1, T=0.002), ranges=dict(kp=(0.01, 0.3), T=(1e-4, 0.01)))


def derive():
    m, c, k, ki, kp, T = MODEL.symbols("m", "c", "k", "ki", "kp", "T")
    return feedback_model(MODEL, tf([k], [m, c, k]), tf([kp, ki], [1, 0]), "kp", "T", equation="(1)")
