"""Start-up cost of a one-number evaluation: the wall time of
`forcestab eval drill fstar ...` over that of `python -c "import numpy"`, both as
fresh processes, interleaved and repeated; prints the median of each and their
ratio (target: at most 3). Also lists any heavy package the evaluation imported.

    python benchmarks/startup.py [--repeat 15]
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

EVAL = [sys.executable, "-m", "derive.cli", "eval", "drill", "fstar", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1"]
NUMPY = [sys.executable, "-c", "import numpy"]
PROBE = ("import sys; from derive import cli; cli.main(['eval', 'drill', 'fstar', 'alpha=0.5', 'beta=0', 'mu=0.3', "
         "'tau=0.1']); print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'jinja2', 'matplotlib', "
         "'casadi', 'scipy')), file=sys.stderr)")


def wall(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15)
    repeat = parser.parse_args().repeat
    wall(EVAL), wall(NUMPY)  # warm the file cache
    evals, numpys = [], []
    for _ in range(repeat):
        evals.append(wall(EVAL))
        numpys.append(wall(NUMPY))
    heavy = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True).stderr.strip()
    e, n = statistics.median(evals), statistics.median(numpys)
    print(f"forcestab eval: {1e3 * e:.0f} ms, python -c 'import numpy': {1e3 * n:.0f} ms (medians of {repeat})")
    print(f"ratio {e / n:.2f} (target <= 3); heavy packages imported by eval: {heavy}")


if __name__ == "__main__":
    main()
