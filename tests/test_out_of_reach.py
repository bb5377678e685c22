"""The exact delay engine where the delay times the roots' moduli is beyond its reach
(drill at τ = 10⁶: about 10⁶ roots crowd near the axis, more than the collocation within
its node cap or the root chains within their index limit can follow). The engine says so
before discretizing, and the verdict then comes from the argument principle's count
alone; a verdict decided by that count reaches the result object (it raised TypeError
on its ``counted_unstable`` key before)."""
from __future__ import annotations

import numpy as np

from derive import api, spectral

DRILL = {"alpha": 0.5, "beta": 0.0, "mu": 0.3}


def test_a_delay_beyond_reach_is_reported_without_a_discretization():
    a0 = np.array([[-0.5, 1.0, 0.0], [-1.0, 0.0, 1.0], [0.0, -3.3, 0.0]])
    a1 = np.zeros((3, 3))
    a1[0, 2] = -1.0
    found = spectral.rightmost(a0, [(a1, 1e6)], right_of=0.0)
    assert not found.converged and found.nodes == 0
    assert "beyond the engine's reach" in found.reason
    # the roots it does report (near the origin, from the first chain indices) are roots:
    # det(λI − A0 − A1 e^{−λτ}) = 0 to rounding, checked here on the determinant itself
    assert found.roots.size > 0
    for lam in found.roots[:8]:
        m = lam * np.eye(3) - a0 - a1 * np.exp(-lam * 1e6)
        assert abs(np.linalg.det(m)) <= 1e-8 * np.linalg.norm(m, 2) ** 3


def test_the_same_system_at_a_delay_within_reach_still_converges():
    a0 = np.array([[-0.5, 1.0, 0.0], [-1.0, 0.0, 1.0], [0.0, -3.3, 0.0]])
    a1 = np.zeros((3, 3))
    a1[0, 2] = -1.0
    found = spectral.rightmost(a0, [(a1, 3.0)], right_of=0.0)
    assert found.converged and found.nodes > 0


def test_an_exact_verdict_beyond_reach_is_undecided_with_the_reason():
    result = api.stability("drill", method="exact", f=1.0, tau=1e6, **DRILL)
    assert result.stable is None and not result.converged
    assert "beyond the engine's reach" in result.reason


def test_a_verdict_decided_by_the_count_alone_reaches_the_result(monkeypatch):
    """With the root chains off (no Newton starts allowed), drill at τ = 1000 does not
    converge and the count decides."""
    monkeypatch.setattr(spectral, "CHAIN_LIMIT", 0)
    result = api.stability("drill", method="exact", f=4.0, tau=1000.0, **DRILL)
    assert result.stable is False and not result.converged
    assert result.counted_unstable > 0
    assert result.to_dict()["counted_unstable"] == result.counted_unstable


def test_a_line_far_left_at_a_long_delay_warns_of_nothing(recwarn):
    """Two-DOF at τ = 1000: a verifying line near Re = −1 makes e^{−cτ} overflow in the
    root bound (stiff entries): the bound is +inf and the count refuses (−1), with no
    RuntimeWarning."""
    a0 = np.array([[0.0, 1.0], [-1e8, -0.1]])
    a1 = np.array([[0.0, 0.0], [-1e8, 0.0]])
    assert spectral.root_bound(a0, [a1], [1000.0], -1.0) == np.inf
    assert spectral.counts_right_of(a0, [a1], [1000.0], -1.0) == -1
    assert not [w for w in recwarn if issubclass(w.category, RuntimeWarning)]
