"""Benchmarks of the exact delay engine (derive.spectral): time per rightmost-root
evaluation for the drill model, a 200x200 exact (tau, f) chart on all cores, and
the same quasi-polynomials through QPmR (PyPI ``qpmr``) for a ratio.

    python benchmarks/delay_engine.py [--grid 200] [--workers 2]

Prints figures only; nothing is asserted (the tests assert values)."""
from __future__ import annotations

import argparse
import os
import statistics
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from derive import api, spectral

PAPER = dict(alpha=1.2546658229829983, beta=0.0, mu=0.011368169126445952)
POINTS = [dict(f=0.89, tau=0.107), dict(f=0.89, tau=0.533), dict(f=46.0, tau=0.533), dict(f=5.0, tau=3.0)]


def matrices(f, alpha=PAPER["alpha"], beta=PAPER["beta"], mu=PAPER["mu"]):
    out = api.evaluate("drill", "dde_matrices", alpha=alpha, beta=beta, mu=mu, f=f)
    n = 3
    return (np.array([[out[f"A0[{i},{j}]"] for j in range(n)] for i in range(n)]),
            np.array([[out[f"A1[{i},{j}]"] for j in range(n)] for i in range(n)]))


def per_call(fn, repeat=30) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _row(args):
    f, taus = args
    a0, a1 = matrices(f)
    return [spectral.rightmost(a0, [(a1, tau)], count=1, right_of=0.0).unstable() for tau in taus]


def engine_chart(taus, fs, workers: int) -> tuple[float, np.ndarray]:
    """Unstable-root counts on fs x taus from the root finder, rows spread over processes."""
    t = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        counts = np.array(list(pool.map(_row, [(f, taus) for f in fs])))
    return time.perf_counter() - t, counts


def dsubdivision_chart(taus, fs) -> tuple[float, np.ndarray]:
    """The same counts from the D-subdivision curves and the crossing directions."""
    from derive import crossings, models
    from derive.studies.drill import Numerics
    num = Numerics(models.derivation("drill"))
    gain, theta, speed = num.gain, num.theta, num.speed
    p = (PAPER["alpha"], PAPER["beta"], PAPER["mu"])
    t = time.perf_counter()
    counts = crossings.unstable_counts(lambda x: gain(*p, x), lambda x: theta(*p, x),
                                          lambda x, y: float(np.real(speed(*p, 1j * x, y))), taus, fs,
                                          np.geomspace(1e-3, 1e3, 20001))
    return time.perf_counter() - t, counts


def quasi(f, tau):
    """Coefficients of det(lambda I - A0 - A1 e^{-lambda tau}), ascending, for QPmR."""
    a0, a1 = matrices(f)
    p0 = np.poly(a0)
    p1 = np.poly(a0 + a1) - p0
    return np.array([p0[::-1], np.concatenate([p1[::-1][:-1], [0.0]])]), np.array([0.0, tau])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", type=int, default=200)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--check", type=int, default=40, help="rows and columns checked by the root finder")
    args = parser.parse_args()
    print("rightmost roots of the drill model (tol 1e-10), one core")
    print(f"{'f':>6} {'tau':>6} {'N':>4} {'accuracy':>10} {'abscissa':>12} {'ms/call':>8}")
    ours = {}
    for p in POINTS:
        a0, a1 = matrices(p["f"])
        found = spectral.rightmost(a0, [(a1, p["tau"])], count=1, right_of=0.0)
        ours[(p["f"], p["tau"])] = per_call(lambda: spectral.rightmost(a0, [(a1, p["tau"])], count=1, right_of=0.0))
        print(f"{p['f']:6g} {p['tau']:6g} {found.nodes:4d} {found.accuracy:10.2e} {found.abscissa:12.8f} "
              f"{1e3 * ours[(p['f'], p['tau'])]:8.2f}")
    taus, fs = np.linspace(0.01, 3.0, args.grid), np.linspace(0.05, 12.0, args.grid)
    seconds, counts = dsubdivision_chart(taus, fs)
    print(f"\n{args.grid}x{args.grid} exact (tau, f) chart, alpha, mu of the paper, by D-subdivision: {seconds:.1f} s "
          f"({np.count_nonzero(counts == 0)} stable points)")
    sub = slice(None, None, max(1, args.grid // args.check))
    seconds, checked = engine_chart(taus[sub], fs[sub], args.workers)
    points = checked.size
    print(f"root finder on every {max(1, args.grid // args.check)}th row and column ({points} points, "
          f"{args.workers} worker(s)): {seconds:.1f} s, {1e3 * seconds / points:.2f} ms per point, "
          f"{args.workers * 1e3 * seconds / points:.2f} core-ms per point; "
          f"{np.count_nonzero(checked != counts[sub, sub])} disagreements with the D-subdivision labels; "
          f"a full {args.grid}x{args.grid} chart by the root finder alone: ~{seconds * args.grid**2 / points:.0f} s")
    try:
        import qpmr
    except ImportError:
        print("\nqpmr is not installed: pip install qpmr")
        return
    print("\nthe same quasi-polynomials through QPmR (region Re in [-1, 1], Im in [0, 15])")
    print(f"{'f':>6} {'tau':>6} {'qpmr ms':>9} {'ours ms':>9} {'ratio':>7}")
    for p in POINTS:
        coefs, delays = quasi(p["f"], p["tau"])
        theirs = per_call(lambda: qpmr.qpmr(coefs, delays, region=(-1, 1, 0, 15), e=1e-10), repeat=5)
        mine = per_call(lambda: spectral.rightmost(*spectral.companion(coefs, delays), count=3, right_of=-0.5),
                        repeat=5)
        print(f"{p['f']:6g} {p['tau']:6g} {1e3 * theirs:9.1f} {1e3 * mine:9.1f} {theirs / mine:7.1f}")
    coefs, delays = qpmr.examples.vyhlidal2014qpmr_01()
    theirs = per_call(lambda: qpmr.qpmr(coefs, delays, region=(-10, 2, 0, 30), e=1e-10), repeat=5)
    mine = per_call(lambda: spectral.rightmost(*spectral.companion(coefs, delays), count=6), repeat=5)
    print(f"QPmR example 1 (s + e^-s): qpmr {1e3 * theirs:.1f} ms, ours {1e3 * mine:.1f} ms, ratio {theirs / mine:.1f}")


if __name__ == "__main__":
    main()
