"""Start-up cost where users wait (issue 23): the CPU time (user + system) of
`forcestab eval drill fstar ...` and of `forcestab stability drill ...` (the exact
engine) over that of `python -c "import numpy"`, each as a fresh process, interleaved,
the minimum of --repeat runs (CPU time, not wall time, so that other load on the
machine counts less; the measurement is derive.bench.startup, also in `forcestab
bench`). Targets: eval <= 2x, stability <= 3x. Also lists any heavy package the
evaluation imported (tests/test_light_start.py guards that list).

    python benchmarks/startup.py [--repeat 10] [--json]
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys

from derive import bench

PROBE = ("import sys; from derive import cli; cli.main(['eval', 'drill', 'fstar', 'alpha=0.5', 'beta=0', 'mu=0.3', "
         "'tau=0.1']); print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'jinja2', 'matplotlib', "
         "'casadi', 'scipy')), file=sys.stderr)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    result = bench.startup(args.repeat)
    result["heavy_imported_by_eval"] = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True,
                                                      check=True).stderr.strip()
    if args.json:
        print(json.dumps(result, indent=1))
        return
    numpy = result["cpu_s"]["import numpy"]
    print(f"python -c 'import numpy': {1e3 * numpy:.0f} ms CPU (min of {result['repeat']})")
    for name, target in result["target"].items():
        print(f"forcestab {name}: {1e3 * result['cpu_s'][name]:.0f} ms CPU, ratio {result['ratio'][name]:.2f} "
              f"(target <= {target:g})")
    print(f"heavy packages imported by eval: {result['heavy_imported_by_eval']}")


if __name__ == "__main__":
    main()
