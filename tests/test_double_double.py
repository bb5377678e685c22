"""The double-double helpers of derive.gain_delay and the pair printer of derive.codegen.double_double:
each operation and each printed expression kind within a few ε² of a 50-digit evaluation (mpmath), at seeded
log-uniform operands."""
import math
import random

import mpmath
import pytest
import sympy as sp

from derive import gain_delay as g
from derive.codegen import double_double

mpmath.mp.dps = 50
EPS2 = 2.0**-104


def _pair(rng):
    hi = math.exp(rng.uniform(-20, 20)) * rng.choice((-1, 1))
    return g._dd_normal(hi, hi * rng.uniform(-1, 1) * 2.0**-53)


def _exact(a):
    return mpmath.mpf(a[0]) + mpmath.mpf(a[1])


def _close(pair, truth, ulps=16):
    return abs(_exact(pair) - truth) <= ulps * EPS2 * abs(truth)


@pytest.mark.parametrize("seed", range(4))
def test_each_operation_is_within_a_few_eps_squared(seed):
    rng = random.Random(seed)
    for _ in range(200):
        a, b = _pair(rng), _pair(rng)
        a = (abs(a[0]), a[1] if a[0] > 0 else -a[1])
        assert _close(g._dd_mul(a, b), _exact(a) * _exact(b))
        assert _close(g._dd_div(a, b), _exact(a) / _exact(b))
        assert _close(g._dd_sqrt(a), mpmath.sqrt(_exact(a)))
        same = (a[0], -a[1]) if rng.random() < 0.5 else a  # sums without cancellation
        assert _close(g._dd_add(same, (abs(b[0]), b[1] if b[0] > 0 else -b[1])),
                      _exact(same) + abs(_exact(b)))


def test_a_zero_divisor_and_a_negative_root_are_nan():
    assert all(math.isnan(x) for x in g._dd_div((1.0, 0.0), (0.0, 0.0)) + g._dd_sqrt((-1.0, 0.0)))
    assert g._dd_or(g._dd_div((1.0, 0.0), (0.0, 0.0)), 7.0) == 7.0


def test_the_printer_keeps_every_kind_to_eps_squared():
    x, y, t = sp.symbols("x y t")

    class Printer:
        doprint = staticmethod(str)
    spell = double_double.python_spelling(Printer)
    helpers = {name: getattr(g, name) for name in dir(g) if name.startswith("_dd_") or name.startswith("_two_")}
    expressions = [x * y / 3 - 2 * x**2 / sp.sqrt(y) + sp.Rational(1, 7), -x / (y * (x + 1)) ** 3,
                   x ** sp.Rational(-3, 2) + y**5, sp.sqrt(x**2 + y**2) - 4]
    for expr in expressions:
        value = eval(double_double.code(expr, spell), {**helpers, "x": 0.3, "y": 1.7})  # noqa: S307
        truth = expr.evalf(50, subs={x: sp.Float(0.3, 50), y: sp.Float(1.7, 50)})
        assert _close(value, mpmath.mpf(str(truth)), 64), expr
    with pytest.raises(double_double.Unsupported):
        double_double.code(sp.exp(x), spell)
    temps = double_double.Spelling(spell.of, spell.call, spell.number, spell.name, frozenset({t}))
    assert double_double.code(t * x, temps) == "_dd_mul(t, (x, 0.0))"
