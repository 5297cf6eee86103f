"""Unit tests of cgref.ppm and its wire binding, worked from spec/ppm.md."""

from __future__ import annotations

import base64

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cgref import ppm
from cgref.errors import CgError
from cgref.wire import call


def detail(data: bytes) -> str:
    with pytest.raises(CgError) as e:
        ppm.decode_ppm(data)
    assert e.value.code == "malformed"
    return e.value.detail


# --- text_byte: comments removed, their CR/LF with them ----------------------------------

def test_text_byte():
    assert ppm.text_byte(b"ab", 0) == (ord("a"), 1)
    assert ppm.text_byte(b"#x\nb", 0) == (ord("b"), 4)
    assert ppm.text_byte(b"#x\r\nb", 0) == (ord("\n"), 4)          # the CR ends it, the LF stays
    assert ppm.text_byte(b"#1\n#2\nz", 0) == (ord("z"), 7)
    assert ppm.text_byte(b"#no end", 0) is None
    assert ppm.text_byte(b"", 0) is None
    assert ppm.text_byte(b"ab", 2) is None


def test_read_magic():
    assert ppm.read_magic(b"P6") == (b"P6", 2)
    assert ppm.read_magic(b"P2 ") == (b"P2", 2)
    for bad in (b"X", b"P1", b"P4", b"P7", b"p6", b"Pf", b" P6"):
        with pytest.raises(CgError) as e:
            ppm.read_magic(bad)
        assert e.value.detail == "bad_magic"
    for short in (b"", b"P"):
        with pytest.raises(CgError) as e:
            ppm.read_magic(short)
        assert e.value.detail == "truncated"


def test_read_number():
    assert ppm.read_number(b"255\n", 0) == (255, 4)
    assert ppm.read_number(b"0255 ", 0) == (255, 5)
    assert ppm.read_number(b"2#c\n55\t", 0) == (255, 7)
    assert ppm.read_number(b"9" * 50 + b" ", 0) == (ppm.CAP, 51)     # saturates
    for text, d in ((b"", "truncated"), (b"12", "truncated"), (b"12#c", "truncated"), (b"+1 ", "bad_header"),
                    (b"1x ", "bad_header"), (b"x", "bad_header"), (b"1_0 ", "bad_header"), (b"1.0 ", "bad_header")):
        with pytest.raises(CgError) as e:
            ppm.read_number(text, 0)
        assert e.value.detail == d, text


def test_skip_whitespace_stops_before_a_comment_that_hides_a_token():
    assert ppm.skip_whitespace(b" \t#c\n5", 0) == 2
    assert ppm.skip_whitespace(b" #c\n 5", 0) == 5
    assert ppm.skip_whitespace(b"   ", 0) == 3


# --- whole files -------------------------------------------------------------------------

def test_p6_and_p3_and_gray():
    assert ppm.decode_ppm(b"P6\n2 1\n255\n\xff\x00\x00\x00\x00\xff") == ppm.Image(2, 1, 3, 255, (255, 0, 0, 0, 0, 255))
    assert ppm.decode_ppm(b"P3 1 1 15\n15 0 7\n") == ppm.Image(1, 1, 3, 15, (15, 0, 7))
    assert ppm.decode_ppm(b"P5 2 1 1000\n\x03\xe8\x00\x01") == ppm.Image(2, 1, 1, 1000, (1000, 1))
    assert ppm.decode_ppm(b"P2 1 2 9\n9\n0\n") == ppm.Image(1, 2, 1, 9, (9, 0))


