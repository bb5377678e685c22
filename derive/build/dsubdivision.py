"""D-subdivision of a characteristic quasi-polynomial in the plane of a gain g and
a delay τ: the curves on which a root crosses the imaginary axis. Knows no model.

For Q(λ) = D(λ) + g e^{−λτ} N(λ), a root λ = iω (ω > 0) needs
e^{−iωτ} = −D(iω) / (g N(iω)); splitting into real and imaginary parts gives

    g(ω) = |D(iω)| / |N(iω)|,
    cos ωτ = −Re(D N̄) / (g |N|²),   sin ωτ = Im(D N̄) / (g |N|²),

so the boundary is the family of curves (τ_k(ω), g(ω)), τ_k = (θ(ω) + 2πk)/ω with
θ ∈ (0, 2π], k = 0, 1, 2, …; a real root crosses at λ = 0 where g = −D(0)/N(0).
The curves are followed numerically by :mod:`derive.crossings`.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .charpoly import LAMBDA, delays_in


@dataclass(frozen=True)
class GainDelayForm:
    """Q(λ) = λ^zero_roots (D(λ) + g e^{−λτ} N(λ)), D and N polynomials in λ."""

    gain: sp.Symbol
    delay: sp.Expr
    D: sp.Expr
    N: sp.Expr
    zero_roots: int


@dataclass(frozen=True)
class Curves:
    """Symbolic crossing curves in the real frequency ``omega``."""

    omega: sp.Symbol
    gain: sp.Expr
    cos: sp.Expr
    sin: sp.Expr
    theta: sp.Expr
    tau0: sp.Expr
    static_gain: sp.Expr


def gain_delay_form(quasi, gain: sp.Symbol, lam=LAMBDA) -> GainDelayForm:
    """Split ``quasi`` as D(λ) + g e^{−λτ} N(λ) with one delay τ and the gain g only
    in the delayed term; common structural factors λ are removed. ValueError if the
    quasi-polynomial does not have this form."""
    quasi = sp.expand(quasi)
    delays = delays_in(quasi, lam)
    if len(delays) != 1:
        raise ValueError(f"need exactly one delay, found {len(delays)}")
    tau = delays[0]
    e = sp.exp(-lam * tau)
    delayed = sp.expand(quasi.coeff(e))
    d = sp.expand(quasi - delayed * e)
    n = sp.expand(delayed / gain)
    if d.has(gain) or n.has(gain) or d.has(sp.exp) or n.has(sp.exp) or sp.expand(n * gain - delayed) != 0:
        raise ValueError(f"the quasi-polynomial is not D(λ) + {gain} e^(-λ{tau}) N(λ)")
    zeros = 0
    while sp.expand(d.subs(lam, 0)) == 0 and sp.expand(n.subs(lam, 0)) == 0 and (d != 0 or n != 0):
        d, n = sp.expand(sp.cancel(d / lam)), sp.expand(sp.cancel(n / lam))
        zeros += 1
    return GainDelayForm(gain, tau, d, n, zeros)


def crossing_curves(form: GainDelayForm, lam=LAMBDA, omega: sp.Symbol | None = None) -> Curves:
    """The curves g(ω), θ(ω) and τ_0(ω) = θ/ω by the real/imaginary split."""
    w = omega if omega is not None else sp.Symbol("omega", positive=True)
    dr, di = (sp.expand(x) for x in sp.expand_complex(form.D.subs(lam, sp.I * w)).as_real_imag())
    nr, ni = (sp.expand(x) for x in sp.expand_complex(form.N.subs(lam, sp.I * w)).as_real_imag())
    n2 = nr**2 + ni**2
    g = sp.sqrt((dr**2 + di**2) / n2)
    cos = -(dr * nr + di * ni) / (g * n2)
    sin = (di * nr - dr * ni) / (g * n2)
    theta = sp.atan2(-sin, -cos) + sp.pi
    static = sp.cancel(-form.D.subs(lam, 0) / form.N.subs(lam, 0)) if form.N.subs(lam, 0) != 0 else sp.oo
    return Curves(w, g, cos, sin, theta, theta / w, static)


def crossing_speed(form: GainDelayForm, lam=LAMBDA) -> sp.Expr:
    """E(λ) with dλ/dg = E(λ)/g at a root on a crossing curve: from
    Q = D + g e^{−λτ} N = 0, dλ/dg = D N / (g (D′N − D N′ + τ D N)). A pair of roots
    enters the right half-plane with growing g where Re E(iω) > 0."""
    d, n = form.D, form.N
    return d * n / (sp.diff(d, lam) * n - d * sp.diff(n, lam) + form.delay * d * n)
