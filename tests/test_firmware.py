"""The generated C as firmware (issue 13), through the harness of tests/firmware.py.

* host (gcc, strict warnings, double and float): no FE_INVALID, FE_DIVBYZERO or
  FE_OVERFLOW and no errno at the valid point and seeded random points of every function
  (tests/valid_points.py) and, with -m slow, over every accurate domain (in float the float
  build's, where narrower), and the prepare/evaluate split equals the one-call function;
* every generated .c cross-compiles for Cortex-M4F and M7 under the strict warnings, and
  the float build needs no double arithmetic (no __aeabi_d* helper, only the f-suffixed
  libm functions);
* under QEMU (mps2-an386 / mps2-an500, semihosting) every function returns the host's
  status and outputs (to a tolerance for libm's last bits), in double and float;
* code size and peak stack stay within 10 % of derive/codegen/measured/firmware.json.

The cross tools are skipped when absent, but fail the test when ``CI`` is set (.ci/run
installs them). The default run builds and runs the harness on the host; ``-m build``
cross-compiles, runs M4F float and M7 double under QEMU with a few points and builds the
library with make and CMake; ``-m slow`` every target and type with more.
"""
from __future__ import annotations

import functools
import json
import math
import re
from pathlib import Path

import firmware as fw
import pytest
import valid_points as vp
from valid_points import MANIFEST, MODELS

from derive.codegen.backends.c import firmware as firmware_build

POINTS = 3
SLOW_POINTS = 40
REALS = ("double", "float")
MEASURED = fw.ROOT / "derive" / "codegen" / "measured" / "firmware.json"
TOLERANCE = {"double": 1e-9, "float": 2e-3}
"""Host against target, relative to the larger magnitude of an output vector: libm's last
bits (glibc against newlib) may move a result by a few ulps, amplified by cancellation."""


@functools.cache
def vectors(model: str, points: int) -> dict[str, list[list[float]]]:
    """Per function: the valid point and ``points`` seeded random points."""
    found = {}
    for name in MANIFEST["models"][model]["functions"]:
        chosen = [vp.valid(model)] + (vp.random_points(model, name, points, 13) if points else [])
        found[name] = [vp.inputs(model, name, p) for p in chosen]
    return found


@functools.cache
def host(model: str, real: str, points: int, folder: str, compiled) -> list[fw.Call]:
    return fw.host_run(model, fw.harness_source(model, vectors(model, points), MANIFEST), real, Path(folder),
                       compiled=compiled)


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> str:
    return str(tmp_path_factory.mktemp("firmware"))


# ---------------------------------------------------------------- host

def _assert_no_exception(calls) -> None:
    raised = [(c.name, c.vector, c.flags) for c in calls if c.flags]
    assert not raised, f"FE_INVALID/FE_DIVBYZERO/FE_OVERFLOW raised or errno set (name, vector, flags): {raised}"


@pytest.mark.build
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("model", MODELS)
def test_no_floating_point_exception_at_valid_points(model, real, folder, compiled_c):
    _assert_no_exception(host(model, real, POINTS, folder, compiled_c))


@pytest.mark.slow
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("model", MODELS)
def test_no_floating_point_exception_at_many_valid_points(model, real, folder, compiled_c):
    _assert_no_exception(host(model, real, SLOW_POINTS, folder, compiled_c))


@pytest.mark.slow
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("model", MODELS)
def test_no_floating_point_exception_over_the_accurate_domain(model, real, tmp_path, compiled_c):
    """Seeded points of every function's accurate domain in the scalar type (the float
    build's narrower one where declared; derive.pipeline.reference.sample), each returning
    OK or undecided, never an exception: the header's promise. (A point rounded to float
    may leave the domain by an ulp: a few refusals are allowed.)"""
    source = fw.harness_source(model, fw.domain_vectors(model, real, SLOW_POINTS * 5, 7), MANIFEST)
    calls = fw.host_run(model, source, real, tmp_path, compiled=compiled_c)
    _assert_no_exception(calls)
    refused = [(c.name, c.vector, c.status) for c in calls if c.status > 0]
    assert len(refused) <= 0.02 * len(calls), refused[:10]


@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("model", [m for m in MODELS if any("prepared" in s for s in
                                                            MANIFEST["models"][m]["functions"].values())])
def test_prepare_evaluate_equals_the_one_call_function(model, real, folder, compiled_c):
    calls = {(c.name, c.vector): c for c in host(model, real, POINTS, folder, compiled_c)}
    split = [key for key in calls if key[0].endswith("/evaluate")]
    assert split
    for name, vector in split:
        whole, part = calls[(name.split("/")[0], vector)], calls[(name, vector)]
        assert whole.status == part.status
        assert _same(whole.outputs, part.outputs), (name, vector)


