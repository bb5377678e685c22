"""``simulate`` of the act-and-wait model with a disturbance force d on the mass, against an
independent per-sample simulation written here: the zero-order hold of (17) with the
disturbance by hand, a force on the mass at every instant beside the held control force
of (13), (20):

    x'' + 4πζα x' + 4π²α² x = 4π²α² ((1 + s_j P) w/k − s_j P x(j − R) + d/k),   t~ ∈ [j, j + 1),

s_j = 1 in the acting step (j ≡ R mod K for K ≥ R + 1; every step for K = 1), 0 otherwise.
At rest under the continuous controller (K = 1; hand, the static balance of (14) with the
disturbance, friction neglected): k q = F_d − P (k q − F_d) + d, so the contact force deviates
by F = k x = d / (1 + P) (the force error of (12) with the friction replaced by d). Act-and-wait
has no such rest: the feedback acts in one step of K, the disturbance in all, so the motion
settles to a K-periodic one, whose value at the measuring samples is read from the reference
run long enough."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm

from derive import api

ALPHA, ZETA = 0.05, 1.57


def _reference(P: float, K: int, R: int, v: float, vd: float, samples: int, inside: int) -> np.ndarray:
    """x, x' at ``inside`` points of every sample from rest, the steps v = w/k and vd = d/k from t = 0."""
    w2, damp = (2 * math.pi * ALPHA) ** 2, 4 * math.pi * ZETA * ALPHA
    m = np.zeros((3, 3))
    m[:2, :2], m[1, 2] = np.array([[0.0, 1.0], [-w2, -damp]]), 1.0  # the held force as a third state
    flows = [expm(m * s) for s in np.arange(inside) / inside]
    end = expm(m)
    x, past, out = np.zeros(2), {}, []
    for j in range(samples):
        past[j] = x[0]
        acting = (K == 1) or (j % K == R)
        force = w2 * ((1 + (P if acting else 0.0)) * v - (P * past.get(j - R, 0.0) if acting else 0.0) + vd)
        y = np.append(x, force)
        out += [(e @ y)[:2] for e in flows]
        x = (end @ y)[:2]
    return np.vstack(out + [x])


@pytest.mark.parametrize("P, K, R, v", [(3.0, 2, 1, 0.0), (2.0, 3, 2, 0.4), (0.5, 1, 1, -0.2)])
def test_disturbance_against_the_per_sample_hold(P, K, R, v):
    inside, periods, vd = 4, 30, 0.3
    run = api.simulate("act_and_wait", input="step" if v else None, amplitude=v or 1.0, disturbance=vd,
                       inside=inside, duration=periods * K, alpha=ALPHA, zeta=ZETA, P=P, K=K, R=R)
    ref = _reference(P, K, R, v, vd, periods * K, inside)
    assert np.abs(run.x[:, :2] - ref).max() < 1e-12
    assert np.abs(run.force - ref[:, 0]).max() < 1e-12
    if K == 1:
        assert run.equilibrium_force == pytest.approx(v + vd / (1 + P), rel=1e-12)
    else:
        settled = _reference(P, K, R, v, vd, 400 * K, 1)[-1, 0]
        assert run.equilibrium_force == pytest.approx(settled, rel=1e-9)
        assert abs(settled - v) > 0.1 * abs(vd / (1 + P))  # not the continuous controller's balance


def test_a_dimensional_disturbance_settles_at_d_over_1_plus_p():
    """The experiment's robot (m_b = 29.57 kg, k = 7144 N/m, b = 1447 N s/m, dt = 10 ms), the continuous
    controller (K = 1) at P = 2: a 10 N disturbance leaves 10/3 N of contact force at rest, x = 10/(3 k)."""
    run = api.simulate("act_and_wait", disturbance=10.0, duration=600, mb=29.57, k=7144.0, b=1447.0,
                       dt=0.01, P=2.0, K=1, R=1)
    assert run.force_unit == "N" and run.root_rate < 0
    assert run.equilibrium_force == pytest.approx(10.0 / 3.0, rel=1e-12)
    assert run.force[-1] == pytest.approx(10.0 / 3.0, rel=1e-6)
    assert run.x[-1, 0] == pytest.approx(10.0 / 3.0 / 7144.0, rel=1e-6)
