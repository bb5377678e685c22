"""The PI force loop of force_pi.py on a digital controller: sampling period h, zero-order
hold, one sample of computation delay.

Plant: m x'' + c x' + k x = u, F = k x (as in force_pi.py). Controller, at the samples
t_j = j h: the error e(j) = -F(t_j) (the deviation from the set point), the backward-Euler PI
u(j) = kp (e(j) + (h/Ti) sum_{i<=j} e(i)), i.e. K(z) = kp ((Ti + h) z - Ti) / (Ti (z - 1)),
computed in one period and applied from t_{j+1} on, held over [t_{j+1}, t_{j+2}). The exact
map of one period (matrix exponential of the plant in closed form by damping case) gives the
multipliers; the critical gain kp_max_sampled is the upper edge of the stable interval of kp.

Generate it anywhere:  forcestab generate --model examples/force_pi_sampled.py --out build/force_pi_sampled
"""
from derive.modeling import ModelSpec, Parameter, TestPoints, sampled_model, tf

MODEL = ModelSpec(
    name="force_pi_sampled",
    paper="examples/force_pi_sampled.py",
    title="1-DOF PI force control on a digital controller (zero-order hold, one-step delay)",
    parameters=(
        Parameter("m", "mass of tool and actuator", "kg", default=2.0, typical=(0.1, 100.0)),
        Parameter("c", "damping of the contact", "N s/m", default=40.0, typical=(0.1, 1e4)),
        Parameter("k", "stiffness of the contact (environment and sensor)", "N/m", default=1e5, typical=(1e3, 1e8)),
        Parameter("Ti", "integral time of the PI controller (ki = kp / Ti)", "s", default=0.02,
                  typical=(1e-4, 10.0)),
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("h", "sampling period of the controller", "s", domain="positive", default=0.001,
                  typical=(1e-5, 0.01)),
    ),
)

TEST_POINTS = TestPoints(values=dict(kp=0.1, h=0.001), ranges=dict(kp=(0.01, 0.3), h=(2.5e-4, 0.002)))


def derive():
    m, c, k, Ti, kp, h = MODEL.symbols("m", "c", "k", "Ti", "kp", "h")
    controller = tf([kp * (Ti + h), -kp * Ti], [Ti, -Ti])
    return sampled_model(MODEL, tf([k], [m, c, k]), controller, "kp", "h", steps=1, equation="(1)", lower=1e-4,
                         step=1e-2)
