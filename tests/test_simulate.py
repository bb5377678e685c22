"""``simulate`` against independent references: the method of steps against mpmath's
Taylor integration of the same delay equation interval by interval, and against the
closed form of the first interval (mpmath's 50-digit matrix exponential); the decay or
growth rate fitted from the response against the rightmost root (or spectral radius)
of the stability engines, on both sides of the stability boundary; the command line."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from conftest import run_cli

from derive import api, responses

RATE_TOL = 0.02
"""|fitted − root| ≤ RATE_TOL |root| + 1e-4: the fit reads windowed maxima of the last
half, where the second mode has decayed (measured: 0.3 % or better at these points)."""


def test_method_of_steps_against_mpmath_taylor_integration():
    """x' = a x + b x(t − 1), x = 1 before 0: on [0, 1] the closed form, on [1, 2]
    mpmath's Taylor integration with the closed form as the delayed term."""
    a, b = -1.0, -2.0
    first = lambda s: (1 + b / a) * mp.exp(a * s) - b / a  # noqa: E731
    second = mp.odefun(lambda s, y: a * y + b * first(s - 1), 1, first(1))
    t, x, error = responses.delay_response([[a]], [[[b]]], [1.0], [1.0], 2.0, steps=8)
    for when in (0.5, 1.0, 1.5, 2.0):
        i = int(np.argmin(abs(t - when)))
        exact = float(first(when) if when <= 1 else second(when))
        assert abs(x[i, 0] - exact) <= 1.5 * error + 1e-14  # the estimate holds (measured: within 1 %)
    assert error < 1e-7


def test_first_interval_of_the_drill_against_the_matrix_exponential():
    """On [0, τ] the history is constant: x(t) = e^{A0 t} x0 + ∫0^t e^{A0 s} ds A1 x0, exactly."""
    params = dict(alpha=0.5, beta=0.0, mu=0.3, f=2.0)
    out = api.evaluate("drill", "dde_matrices", **params)
    a0 = mp.matrix(3, 3)
    a1 = mp.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            a0[i, j], a1[i, j] = out[f"A0[{i},{j}]"], out[f"A1[{i},{j}]"]
    x0 = mp.matrix([0.2, -0.1, 0.3])
    run = api.simulate("drill", offset={"x1'": 0.2, "- x1 + x2": -0.1, "x2'": 0.3}, duration=0.1, tau=0.1, **params)
    t = 0.1
    big = mp.zeros(6, 6)
    big[:3, :3] = a0
    big[:3, 3:] = mp.eye(3)
    e = mp.expm(big * t)
    exact = e[:3, :3] * x0 + e[:3, 3:] * (a1 * x0)
    assert run.t[-1] == pytest.approx(t)
    assert np.allclose(run.x[-1], [float(v) for v in exact], rtol=0, atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("share", [0.8, 1.2])
def test_drill_rate_beside_the_rightmost_root_on_both_sides(share):
    params = dict(alpha=0.5, beta=0.0, mu=0.3, tau=1.0)
    f = share * api.critical_gain("drill", "f", **params).critical
    root = api.stability("drill", f=f, **params).abscissa
    run = api.simulate("drill", f=f, **params)
    assert (root < 0) == (share < 1)
    assert abs(run.fitted_rate - root) <= RATE_TOL * abs(root) + 1e-4


@pytest.mark.parametrize(("model", "params"), [
    ("two_dof_sampled", dict(P=0.5, tau=0.01)), ("two_dof_sampled", dict(P=1.5, tau=0.01)),
    ("act_and_wait", dict(alpha=0.05, zeta=0.1, P=0.5, K=3, R=1)),
    ("act_and_wait", dict(alpha=0.05, zeta=0.1, P=1.5, K=3, R=1))])
def test_sampled_rate_beside_the_spectral_radius(model, params):
    method = "eig" if model == "act_and_wait" else "map"
    radius = api.stability(model, method=method, **params).spectral_radius
    period = params.get("K", 1)
    root = math.log(radius) / period
    run = api.simulate(model, **params)
    assert run.method == method and run.time_unit == "samples"
    assert abs(run.fitted_rate - root) <= RATE_TOL * abs(root) + 1e-5


def test_a_dimensional_call_gives_seconds():
    robot = dict(m1=2, k=8e3, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)
    verdict = api.stability("drill", kF=0.05, T=0.015, **robot)
    run = api.simulate("drill", kF=0.05, T=0.015, duration=2.0, **robot)
    assert run.time_unit == "s" and run.t[-1] == pytest.approx(2.0, rel=1e-3)
    assert run.root_rate == pytest.approx(verdict.abscissa, rel=1e-9)


def test_bad_input_is_one_line(tmp_path):
    point = ["alpha=0.5", "beta=0", "mu=0.3", "tau=0.1", "f=1"]
    for args, words in ((["--method", "lag"], "no state"), (["--offset", "q=1"], "unknown state"),
                        (["--duration", "-1"], "duration"), (["-o", tmp_path / "no" / "r.png"], "does not exist"),
                        (["--state", "q", "--duration", "1", "--csv", tmp_path / "r.csv"], "not a state")):
        done = run_cli("simulate", "drill", *point, *args)
        assert done.returncode == 2, done.stderr
        assert words in done.stderr and len(done.stderr.strip().splitlines()) == 1


def test_the_command_line_writes_csv(tmp_path):
    done = run_cli("simulate", "two_dof_sampled", "P=0.5", "tau=0.01", "--duration", "50", "--csv", tmp_path / "r.csv")
    assert done.returncode == 0, done.stderr
    assert "fitted_rate = " in done.stdout and "root_rate = " in done.stdout
    assert len((tmp_path / "r.csv").read_text().splitlines()) == 50 * 16 + 2  # 16 points per sample (--inside)


@pytest.mark.slow
def test_the_command_line_writes_csv_and_png(tmp_path):
    done = run_cli("simulate", "two_dof_sampled", "P=0.5", "tau=0.01", "--duration", "200",
                   "--csv", tmp_path / "r.csv", "-o", tmp_path / "r.png", "--state", "xi", "--json")
    assert done.returncode == 0, done.stderr
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == "t [samples],F_contact [N],a_1,a_2,xi,eta,xi',eta'" and len(lines) == 200 * 16 + 2
    assert (tmp_path / "r.png").read_bytes()[:4] == b"\x89PNG"
