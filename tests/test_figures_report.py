"""Figures that explain themselves and a report one can navigate: every generated SVG
under 500 kB with a PNG beside it under 150 kB (no date or tool in it), adaptive sampling that resolves jumps and lobes, ``forcestab reproduce``
(SVG and PNG beside each, tables as CSV and Markdown), and REPORT.md as an index of one
report per model with its contents."""
from __future__ import annotations

import re

import numpy as np
import pytest
from conftest import ROOT, png_chunks

from derive.pipeline import outputs
from derive.studies.tables import adaptive

GENERATED = ROOT / "generated"


@pytest.mark.parametrize("path", sorted((GENERATED / "figures").glob("*.svg")), ids=lambda p: p.name)
def test_every_figure_is_small(path):
    assert path.stat().st_size < 500_000


@pytest.mark.parametrize("path", sorted((GENERATED / "figures").glob("*.svg")), ids=lambda p: p.name)
def test_every_figure_has_a_small_png_beside_it_without_date_or_tool(path):
    """The README's image: a PNG of 768 px per 6.4 in (120 dpi), under 150 kB, whose only
    text chunk is the generated-file marker (no Software, no tIME)."""
    data = path.with_suffix(".png").read_bytes()
    assert len(data) < 150_000
    kinds = [kind for kind, _ in png_chunks(data)]
    assert kinds[0] == b"IHDR" and kinds[-1] == b"IEND" and b"tIME" not in kinds
    assert [kind for kind in kinds if kind in (b"tEXt", b"zTXt", b"iTXt")] == [b"iTXt"]


def test_the_readme_shows_the_generated_pngs():
    shown = re.findall(r"!\[[^\]]*\]\((generated/figures/[^)]+)\)", (ROOT / "README.md").read_text(encoding="utf-8"))
    assert shown and all(path.endswith(".png") and (ROOT / path).is_file() for path in shown), shown


def test_figures_are_pairs_of_svg_and_png():
    folder = GENERATED / "figures"
    assert sorted(p.stem for p in folder.glob("*.svg")) == sorted(p.stem for p in folder.glob("*.png"))
    assert {p.suffix for p in folder.iterdir()} == {".svg", ".png"}


def test_adaptive_sampling_resolves_a_jump_and_keeps_smooth_parts_coarse():
    def f(x):
        return np.where(x < 0.3, 1.0 + x, 50.0 * (1.0 + x))

    x, y = adaptive(f, np.geomspace(0.01, 1.0, 20), max_points=200)
    assert np.all(np.diff(x) > 0) and x.size <= 200
    below, above = x[x < 0.3].max(), x[x >= 0.3].min()
    assert above / below - 1 < 1e-3  # the jump is bracketed tightly
    assert np.sum(x < 0.1) < 25       # the smooth start is not refined


def test_adaptive_sampling_refines_where_the_curve_is_infinite_on_one_side():
    x, y = adaptive(lambda v: np.where(v < 0.5, v, np.inf), np.linspace(0.1, 1.0, 4), log=False, max_points=60)
    edge = x[np.isfinite(y)].max()
    assert 0.5 - edge < 1e-2 < 0.5


def test_markdown_text_escapes_emphasis_outside_code():
    assert outputs.markdown_text("f* and kF* of `f*`") == "f\\* and kF\\* of `f*`"
    assert outputs.markdown_text("F_e^max") == "F\\_e^max"


def test_the_report_is_an_index_of_one_report_per_model():
    index = (GENERATED / "REPORT.md").read_text(encoding="utf-8")
    linked = re.findall(r"\]\(report/(\w+)\.md\)", index)
    assert linked and sorted(linked) == sorted(p.stem for p in (GENERATED / "report").glob("*.md"))
    for name in linked:
        text = (GENERATED / "report" / f"{name}.md").read_text(encoding="utf-8")
        assert "Contents: [Parameters](#parameters)" in text and "[all models](../REPORT.md)" in text
        for figure in re.findall(r"!\[[^\]]*\]\(\.\./(figures/[^)]+)\)", text):
            assert (GENERATED / figure).is_file(), figure
        assert len(text.splitlines()) < 800


@pytest.mark.build
def test_reproduce_writes_svg_png_and_tables(tmp_path, capsys):
    from derive import cli
    assert cli.main(["reproduce", "two_dof_sampled", "-o", str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "two_dof_sampled_chart.svg" in names and "two_dof_sampled_chart.png" in names
    for name in ("two_dof_sampled_chart.svg", "two_dof_sampled_chart.png"):
        assert (tmp_path / name).read_bytes() == (GENERATED / "figures" / name).read_bytes(), name
    assert capsys.readouterr().out.count("wrote ") == len(names)
    assert cli.main(["reproduce", "two_dof_samplde", "-o", str(tmp_path)]) == 2
    assert "did you mean two_dof_sampled" in capsys.readouterr().err


def _draw_two_panels(fig, data):
    axes = fig.subplots(1, 2)
    for ax in axes:
        ax.loglog(data["x"], data["x"] ** 2, label=r"$x^2$")
        ax.set_xlabel(r"delay $\tau$ [s]")
    axes[0].legend()
    fig.tight_layout()


def test_one_draw_gives_the_bytes_of_both_formats():
    """figures.images (what generate writes) equals figures.svg and figures.png drawn apart, tight layout included."""
    from derive.pipeline import figures
    from derive.studies.tables import Figure
    figure = Figure("toy", "toy", "toy", _draw_two_panels, {"x": np.geomspace(1e-3, 10, 30)}, size=(5.0, 2.5))
    assert figures.images(figure, "header") == (figures.svg(figure, "header"), figures.png(figure, "header"))
