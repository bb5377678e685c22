"""The batch entry points ``<name>_many`` of the generated C: at seeded points, valid and bad,
each point's status and outputs are bit for bit those of the scalar call there (a closed form,
a matrix function, a search and an exact crossing search), the NULL and empty cases follow the
header, the float and double builds share one image, and ``runtime.call_many`` (one call of
``_many``) equals ``runtime.call`` per point and raises as it does.

The libraries are the session's strict host builds (tests/test_c_embedded.py compiles the same
objects), so the default tier compiles nothing more for them but one link.
"""
from __future__ import annotations

import ctypes
import math
import shutil

import numpy as np
import pytest
import valid_points as vp
from firmware import host_flags

from derive import api, runtime
from derive.statuses import Status

ROOT = vp.ROOT
CASES = [("drill", "fstar"), ("two_dof_sampled", "map_matrix"), ("act_and_wait", "max_stable_P"),
         ("drill", "fstar_exact")]
"""A closed form, a matrix function, a search (bracketing and bisection) and an exact crossing search."""
POINTS = 12


def _source(model: str):
    return ROOT / "generated" / "c" / f"{model}.c"


def _gcc() -> str:
    """gcc as tests/test_c_embedded.py names it (so that the session builds are shared)."""
    found = shutil.which("gcc")
    assert found, "gcc is required"
    return found


@pytest.fixture(scope="module")
def library(compiled_c):
    loaded = {}

    def load(model: str) -> ctypes.CDLL:
        if model not in loaded:
            loaded[model] = ctypes.CDLL(str(compiled_c.library(_gcc(), host_flags("double"), _source(model))))
        return loaded[model]
    return load


def _bad_values(domain: str) -> list[float]:
    return [math.nan, math.inf, -1.0 if domain != "real" else math.nan, 1e300]


def _points(model: str, name: str) -> list[list[float]]:
    """Seeded valid points, then each input in turn NaN, infinite, negative, huge at a valid point."""
    spec = vp.spec(model, name)
    names = [i["name"] for i in spec["inputs"]]
    points = [[p[n] for n in names] for p in vp.random_points(model, name, POINTS, seed=23)]
    base = vp.inputs(model, name)
    for k, i in enumerate(spec["inputs"]):
        for bad in _bad_values(i["domain"]):
            points.append([bad if j == k else x for j, x in enumerate(base)])
    return points


def _scalar(library, spec: dict, point: list[float]) -> tuple[int, list[np.ndarray]]:
    fn = getattr(library, spec["backends"]["c"] + "_double")
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double] * len(spec["inputs"]) + [ctypes.c_void_p] * len(spec["outputs"])
    buffers = [np.full(vp.size(o), 12345.0) for o in spec["outputs"]]
    status = fn(*point, *[b.ctypes.data for b in buffers])
    return status, buffers


def _many(library, spec: dict, points: list[list[float]], null: int | None = None) -> tuple[int, np.ndarray, list]:
    """Return value, statuses and outputs of <name>_many (the output number ``null`` passed as NULL)."""
    fn = getattr(library, spec["backends"]["c"] + "_many_double")
    fn.restype = ctypes.c_int
    n = len(points)
    columns = [np.ascontiguousarray(np.array(points, dtype=float).reshape(n, len(spec["inputs"]))[:, k])
               for k in range(len(spec["inputs"]))]
    outputs = [np.full((n, vp.size(o)), 12345.0) for o in spec["outputs"]]
    statuses = np.full(n, 777, dtype=np.intc)
    pointers = [None if k == null else o.ctypes.data for k, o in enumerate(outputs)]
    fn.argtypes = [ctypes.c_size_t] + [ctypes.c_void_p] * (len(columns) + len(outputs) + 1)
    first = fn(n, *[c.ctypes.data for c in columns], *pointers, statuses.ctypes.data)
    return first, statuses, outputs


@pytest.mark.parametrize("model, name", CASES, ids=[f"{m}-{n}" for m, n in CASES])
def test_many_is_the_scalar_call_bit_for_bit(model, name, library):
    spec = vp.spec(model, name)
    points = _points(model, name)
    first, statuses, outputs = _many(library(model), spec, points)
    expected = [_scalar(library(model), spec, p) for p in points]
    assert statuses.tolist() == [s for s, _ in expected]
    assert any(s == 0 for s in statuses) and any(s != 0 for s in statuses)
    assert first == next(s for s, _ in expected if s != 0)
    for k, (_, buffers) in enumerate(expected):
        for out, buf in zip(outputs, buffers):
            assert out[k].tobytes() == buf.tobytes(), (k, points[k])


@pytest.mark.parametrize("model, name", CASES[:2], ids=[f"{m}-{n}" for m, n in CASES[:2]])
def test_many_null_and_empty(model, name, library):
    spec = vp.spec(model, name)
    points = _points(model, name)[:3]
    first, statuses, outputs = _many(library(model), spec, points, null=0)
    assert first == Status.ENULL.value
    assert statuses.tolist() == [Status.ENULL.value] * len(points)
    assert all(np.isnan(o).all() for o in outputs[1:])
    assert _many(library(model), spec, [])[0] == 0


def test_float_and_double_batch_entry_points_share_one_image(compiled_c):
    source = _source("two_dof_sampled")
    objects = [compiled_c.object(_gcc(), host_flags(real), source) for real in ("double", "float")]
    built = compiled_c(_gcc(), ["-shared"], objects, ["-lm"])
    assert built.returncode == 0, built.stderr
    image = ctypes.CDLL(str(built.path))
    for real in ("double", "float"):
        assert getattr(image, f"forcestab_two_dof_sampled_map_matrix_many_{real}")
    header = (ROOT / "generated" / "c" / "two_dof_sampled.h").read_text(encoding="utf-8")
    assert "#define forcestab_two_dof_sampled_map_matrix_many FORCESTAB_LINK_NAME(" in header


@pytest.mark.parametrize("model, name", CASES[:3], ids=[f"{m}-{n}" for m, n in CASES[:3]])
def test_call_many_equals_call(model, name):
    spec = api.describe(model).functions[name]
    points = vp.random_points(model, name, POINTS, seed=5)
    columns = {n: np.array([p[n] for p in points]) for n in spec.input_names}
    many = runtime.call_many(model, spec, "c", columns)
    for k, point in enumerate(points):
        one = runtime.call(model, spec, "c", point, flatten=False)
        for o in spec.outputs:
            assert np.asarray(many[o.name][k]).tobytes() == np.asarray(one[o.name], dtype=float).tobytes()


def test_call_many_raises_as_call_does():
    spec = api.describe("drill").functions["fstar"]
    points = vp.random_points("drill", "fstar", 4, seed=1)
    columns = {n: np.array([p[n] for p in points]) for n in spec.input_names}
    columns["mu"][2] = -1.0
    with pytest.raises(ValueError) as many:
        runtime.call_many("drill", spec, "c", columns)
    with pytest.raises(ValueError) as one:
        runtime.call("drill", spec, "c", {**points[2], "mu": -1.0})
    assert str(many.value) == str(one.value) and "parameter mu" in str(many.value)
