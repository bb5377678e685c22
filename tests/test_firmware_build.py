"""The shipped build files work as documented (issue 20), from a copy of the generated
folder and the examples as a clean clone has them:

* the generated Makefile: ``make``, ``make REAL=float``, ``make CC=arm-none-eabi-gcc CPU=m4f
  REAL=float`` and ``make CPU=m7`` each build libforcestab.a in its own folder
  build/<cpu>-<real>/ (host when no CPU), with the archiver of the target (make's built-in
  ``AR`` never hides it);
* the generated CMakeLists.txt: a host library (Release by default) and, through
  ``add_subdirectory`` + ``target_link_libraries`` with the shipped toolchain file, a linked
  Cortex-M4F and M7 image (libm linked by name);
* the example controller (examples/controller) through both routes, in double and float,
  on the host and under QEMU: "all checks passed".

The default run reads the rendered build files and dry-runs make (no compiler); ``-m build``
builds everything.
"""
from __future__ import annotations

import re
import shutil
from pathlib import Path

import firmware as fw
import pytest

BOARDS = {name: t["machine"] for name, t in fw.TARGETS.items()}


@pytest.fixture
def clone(tmp_path) -> Path:
    """generated/c and the examples copied as in a clean clone (no build folders)."""
    ignore = shutil.ignore_patterns("build", "build-*")
    shutil.copytree(fw.C_DIR, tmp_path / "generated" / "c", ignore=ignore)
    for name in ("controller", "cortex-m"):
        shutil.copytree(fw.ROOT / "examples" / name, tmp_path / "examples" / name, ignore=ignore)
    return tmp_path


def _ok(done) -> None:
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]


# ---------------------------------------------------------------- rendered text (default run)

def test_makefile_lists_sources_and_objects_on_their_own_lines():
    text = (fw.C_DIR / "Makefile").read_text(encoding="utf-8")
    assert re.search(r"^SOURCES = .*\.c$", text, re.M), "SOURCES runs into the next line"
    assert re.search(r"^OBJECTS = ", text, re.M)


@pytest.mark.parametrize("command, cc, ar, out", [
    ([], "cc", "ar", "build/host-double"),
    (["REAL=float"], "cc", "ar", "build/host-float"),
    (["CC=arm-none-eabi-gcc", "CPU=m4f", "REAL=float"], "arm-none-eabi-gcc", "arm-none-eabi-ar", "build/m4f-float"),
    (["CPU=m7"], "arm-none-eabi-gcc", "arm-none-eabi-ar", "build/m7-double"),
])
def test_makefile_dry_run_uses_the_target_tools_and_folder(command, cc, ar, out, clone):
    make = fw.need("make")
    done = fw.run([make, "-n", "-C", clone / "generated" / "c", *command])
    _ok(done)
    lines = done.stdout.splitlines()
    assert any(line.startswith(f"{cc} ") and f"-o {out}/drill.o" in line for line in lines), done.stdout
    assert any(line.startswith(f"{ar} rcs {out}/libforcestab.a") for line in lines), done.stdout
    assert any("-ffp-contract=off" in line for line in lines) and not any("fast-math" in line for line in lines)


def test_makefile_refuses_an_unknown_cpu(clone):
    make = fw.need("make")
    done = fw.run([make, "-n", "-C", clone / "generated" / "c", "CPU=m9"])
    assert done.returncode != 0 and "CPU=m9: use one of m4f, m7" in done.stderr


def test_cmake_links_libm_by_name_and_defaults_to_release():
    text = (fw.C_DIR / "CMakeLists.txt").read_text(encoding="utf-8")
    assert "find_library(" not in text
    assert "target_link_libraries(forcestab PUBLIC m)" in text
    assert "set(CMAKE_BUILD_TYPE Release" in text and "$<$<CONFIG:>:-O2>" in text


# ---------------------------------------------------------------- the Makefile route

