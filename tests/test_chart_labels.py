"""The chart's PNG is labelled as the studies' figures are: each axis by the meaning,
name and unit the model declares, a legend for every shade and line, placed beside the
plot (it covers no data)."""
from __future__ import annotations

import pytest

pytest.importorskip("matplotlib")

from derive import api, chart  # noqa: E402


def _legend(fig):
    (ax,) = fig.axes
    return ax, [t.get_text() for t in ax.get_legend().get_texts()]


def test_axes_carry_meaning_name_and_unit_of_the_declarations():
    found = chart.chart("two_dof_delay", chart.Axis.parse("tau:0.001:0.1:6"), chart.Axis.parse("P:0.5:2:5"),
                        workers=1, backend="python")
    ax, legend = _legend(chart.figure(found))
    tau, p = (api.describe("two_dof_delay").parameters[n] for n in ("tau", "P"))
    assert ax.get_xlabel() == f"{tau.description}, tau [{tau.unit}]" and tau.unit == "s"
    assert ax.get_ylabel() == f"{p.description}, P [dimensionless]"
    assert "stable" in legend and any(t.startswith("unstable: ") and "right half-plane" in t for t in legend)


def test_the_legend_names_the_boundary_and_the_closed_forms_and_sits_beside_the_plot():
    found = chart.chart("act_and_wait", chart.Axis.parse("alpha:0.005:0.25:12"), chart.Axis.parse("P:-5:45:12"),
                        method="jury", boundaries=("boundary_gains",), workers=1, backend="python",
                        zeta=1.57, K=2)
    fig = chart.figure(found)
    ax, legend = _legend(fig)
    assert "boundary: spectral_radius = 1" in legend
    assert {"boundary_gains: P_flip", "boundary_gains: P_crit"} <= set(legend)
    assert any("multiplier" in t and "unit circle" in t for t in legend)
    fig.canvas.draw()
    box, plot = ax.get_legend().get_window_extent(), ax.get_window_extent()
    assert box.x0 >= plot.x1  # beside the plot, not over it
