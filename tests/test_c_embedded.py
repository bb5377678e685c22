"""The generated C of every model in the manifest is embedded grade.

* ``generated/c/<model>.c`` compiles warning-free as strict C99 under gcc and clang,
  and its header is usable from C++ (``extern "C"`` guards);
* the object file has no data/bss (no globals, no statics) and needs nothing but
  libm (no heap, no I/O);
* every function validates its inputs: status 0 and finite outputs at a valid point, status k (1-based)
  with NaN in every output when input k is NaN/inf/outside its domain, FORCESTAB_ENULL
  for a NULL output pointer, the manifest's ``c_status`` when a requirement fails;
* the C backend equals the Python backend to 1e-12 at the valid point and at seeded
  random points (the TEST_POINTS of each model file, through tests/valid_points.py).
"""
from __future__ import annotations

import ctypes
import functools
import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import valid_points as vp
from firmware import host_flags
from valid_points import FUNCTIONS, MANIFEST, MODELS

from derive import runtime
from derive.statuses import Status

ROOT = Path(__file__).resolve().parent.parent
C_DIR = ROOT / "generated" / "c"
FUNCTION_IDS = [f"{model}-{name}" for model, name in FUNCTIONS]
CONSTRAINED = [(model, name) for model, name in FUNCTIONS if vp.spec(model, name)["constraints"]]

SENTINEL = 12345.0
RANDOM_POINTS = 200
TOLERANCE = 1e-12

# What an embedded build may link against: the C99 math library, nothing else.
LIBM = {
    "sqrt", "cbrt", "pow", "exp", "exp2", "expm1", "log", "log2", "log10", "log1p", "hypot",
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh",
    "fabs", "floor", "ceil", "trunc", "round", "lround", "nearbyint", "rint", "fmod", "remainder",
    "fmin", "fmax", "fma", "copysign", "nan", "frexp", "ldexp", "modf", "scalbn",
    "sincos",  # gcc -O2 merges sin and cos of one argument into glibc's libm sincos
    # classification helpers some C libraries use behind isfinite/isnan/isinf
    "__fpclassify", "__finite", "__isfinite", "__isnan", "__isinf", "__signbit",
}
FORBIDDEN_UNDEFINED = {"malloc", "calloc", "realloc", "free", "aligned_alloc", "printf", "fprintf", "sprintf",
                       "snprintf", "puts", "putchar", "fputs", "fwrite", "abort", "exit", "memcpy", "memset",
                       "__errno_location", "__stack_chk_fail"}


def _source(model: str) -> Path:
    return C_DIR / f"{model}.c"


def _header(model: str) -> Path:
    return C_DIR / f"{model}.h"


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
    return subprocess.run([str(c) for c in command], capture_output=True, text=True, **kwargs)


@pytest.fixture(autouse=True, scope="module")
def _no_bytecode_in_generated():
    """Loading generated/python/<model>.py must not leave __pycache__ in generated/."""
    old, sys.dont_write_bytecode = sys.dont_write_bytecode, True
    yield
    sys.dont_write_bytecode = old


# ---------------------------------------------------------------- compilation

@pytest.mark.parametrize("compiler, real", [("gcc", "double"), ("gcc", "float"), ("clang", "double"),
                                            pytest.param("clang", "float", marks=pytest.mark.build)])
@pytest.mark.parametrize("model", MODELS)
def test_compiles_as_strict_c99_without_warnings(model, compiler, real, compiled_c):
    """The firmware warnings (tests/firmware.py STRICT: -Wdouble-promotion -Wconversion
    -Wfloat-equal -Wshadow ... -Werror), in double and in float (the host flags of the
    firmware harness, whose objects this build shares; clang in float, which no other default
    test builds, in the build tier)."""
    cc = _compiler(compiler)
    done = compiled_c(cc, [*host_flags(real), "-c"], [_source(model)])
    assert done.returncode == 0, f"{compiler} {real}:\n{done.stderr}"
    assert done.stderr.strip() == ""


