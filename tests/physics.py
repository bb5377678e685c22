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
