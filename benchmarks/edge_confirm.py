"""Cost and width of the certified confirmation of proven exact-delay edges
(derive.sweeps._confirmation: the verdicts at the proven enclosure's stable end·(1 − δ) and
unstable end·(1 + δ), the double engine first, balls where it is undecided): per edge the
CPU time of the confirmation and its share of the whole call, the confirmed bracket's
relative width and how each side was decided, over a few points per model (the README
robot and four more drill robots, drill and cooperating delay margins, two_dof_delay
interval edges, cooperating critical gains, cooperating ``exact_unequal``, and an own
delay model when its generated folder is given).

    python benchmarks/edge_confirm.py [--own DIR]   # DIR: forcestab generate --model examples/force_1dof.py --out DIR

Prints figures only; nothing is asserted (tests/test_edge_confirm.py asserts values)."""
from __future__ import annotations

import argparse
import math
import random
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from derive import api, runtime, sweeps

DRIVE = dict(JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, M2=0.5, b=0.0)
ROBOTS = [dict(m1=2.0, k=8e3, T=0.015), dict(m1=1.0, k=5e3, T=0.002), dict(m1=1.0, k=5e3, T=0.02),
          dict(m1=10.0, k=1e4, T=0.02), dict(m1=1.0, k=5e3, T=0.2)]
COOPERATING = dict(alpha=1.356, beta=0.0, mu=1.489, f=0.563, v=2.230, tau=0.4296)


def _log_uniform(rng, lo, hi):
    return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


def cases(own: Path | None):
    """(label, call) of each sweep measured."""
    for robot in ROBOTS:
        yield (f"drill kF critical {robot}", lambda r=robot: api.critical_gain("drill", "kF", **DRIVE, **r))
    yield ("drill tau margin f=3", lambda: api.delay_margin("drill", "tau", alpha=0.5, beta=0.1, mu=0.3, f=3.0))
    rng = np.random.default_rng(200)
    for _ in range(3):
        p = dict(m=_log_uniform(rng, 1, 2000), M=_log_uniform(rng, 0.5, 100), k=_log_uniform(rng, 1e3, 1e5),
                 ks=_log_uniform(rng, 1e5, 1e8), tau=_log_uniform(rng, 1e-3, 2e-2))
        yield (f"two_dof_delay P intervals {({k: round(v, 4) for k, v in p.items()})}",
               lambda p=p: api.stable_intervals("two_dof_delay", "P", -2.0, 20.0, samples=201, **p))
    for seed in range(3):  # as tests/test_edge_proof.py: the paper's point, each within a factor 1.3
        rng = random.Random(100 + seed)
        p = {"beta": 0.0, **{k: v * math.exp(rng.uniform(math.log(1 / 1.3), math.log(1.3)))
                             for k, v in COOPERATING.items() if k != "beta"}}
        yield (f"cooperating s critical (seed {100 + seed})", lambda p=p: api.critical_gain("cooperating", "s", **p))
    yield ("cooperating tau margin s=5", lambda: api.delay_margin(
        "cooperating", "tau", **{k: v for k, v in COOPERATING.items() if k != "tau"}, s=5.0))
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_cooperating import unequal_points, without
    point = next(unequal_points(1, seed=15))
    yield ("cooperating kp1 critical (exact_unequal)",
           lambda: api.critical_gain("cooperating", "kp1", method="exact_unequal", **without(point, "kp1")))
    if own is not None:
        runtime.use(own)
        for T in (0.002, 0.01, 0.05):
            yield (f"force_1dof kp critical T={T}", lambda T=T: api.critical_gain("force_1dof", "kp", T=T))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--own", type=Path, help="the generated folder of examples/force_1dof.py")
    own = parser.parse_args().own
    original = sweeps._confirmation
    measured = []

    def timed(model, m, call, gain, lo, hi, up):
        start = time.process_time()
        found, said = original(model, m, call, gain, lo, hi, up)
        spent = time.process_time() - start
        width = (found.unstable_at - found.stable_at) / abs(0.5 * (lo + hi)) \
            if found and found.stable_at is not None and found.unstable_at is not None else None
        measured.append((spent, width, found.by if found else ("contradicted",) * 2))
        return found, said
    sweeps._confirmation = timed
    print("sweep | edges | confirmation ms per edge (median, max) | share of the call | confirmed width "
          "(max, relative) | decided by")
    every = []
    for label, call in cases(own):
        measured.clear()
        start = time.process_time()
        try:
            call()
        except (ValueError, api.Undecided) as error:
            print(f"{label} | failed: {error}")
            continue
        total = time.process_time() - start
        if not measured:
            print(f"{label} | 0 | – | – | – | –")
            continue
        spent = [s for s, _, _ in measured]
        every += spent
        widths = [w for _, w, _ in measured if w is not None]
        by = sorted({b for _, _, pair in measured for b in pair})
        print(f"{label} | {len(measured)} | {1e3 * statistics.median(spent):.1f}, {1e3 * max(spent):.1f} | "
              f"{sum(spent) / total:.0%} of {1e3 * total:.0f} ms | "
              f"{max(widths):.2g} ({len(widths)} of {len(measured)} both sides) | {', '.join(by)}")
    print(f"all {len(every)} edges: confirmation {1e3 * statistics.median(every):.1f} ms median, "
          f"{1e3 * max(every):.1f} ms max (CPU)")


if __name__ == "__main__":
    main()
