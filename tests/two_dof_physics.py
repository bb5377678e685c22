"""Independent numerics for the 2-DOF force control model (Tóth, Stépán), written
from Newton's laws in the physical coordinates x (workpiece), y (actuator), not from
forcestab's derivation: M q'' + K q = f with the actuator force f = (1 − P) k_s (y_m − x_m)
(deviation from F_d) formed from the measured states."""
import numpy as np
import scipy.linalg as sl

PAPER = dict(m=5.0, M=100.0, k=5.0e5, ks=1.0e6)


def matrices(m, M, k, ks):
    mass = np.diag([m, M])
    stiffness = np.array([[k + ks, -ks], [-ks, ks]])
    return mass, stiffness


def force_gain(P, ks):
    """f = G q_m: the actuator force (2) in the deviations, from F_m = k_s (y_m − x_m) + F_d."""
    return np.array([[0.0, 0.0], [-(1 - P) * ks, (1 - P) * ks]])


def first_order(P, m, M, k, ks):
    """x' = A0 x + A1 x_m on x = (x, y, x', y')."""
    mass, stiffness = matrices(m, M, k, ks)
    inv = np.linalg.inv(mass)
    a0 = np.zeros((4, 4))
    a0[:2, 2:] = np.eye(2)
    a0[2:, :2] = -inv @ stiffness
    a1 = np.zeros((4, 4))
    a1[2:, :2] = inv @ force_gain(P, ks)
    return a0, a1


def modes(m, M, k, ks):
    """Natural angular frequencies and mass-normalized mode shapes by scipy.linalg.eigh."""
    mass, stiffness = matrices(m, M, k, ks)
    w2, phi = sl.eigh(stiffness, mass)
    return np.sqrt(w2), phi


def charfun(lam, tau, P, m, M, k, ks):
    """det(λ² M + K − G e^{−λτ}) by numpy, for arrays of λ."""
    mass, stiffness = matrices(m, M, k, ks)
    g = force_gain(P, ks)
    lam = np.asarray(lam, complex)
    e = np.exp(-lam * tau)
    mats = lam[..., None, None]**2 * mass + stiffness - e[..., None, None] * g
    return np.linalg.det(mats)


def zoh_map(tau, P, m, M, k, ks):
    """One sampling period with zero-order hold and one-step delay by scipy expm of
    the augmented system, on (x_m, y_m, x, y, x', y') with x_m = x(t_{j-1})."""
    a0, _ = first_order(P, m, M, k, ks)
    mass, _ = matrices(m, M, k, ks)
    b = np.zeros((4, 2))
    b[2:, :] = np.linalg.inv(mass) @ force_gain(P, ks)
    aug = np.zeros((6, 6))
    aug[:4, :4] = a0
    aug[:4, 4:] = b
    e = sl.expm(aug * tau)
    result = np.zeros((6, 6))
    result[2:, 2:] = e[:4, :4]
    result[2:, :2] = e[:4, 4:]
    result[:2, 2:4] = np.eye(2)
    return result


def generator_roots(tau, P, m, M, k, ks, nodes=60):
    """Characteristic roots of x' = A0 x + A1 x(t − τ) as eigenvalues of the Chebyshev
    collocation of the infinitesimal generator on [−τ, 0] (Breda, Maset, Vermiglio)."""
    a0, a1 = first_order(P, m, M, k, ks)
    if tau == 0:
        return np.linalg.eigvals(a0 + a1)
    n = nodes
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.hstack([2, np.ones(n - 1), 2]) * (-1) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1 / c) / (dx + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    d *= 2 / tau                       # θ = τ (x − 1)/2 ∈ [−τ, 0], θ_0 = 0, θ_n = −τ
    dim = a0.shape[0]
    big = np.kron(d, np.eye(dim))
    big[:dim, :] = 0
    big[:dim, :dim] = a0
    big[:dim, -dim:] = a1
    return np.linalg.eigvals(big)


def simulate_zoh(tau, P, periods, m, M, k, ks, substeps=40):
    """Integrate M q'' + K q = f between samples with the held force f_j = G q(t_{j-1})
    (classical RK4 with ``substeps`` steps per period); returns |q| at the samples."""
    a0, _ = first_order(P, m, M, k, ks)
    mass, _ = matrices(m, M, k, ks)
    inv = np.linalg.inv(mass)
    g = force_gain(P, ks)
    state = np.array([1e-3, 0.0, 0.0, 0.0])
    held_q = np.zeros(2)
    h = tau / substeps
    out = []
    for _ in range(periods):
        force = np.concatenate([np.zeros(2), inv @ (g @ held_q)])
        held_q = state[:2].copy()
        for _ in range(substeps):
            k1 = a0 @ state + force
            k2 = a0 @ (state + h / 2 * k1) + force
            k3 = a0 @ (state + h / 2 * k2) + force
            k4 = a0 @ (state + h * k3) + force
            state = state + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(np.linalg.norm(state))
    return np.array(out)


def simulate_dde(taus, gains, duration, step, m, M, k, ks):
    """x' = A0 x + A1 x(t − τ) for a batch of (τ, P), classical RK4 with a history buffer
    (τ a multiple of the step; the delayed value at half steps by cubic interpolation).
    Initial function: x = (1e-3, 0, 0, 0) on [−τ, 0]. Returns the trajectories of |x|."""
    taus, gains = np.asarray(taus, float), np.asarray(gains, float)
    lags = np.rint(taus / step).astype(int)
    assert np.allclose(lags * step, taus, rtol=0, atol=1e-12) and lags.min() >= 2
    mats = [first_order(p, m, M, k, ks) for p in gains]
    a0 = np.array([a for a, _ in mats])
    a1 = np.array([b for _, b in mats])
    steps = int(round(duration / step))
    batch = len(taus)
    history = np.zeros((steps + lags.max() + 2, batch, 4))
    offset = lags.max()
    history[:offset + 1] = np.array([1e-3, 0.0, 0.0, 0.0])
    rows = np.arange(batch)

    def rhs(x, delayed):
        return np.einsum("bij,bj->bi", a0, x) + np.einsum("bij,bj->bi", a1, delayed)

    def lagged(i, half):
        """x(t_i − τ + half·h) per batch member; cubic (4-point) interpolation at half steps."""
        j = offset + i - lags
        if not half:
            return history[j, rows]
        p0, p1, p2, p3 = (history[j + s, rows] for s in (-1, 0, 1, 2))
        return (-p0 + 9 * p1 + 9 * p2 - p3) / 16

    norms = np.empty((steps, batch))
    x = history[offset].copy()
    for i in range(steps):
        d0, dh, d1 = lagged(i, False), lagged(i, True), lagged(i + 1, False)
        k1 = rhs(x, d0)
        k2 = rhs(x + step / 2 * k1, dh)
        k3 = rhs(x + step / 2 * k2, dh)
        k4 = rhs(x + step * k3, d1)
        x = x + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        history[offset + i + 1] = x
        norms[i] = np.linalg.norm(x, axis=1)
    return norms
