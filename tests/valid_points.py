"""Valid points and sampling ranges of every generated model, in one place, for the
generic tests of the generated C and Python (test_c_embedded.py, test_python_module.py).

A parameter takes its manifest default where it has one, otherwise its value in
``VALUES``; every value lies inside the parameter's documented domain and satisfies
every requirement (constraint) of the functions using it. ``RANGES`` gives the
seeded random points compared between the backends, ``VIOLATIONS`` the points that
break each requirement."""
from __future__ import annotations

import json
import math

import numpy as np

from conftest import ROOT
from derive import runtime
from derive.domains import DOMAINS

MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))
MODELS = sorted(MANIFEST["models"])
FUNCTIONS = [(model, name) for model in MODELS for name in MANIFEST["models"][model]["functions"]]

VALUES = {
    # dimensionless defaults (f = 2 is above the delay-independent bound min f(omega), so a delay margin exists)
    # and the paper's table values (m1 .. kF)
    "drill": dict(alpha=0.5, beta=0.1, mu=0.3, f=2.0, tau=0.2, omega=1.3,
                  m1=1.0, M2=0.5, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, JG=1.14e-6, r=0.057, j=350.0,
                  k=5000.0, b=0.0, T=0.02, kF=0.8),
    # omega = 100 rad/s stays below the asymptote sqrt(k/m) = 316 rad/s of (20); n is an integer
    "two_dof_delay": dict(tau=0.01, P=0.5, n=2.0, omega=100.0),
    "two_dof_sampled": dict(tau=0.01, P=0.5),
    # test point A of the paper (alpha = 0.05, zeta = 1.57), act-and-wait K = 2 >= R + 1 (R defaults to 1)
    "act_and_wait": dict(alpha=0.05, zeta=1.57, P=3.0, K=2.0, mb=29.57, k=7144.0, b=1447.0, dt=0.01),
}

# name: (low, high) uniform, or a list of values to choose from; a parameter not
# listed takes its valid value times U(0.5, 2) (integer parameters keep their value).
RANGES = {
    "drill": dict(alpha=(0.05, 3.0), beta=(0.0, 1.0), mu=(0.05, 3.0), f=(0.0, 20.0), tau=(0.01, 3.0),
                  omega=(0.01, 30.0), b=(0.0, 5.0), T=(0.001, 0.1)),
    "two_dof_delay": dict(P=(-1.0, 3.0), n=[float(n) for n in range(20)]),
    "two_dof_sampled": dict(P=(-1.0, 3.0)),
    # the charts' alpha and P, damping up to the experiment's 1.57 and a little beyond
    "act_and_wait": dict(alpha=(0.005, 0.25), zeta=(0.05, 2.0), P=(-5.0, 45.0), K=[1.0, 2.0, 3.0, 4.0],
                         R=[1.0, 2.0, 3.0]),
}


# requirement text: overrides of the valid point that break it
VIOLATIONS = {
    "drill": {"Mp > Mn (d2 > 0)": [dict(Mp=0.0049, Mn=0.0147), dict(Mp=0.0049, Mn=0.0049)]},
    "two_dof_delay": {"omega != sqrt(k/m) (asymptote of (20))": [dict(omega=100.0, k=50000.0)],
                      "n integer": [dict(n=1.5)]},
    "act_and_wait": {"K >= R + 1": [dict(K=2.0, R=2.0), dict(K=1.0, R=1.0)],
                     "K = 1 with R = 1 (continuous controller) or K >= R + 1 (act-and-wait)":
                         [dict(K=2.0, R=2.0), dict(K=1.0, R=2.0), dict(K=3.0, R=3.0)]},
}


def spec(model: str, name: str) -> dict:
    return MANIFEST["models"][model]["functions"][name]


def valid(model: str) -> dict[str, float]:
    """A valid value of every parameter of ``model``."""
    parameters = MANIFEST["models"][model]["parameters"]
    point = {p: float(d["default"]) for p, d in parameters.items() if d.get("default") is not None}
    point.update(VALUES.get(model, {}))
    missing = sorted(set(parameters) - set(point))
    assert not missing, f"tests/valid_points.py: no valid value for {model}: {missing}"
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
        assert overrides, f"tests/valid_points.py: no violation of {c['text']!r} ({model}.{name})"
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
    raise AssertionError(f"{model}.{name}: RANGES in tests/valid_points.py rarely meet the requirements")


def size(output: dict) -> int:
    return math.prod(output["shape"]) if output["shape"] else 1
