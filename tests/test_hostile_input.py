"""Hostile and careless calls get a clear one-line answer and lose nothing (the cases
a new user tried; each failed on an earlier version)."""
import pytest

from derive import cli


def _run(capsys, *args):
    code = cli.main(list(args))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_a_stale_or_relative_models_entry_is_skipped_with_a_warning(capsys, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("FORCESTAB_MODELS", "build/force_1dof" + ":" + str(tmp_path / "gone"))
    from derive import runtime
    runtime.clear()  # the manifest is read once per process: an earlier test may have read it
    try:
        code, out, err = _run(capsys, "eval", "drill", "fstar", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1")
    finally:
        monkeypatch.delenv("FORCESTAB_MODELS")
        runtime.clear()
    assert code == 0 and out.startswith("fstar = 2.7738154940938")
    assert "relative entry" in err and "gone" in err and "Traceback" not in err


def test_version(capsys):
    from derive import __version__
    with pytest.raises(SystemExit) as done:
        cli.main(["--version"])
    assert done.value.code == 0
    assert capsys.readouterr().out.strip() == f"forcestab {__version__}"


def test_a_missing_compiler_is_one_line_with_exit_2(capsys, monkeypatch, tmp_path):
    monkeypatch.setenv("CC", "/nonexistent/cc")
    monkeypatch.setenv("FORCESTAB_CACHE", str(tmp_path / "cache"))
    from derive import cache, runtime
    cache.root.cache_clear()
    runtime.clear()
    try:
        code, _, err = _run(capsys, "eval", "drill", "fstar", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1",
                            "--backend", "c")
    finally:
        cache.root.cache_clear()
        runtime.clear()
    assert code == 2 and "cannot run the C compiler '/nonexistent/cc'" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("args", [["intervals", "drill", "f", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1",
                                   "--range", "0:3", "--samples", "100000000"],
                                  ["robustness", "drill", "alpha=0.5", "beta=0", "mu=0.3", "f=2", "tau=0.2",
                                   "--tolerance", "mu=10%", "--samples", "0"]])
def test_unbounded_work_is_refused_in_one_line(args, capsys):
    with pytest.raises(SystemExit) as done:
        cli.main(args)
    assert done.value.code == 2
    err = capsys.readouterr().err
    assert "--samples" in err and "is not from" in err and len(err.strip().splitlines()) == 1


def test_margin_accepts_only_a_declared_delay(capsys):
    code, _, err = _run(capsys, "margin", "drill", "f", "tau=0.1", "alpha=0.5", "beta=0", "mu=0.3")
    assert code == 2 and "f is not a delay of drill (its delays: tau)" in err
