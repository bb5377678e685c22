"""The batched Liénard–Chipart verdicts (:func:`derive.polynomials.lienard_chipart_known`) and the
report's Padé edges on them (:func:`derive.studies.comparison.hurwitz_gain_edge`): where the batch
says it knows, its verdict is the scalar test's (and, away from the boundary, numpy's roots agree);
the edge is the scalar edge to the bit. Seeded random polynomials, near-boundary ones included."""
from __future__ import annotations

import numpy as np

from derive import polynomials
from derive.studies import comparison


def _random_rows(rng, count, degree):
    """Products of random stable/unstable quadratics and linears, some scaled near the boundary."""
    rows = []
    for _ in range(count):
        roots = []
        while len(roots) < degree:
            re = rng.choice([-1.0, 1.0, 1e-9, -1e-9]) * 10 ** rng.uniform(-2, 1) * (1 if rng.random() < 0.8 else -1)
            if degree - len(roots) >= 2 and rng.random() < 0.6:
                im = 10 ** rng.uniform(-2, 1)
                roots += [complex(re, im), complex(re, -im)]
            else:
                roots.append(complex(re, 0.0))
        rows.append([float(c) for c in np.real(np.poly(roots)) * rng.choice([1.0, -1.0])])
    return rows


def test_known_verdicts_are_the_scalar_ones():
    rng = np.random.default_rng(20261221)
    known_count = 0
    for degree in (2, 3, 4, 5, 6):
        rows = _random_rows(rng, 80, degree)
        known, stable = polynomials.lienard_chipart_known(rows)
        for row, k, s in zip(rows, known, stable):
            scalar = polynomials.lienard_chipart(row)[0]
            if k:
                known_count += 1
                assert scalar is bool(s), (row, scalar, s)
                if abs(np.roots(row).real).min() > 1e-6:
                    assert bool(s) == bool((np.roots(row).real < 0).all()), row
    assert known_count > 250


def test_rows_never_known():
    known, _ = polynomials.lienard_chipart_known([[0.0, 1.0, 2.0], [1.0, np.inf, 1.0], [1.0, np.nan, 1.0],
                                                  [1.0, 0.0, 1.0]])
    assert not known.any()


def test_pade_edges_are_the_scalar_edges_to_the_bit():
    """An affine gain family a(s) + f b(s) like the report's Padé loops: the batched edge equals
    :func:`comparison.gain_edge` of :func:`comparison.hurwitz_stable`, in full repr."""
    rng = np.random.default_rng(23)
    finite = 0
    for _ in range(25):
        pole = complex(-10 ** rng.uniform(-2, 1), 10 ** rng.uniform(-1, 1))
        a = np.real(np.poly([pole, pole.conjugate(), -10 ** rng.uniform(-2, 1), -10 ** rng.uniform(-2, 1)])).tolist()
        b = [0.0, 0.0, rng.uniform(-1, 1), -rng.uniform(0.01, 2), rng.uniform(0.1, 2)]
        coefficients = lambda f, a=a, b=b: [x + f * y for x, y in zip(a, b)]  # noqa: E731
        old = comparison.gain_edge(comparison.hurwitz_stable(coefficients), 1e-6)
        new = comparison.hurwitz_gain_edge(coefficients, 1e-6)
        assert repr(old) == repr(new)
        finite += np.isfinite(old)
    assert finite >= 20
