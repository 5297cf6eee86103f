"""Oracle for spec/ppm.md (`ppm.decode`), written from the spec in another style.

The reference implementations read the file as the spec's pseudo-code does: one byte at
a time through `text_byte`, left to right. This oracle shares no code with them and
works on the whole byte string at once:

1. the magic is two literal bytes;
2. **one regex pass removes every comment** (`#` through the next CR or LF, or through
   the end of the data) from everything after the magic, keeping a map from each kept
   byte back to its offset in the original data — the "clean" text;
3. the clean text is split into **tokens** (maximal runs of non-whitespace bytes) by a
   second regex; the header is the first three tokens, a plain raster the next n;
4. each token is judged whole: not all digits -> `bad_header`; all digits but the last
   thing in the clean text (no whitespace after it) -> `truncated`; else its value is
   checked (zero size, limits, maxval range, sample range) in header order;
5. a raw raster starts one original byte after the whitespace byte that follows the
   maxval token (found through the map), and is read with `int.from_bytes` slices.

Why this gives the pseudo-code's answer: comments in the clean prefix before the raster
delimiter are exactly the ones `text_byte` removes (a comment cannot span the delimiter,
which is a kept byte); the pseudo-code's `read_number` fails with `bad_header` at the first
non-digit, non-whitespace byte of a token and with `truncated` when a digit run reaches
the end, and a token with a non-digit always reaches its non-digit before the end — so
judging tokens whole is the same decision, made in the same order.

`spec_call(op, args)` answers ("result", image) or ("error", code) like the other
oracles; `spec_answer` adds the malformed detail: ("error", code, detail).
"""

from __future__ import annotations

import base64
import re
from typing import Any, Optional

ORACLE_NAME = "cgspec.oracle.ppm (regex tokenizer over the whole byte string)"

LIMIT = 1 << 24
MAX_SAMPLE = 65535

_WS_CLASS = rb"[ \t\n\x0b\x0c\r]"
_COMMENT = re.compile(rb"#[^\r\n]*(?:[\r\n]|\Z)")
_TOKEN = re.compile(rb"[^ \t\n\x0b\x0c\r]+")
_DIGITS = re.compile(rb"[0-9]+")
_WS = frozenset(b" \t\n\x0b\x0c\r")

# Canonical standard base64: quads, then an optional padded tail whose unused bits are zero.
_B64_ALPHABET = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"
_B64 = re.compile(rb"(?:[A-Za-z0-9+/]{4})*(?:[A-Za-z0-9+/]{2}==|[A-Za-z0-9+/]{3}=)?")

CHANNELS = {b"P6": 3, b"P3": 3, b"P5": 1, b"P2": 1}


class Malformed(Exception):
    def __init__(self, detail: str, why: str = ""):
        super().__init__(f"{detail}: {why}" if why else detail)
        self.detail = detail


class InvalidArgument(Exception):
    pass


# --------------------------------------------------------------------------------------
# base64 (spec/ppm.md#base64)
# --------------------------------------------------------------------------------------

def strict_b64decode(s: Any) -> bytes:
    if not isinstance(s, str):
        raise InvalidArgument("data must be a string")
    try:
        raw = s.encode("ascii")
    except UnicodeEncodeError:
        raise InvalidArgument("data is not ASCII") from None
    if _B64.fullmatch(raw) is None:
        raise InvalidArgument("data is not padded standard base64")
    if raw.endswith(b"=="):
        if _B64_ALPHABET.index(raw[-3]) & 0x0F:
            raise InvalidArgument("non-zero padding bits")
    elif raw.endswith(b"="):
        if _B64_ALPHABET.index(raw[-2]) & 0x03:
            raise InvalidArgument("non-zero padding bits")
    return base64.b64decode(raw, validate=True)


# --------------------------------------------------------------------------------------
# the clean text
# --------------------------------------------------------------------------------------

def clean_text(data: bytes, start: int) -> tuple[bytes, list[int]]:
    """data[start:] with every comment removed, and each kept byte's original offset."""
    kept: list[bytes] = []
    origin: list[int] = []
    at = start
    for m in _COMMENT.finditer(data, start):
        kept.append(data[at:m.start()])
        origin.extend(range(at, m.start()))
        at = m.end()
    kept.append(data[at:])
    origin.extend(range(at, len(data)))
    return b"".join(kept), origin


