"""Deriving a model leaves a user's SymPy session as it was: the time symbol of
``sympy.physics.mechanics.dynamicsymbols`` is not replaced (once it was set to a real
``Symbol('t')`` and never restored, so that a user's dynamicsymbols('q').diff(t) gave 0)."""
import subprocess
import sys

import pytest
from conftest import ROOT


@pytest.mark.build
def test_deriving_a_model_keeps_the_users_dynamicsymbols_time():
    code = ("import sympy as sp\nfrom sympy.physics.mechanics import dynamicsymbols\n"
            "from derive import models\nmodels.derivation('drill')\n"
            "q = dynamicsymbols('q')\nprint(q.diff(dynamicsymbols._t) != 0, dynamicsymbols._t == sp.Symbol('t'))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["True", "True"]
