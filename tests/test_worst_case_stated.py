"""Every exact crossing function states its worst case (issue 20, "a worst case stated and
bounded"): its doc comment in the generated header gives the most instructions measured on
Cortex-M4F and M7 in double and float (benchmarks/worst_case.py) and the share of its sampled
domain where its budget ran out, from derive/codegen/measured/firmware.json; every real-time
form (``<name>_track``) states its cost per call. Reads generated/ only."""
from __future__ import annotations

import json
import re

import pytest
from conftest import ROOT

MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))

RECORD = json.loads((ROOT / "derive" / "codegen" / "measured" / "firmware.json").read_text(encoding="utf-8"))
EXACT = [(model, name) for model, m in sorted(MANIFEST["models"].items())
         for name, spec in m["functions"].items() if spec["kind"] == "crossing"]
COUNT = r"[0-9.]+(?: [kMG])?"


def _comment(model: str, symbol: str) -> str:
    """The doc comment right before the declaration of ``symbol`` in the model's header."""
    header = (ROOT / "generated" / "c" / f"{model}.h").read_text(encoding="utf-8")
    at = re.search(rf"^int {re.escape(symbol)}\(", header, re.MULTILINE)
    assert at, f"{symbol} is not declared in {model}.h"
    start = header.rindex("/**", 0, at.start())
    return " ".join(line.strip(" *") for line in header[start:at.start()].splitlines())


def test_every_exact_function_is_measured():
    assert EXACT, "no exact crossing function in generated/"
    measured = RECORD["worst_case"]["models"]
    for model, name in EXACT:
        row = measured[model][name]
        for target in ("m4f", "m7"):
            for real in ("double", "float"):
                assert row["instructions"][target][real] > 0, (model, name, target, real)
        assert 0 <= row["budget_refused"] <= row["refused"] <= row["points"]


@pytest.mark.parametrize(("model", "name"), EXACT)
def test_the_header_states_the_worst_case(model, name):
    text = _comment(model, MANIFEST["models"][model]["functions"][name]["backends"]["c"])
    stated = re.search(rf"Worst case \(QEMU .*?: ({COUNT}) instructions on Cortex-M4F in double, ({COUNT}) in float "
                       rf".*?\), ({COUNT}) and ({COUNT}) on Cortex-M7", text)
    assert stated, f"{model}.{name}: no worst case in its doc comment"
    assert "The budget ran out at" in text or "The budget never ran out at" in text


@pytest.mark.parametrize(("model", "name"), EXACT)
def test_the_real_time_form_states_its_cost(model, name):
    symbol = MANIFEST["models"][model]["functions"][name]["backends"]["c"]
    header = (ROOT / "generated" / "c" / f"{model}.h").read_text(encoding="utf-8")
    if f"int {symbol}_track(" not in header:
        pytest.skip(f"{name} has no real-time form")
    text = _comment(model, f"{symbol}_track")
    assert re.search(rf"track {COUNT} instructions on Cortex-M4F in float \({COUNT} in double\)", text), text
    assert re.search(r"at most [0-9.]+ % of a 1 kHz period of a 168 MHz M4F in float", text), text


def test_the_worst_case_tables_of_the_pages_are_current():
    from derive.codegen.backends.c import firmware
    worst, track = firmware.worst_table(RECORD), firmware.track_table(RECORD)
    assert worst in (ROOT / "docs" / "embedding.md").read_text(encoding="utf-8"), (
        "docs/embedding.md: paste derive.codegen.backends.c.firmware.worst_table(read_measured()) "
        "after python benchmarks/worst_case.py")
    page = (ROOT / "docs" / "worst-case.md").read_text(encoding="utf-8")
    assert worst in page and track in page, "docs/worst-case.md: paste worst_table and track_table of the record"
