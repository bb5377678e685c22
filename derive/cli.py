"""The ``forcestab`` command: a thin shell over :mod:`derive.api`."""
from __future__ import annotations

import argparse
import json
import math
import sys

from . import api, decide
from .decide import Undecided

EXIT_CODES = """exit codes:
  0  done: the answer is decided
  1  check: generated/ is stale
  2  bad input (one line on stderr naming the parameter)
  3  undecided: a verdict could not be decided (within its error bound, the exact
     engine did not converge, or a point outside the accurate domain); what was
     decided is printed, the reason goes to stderr"""
OPTIONS = ("method", "backend", "samples", "range", "lo", "hi", "json", "sensitivities", "out")
"""Names that are options of the command line, never model parameters."""


def _params(pairs: list[str]) -> dict[str, str]:
    params = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise ValueError(f"expected name=value, got {pair!r}")
        if name in OPTIONS:
            flag = "--range LO:HI" if name in ("lo", "hi", "range") else f"--{name}"
            raise ValueError(f"{name} is an option, not a model parameter: use {flag}")
        if name in params:
            raise ValueError(f"parameter {name} given twice")
        params[name] = value
    return params


def _range(text: str) -> tuple[str, str]:
    lo, sep, hi = text.partition(":")
    if not sep:
        raise ValueError(f"--range must be LO:HI, got {text!r}")
    return lo, hi


