"""Benchmark of the exact critical gain without an eigenvalue solver: the generated C
``kF_star_exact`` (ctypes call) and the standalone Python one against the exact
engine's bisection (``critical_gain`` with method ``exact``) at the same robots, as
ratios measured in one run, with the evaluations each crossing search needed.

    python benchmarks/exact_gains.py

Prints figures only; nothing is asserted (tests/test_exact_gains.py asserts values)."""
from __future__ import annotations

import ctypes
import statistics
import time

from derive import api, gain_delay, runtime, sweeps

DRIVE = dict(JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, M2=0.5, b=0.0)
ROBOTS = [dict(m1=1.0, k=5e3, T=0.002), dict(m1=1.0, k=5e3, T=0.02), dict(m1=2.0, k=8e3, T=0.015),
          dict(m1=10.0, k=1e4, T=0.02), dict(m1=1.0, k=5e3, T=0.2)]


def per_call(fn, repeat=20) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    spec = runtime.manifest()["models"]["drill"]["functions"]["kF_star_exact"]
    names = [i["name"] for i in spec["inputs"]]
    library = ctypes.CDLL(str(runtime.compile_c("drill")))
    fn = runtime.c_function(library, spec["backends"]["c"])
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double] * len(names) + [ctypes.POINTER(ctypes.c_double)] * 2
    out = [ctypes.c_double(), ctypes.c_double()]
    module = runtime._module("python", "drill")
    calls = [0]
    point = gain_delay._point

    def counted(*args):
        calls[0] += 1
        return point(*args)

    print("robot (m1 kg, k N/m, T ms) | kF* exact V/N | evaluations | C us | Python ms | bisection ms | "
          "bisection / C | Python / C")
    for robot in ROBOTS:
        values = {**DRIVE, **robot}
        args = [values[n] for n in names]
        c_time = per_call(lambda: fn(*args, *[ctypes.byref(o) for o in out]), repeat=200)
        py_time = per_call(lambda: module.kF_star_exact(*args))
        bisection = per_call(lambda: api.critical_gain("drill", "kF", method="exact", **values), repeat=3)
        form = sweeps._form("drill", api.evaluate("drill", "dimensionless", kF=0.0, **values))
        tau = api.evaluate("drill", "dimensionless", kF=0.0, **values)["tau"]
        gain_delay._point = counted
        calls[0] = 0
        gain_delay.nearest_gains(form.d, form.n, form.p, form.q, tau)
        gain_delay._point = point
        print(f"({robot['m1']:g}, {robot['k']:g}, {1e3 * robot['T']:g}) | {out[0].value:.6g} | {calls[0]} | "
              f"{1e6 * c_time:.1f} | {1e3 * py_time:.2f} | {1e3 * bisection:.0f} | {bisection / c_time:.0f} | "
              f"{py_time / c_time:.0f}")


if __name__ == "__main__":
    main()
