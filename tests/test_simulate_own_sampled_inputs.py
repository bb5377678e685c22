"""``simulate`` of a sampled own model with inputs (examples/force_pi_sampled.py, generated
into a temporary folder; ``build``): a step of the set point and a disturbance at the plant
input through the hold, against the map written out here by hand (as in
tests/test_own_sampled.py, numpy and scipy): on (x, x', σ, u(j−1)) with F = k x,

    e(j) = r − k x(j),  σ(j+1) = σ(j) + e(j),  u(j) = kp (e(j) + h/Ti (σ(j) + e(j))),
    (x, x')(j+1) = A_d (x, x')(j) + B_d (u(j−1) + d),

A_d, B_d from e^{[[A, B], [0, 0]] h}; the motion inside a sample by the same exponential at
s h. At rest (by hand) σ is constant only if e = 0, so the integrator holds the contact
force at the set point, F = r, whatever the constant disturbance d."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from derive import api, runtime

pytestmark = pytest.mark.build

PLANT = dict(m=2.0, c=40.0, k=1e5, Ti=0.02)
H, KP = 1e-3, 0.1


@pytest.fixture(scope="module")
def folder(own_models):
    out = own_models["force_pi_sampled"]
    runtime.use(out)
    yield out
    runtime._EXTRA.clear()
    runtime.clear()


def _reference(r: float, d: float, samples: int, inside: int) -> tuple[np.ndarray, np.ndarray]:
    """The contact force k x at the samples and at ``inside`` points of every sample."""
    m, c, k, ti = PLANT["m"], PLANT["c"], PLANT["k"], PLANT["Ti"]
    aug = np.array([[0.0, 1.0, 0.0], [-k / m, -c / m, 1.0 / m], [0.0, 0.0, 0.0]])
    x, sigma, u_prev = np.zeros(2), 0.0, 0.0
    at, inner = [], []
    for _ in range(samples):
        at.append(k * x[0])
        e = r - k * x[0]
        u = KP * (e + H / ti * (sigma + e))
        y = np.append(x, u_prev + d)
        inner += [k * (expm(aug * H * s) @ y)[0] for s in np.arange(inside) / inside]
        x, sigma, u_prev = (expm(aug * H) @ y)[:2], sigma + e, u
    at.append(k * x[0])
    return np.array(at), np.array(inner + [at[-1]])


def test_set_point_and_disturbance_through_the_hold_against_the_map_by_hand(folder):
    samples, inside = 400, 4
    run = api.simulate("force_pi_sampled", method="map", input="step", amplitude=5.0, disturbance=2.0,
                       inside=inside, duration=samples, kp=KP, h=H, **PLANT)
    at, inner = _reference(5.0, 2.0, samples, inside)
    scale = np.abs(at).max()
    assert np.abs(run.force[::inside] - at).max() < 1e-9 * scale
    assert np.abs(run.force - inner).max() < 1e-9 * scale
    assert run.sample_t is not None and run.root_rate < 0
    assert run.equilibrium_force == pytest.approx(5.0, rel=1e-9)


def test_a_ramp_of_the_set_point_is_followed(folder):
    """r(j) = s j (per sample): with the integrator the error of a ramp is constant at rest, so the
    force's slope per sample tends to s."""
    run = api.simulate("force_pi_sampled", method="map", input="ramp", amplitude=0.5, duration=3000, inside=1,
                       kp=KP, h=H, **PLANT)
    assert np.diff(run.force[-20:]) == pytest.approx(np.full(19, 0.5), rel=1e-5)
