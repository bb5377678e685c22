"""Files and compiled code stay the user's: the compiled-code cache is private and
verified (never a predictable path in the shared temporary folder, refused when another
user could write it, a library whose content no longer matches its recorded hash is
rebuilt, not loaded); outputs get the umask's mode and need an existing folder."""
import os
import tempfile

import pytest

from derive import cache


@pytest.fixture
def private(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setenv(cache.CACHE_ENV, str(folder))
    cache.root.cache_clear()
    yield folder
    cache.root.cache_clear()


def _build(content: bytes, calls: list):
    def build(path):
        calls.append(path)
        path.write_bytes(content)
    return build


def test_the_cache_is_a_private_folder_outside_the_shared_temporary_folder(monkeypatch, tmp_path):
    monkeypatch.delenv(cache.CACHE_ENV, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    cache.root.cache_clear()
    try:
        folder = cache.root()
    finally:
        cache.root.cache_clear()
    assert folder == tmp_path / "xdg" / "forcestab"
    assert not str(folder).startswith(tempfile.gettempdir() + os.sep + "forcestab-")
    assert folder.stat().st_mode & 0o777 == 0o700


def test_a_cached_library_is_built_once_and_loaded_while_its_hash_matches(private):
    calls = []
    first = cache.library("k1", "libm.so", _build(b"one", calls))
    again = cache.library("k1", "libm.so", _build(b"two", calls))
    assert first == again and first.read_bytes() == b"one" and len(calls) == 1
    assert first.parent.stat().st_mode & 0o777 == 0o700


def test_a_tampered_library_is_rebuilt(private):
    calls = []
    target = cache.library("k2", "libm.so", _build(b"good", calls))
    target.write_bytes(b"planted")
    assert cache.library("k2", "libm.so", _build(b"good", calls)).read_bytes() == b"good"
    assert len(calls) == 2


def test_a_folder_others_may_write_is_refused(private):
    private.mkdir(mode=0o700)
    private.chmod(0o777)
    with pytest.raises(cache.UnsafeCache, match="mode 777"):
        cache.root()


def test_a_planted_key_folder_is_refused(private):
    cache.root()
    planted = private / "k3"
    planted.mkdir()
    planted.chmod(0o777)
    with pytest.raises(cache.UnsafeCache, match="mode 777"):
        cache.library("k3", "libm.so", _build(b"x", []))


def test_a_symbolic_link_is_refused(private, tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir(mode=0o700)
    private.symlink_to(elsewhere)
    with pytest.raises(cache.UnsafeCache, match="symbolic link"):
        cache.root()


def test_a_missing_compiler_is_a_one_line_error():
    with pytest.raises(ValueError, match="cannot run the C compiler '/nonexistent/cc'"):
        cache.compile_shared(["/nonexistent/cc", "x.c"], "x.c")
    with pytest.raises(ValueError, match="compiling x.c with '/bin/false' failed"):
        cache.compile_shared(["/bin/false", "x.c"], "x.c")


def test_outputs_get_the_umask_mode_and_need_an_existing_folder(tmp_path):
    from derive import files
    old = os.umask(0o022)
    try:
        written = files.write_atomic(tmp_path / "x.csv", b"a\n")
    finally:
        os.umask(old)
    assert written.stat().st_mode & 0o777 == 0o644
    with pytest.raises(ValueError, match="does not exist"):
        files.write_atomic(tmp_path / "missing" / "x.csv", b"a\n")
    assert not (tmp_path / "missing").exists()
    assert files.write_atomic(tmp_path / "made" / "x.csv", b"a\n", create_folders=True).read_bytes() == b"a\n"


def test_chart_refuses_a_missing_folder_before_computing(tmp_path, capsys):
    from derive import cli
    code = cli.main(["chart", "drill", "alpha=1.0", "beta=0.1", "mu=1.0", "--x", "tau:0.1:2:3", "--y", "f:0.3:12:3",
                     "--csv", str(tmp_path / "nowhere" / "c.csv")])
    assert code == 2 and "does not exist" in capsys.readouterr().err
    assert not (tmp_path / "nowhere").exists()
