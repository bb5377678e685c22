"""Fuzz the generated C of every model with libFuzzer (clang, -fsanitize=fuzzer,address,undefined),
for a bounded time per model; not part of the test suite.

    python benchmarks/fuzz.py [--seconds 60] [--model drill] [--keep DIR]

A harness per header is written from generated/manifest.json into a temporary folder:
the first input byte picks a function, the next picks for each input either its raw
bytes as a double (NaN, infinities, subnormals, huge values) or a log-uniform value of
either sign over 1e-6 … 1e6, so that the checked domain is crossed both ways. After
each call the harness asserts the documented contract and aborts (a libFuzzer
finding) if it is broken:

* the status is FORCESTAB_OK, k > 0 up to the number of inputs and conditions,
  FORCESTAB_EUNSTABLE (searches) or FORCESTAB_EUNDECIDED (verdicts and searches);
* on any other status every output is NaN;
* on FORCESTAB_OK no output is NaN (except Schur–Cohn margins not reached).

Floating-point exceptions raised by a call that returns FORCESTAB_OK (invalid,
division by zero, overflow) are counted per function and printed at exit, not
aborted on. Prints one line per model: executions, contract findings, and the
functions that raised FP exceptions with how often.
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"


def harness(model: str, entry: dict) -> str:
    """The libFuzzer harness of one model (C99 with <fenv.h>)."""
    functions = list(entry["functions"].values())
    lines = [f'#include "{model}.h"', "#include <fenv.h>", "#include <math.h>", "#include <stdint.h>",
             "#include <stdio.h>", "#include <stdlib.h>", "#include <string.h>", "",
             f"static long fp_raised[{len(functions)}];", f"static const char *names[{len(functions)}] = {{"
             + ", ".join(f'"{fn["name"]}"' for fn in functions) + "};", "",
             "static double pick(const uint8_t *data, size_t size, size_t *at) {",
             "    uint8_t mode = *at < size ? data[(*at)++] : 0;",
             "    uint64_t bits = 0;",
             "    for (int i = 0; i < 8; ++i) bits = (bits << 8) | (*at < size ? data[(*at)++] : 0);",
             "    if (mode & 1) { double x; memcpy(&x, &bits, sizeof x); return x; }",
             "    double u = (double)(bits >> 11) / 9007199254740992.0;",
             "    double x = exp(log(1e-6) + u * (log(1e6) - log(1e-6)));",
             "    if (mode & 2) x = -x;",
             "    if (mode & 4) x = floor(x) + 1.0;",
             "    if ((mode & 24) == 24) x = 0.0;",
             "    return x;", "}", "",
             "static void report(void) {",
             f"    for (int i = 0; i < {len(functions)}; ++i)",
             '        if (fp_raised[i]) fprintf(stderr, "fp-exceptions %s %ld\\n", names[i], fp_raised[i]);', "}", "",
             "static void check(int index, int status, int max_status, int verdicts, const double *out, int n, "
             "const int *may_be_nan) {",
             "    int ok = status == FORCESTAB_OK || (status > 0 && status <= max_status)",
             "             || (verdicts && (status == -2 || status == -3));",
             "    if (!ok) { fprintf(stderr, \"%s: undocumented status %d\\n\", names[index], status); abort(); }",
             "    for (int i = 0; i < n; ++i) {",
             "        if (status != FORCESTAB_OK && !isnan(out[i])) {",
             "            fprintf(stderr, \"%s: status %d but output %d = %g\\n\", names[index], status, i, out[i]);"
             " abort(); }",
             "        if (status == FORCESTAB_OK && isnan(out[i]) && !may_be_nan[i]) {",
             "            fprintf(stderr, \"%s: status OK but output %d is NaN\\n\", names[index], i); abort(); }",
             "    }", "}", "",
             "int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {",
             "    static int registered = 0;",
             "    size_t at = 1;",
             "    if (!registered) { atexit(report); registered = 1; }",
             "    if (size < 1) return 0;",
             f"    switch (data[0] % {len(functions)}) {{"]
    for index, fn in enumerate(functions):
        sizes = [max(1, _size(o)) for o in fn["outputs"]]
        total = sum(sizes)
        nan_ok = [1 if o["name"].startswith("margin") else 0 for o in fn["outputs"] for _ in range(max(1, _size(o)))]
        conditions = len(fn["constraints"]) + len((fn.get("accuracy") or {}).get("conditions", []))
        verdicts = int(fn["kind"] == "search" or "verdict" in fn)
        args = ["pick(data, size, &at)" for _ in fn["inputs"]]
        pointers, offset = [], 0
        for s in sizes:
            pointers.append(f"out + {offset}")
            offset += s
        lines += [f"    case {index}: {{",
                  f"        double out[{total}];",
                  f"        static const int may_be_nan[{total}] = {{{', '.join(map(str, nan_ok))}}};",
                  *[f"        const double x{i} = {a};" for i, a in enumerate(args)],
                  "        feclearexcept(FE_ALL_EXCEPT);",
                  f"        const int status = {fn['backends']['c']}("
                  + ", ".join([f"x{i}" for i in range(len(args))] + pointers) + ");",
                  "        if (status == FORCESTAB_OK && fetestexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW))"
                  f" ++fp_raised[{index}];",
                  f"        check({index}, status, {len(fn['inputs']) + conditions}, {verdicts}, out, {total}, "
                  "may_be_nan);",
                  "        break;", "    }"]
    lines += ["    }", "    return 0;", "}", ""]
    return "\n".join(lines)


def _size(output: dict) -> int:
    size = 1
    for s in output["shape"]:
        size *= s
    return size


def fuzz(model: str, entry: dict, seconds: int, folder: Path) -> dict:
    """Build and run the harness of one model; its figures."""
    source = folder / f"fuzz_{model}.c"
    source.write_text(harness(model, entry), encoding="utf-8")
    binary = folder / f"fuzz_{model}"
    build = subprocess.run(["clang", "-std=c99", "-O1", "-g", "-fsanitize=fuzzer,address,undefined",
                            "-fno-sanitize-recover=undefined", "-I", str(GENERATED / "c"), str(source),
                            str(GENERATED / "c" / f"{model}.c"), "-lm", "-o", str(binary)],
                           capture_output=True, text=True)
    if build.returncode != 0:
        raise RuntimeError(build.stderr)
    corpus = folder / f"corpus_{model}"
    corpus.mkdir(exist_ok=True)
    run = subprocess.run([str(binary), str(corpus), f"-max_total_time={seconds}", "-print_final_stats=1",
                          "-timeout=10", f"-artifact_prefix={folder}/{model}-"], capture_output=True, text=True)
    log = run.stdout + run.stderr
    executions = re.search(r"stat::number_of_executed_units:\s*(\d+)", log)
    raised = dict((name, int(count)) for name, count in re.findall(r"fp-exceptions (\S+) (\d+)", log))
    findings = sorted(p.name for p in folder.glob(f"{model}-*"))
    return {"model": model, "executions": int(executions.group(1)) if executions else 0,
            "findings": findings, "fp_exceptions": raised, "exit": run.returncode,
            "message": "" if run.returncode == 0 else log.strip().splitlines()[-1]}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=int, default=60, help="fuzzing time per model (default 60)")
    parser.add_argument("--model", action="append", help="fuzz only this model (repeatable)")
    parser.add_argument("--keep", type=Path, help="keep harnesses, corpora and findings in this folder")
    args = parser.parse_args(argv)
    if shutil.which("clang") is None:
        print("clang is needed (apt-get install clang)", file=sys.stderr)
        return 2
    manifest = json.loads((GENERATED / "manifest.json").read_text(encoding="utf-8"))["models"]
    folder = args.keep or Path(tempfile.mkdtemp(prefix="forcestab-fuzz-"))
    folder.mkdir(parents=True, exist_ok=True)
    bad = 0
    for model in args.model or sorted(manifest):
        result = fuzz(model, manifest[model], args.seconds, folder)
        bad += bool(result["findings"]) or result["exit"] != 0
        fp = ", ".join(f"{k} {v}" for k, v in sorted(result["fp_exceptions"].items())) or "none"
        print(f"{model}: {result['executions']} executions in {args.seconds} s, "
              f"{len(result['findings'])} contract findings{' ' + result['message'] if result['message'] else ''}; "
              f"FP exceptions at status OK: {fp}")
    if not args.keep:
        shutil.rmtree(folder, ignore_errors=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
