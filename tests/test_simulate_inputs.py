"""``simulate`` with inputs against independent references: the final value of a
desired-force step or a disturbance against the static solution of the generated
matrices (numpy, A x = −b u) and against the static balance derived by hand from the
models' equations; the forced method of steps against the exact chain of matrix
exponentials over the delay intervals; the motion between the samples against the map
at the samples and against an independent quadrature of the held flow; the command line."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import run_cli
from scipy.integrate import simpson
from scipy.linalg import expm

from derive import api

DRILL = dict(alpha=0.5, beta=0.2, mu=0.3, f=0.5, tau=0.5)
"""A stable point of the drill (root ≈ −0.09; checked by the first test)."""
TWO_DOF = dict(P=0.2, tau=0.005)
"""A stable point of the delayed 2-DOF loop at its default masses and stiffnesses."""
SAMPLED = dict(P=0.5, tau=0.01)


def _matrices(model: str, function: str, **params) -> dict:
    """The outputs of a generated function as arrays (by the output names of the manifest)."""
    from derive.lookup import _function
    from derive.runtime import call
    fn = _function(model, function)
    out = call(model, fn, "python", {k: float(v) for k, v in params.items() if k in fn.input_names}, flatten=False)
    return {k: np.asarray(v, dtype=float) for k, v in out.items()}


def test_drill_step_and_disturbance_settle_at_the_static_balance():
    """(9), (11) at rest, by hand: the tool's balance μ x2'' = F − (F0 + w_d) gives F = w_d
    in deviations, whatever the desired force (the resisting force F0 is a constant of the
    model: a change of F_p changes the feed speed, not the contact force); the motor's
    balance α v = (1 + f) s + f w_F... with s = −w_d gives the speed v = (f w_F − (1 + f) w_d)/α.
    Both against the numpy solution of (A0 + A1) x = −(bF w_F + bd w_d)."""
    assert api.stability("drill", **DRILL).abscissa < -0.05
    run = api.simulate("drill", input="step", amplitude=2.0, disturbance=0.3, **DRILL)
    m = _matrices("drill", "dde_matrices", **DRILL)
    io = _matrices("drill", "forcing", **DRILL)
    x = np.linalg.solve(m["A0"] + m["A1"], -(io["bF"].ravel() * 2.0 + io["bd"].ravel() * 0.3))
    assert float(io["cF"].ravel() @ x) == pytest.approx(0.3, rel=1e-12)
    speed = (0.5 * 2.0 - 1.5 * 0.3) / 0.5
    assert x[0] == pytest.approx(speed, rel=1e-12) and x[2] == pytest.approx(speed, rel=1e-12)
    assert run.equilibrium_force == pytest.approx(0.3, rel=1e-9)
    assert run.force[-1] == pytest.approx(0.3, abs=1e-3 * 0.3)
    assert np.allclose(run.x[-1], x, rtol=0, atol=2e-3 * np.abs(x).max())
    assert run.force_unit == "1" and run.force[0] == 0.0


def test_forced_method_of_steps_against_the_exact_chain_of_delay_intervals():
    """From rest (zero history) with a constant input g: on the k-th delay interval the
    pieces y_i(s) = x(s + iτ), i ≤ k, solve the block-bidiagonal system
    y_i' = A0 y_i + A1 y_{i−1} + g (y_{−1} = 0), with y_i(0) = y_{i−1}(τ): one matrix
    exponential per interval, exact (no interpolation of the past)."""
    tau = DRILL["tau"]
    m = _matrices("drill", "dde_matrices", **DRILL)
    io = _matrices("drill", "forcing", **DRILL)
    a0, a1, n = m["A0"], m["A1"], 3
    g = io["bF"].ravel() * 1.5 + io["bd"].ravel() * -0.4
    ends = []
    for k in range(6):
        size = n * (k + 1) + 1
        big = np.zeros((size, size))
        for i in range(k + 1):
            big[i * n:(i + 1) * n, i * n:(i + 1) * n] = a0
            if i:
                big[i * n:(i + 1) * n, (i - 1) * n:i * n] = a1
            big[i * n:(i + 1) * n, -1] = g
        start = np.concatenate([np.zeros(n), *ends, [1.0]])
        ends = [expm(big * tau) @ start][0][:-1].reshape(k + 1, n).tolist()
        ends = [np.asarray(e) for e in ends]
    exact = ends[-1]
    run = api.simulate("drill", input="step", amplitude=1.5, disturbance=-0.4, duration=6 * tau, steps=16, **DRILL)
    assert run.t[-1] == pytest.approx(6 * tau)
    scale = np.abs(run.x).max()
    assert np.abs(run.x[-1] - exact).max() <= max(1.5 * run.error * scale, 1e-12)
    assert run.error < 1e-7


def test_drill_ramp_grows_at_the_static_slope():
    """A ramp u = s t of the desired force: the forced motion is p0 + p1 t with
    (A0 + A1) p1 = −bF s; the contact force's slope is c p1 = 0 (the balance above)."""
    run = api.simulate("drill", input="ramp", amplitude=0.2, **DRILL)
    m = _matrices("drill", "dde_matrices", **DRILL)
    io = _matrices("drill", "forcing", **DRILL)
    p1 = np.linalg.solve(m["A0"] + m["A1"], -io["bF"].ravel() * 0.2)
    late = run.t > 0.8 * run.t[-1]
    slope = np.polyfit(run.t[late], run.x[late], 1)[0]
    assert np.allclose(slope, p1, rtol=0, atol=1e-3 * np.abs(p1).max())
    assert abs(float(io["cF"].ravel() @ p1)) < 1e-12