def _strict(data):
    """JSON-safe copy: non-finite floats become the strings "inf", "-inf", "nan"."""
    if isinstance(data, float) and not math.isfinite(data):
        return str(data)
    if isinstance(data, dict):
        return {k: _strict(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [_strict(v) for v in data]
    return data


def _show(data, as_json: bool) -> None:
    if as_json:
        print(json.dumps(_strict(data), indent=2, allow_nan=False))
    elif isinstance(data, dict):
        for key, value in data.items():
            print(f"{key} = {value}")
    else:
        for item in data:
            print(item)


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line and exit code 2."""

    def error(self, message):
        self.exit(2, f"forcestab: {message}\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="forcestab", description=__doc__, epilog=EXIT_CODES,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, text in (("generate", "derive every model and rewrite the generated folder atomically"),
                       ("check", "exit 1 with a diff if the generated folder is not current; writes nothing")):
        cmd = sub.add_parser(name, help=text)
        cmd.add_argument("--out", metavar="DIR", default=None,
                         help="the generated folder (default: the checkout's generated/; never site-packages)")
    md = sub.add_parser("models", help="list models, their functions and stability methods")
    md.add_argument("--json", action="store_true", help="the manifest entries of every model")
    ev = sub.add_parser("eval", help="evaluate a generated function")
    ev.add_argument("model")
    ev.add_argument("function")
    ev.add_argument("params", nargs="*", metavar="name=value")
    ev.add_argument("--backend", default="python", help="python, c or casadi")
    ev.add_argument("--sensitivities", action="store_true", help="add derivatives (casadi backend)")
    ev.add_argument("--json", action="store_true")
    st = sub.add_parser("stability", help="stability verdict at one parameter point")
    st.add_argument("model")
    st.add_argument("params", nargs="*", metavar="name=value")
    st.add_argument("--method", default=None, help="a stability method of the model (default: its first exact one)")
    st.add_argument("--json", action="store_true")
    it = sub.add_parser("intervals", help="stable intervals of one gain")
    it.add_argument("model")
    it.add_argument("gain")
    it.add_argument("params", nargs="*", metavar="name=value")
    it.add_argument("--range", required=True, metavar="LO:HI")
    it.add_argument("--samples", type=int, default=2001, metavar="N",
                    help="verdicts sampled on N equidistant points before bisection (default 2001)")
    it.add_argument("--method", default=None, help="a stability method of the model (default: its first exact one)")
    it.add_argument("--json", action="store_true")
    cr = sub.add_parser("critical", help="upper edge of the stable interval of a gain from small positive gains")
    cr.add_argument("model")
    cr.add_argument("gain")
    cr.add_argument("params", nargs="*", metavar="name=value")
    cr.add_argument("--method", default=None, help="a stability method of the model (default: its first exact one)")
    cr.add_argument("--json", action="store_true")
    ch = sub.add_parser("chart", help="stability chart over two parameters (PNG and/or CSV)")
    ch.add_argument("model")
    ch.add_argument("params", nargs="*", metavar="name=value")
    ch.add_argument("--x", required=True, metavar="NAME:LO:HI:N", help="the horizontal axis")
    ch.add_argument("--y", required=True, metavar="NAME:LO:HI:N", help="the vertical axis")
    ch.add_argument("--method", default=None, help="a stability method of the model (default: its first exact one)")
    ch.add_argument("-o", "--output", default=None, metavar="chart.png", help="write the chart as PNG")
    ch.add_argument("--csv", default=None, metavar="chart.csv", help="write every point as CSV")
    ch.add_argument("--boundary", action="append", default=[], metavar="FUNCTION",
                    help="draw the outputs of a generated closed form named after the y parameter")
    _sweep_options(ch)
    rb = sub.add_parser("robustness", help="stable share of Monte Carlo samples under parameter tolerances")
    rb.add_argument("model")
    rb.add_argument("params", nargs="*", metavar="name=value")
    rb.add_argument("--tolerance", action="append", default=[], metavar="NAME=PCT%", required=True,
                    help="relative tolerance of a parameter (uniform), repeatable")
    rb.add_argument("--gain", default=None, metavar="NAME:LO:HI:N", help="a share for each value of a gain")
    rb.add_argument("--samples", type=int, default=1000)
    rb.add_argument("--seed", type=int, default=0)
    rb.add_argument("--method", default=None, help="a stability method of the model (default: its first exact one)")
    _sweep_options(rb)
    bn = sub.add_parser("bench", help="points per second of every evaluation path, as ratios, into a Markdown file")
    bn.add_argument("models", nargs="*", metavar="MODEL", help="default: every model")
    bn.add_argument("--points", type=int, default=2000, help="random valid points per model")
    bn.add_argument("-o", "--output", default=None, metavar="results.md",
                    help="default: the checkout's benchmarks/results.md")
    mg = sub.add_parser("margin", help="delay margin and stable delay intervals at a given gain")
    mg.add_argument("model")
    mg.add_argument("delay", help="the delay parameter (dimensionless, e.g. tau, or dimensional, e.g. T)")
    mg.add_argument("params", nargs="*", metavar="name=value")
    mg.add_argument("--method", default=None, help="a stability method with a delay (default: the exact one)")
    mg.add_argument("--json", action="store_true")
    return parser


def _sweep_options(cmd) -> None:
    cmd.add_argument("--executor", default="local", help="local (processes, default) or dask")
    cmd.add_argument("--scheduler", default=None, metavar="ADDRESS", help="the Dask scheduler (default: a local cluster)")
    cmd.add_argument("--workers", type=int, default=None, help="local processes (default: every core)")
    cmd.add_argument("--json", action="store_true")


def _chart(args) -> None:
    """``chart``: compute, write the PNG and/or CSV, print the summary."""
    from . import chart
    if not (args.output or args.csv):
        raise ValueError("nothing to write: give -o chart.png and/or --csv chart.csv")
    if args.workers is not None and args.workers < 1:
        raise ValueError("--workers must be at least 1")
    found = chart.chart(args.model, chart.Axis.parse(args.x), chart.Axis.parse(args.y), method=args.method,
                        executor=args.executor, scheduler=args.scheduler, workers=args.workers,
                        boundaries=tuple(args.boundary), **_params(args.params))
    if args.output:
        chart.write_png(found, args.output)
    if args.csv:
        chart.write_csv(found, args.csv)
    _show({**found.summary(), **{k: v for k, v in (("png", args.output), ("csv", args.csv)) if v}}, args.json)


def _robustness(args) -> None:
    from . import chart, robustness
    if args.workers is not None and args.workers < 1:
        raise ValueError("--workers must be at least 1")
    tolerances = dict(robustness.parse_tolerance(t) for t in args.tolerance)
    found = robustness.stable_share(args.model, tolerances, args.samples,
                                    chart.Axis.parse(args.gain) if args.gain else None, args.method, args.seed,
                                    args.executor, args.scheduler, args.workers, **_params(args.params))
    if args.json:
        _show(found, True)
        return
    print(f"model = {found['model']}, method = {found['method']}, {found['samples']} samples, seed {found['seed']}, "
          + ", ".join(f"{k} ±{100 * v:g}%" for k, v in found["tolerances"].items()))
    for row in found["rows"]:
        head = next((f"{k} = {v:.12g}: " for k, v in row.items() if k not in robustness.ROW_KEYS), "")
        low, high = row["interval"]
        print(f"{head}stable share {row['share']:.4f} [{low:.4f}, {high:.4f}] ({row['stable']} stable, "
              f"{row['unstable']} unstable, {row['undecided']} undecided, {row['outside']} outside)")


def _bench(args) -> None:
    from . import bench
    if args.points < 10:
        raise ValueError("--points must be at least 10")
    path = bench.run(args.models or None, args.points, args.output)
    print(f"wrote {path}")


def _build(args) -> int:
    """``generate`` and ``check``: the only commands that load the build layer."""
    try:
        from .build import generate
    except ImportError as error:
        raise ValueError(f"{args.command} needs the build dependencies ({error.name} is not installed): "
                         "pip install 'forcestab[generate]'") from None
    out = generate.output_folder(args.out)
    if args.command == "generate":
        changes = generate.generate(out)
        for kind in ("added", "changed", "removed"):
            for path in changes[kind]:
                print(f"{kind}: {out.name}/{path}")
        print(f"{len(changes['unchanged'])} file(s) unchanged")
        return 0
    result = generate.check(out)
    if result.toolchain:
        print(f"forcestab: the installed generator toolchain differs from the one that wrote {out}: "
              + "; ".join(result.toolchain) + " (install it with pip -c derive/build/toolchain.txt)", file=sys.stderr)
    if not result.current:
        if result.toolchain:
            print("\n".join(f"stale: {out.name}/{rel}" for rel in result.files))
        else:
            sys.stdout.write(result.diff)
        print(f"{out} is stale: run `forcestab generate`", file=sys.stderr)
        return 1
    print(f"{out.name}/ is current")
    return 0


def _undecided(error: Undecided, as_json: bool) -> int:
    """What was decided on stdout, the reason on stderr, exit code 3."""
    if error.partial:
        _show(error.partial, as_json)
    print(f"forcestab: undecided: {error}", file=sys.stderr)
    return 3


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args, rest = parser.parse_known_args(argv)
    if rest and (not hasattr(args, "params") or any("=" not in r or r.startswith("-") for r in rest)):
        parser.error(f"unrecognized arguments: {' '.join(rest)}")
    if rest:
        args.params += rest
    try:
        return _run(args)
    except Undecided as error:
        return _undecided(error, getattr(args, "json", False))
    except ValueError as error:
        print(f"forcestab: {error}", file=sys.stderr)
        return 2
    except (ArithmeticError, FloatingPointError) as error:
        print(f"forcestab: numeric failure: {error}", file=sys.stderr)
        return 2


def _run(args) -> int:
    """Run one parsed command; the exit code (errors are raised)."""
    if args.command in ("generate", "check"):
        return _build(args)
    if args.command == "models" and args.json:
        _show({name: api.describe(name) for name in api.models()}, True)
    elif args.command == "models":
        for name in api.models():
            entry = api.describe(name)
            print(f"{name}: {entry['title']}")
            for fn in entry["functions"].values():
                trust = " [approximation]" if "approximation" in fn else " [exact]" if fn["kind"] == "crossing" else ""
                print(f"  {fn['name']}({', '.join(i['name'] for i in fn['inputs'])}) -> "
                      f"{', '.join(o['name'] for o in fn['outputs'])}   eq. {fn['equation']}{trust}")
            exact = [n for n, m in entry["stability"].items() if not m.get("approximates")]
            approximate = [n for n, m in entry["stability"].items() if m.get("approximates")]
            approximate += decide.derived_methods(entry["stability"])
            print(f"  stability methods: {', '.join(exact)} (default: {exact[0]})"
                  + (f"; approximations: {', '.join(approximate)}" if approximate else ""))
            if "scaling" in entry:
                print(f"  physical units: every method also takes the inputs of {entry['scaling']['function']}")
    elif args.command == "eval":
        _show(api.evaluate(args.model, args.function, backend=args.backend, sensitivities=args.sensitivities,
                           **_params(args.params)), args.json)
    elif args.command == "stability":
        result = api.stability(args.model, method=args.method, **_params(args.params))
        _show(result, args.json)
        if result["stable"] is None:
            print(f"forcestab: undecided: {result['reason']}", file=sys.stderr)
            return 3
    elif args.command == "critical":
        _show(api.critical_gain(args.model, args.gain, method=args.method, **_params(args.params)), args.json)
    elif args.command == "chart":
        _chart(args)
    elif args.command == "robustness":
        _robustness(args)
    elif args.command == "bench":
        _bench(args)
    elif args.command == "margin":
        _show(api.delay_margin(args.model, args.delay, method=args.method, **_params(args.params)), args.json)
    elif args.command == "intervals":
        lo, hi = _range(args.range)
        found = api.stable_intervals(args.model, args.gain, lo, hi, method=args.method, samples=args.samples,
                                     **_params(args.params))
        if args.json:
            print(json.dumps(_strict(found), allow_nan=False))
        else:
            _show([f"[{a!r}, {b!r}]" for a, b in found] or ["no stable interval"], False)
            for key, value in found.details.items():
                print(f"# {key} = {value}")
    return 0




if __name__ == "__main__":
    sys.exit(main())