def test_choices():
    assert ppm.decode_ppm(b"P3\x0b1\x0c1\x0b255\x0c1 2 3\x0b").pixels == (1, 2, 3)          # VT, FF
    assert detail(b"P6 1 1 255#c\nABC") == "bad_header"                                  # comment after maxval
    assert ppm.decode_ppm(b"P6 1 1 255#c\n\nABC").pixels == (65, 66, 67)
    assert ppm.decode_ppm(b"P3 1 1 25#c\n5 1 2 3\n").maxval == 255                       # comment in a token
    assert detail(b"P6#c\n1 1 255\nABC") == "bad_header"                                 # after the magic
    assert detail(b"P6 +1 1 255\nABC") == "bad_header"                                   # sign
    assert ppm.decode_ppm(b"P6 01 001 0255\nABC").maxval == 255                          # leading zeros
    assert detail(b"P3 1 1 255\n1 2 3") == "truncated"                                   # no final newline
    assert ppm.decode_ppm(b"P6 1 1 255\nABCP6 1 1 255\nDEF").pixels == (65, 66, 67)     # concatenated
    assert ppm.decode_ppm(b"P6\r\n1 1\r\n255\r\nAB").pixels == (10, 65, 66)             # CRLF
    assert ppm.decode_ppm(b"P6 1 1 255 #c\nABC").pixels == (35, 99, 10)                 # '#' is raster
    assert ppm.decode_ppm(b"P3 1 1 255\n1#x\n2 3 4\n").pixels == (12, 3, 4)             # comment in raster
    assert detail(b"P6 0 1 255\n") == "bad_header"                                       # zero size
    assert detail(b"P6 1 1 60\n\x3c\x3d\x3c") == "sample_exceeds_maxval"


def test_limits_and_precedence():
    assert detail(b"P6 4097 4096 255\n") == "too_large"
    assert detail(b"P6 4096 4096 255\n") == "truncated"
    assert detail(b"P6 65536 65536 255\n") == "too_large"
    assert detail(b"P6 5000 5000 0\n") == "too_large"
    assert detail(b"P6 0 0 0") == "bad_header"
    assert detail(b"P6 1 1 0") == "truncated"
    assert detail(b"P6 1 1 0\n") == "maxval_out_of_range"
    assert detail(b"P6 1 1 65536\n") == "maxval_out_of_range"
    assert detail(b"P6 2 1 100\n\xff\xff\xff") == "truncated"       # length before samples
    assert detail(b"P3 2 1 255\n256 x\n") == "sample_exceeds_maxval"
    assert detail(b"P3 2 1 255\nx 256\n") == "bad_header"


# --- the wire: base64 --------------------------------------------------------------------

def test_wire_base64():
    img = call("ppm.decode", {"data": base64.b64encode(b"P5 1 1 255\n\x07").decode()})
    assert img == {"width": 1, "height": 1, "channels": 1, "maxval": 255, "pixels": [7]}
    for bad in ("QR==", "UDY", "QQ==QQ==", " QQ==", "QQ==\n", "-_8=", "\u00e9", 5, None, ["QQ=="]):
        with pytest.raises(CgError) as e:
            call("ppm.decode", {"data": bad})
        assert e.value.code == "invalid_argument", bad
    with pytest.raises(CgError) as e:
        call("ppm.decode", {})
    assert e.value.code == "invalid_argument"
    with pytest.raises(CgError) as e:
        call("ppm.decode", {"data": ""})
    assert (e.value.code, e.value.detail) == ("malformed", "truncated")


# --- properties --------------------------------------------------------------------------

@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=64))
def test_any_bytes_decode_or_fail_cleanly(data):
    for d in (data, b"P6 1 1 255\n" + data, b"P3 " + data, b"P5" + data[:1] + b"2 2 255\n" + data):
        try:
            img = ppm.decode_ppm(d)
        except CgError as e:
            assert e.code == "malformed" and e.detail in (
                "bad_magic", "bad_header", "maxval_out_of_range", "sample_exceeds_maxval", "truncated", "too_large")
        else:
            assert len(img.pixels) == img.width * img.height * img.channels
            assert all(0 <= s <= img.maxval for s in img.pixels)


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 6), st.integers(1, 6), st.integers(1, 65535), st.data())
def test_raw_round_trip(w, h, maxval, data):
    px = data.draw(st.lists(st.integers(0, maxval), min_size=w * h * 3, max_size=w * h * 3))
    size = 1 if maxval < 256 else 2
    raw = b"P6\n%d %d\n%d\n" % (w, h, maxval) + b"".join(s.to_bytes(size, "big") for s in px)
    assert ppm.decode_ppm(raw) == ppm.Image(w, h, 3, maxval, tuple(px))
    plain = b"P3\n%d %d\n%d\n" % (w, h, maxval) + b" ".join(b"%d" % s for s in px) + b"\n"
    assert ppm.decode_ppm(plain) == ppm.Image(w, h, 3, maxval, tuple(px))
