"""Two-DOF at τ = 1000 s (issue 23): the roots near the axis are too many for the engine
to converge (thousands right of any line it can count along), but the root chains refine
unstable roots, and one refined root right of the axis decides "unstable". The root the
result reports is checked here on det Δ(λ) in 30-digit mpmath (not by the engine's own
residual), from the DDE matrices the engine received."""
from __future__ import annotations

import mpmath
import pytest
from engine_spy import received


@pytest.mark.slow
def test_two_dof_at_tau_1000_is_decided_unstable_by_a_root_that_is_one():
    found, (a0, delayed) = received("two_dof_delay", P=1.4, tau=1000.0)
    assert found.stable is False and not found.converged
    z = complex(*found.roots[0])
    assert z.real > 0
    mpmath.mp.dps = 30
    m0 = mpmath.matrix(a0.tolist())
    eye = mpmath.eye(a0.shape[0])

    def det(lam):
        return mpmath.det(lam * eye - m0 - sum((mpmath.matrix(a.tolist()) * mpmath.exp(-lam * t)
                                                for a, t in delayed), mpmath.zeros(a0.shape[0])))

    root = complex(mpmath.findroot(det, mpmath.mpc(z), tol=1e-25))
    assert abs(root - z) <= 1e-8 * abs(z) and root.real > 0