def _same(a: list[float], b: list[float]) -> bool:
    return all((math.isnan(x) and math.isnan(y)) or x == y for x, y in zip(a, b))


# ---------------------------------------------------------------- cross-compilation

CROSS = [pytest.param(t, r, marks=pytest.mark.build if (t, r) == ("m4f", "float") else pytest.mark.slow)
         for t in sorted(fw.TARGETS) for r in REALS]
"""M4F float with -m build (the QEMU tests build M4F float and M7 double strictly too); the others with -m slow."""


@pytest.mark.parametrize("target, real", CROSS)
@pytest.mark.parametrize("model", MODELS)
def test_cross_compiles_strict(model, target, real, compiled_c):
    cc = fw.need("arm-none-eabi-gcc")
    # the flags of the CMake toolchain file and of the QEMU harness (newlib-nano): the object is the one
    # test_qemu_equals_host links (compiled once per session)
    done = compiled_c(cc, [*fw.target_flags(target, real), *fw.BOARD_SPECS, "-c"], [fw.C_DIR / f"{model}.c"])
    assert done.returncode == 0 and not done.stderr.strip(), done.stderr
    # the exact crossing searches (docs/crossings.md) and the unit-circle edge of a sampled loop's search
    # (docs/controllers.md) compute in double in either build; the rest stays float
    source = (fw.C_DIR / f"{model}.c").read_text(encoding="utf-8")
    in_double = any(mark in source for mark in IN_DOUBLE)
    if real == "float" and not in_double:
        nm = fw.need("arm-none-eabi-nm")
        undefined = {line.split()[-1] for line in fw.run([nm, "-u", done.path]).stdout.splitlines()}
        doubles = sorted(u for u in undefined if u.startswith("__aeabi_d") or u in DOUBLE_LIBM)
        assert not doubles, f"double arithmetic in the float build: {doubles}"
        assert all(u.endswith("f") for u in undefined), sorted(undefined)


IN_DOUBLE = ("typedef double forcestab_work", "Computed in double in either build.")
"""What a generated source says where a part of it computes in double in the float build too: the work
type of the exact crossing searches, the comment of the unit-circle edge helpers (templates/c/unit_circle.j2)."""
DOUBLE_LIBM = {"sqrt", "fabs", "exp", "log", "sin", "cos", "tan", "sinh", "cosh", "tanh", "asin", "acos", "atan",
               "atan2", "floor", "ceil", "fmax", "fmin", "fmod", "pow", "cbrt", "ldexp", "hypot", "expm1", "log1p"}


# ---------------------------------------------------------------- QEMU

@functools.cache
def target(model: str, board: str, real: str, points: int, folder: str, compiled) -> list[fw.Call]:
    source = fw.harness_source(model, vectors(model, points), MANIFEST)
    elf = fw.target_elf(model, source, board, real, Path(folder), fw.tool("arm-none-eabi-gcc"), compiled)
    return fw.parse(fw.qemu(elf, board, fw.tool("qemu-system-arm")), real)


def _compare(model: str, board: str, real: str, points: int, folder: str, compiled) -> None:
    fw.need("arm-none-eabi-gcc")
    fw.need("qemu-system-arm")
    here = host(model, real, points, folder, compiled)
    there = target(model, board, real, points, folder, compiled)
    assert [(c.name, c.vector) for c in here] == [(c.name, c.vector) for c in there]
    for h, t in zip(here, there):
        assert h.status == t.status, (h.name, h.vector, h.status, t.status)
        scale = max([abs(x) for x in h.outputs if math.isfinite(x)] + [1e-300])
        for x, y in zip(h.outputs, t.outputs):
            if math.isnan(x) or math.isinf(x):
                assert (math.isnan(x) and math.isnan(y)) or x == y, (h.name, h.vector, h.outputs, t.outputs)
            else:
                assert abs(x - y) <= TOLERANCE[real] * scale, (h.name, h.vector, h.outputs, t.outputs)


@pytest.mark.build
@pytest.mark.parametrize("board, real", [("m4f", "float"), ("m7", "double")])
@pytest.mark.parametrize("model", MODELS)
def test_qemu_equals_host(model, board, real, folder, compiled_c):
    _compare(model, board, real, POINTS, folder, compiled_c)


@pytest.mark.slow
@pytest.mark.parametrize("real", REALS)
@pytest.mark.parametrize("board", sorted(fw.TARGETS))
@pytest.mark.parametrize("model", MODELS)
def test_qemu_equals_host_at_many_points(model, board, real, folder, compiled_c):
    _compare(model, board, real, SLOW_POINTS, folder, compiled_c)


