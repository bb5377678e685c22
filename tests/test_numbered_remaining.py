"""The numbered equations of issue 25 left unchecked until now, derived and compared: drill
(4), (12); two-DOF (3), (6), (8), (10), (12) with (7) a definition; two-DOF sampled (23), (25)
with (24) a definition; act-and-wait (22), (23). Each model's classification is asserted, and
the derived forms in errata.json are checked against independent numerics: the energies and
the sensor force differentiated by mpmath, the forces on the two bodies written out by hand
with the equilibrium from numpy, the one-step map from the matrix exponential (scipy), and
(22), (23) against the act-and-wait force (20) in (14)."""
from __future__ import annotations

import json

import mpmath
import numpy as np
import pytest
import sympy as sp
from conftest import ROOT
from scipy.linalg import expm

ERRATA = json.loads((ROOT / "generated" / "errata.json").read_text(encoding="utf-8"))
T = sp.Symbol("t", real=True)


def _rows(model):
    return {r["equation"]: r for r in ERRATA["numbered"][model]}


def _entry(model, equation):
    (entry,) = [e for e in ERRATA["entries"] if e["model"] == model and e["equation"] == equation]
    return entry


def _parse(text, names=()):
    local = {"t": T, "Q": sp.Symbol("Q"), "Matrix": sp.Matrix, **{n: sp.Function(n) for n in names}}
    return sp.parse_expr(text, local_dict=local)


@pytest.mark.parametrize("model, equations, definitions", [
    ("drill", ("(4)", "(12)"), ()),
    ("two_dof_delay", ("(3)", "(6)", "(8)", "(10)", "(12)"), ("(7)",)),
    ("two_dof_sampled", ("(23)", "(25)"), ("(24)",)),
    ("act_and_wait", ("(22)", "(23)"), ("(20)", "(21)")),
])
def test_the_equations_are_compared_and_match(model, equations, definitions):
    rows = _rows(model)
    assert not [n for n, r in rows.items() if r["status"] == "unchecked"], model
    assert {n: (rows[n]["status"], rows[n]["verdicts"]) for n in equations} == \
        {n: ("compared", "matches") for n in equations}
    assert all(rows[n]["status"] == "definition" and rows[n]["why"] for n in definitions)


# ---------------------------------------------------------------- drill

def test_drill_kinetic_energy_is_two_with_the_gear_kinematics():
    derived = _parse(_entry("drill", "(4)")["derived"], ("x1", "x2"))
    rng = np.random.default_rng(4)
    for m1, M2, JG, rho, v1, v2 in rng.uniform(0.1, 3.0, size=(5, 6)) * [1, 1, 1e-6, 1e-4, 1, 1]:
        phi_dot = v1 / rho                                                        # (3)
        kinetic2 = 0.5 * (m1 * v1**2 + M2 * v2**2 + JG * phi_dot**2)              # (2)
        x1, x2 = sp.Function("x1")(T), sp.Function("x2")(T)
        values = {"m1": m1, "M2": M2, "JG": JG, "rho": rho}
        got = derived.subs({x1.diff(T): v1, x2.diff(T): v2})
        got = got.subs({s: values[s.name] for s in got.free_symbols})
        assert float(got) == pytest.approx(kinetic2, rel=1e-12)


