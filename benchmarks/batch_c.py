"""Batch C entry points and compiled chart verdicts, measured on this machine (CPU time, one process).

1. ns per point of ``<name>_many`` against a C loop of the scalar call, in a C driver (the same
   seeded valid points, both results checked bit for bit; :func:`derive.bench.c_loop_vs_many`), for drill
   ``fstar`` (a closed form),
   drill ``state_matrix`` (a 3x3 matrix) and two_dof_sampled ``map_matrix`` (a 6x6 matrix of libm calls), at
   ``-O2`` (no vectorization) and with the run time's flags :data:`derive.runtime.C_FLAGS` (the closed-form
   ``_many`` loops vectorize), also for this CPU (``-march=native``);
2. through ctypes: a Python loop of the scalar call (the run time's ``call_many`` before) against
   one ``_many`` call (``runtime.call_many`` now);
3. CPU µs per point of ``chart.decide_points`` with the Python decider at every point (before)
   and with the generated verdict in C (now), act_and_wait ``jury`` and two_dof_sampled ``schur``.

    python benchmarks/batch_c.py [--points 20000] [--generated DIR]

Prints a Markdown section (benchmarks/results.md, "Batch C").
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import valid_points as vp  # noqa: E402

from derive import api, bench, chart, runtime  # noqa: E402

CASES = [("drill", "fstar"), ("drill", "state_matrix"), ("two_dof_sampled", "map_matrix")]
FLAGS = ["-std=c99 -O2 -ffp-contract=off", " ".join(runtime.C_FLAGS), " ".join(runtime.C_FLAGS) + " -march=native"]
CHARTS = [("act_and_wait", "jury", "P", "zeta"), ("two_dof_sampled", "schur", "P", "tau")]



def _ctypes(model: str, name: str, points: list[dict]) -> tuple[float, float]:
    """ns per point: a Python loop of the scalar call through ctypes, one ``_many`` call."""
    spec = api.describe(model).functions[name]
    columns = {n: np.array([p[n] for p in points]) for n in spec.input_names}
    fn = runtime._c_function(model, spec.backends["c"], len(spec.inputs), len(spec.outputs))
    buffers = runtime._c_buffers(spec)
    rows = np.stack([columns[n] for n in spec.input_names], axis=1).tolist()

    def loop():
        for row in rows:
            fn(*row, *buffers)

    scalar = bench._cpu(loop)
    many = bench._cpu(lambda: runtime.call_many(model, spec, "c", columns))
    return 1e9 * scalar / len(points), 1e9 * many / len(points)


def _chart(model: str, method: str, x: str, y: str, side: int) -> tuple[float, float, int]:
    """CPU µs per point of decide_points: the decider everywhere, the compiled verdict; and the points
    at which the two verdicts differ."""
    m = api.describe(model).stability[method]
    function = api.describe(model).functions[m.function]
    base = vp.valid(model)
    grid_x, grid_y = np.meshgrid(*(base[n] * np.geomspace(1 / 30, 30, side) for n in (x, y)))
    columns = {n: np.full(grid_x.size, base[n]) for n in function.input_names}
    columns[x], columns[y] = grid_x.ravel(), grid_y.ravel()
    started = time.process_time()
    now = chart.decide_points(model, m, "c", columns)
    compiled = time.process_time() - started
    started = time.process_time()
    before = chart.decide_points(model, m, "c", columns, compiled=False)
    decider = time.process_time() - started
    return 1e6 * decider / grid_x.size, 1e6 * compiled / grid_x.size, int(np.count_nonzero(now[0] != before[0]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=20000)
    parser.add_argument("--side", type=int, default=60, help="chart grid side (points: side^2)")
    parser.add_argument("--generated", type=Path, default=ROOT / "generated", help="the generated folder")
    args = parser.parse_args()
    lines = ["## Batch C (`benchmarks/batch_c.py`)", "", *(f"- {k}: {v}" for k, v in bench.machine().items()), "",
             "| function | points | C loop of the scalar call, ns/point | `_many`, ns/point | ratio | flags |",
             "|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for model, name in CASES:
            points = vp.random_points(model, name, args.points, seed=1)
            for flags in FLAGS:
                a, b = bench.c_loop_vs_many(model, name, points, Path(tmp), tuple(flags.split()), args.generated)
                lines.append(f"| {model} {name} | {len(points)} | {a:.1f} | {b:.1f} | {a / b:.2f}× | "
                             f"gcc `{flags}` |")
    lines += ["", "| function | points | ctypes loop of the scalar call, ns/point | one `_many` call "
              "(`runtime.call_many`), ns/point | ratio |", "|---|---|---|---|---|"]
    for model, name in CASES:
        points = vp.random_points(model, name, args.points, seed=1)
        a, b = _ctypes(model, name, points)
        lines.append(f"| {model} {name} | {len(points)} | {a:.0f} | {b:.1f} | {a / b:.3g}× |")
    lines += ["", "| chart | points | decider at every point, CPU µs/point | C verdict (`_many`), CPU µs/point | "
              "ratio | verdicts that differ |", "|---|---|---|---|---|---|"]
    for model, method, x, y in CHARTS:
        a, b, differ = _chart(model, method, x, y, args.side)
        lines.append(f"| {model} {method} ({x}, {y}) | {args.side ** 2} | {a:.1f} | {b:.1f} | {a / b:.3g}× | "
                     f"{differ} |")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
