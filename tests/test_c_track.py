"""The real-time form of the exact crossing searches (``<name>_prepare`` / ``<name>_track``,
templates/c/track.j2), on the host in double and float:

* along a slowly moving path of inputs the track agrees with the full exact function (double)
  to its stated accuracy (1e-9 in double, 1e-5 in float), re-preparing only where it says so;
* at a jump of the input it reports FORCESTAB_ETRACK (NaN outputs), and the next track too
  until a prepare;
* at a few points the tracked edge is a root of the characteristic function of the delay system
  (15) on the imaginary axis, found by mpmath from its matrices A0, A1 (50 digits).
"""
from __future__ import annotations

import ctypes
import math
from pathlib import Path

import mpmath
import numpy as np
import pytest
import valid_points as vp
from firmware import host_flags

from derive import api
from derive.runtime import c_function
from derive.statuses import Status

ROOT = Path(__file__).resolve().parent.parent
C_DIR = ROOT / "generated" / "c"
REALS = {"double": ctypes.c_double, "float": ctypes.c_float}
ACCURACY = {"double": 1e-9, "float": 1e-5}
FLOAT_DIMENSIONAL = 1e-3
"""The float dimensional searches (kF_star_exact, T_margin_exact) are off by up to some 3e-4 from double
(their coefficient arrays in float), the track and the full search alike (and from each other)."""
STATE_BYTES = 64  # larger than the state struct (four reals and an int)
DRILL = {"alpha": 0.5, "beta": 0.3, "mu": 1.0}


@pytest.fixture(scope="module", params=["double", "float"])
def drill(request, compiled_c):
    real = request.param
    return real, ctypes.CDLL(str(compiled_c.library("gcc", host_flags(real), C_DIR / "drill.c")))


class Crossing:
    """One exact function with its prepare and track, called with ``inputs`` (floats) and a state."""

    def __init__(self, library, real: str, name: str, inputs: int, model: str = "drill"):
        self.real, self.type = real, REALS[real]
        self.functions = {which: c_function(library, f"forcestab_{model}_{name}{which}", real)
                          for which in ("", "_prepare", "_track")}
        for which, fn in self.functions.items():
            fn.restype = ctypes.c_int
            fn.argtypes = [self.type] * inputs + ([ctypes.c_void_p] if which else []) + [ctypes.POINTER(self.type)] * 2
        self.state = ctypes.create_string_buffer(STATE_BYTES)

    def __call__(self, which: str, *inputs: float) -> tuple[int, float, float]:
        outs = (self.type(), self.type())
        state = (ctypes.addressof(self.state),) if which else ()
        status = self.functions[which](*inputs, *state, *(ctypes.byref(o) for o in outs))
        return status, outs[0].value, outs[1].value


def _walk(crossing: Crossing, exact: Crossing, path: list[tuple]) -> tuple[float, int]:
    """The largest relative difference of track from the double exact function along ``path`` (absolute
    where the exact value is 0), and the number of prepares it needed (the first included)."""
    status, _, _ = crossing("_prepare", *path[0])
    assert status == Status.OK
    prepares, worst = 1, 0.0
    for point in path[1:]:
        status, edge, omega = crossing("_track", *point)
        if status == Status.ETRACK:
            assert math.isnan(edge) and math.isnan(omega)
            prepares += 1
            status, edge, omega = crossing("_prepare", *point)
        assert status == Status.OK
        reference = exact("", *point)
        assert reference[0] == Status.OK
        worst = max(worst, *(abs(x - r) / (abs(r) or 1.0) for x, r in zip((edge, omega), reference[1:])))
    return worst, prepares


def test_fstar_track_follows_the_exact_function_along_a_slow_path(drill, compiled_c):
    real, library = drill
    exact = Crossing(ctypes.CDLL(str(compiled_c.library("gcc", host_flags("double"), C_DIR / "drill.c"))), "double", "fstar_exact", 4)
    track = Crossing(library, real, "fstar_exact", 4)
    path = [(DRILL["alpha"], DRILL["beta"], DRILL["mu"], tau) for tau in np.geomspace(0.5, 1.5, 400)]
    worst, prepares = _walk(track, exact, path)
    assert worst <= ACCURACY[real]
    assert prepares <= 8  # the drift limit (25 %) asks for a prepare every so often, not at every step


def test_tau_margin_track_follows_the_exact_function_along_a_slow_path(drill, compiled_c):
    real, library = drill
    exact = Crossing(ctypes.CDLL(str(compiled_c.library("gcc", host_flags("double"), C_DIR / "drill.c"))), "double", "tau_margin_exact", 4)
    track = Crossing(library, real, "tau_margin_exact", 4)
    path = [(DRILL["alpha"], DRILL["beta"], DRILL["mu"], f) for f in np.geomspace(2.0, 6.0, 400)]
    worst, prepares = _walk(track, exact, path)
    assert worst <= ACCURACY[real]
    assert prepares <= 8


@pytest.mark.parametrize("name, start, jump", [("fstar_exact", 0.5, 2.0), ("tau_margin_exact", 3.0, 9.0)])
def test_track_reports_a_jump_and_stays_lost_until_a_prepare(drill, name, start, jump):
    real, library = drill
    track = Crossing(library, real, name, 4)
    point = (DRILL["alpha"], DRILL["beta"], DRILL["mu"])
    assert track("_prepare", *point, start)[0] == Status.OK
    assert track("_track", *point, start * 1.001)[0] == Status.OK
    status, edge, omega = track("_track", *point, jump)
    assert status == Status.ETRACK and math.isnan(edge) and math.isnan(omega)
    assert track("_track", *point, jump)[0] == Status.ETRACK
    assert track("_prepare", *point, jump)[0] == Status.OK
    assert track("_track", *point, jump)[0] == Status.OK


