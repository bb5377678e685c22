"""Figures under ``generated/figures/``: a study declares a
:class:`~derive.studies.tables.Figure` whose ``draw`` fills a Matplotlib figure from its
data; :func:`svg` renders it byte-identically on every run (fixed hash salt, text as
paths, no date, no tool version), :func:`png` the image beside it for the README,
:func:`images` both from one draw (what ``generate`` writes). Knows no model.

One draw serves both formats: the figure is drawn at the PNG's resolution on the Agg canvas,
where the draw's ``tight_layout`` measures its text, and saved as PNG; the SVG is saved from the
same layout. While a figure is rendered, Matplotlib finds what it asks for again only once
(:mod:`.matplotlib_once`: mathtext parses, markers, an axis' ticks, text layouts and sizes), and
a log axis locates only the ticks inside its view (:class:`_InView`): what Matplotlib draws is
the same, it creates and formats fewer ticks."""
from __future__ import annotations

import contextlib
import io

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure as MplFigure
from matplotlib.ticker import Locator
from PIL import Image, PngImagePlugin

from ..studies.tables import Figure
from . import matplotlib_once

STYLE = {"svg.hashsalt": "forcestab", "svg.fonttype": "path", "font.family": "DejaVu Sans", "font.size": 9,
         "axes.grid": True, "grid.alpha": 0.3, "path.simplify": False, "axes.titley": 1.0}
"""The figures' rcParams. ``axes.titley`` 1.0: a title sits on the axes' top edge, where the
automatic placement puts it when no tick labels are on top (none of the studies has any), without
measuring the axes' decorations at every draw."""
METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}


PNG_DPI = 120
"""Pixels per inch of the PNGs: a 6.4 in figure is 768 px wide (a README column)."""

PNG_COMPRESSION = 3
"""zlib level of the PNGs (RGB: the figures are opaque): as small as the RGBA images at level 6
were, in about half the time."""

SVG_IMAGE_DPI = 150
"""Pixels per inch of the SVGs' rasterized dense fills (``rasterized=True``, images)."""


class _InView(Locator):
    """A log axis' locator that returns only the ticks inside the view interval (with a margin
    of 1e-6 of its decades, wider than Matplotlib's own test of which ticks to draw): a log
    locator adds a decade of ticks on each side, which the axis creates, formats and discards at
    every draw. Its formatter labels by the view interval, not by the ticks, so nothing drawn
    changes."""

    def __init__(self, locator: Locator):
        self.locator = locator

    def __call__(self):
        locs = np.asarray(self.locator(), dtype=float)
        low, high = np.log10(sorted(self.locator.axis.get_view_interval()))
        margin = 1e-6 * (high - low)
        with np.errstate(divide="ignore", invalid="ignore"):
            exponents = np.log10(locs)
        return locs[(exponents >= low - margin) & (exponents <= high + margin)]

    def tick_values(self, vmin, vmax):
        return self.locator.tick_values(vmin, vmax)


def _ticks_in_view(fig: MplFigure) -> None:
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_scale() == "log":
                for ticker in (axis.major, axis.minor):
                    if not isinstance(ticker.locator, _InView):
                        ticker.locator = _InView(ticker.locator)


@contextlib.contextmanager
def _rendering():
    """While a figure is drawn and saved: :data:`STYLE` and :func:`.matplotlib_once.patched`."""
    with matplotlib_once.patched(), matplotlib.rc_context(STYLE):
        yield


class _Figure(MplFigure):
    """A Matplotlib figure whose log axes locate the ticks in view (:class:`_InView`) from its
    ``tight_layout`` on, the first pass that creates ticks."""

    def tight_layout(self, *args, **kwargs):
        _ticks_in_view(self)
        super().tight_layout(*args, **kwargs)


def _drawn(figure: Figure) -> MplFigure:
    """``figure`` drawn on the Agg canvas at :data:`PNG_DPI` (its ``tight_layout`` measured there)."""
    fig = _Figure(figsize=figure.size, dpi=PNG_DPI)
    FigureCanvasAgg(fig)
    figure.draw(fig, figure.data)
    _ticks_in_view(fig)
    return fig


def _png(fig: MplFigure, header: str) -> bytes:
    canvas = fig.canvas
    canvas.draw()
    rgba = canvas.buffer_rgba()
    image = Image.frombuffer("RGBA", (rgba.shape[1], rgba.shape[0]), rgba, "raw", "RGBA", 0, 1).convert("RGB")
    info = PngImagePlugin.PngInfo()
    info.add_text("Comment", header)
    buffer = io.BytesIO()
    image.save(buffer, format="png", dpi=(fig.dpi, fig.dpi), pnginfo=info, compress_level=PNG_COMPRESSION)
    return buffer.getvalue()


def _svg(fig: MplFigure, header: str) -> str:
    FigureCanvasSVG(fig)
    fig.set_layout_engine(None)  # laid out: the placeholder that tight_layout leaves asks savefig for a pass more
    buffer = io.StringIO()
    fig.savefig(buffer, format="svg", metadata=METADATA, dpi=SVG_IMAGE_DPI)
    text = buffer.getvalue()
    return f"<!-- {header} -->\n" + text[text.index("<svg"):]


def png(figure: Figure, header: str) -> bytes:
    """The PNG image of ``figure`` (for the README; beside each SVG), deterministic
    (Agg, RGB, no Software or date chunk), with ``header`` as its ``Comment`` text chunk
    (an iTXt chunk: the header is UTF-8)."""
    with _rendering():
        return _png(_drawn(figure), header)


def svg(figure: Figure, header: str) -> str:
    """The SVG text of ``figure``, deterministic, with ``header`` as an XML comment in
    its first line (in place of the optional XML declaration); laid out as for :func:`png`."""
    with _rendering():
        return _svg(_drawn(figure), header)


def images(figure: Figure, header: str) -> tuple[str, bytes]:
    """:func:`svg` and :func:`png` of ``figure``, the same text and bytes, from one draw: the PNG
    saved first, then the SVG of the same layout."""
    with _rendering():
        fig = _drawn(figure)
        image = _png(fig, header)
        return _svg(fig, header), image
