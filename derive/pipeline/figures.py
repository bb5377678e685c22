"""Figures under ``generated/figures/``: a study declares a
:class:`~derive.studies.tables.Figure` whose ``draw`` fills a Matplotlib figure from its
data; :func:`svg` renders it byte-identically on every run (fixed hash salt, text as
paths, no date, no tool version), :func:`png` the image beside it for the README,
:func:`images` both from one draw (what ``generate`` writes). Knows no model.

One draw serves both formats: the figure is drawn at the PNG's resolution on the Agg canvas,
where the draw's ``tight_layout`` measures its text, and saved as PNG; the SVG is saved from the
same layout. Each mathtext string (the log axes' tick labels, the axis labels) is parsed once per
size and output type for all renderers (:func:`_parse_once`), and a log axis locates only
the ticks inside its view (:class:`_InView`): what Matplotlib draws is the same, it creates and
formats fewer ticks."""
from __future__ import annotations

import contextlib
import io

import matplotlib
import matplotlib.axis
import matplotlib.lines
import matplotlib.text
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag
from matplotlib.backends.backend_mixed import MixedModeRenderer
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure as MplFigure
from matplotlib.markers import MarkerStyle
from matplotlib.mathtext import MathTextParser
from matplotlib.ticker import Locator
from PIL import Image, PngImagePlugin

from ..studies.tables import Figure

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


_parse = MathTextParser._parse_cached.__wrapped__
_parsed: dict[tuple, object] = {}


def _parse_once(parser, s, dpi, prop, antialiased, load_glyph_flags):
    """``MathTextParser._parse_cached`` remembered for every parser of the output type: its
    result depends on the string, size, font, antialiasing, hinting and output type only, but
    Matplotlib keeps it per parser, and every renderer (each save, each format) has its own."""
    key = (parser._output_type, s, dpi, prop, antialiased, load_glyph_flags)
    if key not in _parsed:
        _parsed[key] = _parse(parser, s, dpi, prop, antialiased, load_glyph_flags)
    return _parsed[key]


_shared_markers: dict[tuple, MarkerStyle] = {}


class _SharedMarkerStyle(MarkerStyle):
    """What :mod:`matplotlib.lines` makes a line's marker with while a figure is rendered: a
    ``MarkerStyle`` is immutable, so a copy of one (``Line2D.update_from``, which every new tick
    goes through, copies by ``deepcopy``) is the same marker, and a built-in marker of a fill
    style is built once (every tick line has one). Returns ``MarkerStyle`` objects, never its
    own instances."""

    def __new__(cls, marker, fillstyle=None, transform=None, capstyle=None, joinstyle=None):
        if transform is not None or capstyle is not None or joinstyle is not None:
            return MarkerStyle(marker, fillstyle, transform, capstyle, joinstyle)
        if isinstance(marker, MarkerStyle):
            return marker  # MarkerStyle(m, f) copies all of m, its fill style too
        if not isinstance(marker, (str, int)) or marker not in MarkerStyle.markers:
            return MarkerStyle(marker, fillstyle)
        key = (type(marker), marker, fillstyle if fillstyle is not None else matplotlib.rcParams["markers.fillstyle"])
        if key not in _shared_markers:
            _shared_markers[key] = MarkerStyle(marker, fillstyle)
        return _shared_markers[key]


_update_ticks = matplotlib.axis.Axis._update_ticks


def _ticks_once(axis):
    """``Axis._update_ticks`` remembered on the axis while what it reads is unchanged: one draw asks
    for an axis' ticks several times (its own draw, its label's placement beside the sibling axes',
    the spines' extents), each time locating, formatting and placing them anew. What it reads: the
    view and scale, the axes' box and the figure's resolution (a locator's tick space), the locators
    and formatters and the tick parameters."""
    key = (tuple(axis.get_view_interval()), axis.get_scale(), axis.axes.bbox.bounds, axis.get_figure(root=True).dpi,
           axis.major.locator, axis.major.formatter, axis.minor.locator, axis.minor.formatter,
           repr(axis._major_tick_kw), repr(axis._minor_tick_kw))
    remembered = axis.__dict__.get("_forcestab_ticks")
    if remembered is None or remembered[0] != key:
        remembered = axis._forcestab_ticks = (key, _update_ticks(axis))
    return remembered[1]


_ticklabel_bboxes = matplotlib.axis.Axis._get_ticklabel_bboxes


def _ticklabel_bboxes_once(axis, ticks, renderer):
    """``Axis._get_ticklabel_bboxes`` remembered on the axis for the ticks :func:`_ticks_once` gave
    and the renderer (the axis' draw, its label's placement and the sibling axes' each measure
    every tick label): the ticks are the same objects in the same places while that list stands."""
    remembered = axis.__dict__.get("_forcestab_ticklabel_bboxes")
    if remembered is None or remembered[0] is not ticks or remembered[1] is not renderer:
        remembered = axis._forcestab_ticklabel_bboxes = (ticks, renderer, _ticklabel_bboxes(axis, ticks, renderer))
    return remembered[2]


