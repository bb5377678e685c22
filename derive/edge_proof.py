"""An edge of an exact-delay sweep proven as a value: the crossing condition
F(ω, t) = det Δ(iω; t) = 0, Δ(λ; t) = λI − A0(t) − Σ_i A_i(t) e^{−λτ_i(t)}, two real
equations (Re F, Im F) in the crossing frequency ω and the swept input t (a gain of the
matrices, or a delay τ_i = t), solved by Newton's method from the engine's root and
proven by the Krawczyk test in balls (Arb through python-flint). Knows no model.

The matrices and their derivatives in t are the generated function evaluated on dual
numbers of balls (:func:`derive.balls.slope_evaluator`), so every entry encloses the exact
value of the model's expression at the double inputs over the whole ball of t. The
Jacobian columns come from Jacobi's formula, ∂F = Σ_j det(Δ with column j replaced by
column j of ∂Δ; a column of ∂Δ that is exactly zero adds nothing), with ∂Δ/∂ω = i(I + Σ τ_i A_i e^{−iωτ_i}) and
∂Δ/∂t = −A0′ − Σ (A_i′ − iω τ_i′ A_i) e^{−iωτ_i}.

**Krawczyk** (real 2 × 2): with x̃ the Newton point, X = x̃ + [−r, r]², Y ≈ J(x̃)⁻¹,
K = x̃ − Y F(x̃) + (I − Y J(X))(X − x̃) ⊂ interior(X) proves that F has exactly one zero
in X, and that it lies in K; the edge's enclosure is K's t-interval.

**Transversal**: dλ/dt = −F_t/F_λ (F_λ = −i F_ω) enclosed over the complex box
λ ∈ [−r_ω, r_ω] + iX_ω, t ∈ X_t; its real part of one sign proves that the root on the
axis is simple and crosses it with nonzero speed, from left to right as t moves in that
sign's direction. python-flint is imported only here, and only when an edge is proven."""
from __future__ import annotations

import math
from dataclasses import dataclass

PRECISIONS = (106, 212)
"""Bits of the ball arithmetic, tried in turn."""
RADII = (2e-13, 2e-12, 2e-10)
"""Relative half-widths of the Krawczyk box, tried in turn (the first gives a relative
width of the enclosure ≤ 1e-12 where the crossing is simple and well conditioned)."""
NEWTON_STEPS = 40


@dataclass(frozen=True)
class Crossing:
    """A proven crossing: the swept input's enclosure [``lo``, ``hi``], the frequency's
    [``omega_lo``, ``omega_hi``], the real part of dλ/dt over the box [``rate_lo``,
    ``rate_hi``] (None where its sign is not proven), and the precision."""

    lo: float
    hi: float
    omega_lo: float
    omega_hi: float
    rate_lo: float | None
    rate_hi: float | None
    bits: int

    @property
    def transversal(self) -> bool:
        return self.rate_lo is not None and (self.rate_lo > 0 or self.rate_hi < 0)


def _flint():
    import flint  # noqa: PLC0415 -- only when an edge is proven
    return flint


def _down(x) -> float:
    return math.nextafter(float(x), -math.inf)


def _up(x) -> float:
    return math.nextafter(float(x), math.inf)


class _Condition:
    """F, F_λ and F_t of the crossing condition at balls (λ, t)."""

    def __init__(self, evaluate, delays: list[tuple[float | None, bool]]):
        self.evaluate, self.delays = evaluate, delays

    def at(self, lam, t):
        flint = _flint()
        outputs = self.evaluate(flint.ctx.prec, t)
        n = len(outputs[0])
        acb, mat = flint.acb, flint.acb_mat
        value = lambda m: mat([[acb(x.value) for x in row] for row in m])  # noqa: E731
        slope = lambda m: mat([[acb(x.slope) for x in row] for row in m])  # noqa: E731
        eye = mat([[acb(int(i == j)) for j in range(n)] for i in range(n)])
        delta = eye * lam - value(outputs[0])
        d_lam = eye
        d_t = -slope(outputs[0])
        for a, (fixed, swept) in zip(outputs[1:], self.delays):
            tau = acb(t) if swept else acb(fixed)
            e = (-lam * tau).exp()
            av = value(a)
            delta -= av * e
            d_lam += av * (tau * e)
            d_t -= (slope(a) - av * (lam * int(swept))) * e
        rows, dl, dt = delta.tolist(), d_lam.tolist(), d_t.tolist()

        def replaced(other):
            total = acb(0)
            for j in range(n):
                if all(other[i][j].is_zero() for i in range(n)):
                    continue  # an exact zero column adds 0 (and Arb's det of a singular ball matrix is loose)
                total += mat([[other[i][k] if k == j else rows[i][k] for k in range(n)] for i in range(n)]).det()
            return total

        return delta.det(), replaced(dl), replaced(dt)

    def real(self, omega, t):
        """(F as (Re, Im), the real Jacobian [[∂ω Re, ∂t Re], [∂ω Im, ∂t Im]]) at balls ω, t."""
        flint = _flint()
        f, f_lam, f_t = self.at(flint.acb(0, omega), t)
        f_omega = f_lam * flint.acb(0, 1)
        return (f.real, f.imag), ((f_omega.real, f_t.real), (f_omega.imag, f_t.imag))


