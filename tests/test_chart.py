"""Stability charts (derive.chart), exact charts by continuation (derive.continuation),
sweeps on processes and on a Dask LocalCluster (derive.sweep) and Monte Carlo
robustness (derive.robustness), against independent numerics: the root finder on
matrices from Newton's laws (tests/physics.py), the D-subdivision labels, the 2-DOF
study's argument-principle counts on its own grid, and eigenvalues of the
act-and-wait maps built with scipy's expm."""
import json
import subprocess
import sys

import numpy as np
import physics
import pytest
from conftest import ROOT, run_cli

from derive import chart, continuation, crossings, models, robustness, spectral

PAPER = dict(alpha=1.2546658229829983, beta=0.0, mu=0.011368169126445952)
TAUS = chart.Axis("tau", 0.01, 3.0, 32)
GAINS = chart.Axis("f", 0.05, 12.0, 30)


@pytest.fixture(scope="module")
def drill_chart():
    return chart.chart("drill", TAUS, GAINS, method="exact", workers=2, **PAPER)


def test_exact_chart_equals_the_root_finder_on_a_subgrid(drill_chart):
    assert drill_chart.summary()["undecided"] == 0
    for i in range(0, GAINS.points, 3):
        a0, a1 = physics.delay_dimensionless(**PAPER, f=GAINS.values[i])
        for j in range(0, TAUS.points, 3):
            found = spectral.rightmost(a0, [(a1, TAUS.values[j])], count=1, right_of=0.0)
            assert found.converged
            assert drill_chart.wrong_side[i, j] == found.unstable(), (i, j)
            assert drill_chart.margin[i, j] == pytest.approx(found.abscissa, abs=1e-9)
            assert (drill_chart.verdict[i, j] == chart.STABLE) == (found.abscissa < 0)


@pytest.mark.build
def test_exact_chart_equals_the_d_subdivision_labels(drill_chart):
    from derive.studies.drill import Numerics
    num = Numerics(models.derivation("drill"))
    p = (PAPER["alpha"], PAPER["beta"], PAPER["mu"])
    counts = crossings.unstable_counts(lambda w: num.gain(*p, w), lambda w: num.theta(*p, w),
                                       lambda w, t: float(np.real(num.speed(*p, 1j * w, t))), TAUS.values,
                                       GAINS.values, np.geomspace(1e-3, 1e3, 20001))
    np.testing.assert_array_equal(drill_chart.wrong_side, counts)
    assert counts.max() >= 2 and (counts == 0).any()


@pytest.mark.build
def test_two_dof_exact_chart_equals_the_argument_principle_of_the_study():
    from derive.studies import two_dof_delay as delay_study
    taus, gains = chart.Axis("tau", 0.002, 0.12, 24), chart.Axis("P", -0.8, 2.6, 24)
    found = chart.chart("two_dof_delay", taus, gains, method="exact", workers=1)
    grid_t, grid_p = np.meshgrid(taus.values, gains.values)
    counts = delay_study.Chart(models.derivation("two_dof_delay")).unstable(grid_t.ravel(), grid_p.ravel())
    np.testing.assert_array_equal(found.wrong_side.ravel(), counts)
    assert found.summary()["stable"] > 0



def test_gain_delay_counts_equal_the_unwrapped_phase_count():
    from derive import quasipolynomial
    omegas = np.linspace(0.0, 60.0, 6001)
    lam = 1j * omegas
    d, n = lam**3 + 2 * lam**2 + 3 * lam + 1, 2 * lam + 1
    rng = np.random.default_rng(4)
    taus = np.repeat(rng.uniform(0.0, 3.0, 40), 3)
    gains = rng.uniform(-4.0, 12.0, taus.size)
    found = quasipolynomial.unstable_counts_gain_delay(d, n, taus, gains, omegas, 3)
    expected = [quasipolynomial.unstable_count(d + g * n * np.exp(-lam * t), 3) for t, g in zip(taus, gains)]
    np.testing.assert_array_equal(found, expected)
    assert len(set(found.tolist())) > 2

