"""The ppm area's vector file, cases/ppm/decode.json (`python -m cgspec.vectors ppm`).

The file holds the hand cases of hand_ppm.py first (literal bytes, expectations worked out
by hand), then oracle cases drawn by fixed-seed `random.Random` generators, every
expected value computed by cgspec.oracle.ppm (never by an implementation):

* files written at generation time by real encoders — Pillow (`Image.save(format="PPM")`:
  P6 at 8 bits, P5 at 8 bits and, from mode "I;16", at 16 bits) and netpbm's programs
  (`pnmtopnm` for raw P6/P5 at 8 and 16 bits, `pnmtoplainpnm` for plain P3/P2). For each,
  the oracle's decoded pixels must equal the pixels the encoder was given (asserted here);
* files with randomised layout (every whitespace byte, comments between and inside
  numbers, leading zeros, CR LF, trailing data) from this module's own writer, whose
  pixels the oracle must likewise give back;
* mutations: every truncation of a few files through their header and into the raster,
  flipped, inserted and deleted bytes, headers with out-of-range values, and mangled
  base64.

Deterministic: the same code (and the same Pillow and netpbm versions: requirements.txt
pins Pillow; netpbm is Debian bookworm's 2:11.01.00-2) writes the same bytes.
"""

from __future__ import annotations

import io
import json
import random
import shutil
import subprocess
from typing import Any, Callable

from ..oracle import ppm as oracle
from . import hand_ppm
from .hand_ppm import b64
from ..paths import CASES
from .common import CaseFile

OP = "ppm.decode"
SPEC = "spec/ppm.md#decode"
RELPATH = "ppm/decode.json"

NOTES: dict[str, str] = {
    # kinds of file
    "basic": "A well-formed raw or plain PPM file: the samples as in the file, flat, row-major, row 0 at the top.",
    "plain": "A plain (ASCII) raster, P3 or P2: samples are decimal tokens separated by whitespace.",
    "gray": "PGM, P5 or P2: channels 1 (spec/ppm.md#formats).",
    "sixteen-bit": "maxval > 255: raw samples are 2 bytes, most significant first; samples are not rescaled (Pillow rescales to 8 bits).",
    "comment": "Comments: '#' through the next CR or LF, that byte included, removed wherever they occur before the raster (and in a plain raster).",
    "precedence": "Several rules could apply; the first check the pseudo-code runs decides (spec/ppm.md#precedence).",
    # where netpbm and Pillow disagree (spec/ppm.md#choices)
    "vt-ff": "VT (0x0B) and FF (0x0C) are whitespace, per ppm(5)'s definition (C isspace); Pillow agrees; netpbm 11.01's pm_getuint skips only SP, TAB, LF, CR and stops with 'junk in file'.",
    "comment-after-maxval": "A comment directly after maxval: it is removed with its LF, so that LF does not delimit the raster (ppm(5): 'the newline at the end of the comment is not sufficient'); Pillow agrees, netpbm takes the comment's LF as the delimiter.",
    "comment-in-token": "A comment inside a number (or between two digit runs) is removed and the digits join: 25#c\\n5 is 255 (ppm(5): a comment 'can actually be in the middle of what you might consider a token'); Pillow agrees, netpbm reads 25 and 5.",
    "comment-after-magic": "A comment right after the magic: once removed, whitespace must still follow the magic (P6#c\\n1 is bad_header, P6 #c\\n1 is fine); netpbm accepts both, Pillow neither.",
    "comment-in-raster": "Comments between plain samples are removed as in the header (1#c\\n2 is the sample 12); Pillow agrees, netpbm treats the comment as whitespace (1, 2).",
    "comment-after-delimiter": "A '#' after the single whitespace that ends maxval is raster data, not a comment (netpbm and Pillow agree).",
    "sign": "A sign or an underscore in a number (+2, -1, 2_55): not a digit, bad_header; netpbm agrees, Pillow's int() accepts them.",
    "leading-zeros": "Leading zeros are allowed in any number, any count (0255 is 255); netpbm agrees, Pillow refuses tokens longer than 10 characters.",
    "junk-terminator": "A number ended by a byte that is not whitespace (2x, 255X, P61): bad_header; netpbm ends a number at any non-digit and goes on, Pillow refuses.",
    "no-final-newline": "A plain raster whose last sample has no whitespace after it: truncated (ppm(5): white space before and after each sample); netpbm refuses too, Pillow decodes.",
    "trailing-data": "Bytes after the raster (a second image, garbage) are not examined: the first image is the result; Pillow agrees, netpbm reads them as the next image.",
    "sample-exceeds": "A sample above maxval: sample_exceeds_maxval; netpbm agrees, Pillow clamps raw samples.",
    "huge-number": "A number beyond 32 or 64 bits: read with saturation, so it is too_large, maxval_out_of_range or sample_exceeds_maxval, never an overflow (netpbm: 'too large to be processed').",
    "zero-size": "Zero width or height: bad_header (netpbm and Pillow both refuse).",
    "crlf": "CR LF line ends: the CR after maxval is the single delimiter and the LF is the first raster byte (netpbm and Pillow agree); in a plain raster both are whitespace.",
    "other-magic": "P1, P4 (bitmaps), P7 (PAM), Pf: not decoded by this op: bad_magic (netpbm and Pillow read some of them).",
    # the details
    "bad-magic": "malformed / bad_magic: the first two bytes are not P2, P3, P5 or P6.",
    "bad-header": "malformed / bad_header: a syntax error in the header or in a plain sample token.",
    "maxval-range": "malformed / maxval_out_of_range: maxval 0 or above 65535.",
    "too-large": "malformed / too_large: width, height or width * height above 2^24, checked before any allocation.",
    "truncated": "malformed / truncated: the data ends where another byte is needed.",
    "base64": "The data argument: canonical standard base64 (RFC 4648), else invalid_argument.",
    # oracle families
    "pillow": "Oracle case: a file written by Pillow at generation time (Image.save, format PPM); the oracle's pixels equal those Pillow was given.",
    "netpbm": "Oracle case: a file written by netpbm's pnmtopnm / pnmtoplainpnm at generation time; the oracle's pixels equal those netpbm was given.",
    "random-layout": "Oracle case: a random image written with a random but valid layout (all six whitespace bytes, comments between and inside numbers, leading zeros, trailing data); the oracle gives back the pixels written.",
    "truncation": "Oracle case: a valid file cut after every byte of its header and at points of its raster.",
    "mutation": "Oracle case: a valid file with one byte flipped, inserted or deleted (mostly in the header).",
    "bad-values": "Oracle case: a header with values at and beyond the limits (0, 1, 255, 256, 65535, 65536, 2^24, 2^24 + 1, huge).",
    "base64-mutation": "Oracle case: the base64 text of a valid file, mangled (a character dropped, added or changed, padding bits set).",
}

