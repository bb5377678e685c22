"""The branch-free batch entry points of the closed forms (templates/c/many.j2, ``vector_definition``): every
function the generated C renders that way, in every model, returns at seeded points, valid and bad (each input
NaN, infinite, negative, huge), bit for bit the statuses and outputs of the scalar call, in the run time's
library (compiled with :data:`derive.runtime.C_FLAGS`, where those loops vectorize); and (build tier) at
``-march=native`` gcc reports the loop of drill ``fstar_many`` vectorized and the results stay the same.
"""
from __future__ import annotations

import ctypes
import re
import shutil
import subprocess

import numpy as np
import pytest
import valid_points as vp
from test_c_many import _many, _points, _scalar

from derive import api, runtime

ROOT = vp.ROOT
MODELS = ["act_and_wait", "cooperating", "drill", "two_dof_delay", "two_dof_sampled"]
MARK = re.compile(r"/\* (\w+) at many points: the statuses, then the closed form without a branch")


def _vector_functions(model: str) -> list[str]:
    """The functions of ``model`` whose ``_many`` the generated C renders branch-free."""
    text = (ROOT / "generated" / "c" / f"{model}.c").read_text(encoding="utf-8")
    symbols = set(MARK.findall(text))
    return [name for name, f in api.describe(model).functions.items() if f.backends.get("c") in symbols]


CASES = [(m, n) for m in MODELS for n in _vector_functions(m)]


def test_closed_forms_are_rendered_branch_free():
    names = {m: {n for mm, n in CASES if mm == m} for m in MODELS}
    assert {"fstar", "charpoly"} <= names["drill"]
    assert {"stable", "charpoly"} <= names["cooperating"]
    assert "state_matrix" not in names["drill"], "a matrix output keeps the loop of scalar calls"
    assert "map_matrix" not in names["two_dof_sampled"], "libm calls (exp, cos) keep the loop of scalar calls"


@pytest.mark.parametrize("model, name", CASES, ids=[f"{m}-{n}" for m, n in CASES])
def test_branch_free_many_is_the_scalar_call_bit_for_bit(model, name):
    library = ctypes.CDLL(str(runtime.compile_c(model)))
    spec = vp.spec(model, name)
    points = _points(model, name)
    first, statuses, outputs = _many(library, spec, points)
    expected = [_scalar(library, spec, p) for p in points]
    assert statuses.tolist() == [s for s, _ in expected]
    assert first == next((s for s, _ in expected if s != 0), 0)
    for k, (_, buffers) in enumerate(expected):
        for out, buf in zip(outputs, buffers):
            assert out[k].tobytes() == buf.tobytes(), (k, points[k])


@pytest.mark.build
def test_fstar_many_vectorizes_at_march_native(tmp_path):
    gcc = shutil.which("gcc")
    assert gcc, "gcc is required"
    source = ROOT / "generated" / "c" / "drill.c"
    library = tmp_path / "libdrill_native.so"
    done = subprocess.run([gcc, *runtime.C_FLAGS, "-march=native", "-fopt-info-vec-optimized", "-shared", "-fPIC",
                           str(source), "-o", str(library), "-lm"], capture_output=True, text=True, check=True)
    lines = source.read_text(encoding="utf-8").split("\n")
    start = next(k for k, line in enumerate(lines, 1) if line.startswith("int forcestab_drill_fstar_many("))
    end = next(k for k, line in enumerate(lines, 1) if k > start and line == "}")
    vectorized = [int(n) for n in re.findall(r"drill\.c:(\d+):\d+: optimized: loop vectorized", done.stderr)]
    assert any(start < n < end for n in vectorized), done.stderr[-2000:]
    image = ctypes.CDLL(str(library))
    spec = vp.spec("drill", "fstar")
    points = _points("drill", "fstar") + [[p[n] for n in ("alpha", "beta", "mu", "tau")]
                                          for p in vp.random_points("drill", "fstar", 200, seed=7)]
    first, statuses, outputs = _many(image, spec, points)
    expected = [_scalar(image, spec, p) for p in points]
    assert statuses.tolist() == [s for s, _ in expected]
    assert np.concatenate(outputs).tobytes() == np.concatenate([b for _, (b,) in expected]).tobytes()
