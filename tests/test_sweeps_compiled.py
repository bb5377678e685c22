"""Sweeps of polynomial criteria in compiled code (derive/sweeps.py, ``_InC``): ``stable_intervals`` and
``critical_gain`` ask the generated verdict function in C first (the grid and the scan in one batch call)
and the certified Python decider only where C leaves a point undecided; their answers are those of the
Python path everywhere (sweeps.USE_C off), for each model with such a function, and a sweep of a method
without one (the exact delay) does not touch C."""
from __future__ import annotations

import pytest
import valid_points as vp

from derive import api, c_verdicts, sweeps
from derive.decide import Undecided

CASES = [("act_and_wait", "jury", "P", -5.0, 45.0), ("two_dof_sampled", "schur", "P", -1.0, 3.0),
         ("cooperating", "lag", "f", 0.0, 10.0)]
"""Model, polynomial criterion, swept gain and the range of its stable intervals."""


def _params(model: str, method: str, gain: str) -> dict:
    function = api.describe(model).stability[method].function
    base = vp.valid(model)
    return {i.name: base[i.name] for i in api.describe(model).functions[function].inputs if i.name != gain}


def _outcome(call, *args, **kwargs):
    """The answer of ``call``, or the type and text of what it raised (an undecided edge)."""
    try:
        return call(*args, **kwargs)
    except (ValueError, Undecided) as error:
        return type(error).__name__, str(error)


@pytest.mark.slow
@pytest.mark.parametrize("model, method, gain, lo, hi", CASES, ids=[c[0] for c in CASES])
def test_sweeps_in_c_equal_the_python_path(model, method, gain, lo, hi, monkeypatch):
    assert c_verdicts.verdict_function(model, api.describe(model).stability[method]) is not None
    params = _params(model, method, gain)
    calls = [(api.stable_intervals, (model, gain, lo, hi), {"method": method, "samples": 41, **params})]
    if model != "cooperating":  # its lag decider takes ~0.1 s a point in Python
        calls.append((api.critical_gain, (model, gain), {"method": method, **params}))
    in_c = [_outcome(f, *a, **k) for f, a, k in calls]
    monkeypatch.setattr(sweeps, "USE_C", False)
    assert [_outcome(f, *a, **k) for f, a, k in calls] == in_c


def test_a_method_without_a_c_verdict_stays_in_python(monkeypatch):
    calls = []
    monkeypatch.setattr(c_verdicts, "decided", lambda *a: calls.append(a))
    assert c_verdicts.verdict_function("two_dof_sampled", api.describe("two_dof_sampled").stability["map"]) is None
    _outcome(api.stable_intervals, "two_dof_sampled", "P", 0.5, 1.5, method="map", samples=5,
             **_params("two_dof_sampled", "map", "P"))
    assert calls == []
