"""The float build of every exact crossing function (issue 20, "float that is sound or
refuses"): it computes in double internally, so at each input its result is the C double
build's at the same (float-rounded) input, rounded once to float — within two float ulps of
the output (relative 2^-22), or the same refusal. 50 seeded log-uniform points per function
over the typical range of each input (else 1e-3 to 1e3; from 1e-6 of its
end where it reaches 0) that meet its requirements; the
reference is the C double build, compiled independently of the float one."""
from __future__ import annotations

import math

import numpy as np
import pytest

from derive import api, arguments, lookup, runtime

ULPS = 2 * 2.0**-23
"""Two float ulps of the output, relative."""
POINTS = 50
EXACT = [(model, name) for model in lookup.models() for name in api.describe(model).functions if name.endswith("_exact")]


def _points(model: str, spec, count: int, seed: int) -> list[dict]:
    """Seeded log-uniform points (inputs rounded to float) that meet the requirements."""
    rng = np.random.default_rng(seed)
    parameters = api.describe(model).parameters
    points = []
    while len(points) < count:
        point = {}
        for i in spec.inputs:
            lo, hi = parameters[i.name].typical or (1e-3, 1e3)
            sign = -1.0 if hi <= 0 else 1.0
            lo, hi = sorted((abs(lo), abs(hi)))
            lo = max(lo, 1e-6 * hi)
            value = sign * math.exp(rng.uniform(math.log(lo), math.log(hi)))
            point[i.name] = float(np.float32(value))
        if all(runtime.holds(c.python, point) for c in spec.constraints):
            points.append(point)
    return points


def _outcome(model: str, spec, point: dict, real: str):
    """The outputs, or the kind and message of the refusal."""
    try:
        return runtime.call_c(model, spec, arguments._inputs(model, spec, point), real=real)
    except Exception as error:  # noqa: BLE001 - a refusal is an outcome to compare
        return type(error).__name__


@pytest.mark.parametrize(("model", "name"), EXACT)
def test_float_is_double_rounded_to_float(model, name):
    spec = lookup._function(model, name)
    answered = 0
    for point in _points(model, spec, POINTS, seed=20):
        double = _outcome(model, spec, point, "double")
        single = _outcome(model, spec, point, "float")
        if isinstance(double, str) or isinstance(single, str):
            assert single == double, (point, single, double)
            continue
        answered += 1
        for key, want in double.items():
            got = single[key]
            if not math.isfinite(want):
                assert got == want or (math.isnan(got) and math.isnan(want)), (point, key, got, want)
            else:
                assert abs(got - want) <= ULPS * abs(want), (point, key, got, want)
    assert answered >= POINTS // 2, answered
