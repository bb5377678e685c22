"""A non-editable install works wherever it is installed: the wheel carries the
generated evaluators, the manifest and the templates as package data, and a copy of
it used from another directory evaluates (every backend), decides stability (every
method, the exact delay included) and finds critical gains; it refuses to regenerate
into itself."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT

pytestmark = pytest.mark.build  # a wheel built and installed: the build tier

SOURCES = ("pyproject.toml", "README.md", "derive", "generated", "templates", "examples")


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """The wheel built from a copy of the sources, installed into a target folder;
    returns a runner of Python code in a clean directory with that folder first on the path."""
    tmp = tmp_path_factory.mktemp("install")
    source = tmp / "source"
    source.mkdir()
    for name in SOURCES:
        copy = shutil.copytree if (ROOT / name).is_dir() else shutil.copy2
        copy(ROOT / name, source / name, **({"ignore": shutil.ignore_patterns("__pycache__")}
                                            if (ROOT / name).is_dir() else {}))
    wheels, site, elsewhere = tmp / "wheels", tmp / "site", tmp / "elsewhere"
    elsewhere.mkdir()
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    built = subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(wheels), str(source)],
                           capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    (wheel,) = wheels.glob("forcestab-*.whl")
    done = subprocess.run([*pip, "install", "--no-deps", "--target", str(site), str(wheel)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr

    def run(code: str, *args: str) -> subprocess.CompletedProcess:
        env = {**os.environ, "PYTHONPATH": str(site), "PYTHONDONTWRITEBYTECODE": "1"}
        env.pop("FORCESTAB_GENERATED", None)
        return subprocess.run([sys.executable, *(["-c", code] if code else []), *args], capture_output=True,
                              text=True, cwd=elsewhere, env=env)

    run.site = site
    return run


def test_the_installed_copy_is_the_one_imported(installed):
    done = installed("import derive, derive.locations as l; print(derive.__file__); print(l.generated()); "
                     "print(l.checkout())")
    assert done.returncode == 0, done.stderr
    module, generated, checkout = done.stdout.splitlines()
    assert module.startswith(str(installed.site)) and generated.startswith(str(installed.site))
    assert checkout == "None"


def test_installed_package_evaluates_decides_and_finds_critical_gains(installed):
    code = """
import json
from derive import api
out = {"fstar": {b: api.evaluate("drill", "fstar", backend=b, alpha=0.5, beta=0.0, mu=0.3, tau=0.1)["fstar"]
                 for b in ("python", "c", "casadi")}}
point = dict(alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=0.1)
out["stable"] = {m: api.stability("drill", method=m, **point).stable
                 for m in ("lag", "eig", "pade11", "pade22", "pade33", "exact")}
out["critical"] = api.critical_gain("act_and_wait", "P", alpha=0.05, zeta=1.57, K=2).critical
out["exact_delay"] = api.stability("two_dof_delay", method="exact", tau=0.087, P=1.4).stable
print(json.dumps(out))
"""
    done = installed(code)
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert len(set(round(v, 12) for v in out["fstar"].values())) == 1
    assert out["fstar"]["python"] == pytest.approx(2.7738154940938435, rel=1e-12)
    assert out["stable"] == {m: False for m in out["stable"]}  # f = 4 > f* = 2.77 (lag) and the exact edge
    assert out["critical"] > 0 and out["exact_delay"] is True


def test_installed_command_line_works_from_another_directory(installed):
    done = installed("", "-m", "derive.cli", "critical", "act_and_wait", "P", "alpha=0.02474", "zeta=1.57", "K=1",
                     "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["P"] == pytest.approx(15.1689, rel=1e-4)


def test_generate_without_the_build_packages_says_what_to_install(installed):
    code = ("import os, sys\nsys.modules['sympy'] = None\nfrom derive import cli\nos.makedirs('g', exist_ok=True)\n"
            "sys.exit(cli.main(['generate', '--out', 'g']))")
    done = installed(code)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "forcestab[generate]" in done.stderr and "sympy" in done.stderr


def test_installed_package_refuses_to_regenerate_into_itself(installed):
    no_out = installed("", "-m", "derive.cli", "check")
    assert no_out.returncode == 2 and "--out" in no_out.stderr and "Traceback" not in no_out.stderr
    inside = installed("", "-m", "derive.cli", "generate", "--out", str(installed.site / "derive" / "generated"))
    assert inside.returncode == 2 and "refusing to write into the Python installation" in inside.stderr
