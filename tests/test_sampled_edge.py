"""The unit-circle edge of a sampled loop (derive/unit_circle.py, copied verbatim into the
generated searches) against independent references: the crossing at z = -1 of a scalar map
and of the derived pencil of a first-order loop without delay in closed form, and the PI loop of examples/force_pi_sampled.py against the first gain at
which the 50-digit spectral radius of the map (mpmath.expm of the hold) reaches 1."""
from __future__ import annotations

import math

import mpmath as mp
import pytest
import sympy as sp
from test_own_sampled import reference_critical_gain, reference_map

from derive.symbolic.declarations import ModelSpec, Parameter
from derive.symbolic.sampled import sampled_model
from derive.symbolic.transfer import tf
from derive.unit_circle import _unit_circle_edge


def test_a_scalar_map_crosses_at_minus_one_where_its_closed_form_says():
    """Phi(g) = a - g b (D0 = a - 1): the multiplier reaches -1 at g = (1 + a)/b."""
    for a, b in ((0.5, 2.0), (0.9, 0.01), (-0.3, 7.0)):
        edge = (1 + a) / b
        got, found = _unit_circle_edge([[a - 1]], [1.0], [-b], edge * 0.99, edge * 1.01)
        assert found and abs(got / edge - 1) < 1e-15


def test_no_crossing_in_the_bracket_is_reported_not_guessed():
    got, found = _unit_circle_edge([[-0.5]], [1.0], [-2.0], 0.1, 0.2)
    assert not found and got == math.inf


@pytest.mark.slow
def test_the_pi_loop_edge_is_the_50_digit_spectral_radius_edge():
    """A complex pair crossing (light damping) at two periods, to 1e-13 relative."""
    plant = dict(m=2.0, c=40.0, k=1e5, Ti=0.02)
    for h in (2.5e-4, 2e-3):
        reference = reference_critical_gain(**plant, h=h)
        with mp.workdps(50):
            args = [mp.mpf(plant[n]) for n in ("m", "c", "k", "Ti")]
            phi0 = reference_map(*args, 0, mp.mpf(h))
            row = reference_map(*args, 1, mp.mpf(h)) - phi0
        got, found = _unit_circle_edge([[float(phi0[i, j] - (i == j)) for j in range(4)] for i in range(4)],
                                       [0, 0, 0, 1.0],
                                       [float(row[3, j]) for j in range(4)], reference * (1 - 1e-5),
                                       reference * (1 + 1e-5))
        assert found and abs(got / reference - 1) < 1e-13, (h, got, reference)


def test_the_derived_pencil_without_delay_gives_the_closed_form_edge():
    """y' = −a y + u under u(j) = −g y(j), no computation delay (the pencil's column is B_d): the
    multiplier e^{−ah} − g (1 − e^{−ah})/a reaches −1 at g = a (1 + e^{−ah})/(1 − e^{−ah})."""
    spec = ModelSpec("loop", "x", "x", tuple(Parameter(n, n, domain="nonnegative" if n == "g" else "positive")
                                            for n in ("a", "g", "h")))
    a, g, h = spec.symbols("a", "g", "h")
    derivation = sampled_model(spec, tf([1], [1, a]), tf([g], [1]), "g", "h", steps=0)
    pencil = derivation.function("map_pencil")
    at = {a: 2, h: sp.Rational(1, 10)}
    d0, col, row = (sp.Matrix(o.expr).subs(dict(pencil.definitions)).subs(at) for o in pencil.outputs)
    edge = 2 * (1 + math.exp(-0.2)) / (1 - math.exp(-0.2))
    got, found = _unit_circle_edge([[float(d0[0, 0])]], [float(col[0, 0])], [float(row[0, 0])], edge * 0.999,
                                   edge * 1.001)
    assert found and abs(got / edge - 1) < 1e-14
