"""The guards of the generated headers (issue 20), with the host compiler:

* ``-ffast-math`` (``__FAST_MATH__``) is an ``#error``: it would remove every NaN check;
* link names carry the scalar type: a caller compiled for double against a float library
  fails to link, and the float and double builds of one model share one image, each
  translation unit calling its own under the public names;
* every header states its version and a hash of its own text (recomputed here).
"""
from __future__ import annotations

import hashlib
import math
import re
from pathlib import Path

import firmware as fw
import pytest
from valid_points import MODELS

import derive

MODEL = "act_and_wait"
"""The smallest model: its object compiles in a second."""

CALLER = r"""
#include <stdio.h>
#include "act_and_wait.h"
int call_{real}(void);
int call_{real}(void)
{{
    forcestab_real alpha, zeta;
    int status = forcestab_act_and_wait_dimensionless((forcestab_real)29.57, (forcestab_real)7144.0,
                                                      (forcestab_real)1447.0, (forcestab_real)0.01, &alpha, &zeta);
    printf("{real} %d %.17g %.17g\n", status, (double)alpha, (double)zeta);
    return status;
}}
"""


def _gcc() -> str:
    path = fw.tool("gcc")
    if path is None:
        pytest.skip("gcc not found on PATH")
    return path


def _compile(cc: str, source: Path, out: Path, *flags: str):
    return fw.run([cc, "-std=c99", "-O1", "-I", fw.C_DIR, *flags, "-c", source, "-o", out])


def test_fast_math_is_an_error(tmp_path):
    cc = _gcc()
    source = tmp_path / "caller.c"
    source.write_text(f'#include "{MODEL}.h"\nint main(void) {{ return 0; }}\n', encoding="utf-8")
    assert _compile(cc, source, tmp_path / "plain.o").returncode == 0
    for flag in ("-ffast-math", "-Ofast"):
        done = _compile(cc, source, tmp_path / "fast.o", flag)
        assert done.returncode != 0 and "do not compile the generated C with -ffast-math" in done.stderr, flag


@pytest.fixture(scope="module")
def objects(compiled_c, tmp_path_factory) -> dict[str, Path]:
    """The model's object and a caller's in each scalar type, under the host flags: the
    session's objects (tests/conftest.py compiled_c; the model's is test_c_embedded's), built
    once for the module's tests."""
    cc, folder, built = _gcc(), tmp_path_factory.mktemp("guards"), {}
    for real in ("double", "float"):
        built[f"lib_{real}"] = compiled_c.object(cc, fw.host_flags(real), fw.C_DIR / f"{MODEL}.c")
        caller = folder / f"caller_{real}.c"
        caller.write_text(CALLER.format(real=real), encoding="utf-8")
        built[f"caller_{real}"] = compiled_c.object(cc, [*fw.host_flags(real), f"-I{fw.C_DIR}"], caller)
    return built


def test_a_caller_of_the_other_scalar_type_fails_to_link(tmp_path, objects):
    cc = _gcc()
    main = tmp_path / "main.c"
    main.write_text("int call_double(void);\nint main(void) { return call_double(); }\n", encoding="utf-8")
    done = fw.run([cc, main, objects["caller_double"], objects["lib_float"], "-lm", "-o", tmp_path / "mixed"])
    assert done.returncode != 0 and "forcestab_act_and_wait_dimensionless_double" in done.stderr, done.stderr


def test_float_and_double_builds_share_one_image(tmp_path, objects):
    cc = _gcc()
    main = tmp_path / "main.c"
    main.write_text("int call_double(void);\nint call_float(void);\n"
                    "int main(void) { return call_double() + call_float(); }\n", encoding="utf-8")
    done = fw.run([cc, main, *objects.values(), "-lm", "-o", tmp_path / "both"])
    assert done.returncode == 0, done.stderr
    done = fw.run([tmp_path / "both"])
    assert done.returncode == 0, done.stdout + done.stderr
    rows = {line.split()[0]: [float(x) for x in line.split()[1:]] for line in done.stdout.splitlines()}
    # independent: alpha = f_n dt with f_n = sqrt(k/mb) / (2 pi), zeta = b / (2 sqrt(k mb)) (Insperger et al. (15)-(16))
    alpha, zeta = 0.01 * math.sqrt(7144.0 / 29.57) / (2.0 * math.pi), 1447.0 / (2.0 * math.sqrt(7144.0 * 29.57))
    for real, tolerance in (("double", 1e-9), ("float", 1e-6)):
        status, a, z = rows[real]
        assert status == 0
        assert a == pytest.approx(alpha, rel=tolerance) and z == pytest.approx(zeta, rel=tolerance), (real, a, z)


def test_every_global_symbol_carries_the_scalar_type(objects):
    nm = fw.tool("nm") or pytest.skip("nm not found on PATH")
    for real in ("double", "float"):
        names = [line.split()[-1] for line in fw.run([nm, "-g", "--defined-only", objects[f"lib_{real}"]])
                 .stdout.splitlines()]
        assert names and all(n.endswith(f"_{real}") for n in names), names


@pytest.mark.parametrize("model", MODELS)
def test_header_states_its_version_and_the_hash_of_its_text(model):
    text = (fw.C_DIR / f"{model}.h").read_text(encoding="utf-8")
    version = re.search(rf'^#define FORCESTAB_{model.upper()}_VERSION "([^"]+)"$', text, re.M)
    assert version and version.group(1) == derive.__version__
    stated = re.search(rf'^#define FORCESTAB_{model.upper()}_HASH "([0-9a-f]{{16}})"$', text, re.M)
    assert stated
    zeroed = text.replace(stated.group(0), stated.group(0).replace(stated.group(1), "0" * 16))
    assert hashlib.sha256(zeroed.encode("utf-8")).hexdigest()[:16] == stated.group(1)