def test_drill_control_voltage_is_eleven_with_the_force_of_the_sensor_on_the_tool():
    """U(t) = -kF (F(t - T) - Fp) with F = -(dV/dx2 + dR/dx2') of (6), (7) by mpmath, on signals."""
    derived = _parse(_entry("drill", "(12)")["derived"], ("x1", "x2"))
    signals = {"x1": lambda s: 0.3 * mpmath.sin(2 * s) + s, "x2": lambda s: 0.1 * mpmath.cos(3 * s) + s + 0.02}
    params = {"kF": 0.7, "k": 2.5e4, "b": 30.0, "l0": 0.01, "Fp": 40.0, "T": 0.15}
    t0 = 0.4
    s = t0 - params["T"]
    q = {n: f(s) for n, f in signals.items()}
    v = {n: mpmath.diff(f, s) for n, f in signals.items()}

    def potential(x2):
        return params["k"] * (x2 - q["x1"] - params["l0"])**2 / 2                              # (6)

    def rayleigh(v2):
        return (params["b"] * (v2 - v["x1"])**2) / 2                                           # (7), d2 term free of x2'

    force = -(mpmath.diff(potential, q["x2"]) + mpmath.diff(rayleigh, v["x2"]))
    expected = -params["kF"] * (force - params["Fp"])                                          # (11)
    s_ = sp.Symbol("s_", real=True)
    expr = derived.replace(sp.Function("x1"), sp.Lambda(s_, 0.3 * sp.sin(2 * s_) + s_)) \
        .replace(sp.Function("x2"), sp.Lambda(s_, 0.1 * sp.cos(3 * s_) + s_ + 0.02)).doit()
    expr = expr.subs({sym: params[sym.name] for sym in expr.free_symbols if sym.name in params}).subs(T, t0)
    assert float(expr) == pytest.approx(float(expected), rel=1e-10)


# ---------------------------------------------------------------- two DOF, continuous

