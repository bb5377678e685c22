"""Figures under ``generated/figures/``: a model declares a :class:`Figure` whose
``draw`` fills a Matplotlib figure; :func:`svg` renders it byte-identically on every
run (fixed hash salt, text as paths, no date, no tool version). Knows no model."""
from __future__ import annotations

import io
from dataclasses import dataclass
from typing import Callable

import matplotlib
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure as MplFigure

STYLE = {"svg.hashsalt": "forcestab", "svg.fonttype": "path", "font.family": "DejaVu Sans", "font.size": 9,
         "axes.grid": True, "grid.alpha": 0.3, "path.simplify": False}
METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}


@dataclass(frozen=True)
class Figure:
    """A chart of a model: ``generated/figures/<model>_<name>.svg``."""

    name: str
    title: str
    caption: str
    draw: Callable[[MplFigure], None]
    size: tuple[float, float] = (6.4, 4.4)


def svg(figure: Figure, header: str = "") -> str:
    """The SVG text of ``figure``, deterministic; with ``header``, the XML declaration
    (optional in SVG, UTF-8 is the default) is replaced by the comment ``header``."""
    with matplotlib.rc_context(STYLE):
        fig = MplFigure(figsize=figure.size)
        FigureCanvasSVG(fig)
        figure.draw(fig)
        buffer = io.StringIO()
        fig.savefig(buffer, format="svg", metadata=METADATA)
    text = buffer.getvalue()
    if header:
        first, _, rest = text.partition("\n")
        text = f"<!-- {header} -->\n" + (rest if first.startswith("<?xml") else text)
    return text
