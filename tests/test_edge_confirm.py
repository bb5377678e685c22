"""A proven exact-delay edge confirmed by certified verdicts on both sides
(derive.sweeps._confirmation, derive.edges.confirm): at the README robot the confirmed
bracket [confirmed_stable_at, unstable_at] holds the proven enclosure and is no wider than
1e-12 relative, both sides decided; a side the verdicts contradict drops the proof and keeps
the search's bracket with the reason, a side they leave undecided keeps the proof and the
bracket's end."""
from __future__ import annotations

import pytest

from derive import api, edges, sweeps

ROBOT = dict(m1=2, k=8e3, T=0.015, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)
DRILL = dict(alpha=0.5, beta=0.1, mu=0.3, tau=1.0)


def test_the_readme_robot_edge_is_confirmed_within_1e_12_on_both_sides():
    found = api.critical_gain("drill", "kF", **ROBOT)
    lo, hi = found.enclosure
    below, above = found.confirmed_stable_at, found.unstable_at
    assert below < lo <= found.critical <= hi < above
    assert (above - below) / found.critical <= 1e-12
    assert all(by.startswith(("double", "balls")) for by in found.confirmed_by), found.confirmed_by
    assert f"stable at {below!r}" in found.proof and f"unstable at {above!r}" in found.proof


def _certified_as(monkeypatch, stable):
    """The certified verdicts (the path without ``in_sweep``) all ``stable``; the sweep's own unchanged."""
    original = sweeps._roots

    def roots(model, method, values, in_sweep=False):
        found, result = original(model, method, values, in_sweep=True)
        return (found, result) if in_sweep else (found, {**result, "stable": stable})
    monkeypatch.setattr(sweeps, "_roots", roots)


def test_a_verdict_on_the_wrong_side_keeps_the_bracket_and_says_why(monkeypatch):
    _certified_as(monkeypatch, False)  # "unstable" just below the proven crossing: another root
    found = api.critical_gain("drill", "f", method="exact", **DRILL)
    assert "another root is involved" in found.proof and found.proof.startswith("edge not proven")
    assert found.confirmed_by is None
    assert found.confirmed_stable_at < found.critical < found.unstable_at  # the verdicts' own bracket


def test_an_undecided_side_keeps_the_proof_and_the_bracket_end(monkeypatch):
    bracket = api.critical_gain("drill", "f", method="exact", **DRILL)
    _certified_as(monkeypatch, None)
    found = api.critical_gain("drill", "f", method="exact", **DRILL)
    assert found.proof.startswith("crossing det Delta") and "not confirmed within" in found.proof
    assert found.enclosure == bracket.enclosure
    assert found.confirmed_by == [sweeps.SEARCHED] * 2
    assert found.confirmed_stable_at < bracket.confirmed_stable_at < bracket.unstable_at < found.unstable_at


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_confirm_walks_outward_from_either_end_of_a_negative_or_positive_enclosure(sign):
    """An edge at ±√2, stable on the side of smaller |g| for sign > 0 (up = sign)."""
    edge = sign * 2.0**0.5
    lo, hi = sorted((edge * (1 - 1e-16), edge * (1 + 1e-16)))
    up = sign

    def verdict(g):
        return None if lo <= g <= hi else ((g - edge) * up < 0)
    found = edges.confirm(verdict, lo, hi, up)
    assert found.contradicted == (False, False)
    stable_end, unstable_end = (lo, hi) if up > 0 else (hi, lo)
    assert abs(found.stable_at - stable_end) == pytest.approx(edges.CONFIRM_FIRST * abs(edge), rel=1e-3)
    assert (found.stable_at - edge) * up < 0 < (found.unstable_at - edge) * up
    assert abs(found.unstable_at - found.stable_at) <= 1e-12 * abs(edge)
