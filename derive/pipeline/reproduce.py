"""``forcestab reproduce PAPER -o DIR``: a built-in model's figures (SVG and PNG) and
tables (CSV and Markdown) from its study, written into a folder without Jupyter.
Every file is written atomically (a staging folder renamed into place), so an
interrupted run leaves nothing half-written. Knows no model."""
from __future__ import annotations

import csv
import io
import shutil
import tempfile
from pathlib import Path

from .. import models, studies
from .generate import _protected, encoded
from .outputs import _cell, figure_files


def _table_csv(table) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(table.columns)
    writer.writerows(table.rows)
    return buffer.getvalue()


def _table_md(table) -> str:
    lines = [f"# {table.title}", "", "| " + " | ".join(table.columns) + " |",
             "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(_cell(v) for v in row) + " |" for row in table.rows]
    return "\n".join(lines + (["", table.note] if table.note else [])) + "\n"


def files(paper: str) -> dict[str, bytes]:
    """Relative path -> content of everything ``reproduce`` writes for the model ``paper``."""
    models.load(paper)
    study = studies.study(paper)
    out = {}
    for figure in study.figures:
        out.update({Path(rel).name: encoded(content) for rel, content in figure_files(paper, figure).items()})
    for table in study.tables:
        out[f"{paper}_{table.key}.csv"] = _table_csv(table).encode()
        out[f"{paper}_{table.key}.md"] = _table_md(table).encode()
    return out


def check_target(paper: str, folder, create: bool = False) -> Path:
    """The output folder of ``reproduce``, checked before anything is derived (ValueError,
    one line): a built-in model, not a protected place (the file system root, the home
    folder or above it, the checkout), not a file, and existing unless ``create``."""
    models.load(paper)  # an unknown name: ValueError with the nearest names
    target = Path(folder).expanduser().resolve()
    why = _protected(target)
    if why:
        raise ValueError(f"refusing to reproduce into {target}: {why}")
    if target.exists() and not target.is_dir():
        raise ValueError(f"-o {folder} is not a folder")
    if not target.exists() and not create:
        raise ValueError(f"the folder {folder} does not exist: create it first, or pass --mkdir")
    return target


def reproduce(paper: str, folder, create: bool = False) -> list[Path]:
    """Write the figures and tables of ``paper`` into ``folder`` (checked by
    :func:`check_target`, created only with ``create``; files of the same names
    replaced); the written paths."""
    target = check_target(paper, folder, create)
    content = files(paper)
    target.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{paper}-", dir=target))
    try:
        for rel, data in content.items():
            (staging / rel).write_bytes(data)
        written = []
        for rel in content:
            (staging / rel).replace(target / rel)
            written.append(target / rel)
        return written
    finally:
        shutil.rmtree(staging, ignore_errors=True)
