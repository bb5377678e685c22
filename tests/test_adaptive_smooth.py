"""The figures' adaptive sampling (:func:`derive.studies.tables.adaptive`) draws steep
curves smooth (issue 21: the drill kF*(T) exact curves were drawn from samples up to a
factor 1.75 apart on their rises): neighbouring samples differ by at most 2 % (ln y),
or lie within the pixel floor of each other along x, and the polyline stays within that
of the true curve, checked on a dense grid of the function itself. The rule of before
(tol=0.01, max_points=400, no floor) left 125 intervals off by up to 0.28 in ln y here."""
from __future__ import annotations

import numpy as np

from derive.studies.drill import PIXEL  # the floor the drill figures sample their exact curves with
from derive.studies.tables import adaptive

TOL = 0.02
START = np.geomspace(1.0, 100.0, 40)


def steep(x):
    """Like kF*(T), only steeper: four lobes whose sides climb by e^8 within 0.1 in ln x
    (slope 100 in ln-ln), a jump by a factor 20 at 70, smooth and flat before 10."""
    u = np.log(x)
    lobes = sum(4.0 * np.tanh((u - np.log(a)) / 0.04) - 4.0 * np.tanh((u - np.log(b)) / 0.06)
                for a, b in ((15.0, 20.0), (30.0, 40.0), (50.0, 60.0), (80.0, 90.0)))
    return np.exp(lobes + 0.1 * u) * np.where(x < 70.0, 1.0, 20.0)


def _sampled():
    return adaptive(steep, START, pixel=PIXEL)  # the figures' call: the default tol


def test_neighbouring_samples_differ_by_two_percent_or_lie_within_the_pixel_floor():
    x, y = _sampled()
    floor = PIXEL * np.log(START[-1] / START[0])
    steps, widths = np.abs(np.diff(np.log(y))), np.diff(np.log(x))
    assert np.all(widths > 0)
    assert np.all((steps <= TOL) | (widths <= floor)), np.sort(steps[widths > floor])[-3:]
    assert steps.max() > 1.0  # the jump stays a jump, bracketed to the floor, not smeared


def test_the_polyline_is_within_two_percent_of_the_dense_curve_outside_sub_pixel_intervals():
    x, y = _sampled()
    floor = PIXEL * np.log(START[-1] / START[0])
    dense = np.geomspace(1.0, 100.0, 50001)
    drawn = np.interp(np.log(dense), np.log(x), np.log(y))
    where = np.clip(np.searchsorted(x, dense, side="right") - 1, 0, x.size - 2)
    wide = np.diff(np.log(x))[where] > floor
    error = np.abs(drawn - np.log(steep(dense)))
    assert error[wide].max() <= TOL, error[wide].max()


def test_flat_parts_stay_coarse_and_the_point_count_is_modest():
    x, _ = _sampled()
    assert np.sum(x < 10.0) < 40 and x.size < 1500, (np.sum(x < 10.0), x.size)


def test_the_sampling_is_deterministic():
    (x1, y1), (x2, y2) = _sampled(), _sampled()
    assert x1.tobytes() == x2.tobytes() and y1.tobytes() == y2.tobytes()
