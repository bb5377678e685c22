"""The undecided share of the exact-delay methods (and one Padé method derived from each) of
every delay model, before (double engine alone) and after the certified escalation in balls
(derive.certify_delay), at seeded log-uniform points over the matrices' accurate domain and
delays log-uniform over [1e-3, 1]·(the delay's typical upper end, else 10); the CPU time per
escalated point; and every decided verdict checked against a 50-digit reference independent
of the decider: the matrices evaluated from the SymPy expressions in mpmath
(derive.pipeline.reference.Reference; det Δ then at 20 digits, or --count-digits), an
"unstable" confirmed by a root with Re λ > 0 that mpmath.findroot reaches from the engine's
rightmost roots, a "stable" by a winding count of 0 of det Δ along the imaginary axis up to
a root bound (Stépán's formula, sampled finely, then until every phase step is below π/8;
points that need more than --samples samples are left unchecked and counted). Derives every
delay model (SymPy): a build-layer benchmark, not part of the test suite. docs/verdicts.md
quotes the figures.

    python benchmarks/undecided_delay.py [--points 200] [--seed 0] [--model drill]
"""
from __future__ import annotations

import argparse
import math
import sys
import time

import mpmath
import numpy as np

from derive import balls, decide, models, runtime, spectral
from derive.lookup import _function, _method
from derive.pipeline import reference

DELAY_MODELS = ("drill", "two_dof_delay", "cooperating")
PADE = "pade12"
COUNT_DIGITS = 20
"""Digits of the reference's root refinement and winding count by default (the matrices at
50; ``--count-digits 50`` for a 50-digit reference throughout)."""


def _delays(derivation, method, rng) -> dict:
    parameters = {p.name: p for p in derivation.spec.parameters}
    out = {}
    for name in method.delays:
        typical = parameters[name].typical
        hi = typical[1] if typical else 10.0
        out[name] = math.exp(rng.uniform(math.log(1e-3 * hi), math.log(hi)))
    return out


def _mp_system(ref, point, method, spec):
    values = ref(point)
    shapes = [(o.name, o.shape) for o in spec.outputs]
    mats = []
    for name, shape in shapes:
        flat = values[name]
        mats.append(mpmath.matrix([[flat[i * shape[1] + j] for j in range(shape[1])] for i in range(shape[0])]))
    taus = [mpmath.mpf(point[d]) for d in method.delays]
    a0 = mats[0]
    for a, t in zip(mats[1:], taus):
        if t == 0:
            a0 = a0 + a
    rest = [(a, t) for a, t in zip(mats[1:], taus) if t != 0]
    return a0, rest


def _det(a0, rest, lam):
    n = a0.rows
    m = lam * mpmath.eye(n) - a0
    for a, t in rest:
        m -= a * mpmath.exp(-lam * t)
    return mpmath.det(m)


def _unstable_confirmed(a0, rest, roots) -> bool:
    for z in sorted(roots, key=lambda z: -z.real)[:4]:
        if z.real <= 0:
            break
        try:
            root = mpmath.findroot(lambda lam: _det(a0, rest, lam), mpmath.mpc(complex(z)))
        except (ValueError, ZeroDivisionError):
            continue
        scale = max(1, abs(root))
        if root.real > 1e-30 * scale and abs(root - complex(z)) < 1e-6 * scale:
            return True
    return False


def _winding_count(a0, rest, bound: float, limit: int) -> int | None:
    """Stépán's count n/2 + (Arg g(iR) − Δ arg det Δ(iω)|_0^R)/π in mpmath: first samples
    π/(16 n Σ τ) apart (e^{−iωτ} turns by less than π/16n between them), then halved
    until every phase step is at most π/8. Where the uniform samples would exceed half of
    ``limit`` (a stiff system: R up to 1e10), they stop at a quarter of it and continue on
    a geometric grid (a quarter of ``limit``, ratio at most 1 + 1/(16 n)) up to R, also halved
    until every phase step is at most π/8: a sampled reference, not a proof, independent of the
    balls' comparison with det(λI − A0)."""
    n = a0.rows
    radius = mpmath.mpf(bound)
    step = math.pi / (16 * n * sum(float(t) for _, t in rest))
    first = max(16, math.ceil(bound / step))
    if first <= limit // 2:
        omega = [radius * k / first for k in range(first + 1)]
    else:
        uniform = limit // 4
        knee = step * uniform
        ratio = (bound / knee) ** (1.0 / uniform)
        if ratio > 1 + 1 / (16 * n):
            return None
        omega = [mpmath.mpf(knee) * k / uniform for k in range(uniform)]
        omega += [mpmath.mpf(knee) * mpmath.mpf(ratio) ** k for k in range(uniform)] + [radius]
    values = [_det(a0, rest, mpmath.mpc(0, w)) for w in omega]
    total, i, used = mpmath.mpf(0), 0, len(omega)
    while i < len(omega) - 1:
        change = mpmath.arg(values[i + 1] / values[i])
        if abs(change) > mpmath.pi / 8:
            if used >= limit:
                return None
            mid = (omega[i] + omega[i + 1]) / 2
            omega.insert(i + 1, mid)
            values.insert(i + 1, _det(a0, rest, mpmath.mpc(0, mid)))
            used += 1
            continue
        total += change
        i += 1
    g = values[-1] / mpmath.mpc(0, radius) ** n
    return int(mpmath.nint(mpmath.mpf(n) / 2 + (mpmath.arg(g) - total) / mpmath.pi))


