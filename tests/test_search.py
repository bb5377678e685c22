"""The generated gain search (model.Search) on a toy verdict with a known answer, in C
and Python: the edge, the +inf case, the FORCESTAB_EUNSTABLE / ValueError case and
input checks. The toy model is rendered into a temporary folder, not into generated/."""
from __future__ import annotations

import ctypes
import math
import subprocess
import types

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT

from derive import codegen, search
from derive.symbolic.declarations import Derivation, Function, ModelSpec, Output, Parameter, Search

SPEC = ModelSpec("toy", "none.txt", "toy", (Parameter("g", "gain", domain="real"), Parameter("c", "edge")))
G, C = SPEC.symbols("g", "c")
# Stable for c - 3 < g < c, i.e. the interval containing 0 ends at c when c < 3; with c > 3
# the lower end 0 is unstable; "wide" is stable for every g >= 0.
VERDICT = sp.Piecewise((1, sp.And(G < C, G > C - 3)), (0, True))
WIDE = sp.Piecewise((1, G > -1), (0, True))


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    derivation = Derivation(SPEC, [], [Function("stable", ("g", "c"), (Output("stable", VERDICT, "verdict"),), "-", "v", gain="g"),
                                       Function("wide", ("g", "c"), (Output("stable", WIDE, "verdict"),), "-", "w", gain="g")],
                            [], [], [],
                            searches=[Search("edge", "stable", "g", 0.0, 0.25, "-", "edge of the toy"),
                                      Search("edge_wide", "wide", "g", 0.0, 1.0, "-", "never", expansions=10)])
    files = codegen.render_model(derivation, codegen.environment(ROOT / "templates"))
    folder = tmp_path_factory.mktemp("toy")
    for rel, text in files.items():
        (folder / rel.replace("/", "_")).write_text(text, encoding="utf-8")
    (folder / "toy.h").write_text(files["c/toy.h"], encoding="utf-8")
    library = folder / "libtoy.so"
    done = subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2", "-shared", "-fPIC",
                           "-I", folder, folder / "c_toy.c", "-o", library, "-lm"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    module = types.ModuleType("toy")
    exec(compile(files["python/toy.py"], "toy.py", "exec"), module.__dict__)  # noqa: S102
    assert "edge" not in files["casadi/toy.py"]
    return ctypes.CDLL(str(library)), module


def _c(lib, name, c):
    fn = getattr(lib, f"forcestab_toy_{name}_double")
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double, ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double)]
    lo, hi = ctypes.c_double(), ctypes.c_double()
    return fn(c, ctypes.byref(lo), ctypes.byref(hi)), lo.value, hi.value


@pytest.mark.parametrize("c", [0.1, 1.0, 2.9, 1e-3, 2.5e-7])
def test_search_finds_the_edge(toy, c):
    lib, module = toy
    status, lo, hi = _c(lib, "edge", c)
    # 64 halvings of the bracket, or adjacent doubles, whichever comes first
    assert status == 0 and lo < c <= hi and hi - lo <= max(4 * math.ulp(c), 0.25 * 2.0**-64)
    out = module.edge(c)
    assert (out["g_max"], out["g_unstable"]) == (lo, hi)


@pytest.mark.parametrize("c", [0.1, 1.0, 2.9, 1e-3, 2.5e-7, 4.0])
def test_generated_search_is_the_search_policy(toy, c):
    """The rendered searches probe exactly like derive.search with the GENERATED policy,
    scalar and vectorized."""
    lib, _ = toy

    def stable(g):
        return c - 3 < g < c

    edge = search.first_edge(stable, 0.0, 0.25, search.GENERATED)
    status, lo, hi = _c(lib, "edge", c)
    if edge.start_unstable:
        assert status == -2
    else:
        assert (status, lo, hi) == (0, edge.stable, edge.unstable)
    cs = np.array([c, 0.5 * c])
    vlo, vhi = search.first_edge_vectorized(lambda g: (cs - 3 < g) & (g < cs), 0.0, 0.25, cs.shape)
    assert (np.isnan(vlo[0]) if edge.start_unstable else (vlo[0], vhi[0]) == (edge.stable, edge.unstable))


def test_search_reports_inf_when_it_never_leaves_the_stable_set(toy):
    lib, module = toy
    assert _c(lib, "edge_wide", 1.0) == (0, math.inf, math.inf)
    assert module.edge_wide(1.0) == {"g_max": math.inf, "g_unstable": math.inf}


def test_search_refuses_an_unstable_lower_end(toy):
    lib, module = toy
    status, lo, hi = _c(lib, "edge", 4.0)
    assert status == -2 and math.isnan(lo) and math.isnan(hi)
    with pytest.raises(ValueError, match="unstable at g = 0.0"):
        module.edge(4.0)


def test_search_checks_its_inputs(toy):
    lib, module = toy
    status, lo, hi = _c(lib, "edge", -1.0)
    assert status == 1 and math.isnan(lo) and math.isnan(hi)
    with pytest.raises(ValueError, match="parameter c"):
        module.edge(math.nan)
    fn = lib.forcestab_toy_edge_double
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double, ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double)]
    assert fn(1.0, None, None) == -1


# ---------------------------------------------------------------- three-valued verdicts (derive.search)

def test_first_edge_brackets_an_undecided_band_by_decided_verdicts():
    from derive import search
    band = lambda g: True if g < 1.0 else (None if g < 1.0 + 1e-6 else False)  # noqa: E731
    edge = search.first_edge(band, 0.0, 0.3)
    assert edge.stable < 1.0 <= edge.undecided < 1.0 + 1e-6 <= edge.unstable
    assert band(edge.stable) is True and band(edge.unstable) is False and not edge.decided


def test_first_edge_without_a_decided_unstable_gain_reports_none():
    from derive import search
    edge = search.first_edge(lambda g: True if g < 2.0 else None, 0.0, 1.0)
    assert edge.stable < 2.0 and math.isnan(edge.unstable) and not edge.found


def test_segments_merge_a_rounding_band_and_keep_a_wide_undecided_run():
    from derive import search
    verdict = lambda g: True if g < 1 else (None if g < 1 + 1e-13 else (False if g < 3 else None))  # noqa: E731
    runs = search.segments(verdict, [0.0, 2.0, 5.0], search.Policy(rtol=5e-10))
    assert [r.verdict for r in runs] == [True, False, None]
    assert math.isclose(runs[0].stop, 1.0, rel_tol=1e-9) and math.isclose(runs[1].stop, 3.0, rel_tol=1e-9)


def test_generated_search_reports_an_undecided_lower_end(toy):
    """The toy verdicts have no undecided band; a start outside the test's domain is refused."""
    lib, module = toy
    status, lo, hi = _c(lib, "edge", math.inf)
    assert status == 1 and math.isnan(lo) and math.isnan(hi)