_text_layout = matplotlib.text.Text._get_layout


def _text_layout_once(text, renderer):
    """``Text._get_layout`` remembered on the text for the renderer and what the layout reads: it
    is relative to the text's position (a tick label, an axis label, a legend entry is measured and
    drawn several times a draw, each time finding its font, its height metrics and every line's
    size anew). Not for wrapped text (its lines depend on where the text is)."""
    if text.get_wrap():
        return _text_layout(text, renderer)
    key = (text.get_figure(root=True).dpi, text.get_text(), hash(text.get_fontproperties()), text.get_usetex(),
           text.get_parse_math(), text.get_linespacing(), text._get_multialignment(), text.get_rotation(),
           text.get_rotation_mode(), text.get_horizontalalignment(), text.get_verticalalignment())
    remembered = text.__dict__.get("_forcestab_layout")
    if remembered is None or remembered[0] is not renderer or remembered[1] != key:
        remembered = text._forcestab_layout = (renderer, key, _text_layout(text, renderer))
    return remembered[2]


_text_metrics = matplotlib.text._get_text_metrics_with_cache
_measured: dict[tuple, tuple[float, float, float]] = {}


def _text_metrics_once(renderer, text, fontprop, ismath, dpi):
    """``text._get_text_metrics_with_cache`` for every renderer of a kind and resolution: Matplotlib
    keeps the sizes per renderer, and every figure (each format) has its own, so a tick label (each
    FreeType layout of a string is about half a millisecond) was measured anew in every figure. A
    size depends on the string, font, math mode and the kind of renderer (Agg: its resolution and
    hinting; SVG: its text-to-path measure), not on the renderer."""
    drawing = renderer._renderer if isinstance(renderer, MixedModeRenderer) else renderer
    key = (type(drawing), getattr(drawing, "dpi", None), matplotlib.rcParams["text.hinting"],
           matplotlib.rcParams["text.hinting_factor"], text, hash(fontprop), ismath, dpi)
    if key not in _measured:
        _measured[key] = _text_metrics(renderer, text, fontprop, ismath, dpi)
    return _measured[key]


_draw_text = RendererAgg.draw_text
_laid_out: dict[tuple, list] = {}


def _draw_text_laid_out_once(renderer, gc, x, y, s, prop, angle, ismath=False, mtext=None):
    """``RendererAgg.draw_text`` with each string's FreeType layout (its glyphs and their offsets)
    found once for the resolution, hinting, font and text features: the same tick labels are drawn
    in many figures. The glyphs are rendered as Matplotlib 3.11 renders them."""
    if ismath:
        return renderer.draw_mathtext(gc, x, y, s, prop, angle)
    features = mtext.get_fontfeatures() if mtext is not None else None
    language = mtext.get_language() if mtext is not None else None
    flags = get_hinting_flag()
    key = (renderer.dpi, flags, s, hash(prop), None if features is None else tuple(features), language)
    if key not in _laid_out:
        _laid_out[key] = renderer._prepare_font(prop)._layout(s, flags=flags, features=features, language=language)
    size = prop.get_size_in_points()
    glyphs = ((item.ft_object, size, item.glyph_index, 0, 1, item.x, item.y) for item in _laid_out[key])
    renderer._draw_text_glyphs_and_boxes(gc, x, y, angle, glyphs, [])


@contextlib.contextmanager
def _rendering():
    """While a figure is drawn and saved: :data:`STYLE`, mathtext parsed by :func:`_parse_once`,
    markers shared (:class:`_SharedMarkerStyle`) and ticks updated once per state (:func:`_ticks_once`)."""
    original = MathTextParser._parse_cached
    MathTextParser._parse_cached = _parse_once
    matplotlib.lines.MarkerStyle = _SharedMarkerStyle
    matplotlib.axis.Axis._update_ticks = _ticks_once
    matplotlib.axis.Axis._get_ticklabel_bboxes = _ticklabel_bboxes_once
    matplotlib.text.Text._get_layout = _text_layout_once
    matplotlib.text._get_text_metrics_with_cache = _text_metrics_once
    RendererAgg.draw_text = _draw_text_laid_out_once
    try:
        with matplotlib.rc_context(STYLE):
            yield
    finally:
        MathTextParser._parse_cached = original
        matplotlib.lines.MarkerStyle = MarkerStyle
        matplotlib.axis.Axis._update_ticks = _update_ticks
        matplotlib.axis.Axis._get_ticklabel_bboxes = _ticklabel_bboxes
        matplotlib.text.Text._get_layout = _text_layout
        matplotlib.text._get_text_metrics_with_cache = _text_metrics
        RendererAgg.draw_text = _draw_text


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
