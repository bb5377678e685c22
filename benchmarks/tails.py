"""The digits of the Taylor tails f(u) − T_m(u) the printers emit for sums that cancel at small
arguments (derive/codegen/tails.py): for each function and order, the largest error in ulps of
the series side (|u| in (0, s], both signs) and of the direct side (|u| in [s, 8 s]) against the
tail at 120 digits, evaluated in double as the generated Python evaluates them; s is the order's
switch (tails.SWITCH), or each of --switches to choose it.

    python benchmarks/tails.py [--points 200] [--switches 1 2 3 4]

Prints figures only; tests/test_tails.py asserts the chosen switches."""
from __future__ import annotations

import argparse

import mpmath as mp
import numpy as np
import sympy as sp

from derive.codegen import tails

U = sp.Symbol("u", real=True)


def ulps(expr, reference, points) -> float:
    """The largest error of ``expr`` (double, math) against ``reference`` (120 digits) at ``points``, in ulps."""
    double, exact = sp.lambdify(U, expr, "math"), sp.lambdify(U, reference, "mpmath")
    worst = 0.0
    with mp.workdps(120):
        for u in points:
            r = exact(mp.mpf(float(u)))
            worst = max(worst, float(abs((double(float(u)) - r) / r)) / 2.0 ** -53)
    return worst


def sides(f, order: int, switch: float, points: int) -> tuple[float, float]:
    """(series ulps below the switch, direct ulps above it) of one tail."""
    tail = tails.TAILS[f](order, U)
    below = np.concatenate([np.geomspace(1e-6 * switch, switch, points // 2)[:-1], -np.geomspace(1e-6 * switch,
                                                                                                switch, points // 2)])
    above = np.concatenate([np.linspace(switch, 8 * switch, points // 2), -np.linspace(switch, 8 * switch,
                                                                                      points // 2)])
    return (ulps(tails.series(f, order, U, switch), tail.definition(), below[np.abs(below) < switch]),
            ulps(tail.direct(), tail.definition(), above))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=200)
    parser.add_argument("--switches", type=float, nargs="*", help="switch points to compare (default: the chosen)")
    args = parser.parse_args()
    print("tail               switch  series ulps  direct ulps")
    for f in tails.TAILS:
        for order in range(tails.MAX_ORDER + 1):
            for switch in args.switches or [tails.SWITCH[order]]:
                below, above = sides(f, order, switch, args.points)
                print(f"{f.__name__:>5} order {order}      {switch:5.1f}  {below:11.1f}  {above:11.1f}")


if __name__ == "__main__":
    main()
