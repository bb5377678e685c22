"""The stability boundary of 3.2: (18) on the imaginary axis, its real and imaginary
parts, the D-subdivision curves (19)–(20) with their zeros and asymptote, the static
boundary P = 0; the case τ = 0 of (17) and the band rule from the root sensitivities
at P = 1."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, zero
from .. import _two_dof as two_dof
from .parameters import MODEL
from .physics import Characteristic


@dataclass(frozen=True)
class Curves:
    """(18)-(20) and the static boundary."""

    charfun_modal: sp.Expr  # (18) at λ = iω, modal coordinates
    re_p: sp.Expr        # real part on λ = iω, physical coordinates
    im_p: sp.Expr        # imaginary part
    im_factors: list     # the factors of the imaginary part
    tau_n: sp.Expr       # (19)
    on_sin_zero: sp.Expr  # sin(ω τ_n) for integer n
    p_n_modal: sp.Expr   # P(ω) - 1 of (20), modal parameters
    p_n_phys: sp.Expr    # the same, physical parameters
    p_n_value: sp.Expr   # P(ω)
    zeros: list          # zeros of D0(iω)
    asym_sq: sp.Expr     # the asymptote ω² of P(ω)
    modal_asym_check: bool  # the modal form's asymptote is k/m
    static: list         # gains with a root λ = 0
    d0_zeros_modal: sp.Expr  # D0(iω) factored, modal form


@dataclass(frozen=True)
class Bands:
    """(17) at τ = 0 and the band rule of 3.2."""

    no_delay: sp.Expr    # D(0)/(k ks): λ² real and negative iff positive
    quadratic: tuple     # c2, c1, c0 of D at τ = 0 in μ = λ²
    mu_disc: sp.Expr     # its discriminant
    mu_squares: sp.Expr  # the same as a sum of squares
    D: sp.Expr           # D(λ) in the modal coordinates
    sensitivity: list    # Re dλ/dP at λ = iω_ni, P = 1
    band_rule: list      # their signs


def curves(ph: two_dof.Physics, ch: Characteristic) -> Curves:
    """(18) on the imaginary axis, real and imaginary parts (ω > 0, τ ≥ 0, P real);
    Im = −(P − 1) N(ω) sin ωτ gives (19), Re = 0 on it (20); zeros and asymptote of
    P(ω) − 1; static boundary D(0) = 0; P = 1 leaves D0 only."""
    s = ph.symbols
    m, k, P = s["m"], s["k"], s["P"]
    tau, n, omega = MODEL.symbols("tau", "n", "omega")
    lam = charpoly.LAMBDA
    integer_n = sp.Symbol("n", integer=True, nonnegative=True)
    (d0_m, n_m, _), (d0_p, n_p, _) = ch.modal, ch.phys
    on_axis = {lam: sp.I * omega}
    charfun_modal = sp.expand(ch.det_modal.subs(on_axis))

    def parts(d0, nn):
        value = sp.expand(d0.subs(on_axis) + (P - 1) * nn.subs(on_axis) * sp.exp(-sp.I * omega * tau))
        re, im = (sp.expand(sp.expand_complex(e)) for e in value.as_real_imag())
        return re, im

    re_m, _ = parts(d0_m, n_m)
    re_p, im_p = parts(d0_p, n_p)
    # Im = −(P − 1) N(ω) sin ωτ: the factors give P = 1, N = 0 and sin ωτ = 0, i.e. (19).
    im_factors = [f for f, _ in sp.factor_list(im_p)[1]]
    tau_n = sp.solve(omega * tau - n * sp.pi, tau)[0]
    on_sin_zero = sp.sin(omega * tau_n.subs(n, integer_n))

    def gain(re):
        # On τ = nπ/ω the real part is affine in P, c1 P + c0, so P − 1 = −c0/c1 − 1; with
        # σ = (−1)^n (σ² = 1) a denominator σ^d moves up as σ^d, the rest is factored.
        on_curve = sp.expand(re.subs(tau, integer_n * sp.pi / omega))
        c1, c0 = sp.Poly(on_curve, P).all_coeffs()
        sign = sp.Dummy("sign")
        num, den = sp.fraction(sp.cancel((-c0 / c1 - 1).xreplace({(-1)**integer_n: sign})))
        d = sp.Poly(den, sign).degree()
        return sp.factor(num * sign**d / sp.cancel(den / sign**d)).xreplace({sign: (-1)**integer_n}).subs(integer_n, n)

    p_n_modal = gain(re_m)
    p_n_phys = gain(re_p)

    zeros = sp.solve(sp.expand(d0_p.subs(lam, sp.I * omega)), omega)
    (asym_sq,) = sp.solve(n_p.subs(lam, sp.I * omega), omega**2)
    den_modal = sp.fraction(sp.together(p_n_modal))[1]
    modal_asym = sp.solve(sp.expand(den_modal), omega**2)
    modal_asym_check = zero.vanishes_with_square_roots(ph.modal_values(modal_asym[0]) - k / m) if modal_asym else False
    static = sp.solve(sp.factor(ch.det_phys.subs(lam, 0)), P)
    d0_zeros_modal = sp.factor(d0_m.subs(lam, sp.I * omega))
    return Curves(charfun_modal=charfun_modal, re_p=re_p, im_p=im_p, im_factors=im_factors, tau_n=tau_n,
                  on_sin_zero=on_sin_zero, p_n_modal=p_n_modal, p_n_phys=p_n_phys, p_n_value=1 + p_n_phys,
                  zeros=zeros, asym_sq=asym_sq, modal_asym_check=modal_asym_check, static=static,
                  d0_zeros_modal=d0_zeros_modal)


def bands(ph: two_dof.Physics, ch: Characteristic) -> Bands:
    """(17), τ = 0: D is quadratic in μ = λ²; both μ real and negative (roots on the
    imaginary axis, marginal stability) iff the product D(0)/(m M) > 0, given sum < 0 and
    discriminant > 0. Band rule (3.2): Re dλ/dP at λ = iω_ni, P = 1 (dλ/dP = −∂D/∂P / ∂D/∂λ)."""
    s = ph.symbols
    m, M, k, ks, P, om1, om2 = (s[n] for n in ("m", "M", "k", "ks", "P", "omega_n1", "omega_n2"))
    tau = MODEL.parameter("tau").symbol
    lam = charpoly.LAMBDA
    d0_m, n_m, _ = ch.modal
    mu = sp.Symbol("mu")
    quadratic = sp.Poly(sp.expand(ch.det_phys.subs(tau, 0)).subs(lam, sp.sqrt(mu)), mu)
    c2, c1, c0 = quadratic.all_coeffs()
    no_delay = sp.factor(c0 / (k * ks))
    mu_disc = sp.expand(c1**2 - 4 * c2 * c0)
    mu_squares = sp.expand((M * (k + ks) - P * ks * m)**2 + 4 * P * m * M * ks**2)

    D = d0_m + (P - 1) * n_m * sp.exp(-lam * tau)
    sensitivity = []
    for wi in (om1, om2):
        # dλ/dP = c e^{−iω_ni τ} with c = −N(iω_ni)/D0′(iω_ni) free of τ: Re = Re c cos + Im c sin,
        # the real part of the quotient without its denominator |e^{iω_ni τ}|² = sin² + cos²,
        # which factor kept as a factor of the expanded real part (and replaced by 1 then).
        c = sp.cancel((-sp.diff(D, P) * sp.exp(lam * tau) / sp.diff(D, lam)).subs(P, 1).subs(lam, sp.I * wi))
        re_c, im_c = c.as_real_imag()
        factored = sp.factor(sp.expand(re_c * sp.cos(wi * tau) + im_c * sp.sin(wi * tau)))
        # simplify (of the real part of the quotient, as before) only where a cosine is left.
        sensitivity.append(factored if not factored.has(sp.cos) and not c.has(tau) else sp.simplify(
            sp.expand_complex(sp.re(sp.expand((-sp.diff(D, P) / sp.diff(D, lam)).subs(P, 1).subs(lam, sp.I * wi))))))
    return Bands(no_delay=no_delay, quadratic=(c2, c1, c0), mu_disc=mu_disc, mu_squares=mu_squares, D=D,
                 sensitivity=sensitivity, band_rule=[sp.sign(e) for e in sensitivity])
