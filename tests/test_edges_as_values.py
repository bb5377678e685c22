"""Edges as values (derive.edges): a critical gain is its crossing condition solved to
the last digits, with an enclosure that decided verdicts prove, checked against
50-digit roots (mpmath) of the generated characteristic polynomial on both sides; the
exact method's edge and the generated exact crossing function print the same number (the README robot, by the
command line in this process)."""
import mpmath
import pytest
from conftest import run_cli

from derive import api, edges

mpmath.mp.dps = 50

LAG = dict(alpha=1.356, beta=0.0, mu=1.489, f=0.563, v=2.230, tau=0.4296)
ROBOT = dict(m1=2, k=8e3, T=0.015, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)


def _abscissa(s: float) -> mpmath.mpf:
    """The largest real part of the 50-digit roots of the lag model's generated polynomial at s."""
    out = api.evaluate("cooperating", "charpoly", s=s, **LAG)
    coeffs = [mpmath.mpf(out[f"a{i}"]) for i in range(9)]
    return max(mpmath.re(z) for z in mpmath.polyroots(coeffs, maxsteps=400, extraprec=300))


@pytest.mark.slow  # the approximation's exact edge beside it: the exact engine's search
def test_the_cooperating_lag_edge_is_a_value_to_1e_12():
    found = api.critical_gain("cooperating", "s", method="lag", **LAG)
    lo, hi = found.enclosure
    assert lo <= found.critical <= hi
    assert (hi - lo) / found.critical <= 1e-12
    assert _abscissa(lo) < 0 < _abscissa(hi)


@pytest.mark.slow  # two searches by the exact delay engine
def test_the_exact_edge_is_the_generated_crossing_functions_number():
    exact = api.evaluate("drill", "kF_star_exact", **ROBOT)["kF_star_exact"]
    found = api.critical_gain("drill", "kF", method="exact", **ROBOT)
    lo, hi = found.enclosure  # the crossing proven (derive.edge_proof): kF_star_exact within its declared 1e-9
    assert lo <= found.critical <= hi and (hi - lo) <= 1e-12 * found.critical
    assert abs(found.critical - exact) <= 1e-9 * exact
    printed = run_cli("critical", "drill", "kF", "--method", "exact", *(f"{k}={v}" for k, v in ROBOT.items()))
    assert printed.returncode == 0
    assert f"kF = {found.critical!r}" in printed.stdout


def _printed(text: str, key: str) -> str:
    return next(line for line in text.splitlines() if line.startswith(f"{key} = ")).split(" = ", 1)[1]


def test_critical_and_kF_star_exact_print_the_same_kF_at_the_readme_robot():
    """Issue 26: kF_star_exact, polished on its coefficients and delay in double-double, lies inside the
    proven enclosure, so `critical` takes it as the edge's value and both print the same digits (equal
    printing holds where the crossing function lies inside the enclosure, about ±5 ulps here: both are within
    a few ulps of the 50-digit edge, neither is proven correctly rounded)."""
    args = [f"{k}={v}" for k, v in ROBOT.items()]
    critical = run_cli("critical", "drill", "kF", *args)
    evaluated = run_cli("eval", "drill", "kF_star_exact", *args)
    assert critical.returncode == 0 and evaluated.returncode == 0, critical.stderr + evaluated.stderr
    kf = _printed(critical.stdout, "kF")
    assert kf == _printed(evaluated.stdout, "kF_star_exact")
    assert _printed(critical.stdout, "edge") == "kF_star_exact"
    lo, hi = (float(x) for x in _printed(critical.stdout, "enclosure").strip("[]").split(","))
    assert lo <= float(kf) <= hi


@pytest.mark.parametrize("stable, unstable", [(0.0, 3.0), (3.0, 0.0)])
def test_refine_finds_the_zero_and_proves_it(stable, unstable):
    edge = 2 ** 0.5
    found = edges.refine(lambda g: g < edge if stable < unstable else g > edge,
                         lambda g: (edge - g) if stable < unstable else (g - edge), stable, unstable)
    assert found.lo < edge < found.hi and found.width <= 1e-12
    assert abs(found.value - edge) <= 4e-16 * edge


def test_an_unconfirmed_value_gives_way_to_the_margin_zero():
    edge = 2 ** 0.5
    found = edges.refine(lambda g: g < edge, lambda g: edge - g, 0.0, 3.0, value=1.3)
    assert abs(found.value - edge) <= 4e-16 * edge


@pytest.mark.slow  # the approximation's exact reference beside it
def test_a_stable_intervals_edge_is_the_same_value_with_its_proof():
    found = api.stable_intervals("cooperating", "s", 1e-6, 30.0, method="lag", **LAG)
    (lo, hi), = found.enclosures
    edge = found[0][1]
    assert lo <= edge <= hi and (hi - lo) / edge <= 1e-12
    assert _abscissa(lo) < 0 < _abscissa(hi)
