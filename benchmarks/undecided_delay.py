"""The undecided share of the exact-delay methods (and one Padé method derived from each) of
every delay model, before (double engine alone) and after the certified escalation in balls
(derive.certify_delay), at seeded log-uniform points over the matrices' accurate domain and
delays log-uniform over [1e-3, 1]·(the delay's typical upper end, else 10); the CPU time per
escalated point; and every decided verdict checked against a 50-digit reference independent
of the decider: the matrices evaluated from the SymPy expressions in mpmath
(derive.pipeline.reference.Reference; det Δ then at 20 digits, or --count-digits), an
"unstable" confirmed by a root with Re λ > 0 that mpmath.findroot reaches from the engine's
rightmost roots, a "stable" by a winding count of 0 of det Δ along the imaginary axis up to
a root bound (Stépán's formula on det Δ expanded as a quasi-polynomial Σ c·λ^m·e^{−λs}, each
step between samples proven to keep det Δ within half its modulus: no full turn near a
lightly damped mode or a near-zero root is missed, however stiff the matrices; a sample
within its rounding of 0 is redone at twice the digits, up to 400; points that need more
than --samples samples, or whose det Δ stays within its rounding of 0 at 400 digits, are
left unchecked, counted, and named with the reason). Derives every delay model (SymPy): a
build-layer benchmark, not part of the test suite. docs/verdicts.md quotes the figures. A
long run splits into parts (--first) that --record their verdicts with --decide-only;
--check then checks a record.

    python benchmarks/undecided_delay.py [--points 200] [--seed 0] [--model drill]
    python benchmarks/undecided_delay.py --model cooperating --method exact --points 500 \
        --decide-only --record part.jsonl && python benchmarks/undecided_delay.py --check part.jsonl
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
import time

import mpmath
import numpy as np

from derive import balls, decide, models, runtime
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


def _balanced(a0, rest):
    """D⁻¹A0D and each D⁻¹A_kD for a diagonal D of powers of 2 that balances the row and column
    norms of |A0| + Σ|A_k| (Osborne's iteration), exact (mpmath.ldexp rounds nothing, so a
    count redone at more digits sees the matrices' own digits): det Δ is unchanged, and the
    root bound R no longer reflects the scaling of the state."""
    n = a0.rows
    total = np.abs(np.array(a0.tolist(), dtype=float))
    for a, _ in rest:
        total += np.abs(np.array(a.tolist(), dtype=float))
    scale = np.ones(n)
    for _ in range(100):
        changed = False
        for i in range(n):
            similar = total * scale[None, :] / scale[:, None]
            row, col = similar[i].sum() - similar[i, i], similar[:, i].sum() - similar[i, i]
            if row > 0 and col > 0:
                step = 2.0 ** round(0.5 * math.log2(row / col))
                if step != 1:
                    scale[i] *= step
                    changed = True
        if not changed:
            break
    exponents = [int(round(math.log2(x))) for x in scale]

    def similar(a):
        return mpmath.matrix([[mpmath.ldexp(a[i, j], exponents[j] - exponents[i]) for j in range(n)]
                              for i in range(n)])

    return similar(a0), [(similar(a), t) for a, t in rest]


def _quasi_polynomial(a0, rest):
    """det Δ(λ) = Σ c·λ^m·e^{−λs} as a list of (c, m, s), each s = Σ j_k τ_k, and a bound on the
    coefficients' error. det(λI − A0 − Σ z_k A_k) is a polynomial of degree at most n in λ and
    in each z_k, so its coefficients are the discrete Fourier transform of its values at the
    (n+1)-th roots of unity in every variable (mpmath at the working precision). Every entry
    has degree at most 1 in (λ, z): only the terms of total degree up to n are kept, and λⁿ's
    coefficient is exactly 1. The matrices are real, so the imaginary parts left in the
    coefficients are rounding: the error bound is that residue, at least n·10^{5 − digits}
    times the largest Hadamard bound Π‖row‖ of a sampled matrix (a backward-stable det is
    off by about n·eps·Π‖row‖)."""
    n, count = a0.rows, len(rest)
    size = n + 1
    nodes = [mpmath.expjpi(mpmath.mpf(2 * k) / size) for k in range(size)]
    values = np.empty((size,) * (count + 1), dtype=object)
    hadamard = mpmath.mpf(0)
    for index in itertools.product(range(size), repeat=count + 1):
        m = nodes[index[0]] * mpmath.eye(n) - a0
        for (a, _), k in zip(rest, index[1:]):
            m -= a * nodes[k]
        values[index] = mpmath.det(m)
        hadamard = max(hadamard, mpmath.fprod(mpmath.norm(m[i, :]) for i in range(n)))
    transform = np.array([[mpmath.conj(nodes[(i * k) % size]) / size for k in range(size)] for i in range(size)],
                         dtype=object)
    coefficients = values
    for axis in range(count + 1):
        coefficients = np.moveaxis(np.tensordot(transform, coefficients, axes=([1], [axis])), 0, axis)
    error = max([abs(mpmath.im(c)) for c in coefficients.flat] + [n * hadamard * mpmath.mpf(10) ** (5 - mpmath.mp.dps)])
    taus = [t for _, t in rest]
    terms = [(mpmath.re(coefficients[index]), index[0], sum(j * t for j, t in zip(index[1:], taus)))
             for index in itertools.product(range(size), repeat=count + 1) if sum(index) <= n and index[0] < n]
    return [(mpmath.mpf(1), n, mpmath.mpf(0)), *terms], error


def _axis_value(terms, error, omega):
    """det Δ(iω) from its terms, with a bound on its error: the coefficients' ``error`` per
    term, and the sum's rounding (4 per term and operation of the working precision)."""
    lam = mpmath.mpc(0, omega)
    value = mpmath.fsum(c * lam ** m * mpmath.expj(-omega * s) for c, m, s in terms)
    rounding = 8 * len(terms) * mpmath.mp.eps
    bound = mpmath.fsum((error + abs(c) * rounding) * omega ** m for c, m, _ in terms)
    return value, bound


def _change(terms, error, omega, step):
    """A bound on |det Δ(iω') − det Δ(iω)| for every ω' in [ω, ω + step]: per term,
    |(iω')^m e^{−iω's} − (iω)^m e^{−iωs}| ≤ (ω + step)^m − ω^m + ω^m·min(step·s, 2), with the
    coefficients' ``error`` added to each |c|."""
    end = omega + step
    return mpmath.fsum((abs(c) + error) * (end ** m - omega ** m + omega ** m * min(step * s, 2)) for c, m, s in terms)


def _step(terms, error, omega, reach):
    """The largest step (within a factor 2) from ω whose change (:func:`_change`) stays within
    ``reach``: from the derivative's bound (the change is at most step·Σ(|c| + error)(m W^{m−1}
    + sW^m), W = ω + step, increasing in W, so reach over it taken at ω + reach/(it at ω) is a
    step within reach), then doubled while the change allows."""
    def slope(end):
        return mpmath.fsum((abs(c) + error) * ((m * end ** (m - 1) if m else 0) + s * end ** m) for c, m, s in terms)

    step = reach / slope(omega + reach / slope(omega))
    for _ in range(60):
        if _change(terms, error, omega, 2 * step) > reach:
            break
        step *= 2
    return step


MAX_COUNT_DIGITS = 400
"""The precision at which a count that meets a sample within its rounding of 0 gives up."""


def _winding_count(a0, rest, limit: int) -> tuple[int | None, str]:
    """Stépán's count n/2 + (Arg g(iR) − Δ arg det Δ(iω)|_0^R)/π in mpmath, every phase step
    proven below π/6, and the count's reason where it gives none. det Δ is first expanded as
    the quasi-polynomial f(λ) = Σ c·λ^m·e^{−λs} (:func:`_quasi_polynomial`, exact up to the
    rounding of the working precision). A step h from a sample ω_a whose change bound
    (:func:`_change`: per term |c|((ω_a + h)^m − ω_a^m + ω_a^m·min(hs, 2)), increasing in h)
    stays within ½(|f(iω_a)| − δ_a) (δ_a the sample's error bound, :func:`_axis_value`) keeps
    f within half its modulus of f(iω_a): no zero on the step, and its arg turns by less than
    π/6 (:func:`_step` takes the largest such h within a factor 2). Unlike a bound
    through ‖Δ(iω_a)⁻¹‖, which a stiff state matrix inflates by its condition number (a real
    root at −1.4e-9 next to a mode at −1.5e8: 4000 steps reached ω = 2e-12), this follows
    |f| itself: narrow next to a root near the axis, growing geometrically away from every
    root. The samples' arg errors telescope (each arg(f_b/f_a) is the true turn plus the
    errors of f_b and f_a), so the sum is off by less than 2·arcsin ⅛ when every δ ≤ |f|/8;
    a sample with δ > |f|/8 (det Δ within its rounding of 0: a root on or next to the axis)
    restarts the count at twice the digits, up to :data:`MAX_COUNT_DIGITS`. R = 1.25
    (‖A0‖_F + Σ‖A_k‖_F)/sin(π/2n) of the balanced system (:func:`_balanced`) bounds every root
    with Re λ ≥ 0 and keeps |Arg g| < π/2 on the arc, g(λ) = det Δ(λ)/λⁿ. None (with the
    reason) where the samples stay within their rounding of 0 at 400 digits or more than
    ``limit`` samples are needed. Independent of the decider: no engine, no balls."""
    n = a0.rows
    balanced, balanced_rest = _balanced(a0, rest)
    radius = mpmath.mpf("1.25") * (mpmath.mnorm(balanced, "f") + sum(mpmath.mnorm(a, "f") for a, _ in balanced_rest))
    radius /= mpmath.sin(mpmath.pi / (2 * n))
    while True:
        terms, error = _quasi_polynomial(balanced, balanced_rest)
        omega = mpmath.mpf(0)
        value, bound = _axis_value(terms, error, omega)
        total = mpmath.mpf(0)
        for _ in range(limit):
            if 8 * bound > abs(value):
                break
            reach = (abs(value) - bound) / 2
            step = _step(terms, error, omega, reach)
            omega = min(omega + step, radius)
            following, bound = _axis_value(terms, error, omega)
            total += mpmath.arg(following / value) if 8 * bound <= abs(following) else 0
            value = following
            if omega == radius and 8 * bound <= abs(value):
                g = value / mpmath.mpc(0, radius) ** n
                return int(mpmath.nint(mpmath.mpf(n) / 2 + (mpmath.arg(g) - total) / mpmath.pi)), ""
        else:
            return None, (f"more than {limit} samples (reached ω = {mpmath.nstr(omega, 3)} of "
                          f"R = {mpmath.nstr(radius, 3)})")
        if 2 * mpmath.mp.dps > MAX_COUNT_DIGITS:
            return None, (f"det Δ(iω) within its rounding of 0 at ω = {mpmath.nstr(omega, 3)} at {mpmath.mp.dps} digits"
                          " (a root on or next to the axis)")
        mpmath.mp.dps *= 2


def run(model: str, name: str, points: int, seed: int, samples: int, every: int = 1, digits: int = COUNT_DIGITS,
        progress: bool = False, first: int = 0, record=None, check: bool = True):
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
        if record is not None:
            record.write(json.dumps({"model": model, "method": name, "index": k, "values": values,
                                     "before": before.stable, "after": found.stable, "reason": found.reason,
                                     "cpu": stats["escalated_cpu"][-1] if before.stable is None else 0.0,
                                     "roots": _rightmost(found.roots)}) + "\n")
            record.flush()
        if before.stable is None:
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
        if method.kind != "delay" or not check:
            continue  # the Padé verdicts are checked against their own definition by the tests
        if before.stable is not None and (stats["points"] - 1) % every:
            stats["skipped"] += 1
            continue  # decided in double: only every ``every``-th point is checked
        ok, _ = _agrees(ref, values, method, spec, found.stable, found.roots, samples, digits)
        if ok is None:
            stats["unchecked"] += 1
            continue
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


def _agrees(ref, values, method, spec, stable, roots, samples, digits) -> tuple[bool | None, str]:
    """Whether the 50-digit reference confirms the verdict ``stable``, and its count's reason
    where it is unchecked (None: the count needed more than ``samples`` samples or met a root
    on the axis at 400 digits)."""
    with mpmath.workdps(reference.DIGITS):
        a0, rest = _mp_system(ref, values, method, spec)
    with mpmath.workdps(digits):
        if stable is False and _unstable_confirmed(a0, rest, roots):
            return True, ""
        if not rest:
            return None, "no delay left to count"
        count, reason = _winding_count(a0, rest, samples)
    return (None, reason) if count is None else ((count == 0) is stable, f"{count} roots right of the axis")


def check_record(path: str, samples: int, every: int, digits: int, progress: bool) -> dict:
    """Check the verdicts of a --record file against the reference: every escalated point
    decided, and every ``every``-th point decided in double (by its index)."""
    stats = {}
    systems = {}
    with open(path) as lines:
        for line in lines:
            entry = json.loads(line)
            key = (entry["model"], entry["method"])
            if key not in systems:
                derivation = models.derivation(key[0])
                method = _method(*key)
                spec = _function(key[0], method.function)
                systems[key] = (reference.Reference(derivation, derivation.function(method.function)), method, spec)
                stats[key] = {"checked": 0, "escalated_checked": 0, "unchecked": 0, "wrong": 0, "notes": []}
            ref, method, spec = systems[key]
            tally = stats[key]
            escalated = entry["before"] is None
            if entry["after"] is None or (not escalated and entry["index"] % every):
                continue
            roots = np.array([complex(*z) for z in entry["roots"]])
            start = time.process_time()
            ok, reason = _agrees(ref, entry["values"], method, spec, entry["after"], roots, samples, digits)
            if progress:
                print(f"    point {entry['index']}: {'stable' if entry['after'] else 'unstable'}"
                      f"{' (escalated)' if escalated else ''}, reference "
                      f"{'unchecked' if ok is None else 'agrees' if ok else 'DISAGREES'} "
                      f"({reason or 'a root right of the axis'}; {time.process_time() - start:.2f} s CPU)", flush=True)
            if ok is None:
                tally["unchecked"] += 1
                tally["notes"].append(f"unchecked at point {entry['index']}, {entry['values']}: {reason}")
                continue
            tally["checked"] += 1
            tally["escalated_checked"] += escalated
            if not ok:
                tally["wrong"] += 1
                verdict = "stable" if entry["after"] else "unstable"
                tally["notes"].append(f"{verdict} not confirmed at point {entry['index']}, {entry['values']}: {reason}")
    return stats


def _rightmost(roots, count: int = 8) -> list:
    """The ``count`` rightmost roots as [re, im] pairs (a record's roots for the reference)."""
    if roots is None:
        return []
    return [[z.real, z.imag] for z in sorted(np.asarray(roots, dtype=complex), key=lambda z: -z.real)[:count]]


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
    parser.add_argument("--record", help="append each point's values and verdicts to this JSON-lines file")
    parser.add_argument("--decide-only", action="store_true",
                        help="decide (and --record) without the reference; check the record later with --check")
    parser.add_argument("--check", help="check the verdicts of this --record file instead of deciding")
    args = parser.parse_args(argv)
    if args.check:
        stats = check_record(args.check, args.samples, args.check_every, args.count_digits, args.progress)
        for (model, name), s in stats.items():
            print(f"{model:14} {name:14} checked {s['checked']} (escalated {s['escalated_checked']}), "
                  f"unchecked {s['unchecked']}, wrong {s['wrong']}")
            for note in s["notes"]:
                print(f"    {note}")
        return 1 if any(s["wrong"] for s in stats.values()) else 0
    record = open(args.record, "a") if args.record else None
    wrong = 0
    print(f"{'model':14} {'method':14} {'points':>6} {'before':>8} {'after':>8} {'ms/escalated':>12} "
          f"{'checked':>7} {'of them escalated':>17} {'unchecked':>9} {'not sampled':>11} {'wrong':>5}")
    for model in args.model or DELAY_MODELS:
        exact = [m.name for m in runtime.manifest().models[model].stability.values() if m.kind == "delay"]
        for i, name in enumerate([*exact, PADE]):
            if args.method and name not in args.method:
                continue
            s = run(model, name, args.points, args.seed + 200 + i, args.samples, args.check_every, args.count_digits,
                  args.progress, args.first, record, not args.decide_only)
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
