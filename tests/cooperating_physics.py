"""Independent numeric model of two manipulators holding a load, for the tests of the
``cooperating`` model, written from Newton's second law (not from forcestab's derivation).

Deviations from the stationary state: load x, arms x1, x2 (where the sensors are
mounted), velocities v, v1, v2, motor voltages U1, U2. Sensor i pushes the load with
F_i = -k_i (x - x_i) - b_i (v - v_i) and the arm i with -F_i; the motor of arm i pushes
it with d1_i U_i against its damping d2_i v_i:

    M0 v' = F1 + F2,        M_i v_i' = -d2_i v_i - F_i + d1_i U_i,
    law_i = -kp_i x_i - kV_i v_i - kF_i F_i,
    first-order model:  T_i U_i' = law_i - U_i,      exact delay:  U_i(t) = law_i(t - T_i).

The first-order model is E z' = A z on z = (x, x1, x2, v, v1, v2, U1, U2) with
E = diag(1, 1, 1, M0, M1, M2, T1, T2): a zero load mass or a zero delay makes E singular,
and the finite generalized eigenvalues are the roots of the degenerate system
(massless load, no delay) without a division by zero.
"""
import numpy as np
import scipy.integrate
import scipy.linalg

NAMES = ("M0", "M1", "M2", "k1", "k2", "b1", "b2", "d11", "d12", "d21", "d22",
         "kp1", "kp2", "kV1", "kV2", "kF1", "kF2", "T1", "T2")
# The data of 3.2 (Gorinevsky et al.) with J read as 6.96e-6 kg m^2.
TABLE = dict(C1=2.64e-3, C2=6e-5, rho=2.94e-4, J=6.96e-6, k=1e5, M0=10.0, kV=5e4, kF=1.0)


def _forces(p):
    """Rows of F1, F2 over (x, x1, x2, v, v1, v2)."""
    return np.array([[-p["k1"], p["k1"], 0.0, -p["b1"], p["b1"], 0.0],
                     [-p["k2"], 0.0, p["k2"], -p["b2"], 0.0, p["b2"]]])


def _laws(p):
    """Rows of law_1, law_2 over (x, x1, x2, v, v1, v2)."""
    forces = _forces(p)
    laws = np.zeros((2, 6))
    for i in range(2):
        laws[i, 1 + i] -= p[f"kp{i + 1}"]
        laws[i, 4 + i] -= p[f"kV{i + 1}"]
        laws[i] -= p[f"kF{i + 1}"] * forces[i]
    return laws


def _mechanics(p):
    """Rows of M0 v', M_i v_i' over (x, x1, x2, v, v1, v2) without the motors."""
    forces = _forces(p)
    rows = np.zeros((3, 6))
    rows[0] = forces[0] + forces[1]
    for i in range(2):
        rows[1 + i] = -forces[i]
        rows[1 + i, 4 + i] -= p[f"d2{i + 1}"]
    return rows


def descriptor(p):
    """(E, A) of the first-order model E z' = A z."""
    a = np.zeros((8, 8))
    a[0:3, 3:6] = np.eye(3)
    a[3:6, 0:6] = _mechanics(p)
    a[4, 6], a[5, 7] = p["d11"], p["d12"]
    a[6:8, 0:6] = _laws(p)
    a[6:8, 6:8] = -np.eye(2)
    e = np.diag([1.0, 1.0, 1.0, p["M0"], p["M1"], p["M2"], p["T1"], p["T2"]])
    return e, a


def roots(p) -> np.ndarray:
    """Characteristic roots of the first-order model (finite generalized eigenvalues)."""
    e, a = descriptor(p)
    found = scipy.linalg.eigvals(a, e)
    return found[np.isfinite(found)]


def abscissa(p) -> float:
    return float(roots(p).real.max())


def delay_system(p):
    """The exact delay as x' = A0 x + A1 x(t - T1) + A2 x(t - T2) on (x, x1, x2, v, v1, v2):
    the voltages U_i(t) = law_i(t - T_i) eliminated (M0, M1, M2 > 0)."""
    masses = np.array([p["M0"], p["M1"], p["M2"]])
    a0 = np.zeros((6, 6))
    a0[0:3, 3:6] = np.eye(3)
    a0[3:6] = _mechanics(p) / masses[:, None]
    laws = _laws(p)
    delayed = []
    for i in range(2):
        a = np.zeros((6, 6))
        a[4 + i] = p[f"d1{i + 1}"] * laws[i] / masses[1 + i]
        delayed.append((a, p[f"T{i + 1}"]))
    return a0, delayed


