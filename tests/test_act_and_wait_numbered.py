"""Equations (4), (15) and (17) of the act-and-wait paper, derived and compared (issue 25):
every numbered equation of the paper is classified and none is unchecked, and the derived
and printed forms in errata.json agree with independent numerics — Psi (4) with the
recursion (1)-(2) run step by step, (15) and (17) with (14) evaluated in 50-digit mpmath at
the paper's values, and (15) integrated over one sample (scipy) with the zero-order hold (19)."""
from __future__ import annotations

import json
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from conftest import ROOT
from scipy.integrate import solve_ivp

from derive import api

MODEL = "act_and_wait"
ERRATA = json.loads((ROOT / "generated" / "errata.json").read_text(encoding="utf-8"))
MB, K, B = "29.57", "7144", "1447"
"""m_b in kg, k in N/m, b in Ns/m of section IV."""
DT = tuple(ms / 1000 for ms in range(10, 101, 10))
"""The sampling times of Table I in s."""
NAMES = {"x_{j-1}": "x_prev", "x''": "ddx", "x'": "dx"}
"""The derived symbols' names in errata.json spelt as the printed notation (x' = dx/dt~)."""
SYMBOLS = {n: sp.Symbol(n) for n in ("x", "x_prev", "dx", "ddx", "xdot", "xddot", "omega_n", "zeta", "alpha", "P")}


def _entries(equation):
    return [e for e in ERRATA["entries"] if e["model"] == MODEL and e["equation"] == equation]


def _parse(text):
    for old, new in NAMES.items():
        text = text.replace(old, new)
    return sp.parse_expr(text, local_dict=dict(SYMBOLS))


def test_every_numbered_equation_is_classified_and_none_unchecked():
    rows = ERRATA["numbered"][MODEL]
    assert [r["equation"] for r in rows] == [f"({n})" for n in range(1, 27)]
    assert {r["status"] for r in rows} <= {"compared", "definition"}
    compared = {r["equation"]: r["verdicts"] for r in rows if r["status"] == "compared"}
    assert {n: compared[n] for n in ("(4)", "(15)", "(17)")} == {"(4)": "matches × 2", "(15)": "matches",
                                                                 "(17)": "matches"}


def _blocks(text, a, b, d):
    """A printed or derived block matrix of (4) (entries 0, 1 or I, A, B, D) as a numeric matrix."""
    names = {n: sp.Symbol(n) for n in "ABDI"}
    blocks = sp.parse_expr(text, local_dict={"Matrix": sp.Matrix, **names})
    n, m = b.shape
    value = {names["A"]: a, names["B"]: b, names["D"]: d, names["I"]: np.eye(m), sp.Integer(1): np.eye(m)}
    rows = []
    for i in range(blocks.rows):
        sizes = (n if i == 0 else m, )
        rows.append([value[e] if e != 0 else np.zeros(sizes + (n if j == 0 else m,)) for j, e in
                     enumerate(blocks.row(i))])
    return np.block(rows)


@pytest.mark.parametrize("n, m", [(2, 1), (3, 2)])
def test_psi_is_the_recursion_one_two_step_by_step(n, m):
    rng = np.random.default_rng(n)
    entries = _entries("(4)")
    assert [e["quantity"].rsplit("R = ", 1)[1] for e in entries] == ["1", "3"]
    for e in entries:
        delay = int(e["quantity"].rsplit("R = ", 1)[1])
        a, b, d = rng.normal(size=(n, n)), rng.normal(size=(n, m)), rng.normal(size=(m, n))
        psi = {which: _blocks(e[which], a, b, d) for which in ("printed", "derived")}
        x, u = rng.normal(size=n), {-i: rng.normal(size=m) for i in range(1, delay + 1)}  # u(j - i), j = 0
        for j in range(6):
            z = np.concatenate([x, *(u[j - i] for i in range(1, delay + 1))])
            u[j] = d @ x                                        # (2)
            x = a @ x + b @ u[j - delay]                        # (1)
            ahead = np.concatenate([x, *(u[j + 1 - i] for i in range(1, delay + 1))])
            for which, p in psi.items():
                np.testing.assert_allclose(p @ z, ahead, rtol=1e-12, atol=1e-12, err_msg=f"{which}, R = {delay}")