def number_value(token: bytes) -> int:
    """The decimal value, any length (saturated far above every limit: no int() on 10^5 digits)."""
    digits = token.lstrip(b"0")
    if len(digits) > 12:
        return 10 ** 12
    return int(digits) if digits else 0


class Tokens:
    """The clean text's tokens, judged one at a time as spec/ppm.md reads them."""

    def __init__(self, clean: bytes):
        self.clean = clean
        self.spans = [(m.start(), m.end()) for m in _TOKEN.finditer(clean)]
        self.k = 0

    def number(self) -> tuple[int, int]:
        """(value, clean index of the whitespace byte after it)."""
        if self.k >= len(self.spans):
            raise Malformed("truncated", "the data ends before the next number")
        a, b = self.spans[self.k]
        self.k += 1
        token = self.clean[a:b]
        if _DIGITS.fullmatch(token) is None:
            raise Malformed("bad_header", f"not a decimal number: {token[:20]!r}")
        if b == len(self.clean):
            raise Malformed("truncated", "no whitespace after the last number")
        return number_value(token), b


# --------------------------------------------------------------------------------------
# decode (spec/ppm.md#decode)
# --------------------------------------------------------------------------------------

def decode(data: bytes) -> dict[str, Any]:
    if len(data) < 1:
        raise Malformed("truncated", "empty")
    if data[:1] != b"P":
        raise Malformed("bad_magic")
    if len(data) < 2:
        raise Malformed("truncated", "one byte")
    magic = data[:2]
    if magic not in CHANNELS:
        raise Malformed("bad_magic")
    channels = CHANNELS[magic]

    clean, origin = clean_text(data, 2)
    if not clean:
        raise Malformed("truncated", "nothing after the magic")
    if clean[0] not in _WS:
        raise Malformed("bad_header", "no whitespace after the magic")

    toks = Tokens(clean)
    width, _ = toks.number()
    if width == 0:
        raise Malformed("bad_header", "zero width")
    if width > LIMIT:
        raise Malformed("too_large")
    height, _ = toks.number()
    if height == 0:
        raise Malformed("bad_header", "zero height")
    if height > LIMIT or width * height > LIMIT:
        raise Malformed("too_large")
    maxval, delim = toks.number()
    if not 1 <= maxval <= MAX_SAMPLE:
        raise Malformed("maxval_out_of_range")
    n = width * height * channels

    if magic in (b"P6", b"P5"):
        start = origin[delim] + 1
        size = 1 if maxval <= 255 else 2
        raster = data[start:start + n * size]
        if len(raster) != n * size:
            raise Malformed("truncated", "raster too short")
        samples = list(raster) if size == 1 else [
            int.from_bytes(raster[i:i + 2], "big") for i in range(0, len(raster), 2)]
        if max(samples) > maxval:
            raise Malformed("sample_exceeds_maxval")
    else:
        samples = []
        for _ in range(n):
            s, _ = toks.number()
            if s > maxval:
                raise Malformed("sample_exceeds_maxval")
            samples.append(s)
    return {"width": width, "height": height, "channels": channels, "maxval": maxval,
            "pixels": samples}


def spec_answer(op: str, args: Any) -> tuple:
    """("result", image) | ("error", code, detail-or-None)."""
    if op not in SPEC_OPS:
        raise KeyError(op)
    if not isinstance(args, dict) or "data" not in args:
        return ("error", "invalid_argument", None)
    try:
        data = strict_b64decode(args["data"])
    except InvalidArgument:
        return ("error", "invalid_argument", None)
    try:
        return ("result", decode(data))
    except Malformed as e:
        return ("error", "malformed", e.detail)


def spec_decode(args: Any) -> dict[str, Any]:
    kind, *rest = spec_answer("ppm.decode", args)
    if kind == "result":
        return rest[0]
    raise Malformed(rest[1] or rest[0])


SPEC_OPS = {"ppm.decode": spec_decode}


def spec_call(op: str, args: Any) -> tuple[str, Any]:
    """("result", value) or ("error", code): what a conforming implementation replies."""
    answer = spec_answer(op, args)
    return (answer[0], answer[1])


def detail_of(args: Any) -> Optional[str]:
    answer = spec_answer("ppm.decode", args)
    return answer[2] if answer[0] == "error" else None
