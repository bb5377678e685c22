"""Timings of the 2-DOF force control models: derivation and study (figures and
tables) of each model, and the sampled stability test in C (Schur–Cohn, no eigenvalue
solver) against numpy eigenvalues of the generated map. Prints figures only.

    PYTHONPATH=. python benchmarks/two_dof.py
"""
import importlib
import time

import numpy as np

from derive import api, studies
from derive.models import two_dof_delay, two_dof_sampled
from derive.pipeline import figures


def timed(fn, *args):
    start = time.perf_counter()
    result = fn(*args)
    return result, time.perf_counter() - start


def main():
    for module in (two_dof_delay, two_dof_sampled):
        name = module.MODEL.name
        derivation, seconds = timed(module.derive)
        study = importlib.import_module(f"{studies.__name__}.{name}")
        result, studied = timed(study.study, derivation)
        drawn = sum(timed(figures.svg, f, "bench")[1] for f in result.figures)
        print(f"{name}: derive {seconds:.2f} s, study {studied:.2f} s, figures {drawn:.2f} s")
    rng = np.random.default_rng(0)
    points = [(float(rng.uniform(1e-4, 0.12)), float(rng.uniform(-0.5, 2.5))) for _ in range(2000)]
    _, c_time = timed(lambda: [api.evaluate("two_dof_sampled", "map_stable", backend="c", tau=t, P=p)
                               for t, p in points])
    def eig():
        for t, p in points:
            out = api.evaluate("two_dof_sampled", "map_matrix", backend="c", tau=t, P=p)
            a = np.array(list(out.values())).reshape(6, 6)
            np.abs(np.linalg.eigvals(a)).max()
    _, e_time = timed(eig)
    print(f"sampled verdicts, {len(points)} points through the API: map_stable (C) {c_time:.3f} s, "
          f"map_matrix (C) + numpy eigvals {e_time:.3f} s")


if __name__ == "__main__":
    main()
