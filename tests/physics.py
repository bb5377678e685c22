"""Independent numeric models of the drill system for the tests, written from
Newton's laws (not from forcestab's derivation).

Relative coordinates e = x1 - x2, velocities v1, v2, and the lag state z of the
measured force: T z' = -z + F with F = k e + b (v1 - v2) the sensor force,
U = -kF z the motor voltage, M1 v1' = -d2 v1 - b (v1 - v2) - k e + d1 U,
M2 v2' = b (v1 - v2) + k e.
"""
import numpy as np

TABLE = dict(m1=1.0, M2=0.5, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, JG=1.14e-6, r=0.057, j=350.0)


def drive(m1, JG, r, j, Mp, Mn, phi_n, Un, **_):
    """rho, d1, d2, M1 from the definitions (3), (8), (9) of the paper."""
    rho = r / j
    return rho, Mn / Un / rho, (Mp - Mn) / phi_n / rho**2, m1 + JG / rho**2


def matrix(M1, M2, d1, d2, k, b, kF, T):
    """State matrix on (e, v1, v2, z); T > 0 (lag) or T == 0 (no delay, z dropped)."""
    if T == 0:
        return np.array([
            [0.0, 1.0, -1.0],
            [(-k - d1 * kF * k) / M1, (-d2 - b - d1 * kF * b) / M1, (b + d1 * kF * b) / M1],
            [k / M2, b / M2, -b / M2],
        ])
    return np.array([
        [0.0, 1.0, -1.0, 0.0],
        [-k / M1, (-d2 - b) / M1, b / M1, -d1 * kF / M1],
        [k / M2, b / M2, -b / M2, 0.0],
        [k / T, b / T, -b / T, -1.0 / T],
    ])


def dimensionless(alpha, beta, mu, f, tau):
    """The same physics with M1 = k = d1 = 1, so that time and gains are dimensionless."""
    return matrix(1.0, mu, 1.0, alpha, 1.0, beta, f, tau)


def abscissa(a) -> float:
    return float(np.linalg.eigvals(a).real.max())


def boundary(stable, lo, hi, rel=1e-12):
    """Bisection for the switch of ``stable`` between lo (stable) and hi (unstable)."""
    assert stable(lo) and not stable(hi)
    while hi - lo > rel * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return 0.5 * (lo + hi)


def delay_system(M1, M2, d1, d2, k, b, kF):
    """The exact delay on (e, v1, v2): x' = A0 x + A1 x(t - T) with the motor voltage
    U(t) = -kF F(t - T) acting on the bar."""
    a0 = np.array([
        [0.0, 1.0, -1.0],
        [-k / M1, (-d2 - b) / M1, b / M1],
        [k / M2, b / M2, -b / M2],
    ])
    a1 = np.zeros((3, 3))
    a1[1] = [-d1 * kF * k / M1, -d1 * kF * b / M1, d1 * kF * b / M1]
    return a0, a1


def delay_dimensionless(alpha, beta, mu, f):
    return delay_system(1.0, mu, 1.0, alpha, 1.0, beta, f)


def simulate_dde(a0, a1, tau, t_end, dt, x0):
    """Fixed-step RK4 for x' = A0 x + A1 x(t - tau) with constant history x0 and a
    step that divides tau (the delayed values are grid values or their midpoints by
    linear interpolation)."""
    lag = int(round(tau / dt))
    assert lag >= 1 and abs(lag * dt - tau) < 1e-12 * tau
    steps = int(round(t_end / dt))
    xs = np.zeros((steps + 1, len(x0)))
    xs[0] = x0

    def past(i, half=False):
        j = i - lag
        if j < 0:
            return np.asarray(x0, float)
        return 0.5 * (xs[j] + xs[j + 1]) if half else xs[j]

    for i in range(steps):
        x = xs[i]
        d0, dh, d1 = past(i), past(i, True), past(i + 1)
        k1 = a0 @ x + a1 @ d0
        k2 = a0 @ (x + 0.5 * dt * k1) + a1 @ dh
        k3 = a0 @ (x + 0.5 * dt * k2) + a1 @ dh
        k4 = a0 @ (x + dt * k3) + a1 @ d1
        xs[i + 1] = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return xs
