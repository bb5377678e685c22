"""The step figures of the drill and the two-DOF studies (``build``: they derive the
models): a stable and an unstable gain each, the rate fitted from the response beside the
rightmost root, and the stable response at rest at the force derived by hand.

At rest (hand derivations): the drill's tool balance μ x2'' = F − (F0 + w_d) gives F = w_d
(a step of the resisting force is taken up by the contact force); the 2-DOF actuator has no
spring to ground, so its balance in (1), (2) at rest is F_d + w_F − F = 0, F = F_d + w_F."""
from __future__ import annotations

import importlib

import numpy as np
import pytest

pytestmark = pytest.mark.build


def _curves(name: str):
    from derive import models
    study = importlib.import_module(f"derive.studies.{name}")
    derivation = models.derivation(name)
    figure = (study._step(derivation, {k: float(v) for k, v in study.TABLE.items()}) if name == "drill"
              else study._step(derivation))
    return figure, figure.data["curves"]


@pytest.mark.parametrize("name, rest", [("drill", None), ("two_dof_delay", 10.0), ("two_dof_sampled", 10.0)])
def test_step_figure_has_a_stable_and_an_unstable_gain_and_settles(name, rest):
    figure, curves = _curves(name)
    assert figure.name == "step_response" and len(curves) == 2
    (_, t, force, root, fitted), (_, _, _, root_u, fitted_u) = curves
    assert root < 0 < root_u
    for r, f in ((root, fitted), (root_u, fitted_u)):
        assert f == pytest.approx(r, rel=0.05, abs=1e-3)
    level = figure.data["level"] if rest is None else rest
    assert force[-1] == pytest.approx(level, rel=0.02)
    assert np.all(np.isfinite(force)) and t[0] == 0.0 and force[0] == 0.0
    assert "rightmost" in figure.caption and "fitted" in figure.caption
