"""The searches' variants with a caller-owned workspace (``<name>_ws``, templates/c/search.j2):
on the host in double and float they return the same status and the same bytes as the search
on its own stack at the valid point and at seeded random points, whatever the workspace held
before, and FORCESTAB_ENULL (NaN outputs) for a NULL workspace.
"""
from __future__ import annotations

import ctypes
import math
import re
from pathlib import Path

import pytest
import valid_points as vp
from firmware import host_flags

from derive.runtime import c_function
from derive.statuses import Status

ROOT = Path(__file__).resolve().parent.parent
C_DIR = ROOT / "generated" / "c"
REALS = {"double": ctypes.c_double, "float": ctypes.c_float}
WORK_BYTES = 1 << 16  # more than any prepared struct
SEARCHES = sorted((header.stem, name) for header in C_DIR.glob("*.h")
                  for name in re.findall(rf"^int forcestab_{header.stem}_(\w+)_ws\(", header.read_text(), re.M))


def test_there_are_searches_with_a_workspace():
    assert ("cooperating", "max_stable_s") in SEARCHES and ("act_and_wait", "max_stable_P") in SEARCHES


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("model, name", [pytest.param(*case, marks=pytest.mark.slow) if case[0] == "cooperating" else case
                                         for case in SEARCHES])  # cooperating's 8x8 searches: slow tier
def test_workspace_variant_equals_the_search(compiled_c, model, name, real):
    library = ctypes.CDLL(str(compiled_c.library("gcc", host_flags(real), C_DIR / f"{model}.c")))
    kind = REALS[real]
    plain, ws = (c_function(library, f"forcestab_{model}_{name}{suffix}", real) for suffix in ("", "_ws"))
    inputs, outputs = len(vp.spec(model, name)["inputs"]), len(vp.spec(model, name)["outputs"])
    plain.argtypes = [kind] * inputs + [ctypes.POINTER(kind)] * outputs
    ws.argtypes = [kind] * inputs + [ctypes.c_void_p] + [ctypes.POINTER(kind)] * outputs
    work = ctypes.create_string_buffer(b"\x5a" * WORK_BYTES)
    points = [vp.valid(model), *vp.random_points(model, name, 20, 7)]
    for point in points:
        args = vp.inputs(model, name, point)
        a, b = tuple(kind() for _ in range(outputs)), tuple(kind() for _ in range(outputs))
        expected = plain(*args, *(ctypes.byref(o) for o in a))
        got = ws(*args, ctypes.addressof(work), *(ctypes.byref(o) for o in b))
        assert got == expected
        assert [bytes(o) for o in b] == [bytes(o) for o in a]
    b = tuple(kind() for _ in range(outputs))
    assert ws(*vp.inputs(model, name, points[0]), None, *(ctypes.byref(o) for o in b)) == Status.ENULL
    assert all(math.isnan(o.value) for o in b)
