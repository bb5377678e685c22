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
    from derive.pipeline import generate
    return generate.render()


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
