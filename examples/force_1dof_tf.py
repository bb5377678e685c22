"""The same 1-DOF force controller with delay, from a plant and a controller
(the second front door: no Lagrangian needed).

Plant: actuator force u to contact force F = k x of m x'' + c x' + k x = u,
P(s) = k / (m s^2 + c s + k). Controller: C(s) = kp. The loop delay T closes
u = −C e^{−sT} F. ``ss`` takes state-space matrices instead (shown below). A disturbance force d
enters at the plant input, added to the controller's (``feedback_model``'s default
``disturbance="input"``): ``forcestab simulate force_1dof_tf ... --disturbance 2``.

Generate it anywhere:  forcestab generate --model examples/force_1dof_tf.py --out build/force_1dof_tf
"""
from derive.modeling import Certificate, ModelSpec, Parameter, TestPoints, feedback_model, ss, tf

MODEL = ModelSpec(
    name="force_1dof_tf",
    paper="examples/force_1dof_tf.py",
    title="1-DOF force control with delay, from transfer functions",
    parameters=(
        Parameter("m", "mass of tool and actuator", "kg", default=2.0, typical=(0.1, 100.0)),
        Parameter("c", "damping of the contact", "N s/m", default=40.0, typical=(0.1, 1e4)),
        Parameter("k", "stiffness of the contact (environment and sensor)", "N/m", default=1e5, typical=(1e3, 1e8)),
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("T", "delay of the force loop", "s", domain="nonnegative", typical=(0.0, 0.1)),
    ),
)

TEST_POINTS = TestPoints(values=dict(kp=0.5, T=0.002), ranges=dict(kp=(0.0, 5.0), T=(1e-4, 0.01)))


def derive():
    m, c, k, kp, T = MODEL.symbols("m", "c", "k", "kp", "T")
    plant = tf([k], [m, c, k])
    # the same plant as state space on (x, x') with output F = k x
    as_ss = ss([[0, 1], [-k / m, -c / m]], [[0], [1 / m]], [[k, 0]])
    same = (as_ss.expr() - plant.expr()).simplify() == 0
    controller = tf([kp], [1])
    return feedback_model(MODEL, plant, controller, "kp", "T", equation="(1)", certificates=[
        Certificate("(1)", "ss(A, B, C) of the states (x, x') is the plant tf", same, "simplified difference")])
