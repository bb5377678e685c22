"""A damped two-mass force loop under P control with a loop delay, from state-space matrices.

The actuator force u drives the tool mass m1; the force sensor (stiffness ks, damping cs)
links it to the contact mass m2, which presses on the environment (stiffness ke, damping
ce). Newton's law on the states (x1, x1', x2, x2'):

    m1 x1'' = u - ks (x1 - x2) - cs (x1' - x2'),
    m2 x2'' = ks (x1 - x2) + cs (x1' - x2') - ke x2 - ce x2',

and the sensor measures F = ks (x1 - x2). The P controller u = -kp F(t - T) closes the loop.
The Hurwitz certificate of the open loop is not a matter of term signs here (one negative
term, -2 ce cs ke ks m1 m2, in the third minor): the derivation proves it by AM-GM grouping
or, failing that, declares it a run-time requirement (see the report's certificates).

Generate it anywhere:  forcestab generate --model examples/force_2mass.py --out build/force_2mass
"""
from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, ss, tf

PARAMETERS = (
    Parameter("m1", "mass of tool and actuator", "kg", default=2.0, typical=(0.1, 100.0)),
    Parameter("m2", "contact mass (environment side of the sensor)", "kg", default=0.5, typical=(0.01, 100.0)),
    Parameter("ks", "stiffness of the force sensor", "N/m", default=1e6, typical=(1e4, 1e9)),
    Parameter("cs", "damping of the force sensor", "N s/m", default=20.0, typical=(0.1, 1e4)),
    Parameter("ke", "stiffness of the environment", "N/m", default=1e5, typical=(1e3, 1e8)),
    Parameter("ce", "damping of the environment", "N s/m", default=40.0, typical=(0.1, 1e4)),
)

MODEL = ModelSpec(
    name="force_2mass",
    paper="examples/force_2mass.py",
    title="Damped two-mass force loop under P control with delay",
    parameters=PARAMETERS + (
        Parameter("kp", "proportional force gain (actuator force per force error)", domain="nonnegative",
                  typical=(0.0, 100.0)),
        Parameter("T", "delay of the force loop", "s", domain="nonnegative", typical=(0.0, 0.1)),
    ),
)

TEST_POINTS = TestPoints(values=dict(kp=0.1, T=0.0005), ranges=dict(kp=(0.0, 0.5), T=(1e-4, 0.002)))


def plant(spec):
    """Actuator force to sensor force of the damped two-mass structure, as state space."""
    m1, m2, ks, cs, ke, ce = spec.symbols("m1", "m2", "ks", "cs", "ke", "ce")
    a = [[0, 1, 0, 0],
         [-ks / m1, -cs / m1, ks / m1, cs / m1],
         [0, 0, 0, 1],
         [ks / m2, cs / m2, -(ks + ke) / m2, -(cs + ce) / m2]]
    return ss(a, [[0], [1 / m1], [0], [0]], [[ks, 0, -ks, 0]])


def derive():
    kp = MODEL.symbols("kp")[0]
    return feedback_model(MODEL, plant(MODEL), tf([kp], [1]), "kp", "T", equation="(1)")
