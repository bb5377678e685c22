"""First derivatives in ball arithmetic: a generated straight-line function evaluated on
dual numbers v + d·ε (ε² = 0) whose parts are Arb balls (python-flint), so that every
output is a pair of balls enclosing the value and the derivative with respect to one
input over the whole ball given for it (forward-mode differentiation in interval
arithmetic: each rule below is exact for real numbers, and Arb encloses each operation).
Used by :func:`derive.balls.slope_evaluator` for the Jacobian of a crossing condition
(:mod:`derive.edge_proof`). Knows no model; python-flint is imported only when used."""
from __future__ import annotations


def _flint():
    import flint  # noqa: PLC0415 -- only when an edge is proven (the fast path stays light)
    return flint


class Dual:
    """``value`` + ``slope``·ε with Arb balls."""

    __slots__ = ("slope", "value")

    def __init__(self, value, slope=0):
        arb = _flint().arb
        self.value, self.slope = arb(value), arb(slope)

    def __add__(self, other):
        other = lift(other)
        return Dual(self.value + other.value, self.slope + other.slope)

    __radd__ = __add__

    def __sub__(self, other):
        other = lift(other)
        return Dual(self.value - other.value, self.slope - other.slope)

    def __rsub__(self, other):
        return lift(other) - self

    def __mul__(self, other):
        other = lift(other)
        return Dual(self.value * other.value, self.slope * other.value + self.value * other.slope)

    __rmul__ = __mul__

    def __truediv__(self, other):
        other = lift(other)
        quotient = self.value / other.value
        return Dual(quotient, (self.slope - quotient * other.slope) / other.value)

    def __rtruediv__(self, other):
        return lift(other) / self

    def __neg__(self):
        return Dual(-self.value, -self.slope)

    def __pos__(self):
        return self

    def __pow__(self, exponent):
        if isinstance(exponent, int):
            if exponent == 0:
                return Dual(1)
            return Dual(self.value ** exponent, exponent * self.value ** (exponent - 1) * self.slope)
        return exp(lift(exponent) * log(self))

    def __rpow__(self, base):
        return lift(base) ** self


def lift(x) -> Dual:
    """A dual of a ball, a number or a dual (a constant has slope 0)."""
    return x if isinstance(x, Dual) else Dual(x)


def value_of(x):
    """The value ball of a dual, or the ball of a constant."""
    return x.value if isinstance(x, Dual) else _flint().arb(x)


def _chain(f, df):
    """The dual version of the real function f with derivative df (both on balls)."""
    def applied(x):
        x = lift(x)
        return Dual(f(x.value), df(x.value) * x.slope)
    return applied


def _rules() -> dict:
    """The derivative rules of the ``math`` functions a generated function may call."""
    return {
        "sin": (lambda v: v.sin(), lambda v: v.cos()),
        "cos": (lambda v: v.cos(), lambda v: -v.sin()),
        "tan": (lambda v: v.tan(), lambda v: 1 + v.tan() ** 2),
        "exp": (lambda v: v.exp(), lambda v: v.exp()),
        "log": (lambda v: v.log(), lambda v: 1 / v),
        "sqrt": (lambda v: v.sqrt(), lambda v: 1 / (2 * v.sqrt())),
        "sinh": (lambda v: v.sinh(), lambda v: v.cosh()),
        "cosh": (lambda v: v.cosh(), lambda v: v.sinh()),
        "tanh": (lambda v: v.tanh(), lambda v: 1 - v.tanh() ** 2),
        "atan": (lambda v: v.atan(), lambda v: 1 / (1 + v * v)),
        "asin": (lambda v: v.asin(), lambda v: 1 / (1 - v * v).sqrt()),
        "acos": (lambda v: v.acos(), lambda v: -1 / (1 - v * v).sqrt()),
        "log1p": (lambda v: v.log1p(), lambda v: 1 / (1 + v)),
        "expm1": (lambda v: v.expm1(), lambda v: v.exp()),
    }


def exp(x):
    return _chain(*_rules()["exp"])(x)


def log(x):
    return _chain(*_rules()["log"])(x)


def functions() -> dict:
    """``name`` → the dual version of ``math.name``."""
    return {name: _chain(f, df) for name, (f, df) in _rules().items()}
