"""The generated C is embedded grade.

* ``generated/c/drill.c`` compiles warning-free as strict C99 under gcc and clang,
  and its header is usable from C++ (``extern "C"`` guards);
* the object file has no data/bss (no globals, no statics) and needs nothing but
  libm (no heap, no I/O);
* every function validates its inputs: status 0 at a valid point, status k (1-based)
  with NaN in every output when input k is NaN/inf/outside its domain, FORCESTAB_ENULL
  for a NULL output pointer, the manifest's ``c_status`` when a requirement fails;
* the C backend equals the Python backend to 1e-12 at seeded random valid points.
"""
from __future__ import annotations

import ctypes
import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
C_DIR = GENERATED / "c"
SOURCE = C_DIR / "drill.c"
HEADER = C_DIR / "drill.h"
MODEL = "drill"

MANIFEST = json.loads((GENERATED / "manifest.json").read_text(encoding="utf-8"))
FUNCTIONS = MANIFEST["models"][MODEL]["functions"]
FUNCTION_NAMES = list(FUNCTIONS)
CONSTRAINED = [name for name, spec in FUNCTIONS.items()
               if any("Mp > Mn" in c["text"] for c in spec["constraints"])]

FORCESTAB_OK = 0
FORCESTAB_ENULL = -1
SENTINEL = 12345.0

# Valid points: the dimensionless defaults and the paper's table values.
VALID = dict(alpha=0.5, beta=0.1, mu=0.3, f=1.0, tau=0.2,
             m1=1.0, M2=0.5, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, JG=1.14e-6, r=0.057, j=350.0,
             k=5000.0, b=0.0, T=0.02, kF=0.8, omega=1.3)
DIMENSIONLESS_RANGES = dict(alpha=(0.05, 3.0), beta=(0.0, 1.0), mu=(0.05, 3.0), f=(0.0, 20.0), tau=(0.01, 3.0),
                            omega=(0.01, 30.0))
DIMENSIONAL_RANGES = dict(b=(0.0, 5.0), T=(0.001, 0.1))  # the others: table value times [0.5, 2]
RANDOM_POINTS = 200

# What an embedded build may link against: the C99 math library, nothing else.
LIBM = {
    "sqrt", "cbrt", "pow", "exp", "exp2", "expm1", "log", "log2", "log10", "log1p", "hypot",
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh",
    "fabs", "floor", "ceil", "trunc", "round", "lround", "nearbyint", "rint", "fmod", "remainder",
    "fmin", "fmax", "fma", "copysign", "nan", "frexp", "ldexp", "modf", "scalbn",
    # classification helpers some C libraries use behind isfinite/isnan/isinf
    "__fpclassify", "__finite", "__isfinite", "__isnan", "__isinf", "__signbit",
}
FORBIDDEN_UNDEFINED = {"malloc", "calloc", "realloc", "free", "aligned_alloc", "printf", "fprintf", "sprintf",
                       "snprintf", "puts", "putchar", "fputs", "fwrite", "abort", "exit", "memcpy", "memset",
                       "__errno_location", "__stack_chk_fail"}


def _in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def _tool(name: str, mandatory: bool = False) -> str:
    """Path of a build tool; a missing mandatory tool (or any tool in CI) fails the test."""
    path = shutil.which(name)
    if path is None:
        if mandatory or _in_ci():
            pytest.fail(f"{name} is required but not found on PATH")
        pytest.skip(f"{name} not found on PATH (set CI=true to make this a failure)")
    return path


def _compiler(name: str) -> str:
    return _tool(name, mandatory=(name == "gcc"))