def test_continuation_tracks_rather_than_rediscretizes():
    a0, a1 = physics.delay_dimensionless(**PAPER, f=2.0)
    taus = np.linspace(0.05, 2.5, 40)
    grid = np.broadcast_to(a0, (3, 40, 3, 3)), np.broadcast_to(a1, (3, 40, 3, 3)), np.broadcast_to(taus, (3, 40))
    found = continuation.track(grid[0], [grid[1]], [grid[2]])
    assert found.decided.all() and found.refreshed.sum() < 8
    for j in range(0, 40, 7):
        assert found.abscissa[2, j] == pytest.approx(spectral.rightmost(a0, [(a1, taus[j])]).abscissa, abs=1e-9)


def _act_and_wait_radius(alpha, p):
    from test_act_and_wait import spectral_radius
    return spectral_radius(alpha, 1.57, p, 2)


def test_map_chart_equals_eigenvalues_of_the_physics_and_draws_the_closed_form():
    alphas, gains = chart.Axis("alpha", 0.02, 0.24, 12), chart.Axis("P", -4.0, 40.0, 12)
    found = chart.chart("act_and_wait", alphas, gains, method="eig", zeta=1.57, K=2, workers=1,
                        boundaries=("boundary_gains",))
    assert found.stats["engine"] == "decider"
    for i, p in enumerate(gains.values):
        for j, a in enumerate(alphas.values):
            rho = _act_and_wait_radius(a, p)
            assert found.margin[i, j] == pytest.approx(rho, rel=1e-8)
            assert (found.verdict[i, j] == chart.STABLE) == (rho < 1)
    name, curves = found.boundaries[0]
    assert name == "boundary_gains" and [c[0] for c in curves] == ["P_fold", "P_flip", "P_hopf", "P_crit"]
    crit = dict((c[0], c[2]) for c in curves)["P_crit"]
    for a, edge in zip(alphas.values[::4], crit[::4]):
        assert _act_and_wait_radius(a, edge * (1 - 1e-7)) < 1 < _act_and_wait_radius(a, edge * (1 + 1e-7))


def test_points_outside_a_requirement_are_marked():
    found = chart.chart("act_and_wait", chart.Axis("alpha", 0.05, 0.1, 3), chart.Axis("K", 1.0, 3.0, 3),
                        method="jury", zeta=1.57, P=1.0, R=2, workers=1)
    assert (found.verdict[:2] == chart.OUTSIDE).all() and (found.verdict[2] != chart.OUTSIDE).all()


@pytest.mark.parametrize("text", ["tau:0:1", "tau:1:0:5", "tau:0:1:1", "tau:a:1:5", ":0:1:5", "tau:0:inf:5"])
def test_bad_axes_are_refused(text):
    with pytest.raises(ValueError, match="axis"):
        chart.Axis.parse(text)


def test_bad_chart_requests_name_the_problem():
    with pytest.raises(ValueError, match="not a parameter"):
        chart.chart("drill", chart.Axis("omega", 1, 2, 3), GAINS, method="exact", **PAPER)
    with pytest.raises(ValueError, match="outside its domain"):
        chart.chart("drill", chart.Axis("tau", -1, 2, 3), GAINS, method="exact", **PAPER)
    with pytest.raises(ValueError, match="is an axis"):
        chart.chart("drill", TAUS, GAINS, method="exact", f=1.0, **PAPER)
    with pytest.raises(ValueError, match="executor"):
        chart.chart("drill", TAUS, GAINS, method="exact", executor="slurm", **PAPER)


def _cli(*args):
    return run_cli(*args, cwd=ROOT)


def test_chart_command_writes_png_and_csv(tmp_path):
    png, csv = tmp_path / "c.png", tmp_path / "sub" / "c.csv"
    done = _cli("chart", "drill", "alpha=1.0", "beta=0.1", "mu=1.0", "--x", "tau:0.1:2:12", "--y", "f:0.3:12:10",
                "--method", "exact", "-o", str(png), "--csv", str(csv), "--mkdir", "--workers", "1", "--json")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["points"] == 120 and summary["stable"] + summary["unstable"] == 120
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = csv.read_text().splitlines()
    assert lines[0] == "tau,f,verdict,abscissa,wrong_side" and len(lines) == 121
    tau, f, verdict, margin, wrong = lines[1].split(",")
    a0, a1 = physics.delay_dimensionless(alpha=1.0, beta=0.1, mu=1.0, f=float(f))
    assert int(wrong) == spectral.rightmost(a0, [(a1, float(tau))], right_of=0.0).unstable()
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["c.csv", "c.png", "sub"]


