"""The tuning goals of :mod:`derive.tune_goals` against brute force: two gains against a
scan of numpy's eigenvalues of the generated act-and-wait monodromy matrix; the largest
gain with a delay margin against the exact engine's verdicts on a grid of delays on
either side of it; the best worst case over a tolerance box against a scan of the
generated map's eigenvalues at every box point; the command line."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import run_cli

from derive import api, tune_goals

AAW = dict(alpha=0.05, zeta=0.02, R=1)


def _per_sample(P: float, K: int) -> float:
    out = api.evaluate("act_and_wait", "monodromy", P=P, K=K, **AAW)
    phi = np.array([[out[f"Phi[{i},{j}]"] for j in range(3)] for i in range(3)])
    return float(np.abs(np.linalg.eigvals(phi)).max()) ** (1.0 / K)


def test_two_gains_against_a_numpy_scan_of_the_monodromy():
    found = api.tune_pair("act_and_wait", ("P", -1.0, 1.0), ("K", 1, 4), points=9, **AAW)
    assert found.measure_name == "spectral_radius_per_sample"
    coarse = {K: min(_per_sample(P, K) for P in np.linspace(-1.0, 1.0, 41)) for K in range(1, 5)}
    assert found.gains["K"] == min(coarse, key=coarse.get)
    K = int(found.gains["K"])
    scan = np.linspace(found.gains["P"] - 0.05, min(found.gains["P"] + 0.05, 1.0), 101)
    radii = np.array([_per_sample(P, K) for P in scan])
    assert found.measure <= min(radii.min(), min(coarse.values())) + 1e-12
    assert abs(found.gains["P"] - scan[int(np.argmin(radii))]) <= 2 * (scan[1] - scan[0])
    assert found.measure == pytest.approx(_per_sample(found.gains["P"], K), abs=1e-12)


@pytest.mark.slow
def test_largest_gain_with_a_delay_margin_against_verdicts_on_a_delay_grid():
    point = dict(alpha=0.5, beta=0.0, mu=0.3)
    found = api.largest_gain("drill", "f", 0.05, 3.0, margin=0.3, points=11, **point)
    f = found.gains["f"]
    delays = np.linspace(0.3 / 40, 0.3, 40)
    assert all(api.stability("drill", f=f * (1 - 1e-4), tau=t, **point).stable for t in delays)
    assert api.stability("drill", f=f * (1 + 1e-4), tau=0.3, **point).stable is False


def _radius(P: float, tau: float) -> float:
    out = api.evaluate("two_dof_sampled", "map_matrix", P=P, tau=tau)
    a = np.array([[out[f"A[{i},{j}]"] for j in range(6)] for i in range(6)])
    return float(np.abs(np.linalg.eigvals(a)).max())


def test_best_worst_case_against_a_numpy_scan_of_the_box():
    box = {"tau": (0.008, 0.012)}
    found = api.tune_robust("two_dof_sampled", "P", 0.0, 1.4, tolerances=box, points=15)
    taus = [p["tau"] for p in tune_goals.box_points(box)]
    assert sorted(taus) == [0.008, 0.01, 0.012]
    scan = np.linspace(0.28, 0.34, 61)
    worst = np.array([max(_radius(P, t) for t in taus) for P in scan])
    assert found.measure <= worst.min() + 1e-12
    assert abs(found.gains["P"] - scan[int(np.argmin(worst))]) <= 2 * (scan[1] - scan[0])
    stable = sum(_radius(found.gains["P"], t) < 1 for t in taus)
    assert found.details["verdicts_at_best"] == {"stable": stable, "unstable": 3 - stable, "undecided": 0}


def test_halton_points_lie_inside_the_box_and_are_deterministic():
    box = {"a": (1.0, 2.0), "b": (-1.0, 0.0)}
    points = tune_goals.box_points(box, samples=5)
    assert len(points) == 4 + 1 + 5 and points == tune_goals.box_points(box, samples=5)
    assert points[5] == {"a": 1.5, "b": -1.0 + 1 / 3}  # the first Halton point (1/2, 1/3)
    assert all(1 <= p["a"] <= 2 and -1 <= p["b"] <= 0 for p in points)


def test_the_command_line_goals_and_bad_input():
    done = run_cli("tune", "act_and_wait", "P", "--range=-1:1", "--second", "K=1:3", "--points", "5",
                   "alpha=0.05", "zeta=0.02", "R=1", "--json")
    assert done.returncode == 0, done.stderr
    assert '"K": 1.0' in done.stdout
    for args, words in ((["--second", "P=0:1"], "differ"), (["--second", "K"], "NAME=LO:HI"),
                        (["--tolerance", "tau=1:0"], "lo < hi"), (["--tolerance", "tau=a:b"], "two numbers"),
                        (["--delay-margin", "0.1"], "no single delay")):
        done = run_cli("tune", "two_dof_sampled", "P", "--range", "0:1", "tau=0.01", *args)
        assert done.returncode == 2 and words in done.stderr, done.stderr
        assert len(done.stderr.strip().splitlines()) == 1
