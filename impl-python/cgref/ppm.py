"""spec/ppm.md: decoding netpbm P6, P3 (colour) and P5, P2 (gray) files.

Pure library: bytes in, an `Image` out, or a `CgError("malformed", ..., detail)`. One
function per section of the spec, named as there, reading the bytes left to right exactly
as the pseudo-code does, so the first failing check decides the detail
(spec/ppm.md#precedence). Nothing is allocated for the pixels before the size check and,
for a raw raster, before its length check.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from .errors import CgError, invalid
from .texture import check_image

WS = frozenset(b" \t\n\x0b\x0c\r")            # spec/ppm.md#whitespace: exactly these six bytes
CR, LF, HASH = 0x0D, 0x0A, 0x23
ZERO, NINE = 0x30, 0x39
LIMIT = 1 << 24                                 # width * height <= 2^24 pixels
CAP = LIMIT + 1                                 # numbers saturate here
MAX_MAXVAL = 65535

CHANNELS = {b"P6": 3, b"P3": 3, b"P5": 1, b"P2": 1}
RAW = (b"P6", b"P5")


@dataclass(frozen=True)
class Image:
    """The image object of spec/numerics.md: pixels flat, row-major, row 0 at the top."""

    width: int
    height: int
    channels: int
    maxval: int
    pixels: tuple[int, ...]


def malformed(detail: str, message: str) -> CgError:
    return CgError("malformed", message, detail)


# spec/ppm.md#comments -----------------------------------------------------------------

def text_byte(data: bytes, pos: int) -> Optional[tuple[int, int]]:
    """(byte, next position) of the byte at or after pos once comments are removed; None at END."""
    n = len(data)
    while pos < n and data[pos] == HASH:
        pos += 1
        while pos < n and data[pos] != CR and data[pos] != LF:
            pos += 1
        if pos == n:
            return None                          # a comment running to the end of the data
        pos += 1                                 # its CR or LF belongs to the comment
    if pos == n:
        return None
    return data[pos], pos + 1


# spec/ppm.md#magic --------------------------------------------------------------------

def read_magic(data: bytes) -> tuple[bytes, int]:
    if len(data) < 1:
        raise malformed("truncated", "the data is empty")
    if data[0] != ord("P"):
        raise malformed("bad_magic", "the first byte is not 'P'")
    if len(data) < 2:
        raise malformed("truncated", "the data ends inside the magic number")
    magic = data[:2]
    if magic not in CHANNELS:
        raise malformed("bad_magic", f"unsupported magic number {magic!r} (P2, P3, P5, P6 are read)")
    return magic, 2


# spec/ppm.md#numbers ------------------------------------------------------------------

def skip_whitespace(data: bytes, pos: int) -> int:
    while True:
        r = text_byte(data, pos)
        if r is None or r[0] not in WS:
            return pos
        pos = r[1]


def read_number(data: bytes, pos: int) -> tuple[int, int]:
    """An ASCII decimal number and the one whitespace byte after it: (value, position after that byte)."""
    r = text_byte(data, pos)
    if r is None:
        raise malformed("truncated", "the data ends where a number is needed")
    if not ZERO <= r[0] <= NINE:
        raise malformed("bad_header", f"byte {r[0]:#04x} at offset {r[1] - 1} where a decimal number is needed")
    v = 0
    while r is not None and ZERO <= r[0] <= NINE:
        v = v * 10 + (r[0] - ZERO)
        if v > LIMIT:
            v = CAP
        pos = r[1]
        r = text_byte(data, pos)
    if r is None:
        raise malformed("truncated", "the data ends right after a number")
    if r[0] not in WS:
        raise malformed("bad_header", f"a number is followed by byte {r[0]:#04x} at offset {r[1] - 1}, not whitespace")
    return v, r[1]


# spec/ppm.md#header -------------------------------------------------------------------

def read_header(data: bytes, pos: int) -> tuple[int, int, int, int]:
    r = text_byte(data, pos)
    if r is None:
        raise malformed("truncated", "the data ends after the magic number")
    if r[0] not in WS:
        raise malformed("bad_header", "no whitespace after the magic number")
    width, pos = read_number(data, skip_whitespace(data, pos))
    if width == 0:
        raise malformed("bad_header", "the width is zero")
    if width > LIMIT:
        raise malformed("too_large", "the width exceeds 2^24")
    height, pos = read_number(data, skip_whitespace(data, pos))
    if height == 0:
        raise malformed("bad_header", "the height is zero")
    if height > LIMIT:
        raise malformed("too_large", "the height exceeds 2^24")
    if width * height > LIMIT:
        raise malformed("too_large", f"{width} x {height} exceeds 2^24 pixels")
    maxval, pos = read_number(data, skip_whitespace(data, pos))
    if maxval < 1 or maxval > MAX_MAXVAL:
        raise malformed("maxval_out_of_range", "maxval must be 1 ... 65535")
    return width, height, maxval, pos


# spec/ppm.md#raw-raster ---------------------------------------------------------------

def read_raw_raster(data: bytes, pos: int, n: int, maxval: int) -> tuple[int, ...]:
    size = 1 if maxval < 256 else 2
    if len(data) - pos < n * size:
        raise malformed("truncated", f"the raster needs {n * size} bytes, the data has {max(len(data) - pos, 0)}")
    raster = data[pos:pos + n * size]
    if size == 1:
        pixels = tuple(raster)
    else:
        pixels = tuple(int.from_bytes(raster[i:i + 2], "big") for i in range(0, n * 2, 2))
    for i, s in enumerate(pixels):
        if s > maxval:
            raise malformed("sample_exceeds_maxval", f"sample {i} is {s}, above maxval {maxval}")
    return pixels


# spec/ppm.md#plain-raster -------------------------------------------------------------

def read_plain_raster(data: bytes, pos: int, n: int, maxval: int) -> tuple[int, ...]:
    pixels: list[int] = []
    for i in range(n):
        s, pos = read_number(data, skip_whitespace(data, pos))
        if s > maxval:
            raise malformed("sample_exceeds_maxval", f"sample {i} is above maxval {maxval}")
        pixels.append(s)
    return tuple(pixels)


# spec/ppm.md#decode -------------------------------------------------------------------

def decode_ppm(data: bytes) -> Image:
    magic, pos = read_magic(data)
    channels = CHANNELS[magic]
    width, height, maxval, pos = read_header(data, pos)
    n = width * height * channels
    if magic in RAW:
        pixels = read_raw_raster(data, pos, n, maxval)
    else:
        pixels = read_plain_raster(data, pos, n, maxval)
    return Image(width, height, channels, maxval, pixels)


# spec/ppm.md#encode -------------------------------------------------------------------

FORMATS = ("P6", "P3")
LINE_MAX = 70                                   # ppm(5): no line longer than 70 characters


def _plain_raster(pixels) -> bytes:
    out = bytearray()
    line = 0
    tokens = [str(s).encode("ascii") for s in pixels]
    for i, tok in enumerate(tokens):
        out += tok
        line += len(tok)
        last = i == len(tokens) - 1
        if last or line + 1 + len(tokens[i + 1]) > LINE_MAX:
            out += b"\n"
            line = 0
        else:
            out += b" "
            line += 1
    return bytes(out)


def encode_ppm(img, fmt: str) -> bytes:
    """The unique P6 or P3 file of a colour image; ppm.decode reads it back exactly."""
    check_image(img)
    if fmt not in FORMATS:
        raise invalid("format must be P6 or P3")
    if img.channels != 3:
        raise invalid("ppm.encode writes colour images (channels 3)")
    if img.width < 1 or img.height < 1 or img.width * img.height > LIMIT:
        raise invalid("width and height must be at least 1 and width * height at most 2^24")
    header = f"{fmt}\n{img.width} {img.height}\n{img.maxval}\n".encode("ascii")
    if fmt == "P3":
        return header + _plain_raster(img.pixels)
    if img.maxval < 256:
        return header + bytes(img.pixels)
    return header + b"".join(s.to_bytes(2, "big") for s in img.pixels)
