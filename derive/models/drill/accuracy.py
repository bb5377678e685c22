"""Where the generated functions are accurate (declared domains, tolerances, the float
build's ranges) and the valid points of the generic tests."""
from __future__ import annotations

from dataclasses import replace

from ...domains import Range
from ...symbolic.declarations import Accuracy, Function, TestPoints
from .parameters import DESIGN

# Valid points for the generic tests of the generated functions: dimensionless values (f = 2 is above the
# delay-independent bound min f(omega), so a delay margin exists) and the paper's table values (m1 .. kF).
TEST_POINTS = TestPoints(
    values=dict(alpha=0.5, beta=0.1, mu=0.3, f=2.0, tau=0.2, omega=1.3,
                m1=1.0, M2=0.5, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, JG=1.14e-6, r=0.057, j=350.0,
                k=5000.0, b=0.0, T=0.02, kF=0.8),
    ranges=dict(alpha=(0.05, 3.0), beta=(0.0, 1.0), mu=(0.05, 3.0), f=(0.0, 20.0), tau=(0.01, 3.0),
                omega=(0.01, 30.0), b=(0.0, 5.0), T=(0.001, 0.1)),
    violations={"Mp > Mn (d2 > 0)": [dict(Mp=0.0049, Mn=0.0147), dict(Mp=0.0049, Mn=0.0049)]},
)

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the dimensionless groups over 1e-3 … 1e3 (beta, tau from 0; the gain f from 0 to 1e6), the design data over 1e-3 … 1e3
# times the values of section 3.2.
_WIDE = Range(1e-3, 1e3)
_FROM_ZERO = Range(0.0, 1e3)
_DESIGN = {"m1": 1.0, "M2": 0.5, "JG": 1.14e-6, "r": 0.057, "j": 350.0, "Mp": 0.0147, "Mn": 0.0049,
           "phi_n": 628.0, "Un": 27.0, "k": 5e3, "b": 1.0, "T": 0.02, "kF": 0.8}
RANGES = {"alpha": _WIDE, "beta": _FROM_ZERO, "mu": _WIDE, "f": Range(0.0, 1e6), "tau": _FROM_ZERO,
          "omega": Range(1e-4, 1e5),
          **{n: Range(1e-3 * v, 1e3 * v) for n, v in _DESIGN.items()}, "b": Range(0.0, 1e3), "T": Range(0.0, 20.0),
          "kF": Range(0.0, 1e3)}
RTOL = {"charpoly": 1e-13, "hurwitz_minors": 1e-9, "abc": 1e-10, "fstar": 1e-9, "fstar_asymptotic": 1e-13,
        "kF_star": 1e-9, "kF_star_asymptotic": 1e-12, "derived_parameters": 1e-14, "dimensionless": 1e-14,
        "state_matrix": 1e-14, "charpoly_pade11": 1e-13, "charpoly_pade22": 1e-13, "dde_matrices": 1e-14,
        "dsubdivision": 1e-8, "gain_delay_form": 1e-12, "forcing": 1e-14, "forcing_lag": 1e-14,
        "force_unit": 1e-14}


JOINT = ("charpoly", "hurwitz_minors", "abc", "charpoly_pade11", "charpoly_pade22", "gain_delay_form")
"""Functions whose outputs are accurate together (coefficients of one polynomial, its minors)."""


WIDER = {"fstar": {"alpha": Range(1e-3, 1e9)}, "abc": {"alpha": Range(1e-3, 1e9)},
         "state_matrix": {"tau": Range(1e-6, 1e3)}, "forcing_lag": {"tau": Range(1e-6, 1e3)},
         "fstar_asymptotic": {"tau": Range(1e-6, 1e3)},
         "kF_star_asymptotic": {"T": Range(1e-6, 20.0)},
         "gain_delay_form": {"alpha": Range(1e-6, 1e6), "mu": Range(1e-6, 1e6)}}
"""Inputs whose accurate range differs from :data:`RANGES`: f* is the cancellation-free root of
(25), e.g. still exact to 1e-15 at alpha = 1e9; the lag state and the small-delay expansions
divide by tau (T), which must not underflow (found by benchmarks/fuzz.py); the coefficients
of the gain–delay form are products of the groups, accurate normwise over six decades, as far
as the exact crossing searches are tested."""


_GROUPS_FLOAT = {"alpha": Range(1e-3, 1e4), "beta": Range(0.0, 100.0), "mu": Range(1e-3, 100.0),
                 "tau": Range(0.0, 100.0)}
FLOAT = {"fstar": _GROUPS_FLOAT, "abc": _GROUPS_FLOAT,
         "kF_star": {n: Range(0.1 * v, 10.0 * v) for n, v in _DESIGN.items()
                     if n in DESIGN + ("M2", "k")}}
"""The float build's narrower ranges: A, B, C of (19)-(20) are polynomials of degree up to 8 in
the groups, and (25) squares B, which overflows float beyond these (kF_star, (25) in the
dimensional inputs, also divides by M1^(9/2)); none of 1000 seeded points and of every
corner of these ranges raises an exception in float, each output within 6e-6 relative of the
50-digit value (measured by calling the float build over candidate ranges; a factor 30 on
the design data instead of 10 overflows at 384 of 3072 corners)."""


def accurate(fn: Function) -> Function:
    """``fn`` with its accurate domain: :data:`RTOL` within :data:`RANGES` (:data:`WIDER`),
    in float within :data:`FLOAT`."""
    ranges = {n: WIDER.get(fn.name, {}).get(n, RANGES[n]) for n in fn.inputs}
    return replace(fn, accuracy=Accuracy(RTOL[fn.name], ranges, joint=fn.name in JOINT,
                                         float_ranges=FLOAT.get(fn.name, {})))