SEED = 7301
WS_BYTES = b" \t\n\x0b\x0c\r"


def oracle_case(name: str, description: str, flags: list[str], args: dict[str, Any]) -> dict[str, Any]:
    answer = oracle.spec_answer(OP, args)
    c: dict[str, Any] = {"id": f"ppm/{name}", "description": description, "flags": flags,
                         "provenance": "oracle", "oracle": oracle.ORACLE_NAME, "args": args}
    if answer[0] == "result":
        c["expect"] = answer[1]
    else:
        c["expect_error"] = answer[1]
        if answer[2] is not None:
            c["expect_detail"] = answer[2]
    return c


def expect_pixels(data: bytes, width: int, height: int, channels: int, maxval: int,
                  pixels: list[int], who: str) -> None:
    """The oracle must give back exactly what the encoder was given."""
    got = oracle.decode(data)
    want = {"width": width, "height": height, "channels": channels, "maxval": maxval, "pixels": pixels}
    if got != want:
        raise AssertionError(f"{who}: the oracle decodes {got!r}, the encoder was given {want!r}")


# --------------------------------------------------------------------------------------
# real encoders
# --------------------------------------------------------------------------------------

def pillow_save(mode: str, size: tuple[int, int], raw: bytes) -> bytes:
    from PIL import Image
    out = io.BytesIO()
    Image.frombytes(mode, size, raw).save(out, format="PPM")
    return out.getvalue()


def netpbm(tool: str, data: bytes) -> bytes:
    path = shutil.which(tool)
    if path is None:
        raise SystemExit(f"cgspec.vectors.ppm needs netpbm's {tool}: apt-get install netpbm "
                         "(the Makefile's apt-deps installs it)")
    return subprocess.run([path], input=data, capture_output=True, check=True).stdout


