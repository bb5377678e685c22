"""Cost of the interval certificate below a critical gain (``critical_gain(...,
certify_interval=True)``, derive.certify_interval: every gain from the start to
``confirmed_stable_at`` proven stable in balls with the gain as an interval): per model and
method a few seeded points, the CPU time of the call without and with the certificate, their
ratio, the pieces of the cover and whether it was proven.

    python benchmarks/first_change.py [--points N]

Prints figures only; nothing is asserted (tests/test_first_change.py asserts values)."""
from __future__ import annotations

import argparse
import random
import statistics
import time

from derive import sweeps
from derive.decide import Undecided

COOPERATING = dict(alpha=1.356, beta=0.0, mu=1.489, f=0.563, v=2.230, tau=0.4296)


def _drill(rng: random.Random) -> dict:
    return dict(alpha=10 ** rng.uniform(-1, 1), beta=0.0 if rng.random() < 0.3 else 10 ** rng.uniform(-2, 0),
                mu=10 ** rng.uniform(-1, 1), tau=10 ** rng.uniform(-2, 0))


def _act_and_wait(rng: random.Random) -> dict:
    return dict(alpha=10 ** rng.uniform(-2, -0.5), zeta=10 ** rng.uniform(-1.3, 0.3), K=rng.randint(1, 4))


def _cooperating(rng: random.Random) -> dict:
    return {k: v * 2 ** rng.uniform(-1, 1) for k, v in COOPERATING.items()}


def _robot(rng: random.Random) -> dict:
    return dict(JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, M2=0.5, b=0.0,
                m1=10 ** rng.uniform(0, 1), k=10 ** rng.uniform(3.5, 4), T=10 ** rng.uniform(-2.7, -1.5))


CASES = [("drill", "f", "exact", _drill), ("drill", "kF", "exact", _robot), ("drill", "f", "lag", _drill),
         ("drill", "f", "pade22", _drill), ("drill", "f", "pade12", _drill), ("drill", "f", "eig", _drill),
         ("act_and_wait", "P", "jury", _act_and_wait), ("act_and_wait", "P", "eig", _act_and_wait),
         ("cooperating", "s", "exact", _cooperating), ("cooperating", "s", "lag", _cooperating),
         ("cooperating", "s", "eig", _cooperating)]
"""(model, gain, method, the seeded point of the other parameters)."""


def _timed(call) -> tuple[float, dict]:
    start = time.process_time()
    result = call()
    return time.process_time() - start, result


SPENT: list[float] = []
"""CPU seconds of each certificate (sweeps._first_change, timed apart from the call around it)."""
_first_change = sweeps._first_change


def _timed_certificate(*args, **kwargs):
    spent, found = _timed(lambda: _first_change(*args, **kwargs))
    SPENT.append(spent)
    return found


sweeps._first_change = _timed_certificate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=3, help="seeded points per model and method (default 3)")
    args = parser.parse_args()
    print("| model | gain | method | points | proven | call (median s) | certificate (median s) | ratio (median) "
          "| pieces (median, max) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for model, gain, method, point in CASES:
        calls, proofs, ratios, pieces, proven, done = [], [], [], [], 0, 0
        for i in range(args.points):
            params = point(random.Random(1000 + i))
            try:
                plain, _ = _timed(lambda: sweeps.critical_gain(model, gain, method=method, **params))
                found = sweeps.critical_gain(model, gain, method=method, certify_interval=True, **params)
            except (ValueError, Undecided):
                continue
            done += 1
            cost = SPENT[-1]
            calls.append(plain)
            proofs.append(cost)
            ratios.append(cost / plain if plain else float("inf"))
            pieces.append(found["first_change"]["pieces"])
            proven += found["first_change"]["proven"]
        if not done:
            print(f"| {model} | {gain} | {method} | 0 | – | – | – | – | – |")
            continue
        print(f"| {model} | {gain} | {method} | {done} | {proven} | {statistics.median(calls):.3f} | "
              f"{statistics.median(proofs):.3f} | {statistics.median(ratios):.2f} | "
              f"{statistics.median(pieces):.0f}, {max(pieces)} |", flush=True)


if __name__ == "__main__":
    main()
