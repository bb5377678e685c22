"""Start-up cost where users wait (issue 23): the CPU time (user + system) of
`forcestab eval drill fstar ...` and of `forcestab stability drill ...` (the exact
engine) over that of `python -c "import numpy"`, each as a fresh process, interleaved,
the minimum of --repeat runs (CPU time, not wall time, so that other load on the
machine counts less). Targets: eval <= 2x, stability <= 3x. Also lists any heavy
package the evaluation imported (tests/test_light_start.py guards that list).

    python benchmarks/startup.py [--repeat 10] [--json]
"""
from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys

POINT = ["alpha=0.5", "beta=0", "mu=0.3", "tau=0.1"]
COMMANDS = {
    "import numpy": [sys.executable, "-c", "import numpy"],
    "eval": [sys.executable, "-m", "derive.cli", "eval", "drill", "fstar", *POINT],
    "stability": [sys.executable, "-m", "derive.cli", "stability", "drill", *POINT, "f=2"],
}
TARGETS = {"eval": 2.0, "stability": 3.0}
PROBE = ("import sys; from derive import cli; cli.main(['eval', 'drill', 'fstar', 'alpha=0.5', 'beta=0', 'mu=0.3', "
         "'tau=0.1']); print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'jinja2', 'matplotlib', "
         "'casadi', 'scipy')), file=sys.stderr)")


def cpu(command: list[str]) -> float:
    """CPU seconds (user + system) of one fresh process running ``command``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(command, check=True, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime


def measure(repeat: int = 10) -> dict:
    """Minimum CPU time of each command over ``repeat`` interleaved runs, and the ratios."""
    for command in COMMANDS.values():
        cpu(command)  # warm the file cache
    times: dict[str, list[float]] = {name: [] for name in COMMANDS}
    for _ in range(repeat):
        for name, command in COMMANDS.items():
            times[name].append(cpu(command))
    best = {name: min(values) for name, values in times.items()}
    heavy = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True).stderr.strip()
    return {"cpu_s": best, "ratio": {name: best[name] / best["import numpy"] for name in TARGETS},
            "target": TARGETS, "repeat": repeat, "heavy_imported_by_eval": heavy}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--json", action="store_true")
    result = measure(parser.parse_args().repeat)
    if "--json" in sys.argv:
        print(json.dumps(result, indent=1))
        return
    numpy = result["cpu_s"]["import numpy"]
    print(f"python -c 'import numpy': {1e3 * numpy:.0f} ms CPU (min of {result['repeat']})")
    for name, target in TARGETS.items():
        print(f"forcestab {name}: {1e3 * result['cpu_s'][name]:.0f} ms CPU, ratio {result['ratio'][name]:.2f} "
              f"(target <= {target:g})")
    print(f"heavy packages imported by eval: {result['heavy_imported_by_eval']}")


if __name__ == "__main__":
    main()
