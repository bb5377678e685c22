"""The exact curves of the drill study's kF*(T) figure are sampled finely enough to be
drawn smooth (issue 21: jagged above 20 ms on 40 fixed points), and its legend lies
outside the plot, covering no curve."""
from __future__ import annotations

import numpy as np
import pytest

pytestmark = pytest.mark.build  # the study derives the drill model


@pytest.fixture(scope="module")
def kf_figure():
    from derive import studies
    return next(f for f in studies.study("drill").figures if f.name == "kF_star")


def test_the_exact_curves_change_little_between_samples_above_20_ms(kf_figure):
    for k in kf_figure.data["stiffness"]:
        t, kf = (np.asarray(v, dtype=float) for v in kf_figure.data["series"][(k, "exact")])
        above = t >= 20.0
        steps = np.abs(np.diff(np.log(kf[above])))  # 40 fixed points left steps of a factor e^2 at the rises
        # at most a factor 2 between samples, on the near-vertical rises (under 10 % of the axis height)
        assert above.sum() > 40 and steps.max() < 0.7, (k, above.sum(), np.sort(steps)[-5:])


def test_the_exact_curves_step_by_two_percent_or_less_than_the_pixel_floor(kf_figure):
    from derive.studies.drill import PIXEL
    for k in kf_figure.data["stiffness"]:
        t, kf = (np.asarray(v, dtype=float) for v in kf_figure.data["series"][(k, "exact")])
        steps, widths = np.abs(np.diff(np.log(kf))), np.diff(np.log(t))
        wide = widths > PIXEL * np.log(t[-1] / t[0])  # the rule of before left steps of 0.56 (a factor 1.75) here
        assert np.all(widths > 0) and np.all(steps[wide] <= 0.02), (k, np.sort(steps[wide])[-3:])


def test_the_legend_covers_no_curve(kf_figure):
    pytest.importorskip("matplotlib")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=kf_figure.size)
    FigureCanvasAgg(fig)
    kf_figure.draw(fig, kf_figure.data)
    fig.canvas.draw()
    (ax,) = fig.axes
    legend, plot = ax.get_legend().get_window_extent(), ax.get_window_extent()
    assert legend.y1 <= plot.y0 or legend.x0 >= plot.x1
