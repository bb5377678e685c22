"""Charts over two gains (issue 22): a parameter given as an arithmetic expression of the
axes (``forcestab chart --let``, derive.axis_expressions), so that an axis need not be a
parameter itself. The chart of force_pi over kp and ki against independent verdicts is in
tests/test_own_loops.py (build tier, it generates the model)."""
import math

import numpy as np
import pytest
from conftest import run_cli

from derive import axis_expressions, chart

PAPER = dict(alpha=1.2546658229829983, beta=0.0, mu=0.011368169126445952)


def test_an_expression_is_arithmetic_of_the_axes_and_nothing_else():
    tree = axis_expressions.parse("Ti", "kp / ki + 2 * -kp ** 2", ("kp", "ki"))
    got = axis_expressions.evaluate(tree, {"kp": np.array([0.5, 2.0]), "ki": np.array([4.0, 0.0])})
    assert got[0] == 0.5 / 4.0 + 2 * -(0.5**2) and math.isinf(got[1])
    for text, says in (("kp // ki", "only numbers"), ("__import__('os')", "only numbers"), ("kp.real", "only"),
                       ("zz * kp", "'zz' is not an axis"), ("kp +", "not an arithmetic"), ("'a'", "not a number"),
                       ("True", "not a number")):
        with pytest.raises(ValueError, match=says):
            axis_expressions.parse("Ti", text, ("kp", "ki"))


def test_a_chart_over_a_free_axis_is_the_chart_of_the_parameter_it_gives():
    """drill over (tau, g) with f = 2 g equals drill over (tau, f) at f = 2 g, point for point."""
    taus = chart.Axis("tau", 0.05, 2.0, 6)
    by_let = chart.chart("drill", taus, chart.Axis("g", 0.5, 4.0, 5), method="exact", workers=1, let={"f": "2*g"},
                         **PAPER)
    direct = chart.chart("drill", taus, chart.Axis("f", 1.0, 8.0, 5), method="exact", workers=1, **PAPER)
    np.testing.assert_array_equal(by_let.verdict, direct.verdict)
    np.testing.assert_array_equal(by_let.wrong_side, direct.wrong_side)
    assert by_let.summary()["let"] == "f=2*g" and (by_let.let_values()["f"] == 2 * by_let.y.values[:, None]).all()


def test_bad_let_options_are_one_line_errors(tmp_path):
    base = ("chart", "drill", *[f"{k}={v}" for k, v in PAPER.items()], "--x", "tau:0.1:1:3", "--csv", tmp_path / "c")
    for extra, says in ((("--y", "g:1:2:3", "--let", "f=2*zz"), "--let f: 'zz' is not an axis"),
                        (("--y", "g:1:2:3", "--let", "f=g-2"), "--let f=g-2 at tau = 0.1, g = 1.0: parameter f"),
                        (("--y", "g:1:2:3", "--let", "omega=g"), "--let omega: not a parameter of method exact"),
                        (("--y", "g:1:2:3", "--let", "f"), "--let expects NAME=EXPR"),
                        (("--y", "g:1:2:3"), "axis 'g' is not a parameter of method exact (nor used by a --let"),
                        (("--y", "f:1:2:3", "--let", "mu=f"), "--let mu: mu is given a value as well")):
        done = run_cli(*base, *extra)
        assert done.returncode == 2 and done.stderr.count("\n") == 1 and says in done.stderr, (extra, done.stderr)
        assert not (tmp_path / "c").exists()
