"""The PPM oracle (cgspec.oracle.ppm) against the spec's own examples, real encoders and
properties that hold for any conforming decoder."""

from __future__ import annotations

import base64
import io
import random

import pytest

from cgspec.oracle import ppm as oracle

WS = b" \t\n\x0b\x0c\r"


def answer(data: bytes) -> tuple:
    return oracle.spec_answer("ppm.decode", {"data": base64.b64encode(data).decode()})


def detail(data: bytes) -> str | None:
    a = answer(data)
    return a[2] if a[0] == "error" else None


# --- the examples spec/ppm.md gives in its text ------------------------------------------

@pytest.mark.parametrize("data, want", [
    (b"", "truncated"), (b"P", "truncated"), (b"X", "bad_magic"), (b"P1", "bad_magic"), (b"P4", "bad_magic"),
    (b"P7", "bad_magic"), (b"p6", "bad_magic"),
    (b"P61 1 255\n", "bad_header"), (b"P6#c\n1 1 255\n", "bad_header"),
    (b"P6 0 0 0", "bad_header"), (b"P6 5000 5000 0\n", "too_large"), (b"P6 1 1 0", "truncated"),
    (b"P6 1 1 70000", "truncated"), (b"P6 1 1 70000\n", "maxval_out_of_range"), (b"P6 1 1 70000x", "bad_header"),
    (b"P6 +2 1 255\n", "bad_header"), (b"P6 -1 1 255\n", "bad_header"), (b"P6 2x 1 255\n", "bad_header"),
    (b"P6 1.0 1 255\n", "bad_header"), (b"P6 0x10 1 255\n", "bad_header"),
    (b"P3\n1 1\n255\n1 2 3", "truncated"),
])
def test_spec_examples(data, want):
    assert detail(data) == want


def test_spec_result_example():
    a = answer(b"P6\n2 1\n255\n\xff\x00\x00\x00\x00\xff")
    assert a == ("result", {"width": 2, "height": 1, "channels": 3, "maxval": 255,
                            "pixels": [255, 0, 0, 0, 0, 255]})


def test_comment_joins_digits_and_is_not_whitespace():
    assert answer(b"P5\n2#x\n55 1\n255\n" + bytes(255))[1]["width"] == 255
    assert answer(b"P3 1 1 255\n1#x\n2 3 4\n")[1]["pixels"] == [12, 3, 4]
    assert detail(b"P6 1 1 255#c\nABC") == "bad_header"
    assert answer(b"P6 1 1 255#c\n\nABC")[1]["pixels"] == [65, 66, 67]
    assert answer(b"P6 1 1 255 #c\nABC")[1]["pixels"] == [35, 99, 10]


def test_only_six_whitespace_bytes():
    for b in range(256):
        a = answer(b"P5" + bytes([b]) + b"1 1 255\n\x07")
        if b in WS:
            assert a[0] == "result", b
        else:                                 # for '#': the comment '#1 1 255\n' is removed, then 0x07
            assert a[2] == "bad_header", b


def test_single_delimiter_byte():
    for b in WS:
        a = answer(b"P5 1 1 255" + bytes([b]) + b"\x07")
        assert a[1]["pixels"] == [7]
    assert answer(b"P5 1 1 255\r\n\x07")[1]["pixels"] == [10]


def test_saturation_needs_no_big_int():
    assert detail(b"P6 " + b"9" * 100000 + b" 1 255\n") == "too_large"
    assert detail(b"P6 1 1 " + b"9" * 100000 + b"\n") == "maxval_out_of_range"
    assert answer(b"P6 " + b"0" * 100000 + b"1 1 255\nABC")[0] == "result"


def test_limit_boundary():
    assert detail(b"P5 4096 4096 255\n") == "truncated"
    assert detail(b"P5 4097 4096 255\n") == "too_large"
    assert detail(b"P5 16777216 1 255\n") == "truncated"
    assert detail(b"P5 1 16777217 255\n") == "too_large"


