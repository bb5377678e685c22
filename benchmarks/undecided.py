"""The undecided share of every polynomial and matrix method of every model, decided by
the run-time deciders (derive.decide, with the certified escalation of derive.certify)
on the generated Python outputs at seeded log-uniform points over each function's
accurate domain, against the 50-digit roots or eigenvalues built from the equations
(derive.pipeline.reference.run_method: independent of the decider). Prints per
model/method the points, the undecided share, the undecided ones outside the boundary
band (reference margin beyond 1e-6, or a data perturbation of 1e-6 that does not reach
the boundary) and the wrong decided verdicts; docs/verdicts.md quotes the figures.
Derives every model (SymPy): a build-layer benchmark, not part of the test suite.

    python benchmarks/undecided.py [--points 500] [--seed 0] [--model two_dof_sampled]
"""
from __future__ import annotations

import argparse
import sys
import time

from derive import models
from derive.pipeline import reference


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=500, help="points per method (default 500)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--model", action="append", help="only these models (default: all)")
    args = parser.parse_args(argv)
    wrong = 0
    print(f"{'model':16} {'method':14} {'points':>6} {'undecided':>10} {'outside band':>12} {'wrong':>5} {'CPU s':>6}")
    for model in args.model or models.names():
        derivation = models.derivation(model)
        for i, method in enumerate(derivation.stability):
            start = time.process_time()
            fig = reference.run_method(derivation, method, args.points, args.seed + 100 + i)
            if fig is None:
                continue
            share = fig.undecided / fig.points if fig.points else 0.0
            print(f"{model:16} {method.name:14} {fig.points:6d} {share:10.2%} {fig.outside_band:12d} {fig.wrong:5d} "
                  f"{time.process_time() - start:6.1f}", flush=True)
            for note in (fig.failures or [])[:3]:
                print(f"    {note}")
            wrong += fig.wrong
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
