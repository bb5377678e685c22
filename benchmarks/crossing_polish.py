"""The digits of the generated exact crossing functions (issue 26): at seeded log-uniform points of each
function's inputs (1e-3 … 1e3, 10 % of the nonnegative ones 0, as the differential run draws an input without
a declared range), the relative error of the generated Python module's result against the crossing pair
D(iω) + e^{−iωτ}(R(iω) + g N(iω)) = 0 solved at 50 digits by mpmath's Newton from the result:

* ``search``: for the double coefficients the generated code hands the search (the search's own error; of
  either side of a gain search that asks for both, the larger);
* ``total``: for the coefficients (and the scaling of the outputs) evaluated at 50 digits from the same
  generated expressions at the same inputs (the search's error plus the rounding of the coefficients).

Prints max, median, and the shares within 4 ulps and within 1e-15, per function.

    python benchmarks/crossing_polish.py [--points 100] [--seed 0] [--function drill.fstar_exact ...] [--source]

Prints figures only; tests/test_crossings_polish.py asserts the points where the search lost most before."""
from __future__ import annotations

import argparse
import inspect
import math
import re
import statistics

import mpmath as mp
import numpy as np

from derive import gain_delay, runtime

FUNCTIONS = ("drill.fstar_exact", "drill.kF_star_exact", "drill.tau_margin_exact", "drill.T_margin_exact",
             "two_dof_delay.stable_P_exact", "cooperating.sstar_exact", "cooperating.kp_star_exact")
ULPS4 = 4 * 2.0**-53
"""Four ulps, relative, counted at the bottom of a binade (an ulp is 2^-53 to 2^-52 of the value)."""


def _value(c, lam):
    return mp.polyval([mp.mpf(x) for x in c][::-1], lam) if len(c) else mp.mpf(0)


def _gain_residual(factor, tau, w, g):
    d, r, n, m = factor[:4]
    lam = mp.mpc(0, w)
    turn = mp.exp(-lam * tau)
    return lam**m * (_value(d, lam) + turn * _value(r, lam)) + g * turn * _value(n, lam)


def _pair(residual, start):
    def split(*x):
        v = residual(*x)
        return [mp.re(v), mp.im(v)]
    return mp.findroot(split, tuple(mp.mpf(s) for s in start))


def _nearest(factors, tau, w, g):
    """(ω, g) at 50 digits of the crossing the search found: of each factor's crossing next to (ω, g) (a
    product can have two close crossings) the one nearest g."""
    tau, found = mp.mpf(tau), []
    for factor in factors:
        try:
            found.append(_pair(lambda x, y, f=factor: _gain_residual(f, tau, x, y), (w, g)))
        except (ZeroDivisionError, ValueError):  # Newton did not converge for this factor
            continue
    if not found:
        raise ValueError("no crossing next to the result")
    return min(found, key=lambda x: abs(x[1] - g))


def _delay(d, n, g, w, tau):
    """(ω, τ) of the crossing delay at 50 digits."""
    g = mp.mpf(g)
    return _pair(lambda x, t: _value(d, mp.mpc(0, x)) + g * mp.exp(-mp.mpc(0, x) * t) * _value(n, mp.mpc(0, x)),
                 (w, tau))


