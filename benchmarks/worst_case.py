"""Worst-case instructions of every exact crossing function (``*_exact``) of the generated C on
Cortex-M4F and M7 (QEMU mps2-an386 / mps2-an500, ``-icount shift=0``), float and double, at the
costliest inputs a search finds; the share of its sampled domain where it refuses because its
budget of evaluations ran out; and the cost of the real-time form (``<name>_track``). Written into
derive/codegen/measured/firmware.json (``counter``, ``worst_case``, ``track``): the headers quote it.

1. The harness's SysTick counter, wraps included (tests/firmware.py), is checked on a loop of
   known length of more than 2^24 ticks.
2. Per function: ``--points`` seeded log-uniform points of its domain (tests/test_crossings_float.py's
   box: each input's typical range, else 1e-3 to 1e3, from 1e-6 of its end where it reaches 0;
   the function's requirements met) are timed on the host (C double build, thread CPU time);
   ``--rounds`` rounds of local refinement perturb the costliest ones (log-normal steps that shrink
   each round). The ``--top`` costliest points are measured under QEMU in every target and type.
3. A refusal (FORCESTAB_EUNDECIDED) that took at least :data:`BUDGET_SHARE` of the costliest call's
   host time is counted as one at the budget of evaluations, over the sampled domain and, where
   :data:`BUDGET_BOXES` narrows it, over the narrowed one; ``--confirm`` of the costliest refusals
   are run again in the generated Python module (the same algorithm) with the budget raised to
   ``--cells``: where they then answer, the budget was what refused them.

    python benchmarks/worst_case.py [--points 300] [--rounds 3] [--top 1] [--confirm 0] [--seed 0] [--host]

``--host`` stops after the host search (no QEMU, nothing written): the refusals at the budget and the
costliest points per function.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import firmware as fw  # noqa: E402
import track_cost  # noqa: E402
import valid_points as vp  # noqa: E402

from derive import api, runtime  # noqa: E402

OUT = fw.ROOT / "derive" / "codegen" / "measured" / "firmware.json"
CHECK_ITERATIONS = 400_000_000
"""Iterations of the calibration loop (800 M instructions, 20 M ticks: the counter wraps once)."""
UNDECIDED = -3
BUDGET_SHARE = 0.25
"""A refusal that took at least this share of the costliest call's host time is counted as one at the
budget (a refusal by conditioning or overflow returns early; --confirm reruns some in Python)."""
BUDGET_BOXES = {("drill", "fstar_exact"): {"tau": (1e-3, 100.0)}, ("drill", "kF_star_exact"): {"T": (1e-4, 0.5)},
                ("cooperating", "kp_star_exact"): {"T": (1e-5, 0.5)}}
"""Where the sampled domain is narrowed to one in which no call exhausts the budget: per function, the
inputs whose range is narrower there (docs/worst-case.md): the dimensionless delay of fstar_exact to
100 (beyond, a plateau |D/N| ≈ 1/mu over a wide band of omega holds thousands of crossings of nearly
equal gain), the delays of kF_star_exact and kp_star_exact from 0.1 ms and 10 µs (below, the phase of a
nearly delay-free loop hovers by a multiple of pi over decades of omega, and its cells shrink)."""


def exact_functions() -> list[tuple[str, str]]:
    """(model, name) of every exact crossing function in generated/."""
    return [(model, name) for model in vp.MODELS for name, spec in vp.MANIFEST["models"][model]["functions"].items()
            if spec["kind"] == "crossing"]


def box(model: str, name: str, budget: bool = False) -> dict[str, tuple[float, float]]:
    """The sampled domain of a function: per input (lo, hi) > 0 (tests/test_crossings_float.py);
    ``budget``: narrowed by :data:`BUDGET_BOXES`."""
    parameters = api.describe(model).parameters
    found = {}
    for i in vp.spec(model, name)["inputs"]:
        lo, hi = parameters[i["name"]].typical or (1e-3, 1e3)
        lo, hi = sorted((abs(lo), abs(hi)))
        found[i["name"]] = (max(lo, 1e-6 * hi), hi)
    return {**found, **(BUDGET_BOXES.get((model, name), {}) if budget else {})}


def _meets(model: str, name: str, point: dict) -> bool:
    return all(runtime.holds(c["python"], point) for c in vp.spec(model, name)["constraints"])


def sample(model: str, name: str, count: int, rng, budget: bool = False) -> list[dict]:
    """``count`` log-uniform points of the box (``budget``: the narrowed one) that meet the requirements."""
    limits, points = box(model, name, budget), []
    while len(points) < count:
        point = {k: math.exp(rng.uniform(math.log(lo), math.log(hi))) for k, (lo, hi) in limits.items()}
        if _meets(model, name, point):
            points.append(point)
    return points


def perturb(model: str, name: str, point: dict, count: int, sigma: float, rng) -> list[dict]:
    """``count`` points near ``point``: each input times exp(N(0, sigma)), clipped to the box."""
    limits, found = box(model, name), []
    for _ in range(50 * count):
        near = {k: min(max(v * math.exp(rng.normal(0.0, sigma)), limits[k][0]), limits[k][1])
                for k, v in point.items()}
        if _meets(model, name, near):
            found.append(near)
            if len(found) == count:
                break
    return found


def _vector(model: str, name: str, point: dict) -> list[float]:
    return [point[i["name"]] for i in vp.spec(model, name)["inputs"]]


def host_times(model: str, name: str, points: list[dict], folder: Path) -> list[tuple[int, int, dict]]:
    """(ns, status, point) per point: the C double build on the host, thread CPU time."""
    source = fw.harness_source(model, {name: [_vector(model, name, p) for p in points]}, vp.MANIFEST)
    calls = fw.host_run(model, source, "double", folder, timed=True)
    return [(c.ticks, c.status, p) for c, p in zip(calls, points)]


def search(model: str, name: str, args, rng, folder: Path) -> tuple[list, list]:
    """The sampled points (ns, status, point) and the costliest ``args.top`` after refinement."""
    sampled = host_times(model, name, sample(model, name, args.points, rng), folder)
    pool = sorted(sampled, key=lambda t: -t[0])[:3]
    for k in range(args.rounds):
        sigma = 0.5 / 3.0**k
        near = [q for _, _, p in pool for q in perturb(model, name, p, 8, sigma, rng)]
        pool = sorted(pool + host_times(model, name, near, folder), key=lambda t: -t[0])[:3]
    return sampled, pool[:args.top]


def _module(model: str):
    path = fw.ROOT / "generated" / "python" / f"{model}.py"
    spec = importlib.util.spec_from_file_location(f"generated_{model}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def budget_refusals(model: str, name: str, refused: list[dict], cells: int) -> list[dict]:
    """The refused points that the generated Python module answers with the budget raised to ``cells``
    (so the budget refused them), each with the evaluations the scan used."""
    module = _module(model)
    module._CELLS = cells
    scan, used = module._scan, []

    def counting(*a):
        n = scan(*a)
        used.append(n)
        return n

    module._scan = counting
    found = []
    for point in refused:
        used.clear()
        try:
            getattr(module, name)(*_vector(model, name, point))
        except module.Undecided:
            continue
        found.append({"inputs": point, "evaluations": max(used, default=0)})
    return found


def qemu_counts(model: str, chosen: dict[str, list[dict]], folder: Path, cc: str, qemu: str) -> dict:
    """Per function, target and type: the instructions and status at each chosen point."""
    vectors = {name: [_vector(model, name, p) for p in points] for name, points in chosen.items()}
    source = fw.harness_source(model, vectors, vp.MANIFEST)
    found = {name: {} for name in chosen}
    for target in sorted(fw.TARGETS):
        for real in ("double", "float"):
            calls = fw.parse(fw.qemu(fw.target_elf(model, source, target, real, folder, cc), target, qemu), real)
            for c in calls:
                found[c.name].setdefault(target, {}).setdefault(real, []).append((c.instructions, c.status))
            print(f"  {model} {target} {real}: " + ", ".join(f"{n} {max(i for i, _ in found[n][target][real])}"
                                                        for n in chosen), flush=True)
    return found


def counter_check(folder: Path, cc: str, qemu: str) -> dict:
    """The harness counter against a loop of known length on the M4F board (wraps once)."""
    source = folder / "calibration.c"
    source.write_text(fw.calibration_source([0, CHECK_ITERATIONS]), encoding="utf-8")
    ticks = fw.calibration(fw.qemu(fw.link(folder / "calibration.elf", [source], "m4f", "double", cc),
                                   "m4f", qemu))
    expected = CHECK_ITERATIONS * fw.LOOP_INSTRUCTIONS
    measured = (ticks[CHECK_ITERATIONS] - ticks[0]) * fw.INSTRUCTIONS_PER_TICK
    print(f"counter: {measured} instructions counted for a loop of {expected}", flush=True)
    if abs(measured - expected) > 1e-4 * expected:
        raise SystemExit(f"the harness counter is off: {measured} for {expected}")
    return {"loop_instructions": expected, "counted": measured, "ticks": ticks[CHECK_ITERATIONS] - ticks[0]}


def track_costs(folder: Path, cc: str, qemu: str) -> dict:
    """benchmarks/track_cost.py's measurement: per crossing, target and type the instructions of the
    prepare and the most and fewest of a track over its path."""
    source = folder / "track_cost.c"
    source.write_text(track_cost.harness(), encoding="utf-8")
    found = {}
    for target in sorted(fw.TARGETS):
        for real in ("double", "float"):
            sources = [source, fw.C_DIR / "drill.c", fw.C_DIR / "two_dof_delay.c"]
            elf = fw.link(folder / f"track_{target}_{real}.elf", sources, target, real, cc, ["-Wno-error"])
            for line in fw.qemu(elf, target, qemu).splitlines():
                name, status, lost, *ticks = line.split()
                prepare, fewest, most = (int(t) * fw.INSTRUCTIONS_PER_TICK for t in ticks)
                found.setdefault(name, {}).setdefault(target, {})[real] = {
                    "status": int(status), "lost": int(lost), "prepare": prepare, "fewest": fewest, "most": most}
                print(f"track {target} {real} {name}: prepare {prepare}, track {fewest}..{most}", flush=True)
    return found


def _at_budget(timed: list, costliest: int) -> int:
    """How many of the timed calls refused after at least :data:`BUDGET_SHARE` of the costliest's time."""
    return sum(s == UNDECIDED and t >= BUDGET_SHARE * costliest for t, s, _ in timed)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=300, help="sampled points per function (default 300)")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of local refinement (default 3)")
    parser.add_argument("--top", type=int, default=1, help="points per function measured on QEMU (default 1)")
    parser.add_argument("--confirm", type=int, default=0,
                        help="refused points per function run again in Python with the raised budget (default 0)")
    parser.add_argument("--cells", type=int, default=1 << 22,
                        help="the raised budget a refused point is tried again with (default 2^22)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--host", action="store_true", help="the host search only: print, measure nothing on QEMU")
    args = parser.parse_args(argv)
    cc, qemu = fw.tool("arm-none-eabi-gcc"), fw.tool("qemu-system-arm")
    if not args.host and not (cc and qemu):
        print("needs arm-none-eabi-gcc and qemu-system-arm", file=sys.stderr)
        return 2
    rng = np.random.default_rng(args.seed)
    record = json.loads(OUT.read_text(encoding="utf-8"))
    worst = {}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        counter = None if args.host else counter_check(folder, cc, qemu)
        chosen = {}
        for model, name in exact_functions():
            sampled, top = search(model, name, args, rng, folder)
            costliest = top[0][0]
            row = {"box": {k: list(v) for k, v in box(model, name).items()}, "points": len(sampled),
                   "refused": sum(s == UNDECIDED for _, s, _ in sampled),
                   "budget_refused": _at_budget(sampled, costliest), "host_ns": [t for t, _, _ in top]}
            if (model, name) in BUDGET_BOXES:
                inside = host_times(model, name, sample(model, name, args.points, rng, budget=True), folder)
                row["budget_box"] = {k: list(v) for k, v in box(model, name, budget=True).items()}
                row["budget_box_points"] = len(inside)
                row["budget_box_refused"] = _at_budget(inside, costliest)
            refused = [p for t, s, p in sorted(sampled, key=lambda t: t[0]) if s == UNDECIDED]
            confirmed = budget_refusals(model, name, refused[-args.confirm:] if args.confirm else [], args.cells)
            row["confirmed"] = {"tried": min(args.confirm, len(refused)), "answered_with_more": len(confirmed),
                                "cells": args.cells, "evaluations": [c["evaluations"] for c in confirmed]}
            print(f"{model} {name}: host worst {costliest / 1e6:.3g} ms; refused {row['refused']} of {len(sampled)}, "
                  f"at the budget {row['budget_refused']}" + (f"; inside the budget box {row['budget_box_refused']} of "
                                                              f"{row['budget_box_points']}" if "budget_box" in row
                                                              else ""), flush=True)
            chosen.setdefault(model, {})[name] = [p for _, _, p in top]
            worst.setdefault(model, {})[name] = row
            if args.host:
                print(f"  costliest: {top[0][1]} at {top[0][2]}", flush=True)
        if args.host:
            return 0
        for model, functions in chosen.items():
            counts = qemu_counts(model, functions, folder, cc, qemu)
            for name, points in functions.items():
                row = worst[model][name]
                row["at"] = points
                row["instructions"] = {t: {r: max(i for i, _ in v) for r, v in by.items()}
                                       for t, by in counts[name].items()}
                row["statuses"] = {t: {r: [s for _, s in v] for r, v in by.items()} for t, by in counts[name].items()}
        tracks = track_costs(folder, cc, qemu)
    record["counter"] = counter
    record["worst_case"] = {"command": "python benchmarks/worst_case.py " + " ".join(argv or sys.argv[1:]),
                            "models": worst}
    record["track"] = tracks
    OUT.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