def _run(command: list[str], **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([str(c) for c in command], capture_output=True, text=True, timeout=120, **kwargs)


@pytest.fixture(autouse=True, scope="module")
def _no_bytecode_in_generated():
    """Loading generated/python/drill.py must not leave __pycache__ in generated/."""
    old, sys.dont_write_bytecode = sys.dont_write_bytecode, True
    yield
    sys.dont_write_bytecode = old


def _size(output: dict) -> int:
    return math.prod(output["shape"]) if output["shape"] else 1


# ---------------------------------------------------------------- compilation

@pytest.mark.parametrize("optimization", ["-O0", "-O2"])
@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_compiles_as_strict_c99_without_warnings(compiler, optimization, tmp_path):
    cc = _compiler(compiler)
    done = _run([cc, "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", optimization, "-c", SOURCE,
                 "-o", tmp_path / "drill.o"])
    assert done.returncode == 0, f"{compiler} {optimization}:\n{done.stderr}"
    assert done.stderr.strip() == ""


def test_header_is_usable_from_cplusplus(tmp_path):
    """The header compiles as C++11 and declares C linkage (extern "C" guards)."""
    cxx = _tool("g++")
    program = tmp_path / "use_header.cpp"
    program.write_text(
        '#include "drill.h"\n'
        '#include "drill.h"  /* include guard */\n'
        "int main() {\n"
        "    double fstar = 0.0;\n"
        "    double A[16];\n"
        "    int s = forcestab_drill_fstar(0.5, 0.0, 0.3, 0.1, &fstar);\n"
        "    int t = forcestab_drill_state_matrix(0.5, 0.1, 0.3, 1.0, 0.2, A);\n"
        "    int u = forcestab_drill_fstar(0.5, 0.0, 0.3, 0.1, 0);\n"
        "    return (s == FORCESTAB_OK && t == FORCESTAB_OK && u == FORCESTAB_ENULL && fstar > 0.0) ? 0 : 1;\n"
        "}\n", encoding="utf-8")
    done = _run([cxx, "-x", "c++", "-std=c++11", "-Wall", "-Werror", "-fsyntax-only", "-I", C_DIR, program])
    assert done.returncode == 0, done.stderr

    # Linking the C++ caller against the C object proves the names are not mangled.
    gcc = _compiler("gcc")
    c_object, cxx_object, executable = tmp_path / "drill.o", tmp_path / "use_header.o", tmp_path / "use_header"
    for command in ([gcc, "-std=c99", "-O2", "-c", SOURCE, "-o", c_object],
                    [cxx, "-x", "c++", "-std=c++11", "-Wall", "-Werror", "-I", C_DIR, "-c", program,
                     "-o", cxx_object],
                    [cxx, cxx_object, c_object, "-lm", "-o", executable]):
        done = _run(command)
        assert done.returncode == 0, f"{' '.join(map(str, command))}:\n{done.stderr}"
    done = _run([executable])
    assert done.returncode == 0, "calling the C functions from C++ gave unexpected results"


# ---------------------------------------------------------------- object file

def _nm(obj: Path) -> list[tuple[str, str]]:
    done = _run([_tool("nm", mandatory=True), "-P", obj])
    assert done.returncode == 0, done.stderr
    symbols = []
    for line in done.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2:
            symbols.append((parts[0], parts[1]))
    assert symbols, "nm listed no symbols"
    return symbols


@pytest.mark.parametrize("optimization", ["-O0", "-O2"])
@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_object_has_no_globals_and_needs_only_libm(compiler, optimization, tmp_path):
    cc = _compiler(compiler)
    obj = tmp_path / "drill.o"
    done = _run([cc, "-std=c99", optimization, "-c", SOURCE, "-o", obj])
    assert done.returncode == 0, done.stderr
    symbols = _nm(obj)

    exported = {name for name, kind in symbols if kind == "T"}
    assert exported == {spec["backends"]["c"] for spec in FUNCTIONS.values()}

    # Code (T/t) and undefined references (U) only; read-only constant pools that the
    # compiler itself emits for floating-point literals (.LC*/.LCPI*, local 'r') are code.
    data = [(name, kind) for name, kind in symbols
            if kind not in ("T", "t", "U") and not (kind == "r" and name.startswith(".L"))]
    assert data == [], f"data/bss/common/read-only data symbols (globals or statics): {data}"

    undefined = {name for name, kind in symbols if kind == "U"}
    assert not undefined & FORBIDDEN_UNDEFINED, f"heap/I/O/libc references: {undefined & FORBIDDEN_UNDEFINED}"
    assert undefined <= LIBM, f"references outside libm: {sorted(undefined - LIBM)}"

    size = shutil.which("size")
    if size:
        done = _run([size, "-A", obj])
        assert done.returncode == 0, done.stderr
        sections = {}
        for line in done.stdout.splitlines():
            parts = line.split()
            if len(parts) >= 2 and parts[0].startswith(".") and parts[1].isdigit():
                sections[parts[0]] = int(parts[1])
        writable = {s: n for s, n in sections.items()
                    if n and re.match(r"\.(t?data|t?bss|sdata|sbss)\b", s)}
        assert writable == {}, f"non-empty data/bss sections: {writable}"


def _includes(path: Path) -> list[str]:
    return [" ".join(line.split()).replace("# include", "#include")
            for line in path.read_text(encoding="utf-8").splitlines() if re.match(r"\s*#\s*include\b", line)]


def test_source_includes_only_its_header_and_math():
    assert sorted(_includes(SOURCE)) == sorted(['#include "drill.h"', "#include <math.h>"])
    assert _includes(HEADER) == [], "the header must be self-contained"


def test_header_documents_the_requirement_status():
    header = HEADER.read_text(encoding="utf-8")
    for name in CONSTRAINED:
        spec = FUNCTIONS[name]
        block = header[:header.index(f"int {spec['backends']['c']}(")]
        block = block[block.rindex("/**"):]
        for c in spec["constraints"]:
            assert f"(status {c['c_status']} otherwise)" in block, (name, c)
            assert c["c_status"] > len(spec["inputs"]), "requirement statuses follow the input statuses"


# ---------------------------------------------------------------- calling through ctypes

@pytest.fixture(scope="module", params=["gcc", "clang"])
def library_path(request, tmp_path_factory) -> Path:
    cc = _compiler(request.param)
    folder = tmp_path_factory.mktemp(f"lib-{request.param}")
    shared = folder / "libdrill.so"
    done = _run([cc, "-std=c99", "-O2", "-shared", "-fPIC", SOURCE, "-o", shared, "-lm"])
    assert done.returncode == 0, done.stderr
    return shared


@pytest.fixture(scope="module")
def library(library_path):
    return ctypes.CDLL(str(library_path))


def _c_function(library, spec):
    fn = getattr(library, spec["backends"]["c"])
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double] * len(spec["inputs"]) + [ctypes.POINTER(ctypes.c_double)] * len(spec["outputs"])
    return fn