def run(model: str, name: str, points: int, seed: int, samples: int, every: int = 1, digits: int = COUNT_DIGITS,
        progress: bool = False, first: int = 0):
    derivation = models.derivation(model)
    method = _method(model, name)
    spec = _function(model, method.function)
    fn = derivation.function(method.function)
    ref = reference.Reference(derivation, fn)
    rng = np.random.default_rng(seed)
    stats = {"points": 0, "before": 0, "after": 0, "escalated_cpu": [], "wrong": 0, "checked": 0, "unchecked": 0,
             "skipped": 0, "escalated_checked": 0, "notes": []}
    for k, point in enumerate(reference.sample(derivation, fn, points, seed)):
        values = {**point, **_delays(derivation, method, rng)}
        if k < first:
            continue  # drawn and skipped: a run split into parts covers the same points
        inputs = {k: values[k] for k in spec.input_names}
        out = runtime.call(model, spec, "python", inputs, flatten=False)
        outputs = [out[o.name] for o in spec.outputs]
        rtol = spec.accuracy.rtol if spec.accuracy else 0.0
        try:
            before = decide.decide(method, outputs, values, rtol)
        except decide.DelayOutOfReach:
            continue
        stats["points"] += 1
        found = before
        if before.stable is None:
            stats["before"] += 1
            start = time.process_time()
            found = decide.decide(method, outputs, values, rtol, balls.evaluator(model, spec, inputs))
            stats["escalated_cpu"].append(time.process_time() - start)
            if found.stable is None:
                stats["after"] += 1
                stats["notes"].append(f"undecided at {values}: {found.reason[:160]}")
                if progress:
                    print(f"    point {stats['points']}: {stats['notes'][-1]}", flush=True)
                continue
            if progress:
                print(f"    point {stats['points']}: escalated, {'stable' if found.stable else 'unstable'} in "
                      f"{stats['escalated_cpu'][-1]:.3f} s CPU at "
                      f"{', '.join(f'{k} = {x:.3g}' for k, x in values.items())}", flush=True)
        if method.kind != "delay":
            continue  # the Padé verdicts are checked against their own definition by the tests
        if before.stable is not None and (stats["points"] - 1) % every:
            stats["skipped"] += 1
            continue  # decided in double: only every ``every``-th point is checked
        with mpmath.workdps(reference.DIGITS):
            a0, rest = _mp_system(ref, values, method, spec)
        with mpmath.workdps(digits):
            if found.stable is False and _unstable_confirmed(a0, rest, found.roots):
                ok = True
            else:
                count = _count_reference(a0, rest, method, values, samples)
                if count is None:
                    stats["unchecked"] += 1
                    continue
                ok = (count == 0) is found.stable
        stats["checked"] += 1
        if progress:
            print(f"    point {stats['points']}: {'stable' if found.stable else 'unstable'}"
                  f"{' (escalated)' if before.stable is None else ''}, reference {'agrees' if ok else 'DISAGREES'}",
                  flush=True)
        stats["escalated_checked"] += before.stable is None
        if not ok:
            stats["wrong"] += 1
            stats["notes"].append(f"{'stable' if found.stable else 'unstable'} not confirmed at {values}")
    return stats


def _count_reference(a0, rest, method, values, samples):
    a0f = np.array(a0.tolist(), dtype=float)
    mats = [np.array(a.tolist(), dtype=float) for a, _ in rest]
    taus = [float(t) for _, t in rest]
    if not mats:
        return None
    bound = 1.25 * float(spectral.root_bound(a0f, mats, taus)) / math.sin(math.pi / (2 * a0f.shape[0]))
    return _winding_count(a0, rest, bound, samples)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--samples", type=int, default=8000, help="mpmath samples per reference count at most")
    parser.add_argument("--model", action="append", help="only these models (default: every delay model)")
    parser.add_argument("--method", action="append", help="only these methods (default: every exact one and pade12)")
    parser.add_argument("--check-every", type=int, default=1,
                        help="check the reference at every k-th point decided in double (every escalated one always)")
    parser.add_argument("--count-digits", type=int, default=COUNT_DIGITS,
                        help="digits of the reference's root refinement and winding count")
    parser.add_argument("--progress", action="store_true", help="a line per checked or undecided point as it comes")
    parser.add_argument("--first", type=int, default=0,
                        help="skip the points before this one (a run split into parts: --first 200 --points 400)")
    args = parser.parse_args(argv)
    wrong = 0
    print(f"{'model':14} {'method':14} {'points':>6} {'before':>8} {'after':>8} {'ms/escalated':>12} "
          f"{'checked':>7} {'of them escalated':>17} {'unchecked':>9} {'not sampled':>11} {'wrong':>5}")
    for model in args.model or DELAY_MODELS:
        exact = [m.name for m in runtime.manifest().models[model].stability.values() if m.kind == "delay"]
        for i, name in enumerate([*exact, PADE]):
            if args.method and name not in args.method:
                continue
            s = run(model, name, args.points, args.seed + 200 + i, args.samples, args.check_every, args.count_digits,
                  args.progress, args.first)
            cpu = 1e3 * float(np.median(s["escalated_cpu"])) if s["escalated_cpu"] else 0.0
            n = max(s["points"], 1)
            print(f"{model:14} {name:14} {s['points']:6d} {s['before'] / n:8.2%} {s['after'] / n:8.2%} {cpu:12.1f} "
                  f"{s['checked']:7d} {s['escalated_checked']:17d} {s['unchecked']:9d} {s['skipped']:11d} "
                  f"{s['wrong']:5d}", flush=True)
            for note in s["notes"]:
                print(f"    {note}")
            wrong += s["wrong"]
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