def characteristic(p, lam) -> complex:
    """det(lambda I - A0 - sum A_i e^(-lambda T_i)) of the exact delay system."""
    a0, delayed = delay_system(p)
    m = lam * np.eye(6) - a0 - sum(a * np.exp(-lam * t) for a, t in delayed)
    return complex(np.linalg.det(m))


def equal(M0, M, k, b, d1, d2, kp, kV, kF, T):
    """Two equal manipulators (3.2)."""
    return dict(M0=M0, M1=M, M2=M, k1=k, k2=k, b1=b, b2=b, d11=d1, d12=d1, d21=d2, d22=d2,
                kp1=kp, kp2=kp, kV1=kV, kV2=kV, kF1=kF, kF2=kF, T1=T, T2=T)


def dimensionless(alpha, beta, mu, f, v, tau, s):
    """Equal manipulators with M = k = d1 = 1, so that time and gains are dimensionless."""
    return equal(mu, 1.0, 1.0, beta, 1.0, alpha, s, v, f, tau)


def table(C1, C2, rho, J, k, M0, kV, kF, kp, T, b=0.0):
    """Equal manipulators from the quantities of the table of 3.2: d1 = C1/rho,
    d2 = C2/rho^2, M = J/rho^2 (definitions after (5) and (6))."""
    return equal(M0, J / rho**2, k, b, C1 / rho, C2 / rho**2, kp, kV, kF, T)


def bisect(stable, lo, hi, rel=1e-12):
    """The switch of ``stable`` between lo and hi (either verdict at lo)."""
    side = stable(lo)
    assert stable(hi) != side
    while hi - lo > rel * abs(hi):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) == side else (lo, mid)
    return 0.5 * (lo + hi)


def edges(stable, grid):
    """Every switch of ``stable`` on the increasing ``grid``, bisected."""
    verdicts = [stable(g) for g in grid]
    return [bisect(stable, float(a), float(b)) for a, b, va, vb in zip(grid[:-1], grid[1:], verdicts[:-1],
                                                                     verdicts[1:]) if va != vb], verdicts


def simulate(p, t_end, z0, steps=4000):
    """Integrate the first-order model (M0, T_i > 0) from z0 (DOP853, rtol 1e-10); the
    states at ``steps`` equidistant times."""
    e, a = descriptor(p)
    rate = np.linalg.solve(e, a)
    times = np.linspace(0.0, t_end, steps)
    done = scipy.integrate.solve_ivp(lambda _, z: rate @ z, (0.0, t_end), z0, method="DOP853", t_eval=times,
                                     rtol=1e-10, atol=1e-14 * np.abs(z0).max())
    return times, done.y.T


def stationary(p, l1, l2, Fp, xp1, xp2, t_end):
    """The full equations (6) with the control laws (10) (constants kept, first-order
    model), from the programmed position of arm 1 at rest with the sensors unloaded;
    returns the sensor forces F1, F2 at t_end (the right-hand side is affine: its exact
    propagator, a matrix exponential, instead of a stiff integrator)."""
    def forces(z):
        x, x1, x2, v, v1, v2 = z[:6]
        return (-p["k1"] * (x - x1 - l1) - p["b1"] * (v - v1), -p["k2"] * (x - x2 + l2) - p["b2"] * (v - v2))

    def rhs(_, z):
        x, x1, x2, v, v1, v2, u1, u2 = z
        f1, f2 = forces(z)
        law1 = -p["kp1"] * (x1 - xp1) - p["kV1"] * v1 - p["kF1"] * (f1 - Fp)
        law2 = -p["kp2"] * (x2 - xp2) - p["kV2"] * v2 - p["kF2"] * (f2 + Fp)
        return [v, v1, v2, (f1 + f2) / p["M0"], (-p["d21"] * v1 - f1 + p["d11"] * u1) / p["M1"],
                (-p["d22"] * v2 - f2 + p["d12"] * u2) / p["M2"], (law1 - u1) / p["T1"], (law2 - u2) / p["T2"]]

    z0 = np.array([xp1 + l1, xp1, xp1 + l1 + l2, 0, 0, 0, 0, 0], dtype=float)
    # The right-hand side is affine, z' = A z + c: read A and c off it and step by the exact propagator.
    c = np.array(rhs(0.0, np.zeros(8)), dtype=float)
    a = np.column_stack([np.array(rhs(0.0, e), dtype=float) - c for e in np.eye(8)])
    rest = np.linalg.solve(a, -c)
    return forces(rest + scipy.linalg.expm(a * t_end) @ (z0 - rest))
