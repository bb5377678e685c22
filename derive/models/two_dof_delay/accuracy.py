"""Where the generated functions are accurate and the valid points of the generic tests."""
from __future__ import annotations

from ...domains import Range
from ...symbolic.declarations import Accuracy, TestPoints
from .. import _two_dof as two_dof

# Valid points for the generic tests: omega = 100 rad/s stays below the asymptote sqrt(k/m) = 316 rad/s
# of (20); n is an integer.
TEST_POINTS = TestPoints(
    values=dict(tau=0.01, P=0.5, n=2.0, omega=100.0),
    ranges=dict(P=(-1.0, 3.0), n=[float(n) for n in range(20)]),
    violations={"omega != sqrt(k/m) (asymptote of (20))": [dict(omega=100.0, k=50000.0)],
                "n integer": [dict(n=1.5)]},
)

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the physical parameters over 1e-3 … 1e3 times their values in (15), the gain within ±1e3,
# curve indices up to 1e3 and frequencies from 1e-3 to 1e6 rad/s.
RANGES = {"P": Range(-1e3, 1e3), "n": Range(0.0, 1e3), "omega": Range(1e-3, 1e6), **two_dof.RANGES}


def accurate(rtol: float, inputs, scale: float = 0.0) -> Accuracy:
    """The accurate domain of a function of ``inputs``: :data:`RANGES` to ``rtol``."""
    return Accuracy(rtol, {n: RANGES[n] for n in inputs if n in RANGES}, scale=scale)
