"""Shared fixtures and helpers of the suite.

The suite runs in tiers (markers registered in pyproject.toml): the default run (unit and
backend tests), ``-m build`` (the build checks: the derivation and render of every model,
fresh-process generate/check, the wheel install, notebooks, differential runs) and
``-m slow`` (the large sweeps). .ci/run runs all three.

* :func:`run_cli` runs the command line in this process (``derive.cli.main``), so that a
  CLI test does not pay for a fresh interpreter importing numpy and SciPy; the few tests of
  the process itself (signals, the console script, fresh-interpreter imports, hash seeds)
  keep their subprocess.
* :class:`CompiledC` (fixture ``compiled_c``) compiles each C source once per session per
  compiler and flags (the scalar type is a flag), for tests/test_c_embedded.py and the
  firmware tests.
"""
import contextlib
import hashlib
import io
import json
import os
import subprocess
import sys
import warnings
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parent.parent

settings.register_profile("forcestab", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("forcestab")
"""No test depends on wall-clock time: no deadline, no too-slow health check (a loaded machine
must not fail a property test)."""


TIERS = ("build", "slow")
"""The markers of the tiers outside the default run."""


@pytest.hookimpl(wrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """A test of the default run (its fixtures included) does not derive a built-in model
    (SymPy, half a minute to a minute and a half each): one that needs a derivation belongs
    to the ``build`` tier."""
    if any(item.get_closest_marker(tier) for tier in TIERS):
        return (yield)
    from derive import models, studies

    def refused(name: str):
        pytest.fail(f"{item.nodeid} derives the model {name} (SymPy): mark it @pytest.mark.build")
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(models, "derivation", refused)
        patch.setattr(studies, "derivation", refused)
        return (yield)


@pytest.fixture(scope="session")
def manifest():
    return json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="session")
def rendered():
    """generated/ as derived now (derived once per session, by the build layer's cache).
    Every model's SymPy derivation: use it in ``build`` tests only."""
    from derive.pipeline import generate
    return generate.render(cached=False)  # a derivation, not the derivation cache (docs/performance.md)


# ---------------------------------------------------------------- the command line in this process

def run_cli(*args, env: dict | None = None, cwd: Path | str | None = None) -> subprocess.CompletedProcess:
    """``forcestab ARGS`` run in this process by ``derive.cli.main``: the exit code (an
    argparse exit included), stdout and stderr as a :class:`subprocess.CompletedProcess`.
    ``env`` sets environment variables for the call (None removes one), ``cwd`` its
    working directory; the warning filters are those of a fresh interpreter, and the run
    time's model folders (``--models``, ``$FORCESTAB_MODELS``) are put back afterwards."""
    from derive import cli, runtime
    argv = [str(a) for a in args]
    out, err = io.StringIO(), io.StringIO()
    extra = list(runtime._EXTRA)
    with contextlib.ExitStack() as stack:
        if cwd is not None:
            stack.enter_context(contextlib.chdir(cwd))
        if env:
            stack.enter_context(_environment(env))
            runtime.clear()
        stack.enter_context(contextlib.redirect_stdout(out))
        stack.enter_context(contextlib.redirect_stderr(err))
        stack.enter_context(warnings.catch_warnings())
        warnings.resetwarnings()
        for category in FRESH_INTERPRETER_IGNORES:
            warnings.simplefilter("ignore", category)
        try:
            code = cli.main(argv)
        except SystemExit as stop:  # argparse: --help, a usage error
            code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
            if isinstance(stop.code, str):
                print(stop.code, file=sys.stderr)
        finally:
            if env or runtime._EXTRA != extra:
                runtime._EXTRA[:] = extra
                runtime.clear()
    return subprocess.CompletedProcess(["forcestab", *argv], code, out.getvalue(), err.getvalue())


FRESH_INTERPRETER_IGNORES = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)
"""The warnings a fresh interpreter ignores (outside ``__main__``)."""


@contextlib.contextmanager
def _environment(changes: dict):
    """``os.environ`` with ``changes`` (None removes a variable), restored afterwards."""
    saved = {key: os.environ.get(key) for key in changes}
    try:
        for key, value in changes.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = str(value)
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


# ---------------------------------------------------------------- compiled C, once per session

@dataclass(frozen=True)
class Built:
    """One compiler run: its output file, exit code and diagnostics."""
    path: Path
    returncode: int
    stderr: str
    command: tuple[str, ...]


class CompiledC:
    """Each C build (compiler, flags, sources and their content, libraries) run once per
    session into a folder of its own; ``-c`` builds an object, ``-shared`` a library, anything else a
    program. Objects, libraries and programs are reused by every test that asks for the
    same build."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self._built: dict[tuple, Built] = {}

    def __call__(self, cc: str, flags: list, sources: list, libs: list = ()) -> Built:
        flags, sources, libs = [str(f) for f in flags], [str(s) for s in sources], [str(x) for x in libs]
        contents = tuple(hashlib.sha256(Path(s).read_bytes()).hexdigest() for s in sources)
        key = (cc, tuple(flags), tuple(sources), contents, tuple(libs))
        if key not in self._built:
            suffix = ".o" if "-c" in flags else ".so" if "-shared" in flags else ""
            name = Path(sources[0]).stem if len(sources) == 1 else "program"
            digest = hashlib.sha256(repr(key).encode()).hexdigest()[:12]
            path = self.folder / digest / f"{'lib' if suffix == '.so' else ''}{name}{suffix}"
            path.parent.mkdir(parents=True, exist_ok=True)
            command = (str(cc), *flags, *sources, "-o", str(path), *libs)
            done = subprocess.run(command, capture_output=True, text=True)
            self._built[key] = Built(path, done.returncode, done.stderr, command)
        return self._built[key]

    def object(self, cc: str, flags: list, source) -> Path:
        """The object of one source under ``flags`` (``-c`` added); fails the test on an error
        or a warning."""
        built = self(cc, [*flags, "-c"], [source])
        assert built.returncode == 0 and not built.stderr.strip(), f"{' '.join(built.command)}\n{built.stderr}"
        return built.path

    def library(self, cc: str, flags: list, source, libs: list = ("-lm",)) -> Path:
        """The shared library of one source: its object under ``flags`` (shared with every other
        build under them: each source compiled once per configuration) linked with ``libs``."""
        built = self(cc, ["-shared"], [self.object(cc, flags, source)], libs)
        assert built.returncode == 0, f"{' '.join(built.command)}\n{built.stderr}"
        return built.path


@pytest.fixture(scope="session")
def compiled_c(tmp_path_factory) -> CompiledC:
    return CompiledC(tmp_path_factory.mktemp("compiled"))


def png_chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    """The (type, data) chunks of a PNG file, read with the format's own framing
    (length, type, data, CRC) rather than an image library."""
    import struct
    import zlib
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    chunks, at = [], 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        assert struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0] == zlib.crc32(kind + body), kind
        chunks.append((kind, body))
        at += 12 + length
    return chunks


def png_text(data: bytes) -> dict[str, str]:
    """The text chunks of a PNG: keyword -> text (tEXt Latin-1, iTXt UTF-8 uncompressed)."""
    found = {}
    for kind, body in png_chunks(data):
        if kind == b"tEXt":
            key, text = body.split(b"\0", 1)
            found[key.decode("latin-1")] = text.decode("latin-1")
        elif kind == b"iTXt":
            key, rest = body.split(b"\0", 1)
            assert rest[0] == 0, "compressed iTXt"
            _language, _translated, text = rest[2:].split(b"\0", 2)
            found[key.decode("latin-1")] = text.decode("utf-8")
    return found
