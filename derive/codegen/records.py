"""The measured records that generated headers and docstrings quote: the differential
accuracy run (``python benchmarks/accuracy.py``) and the firmware sweep (``python
benchmarks/firmware.py``), JSON files under ``measured/`` beside this module, written
only by those benchmarks."""
from __future__ import annotations

import json
from pathlib import Path

FOLDER = Path(__file__).with_name("measured")
ACCURACY = FOLDER / "accuracy.json"
"""Worst measured error, undecided share and float figures per model and function."""
FIRMWARE = FOLDER / "firmware.json"
"""Sizes, stacks, instruction counts and FP exceptions per target and scalar type."""


def read(path: Path) -> dict:
    """A record, or {} where it has not been measured yet."""
    return json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
