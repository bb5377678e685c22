"""PD with a derivative filter and PID force loops through a continuous delay (issue 22): the
critical gain of the derived D-subdivision form, searched by derive.gain_delay (the helpers the
generated kp_star_exact copies verbatim), against the independent reference of
tests/test_own_loops.py (the hand-written loop C1(iω) P(iω) e^{−iωT}, P from Newton's law, a
phase scan and 50-digit Newton in mpmath), at three plants, two filters and two delays (slow
tier: the two derivations take 10 s)."""
from __future__ import annotations

import functools
import math

import pytest
import sympy as sp
from test_own_loops import one_mass, reference_critical_gain

from derive import gain_delay
from derive.symbolic import transfer
from derive.symbolic.declarations import ModelSpec, Parameter
from derive.symbolic.transfer import tf

NAMES = ("m", "c", "k", "Ti", "Td", "Tf", "g", "T")
SPEC = ModelSpec("loop", "x", "x", tuple(Parameter(n, n, domain="nonnegative" if n in ("g", "T") else "positive")
                                        for n in NAMES))


def pd_control(Td, Tf):
    """1 + Td s/(Tf s + 1), written out by hand."""
    return lambda s: 1 + Td * s / (Tf * s + 1)


def pid_control(Ti, Td, Tf):
    """1 + 1/(Ti s) + Td s/(Tf s + 1), written out by hand."""
    return lambda s: 1 + 1 / (Ti * s) + Td * s / (Tf * s + 1)


@functools.cache
def derived(controller: str):
    """The D-subdivision form of the loop with the 1-DOF plant, derived by the front door
    (transfer.feedback_model)."""
    m, c, k, Ti, Td, Tf, g = SPEC.symbols("m", "c", "k", "Ti", "Td", "Tf", "g")
    controllers = {"pd": tf([g * (Tf + Td), g], [Tf, 1]),
                   "pid": tf([g * Ti * (Tf + Td), g * (Ti + Tf), g], [Ti * Tf, Ti, 0])}
    return transfer.feedback_model(SPEC, tf([k], [m, c, k]), controllers[controller], "g", "T").gain_delay


def critical_gain(form, values: dict, T: float) -> float:
    """g+ of the form at the numbers, by the run-time search the generated kp_star_exact embeds."""
    at = {SPEC.symbols(n)[0]: v for n, v in values.items()}
    number = lambda coefficients: tuple(float(sp.sympify(x).subs(at)) for x in coefficients)  # noqa: E731
    row = dict(d=number(form.D), r=number(form.R), n=number(form.N), m=form.zeros, p=number(form.p),
               rho=number(form.rho), q=number(form.q), real=form.real)
    return gain_delay.nearest_factors([type("Form", (), row)], T, lower=form.lower)[2]


PLANTS_1 = [dict(m=2.0, c=40.0, k=1e5), dict(m=0.3, c=2.0, k=3e6), dict(m=40.0, c=3e3, k=2e4)]
FILTERS = [dict(Td=1e-3, Tf=1e-4), dict(Td=2e-4, Tf=5e-5)]
DELAYS = (1e-4, 1e-3)


@pytest.mark.slow
@pytest.mark.parametrize("plant", PLANTS_1)
def test_pd_and_pid_on_the_one_mass_plant_give_the_independent_critical_gain(plant):
    for filt in FILTERS:
        for T in DELAYS:
            for name, values, controller in (
                    ("pd", {**plant, **filt}, pd_control(**filt)),
                    ("pid", {**plant, **filt, "Ti": 0.01}, pid_control(0.01, **filt))):
                reference = reference_critical_gain(one_mass(**plant), controller, T)
                got = critical_gain(derived(name), values, T)
                assert math.isclose(got, reference, rel_tol=1e-9), (name, filt, T, got, reference)

