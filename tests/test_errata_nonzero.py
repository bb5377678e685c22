"""The cheap nonzero proof of the errata comparison (:func:`derive.symbolic.errata.nonzero_somewhere`):
it never claims nonzero where SymPy's simplify reduces the expression to 0 (also under the
symbols' assumptions), and proves the plain differences nonzero."""
import sympy as sp

from derive.symbolic import errata

x, y = sp.symbols("x y", positive=True)
z = sp.Symbol("z")
n = sp.Symbol("n", integer=True)


def test_zero_identities_are_not_claimed_nonzero():
    """Identities (Pythagoras, x > 0, a cancelled quotient, the hyperbolic one): zero everywhere."""
    for expr in (sp.sin(z)**2 + sp.cos(z)**2 - 1, sp.sqrt(x**2) - x, sp.exp(sp.log(x)) - x,
                 (x**2 - y**2) / (x - y) - x - y, sp.cosh(z)**2 - sp.sinh(z)**2 - 1):
        assert not errata.nonzero_somewhere(expr)


def test_differences_are_nonzero():
    """Each is nonzero at some positive x, y, z (e.g. x = 2, y = 1, z = 2: 1, e^-2 + 1, √2 − 2, 1, sin 2 − 2)."""
    for expr in (x - y, sp.exp(-x) - 1 + x, sp.sqrt(x) - x, z**2 - 2 * z + 1, sp.sin(x * y) - x * y):
        assert errata.nonzero_somewhere(expr)


def test_no_claim_where_the_point_leaves_the_assumptions():
    assert not errata.nonzero_somewhere(sp.cos(sp.pi * n) - (-1)**n)
    assert not errata.nonzero_somewhere(sp.Symbol("w", negative=True) + 1)


def test_compare_scalar_verdicts():
    assert errata.compare_scalar(sp.sqrt(x**2), x) == {"verdict": "matches"}
    assert errata.compare_scalar(2 * x, x)["verdict"] == "factor"
    assert errata.compare_scalar(x + y, x)["verdict"] == "differs"
