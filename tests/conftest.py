import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def manifest():
    return json.loads((ROOT / "generated" / "manifest.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="session")
def rendered():
    """generated/ as derived now (derived once per session, by the build layer's cache)."""
    from derive.build import generate
    return generate.render()
