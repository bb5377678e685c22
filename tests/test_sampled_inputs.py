"""The inputs the sampled front door declares (:func:`derive.symbolic.sampled.sampled_model`),
on a first-order loop derived here (fast: no generation) against the hold by hand:
y' = −a y + u + d, u(j) = g (r(j) − y(j)) applied at once (no computation delay), so over one
period y(j+1) = e^{−ah} y(j) + (1 − e^{−ah})/a (g (r − y(j)) + d). At rest (by hand) the
balance 0 = −a y + g (r − y) + d gives y = (g r + d)/(a + g)."""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from derive.symbolic.declarations import ModelSpec, Parameter
from derive.symbolic.sampled import sampled_model
from derive.symbolic.transfer import tf


def _spec():
    return ModelSpec("loop", "x", "x", tuple(Parameter(n, n, domain="nonnegative" if n == "g" else "positive")
                                            for n in ("a", "g", "h")))


def _numeric(fn, values):
    subs = {s: sp.sympify(e).xreplace(values) for s, e in fn.definitions}
    return {o.name: np.array(sp.Matrix(o.expr).xreplace(subs).xreplace(values).evalf(30).tolist(), dtype=float)
            for o in fn.outputs}


def test_first_order_loop_inputs_and_rest_against_the_hold_by_hand():
    spec = _spec()
    a, g, h = spec.symbols("a", "g", "h")
    derivation = sampled_model(spec, tf([1], [1, a]), tf([g], [1]), "g", "h", steps=0)
    values = {a: sp.Integer(2), g: sp.Integer(3), h: sp.Rational(1, 10)}
    io = _numeric(derivation.function("forcing"), values)
    phi = _numeric(derivation.function("map_matrix"), values)["Phi"]
    step = (1 - math.exp(-0.2)) / 2
    assert io["bF"].ravel() == pytest.approx([3 * step], rel=1e-14)
    assert io["bd"].ravel() == pytest.approx([step], rel=1e-14)
    assert io["cF"].ravel() == pytest.approx([1.0])
    assert "flow" not in io
    r, d = 1.5, -0.4
    rest = np.linalg.solve(np.eye(1) - phi, io["bF"].ravel() * r + io["bd"].ravel() * d)
    assert float(io["cF"].ravel() @ rest) == pytest.approx((3 * r + d) / (2 + 3), rel=1e-13)


@pytest.mark.slow
def test_with_a_computation_delay_the_flow_reproduces_the_plant_rows_of_the_map():
    """steps = 1: the held u(j − 1) is the last state; e^{flow} gives the map's plant row
    (e^{−ah}, …, (1 − e^{−ah})/a) and the set point enters u(j) by g (the delay line)."""
    from scipy.linalg import expm
    spec = _spec()
    a, g, h = spec.symbols("a", "g", "h")
    derivation = sampled_model(spec, tf([1], [1, a]), tf([g], [1]), "g", "h", steps=1)
    values = {a: sp.Integer(2), g: sp.Integer(3), h: sp.Rational(1, 10)}
    io = _numeric(derivation.function("forcing"), values)
    phi = _numeric(derivation.function("map_matrix"), values)["Phi"]
    assert np.allclose(expm(io["flow"])[0], phi[0], rtol=0, atol=1e-15)
    assert io["bF"].ravel() == pytest.approx([0.0, 3.0])
    assert io["bd"].ravel() == pytest.approx([0.1, 0.0])
