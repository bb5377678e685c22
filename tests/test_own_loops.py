"""Own loops engineers run (issue 22): a PI force controller through a continuous delay
(an integrator: a root at λ = 0 for gain 0), a damped two-mass plant under P and PI control,
and certificates that prove what they can (term signs, AM-GM) and leave the rest to a
run-time check. Expected critical gains come from an independent computation: the loop
C(iω) P(iω) e^{−iωT} with P = C (iωI − A)^{-1} B from the state matrices written from
Newton's law (no polynomial of the code under test), a phase scan on a log grid and Newton
refinement at 50 digits in mpmath."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from conftest import ROOT, run_cli

from derive import api, gain_delay, runtime
from derive.symbolic import dsubdivision, transfer
from derive.symbolic.declarations import ModelSpec, Parameter
from derive.symbolic.transfer import tf

EXAMPLES = ROOT / "examples"


# ---------------------------------------------------------------- the independent reference

def one_mass(m, c, k):
    """x = (x, x'), m x'' + c x' + k x = u, F = k x."""
    return [[0, 1], [-k / m, -c / m]], [[0], [1 / m]], [[k, 0]]


def two_mass(m1, m2, ks, cs, ke, ce):
    """x = (x1, x1', x2, x2'): m1 x1'' = u − ks (x1 − x2) − cs (x1' − x2'),
    m2 x2'' = ks (x1 − x2) + cs (x1' − x2') − ke x2 − ce x2', F = ks (x1 − x2)."""
    return ([[0, 1, 0, 0], [-ks / m1, -cs / m1, ks / m1, cs / m1], [0, 0, 0, 1],
             [ks / m2, cs / m2, -(ks + ke) / m2, -(cs + ce) / m2]], [[0], [1 / m1], [0], [0]], [[ks, 0, -ks, 0]])


def reference_critical_gain(plant, controller, T, points=40000):
    """The smallest g > 0 at which 1 + g C1(iω) P(iω) e^{−iωT} = 0 for some ω > 0 (C = g C1):
    sign changes of Im L(iω) where Re L < 0, L = C1 P e^{−iωT}, on a log grid up to 1000 times
    the largest of 1/T and the plant's pole moduli; those whose grid estimate −1/Re L is within
    1.5 times the smallest are refined by mpmath's root finder at 50 digits."""
    a, b, c = (np.array(x, float) for x in plant)
    n = a.shape[0]

    def loop(s):
        resolvent = s[:, None, None] * np.eye(n) - a
        response = (c @ np.linalg.solve(resolvent, np.broadcast_to(b, (len(s), n, 1))))[:, 0, 0]
        return controller(s) * response * np.exp(-s * T)

    with mp.workdps(50):
        am, bm, cm = mp.matrix(plant[0]), mp.matrix(plant[1]), mp.matrix(plant[2])

        def loop50(w):
            s = mp.mpc(0, w)
            return controller(s) * (cm * mp.lu_solve(s * mp.eye(n) - am, bm))[0] * mp.exp(-s * T)

        top = 1e3 * max(1.0 / T, float(max(abs(np.linalg.eigvals(a)))))
        ws = np.logspace(-4, math.log10(top), points)
        values = loop(1j * ws)
        changes = np.nonzero((np.sign(values.imag[:-1]) != np.sign(values.imag[1:])) & (values.real[:-1] < 0))[0]
        rough = -1 / values.real[changes]
        best = mp.inf
        for i in changes[rough <= 1.5 * rough.min()]:
            w = mp.findroot(lambda w: mp.im(loop50(w)), (mp.mpf(ws[i]), mp.mpf(ws[i + 1])), solver="anderson")
            value = loop50(w)
            if mp.re(value) < 0:
                best = min(best, -1 / mp.re(value))
        return float(best)


def p_control(s):
    return 1.0


def pi_control(Ti):
    return lambda s: (Ti * s + 1) / (Ti * s)


# ---------------------------------------------------------------- the symbolic theory (fast)

def _spec(*names, nonnegative=("g", "T")):
    return ModelSpec("loop", "x", "x", tuple(Parameter(n, n, domain="nonnegative" if n in nonnegative else "positive")
                                            for n in names))


def test_a_pi_loop_has_the_integrator_root_and_its_direction_certified():
    spec = _spec("m", "c", "k", "Ti", "g", "T")
    m, c, k, Ti, g = spec.symbols("m", "c", "k", "Ti", "g")
    derivation = transfer.feedback_model(spec, tf([k], [m, c, k]), tf([g * Ti, g], [Ti, 0]), "g", "T")
    form = derivation.gain_delay
    assert form.zeros == 1 and form.lower and not form.real
    assert all(cert.holds for cert in derivation.certificates), [c.claim for c in derivation.certificates if not c.holds]
    assert any("-N(0) / D'(0)" in cert.claim for cert in derivation.certificates)
    assert [x.name for x in derivation.crossings] == ["g_star_exact"]  # no delay margin without the certificate of D


def test_pd_with_a_filter_and_pid_derive_with_their_certificates():
    spec = _spec("m", "c", "k", "Ti", "Td", "Tf", "g", "T")
    m, c, k, Ti, Td, Tf, g = spec.symbols("m", "c", "k", "Ti", "Td", "Tf", "g")
    pid = tf([g * Ti * (Tf + Td), g * (Ti + Tf), g], [Ti * Tf, Ti, 0])  # g (1 + 1/(Ti s) + Td s/(Tf s + 1))
    derivation = transfer.feedback_model(spec, tf([k], [m, c, k]), pid, "g", "T")
    assert derivation.gain_delay.zeros == 1 and all(x.holds for x in derivation.certificates)


def test_the_damped_two_mass_hurwitz_certificate_is_proven_by_am_gm():
    from derive import models
    derivation = models.from_file(EXAMPLES / "force_2mass.py").derive()
    (hurwitz,) = [c for c in derivation.certificates if "Hurwitz" in c.claim]
    assert hurwitz.holds and "AM-GM" in hurwitz.evidence and "Delta3: 1 of 13 terms" in hurwitz.evidence
    assert not derivation.gain_delay.lower


def test_an_unprovable_hurwitz_certificate_becomes_a_run_time_requirement():
    spec = _spec("a", "c", "k", "g", "T")
    a, c, k, g = spec.symbols("a", "c", "k", "g")
    derivation = transfer.feedback_model(spec, tf([k], [1, c - a, k]), tf([g], [1]), "g", "T")
    (hurwitz,) = [x for x in derivation.certificates if "Hurwitz" in x.claim]
    assert not hurwitz.holds and hurwitz.expected_failure == dsubdivision.RUN_TIME
    assert "non-positive" in hurwitz.evidence and derivation.gain_delay.lower
    # checked at run time: the search the generated code embeds, on numbers
    for av, expected_unstable in ((1.0, False), (30.0, True)):
        cv, kv, T = 20.0, 400.0, 0.01
        d, n = (kv, cv - av, 1.0), (kv,)
        p = (kv * kv, (cv - av)**2 - 2 * kv, 1.0)
        form = dict(d=d, r=(0.0,), n=n, m=0, p=p, rho=(0.0,), q=(kv * kv,), real=False)
        _, _, g_plus, _ = gain_delay.nearest_factors([type("F", (), form)], T, lower=True)
        if expected_unstable:
            assert g_plus == 0.0
        else:
            plant = ([[0, 1], [-kv, -(cv - av)]], [[0], [1]], [[kv, 0]])
            assert math.isclose(g_plus, reference_critical_gain(plant, p_control, T), rel_tol=1e-9)


def test_a_double_integrator_is_refused_with_the_reason():
    spec = _spec("m", "g", "T")
    m, g = spec.symbols("m", "g")
    with pytest.raises(ValueError, match="order 2 at lambda = 0"):
        transfer.feedback_model(spec, tf([1], [m, 0, 0]), tf([g, g], [1, 10]), "g", "T")


# ---------------------------------------------------------------- generated examples (build tier)

PLANTS_1 = [dict(m=2.0, c=40.0, k=1e5), dict(m=0.3, c=2.0, k=3e6), dict(m=40.0, c=3e3, k=2e4)]
PLANTS_2 = [dict(m1=2.0, m2=0.5, ks=1e6, cs=20.0, ke=1e5, ce=40.0),
            dict(m1=1.0, m2=3.0, ks=1e5, cs=1.0, ke=1e7, ce=400.0),
            dict(m1=10.0, m2=0.05, ks=1e8, cs=100.0, ke=1e4, ce=1.0)]
DELAYS = (1e-4, 5e-4, 3e-3)


@pytest.fixture(scope="module")
def folders(own_models):
    out = own_models.folders("force_pi", "force_2mass", "force_2mass_pi")
    runtime.use(*out.values())
    yield out
    runtime._EXTRA.clear()
    runtime.clear()


@pytest.mark.build
@pytest.mark.parametrize("plant", PLANTS_1)
@pytest.mark.parametrize("Ti", [0.002, 0.05])
def test_the_pi_loop_gives_the_independent_critical_gain(folders, plant, Ti):
    for T in DELAYS:
        reference = reference_critical_gain(one_mass(**plant), pi_control(Ti), T)
        for backend in ("python", "c"):
            got = api.evaluate("force_pi", "kp_star_exact", backend=backend, **plant, Ti=Ti, T=T)["kp_star"]
            assert math.isclose(got, reference, rel_tol=1e-9), (backend, T, got, reference)
        assert api.stability("force_pi", **plant, Ti=Ti, T=T, kp=0.95 * reference).stable is True
        assert api.stability("force_pi", **plant, Ti=Ti, T=T, kp=1.05 * reference).stable is False
        assert api.stability("force_pi", **plant, Ti=Ti, T=T, kp=1e-3 * reference).stable is True


@pytest.mark.build
@pytest.mark.parametrize("plant", PLANTS_2)
def test_the_damped_two_mass_loops_give_the_independent_critical_gain(folders, plant):
    Ti = 0.01
    for T in DELAYS:
        for name, controller, extra in (("force_2mass", p_control, {}), ("force_2mass_pi", pi_control(Ti), {"Ti": Ti})):
            reference = reference_critical_gain(two_mass(**plant), controller, T)
            for backend in ("python", "c"):
                got = api.evaluate(name, "kp_star_exact", backend=backend, **plant, **extra, T=T)["kp_star"]
                assert math.isclose(got, reference, rel_tol=1e-9), (name, backend, T, got, reference)


@pytest.mark.build
def test_a_chart_over_kp_and_ki_gives_the_independent_verdicts(folders):
    """forcestab chart force_pi --x kp --y ki --let Ti=kp/ki: each point stable iff kp is below the
    reference critical gain of the PI loop with Ti = kp/ki there (points within 2 % of it skipped)."""
    from derive import chart
    plant, T = PLANTS_1[0], 2e-3
    kps, kis = chart.Axis("kp", 0.02, 0.2, 4), chart.Axis("ki", 1.0, 40.0, 4)
    found = chart.chart("force_pi", kps, kis, workers=1, let={"Ti": "kp/ki"}, T=T, **plant)
    checked = 0
    for i, ki in enumerate(kis.values):
        for j, kp in enumerate(kps.values):
            edge = reference_critical_gain(one_mass(**plant), pi_control(kp / ki), T)
            if abs(kp / edge - 1) > 0.02:
                assert found.verdict[i, j] == (chart.STABLE if kp < edge else chart.UNSTABLE), (kp, ki, edge)
                checked += 1
    assert checked >= 12 and 0 < found.summary()["stable"] < 16


@pytest.mark.build
def test_the_reports_say_what_is_proven_and_how(folders):
    pi = (folders["force_pi"] / "report" / "force_pi.md").read_text()
    assert "-N(0) / D'(0)" in pi and "Hurwitz" in pi
    two = (folders["force_2mass"] / "report" / "force_2mass.md").read_text()
    assert "AM-GM" in two


@pytest.mark.build
def test_a_run_time_requirement_is_checked_at_each_point(tmp_path):
    model = tmp_path / "shaky.py"
    model.write_text(
        "from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, tf\n"
        "MODEL = ModelSpec(name='shaky', paper='test', title='a loop whose open loop is stable only for c > a',\n"
        "    parameters=(Parameter('a', 'negative damping', default=1.0, typical=(0.1, 10.0)),\n"
        "                Parameter('c', 'damping', default=20.0, typical=(0.1, 100.0)),\n"
        "                Parameter('k', 'stiffness', default=400.0, typical=(1.0, 1e4)),\n"
        "                Parameter('kp', 'gain', domain='nonnegative', typical=(0.0, 10.0)),\n"
        "                Parameter('T', 'delay', 's', domain='nonnegative', typical=(0.0, 0.1))))\n"
        "TEST_POINTS = TestPoints(values=dict(kp=0.1, T=0.01), ranges=dict(kp=(0.0, 0.5), T=(1e-3, 0.05)))\n"
        "def derive():\n"
        "    a, c, k, kp = MODEL.symbols('a', 'c', 'k', 'kp')\n"
        "    return feedback_model(MODEL, tf([k], [1, c - a, k]), tf([kp], [1]), 'kp', 'T')\n")
    out = tmp_path / "out"
    done = run_cli("generate", "--model", model, "--out", out, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    report = (out / "report" / "shaky.md").read_text()
    assert "a run-time requirement" in report and "non-positive coefficient" in report
    runtime.use(out)
    try:
        plant = ([[0, 1], [-400.0, -19.0]], [[0], [1]], [[400.0, 0]])
        reference = reference_critical_gain(plant, p_control, 0.01)
        for backend in ("python", "c"):
            good = api.evaluate("shaky", "kp_star_exact", backend=backend, a=1.0, c=20.0, k=400.0, T=0.01)
            assert math.isclose(good["kp_star"], reference, rel_tol=1e-9)
            bad = api.evaluate("shaky", "kp_star_exact", backend=backend, a=30.0, c=20.0, k=400.0, T=0.01)
            assert bad["kp_star"] == 0.0  # no stable interval next to kp = 0: the open loop is unstable there
        assert api.stability("shaky", a=30.0, c=20.0, k=400.0, T=0.01, kp=0.01).stable is False
    finally:
        runtime._EXTRA.clear()
        runtime.clear()


def test_a_wrong_name_in_a_model_file_names_the_line_and_the_field(tmp_path, capsys):
    from derive import cli as command
    bad = tmp_path / "typo.py"
    bad.write_text("from derive.modeling import ModelSpec, Parameter, feedback_model, tf\n"
                   "MODEL = ModelSpec('typo', 'x', 'x', (Parameter('k', 'k'), Parameter('kp', 'kp'),\n"
                   "                                    Parameter('T', 'T', 's')))\n"
                   "def derive():\n"
                   "    k, kp = MODEL.symbols('k', 'kp')\n"
                   "    return feedback_model(MODEL, tf([k], [1, 1, k]), tf([kp], [1]), 'kp', 'Tau')\n")
    assert command.main(["generate", "--model", str(bad), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "line 6" in err and "typo has no parameter 'Tau'" in err, err
    assert "its parameters: k, kp, T" in err and not (tmp_path / "out").exists()
    double = tmp_path / "double.py"
    double.write_text(bad.read_text().replace("'Tau'", "'T'").replace("[1, 1, k]", "[1, 0, 0]"))
    assert command.main(["generate", "--model", str(double), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "line 6" in err and "order 2 at lambda = 0" in err, err


def test_a_mimo_plant_closes_one_force_loop():
    """The damped two-mass plant with a second input (a force on the contact mass) and a second
    output (the tool position): ss(..., input=0, output=1) is the SISO loop of the example."""
    import sympy as sp

    from derive import models
    example = models.from_file(EXAMPLES / "force_2mass.py")
    spec = example.MODEL
    m1, m2, ks, cs, ke, ce = spec.symbols("m1", "m2", "ks", "cs", "ke", "ce")
    a = [[0, 1, 0, 0], [-ks / m1, -cs / m1, ks / m1, cs / m1], [0, 0, 0, 1],
         [ks / m2, cs / m2, -(ks + ke) / m2, -(cs + ce) / m2]]
    mimo = transfer.ss(a, [[0, 0], [1 / m1, 0], [0, 0], [0, 1 / m2]], [[1, 0, 0, 0], [ks, 0, -ks, 0]],
                       input=0, output=1)
    siso = example.plant(spec)
    assert sp.expand(mimo.num * siso.den - siso.num * mimo.den) == 0
    with pytest.raises(ValueError, match="must index"):
        transfer.ss(a, [[0], [1], [0], [0]], [[1, 0, 0, 0]], output=1)
