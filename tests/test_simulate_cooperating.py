"""``simulate`` of the cooperating manipulators with the programmed force as a delayed input
(law (7) delays the whole control output, F_p included), against independent references:
the static solution of the generated matrices (numpy, (A0 + A1) x = −bFT w_F), and the
exact chain of the delay intervals written here (from rest, the input zero before t = 0:
on [kτ, (k+1)τ] the pieces y_i(s) = x(s + iτ) solve y_i' = A0 y_i + A1 y_{i−1} + [i ≥ 1] bFT w_F,
one matrix exponential per interval). Nothing moves before the programmed force arrives at τ."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from derive import api

POINT = dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2, s=1.0)
"""The model's stable test point."""


def _outputs(function: str) -> dict:
    from derive.lookup import _function
    from derive.runtime import call
    fn = _function("cooperating", function)
    out = call("cooperating", fn, "python", {k: POINT[k] for k in fn.input_names}, flatten=False)
    return {k: np.asarray(v, dtype=float) for k, v in out.items()}


def test_a_step_of_the_programmed_force_settles_at_the_static_solution():
    m, io = _outputs("dde_matrices"), _outputs("forcing")
    x = np.linalg.solve(m["A0"] + m["A1"], -io["bFT"].ravel() * 2.0)
    force = float(io["cF"].ravel() @ x)
    run = api.simulate("cooperating", input="step", amplitude=2.0, **POINT)
    assert run.root_rate < 0
    assert run.equilibrium_force == pytest.approx(force, rel=1e-10)
    assert run.force[-1] == pytest.approx(force, rel=1e-3)
    assert np.abs(run.x[run.t < POINT["tau"] - 1e-12]).max() == 0.0


def test_the_delayed_input_against_the_exact_chain_of_delay_intervals():
    m, io = _outputs("dde_matrices"), _outputs("forcing")
    a0, a1, b, tau = m["A0"], m["A1"], io["bFT"].ravel() * 1.5, POINT["tau"]
    n, ends, exact = a0.shape[0], [], [np.zeros(a0.shape[0])]
    for k in range(6):
        size = n * (k + 1) + 1
        big = np.zeros((size, size))
        for i in range(k + 1):
            big[i * n:(i + 1) * n, i * n:(i + 1) * n] = a0
            if i:
                big[i * n:(i + 1) * n, (i - 1) * n:i * n] = a1
                big[i * n:(i + 1) * n, -1] = b
        start = np.concatenate([np.zeros(n), *ends, [1.0]])
        ends = list((expm(big * tau) @ start)[:-1].reshape(k + 1, n))
        exact.append(ends[-1])
    run = api.simulate("cooperating", input="step", amplitude=1.5, duration=6 * tau, steps=16, **POINT)
    at = np.searchsorted(run.t, tau * np.arange(7) - 1e-12)
    scale = np.abs(run.x).max()
    assert np.abs(run.x[at] - np.array(exact)).max() <= max(2.0 * run.error * scale, 1e-12)
    assert run.error < 1e-7