def test_dimensional_drill_force_in_newton():
    """A dimensional call: the amplitude and the contact force in N through the force unit
    d1 Un = Mn j / r of (8), (14) (0.0049 · 350 / 0.057 N)."""
    robot = dict(m1=2, k=8e3, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)
    run = api.simulate("drill", kF=0.05, T=0.015, duration=0.05, input="step", amplitude=5.0, disturbance=2.0,
                       **robot)
    unit = _matrices("drill", "force_unit", r=0.057, j=350, Mn=0.0049)["F_unit"]
    assert float(np.ravel(unit)[0]) == pytest.approx(0.0049 * 350 / 0.057, rel=1e-14)
    assert run.force_unit == "N" and run.equilibrium_force == pytest.approx(2.0, rel=1e-9)


def test_two_dof_delay_contact_force_follows_the_desired_force():
    """(1), (2) at rest, by hand: the actuator M has no spring to ground, so its balance
    k_s (q2 − q1) = Q = (1 − P) F_m + P F_d gives F_m = F_d for any P ≠ 0 (the loop acts
    like an integrator); a static force d on the workpiece only moves it (q1 = (F_d + d)/k)."""
    assert api.stability("two_dof_delay", **TWO_DOF).abscissa < 0
    run = api.simulate("two_dof_delay", input="step", amplitude=10.0, disturbance=3.0, **TWO_DOF)
    physical = {k: run.parameters[k] for k in ("m", "M", "k", "ks")}
    m = _matrices("two_dof_delay", "dde_matrices", **TWO_DOF, **physical)
    io = _matrices("two_dof_delay", "forcing", **TWO_DOF, **physical)
    x = np.linalg.solve(m["A0"] + m["A1"], -(io["bF"].ravel() * 10.0 + io["bd"].ravel() * 3.0))
    assert float(io["cF"].ravel() @ x) == pytest.approx(10.0, rel=1e-9)
    assert run.force_unit == "N"
    assert run.equilibrium_force == pytest.approx(10.0, rel=1e-9)
    assert run.force[-1] == pytest.approx(10.0, rel=1e-3)


