"""The generated Python modules run from bytecode compiled once per content into the
private cache (``runtime._code``): the same code as compiling the source, nothing written
beside generated/, and a changed source compiled anew."""
from __future__ import annotations

from derive import runtime


def test_cached_code_is_the_compiled_source(tmp_path, monkeypatch):
    monkeypatch.setenv("FORCESTAB_CACHE", str(tmp_path / "cache"))
    runtime.cache.root.cache_clear()
    try:
        source = tmp_path / "gen" / "m.py"
        source.parent.mkdir()
        source.write_text("X = 1 + 2\n", encoding="utf-8")
        first = runtime._code(source)
        again = runtime._code(source)
        expected = compile(source.read_bytes(), str(source), "exec")
        for code in (first, again):
            assert (code.co_code, code.co_consts, code.co_names, code.co_filename) == (
                expected.co_code, expected.co_consts, expected.co_names, expected.co_filename)
        assert sorted(p.name for p in source.parent.iterdir()) == ["m.py"]
        source.write_text("X = 4\n", encoding="utf-8")
        scope: dict = {}
        exec(runtime._code(source), scope)  # noqa: S102
        assert scope["X"] == 4
    finally:
        runtime.cache.root.cache_clear()
