"""FORCESTAB_NO_MANY leaves the batch entry points out of a model's C (a controller that
calls only the scalar functions keeps their flash): the object under the firmware's strict
flags has no <name>_many symbol and no warning, and a caller of one does not compile
(the header no longer declares it)."""
from __future__ import annotations

import subprocess

import pytest
from firmware import host_flags

from derive import locations

pytestmark = pytest.mark.build

SOURCE = locations.generated() / "c" / "drill.c"


def _symbols(path) -> list[str]:
    done = subprocess.run(["nm", "-g", "--defined-only", str(path)], capture_output=True, text=True, check=True)
    return [line.split()[-1] for line in done.stdout.splitlines() if line.strip()]


def test_the_batch_entries_are_there_by_default_and_gone_without_them(compiled_c):
    with_many = compiled_c.object("gcc", host_flags("double"), SOURCE)
    without = compiled_c.object("gcc", [*host_flags("double"), "-DFORCESTAB_NO_MANY"], SOURCE)
    assert any("_many" in s for s in _symbols(with_many))
    left = _symbols(without)
    assert left and not [s for s in left if "_many" in s]
    assert without.stat().st_size < with_many.stat().st_size


def test_a_caller_of_a_batch_entry_does_not_compile_without_them(tmp_path):
    caller = tmp_path / "caller.c"
    caller.write_text('#include "drill.h"\n'
                      "int call(const forcestab_real *a, const forcestab_real *b, const forcestab_real *m,\n"
                      "         const forcestab_real *t, forcestab_real *f, int *s) {\n"
                      "    return forcestab_drill_fstar_many(1, a, b, m, t, f, s);\n}\n", encoding="utf-8")
    command = ["gcc", "-std=c99", "-Werror=implicit-function-declaration", "-I", str(SOURCE.parent), "-c",
               str(caller), "-o", str(tmp_path / "caller.o")]
    assert subprocess.run(command, capture_output=True, text=True).returncode == 0
    done = subprocess.run([*command, "-DFORCESTAB_NO_MANY"], capture_output=True, text=True)
    assert done.returncode != 0 and "forcestab_drill_fstar_many" in done.stderr
