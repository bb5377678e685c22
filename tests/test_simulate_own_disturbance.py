"""``simulate <own model> --disturbance`` for the delay models of one's own: a force d on the
mass (examples/force_1dof.py, from energies: ``delay_model(..., disturbance=M)``) and at the
plant input (examples/force_1dof_tf.py and force_pi.py: ``feedback_model``'s default), against
an independent simulation written here — the physical loop by the method of steps with scipy's
``solve_ivp`` (DOP853, rtol 1e-11) over each delay interval, the delayed force from the dense
output of the interval before (zero history):

    m x'' + c x' + k x = d − kp (F(t − T) + σ(t)/Ti),   σ' = F(t − T),   F = k x

(σ and 1/Ti only for the PI loop) — and the steady value against the final-value theorem of
y/d = M/Δ by hand: F → k d / (k + kp k) = d/(1 + kp) for the P loop, F → 0 with the integrator."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import run_cli
from scipy.integrate import solve_ivp

from derive import api, runtime
from derive.symbolic import transfer

pytestmark = pytest.mark.build

PLANT = dict(m=2.0, c=40.0, k=1e5)
T = 0.002


@pytest.fixture(scope="module")
def folders(own_models):
    out = own_models.folders("force_1dof", "force_1dof_tf", "force_pi")
    runtime.use(*out.values())
    yield out
    runtime._EXTRA.clear()
    runtime.clear()


def _steps(kp: float, d: float, ti: float | None, duration: float) -> list:
    """The dense solutions of the delay intervals [j T, (j + 1) T] of the physical loop."""
    m, c, k = PLANT["m"], PLANT["c"], PLANT["k"]
    pieces = []

    def past(t):
        return 0.0 if t <= 0 else k * pieces[int(t // T) if t < len(pieces) * T else -1].sol(t)[0]

    y = np.zeros(3)
    while len(pieces) * T < duration:
        j = len(pieces)

        def rhs(t, s):
            late = past(t - T)
            u = -kp * (late + (s[2] / ti if ti else 0.0))
            return [s[1], (d + u - c * s[1] - k * s[0]) / m, late]

        run = solve_ivp(rhs, (j * T, (j + 1) * T), y, method="DOP853", rtol=1e-11, atol=1e-16, dense_output=True)
        pieces.append(run)
        y = run.y[:, -1]
    return pieces


def _force(pieces, t: np.ndarray) -> np.ndarray:
    return np.array([PLANT["k"] * pieces[min(int(x // T), len(pieces) - 1)].sol(x)[0] for x in t])


@pytest.mark.parametrize("model, ti", [("force_1dof", None), ("force_1dof_tf", None), ("force_pi", 0.02)])
def test_a_disturbance_against_the_method_of_steps_by_solve_ivp(folders, model, ti):
    kp, d, duration = 0.4 * api.critical_gain(model, "kp", T=T).critical, 2.0, 12 * T
    extra = {"Ti": ti} if ti else {}
    run = api.simulate(model, kp=kp, T=T, disturbance=d, duration=duration, **PLANT, **extra)
    ref = _force(_steps(kp, d, ti, duration), run.t)
    scale = np.abs(ref).max()
    assert np.abs(run.force - ref).max() <= max(3 * run.error * np.abs(run.x).max(), 1e-7 * scale)
    assert run.x[:, 0] == pytest.approx(run.force)  # the first state is the fed-back output


@pytest.mark.parametrize("model, ti", [("force_1dof", None), ("force_1dof_tf", None), ("force_pi", 0.02)])
def test_the_disturbance_settles_at_the_final_value(folders, model, ti):
    kp, d = 0.4 * api.critical_gain(model, "kp", T=T).critical, 2.0
    extra = {"Ti": ti} if ti else {}
    run = api.simulate(model, kp=kp, T=T, disturbance=d, **PLANT, **extra)
    final = 0.0 if ti else d / (1 + kp)
    assert run.force[-1] == pytest.approx(final, abs=1e-3 * d)
    if not ti:
        assert run.equilibrium_force == pytest.approx(final, rel=1e-9)
    done = run_cli("simulate", model, f"kp={kp!r}", "T=0.002", *([f"Ti={ti}"] if ti else []), "--disturbance",
                   "2", "--json", "--models", folders[model])
    assert done.returncode == 0, done.stderr


def test_a_loop_declared_without_a_disturbance_says_so_in_one_line(tmp_path):
    model = tmp_path / "quiet.py"
    model.write_text(
        "from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, tf\n"
        "MODEL = ModelSpec(name='quiet', paper='test', title='a P loop with no disturbance declared',\n"
        "    parameters=(Parameter('k', 'stiffness', default=400.0, typical=(1.0, 1e4)),\n"
        "                Parameter('kp', 'gain', domain='nonnegative', typical=(0.0, 10.0)),\n"
        "                Parameter('T', 'delay', 's', domain='nonnegative', typical=(0.0, 0.1))))\n"
        "TEST_POINTS = TestPoints(values=dict(kp=0.1, T=0.01), ranges=dict(kp=(0.0, 0.5), T=(1e-3, 0.05)))\n"
        "def derive():\n"
        "    k, kp = MODEL.symbols('k', 'kp')\n"
        "    return feedback_model(MODEL, tf([k], [1, 20, k]), tf([kp], [1]), 'kp', 'T', disturbance=None)\n")
    done = run_cli("generate", "--model", model, "--out", tmp_path / "out", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    done = run_cli("simulate", "quiet", "kp=0.1", "T=0.01", "--disturbance", "1", "--models", tmp_path / "out")
    assert done.returncode == 2 and "declares no disturbance" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


def test_where_the_disturbance_enters_a_feedback_loop():
    """The numerators by hand: at the plant input M = num_P den_C; a tf P_d from d over the
    plant's denominator (times a constant) M = num_Pd den_C den_P/den_Pd; none; a foreign
    denominator refused."""
    k, kp, ti = transfer.sp.symbols("k kp Ti", positive=True)
    s = transfer.S
    plant, pi = transfer.tf([k], [2, 40, k]), transfer.tf([kp * ti, kp], [ti, 0])
    assert transfer.sp.expand(transfer.disturbance_numerator(plant, pi, "input") - k * ti * s) == 0
    half = transfer.tf([3], [1, 20, k / 2])
    assert transfer.sp.expand(transfer.disturbance_numerator(plant, pi, half) - 6 * ti * s) == 0
    assert transfer.disturbance_numerator(plant, pi, None) is None
    with pytest.raises(ValueError, match="denominator"):
        transfer.disturbance_numerator(plant, pi, transfer.tf([1], [1, 1]))
    with pytest.raises(ValueError, match="disturbance must be"):
        transfer.disturbance_numerator(plant, pi, "output")