def simple_plain(magic: bytes, w: int, h: int, maxval: int, pixels: list[int]) -> bytes:
    """The plainest plain file, as netpbm's input (netpbm rewrites it in its own layout)."""
    return magic + b"\n%d %d\n%d\n" % (w, h, maxval) + b" ".join(b"%d" % s for s in pixels) + b"\n"


def random_pixels(r: random.Random, n: int, maxval: int) -> list[int]:
    picks = [0, maxval, maxval // 2, 1 if maxval >= 1 else 0]
    return [r.choice(picks) if r.random() < 0.2 else r.randint(0, maxval) for _ in range(n)]


def random_maxval(r: random.Random, sixteen: bool | None = None) -> int:
    small = [1, 2, 3, 7, 15, 31, 63, 100, 127, 200, 254, 255]
    large = [256, 257, 511, 1000, 1023, 4095, 32767, 32768, 65534, 65535]
    if sixteen is None:
        sixteen = r.random() < 0.4
    pool = large if sixteen else small
    return r.choice(pool) if r.random() < 0.6 else (r.randint(256, 65535) if sixteen else r.randint(1, 255))


def fam_pillow(r: random.Random) -> list[dict[str, Any]]:
    out = []
    for i in range(40):
        w, h = r.randint(1, 6), r.randint(1, 5)
        pixels = random_pixels(r, w * h * 3, 255)
        data = pillow_save("RGB", (w, h), bytes(pixels))
        assert data.startswith(b"P6\n")
        expect_pixels(data, w, h, 3, 255, pixels, f"pillow-p6-{i}")
        out.append(oracle_case(f"pillow-p6-{i:03d}", f"Pillow {w} x {h} RGB image saved as PPM (P6, maxval 255).",
                               ["pillow", "basic"], {"data": b64(data)}))
    for i in range(20):
        w, h = r.randint(1, 7), r.randint(1, 5)
        pixels = random_pixels(r, w * h, 255)
        data = pillow_save("L", (w, h), bytes(pixels))
        assert data.startswith(b"P5\n")
        expect_pixels(data, w, h, 1, 255, pixels, f"pillow-p5-{i}")
        out.append(oracle_case(f"pillow-p5-{i:03d}", f"Pillow {w} x {h} mode L image saved as PPM (P5, maxval 255).",
                               ["pillow", "gray"], {"data": b64(data)}))
    for i in range(20):
        w, h = r.randint(1, 6), r.randint(1, 4)
        pixels = random_pixels(r, w * h, 65535)
        raw = b"".join(s.to_bytes(2, "little") for s in pixels)        # mode I;16 is little-endian in memory
        data = pillow_save("I;16", (w, h), raw)
        assert data.startswith(b"P5\n") and b"\n65535\n" in data[:30]
        expect_pixels(data, w, h, 1, 65535, pixels, f"pillow-p5-16-{i}")
        out.append(oracle_case(f"pillow-p5-16bit-{i:03d}",
                               f"Pillow {w} x {h} mode I;16 image saved as PPM (P5, maxval 65535, 2-byte big-endian).",
                               ["pillow", "gray", "sixteen-bit"], {"data": b64(data)}))
    return out


def fam_netpbm(r: random.Random) -> list[dict[str, Any]]:
    out = []
    for i in range(25):
        w, h = r.randint(1, 5), r.randint(1, 4)
        maxval = random_maxval(r, sixteen=True)
        pixels = random_pixels(r, w * h * 3, maxval)
        data = netpbm("pnmtopnm", simple_plain(b"P3", w, h, maxval, pixels))
        assert data.startswith(b"P6")
        expect_pixels(data, w, h, 3, maxval, pixels, f"netpbm-p6-16-{i}")
        out.append(oracle_case(f"netpbm-p6-16bit-{i:03d}",
                               f"netpbm pnmtopnm wrote this raw P6, {w} x {h}, maxval {maxval} (2-byte samples).",
                               ["netpbm", "sixteen-bit"], {"data": b64(data)}))
    for i in range(30):
        w, h = r.choice([(r.randint(1, 5), r.randint(1, 4)), (r.randint(8, 14), r.randint(1, 2))])
        maxval = random_maxval(r)
        pixels = random_pixels(r, w * h * 3, maxval)
        raw = netpbm("pnmtopnm", simple_plain(b"P3", w, h, maxval, pixels))
        data = netpbm("pnmtoplainpnm", raw)
        assert data.startswith(b"P3")
        expect_pixels(raw, w, h, 3, maxval, pixels, f"netpbm-p3-raw-{i}")
        expect_pixels(data, w, h, 3, maxval, pixels, f"netpbm-p3-{i}")
        out.append(oracle_case(f"netpbm-p3-{i:03d}",
                               f"netpbm pnmtoplainpnm wrote this plain P3, {w} x {h}, maxval {maxval} "
                               "(netpbm's own layout, lines wrapped at 70 characters).",
                               ["netpbm", "plain"], {"data": b64(data)}))
        if i < 10:
            out.append(oracle_case(f"netpbm-p6-{i:03d}",
                                   f"netpbm pnmtopnm wrote this raw P6, {w} x {h}, maxval {maxval}.",
                                   ["netpbm"] + (["sixteen-bit"] if maxval > 255 else []), {"data": b64(raw)}))
    for i in range(12):
        w, h = r.randint(1, 8), r.randint(1, 4)
        maxval = random_maxval(r)
        pixels = random_pixels(r, w * h, maxval)
        raw = netpbm("pnmtopnm", simple_plain(b"P2", w, h, maxval, pixels))
        plain = netpbm("pnmtoplainpnm", raw)
        assert raw.startswith(b"P5") and plain.startswith(b"P2")
        expect_pixels(raw, w, h, 1, maxval, pixels, f"netpbm-p5-{i}")
        expect_pixels(plain, w, h, 1, maxval, pixels, f"netpbm-p2-{i}")
        six = ["sixteen-bit"] if maxval > 255 else []
        out.append(oracle_case(f"netpbm-p5-{i:03d}", f"netpbm pnmtopnm wrote this raw P5, {w} x {h}, maxval {maxval}.",
                               ["netpbm", "gray"] + six, {"data": b64(raw)}))
        out.append(oracle_case(f"netpbm-p2-{i:03d}", f"netpbm pnmtoplainpnm wrote this plain P2, {w} x {h}, maxval {maxval}.",
                               ["netpbm", "gray", "plain"] + six, {"data": b64(plain)}))
    return out


# --------------------------------------------------------------------------------------
# this module's own writer, with random (valid) layout
# --------------------------------------------------------------------------------------

COMMENT_TEXT = b"abc xyz 0123456789 #+-_.,;:!?\t\x0b\x0c\x00\x7f\x80\xfe\xff"


def comment(r: random.Random) -> bytes:
    body = bytes(r.choice(COMMENT_TEXT) for _ in range(r.randint(0, 12)))
    return b"#" + body + r.choice([b"\n", b"\n", b"\r"])


def separator(r: random.Random, comments: float = 0.3) -> bytes:
    """Whitespace with comments mixed in; at least one whitespace byte."""
    parts = [bytes([r.choice(WS_BYTES)]) for _ in range(r.choice([1, 1, 1, 2, 3]))]
    while r.random() < comments:
        parts.insert(r.randint(0, len(parts)), comment(r))
    return b"".join(parts)


def number(r: random.Random, v: int, comments: float = 0.1) -> bytes:
    digits = b"0" * r.choice([0, 0, 0, 0, 1, 3, 12]) + b"%d" % v
    if r.random() < comments:                          # a comment inside (or right after) the token
        k = r.randint(1, len(digits))
        digits = digits[:k] + comment(r) + digits[k:]
    return digits


def write_layout(r: random.Random, magic: bytes, w: int, h: int, maxval: int, pixels: list[int]) -> bytes:
    out = [magic, separator(r), number(r, w), separator(r), number(r, h), separator(r), number(r, maxval)]
    if magic in (b"P6", b"P5"):
        if r.random() < 0.2:
            out.append(comment(r))
        out.append(bytes([r.choice(WS_BYTES)]))
        size = 1 if maxval < 256 else 2
        out.append(b"".join(s.to_bytes(size, "big") for s in pixels))
    else:
        for s in pixels:
            out += [separator(r, 0.08), number(r, s, 0.04)]
        out.append(separator(r, 0.1))
    if r.random() < 0.25:
        out.append(r.choice([b"\n", b"P6\n1 1\n255\nxyz", b"\x00\xff garbage", b"#", b"1 2 3"]))
    return b"".join(out)


def fam_layout(r: random.Random) -> list[dict[str, Any]]:
    out = []
    for i in range(70):
        magic = r.choice([b"P6", b"P6", b"P3", b"P3", b"P5", b"P2"])
        ch = 3 if magic in (b"P6", b"P3") else 1
        w, h = r.randint(1, 5), r.randint(1, 4)
        maxval = random_maxval(r)
        pixels = random_pixels(r, w * h * ch, maxval)
        data = write_layout(r, magic, w, h, maxval, pixels)
        expect_pixels(data, w, h, ch, maxval, pixels, f"layout-{i}")
        flags = ["random-layout"] + (["plain"] if magic in (b"P3", b"P2") else []) + (["gray"] if ch == 1 else []) \
            + (["sixteen-bit"] if maxval > 255 else [])
        out.append(oracle_case(f"layout-{i:03d}", f"Random layout {magic.decode()} {w} x {h}, maxval {maxval}.",
                               flags, {"data": b64(data)}))
    return out


# --------------------------------------------------------------------------------------
# mutations
# --------------------------------------------------------------------------------------

def header_length(data: bytes) -> int:
    """Offset of the first raster byte of a valid raw file (or of the first sample's separator)."""
    clean, origin = oracle.clean_text(data, 2)
    toks = oracle.Tokens(clean)
    for _ in range(3):
        _, end = toks.number()
    return origin[end] + 1


TRUNCATION_BASES = [
    ("p6", b"P6\n# a comment\n3 2\n255\n" + bytes(range(40, 58))),
    ("p6-16", b"P6 2 1 65535\n" + bytes([0, 1, 2, 3, 255, 255, 0, 0, 1, 0, 0, 9])),
    ("p3", b"P3\r\n2 1\r\n# c\r\n15\r\n1 2 3 10\t15 0\r\n"),
    ("p5", b"P5\t4\x0b1\x0c200 \x00\x64\xc8\x07"),
    ("p2", b"P2\n1#x\n2 1\n9\n1 2 3 4 5 6 7 8 9 0 1 2\n"),
]


def fam_truncation() -> list[dict[str, Any]]:
    out = []
    for name, data in TRUNCATION_BASES:
        oracle.decode(data)                                 # each base is valid
        end = len(data) if name in ("p3", "p2") else header_length(data) + 3
        cuts = sorted(set(range(0, min(end, len(data)))) | {len(data) - 1})
        for k in cuts:
            out.append(oracle_case(f"cut-{name}-{k:03d}",
                                   f"The valid {name} file {data!r} cut to its first {k} bytes.",
                                   ["truncation"], {"data": b64(data[:k])}))
    return out


INTERESTING = b" \t\n\x0b\x0c\r#0159+-P36x\x00\xff"


def small_valid(r: random.Random) -> bytes:
    magic = r.choice([b"P6", b"P3", b"P5", b"P2"])
    ch = 3 if magic in (b"P6", b"P3") else 1
    w, h = r.randint(1, 3), r.randint(1, 2)
    maxval = random_maxval(r)
    return write_layout(r, magic, w, h, maxval, random_pixels(r, w * h * ch, maxval))


def fam_mutation(r: random.Random) -> list[dict[str, Any]]:
    out = []
    for i in range(120):
        data = bytearray(small_valid(r))
        try:
            hl = header_length(bytes(data))
        except oracle.Malformed:
            hl = len(data)
        pos = r.randrange(0, hl) if r.random() < 0.75 else r.randrange(0, len(data))
        kind = r.choice(["flip", "flip", "insert", "delete"])
        byte = r.choice(INTERESTING) if r.random() < 0.8 else r.randrange(256)
        if kind == "flip":
            what = f"byte {pos} ({data[pos]:#04x}) replaced by {byte:#04x}"
            data[pos] = byte
        elif kind == "insert":
            what = f"byte {byte:#04x} inserted at {pos}"
            data.insert(pos, byte)
        else:
            what = f"byte {pos} ({data[pos]:#04x}) deleted"
            del data[pos]
        out.append(oracle_case(f"mutation-{i:03d}", f"A small valid file with {what}.", ["mutation"],
                               {"data": b64(bytes(data))}))
    return out


EDGE_DIMS = [0, 1, 2, 4096, 4097, 65536, 16777216, 16777217, 10**20]
EDGE_MAXVALS = [0, 1, 255, 256, 65535, 65536, 10**9, 10**30]


def fam_bad_values(r: random.Random) -> list[dict[str, Any]]:
    out = []
    for i in range(40):
        magic = r.choice([b"P6", b"P3", b"P5", b"P2"])
        w = r.choice(EDGE_DIMS + [1, 2])
        h = r.choice(EDGE_DIMS + [1, 2])
        maxval = r.choice(EDGE_MAXVALS)
        data = magic + b"\n%d %d\n%d\n" % (w, h, maxval)
        if w * h <= 8 and maxval >= 1:
            ch = 3 if magic in (b"P6", b"P3") else 1
            m = min(maxval, 65535)
            px = [r.choice([0, m, m + 1 if r.random() < 0.3 else m]) for _ in range(w * h * ch)]
            if magic in (b"P6", b"P5"):
                size = 1 if maxval < 256 else 2
                data += b"".join(min(s, 256 ** size - 1).to_bytes(size, "big") for s in px)
            else:
                data += b" ".join(b"%d" % s for s in px) + b"\n"
        out.append(oracle_case(f"bad-values-{i:03d}", f"Header {magic.decode()} {w} {h} {maxval}.",
                               ["bad-values"], {"data": b64(data)}))
    return out


B64_CHARS = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"


def fam_base64(r: random.Random) -> list[dict[str, Any]]:
    out = []
    for i in range(24):
        data = small_valid(r)
        s = list(b64(data))
        kind = r.choice(["drop", "add", "change", "bits", "space"])
        pos = r.randrange(len(s))
        if kind == "drop":
            del s[pos]
        elif kind == "add":
            s.insert(pos, r.choice(B64_CHARS + "=-_ "))
        elif kind == "change":
            s[pos] = r.choice(B64_CHARS + "=*.")
        elif kind == "space":
            s.insert(pos, r.choice([" ", "\n", "\r\n", "\t"]))
        else:                                              # set unused padding bits if there are any
            text = "".join(s)
            if text.endswith("=="):
                s[-3] = B64_CHARS[B64_CHARS.index(s[-3]) | r.choice([1, 2, 4, 8])]
            elif text.endswith("="):
                s[-2] = B64_CHARS[B64_CHARS.index(s[-2]) | r.choice([1, 2])]
            else:
                s.append("=")
        out.append(oracle_case(f"base64-mutation-{i:03d}", f"The base64 of a small valid file, mangled ({kind}).",
                               ["base64-mutation", "base64"], {"data": "".join(s)}))
    return out


FAMILIES: list[tuple[str, Callable[[random.Random], list[dict[str, Any]]]]] = [
    ("pillow", fam_pillow),
    ("netpbm", fam_netpbm),
    ("layout", fam_layout),
    ("truncation", lambda r: fam_truncation()),
    ("mutation", fam_mutation),
    ("bad-values", fam_bad_values),
    ("base64", fam_base64),
]


def oracle_cases() -> list[dict[str, Any]]:
    cases: list[dict[str, Any]] = []
    for k, (_name, fam) in enumerate(FAMILIES):
        cases += fam(random.Random(SEED + k))
    return cases


def case_files() -> list[CaseFile]:
    """The one ppm file, hand cases first."""
    from .ppm_encode import case_file as encode_file
    return [CaseFile(RELPATH, OP, SPEC, NOTES, list(hand_ppm.ALL) + oracle_cases()), encode_file()]


def write_fuzz_seeds(folder: str) -> None:
    """The fuzz targets' seed corpus (make fuzz-ppm): every vector's input bytes, one file each
    (a data string that is not base64 is written as its text, for the base64 checks)."""
    import hashlib
    from pathlib import Path

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    doc = json.loads((CASES / RELPATH).read_text(encoding="utf-8"))
    blobs = set()
    for c in doc["cases"]:
        s = c["args"].get("data")
        if isinstance(s, str):
            try:
                blobs.add(oracle.strict_b64decode(s))
            except oracle.InvalidArgument:
                blobs.add(s.encode("utf-8"))
    for b in sorted(blobs):
        (out / hashlib.sha1(b).hexdigest()).write_bytes(b)
    print(f"{len(blobs)} seeds in {out}")
