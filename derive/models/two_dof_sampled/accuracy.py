"""Where the generated functions are accurate (the phase bound, the float build's
narrower domain) and the valid points of the generic tests."""
from __future__ import annotations

from ...domains import Range
from ...symbolic.declarations import Accuracy, Constraint, TestPoints
from .. import _two_dof as two_dof
from .parameters import MODEL

TEST_POINTS = TestPoints(values=dict(tau=0.01, P=0.5), ranges=dict(P=(-1.0, 3.0)))
"""Valid points for the generic tests of the generated functions."""

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# every physical parameter over 1e-3 … 1e3 times its value in (15), the sampling period from
# 1e-6 s to 10 s, the gain within ±1e3.
RANGES = {"tau": Range(1e-6, 10.0), "P": Range(-1e3, 1e3), **two_dof.RANGES}
# The phases omega_ni tau carry an absolute error of about 1e-16 omega_n2 tau: bounded by
# omega_n2 tau <= 1000 (at most 160 periods of the faster mode per sampling period).
# Worst measured at 1e5 log-uniform points (pytest -m slow): 1.5e-12 (coefficients of the
# characteristic polynomial, which the Schur-Cohn bounds take as their data error),
# 1.9e-12 (entries of A).
RTOL = 2e-12
MAP_RTOL = 1e-11
PHASES = 1000


FLOAT_P = Range(-10.0, 10.0)
FLOAT_PHASES = 10
"""The verdict's float domain: the error bounds of the Schur-Cohn recursion grow by 1/(1 - k^2)
per step and overflow float at larger gains or phases (at 21 of 300 seeded points of the double
domain); none of 2000 seeded points and of 339 corners of |P| <= 10, omega_n2 tau <= 10 raises
an exception (measured by calling the float build over candidate domains)."""


def accuracy(omega_n2, joint: bool = False, note: str = "", rtol: float = RTOL, single: bool = False) -> Accuracy:
    """The accurate domain; ``single``: with the float build's narrower one (:data:`FLOAT_P`)."""
    tau = MODEL.parameter("tau").symbol
    bound = Constraint(omega_n2 * tau <= PHASES, f"omega_n2 tau <= {PHASES} (omega_n2 of (13) in m, M, k, ks)")
    narrow = Constraint(omega_n2 * tau <= FLOAT_PHASES, f"omega_n2 tau <= {FLOAT_PHASES}")
    return Accuracy(rtol, RANGES, (bound,), note, joint, float_ranges={"P": FLOAT_P} if single else {},
                    float_bounds=(narrow,) if single else ())