def test_the_sampled_motion_between_the_samples_meets_the_map():
    """At every sample instant the inter-sample motion equals the map
    z_{j+1} = Φ z_j + bF u + Γ d iterated with numpy from the generated map (Γ by the
    Simpson rule on e^{F(1 − s)} g, 201 points: independent of the augmented
    exponential); the flow's own rows reproduce the map's plant rows (e^F = Φ there); the
    contact force's equilibrium is the desired force (the balance of the test above,
    solved with numpy from the map)."""
    run = api.simulate("two_dof_sampled", input="step", amplitude=4.0, disturbance=1.0, duration=100, inside=8,
                       **SAMPLED)
    defaults = {k: run.parameters[k] for k in ("m", "M", "k", "ks")}
    phi = _matrices("two_dof_sampled", "map_matrix", **SAMPLED, **defaults)["A"]
    io = _matrices("two_dof_sampled", "forcing", **SAMPLED, **defaults)
    flow, bd, bf = io["flow"], io["bd"].ravel(), io["bF"].ravel()
    assert np.allclose(expm(flow)[2:], phi[2:], rtol=0, atol=1e-12 * np.abs(phi).max())
    s = np.linspace(0.0, 1.0, 201)
    gamma = simpson(np.stack([expm(flow * (1 - si)) @ bd for si in s]), x=s, axis=0)
    z = np.zeros(6)
    at = np.searchsorted(run.t, run.sample_t)
    assert run.sample_t.size == 101 and np.allclose(run.t[at], np.arange(101))
    for j in range(101):
        assert np.allclose(run.x[at[j]], z, rtol=0, atol=1e-9 * max(1.0, np.abs(z).max()))
        z = phi @ z + bf * 4.0 + gamma * 1.0
    still = np.linalg.solve(np.eye(6) - phi, bf * 4.0 + gamma * 1.0)
    # I − Φ is ill-conditioned (ρ = 0.998, Φ accurate to 1e-11 of its largest entry): 1e-7
    assert float(io["cF"].ravel() @ still) == pytest.approx(4.0, rel=1e-7)
    assert run.equilibrium_force == pytest.approx(4.0, rel=1e-7)


def test_no_declared_input_is_a_one_line_error(tmp_path):
    done = run_cli("simulate", "cooperating", "--method", "eig", "alpha=0.5", "beta=0.1", "mu=0.5", "f=0.5",
                   "v=0.5", "tau=0.2", "s=1", "--input", "step")
    assert done.returncode == 2 and "declares no input" in done.stderr and "use method exact" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    for bad in (["--disturbance", "nan"], ["--input", "step", "--amplitude", "1e308"]):
        done = run_cli("simulate", "two_dof_sampled", "P=0.5", "tau=0.01", *bad)
        assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1, done.stderr


def test_the_command_line_writes_the_contact_force(tmp_path):
    done = run_cli("simulate", "two_dof_sampled", "P=0.5", "tau=0.01", "--duration", "20", "--input", "step",
                   "--amplitude", "2", "--inside", "4", "--csv", tmp_path / "r.csv", "--json")
    assert done.returncode == 0, done.stderr
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == "t [samples],F_contact [N],a_1,a_2,xi,eta,xi',eta'" and len(lines) == 20 * 4 + 2
    assert '"equilibrium_force"' in done.stdout


def test_drill_lag_model_has_the_same_static_balance():
    """The paper's lag approximation changes the dynamics, not the rest: F = w_d again,
    against the numpy solution of A x = −(bF w_F + bd w_d) of its realization."""
    run = api.simulate("drill", method="eig", input="step", amplitude=2.0, disturbance=0.3, **DRILL)
    a = _matrices("drill", "state_matrix", **DRILL)["A"]
    io = _matrices("drill", "forcing_lag", **DRILL)
    x = np.linalg.solve(a, -(io["bF"].ravel() * 2.0 + io["bd"].ravel() * 0.3))
    assert float(io["cF"].ravel() @ x) == pytest.approx(0.3, rel=1e-12)
    assert run.method == "eig" and run.equilibrium_force == pytest.approx(0.3, rel=1e-9)
    assert run.force[-1] == pytest.approx(0.3, rel=1e-3)