def _c_call(library, spec, values: list[float], null: int | None = None) -> tuple[int, list[list[float]]]:
    """Status and output buffers (pre-filled with SENTINEL); output ``null`` passed as NULL."""
    buffers = [(ctypes.c_double * _size(o))(*([SENTINEL] * _size(o))) for o in spec["outputs"]]
    args = [None if i == null else b for i, b in enumerate(buffers)]
    status = _c_function(library, spec)(*values, *args)
    return status, [list(b) for b in buffers]


def _valid(spec) -> list[float]:
    return [VALID[i["name"]] for i in spec["inputs"]]


def _invalid_values(domain: str) -> list[float]:
    values = [math.nan, math.inf, -math.inf]
    if domain == "positive":
        values += [0.0, -1.0]
    elif domain == "nonnegative":
        values += [-1e-300]
    return values


@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_valid_point_returns_ok(library, name):
    spec = FUNCTIONS[name]
    status, outputs = _c_call(library, spec, _valid(spec))
    assert status == FORCESTAB_OK
    for o, values in zip(spec["outputs"], outputs):
        assert len(values) == _size(o)
        assert all(v != SENTINEL and not math.isnan(v) for v in values), (o["name"], values)


@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_invalid_input_returns_its_index_and_nan_outputs(library, name):
    spec = FUNCTIONS[name]
    failures = []
    for k, inp in enumerate(spec["inputs"], start=1):
        for bad in _invalid_values(inp["domain"]):
            values = _valid(spec)
            values[k - 1] = bad
            status, outputs = _c_call(library, spec, values)
            if status != k or not all(math.isnan(v) for out in outputs for v in out):
                failures.append((inp["name"], bad, status, outputs))
    assert failures == []


@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_first_invalid_input_wins(library, name):
    spec = FUNCTIONS[name]
    status, outputs = _c_call(library, spec, [math.nan] * len(spec["inputs"]))
    assert status == 1
    assert all(math.isnan(v) for out in outputs for v in out)


_NULL_PROBE = """
import ctypes, json, math, sys
library, symbol, valid, sizes = sys.argv[1], sys.argv[2], json.loads(sys.argv[3]), json.loads(sys.argv[4])
n_in, n_out = len(valid), len(sizes)
fn = getattr(ctypes.CDLL(library), symbol)
fn.restype = ctypes.c_int
fn.argtypes = [ctypes.c_double] * n_in + [ctypes.POINTER(ctypes.c_double)] * n_out
result = []
for inputs in (valid, [math.nan] * n_in):
    for null in range(n_out):
        buffers = [(ctypes.c_double * n)() for n in sizes]
        result.append(fn(*inputs, *[None if i == null else b for i, b in enumerate(buffers)]))
print(json.dumps(result))
"""


