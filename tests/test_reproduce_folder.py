"""``reproduce -o DIR`` checks its folder before the derivation (issue 21: every folder
argument validated before any derivation starts; a missing output folder an error
unless a flag asks to create it; never the root, the home folder or the checkout).
It created any missing folder and wrote into / after minutes of deriving."""
from __future__ import annotations

from pathlib import Path

import pytest
from conftest import ROOT, run_cli


@pytest.fixture
def no_derivation(monkeypatch):
    from derive.pipeline import reproduce

    def files(paper):
        raise AssertionError("derived before checking the folder")
    monkeypatch.setattr(reproduce, "files", files)


@pytest.mark.parametrize("where, message", [
    ("missing/deeper", "does not exist: create it first, or pass --mkdir"),
    ("/", "refusing to reproduce into /: it is the root of the file system"),
    (str(Path.home()), "it is the home folder or above it"),
    (str(ROOT), "it holds the checkout"),
    ("a-file", "is not a folder"),
])
def test_a_bad_folder_is_refused_before_deriving(where, message, tmp_path, no_derivation):
    (tmp_path / "a-file").write_text("mine\n")
    done = run_cli("reproduce", "drill", "-o", where, cwd=tmp_path)
    lines = done.stderr.splitlines()
    assert done.returncode == 2 and len(lines) == 1 and message in lines[0], done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file"] and (tmp_path / "a-file").read_text() == "mine\n"


def test_with_mkdir_a_missing_folder_passes_the_checks(tmp_path, no_derivation):
    with pytest.raises(AssertionError, match="derived before checking the folder"):  # it went on to derive
        run_cli("reproduce", "drill", "-o", "made/here", "--mkdir", cwd=tmp_path)
