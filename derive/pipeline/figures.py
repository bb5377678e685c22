"""Figures under ``generated/figures/``: a study declares a
:class:`~derive.studies.tables.Figure` whose ``draw`` fills a Matplotlib figure from its
data; :func:`svg` renders it byte-identically on every run (fixed hash salt, text as
paths, no date, no tool version), :func:`png` the image beside it for the README,
:func:`images` both from one draw (what ``generate`` writes). Knows no model."""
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


SUBPLOT_PARAMETERS = ("left", "right", "bottom", "top", "wspace", "hspace")


class _Figure(MplFigure):
    """A Matplotlib figure that keeps the ``tight_layout`` calls of its draw, to lay itself out
    afresh for a second canvas (each canvas measures text with its own renderer: the PNG's layout
    is Agg's, the SVG's the SVG renderer's), so that one draw gives both images."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.layouts: list[tuple[tuple, dict]] = []
        self.initial = {k: getattr(self.subplotpars, k) for k in SUBPLOT_PARAMETERS}

    def tight_layout(self, *args, **kwargs):
        self.layouts.append((args, kwargs))
        super().tight_layout(*args, **kwargs)

    def lay_out_again(self) -> None:
        """The layout of the draw again, from the initial subplot parameters, on the current canvas."""
        if self.layouts:
            self.subplots_adjust(**self.initial)
            for args, kwargs in self.layouts:
                super().tight_layout(*args, **kwargs)


def _drawn(figure: Figure, canvas) -> _Figure:
    fig = _Figure(figsize=figure.size)
    canvas(fig)
    figure.draw(fig, figure.data)
    return fig


def _png(fig: _Figure, header: str, dpi: int) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None, "Comment": header})
    return buffer.getvalue()


def _svg(fig: _Figure, header: str) -> str:
    buffer = io.StringIO()
    fig.savefig(buffer, format="svg", metadata=METADATA, dpi=150)  # dpi: of rasterized dense fills only
    text = buffer.getvalue()
    return f"<!-- {header} -->\n" + text[text.index("<svg"):]


def png(figure: Figure, header: str, dpi: int = PNG_DPI) -> bytes:
    """The PNG image of ``figure`` (for the README; beside each SVG), deterministic
    (Agg, no Software or date chunk), with ``header`` as its ``Comment`` text chunk
    (an iTXt chunk: the header is UTF-8)."""
    with matplotlib.rc_context(STYLE):
        return _png(_drawn(figure, FigureCanvasAgg), header, dpi)


def svg(figure: Figure, header: str) -> str:
    """The SVG text of ``figure``, deterministic, with ``header`` as an XML comment in
    its first line (in place of the optional XML declaration)."""
    with matplotlib.rc_context(STYLE):
        return _svg(_drawn(figure, FigureCanvasSVG), header)


def images(figure: Figure, header: str) -> tuple[str, bytes]:
    """:func:`svg` and :func:`png` of ``figure``, the same text and bytes, from one draw: the PNG
    saved first, then the figure laid out again for the SVG canvas (:class:`_Figure`) and saved."""
    with matplotlib.rc_context(STYLE):
        fig = _drawn(figure, FigureCanvasAgg)
        image = _png(fig, header, PNG_DPI)
        FigureCanvasSVG(fig)
        fig.lay_out_again()
        return _svg(fig, header), image
