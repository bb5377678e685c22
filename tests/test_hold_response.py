"""The sampled loop with the motion inside the samples (:func:`derive.responses.hold_response`)
against independent references: at the samples, the generated exact maps of the
act-and-wait model (Psi of the continuous controller, M of act-and-wait K = 2, powers by
numpy); inside a sample, mpmath's Taylor integration of the held-input flow."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest

from derive import api, responses

ALPHA, ZETA = 0.02474, 1.57  # test a of the experiment (dt = 10 ms)


def _loop(P: float):
    w = 2 * math.pi * ALPHA
    return np.array([[0.0, 1.0], [-w * w, -2 * w * ZETA]]), np.array([0.0, -w * w]), np.array([[P, 0.0]])


def test_the_samples_of_the_continuous_controller_are_the_powers_of_psi():
    P = 13.0
    t, x = responses.hold_response(*_loop(P), [-1.0, 0.0], 40, inside=8)
    out = api.evaluate("act_and_wait", "continuous_map", alpha=ALPHA, zeta=ZETA, P=P)
    psi = np.array([[out[f"Psi[{i},{j}]"] for j in range(3)] for i in range(3)])
    z = [np.array([-1.0, 0.0, -P])]  # z = (x, x', u(j - 1)) with u(j - 1) = P x(-1)
    for _ in range(40):
        z.append(psi @ z[-1])
    assert t[::8] == pytest.approx(np.arange(41))
    assert np.abs(np.array(z)[:, :2] - x[::8]).max() < 1e-12


def test_the_act_and_wait_samples_follow_m_over_each_period():
    P = 27.0
    _, x = responses.hold_response(*_loop(P), [-1.0, 0.0], 41, period=2, inside=4)
    out = api.evaluate("act_and_wait", "act_and_wait_map", alpha=ALPHA, zeta=ZETA, P=P, K=2, R=1)
    m = np.array([[out["M[0,0]"], out["M[0,1]"]], [out["M[1,0]"], out["M[1,1]"]]])
    odd = x[4::8]  # x(1), x(3), ...: the act step j = 2h applies P x(2h - 1)
    for h in range(1, odd.shape[0]):
        assert np.allclose(odd[h], np.linalg.matrix_power(m, h) @ odd[0], rtol=0, atol=1e-12)


def test_the_motion_inside_a_sample_against_mpmath():
    a, b, d = _loop(13.0)
    t, x = responses.hold_response(a, b, d, [-1.0, 0.5], 1, inside=10, history=[0.3, 0.0])
    u = 13.0 * 0.3
    with mp.workdps(30):
        flow = mp.odefun(lambda s, y: [y[1], a[1, 0] * y[0] + a[1, 1] * y[1] + b[1] * u], 0, [-1.0, 0.5])
        exact = {i: flow(mp.mpf(i) / 10) for i in (3, 7, 10)}
    for i in (3, 7, 10):
        assert np.allclose(x[i], [float(v) for v in exact[i]], rtol=0, atol=1e-13)