# --- base64 ------------------------------------------------------------------------------

@pytest.mark.parametrize("s, ok", [("", True), ("QQ==", True), ("QR==", False), ("QUI=", True), ("QUJ=", False),
                                   ("QUJD", True), ("QUJ", False), ("QQ=", False), ("QQ", False), ("Q===", False),
                                   ("QQ==QQ==", False), (" QQ==", False), ("QQ==\n", False), ("-_8=", False),
                                   ("QUJD\u00e9", False)])
def test_base64(s, ok):
    a = oracle.spec_answer("ppm.decode", {"data": s})
    assert (a[0:2] != ("error", "invalid_argument")) == ok


def test_base64_canonical_is_reencoding():
    """Cross-check of the regex+bits test against Python's own re-encoding, over many strings."""
    r = random.Random(5)
    alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/="
    for _ in range(20000):
        s = "".join(r.choice(alphabet) for _ in range(r.choice([0, 2, 3, 4, 4, 8, 8, 12])))
        try:
            ref = base64.b64encode(base64.b64decode(s, validate=True)).decode() == s
        except ValueError:
            ref = False
        try:
            oracle.strict_b64decode(s)
            mine = True
        except oracle.InvalidArgument:
            mine = False
        assert mine == ref, s


@pytest.mark.parametrize("args", [{}, {"data": 1}, {"data": None}, {"data": ["QQ=="]}, None, []])
def test_bad_arguments(args):
    assert oracle.spec_call("ppm.decode", args) == ("error", "invalid_argument")


# --- real encoders -----------------------------------------------------------------------

def test_pillow_round_trip():
    from PIL import Image
    r = random.Random(11)
    for _ in range(200):
        w, h = r.randint(1, 9), r.randint(1, 9)
        mode = r.choice(["RGB", "L", "I;16"])
        if mode == "I;16":
            px = [r.randint(0, 65535) for _ in range(w * h)]
            raw = b"".join(p.to_bytes(2, "little") for p in px)
        else:
            px = [r.randint(0, 255) for _ in range(w * h * (3 if mode == "RGB" else 1))]
            raw = bytes(px)
        out = io.BytesIO()
        Image.frombytes(mode, (w, h), raw).save(out, format="PPM")
        got = oracle.decode(out.getvalue())
        assert got["pixels"] == px and (got["width"], got["height"]) == (w, h)
        assert got["channels"] == (3 if mode == "RGB" else 1)


# --- properties --------------------------------------------------------------------------

def _valid(r: random.Random) -> bytes:
    from cgspec.vectors.ppm import small_valid
    return small_valid(r)


def test_prefixes_are_truncated_or_the_same_image():
    r = random.Random(3)
    for _ in range(300):
        data = _valid(r)
        full = answer(data)
        assert full[0] == "result"
        for k in range(len(data)):
            a = answer(data[:k])
            assert a == full or a == ("error", "malformed", "truncated"), (data, k, a)


def test_mutations_never_escape():
    r = random.Random(4)
    for _ in range(3000):
        data = bytearray(_valid(r))
        for _ in range(r.randint(1, 3)):
            data[r.randrange(len(data))] = r.randrange(256)
        a = answer(bytes(data))
        assert a[0] in ("result", "error")
        if a[0] == "result":
            img = a[1]
            assert len(img["pixels"]) == img["width"] * img["height"] * img["channels"]
            assert all(0 <= s <= img["maxval"] for s in img["pixels"])
            assert 1 <= img["maxval"] <= 65535
        else:
            assert a[1] == "malformed" and a[2] in ("bad_magic", "bad_header", "maxval_out_of_range",
                                                    "sample_exceeds_maxval", "truncated", "too_large")


def test_trailing_bytes_never_matter():
    r = random.Random(6)
    for _ in range(300):
        data = _valid(r)
        full = answer(data)
        tail = bytes(r.randrange(256) for _ in range(r.randint(1, 8)))
        assert answer(data + tail) == full
