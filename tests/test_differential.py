"""Differential tests of every generated function, search and polynomial or matrix
decider against 50-digit references (derive.pipeline.reference): seeded log-uniform
points over the whole declared accurate domain of every input; the C, Python and
CasADi backends. Every output lies within its declared tolerance of the 50-digit
evaluation of the same SymPy expressions; every decided verdict equals the verdict of
50-digit roots or eigenvalues; an undecided verdict occurs only within the stated band
(reference.BAND of the boundary, or reference.DATA_BAND of it in the data). The slow run
takes 5e3 points per model (SLOW_POINTS), the full run 1e5 per model with
FORCESTAB_DIFFERENTIAL_POINTS=100000 (about an hour and a half on two cores)."""
from __future__ import annotations

import json
import math
import os

import pytest
from conftest import ROOT

from derive import models
from derive.pipeline import reference

MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))["models"]
MODELS = sorted(MANIFEST)
POINTS = 50
"""Per function in the default suite (about 2000 function-points in all, each in up to three backends)."""
SLOW_POINTS = 5_000
"""Per model in the slow run (CI), shared among its functions: measured on this machine
(two cores, quiet) the five models at 1e4 points took 661 s in one process, cooperating
(50-digit eigenvalues of 6x6 and 8x8 matrices) and two_dof_sampled most of it; at 5e3,
split over the two CI processes, it keeps .ci/run within its 20 minutes."""
POINTS_ENV = "FORCESTAB_DIFFERENTIAL_POINTS"
"""Set to a number of points per model to run the slow run with it instead (the full run: 100000)."""
OUTSIDE_RATE = 5e-4
"""Undecided outside the band tolerated at this rate, rounded to a count (never at 50
points; 8 at the full run's 16667 points per function, 1 at the slow run's 833 to 1667): the error bounds
of a verdict are conservative, not exact (two_dof_sampled.map_stable at 1 and the schur
method at 3 of 16667 points: tau ~ 1e-4 s, m/M ~ 1e-5, rho - 1 ~ 2e-3, the Schur-Cohn
recursion amplifying the coefficients' error 1e6-fold). Wrong verdicts: none, at any rate."""


def _cases():
    """(model, what, name) from the manifest: functions, searches, polynomial and matrix
    methods. The exact crossing searches (kind ``crossing``) have no 50-digit reference
    here: tests/test_exact_gains.py checks them against the exact engine's bisection and
    DDE simulations."""
    cases = []
    for model in MODELS:
        entry = MANIFEST[model]
        cases += [(model, fn["kind"], name) for name, fn in entry["functions"].items() if fn["kind"] != "crossing"]
        cases += [(model, "method", name) for name, m in entry["stability"].items()
                  if m["kind"] in ("hurwitz", "schur", "eigenvalues", "map")]
    return sorted(cases, key=lambda c: (c[0], c[1] != "function", c[1], list(MANIFEST[c[0]]["functions"]).index(c[2])
                                        if c[1] != "method" else 0))


CASES = _cases()


def _run(model: str, what: str, name: str, points: int, seed: int) -> list[reference.Figures]:
    derivation = models.derivation(model)
    if what == "function":
        return reference.run_function(derivation, derivation.function(name), points, seed)
    if what == "method":
        method = next(m for m in derivation.stability if m.name == name)
        return [reference.run_method(derivation, method, points, seed)]
    search = next(s for s in derivation.searches if s.name == name)
    return reference.run_search(derivation, search, points, seed)


def _check(model: str, what: str, name: str, figures: list[reference.Figures]) -> None:
    derivation = models.derivation(model)
    for fig in figures:
        assert fig.points > 0, (model, name, fig.backend)
        assert fig.wrong == 0, f"{model}.{name} ({fig.backend}): {fig.wrong} wrong verdicts: {fig.failures}"
        assert fig.outside_band <= round(fig.points * OUTSIDE_RATE), \
            f"{model}.{name} ({fig.backend}): undecided outside the band: {fig.failures}"
        if what == "function" and not derivation.function(name).verdict:
            rtol = derivation.function(name).accuracy.rtol
            assert fig.worst <= rtol, f"{model}.{name} ({fig.backend}): error {fig.worst:.3g} > {rtol:g}: {fig.failures}"


@pytest.mark.build
@pytest.mark.parametrize("model, what, name", CASES, ids=[f"{m}-{w}-{n}" for m, w, n in CASES])
def test_against_50_digit_references(model, what, name):
    seed = CASES.index((model, what, name))
    _check(model, what, name, _run(model, what, name, POINTS, seed))


def _slow_points() -> int:
    return int(os.environ.get(POINTS_ENV) or SLOW_POINTS)


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_against_50_digit_references_per_model(model):
    cases = [c for c in CASES if c[0] == model]
    per_case = math.ceil(_slow_points() / len(cases))
    for i, (m, what, name) in enumerate(cases):
        _check(m, what, name, _run(m, what, name, per_case, 10_000 + i))


def test_the_reference_margin_keeps_its_digits():
    """A multiplier 5.1e-17 inside the unit circle (two_dof_sampled map at tau = 0.00538,
    P = 0.00395, m = 0.529, M = 18822, k = 2.61e8, ks = 2285, proven stable in balls) had the
    reference margin rho - 1 = 0 at mpmath's default 15 digits, and the certified "stable"
    counted as wrong; at the reference's 50 digits it is -5.1e-17."""
    import mpmath
    with mpmath.workdps(reference.DIGITS):
        inside = [(1 - mpmath.mpf("5.1e-17")) * mpmath.expj("0.18"), mpmath.mpc("1e-6", 0)]
        right = [mpmath.mpc(-mpmath.mpf("3e-20"), 2)]
    assert reference.margin("map", inside) == pytest.approx(-5.1e-17, rel=1e-9, abs=0)
    assert reference.margin("hurwitz", right) < 0
