"""Trustworthy verdicts: the four classes of wrong answers found by fuzzing the code
before the trust work, each at the points where it was wrong (every test here fails on
that code), and the contract around them — three verdicts, exit code 3, refusal
outside the accurate domain, no traceback from finite input."""
from __future__ import annotations

import ctypes
import math

import mpmath
import numpy as np
import pytest
from conftest import ROOT, run_cli

from derive import api, decide, models, runtime
from derive.decide import Undecided
from derive.pipeline import reference

# ---------------------------------------------------------------- class 1: Schur–Cohn in double

# Physical parameters inside the accurate domain of two_dof_sampled where the fraction-free
# Schur–Cohn determinants said "stable" although the spectral radius of the map exceeds 1.
SCHUR_POINTS = [
    dict(tau=0.00018319547526452035, P=-0.3024668497769065, m=809.9840463574776, M=1458.8559370017892,
         k=146890.67716316358, ks=269237.39219451963),
    dict(tau=0.00014466380078954902, P=-0.9458531872000107, m=254.9432246950351, M=993.828741463815,
         k=3411506.042669114, ks=33827.738436187035),
    dict(tau=0.0005521123247016514, P=-0.9131036999880555, m=520.1068407502819, M=2662.441243885872,
         k=164053.15603555198, ks=5204.406668222507),
    dict(tau=0.0016286318042170423, P=-0.3713042856871578, m=888.8400382660645, M=6720.445794474032,
         k=5356.82047016646, ks=5914.333742166776),
]


def _spectral_radius_50_digits(point: dict) -> float:
    derivation = models.derivation("two_dof_sampled")
    values = reference.Reference(derivation, derivation.function("map_matrix"))(point)
    roots = reference.reference_roots("map", values["A"])
    return float(max(abs(z) for z in roots))


@pytest.mark.build
@pytest.mark.parametrize("point", SCHUR_POINTS, ids=range(len(SCHUR_POINTS)))
def test_schur_cohn_never_calls_an_unstable_map_stable(point):
    assert _spectral_radius_50_digits(point) > 1.0001
    for backend in ("python", "c", "casadi"):
        try:
            stable = api.evaluate("two_dof_sampled", "map_stable", backend=backend, **point)["stable"]
        except Undecided:
            continue
        assert stable == 0.0 or math.isnan(stable), (backend, stable)
    assert api.stability("two_dof_sampled", method="schur", **point).stable is not True
    assert api.stability("two_dof_sampled", method="map", **point).stable is not True


def test_schur_cohn_margins_stay_of_order_one():
    """The normalized margins 1 - k_i^2 lie in (-inf, 1] (no growth like degree 2^i), also
    where the fraction-free determinants had fallen to 1e-70."""
    decided = 0
    for point in SCHUR_POINTS + [dict(tau=0.01, P=0.5), dict(tau=0.051, P=1.3)]:
        try:
            out = api.evaluate("two_dof_sampled", "map_stable", **point)
        except Undecided:
            continue
        decided += 1
        margins = [v for k, v in out.items() if k.startswith("margin") and not math.isnan(v)]
        assert margins and all(m <= 1.0 for m in margins), out
        assert max(abs(m) for m in margins) > 1e-3, out
    assert decided >= 2


# ---------------------------------------------------------------- class 2: cancellation in f*

@pytest.mark.build
@pytest.mark.parametrize("alpha", [1e5, 1e6, 1e8, 3e8, 1e9])
def test_fstar_has_no_cancellation_for_large_alpha(alpha):
    point = dict(alpha=alpha, beta=0.0, mu=0.3, tau=0.1)
    derivation = models.derivation("drill")
    exact = reference.Reference(derivation, derivation.function("fstar"))(point)["fstar"][0]
    assert mpmath.isfinite(exact)
    for backend in ("python", "c", "casadi"):
        value = api.evaluate("drill", "fstar", backend=backend, **point)["fstar"]
        assert math.isfinite(value) and abs(value - exact) <= 1e-13 * abs(exact), (backend, value, float(exact))


@pytest.mark.build
def test_fstar_is_on_the_stable_side_at_alpha_1e5():
    """P4 at 50 digits has its roots left of the axis just below the returned f* and one
    pair right of it just above (where the old f* was already unstable)."""
    point = dict(alpha=1e5, beta=0.0, mu=0.3, tau=0.1)
    fstar = api.evaluate("drill", "fstar", **point)["fstar"]
    derivation = models.derivation("drill")
    p4 = reference.Reference(derivation, derivation.function("charpoly"))
    for factor, stable in ((1 - 1e-12, True), (1 + 1e-12, False)):
        values = p4({**point, "f": fstar * factor})
        roots = reference.reference_roots("hurwitz", [x for v in values.values() for x in v])
        assert (reference.margin("hurwitz", roots) < 0) == stable, factor


