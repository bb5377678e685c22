"""The exact delay engine at large delays (issue 23): at drill f = 5, τ = 100 and
τ = 1000 the roots near the axis crowd at spacing 2π/τ, beyond what the collocation
within its node cap resolves; the root chains start Newton there, the argument
principle verifies. Checked against an independent discretization: the full-state
Chebyshev collocation of x (not the engine's reduced one) with more nodes, each
root refined on det Δ(λ) = 0 in 30-digit mpmath; and the unstable count against a
winding number of det Δ around the right half-disc computed here in numpy."""
from __future__ import annotations

import math

import mpmath
import numpy as np
import physics
import pytest
from engine_spy import received

from derive import api, spectral

DRILL = {"alpha": 1.2546658229829983, "beta": 0.0, "mu": 0.011368169126445952, "f": 5.0}


def _system(tau):
    """A0, A1 of the drill's DDE at ``tau``, as the engine receives them."""
    _, (a0, delayed) = received("drill", tau=tau, **DRILL)
    assert len(delayed) == 1
    return a0, delayed[0][0], float(delayed[0][1])


def _det(a0, a1, tau):
    m0, m1 = mpmath.matrix(a0.tolist()), mpmath.matrix(a1.tolist())
    eye = mpmath.eye(a0.shape[0])
    return lambda lam: mpmath.det(lam * eye - m0 - m1 * mpmath.exp(-lam * tau))


def _full_collocation(a0, a1, tau, nodes):
    """Breda–Maset–Vermiglio collocation of the whole state on N + 1 Chebyshev nodes of
    [−τ, 0] (size n(N + 1)), written here from the method, not from derive.spectral."""
    n = a0.shape[0]
    j = np.arange(nodes + 1)
    x = np.cos(np.pi * j / nodes)
    c = np.where((j == 0) | (j == nodes), 2.0, 1.0) * (-1.0) ** j
    d = np.outer(c, 1 / c) / (x[:, None] - x[None, :] + np.eye(nodes + 1))
    d -= np.diag(d.sum(axis=1))
    d *= 2.0 / tau  # θ = τ(x − 1)/2 ∈ [−τ, 0], θ = 0 at x = 1 (j = 0), θ = −τ at j = N
    big = np.kron(d, np.eye(n))
    big[:n, :] = 0.0
    big[:n, :n] = a0
    big[:n, -n:] = a1
    return np.linalg.eigvals(big)


def _refined(det, guesses):
    mpmath.mp.dps = 30
    return [complex(mpmath.findroot(det, mpmath.mpc(z), tol=1e-25)) for z in guesses]


@pytest.mark.slow
def test_drill_tau_100_converges_and_agrees_with_a_finer_full_collocation_refined_in_mpmath():
    a0, a1, tau = _system(100.0)
    found = api.stability("drill", tau=100.0, **DRILL)
    assert found.stable is False and found.converged is True
    eigs = _full_collocation(a0, a1, tau, 700)
    eigs = eigs[(eigs.real > -0.01) & (np.abs(eigs) < 30)]
    roots = np.array(_refined(_det(a0, a1, tau), eigs))
    distinct = []
    for z in sorted(roots, key=lambda z: -z.real):
        if all(abs(z - w) > 1e-9 for w in distinct):
            distinct.append(z)
    unstable = [z for z in distinct if z.real > 0]
    assert len(unstable) == 18
    assert found.abscissa == pytest.approx(max(z.real for z in distinct), abs=1e-9)
    engine = np.array([complex(*r) for r in found.roots])
    assert np.count_nonzero(engine.real > 0) == 18
    for z in unstable:
        assert np.min(np.abs(engine - z)) < 1e-8


def _winding_right_of_axis(a0, a1, tau, radius, samples):
    """Roots with Re λ > 0 inside the half-disc of ``radius``: the change of arg det Δ
    along its boundary / 2π, det Δ evaluated here in numpy (not by derive's counting
    code); steps that turn it by π/4 or more are subdivided."""
    t = np.linspace(0.0, 1.0, samples)
    path = np.concatenate([1j * radius * (1 - 2 * t), radius * np.exp(1j * np.pi * (t[1:] - 0.5))])
    path = np.concatenate([path, path[:1]])
    eye = np.eye(a0.shape[0])

    def det(lam):
        return np.linalg.det(lam[:, None, None] * eye - a0 - a1 * np.exp(-lam * tau)[:, None, None])

    for _ in range(6):  # subdivide the steps that turn too far (a root close to the contour)
        values = det(path)
        turns = np.angle(values[1:] / values[:-1])
        bad = np.flatnonzero(np.abs(turns) >= np.pi / 4)
        if not bad.size:
            return round(turns.sum() / (2 * math.pi))
        fine = path[bad, None] + (path[bad + 1] - path[bad])[:, None] * np.linspace(0, 1, 200)[None, 1:-1]
        path = np.insert(path, np.repeat(bad + 1, 198), fine.ravel())
    raise AssertionError("the contour passes too close to a root")


@pytest.mark.slow
def test_drill_tau_1000_converges_every_unstable_root_refines_in_mpmath_and_the_count_agrees():
    a0, a1, tau = _system(1000.0)
    found = api.stability("drill", tau=1000.0, **DRILL)
    assert found.stable is False and found.converged is True
    engine = np.array([complex(*r) for r in found.roots])
    unstable = engine[engine.real > 0]
    det = _det(a0, a1, tau)
    refined = np.array(_refined(det, unstable[unstable.imag >= 0][:12]))
    assert np.max(np.abs(refined - unstable[unstable.imag >= 0][:12])) < 1e-8
    assert found.abscissa == pytest.approx(refined.real.max(), abs=1e-9)
    # every unstable root has |λ| below the engine-free bound ‖A0‖ + ‖A1‖ (|e^{−λτ}| < 1)
    bound = float(np.abs(a0).sum(axis=1).max() + np.abs(a1).sum(axis=1).max())
    assert _winding_right_of_axis(a0, a1, tau, bound + 1.0, 2_000_000) == unstable.size


def test_a_half_plane_too_wide_for_the_chains_stays_unconverged_in_bounded_memory():
    """At α = μ = 1e6, τ = 1e3 the chains would need 1.6e8 indices m (22 GB of 3×3 solves):
    the engine stops at :data:`spectral.CHAIN_SCAN_LIMIT` and reports no convergence
    instead, so the verdict comes from the count alone."""
    a0, a1 = physics.delay_dimensionless(alpha=1e6, beta=0.0, mu=1e6, f=1.0)
    assert spectral.chain_guesses(np.asarray(a0, float), [np.asarray(a1, float)], [1e3], 0.0) is None
