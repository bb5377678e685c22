"""Range claims are checked over the range they name (issue 25): the exceedance intervals
of an approximation's error, including the narrow windows where the error passes through
zero between grid points, against closed-form edges."""
from __future__ import annotations

import math

import numpy as np
import pytest

from derive.studies import comparison


def test_exceedances_find_the_windows_where_an_error_crosses_zero():
    # error(x) = 0.5 sin(2 pi log10 x / 0.9) on [1e-3, 3]: |error| <= 0.05 near each zero x = 10^(0.45 n),
    # i.e. for |sin| <= 0.1; the 25-point grid steps over every such window.
    def error(x):
        return 0.5 * math.sin(2 * math.pi * math.log10(x) / 0.9)
    grid = np.geomspace(1e-3, 3, 25)
    found = comparison.exceedances(error, grid, 0.05)
    half = math.asin(0.1) / (2 * math.pi) * 0.9           # half-width of a window in log10 x
    zeros = [0.45 * n for n in range(-6, 2) if -3 < 0.45 * n < math.log10(3)]
    windows = [(10 ** (z - half), 10 ** (z + half)) for z in zeros]
    expected_edges = [e for w in windows for e in w]
    got_edges = [e for interval in found for e in interval][1:-1]
    assert found[0][0] == pytest.approx(1e-3) and found[-1][1] == pytest.approx(3.0)
    assert got_edges == pytest.approx(expected_edges, rel=1e-8)


def test_exceedances_of_a_monotone_error_and_of_none():
    assert comparison.exceedances(lambda x: x, np.linspace(0, 1, 11), 0.25) == [(pytest.approx(0.25), 1.0)]
    assert comparison.exceedances(lambda x: 0.0, np.linspace(0, 1, 11), 0.25) == []


def test_a_sign_change_by_a_jump_is_no_window():
    def error(x):
        return 0.2 if x < 0.5 else -0.2
    assert comparison.exceedances(error, np.linspace(0, 1, 11), 0.05) == [(0.0, 1.0)]
