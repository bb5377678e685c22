"""The differential run against 50-digit references (derive.pipeline.reference) for every
model, with its figures written to derive/codegen/measured/accuracy.json, which
REPORT.md shows (worst relative error per function and backend, share undecided,
wrong verdicts). Not part of the test suite; the slow tests run 5e3 points per model
(1e5 with FORCESTAB_DIFFERENTIAL_POINTS=100000, see tests/test_differential.py).

    python benchmarks/accuracy.py [--points 1000] [--seed 0] [--model M]
    python benchmarks/accuracy.py --float [--points 300]   # the float build of the C alone, over its domain
    python benchmarks/accuracy.py --methods [--points 300]  # the run-time deciders of the methods alone
    python benchmarks/accuracy.py --searches [--points 300] [--model M]  # the generated searches alone (double)
    python benchmarks/accuracy.py --searches --corner [--model M]  # at their corner of small arguments, printed only

With --float the rows of the float build (backend c_float: the generated C compiled with
-DFORCESTAB_REAL=float, at points of its accurate domain, the narrower float one where a
function declares it, rounded to float) replace those of the record, the other rows stay;
the C headers state them. With --methods the rows of the run-time deciders (backend
decide: the polynomial and matrix methods, at the seeds a full run uses) replace those
of the record, the other rows stay; with --searches those of the generated searches in double
(the bracket, and the edge's error against the 50-digit edge where the search solves it), at
the seeds a full run uses. ``--model M`` (repeatable) limits any of them to those models; the
record keeps the other models' rows (a full run of some models records its command per model).
"""
from __future__ import annotations

import argparse
import json
import sys
import time

from derive import models
from derive.pipeline import reference


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=1000, help="points per function (default 1000)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--float", action="store_true", help="measure the float build of the C alone")
    parser.add_argument("--methods", action="store_true", help="measure the run-time deciders of the methods alone")
    parser.add_argument("--searches", action="store_true", help="measure the generated searches alone (double)")
    parser.add_argument("--model", action="append", help="only this model (repeatable)")
    parser.add_argument("--corner", action="store_true", help="with --searches: every positive range that is not of "
                        "integers narrowed to its lowest decade (printed, not recorded)")
    args = parser.parse_args(argv)
    unknown = sorted(set(args.model or ()) - set(models.names()))
    if unknown:
        parser.error(f"unknown model {', '.join(unknown)}; known models: {', '.join(models.names())}")
    args.chosen = args.model or models.names()
    if args.searches:
        return _searches(args)
    if args.float:
        return _float(args)
    if args.methods:
        return _methods(args)
    found, bad = {}, 0
    for model in args.chosen:
        start = time.process_time()
        figures = reference.run_model(model, args.points, args.seed)
        found[model] = [f.row() for f in figures]
        bad += sum(f.wrong + f.outside_band for f in figures)
        print(f"{model}: {sum(f.points for f in figures)} function-points in {time.process_time() - start:.0f} s CPU, "
              f"{sum(f.wrong for f in figures)} wrong verdicts, {sum(f.outside_band for f in figures)} undecided "
              "outside the band")
    command = f"python benchmarks/accuracy.py --points {args.points} --seed {args.seed}"
    if args.model:
        record = reference.read_measured()
        record["models"].update(found)
        record.setdefault("model_commands", {}).update({m: f"{command} --model {m}" for m in found})
    else:
        record = {"command": command, "digits": reference.DIGITS, "band": reference.BAND,
                  "data_band": reference.DATA_BAND, "models": found}
    reference.MEASURED.write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {reference.MEASURED}")
    return 1 if bad else 0


def _written(record: dict, flag: str, args, bad: int) -> int:
    """The record with the command of a partial run (``--flag``) written; the exit status."""
    record[f"{flag}_command"] = f"python benchmarks/accuracy.py --{flag} --points {args.points} --seed {args.seed}"
    reference.MEASURED.write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {reference.MEASURED}")
    return 1 if bad else 0


def _float(args) -> int:
    """The float rows: measured, then merged into the record (wrong verdicts fail)."""
    record = reference.read_measured()
    bad = 0
    for model in args.chosen:
        figures = reference.run_model(model, args.points, args.seed, real="float")
        rows = [r for r in record["models"].get(model, []) if r["backend"] != reference.FLOAT]
        rows += [f.row() for f in figures]
        record["models"][model] = rows
        bad += sum(f.wrong for f in figures)
        print(f"{model}: float build, {sum(f.wrong for f in figures)} wrong verdicts")
    return _written(record, "float", args, bad)


def _methods(args) -> int:
    """The decide rows: measured at the seeds of :func:`derive.pipeline.reference.run_model`,
    then merged into the record (wrong verdicts or undecided ones outside the band fail)."""
    record = reference.read_measured()
    bad = 0
    for model in args.chosen:
        derivation = models.derivation(model)
        figures = [f for i, method in enumerate(derivation.stability)
                   if (f := reference.run_method(derivation, method, args.points, args.seed + 100 + i)) is not None]
        measured = {f.function: f.row() for f in figures}
        rows = [measured.pop(r["function"]) if r["backend"] == "decide" and r["function"] in measured else r
                for r in record["models"].get(model, [])]
        record["models"][model] = rows + list(measured.values())  # in place; a new method last
        bad += sum(f.wrong + f.outside_band for f in figures)
        for f in figures:
            print(f"{model} {f.function}: {f.undecided} of {f.points} undecided, {f.wrong} wrong, "
                  f"{f.outside_band} undecided outside the band", flush=True)
    return _written(record, "methods", args, bad)


def _searches(args) -> int:
    """The double rows of the generated searches: measured at the seeds of
    :func:`derive.pipeline.reference.run_model`, then merged into the record (wrong sides fail)."""
    record = reference.read_measured()
    bad = 0
    for model in args.chosen:
        derivation = models.derivation(model)
        figures = [f for i, search in enumerate(derivation.searches)
                   for f in reference.run_search(derivation, search, args.points, args.seed + 200 + i,
                                                 corner=args.corner)]
        measured = {(f.function, f.backend): f.row() for f in figures}
        rows = [measured.pop((r["function"], r["backend"]), r) for r in record["models"].get(model, [])]
        record["models"][model] = rows + list(measured.values())
        bad += sum(f.wrong for f in figures)
        for f in figures:
            edge = "" if f.edge is None else f", edge within {f.edge:.3g} of the 50-digit edge"
            print(f"{model} {f.function} {f.backend}: bracket {f.worst:.3g}{edge}, {f.undecided} of {f.points} "
                  f"undecided, {f.wrong} wrong", flush=True)
    return int(bad > 0) if args.corner else _written(record, "searches", args, bad)


if __name__ == "__main__":
    sys.exit(main())