def _solve(jac, rhs):
    """The 2 × 2 solve on the midpoints (floats of arb)."""
    (a, b), (c, d) = [[float(x.mid()) for x in row] for row in jac]
    det = a * d - b * c
    if not (det != 0 and math.isfinite(det)):
        return None
    r0, r1 = rhs
    return (d * r0 - b * r1) / det, (a * r1 - c * r0) / det


def _newton(condition: _Condition, omega: float, t: float):
    """The Newton point (ω, t) as exact balls at the working precision, or None."""
    flint = _flint()
    w, g = flint.arb(omega), flint.arb(t)
    for _ in range(NEWTON_STEPS):
        f, jac = condition.real(w, g)
        if not all(x.is_finite() for x in (*f, *jac[0], *jac[1])):
            return None
        step = _solve(jac, (float(f[0].mid()), float(f[1].mid())))
        if step is None:
            return None
        w, g = flint.arb((w.mid() - step[0]).mid()), flint.arb((g.mid() - step[1]).mid())
        if abs(step[0]) <= 1e-25 * abs(float(w)) and abs(step[1]) <= 1e-25 * abs(float(g)):
            break
    return (w, g) if float(w) > 0 and float(g) != 0 else None


def _krawczyk(condition: _Condition, w, g, rho: float):
    """The Krawczyk image K (ω, t) of the box of relative half-width ``rho`` around (w, g)
    if it lies in the box's interior, else None."""
    flint = _flint()
    rw, rg = rho * abs(float(w)), rho * abs(float(g))
    box = (flint.arb(w, rw), flint.arb(g, rg))
    f, jac_mid = condition.real(w, g)
    _, jac = condition.real(*box)
    (a, b), (c, d) = [[float(x.mid()) for x in row] for row in jac_mid]
    det = a * d - b * c
    if not (det != 0 and math.isfinite(det)):
        return None
    y = [[flint.arb(d / det), flint.arb(-b / det)], [flint.arb(-c / det), flint.arb(a / det)]]
    centre = (w, g)
    k = []
    for i in range(2):
        term = centre[i] - (y[i][0] * f[0] + y[i][1] * f[1])
        for j in range(2):
            m = int(i == j) - (y[i][0] * jac[0][j] + y[i][1] * jac[1][j])
            term += m * (box[j] - centre[j])
        k.append(term)
    inside = all(k[i].is_finite() and k[i].lower() > box[i].lower() and k[i].upper() < box[i].upper()
                 for i in range(2))
    return (k, box) if inside else None


def _rate(condition: _Condition, box):
    """Re dλ/dt = Re(−F_t/F_λ) over λ ∈ [−r_ω, r_ω] + iX_ω, t ∈ X_t (a ball), or None."""
    flint = _flint()
    omega, t = box
    lam = flint.acb(flint.arb(0, float(omega.rad())), omega)
    _, f_lam, f_t = condition.at(lam, t)
    if f_lam.contains(0):
        return None
    rate = (-f_t / f_lam).real
    return rate if rate.is_finite() else None


def prove(evaluate, delays: list[tuple[float | None, bool]], omega: float, t: float) -> tuple[Crossing | None, str]:
    """The crossing near (``omega``, ``t``) proven (see the module docstring), or None
    with the reason. ``evaluate(bits, t_ball)``: the matrices A0, A1, … as nested duals
    (:func:`derive.balls.slope_evaluator`); ``delays``: per delayed matrix (fixed τ, False)
    or (None, True) for the swept delay τ = t."""
    from . import balls
    if not (omega > 0 and math.isfinite(omega) and math.isfinite(t) and t != 0):
        return None, f"no crossing pair to prove at omega = {omega:.6g} (a real root crosses, or none)"
    condition = _Condition(evaluate, delays)
    why = "the Krawczyk test failed on every box"
    for bits in PRECISIONS:
        with balls.precision(bits):
            try:
                start = _newton(condition, omega, t)
            except (balls.Ambiguous, ZeroDivisionError, ValueError) as error:
                why = f"the matrices could not be evaluated in balls ({error})"
                continue
            except balls.NotStraightLine as error:
                return None, f"the matrices are not straight-line code ({error})"
            if start is None:
                why = "Newton's method on the crossing pair did not converge"
                continue
            for rho in RADII:
                try:
                    found = _krawczyk(condition, *start, rho)
                except (balls.Ambiguous, ZeroDivisionError, ValueError):
                    found = None
                if found is None:
                    continue
                (k_omega, k_t), box = found
                rate = _rate(condition, box)
                proven = rate is not None and (rate > 0 or rate < 0)
                return Crossing(_down(k_t.lower()), _up(k_t.upper()), _down(k_omega.lower()), _up(k_omega.upper()),
                                _down(rate.lower()) if proven else None, _up(rate.upper()) if proven else None,
                                bits), ""
    return None, why
