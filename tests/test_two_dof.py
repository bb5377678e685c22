"""The 2-DOF force control models (Tóth, Stépán) against independent numerics written
from Newton's laws in the physical coordinates (tests/two_dof_physics.py): scipy's
generalized eigenproblem, numpy determinants on the imaginary axis, Chebyshev
collocation of the DDE's generator, scipy expm of the ZOH-augmented system, numpy
eigenvalues, and time-domain simulations (RK4 with a history buffer for the delay,
RK4 between samples with the held force for the sampling)."""
import math

import numpy as np
import pytest
import two_dof_physics as tp
from scipy.optimize import fsolve

from derive import api, models, studies
from derive.decide import Undecided
from derive.models import two_dof_sampled
from derive.studies import two_dof_delay as delay_study
from derive.studies import two_dof_sampled as sampled_study
from derive.symbolic import errata

BACKENDS = ("python", "c", "casadi")
RNG_SEED = 20261214


def random_physical(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield {name: value * float(rng.uniform(0.3, 3.0)) for name, value in tp.PAPER.items()}


def matrix(out, name, n):
    return np.array([[out[f"{name}[{i},{j}]"] for j in range(n)] for i in range(n)])


# ---------------------------------------------------------------- modal form (13)-(16)

@pytest.mark.parametrize("backend", BACKENDS)
def test_modal_parameters_are_the_modes_of_the_physics(backend):
    for point in [tp.PAPER, *random_physical(40, 1)]:
        out = api.evaluate("two_dof_delay", "modal_parameters", backend=backend, **point)
        omega, phi = tp.modes(**point)
        phi = phi * np.sign(phi[0])                      # workpiece component > 0, as in (13)
        assert [out["omega_n1"], out["omega_n2"]] == pytest.approx(omega, rel=1e-11)
        d = 1 / (math.sqrt(point["M"]) * np.abs(phi[1]))
        assert [out["d1"], out["d2"]] == pytest.approx(d, rel=1e-11)
        b = np.array([[0.0, 0.0], [-point["ks"], point["ks"]]])
        np.testing.assert_allclose(matrix(out, "R", 2), phi.T @ b @ phi, rtol=1e-10)


def test_modal_values_of_the_paper():
    out = api.evaluate("two_dof_sampled", "modal_parameters")      # defaults (15)
    assert round(out["omega_n1"], 3) == 57.097 and round(out["omega_n2"], 3) == 553.841
    assert round(out["d1"], 4) == 1.0113 and round(out["d2"], 4) == 6.7102


def test_parameter_defaults_and_overrides():
    default = api.evaluate("two_dof_delay", "modal_parameters")
    same = api.evaluate("two_dof_delay", "modal_parameters", **tp.PAPER)
    assert default == same
    heavier = api.evaluate("two_dof_delay", "modal_parameters", M=200.0)
    assert heavier["omega_n1"] != default["omega_n1"]
    with pytest.raises(ValueError, match="missing parameter tau"):
        api.evaluate("two_dof_sampled", "map_matrix", P=0.5)
    with pytest.raises(ValueError, match="parameter ks"):
        api.evaluate("two_dof_sampled", "map_matrix", tau=0.01, P=0.5, ks=-1.0)


# ---------------------------------------------------------------- D-subdivision (18)-(20)

@pytest.mark.parametrize("backend", BACKENDS)
def test_d_subdivision_points_are_roots_on_the_imaginary_axis(backend):
    rng = np.random.default_rng(2)
    checked = 0
    for point in [tp.PAPER, *random_physical(10, 3)]:
        asymptote = math.sqrt(point["k"] / point["m"])
        for _ in range(20):
            n = int(rng.integers(1, 30))
            omega = float(rng.uniform(1.0, 1500.0))
            if abs(omega - asymptote) < 1e-3 * asymptote:
                continue
            out = api.evaluate("two_dof_delay", "d_subdivision", backend=backend, n=n, omega=omega, **point)
            value = tp.charfun(1j * omega, out["tau"], out["P"], **point)
            scale = abs(tp.charfun(1j * omega, out["tau"], 1.0, **point)) + abs(
                point["ks"] * (point["k"] - point["m"] * omega**2) * (out["P"] - 1))
            assert abs(value) < 1e-9 * scale, (n, omega, out)
            checked += 1
    assert checked > 150


def test_roots_found_on_the_imaginary_axis_lie_on_the_curves():
    """Solve Re D(iω) = Im D(iω) = 0 for (ω, P) at fixed τ by fsolve (no formula used),
    then find the curve index n = ωτ/π and the curve gain at ω."""
    found = 0
    for tau in (0.003, 0.02, 0.05, 0.09):
        for omega0 in np.linspace(20, 900, 23):
            for p0 in (-0.5, 0.5, 1.5, 3.0):
                def equations(v):
                    value = tp.charfun(1j * v[0], tau, v[1], **tp.PAPER) / 1e12
                    return [value.real, value.imag]
                (omega, p), info, ok, _ = fsolve(equations, [omega0, p0], full_output=True, xtol=1e-13)
                if ok != 1 or omega <= 1 or abs(p - 1) < 1e-6 or np.max(np.abs(equations([omega, p]))) > 1e-9:
                    continue
                n = omega * tau / math.pi
                assert abs(n - round(n)) < 1e-7, (tau, omega, p)
                curve = api.evaluate("two_dof_delay", "d_subdivision", n=int(round(n)), omega=omega)
                assert curve["tau"] == pytest.approx(tau, rel=1e-9)
                assert curve["P"] == pytest.approx(p, rel=1e-7, abs=1e-9)
                found += 1
    assert found > 40


def test_zeros_and_asymptote_of_the_curves():
    modal = api.evaluate("two_dof_delay", "modal_parameters")
    for n in (1, 2, 5):
        for w in (modal["omega_n1"], modal["omega_n2"]):
            assert api.evaluate("two_dof_delay", "d_subdivision", n=n, omega=w)["P"] == pytest.approx(1, abs=1e-9)
        asymptote = math.sqrt(tp.PAPER["k"] / tp.PAPER["m"])
        near = [api.evaluate("two_dof_delay", "d_subdivision", n=n, omega=asymptote * (1 + s))["P"]
                for s in (-1e-6, 1e-6)]
        assert min(abs(p) for p in near) > 1e4 and near[0] * near[1] < 0
    with pytest.raises(ValueError, match="asymptote"):
        api.evaluate("two_dof_delay", "d_subdivision", n=1, omega=2.0, m=1.0, k=4.0)
    with pytest.raises(ValueError, match="n integer"):
        api.evaluate("two_dof_delay", "d_subdivision", n=1.5, omega=100.0)


# ---------------------------------------------------------------- stability of the delay case

def rightmost(tau, p):
    """Largest real part of the characteristic roots (collocation, nodes growing with τ)."""
    roots = tp.generator_roots(tau, p, **tp.PAPER, nodes=16 + int(450 * tau))
    return roots.real.max()


def test_no_delay_is_marginal_for_positive_gain():
    """(17): at τ = 0 every P > 0 gives roots on the imaginary axis, P < 0 a positive root."""
    for p in (0.1, 0.5, 1.0, 2.0, 10.0):
        roots = tp.generator_roots(0.0, p, **tp.PAPER)
        assert np.abs(roots.real).max() < 1e-9 * np.abs(roots).max()
    assert rightmost(0.0, -0.2) > 1


@pytest.mark.build
def test_chart_labels_match_the_collocated_roots():
    """The labels of Fig. 2 (argument principle between the exact boundaries) against
    the rightmost root of an independent collocation, at seeded random points."""
    chart = delay_study.Chart(models.derivation("two_dof_delay"))
    rng = np.random.default_rng(RNG_SEED)
    taus = rng.uniform(0.001, delay_study.TAU_MAX, 20)
    gains = rng.uniform(*delay_study.P_RANGE, 20)
    counts = chart.unstable(taus, gains)
    checked = 0
    for tau, p, count in zip(taus, gains, counts):
        top = rightmost(tau, p)
        if abs(top) < 1e-3:
            continue
        assert (count == 0) == (top < 0), (tau, p, count, top)
        checked += 1
    assert checked > 14


def check_band_rule(bands, probe):
    """3.2: bands bounded by nπ/ω_n1, nπ/ω_n2; every second band holds a stable region,
    next to P = 1: below after an even number of nπ/ω_n1, above after an odd number;
    the other bands hold none. Checked at mid-band by collocation."""
    modal = api.evaluate("two_dof_delay", "modal_parameters")
    w1, w2 = modal["omega_n1"], modal["omega_n2"]
    edges = sorted({j * math.pi / w for w in (w1, w2) for j in range(0, 40)})
    for a, b in list(zip(edges[:-1], edges[1:]))[bands]:
        tau = 0.5 * (a + b)
        s1, s2 = np.sign(math.sin(w1 * tau)), np.sign(math.sin(w2 * tau))
        stable = [p for p in probe if rightmost(tau, p) < 0]
        if s1 != s2:
            assert stable == [], (a, b, stable)
        elif s1 > 0:
            assert 0.995 in stable and all(0 < p < 1 for p in stable), (a, b, stable)
        else:
            assert 1.005 in stable and all(p > 1 for p in stable), (a, b, stable)


@pytest.mark.slow
def test_band_rule_in_the_bands_around_the_first_omega_n1_crossing():
    check_band_rule(slice(7, 12), [-0.3, 0.5, 0.995, 1.005, 1.3])


@pytest.mark.slow
def test_band_rule_over_many_bands():
    check_band_rule(slice(0, 30), [-0.3, 0.3, 0.8, 0.995, 1.005, 1.2, 1.5, 2.5])


@pytest.mark.build
def test_band_table_of_the_report_agrees_with_the_rule():
    table = studies.study("two_dof_delay").table("bands")
    assert all(row[-1] for row in table.rows) and len(table.rows) > 40


# DDE points: (tau, P) with tau a multiple of the step; the chart says stable or not.
DDE_POINTS = [(0.003, 0.5, True), (0.003, 1.3, False), (0.008, 0.5, False), (0.087, 1.4, True),
              (0.06, 1.2, False), (0.003, -0.2, False), (0.12, 0.5, False), (0.0048, 0.3, True)]


@pytest.mark.build
def test_dde_simulation_grows_where_the_chart_says_unstable():
    chart = delay_study.Chart(models.derivation("two_dof_delay"))
    taus, gains, expected = (np.array(v) for v in zip(*DDE_POINTS))
    assert list(chart.unstable(taus, gains) == 0) == list(expected)
    norms = tp.simulate_dde(taus, gains, duration=3.0, step=1e-4, **tp.PAPER)
    window = norms.shape[0] // 6
    first, last = norms[:window].max(axis=0), norms[-window:].max(axis=0)
    for (tau, p, stable), a, b in zip(DDE_POINTS, first, last):
        ratio = b / a
        assert (ratio < 0.2) if stable else (ratio > 5), (tau, p, ratio)


# ---------------------------------------------------------------- sampled map (21)-(26)

def generated_map(backend, tau, p, **physical):
    return matrix(api.evaluate("two_dof_sampled", "map_matrix", backend=backend, tau=tau, P=p, **physical), "A", 6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_map_has_the_multipliers_of_the_zoh_discretization(backend):
    rng = np.random.default_rng(4)
    for point in [tp.PAPER, *random_physical(15, 5)]:
        for _ in range(5):
            tau, p = float(rng.uniform(1e-4, 0.1)), float(rng.uniform(-1, 3))
            a = generated_map(backend, tau, p, **point)
            b = tp.zoh_map(tau, p, **point)
            np.testing.assert_allclose(np.poly(a), np.poly(b), rtol=1e-8, atol=1e-8)


def test_map_equals_the_zoh_discretization_in_modal_coordinates():
    """Entry by entry: with x = Φ ξ (modes from scipy) the expm map in (x_m, x, x')
    is the generated A in (a, ξ, ξ') after the change of coordinates."""
    omega, phi = tp.modes(**tp.PAPER)
    phi = phi * np.sign(phi[0])
    for tau, p in ((0.002, 0.5), (0.03, 1.4), (0.09, -0.3)):
        b = tp.zoh_map(tau, p, **tp.PAPER)
        r = phi.T @ np.array([[0.0, 0.0], [-tp.PAPER["ks"], tp.PAPER["ks"]]]) @ phi
        # a_j = (1 − P) R ξ(t_{j−1}) and x_m = Φ ξ(t_{j−1}).
        t = np.zeros((6, 6))
        t[:2, :2] = (1 - p) * r @ np.linalg.inv(phi)
        t[2:4, 2:4] = np.linalg.inv(phi)
        t[4:, 4:] = np.linalg.inv(phi)
        np.testing.assert_allclose(generated_map("python", tau, p) @ t, t @ b, atol=1e-9)


@pytest.mark.build
def test_printed_map_gives_wrong_multipliers():
    """The printed (26) (rows 1–2 with (P − 1) on the diagonal of R, row 5 read without
    its spurious zero) does not have the multipliers of the ZOH discretization."""
    d = models.derivation("two_dof_sampled")
    printed = [errata.parse(p.text, d.notation) for p in two_dof_sampled.PRINTED if p.key.startswith("A_row")]
    printed[4] = printed[4][:4] + printed[4][5:]
    modal = api.evaluate("two_dof_sampled", "modal_parameters")
    values = {d.notation[k]: modal[k] for k in ("omega_n1", "omega_n2", "d1", "d2")}
    for tau, p in ((0.002, 0.5), (0.05, 1.3)):
        values.update({d.notation["tau"]: tau, d.notation["P"]: p})
        a = np.array([[float(e.subs(values)) for e in row] for row in printed])
        truth = np.abs(np.linalg.eigvals(tp.zoh_map(tau, p, **tp.PAPER))).max()
        assert abs(np.abs(np.linalg.eigvals(a)).max() - truth) > 1e-3
        np.testing.assert_allclose(np.poly(generated_map("python", tau, p)), np.poly(tp.zoh_map(tau, p, **tp.PAPER)),
                                   atol=1e-9)


def _map_stable(backend: str, **point):
    """1.0, 0.0 or None (undecided: C status FORCESTAB_EUNDECIDED, Python Undecided, CasADi NaN)."""
    try:
        value = api.evaluate("two_dof_sampled", "map_stable", backend=backend, **point)["stable"]
    except Undecided:
        return None
    return None if math.isnan(value) else value


@pytest.mark.slow
@pytest.mark.parametrize("backend", BACKENDS)
def test_schur_cohn_test_equals_numpy_eigenvalues_on_a_grid(backend):
    """Every decided verdict is right; undecided only close to the boundary."""
    taus = np.linspace(5e-4, 0.12, 25)
    gains = np.linspace(-0.6, 2.6, 21)
    checked = 0
    for tau in taus:
        for p in gains:
            rho = np.abs(np.linalg.eigvals(tp.zoh_map(tau, p, **tp.PAPER))).max()
            if abs(rho - 1) < 1e-9:
                continue
            stable = _map_stable(backend, tau=tau, P=p)
            if stable is None:
                assert abs(rho - 1) < 1e-3, (tau, p, rho)
                continue
            assert stable == (1.0 if rho < 1 else 0.0), (tau, p, rho, stable)
            checked += 1
    assert checked > 400


def test_schur_cohn_test_on_random_physical_parameters():
    rng = np.random.default_rng(6)
    decided = 0
    for point in random_physical(60, 7):
        tau, p = float(rng.uniform(1e-4, 0.1)), float(rng.uniform(-0.5, 2.5))
        rho = np.abs(np.linalg.eigvals(tp.zoh_map(tau, p, **point))).max()
        if abs(rho - 1) > 1e-9:
            stable = _map_stable("c", tau=tau, P=p, **point)
            if stable is not None:
                decided += 1
                assert stable == (rho < 1)
    assert decided > 30


def test_schur_cohn_test_is_defined_on_the_boundaries():
    """P = 1 puts every multiplier on the unit circle (a reflection coefficient exactly
    ±1): the normalized test evaluates without dividing by zero and never says stable."""
    for backend in BACKENDS:
        for tau in (0.001, 0.05):
            assert _map_stable(backend, tau=tau, P=1.0) in (0.0, None)


@pytest.mark.slow
def test_stability_methods_and_intervals_of_the_sampled_case():
    for tau, p in ((0.002, 0.5), (0.002, 1.3), (0.051, 1.3), (0.006, 0.5)):
        rho = np.abs(np.linalg.eigvals(tp.zoh_map(tau, p, **tp.PAPER))).max()
        for method in ("map", "schur"):
            verdict = api.stability("two_dof_sampled", method=method, tau=tau, P=p)
            assert verdict.stable in (rho < 1, None)
            assert verdict.spectral_radius == pytest.approx(rho, rel=1e-9)
    # Above P = 1: the stable interval of the sampled chart at tau = 0.051 (edges known to
    # the width of their undecided bands, api.EDGE_BAND).
    found = api.stable_intervals("two_dof_sampled", "P", -1.0, 3.0, method="schur", tau=0.051)
    assert len(found) == 1 and found[0][0] == pytest.approx(1.0, abs=1e-3) and 1.3 < found[0][1] < 1.6
    small = api.stable_intervals("two_dof_sampled", "P", -1.0, 3.0, method="schur", tau=0.002)
    # the eigenvalue method decides where its double bounds cannot on the generated map evaluated
    # in ball arithmetic (issue 26; it was undecided over most of the range): the interval of schur
    by_map = api.stable_intervals("two_dof_sampled", "P", -1.0, 3.0, method="map", tau=0.002)
    assert len(by_map) == 1
    assert by_map[0][0] == pytest.approx(small[0][0], abs=1e-3) and by_map[0][1] == pytest.approx(small[0][1], abs=1e-3)
    assert len(small) == 1 and small[0][0] == pytest.approx(0.0, abs=1e-3)
    assert small[0][1] == pytest.approx(1.0, abs=1e-3)
    for lo, hi in found.intervals + small.intervals:
        for g in np.linspace(lo, hi, 7)[1:-1]:
            tau = 0.051 if (lo, hi) in found else 0.002
            assert np.abs(np.linalg.eigvals(tp.zoh_map(tau, g, **tp.PAPER))).max() < 1


@pytest.mark.build
def test_sampled_chart_labels_equal_the_spectral_radius():
    chart = sampled_study.Chart(models.derivation("two_dof_sampled"))
    rng = np.random.default_rng(RNG_SEED)
    taus = rng.uniform(1e-4, sampled_study.TAU_MAX, 150)
    gains = rng.uniform(*sampled_study.P_RANGE, 150)
    labels = chart.stable(taus, gains)
    agree = 0
    for tau, p, label in zip(taus, gains, labels):
        rho = np.abs(np.linalg.eigvals(tp.zoh_map(tau, p, **tp.PAPER))).max()
        if label:  # a stable cell is decided stable: never wrong
            assert rho < 1, (tau, p, rho)
        agree += label == (rho < 1)
    assert agree >= 0.9 * len(labels)  # undecided cells (close to the boundary) are left unshaded


# (tau, P, periods): the chart's verdict checked by simulating the sampled loop.
ZOH_POINTS = [(0.002, 0.5, 1500), (0.002, 1.3, 1500), (0.006, 0.5, 500), (0.051, 1.3, 400),
              (0.07, 1.3, 100), (0.09, 0.5, 1000), (0.01, -0.2, 100), (0.035, 0.5, 100)]


@pytest.mark.slow
@pytest.mark.parametrize("tau, p, periods", ZOH_POINTS)
def test_zoh_simulation_grows_where_the_chart_says_unstable(tau, p, periods):
    stable = _map_stable("python", tau=tau, P=p)
    assert stable is not None, "decided at the points of the chart"
    norms = tp.simulate_zoh(tau, p, periods, **tp.PAPER)
    window = periods // 6
    ratio = norms[-window:].max() / norms[:window].max()
    assert (ratio < 0.2) if stable else (ratio > 5), (tau, p, ratio)


# ---------------------------------------------------------------- the exact delay engine (derive.spectral)

SPECTRAL_POINTS = [(0.003, 0.5), (0.003, 1.3), (0.008, 0.5), (0.03, -0.2), (0.087, 1.4), (0.06, 1.2)]


@pytest.mark.build
def test_chart_labels_match_the_exact_delay_engine():
    chart = delay_study.Chart(models.derivation("two_dof_delay"))
    taus, gains = (np.array(v) for v in zip(*SPECTRAL_POINTS))
    counts = chart.unstable(taus, gains)
    for (tau, p), count in zip(SPECTRAL_POINTS, counts):
        verdict = api.stability("two_dof_delay", method="exact", tau=tau, P=p)
        assert verdict.converged
        assert verdict.stable == (count == 0), (tau, p, count, verdict.abscissa)
        assert sum(r[0] > 0 for r in verdict.roots) == count, (tau, p, count, verdict.roots)
        assert verdict.abscissa == pytest.approx(rightmost(tau, p), abs=1e-6)


@pytest.mark.slow
def test_stable_interval_above_one_ends_on_a_d_subdivision_curve():
    """At τ = 0.087 the exact method finds one stable interval (1, P*) in P; P* is the
    gain of a D-subdivision curve (19)–(20) at this delay."""
    tau = 0.087
    found = api.stable_intervals("two_dof_delay", "P", -0.5, 2.5, method="exact", samples=31, tau=tau)
    assert len(found) == 1 and found[0][0] == pytest.approx(1.0, abs=1e-7)
    edge = found[0][1]
    curves = [api.evaluate("two_dof_delay", "d_subdivision", n=n, omega=n * math.pi / tau)["P"] for n in range(1, 60)]
    assert min(abs(c - edge) for c in curves) < 1e-7