def test_two_dof_equations_three_to_twelve_are_the_forces_on_the_two_bodies():
    """At random parameters and states: (3) vanishes at the statics solved by numpy, (6) and (12)
    are m x'' + (spring forces on the workpiece) and M y'' + (sensor force) - Q written out by hand,
    (8) is the sensor force at the measured positions, (10) the right side of (6) closed by (2)."""
    names = ("x", "y", "x_m", "y_m")
    forms = {n: _parse(_entry("two_dof_delay", n)["derived"], names) for n in ("(3)", "(6)", "(8)", "(10)", "(12)")}
    rng = np.random.default_rng(12)
    for m, M, k, ks, Fd, P, Q, x, y, xm, ym, xdd, ydd in rng.uniform(0.5, 2.0, size=(2, 13)) * \
            [1, 1, 1e3, 1e5, 10, 1, 10, 1e-3, 1e-3, 1e-3, 1e-3, 1, 1]:
        q10, q20 = np.linalg.solve([[k + ks, -ks], [-ks, ks]], [0.0, Fd])        # statics: spring forces balance Fd
        fm = ks * ((q20 + ym) - (q10 + xm))                                      # sensor force at the measured positions
        q_ctrl = -P * (fm - Fd) + fm                                             # (2)
        q1, q2 = q10 + x, q20 + y
        workpiece = m * xdd + k * q1 - ks * (q2 - q1)
        actuator = M * ydd + ks * (q2 - q1)
        values = {"m": m, "M": M, "k": k, "ks": ks, "Fd": Fd, "P": P, "Q": Q, "q10": q10, "q20": q20}
        fx = {sp.Function(n)(T): v for n, v in zip(names, (x, y, xm, ym))}
        fx.update({sp.Function("x")(T).diff(T, 2): xdd, sp.Function("y")(T).diff(T, 2): ydd})

        def at(expr):
            expr = expr.subs(fx)
            return np.array(expr.subs({s: values[s.name] for s in expr.free_symbols}), dtype=float).ravel()

        np.testing.assert_allclose(at(forms["(3)"]), [0, 0], atol=1e-9 * Fd)
        np.testing.assert_allclose(at(forms["(6)"]), [workpiece, actuator - Q], rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(at(forms["(8)"]), [fm], rtol=1e-12)
        np.testing.assert_allclose(at(forms["(10)"]), [0, q_ctrl - Fd], rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(at(forms["(12)"]), [workpiece, actuator - q_ctrl], rtol=1e-9, atol=1e-9)


# ---------------------------------------------------------------- two DOF, sampled

def test_two_dof_sampled_solution_solves_fourteen_with_the_held_input():
    derived = _parse(_entry("two_dof_sampled", "(23)")["derived"])
    om = {"omega_n1": 57.097, "omega_n2": 553.841}
    rng = np.random.default_rng(23)
    values = dict(om, **{f"C{i}": v for i, v in enumerate(rng.normal(size=4), 1)}, a1=3.0, a2=-2.0)
    for i, (omega, a) in enumerate(((om["omega_n1"], 3.0), (om["omega_n2"], -2.0))):
        mode = sp.lambdify(T, derived[i].subs({s: values[s.name] for s in derived[i].free_symbols if s != T}),
                           "mpmath")
        for t0 in (0.0, 0.013, 0.2):
            assert float(mpmath.diff(mode, t0, 2) + omega**2 * mode(t0)) == pytest.approx(a, rel=1e-8)


def test_two_dof_sampled_step_is_the_matrix_exponential_of_one_sample():
    """(25) against expm of (a, xi, eta, xi', eta')' = (0, xi', eta', a - Omega xi) over tau, with the
    held input replaced by a_{j+1} = (1 - P) R xi(t_j) (22)."""
    derived = _parse(_entry("two_dof_sampled", "(25)")["derived"])
    w1, w2, d1, d2 = 57.097, 553.841, 1.0113, 6.7102
    R = np.array([[w1**2 / d1**2, -w2**2 / (d1 * d2)], [-w1**2 / (d1 * d2), w2**2 / d2**2]])   # (13)
    for P, tau in ((0.5, 1e-3), (1.7, 4e-3), (-0.3, 2e-2)):
        F = np.zeros((6, 6))
        F[2:4, 4:6] = np.eye(2)
        F[4:6, 0:2] = np.eye(2)
        F[4:6, 2:4] = -np.diag([w1**2, w2**2])
        step = expm(F * tau)
        step[0:2] = 0.0
        step[0:2, 2:4] = (1 - P) * R
        values = {"omega_n1": w1, "omega_n2": w2, "d1": d1, "d2": d2, "P": P, "tau": tau}
        got = np.array(derived.subs({s: values[s.name] for s in derived.free_symbols}), dtype=float)
        np.testing.assert_allclose(got, step, rtol=1e-9, atol=1e-9 * np.abs(step).max())


# ---------------------------------------------------------------- act-and-wait

def test_act_and_wait_twenty_two_and_twenty_three_are_twenty_in_fourteen():
    """m_b q'' + b q' + k q = Q_a&w (20) with F_m = k q, F_d = k q_d, in x = q - q_d, times dt^2/m_b
    with x' = dt xdot, x'' = dt^2 xddot: (22); x'' from it: the second entry of (23)."""
    names = {"x_{j-1}": "x_prev", "x''": "ddx", "x'": "dx"}

    def parse(text):
        for old, new in names.items():
            text = text.replace(old, new)
        symbols = {n: sp.Symbol(n) for n in ("x", "x_prev", "dx", "ddx", "g", "P", "zeta", "alpha")}
        return sp.parse_expr(text, local_dict={"Matrix": sp.Matrix, **symbols})

    eq22, rhs23 = parse(_entry("act_and_wait", "(22)")["derived"]), parse(_entry("act_and_wait", "(23)")["derived"])
    mb, k, b = 29.57, 7144.0, 1447.0
    omega = np.sqrt(k / mb)
    zeta = b / (2 * mb * omega)
    rng = np.random.default_rng(22)
    for dt in (0.01, 0.05, 0.1):
        for g in (0, 1):
            x, xd, xdd, xp, qd, P = rng.normal(size=6) * [1, 10, 100, 1, 0.1, 10]
            fm_prev, fd = k * (qd + xp), k * qd
            q_aw = fd - g * P * (fm_prev - fd)                                              # (20)
            residual = (mb * xdd + b * xd + k * (qd + x) - q_aw) * dt**2 / mb
            values = {"x": x, "x_prev": xp, "dx": xd * dt, "ddx": xdd * dt**2, "g": g, "P": P, "zeta": zeta,
                      "alpha": omega * dt / (2 * np.pi)}
            sub = {s: values[s.name] for s in eq22.free_symbols | rhs23.free_symbols}
            assert float(eq22.subs(sub)) == pytest.approx(residual, rel=1e-9, abs=1e-9)
            accel = (q_aw - b * xd - k * (qd + x)) / mb * dt**2
            np.testing.assert_allclose(np.array(rhs23.subs(sub), dtype=float).ravel(), [xd * dt, accel],
                                       rtol=1e-9, atol=1e-9)
