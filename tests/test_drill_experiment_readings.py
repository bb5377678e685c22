"""The report's finding on the experiment of section 4 (issue 24): no reading of the
experiment's gain (kF = 0.8 in V/N or its reciprocal, the printed unit N/V; d1 from (8)
or the printed 3.38 N/V) makes the model decay at 10 and 20 ms and grow at 50 ms. The
report's exact verdicts are checked here by another path than the study's (the run
time's exact engine on the generated functions, through the API)."""
from __future__ import annotations

import re
from pathlib import Path

from derive import api

ROOT = Path(__file__).resolve().parents[1]
DRIVE = {"m1": 1.0, "JG": 1.14e-6, "r": 0.057, "j": 350.0, "Mp": 0.0147, "Mn": 0.0049, "phi_n": 628.0, "Un": 27.0,
         "M2": 0.5, "k": 5e3, "b": 0.0}
OBSERVED = {10: "decays", 20: "decays", 50: "grows"}


def _rows() -> list[list[str]]:
    text = (ROOT / "generated" / "report" / "drill.md").read_text()
    start = text.index("**Which reading of the experiment's gain reproduces section 4")
    table = text[start:].split("\n\n")[1]
    return [[c.strip() for c in line.strip("|").split("|")] for line in table.splitlines()[2:]]


def test_every_reading_is_in_the_report_and_none_reproduces_the_observations():
    rows = _rows()
    assert len(rows) == 4
    for row in rows:
        exact = dict(zip(OBSERVED, row[3::2]))
        assert exact != OBSERVED
    assert "None does." in (ROOT / "generated" / "report" / "drill.md").read_text()


def test_the_reports_exact_verdicts_are_the_exact_engines():
    for row in _rows():
        f = float(row[2])
        for t_ms, verdict in zip(OBSERVED, row[3::2]):
            groups = api.evaluate("drill", "dimensionless", **DRIVE, T=t_ms * 1e-3, kF=0.0)
            found = api.stability("drill", method="exact", alpha=groups["alpha"], beta=0.0, mu=groups["mu"], f=f,
                                  tau=groups["tau"])
            assert found.stable is not None
            assert verdict == ("decays" if found.stable else "grows"), (row, t_ms)
        assert re.fullmatch(r"[0-9.]+", row[2])
