"""What the live notebooks (``notebooks/<paper>.ipynb``) share, so that a notebook per
paper is a short copy of another: the derived formulas as LaTeX, the errata as a table,
the paper's figures as the generated SVGs (the study draws them; ``forcestab check``
proves them current), and interactive exploration with ipywidgets sliders that falls
back to one static call where there is no live front end (headless execution by the
test suite sets :data:`HEADLESS`, or ipywidgets is not installed). Knows no model.

Build time (imports SymPy through the derivation, IPython for display)."""
from __future__ import annotations

import os

import sympy as sp

from .. import locations
from ..symbolic import errata as errata_
from ..symbolic.declarations import Derivation

HEADLESS = "FORCESTAB_HEADLESS"
"""Environment variable: set to 1 to run the exploration cells once, without widgets."""


def _display(obj) -> None:
    from IPython.display import display
    display(obj)


def _markdown(text: str) -> None:
    from IPython.display import Markdown
    _display(Markdown(text))


def formulas(derivation: Derivation, *keys: str) -> None:
    """Show the derived formulas ``keys`` (all if none) with their titles and equation numbers."""
    chosen = [derivation.formula(k) for k in keys] if keys else derivation.formulas
    parts = []
    for f in chosen:
        expr = f.expr
        latex = (r"\left(" + r",\; ".join(sp.latex(e) for e in expr) + r"\right)"
                 if isinstance(expr, (list, tuple)) else sp.latex(expr))
        parts.append(f"**{f.title}** — eq. {f.equation}\n\n$$\n{latex}\n$$")
    _markdown("\n\n".join(parts))


def errata_rows(derivation: Derivation) -> list[dict]:
    """The errata of the derivation: every printed formula compared with the derived one."""
    return errata_.errata(derivation)


def errata(derivation: Derivation) -> None:
    """Show the errata as a table (equation, quantity, verdict, note)."""
    rows = errata_rows(derivation)
    lines = ["| eq. | quantity | verdict | note |", "|---|---|---|---|"]
    for e in rows:
        verdict = e["verdict"].replace("_", " ") + (f" ({e['factor']})" if e.get("factor") else "")
        note = str(e.get("note", "") or e.get("difference", "")).replace("|", "\\|").replace("\n", " ")
        lines.append(f"| {e['equation']} | {e['quantity'].replace('|', '/')} | {verdict} | {note[:160]} |")
    _markdown("\n".join(lines) if rows else "No printed formula to compare.")


def figures(model: str) -> list[str]:
    """Show the generated figures of ``model`` (SVG, drawn by its study); their names."""
    from IPython.display import SVG
    folder = locations.generated() / "figures"
    shown = []
    for path in sorted(folder.glob(f"{model}_*.svg")):
        _markdown(f"**{path.stem[len(model) + 1:]}** (`generated/figures/{path.name}`)")
        _display(SVG(filename=str(path)))
        shown.append(path.name)
    return shown


def headless() -> bool:
    """Whether the exploration runs once without widgets (:data:`HEADLESS` set, or no ipywidgets)."""
    if os.environ.get(HEADLESS, "").strip() not in ("", "0"):
        return True
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return True
    return False


def explore(draw, sliders: dict, **fixed):
    """``draw(**values)`` under ipywidgets sliders: ``sliders`` maps a parameter to
    (low, high, step, value) (a ``"log"`` fifth entry for a logarithmic slider); headless,
    ``draw`` runs once at the slider values. Returns what ``draw`` returns headless."""
    values = {name: spec[3] for name, spec in sliders.items()}
    if headless():
        return draw(**values, **fixed)
    import ipywidgets as widgets
    controls = {}
    for name, (lo, hi, step, value, *scale) in sliders.items():
        if scale and scale[0] == "log":
            import math
            controls[name] = widgets.FloatLogSlider(value=value, base=10, min=math.log10(lo), max=math.log10(hi),
                                                    step=step, description=name, continuous_update=False)
        else:
            controls[name] = widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=name,
                                                 continuous_update=False)
    widgets.interact(lambda **v: draw(**v, **fixed), **controls)
    return None