@pytest.mark.build
def test_makefile_builds_every_documented_configuration(clone):
    make = fw.need("make")
    fw.need("arm-none-eabi-gcc")
    folder = clone / "generated" / "c"
    for command, out in ([[], "host-double"], [["REAL=float"], "host-float"],
                         [["CC=arm-none-eabi-gcc", "CPU=m4f", "REAL=float"], "m4f-float"], [["CPU=m7"], "m7-double"]):
        _ok(fw.run([make, "-C", folder, *command]))
        assert (folder / "build" / out / "libforcestab.a").is_file(), out
    objdump = fw.need("arm-none-eabi-objdump")
    header = fw.run([objdump, "-f", folder / "build" / "m4f-float" / "drill.o"]).stdout
    assert "elf32-littlearm" in header
    assert "elf32-littlearm" not in fw.run(["objdump", "-f", folder / "build" / "host-float" / "drill.o"]).stdout


@pytest.mark.build
@pytest.mark.parametrize("cpu, real", [(None, "double"), ("m4f", "float"), ("m7", "float")])
def test_example_controller_through_the_makefile(cpu, real, clone):
    """Double and float, on the host and both Cortex-M targets (the library alone in every
    documented configuration above; host float and M7 double through CMake below)."""
    make = fw.need("make")
    options = [f"REAL={real}"] + ([f"CPU={cpu}"] if cpu else [])
    if cpu:
        fw.need("arm-none-eabi-gcc")
    example = clone / "examples" / "controller"
    _ok(fw.run([make, "-C", example, *options]))
    out = example / "build" / f"{cpu or 'host'}-{real}"
    assert (out / "forcestab" / "libforcestab.a").is_file()
    _passes(out / ("controller.elf" if cpu else "controller"), cpu)


def _passes(program: Path, cpu: str | None) -> None:
    if cpu is None:
        done = fw.run([program])
        _ok(done)
        assert "all checks passed" in done.stdout, done.stdout
    else:
        assert "all checks passed" in fw.qemu(program, cpu, fw.need("qemu-system-arm"))


# ---------------------------------------------------------------- the CMake route

@pytest.mark.build
def test_cmake_host_library_builds_release(clone, tmp_path):
    """Configured alone, the library's build type is Release; the build itself (host, -O2) is
    that of the including project below."""
    cmake = fw.need("cmake")
    build = tmp_path / "host"
    _ok(fw.run([cmake, "-S", clone / "generated" / "c", "-B", build]))
    assert re.search(r"^CMAKE_BUILD_TYPE:STRING=Release$", (build / "CMakeCache.txt").read_text(), re.M)


@pytest.mark.build
@pytest.mark.parametrize("cpu, real", [(None, "float"), ("m4f", "float"), ("m7", "double")])
def test_example_controller_through_cmake(cpu, real, clone, tmp_path):
    """add_subdirectory(generated/c) + target_link_libraries(controller PRIVATE forcestab): double and
    float, a linked Cortex-M4F and M7 image with the shipped toolchain file (libm linked)."""
    cmake = fw.need("cmake")
    options = [f"-DFORCESTAB_REAL={real}"]
    if cpu:
        fw.need("arm-none-eabi-gcc")
        options += [f"-DCMAKE_TOOLCHAIN_FILE={clone / 'generated' / 'c' / 'arm-none-eabi.cmake'}",
                    f"-DFORCESTAB_CPU={cpu}"]
    build = tmp_path / "controller"
    _ok(fw.run([cmake, "-S", clone / "examples" / "controller", "-B", build, *options]))
    _ok(fw.run([cmake, "--build", build]))
    _passes(build / ("controller.elf" if cpu else "controller"), cpu)


@pytest.mark.build
def test_cmake_subdirectory_without_build_type_optimises(clone, tmp_path):
    """A including project with no build type still compiles the library with -O2."""
    cmake = fw.need("cmake")
    project = tmp_path / "app"
    project.mkdir()
    (project / "main.c").write_text('#include "drill.h"\nint main(void) { return 0; }\n', encoding="utf-8")
    (project / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.13)\nproject(app C)\n"
        f"add_subdirectory({(clone / 'generated' / 'c').as_posix()} forcestab)\n"
        "add_executable(app main.c)\ntarget_link_libraries(app PRIVATE forcestab)\n", encoding="utf-8")
    build = tmp_path / "build"
    _ok(fw.run([cmake, "-S", project, "-B", build]))
    done = fw.run([cmake, "--build", build, "--verbose"])
    _ok(done)
    assert re.search(r"-O2\b.*drill\.c", done.stdout), done.stdout[-3000:]
    assert (build / "forcestab" / "libforcestab.a").is_file()