@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_null_output_pointer_returns_enull(library_path, name):
    """Each output pointer in turn NULL, at a valid and at an invalid point (run in a
    child process so that a NULL dereference fails this test instead of crashing pytest)."""
    spec = FUNCTIONS[name]
    n_out = len(spec["outputs"])
    done = _run([sys.executable, "-c", _NULL_PROBE, library_path, spec["backends"]["c"], json.dumps(_valid(spec)),
                 json.dumps([_size(o) for o in spec["outputs"]])])
    assert done.returncode == 0, f"child process died (signal {-done.returncode}?):\n{done.stderr}"
    statuses = json.loads(done.stdout)
    assert statuses == [FORCESTAB_ENULL] * (2 * n_out), "NULL outputs are reported first, before invalid inputs"


@pytest.mark.parametrize("name", CONSTRAINED)
def test_requirement_violation_returns_its_status_and_nan_outputs(library, name):
    spec = FUNCTIONS[name]
    (constraint,) = [c for c in spec["constraints"] if "Mp > Mn" in c["text"]]
    names = [i["name"] for i in spec["inputs"]]
    for mp, mn in ((VALID["Mn"], VALID["Mp"]), (VALID["Mn"], VALID["Mn"])):  # Mp < Mn and Mp == Mn
        point = dict(zip(names, _valid(spec)), Mp=mp, Mn=mn)
        status, outputs = _c_call(library, spec, [point[n] for n in names])
        assert status == constraint["c_status"], (mp, mn)
        assert all(math.isnan(v) for out in outputs for v in out)


def test_manifest_lists_requirements_for_the_dimensional_functions():
    assert set(CONSTRAINED) == {"kF_star", "kF_star_asymptotic", "derived_parameters", "dimensionless"}


# ---------------------------------------------------------------- C equals Python

def _random_points(spec, seed: int) -> list[dict[str, float]]:
    rng = np.random.default_rng(seed)
    names = [i["name"] for i in spec["inputs"]]
    points = []
    for _ in range(RANDOM_POINTS):
        point = {}
        for n in names:
            if n in DIMENSIONLESS_RANGES:
                point[n] = float(rng.uniform(*DIMENSIONLESS_RANGES[n]))
            elif n in DIMENSIONAL_RANGES:
                point[n] = float(rng.uniform(*DIMENSIONAL_RANGES[n]))
            else:
                point[n] = VALID[n] * float(rng.uniform(0.5, 2.0))
        while "Mp" in point and not point["Mp"] > point["Mn"]:
            point["Mp"] = VALID["Mp"] * float(rng.uniform(0.5, 2.0))
            point["Mn"] = VALID["Mn"] * float(rng.uniform(0.5, 2.0))
        points.append(point)
    return points


def _same(a: float, b: float) -> bool:
    if math.isinf(a) or math.isinf(b):
        return a == b
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)


@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_c_backend_equals_python_backend(name):
    from derive import api
    spec = FUNCTIONS[name]
    mismatches, finite = [], 0
    for point in _random_points(spec, seed=FUNCTION_NAMES.index(name)):
        py = api.evaluate(MODEL, name, backend="python", **point)
        c = api.evaluate(MODEL, name, backend="c", **point)
        assert py.keys() == c.keys()
        for key in py:
            assert not math.isnan(py[key]), (key, point)
            finite += math.isfinite(py[key])
            if not _same(py[key], c[key]):
                mismatches.append((key, py[key], c[key], point))
    assert mismatches == [], f"{len(mismatches)} mismatches, first: {mismatches[:3]}"
    assert finite > 0, "every output infinite: the comparison proved nothing"


@pytest.mark.parametrize("name", FUNCTION_NAMES)
def test_each_compiler_build_equals_python_backend(library, name):
    """The gcc and the clang build (-O2) agree with the Python backend too."""
    from derive import api
    spec = FUNCTIONS[name]
    names = [i["name"] for i in spec["inputs"]]
    mismatches = []
    for point in _random_points(spec, seed=1000 + FUNCTION_NAMES.index(name)):
        py = api.evaluate(MODEL, name, backend="python", **point)
        status, outputs = _c_call(library, spec, [point[n] for n in names])
        assert status == FORCESTAB_OK, point
        flat = [v for out in outputs for v in out]
        assert len(flat) == len(py)
        for (key, expected), got in zip(py.items(), flat):  # python keys are in output order, row-major
            if not _same(expected, got):
                mismatches.append((key, expected, got, point))
    assert mismatches == [], f"{len(mismatches)} mismatches, first: {mismatches[:3]}"