def test_track_without_a_prepared_edge_refuses(drill):
    real, library = drill
    track = Crossing(library, real, "fstar_exact", 4)
    point = (DRILL["alpha"], DRILL["beta"], DRILL["mu"])
    status, edge, _ = track("_prepare", *point, 0.0)  # no delay: no edge to follow
    assert status == Status.OK
    if real == "double":  # the float search returns a finite edge here (noted in docs/firmware.md)
        assert edge == math.inf
    assert track("_track", *point, 0.0)[0] == Status.ETRACK
    assert track("_prepare", *point, -1.0)[0] == 4
    assert track("_track", *point, 0.5)[0] == Status.ETRACK


def _characteristic(f: float, tau: float, omega):
    """det(i omega I - A0 - A1 e^(-i omega tau)) of the delay system (15) at the gain f, in mpmath;
    A0, A1 affine in f (checked)."""
    parts = [api.evaluate("drill", "dde_matrices", f=g, **DRILL) for g in (0.0, 1.0, 2.0)]
    mats = {}
    for key in ("A0", "A1"):
        m0, m1, m2 = (np.array([[p[f"{key}[{i},{j}]"] for j in range(3)] for i in range(3)]) for p in parts)
        assert np.allclose(m2 - m1, m1 - m0, rtol=0, atol=1e-14)
        mats[key] = (mpmath.matrix(m0.tolist()), mpmath.matrix((m1 - m0).tolist()))
    a0 = mats["A0"][0] + f * mats["A0"][1]
    a1 = mats["A1"][0] + f * mats["A1"][1]
    lam = 1j * omega
    return mpmath.det(lam * mpmath.eye(3) - a0 - a1 * mpmath.exp(-lam * tau))


@pytest.mark.parametrize("tau", [0.5, 0.8, 1.2])
def test_tracked_fstar_is_an_imaginary_axis_root_by_mpmath(drill, tau):
    real, library = drill
    track = Crossing(library, real, "fstar_exact", 4)
    point = (DRILL["alpha"], DRILL["beta"], DRILL["mu"])
    assert track("_prepare", *point, tau * 0.99)[0] == Status.OK
    status, fstar, omega = track("_track", *point, tau)
    assert status == Status.OK
    with mpmath.workdps(50):
        def equations(f, w):
            value = _characteristic(f, mpmath.mpf(tau), w)
            return [mpmath.re(value), mpmath.im(value)]
        f_ref, w_ref = mpmath.findroot(equations, (mpmath.mpf(fstar), mpmath.mpf(omega)))
    assert abs(fstar - float(f_ref)) <= ACCURACY[real] * float(f_ref)
    assert abs(omega - float(w_ref)) <= ACCURACY[real] * float(w_ref)


@pytest.mark.parametrize("name, moving", [("kF_star_exact", "T"), ("T_margin_exact", "kF")])
def test_dimensional_tracks_follow_the_exact_function(drill, compiled_c, name, moving):
    """The dimensional searches: the moving input (the last) over a factor 1.5 from the valid point
    of the model file; a T_margin exists there only above the kF where it first appears."""
    real, library = drill
    spec = vp.spec("drill", name)
    fixed = [vp.valid("drill")[i["name"]] for i in spec["inputs"][:-1]]
    exact = Crossing(ctypes.CDLL(str(compiled_c.library("gcc", host_flags("double"), C_DIR / "drill.c"))), "double", name, 12)
    start = vp.valid("drill")[moving]
    while exact("", *fixed, start)[1] == math.inf:
        start *= 2.0
    path = [(*fixed, x) for x in np.geomspace(start, 1.5 * start, 200)]
    worst, prepares = _walk(Crossing(library, real, name, 12), exact, path)
    assert worst <= FLOAT_DIMENSIONAL if real == "float" else ACCURACY[real]
    assert prepares <= 8
    if real == "double":
        same, _ = _walk(Crossing(library, real, name, 12), Crossing(library, real, name, 12), path)
        assert same <= ACCURACY[real]


@pytest.fixture(scope="module", params=["double", "float"])
def two_dof_delay(request, compiled_c):
    real = request.param
    return real, ctypes.CDLL(str(compiled_c.library("gcc", host_flags(real), C_DIR / "two_dof_delay.c")))


def test_stable_P_track_follows_the_exact_function_and_reports_a_jump(two_dof_delay):
    """The real case (both edges, branches omega tau = k pi): along tau over a factor 1.5 the track's
    (P_lo, P_hi) agree with the full search of the same scalar type (the float search itself is the
    crossings work of issue 20); a jump of tau by 3 is refused."""
    real, library = two_dof_delay
    spec = vp.spec("two_dof_delay", "stable_P_exact")
    names = [i["name"] for i in spec["inputs"]]
    point = vp.valid("two_dof_delay")
    exact = Crossing(library, real, "stable_P_exact", 5, model="two_dof_delay")
    track = Crossing(library, real, "stable_P_exact", 5, model="two_dof_delay")

    def at(tau: float) -> list[float]:
        return [tau if n == "tau" else point[n] for n in names]

    path = [at(x) for x in np.geomspace(point["tau"], 1.5 * point["tau"], 200)]
    worst, prepares = _walk(track, exact, path)
    assert worst <= ACCURACY[real]
    assert prepares <= 40  # the edges move fast with tau here: a branch switch or the drift limit every few cycles
    assert track("_prepare", *at(point["tau"]))[0] == Status.OK
    status, lo, hi = track("_track", *at(3.0 * point["tau"]))
    assert status == Status.ETRACK and math.isnan(lo) and math.isnan(hi)
