"""``forcestab bench`` (issue 23): benchmarks/points.json has an entry for every built-in model (so that
``forcestab bench cooperating`` runs), and the report's summary table names each ratio the issue asks for,
computed from the measurements it is given (no timing here)."""
from __future__ import annotations

from derive import api, bench


def test_every_model_has_benchmark_points():
    settings = bench._settings()
    assert set(api.models()) <= set(settings)
    cooperating = settings["cooperating"]
    function = api.describe("cooperating").functions[api.describe("cooperating").stability["lag"].function]
    assert len(bench._points("cooperating", function, cooperating, 20)) == 20
    assert cooperating["delay_points"]


def test_summary_names_the_ratios():
    started = {"cpu_s": {"import numpy": 0.2, "eval": 0.3, "stability": 0.5}, "ratio": {"eval": 1.5, "stability": 2.5},
               "target": bench.STARTUP_TARGETS, "repeat": 3}
    results = {"drill": {"methods": {"lag": {"chart C verdict": 3000.0, "chart decider": 100.0}},
                         "delay": {"exact": [{"ours": 0.01, "DDE-BIFTOOL": {"seconds": 0.04}},
                                             {"ours": 0.03, "DDE-BIFTOOL": {"seconds": 0.04}}]}}}
    extra = {"vector": {"run-time flags": (40.0, 25.0)}, "sweep": {"C": 0.05, "Python": 0.15},
             "generate": {"warm": 4.2, "cold": 28.0, "own": 4.5, "own_model": "force_pi_sampled"}}
    text = "\n".join(bench.summary(results, started, extra))
    assert "| `forcestab eval` ÷ `python -c \"import numpy\"` (CPU) | 300 ms ÷ 200 ms | 1.50 | ≤ 2 |" in text
    assert "| `forcestab generate`, derivation cache unchanged | 4.2 CPU s | — | ≤ 5 CPU s |" in text
    assert "| `forcestab generate`, cold, every built-in model (median of 3 runs) | 28.0 CPU s | — | ≤ 30 CPU s |" in text
    assert "| `forcestab generate`, cold, the slowest example model file (force_pi_sampled) | 4.5 CPU s |" in text
    assert "median of 2 points) | — | 0.5 | < 1 |" in text
    assert "| 25.0 ÷ 40.0 ns | 1.60× faster |" in text
    assert "| chart drill lag: C verdict ÷ decider (points/s) | 3e+03 ÷ 100 | 30× |" in text
    assert "| 150 ÷ 50 ms | 3× |" in text
    quick = "\n".join(bench.summary({}, None, {"generate": None}))
    assert "not run" in quick and "| `forcestab generate`, cold, every built-in model (median of 3 runs) | full run only |" in quick


def test_rates_count_undecided_points(monkeypatch):
    """A point where the generated verdict is undecided (the Python raises, the C returns a status) is timed like any
    other: ``forcestab bench`` at its default 2000 points met two such points of two_dof_sampled and stopped."""
    monkeypatch.setattr(bench, "MIN_SECONDS", 0.0)
    undecided = {"tau": 0.00014533237736983405, "P": -0.8322923643388647, "m": 5.0, "M": 100.0, "k": 5e5, "ks": 1e6}
    stable = {**undecided, "P": 0.5}
    rates = bench.method_rates("two_dof_sampled", api.describe("two_dof_sampled").stability["map"], [stable, undecided])
    assert rates["points"] == 2 and rates["generated Python"] > 0 and rates["generated C"] > 0
