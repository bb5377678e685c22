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


@dataclass(frozen=True)
class AffineGainDelayForm:
    """Q(λ) = λ^zero_roots (D(λ) + e^{−λτ} (R(λ) + g N(λ))), D, R and N polynomials
    in λ: the gain g is one of several gains fed back through the delay."""

    gain: sp.Symbol
    delay: sp.Expr
    D: sp.Expr
    R: sp.Expr
    N: sp.Expr
    zero_roots: int


def affine_gain_delay_form(quasi, gain: sp.Symbol, lam=LAMBDA) -> AffineGainDelayForm:
    """Split ``quasi`` as D(λ) + e^{−λτ} (R(λ) + g N(λ)) with one delay τ and the gain
    g only in the delayed term, affinely; common structural factors λ are removed.
    ValueError if the quasi-polynomial does not have this form."""
    quasi = sp.expand(quasi)
    delays = delays_in(quasi, lam)
    if len(delays) != 1:
        raise ValueError(f"need exactly one delay, found {len(delays)}")
    tau = delays[0]
    e = sp.exp(-lam * tau)
    delayed = sp.expand(quasi.coeff(e))
    d = sp.expand(quasi - delayed * e)
    n = sp.expand(delayed.coeff(gain))
    r = sp.expand(delayed - n * gain)
    if any(p.has(gain) or p.has(sp.exp) for p in (d, r, n)) or n == 0:
        raise ValueError(f"the quasi-polynomial is not D(λ) + e^(-λ{tau}) (R(λ) + {gain} N(λ))")
    zeros = 0
    while all(sp.expand(p.subs(lam, 0)) == 0 for p in (d, r, n)):
        d, r, n = (sp.expand(sp.cancel(p / lam)) for p in (d, r, n))
        zeros += 1
    return AffineGainDelayForm(gain, tau, d, r, n, zeros)


@dataclass(frozen=True)
class AffineCurves:
    """The branches g₊(ω) ≥ g₋(ω) of the crossing curves of an affine form, real where
    ``radicand`` ≥ 0 (no crossing at ω otherwise)."""

    plus: Curves
    minus: Curves
    radicand: sp.Expr


def affine_crossing_curves(form: AffineGainDelayForm, lam=LAMBDA, omega: sp.Symbol | None = None) -> AffineCurves:
    """The two branches g±(ω) of the crossing curves of an affine form.

    A root λ = iω needs |R + g N| = |D| at λ = iω, a quadratic in g:
    |N|² g² + 2 Re(R N̄) g + |R|² − |D|² = 0, so
    g± = (−Re(R N̄) ± √(Re(R N̄)² − |N|² (|R|² − |D|²))) / |N|²
    (real where the radicand is ≥ 0), and then e^{−iωτ} = −D conj(R + g N) / |D|²:
    cos ωτ = −Re(D conj(R + g N)) / |D|², sin ωτ = Im(D conj(R + g N)) / |D|².
    The static crossing (λ = 0) is at g = −(D(0) + R(0)) / N(0)."""
    w = omega if omega is not None else sp.Symbol("omega", positive=True)

    def parts(p):
        return [sp.expand(x) for x in sp.expand_complex(p.subs(lam, sp.I * w)).as_real_imag()]

    (dr, di), (rr, ri), (nr, ni) = parts(form.D), parts(form.R), parts(form.N)
    n2, d2 = nr**2 + ni**2, dr**2 + di**2
    cross = rr * nr + ri * ni
    radicand = cross**2 - n2 * (rr**2 + ri**2 - d2)
    n0 = form.N.subs(lam, 0)
    static = sp.cancel(-(form.D + form.R).subs(lam, 0) / n0) if n0 != 0 else sp.oo
    branches = []
    for sign in (1, -1):
        g = (-cross + sign * sp.sqrt(radicand)) / n2
        pr, pi = rr + g * nr, ri + g * ni
        cos = -(dr * pr + di * pi) / d2
        sin = (di * pr - dr * pi) / d2
        theta = sp.atan2(-sin, -cos) + sp.pi
        branches.append(Curves(w, g, cos, sin, theta, theta / w, static))
    return AffineCurves(branches[0], branches[1], radicand)


def affine_crossing_speed(form: AffineGainDelayForm, lam=LAMBDA) -> sp.Expr:
    """dλ/dg at a root of D + e^{−λτ} (R + g N) = 0, in λ and g: with
    e^{−λτ} = −D/(R + g N) at the root,
    dλ/dg = D N / ((R + g N) D′ − D (R′ + g N′) + τ D (R + g N)).
    A pair of roots enters the right half-plane with growing g where Re dλ/dg > 0."""
    d, r, n, g = form.D, form.R, form.N, form.gain
    p = r + g * n
    return d * n / (p * sp.diff(d, lam) - d * sp.diff(p, lam) + form.delay * d * p)