# ---------------------------------------------------------------- size and stack

def _recorded() -> dict:
    return json.loads(MEASURED.read_text(encoding="utf-8"))


def _toolchain(cc: str) -> str:
    return fw.run([cc, "--version"]).stdout.splitlines()[0]


@pytest.mark.build
@pytest.mark.parametrize("model", MODELS)
def test_size_and_stack_within_ten_percent_of_the_record(model, folder, compiled_c):
    cc = fw.need("arm-none-eabi-gcc")
    fw.need("qemu-system-arm")
    record = _recorded()
    if record["toolchain"] != _toolchain(cc) and not fw.in_ci():
        pytest.skip(f"recorded with {record['toolchain']!r}, not {_toolchain(cc)!r}")
    for row in record["models"][model]:
        if (row["target"], row["real"]) not in (("m4f", "float"), ("m7", "double")):
            continue
        sizes = fw.object_size(model, row["target"], row["real"], Path(folder), cc, compiled_c)
        assert sizes["total"] <= 1.1 * row["text"] + 64, (row, sizes["total"])
        calls = target(model, row["target"], row["real"], POINTS, folder, compiled_c)
        for name, stack in row["stack"].items():
            measured = max(c.stack for c in calls if c.name == name)
            assert measured <= 1.1 * stack + 64, (model, row["target"], row["real"], name, measured, stack)


def test_record_names_its_command_and_toolchain():
    record = _recorded()
    assert re.match(r"python benchmarks/firmware\.py", record["command"])
    assert record["toolchain"] and set(record["models"]) == set(MODELS)


# ---------------------------------------------------------------- the example and the README

@pytest.mark.parametrize("real", REALS)
def test_example_controller_runs_on_the_host(real, tmp_path, compiled_c):
    done = fw.controller_host(real, tmp_path, compiled=compiled_c)
    assert done.returncode == 0 and "all checks passed" in done.stdout, done.stdout + done.stderr


@pytest.mark.build
@pytest.mark.parametrize("board, real", [("m4f", "float"), ("m7", "double")])
def test_example_controller_runs_under_qemu(board, real, tmp_path, compiled_c):
    cc = fw.need("arm-none-eabi-gcc")
    qemu = fw.need("qemu-system-arm")
    elf = fw.link(tmp_path / "controller.elf", fw.controller_sources(), board, real, cc, compiled=compiled_c)
    assert "all checks passed" in fw.qemu(elf, board, qemu)


def test_the_firmware_table_of_the_embedding_page_is_current():
    page = (fw.ROOT / "docs" / "embedding.md").read_text(encoding="utf-8")
    assert firmware_build.table(firmware_build.read_measured()) in page, \
        "docs/embedding.md: paste derive.codegen.backends.c.firmware.table(read_measured()) after python benchmarks/firmware.py"


def test_generated_build_files_list_every_model():
    cmake = (fw.C_DIR / "CMakeLists.txt").read_text(encoding="utf-8")
    make = (fw.C_DIR / "Makefile").read_text(encoding="utf-8")
    for model in MODELS:
        assert f"{model}.c" in cmake and f"{model}.c" in make


@pytest.mark.build
def test_makefile_builds_the_library(tmp_path):
    make = fw.need("make")
    done = fw.run([make, "-C", fw.C_DIR, f"OUT={tmp_path}", "REAL=float", "CC=gcc", "AR=ar"])
    assert done.returncode == 0, done.stdout + done.stderr
    assert (tmp_path / "libforcestab.a").is_file()


# ---------------------------------------------------------------- the float build's accurate domain

def test_float_build_refuses_outside_its_narrower_accurate_domain():
    """Where a function declares a narrower float domain (Accuracy.float_ranges), the float
    C refuses with the status of that condition, which the double C accepts."""
    from derive import runtime
    spec = runtime.manifest().models["two_dof_sampled"].functions["map_stable"]
    condition = next(c for c in spec.accuracy.float_conditions if c.text.endswith("P <= 10"))
    point = {**vp.valid("two_dof_sampled"), "P": 50.0}
    values = {i.name: point[i.name] for i in spec.inputs}
    try:
        runtime.call_c("two_dof_sampled", spec, values, "double")
    except runtime.Undecided:
        pass
    with pytest.raises(runtime.OutsideAccuracy, match=rf"-10 <= P <= 10 \(C status {condition.c_status}\)"):
        runtime.call_c("two_dof_sampled", spec, values, "float")
