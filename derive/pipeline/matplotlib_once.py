"""What Matplotlib (pinned: 3.11.2, derive/pipeline/toolchain.txt) computes again and again while
:mod:`.figures` draws a figure on Agg and saves it as PNG and SVG, found once: each replacement
below stands for a private Matplotlib function or method of that version and returns what it
returns, remembered while what it reads is unchanged; :func:`patched` installs them for one
figure's rendering and restores Matplotlib's own after. The figures' bytes are the same."""
from __future__ import annotations

import contextlib

import matplotlib
import matplotlib.axis
import matplotlib.lines
import matplotlib.text
from matplotlib.backends.backend_agg import RendererAgg, get_hinting_flag
from matplotlib.backends.backend_mixed import MixedModeRenderer
from matplotlib.markers import MarkerStyle
from matplotlib.mathtext import MathTextParser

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


REPLACEMENTS = (
    (MathTextParser, "_parse_cached", _parse_once),
    (matplotlib.lines, "MarkerStyle", _SharedMarkerStyle),
    (matplotlib.axis.Axis, "_update_ticks", _ticks_once),
    (matplotlib.axis.Axis, "_get_ticklabel_bboxes", _ticklabel_bboxes_once),
    (matplotlib.text.Text, "_get_layout", _text_layout_once),
    (matplotlib.text, "_get_text_metrics_with_cache", _text_metrics_once),
    (RendererAgg, "draw_text", _draw_text_laid_out_once),
)
"""(owner, attribute, replacement) that :func:`patched` installs."""


@contextlib.contextmanager
def patched():
    """:data:`REPLACEMENTS` installed, Matplotlib's own restored after."""
    originals = [(owner, name, owner.__dict__[name]) for owner, name, _ in REPLACEMENTS]
    for owner, name, replacement in REPLACEMENTS:
        setattr(owner, name, replacement)
    try:
        yield
    finally:
        for owner, name, original in originals:
            setattr(owner, name, original)
