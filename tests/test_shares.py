"""The headers state what was measured (issue 26): the double undecided share of a verdict
function, the bracket a search really ends on (not the verdict's data accuracy), and where a
float build decides too little, a sentence saying so that names what decides. The texts are
computed from the measured record (derive/codegen/measured/accuracy.json, written by
benchmarks/accuracy.py); the generated headers must quote the record's numbers."""
import re
from pathlib import Path

from derive.codegen import records, shares

GENERATED = Path(__file__).resolve().parents[1] / "generated"
RECORD = {"command": "python benchmarks/accuracy.py", "models": {"m": [
    {"function": "v", "backend": "python", "points": 200, "worst": 0.0, "undecided": 66, "wrong": 0},
    {"function": "v", "backend": "c", "points": 200, "worst": 0.0, "undecided": 70, "wrong": 0},
    {"function": "v", "backend": "c_float", "points": 200, "worst": 0.0, "undecided": 188, "wrong": 0},
    {"function": "s", "backend": "python", "points": 100, "worst": 3.1e-6, "undecided": 28, "wrong": 0},
    {"function": "s", "backend": "c_float", "points": 100, "worst": 0.9, "undecided": 20, "wrong": 0},
    {"function": "e", "backend": "python", "points": 100, "worst": 3.1e-6, "undecided": 28, "wrong": 0, "edge": 2e-13},
    {"function": "e", "backend": "c", "points": 100, "worst": 3.1e-6, "undecided": 28, "wrong": 0, "edge": 3e-13}]}}


def test_a_verdict_states_its_larger_double_share():
    text = shares.double_text("m", "v", "verdict", RECORD)
    assert "35 % undecided" in text and "200 seeded points" in text and "0 wrong verdicts" in text


def test_a_search_states_its_bracket_not_the_verdicts_accuracy():
    text = shares.double_text("m", "s", "search", RECORD, "P", ("P_max", "P_unstable"))
    assert "at most 3.1e-06 wide relative to max(1, P_unstable)" in text and "28 % undecided" in text


def test_a_search_that_solves_its_edge_states_the_edges_measured_error():
    text = shares.double_text("m", "e", "search", RECORD, "P", ("P_max", "P_unstable", "P_star"))
    assert "P_star is at most 3e-13 relative from the 50-digit edge" in text
    assert "the bracket at most 3.1e-06 wide relative to max(1, P_unstable)" in text and "28 % undecided" in text
    assert "known only to its bracket" not in text


def test_float_that_decides_too_little_says_so_and_names_the_double_build():
    assert "use the double build (35 % undecided there)" in shares.float_too_little("m", "v", RECORD)
    assert shares.float_too_little("m", "s", RECORD) == ""
    assert shares.double_text("m", "unknown", "verdict", RECORD) == ""


def _share(row: dict) -> str:
    return f"{100.0 * row['undecided'] / row['points']:.2g} % undecided" if row["undecided"] else "none undecided"


def test_the_generated_headers_quote_the_record():
    record = records.read(records.ACCURACY)
    rows = {(model, r["function"], r["backend"]): r for model, found in record["models"].items() for r in found}
    header = re.sub(r"\s*\n \* ", " ", (GENERATED / "c" / "two_dof_sampled.h").read_text(encoding="utf-8"))
    python = re.sub(r"\s*\n\s+", " ", (GENERATED / "python" / "two_dof_sampled.py").read_text(encoding="utf-8"))
    double = rows[("two_dof_sampled", "map_stable", "python")]
    for text in (header, python):
        assert f"Measured in double (C and Python, {record['command']}) at {double['points']} seeded points" in text
        assert _share(double) in text
    assert "Float decides too little here: use the double build" in header
    search = rows[("act_and_wait", "max_stable_P", "python")]
    header = re.sub(r"\s*\n \* ", " ", (GENERATED / "c" / "act_and_wait.h").read_text(encoding="utf-8"))
    edge = max(rows[("act_and_wait", "max_stable_P", b)]["edge"] for b in ("python", "c"))
    assert f"P_star is at most {edge:.2g} relative from the 50-digit edge" in header
    assert f"the bracket at most {search['worst']:.2g} wide relative to max(1, P_unstable)" in header
    assert "The verdict stable it probes is accurate to" in header