def test_fifteen_and_seventeen_are_fourteen_in_the_deviation_at_the_papers_values():
    with mpmath.workdps(50):
        _fourteen_in_the_deviation()


def _fourteen_in_the_deviation():
    """(14) at the paper's m_b, k, b, the sampling times of Table I and random states, gains and q_d:
    over m_b it is (15); times dt^2/m_b, with x' = dt xdot and x'' = dt^2 xddot, it is (17)."""
    mb, k, b = (mpmath.mpf(v) for v in (MB, K, B))
    omega = mpmath.sqrt(k / mb)
    zeta = b / (2 * mb * omega)
    (e15,), (e17,) = _entries("(15)"), _entries("(17)")
    forms = {eq: [_parse(e[w]) for w in ("printed", "derived")] for eq, e in (("15", e15), ("17", e17))}
    rng = np.random.default_rng(15)
    for dt in (mpmath.mpf(ms) / 1000 for ms in range(10, 101, 10)):
        alpha = omega * dt / (2 * mpmath.pi)
        for _ in range(3):
            x, xd, xdd, xp, qd, p = (mpmath.mpf(float(v)) for v in rng.normal(size=6) * [1, 10, 100, 1, 0.1, 10])
            q, q_prev = qd + x, qd + xp
            residual14 = mb * xdd + b * xd + k * q - (k * qd - p * (k * q_prev - k * qd))   # (14), C = 0
            values = {"x": x, "x_prev": xp, "xdot": xd, "xddot": xdd, "dx": xd * dt, "ddx": xdd * dt**2,
                      "omega_n": omega, "zeta": zeta, "alpha": alpha, "P": p}
            at = {SYMBOLS[n]: sp.Float(str(v), 50) for n, v in values.items()}
            for eq, scale in (("15", 1 / mb), ("17", dt**2 / mb)):
                for form in forms[eq]:
                    got = mpmath.mpf(str(sp.N(form.subs(at), 50)))
                    assert abs(got - residual14 * scale) <= mpmath.mpf("1e-40") * (1 + abs(residual14 * scale))


def test_fifteen_integrated_over_one_sample_is_the_zero_order_hold():
    (e15,) = _entries("(15)")
    eq15 = _parse(e15["derived"])
    xdd = sp.solve(eq15, SYMBOLS["xddot"])[0]
    omega = math.sqrt(float(K) / float(MB))
    zeta = float(B) / (2 * float(MB) * omega)
    p, x0, v0, xp = 13.0, 1e-3, -2e-2, 5e-4
    for dt in DT:
        accel = sp.lambdify([SYMBOLS[n] for n in ("x", "xdot")],
                            xdd.subs({SYMBOLS["omega_n"]: omega, SYMBOLS["zeta"]: zeta, SYMBOLS["P"]: p,
                                      SYMBOLS["x_prev"]: xp}))
        sol = solve_ivp(lambda t, y: [y[1], accel(y[0], y[1])], (0.0, dt), [x0, v0], method="DOP853",
                        rtol=1e-12, atol=1e-15)
        alpha = omega * dt / (2 * math.pi)
        out = api.evaluate(MODEL, "zoh", alpha=alpha, zeta=zeta)
        a = np.array([[out[f"A[{i},{j}]"] for j in range(2)] for i in range(2)])
        b = np.array([out[f"B[{i},0]"] for i in range(2)])
        # the map acts on (x, dx/dt~) = (x, dt xdot); the held input is P x_prev
        mapped = a @ [x0, dt * v0] + b * p * xp
        np.testing.assert_allclose([sol.y[0, -1], dt * sol.y[1, -1]], mapped, rtol=1e-9, atol=1e-13,
                                   err_msg=f"dt = {dt}")
