"""Figures under ``generated/figures/``: a study declares a
:class:`~derive.studies.tables.Figure` whose ``draw`` fills a Matplotlib figure from its
data; :func:`svg` renders it byte-identically on every run (fixed hash salt, text as
paths, no date, no tool version), :func:`png` the image beside it for the README.
Knows no model."""
from __future__ import annotations

import io

import matplotlib
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure as MplFigure

from ..studies.tables import Figure

STYLE = {"svg.hashsalt": "forcestab", "svg.fonttype": "path", "font.family": "DejaVu Sans", "font.size": 9,
         "axes.grid": True, "grid.alpha": 0.3, "path.simplify": False}
METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}


PNG_DPI = 120
"""Pixels per inch of the PNGs: a 6.4 in figure is 768 px wide (a README column)."""


def png(figure: Figure, header: str, dpi: int = PNG_DPI) -> bytes:
    """The PNG image of ``figure`` (for the README; beside each SVG), deterministic
    (Agg, no Software or date chunk), with ``header`` as its ``Comment`` text chunk
    (an iTXt chunk: the header is UTF-8)."""
    with matplotlib.rc_context(STYLE):
        fig = MplFigure(figsize=figure.size)
        FigureCanvasAgg(fig)
        figure.draw(fig, figure.data)
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None, "Comment": header})
    return buffer.getvalue()


def svg(figure: Figure, header: str) -> str:
    """The SVG text of ``figure``, deterministic, with ``header`` as an XML comment in
    its first line (in place of the optional XML declaration)."""
    with matplotlib.rc_context(STYLE):
        fig = MplFigure(figsize=figure.size)
        FigureCanvasSVG(fig)
        figure.draw(fig, figure.data)
        buffer = io.StringIO()
        fig.savefig(buffer, format="svg", metadata=METADATA, dpi=150)  # dpi: of rasterized dense fills only
    text = buffer.getvalue()
    return f"<!-- {header} -->\n" + text[text.index("<svg"):]