# ---------------------------------------------------------------- class 3: overflow past the accurate range

OVERFLOW = dict(alpha=0.2, zeta=1.57, P=0.0, K=1000.0, R=1.0)


def test_act_and_wait_refuses_outside_its_accurate_domain():
    spec = api.describe("act_and_wait").functions["stable"]
    bound = next(c for c in spec.accuracy.conditions if "2 pi alpha K zeta" in c.text)
    with pytest.raises(ValueError, match="accurate domain.*2 pi alpha K zeta"):
        api.evaluate("act_and_wait", "stable", **OVERFLOW)
    with pytest.raises(ValueError, match="accurate domain"):
        api.evaluate("act_and_wait", "stable", backend="c", **OVERFLOW)
    lib = ctypes.CDLL(str(runtime.compile_c("act_and_wait")))
    fn = lib.forcestab_act_and_wait_stable_double
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double] * 5 + [ctypes.POINTER(ctypes.c_double)]
    out = ctypes.c_double(0.0)
    assert fn(*OVERFLOW.values(), ctypes.byref(out)) == bound.c_status
    assert math.isnan(out.value)
    search = lib.forcestab_act_and_wait_max_stable_P_double
    search.restype = ctypes.c_int
    search.argtypes = [ctypes.c_double] * 4 + [ctypes.POINTER(ctypes.c_double)] * 3
    lo, hi, star = ctypes.c_double(0.0), ctypes.c_double(0.0), ctypes.c_double(0.0)
    status = search(0.2, 1.57, 1000.0, 1.0, ctypes.byref(lo), ctypes.byref(hi), ctypes.byref(star))
    assert status > 0 and math.isnan(lo.value) and math.isnan(hi.value) and math.isnan(star.value)
    with pytest.raises(ValueError, match="accurate domain"):
        runtime._module("python", "act_and_wait").max_stable_P(0.2, 1.57, 1000.0, 1.0)


def test_act_and_wait_stability_outside_the_accurate_domain_is_undecided():
    for method in ("jury", "eig"):
        result = api.stability("act_and_wait", method=method, **OVERFLOW)
        assert result.stable is None and "accurate domain" in result.reason


def test_damped_open_loop_inside_the_accurate_domain_is_stable():
    """At P = 0 the damped oscillator is stable, up to the edge of the accurate domain."""
    k_max = math.floor(350 / (2 * math.pi * 0.2 * 1.57)) - 1
    point = {**OVERFLOW, "K": float(k_max)}
    assert api.evaluate("act_and_wait", "stable", **point)["stable"] == 1.0
    assert api.evaluate("act_and_wait", "stable", backend="c", **point)["stable"] == 1.0


# ---------------------------------------------------------------- class 4: exact without convergence

DRILL = dict(alpha=0.5, beta=0.0, mu=0.3)


@pytest.mark.parametrize("f, tau", [(4.0, 1e6), (4.0, 30.0), (0.0, 1e6)])
def test_exact_never_says_stable_without_converging(f, tau):
    result = api.stability("drill", method="exact", f=f, tau=tau, **DRILL)
    if result.stable is True:
        assert result.converged
    if not result.converged:
        assert result.stable is not True and result.reason


def test_exact_undecided_exits_3_with_the_reason():
    done = run_cli("stability", "drill", "alpha=0.5", "beta=0", "mu=0.3", "f=4", "tau=1e6", "--method", "exact",
                   cwd=ROOT)
    assert done.returncode == 3, done.stderr
    assert "stable = None" in done.stdout
    assert done.stderr.startswith("forcestab: undecided:") and len(done.stderr.splitlines()) == 1
    assert "Traceback" not in done.stderr


@pytest.mark.slow
def test_critical_gain_does_not_rest_on_an_undecided_verdict():
    """At tau = 1e6 the engine cannot resolve the roots near the origin for f > 0 (at f = 0
    the delayed term vanishes and the roots are the eigenvalues of A0, decided): critical_gain
    reports the decided edge f = 0 and where the verdicts became undecided instead of
    searching on "stable" verdicts that did not converge."""
    found = api.critical_gain("drill", "f", method="exact", tau=1e6, **DRILL)
    assert found.critical == 0.0 and 0 < found.undecided_from < found.unstable_at


# ---------------------------------------------------------------- the contract around them

def test_cli_help_states_the_exit_codes():
    done = run_cli("--help", cwd=ROOT)
    assert done.returncode == 0
    assert "3  undecided" in done.stdout and "2  bad input" in done.stdout


