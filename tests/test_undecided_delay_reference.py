"""The reference count of benchmarks/undecided_delay.py (issue 26): Stépán's winding count of
det Δ(iω) with proven phase steps, in mpmath, independent of the decider. A sample that rounds
to 0 at the working precision restarts the count at twice the digits instead of dividing by 0
(cooperating point 320 of the 1000-point record: a real root at −2.1e-13), and a stiff
system no longer needs a step per condition number."""
import importlib.util
from pathlib import Path

import mpmath
import pytest


def _benchmark():
    path = Path(__file__).resolve().parents[1] / "benchmarks" / "undecided_delay.py"
    spec = importlib.util.spec_from_file_location("_undecided_delay", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


count = _benchmark()._winding_count


@pytest.mark.parametrize(("tau", "expected"), [(1.0, 0), (1.6, 2), (5.0, 2)])
def test_delayed_negative_feedback(tau, expected):
    """x' = −x(t − τ) is stable for τ < π/2, with one pair right of the axis up to 5π/2."""
    with mpmath.workdps(20):
        assert count(mpmath.matrix([[0]]), [(mpmath.matrix([[-1]]), mpmath.mpf(tau))], 8000) == (expected, "")


@pytest.mark.parametrize(("sign", "expected"), [(-1, 0), (1, 1)])
def test_near_zero_root_that_rounds_to_zero(sign, expected):
    """A real root at ∓1e-25 next to a mode at −1e15: det Δ(0) = ±1e-10 rounds to exactly 0 at
    20 digits; the count redoes it at 40 and decides, in few samples despite the stiffness."""
    with mpmath.workdps(50):
        a0 = mpmath.matrix([[-1e15, 1e15], [1, -1 + sign * mpmath.mpf("1e-25")]])
        rest = [(mpmath.matrix([[0, 0], [mpmath.mpf("1e-40"), 0]]), mpmath.mpf("0.3"))]
    with mpmath.workdps(20):
        assert count(a0, rest, 2000) == (expected, "")


def test_root_on_the_axis_is_unchecked_with_its_reason():
    """λ = 0 is a root of λ − 1 + e^{−λ}: no count, and the reason says so (never a crash)."""
    with mpmath.workdps(20):
        found, reason = count(mpmath.matrix([[1]]), [(mpmath.matrix([[-1]]), mpmath.mpf(1))], 8000)
    assert found is None and "rounding of 0" in reason
