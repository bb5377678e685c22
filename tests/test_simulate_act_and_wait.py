"""``simulate`` of the act-and-wait model with the desired force as its input, against an
independent per-sample simulation written here: the zero-order hold of (17) with the
desired force by hand from (13), (20) (F_d → F_d + w held at each sample, q = q_d + x):

    x'' + 4πζα x' + 4π²α² x = 4π²α² ((1 + s_j P) w/k − s_j P x(j − R)),   t~ ∈ [j, j + 1),

s_j = 1 in the acting step (j ≡ R mod K for K ≥ R + 1, the feedback of the measuring
sample jK; every step for K = 1), 0 otherwise: one matrix exponential of
[[Ahat, b], [0, 0]] per sample (scipy), the samples and the motion inside them. At rest
x = w/k makes the acting and the waiting force both F_d + w, so the contact force
settles at the desired force (F = k x = w)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm

from derive import api

ALPHA, ZETA = 0.05, 1.57


def _reference(P: float, K: int, R: int, v: float, samples: int, inside: int) -> np.ndarray:
    """x, x' at ``inside`` points of every sample from rest, the step v = w/k from t = 0."""
    w2, damp = (2 * math.pi * ALPHA) ** 2, 4 * math.pi * ZETA * ALPHA
    a = np.array([[0.0, 1.0], [-w2, -damp]])
    x, past, out = np.zeros(2), {}, []
    for j in range(samples):
        past[j] = x[0]
        acting = (K == 1) or (j % K == R)
        force = w2 * ((1 + (P if acting else 0.0)) * v - (P * past.get(j - R, 0.0) if acting else 0.0))
        m = np.zeros((3, 3))
        m[:2, :2], m[1, 2] = a, force
        out += [(expm(m * s) @ np.append(x, 1.0))[:2] for s in np.arange(inside) / inside]
        x = (expm(m) @ np.append(x, 1.0))[:2]
    return np.vstack(out + [x])


@pytest.mark.parametrize("P, K, R", [(3.0, 2, 1), (2.0, 3, 2), (0.5, 1, 1)])
def test_step_of_the_desired_force_against_the_per_sample_hold(P, K, R):
    inside, periods = 4, 30
    run = api.simulate("act_and_wait", input="step", amplitude=0.7, inside=inside, duration=periods * K,
                       alpha=ALPHA, zeta=ZETA, P=P, K=K, R=R)
    ref = _reference(P, K, R, 0.7, periods * K, inside)
    assert run.t == pytest.approx(np.arange(periods * K * inside + 1) / inside)
    assert np.abs(run.x[:, :2] - ref).max() < 1e-12
    assert np.abs(run.force - ref[:, 0]).max() < 1e-12
    assert run.equilibrium_force == pytest.approx(0.7, rel=1e-12)


def test_the_samples_alone_are_the_map_with_its_input_column():
    """inside = 1: the monodromy z(K) = Phi z(0) + bF w/k at the period's samples only."""
    run = api.simulate("act_and_wait", input="step", amplitude=-2.0, inside=1, duration=60, alpha=ALPHA,
                       zeta=ZETA, P=4.0, K=3, R=1)
    ref = _reference(4.0, 3, 1, -2.0, 60, 1)
    assert run.t == pytest.approx(3.0 * np.arange(21))
    assert np.abs(run.x[:, :2] - ref[::3]).max() < 1e-12
    assert run.sample_t is None


def test_a_dimensional_step_in_newton_settles_at_the_desired_force():
    """The experiment's robot (m_b = 29.57 kg, k = 7144 N/m, b = 1447 N s/m, dt = 10 ms),
    act-and-wait K = 2 at P = 20: a step of 50 N ends at F = 50 N (the states in m)."""
    run = api.simulate("act_and_wait", input="step", amplitude=50.0, duration=400, mb=29.57, k=7144.0, b=1447.0,
                       dt=0.01, P=20.0, K=2, R=1)
    assert run.force_unit == "N" and run.root_rate < 0
    assert run.equilibrium_force == pytest.approx(50.0, rel=1e-12)
    assert run.force[-1] == pytest.approx(50.0, rel=1e-6)
    assert run.x[-1, 0] == pytest.approx(50.0 / 7144.0, rel=1e-6)
