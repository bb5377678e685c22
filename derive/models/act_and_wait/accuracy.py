"""Where the generated functions are accurate (declared domains, tolerances, the bounds
on the exponentials) and the valid points of the generic tests."""
from __future__ import annotations

import math

import sympy as sp

from ...domains import Range
from ...symbolic.declarations import Accuracy, Constraint, TestPoints, parameter_symbol
from ...symbolic.scalar import real_constant, real_text

# Valid points for the generic tests: test point A of the paper (alpha = 0.05, zeta = 1.57), act-and-wait
# K = 2 >= R + 1 (R defaults to 1); random points over the charts' alpha and P, damping up to the experiment's
# 1.57 and a little beyond.
TEST_POINTS = TestPoints(
    values=dict(alpha=0.05, zeta=1.57, P=3.0, K=2.0, mb=29.57, k=7144.0, b=1447.0, dt=0.01),
    ranges=dict(alpha=(0.005, 0.25), zeta=(0.05, 2.0), P=(-5.0, 45.0), K=[1.0, 2.0, 3.0, 4.0], R=[1.0, 2.0, 3.0]),
    violations={"K >= R + 1": [dict(K=2.0, R=2.0), dict(K=1.0, R=1.0)],
                "K = 1 with R = 1 (continuous controller) or K >= R + 1 (act-and-wait)":
                    [dict(K=2.0, R=2.0), dict(K=1.0, R=2.0), dict(K=3.0, R=3.0)]},
)

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the closed forms hold e^(-2 pi alpha h zeta) and cosh/sinh of 2 pi alpha h sqrt(zeta^2 - 1) apart,
# which overflow once 2 pi alpha K zeta passes about 709, and lose about log10(1/alpha) digits
# in the integral of e^(Ahat s) for small alpha.
RTOL = 1e-10
RANGES = {"alpha": Range(1e-3, 10.0), "zeta": Range(1e-3, 100.0), "P": Range(-1e3, 1e3), "K": Range(1, 1000),
          "R": Range(1, 999), "mb": Range(1e-3, 1e6), "k": Range(1e-3, 1e9), "b": Range(1e-3, 1e9),
          "dt": Range(1e-6, 10.0)}
CHARPOLY_RTOL = 1e-11
TUNED_RTOL = 1e-8
TUNED_RANGES = {"alpha": Range(1e-3, 0.5), "zeta": Range(1e-2, 10.0), "K": Range(2, 100), "R": Range(1, 99)}
"""The tuned gain's closed form (:mod:`.tuned`): the charts' alpha and beyond, up to 100 samples per period,
with :data:`TUNED_BOUND`; its error is relative to max(1, |output|) (P_opt passes through 0)."""
POWER_RTOL = 1e-9
"""The matrix M = A^K + A^(K-R-1) B D: worst 1.1e-10 relative at 1e5 log-uniform points (pytest -m slow)."""
"""The characteristic polynomial is accurate to 1e-11 relative to its largest coefficient."""
_ALPHA, _ZETA, _K = (parameter_symbol(n, d) for n, d in (("alpha", "positive"), ("zeta", "positive"),
                                                          ("K", "positive_integer")))
_RANGE = real_constant("FORCESTAB_EXP_RANGE")
EXPONENT = Constraint(2 * sp.pi * _ALPHA * _K * _ZETA < _RANGE, f"2 pi alpha K zeta < {real_text(_RANGE.name)} (no "
                      "overflow or underflow in products of the entries of e^(Ahat K))")
EXPONENT_ONE = Constraint(2 * sp.pi * _ALPHA * _ZETA < _RANGE, f"2 pi alpha zeta < {real_text(_RANGE.name)} (no "
                          "overflow or underflow in products of the entries of e^Ahat)")
TUNED_BOUND = Constraint(2 * sp.pi * _ALPHA * _K * _ZETA < 4, "2 pi alpha K zeta < 4 (the entries of A^K within "
                         "e^8 of each other: beyond, det M and the double root's quadratic cancel, 1e-2 relative "
                         "error at 2 pi alpha K zeta = 19 measured)")
_CUBIC = real_constant("FORCESTAB_CUBIC_RANGE")
CUBIC = Constraint(sp.Or(_K > 1, 2 * sp.pi * _ALPHA * _ZETA < _CUBIC),
                   f"K >= 2 or 2 pi alpha zeta < {real_text(_CUBIC.name)} (no overflow in the error bounds of the "
                   "cubic Jury recursion of Psi, which multiply up to seven entries of e^Ahat)")


def accuracy(inputs, note: str = "", joint: bool = False, rtol: float = RTOL, beyond: float = math.inf,
              bounds: tuple = ()) -> Accuracy:
    """The accurate domain of a function of ``inputs`` (:data:`RANGES`, the bound of
    :data:`EXPONENT` where K enters, and any further ``bounds``)."""
    return Accuracy(rtol, {n: RANGES[n] for n in inputs if n in RANGES},
                    ((EXPONENT,) if "K" in inputs else (EXPONENT_ONE,) if "zeta" in inputs else ()) + tuple(bounds),
                    note, joint, beyond=beyond)
