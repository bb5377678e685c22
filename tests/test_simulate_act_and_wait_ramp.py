"""``simulate act_and_wait --input ramp`` over act-and-wait periods of K ≥ 2 samples, against
references written here: the loop of (17) with the desired force w(t) = s t held at every
sample (w_j = s j over [j, j + 1), F_d → F_d + w in (13), (20)),

    x'' + 4πζα x' + 4π²α² x = 4π²α² ((1 + s_j P) w_j − s_j P x(j − R)),   t~ ∈ [j, j + 1),

s_j = 1 in the acting step j ≡ R (mod K), else 0 (x(j − R) the measuring sample), integrated
sample by sample by scipy's ``solve_ivp`` (DOP853, rtol 1e-12) with its dense output inside
each sample; and the steady force error of the ramp by the final-value theorem of the period
map built here from the exact hold of one sample (one exponential of [[Ahat, b], [0, 0]]):
z_{h+1} = Φ z_h + b w(hK) + r s with F = c z, e = w − F tends to −s K G_b′(1) − s G_r(1),
i.e. s K c (I − Φ)⁻² b − s c (I − Φ)⁻¹ r, G_b(z) = c (zI − Φ)⁻¹ b (G_b(1) = 1: the step is tracked), G_r(z) = c (zI − Φ)⁻¹ r."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from derive import api


def _coefficients(alpha: float, zeta: float) -> tuple[float, float]:
    return (2 * math.pi * alpha) ** 2, 4 * math.pi * zeta * alpha


def _by_solve_ivp(alpha, zeta, P, K, R, s, samples, inside) -> np.ndarray:
    """(x, x') from rest at ``inside`` points of every sample (DOP853 over each sample)."""
    w2, damp = _coefficients(alpha, zeta)
    x, measured, out = np.zeros(2), 0.0, []
    for j in range(samples):
        acting = j % K == R
        if j % K == 0:
            measured = x[0]
        force = w2 * ((1 + (P if acting else 0.0)) * s * j - (P * measured if acting else 0.0))
        run = solve_ivp(lambda t, y: [y[1], force - damp * y[1] - w2 * y[0]], (0.0, 1.0), x, method="DOP853",
                        rtol=1e-12, atol=1e-15 * max(1.0, s * samples), dense_output=True)
        out += [run.sol(f) for f in np.arange(inside) / inside]
        x = run.y[:, -1]
    return np.vstack(out + [x])


def _period_by_hand(alpha, zeta, P, K, R, z, w0, s) -> np.ndarray:
    """(x, x') after one period from z with the held w_i = w0 + s i, one exact hold per sample."""
    w2, damp = _coefficients(alpha, zeta)
    x = np.asarray(z, dtype=float)
    for i in range(K):
        acting = i == R
        force = w2 * ((1 + (P if acting else 0.0)) * (w0 + s * i) - (P * z[0] if acting else 0.0))
        m = np.zeros((3, 3))
        m[:2, :2], m[1, 2] = [[0.0, 1.0], [-w2, -damp]], force
        x = (expm(m) @ np.append(x, 1.0))[:2]
    return x


def _steady_error(alpha, zeta, P, K, R, s) -> tuple[float, float]:
    """(G_b(1), the final value of w − F) of the period map by hand."""
    phi = np.column_stack([_period_by_hand(alpha, zeta, P, K, R, e, 0.0, 0.0) for e in np.eye(2)])
    b = _period_by_hand(alpha, zeta, P, K, R, np.zeros(2), 1.0, 0.0)
    r = _period_by_hand(alpha, zeta, P, K, R, np.zeros(2), 0.0, 1.0)
    assert max(abs(np.linalg.eigvals(phi))) < 1
    c, inverse = np.array([1.0, 0.0]), np.linalg.inv(np.eye(2) - phi)
    return float(c @ inverse @ b), float(s * K * c @ inverse @ inverse @ b - s * c @ inverse @ r)


POINTS = [(0.05, 1.57, 3.0, 2, 1), (0.1, 0.3, -0.4, 3, 1), (1e-3, 0.5, 2.0, 4, 2), (0.02, 0.05, 1.0, 5, 3)]


@pytest.mark.parametrize("alpha, zeta, P, K, R", POINTS)
def test_a_held_ramp_over_the_period_against_solve_ivp(alpha, zeta, P, K, R):
    inside, periods, s = 3, 12, 0.25
    run = api.simulate("act_and_wait", input="ramp", amplitude=s, inside=inside, duration=periods * K,
                       alpha=alpha, zeta=zeta, P=P, K=K, R=R)
    ref = _by_solve_ivp(alpha, zeta, P, K, R, s, periods * K, inside)
    assert run.t == pytest.approx(np.arange(periods * K * inside + 1) / inside)
    scale = np.abs(ref).max(axis=0)
    assert np.abs(run.x[:, :2] - ref).max(axis=0) == pytest.approx(np.zeros(2), abs=1e-9 * scale.max())
    assert np.abs(run.force - ref[:, 0]).max() < 1e-9 * scale[0]


@pytest.mark.parametrize("alpha, zeta, P, K, R", [(0.05, 1.57, 3.0, 2, 1), (1e-3, 1.0, 40.0, 3, 1),
                                                  (0.1, 0.3, -0.4, 3, 1)])
def test_the_ramp_error_tends_to_the_final_value_of_the_map(alpha, zeta, P, K, R):
    s = 0.5
    tracked, error = _steady_error(alpha, zeta, P, K, R, s)
    assert tracked == pytest.approx(1.0, rel=1e-6)
    radius = api.stability("act_and_wait", method="eig", alpha=alpha, zeta=zeta, P=P, K=K, R=R).spectral_radius
    periods = int(math.ceil(30 / -math.log(radius))) + 2
    run = api.simulate("act_and_wait", input="ramp", amplitude=s, inside=1, duration=periods * K, alpha=alpha,
                       zeta=zeta, P=P, K=K, R=R)
    late = s * run.t[-5:] - run.force[-5:]
    assert late == pytest.approx(np.full(5, error), rel=1e-6, abs=1e-9 * s * run.t[-1])


def test_a_ramp_in_newton_per_sample_on_the_experiments_robot():
    """m_b = 29.57 kg, k = 7144 N/m, b = 1447 N s/m, dt = 10 ms, K = 2, P = 20: the force follows
    a ramp of 5 N per sample with the slope of the ramp."""
    run = api.simulate("act_and_wait", input="ramp", amplitude=5.0, duration=600, mb=29.57, k=7144.0, b=1447.0,
                       dt=0.01, P=20.0, K=2, R=1)
    at = run.sample_t.astype(int) * 16
    assert np.diff(run.force[at][-10:]) == pytest.approx(np.full(9, 10.0), rel=1e-6)
    assert run.fitted_rate < 0 and run.equilibrium_force is None
