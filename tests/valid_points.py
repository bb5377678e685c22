"""Valid points and sampling ranges of every generated model, for the generic tests of
the generated C and Python (test_c_embedded.py, test_python_module.py): a thin accessor
of the ``TEST_POINTS`` (:class:`derive.symbolic.declarations.TestPoints`) each model file declares.

A parameter takes its manifest default where it has one, otherwise its value in the
model's ``TEST_POINTS.values``; every value lies inside the parameter's documented
domain and satisfies every requirement (constraint) of the functions using it.
``ranges`` gives the seeded random points compared between the backends,
``violations`` the points that break each requirement."""
from __future__ import annotations

import json
import math

import numpy as np
from conftest import ROOT

from derive import models, runtime
from derive.domains import DOMAINS

MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))
MODELS = sorted(MANIFEST["models"])
FUNCTIONS = [(model, name) for model in MODELS for name in MANIFEST["models"][model]["functions"]]


def _points(model: str):
    """The model file's declared test points (empty if it declares none)."""
    from derive.symbolic.declarations import TestPoints
    return getattr(models.load(model), "TEST_POINTS", TestPoints())


VALUES = {model: dict(_points(model).values) for model in MODELS}
RANGES = {model: dict(_points(model).ranges) for model in MODELS}
VIOLATIONS = {model: dict(_points(model).violations) for model in MODELS}


def spec(model: str, name: str) -> dict:
    return MANIFEST["models"][model]["functions"][name]


def valid(model: str) -> dict[str, float]:
    """A valid value of every parameter of ``model``."""
    parameters = MANIFEST["models"][model]["parameters"]
    point = {p: float(d["default"]) for p, d in parameters.items() if d.get("default") is not None}
    point.update(VALUES.get(model, {}))
    missing = sorted(set(parameters) - set(point))
    assert not missing, f"{model}: TEST_POINTS.values of its model file gives no valid value: {missing}"
    return point


def inputs(model: str, name: str, point: dict[str, float] | None = None) -> list[float]:
    """The input values of one function, in order, from ``point`` (default: the valid point)."""
    point = valid(model) if point is None else point
    return [point[i["name"]] for i in spec(model, name)["inputs"]]


def arguments(model: str, name: str) -> dict[str, float]:
    """The valid point restricted to the inputs of one function."""
    return dict(zip([i["name"] for i in spec(model, name)["inputs"]], inputs(model, name)))


def first_failing(model: str, name: str, point: dict[str, float]) -> dict | None:
    """The first requirement of the function that ``point`` breaks, or None."""
    for c in spec(model, name)["constraints"]:
        if not runtime.holds(c["python"], point):
            return c
    return None


def violations(model: str, name: str) -> list[tuple[dict, dict[str, float]]]:
    """(requirement, point) for every listed way to break each requirement of the function."""
    found = []
    for c in spec(model, name)["constraints"]:
        overrides = VIOLATIONS.get(model, {}).get(c["text"])
        assert overrides, f"{model}: TEST_POINTS.violations of its model file has no violation of {c['text']!r} ({name})"
        for override in overrides:
            point = {**valid(model), **override}
            assert not runtime.holds(c["python"], point), (c["text"], override)
            found.append((first_failing(model, name, point), point))
    return found


def random_points(model: str, name: str, n: int, seed: int) -> list[dict[str, float]]:
    """``n`` seeded random points inside the domains and requirements of the function."""
    rng = np.random.default_rng(seed)
    base, ranges = valid(model), RANGES.get(model, {})
    domains = {i["name"]: i["domain"] for i in spec(model, name)["inputs"]}
    points = []
    for _ in range(50 * n):
        point = {}
        for inp, domain in domains.items():
            rule = ranges.get(inp)
            if isinstance(rule, list):
                point[inp] = float(rule[rng.integers(len(rule))])
            elif rule is not None:
                point[inp] = float(rng.uniform(*rule))
            elif domain == "positive_integer" or base[inp] == 0:
                point[inp] = base[inp]
            else:
                point[inp] = base[inp] * float(rng.uniform(0.5, 2.0))
        inside = all(DOMAINS[domains[n]].holds(x) for n, x in point.items())
        if inside and first_failing(model, name, point) is None:
            points.append(point)
            if len(points) == n:
                return points
    raise AssertionError(f"{model}.{name}: TEST_POINTS.ranges of its model file rarely meet the requirements")


def size(output: dict) -> int:
    return math.prod(output["shape"]) if output["shape"] else 1
