"""``simulate`` with a desired-force step on models of one's own (examples/force_1dof.py
and examples/force_pi.py, generated into a temporary folder): the reference input and
the fed-back output that :func:`derive.symbolic.transfer.delay_model` declares, against
the static balance derived by hand (their disturbances: tests/test_simulate_own_disturbance.py)."""
from __future__ import annotations

import pytest

from derive import api, runtime

pytestmark = pytest.mark.build


@pytest.fixture(scope="module")
def folders(own_models):
    out = own_models.folders("force_1dof", "force_pi")
    runtime.use(*out.values())
    yield out
    runtime._EXTRA.clear()
    runtime.clear()


def test_p_loop_settles_at_the_static_ratio(folders):
    """m x'' + c x' + k x = kp (F_d − k x(t − T)) at rest: k x = kp (F_d − k x), so the
    contact force F = k x settles at kp/(1 + kp) F_d (a P loop keeps a force error)."""
    T = 0.002
    kp = 0.5 * api.critical_gain("force_1dof", "kp", T=T).critical
    assert api.stability("force_1dof", kp=kp, T=T).abscissa < 0
    run = api.simulate("force_1dof", kp=kp, T=T, input="step", amplitude=6.0)
    assert run.equilibrium_force == pytest.approx(kp / (1 + kp) * 6.0, rel=1e-9)
    assert run.force[-1] == pytest.approx(kp / (1 + kp) * 6.0, rel=1e-3)


def test_pi_loop_settles_at_the_desired_force(folders):
    """The integrator of the PI controller holds the force error at zero at rest: F = F_d."""
    kp = 0.5 * api.critical_gain("force_pi", "kp", T=0.002).critical
    run = api.simulate("force_pi", kp=kp, T=0.002, input="step", amplitude=6.0)
    assert run.force[-1] == pytest.approx(6.0, rel=1e-3)
