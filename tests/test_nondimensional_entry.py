"""charpoly._nondimensional_entry: where the expanded entry is a Laurent polynomial free of
the dimensional symbols, it is the form simplify's route gives (without simplify)."""
from __future__ import annotations

import sympy as sp

from derive.symbolic import charpoly


def test_entry_without_simplify_is_the_simplified_form():
    k, J, rho, C = sp.symbols("k J rho C", positive=True)
    lam, tau, alpha, mu = sp.symbols("lambda tau alpha mu")
    scale = rho * sp.sqrt(k / J)
    dimensional = frozenset({k, J, rho, C})
    entries = [(scale * lam) ** 2 * J / (rho**2 * k) + alpha * scale * lam / (rho * sp.sqrt(k) / sp.sqrt(J)),
               mu * sp.exp(-lam * tau) * (1 + lam) ** 2 / mu**2 + sp.sqrt(k) * sp.sqrt(1 / k),
               (alpha + lam / mu) * (C / k) * (k / C), C / k + lam]
    for entry in entries:
        expected = sp.expand(sp.powsimp(sp.simplify(entry), force=True))
        assert sp.srepr(charpoly._nondimensional_entry(entry, dimensional)) == sp.srepr(expected), entry
