"""The final polish of the exact crossing functions (issue 26): a crossing gain takes e^{iωτ} with ωτ exact
(:func:`gain_delay._turn`: the rounding of the product ωτ, ε ωτ, moved a gain next to a resonance by
hundreds of ulps at long delays), and a crossing delay whose phase θ is small takes Newton's method on the
crossing pair D(iω) + g N(iω) e^{−iωτ} = 0 written in C = D + g N (:func:`gain_delay._polish_delay`: there
|D| − |g||N| cancels). Expectations: the crossing pair solved at 50 digits (mpmath's Newton) for the very
double coefficients the generated code hands the search (captured from the generated Python module), at
the points where the search lost most before (benchmarks/crossing_polish.py measures the domain); and the
result, polished on the coefficients evaluated in double-double (:func:`gain_delay._polish_factors`,
:func:`gain_delay._polish_margin`), against the crossing of the coefficients at 50 digits from the same
generated expressions, in Python and, bit for bit, in C."""
from __future__ import annotations

import mpmath as mp
import pytest

from derive import api, runtime

ULPS4 = 4 * 2.0**-53
"""Four ulps, relative, counted at the bottom of a binade (an ulp is 2^-53 to 2^-52 of the value): 4.4e-16."""


def _captured(function: str, entry: str, point: dict):
    """The outputs of the generated Python ``function`` at ``point``, the arguments it passes to the search
    ``entry`` (``_nearest_factors`` or ``_delay_margin``) and the search's own result (before the polish on the
    coefficients in double-double)."""
    module = runtime._module("python", "drill")
    search, seen = getattr(module, entry), {}

    def spy(*args):
        seen["args"] = args
        seen["out"] = search(*args)
        return seen["out"]

    setattr(module, entry, spy)
    try:
        out = getattr(module, function)(**point)
    finally:
        setattr(module, entry, search)
    return out, seen["args"], seen["out"]


class _Stop(Exception):
    pass


EXACT_PAIRS = {"_dd_add": lambda a, b: (mp.mpf(a[0]) + a[1] + b[0] + b[1], 0),
               "_dd_sub": lambda a, b: (mp.mpf(a[0]) + a[1] - b[0] - b[1], 0),
               "_dd_mul": lambda a, b: ((mp.mpf(a[0]) + a[1]) * (mp.mpf(b[0]) + b[1]), 0),
               "_dd_div": lambda a, b: ((mp.mpf(a[0]) + a[1]) / (mp.mpf(b[0]) + b[1]), 0),
               "_dd_sqrt": lambda a: (mp.sqrt(mp.mpf(a[0]) + a[1]), 0)}
"""The module's pair helpers at 50 digits (the value in the first part)."""


def _exact_arguments(function: str, entry: str, point: dict):
    """The arguments the generated Python ``function`` hands its search ``entry`` with its expressions run at
    50 digits (mpmath in place of the module's double helpers): the coefficients of the caller's inputs."""
    module = runtime._module.__wrapped__("python", "drill")  # a copy of its own
    seen = {}

    def stop(*args):
        seen["args"] = args
        raise _Stop

    setattr(module, entry, stop)
    module._check = lambda name, value, domain: mp.mpf(value)
    module._div = lambda a, b: mp.mpf(a) / b
    module._sqrt = mp.sqrt
    module._pow = lambda x, y: mp.mpf(x) ** y
    for name, helper in EXACT_PAIRS.items():
        setattr(module, name, helper)
    with mp.workdps(50), pytest.raises(_Stop):
        getattr(module, function)(**point)
    return seen["args"]


def _value(c, lam):
    return mp.polyval([mp.mpf(x) for x in c][::-1], lam)


def _solved(d, n, gain=None, tau=None, start=(0.0, 0.0)):
    """(ω, unknown) of D(iω) + g N(iω) e^{−iωτ} = 0 at 50 digits, the unknown g (``tau`` given) or τ (``gain``)."""
    with mp.workdps(50):
        def pair(w, u):
            g, t = (u, mp.mpf(tau)) if gain is None else (mp.mpf(gain), u)
            lam = mp.mpc(0, w)
            v = _value(d, lam) + g * mp.exp(-lam * t) * _value(n, lam)
            return [mp.re(v), mp.im(v)]
        return mp.findroot(pair, (mp.mpf(start[0]), mp.mpf(start[1])))


@pytest.mark.parametrize("point", [dict(alpha=6.633918380418474, beta=0.0, mu=0.0012565096061564745,
                                        tau=75.79166280107805),
                                   dict(alpha=0.06284508865486749, beta=0.0, mu=0.00556800554364833,
                                        tau=10.562007904198001)])
def test_a_crossing_gain_at_a_long_delay_is_within_4_ulps(point):
    """ωτ = 2.1e3 and 141: before the polish 1.1e-13 and 1.2e-14 relative off the crossing of its own
    coefficients (1036 and 112 units of 2^-53), then 1.3 and 0.2; the result, polished on the coefficients in
    double-double, within 4 ulps of the crossing of the coefficients at 50 digits."""
    out, (factors, tau, _, _), found = _captured("fstar_exact", "_nearest_factors", point)
    d, _, n = factors[0][:3]
    w, g = _solved(d, n, tau=tau, start=(out["omega_exact"], out["fstar_exact"]))
    assert abs(found[2] - float(g)) <= ULPS4 * float(g), (found, g)
    exact, tau, _, _ = _exact_arguments("fstar_exact", "_nearest_factors", point)
    w, g = _solved(exact[0][0], exact[0][2], tau=tau, start=(out["omega_exact"], out["fstar_exact"]))
    assert abs(out["fstar_exact"] - float(g)) <= ULPS4 * float(g), (out, g)
    c = api.evaluate("drill", "fstar_exact", backend="c", **point)["fstar_exact"]
    assert c == out["fstar_exact"]


def test_a_delay_margin_with_a_tiny_phase_is_within_4_ulps():
    """θ = ωτ0 = 7e-8 (α = 1e-10, μ = 1e-5, a root of D + f N next to the axis): before the polish 4.2e-12
    relative off the crossing of its own coefficients (3.8e4 units of 2^-53), then 0.1; the result, polished
    on the coefficients in double-double, within 4 ulps of the crossing of the coefficients at 50 digits."""
    point = dict(alpha=9.765603015180438e-11, beta=0.0, mu=1.1443058613117466e-05, f=4.54871735619997e-06)
    out, (d, n, _, _, g), found = _captured("tau_margin_exact", "_delay_margin", point)
    w, tau = _solved(d, n, gain=g, start=(out["omega_margin"], out["tau_margin"]))
    assert abs(found[0] - float(tau)) <= ULPS4 * float(tau), (found, tau)
    d, n, _, _, g = _exact_arguments("tau_margin_exact", "_delay_margin", point)
    w, tau = _solved(d, n, gain=g, start=(out["omega_margin"], out["tau_margin"]))
    assert abs(out["tau_margin"] - float(tau)) <= ULPS4 * float(tau), (out, tau)
    c = api.evaluate("drill", "tau_margin_exact", backend="c", **point)["tau_margin"]
    assert c == out["tau_margin"]
