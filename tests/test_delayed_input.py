"""An input under the delay in the method of steps (:func:`derive.responses.delay_response`
with ``delayed``), against the exact chain of the delay intervals written here: from
rest (zero history, the input zero before t = 0), on the k-th interval [kτ, (k+1)τ] the
pieces y_i(s) = x(s + iτ), i ≤ k, solve y_i' = A0 y_i + A1 y_{i−1} + b + [i ≥ 1] c
(y_{−1} = 0) with y_i(0) = y_{i−1}(τ): one matrix exponential per interval, no
interpolation of the past; the delayed step c·1(t − τ) acts from the second interval on."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from derive import responses

A0 = np.array([[0.0, 1.0], [-2.0, -0.3]])
A1 = np.array([[0.0, 0.0], [-0.8, 0.1]])
B = np.array([0.0, 0.4])
C = np.array([0.2, -1.1])
TAU = 0.7


def _chain(intervals: int) -> np.ndarray:
    """x(kτ) for k = 0 … intervals, exactly."""
    n, ends, out = 2, [], [np.zeros(2)]
    for k in range(intervals):
        size = n * (k + 1) + 1
        big = np.zeros((size, size))
        for i in range(k + 1):
            big[i * n:(i + 1) * n, i * n:(i + 1) * n] = A0
            if i:
                big[i * n:(i + 1) * n, (i - 1) * n:i * n] = A1
            big[i * n:(i + 1) * n, -1] = B + (C if i else 0.0)
        start = np.concatenate([np.zeros(n), *ends, [1.0]])
        ends = list((expm(big * TAU) @ start)[:-1].reshape(k + 1, n))
        out.append(ends[-1])
    return np.array(out)


def test_a_delayed_step_against_the_exact_chain_of_delay_intervals():
    exact = _chain(6)
    t, x, error = responses.delay_response(A0, [A1], [TAU], np.zeros(2), 6 * TAU, 16, (B, np.zeros(2)),
                                           delayed=(C, np.zeros(2), TAU))
    at = np.searchsorted(t, TAU * np.arange(7) - 1e-12)
    assert t[at] == pytest.approx(TAU * np.arange(7))
    assert np.abs(x[at] - exact).max() <= max(2.0 * error, 1e-12)
    assert error < 1e-7
    assert np.abs(x[t <= TAU] - responses.delay_response(A0, [A1], [TAU], np.zeros(2), TAU, 16,
                                                          (B, np.zeros(2)))[1]).max() < 1e-14


def test_an_input_delay_off_the_grid_is_refused():
    with pytest.raises(ValueError, match="whole number of steps"):
        responses.delay_response(A0, [A1], [TAU], np.zeros(2), 2.0, 16, delayed=(C, np.zeros(2), 0.3))