def _cplusplus_caller(model: str) -> str:
    """A C++ program calling every function of the model at its valid point, and the
    first one with a NULL output pointer; exit status 0 when every status is as expected."""
    lines = [f'#include "{model}.h"', f'#include "{model}.h"  /* include guard */', "int main() {", "    int ok = 1;"]
    for i, (m, name) in enumerate(f for f in FUNCTIONS if f[0] == model):
        spec = vp.spec(m, name)
        args = [repr(v) for v in vp.inputs(m, name)]
        for j, o in enumerate(spec["outputs"]):
            lines.append(f"    double out{i}_{j}[{vp.size(o)}];")
            args.append(f"out{i}_{j}")
        lines.append(f"    ok = ok && {spec['backends']['c']}({', '.join(args)}) == {Status.OK.c_name};")
        if i == 0:
            args[len(spec["inputs"])] = "0"
            lines.append(f"    ok = ok && {spec['backends']['c']}({', '.join(args)}) == {Status.ENULL.c_name};")
    return "\n".join(lines + ["    return ok ? 0 : 1;", "}", ""])


@pytest.mark.build
@pytest.mark.parametrize("model", MODELS)
def test_header_is_usable_from_cplusplus(model, tmp_path, compiled_c):
    """The header compiles as C++11 and declares C linkage (extern "C" guards)."""
    cxx = _tool("g++")
    program = tmp_path / "use_header.cpp"
    program.write_text(_cplusplus_caller(model), encoding="utf-8")
    done = _run([cxx, "-x", "c++", "-std=c++11", "-Wall", "-Werror", "-fsyntax-only", "-I", C_DIR, program])
    assert done.returncode == 0, done.stderr

    # Linking the C++ caller against the C object proves the names are not mangled.
    gcc = _compiler("gcc")
    c_object = compiled_c(gcc, [*host_flags("double"), "-c"], [_source(model)])  # the firmware harness's object
    assert c_object.returncode == 0, c_object.stderr
    c_object, cxx_object, executable = c_object.path, tmp_path / "use_header.o", tmp_path / "use_header"
    for command in ([cxx, "-x", "c++", "-std=c++11", "-Wall", "-Werror", "-I", C_DIR, "-c", program,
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


@pytest.mark.build
@pytest.mark.parametrize("optimization", ["-O0", "-O2"])
@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model", MODELS)
def test_object_has_no_globals_and_needs_only_libm(model, compiler, optimization, compiled_c):
    cc = _compiler(compiler)
    # -O2: the object of the host flags (strict, -O2), which the firmware harness and the C++ caller link too
    flags = ["-std=c99", optimization] if optimization != "-O2" else host_flags("double")
    done = compiled_c(cc, [*flags, "-c"], [_source(model)])
    assert done.returncode == 0, done.stderr
    obj = done.path
    symbols = _nm(obj)

    exported = {name for name, kind in symbols if kind == "T"}
    assert all(name.endswith("_double") for name in exported), "link names carry the scalar type"
    exported = {name.removesuffix("_double") for name in exported}
    functions = MANIFEST["models"][model]["functions"].values()
    public = ({spec["backends"]["c"] for spec in functions}
              | {spec["prepared"][part] for spec in functions if "prepared" in spec for part in ("prepare", "evaluate")})
    assert public <= exported
    # beside them only the batch entry points, the workspace variants of the searches and the
    # real-time form of the crossings
    extra = {name for name in exported - public if not any(name == f + suffix for f in public
                                                             for suffix in ("_many", "_ws", "_prepare", "_track"))}
    assert not extra, f"exported beyond the public functions: {sorted(extra)}"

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


@pytest.mark.parametrize("model", MODELS)
def test_source_includes_only_its_header_and_math(model):
    assert sorted(_includes(_source(model))) == sorted([f'#include "{model}.h"', "#include <math.h>"])
    assert _includes(_header(model)) == ["#include <stddef.h>"], \
        "the header must be self-contained: only the freestanding <stddef.h> (size_t of the batch entry points)"


@pytest.mark.parametrize("model", MODELS)
def test_header_declares_the_status_codes_of_derive_statuses(model):
    header = _header(model).read_text(encoding="utf-8")
    enum = header[header.index("typedef enum forcestab_status {"):header.index("} forcestab_status;")]
    assert re.findall(r"(FORCESTAB_\w+) = (-?\d+),?\s+/\* (.*) \*/", enum) == [
        (s.c_name, str(s.value), s.meaning) for s in Status]


@pytest.mark.parametrize("model, name", CONSTRAINED, ids=[f"{m}-{n}" for m, n in CONSTRAINED])
def test_header_documents_the_requirement_status(model, name):
    spec = vp.spec(model, name)
    header = _header(model).read_text(encoding="utf-8")
    block = header[:header.index(f"int {spec['backends']['c']}(")]
    block = block[block.rindex("/**"):]
    for c in spec["constraints"]:
        assert f"(status {c['c_status']} otherwise)" in block, (name, c)
        assert c["c_status"] > len(spec["inputs"]), "requirement statuses follow the input statuses"


def test_manifest_lists_requirements_for_the_dimensional_functions():
    assert {name for model, name in CONSTRAINED if model == "drill"} == {
        "kF_star", "kF_star_asymptotic", "derived_parameters", "dimensionless", "kF_star_exact", "T_margin_exact"}


# ---------------------------------------------------------------- calling through ctypes

@pytest.fixture(scope="module")
def build(compiled_c):
    """build(model, compiler) -> path of the shared library, built once per session."""
    def shared(model: str, compiler: str) -> Path:
        return compiled_c.library(_compiler(compiler), host_flags("double"), _source(model))
    return shared


@pytest.fixture(scope="module")
def load(build):
    """load(model, compiler) -> the shared library loaded through ctypes."""
    loaded = {}

    def library(model: str, compiler: str) -> ctypes.CDLL:
        if (model, compiler) not in loaded:
            loaded[model, compiler] = ctypes.CDLL(str(build(model, compiler)))
        return loaded[model, compiler]
    return library


def _c_function(library, spec):
    fn = getattr(library, spec["backends"]["c"] + "_double")
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double] * len(spec["inputs"]) + [ctypes.POINTER(ctypes.c_double)] * len(spec["outputs"])
    return fn


def _c_call(library, spec, values: list[float]) -> tuple[int, list[list[float]]]:
    """Status and output buffers (pre-filled with SENTINEL)."""
    buffers = [(ctypes.c_double * vp.size(o))(*([SENTINEL] * vp.size(o))) for o in spec["outputs"]]
    status = _c_function(library, spec)(*values, *buffers)
    return status, [list(b) for b in buffers]


def _invalid_values(domain: str) -> list[float]:
    values = [math.nan, math.inf, -math.inf]
    if domain in ("positive", "positive_integer"):
        values += [0.0, -1.0]
    elif domain == "nonnegative":
        values += [-1e-300]
    if domain == "positive_integer":
        values += [1.5]
    return values


def _same(a: float, b: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return math.isclose(a, b, rel_tol=TOLERANCE, abs_tol=TOLERANCE)


def _all_nan(outputs: list[list[float]]) -> bool:
    return all(math.isnan(v) for out in outputs for v in out)


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_valid_point_returns_ok_and_equals_python(load, model, name, compiler):
    from derive import api
    spec = vp.spec(model, name)
    status, outputs = _c_call(load(model, compiler), spec, vp.inputs(model, name))
    assert status == Status.OK
    for o, values in zip(spec["outputs"], outputs):
        assert len(values) == vp.size(o)
        assert all(v != SENTINEL and math.isfinite(v) for v in values), (o["name"], values)
    py = api.evaluate(model, name, backend="python", **vp.arguments(model, name))
    flat = [v for out in outputs for v in out]
    assert len(flat) == len(py)
    mismatches = [(key, expected, got) for (key, expected), got in zip(py.items(), flat) if not _same(expected, got)]
    assert mismatches == []


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_invalid_input_returns_its_index_and_nan_outputs(load, model, name, compiler):
    spec = vp.spec(model, name)
    failures = []
    for k, inp in enumerate(spec["inputs"], start=1):
        for bad in _invalid_values(inp["domain"]):
            values = vp.inputs(model, name)
            values[k - 1] = bad
            status, outputs = _c_call(load(model, compiler), spec, values)
            if status != k or not _all_nan(outputs):
                failures.append((inp["name"], bad, status, outputs))
    assert failures == []


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_first_invalid_input_wins(load, model, name, compiler):
    spec = vp.spec(model, name)
    status, outputs = _c_call(load(model, compiler), spec, [math.nan] * len(spec["inputs"]))
    assert status == 1
    assert _all_nan(outputs)


@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_api_c_backend_names_the_invalid_input(model, name):
    """Through derive.api the C status becomes a ValueError naming the input."""
    from derive import api
    spec = vp.spec(model, name)
    for inp in spec["inputs"]:
        point = {**vp.arguments(model, name), inp["name"]: math.nan}
        with pytest.raises(ValueError, match=rf"(?<![A-Za-z0-9_]){re.escape(inp['name'])}(?![A-Za-z0-9_])"):
            api.evaluate(model, name, backend="c", **point)


_NULL_PROBE = """
import ctypes, json, math, sys
library, symbol, valid, sizes = sys.argv[1], sys.argv[2], json.loads(sys.argv[3]), json.loads(sys.argv[4])
n_in, n_out = len(valid), len(sizes)
fn = getattr(ctypes.CDLL(library), symbol + "_double")
fn.restype = ctypes.c_int
fn.argtypes = [ctypes.c_double] * n_in + [ctypes.POINTER(ctypes.c_double)] * n_out
result, written = [], []
for inputs in (valid, [math.nan] * n_in):
    for null in range(n_out):
        buffers = [(ctypes.c_double * n)(*([12345.0] * n)) for n in sizes]
        result.append(fn(*inputs, *[None if i == null else b for i, b in enumerate(buffers)]))
        written.append(all(math.isnan(x) for i, b in enumerate(buffers) if i != null for x in b))
print(json.dumps([result, written]))
"""


@pytest.mark.slow
@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_null_output_pointer_returns_enull(build, model, name, compiler):
    """Each output pointer in turn NULL, at a valid and at an invalid point (run in a
    child process so that a NULL dereference fails this test instead of crashing pytest):
    FORCESTAB_ENULL, and NaN in every other output; an output the manifest marks optional (a
    search's edge) may be NULL, which skips it (the header says so)."""
    spec = vp.spec(model, name)
    n_out = len(spec["outputs"])
    done = _run([sys.executable, "-c", _NULL_PROBE, build(model, compiler), spec["backends"]["c"],
                 json.dumps(vp.inputs(model, name)), json.dumps([vp.size(o) for o in spec["outputs"]])])
    assert done.returncode == 0, f"child process died (signal {-done.returncode}?):\n{done.stderr}"
    statuses, written = json.loads(done.stdout)
    optional = [i for i, o in enumerate(spec["outputs"]) if o.get("optional")]
    required = [i for i in range(2 * n_out) if i % n_out not in optional]
    assert [statuses[i] for i in required] == [Status.ENULL] * len(required), \
        "NULL outputs are reported first, before invalid inputs"
    assert all(written[i] for i in required), "on FORCESTAB_ENULL every non-NULL output is NaN (the documented contract)"
    for edge in optional:
        assert statuses[edge] != Status.ENULL and statuses[n_out + edge] == 1, "a NULL optional output is skipped"


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model, name", CONSTRAINED, ids=[f"{m}-{n}" for m, n in CONSTRAINED])
def test_requirement_violation_returns_its_status_and_nan_outputs(load, model, name, compiler):
    spec = vp.spec(model, name)
    for constraint, point in vp.violations(model, name):
        status, outputs = _c_call(load(model, compiler), spec, vp.inputs(model, name, point))
        assert status == constraint["c_status"], (constraint["text"], point)
        assert _all_nan(outputs)


# ---------------------------------------------------------------- C equals Python

def _seed(model: str, name: str) -> int:
    return FUNCTIONS.index((model, name))


UNSTABLE_AT_LOWER = "unstable at the lower end of the search"
OUTSIDE_ACCURACY = "outside the accurate domain"


def _evaluate(model: str, name: str, backend: str, point: dict):
    """The outputs, None where the verdict is undecided (Python Undecided, C status
    FORCESTAB_EUNDECIDED), or UNSTABLE_AT_LOWER where a search starts unstable (a
    ValueError in both backends, C status FORCESTAB_EUNSTABLE)."""
    from derive import api
    from derive.decide import Undecided
    try:
        return api.evaluate(model, name, backend=backend, **point)
    except Undecided:
        return None
    except runtime.OutsideAccuracy:
        return OUTSIDE_ACCURACY
    except ValueError as error:
        if "search" in vp.spec(model, name) and "the lower end of the search" in str(error):
            return UNSTABLE_AT_LOWER
        raise


def _may_be_nan(key: str) -> bool:
    """Schur–Cohn margins after one that is not decided positive are NaN (not reached)."""
    return key.startswith("margin")


@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_c_backend_equals_python_backend(model, name):
    mismatches, finite = [], 0
    for point in vp.random_points(model, name, RANDOM_POINTS, seed=_seed(model, name)):
        py = _evaluate(model, name, "python", point)
        c = _evaluate(model, name, "c", point)
        assert (py is None) == (c is None) and (py == UNSTABLE_AT_LOWER) == (c == UNSTABLE_AT_LOWER), point
        assert (py == OUTSIDE_ACCURACY) == (c == OUTSIDE_ACCURACY), point
        if py is None or py in (UNSTABLE_AT_LOWER, OUTSIDE_ACCURACY):
            continue
        assert py.keys() == c.keys()
        for key in py:
            assert _may_be_nan(key) or not math.isnan(py[key]), (key, point)
            finite += math.isfinite(py[key])
            if not _same(py[key], c[key]):
                mismatches.append((key, py[key], c[key], point))
    assert mismatches == [], f"{len(mismatches)} mismatches, first: {mismatches[:3]}"
    assert finite > 0, "every output infinite: the comparison proved nothing"


@functools.cache
def _python_outputs(model: str, name: str, seed: int) -> tuple:
    """(point, :func:`_evaluate` of the Python backend) at the seeded random points: the
    reference both compilers' builds are compared with, computed once."""
    return tuple((point, _evaluate(model, name, "python", point))
                 for point in vp.random_points(model, name, RANDOM_POINTS, seed=seed))


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
@pytest.mark.parametrize("model, name", FUNCTIONS, ids=FUNCTION_IDS)
def test_each_compiler_build_equals_python_backend(load, model, name, compiler):
    """The gcc and the clang build (-O2) agree with the Python backend too."""
    spec = vp.spec(model, name)
    mismatches = []
    for point, py in _python_outputs(model, name, 1000 + _seed(model, name)):
        status, outputs = _c_call(load(model, compiler), spec, vp.inputs(model, name, point))
        if py is None:
            assert status == Status.EUNDECIDED and _all_nan(outputs), point
            continue
        if py == UNSTABLE_AT_LOWER:
            assert status == Status.EUNSTABLE and _all_nan(outputs), point
            continue
        if py == OUTSIDE_ACCURACY:  # refused by both: the C status of an accuracy condition
            accurate = runtime.manifest().models[model].functions[name].accuracy.conditions_of("double")
            assert status in {c.c_status for c in accurate}, point
            continue
        assert status == Status.OK, point
        flat = [v for out in outputs for v in out]
        assert len(flat) == len(py)
        for (key, expected), got in zip(py.items(), flat):  # python keys are in output order, row-major
            if not _same(expected, got):
                mismatches.append((key, expected, got, point))
    assert mismatches == [], f"{len(mismatches)} mismatches, first: {mismatches[:3]}"