@pytest.mark.parametrize("args, message", [
    (["--x", "tau:0.1:2:5", "--y", "f:0:1:5", "alpha=1", "beta=0", "mu=1"], "nothing to write"),
    (["--x", "tau:0.1:2", "--y", "f:0:1:5", "-o", "x.png", "alpha=1", "beta=0", "mu=1"], "axis"),
    (["--x", "tau:0.1:2:5", "--y", "f:0:1:5", "-o", "x.png", "alpha=1", "beta=0", "mu=-1"], "mu"),
    (["--x", "tau:0.1:2:5", "--y", "f:0:1:5", "-o", "x.png", "--boundary", "nope", "alpha=1", "beta=0", "mu=1"],
     "boundary"),
])
def test_chart_command_refuses_bad_input_in_one_line(args, message, tmp_path):
    done = run_cli("chart", "drill", *args, cwd=tmp_path)
    assert done.returncode == 2 and message in done.stderr and len(done.stderr.splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_robustness_share_is_reproducible_and_bracketed():
    tolerances = {"k": 0.1, "m": 0.05}
    gain = chart.Axis("P", 1.1, 1.5, 3)
    first = robustness.stable_share("two_dof_delay", tolerances, 60, gain, tau=0.087, workers=2)
    again = robustness.stable_share("two_dof_delay", tolerances, 60, gain, tau=0.087, workers=1)
    assert first == again
    for row in first["rows"]:
        assert row["stable"] + row["unstable"] + row["undecided"] + row["outside"] == 60
        low, high = row["interval"]
        assert low <= row["share"] <= high
    nominal = robustness.stable_share("two_dof_delay", {"k": 0.0}, 5, gain, tau=0.087, workers=1)
    for row in nominal["rows"]:
        from derive import api
        verdict = api.stability("two_dof_delay", method="exact", tau=0.087, P=row["P"]).stable
        assert row["share"] == (1.0 if verdict else 0.0)


def test_robustness_refuses_bad_tolerances():
    with pytest.raises(ValueError, match="tolerance"):
        robustness.parse_tolerance("k=-5%")
    with pytest.raises(ValueError, match="domain"):
        robustness.stable_share("two_dof_delay", {"k": 1.5}, 10, tau=0.087, P=1.4)
    with pytest.raises(ValueError, match="not a parameter"):
        robustness.stable_share("two_dof_delay", {"zz": 0.1}, 10, tau=0.087, P=1.4)


@pytest.mark.slow
def test_dask_executor_gives_the_local_results():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        address = cluster.scheduler_address
        taus, gains = chart.Axis("tau", 0.05, 2.0, 16), chart.Axis("f", 0.3, 10.0, 10)
        on_dask = chart.chart("drill", taus, gains, method="exact", executor="dask", scheduler=address, **PAPER)
        share = robustness.stable_share("drill", {"alpha": 0.2}, 70, chart.Axis("f", 0.2, 2.0, 3), method="exact",
                                        executor="dask", scheduler=address, tau=0.3, **PAPER)
    local = chart.chart("drill", taus, gains, method="exact", workers=2, **PAPER)
    for name in ("verdict", "margin", "wrong_side"):
        np.testing.assert_array_equal(getattr(on_dask, name), getattr(local, name))
    assert share == robustness.stable_share("drill", {"alpha": 0.2}, 70, chart.Axis("f", 0.2, 2.0, 3),
                                            method="exact", workers=2, tau=0.3, **PAPER)


def test_sweeps_load_dask_only_for_the_dask_executor():
    code = ("import sys\nimport derive.chart, derive.robustness, derive.bench\n"
            "print(sorted(m for m in ('dask', 'distributed') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
