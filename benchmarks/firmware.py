"""Code size, peak stack and instruction counts of the generated C on Cortex-M4F and M7
(QEMU mps2-an386 / mps2-an500), and the float build's deviation from the double build,
written to derive/codegen/measured/firmware.json (REPORT.md and the C headers show it;
tests/test_firmware.py checks size and stack against it).

Per model, target (m4f, m7) and scalar type (double, float): the text bytes of the
object (arm-none-eabi-gcc -Os, tests/firmware.py target_flags), and per function the
peak stack and the most instructions over the harness's vectors (the valid point and
--points seeded random points of tests/valid_points.py). Per function: the largest
relative deviation of the float build from the double build on the host (normwise
over each output vector, at points where both return FORCESTAB_OK), and how often the
float build returns a status the double build does not. Per function and scalar type:
at how many of --domain-points seeded points of its accurate domain
(derive.pipeline.reference.sample) a call raised FE_INVALID, FE_DIVBYZERO or FE_OVERFLOW
or set errno (only nonzero counts are listed).

    python benchmarks/firmware.py [--points 20] [--domain-points 300]
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import firmware as fw  # noqa: E402
import valid_points as vp  # noqa: E402

OUT = fw.ROOT / "derive" / "codegen" / "measured" / "firmware.json"
KEPT = ("counter", "worst_case", "track")
"""Parts of the record that benchmarks/worst_case.py writes (kept as they are)."""


def _vectors(model: str, points: int) -> dict:
    return {name: [vp.inputs(model, name, p) for p in [vp.valid(model)] + vp.random_points(model, name, points, 13)]
            for name in vp.MANIFEST["models"][model]["functions"]}


def _deviation(double: list[fw.Call], single: list[fw.Call]) -> dict:
    found = {}
    for d, s in zip(double, single):
        row = found.setdefault(d.name, {"points": 0, "worst": 0.0, "status_differs": 0})
        row["points"] += 1
        if d.status != s.status:
            row["status_differs"] += 1
            continue
        if d.status != 0:
            continue
        finite = [x for x in d.outputs if math.isfinite(x)]
        scale = max([abs(x) for x in finite] + [1e-300])
        for x, y in zip(d.outputs, s.outputs):
            if math.isfinite(x) and math.isfinite(y):
                row["worst"] = max(row["worst"], abs(x - y) / scale)
            elif not (x == y or (math.isnan(x) and math.isnan(y))):
                row["worst"] = math.inf
    return found


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=20, help="random points per function (default 20)")
    parser.add_argument("--domain-points", type=int, default=300,
                        help="points of each accurate domain for the exception counts (default 300)")
    args = parser.parse_args(argv)
    cc, qemu = fw.tool("arm-none-eabi-gcc"), fw.tool("qemu-system-arm")
    if not (cc and qemu):
        print("needs arm-none-eabi-gcc and qemu-system-arm", file=sys.stderr)
        return 2
    record = {"command": f"python benchmarks/firmware.py --points {args.points} --domain-points {args.domain_points}",
              "toolchain": fw.run([cc, "--version"]).stdout.splitlines()[0],
              "qemu": fw.run([qemu, "--version"]).stdout.splitlines()[0],
              "instructions_per_tick": fw.INSTRUCTIONS_PER_TICK, "models": {}, "float_vs_double": {}, "exceptions": {}}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for model in vp.MODELS:
            vectors = _vectors(model, args.points)
            source = fw.harness_source(model, vectors, vp.MANIFEST)
            hosts = {real: fw.host_run(model, source, real, folder) for real in ("double", "float")}
            record["float_vs_double"][model] = _deviation(hosts["double"], hosts["float"])
            record["exceptions"][model] = {}
            for real in ("double", "float"):
                domain = fw.domain_vectors(model, real, args.domain_points, 7)
                calls = fw.host_run(model, fw.harness_source(model, domain, vp.MANIFEST), real, folder)
                counts = {}
                for c in calls:
                    if c.flags:
                        counts[c.name] = counts.get(c.name, 0) + 1
                record["exceptions"][model][real] = {"points": args.domain_points, "raised": counts}
                print(f"{model} {real}: exceptions over the accurate domains {counts or 'none'}", flush=True)
            rows = []
            for target in sorted(fw.TARGETS):
                for real in ("double", "float"):
                    sizes = fw.object_size(model, target, real, folder, cc)
                    calls = fw.parse(fw.qemu(fw.target_elf(model, source, target, real, folder, cc), target, qemu),
                                     real)
                    stack, instructions = {}, {}
                    for c in calls:
                        stack[c.name] = max(stack.get(c.name, 0), c.stack)
                        instructions[c.name] = max(instructions.get(c.name, 0), c.instructions)
                    rows.append({"target": target, "real": real, "text": sizes["total"], "stack": stack,
                                 "instructions": instructions})
                    print(f"{model} {target} {real}: {sizes['total']} B text, stack <= {max(stack.values())} B, "
                          f"<= {max(instructions.values())} instructions", flush=True)
            record["models"][model] = rows
    kept = json.loads(OUT.read_text(encoding="utf-8")) if OUT.is_file() else {}
    record.update({k: kept[k] for k in KEPT if k in kept})
    OUT.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
