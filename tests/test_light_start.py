"""A light start (issue 23): evaluating a closed form or deciding with the exact engine
loads numpy and the generated code only; SciPy is imported where a method needs it (the
certified eigenvalue bounds), not by ``import derive.api`` or the ``eval``/``stability``
commands. Checked by the modules a fresh interpreter holds, not by time
(benchmarks/startup.py measures the time)."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOT_AT_START = ("scipy", "sympy", "jinja2", "matplotlib", "casadi", "mpmath", "pandas")

CASES = {
    "import derive.api": "import derive.api\n",
    "import derive.cli": "import derive.cli\n",
    "forcestab eval": "from derive import cli\n"
                      "assert cli.main(['eval', 'drill', 'fstar', 'alpha=0.5', 'beta=0', 'mu=0.3', 'tau=0.1']) == 0\n",
    "forcestab stability (exact)": "from derive import cli\n"
                                   "assert cli.main(['stability', 'drill', 'alpha=0.5', 'beta=0', 'mu=0.3', 'tau=0.1',"
                                   " 'f=2']) == 0\n",
    "api.evaluate": "from derive import api\napi.evaluate('drill', 'fstar', alpha=0.5, beta=0.0, mu=0.3, tau=0.1)\n",
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_start_loads_no_heavy_package(case):
    code = CASES[case] + f"import sys\nprint(sorted(k for k in sys.modules if k.split('.')[0] in {NOT_AT_START!r}))\n"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[]"


def test_eval_loads_no_search():
    """``eval`` evaluates a closed form: the sweeps and their searches stay unloaded."""
    code = (CASES["forcestab eval"] + "import sys\n"
            "print(sorted(k for k in sys.modules if k in ('derive.sweeps', 'derive.boundaries', 'derive.search', "
            "'derive.spectral', 'derive.chart')))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "[]"