@pytest.mark.parametrize("option", ["samples=100", "method=eig", "lo=0", "hi=3"])
def test_options_given_as_parameters_are_one_line_errors(option):
    done = run_cli("intervals", "drill", "f", "--range", "0:20", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1", option,
                   cwd=ROOT)
    assert done.returncode == 2
    assert len(done.stderr.splitlines()) == 1 and "option" in done.stderr and "Traceback" not in done.stderr


def test_samples_flag():
    done = run_cli("intervals", "drill", "f", "--range", "0:20", "--samples", "50", "alpha=0.5", "beta=0", "mu=0.3",
                   "tau=0.1", "--json", cwd=ROOT)
    assert done.returncode == 0, done.stderr
    with pytest.raises(ValueError, match="samples"):
        api.stable_intervals("drill", "f", 0, 20, samples="100", alpha=0.5, beta=0, mu=0.3, tau=0.1)
    with pytest.raises(ValueError, match="samples"):
        api.stable_intervals("drill", "f", 0, 20, samples=1, alpha=0.5, beta=0, mu=0.3, tau=0.1)


def test_stable_intervals_report_the_undecided_part():
    """Past the accurate range of the gain the verdict is undecided: the intervals decided
    so far come with the undecided range, never as an answer."""
    with pytest.raises(Undecided) as caught:
        api.stable_intervals("act_and_wait", "P", 0, 2000, method="jury", alpha=0.05, zeta=1.57, K=2)
    partial = caught.value.partial
    assert partial["intervals"] and partial["undecided"]
    assert partial["undecided"][-1][1] == 2000.0 and partial["undecided"][0][0] <= 1000.0 + 1e-6


# Finite inputs inside each function's domain, with the largest values the domain admits:
# the generated Python gives a result or a ValueError naming the condition, never a traceback.
@pytest.mark.parametrize("model", sorted(runtime.manifest().models))
def test_no_traceback_from_finite_input(model):
    module = runtime._module("python", model)
    for name, spec in runtime.manifest().models[model].functions.items():
        for scale in (1e-300, 1e-30, 1.0, 1e30, 1e300):
            args = []
            for i in spec.inputs:
                value = 2.0 if i.domain == "positive_integer" else scale
                args.append(value)
            try:
                getattr(module, name)(*args)
            except (ValueError, ArithmeticError) as error:
                assert not isinstance(error, (OverflowError, ZeroDivisionError)), (name, scale, error)
                assert "math domain error" not in str(error), (name, scale)


# A nearly defective eigenvalue far from the boundary made the first-order eigenvalue
# bounds (condition number times the perturbation) undecided for stable maps and state
# matrices; the pseudospectrum of the same perturbation decides them.
def test_pseudospectrum_decides_where_a_nearly_defective_eigenvalue_is_far_from_the_boundary():
    jordan = np.array([[0.0, 1e8, 0.0], [1e-30, 0.0, 0.0], [0.0, 0.0, 0.5]])
    roots, bounds = decide.eigenvalue_bounds(jordan, 1e-12)
    assert decide._eigen_decision(roots, bounds, discrete=True).stable is None
    assert decide.boundary_clear(jordan, 1e-12 * np.linalg.norm(jordan), discrete=True) is False
    scaled = np.array([[0.0, 1.0, 0.0], [1e-30, 0.0, 0.0], [0.0, 0.0, 0.5]])
    assert decide._matrix_decision(scaled, 1e-12, discrete=True).stable is True
    assert decide._matrix_decision(scaled - 2.0 * np.eye(3), 1e-12, discrete=False).stable is True
    assert decide._matrix_decision(scaled + 0.6 * np.eye(3), 1e-12, discrete=True).stable is False


@pytest.mark.parametrize("seed", range(20))
def test_pseudospectral_verdicts_equal_50_digit_eigenvalues(seed):
    """Random badly scaled matrices (D A D^-1, D over eight decades) with eigenvalues
    placed on both sides of the boundary: every decided verdict is the verdict of
    50-digit eigenvalues."""
    rng = np.random.default_rng(seed)
    n = 4
    lam = np.concatenate([rng.uniform(-2.0, -0.01, n - 1), [rng.choice([-1.0, 1.0]) * rng.uniform(1e-3, 1.0)]])
    basis = rng.normal(size=(n, n))
    scale = np.diag(10.0 ** rng.uniform(-4, 4, n))
    a = scale @ basis @ np.diag(lam) @ np.linalg.inv(basis) @ np.linalg.inv(scale)
    decision = decide._matrix_decision(a, 1e-12, discrete=False)
    exact = mpmath.eig(mpmath.matrix(a.tolist()))[0]
    if decision.stable is not None:
        assert decision.stable == all(mpmath.re(z) < 0 for z in exact)
