"""The derivation cache of ``generate``/``check`` (issue 23): keyed by everything the
rendering reads (the package source, the templates, a model file and the files beside
it, the toolchain), stored privately and verified, giving back the very bytes of the
derivation; off with FORCESTAB_DERIVATION_CACHE=0 or ``cached=False``."""
from __future__ import annotations

import hashlib

import pytest

from derive import cache
from derive.pipeline import derivation_cache, generate

FILES = {"a.txt": "text — ü\n", "figures/x.png": bytes(range(256)), "b/c.json": "{}\n"}


@pytest.fixture
def private(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setenv(cache.CACHE_ENV, str(folder))
    monkeypatch.delenv(derivation_cache.ENV, raising=False)
    cache.root.cache_clear()
    yield folder
    cache.root.cache_clear()


@pytest.fixture
def templates(tmp_path):
    folder = tmp_path / "templates"
    (folder / "c").mkdir(parents=True)
    (folder / "c" / "source.c.j2").write_text("/* {{ x }} */\n")
    return folder


def test_entries_round_trip_byte_for_byte_in_a_private_folder(private):
    derivation_cache.store("k" * 64, FILES)
    assert derivation_cache.load("k" * 64) == FILES
    folder = private / derivation_cache.FOLDER
    assert folder.stat().st_mode & 0o777 == 0o700
    assert {p.stat().st_mode & 0o777 for p in folder.iterdir()} == {0o600}
    assert derivation_cache.load("0" * 64) is None


def test_an_entry_whose_content_changed_is_not_read(private):
    derivation_cache.store("k" * 64, FILES)
    entry = private / derivation_cache.FOLDER / f"{'k' * 64}.json"
    entry.write_bytes(entry.read_bytes().replace(b"text", b"tExt"))
    assert derivation_cache.load("k" * 64) is None


def test_the_key_follows_templates_model_file_its_neighbours_and_toolchain(templates, tmp_path, monkeypatch):
    model = tmp_path / "own" / "plant.py"
    model.parent.mkdir()
    model.write_text("MODEL = 1\n")
    first = derivation_cache.key(templates, model)
    assert derivation_cache.key(templates, model) == first
    assert derivation_cache.key(templates) != first
    model.write_text("MODEL = 2\n")
    second = derivation_cache.key(templates, model)
    assert second != first
    (model.parent / "helper.py").write_text("X = 1\n")
    third = derivation_cache.key(templates, model)
    assert third != second
    (templates / "c" / "source.c.j2").write_text("/* {{ y }} */\n")
    assert derivation_cache.key(templates, model) != third
    before = derivation_cache.key(templates, model)
    monkeypatch.setattr(derivation_cache.toolchain, "installed", lambda: {"sympy": "0.0"})
    assert derivation_cache.key(templates, model) != before


def test_render_derives_once_then_answers_from_the_cache(private, templates, monkeypatch):
    calls = []

    def rendered(folder, model):
        calls.append((folder, model))
        return tuple(FILES.items())

    monkeypatch.setattr(generate, "_rendered", rendered)
    assert generate.render(templates) == FILES
    assert generate.render(templates) == FILES
    assert len(calls) == 1
    assert generate.render(templates, cached=False) == FILES
    monkeypatch.setenv(derivation_cache.ENV, "0")
    assert generate.render(templates) == FILES
    assert len(calls) == 3


def test_old_entries_are_pruned(private, monkeypatch):
    monkeypatch.setattr(derivation_cache, "KEEP", 2)
    for i in range(4):
        derivation_cache.store(hashlib.sha256(bytes([i])).hexdigest(), {"a": str(i)})
    assert len(list((private / derivation_cache.FOLDER).glob("*.json"))) == 2