class _Spied:
    """The generated module of ``model`` with its search entries recording their arguments and results; with
    ``exact``, a second copy whose expressions run in mpmath and whose searches return the 50-digit crossing
    from the double module's result."""

    def __init__(self, model: str, exact: bool = False, double=None, source: bool = False):
        self.module, self.seen = runtime._module.__wrapped__("python", model), {}  # a copy of its own
        for entry in ("_nearest_factors", "_delay_margin"):
            if hasattr(self.module, entry):
                if source:
                    setattr(self.module, entry, getattr(gain_delay, entry))
                setattr(self.module, entry, self._exact(entry, double) if exact else self._spy(entry))
        if exact:
            self.module._check = lambda name, value, domain: mp.mpf(value)
            self.module._div = lambda a, b: mp.mpf(a) / b if b != 0 else mp.nan
            self.module._sqrt = mp.sqrt
            self.module._pow = lambda x, y: mp.mpf(x) ** y
            exact_pairs = {"_dd_add": lambda a, b: (mp.mpf(a[0]) + a[1] + b[0] + b[1], 0),
                           "_dd_sub": lambda a, b: (mp.mpf(a[0]) + a[1] - b[0] - b[1], 0),
                           "_dd_mul": lambda a, b: ((mp.mpf(a[0]) + a[1]) * (mp.mpf(b[0]) + b[1]), 0),
                           "_dd_div": lambda a, b: ((mp.mpf(a[0]) + a[1]) / (mp.mpf(b[0]) + b[1]), 0),
                           "_dd_sqrt": lambda a: (mp.sqrt(mp.mpf(a[0]) + a[1]), 0),
                           "_polish_factors": lambda factors, lows, tau, found: found}
            for name, value in exact_pairs.items():  # the pair code at 50 digits; no polish of exact values
                if hasattr(self.module, name):
                    setattr(self.module, name, value)

    def _spy(self, entry):
        search = getattr(self.module, entry)

        def spy(*args):
            self.seen.update(entry=entry, args=args, out=search(*args))
            return self.seen["out"]
        return spy

    @staticmethod
    def _exact(entry, double):
        def gains(factors, tau, sides, lower):
            out, found = double.seen["out"], []
            for k, side in ((0, 1), (2, 2)):
                w, g = _nearest(factors, tau, out[k + 1], out[k]) if sides & side else (mp.nan, mp.nan)
                found += [g, w]
            return (*found, 0)

        def delay(d, n, p, q, g):
            tau, w = double.seen["out"][:2]
            w, tau = _delay(d, n, g, w, tau)
            return tau, w, 0
        return gains if entry == "_nearest_factors" else delay


def _search_error(seen) -> float:
    if seen["entry"] == "_delay_margin":
        d, n, _, _, g = seen["args"]
        tau, w = seen["out"][:2]
        return float(abs((tau - _delay(d, n, g, w, tau)[1]) / tau))
    factors, tau, sides, _ = seen["args"]
    errors = [0.0]
    for k, side in ((0, 1), (2, 2)):
        g, w = seen["out"][k], seen["out"][k + 1]
        if sides & side and w > 0.0 and math.isfinite(g):
            errors.append(float(abs((g - _nearest(factors, tau, w, g)[1]) / g)))
    return max(errors)


def _inputs(fn):
    source = inspect.getsource(fn)
    names = list(inspect.signature(fn).parameters)
    return names, {n: re.search(rf'{n} = _check\("{n}", {n}, "(\w+)"\)', source).group(1) for n in names}


def measure(name: str, points: int, seed: int, source: bool = False) -> dict:
    model, function = name.split(".")
    double = _Spied(model, source=source)
    exact = _Spied(model, exact=True, double=double)
    fn, reference = getattr(double.module, function), getattr(exact.module, function)
    names, domains = _inputs(fn)
    rng = np.random.default_rng(seed)
    search, total = [], []
    with mp.workdps(50):
        for _ in range(50 * points):
            if len(search) == points:
                break
            point = {n: (0.0 if domains[n] == "nonnegative" and rng.random() < 0.1
                         else math.exp(rng.uniform(math.log(1e-3), math.log(1e3)))) for n in names}
            try:
                out = fn(**point)
            except Exception:  # outside the domain or undecided: not measured
                continue
            key = next(iter(out))
            if not (math.isfinite(out[key]) and out[key] != 0.0):
                continue
            try:
                truth = reference(**point)[key]
                search.append(_search_error(double.seen))
            except (ZeroDivisionError, ValueError):  # Newton did not converge: not measured
                continue
            total.append(float(abs((out[key] - truth) / truth)))
    return {kind: (max(v), statistics.median(v), sum(x <= ULPS4 for x in v) / len(v),
                   sum(x <= 1e-15 for x in v) / len(v), len(v)) for kind, v in (("search", search), ("total", total))}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--function", action="append", help="model.function (repeatable; default all)")
    parser.add_argument("--source", action="store_true", help="the searches of derive/gain_delay.py instead of the "
                        "generated modules' own (the working tree's, before regenerating)")
    args = parser.parse_args(argv)
    print("function | error | points | max | median | within 4 ulps | within 1e-15")
    for name in args.function or FUNCTIONS:
        for kind, (top, median, ulps, tight, count) in measure(name, args.points, args.seed, args.source).items():
            print(f"{name} | {kind} | {count} | {top:.2g} | {median:.2g} | {ulps:.1%} | {tight:.1%}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
